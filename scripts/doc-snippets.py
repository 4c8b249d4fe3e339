#!/usr/bin/env python3
"""Runs the shell and Python code blocks of the README and docs as written,
so that they cannot rot (issue 16, item 8).

    python3 scripts/doc-snippets.py SH9_BINARY PYTHON

Every ```sh / ```bash block of README.md, docs/*.md, BENCHMARKS.md and
RESULTS.md runs with `bash -euo pipefail` in one scratch folder per
document, in order (a block may use what an earlier block of the same
document wrote), beside the files the examples name (FIXTURES: small maps
made from the shared probes with `sh9 irradiance`, so that the exact-sum
examples take seconds in a debug build; the shared meshes) and with `sh9`
on PATH. Every ```python block of docs/*.md, BENCHMARKS.md and RESULTS.md
runs the same way with PYTHON (a venv holding the bindings: .venv, made by
scripts/setup.d/20-python.sh); README.md's and python/README.md's Python
blocks run in scripts/test.d/25-wheel.sh against the wheel.

A block that is a file the text runs (a script shown in full, then used by
name in another block) is marked on the line right before its fence:

    <!-- doc-test: file NAME -->

and is written to NAME in the document's folder before any block of that
document runs (a Python file is also byte-compiled, so a syntax error fails
even where nothing runs it). Blocks that cannot run here are marked:

    <!-- doc-test: skip REASON -->

(for example the quick start itself, installs, hour-long benchmarks). A
skipped block is still checked as far as it can be: each `sh9 SUB` it runs
must be a subcommand (`sh9 SUB --help` exits 0), each `bash FILE` /
`python3 FILE` must name an existing file. `sh9 view` serves until
interrupted: it runs under a 5-second timeout and a timeout counts as
success (it started and served), any other failure fails.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.normpath(os.path.join(REPO, "..", "shared"))
DOCS = ["README.md", "BENCHMARKS.md", "RESULTS.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(REPO, "docs")) if f.endswith(".md")
)
FENCE = re.compile(r"^(<!-- doc-test: (?P<mark>[^>]*?) -->\n)?```(?P<lang>[a-z]*)\n(?P<body>.*?)^```", re.S | re.M)

# name in the examples -> (shared probe, output layout, size) for
# `sh9 irradiance` (a smooth but real map of the named layout), or a file
# to copy.
FIXTURES = {
    "grace_probe.hdr": ("probes/angular/grace_probe.hdr", "angular", 48),
    "probe.hdr": ("probes/angular/grace_probe.hdr", "angular", 48),
    "stpeters_cross.hdr": ("probes/cross/stpeters_cross.hdr", "vcross", 12),
    "rnl_cross.hdr": ("probes/cross/rnl_cross.hdr", "vcross", 12),
    "sky.hdr": ("probes/latlong/grace_latlong_512x256.hdr", "latlong", 24),
    "sky.exr": ("probes/latlong/grace_latlong_512x256.hdr", "latlong", 24),
    "dataset/a.hdr": ("probes/latlong/grace_latlong_512x256.hdr", "latlong", 16),
    "dataset/b.hdr": ("probes/cross/stpeters_cross.hdr", "vcross", 8),
    "royal_esplanade_1k.hdr": ("probes/polyhaven/royal_esplanade_1k.hdr", "latlong", 24),
    "hdris/outdoor/venice.hdr": ("probes/polyhaven/venice_sunset_1k.hdr", "latlong", 16),
    "hdris/studio.hdr": ("probes/polyhaven/studio_small_03_1k.hdr", "latlong", 16),
    "model.glb": "meshes/gltf/BoxTextured.glb",
    "m.glb": "meshes/gltf/BoxTextured.glb",
}


def make_fixtures(sh9, work):
    for name, src in FIXTURES.items():
        dst = os.path.join(work, name)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if isinstance(src, str):
            shutil.copy(os.path.join(SHARED, src), dst)
            continue
        probe, layout, size = src
        subprocess.run(
            [sh9, "irradiance", os.path.join(SHARED, probe), "-o", dst, "--out-layout", layout,
             "--size", str(size), "--quantity", "radiance"],
            check=True, stdout=subprocess.DEVNULL,
        )
    # The binary where the docs say it is after a build.
    for d in ("target/release", "target/debug"):
        os.makedirs(os.path.join(work, d), exist_ok=True)
        os.symlink(os.path.join(os.path.dirname(work), "bin", "sh9"), os.path.join(work, d, "sh9"))
    # A picture of a diffuse ball for `sh9 fit --sphere ball.exr`.
    subprocess.run(
        [sh9, "render", "--env", os.path.join(work, "grace_probe.hdr"), "--shape", "sphere",
         "--background", "#000000", "--size", "96x96", "-o", os.path.join(work, "ball.exr")],
        check=True, stderr=subprocess.DEVNULL,
    )


def wrapper(sh9, bindir):
    """`sh9` on PATH: the binary under test; `sh9 view` under a timeout."""
    path = os.path.join(bindir, "sh9")
    with open(path, "w") as f:
        f.write(
            "#!/usr/bin/env bash\n"
            "if [ \"${1:-}\" = view ]; then\n"
            f"  timeout 5 '{sh9}' \"$@\" </dev/null; rc=$?\n"
            "  [ \"$rc\" -eq 124 ] && exit 0; exit \"$rc\"\n"
            "fi\n"
            f"exec '{sh9}' \"$@\"\n"
        )
    os.chmod(path, 0o755)


def check_skipped(sh9, body, where):
    problems = []
    for line in body.splitlines():
        for m in re.finditer(r"(?:^|[|;&(]\s*)sh9 ([a-z][a-z-]*)", line):
            r = subprocess.run([sh9, m.group(1), "--help"], capture_output=True)
            if r.returncode != 0:
                problems.append(f"{where}: `sh9 {m.group(1)}` is not a subcommand")
        for m in re.finditer(r"(?:^|\s)(?:bash|python3?) ((?:scripts|python|benchmarks|web)/\S+)", line):
            if not os.path.exists(os.path.join(REPO, m.group(1))):
                problems.append(f"{where}: {m.group(1)} does not exist")
    return problems


def write_files(text, work, doc):
    """The `file NAME` blocks of a document, written into its folder."""
    problems = []
    for m in FENCE.finditer(text):
        mark = m.group("mark") or ""
        if not mark.startswith("file "):
            continue
        name = mark[len("file "):].strip()
        where = f"{doc}:{text[: m.start('body')].count(chr(10))}"
        if not re.fullmatch(r"[\w.-]+", name):
            problems.append(f"{where}: bad file name '{name}'")
            continue
        path = os.path.join(work, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(m.group("body"))
        if m.group("lang") == "python" or name.endswith(".py"):
            r = subprocess.run([sys.executable, "-m", "py_compile", path], capture_output=True, text=True)
            if r.returncode != 0:
                problems.append(f"{where}: {name} does not compile:\n{r.stderr[-1000:]}")
    return problems


def main():
    if len(sys.argv) != 3:
        print("usage: doc-snippets.py SH9_BINARY PYTHON", file=sys.stderr)
        return 2
    sh9 = os.path.abspath(sys.argv[1])
    python = sys.argv[2]
    top = tempfile.mkdtemp(prefix="sh9-doc-snippets-")
    failures, ran, skipped = [], 0, 0
    try:
        os.symlink(SHARED, os.path.join(top, "shared"))
        bindir = os.path.join(top, "bin")
        os.mkdir(bindir)
        wrapper(sh9, bindir)
        env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"])
        for doc in DOCS:
            text = open(os.path.join(REPO, doc), encoding="utf-8").read()
            # One folder per document, at ../shared's depth, so that the
            # examples' `../shared/probes/...` paths resolve.
            work = os.path.join(top, "work-" + re.sub(r"\W", "_", doc))
            os.mkdir(work)
            made = False
            for m in FENCE.finditer(text):
                lang, body, mark = m.group("lang"), m.group("body"), m.group("mark")
                line = text[: m.start("body")].count("\n")
                where = f"{doc}:{line}"
                if lang not in ("sh", "bash", "python"):
                    continue
                if lang == "python" and doc == "README.md":
                    continue  # README's: 25-wheel.sh
                if mark is not None and mark.startswith("file "):
                    continue  # written by write_files
                if mark is not None:
                    if not mark.startswith("skip"):
                        failures.append(f"{where}: unknown marker '{mark}'")
                    skipped += 1
                    failures += check_skipped(sh9, body, where)
                    continue
                if not made:
                    make_fixtures(sh9, work)
                    failures += write_files(text, work, doc)
                    made = True
                cmd = ["bash", "-euo", "pipefail", "-c", body] if lang != "python" else [python, "-c", body]
                try:
                    r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=300)
                    ok, out = r.returncode == 0, (r.stderr or r.stdout)[-2000:]
                except subprocess.TimeoutExpired:
                    ok, out = False, "ran past 300 s"
                ran += 1
                status = "ok" if ok else "FAILED"
                print(f"doc-snippets: {where} ({lang}) {status}", file=sys.stderr)
                if not ok:
                    failures.append(f"{where} ({lang}) failed:\n{body}\n--- output ---\n{out}")
    finally:
        shutil.rmtree(top, ignore_errors=True)
    print(f"doc-snippets: {ran} blocks ran, {skipped} skipped (marked), {len(failures)} problems", file=sys.stderr)
    for f in failures:
        print(f, file=sys.stderr)
    if ran == 0:
        print("doc-snippets: no block ran", file=sys.stderr)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
