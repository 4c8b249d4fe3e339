"""Beyond one machine: the probes through a Dask cluster give the local
results. The cluster is a LocalCluster of two worker processes on loopback,
so tasks, paths and results really are pickled and shipped, as on a real
cluster (docs/python.md shows Client("tcp://scheduler:8786"))."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator, List

import numpy as np
import pytest

import sh9
import sh9.dask

from distributed import Client, LocalCluster



@pytest.fixture(scope="module")
def client() -> Iterator[Client]:
    cluster = LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    )
    c = Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


def test_map_project_file(client: Client, probes: List[Path]) -> None:
    def where(path: str) -> tuple:
        # Defined here so that cloudpickle ships it by value; get_worker
        # raises outside a worker.
        from distributed import get_worker

        return sh9.project_file(path), get_worker().address

    client.wait_for_workers(2)
    paths = [str(p) for p in probes]
    futures = client.map(where, paths, pure=False)
    remote = client.gather(futures)
    # Every task ran on a worker (get_worker raises outside one), and the
    # tasks spread over both workers of the cluster.
    workers = set(client.scheduler_info()["workers"])
    assert len(workers) == 2
    ran_on = {w for _, w in remote}
    assert ran_on == workers, (ran_on, workers)
    # Bit-identical to the local projection (as in test_parity.py).
    for p, (c, _) in zip(paths, remote):
        assert c.shape == (9, 3)
        np.testing.assert_array_equal(c, sh9.project_file(p), err_msg=p)


def test_chunked_helper_keeps_order_and_errors(client: Client, probes: List[Path], tmp_path: Path) -> None:
    bad = tmp_path / "missing.hdr"
    paths = [str(p) for p in probes[:5]] + [str(bad)] + [str(p) for p in probes[5:9]]
    remote = sh9.dask.project_files(client, paths, chunk_size=3)
    local = sh9.project_files(paths)
    assert [r.path for r in remote] == paths
    for r, l in zip(remote, local):
        assert r.ok == l.ok and r.error == l.error and r.layout == l.layout
        if r.ok:
            np.testing.assert_array_equal(r.coeffs, l.coeffs)
    assert remote[5].error_type == "FileNotFoundError"
    with pytest.raises(ValueError, match="chunk_size"):
        sh9.dask.project_files(client, paths, chunk_size=0)
