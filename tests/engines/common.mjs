// Shared helpers for the engine tests: the sh9 binary, the probe maps,
// directions, and comparisons.
import { execFileSync } from "node:child_process";
import { existsSync, mkdtempSync, writeFileSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
export const repo = resolve(here, "../..");
export const probes = resolve(repo, "../shared/probes");

/** The sh9 binary: $SH9_BIN (set by scripts/test.d/30-engines.sh), else a debug build. */
export function sh9Bin() {
  const cands = [
    process.env.SH9_BIN,
    process.env.CARGO_TARGET_DIR && join(process.env.CARGO_TARGET_DIR, "debug/sh9"),
    join(repo, "target/debug/sh9"),
  ].filter(Boolean);
  for (const c of cands) if (existsSync(c)) return c;
  throw new Error(`sh9 binary not found (tried ${cands.join(", ")}); run cargo build -p sh9-cli or set SH9_BIN`);
}

export function sh9(args, input) {
  return execFileSync(sh9Bin(), args, { input, encoding: "utf8", maxBuffer: 64 << 20 });
}

export const work = mkdtempSync(join(tmpdir(), "sh9-engines-"));

/** `sh9 coeffs --json MAP` written to a temp file; returns its path. */
export function coeffsJson(map, extra = []) {
  const p = join(work, `${map.replace(/[^A-Za-z0-9]/g, "_")}_${extra.join("_").replace(/[^A-Za-z0-9]/g, "_")}.json`);
  writeFileSync(p, sh9(["coeffs", "--json", ...extra, join(probes, map)]));
  return p;
}

/** E(n) from `sh9 eval` for directions given in `frame`. */
export function sh9Eval(coeffsPath, dirs, frame = "probe") {
  const out = sh9(["eval", coeffsPath, "--frame", frame, "--json"], dirs.map((d) => d.join(" ")).join("\n") + "\n");
  return JSON.parse(out).map((r) => r.value);
}

/** n points of a Fibonacci sphere (deterministic, near-uniform). */
export function fibonacci(n) {
  const out = [];
  for (let k = 0; k < n; k++) {
    const z = 1 - (2 * (k + 0.5)) / n;
    const r = Math.sqrt(1 - z * z);
    const p = k * Math.PI * (3 - Math.sqrt(5));
    out.push([r * Math.cos(p), r * Math.sin(p), z]);
  }
  return out;
}

export const readBytes = (p) => {
  const b = readFileSync(p);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
};

/**
 * Largest |a - b| / scale over all directions and channels, where scale is
 * the mean irradiance (|E| can pass through zero on ringing maps, so a
 * per-value relative error is meaningless there).
 */
export function maxRelErr(a, b, scale) {
  let m = 0;
  for (let i = 0; i < a.length; i++) for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(a[i][c] - b[i][c]) / scale);
  return m;
}

export function meanOf(vals) {
  let s = 0;
  for (const v of vals) s += (v[0] + v[1] + v[2]) / 3;
  return s / vals.length;
}

/**
 * Babylon's renderer on a SphericalPolynomial `p` (PBRMaterial's default
 * `brdf.useSphericalHarmonics` path): the material uploads
 * `p.preScaledHarmonics` (the harmonics `p` was made from by FromHarmonics,
 * or SphericalHarmonics.FromPolynomial(p), times SH3ylmBasisConstants) and
 * computeEnvironmentIrradiance (Shaders/ShadersInclude/harmonicsFunctions.fx)
 * sums them times 1, y, z, x, yx, yz, 3z^2-1, zx, x^2-y^2: the Lambertian
 * outgoing radiance for albedo 1 (E/pi), per channel.
 */
export function babylonRenderSH(p, [x, y, z]) {
  const h = p.preScaledHarmonics;
  const b = [1, y, z, x, y * x, y * z, 3 * z * z - 1, z * x, x * x - y * y];
  const keys = ["l00", "l1_1", "l10", "l11", "l2_2", "l2_1", "l20", "l21", "l22"];
  return [0, 1, 2].map((c) => keys.reduce((s, k, i) => s + [h[k].x, h[k].y, h[k].z][c] * b[i], 0));
}
