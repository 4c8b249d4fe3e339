// The viewer's state and what follows from it: coefficients as loaded and
// as edited, the rotation, the view settings; `update()` pushes a change to
// the renderer, the irradiance maps, the warning and the export text.

import { type Orbit, defaultOrbit, projection, resolve, view } from './math/camera';
import { identity4, mat3FromFlat, mul4 } from './math/mat';
import { type Mesh } from './mesh/types';
import { sphere, torus } from './mesh/shapes';
import { type Frame, type GpuProjected, type Renderer, TONEMAPS, type ToneMapName } from './gpu/types';
import { IRR_H, IRR_W, type MapInfo } from './protocol';
import { errorStats, matrices, rotateCoeffs, rotationMatrix, rotationUniform, shIrradianceMap } from './wasm';

export type ObjectKind = 'sphere' | 'torus' | 'mesh';

export class App {
  renderer!: Renderer;
  orbit: Orbit = defaultOrbit();
  /** Coefficients of the loaded map (raw L_lm, probe frame), 27 numbers. */
  original: Float64Array = new Float64Array(27);
  /** As edited in the table. */
  coeffs: Float64Array = new Float64Array(27);
  info: MapInfo | null = null;
  yaw = 0;
  pitch = 0;
  exposureStops = 0;
  tonemap: ToneMapName = 'aces';
  showBackground = true;
  object: ObjectKind = 'sphere';
  meshes: Record<ObjectKind, Mesh | null> = { sphere: sphere(), torus: torus(), mesh: null };
  /** Exact irradiance of the rotated map, and the rotation it was made for. */
  exact: Float32Array | null = null;
  exactFor = { yaw: 0, pitch: 0 };
  /** The current map's GPU projection (WebGPU), once it has run. */
  gpuProjection: GpuProjected | null = null;
  /** Whether the renderer lights from coefficients on the GPU (WebGPU with
   *  a projector); false: the CPU matrices (WebGL2). */
  gpuLighting = false;
  /** Latest derived values (for the page and the tests). */
  effective: Float64Array = new Float64Array(27);
  shMap: Float32Array = new Float32Array(3 * IRR_W * IRR_H);
  /** Luminance |E_sh - E| over the total intensity Phi (as `sh9 compare`). */
  stats = { mean: 0, max: 0, min: [0, 0, 0] };
  private frameQueued = false;

  get exposure(): number {
    return Math.pow(2, this.exposureStops);
  }

  setRenderer(r: Renderer): void {
    this.renderer = r;
    r.setMesh(this.meshes[this.object]!);
  }

  setObject(k: ObjectKind): void {
    const m = this.meshes[k];
    if (!m) return;
    this.object = k;
    this.renderer.setMesh(m);
    this.requestFrame();
  }

  /** Recomputes everything that follows from the coefficients or rotation. */
  lightingChanged(): void {
    this.effective = Float64Array.from(rotateCoeffs(this.coeffs, this.yaw, this.pitch));
    this.shMap = shIrradianceMap(this.effective, IRR_W, IRR_H);
    if (this.exact) {
      const s = errorStats(this.shMap, this.exact, IRR_W, IRR_H, this.effective);
      this.stats = { mean: s[0], max: s[1], min: [s[2], s[3], s[4]] };
    }
    this.requestFrame();
  }

  requestFrame(): void {
    if (this.frameQueued) return;
    this.frameQueued = true;
    requestAnimationFrame(() => {
      this.frameQueued = false;
      this.draw();
    });
  }

  canvas(): HTMLCanvasElement {
    return document.getElementById('view') as HTMLCanvasElement;
  }

  frame(): Frame {
    const c = this.canvas();
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    const mesh = this.meshes[this.object]!;
    const cam = resolve(this.orbit, mesh.box, w, h);
    return {
      width: w,
      height: h,
      camera: cam,
      viewProj: mul4(projection(cam), view(cam)),
      model: identity4(),
      irradiance: matrices(this.effective),
      exposure: this.exposure,
      tonemap: TONEMAPS[this.tonemap],
      envRotation: mat3FromFlat(rotationMatrix(this.yaw, this.pitch)),
      showBackground: this.showBackground,
      clear: [0.16, 0.17, 0.19],
      gpuLighting: this.gpuLighting ? { source: this.lightSource(), rotation: Float32Array.from(rotationUniform(this.yaw, this.pitch)) } : undefined,
    };
  }

  /** The GPU's own projection while the table holds the map's coefficients
   *  unedited; the edited values once the user changes them. */
  private lightSource(): 'projected' | Float64Array {
    const edited = this.coeffs.some((v, k) => v !== this.original[k]);
    return this.gpuProjection && !edited ? 'projected' : Float64Array.from(this.coeffs);
  }

  draw(): void {
    this.renderer.render(this.frame());
    document.body.dataset.frames = String(Number(document.body.dataset.frames ?? 0) + 1);
  }
}
