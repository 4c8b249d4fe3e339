// Babylon.js reads sh9's `--format babylon` and `--format gltf` exports with
// its own code (SphericalPolynomial.FromArray, SphericalHarmonics.FromArray,
// SphericalPolynomial.FromHarmonics, the EXT_lights_image_based loader's
// conversion chain, then the harmonics its renderer uploads) and, end to
// end, its own .hdr pipeline (HDRTools.GetCubeMapTextureData +
// CubeMapToSphericalPolynomialTools) on the same file, compared with sh9's
// E(n). The pixels Babylon draws from them: render.test.mjs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { SphericalHarmonics, SphericalPolynomial } from "@babylonjs/core/Maths/sphericalPolynomial.js";
import { GetCubeMapTextureData } from "@babylonjs/core/Misc/HighDynamicRange/hdr.js";
import { CubeMapToSphericalPolynomialTools } from "@babylonjs/core/Misc/HighDynamicRange/cubemapToSphericalPolynomial.js";
import { babylonRenderSH, coeffsJson, fibonacci, maxRelErr, meanOf, probes, readBytes, sh9, sh9Eval } from "./common.mjs";

const MAPS = ["polyhaven/potsdamer_platz_1k.hdr", "polyhaven/venice_sunset_1k.hdr", "cross/stpeters_cross.hdr"];

/**
 * Babylon's polynomial shader path (`brdf.useSphericalHarmonics = false`):
 * computeEnvironmentIrradiance of the polynomial uniforms in
 * harmonicsFunctions.fx (the JS side has no evaluator):
 * ZZ + X x + Y y + Z z + (XX-ZZ) x^2 + (YY-ZZ) y^2 + XY xy + YZ yz + ZX zx.
 */
function evalPolynomial(p, [x, y, z]) {
  const ch = (v, c) => [v.x, v.y, v.z][c];
  return [0, 1, 2].map((c) => {
    const zz = ch(p.zz, c);
    return zz + ch(p.x, c) * x + ch(p.y, c) * y + ch(p.z, c) * z + (ch(p.xx, c) - zz) * x * x + (ch(p.yy, c) - zz) * y * y
      + ch(p.xy, c) * x * y + ch(p.yz, c) * y * z + ch(p.zx, c) * z * x;
  });
}

const timesPi = (vals) => vals.map((v) => v.map((e) => e * Math.PI));
// A_l / pi per coefficient: the export's harmonics are A_l L_lm / pi.
const A_OVER_PI = [1, 2 / 3, 2 / 3, 2 / 3, 1 / 4, 1 / 4, 1 / 4, 1 / 4, 1 / 4];

test("Babylon's renderer on SphericalPolynomial.FromArray of the export gives sh9's E/pi", () => {
  const dirs = fibonacci(400);
  for (const map of MAPS) {
    const cj = coeffsJson(map);
    const doc = JSON.parse(sh9(["export", cj, "--format", "babylon"]));
    assert.equal(doc.frame, "babylon");
    const poly = SphericalPolynomial.FromArray(doc.sphericalPolynomial.values);
    const got = timesPi(dirs.map((d) => babylonRenderSH(poly, d)));
    const want = sh9Eval(cj, dirs, "probe"); // Babylon's frame = probe frame
    const err = maxRelErr(got, want, meanOf(want));
    console.log(`Babylon FromArray -> renderer vs sh9 (${map}): ${err.toExponential(2)} of mean E`);
    // SphericalHarmonics.FromPolynomial has six-digit constants (0.376127,
    // 0.977204, 1.16538, 1.34567, 0.672834: up to 5e-6 relative each, a few
    // terms summed): 2e-5.
    assert.ok(err < 2e-5, `${map}: ${err}`);
  }
});

test("Babylon's renderer on FromHarmonics of the export's sphericalHarmonics gives sh9's E/pi", () => {
  const dirs = fibonacci(400);
  for (const map of MAPS) {
    const cj = coeffsJson(map);
    const doc = JSON.parse(sh9(["export", cj, "--format", "babylon"]));
    const poly = SphericalPolynomial.FromHarmonics(SphericalHarmonics.FromArray(doc.sphericalHarmonics.values));
    const got = timesPi(dirs.map((d) => babylonRenderSH(poly, d)));
    const want = sh9Eval(cj, dirs, "probe");
    // FromHarmonics keeps the harmonics for the renderer and
    // preScaleForRendering's constants are exact: float64 rounding only.
    const err = maxRelErr(got, want, meanOf(want));
    assert.ok(err < 1e-9, `${map}: ${err}`);
  }
});

test("glTF EXT_lights_image_based: Babylon's loader conversion of irradianceCoefficients renders sh9's E/pi", () => {
  // loaders/glTF/2.0/Extensions/EXT_lights_image_based.ts, _loadLightAsync:
  // FromArray(irradianceCoefficients); scaleInPlace(intensity);
  // convertIrradianceToLambertianRadiance(); SphericalPolynomial.FromHarmonics.
  const dirs = fibonacci(300);
  for (const frame of ["probe", "threejs"]) {
    const cj = coeffsJson("polyhaven/venice_sunset_1k.hdr");
    const doc = JSON.parse(sh9(["export", cj, "--format", "gltf", "--frame", frame]));
    const light = doc.extensions.EXT_lights_image_based.lights[0];
    const sh = SphericalHarmonics.FromArray(light.irradianceCoefficients);
    sh.scaleInPlace(light.intensity);
    sh.convertIrradianceToLambertianRadiance();
    const poly = SphericalPolynomial.FromHarmonics(sh);
    const got = timesPi(dirs.map((d) => babylonRenderSH(poly, d)));
    const want = sh9Eval(cj, dirs, frame);
    assert.ok(maxRelErr(got, want, meanOf(want)) < 1e-9); // exact constants, as above
  }
});

test("Babylon's own .hdr pipeline on the same file agrees with sh9's export (frame, sign, scale)", () => {
  // HDRCubeTexture's path: GetCubeMapTextureData (PanoramaToCubeMapTools,
  // nearest texel, 256^2 faces) then ConvertCubeMapToSphericalPolynomial,
  // which projects, then convertIncidentRadianceToIrradiance,
  // convertIrradianceToLambertianRadiance and FromHarmonics. sh9's export is
  // in that same convention, so the two polynomials must render alike up to
  // the cube resampling.
  const dirs = fibonacci(300);
  for (const map of ["polyhaven/potsdamer_platz_1k.hdr", "latlong/grace_latlong_512x256.hdr"]) {
    const cube = GetCubeMapTextureData(readBytes(join(probes, map)), 256);
    const theirs = CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial(cube);
    const doc = JSON.parse(sh9(["export", coeffsJson(map), "--format", "babylon"]));
    const ours = SphericalPolynomial.FromArray(doc.sphericalPolynomial.values);
    const a = dirs.map((d) => babylonRenderSH(theirs, d));
    const b = dirs.map((d) => babylonRenderSH(ours, d));
    const err = maxRelErr(a, b, meanOf(b));
    // The raw polynomials too (same convention, same numbers up to resampling).
    const perr = maxRelErr(dirs.map((d) => evalPolynomial(theirs, d)), dirs.map((d) => evalPolynomial(ours, d)), meanOf(b));
    console.log(`Babylon .hdr pipeline vs sh9 export (${map}): rendered ${(100 * err).toFixed(3)}%, polynomial ${(100 * perr).toFixed(3)}% of mean`);
    // Babylon point-samples the panorama (Math.round to the nearest texel)
    // into 256^2 faces. On the polynomials (two cosine lobes, see the
    // finding below) that measured 1.5% (potsdamer) and 3.4% (grace, whose
    // small bright windows alias), shrinking with the face size (1.1% and
    // 2.7% at 512^2): bound 5%. What the renderer draws is one lobe less
    // smoothed, so the same resampling shows more: 1.8% and 5.4% measured,
    // bound 8%. The mirror check below shows a wrong frame is far outside
    // both (78% on potsdamer).
    assert.ok(err < 0.08 && perr < 0.05, `${map}: ${err} ${perr}`);
    // A mirrored frame (x -> -x) must be told apart by this check.
    const m = SphericalHarmonics.FromArray(doc.sphericalHarmonics.values.map((v, i) => ([3, 4, 7].includes(i) ? v.map((e) => -e) : v)));
    const mirrored = dirs.map((d) => babylonRenderSH(SphericalPolynomial.FromHarmonics(m), d));
    const merr = maxRelErr(a, mirrored, meanOf(b));
    console.log(`  same pipeline with a mirrored frame: ${(100 * merr).toFixed(2)}%`);
    assert.ok(merr > 3 * err && merr > 0.05, `${map}: mirror not detected`);
  }
});

test("finding: Babylon's polynomial shader path applies the cosine lobe twice (bands 1, 2 scaled by 2/3, 1/4)", () => {
  // Characterisation of Babylon 9.37 (documented in docs/conventions.md):
  // the polynomial its own pipeline writes, evaluated as a polynomial (the
  // shader path with brdf.useSphericalHarmonics = false), vs RH2001's E/pi
  // band by band. If Babylon fixes it this test fails and the docs need
  // updating.
  const map = "latlong/grace_latlong_512x256.hdr";
  const theirs = CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial(GetCubeMapTextureData(readBytes(join(probes, map)), 256));
  const doc = JSON.parse(sh9(["export", coeffsJson(map), "--format", "babylon"]));
  // The exact polynomial of E/pi: FromHarmonics of the raw L_lm (CS sign).
  const raw = doc.sphericalHarmonics.values.map((v, i) => v.map((e) => e / A_OVER_PI[i]));
  const exact = SphericalPolynomial.FromHarmonics(SphericalHarmonics.FromArray(raw));
  const lin = (p) => Math.hypot(p.x.y, p.y.y, p.z.y);
  const ratio1 = lin(theirs) / lin(exact);
  const quad = (p) => Math.hypot(p.xy.y, p.yz.y, p.zx.y);
  const ratio2 = quad(theirs) / quad(exact);
  console.log(`Babylon pipeline polynomial / RH2001: band 1 ${ratio1.toFixed(4)} (2/3 = 0.6667), band 2 mixed terms ${ratio2.toFixed(4)} (1/4)`);
  assert.ok(Math.abs(ratio1 - 2 / 3) < 0.02 && Math.abs(ratio2 - 0.25) < 0.02);
});
