"""Shared fixtures: the real probes in ../shared/probes and the sh9 CLI.

The CLI is the binary named by $SH9_CLI (scripts/test.d/20-python.sh builds
it with cargo and sets it). Tests that need it fail, not skip, without it.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import List

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
PROBES = (REPO / ".." / "shared" / "probes").resolve()

# The f32-lane projection of latlong and cube maps (README, "Precision of the
# sums"): each coefficient is within G21 * C_LM * F of the exact sum, with
# F = sum |L| dOmega per channel, G21 = g(21) = 21 u / (1 - 21 u) for f32's
# u = 2^-24, and C_LM = k00, k1 (x3), k2m, k2m, 4 k20, k2m, 2 k22.
G21 = 21 * 2.0**-24 / (1 - 21 * 2.0**-24)
K00 = 0.5 / math.sqrt(math.pi)
_K1, _K2M = math.sqrt(3 / (4 * math.pi)), math.sqrt(15 / (4 * math.pi))
C_LM = np.array([K00, _K1, _K1, _K1, _K2M, _K2M, 4 * math.sqrt(5 / (16 * math.pi)), _K2M, 2 * math.sqrt(15 / (16 * math.pi))])


def lanes_bound(l00: np.ndarray) -> np.ndarray:
    """The (9, 3) bound for a map with no negative texel, whose F is
    L00 / k00 exactly (`l00`: the exact L00 per channel)."""
    return G21 * C_LM[:, None] * (np.asarray(l00) / K00)[None, :]


def probe_inputs() -> List[Path]:
    """Every probe file, and the cube-face directory as one input."""
    files = sorted(PROBES.rglob("*.hdr"))
    return files + [PROBES / "cube" / "pisa"]


@pytest.fixture(scope="session")
def probes() -> List[Path]:
    inputs = probe_inputs()
    # 18 .hdr files in MANIFEST.md plus the faces directory.
    assert len(inputs) >= 19, f"expected the probes of {PROBES}, found {len(inputs)}"
    return inputs


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("SH9_CLI", "")
    if not path or not os.access(path, os.X_OK):
        pytest.fail(
            "SH9_CLI must name the sh9 binary (scripts/test.d/20-python.sh builds it "
            f"with `cargo build -p sh9-cli`); got {path!r}"
        )
    return path


def write_pfm(path: Path, image: np.ndarray) -> Path:
    """A colour PFM (little endian; rows stored bottom to top)."""
    h, w, _ = image.shape
    data = np.ascontiguousarray(image[::-1], dtype="<f4").tobytes()
    path.write_bytes(b"PF\n%d %d\n-1.0\n" % (w, h) + data)
    return path


def latlong_image(h: int = 32, seed: int = 0) -> np.ndarray:
    """A small positive latlong test image (2:1)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(0.1, 2.0, size=(h, 2 * h, 3)).astype(np.float32)


@pytest.fixture()
def bad_files(tmp_path: Path) -> dict:
    """One file per failure mode the batch and single calls must report."""
    corrupt = tmp_path / "corrupt.hdr"
    corrupt.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n" + b"\x02\x02")
    nan_img = latlong_image(8)
    nan_img[3, 5, 1] = np.nan
    odd = np.ones((5, 7, 3), np.float32)
    return {
        "missing": tmp_path / "does_not_exist.hdr",
        "corrupt": corrupt,
        "nan": write_pfm(tmp_path / "nan.pfm", nan_img),
        "odd": write_pfm(tmp_path / "odd.pfm", odd),
        "text": _text(tmp_path / "notes.hdr"),
    }


def _text(path: Path) -> Path:
    path.write_text("not an image\n")
    return path


