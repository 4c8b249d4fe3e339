"""Running sh9 on a Dask cluster, for datasets one machine cannot process.

Each task runs ``sh9.project_files`` on a chunk of paths on one worker, which
uses all the cores it has (the Rust core releases the GIL; give each worker
process a single Dask thread, ``nthreads=1``, and let sh9 use the cores, or
set ``workers=`` to split them). Results come back in input order as
``sh9.FileResult`` objects, errors per file, exactly as the local call
returns them. The paths must be readable by the workers (a shared or
network file system, or object storage mounted at the same path).

Example::

    from distributed import Client
    import sh9, sh9.dask

    client = Client("tcp://scheduler:8786")   # an existing cluster
    results = sh9.dask.project_files(client, paths, chunk_size=64)

The workers need the same ``sh9`` wheel installed (``pip install sh9-*.whl``
in their environment; ``client.upload_file`` does not install extension
modules). See docs/python.md.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any, Dict, Iterable, List, Optional

from . import FileResult, PathLike, project_files as _project_files

if TYPE_CHECKING:  # pragma: no cover
    from distributed import Client

__all__ = ["project_files"]


def _chunk(paths: List[str], options: Dict[str, Any]) -> List[FileResult]:
    return _project_files(paths, **options)


def project_files(
    client: "Client",
    paths: Iterable[PathLike],
    chunk_size: int = 32,
    layout: Optional[str] = None,
    frame: str = "probe",
    exposure: float = 1.0,
    sanitize: bool = False,
    workers: Optional[int] = None,
    max_pixels: Optional[int] = None,
    **submit_kwargs: Any,
) -> List[FileResult]:
    """``sh9.project_files`` on a Dask cluster, ``chunk_size`` files per task.

    ``client``: a ``distributed.Client`` (``Client("tcp://scheduler:8786")``
    for a running cluster, ``Client(LocalCluster(...))`` for a test).
    ``layout``, ``frame``, ``exposure``, ``sanitize``, ``max_pixels``: as for
    ``sh9.project_files``; ``workers``: threads per task on the worker
    (``None``: all its cores). Extra keyword arguments go to
    ``client.map`` (``resources=``, ``priority=``...). Blocks until every
    chunk is done; returns one ``FileResult`` per path, in input order.
    """
    if chunk_size < 1:
        raise ValueError(f"chunk_size must be at least 1, got {chunk_size}")
    names = [os.fspath(p) for p in paths]
    chunks = [names[i : i + chunk_size] for i in range(0, len(names), chunk_size)]
    options: Dict[str, Any] = dict(
        layout=layout,
        frame=frame,
        exposure=exposure,
        sanitize=sanitize,
        workers=workers,
        max_pixels=max_pixels,
    )
    futures = client.map(
        _chunk, chunks, options=options, pure=False, **submit_kwargs
    )
    out: List[FileResult] = []
    parts: List[List[FileResult]] = client.gather(futures)  # type: ignore[no-untyped-call]
    for part in parts:
        out.extend(part)
    return out
