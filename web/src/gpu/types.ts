// What both renderers (WebGPU, WebGL2) draw, computed once per frame.

import { type Camera } from '../math/camera';
import { type Mat3, type Mat4 } from '../math/mat';
import { type Mesh } from '../mesh/types';

/** Tone-mapping codes of sh9.wgsl (TONEMAP_LINEAR, _REINHARD, _ACES). */
export const TONEMAPS = { linear: 0, reinhard: 1, aces: 2 } as const;
export type ToneMapName = keyof typeof TONEMAPS;

/** FLAG_SRGB_IN_SHADER of sh9.wgsl: the canvases are not sRGB formats. */
export const FLAG_SRGB_IN_SHADER = 2;
/** FLAG_MIRRORED of sh9.wgsl. */
export const FLAG_MIRRORED = 1;

export interface Frame {
  width: number;
  height: number;
  camera: Camera;
  viewProj: Mat4;
  model: Mat4;
  /** Three RH2001 eq. 12 matrices (R, G, B), each 4x4 row-major: 48 numbers. */
  irradiance: Float64Array | number[];
  exposure: number;
  tonemap: number;
  /** R of the environment rotation (a feature at v appears at R v). */
  envRotation: Mat3;
  showBackground: boolean;
  /** Display colour (linear, before tone mapping) when there is no background. */
  clear: [number, number, number];
  /** WebGPU: light from coefficients on the GPU instead of `irradiance`:
   *  the map's GPU projection (`'projected'`) or the page's edited values
   *  (27 numbers), turned on the GPU by `rotation` (project.wgsl's Rotation
   *  uniform, sh9-wasm's rotationUniform). WebGL2 ignores it. */
  gpuLighting?: { source: 'projected' | Float64Array; rotation: Float32Array };
}

/** A map projected on the GPU: fenced wall time, and the coefficients read
 *  back for display (27, coefficient-major) with their solid-angle sum. */
export interface GpuProjected {
  ms: number;
  coeffs: Float64Array;
  solidAngle: number;
}

export interface Renderer {
  readonly kind: 'webgpu' | 'webgl2';
  /** Adapter / GL renderer description, for the page's status line. */
  readonly description: string;
  /** The environment as a latlong, RGBA f32, row 0 at the top. */
  setEnvironment(rgba: Float32Array, width: number, height: number): void;
  setMesh(mesh: Mesh): void;
  render(frame: Frame): void;
  /** Resolves when the last frame is on the canvas. */
  idle(): Promise<void>;
  /** Renders a frame and reads it back (RGBA8, row 0 at the top). */
  capture(frame: Frame): Promise<{ width: number; height: number; data: Uint8Array }>;
  /** Called with a message when the device is lost (WebGPU). */
  onLost?: (msg: string) => void;
}

/** Ray basis for the background lookup: `d = forward + nx*tan*aspect*right + ny*tan*up`. */
export function rayBasis(c: Camera): { right: number[]; up: number[]; forward: number[]; tanHalf: number } {
  return { right: c.right, up: c.up, forward: c.forward, tanHalf: Math.tan((c.fovYDeg * Math.PI) / 360) };
}
