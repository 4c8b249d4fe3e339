// Messages between the page and its worker (worker.ts).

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

export type Request =
  | { type: 'load'; id: number; bytes: ArrayBuffer; name: string; layout?: string; sanitize: boolean; maxPixels?: number; yaw: number; pitch: number }
  | { type: 'embedded'; id: number; yaw: number; pitch: number }
  | { type: 'exact'; id: number; yaw: number; pitch: number }
  | { type: 'bench'; id: number; bytes: ArrayBuffer; name: string; width: number; height: number; runs: number };

export type Reply =
  | { type: 'loaded'; id: number; info: MapInfo; coeffs: Float64Array; background: Float32Array; exact: Float32Array }
  | { type: 'exact'; id: number; exact: Float32Array; yaw: number; pitch: number }
  | { type: 'bench'; id: number; times: number[]; coeffs: Float64Array; decodeMs: number; resampleMs: number }
  | { type: 'error'; id: number; message: string };
