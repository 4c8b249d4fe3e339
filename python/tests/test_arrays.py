"""numpy inputs: which dtypes and memory layouts are read in place, which
are converted, and the ValueError every bad argument gets."""

from __future__ import annotations

import tracemalloc
import warnings

import numpy as np
import pytest

import sh9
from conftest import latlong_image


def test_float32_contiguous_is_not_copied() -> None:
    # numpy reports its allocations to tracemalloc: a converted copy of this
    # 6 MiB image shows up as a peak of 6 MiB, reading in place as nothing.
    img = latlong_image(512)
    nbytes = img.nbytes
    sh9.project(img)  # warm up (imports, caches)
    tracemalloc.start()
    try:
        sh9.project(img)
        _, peak32 = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        sh9.project(img.astype(np.float64))  # the astype itself is 2x nbytes
        _, peak64 = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # In place: only small Python objects (well under 1% of the image).
    assert peak32 < nbytes / 100, peak32
    # Positive control: float64 input costs its own 12 MiB plus the float32 copy.
    assert peak64 >= 2 * nbytes + nbytes * 0.9, peak64


def test_float64_and_float16_are_converted() -> None:
    img = latlong_image(32)
    want = sh9.project(img)
    # float32 -> float64 is exact, so the conversion back is too.
    assert np.array_equal(sh9.project(img.astype(np.float64)), want)
    # float16 is projected as its own values widened to float32.
    h = img.astype(np.float16)
    assert np.array_equal(sh9.project(h), sh9.project(h.astype(np.float32)))
    # Big-endian float32 is converted to native order, same values.
    assert np.array_equal(sh9.project(img.astype(">f4")), want)


def test_views_and_lists() -> None:
    big = latlong_image(64)
    view = big[::2, ::2]  # non-contiguous (32, 64, 3)
    assert not view.flags.c_contiguous
    assert np.array_equal(sh9.project(view), sh9.project(np.ascontiguousarray(view)))
    fortran = np.asfortranarray(big)
    assert np.array_equal(sh9.project(fortran), sh9.project(big))
    small = latlong_image(4)
    assert np.array_equal(sh9.project(small.tolist()), sh9.project(small))
    # Read-only and misaligned buffers (np.frombuffer at an odd offset).
    ro = small.copy()
    ro.flags.writeable = False
    assert np.array_equal(sh9.project(ro), sh9.project(small))
    odd = np.frombuffer(b"\0" + small.tobytes(), dtype=np.float32, offset=1, count=small.size).reshape(small.shape)
    assert not odd.flags.aligned
    assert np.array_equal(sh9.project(odd), sh9.project(small))
    n = np.frombuffer(b"\0" + np.array([0.0, 1.0, 0.0]).tobytes(), dtype=np.float64, offset=1, count=3)
    assert np.array_equal(sh9.irradiance(sh9.project(small), n), sh9.irradiance(sh9.project(small), [0.0, 1.0, 0.0]))


@pytest.mark.parametrize(
    "image,match",
    [
        (np.zeros((8, 16), np.float32), r"shape \(H, W, 3\).*got \(8, 16\)"),
        (np.zeros((8, 16, 4), np.float32), r"shape \(H, W, 3\).*got \(8, 16, 4\)"),
        (np.zeros((1, 8, 16, 3), np.float32), r"shape \(H, W, 3\)"),
        (np.zeros((0, 0, 3), np.float32), "empty"),
        (np.zeros((8, 16, 3), np.int32), "dtype int32"),
        (np.zeros((8, 16, 3), np.uint8), "dtype uint8"),
        (np.zeros((8, 16, 3), bool), "dtype bool"),
        (np.zeros((8, 16, 3), np.complex64), "dtype complex64"),
        ("not an image", "must be a numpy array, got str"),
        (object(), "must be a numpy array, got object"),
    ],
)
def test_bad_images(image: object, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        sh9.project(image)  # type: ignore[arg-type]


def test_layouts() -> None:
    square = np.ones((16, 16, 3), np.float32)
    # A square image is a Debevec angular probe unless told otherwise.
    assert not np.array_equal(sh9.project(square), sh9.project(square, layout="mirrorball"))
    assert np.array_equal(sh9.project(square), sh9.project(square, layout="angular"))
    with pytest.raises(ValueError, match="a latlong map must be twice as wide as tall"):
        sh9.project(square, layout="latlong")
    with pytest.raises(ValueError, match="unknown layout 'cube-ish'.*latlong .*angular .*ball"):
        sh9.project(square, layout="cube-ish")
    with pytest.raises(ValueError, match=r"image is 7x5, which fits no layout.*layout="):
        sh9.project(np.ones((5, 7, 3), np.float32))


def test_frames_and_exposure() -> None:
    img = latlong_image(16)
    with pytest.raises(ValueError, match="unknown frame 'z-up'.*probe or threejs"):
        sh9.project(img, frame="z-up")
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="exposure must be a positive number"):
            sh9.project(img, exposure=bad)
    # Exposure is applied to the pixels (as the CLI does): linear in them.
    # A factor of 2 is exact in float32 and float64 and commutes with every
    # rounding of the (fixed-order) sum, so the results are equal bit for bit.
    np.testing.assert_array_equal(sh9.project(img, exposure=2.0), 2 * sh9.project(img))


def test_nan_policy() -> None:
    img = latlong_image(16)
    img[2, 7, 1] = np.nan
    img[3, 1, 0] = np.inf
    keep = img.copy()
    with pytest.raises(ValueError, match=r"2 pixel\(s\) are NaN or infinite, the first at x=7 y=2; pass sanitize=True"):
        sh9.project(img)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        c = sh9.project(img, sanitize=True)
    assert any("replaced 2 NaN/Inf pixel(s) with 0" in str(w.message) for w in caught)
    # The caller's array is left as it was; the result is that of zeros there.
    assert np.array_equal(img, keep, equal_nan=True)
    fixed = img.copy()
    fixed[~np.isfinite(fixed)] = 0
    assert np.array_equal(c, sh9.project(fixed))


def test_negative_pixels_warn() -> None:
    img = latlong_image(16)
    img[4, 9, 2] = -0.5
    with pytest.warns(UserWarning, match=r"1 pixel\(s\) have negative values \(first at x=9 y=4\)"):
        c = sh9.project(img)
    clamped = img.copy()
    clamped[clamped < 0] = 0
    with pytest.warns(UserWarning, match="clamped 1 negative pixel"):
        assert np.array_equal(sh9.project(img, sanitize=True), sh9.project(clamped))
    assert not np.array_equal(c, sh9.project(clamped))


@pytest.mark.parametrize(
    "coeffs,match",
    [
        (np.zeros((9, 4)), r"coeffs must have shape \(9, 3\).*got \(9, 4\)"),
        (np.zeros(27), r"coeffs must have shape \(9, 3\).*got \(27,\)"),
        (np.full((9, 3), np.nan), "NaN or infinite"),
        (np.zeros((9, 3), bool), "dtype bool"),
    ],
)
def test_bad_coeffs(coeffs: np.ndarray, match: str) -> None:
    for f in (sh9.matrices, lambda c: sh9.irradiance(c, [0, 0, 1]), lambda c: sh9.render_sphere(c, 4)):
        with pytest.raises(ValueError, match=match):
            f(coeffs)


def test_bad_normals_and_matrices() -> None:
    c = np.zeros((9, 3))
    with pytest.raises(ValueError, match=r"normals must have shape \(\.\.\., 3\).*got \(4, 2\)"):
        sh9.irradiance(c, np.ones((4, 2)))
    with pytest.raises(ValueError, match=r"normals\[1\] = \(0, 0, 0\) has no direction"):
        sh9.irradiance(c, [[0, 0, 1], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"R must have shape \(3, 3\)"):
        sh9.rotate(c, np.eye(4))
    with pytest.raises(ValueError, match="not orthogonal"):
        sh9.rotate(c, 2 * np.eye(3))
    with pytest.raises(ValueError, match="determinant -1"):
        sh9.rotate(c, np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="unknown layout"):
        sh9.irradiance_map(c, "nope", 8)
    with pytest.raises(ValueError, match="unknown quantity"):
        sh9.irradiance_map(c, "latlong", 8, quantity="lux")
    with pytest.raises(ValueError, match="size must be at least 1"):
        sh9.irradiance_map(c, "latlong", 0)
    with pytest.raises(ValueError, match="albedo must be finite"):
        sh9.render_sphere(c, 8, albedo=-1.0)
    with pytest.raises(ValueError, match=r"albedo must be one number or three \(R, G, B\), got shape \[2\]"):
        sh9.render_sphere(c, 8, albedo=(1.0, 2.0))
    with pytest.raises(ValueError, match="albedo must be a numpy array, got str"):
        sh9.render_sphere(c, 8, albedo="white")
