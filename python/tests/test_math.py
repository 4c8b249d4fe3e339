"""The numbers, against closed forms first, then real maps.

Analytic environments (RH2001 eq. 3, 7-8; Y00 = 1/(2 sqrt(pi)),
Y1m = sqrt(3/(4 pi)) (y, z, x)):
- constant L = c: L00 = c sqrt(4 pi), everything else 0, E(n) = pi c;
- L(d) = 1 + d.a for a unit axis a: band 1 only, L1 = sqrt(4 pi / 3) along
  a, and E(n) = pi + (2 pi / 3) n.a exactly (both the nine-term sum and the
  hemispherical integral of (1 + d.a) max(n.d, 0)).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import List

import numpy as np
import pytest

import sh9
from conftest import C_LM, G21, lanes_bound

K1 = math.sqrt(3 / (4 * math.pi))
L1_UNIT = math.sqrt(4 * math.pi / 3)  # projection of d.a onto Y1 along a
A_L = np.array([math.pi] + [2 * math.pi / 3] * 3 + [math.pi / 4] * 5)


def latlong_dirs(h: int) -> np.ndarray:
    """Texel-centre directions of a 2h x h latlong in the probe frame: top row
    +y, centre column +z, right of centre toward +x."""
    theta = math.pi * (np.arange(h) + 0.5) / h
    phi = 2 * math.pi * (np.arange(2 * h) + 0.5) / (2 * h) - math.pi
    t, p = np.meshgrid(theta, phi, indexing="ij")
    return np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], axis=-1)


def linear_map(h: int, axis: int) -> np.ndarray:
    d = latlong_dirs(h)
    return np.repeat((1 + d[..., axis])[..., None], 3, axis=-1).astype(np.float32)


def fib_normals(n: int = 500) -> np.ndarray:
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z * z)
    phi = k * math.pi * (3 - math.sqrt(5))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)


@pytest.mark.parametrize("layout", ["latlong", "angular", "mirrorball", "vcross", "hcross", "faces"])
def test_constant_environment(layout: str) -> None:
    size = 48
    w, h = {"latlong": (2 * size, size), "vcross": (3 * size, 4 * size), "hcross": (4 * size, 3 * size), "faces": (size, 6 * size)}.get(layout, (size, size))
    c = np.array([0.5, 1.0, 2.0], np.float32)
    img = np.broadcast_to(c, (h, w, 3)).copy()
    coeffs = sh9.project(img, layout=layout)
    c64 = c.astype(np.float64)
    # Every layout is summed in f32 lanes (disc layouts too, since issue 12's
    # disc kernel): each value may also be off by their proven bound
    # (F = 4 pi c here).
    bound = G21 * C_LM[:, None] * (4 * math.pi * c64)[None, :]
    # The texel solid angles are exact and sum to 4 pi (to rounding), so
    # L00 = c sqrt(4 pi) to 1e-10.
    want = c64 * math.sqrt(4 * math.pi)
    assert np.all(np.abs(coeffs[0] - want) <= 1e-10 * want + bound[0])
    # Terms odd in x or y (L1-1, L11, L2-2, L2-1, L21) and L22 vanish by the
    # mirror symmetries every layout has, to rounding (1e-12 of L00).
    odd = [1, 3, 4, 5, 7, 8]
    assert np.all(np.abs(coeffs[odd]) <= 1e-12 * coeffs[0].max() + bound[odd])
    # L10 and L20 (z and 3z^2 - 1) vanish by symmetry in latlong and cube
    # layouts; a disc (angular, mirror ball) has no front/back symmetry, and
    # its texel-centre directions integrate z to O(1/n): measured 9e-4 of
    # L00 at n = 48 (3e-5 at 256).
    ztol = 2e-3 if layout in ("angular", "mirrorball") else 1e-12
    assert np.all(np.abs(coeffs[[2, 6]]) <= ztol * coeffs[0].max() + bound[[2, 6]])
    e = sh9.irradiance(coeffs, fib_normals())
    # E = sum A_l L_lm Y_lm(n) with |Y_lm| <= C_lm: the lanes move it by at
    # most sum A_l C_lm bound_lm.
    e_bound = (A_L[:, None] * C_LM[:, None] * bound).sum(axis=0)
    want_e = np.broadcast_to(math.pi * c64, e.shape)
    assert np.all(np.abs(e - want_e) <= max(ztol, 1e-12) * want_e + e_bound)


@pytest.mark.parametrize("axis,row", [(0, 3), (1, 1), (2, 2)])  # x -> L11, y -> L1-1, z -> L10
def test_linear_environment_orientation(axis: int, row: int) -> None:
    coeffs = sh9.project(linear_map(256, axis))
    # The map holds point samples at texel centres while the core integrates
    # the basis exactly over each texel: O(h^2) = 1e-5 for h = 256; 1e-4
    # leaves room. Every other coefficient is that small too.
    want = np.zeros((9, 3))
    want[0] = math.sqrt(4 * math.pi)
    want[row] = L1_UNIT
    np.testing.assert_allclose(coeffs, want, rtol=0, atol=1e-4)
    n = fib_normals()
    e = sh9.irradiance(coeffs, n)
    exact = math.pi + 2 * math.pi / 3 * n[:, axis]
    np.testing.assert_allclose(e, np.repeat(exact[:, None], 3, axis=1), rtol=0, atol=3e-4)


def test_reference_irradiance_closed_form() -> None:
    img = linear_map(128, 2)
    n = fib_normals(200)
    e = sh9.reference_irradiance(img, None, n)
    exact = math.pi + 2 * math.pi / 3 * n[:, 2]
    # Midpoint rule over 128 x 256 texels of an integrand with a kink on the
    # horizon of n: error O(1/h) ~ 1e-3 of pi; measured below 3e-4.
    np.testing.assert_allclose(e, np.repeat(exact[:, None], 3, axis=1), rtol=0, atol=2e-3)
    # Normals in three.js's frame: X = z_probe, so (1, 0, 0) there is +z here.
    e_three = sh9.reference_irradiance(img, "latlong", [[1.0, 0.0, 0.0]], frame="threejs")
    np.testing.assert_allclose(e_three[0], math.pi * 5 / 3, atol=2e-3)
    # Shapes (..., 3) in, (..., 3) out; normals are normalised.
    assert sh9.reference_irradiance(img, None, 2 * n.reshape(10, 20, 3)).shape == (10, 20, 3)


def test_reference_against_nine_coefficients(probes: List[Path]) -> None:
    # The nine-coefficient irradiance against the brute-force integral of the
    # same texels (both in the probe frame: a frame or layout mix-up between
    # the two paths gives errors of tens of percent). Grace Cathedral's small
    # bright windows are a hard case; measured on 300 normals: mean error
    # 4.0% of the mean irradiance, worst 15.4% (docs/python.md). Bounds 6%
    # and 25%.
    path = next(p for p in probes if p.name == "grace_probe.hdr")
    img = sh9.load(path)
    # A 250 x 250 box-downsample keeps the test fast (16x fewer texels; the
    # errors above are the same to 1e-4 on the full map).
    small = img.reshape(250, 4, 250, 4, 3).mean(axis=(1, 3))
    n = fib_normals(300)
    ref = sh9.reference_irradiance(small, "angular", n)
    sh = sh9.irradiance(sh9.project(small), n)
    err = np.abs(sh - ref) / ref.mean(axis=0)
    assert err.mean() < 0.06 and err.max() < 0.25, (err.mean(), err.max())


def test_matrices_are_the_quadratic_form(probes: List[Path]) -> None:
    coeffs = sh9.project_file(next(p for p in probes if p.name == "royal_esplanade_1k.hdr"))
    m = sh9.matrices(coeffs)
    assert m.shape == (3, 4, 4)
    assert np.array_equal(m, np.transpose(m, (0, 2, 1)))
    n = fib_normals()
    v = np.concatenate([n, np.ones((len(n), 1))], axis=1)
    quad = np.einsum("ni,cij,nj->nc", v, m, v)
    # Same polynomial, two evaluation orders: rounding only.
    np.testing.assert_allclose(quad, sh9.irradiance(coeffs, n), rtol=1e-12, atol=1e-12 * np.abs(quad).max())


def test_irradiance_shapes_and_normalisation() -> None:
    coeffs = sh9.project(linear_map(32, 1))
    n = fib_normals(60).reshape(3, 4, 5, 3)
    e = sh9.irradiance(coeffs, n)
    assert e.shape == (3, 4, 5, 3) and e.dtype == np.float64
    np.testing.assert_allclose(sh9.irradiance(coeffs, 7.5 * n), e, rtol=1e-14)
    assert sh9.irradiance(coeffs, [0.0, 1.0, 0.0]).shape == (3,)
    assert sh9.irradiance(coeffs, n.astype(np.float32)).dtype == np.float64


@pytest.mark.parametrize("layout", ["latlong", "angular", "vcross"])
def test_irradiance_map_is_irradiance_at_texels(layout: str) -> None:
    coeffs = sh9.project(linear_map(64, 0)) + 0.1  # all nine bands non-zero
    emap = sh9.irradiance_map(coeffs, layout, 32)
    assert emap.dtype == np.float32
    if layout == "latlong":
        assert emap.shape == (32, 64, 3)
        want = sh9.irradiance(coeffs, latlong_dirs(32))
        # float32 output: 1e-6 relative.
        np.testing.assert_allclose(emap, want, rtol=1e-6, atol=1e-6 * np.abs(want).max())
    rad = sh9.irradiance_map(coeffs, layout, 32, quantity="radiance")
    np.testing.assert_allclose(rad, emap / math.pi, rtol=1e-6, atol=1e-7)
    three = sh9.convert_frame(coeffs, "probe", "threejs")
    # The map is defined in the probe frame: coefficients given in another
    # frame are converted back first (exact, 1e-12 up to float32 output).
    np.testing.assert_allclose(sh9.irradiance_map(three, layout, 32, frame="threejs"), emap, rtol=1e-5, atol=1e-5)


def test_render_sphere() -> None:
    coeffs = sh9.project(linear_map(128, 2))  # E(n) = pi + (2 pi/3) n_z
    size = 65
    img = sh9.render_sphere(coeffs, size, albedo=(1.0, 0.5, 0.25))
    assert img.shape == (size, size, 4) and img.dtype == np.float32
    c = size // 2
    # The centre pixel faces the camera, the normal -z (sh9 render's
    # default view looks towards +z): (1 - 2/3) * albedo. Absolute 1e-4:
    # the projection of the 128-row map is off by 3.4e-5 in E / pi there
    # (as at +z, where the value is 5/3 and rtol 1e-4 held).
    np.testing.assert_allclose(img[c, c, :3], np.array([1.0, 0.5, 0.25]) / 3, rtol=0, atol=1e-4)
    assert img[c, c, 3] == 1.0
    assert np.all(img[0, 0] == 0) and np.all(img[-1, -1] == 0)
    # Every pixel: albedo * E(n) / pi with the documented normal.
    u = 2 * (np.arange(size) + 0.5) / size - 1
    uu, vv = np.meshgrid(u, -u)
    inside = uu**2 + vv**2 <= 1
    n = np.stack([uu, vv, -np.sqrt(np.clip(1 - uu**2 - vv**2, 0, 1))], axis=-1)
    want = sh9.irradiance(coeffs, n[inside]) * np.array([1.0, 0.5, 0.25]) / math.pi
    np.testing.assert_allclose(img[inside][:, :3], want, rtol=1e-6)
    assert np.all(img[~inside] == 0) and np.all(img[inside][:, 3] == 1)
    # Albedo: a number, an array, or None for the CLI's 0.8.
    grey = sh9.render_sphere(coeffs, size, albedo=0.5)
    np.testing.assert_allclose(grey[c, c, :3], 0.5 / 3, rtol=0, atol=1e-4)
    assert np.array_equal(sh9.render_sphere(coeffs, size, albedo=np.array([0.8, 0.8, 0.8])), sh9.render_sphere(coeffs, size))


def test_rotation_closed_form() -> None:
    z = sh9.project(linear_map(128, 2))
    r = sh9.rotation_matrix(yaw=90)
    # Yaw +90 takes +z to +x (right-hand rule about +y).
    np.testing.assert_allclose(r @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    rotated = sh9.rotate(z, r)
    # Rotation is exact: the result is the projection of 1 + x up to the
    # same O(h^2) texel-sampling error both maps carry (1e-4).
    np.testing.assert_allclose(rotated, sh9.project(linear_map(128, 0)), atol=1e-4)


def test_rotation_matches_rotated_latlong(probes: List[Path]) -> None:
    # Yaw by 90 degrees of a latlong is a shift by a quarter of its columns;
    # the texel footprints map onto each other, so projecting the shifted map
    # gives the rotated coefficients to rounding (1e-12 of the largest), plus
    # the f32 lanes' bound on each projection (their blocks do not move with
    # the columns): `bound` on `want`, and on `got` the rotated bound, at
    # most the 2-norm of the bounds of its band (a rotation is orthogonal
    # within each band). F = L00 / k00 for a map with no negative texel.
    path = next(p for p in probes if p.name == "royal_esplanade_1k.hdr")
    img = sh9.load(path)
    assert np.all(img >= 0)
    shifted = np.roll(img, img.shape[1] // 4, axis=1)
    want = sh9.project(shifted)
    got = sh9.rotate(sh9.project(img), sh9.rotation_matrix(yaw=90))
    bound = lanes_bound(want[0])
    rotated = np.concatenate([np.broadcast_to(np.linalg.norm(bound[b], axis=0), bound[b].shape) for b in (slice(0, 1), slice(1, 4), slice(4, 9))])
    assert np.all(np.abs(got - want) <= 1e-12 * np.abs(want).max() + bound + rotated)


def test_frames(probes: List[Path]) -> None:
    path = next(p for p in probes if p.name == "grace_probe.hdr")
    c = sh9.project_file(path)
    t = sh9.project_file(path, frame="threejs")
    np.testing.assert_allclose(sh9.convert_frame(c, "probe", "threejs"), t, atol=1e-13)
    np.testing.assert_allclose(sh9.convert_frame(t, "threejs", "probe"), c, atol=1e-13)
    # three.js X = z_probe: irradiance toward +X there is toward +z here.
    np.testing.assert_allclose(sh9.irradiance(t, [1, 0, 0]), sh9.irradiance(c, [0, 0, 1]), rtol=1e-12)
