"""Any number of bands (issue #17): ``sh9.project(img, layout, bands=N)``
against an independent numpy/SciPy projection with the same convention, and
the matching irradiance, radiance and rotation functions.

The reference here shares no code with sh9: the real spherical harmonics
come from ``scipy.special.lpmv`` (which includes the Condon-Shortley phase
``(-1)^m``, removed here) with ``K_lm = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!)``,
times sqrt 2 for m != 0; ``m > 0`` with cos(m phi), ``m < 0`` with
sin(|m| phi), z the polar axis, index ``l (l+1) + m``.
- latlong: sh9 integrates the basis exactly over each texel, so the
  reference integrates it over each texel by a 5 x 5 Gauss-Legendre rule in
  (theta, phi) with the sin(theta) Jacobian (error ~ (pi/H)^10: negligible);
- cross: sh9 takes the basis at the texel centre times the texel's exact
  solid angle (four-corner arctan formula), and so does the reference, with
  the HDR Shop vertical-cross face orientations of the README written out
  independently below.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import gammaln, lpmv

import sh9
from conftest import PROBES, lanes_bound


def real_sh(bands: int, d: np.ndarray) -> np.ndarray:
    """(..., bands^2) real SH values at unit directions d (..., 3)."""
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    theta = np.arccos(np.clip(z, -1, 1))
    phi = np.arctan2(y, x)
    out = np.zeros(d.shape[:-1] + (bands * bands,))
    for l in range(bands):
        for m in range(l + 1):
            k = math.sqrt((2 * l + 1) / (4 * math.pi) * math.exp(gammaln(l - m + 1) - gammaln(l + m + 1)))
            p = (-1) ** m * lpmv(m, l, np.cos(theta))  # drop the Condon-Shortley phase
            if m == 0:
                out[..., l * (l + 1)] = k * p
            else:
                out[..., l * (l + 1) + m] = math.sqrt(2) * k * p * np.cos(m * phi)
                out[..., l * (l + 1) - m] = math.sqrt(2) * k * p * np.sin(m * phi)
    return out


def latlong_reference(img: np.ndarray, bands: int) -> np.ndarray:
    h, w, _ = img.shape
    g, gw = np.polynomial.legendre.leggauss(5)
    out = np.zeros((bands * bands, 3))
    dphi = 2 * math.pi / w
    for row in range(h):
        t0, t1 = math.pi * row / h, math.pi * (row + 1) / h
        t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * g  # (5,)
        col0 = 2 * math.pi * (np.arange(w) / w - 0.5)
        p = col0[:, None] + 0.5 * dphi * (1 + g[None, :])  # (w, 5)
        tt, pp = np.broadcast_arrays(t[None, :, None], p[:, None, :])  # (w, 5, 5)
        wgt = (0.5 * (t1 - t0) * gw)[None, :, None] * (0.5 * dphi * gw)[None, None, :] * np.sin(tt)
        # The latlong convention: theta from +y, phi from +z toward +x.
        d = np.stack([np.sin(tt) * np.sin(pp), np.cos(tt), np.sin(tt) * np.cos(pp)], axis=-1)
        ys = real_sh(bands, d)  # (w, 5, 5, n)
        integ = np.einsum("wabn,wab->wn", ys, wgt)  # per texel
        out += integ.T @ img[row].astype(np.float64)
    return out


def face_dir(face: str, s: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Direction of face coordinates (s right, t down, both in [-1, 1]) of the
    vertical cross's faces as seen in the image (README: row 0 +y; row 1
    -x +z +x; row 2 -y; row 3 -z stored upside down)."""
    one = np.ones_like(s)
    return {
        "+z": np.stack([s, -t, one], -1),
        "+x": np.stack([one, -t, -s], -1),
        "-x": np.stack([-one, -t, s], -1),
        "+y": np.stack([s, one, t], -1),
        "-y": np.stack([s, -one, -t], -1),
        "-z": np.stack([s, t, -one], -1),
    }[face]


def cube_solid_angle(s0, s1, t0, t1):
    f = lambda a, b: np.arctan2(a * b, np.sqrt(a * a + b * b + 1))
    return f(s1, t1) - f(s0, t1) - f(s1, t0) + f(s0, t0)


def vcross_reference(img: np.ndarray, bands: int) -> np.ndarray:
    h, w, _ = img.shape
    n = w // 3
    cells = {(0, 1): "+y", (1, 0): "-x", (1, 1): "+z", (1, 2): "+x", (2, 1): "-y", (3, 1): "-z"}
    edges = -1 + 2 * np.arange(n + 1) / n
    c = 0.5 * (edges[:-1] + edges[1:])
    s, t = np.meshgrid(c, c, indexing="xy")  # s along columns, t along rows
    s0, t0 = np.meshgrid(edges[:-1], edges[:-1], indexing="xy")
    s1, t1 = np.meshgrid(edges[1:], edges[1:], indexing="xy")
    omega = np.abs(cube_solid_angle(s0, s1, t0, t1))
    out = np.zeros((bands * bands, 3))
    for (r, col), face in cells.items():
        d = face_dir(face, s, t)
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        ys = real_sh(bands, d).reshape(-1, bands * bands)
        px = img[r * n : (r + 1) * n, col * n : (col + 1) * n].reshape(-1, 3).astype(np.float64)
        out += ys.T @ (px * omega.reshape(-1, 1))
    return out


def box_down(img: np.ndarray, k: int) -> np.ndarray:
    h, w, _ = img.shape
    return img.reshape(h // k, k, w // k, k, 3).mean(axis=(1, 3)).astype(np.float32)


def rel_max(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())



def check_against_reference(img: np.ndarray, got: np.ndarray, want: np.ndarray) -> None:
    """Bands l >= 3 (f64 sums) to 1e-8 of the largest coefficient (the
    issue's bound), l <= 2 (the f32-lane nine) to their bound plus that."""
    assert np.all(img >= 0)
    scale = np.abs(want).max()
    bound = lanes_bound(want[0])
    assert np.all(np.abs(got[:9] - want[:9]) <= 1e-8 * scale + bound)
    assert rel_max(got[9:], want[9:]) * np.abs(want[9:]).max() / scale < 1e-8


def test_five_bands_latlong_equal_scipy() -> None:
    # The Grace Cathedral latlong, box-filtered to 128 x 64 to keep the
    # reference quick. 1e-8 relative to the largest coefficient (the issue's
    # bound; both integrate each texel exactly, to rounding: measured 9.7e-16).
    img = box_down(sh9.load(PROBES / "latlong" / "grace_latlong_512x256.hdr"), 4)
    got = sh9.project(img, "latlong", bands=5)
    assert got.shape == (25, 3)
    check_against_reference(img, got, latlong_reference(img, 5))


def test_five_bands_cross_equal_scipy() -> None:
    img = sh9.load(PROBES / "cross" / "grace_cross.hdr")
    h, w, _ = img.shape
    k = max(1, (w // 3) // 64)  # face edge ~64 texels
    img = box_down(img[: (h // (4 * k)) * 4 * k, : (w // (3 * k)) * 3 * k], k)
    got = sh9.project(img, "vcross", bands=5)
    # The bound; the same texel-centre rule in both: measured 4.4e-15
    # (all f64; l <= 2 now come from the f32 lanes, within their bound).
    check_against_reference(img, got, vcross_reference(img, 5))


def test_first_nine_of_any_bands_are_the_nine() -> None:
    img = box_down(sh9.load(PROBES / "latlong" / "grace_latlong_512x256.hdr"), 4)
    nine = sh9.project(img, "latlong")
    for n in (1, 2, 4, 9):
        c = sh9.project(img, "latlong", bands=n)
        assert c.shape == (n * n, 3)
        k = min(9, n * n)
        assert np.array_equal(c[:k], nine[:k])


def test_irradiance_radiance_and_rotation_of_any_order() -> None:
    img = box_down(sh9.load(PROBES / "latlong" / "grace_latlong_512x256.hdr"), 4)
    c = sh9.project(img, "latlong", bands=6)
    rng = np.random.default_rng(1)
    n = rng.normal(size=(40, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    a = sh9.clamped_cosine_factors(6)
    assert a[3] == 0 and a[5] == 0
    assert abs(a[4] + math.pi / 24) < 1e-15
    band = np.repeat(np.arange(6), 2 * np.arange(6) + 1)
    ys = real_sh(6, n)
    # Against the SciPy basis: 1e-12 of the largest value (rounding).
    e = sh9.irradiance(c, n)
    want = ys @ (c * a[band][:, None])
    assert rel_max(e, want) < 1e-12
    r = sh9.radiance(c, n)
    assert rel_max(r, ys @ c) < 1e-12
    # Rotation: the rotated coefficients reconstruct L(R^T d) (1e-12).
    rot = sh9.rotation_matrix(30, -50, 80)
    cr = sh9.rotate(c, rot)
    assert cr.shape == (36, 3)
    assert rel_max(sh9.radiance(cr, n), sh9.radiance(c, n @ rot)) < 1e-12


def latlong_dirs(h: int) -> np.ndarray:
    """(h, 2h, 3) texel-centre directions of a latlong map (README,
    Conventions: phi = 2 pi (u - 1/2), theta = pi v from +y)."""
    w = 2 * h
    phi = 2 * math.pi * ((np.arange(w) + 0.5) / w - 0.5)
    theta = math.pi * (np.arange(h) + 0.5) / h
    t, p = np.meshgrid(theta, phi, indexing="ij")
    return np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], axis=-1)


def test_irradiance_map_of_any_order_and_the_reconstruction() -> None:
    # irradiance_map of (N*N, 3) coefficients against the SciPy basis at
    # the texel directions: E = sum A_l L_lm Y_lm, E/pi, and the
    # reconstruction sum L_lm Y_lm. The map is float32 (rounding 6e-8 of
    # each value): 1e-6 of the peak; measured 3.0e-8 and 4.5e-8.
    img = box_down(sh9.load(PROBES / "latlong" / "grace_latlong_512x256.hdr"), 4)
    c = sh9.project(img, "latlong", bands=6)
    a = sh9.clamped_cosine_factors(6)
    band = np.repeat(np.arange(6), 2 * np.arange(6) + 1)
    ys = real_sh(6, latlong_dirs(8))
    want = {
        "irradiance": ys @ (c * a[band][:, None]),
        "radiance": ys @ (c * a[band][:, None]) / math.pi,
        "reconstruction": ys @ c,
    }
    for q, w in want.items():
        got = sh9.irradiance_map(c, "latlong", 8, quantity=q)
        assert got.shape == (8, 16, 3) and got.dtype == np.float32
        assert rel_max(got.astype(np.float64), w) < 1e-6, q
    # Nine coefficients: the reconstruction is sum L_lm Y_lm too (1e-6).
    nine = c[:9]
    got = sh9.irradiance_map(nine, "latlong", 8, quantity="reconstruction")
    assert rel_max(got.astype(np.float64), real_sh(3, latlong_dirs(8)) @ nine) < 1e-6


def test_bad_bands() -> None:
    img = np.zeros((8, 16, 3), np.float32)
    for b in (0, 33):
        with pytest.raises(ValueError, match="bands"):
            sh9.project(img, "latlong", bands=b)
    with pytest.raises(ValueError, match="not a whole number of bands|shape"):
        sh9.radiance(np.zeros((10, 3)), [0, 0, 1])
