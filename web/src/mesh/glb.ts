// A minimal glTF 2.0 reader: .glb (binary container) or .gltf with its
// buffers embedded as data: URIs. Reads what a diffuse preview needs:
// triangle primitives' POSITION, NORMAL (computed when absent),
// TEXCOORD_0, indices, the material's baseColorFactor and, where the
// image is embedded, its baseColorTexture; node transforms (matrix or
// TRS) are applied. Spec: Khronos glTF 2.0, sections 3.6 (accessors),
// 3.7 (geometry), 3.9 (materials), 4.4 (GLB file format).
//
// Every failure throws an Error with a one-line message naming the file.

import { type Mesh, type MeshPart, bounds } from './types';

type Json = Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any

const GLB_MAGIC = 0x46546c67; // "glTF"
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const CHUNK_BIN = 0x004e4942; // "BIN\0"

const COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT4: 16 };
const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };

/** Parsed container: the JSON document and its buffers. */
export interface GltfDoc {
  json: Json;
  buffers: Uint8Array[];
}

/** Splits a .glb or decodes a .gltf (JSON with data: URIs). */
export function readContainer(bytes: Uint8Array, name: string): GltfDoc {
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length >= 12 && dv.getUint32(0, true) === GLB_MAGIC) {
    const version = dv.getUint32(4, true);
    if (version !== 2) throw new Error(`${name}: glTF binary version ${version}, only version 2 is read`);
    const total = Math.min(dv.getUint32(8, true), bytes.length);
    let off = 12;
    let json: Json | null = null;
    let bin: Uint8Array | null = null;
    while (off + 8 <= total) {
      const len = dv.getUint32(off, true);
      const type = dv.getUint32(off + 4, true);
      const start = off + 8;
      if (start + len > total) throw new Error(`${name}: GLB chunk runs past the end of the file`);
      const chunk = bytes.subarray(start, start + len);
      if (type === CHUNK_JSON && !json) json = parseJson(new TextDecoder().decode(chunk), name);
      else if (type === CHUNK_BIN && !bin) bin = chunk;
      off = start + len + ((4 - (len % 4)) % 4);
    }
    if (!json) throw new Error(`${name}: GLB file has no JSON chunk`);
    const buffers = (json.buffers ?? []).map((b: Json, i: number) => {
      if (b.uri === undefined) {
        if (!bin) throw new Error(`${name}: buffer ${i} refers to a BIN chunk the file does not have`);
        return bin;
      }
      return dataUri(b.uri, name, i);
    });
    return { json, buffers };
  }
  const text = new TextDecoder().decode(bytes);
  if (!text.trimStart().startsWith('{')) throw new Error(`${name}: neither a GLB file nor glTF JSON`);
  const json = parseJson(text, name);
  const buffers = (json.buffers ?? []).map((b: Json, i: number) => dataUri(b.uri, name, i));
  return { json, buffers };
}

function parseJson(text: string, name: string): Json {
  try {
    const v = JSON.parse(text);
    if (typeof v !== 'object' || v === null) throw new Error('not an object');
    return v;
  } catch (e) {
    throw new Error(`${name}: glTF JSON does not parse (${(e as Error).message})`);
  }
}

function dataUri(uri: unknown, name: string, i: number): Uint8Array {
  if (typeof uri !== 'string') throw new Error(`${name}: buffer ${i} has no data`);
  const m = /^data:[^;,]*;base64,(.*)$/s.exec(uri);
  if (!m) throw new Error(`${name}: buffer ${i} is the external file '${uri}'; drop a .glb (everything in one file) instead`);
  const bin = atob(m[1]);
  const out = new Uint8Array(bin.length);
  for (let k = 0; k < bin.length; k++) out[k] = bin.charCodeAt(k);
  return out;
}

/** Reads accessor `idx` as floats (normalized integers scaled to [0,1] or
 *  [-1,1], glTF 3.11) with `want` components per element. */
export function readAccessor(doc: GltfDoc, idx: number, name: string, want?: number): { data: Float64Array; count: number; comps: number } {
  const acc = doc.json.accessors?.[idx];
  if (!acc) throw new Error(`${name}: accessor ${idx} does not exist`);
  const comps = COMPONENTS[acc.type];
  const size = COMPONENT_BYTES[acc.componentType];
  if (!comps || !size) throw new Error(`${name}: accessor ${idx} has an unknown type ${acc.type}/${acc.componentType}`);
  if (want !== undefined && comps !== want) throw new Error(`${name}: accessor ${idx} is ${acc.type}, expected ${want} components`);
  const count: number = acc.count;
  const data = new Float64Array(count * comps);
  if (acc.bufferView === undefined) return { data, count, comps }; // all zeros (sparse-only not read)
  if (acc.sparse) throw new Error(`${name}: sparse accessors are not supported`);
  const view = doc.json.bufferViews?.[acc.bufferView];
  if (!view) throw new Error(`${name}: bufferView ${acc.bufferView} does not exist`);
  const buf = doc.buffers[view.buffer];
  if (!buf) throw new Error(`${name}: buffer ${view.buffer} does not exist`);
  const stride = view.byteStride ?? comps * size;
  const base = (view.byteOffset ?? 0) + (acc.byteOffset ?? 0);
  const last = base + (count - 1) * stride + comps * size;
  if (count > 0 && (last > buf.length || last > (view.byteOffset ?? 0) + view.byteLength))
    throw new Error(`${name}: accessor ${idx} reads past the end of its buffer`);
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const norm = acc.normalized === true;
  for (let i = 0; i < count; i++)
    for (let c = 0; c < comps; c++) {
      const o = base + i * stride + c * size;
      let v: number;
      switch (acc.componentType) {
        case 5126: v = dv.getFloat32(o, true); break;
        case 5125: v = dv.getUint32(o, true); break;
        case 5123: v = dv.getUint16(o, true); if (norm) v /= 65535; break;
        case 5122: v = dv.getInt16(o, true); if (norm) v = Math.max(v / 32767, -1); break;
        case 5121: v = dv.getUint8(o); if (norm) v /= 255; break;
        default: v = dv.getInt8(o); if (norm) v = Math.max(v / 127, -1); break;
      }
      data[i * comps + c] = v;
    }
  return { data, count, comps };
}

type M4 = number[]; // column-major 16, as glTF stores node.matrix

const I4: M4 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function mulM4(a: M4, b: M4): M4 {
  const o = new Array(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) o[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return o;
}

/** A node's local matrix: `matrix`, or T * R * S (glTF 3.5.2). */
export function nodeMatrix(n: Json): M4 {
  if (Array.isArray(n.matrix) && n.matrix.length === 16) return n.matrix.map(Number);
  const [tx, ty, tz] = n.translation ?? [0, 0, 0];
  const [x, y, z, w] = n.rotation ?? [0, 0, 0, 1];
  const [sx, sy, sz] = n.scale ?? [1, 1, 1];
  // Unit quaternion to rotation matrix, columns scaled by S.
  const r = [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y),
  ];
  return [r[0] * sx, r[1] * sx, r[2] * sx, 0, r[3] * sy, r[4] * sy, r[5] * sy, 0, r[6] * sz, r[7] * sz, r[8] * sz, 0, tx, ty, tz, 1];
}

/** Geometry of a glTF file, without decoding any image (testable in node).
 *  `images[i]` of a part is the glTF image index of its base colour. */
export function parseGeometry(bytes: Uint8Array, name: string): { parts: (MeshPart & { image?: number })[]; doc: GltfDoc } {
  const doc = readContainer(bytes, name);
  const j = doc.json;
  const parts: (MeshPart & { image?: number })[] = [];
  const visit = (ni: number, parent: M4, depth: number) => {
    const node = j.nodes?.[ni];
    if (!node || depth > 64) return;
    const m = mulM4(parent, nodeMatrix(node));
    if (node.mesh !== undefined) {
      const mesh = j.meshes?.[node.mesh];
      if (!mesh) throw new Error(`${name}: node ${ni} refers to a missing mesh`);
      for (const prim of mesh.primitives ?? []) {
        const p = primitive(doc, prim, m, name);
        if (p) parts.push(p);
      }
    }
    for (const c of node.children ?? []) visit(c, m, depth + 1);
  };
  const scene = j.scenes?.[j.scene ?? 0];
  const roots: number[] = scene?.nodes ?? (j.nodes ?? []).map((_: Json, i: number) => i);
  for (const r of roots) visit(r, I4, 0);
  if (parts.length === 0) throw new Error(`${name}: no triangle meshes found`);
  return { parts, doc };
}

function primitive(doc: GltfDoc, prim: Json, m: M4, name: string): (MeshPart & { image?: number }) | null {
  const mode = prim.mode ?? 4;
  if (mode !== 4) return null; // only triangle lists are drawn
  const attrs = prim.attributes ?? {};
  if (attrs.POSITION === undefined) return null;
  const pos = readAccessor(doc, attrs.POSITION, name, 3);
  const n = pos.count;
  let indices: Uint32Array;
  if (prim.indices !== undefined) {
    const ix = readAccessor(doc, prim.indices, name, 1);
    indices = Uint32Array.from(ix.data);
    for (const i of indices) if (i >= n) throw new Error(`${name}: index ${i} is past the ${n} vertices`);
  } else {
    indices = Uint32Array.from({ length: n - (n % 3) }, (_, i) => i);
  }
  const positions = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const x = pos.data[3 * i], y = pos.data[3 * i + 1], z = pos.data[3 * i + 2];
    for (let r = 0; r < 3; r++) positions[3 * i + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
  }
  let normals: Float32Array;
  if (attrs.NORMAL !== undefined) {
    const nr = readAccessor(doc, attrs.NORMAL, name, 3);
    const nm = normalMat(m);
    normals = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) {
      const x = nr.data[3 * i], y = nr.data[3 * i + 1], z = nr.data[3 * i + 2];
      const v = [0, 1, 2].map((r) => nm[r][0] * x + nm[r][1] * y + nm[r][2] * z);
      const l = Math.hypot(v[0], v[1], v[2]) || 1;
      normals.set([v[0] / l, v[1] / l, v[2] / l], 3 * i);
    }
  } else {
    normals = vertexNormals(positions, indices);
  }
  if (det3(m) < 0) {
    // A mirroring node flips the winding; swap two corners so front faces
    // stay counter-clockwise (the shader decides sides from the winding).
    for (let t = 0; t + 2 < indices.length; t += 3) [indices[t + 1], indices[t + 2]] = [indices[t + 2], indices[t + 1]];
  }
  const uvs = new Float32Array(2 * n);
  if (attrs.TEXCOORD_0 !== undefined) {
    const uv = readAccessor(doc, attrs.TEXCOORD_0, name, 2);
    uvs.set(uv.data);
  }
  const mat = prim.material !== undefined ? doc.json.materials?.[prim.material] : undefined;
  const pbr = mat?.pbrMetallicRoughness ?? {};
  const f = pbr.baseColorFactor ?? [1, 1, 1, 1];
  const baseColor: [number, number, number, number] = [f[0], f[1], f[2], f[3]].map(Number) as [number, number, number, number];
  let image: number | undefined;
  const tex = pbr.baseColorTexture?.index;
  if (tex !== undefined && attrs.TEXCOORD_0 !== undefined) image = doc.json.textures?.[tex]?.source;
  return { positions, normals, uvs, indices, baseColor, image };
}

function det3(m: M4): number {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

/** Inverse transpose of the upper 3x3 of a column-major 4x4, row-major. */
function normalMat(m: M4): number[][] {
  const a = [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]];
  const c = (r: number, k: number) => {
    const rs = [0, 1, 2].filter((x) => x !== r), ks = [0, 1, 2].filter((x) => x !== k);
    const v = a[rs[0]][ks[0]] * a[rs[1]][ks[1]] - a[rs[0]][ks[1]] * a[rs[1]][ks[0]];
    return (r + k) % 2 ? -v : v;
  };
  return [0, 1, 2].map((r) => [0, 1, 2].map((k) => c(r, k))); // cofactors ~ inverse transpose up to 1/det
}

/** Area-weighted vertex normals (for primitives without NORMAL). */
export function vertexNormals(p: Float32Array, idx: Uint32Array): Float32Array {
  const out = new Float32Array(p.length);
  for (let t = 0; t + 2 < idx.length; t += 3) {
    const [a, b, c] = [idx[t], idx[t + 1], idx[t + 2]];
    const e1 = [0, 1, 2].map((k) => p[3 * b + k] - p[3 * a + k]);
    const e2 = [0, 1, 2].map((k) => p[3 * c + k] - p[3 * a + k]);
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    for (const v of [a, b, c]) for (let k = 0; k < 3; k++) out[3 * v + k] += n[k];
  }
  for (let i = 0; i < out.length; i += 3) {
    const l = Math.hypot(out[i], out[i + 1], out[i + 2]) || 1;
    out[i] /= l; out[i + 1] /= l; out[i + 2] /= l;
  }
  return out;
}

/** The embedded image `i` as bytes with its MIME type, if it is embedded. */
export function imageBytes(doc: GltfDoc, i: number): { bytes: Uint8Array; mime: string } | null {
  const img = doc.json.images?.[i];
  if (!img) return null;
  if (img.bufferView !== undefined) {
    const v = doc.json.bufferViews?.[img.bufferView];
    const buf = v && doc.buffers[v.buffer];
    if (!buf) return null;
    const off = v.byteOffset ?? 0;
    return { bytes: buf.subarray(off, off + v.byteLength), mime: img.mimeType ?? 'image/png' };
  }
  if (typeof img.uri === 'string' && img.uri.startsWith('data:')) {
    const mime = /^data:([^;,]*)/.exec(img.uri)?.[1] || 'image/png';
    return { bytes: dataUri(img.uri, 'image', i), mime };
  }
  return null;
}

/** Parses a glTF/GLB file into a mesh; base-colour images are decoded with
 *  createImageBitmap (browser only), an image that fails is left out. */
export async function loadGltf(bytes: Uint8Array, name: string): Promise<Mesh> {
  const { parts, doc } = parseGeometry(bytes, name);
  const cache = new Map<number, ImageBitmap | null>();
  for (const p of parts) {
    if (p.image === undefined) continue;
    if (!cache.has(p.image)) {
      const ib = imageBytes(doc, p.image);
      let bmp: ImageBitmap | null = null;
      if (ib && typeof createImageBitmap === 'function') {
        try {
          bmp = await createImageBitmap(new Blob([ib.bytes as BlobPart], { type: ib.mime }), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
        } catch {
          bmp = null;
        }
      }
      cache.set(p.image, bmp);
    }
    p.texture = cache.get(p.image) ?? null;
  }
  return { name, parts, box: bounds(parts) };
}
