// Messages between the page and its worker (worker.ts).

import type { GpuUploadData } from './gpu/project';

export interface MapInfo {
  name: string;
  format: string;
  width: number;
  height: number;
  layout: string;
  warnings: string[];
  /** Seconds the projection took in the worker (wasm, one thread). */
  projectMs: number;
  solidAngleSum: number;
}

/** Size of the irradiance maps the page shows (latlong, probe frame). */
export const IRR_W = 128;
export const IRR_H = 64;
/** Height of the background latlong (width = 2x). */
export const BG_H = 512;
/** Cells of the point-light grid for the exact irradiance (2n x n). */
export const LIGHT_GRID = 64;

/** `gpuMaxDim`: the page projects on the GPU too (WebGPU) and its textures
 *  take layers up to this size: the worker then sends the map as
 *  project.wgsl reads it (sh9-wasm's gpuUpload). */
export type Request =
  | { type: 'load'; id: number; bytes: ArrayBuffer; name: string; layout?: string; sanitize: boolean; maxPixels?: number; yaw: number; pitch: number; gpuMaxDim?: number }
  | { type: 'embedded'; id: number; yaw: number; pitch: number; gpuMaxDim?: number }
  | { type: 'exact'; id: number; yaw: number; pitch: number }
  | { type: 'bench'; id: number; bytes: ArrayBuffer; name: string; width: number; height: number; runs: number };

/** `gpu`: the map for the GPU projector, or `gpuNote`: why there is none. */
export type Reply =
  | { type: 'loaded'; id: number; info: MapInfo; coeffs: Float64Array; background: Float32Array; exact: Float32Array; gpu?: GpuUploadData; gpuNote?: string }
  | { type: 'exact'; id: number; exact: Float32Array; yaw: number; pitch: number }
  | { type: 'bench'; id: number; times: number[]; coeffs: Float64Array; decodeMs: number; resampleMs: number }
  | { type: 'error'; id: number; message: string };
