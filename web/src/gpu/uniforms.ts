// The uniform buffers both renderers upload: sh9.wgsl's `Uniforms` and
// background.wgsl's `Params`, packed as the WGSL structs lay them out (the
// GLSL blocks naga writes for WebGL2 are the same std140 layout).
// web/test/unit/uniforms.test.ts checks every offset below against
// uniforms.gen.json, which crates/sh9-shadergen writes from naga's layout of
// the WGSL.

import { PROBE_FROM_SCENE, mul3, probeNormalMatrix, toColumns, transpose3 } from '../math/mat';
import { FLAG_MIRRORED, FLAG_SRGB_IN_SHADER, type Frame, rayBasis } from './types';

/** Byte size of sh9.wgsl's Uniforms (see the table in its header). */
export const UNIFORM_BYTES = 416;
/** Byte offset of irr_r in sh9.wgsl's Uniforms: the three irradiance
 *  matrices (192 bytes) follow the three 4x4 transforms. */
export const UNIFORM_MATRICES_OFFSET = 192;
/** Byte size of background.wgsl's Params: seven vec4s. */
export const PARAMS_BYTES = 7 * 16;

/** Packs sh9.wgsl's Uniforms: matrices as columns at 0/64/128, the three
 *  irradiance matrices at 192/256/320, base_color at 384, exposure (f32)
 *  at 400, tonemap (u32) at 404, flags (u32) at 408. */
export function packUniforms(f: Frame, baseColor: readonly number[], flags: number): ArrayBuffer {
  const buf = new ArrayBuffer(UNIFORM_BYTES);
  const fl = new Float32Array(buf);
  const u32 = new Uint32Array(buf);
  fl.set(toColumns(f.viewProj), 0);
  fl.set(toColumns(f.model), 16);
  // Normals reach the shader in the probe frame (the scene's -Z is +z).
  fl.set(toColumns(probeNormalMatrix(f.model)), 32);
  for (let ch = 0; ch < 3; ch++) {
    // Row-major from sh9::matrices; symmetric, so rows = columns.
    for (let i = 0; i < 16; i++) fl[48 + 16 * ch + i] = f.irradiance[16 * ch + i];
  }
  fl.set(baseColor.slice(0, 4), 96);
  fl[100] = f.exposure;
  u32[101] = f.tonemap;
  u32[102] = flags;
  u32[103] = 0;
  return buf;
}

/** Packs background.wgsl's Params: right, up, forward (xyz of vec4s at 0,
 *  16, 32; scene frame), the rows of R^T PROBE_FROM_SCENE at 48/64/80 (a
 *  camera ray into the probe frame, then into the unrotated map), and
 *  (width, height, tan(fov_y/2), aspect) at 96. */
export function packParams(f: Frame): Float32Array<ArrayBuffer> {
  const rb = rayBasis(f.camera);
  const rt = mul3(transpose3(f.envRotation), PROBE_FROM_SCENE);
  const params = new Float32Array(PARAMS_BYTES / 4);
  params.set([...rb.right, 0, ...rb.up, 0, ...rb.forward, 0], 0);
  params.set([...rt[0], 0, ...rt[1], 0, ...rt[2], 0], 12);
  params.set([f.width, f.height, rb.tanHalf, f.camera.aspect], 24);
  return params;
}

function det3(m: number[][]): number {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/** The surface's flags: the canvases are not sRGB formats, and a model
 *  matrix with a negative determinant mirrors the winding. */
export function surfaceFlags(f: Frame): number {
  return FLAG_SRGB_IN_SHADER | (det3(f.model) < 0 ? FLAG_MIRRORED : 0);
}
