"""The brute-force irradiance map written the best way numpy allows, the
baseline of benchmarks/brute.sh (issue 12 item 4).

E(n) = sum over input texels t of L_t max(0, n . w_t), with w_t the texel
centre direction times its exact latlong solid angle (the same discrete sum
as sh9's `--method brute`), as float32 BLAS products over chunks of texels:
D = N @ W_chunk.T, D = max(D, 0), E += D @ L_chunk. OpenBLAS runs on every
core. Usage:

    python brute_numpy.py IN.pfm OUT_H [--rows K] [--repeats R] [--check SH9.pfm]

IN.pfm: a latlong map (2:1). The output is the OUT_H x 2 OUT_H latlong map
of texel-centre normals; with --rows K only K evenly spaced output rows are
summed (numpy's cost is linear in the number of normals: every chunk is the
same two products, T rows each), and the time is scaled by OUT_H / K.
Prints one JSON line: seconds per map (every repeat, scaled), the numbers
of normals and texels, and with --check the largest |E_numpy - E_sh9| over
the largest E of the sh9 map on the rows summed.
"""

import argparse
import json
import time

import numpy as np

from numpy_ref import latlong, read_pfm


def brute(img, normals, chunk=1024):
    h, w, _ = img.shape
    d, dw = latlong(w, h)
    wt = (d * dw[:, None]).astype(np.float32)
    lt = img.reshape(-1, 3)
    n = normals.astype(np.float32)
    e = np.zeros((n.shape[0], 3), dtype=np.float32)
    for s0 in range(0, wt.shape[0], chunk):
        dots = n @ wt[s0 : s0 + chunk].T
        np.maximum(dots, 0.0, out=dots)
        e += dots @ lt[s0 : s0 + chunk]
    return e


def main():
    p = argparse.ArgumentParser()
    p.add_argument("input")
    p.add_argument("out_h", type=int)
    p.add_argument("--rows", type=int, default=0)
    p.add_argument("--repeats", type=int, default=1)
    p.add_argument("--check")
    a = p.parse_args()
    img = read_pfm(a.input)
    oh = a.out_h
    rows = np.arange(oh) if a.rows <= 0 else np.linspace(0, oh - 1, a.rows).round().astype(int)
    d, _ = latlong(2 * oh, oh)
    normals = d.reshape(oh, 2 * oh, 3)[rows].reshape(-1, 3)
    scale = oh / len(rows)
    times = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        e = brute(img, normals)
        times.append((time.perf_counter() - t0) * scale)
    out = {
        "seconds": times,
        "normals": 2 * oh * oh,
        "normals_summed": int(normals.shape[0]),
        "texels": int(img.shape[0] * img.shape[1]),
        "numpy": np.__version__,
    }
    if a.check:
        ref = read_pfm(a.check)[rows].reshape(-1, 3).astype(np.float64)
        out["max_diff_over_max_e"] = float(np.abs(e - ref).max() / np.abs(ref).max())
    print(json.dumps(out))


if __name__ == "__main__":
    main()
