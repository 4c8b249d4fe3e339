"""Frame-to-frame change of a numbered PNG sequence (the README's 60-frame
spot command): per pair of consecutive frames, the largest and the mean
absolute difference in 8-bit sRGB codes over every pixel and channel, and
the mean colour of a centre window (where the mesh is) per frame, so that a
flicker (a jump much larger than its neighbours) or a lighting that does not
turn with the background shows as numbers. The last line's flicker index is
the largest ratio of one pair's mean change to the mean of the two pairs
beside it: about 1 for a smooth turn, 2 or more where one frame jumps.
Render with `--background '#000000'` to see the lighting of the mesh alone
(the turning background otherwise dominates the changes).

    .venv/bin/python benchmarks/gpu/sequence_stats.py spot_0000.png ... spot_0059.png
"""

from __future__ import annotations

import sys

import numpy as np

import sh9


def codes(path: str) -> np.ndarray:
    # sh9.load decodes sRGB PNG to linear; back to the file's 8-bit codes.
    lin = np.clip(sh9.load(path), 0.0, 1.0).astype(np.float64)
    s = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055)
    return np.rint(255 * s)


def main(paths: list[str]) -> None:
    frames = [codes(p) for p in paths]
    h, w, _ = frames[0].shape
    win = (slice(h // 3, 2 * h // 3), slice(w // 3, 2 * w // 3))
    worst = []
    means = []
    for i, f in enumerate(frames):
        centre = f[win].reshape(-1, 3).mean(axis=0)
        line = f"{paths[i]}: centre mean RGB {centre[0]:.0f},{centre[1]:.0f},{centre[2]:.0f}"
        if i:
            d = np.abs(f - frames[i - 1])
            worst.append(d.max())
            means.append(d.mean())
            line += f"; vs previous max {d.max():.0f} mean {d.mean():.2f}"
        print(line)
    flicker = max((means[i] / (0.5 * (means[i - 1] + means[i + 1])) for i in range(1, len(means) - 1)
                   if means[i - 1] + means[i + 1] > 0), default=float("nan"))
    print(f"{len(frames)} frames; frame to frame: max {max(worst):.0f} codes, "
          f"mean of means {np.mean(means):.2f}, largest mean {max(means):.2f}, "
          f"flicker index {flicker:.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
