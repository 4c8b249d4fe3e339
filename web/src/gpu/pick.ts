// Chooses the renderer: WebGPU when available, else WebGL2. `?backend=webgpu`
// or `?backend=webgl2` forces one (and fails visibly if it is missing,
// rather than falling back: the browser test relies on that).

import { type Renderer } from './types';
import { WebGl2Renderer } from './webgl2';
import { WebGpuRenderer } from './webgpu';

export type Backend = 'auto' | 'webgpu' | 'webgl2';

export function backendParam(search: string): Backend {
  const b = new URLSearchParams(search).get('backend');
  return b === 'webgpu' || b === 'webgl2' ? b : 'auto';
}

/** `?present=readback`: see WebGpuRenderer.create. */
export function readbackParam(search: string): boolean {
  return new URLSearchParams(search).get('present') === 'readback';
}

/** `projectConstants`: sh9-wasm's projectShaderConstants(), so that a
 *  WebGPU renderer also projects maps on the GPU (project.wgsl). */
export async function pickRenderer(canvas: HTMLCanvasElement, want: Backend, readback = false, projectConstants?: string): Promise<{ renderer: Renderer; note: string }> {
  if (want === 'webgl2') return { renderer: new WebGl2Renderer(canvas), note: '' };
  try {
    return { renderer: await WebGpuRenderer.create(canvas, readback, projectConstants), note: '' };
  } catch (e) {
    if (want === 'webgpu') throw new Error(`WebGPU was asked for (?backend=webgpu) but is not usable: ${e instanceof Error ? e.message : e}`);
    // A canvas that tried WebGPU cannot switch context type: use a fresh one.
    const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
    canvas.replaceWith(fresh);
    return { renderer: new WebGl2Renderer(fresh), note: `WebGPU unavailable (${e instanceof Error ? e.message : e}); using WebGL2` };
  }
}
