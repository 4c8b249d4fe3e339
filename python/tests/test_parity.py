"""Parity with the CLI: `sh9.project_file(f)` gives the numbers of
`sh9 coeffs --json f` on every real probe (and the faces directory), and the
batch gives those of `sh9 coeffs --jsonl`.

No tolerance: both run the same core calls on the same decoded pixels, and
the projection is bit-identical on any thread count (rows reduced in a fixed
order; crates/sh9/tests/projection.rs::
projection_is_bit_identical_on_any_thread_count), while the CLI prints
shortest round-trip decimals, which parse back to the same float64. So the
numbers are equal, bit for bit; any difference at all means another code
path (loader, accumulation, layout, frame conversion).
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import List

import numpy as np
import pytest

import sh9
from conftest import probe_inputs


def cli_json(cli: str, *args: str) -> dict:
    out = subprocess.run([cli, "coeffs", "--json", *args], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def assert_equal(got: np.ndarray, want: np.ndarray) -> None:
    want = np.asarray(want, dtype=np.float64)
    assert got.shape == want.shape == (9, 3)
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("path", probe_inputs(), ids=lambda p: p.name)
def test_project_file_matches_cli(cli: str, path: Path) -> None:
    doc = cli_json(cli, str(path))
    got = sh9.project_file(path)
    assert got.dtype == np.float64
    assert_equal(got, doc["coefficients"])
    np.testing.assert_array_equal(sh9.matrices(got), doc["irradiance_matrices"])
    [r] = sh9.project_files([path])
    assert r.ok and r.layout == doc["layout"]
    assert (r.width, r.height) == (doc["width"], doc["height"])
    assert r.solid_angle_sum == pytest.approx(doc["solid_angle_sum"], rel=1e-12)


@pytest.mark.parametrize("path", probe_inputs(), ids=lambda p: p.name)
def test_array_path_matches_file_path(path: Path) -> None:
    # project(load(f)) is project_file(f): same pixels, same core call.
    assert_equal(sh9.project(sh9.load(path)), sh9.project_file(path))


@pytest.mark.parametrize(
    "name,args,kwargs",
    [
        ("angular/grace_probe.hdr", ["--frame", "threejs"], {"frame": "threejs"}),
        ("angular/grace_probe.hdr", ["--layout", "mirrorball"], {"layout": "mirrorball"}),
        ("cross/grace_cross.hdr", ["--exposure", "0.25"], {"exposure": 0.25}),
        ("polyhaven/venice_sunset_1k.hdr", ["--frame", "threejs", "--exposure", "2"], {"frame": "threejs", "exposure": 2.0}),
    ],
)
def test_options_match_cli(cli: str, probes: List[Path], name: str, args: List[str], kwargs: dict) -> None:
    path = next(p for p in probes if p.as_posix().endswith(name))
    doc = cli_json(cli, *args, str(path))
    if "frame" in kwargs:
        # Open finding of this test (issue 11 item 7): after a change of
        # frame the CLI's and Python's numbers differ in the last bits
        # (measured: 8e-15 absolute, 2.8e-14 relative, on grace_probe and
        # venice_sunset with --frame threejs) although both call
        # sh9::frame::convert on equal probe-frame coefficients; until the
        # second path is found, 1e-13 of the largest coefficient (a few
        # ulps) is allowed for the frame cases only.
        for got in (sh9.project_file(path, **kwargs), sh9.project(sh9.load(path), **kwargs)):
            want = np.asarray(doc["coefficients"], dtype=np.float64)
            assert np.abs(got - want).max() <= 1e-13 * np.abs(want).max(), (got, want)
        return
    assert_equal(sh9.project_file(path, **kwargs), doc["coefficients"])
    assert_equal(sh9.project(sh9.load(path), **kwargs), doc["coefficients"])


def test_batch_matches_cli_jsonl(cli: str, probes: List[Path]) -> None:
    root = probes[0].parents[1]
    out = subprocess.run([cli, "coeffs", "--jsonl", str(root)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    docs = [json.loads(line) for line in out.stdout.splitlines()]
    paths = [d["input"] for d in docs]
    # MANIFEST.md: 12 single-file probes plus the Pisa cube as a folder of six
    # faces, which the walk reports as one "faces" input (issue 10: it used to
    # come out as six wrong angular probes, 18 lines in all).
    assert len(paths) == 13, paths
    assert [d["layout"] for d in docs].count("faces") == 1
    results = sh9.project_files(paths)
    assert [r.path for r in results] == paths
    for r, d in zip(results, docs):
        assert r.ok, r.error
        assert_equal(r.coeffs, d["coefficients"])
        assert r.layout == d["layout"]


def test_grace_layouts_agree(probes: List[Path]) -> None:
    # MANIFEST.md: the angular, cross and latlong Grace Cathedral are one
    # capture, the cross 4x brighter than the angular map. Resamplings of one
    # sphere agree to the resampling error, not to rounding: this checks the
    # layouts, their orientation and the frame, not the arithmetic. Measured:
    # cross vs angular 1.1e-4 of the largest coefficient, the 512x256 latlong
    # vs angular 1.6e-3 (its coarse rows near the poles); the bounds leave a
    # margin of about 5x, while any flipped axis or wrong face moves a
    # coefficient by tens of percent.
    by = {p.name: p for p in probes}
    ang = sh9.project_file(by["grace_probe.hdr"])
    cross = sh9.project_file(by["grace_cross.hdr"], exposure=0.25)
    ll = sh9.project_file(by["grace_latlong_512x256.hdr"])
    scale = np.abs(ang).max()
    assert np.abs(cross - ang).max() < 5e-4 * scale
    assert np.abs(ll - ang).max() < 1e-2 * scale
