#!/usr/bin/env bash
# The GLSL and HLSL exports, compiled: each export (several lightings) is
# wrapped in a small shader (tests/shaders/, see its README) and compiled by
# glslangValidator -- GLSL 4.50 and HLSL to SPIR-V, validated by spirv-val;
# GLSL ES 3.00 against its grammar, and as ES 3.10 to SPIR-V. The WGSL
# export is validated by naga in crates/sh9-export's tests. Needs
# glslang-tools and spirv-tools (scripts/setup.d/10-apt.sh).
#
# First: the viewer's WebGL2 GLSL (web/src/gpu/glsl.gen.ts) and uniform
# layout (uniforms.gen.json), generated from the WGSL by naga, are current
# with the WGSL (crates/sh9-shadergen --check; `cargo run -p sh9-shadergen`
# regenerates them).
set -euo pipefail
cd "$(dirname "$0")/../.."
. "$HOME/.cargo/env" 2>/dev/null || true
repo="$PWD"
cargo run -q -p sh9-shadergen -- --check
for tool in glslangValidator spirv-val; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "15-shaders: $tool not found; run scripts/setup.sh (setup.d/10-apt.sh installs glslang-tools and spirv-tools)" >&2
    exit 1
  fi
done
sh9="$(bash scripts/debug-bin.sh)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
w="$repo/tests/shaders"

# wrap TEMPLATE EXPORT OUT: the template with @SH9_EXPORT@ replaced.
wrap() {
  awk -v f="$2" '/@SH9_EXPORT@/ { while ((getline l < f) > 0) print l; next } { print }' "$1" > "$3"
}
# check WHAT CMD...: runs a compile/validate step, printing its output only
# on failure, with the name of what failed.
check() {
  local what="$1"; shift
  if ! out="$("$@" 2>&1)"; then
    echo "15-shaders: $what failed: $*" >&2
    echo "$out" >&2
    exit 1
  fi
}

# quiet CMD...: sh9's warnings (the ringing note) only when it fails.
quiet() {
  if ! "$@" 2>"$tmp/stderr"; then cat "$tmp/stderr" >&2; echo "15-shaders: failed: $*" >&2; exit 1; fi
}
# coeffs_json MAP... > FILE: `sh9 coeffs --json` of a map (none: the
# embedded one) through quiet.
coeffs_json() { quiet "$sh9" coeffs --json "$@"; }

# Lightings: the embedded map; a real probe; windowed and rotated; the
# three.js frame (other signs in the numbers).
coeffs_json > "$tmp/default.json"
coeffs_json ../shared/probes/angular/grace_probe.hdr > "$tmp/grace.json"
cases=(default:default.json: grace:grace.json: grace-hann:grace.json:--window=hann
       grace-rot:grace.json:--rotate=30,20,10 grace-threejs:grace.json:--frame=threejs)
n=0
for c in "${cases[@]}"; do
  IFS=: read -r name json opt <<<"$c"
  d="$tmp/$name"; mkdir "$d"
  quiet "$sh9" export "$tmp/$json" --format glsl ${opt:+"$opt"} -o "$d/e.glsl"
  quiet "$sh9" export "$tmp/$json" --format hlsl ${opt:+"$opt"} -o "$d/e.hlsl"

  wrap "$w/glsl450.frag.in" "$d/e.glsl" "$d/a.frag"
  cp "$w/glsl450.vert" "$d/a.vert"
  check "$name: GLSL 4.50 to SPIR-V" glslangValidator -V -l -o "$d/a.spv" "$d/a.vert" "$d/a.frag"
  check "$name: GLSL 4.50 SPIR-V validation" spirv-val "$d/a.spv"

  wrap "$w/glsles300.frag.in" "$d/e.glsl" "$d/b.frag"
  cp "$w/glsles300.vert" "$d/b.vert"
  check "$name: GLSL ES 3.00" glslangValidator -l "$d/b.vert" "$d/b.frag"
  # The same fragment shader as ES 3.10 with explicit locations, which
  # SPIR-V requires.
  sed -e 's/^#version 300 es/#version 310 es/' -e 's/^in vec3/layout(location = 0) in vec3/' \
      -e 's/^out vec4/layout(location = 0) out vec4/' "$d/b.frag" > "$d/c.frag"
  check "$name: GLSL ES 3.10 to SPIR-V" glslangValidator -V -o "$d/c.spv" "$d/c.frag"
  check "$name: GLSL ES 3.10 SPIR-V validation" spirv-val "$d/c.spv"

  wrap "$w/hlsl_ps.hlsl.in" "$d/e.hlsl" "$d/d.hlsl"
  check "$name: HLSL pixel shader to SPIR-V" glslangValidator -D -V -S frag -e main -o "$d/d.spv" "$d/d.hlsl"
  check "$name: HLSL SPIR-V validation" spirv-val "$d/d.spv"
  n=$((n + 1))
done
echo "15-shaders: $n lightings x (GLSL 4.50, GLSL ES 3.00, GLSL ES 3.10, HLSL): compiled and validated ($(glslangValidator --version | head -1 | tr -s ' '))" >&2
