"""numpy versions of sh9's layouts and basis, for the benchmark baselines
(bench_overhead.py, brute_numpy.py, project_numpy.py): texel-centre
directions and exact texel solid angles in sh9's probe frame (x right, y up,
+z the centre of an angular probe; crates/sh9/src/layout), and the nine
basis functions in sh9's order and constants (RH2001 eq. 3)."""

from __future__ import annotations

import math
import sys

import numpy as np


def read_pfm(path: str) -> np.ndarray:
    """A colour PFM as float32 (H, W, 3), row 0 at the top."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"PF":
            sys.exit(f"{path}: not a colour PFM")
        w, h = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = np.fromfile(f, dtype="<f4" if scale < 0 else ">f4", count=w * h * 3)
    # PFM rows run bottom to top.
    return np.ascontiguousarray(data.reshape(h, w, 3)[::-1], dtype=np.float32)


def latlong(w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    """(h*w, 3) texel-centre directions and (h*w,) exact solid angles of a
    latlong map: phi = 2 pi (u - 1/2), theta = pi v from +y, a row's band
    (2 pi / w) (cos theta_j - cos theta_j+1) split in w wedges."""
    theta0 = math.pi * np.arange(h) / h
    theta1 = math.pi * (np.arange(h) + 1) / h
    domega = (2 * math.pi / w) * (np.cos(theta0) - np.cos(theta1))
    theta = 0.5 * (theta0 + theta1)
    phi = 2 * math.pi * (np.arange(w) + 0.5) / w - math.pi
    t, p = np.meshgrid(theta, phi, indexing="ij")
    d = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], axis=-1)
    return d.reshape(-1, 3), np.repeat(domega, w)


def _corner(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.arctan2(x * y, np.sqrt(x * x + y * y + 1))


def vcross(f: int) -> tuple[np.ndarray, np.ndarray]:
    """(12 f^2, 3) directions and solid angles of a 3f x 4f vertical cross
    (zero solid angle and direction in the six empty cells): row 0 +Y, row 1
    -X +Z +X, row 2 -Y, row 3 -Z turned 180 degrees; faces in the OpenGL
    convention, texel solid angles from the corner formula."""
    c = (2 * np.arange(f) + 1) / f - 1
    e = 2 * np.arange(f + 1) / f - 1
    om = (_corner(e[None, :-1], e[:-1, None]) - _corner(e[None, :-1], e[1:, None])
          - _corner(e[None, 1:], e[:-1, None]) + _corner(e[None, 1:], e[1:, None]))
    s, t = np.meshgrid(c, c)  # s along x (columns), t along y (rows)
    one = np.ones_like(s)
    faces = {  # (cell col, cell row): direction of face coordinates (s, t)
        (1, 0): (s, one, t), (0, 1): (-one, -t, s), (1, 1): (s, -t, one),
        (2, 1): (one, -t, -s), (1, 2): (s, -one, -t),
    }
    d = np.zeros((4 * f, 3 * f, 3))
    w = np.zeros((4 * f, 3 * f))
    for (cx, cy), v in faces.items():
        d[cy * f:(cy + 1) * f, cx * f:(cx + 1) * f] = np.stack(v, axis=-1)
        w[cy * f:(cy + 1) * f, cx * f:(cx + 1) * f] = om
    back = np.stack((-s, -t, -one), axis=-1)[::-1, ::-1]
    d[3 * f:, f:2 * f] = back
    w[3 * f:, f:2 * f] = om[::-1, ::-1]
    n = np.linalg.norm(d, axis=-1, keepdims=True)
    d = np.divide(d, n, out=np.zeros_like(d), where=n > 0)
    return d.reshape(-1, 3), w.reshape(-1)


def basis9(d: np.ndarray) -> np.ndarray:
    """(N, 9): the real SH basis without the Condon-Shortley phase, sh9's
    order L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22, at directions d."""
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    k00 = 0.5 / math.sqrt(math.pi)
    k1 = math.sqrt(3 / (4 * math.pi))
    k2m = math.sqrt(15 / (4 * math.pi))
    k20 = math.sqrt(5 / (16 * math.pi))
    k22 = math.sqrt(15 / (16 * math.pi))
    return np.stack(
        [np.full_like(x, k00), k1 * y, k1 * z, k1 * x, k2m * x * y, k2m * y * z,
         k20 * (3 * z * z - 1), k2m * x * z, k22 * (x * x - y * y)],
        axis=-1,
    )


def projection_matrix(d: np.ndarray, w: np.ndarray, dtype: type) -> np.ndarray:
    """(N, 9): the basis at texel centres times the texel solid angles, so
    that the nine coefficients of a map are B.T @ img.reshape(N, 3)."""
    return (basis9(d) * w[:, None]).astype(dtype)


def numpy_basis(h: int, dtype: type) -> np.ndarray:
    """(2h*h, 9): projection_matrix of a 2h x h latlong map."""
    d, w = latlong(2 * h, h)
    return projection_matrix(d, w, dtype)
