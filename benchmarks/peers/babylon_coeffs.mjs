// Babylon.js's own path from a Radiance .hdr file to the nine-term
// lighting, the peer of `sh9 coeffs` in benchmarks/peers.sh (issue 12
// item 5), with the npm package the engine tests install
// (tests/engines/node_modules, scripts/setup.d/30-node-engines.sh).
//   latlong: HDRTools' GetCubeMapTextureData (RGBE decode, then
//            PanoramaToCubeMapTools to FACE^2 faces: what HDRCubeTexture does)
//   cross:   RGBE_ReadHeader + RGBE_ReadPixels, the six faces cut out of the
//            vertical cross here (Babylon reads no crosses; this copy is timed)
// then CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial.
// Usage: node babylon_coeffs.mjs FILE.hdr latlong|cross FACE
// Prints one JSON line: decode (+ cube) ms, projection ms, the polynomial.
import { readFileSync } from "node:fs";
import { join, dirname } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const core = (p) => pathToFileURL(join(root, "tests/engines/node_modules/@babylonjs/core", p)).href;
const { GetCubeMapTextureData, RGBE_ReadHeader, RGBE_ReadPixels } = await import(core("Misc/HighDynamicRange/hdr.js"));
const { CubeMapToSphericalPolynomialTools } = await import(core("Misc/HighDynamicRange/cubemapToSphericalPolynomial.js"));

const [file, layout, faceArg] = process.argv.slice(2);
const t0 = performance.now();
const bytes = readFileSync(file);
let cube;
if (layout === "latlong") {
  cube = GetCubeMapTextureData(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), Number(faceArg));
} else {
  const u8 = new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const info = RGBE_ReadHeader(u8);
  const px = RGBE_ReadPixels(u8, info);
  const f = info.width / 3;
  // Vertical cross cells (col, row); the back face (row 3) is stored turned by 180 degrees.
  const cell = (cx, cy, rot) => {
    const out = new Float32Array(f * f * 3);
    for (let j = 0; j < f; j++) {
      for (let i = 0; i < f; i++) {
        const [x, y] = rot ? [cx * f + f - 1 - i, cy * f + f - 1 - j] : [cx * f + i, cy * f + j];
        const s = 3 * (y * info.width + x);
        out.set(px.subarray(s, s + 3), 3 * (j * f + i));
      }
    }
    return out;
  };
  cube = {
    size: f, format: 4, type: 1, gammaSpace: false,
    right: cell(2, 1), left: cell(0, 1), up: cell(1, 0), down: cell(1, 2), front: cell(1, 1), back: cell(1, 3, true),
  };
}
const t1 = performance.now();
const poly = CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial(cube);
const t2 = performance.now();
console.log(JSON.stringify({ decode_ms: t1 - t0, project_ms: t2 - t1, face: cube.size, x: poly.x.asArray() }));
