// Babylon.js's glTF loader (@babylonjs/loaders, glTF 2.0 with its
// EXT_lights_image_based extension) reads a glTF asset built around
// `sh9 export --format gltf`, in Node with Babylon's NullEngine; the scene's
// resulting environment texture is evaluated the way Babylon's PBR shader
// does (reflectionMatrix * normalW into computeEnvironmentIrradiance of the
// harmonics the material uploads) and compared with `sh9 eval` at the same
// directions. The pixels Babylon draws: render.test.mjs.
//
// The frame tested is the extension's: its irradiance and its specular cube
// map share the standard (OpenGL) cube-map orientation, which is sh9's probe
// frame. Babylon reads an asset normal (x, y, z) at cube-map direction
// (x, y, -z) in both of its scenes: in the default left-handed one the
// loader's root node mirrors z; in a right-handed one the PBR shader's
// REFLECTIONMAP_OPPOSITEZ does. So the test evaluates Babylon at the asset
// normal (x, y, -z) and sh9 at the cube-map direction (x, y, z).
import { test } from "node:test";
import assert from "node:assert/strict";
import { NullEngine } from "@babylonjs/core/Engines/nullEngine.js";
import { Scene } from "@babylonjs/core/scene.js";
import { Vector3 } from "@babylonjs/core/Maths/math.vector.js";
import { RawCubeTexture } from "@babylonjs/core/Materials/Textures/rawCubeTexture.js";
import { InternalTexture, InternalTextureSource } from "@babylonjs/core/Materials/Textures/internalTexture.js";
import { LoadAssetContainerAsync } from "@babylonjs/core/Loading/sceneLoader.js";
import "@babylonjs/loaders/glTF/2.0/index.js";
// Defines BaseTexture.sphericalPolynomial (a side-effect module that PBRMaterial
// imports in an app).
import "@babylonjs/core/Materials/Textures/baseTexture.polynomial.js";
import { babylonRenderSH, coeffsJson, fibonacci, maxRelErr, meanOf, sh9, sh9Eval } from "./common.mjs";

// The extension requires a specular cube map; sh9 writes none (its
// extras.sh9.missing says so). A 1x1 black PNG for each of the six faces
// stands in: it carries no irradiance (Babylon takes the irradiance from
// irradianceCoefficients alone).
const BLACK_PNG =
  "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==";

// The two steps of the loader that cannot run in Node, both GPU resources of
// the specular cube map: creating the raw cube texture (ThinEngine's
// createRawCubeTexture reads WebGL constants NullEngine lacks) and uploading
// its mip levels (UploadRadianceLevelsAsync decodes the images with the
// browser's decoder). Replaced by the bookkeeping those functions do besides
// the GPU calls; the irradiance path (FromArray, scaleInPlace(intensity),
// convertIrradianceToLambertianRadiance, FromHarmonics, the rotation into
// the reflection matrix, scene.environmentTexture) is the loader's own.
NullEngine.prototype.createRawCubeTexture = function (data, size, format, type) {
  const texture = new InternalTexture(this, InternalTextureSource.CubeRaw);
  texture.isCube = true;
  texture.format = format;
  texture.type = type;
  texture.width = texture.height = texture.baseWidth = texture.baseHeight = size;
  texture.isReady = true;
  return texture;
};
RawCubeTexture.prototype.updateRGBDAsync = function (data, sphericalPolynomial) {
  this._texture._bufferViewArrayArray = data;
  this._texture._sphericalPolynomial = sphericalPolynomial;
  this._texture.isReady = true;
  return Promise.resolve();
};

/** A complete glTF 2.0 asset whose scene uses the export's light. */
function gltfAsset(exported) {
  const light = structuredClone(exported.extensions.EXT_lights_image_based.lights[0]);
  light.specularImageSize = 1;
  light.specularImages = [[0, 1, 2, 3, 4, 5]];
  return {
    asset: { version: "2.0", generator: "sh9 tests/engines/gltf-loader.test.mjs" },
    extensionsUsed: ["EXT_lights_image_based"],
    extensions: { EXT_lights_image_based: { lights: [light] } },
    images: Array.from({ length: 6 }, () => ({ uri: BLACK_PNG })),
    scenes: [{ nodes: [], extensions: { EXT_lights_image_based: { light: 0 } } }],
    scene: 0,
  };
}

/** Babylon's scene.environmentTexture after its glTF loader read `asset`. */
async function loadEnvironment(asset, rightHanded) {
  const engine = new NullEngine();
  const scene = new Scene(engine);
  scene.useRightHandedSystem = rightHanded;
  const container = await LoadAssetContainerAsync("data:" + JSON.stringify(asset), scene, { pluginExtension: ".gltf" });
  // The loader sets scene.environmentTexture; the asset container takes it
  // over (container.addAllToScene() would hand it back).
  const env = container.environmentTexture ?? scene.environmentTexture;
  assert.ok(env && env.sphericalPolynomial, "the loader set an environment texture with a polynomial");
  return { env, dispose: () => engine.dispose() };
}

/**
 * E at the normal `n` of a glTF asset as Babylon's PBR shader computes it
 * (Shaders/ShadersInclude/pbrBlockReflection.fx): the world normal (the
 * loader's root node mirrors z in a left-handed scene), through the
 * texture's reflection matrix, z negated when REFLECTIONMAP_OPPOSITEZ is
 * defined (materialHelper: a right-handed scene and no invertZ), then the
 * renderer's default harmonics path (babylonRenderSH), which is E/pi; times
 * pi for E.
 */
function babylonIrradiance(env, [x, y, z], rightHanded) {
  const world = new Vector3(x, y, rightHanded ? z : -z);
  const v = Vector3.TransformNormal(world, env.getReflectionTextureMatrix());
  if (rightHanded && !env.invertZ) v.z = -v.z;
  return babylonRenderSH(env.sphericalPolynomial, [v.x, v.y, v.z]).map((e) => Math.PI * e);
}

/** The asset normal whose lookup in Babylon is the cube-map direction d. */
const assetNormal = ([x, y, z]) => [x, y, -z];

const MAPS = ["polyhaven/venice_sunset_1k.hdr", "cross/stpeters_cross.hdr"];
// The loader's FromHarmonics keeps its harmonics for the renderer and
// preScaleForRendering's constants are exact; the reflection matrix is a
// float32 identity here: float64 rounding only. 1e-9 of the mean E.
const TOL = 1e-9;

for (const rightHanded of [false, true]) {
  const hand = rightHanded ? "right-handed" : "default left-handed";
  test(`Babylon's glTF loader: the environment of an sh9 glTF gives sh9 eval's E in the cube-map frame the extension specifies (${hand} scene)`, async () => {
    const dirs = fibonacci(500);
    for (const map of MAPS) {
      const cj = coeffsJson(map);
      const exported = JSON.parse(sh9(["export", cj, "--format", "gltf"]));
      const { env, dispose } = await loadEnvironment(gltfAsset(exported), rightHanded);
      const got = dirs.map((d) => babylonIrradiance(env, assetNormal(d), rightHanded));
      const want = sh9Eval(cj, dirs, exported.extensions.EXT_lights_image_based.lights[0].extras.sh9.frame);
      const err = maxRelErr(got, want, meanOf(want));
      console.log(`glTF loader (${hand}) vs sh9 eval, ${map}: ${err.toExponential(2)} of mean E`);
      assert.ok(err < TOL, `${map}: ${err}`);

      // A deliberately mirrored export (x -> -x: L1-1, L11... sign flips of
      // the odd-in-x terms) must fail the same check.
      const mirrored = structuredClone(exported);
      const l = mirrored.extensions.EXT_lights_image_based.lights[0];
      l.irradianceCoefficients = l.irradianceCoefficients.map((v, i) => ([3, 4, 7].includes(i) ? v.map((e) => -e) : v));
      const m = await loadEnvironment(gltfAsset(mirrored), rightHanded);
      const merr = maxRelErr(dirs.map((d) => babylonIrradiance(m.env, assetNormal(d), rightHanded)), want, meanOf(want));
      assert.ok(merr > 1e3 * TOL, `${map}: a mirrored export passed (${merr})`);
      m.dispose();
      dispose();
    }
  });
}

// light.rotation: Babylon puts the quaternion into the reflection matrix,
// inverted in a left-handed scene (EXT_lights_image_based.ts). Measured with
// the shader path above, against sh9's --rotate-quat (probe frame = the cube
// map's): in a left-handed scene light.rotation q is sh9's q; in a
// right-handed scene it is sh9's (x, y, -z, w), the same rotation seen
// through the z mirror between the asset and the cube map. They agree for
// turns about +y (the usual "rotate the sky" case), not in general:
// characterised here and in docs/conventions.md.
const ROT_TOL = 1e-5; // float32 matrices in Babylon's Quaternion/Matrix: ~5e-7 measured
for (const rightHanded of [false, true]) {
  const hand = rightHanded ? "right-handed" : "default left-handed";
  test(`Babylon's glTF loader: light.rotation turns the lighting as sh9 --rotate-quat does (${hand} scene)`, async () => {
    const cj = coeffsJson("polyhaven/venice_sunset_1k.hdr");
    const dirs = fibonacci(300);
    for (const q of [[0, Math.SQRT1_2, 0, Math.SQRT1_2], [0.2, 0.3, -0.1, Math.sqrt(1 - 0.14)]]) {
      const plain = JSON.parse(sh9(["export", cj, "--format", "gltf"]));
      plain.extensions.EXT_lights_image_based.lights[0].rotation = q;
      const b = await loadEnvironment(gltfAsset(plain), rightHanded);
      const eb = dirs.map((d) => babylonIrradiance(b.env, assetNormal(d), rightHanded));
      const same = rightHanded ? [q[0], q[1], -q[2], q[3]] : q;
      const baked = JSON.parse(sh9(["export", cj, "--format", "gltf", "--rotate-quat", same.join(",")]));
      const a = await loadEnvironment(gltfAsset(baked), rightHanded);
      const ea = dirs.map((d) => babylonIrradiance(a.env, assetNormal(d), rightHanded));
      const err = maxRelErr(ea, eb, meanOf(eb));
      console.log(`glTF light.rotation ${q.map((v) => v.toFixed(3))} vs sh9 --rotate-quat ${same.map((v) => v.toFixed(3))} (${hand}): ${err.toExponential(2)}`);
      assert.ok(err < ROT_TOL, `${hand}, q=${q}: ${err}`);
      // The inverse rotation must not pass (the check sees the direction).
      const inv = JSON.parse(sh9(["export", cj, "--format", "gltf", "--rotate-quat", [-same[0], -same[1], -same[2], same[3]].join(",")]));
      const c = await loadEnvironment(gltfAsset(inv), rightHanded);
      const ec = dirs.map((d) => babylonIrradiance(c.env, assetNormal(d), rightHanded));
      assert.ok(maxRelErr(ec, eb, meanOf(eb)) > 0.1, `${hand}: the inverse rotation passed`);
      a.dispose();
      b.dispose();
      c.dispose();
    }
  });
}
