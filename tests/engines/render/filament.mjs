// Filament's web build (the `filament` npm package: the C++ renderer as
// WebAssembly on WebGL2): a unit sphere (a 128 x 64 UV sphere in a GLB read
// by Filament's own glTF loader, gltfio, with its built-in ubershaders),
// base colour 0.8 (linear), metallic 0, roughness 1, IOR 1, lit only by an
// IndirectLight whose irradiance is `sh9 export --format filament`'s nine
// float3 (IndirectLight.Builder().irradianceSh(3, ..)); no reflections
// cube map (Filament binds its black default). The camera is sh9 render's:
// the scene's eye (0, 0, d) is the probe-frame (0, 0, -d)
// (sh9::frame::PROBE_FROM_SCENE), looking at the origin with +y up, i.e.
// (0, 0, -d) in Filament's frame (X = -x_probe, Z = z_probe); screen right
// is Filament's -X = the probe's +x, as in sh9's image: no mirror.
//
// What makes the image comparable (each from Filament's sources):
// - IOR 1 (KHR_materials_ior): f0 = ((ior - 1) / (ior + 1))^2 = 0, so
//   f90 = saturate(50 * 0.33 f0) = 0 and the specular energy E that
//   Filament's evaluateIBL takes from the diffuse term, Fd *= (1 - E), is
//   zero; the diffuse term is then diffuseColor * Irradiance_SphericalHarmonics(n);
// - exposure 1 (Camera.setExposureDirect) and IndirectLight intensity
//   `gain`, so the brightest pixel sits near 0.9 of the 8-bit range;
// - post-processing off (no tone mapping, no sRGB transfer, no dithering, no
//   anti-aliasing): the colour buffer holds the linear shaded value,
//   quantised to 8 bits by the WebGL2 default framebuffer, read back with
//   gl.readPixels right after the frame.
const SH_SEGMENTS = [128, 64]; // longitude, latitude, as sh9's UV sphere

/** A GLB of a UV sphere (positions, normals, u32 indices) with one material. */
function sphereGlb() {
  const [nu, nv] = SH_SEGMENTS;
  const pos = [], idx = [];
  for (let j = 0; j <= nv; j++) {
    const theta = (Math.PI * j) / nv;
    for (let i = 0; i <= nu; i++) {
      const phi = (2 * Math.PI * i) / nu;
      pos.push(Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi));
    }
  }
  for (let j = 0; j < nv; j++)
    for (let i = 0; i < nu; i++) {
      const a = j * (nu + 1) + i, b = a + nu + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1); // counter-clockwise seen from outside
    }
  const p = new Float32Array(pos);
  const n = new Float32Array(pos); // unit sphere: the normal is the position
  const ix = new Uint32Array(idx);
  const bin = new Uint8Array(p.byteLength * 2 + ix.byteLength);
  bin.set(new Uint8Array(p.buffer), 0);
  bin.set(new Uint8Array(n.buffer), p.byteLength);
  bin.set(new Uint8Array(ix.buffer), 2 * p.byteLength);
  const count = pos.length / 3;
  const json = {
    asset: { version: "2.0" },
    extensionsUsed: ["KHR_materials_ior"],
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: 0 }] }],
    materials: [{
      pbrMetallicRoughness: { baseColorFactor: [0.8, 0.8, 0.8, 1], metallicFactor: 0, roughnessFactor: 1 },
      extensions: { KHR_materials_ior: { ior: 1 } },
    }],
    buffers: [{ byteLength: bin.byteLength }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: p.byteLength, target: 34962 },
      { buffer: 0, byteOffset: p.byteLength, byteLength: n.byteLength, target: 34962 },
      { buffer: 0, byteOffset: 2 * p.byteLength, byteLength: ix.byteLength, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: "VEC3", min: [-1, -1, -1], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5126, count, type: "VEC3" },
      { bufferView: 2, componentType: 5125, count: ix.length, type: "SCALAR" },
    ],
  };
  let text = new TextEncoder().encode(JSON.stringify(json));
  const pad = (b, fill) => {
    const out = new Uint8Array(Math.ceil(b.length / 4) * 4).fill(fill);
    out.set(b);
    return out;
  };
  text = pad(text, 0x20);
  const body = pad(bin, 0);
  const glb = new Uint8Array(12 + 8 + text.length + 8 + body.length);
  const dv = new DataView(glb.buffer);
  dv.setUint32(0, 0x46546c67, true); // "glTF"
  dv.setUint32(4, 2, true);
  dv.setUint32(8, glb.length, true);
  dv.setUint32(12, text.length, true);
  dv.setUint32(16, 0x4e4f534a, true); // JSON
  glb.set(text, 20);
  dv.setUint32(20 + text.length, body.length, true);
  dv.setUint32(24 + text.length, 0x004e4942, true); // BIN
  glb.set(body, 28 + text.length);
  return glb;
}

const ready = new Promise((ok) => window.Filament.init([], ok));

/**
 * Renders the sphere lit by the nine float3 `sh` (27 numbers, Filament's
 * pre-scaled irradiance) times `gain`; returns RGBA float pixels in [0, 1]
 * (8-bit codes / 255, linear), bottom row first, divided by `gain`.
 */
window.renderFilament = async ({ sh, gain, size, distance, fov }) => {
  await ready;
  const Filament = window.Filament;
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = size;
  document.body.appendChild(canvas);
  const engine = Filament.Engine.create(canvas);
  const scene = engine.createScene();
  const view = engine.createView();
  const renderer = engine.createRenderer();
  const swapChain = engine.createSwapChain();
  const camera = engine.createCamera(Filament.EntityManager.get().create());
  view.setCamera(camera);
  view.setScene(scene);
  view.setViewport([0, 0, size, size]);
  view.setPostProcessingEnabled(false);
  renderer.setClearOptions({ clearColor: [0, 0, 0, 0], clear: true });
  camera.setProjectionFov(fov, 1, 0.1, 100, Filament.Camera$Fov.VERTICAL);
  camera.lookAt([0, 0, -distance], [0, 0, 0], [0, 1, 0]);
  camera.setExposureDirect(1);
  const ibl = Filament.IndirectLight.Builder().irradianceSh(3, new Float32Array(sh)).intensity(gain).build(engine);
  scene.setIndirectLight(ibl);
  const loader = engine.createAssetLoader();
  const asset = loader.createAsset(sphereGlb());
  await new Promise((ok) => asset.loadResources(ok, () => {}, "/", "sphere"));
  scene.addEntities(asset.getRenderableEntities());
  // The ubershader variants compile on first use: render until two frames
  // read back the same.
  const gl = canvas.getContext("webgl2");
  const px = new Uint8Array(size * size * 4);
  let last = null;
  for (let i = 0; i < 20; i++) {
    renderer.render(swapChain, view);
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const sum = px.reduce((s, v) => s + v, 0);
    if (sum > 0 && sum === last) break;
    last = sum;
    await new Promise((ok) => setTimeout(ok, 20));
  }
  const out = Array.from(px, (v, k) => (k % 4 === 3 ? v / 255 : v / 255 / gain));
  const info = { renderer: gl.getParameter(gl.RENDERER), filament: "1.53.4" };
  return { pixels: out, info };
};
