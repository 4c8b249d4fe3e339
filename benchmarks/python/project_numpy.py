"""The nine coefficients of a map written the best way numpy allows, the
baseline of benchmarks/peers.sh (issue 12 item 5): B = basis at texel
centres times the exact texel solid angles (numpy_ref.projection_matrix,
float32, built once per layout), then one BLAS product B.T @ img per map.
Usage:

    python project_numpy.py IN.pfm latlong|vcross [--repeats R]

Prints one JSON line: the seconds to build B (once) and of each product,
and the nine RGB coefficients of the last product (sh9's order).
"""

import argparse
import json
import time

import numpy as np

from numpy_ref import latlong, projection_matrix, read_pfm, vcross


def main():
    p = argparse.ArgumentParser()
    p.add_argument("input")
    p.add_argument("layout", choices=["latlong", "vcross"])
    p.add_argument("--repeats", type=int, default=1)
    a = p.parse_args()
    img = read_pfm(a.input)
    h, w, _ = img.shape
    t0 = time.perf_counter()
    d, om = latlong(w, h) if a.layout == "latlong" else vcross(w // 3)
    b = projection_matrix(d, om, np.float32)
    build = time.perf_counter() - t0
    flat = img.reshape(-1, 3)
    times = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        c = b.T @ flat
        times.append(time.perf_counter() - t0)
    print(json.dumps({"build_s": build, "product_s": times, "coeffs": c.astype(float).tolist()}))


if __name__ == "__main__":
    main()
