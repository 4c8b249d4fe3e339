"""sh9: nine spherical-harmonic lighting coefficients of HDR environment maps.

Ramamoorthi & Hanrahan, "An Efficient Representation for Irradiance
Environment Maps" (SIGGRAPH 2001): the irradiance a distant environment casts
on a Lambertian surface is, to within a few percent, given by nine
coefficients per colour channel. This package is the Python face of the sh9
Rust core: the same code as the ``sh9`` command line, called on numpy arrays
or files, one map or thousands (``project_files``; ``sh9.dask`` for a
cluster).

Conventions (as in ``sh9 coeffs --json``):

- coefficients are float64 arrays of shape ``(9, 3)``: rows L00, L1-1, L10,
  L11, L2-2, L2-1, L20, L21, L22 (real SH, l <= 2, no Condon-Shortley phase,
  orthonormal), columns R, G, B; raw ``L_lm = integral L(w) Y_lm(w) dw`` in
  the input's radiance unit times steradians;
- frame ``"probe"`` (default): the RH2001 / Debevec light-probe frame, x
  right, y up, +z the centre of an angular probe = the centre column of a
  latlong map; ``"threejs"``: X = z_probe, Y = y_probe, Z = x_probe;
- images are ``(H, W, 3)`` linear RGB, row 0 at the top.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Iterable, List, Optional, Sequence, Union

import numpy as np

from . import _sh9
from ._sh9 import (
    COEFF_NAMES,
    EXPORT_FORMATS,
    FRAMES,
    HAS_GPU_FEATURE,
    LAYOUTS,
    __version__,
    clamped_cosine_factors,
    convert_frame,
    export,
    fit,
    gpu_adapter,
    gpu_project,
    irradiance,
    irradiance_map,
    load,
    matrices,
    project,
    project_file,
    reference_irradiance,
    render_sphere,
    radiance,
    rotate,
    rotation_matrix,
)

__all__ = [
    "COEFF_NAMES",
    "EXPORT_FORMATS",
    "FRAMES",
    "HAS_GPU_FEATURE",
    "LAYOUTS",
    "FileResult",
    "__version__",
    "clamped_cosine_factors",
    "convert_frame",
    "export",
    "fit",
    "gpu_adapter",
    "gpu_project",
    "irradiance",
    "irradiance_map",
    "load",
    "matrices",
    "project",
    "project_file",
    "project_files",
    "radiance",
    "reference_irradiance",
    "render_sphere",
    "rotate",
    "rotation_matrix",
]

PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True)
class FileResult:
    """The outcome for one file of ``project_files``.

    Exactly one of ``coeffs`` and ``error`` is set. ``coeffs``: float64
    ``(9, 3)`` raw L_lm (radiance unit x sr) in the requested frame, the
    numbers ``sh9 coeffs --json`` prints for the file. ``error``: the one-line
    message (naming the file) and ``error_type`` the exception the single-file
    call ``project_file`` would raise (``"OSError"``, ``"FileNotFoundError"``
    or ``"ValueError"``). ``layout``, ``width``, ``height``: of the image as
    projected (``""`` and 0 on error); ``solid_angle_sum``: sum of the texel
    solid angles (4 pi for a complete map; NaN on error); ``warnings``:
    decoder and pixel notes.
    """

    path: str
    coeffs: Optional[np.ndarray]
    error: Optional[str] = None
    error_type: Optional[str] = None
    layout: str = ""
    width: int = 0
    height: int = 0
    solid_angle_sum: float = float("nan")
    warnings: List[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when the file was projected."""
        return self.error is None

    def raise_for_error(self) -> np.ndarray:
        """The coefficients, or the exception ``project_file`` would raise."""
        if self.error is None:
            assert self.coeffs is not None
            return self.coeffs
        exc = {"ValueError": ValueError, "FileNotFoundError": FileNotFoundError}.get(
            self.error_type or "", OSError
        )
        raise exc(self.error)


def project_files(
    paths: Iterable[PathLike],
    layout: Optional[str] = None,
    frame: str = "probe",
    exposure: float = 1.0,
    sanitize: bool = False,
    workers: Optional[int] = None,
    progress: bool = False,
    max_pixels: Optional[int] = None,
) -> List[FileResult]:
    """Projects many environment-map files in parallel, on all cores.

    ``paths``: image files (Radiance .hdr, OpenEXR, PFM, PNG, JPEG) or
    directories of six cube faces, as for ``project_file``; ``layout``,
    ``frame``, ``exposure``, ``sanitize`` apply to every file (``layout=None``
    detects each file's layout). ``workers``: number of threads (``None``:
    one per core). ``progress``: print a progress line to ``sys.stderr``.
    ``max_pixels``: refuse images with more pixels than this before decoding
    them (``None``: 16384 x 8192, the CLI's ``--max-pixels`` default); a file
    above it gets an ``error``, the others go on.

    The files are read and projected by the Rust core with the GIL released.
    Returns one ``FileResult`` per path, in input order; a file that fails
    (missing, corrupt, NaN pixels, a size that fits no layout) gets an
    ``error`` and does not stop the others. Ctrl-C cancels the files not yet
    started and raises ``KeyboardInterrupt``. The CLI twin is
    ``sh9 coeffs --jsonl DIR``.
    """
    names = [os.fspath(p) for p in paths]
    rows = _sh9._project_files(
        names,
        layout=layout,
        frame=frame,
        exposure=exposure,
        sanitize=sanitize,
        workers=workers,
        progress=progress,
        max_pixels=max_pixels,
    )
    return [_result(name, row) for name, row in zip(names, rows)]


def _result(path: str, row: Sequence[object]) -> FileResult:
    coeffs, sas, layout, width, height, warnings, error, error_type = row
    return FileResult(
        path=path,
        coeffs=coeffs,  # type: ignore[arg-type]
        error=error,  # type: ignore[arg-type]
        error_type=error_type,  # type: ignore[arg-type]
        layout=layout,  # type: ignore[arg-type]
        width=width,  # type: ignore[arg-type]
        height=height,  # type: ignore[arg-type]
        solid_angle_sum=sas,  # type: ignore[arg-type]
        warnings=list(warnings),  # type: ignore[call-overload]
    )
