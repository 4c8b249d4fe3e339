// Babylon.js's own renderer: a unit sphere (CreateSphere, 64 x 128 like
// sh9's UV sphere), PBRMaterial albedo 0.8 (linear), metallic 0, roughness 1,
// lit only by the irradiance of an environment cube texture whose
// `sphericalPolynomial` is `sh9 export --format babylon`'s (the texture's
// pixels are black: no specular), drawn into a float RenderTargetTexture and
// read back: linear radiance, no tone mapping. Babylon's default
// left-handed scene, in which the export is the probe frame; the camera is
// sh9 render's, at the probe-frame (0, 0, -d) (the scene's (0, 0, d),
// sh9::frame::PROBE_FROM_SCENE: the z mirror Babylon's glTF loader makes)
// looking at the origin with +y up, so screen right is +x as in sh9's image
// (Matrix.LookAtLH looking along +z): no mirror.
//
// What a caller must get right (each found in Babylon 9's sources, and each
// the cause of a wrong image when missed):
// - image processing: with `isEnabled = false` the PBR fragment shader still
//   runs `applyImageProcessing` (pbrBlockImageProcessing.fx), which ends in
//   `toGammaSpace` and `saturate`: an sRGB-encoded image clamped at 1.
//   `applyByPostProcess = true` with no post-process attached leaves the
//   shader's output linear (clamped to [0, 30] only; `skipFinalColorClamp`
//   lifts that too);
// - `sphericalPolynomial` is a side-effect property
//   (Materials/Textures/baseTexture.polynomial.js): without that module
//   imported the setter stores nothing the material reads; with it, the
//   setter writes the internal texture's `_sphericalPolynomial`, so the
//   texture must exist first (a RawCubeTexture does at once). When that
//   field is empty Babylon computes the polynomial from the texture's own
//   pixels (black here);
// - readiness: the render target skips meshes whose material is not ready
//   (shader compiling, BRDF lookup texture decoding); wait for the scene
//   and the material before rendering;
// - the diffuse model: Babylon 9's default is E-Oren-Nayar; Lambert is the
//   model sh9 renders (with zero roughness both are Lambertian, but the
//   default also bends the irradiance lookup toward the view);
// - F0: `metallicF0Factor = 0` gives a dielectric with no specular lobe, so
//   no energy is taken from the diffuse term for the (black) reflection.
import { Engine } from "@babylonjs/core/Engines/engine.js";
import { Scene } from "@babylonjs/core/scene.js";
import { Constants } from "@babylonjs/core/Engines/constants.js";
import { Color3, Color4 } from "@babylonjs/core/Maths/math.color.js";
import { Vector3 } from "@babylonjs/core/Maths/math.vector.js";
import { TargetCamera } from "@babylonjs/core/Cameras/targetCamera.js";
import { CreateSphere } from "@babylonjs/core/Meshes/Builders/sphereBuilder.js";
import { PBRMaterial } from "@babylonjs/core/Materials/PBR/pbrMaterial.js";
import { RawCubeTexture } from "@babylonjs/core/Materials/Textures/rawCubeTexture.js";
import { RenderTargetTexture } from "@babylonjs/core/Materials/Textures/renderTargetTexture.js";
import { SphericalHarmonics, SphericalPolynomial } from "@babylonjs/core/Maths/sphericalPolynomial.js";
import "@babylonjs/core/Materials/Textures/baseTexture.polynomial.js";
import "@babylonjs/core/Engines/Extensions/engine.rawTexture.js";
import "@babylonjs/core/Engines/Extensions/engine.renderTarget.js";
import "@babylonjs/core/Engines/Extensions/engine.renderTargetTexture.js";

const canvas = document.createElement("canvas");
document.body.appendChild(canvas);
const engine = new Engine(canvas, false, { preserveDrawingBuffer: true, stencil: false, antialias: false });

/**
 * Renders the sphere lit by `polynomial` (27 values for
 * SphericalPolynomial.FromArray) or, if given, `harmonics` (27 values for
 * SphericalPolynomial.FromHarmonics(SphericalHarmonics.FromArray(..))), and
 * returns float RGBA pixels, bottom row first. `shPath`: Babylon's default
 * shader path (`brdf.useSphericalHarmonics`: the polynomial's
 * preScaledHarmonics) or, when false, the polynomial uniforms.
 */
window.renderBabylon = async ({ polynomial, harmonics, size, distance, fov, shPath = true }) => {
  canvas.width = size;
  canvas.height = size;
  engine.setSize(size, size);
  const scene = new Scene(engine);
  scene.clearColor = new Color4(0, 0, 0, 0);
  scene.imageProcessingConfiguration.applyByPostProcess = true;
  scene.imageProcessingConfiguration.skipFinalColorClamp = true;

  const black = () => new Uint8Array([0, 0, 0, 255]);
  const env = new RawCubeTexture(scene, [black(), black(), black(), black(), black(), black()], 1,
    Constants.TEXTUREFORMAT_RGBA, Constants.TEXTURETYPE_UNSIGNED_BYTE, false, false, Constants.TEXTURE_NEAREST_SAMPLINGMODE);
  env.gammaSpace = false;
  env.sphericalPolynomial = harmonics
    ? SphericalPolynomial.FromHarmonics(SphericalHarmonics.FromArray(harmonics))
    : SphericalPolynomial.FromArray(polynomial);
  scene.environmentTexture = env;

  const material = new PBRMaterial("sphere", scene);
  material.albedoColor = new Color3(0.8, 0.8, 0.8);
  material.metallic = 0;
  material.roughness = 1;
  material.metallicF0Factor = 0;
  material.brdf.baseDiffuseModel = Constants.MATERIAL_DIFFUSE_MODEL_LAMBERT;
  material.brdf.useSphericalHarmonics = shPath;
  const sphere = CreateSphere("sphere", { diameter: 2, segments: 62 }, scene); // (62 + 2) x 2 (62 + 2) facets
  sphere.material = material;

  const camera = new TargetCamera("camera", new Vector3(0, 0, -distance), scene);
  camera.setTarget(Vector3.Zero());
  camera.fov = (fov * Math.PI) / 180; // vertical (FOVMODE_VERTICAL_FIXED)
  camera.minZ = 0.1;
  camera.maxZ = 100;
  scene.activeCamera = camera;

  const rt = new RenderTargetTexture("out", { width: size, height: size }, scene, false, true, Constants.TEXTURETYPE_FLOAT);
  rt.renderList = [sphere];
  rt.activeCamera = camera;
  rt.clearColor = new Color4(0, 0, 0, 0);
  await scene.whenReadyAsync();
  await material.forceCompilationAsync(sphere);
  for (let i = 0; i < 200 && !(material.isReady(sphere) && env.isReady()); i++) await new Promise((ok) => setTimeout(ok, 10));
  if (!material.isReady(sphere)) throw new Error("Babylon's PBRMaterial never became ready");
  rt.render();
  const px = new Float32Array(await rt.readPixels(0, 0, null, true));
  const gl = engine._gl;
  const info = { renderer: gl.getParameter(gl.RENDERER), babylon: Engine.Version, polynomialUsed: !!env.sphericalPolynomial };
  scene.dispose();
  return { pixels: Array.from(px), info };
};
