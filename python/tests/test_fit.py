"""sh9.fit: lighting from an image of a diffuse object (docs/fit.md)."""

import numpy as np
import pytest

import sh9

# RH2001's Grace Cathedral table.
GRACE = np.array(
    [
        [0.79, 0.44, 0.54],
        [0.39, 0.35, 0.60],
        [-0.34, -0.18, -0.27],
        [-0.29, -0.06, 0.01],
        [-0.11, -0.05, -0.12],
        [-0.26, -0.22, -0.47],
        [-0.16, -0.09, -0.15],
        [0.56, 0.21, 0.14],
        [0.21, -0.05, -0.30],
    ]
)


def test_sphere_from_render_sphere_is_fitted_back():
    # render_sphere: orthographic, the disc fills the image (circle at the
    # centre, radius size/2). Known coefficients back within 1e-6 relative
    # (float32 image rounding only).
    img = sh9.render_sphere(GRACE, size=64, albedo=0.8)[..., :3]
    r = sh9.fit(img, albedo=0.8, circle=(32.0, 32.0, 32.0))
    err = np.linalg.norm(r["coefficients"] - GRACE) / np.linalg.norm(GRACE)
    assert err < 1e-6, err
    assert r["coefficients"].shape == (9, 3)
    assert r["standard_errors"].shape == (9, 3)
    assert r["singular_vectors"].shape == (9, 9)
    assert r["condition_number"] > 1.0
    assert r["albedo_known"]


def test_normal_buffer_with_mask():
    size = 64
    img = sh9.render_sphere(GRACE, size=size, albedo=0.8)[..., :3]
    j, i = np.meshgrid(np.arange(size), np.arange(size))
    u = 2 * (j + 0.5) / size - 1
    v = 1 - 2 * (i + 0.5) / size
    zz = 1 - u * u - v * v
    inside = zz > 0.01
    normals = np.zeros((size, size, 3))
    # render_sphere's normals: the visible side faces -z.
    normals[inside] = np.stack([u, v, -np.sqrt(np.clip(zz, 0, 1))], axis=-1)[inside]
    # Unknown albedo: the lighting of a white surface, 0.8 x the truth.
    r = sh9.fit(img, normals, mask=inside)
    err = np.linalg.norm(r["coefficients"] - 0.8 * GRACE) / np.linalg.norm(0.8 * GRACE)
    assert err < 1e-5, err
    assert not r["albedo_known"]


def test_bad_input_raises_value_error():
    img = sh9.render_sphere(GRACE, size=32)[..., :3]
    with pytest.raises(ValueError, match="no usable pixels"):
        sh9.fit(img, circle=(16.0, 16.0, 15.0), mask=np.zeros((32, 32), bool))
    with pytest.raises(ValueError, match="not unit length"):
        sh9.fit(img, np.full((32, 32, 3), 0.5))
    with pytest.raises(ValueError, match="normal image is 16x16"):
        sh9.fit(img, np.zeros((16, 16, 3)))
    with pytest.raises(ValueError, match="does not lie inside"):
        sh9.fit(img, circle=(30.0, 16.0, 15.0))
    with pytest.raises(ValueError, match="albedo"):
        sh9.fit(img, circle=(16.0, 16.0, 15.0), albedo=(2.0, 1.0, 1.0))
