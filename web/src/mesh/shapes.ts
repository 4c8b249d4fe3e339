// Built-in objects: the unit sphere the paper's figures light, and a torus
// (shows self-facing normals the sphere lacks).

import { type Mesh, type MeshPart } from './types';

const WHITE: [number, number, number, number] = [1, 1, 1, 1];

/** UV sphere of radius 1: `seg` columns, `seg / 2` rows, normal = position. */
export function sphere(seg = 96): Mesh {
  const rows = Math.max(2, Math.floor(seg / 2));
  const cols = Math.max(3, seg);
  const n = (rows + 1) * (cols + 1);
  const positions = new Float32Array(3 * n);
  const uvs = new Float32Array(2 * n);
  let k = 0;
  for (let j = 0; j <= rows; j++) {
    const theta = (Math.PI * j) / rows;
    for (let i = 0; i <= cols; i++) {
      const phi = (2 * Math.PI * i) / cols;
      positions.set([Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)], 3 * k);
      uvs.set([i / cols, j / rows], 2 * k);
      k++;
    }
  }
  const indices = grid(rows, cols);
  const part: MeshPart = { positions, normals: positions.slice(), uvs, indices, baseColor: WHITE };
  return { name: 'sphere', parts: [part], box: { min: [-1, -1, -1], max: [1, 1, 1] } };
}

/** Torus around +y, major radius 0.7, minor 0.3 (outer radius 1). */
export function torus(seg = 96): Mesh {
  const rows = Math.max(3, Math.floor(seg / 2));
  const cols = Math.max(3, seg);
  const R = 0.7, r = 0.3;
  const n = (rows + 1) * (cols + 1);
  const positions = new Float32Array(3 * n);
  const normals = new Float32Array(3 * n);
  const uvs = new Float32Array(2 * n);
  let k = 0;
  for (let j = 0; j <= rows; j++) {
    // v decreasing with j runs down the outer side, like the sphere's rows,
    // so the triangles are counter-clockwise seen from outside.
    const v = -(2 * Math.PI * j) / rows;
    for (let i = 0; i <= cols; i++) {
      const u = (2 * Math.PI * i) / cols;
      const nrm = [Math.cos(v) * Math.sin(u), Math.sin(v), Math.cos(v) * Math.cos(u)];
      positions.set([(R + r * Math.cos(v)) * Math.sin(u), r * Math.sin(v), (R + r * Math.cos(v)) * Math.cos(u)], 3 * k);
      normals.set(nrm, 3 * k);
      uvs.set([i / cols, j / rows], 2 * k);
      k++;
    }
  }
  const part: MeshPart = { positions, normals, uvs, indices: grid(rows, cols), baseColor: WHITE };
  return { name: 'torus', parts: [part], box: { min: [-1, -0.3, -1], max: [1, 0.3, 1] } };
}

/** Two triangles per cell of a (rows x cols) vertex grid with a seam column. */
function grid(rows: number, cols: number): Uint32Array {
  const out = new Uint32Array(6 * rows * cols);
  let k = 0;
  for (let j = 0; j < rows; j++)
    for (let i = 0; i < cols; i++) {
      const a = j * (cols + 1) + i, b = a + 1, c = a + cols + 1, d = c + 1;
      out.set([a, c, b, b, c, d], k);
      k += 6;
    }
  return out;
}
