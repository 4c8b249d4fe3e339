"""sh9.gpu_project: the GPU projector (sh9-render's project.wgsl, wgpu)
against sh9.project (the f64 core) within 1e-5 relative L2 (issue #13).

Tolerance: the GPU sums in f32 (unit roundoff 6e-8) through a pairwise tree
of depth ~log2(texels) ~ 20 with tables rounded once from f64: a few 1e-7
expected, so 1e-5 leaves a margin of ~30 and still catches a wrong weight,
texel or face (errors of 1e-3 and more).

Skipped, with the reason printed, only where this build has no GPU support
(the Python crate's `gpu` feature off) or no adapter exists; with
SH9_REQUIRE_GPU=1 (scripts/test.sh sets it) both fail instead.
"""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import sh9

from conftest import PROBES, latlong_image

TOL = 1e-5
REQUIRE = os.environ.get("SH9_REQUIRE_GPU") == "1"


def rel_l2(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


@pytest.fixture(scope="module")
def adapter() -> str:
    if not sh9.HAS_GPU_FEATURE:
        reason = "SKIPPED: this sh9 build has no GPU support (python crate feature `gpu` off)"
        if REQUIRE:
            pytest.fail(f"SH9_REQUIRE_GPU=1 but {reason}")
        print(reason)
        pytest.skip(reason)
    name = sh9.gpu_adapter()
    if name is None:
        reason = "SKIPPED (no GPU adapter)"
        if REQUIRE:
            pytest.fail("SH9_REQUIRE_GPU=1 but no GPU adapter can be opened")
        print(reason)
        pytest.skip(reason)
    print(f"adapter: {name}")
    return name


def test_random_latlong_matches_project(adapter: str) -> None:
    img = latlong_image(64, seed=3)
    want = sh9.project(img, "latlong")
    got = sh9.gpu_project(img, "latlong")
    assert got.shape == (9, 3) and got.dtype == np.float64
    e = rel_l2(got, want)
    assert e < TOL, f"{adapter}: relative L2 {e:.3e}"


@pytest.mark.parametrize("rel", ["latlong/grace_latlong_512x256.hdr", "cross/stpeters_cross.hdr"])
def test_real_probes_match_project(adapter: str, rel: str) -> None:
    img = sh9.load(PROBES / rel)
    want = sh9.project(img)
    got = sh9.gpu_project(img)
    e = rel_l2(got, want)
    assert e < TOL, f"{rel} on {adapter}: relative L2 {e:.3e}"


def test_frame_exposure_sanitize_as_project(adapter: str) -> None:
    # frame, exposure and sanitize are handled as by project: only the
    # projection itself moves to the GPU.
    img = latlong_image(32, seed=5)
    img[3, 7] = np.nan
    kw = dict(frame="threejs", exposure=2.5, sanitize=True)
    with pytest.warns(UserWarning):
        want = sh9.project(img, "latlong", **kw)
    with pytest.warns(UserWarning):
        got = sh9.gpu_project(img, "latlong", **kw)
    assert rel_l2(got, want) < TOL


def test_half_float_texture_is_the_projection_of_the_rounded_map(adapter: str) -> None:
    img = latlong_image(32, seed=7)
    want = sh9.project(img.astype(np.float16).astype(np.float32), "latlong")
    got = sh9.gpu_project(img, "latlong", texture="rgba16float")
    assert rel_l2(got, want) < TOL


def test_unsupported_layout_and_bad_texture_raise_value_error(adapter: str) -> None:
    img = np.ones((16, 16, 3), np.float32)
    with pytest.raises(ValueError, match="latlong and cube"):
        sh9.gpu_project(img, "angular")
    with pytest.raises(ValueError, match="rgba32float"):
        sh9.gpu_project(latlong_image(8), "latlong", texture="rgb8")


NO_ADAPTER = """
import numpy as np, sh9
img = np.ones((8, 16, 3), np.float32)
assert sh9.gpu_adapter() is None, sh9.gpu_adapter()
try:
    sh9.gpu_project(img, "latlong")
except RuntimeError as e:
    print(e)
else:
    raise SystemExit("gpu_project returned without an adapter")
"""


def test_without_an_adapter_or_gpu_support_the_error_says_which() -> None:
    # Runs in every build (no adapter fixture): in a child process the
    # Vulkan loader sees no driver (VK_ICD_FILENAMES) and wgpu is held to
    # Vulkan (WGPU_BACKEND), so even Mesa lavapipe is hidden. With the gpu
    # feature the RuntimeError says no adapter could be opened; without it,
    # that this build has no GPU support.
    env = dict(os.environ, VK_ICD_FILENAMES="/nonexistent/sh9-no-driver.json", WGPU_BACKEND="vulkan")
    r = subprocess.run([sys.executable, "-c", NO_ADAPTER], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    want = "no GPU adapter could be opened" if sh9.HAS_GPU_FEATURE else "no GPU support"
    assert want in r.stdout, r.stdout
