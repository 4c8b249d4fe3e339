// Small matrix helpers. Matrices are row-major arrays of rows
// (m[row][col]) like sh9-render's math.rs; `toColumns` gives the
// column-major 16 floats WGSL mat4x4 and GLSL mat4 expect.

export type Vec3 = [number, number, number];
export type Mat4 = number[][];
export type Mat3 = number[][];

export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a: Vec3): number => Math.sqrt(dot(a, a));
export function normalize(a: Vec3): Vec3 {
  const l = length(a);
  return l > 0 ? scale(a, 1 / l) : [0, 0, 1];
}

export function identity4(): Mat4 {
  return [
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
}

export function mul4(a: Mat4, b: Mat4): Mat4 {
  const out = identity4();
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[i][k] * b[k][j];
      out[i][j] = s;
    }
  return out;
}

export function mul4Vec(m: Mat4, v: number[]): number[] {
  return [0, 1, 2, 3].map((i) => m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3] * v[3]);
}

/** Column-major 16 floats (WGSL / GLSL layout) of a row-major 4x4. */
export function toColumns(m: Mat4): Float32Array {
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) out[4 * c + r] = m[r][c];
  return out;
}

/** Row-major 3x3 from 9 numbers. */
export function mat3FromFlat(v: ArrayLike<number>): Mat3 {
  return [
    [v[0], v[1], v[2]],
    [v[3], v[4], v[5]],
    [v[6], v[7], v[8]],
  ];
}

export function mul3Vec(m: Mat3, v: Vec3): Vec3 {
  return [dot(m[0] as Vec3, v), dot(m[1] as Vec3, v), dot(m[2] as Vec3, v)];
}

export function transpose3(m: Mat3): Mat3 {
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => m[j][i]));
}

/** `a b` of two 3x3 matrices (apply `b` first). */
export function mul3(a: Mat3, b: Mat3): Mat3 {
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]));
}

/** Where the scene sits in the probe frame when it is drawn, `d_probe =
 *  PROBE_FROM_SCENE d_scene`: sh9::frame::PROBE_FROM_SCENE of the core (the
 *  README's "Rendering frame"), the same numbers, checked against
 *  tests/framing/cases.json by Rust and by math.test.ts. The scene's -Z,
 *  where the default camera looks, is the map's centre +z; X, Y are x, y.
 *  A mirror, its own inverse. */
export const PROBE_FROM_SCENE: Mat3 = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, -1],
];

/** The 4x4 of a uniform scale + translation (model matrix of a mesh). */
export function scaleTranslate(s: number, t: Vec3): Mat4 {
  return [
    [s, 0, 0, t[0]],
    [0, s, 0, t[1]],
    [0, 0, s, t[2]],
    [0, 0, 0, 1],
  ];
}

/** The normal matrix of `m` followed by PROBE_FROM_SCENE: object-space
 *  normals to the probe frame, in which sh9.wgsl evaluates E(n) (as
 *  sh9-render's `uniforms::probe_normal_matrix`). */
export function probeNormalMatrix(m: Mat4): Mat4 {
  const n = normalMatrix(m);
  const p = mul3(PROBE_FROM_SCENE, n.slice(0, 3).map((r) => r.slice(0, 3)));
  return [[...p[0], 0], [...p[1], 0], [...p[2], 0], [0, 0, 0, 1]];
}

/** Inverse transpose of the upper 3x3 of `m`, in a 4x4 (rest identity). */
export function normalMatrix(m: Mat4): Mat4 {
  const a = m[0][0], b = m[0][1], c = m[0][2];
  const d = m[1][0], e = m[1][1], f = m[1][2];
  const g = m[2][0], h = m[2][1], i = m[2][2];
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C;
  const s = det !== 0 ? 1 / det : 0;
  // Inverse = adj / det; its transpose is the cofactor matrix / det.
  return [
    [A * s, B * s, C * s, 0],
    [-(b * i - c * h) * s, (a * i - c * g) * s, -(a * h - b * g) * s, 0],
    [(b * f - c * e) * s, -(a * f - c * d) * s, (a * e - b * d) * s, 0],
    [0, 0, 0, 1],
  ];
}
