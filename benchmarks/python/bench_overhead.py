"""Python bindings against the Rust core and against numpy, same arrays.

Measures, on a 1k latlong map (Poly Haven royal_esplanade_1k, 1024x512):

1. the cost of the Python call: ``sh9.project(img)`` timed from Python
   against the same Rust work timed inside Rust (``sh9._sh9._bench_core``:
   pixel scan, layout, projection, change of frame; GIL released);
2. a well-vectorised numpy projection of the same map: the basis at texel
   centres times the exact texel solid angles precomputed once as a
   (texels x 9) matrix, then one matrix product per map, in float64 (the
   precision sh9 accumulates in) and in float32 (numpy's fastest);
3. threads with the GIL released: Python threads calling ``sh9.project_file``
   with the core held to one thread each (RAYON_NUM_THREADS=1, in a child
   process), 1 vs N threads; and ``sh9.project_files(workers=1..N)``.

Medians of repeated runs; the baselines run in the same process on the same
arrays. Prints a Markdown table (docs/python.md). Run from the repository
root after scripts/setup.d/20-python.sh:

    .venv/bin/python benchmarks/python/bench_overhead.py [--repeats 21]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Callable, List

import numpy as np

import sh9
from numpy_ref import numpy_basis

REPO = Path(__file__).resolve().parents[2]
PROBES = (REPO / ".." / "shared" / "probes").resolve()
MAP = PROBES / "polyhaven" / "royal_esplanade_1k.hdr"


def median_s(f: Callable[[], object], repeats: int) -> float:
    f()  # warm-up
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def interleaved(runs: dict, repeats: int) -> dict:
    """Median seconds of each named run, the runs taking turns so that load
    drifting on a shared machine hits all of them alike."""
    for f in runs.values():
        f()  # warm-up
    times: dict = {k: [] for k in runs}
    for _ in range(repeats):
        for k, f in runs.items():
            t = time.perf_counter()
            f()
            times[k].append(time.perf_counter() - t)
    return {k: statistics.median(v) for k, v in times.items()}


def child_threads(paths: List[str], counts: List[int], repeats: int) -> None:
    """In a process with RAYON_NUM_THREADS=1: Python threads over files."""
    def run(n: int) -> Callable[[], None]:
        def go() -> None:
            with ThreadPoolExecutor(n) as ex:
                list(ex.map(sh9.project_file, paths))
        return go
    res = interleaved({n: run(n) for n in counts}, repeats)
    print(" ".join(f"{n}:{t}" for n, t in res.items()))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--child-threads", help=argparse.SUPPRESS)
    args = ap.parse_args()
    files = [str(p) for p in sorted((PROBES / "polyhaven").glob("*.hdr"))]
    batch = files * 8  # 48 decodes + projections, ~0.3 s per run on one core
    if args.child_threads:
        counts = [int(n) for n in args.child_threads.split(",")]
        child_threads(batch, counts, max(5, args.repeats // 3))
        return

    cores = os.cpu_count() or 1
    img = sh9.load(MAP)
    h = img.shape[0]
    print(f"machine: {cores} cores, load average {os.getloadavg()[0]:.1f} at the start, numpy "
          f"{np.__version__}, sh9 {sh9.__version__}; map {MAP.name} {img.shape[1]}x{h}; "
          f"medians of {args.repeats}\n")

    # 1. Python call vs the Rust core, interleaved (call, core, call, core...)
    # so that load drifting on a shared machine hits both alike.
    def paired(image: np.ndarray, rounds: int) -> tuple:
        calls, cores = [], []
        sh9.project(image, layout="latlong")
        for _ in range(rounds):
            t = time.perf_counter()
            sh9.project(image, layout="latlong")
            calls.append(time.perf_counter() - t)
            cores.extend(sh9._sh9._bench_core(image, "latlong", 1))
        diff = statistics.median(a - b for a, b in zip(calls, cores))
        return statistics.median(calls), statistics.median(cores), diff

    py, core, over = paired(img, max(args.repeats, 51))
    tiny = np.ones((8, 16, 3), np.float32)
    tiny_py, tiny_core, tiny_over = paired(tiny, 2001)

    # 2. numpy: precomputed basis x solid angle, one matrix product.
    b64 = numpy_basis(h, np.float64)
    b32 = b64.astype(np.float32)
    flat = img.reshape(-1, 3)
    t64 = median_s(lambda: b64.T @ flat, args.repeats)  # float32 image upcast per call
    t32 = median_s(lambda: b32.T @ flat, args.repeats)
    ref = sh9.project(img)
    d64 = np.abs(b64.T @ flat - ref).max() / np.abs(ref).max()
    d32 = np.abs((b32.T @ flat).astype(np.float64) - ref).max() / np.abs(ref).max()
    setup = median_s(lambda: numpy_basis(h, np.float64), 3)

    print("| what (1024x512 latlong, in memory) | ms per map | ratio |")
    print("|---|---|---|")
    print(f"| Rust core, timed inside Rust (`_bench_core`) | {core*1e3:.2f} | 1.00 |")
    print(f"| `sh9.project(img)` from Python | {py*1e3:.2f} | {py/core:.3f} |")
    print(f"| numpy float64: `B.T @ img` (B precomputed: basis x solid angle) | {t64*1e3:.2f} | {t64/core:.2f} |")
    print(f"| numpy float32: same in float32 | {t32*1e3:.2f} | {t32/core:.2f} |")
    print(f"| numpy: building B once (not in the rows above) | {setup*1e3:.0f} | {setup/core:.0f} |")
    print()
    print(f"Python call overhead (median of paired differences): {tiny_over*1e6:.2f} us per call on an "
          f"8x16 map (core {tiny_core*1e6:.1f} us, call {tiny_py*1e6:.1f} us); on the 1k map "
          f"{over*1e6:.0f} us, i.e. {100*over/core:+.1f}% of the core's time (the fixed cost is below "
          f"the run-to-run noise there).")
    print(f"numpy agreement with sh9 (max |diff| / max |coeff|): float64 {d64:.1e}, float32 {d32:.1e} "
          f"(numpy samples the basis at texel centres, sh9 integrates it over each texel).\n")

    # 3. Threads with the GIL released.
    counts = sorted({1, 2, cores})
    reps = max(5, args.repeats // 3)
    print(f"| threads ({len(batch)} files: the {len(files)} Poly Haven 1k maps x8, decode + project) | s | speed-up |")
    print("|---|---|---|")
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    out = subprocess.run([sys.executable, __file__, "--child-threads", ",".join(map(str, counts)),
                          "--repeats", str(args.repeats)], env=env, capture_output=True, text=True, check=True)
    py_threads = {int(k): float(v) for k, v in (kv.split(":") for kv in out.stdout.split())}
    for n in counts:
        print(f"| {n} Python thread(s) x `project_file`, core on 1 thread each | {py_threads[n]:.3f} | "
              f"{py_threads[1]/py_threads[n]:.2f} |")
    pf = interleaved({n: (lambda n=n: sh9.project_files(batch, workers=n)) for n in counts}, reps)
    for n in counts:
        print(f"| `project_files(workers={n})` | {pf[n]:.3f} | {pf[1]/pf[n]:.2f} |")

    # 4. The GIL really is released: a pure-Python counter thread keeps
    # counting while the main thread is inside project_files(workers=1),
    # compared with its rate while the main thread sleeps as long.
    def count_during(block: Callable[[], None]) -> float:
        stop = threading.Event()
        n = [0]

        def spin() -> None:
            while not stop.is_set():
                n[0] += 1

        th = threading.Thread(target=spin)
        th.start()
        t = time.perf_counter()
        block()
        dt = time.perf_counter() - t
        stop.set()
        th.join()
        return n[0] / dt

    busy = statistics.median(count_during(lambda: sh9.project_files(batch, workers=1)) for _ in range(3))
    idle = statistics.median(count_during(lambda: time.sleep(pf[1])) for _ in range(3))
    print(f"\nA Python thread counting in a loop runs at {100*busy/idle:.0f}% of its idle rate while "
          f"the main thread is inside `project_files(workers=1)` (0% if the call held the GIL).")
    print(f"load average at the end: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
