// The page's worker: decoding, projection and the exact irradiance map run
// here (wasm, one thread) so the page stays responsive while a map loads.

import { BG_H, IRR_H, IRR_W, LIGHT_GRID, type Reply, type Request } from './protocol';
import { EnvMap, type Lights, loadWasm } from './wasm';
import type { GpuUploadData } from './gpu/project';

let lights: Lights | null = null;

const post = (r: Reply, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(r, transfer);

/** The map as project.wgsl reads it, or why the GPU cannot project it. */
function gpuUpload(m: EnvMap, maxDim: number): { gpu?: GpuUploadData; gpuNote?: string } {
  try {
    const u = m.gpuUpload(maxDim);
    const gpu: GpuUploadData = { shape: u.shape as 'latlong' | 'cube', width: u.width, height: u.height, texels: u.texels, tableA: u.tableA, tableB: u.tableB };
    u.free();
    return { gpu };
  } catch (e) {
    return { gpuNote: e instanceof Error ? e.message : String(e) };
  }
}

function loaded(id: number, m: EnvMap, yaw: number, pitch: number, gpuMaxDim?: number): void {
  const t0 = performance.now();
  const p = m.project();
  const projectMs = performance.now() - t0;
  const background = m.displayLatlong(BG_H);
  const l = m.lights(LIGHT_GRID);
  const exact = l.exactMap(yaw, pitch, IRR_W, IRR_H);
  lights?.free();
  lights = l;
  const info = { name: m.name, format: m.format, width: m.width, height: m.height, layout: m.layout, warnings: m.warnings, projectMs, solidAngleSum: p[27] };
  const g = gpuMaxDim ? gpuUpload(m, gpuMaxDim) : {};
  m.free();
  const coeffs = Float64Array.from(p.subarray(0, 27));
  const transfer: Transferable[] = [background.buffer, exact.buffer];
  if (g.gpu) transfer.push(g.gpu.texels.buffer as ArrayBuffer, g.gpu.tableA.buffer as ArrayBuffer, g.gpu.tableB.buffer as ArrayBuffer);
  post({ type: 'loaded', id, info, coeffs, background, exact, ...g }, transfer);
}

async function handle(req: Request): Promise<void> {
  await loadWasm();
  switch (req.type) {
    case 'load': {
      const m = EnvMap.decode(new Uint8Array(req.bytes), req.name, req.layout, req.sanitize, req.maxPixels);
      loaded(req.id, m, req.yaw, req.pitch, req.gpuMaxDim);
      break;
    }
    case 'embedded':
      loaded(req.id, EnvMap.embedded(), req.yaw, req.pitch, req.gpuMaxDim);
      break;
    case 'exact': {
      if (!lights) throw new Error('no map loaded');
      const exact = lights.exactMap(req.yaw, req.pitch, IRR_W, IRR_H);
      post({ type: 'exact', id: req.id, exact, yaw: req.yaw, pitch: req.pitch }, [exact.buffer]);
      break;
    }
    case 'bench': {
      let t = performance.now();
      const m = EnvMap.decode(new Uint8Array(req.bytes), req.name, undefined, false);
      const decodeMs = performance.now() - t;
      t = performance.now();
      const big = m.resampled(req.width, req.height);
      const resampleMs = performance.now() - t;
      m.free();
      const times: number[] = [];
      let p: Float64Array = new Float64Array(28);
      for (let i = 0; i < req.runs; i++) {
        t = performance.now();
        p = big.project();
        times.push(performance.now() - t);
      }
      big.free();
      post({ type: 'bench', id: req.id, times, coeffs: Float64Array.from(p.subarray(0, 27)), decodeMs, resampleMs });
      break;
    }
  }
}

// One request at a time, in order (the page drops stale replies by id).
let queue: Promise<void> = Promise.resolve();
self.onmessage = (ev: MessageEvent<Request>) => {
  const req = ev.data;
  queue = queue.then(() =>
    handle(req).catch((e: unknown) => post({ type: 'error', id: req.id, message: e instanceof Error ? e.message : String(e) })),
  );
};
