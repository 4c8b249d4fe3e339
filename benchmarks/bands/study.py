"""Why nine are enough (issue #17): irradiance vs radiance error for N = 1..9
bands on every shared probe, with the clamped-cosine A_l beside it.

Run (under nice, the machine is shared):
    nice -n 19 .venv/bin/python benchmarks/bands/study.py

Sizes (modest on purpose): each probe is box-filtered so that it holds about
32k texels (latlong 256x128, cross faces 64, angular 250, cube faces 64; the
1500x750 St. Peter's latlong, whose size halves only once, stays 750x375); the
brute-force irradiance (sh9.reference_irradiance: the sum over every texel
of L max(n.l, 0) dOmega) is evaluated at the 2048 texel normals of a 64x32
latlong, each weighted by its solid angle. Errors as ``sh9 compare``
defines them, on luminance (Rec. 709), as a fraction of the total intensity
Phi = integral of L = 2 sqrt(pi) L00: max |E_N - E| / Phi and the
solid-angle mean of |E_N - E| / Phi. Radiance error: the relative L2 error
of the N-band reconstruction over the sphere, by Parseval,
sqrt(1 - sum_{l<N} |L_lm|^2 / integral L^2) (integral L^2 is the projection
of L^2 onto Y00).

Writes benchmarks/bands/study.json, docs/bands_study.png (with matplotlib)
and the table for RESULTS.md on stdout.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

import sh9

REPO = Path(__file__).resolve().parents[2]
PROBES = (REPO / ".." / "shared" / "probes").resolve()
REC709 = np.array([0.2126, 0.7152, 0.0722])
TARGET_TEXELS = 32_768
BANDS = range(1, 10)


def box_down(img: np.ndarray, k: int) -> np.ndarray:
    h, w, _ = img.shape
    if k <= 1:
        return img
    return img.reshape(h // k, k, w // k, k, 3).mean(axis=(1, 3)).astype(np.float32)


def load_small(path: Path) -> tuple[np.ndarray, str]:
    img = sh9.load(path)
    h, w, _ = img.shape
    r = w / h
    if abs(r - 2) < 1e-9:
        layout, unit = "latlong", math.gcd(w // 2, h)
    elif abs(r - 1) < 1e-9:
        layout, unit = "angular", w
    elif abs(r - 0.75) < 1e-9:
        layout, unit = "vcross", w // 3
    elif abs(r - 4 / 3) < 1e-9:
        layout, unit = "hcross", h // 3
    else:
        layout, unit = "faces", w
    k = 1
    while (h // (2 * k)) * (w // (2 * k)) >= TARGET_TEXELS and unit % (2 * k) == 0:
        k *= 2
    return box_down(img, k), layout


def latlong_normals(h: int) -> tuple[np.ndarray, np.ndarray]:
    t = math.pi * (np.arange(h) + 0.5) / h
    p = 2 * math.pi * (np.arange(2 * h) + 0.5) / (2 * h) - math.pi
    tt, pp = np.meshgrid(t, p, indexing="ij")
    d = np.stack([np.sin(tt) * np.sin(pp), np.cos(tt), np.sin(tt) * np.cos(pp)], -1).reshape(-1, 3)
    w = np.repeat(2 * math.pi / (2 * h) * (np.cos(math.pi * np.arange(h) / h) - np.cos(math.pi * (np.arange(h) + 1) / h)), 2 * h)
    return d, w


def study_one(path: Path) -> dict:
    img, layout = load_small(path)
    normals, wts = latlong_normals(32)
    exact = sh9.reference_irradiance(img, layout, normals) @ REC709
    c9 = sh9.project(img, layout, bands=max(BANDS))
    lum = c9 @ REC709
    phi = 2 * math.sqrt(math.pi) * lum[0]
    l2 = (img.astype(np.float64) @ REC709) ** 2
    int_l2 = float(sh9.project(np.repeat(l2[..., None], 3, -1).astype(np.float32), layout, bands=1)[0, 0]) * 2 * math.sqrt(math.pi)
    rows = []
    for n in BANDS:
        c = c9[: n * n]
        e = sh9.irradiance(c, normals) @ REC709
        err = np.abs(e - exact) / phi
        energy = float(np.sum(lum[: n * n] ** 2))
        rows.append(
            {
                "bands": n,
                "irradiance_max": float(err.max()),
                "irradiance_mean": float(np.sum(err * wts) / np.sum(wts)),
                "radiance_rel_l2": math.sqrt(max(0.0, 1 - energy / int_l2)),
            }
        )
    return {"probe": str(path.relative_to(PROBES)), "layout": layout, "size": list(img.shape[:2]), "rows": rows}


def main() -> None:
    # The six cube faces are one map (a directory sh9.load stacks as "faces").
    inputs = [p for p in sorted(PROBES.rglob("*.hdr")) if "cube" not in p.parts] + [PROBES / "cube" / "pisa"]
    results = []
    for p in inputs:
        results.append(study_one(p))
        print(f"done {p.name}", file=sys.stderr)
    a = [float(x) for x in sh9.clamped_cosine_factors(max(BANDS))]
    out = {"sizes": f"~{TARGET_TEXELS} texels per probe, 64x32 latlong normals", "A_l": a, "probes": results}
    (REPO / "benchmarks" / "bands" / "study.json").write_text(json.dumps(out, indent=1) + "\n")
    # Table: per N, the median / worst over probes.
    print("| N | irradiance max (median / worst) | irradiance mean (median / worst) | radiance rel. L2 (median / worst) | A_{N-1}/A_0 |")
    print("|---|---|---|---|---|")
    for i, n in enumerate(BANDS):
        col = lambda k: np.array([r["rows"][i][k] for r in results])
        f = lambda v: f"{100 * np.median(v):.2f}% / {100 * v.max():.2f}%"
        print(f"| {n} | {f(col('irradiance_max'))} | {f(col('irradiance_mean'))} | {f(col('radiance_rel_l2'))} | {a[n - 1] / a[0]:+.4f} |")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no figure", file=sys.stderr)
        return
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ns = list(BANDS)
    for r in results:
        ax[0].semilogy(ns, [x["irradiance_max"] for x in r["rows"]], color="tab:red", alpha=0.35)
        ax[0].semilogy(ns, [x["radiance_rel_l2"] for x in r["rows"]], color="tab:blue", alpha=0.35)
    ax[0].plot([], [], color="tab:red", label="irradiance max error / Phi")
    ax[0].plot([], [], color="tab:blue", label="radiance relative L2 error")
    ax[0].axvline(3, color="gray", ls=":")
    ax[0].set_xlabel("bands N (l <= N-1)")
    ax[0].set_title(f"{len(results)} shared probes")
    ax[0].legend()
    ls = np.arange(len(a))
    ax[1].semilogy(ls[np.abs(a) > 0], np.abs(np.array(a))[np.abs(a) > 0] / a[0], "o-", label="|A_l| / A_0")
    ax[1].semilogy(ls[2:], (ls[2:] / 2.0) ** -2.5 * abs(a[2]) / a[0], "--", label="l^(-5/2)")
    ax[1].set_xlabel("l (odd l > 1: A_l = 0)")
    ax[1].set_title("clamped-cosine factors A_l")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(REPO / "docs" / "bands_study.png", dpi=110)


if __name__ == "__main__":
    main()
