"""`project_files`: order, per-file errors, threads, progress."""

from __future__ import annotations

from pathlib import Path
from typing import List

import numpy as np
import pytest

import sh9

# Equality, as in test_parity.py: a batch and a single call run the same core
# projection, which is bit-identical on any thread count.
def close(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.array_equal(a, b))


def test_bad_files_in_the_middle(probes: List[Path], bad_files: dict) -> None:
    good = probes[:6]
    paths = [good[0], good[1], bad_files["missing"], good[2], bad_files["corrupt"], good[3],
             bad_files["nan"], bad_files["odd"], good[4], bad_files["text"], good[5]]
    results = sh9.project_files(paths, workers=2)
    assert [r.path for r in results] == [str(p) for p in paths]
    by = {r.path: r for r in results}
    for p in good:
        r = by[str(p)]
        assert r.ok and r.error is None and r.error_type is None
        assert close(r.coeffs, sh9.project_file(p))
        assert r.width > 0 and r.height > 0 and r.layout in sh9.LAYOUTS
    expect = {
        "missing": ("FileNotFoundError", "does_not_exist.hdr: no such file"),
        "corrupt": ("OSError", "corrupt.hdr: "),
        "nan": ("ValueError", "1 pixel(s) are NaN or infinite, the first at x=5 y=3"),
        "odd": ("ValueError", "image is 7x5, which fits no layout"),
        "text": ("OSError", "notes.hdr: "),
    }
    for key, (etype, text) in expect.items():
        r = by[str(bad_files[key])]
        assert not r.ok and r.coeffs is None, key
        assert r.error_type == etype, (key, r.error)
        assert text in r.error, (key, r.error)
        assert "\n" not in r.error
        # The single call raises exactly what the batch reports.
        exc = {"ValueError": ValueError, "FileNotFoundError": FileNotFoundError, "OSError": OSError}[etype]
        with pytest.raises(exc) as info:
            sh9.project_file(bad_files[key])
        assert str(info.value) == r.error
        with pytest.raises(exc):
            r.raise_for_error()


def test_sanitize_in_a_batch(bad_files: dict) -> None:
    [r] = sh9.project_files([bad_files["nan"]], sanitize=True)
    assert r.ok and any("replaced 1 NaN/Inf" in w for w in r.warnings)


def test_workers_and_options(probes: List[Path]) -> None:
    paths = probes[:8]
    one = sh9.project_files(paths, workers=1)
    two = sh9.project_files(paths, workers=2, frame="threejs", exposure=2.0)
    for a, b, p in zip(one, two, paths):
        assert close(a.coeffs, sh9.project_file(p))
        assert close(b.coeffs, sh9.project_file(p, frame="threejs", exposure=2.0))
    with pytest.raises(ValueError, match="workers must be at least 1"):
        sh9.project_files(paths, workers=0)
    with pytest.raises(ValueError, match="unknown frame"):
        sh9.project_files(paths, frame="nope")
    assert sh9.project_files([]) == []


def test_progress_goes_to_stderr(probes: List[Path], capsys: pytest.CaptureFixture[str]) -> None:
    sh9.project_files(probes[:3], progress=True)
    out, err = capsys.readouterr()
    assert out == ""
    assert "sh9: projected 3/3 files" in err and err.endswith("\n")
    sh9.project_files(probes[:3])
    assert capsys.readouterr().err == ""


def test_paths_may_be_pathlike_or_str(probes: List[Path]) -> None:
    a = sh9.project_files([probes[0], str(probes[0])])
    assert a[0].path == a[1].path == str(probes[0])


LONG_BATCH = """
import signal
# A SIGINT ignored by whoever started the tests (a background job inherits
# SIG_IGN, and Python then installs no handler) must not hide the cancel.
signal.signal(signal.SIGINT, signal.default_int_handler)
import sh9
paths = {files!r} * 200
print('start', flush=True)
sh9.project_files(paths, workers=1)
print('finished', flush=True)
"""

LONG_REFERENCE = """
import signal
# A SIGINT ignored by whoever started the tests (a background job inherits
# SIG_IGN, and Python then installs no handler) must not hide the cancel.
signal.signal(signal.SIGINT, signal.default_int_handler)
import numpy as np, sh9
img = np.ones((1024, 2048, 3), np.float32)
normals = np.tile([0.0, 0.0, 1.0], (200000, 1))  # 4e11 texel-normal pairs
print('start', flush=True)
sh9.reference_irradiance(img, None, normals)
print('finished', flush=True)
"""


@pytest.mark.parametrize("what", ["batch", "reference"])
def test_ctrl_c_cancels(probes: List[Path], tmp_path: Path, what: str) -> None:
    # Long work in a child process; SIGINT once it has started. The call
    # must end with KeyboardInterrupt well before the work could finish.
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "long.py"
    files = [str(p) for p in probes if p.is_file()]
    script.write_text(LONG_BATCH.format(files=files) if what == "batch" else LONG_REFERENCE)
    child = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout is not None
    assert child.stdout.readline().strip() == "start"
    time.sleep(0.5)
    t = time.perf_counter()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    waited = time.perf_counter() - t
    assert "finished" not in out
    assert "KeyboardInterrupt" in err, err
    # The work takes tens of seconds (3600 files on one thread) to minutes
    # (the brute-force sum); cancelling waits only for the pieces in
    # progress (a file, 16 normals per worker): well under 10 s.
    assert waited < 10, waited


def test_max_pixels_refuses_the_file_above_it_and_keeps_the_others(probes: List[Path]) -> None:
    # Regression (issue 10): project_files had no max_pixels. The 512x256
    # probe (131072 pixels) is above a limit of 100000 and at a limit of
    # exactly its size.
    small = [p for p in probes if "512x256" in p.name]
    assert small, "the 512x256 latlong probe is in the shared probes"
    results = sh9.project_files([small[0]], max_pixels=100_000)
    assert results[0].coeffs is None
    assert results[0].error is not None and "max_pixels=" in results[0].error
    ok = sh9.project_files([small[0]], max_pixels=512 * 256)
    assert ok[0].error is None and ok[0].coeffs is not None
