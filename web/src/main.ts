// Entry point: wires the page's controls to the App, the worker and the
// renderer. Every failure is shown in the page (#error) and the page keeps
// the last good state.

import { App, type ObjectKind } from './app';
import { backendParam, pickRenderer, readbackParam } from './gpu/pick';
import { loadGltf } from './mesh/glb';
import { BG_H, type Reply, type Request } from './protocol';
import { CoeffTable, type Mode, grey } from './ui/coeffTable';
import { ExportPanel } from './ui/exportPanel';
import { fmtPercent, fmtShort } from './ui/format';
import { drawIrradiance } from './ui/irrPanel';
import { clearError, errorText, showError, showWarnings } from './ui/messages';
import { attachOrbit } from './ui/orbit';
import { coeffNames, exportText, loadWasm, projectShaderConstants, version } from './wasm';
import { WebGpuRenderer } from './gpu/webgpu';
import type { GpuUploadData } from './gpu/project';
import { RingingPanel } from './ui/ringingPanel';

/** The export tabs: ids as crates/sh9-export's Format::from_name knows them,
 *  plus sh9's own JSON document (schema sh9.coeffs/1). */
const EXPORT_FORMATS = [
  { id: 'threejs', label: 'three.js' },
  { id: 'babylon', label: 'Babylon.js' },
  { id: 'gltf', label: 'glTF' },
  { id: 'json', label: 'JSON' },
  { id: 'glsl', label: 'GLSL' },
  { id: 'wgsl', label: 'WGSL' },
];

const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;

const app = new App();
let table: CoeffTable;
let exporter: ExportPanel;
let ringing: RingingPanel;
let worker: Worker;
let nextId = 1;
let pendingLoad = 0;
let pendingExact = 0;
let onlySnapshot: { i: number; coeffs: Float64Array } | null = null;
let exactTimer = 0;
const benchWaiters = new Map<number, (r: Reply) => void>();

/** Times the worker's projection of `bytes` resampled to width x height
 *  (the benchmark in docs/viewer.md; web/bench/bench.mjs calls it). */
function bench(bytes: ArrayBuffer, name: string, width: number, height: number, runs: number): Promise<Reply> {
  return new Promise((resolve) => {
    const id = nextId++;
    benchWaiters.set(id, resolve);
    send({ type: 'bench', id, bytes, name, width, height, runs }, [bytes]);
  });
}

function setBusy(b: boolean): void {
  $('busy').hidden = !b;
  document.body.dataset.state = b ? 'loading' : 'ready';
}

function send(req: Request, transfer: Transferable[] = []): void {
  worker.postMessage(req, transfer);
}

function startWorker(): void {
  worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
  worker.onmessage = (ev: MessageEvent<Reply>) => onReply(ev.data);
  worker.onerror = (ev) => {
    showError(`worker failed: ${ev.message}`);
    setBusy(false);
  };
}

function onReply(r: Reply): void {
  switch (r.type) {
    case 'loaded': {
      if (r.id !== pendingLoad) return;
      app.info = r.info;
      app.original = r.coeffs;
      app.coeffs = Float64Array.from(r.coeffs);
      app.exact = r.exact;
      app.exactFor = { yaw: app.yaw, pitch: app.pitch };
      startGpuProjection(r.id, r.gpu, r.gpuNote);
      onlySnapshot = null;
      table.setOnly(null);
      app.renderer.setEnvironment(r.background, 2 * BG_H, BG_H);
      autoExposure();
      const l00 = Math.max(Math.abs(r.coeffs[0]), Math.abs(r.coeffs[1]), Math.abs(r.coeffs[2]));
      table.setRange(1.5 * l00);
      showWarnings(r.info.warnings);
      clearError();
      const i = r.info;
      $('map-info').textContent = `${i.name}: ${i.format}, ${i.width}x${i.height} ${i.layout}; projected in ${i.projectMs.toFixed(1)} ms (wasm, one thread); solid angle sum ${i.solidAngleSum.toFixed(6)} (4π = 12.566371)`;
      document.body.dataset.map = i.name;
      refresh();
      setBusy(false);
      break;
    }
    case 'exact':
      if (r.id !== pendingExact) return;
      app.exact = r.exact;
      app.exactFor = { yaw: r.yaw, pitch: r.pitch };
      refresh();
      break;
    case 'error': {
      if (r.id === pendingLoad) setBusy(false);
      showError(r.message);
      if (/unreachable|RuntimeError/.test(r.message)) {
        // A trap leaves the wasm instance unusable: start a fresh worker.
        worker.terminate();
        startWorker();
      }
      break;
    }
    case 'bench':
      benchWaiters.get(r.id)?.(r);
      benchWaiters.delete(r.id);
      break;
  }
}

/** The WebGPU renderer when it can project maps (project.wgsl), else null. */
function gpuRenderer(): WebGpuRenderer | null {
  const r = app.renderer;
  return r instanceof WebGpuRenderer && r.canProject ? r : null;
}

/** Relative L2 distance of two 27-number coefficient sets (b the reference). */
function relL2(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let num = 0, den = 0;
  for (let k = 0; k < 27; k++) {
    num += (a[k] - b[k]) ** 2;
    den += b[k] ** 2;
  }
  return Math.sqrt(num / den);
}

/** Under WebGPU: projects the new map with project.wgsl and, when it is
 *  done, lights from the GPU's coefficients. The table keeps the wasm f64
 *  projection (what `sh9 coeffs` prints); the line under it shows the GPU's
 *  time and its distance from the table, and the GPU values themselves. */
function startGpuProjection(id: number, up: GpuUploadData | undefined, note: string | undefined): void {
  const g = gpuRenderer();
  if (!g) return;
  app.gpuProjection = null;
  g.forgetProjection();
  const el = $('gpu-info');
  el.hidden = false;
  document.body.dataset.projection = 'pending';
  if (!up) {
    el.textContent = `not projected on the GPU: ${note ?? 'no upload'}; the lighting uses the wasm projection above`;
    document.body.dataset.projection = 'wasm';
    return;
  }
  el.textContent = 'projecting on the GPU…';
  const cpu = Float64Array.from(app.original);
  g.project(up).then(
    (p) => {
      if (id !== pendingLoad) return;
      app.gpuProjection = p;
      const e = relL2(p.coeffs, cpu);
      const sh = up.shape === 'cube' ? `6 x ${up.width}²` : `${up.width}x${up.height}`;
      el.textContent = `projected on the GPU too (WebGPU compute, sh9-render's project.wgsl, ${sh}): ${p.ms.toFixed(1)} ms upload to completion; relative L2 from the table ${e.toExponential(1)}; the lighting and the rotation sliders use the GPU's coefficients.`;
      el.title = `GPU L_lm (R, G, B): ${Array.from({ length: 9 }, (_, k) => `${coeffNames()[k]} ${[0, 1, 2].map((c) => fmtShort(p.coeffs[3 * k + c], 7)).join(' ')}`).join('; ')}`;
      document.body.dataset.gpuCoeffs = JSON.stringify(Array.from(p.coeffs));
      document.body.dataset.gpuProjectMs = String(p.ms);
      document.body.dataset.projection = 'gpu';
      app.requestFrame();
    },
    (err: unknown) => {
      if (id !== pendingLoad) return;
      el.textContent = `the GPU projection failed (${errorText(err)}); the lighting uses the wasm projection above`;
      document.body.dataset.projection = 'wasm';
    },
  );
}

/** Exposure so that a white diffuse sphere under L00 alone shows about 0.5:
 *  its radiance is E / pi = A0 L00 Y00 / pi = L00 / (2 sqrt(pi)). */
function autoExposure(): void {
  const c = app.original;
  const mean = grey(c[0], c[1], c[2]) / (2 * Math.sqrt(Math.PI));
  const stops = mean > 0 ? Math.round(10 * Math.log2(0.5 / mean)) / 10 : 0;
  app.exposureStops = Math.max(-10, Math.min(10, stops));
  ($('exposure') as HTMLInputElement).value = String(app.exposureStops);
  $('exposure-out').textContent = app.exposureStops.toFixed(1);
}

/** Everything after an edit: lighting, table, maps, warning, export. */
function refresh(): void {
  app.lightingChanged();
  table.show(app.coeffs);
  const tm = { linear: 0, reinhard: 1, aces: 2 }[app.tonemap];
  const rotated = app.exactFor.yaw === app.yaw && app.exactFor.pitch === app.pitch;
  drawIrradiance(app.shMap, app.exact, app.exposure, tm, 0.1);
  const s = app.stats;
  $('irr-stats').textContent = app.exact
    ? `nine-term vs exact: mean |ΔE| = ${fmtPercent(s.mean)}, max = ${fmtPercent(s.max)} of the total intensity Φ (as sh9 compare)${rotated ? '' : ' (exact map updating…)'}`
    : '';
  ringing.update(app.effective);
  exporter.refresh();
  document.body.dataset.revision = String(Number(document.body.dataset.revision ?? 0) + 1);
}

function scheduleExact(): void {
  clearTimeout(exactTimer);
  exactTimer = window.setTimeout(() => {
    pendingExact = nextId++;
    send({ type: 'exact', id: pendingExact, yaw: app.yaw, pitch: app.pitch });
  }, 120);
}

async function loadFile(file: File): Promise<void> {
  const name = file.name;
  try {
    const bytes = await file.arrayBuffer();
    if (/\.(glb|gltf)$/i.test(name)) {
      const mesh = await loadGltf(new Uint8Array(bytes), name);
      app.meshes.mesh = mesh;
      const opt = ($('object') as HTMLSelectElement).querySelector('option[value=mesh]') as HTMLOptionElement;
      opt.disabled = false;
      opt.textContent = `mesh: ${name}`;
      ($('object') as HTMLSelectElement).value = 'mesh';
      app.setObject('mesh');
      clearError();
      return;
    }
    loadBytes(bytes, name);
  } catch (e) {
    showError(errorText(e));
  }
}

/** The last map file given (kept so that a change of layout or of the
 *  NaN policy reads it again). */
let lastMap: { bytes: ArrayBuffer; name: string } | null = null;

function loadBytes(bytes: ArrayBuffer, name: string): void {
  lastMap = { bytes: bytes.slice(0), name };
  setBusy(true);
  pendingLoad = nextId++;
  const layout = ($('layout') as HTMLSelectElement).value || undefined;
  const sanitize = ($('sanitize') as HTMLInputElement).checked;
  // Empty or not a positive number: the decoder's default limit.
  const limit = Number(($('max-pixels') as HTMLInputElement).value);
  const maxPixels = Number.isFinite(limit) && limit >= 1 ? limit : undefined;
  send({ type: 'load', id: pendingLoad, bytes, name, layout, sanitize, maxPixels, yaw: app.yaw, pitch: app.pitch, gpuMaxDim: gpuRenderer()?.maxTextureDim }, [bytes]);
}

function onEdit(i: number, ch: number, v: number): void {
  for (const c of ch < 0 ? [0, 1, 2] : [ch]) app.coeffs[3 * i + c] = v;
  refresh();
}

function onOnly(i: number): void {
  if (onlySnapshot && onlySnapshot.i === i) {
    app.coeffs = onlySnapshot.coeffs;
    onlySnapshot = null;
    table.setOnly(null);
  } else {
    const base = onlySnapshot ? onlySnapshot.coeffs : Float64Array.from(app.coeffs);
    onlySnapshot = { i, coeffs: base };
    app.coeffs = new Float64Array(27);
    for (let c = 0; c < 3; c++) app.coeffs[3 * i + c] = base[3 * i + c];
    table.setOnly(i);
  }
  refresh();
}

function wireControls(): void {
  const input = (id: string) => $<HTMLInputElement>(id);
  input('file').addEventListener('change', () => {
    const f = input('file').files?.[0];
    if (f) void loadFile(f);
    input('file').value = '';
  });
  document.addEventListener('dragover', (e) => {
    e.preventDefault();
    document.body.classList.add('dragging');
  });
  document.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dragging');
    const f = e.dataTransfer?.files?.[0];
    if (f) void loadFile(f);
  });
  for (const id of ['layout', 'sanitize', 'max-pixels'])
    $(id).addEventListener('change', () => {
      if (lastMap) loadBytes(lastMap.bytes, lastMap.name);
    });
  input('exposure').addEventListener('input', () => {
    app.exposureStops = Number(input('exposure').value);
    $('exposure-out').textContent = app.exposureStops.toFixed(1);
    refresh();
  });
  $<HTMLSelectElement>('tonemap').addEventListener('change', () => {
    app.tonemap = $<HTMLSelectElement>('tonemap').value as typeof app.tonemap;
    refresh();
  });
  for (const id of ['yaw', 'pitch'] as const)
    input(id).addEventListener('input', () => {
      app[id] = Number(input(id).value);
      $(`${id}-out`).textContent = `${app[id]}°`;
      refresh();
      scheduleExact();
    });
  input('background').addEventListener('change', () => {
    app.showBackground = input('background').checked;
    app.requestFrame();
  });
  $<HTMLSelectElement>('object').addEventListener('change', () => app.setObject($<HTMLSelectElement>('object').value as ObjectKind));
  $('reset-view').addEventListener('click', () => {
    Object.assign(app.orbit, { yawDeg: 0, pitchDeg: 0, zoom: 1 });
    app.requestFrame();
  });
  $('reset').addEventListener('click', () => {
    app.coeffs = Float64Array.from(app.original);
    onlySnapshot = null;
    table.setOnly(null);
    refresh();
  });
  $('zero').addEventListener('click', () => {
    app.coeffs = new Float64Array(27);
    onlySnapshot = null;
    table.setOnly(null);
    refresh();
  });
  for (const r of document.querySelectorAll<HTMLInputElement>('input[name=mode]'))
    r.addEventListener('change', () => {
      const m = r.value as Mode;
      if (m === 'grey')
        // Grey mode edits one value per coefficient: start from the luminance.
        for (let i = 0; i < 9; i++) {
          const g = grey(app.coeffs[3 * i], app.coeffs[3 * i + 1], app.coeffs[3 * i + 2]);
          app.coeffs.fill(g, 3 * i, 3 * i + 3);
        }
      table.setMode(m);
      refresh();
    });
  new ResizeObserver(() => app.requestFrame()).observe(app.canvas());
}

/** The map to start with: the one `sh9 view FILE` serves at api/probe, else
 *  the embedded default (also what a plain static host gives). */
async function initialMap(): Promise<void> {
  try {
    const r = await fetch('api/probe');
    // 204: `sh9 view` was started without a map.
    if (r.status === 200) {
      const name = decodeURIComponent(r.headers.get('x-sh9-name') ?? 'probe');
      loadBytes(await r.arrayBuffer(), name);
      return;
    }
  } catch {
    // No server API (static files, file://): fall through.
  }
  setBusy(true);
  pendingLoad = nextId++;
  send({ type: 'embedded', id: pendingLoad, yaw: app.yaw, pitch: app.pitch, gpuMaxDim: gpuRenderer()?.maxTextureDim });
}

async function main(): Promise<void> {
  setBusy(true);
  await loadWasm();
  $('version').textContent = version();
  table = new CoeffTable($('coeff-table') as HTMLTableElement, coeffNames(), { onEdit, onOnly });
  ringing = new RingingPanel((c) => {
    app.coeffs = c;
    refresh();
  }, () => app.coeffs, () => ({ yaw: app.yaw, pitch: app.pitch }));
  exporter = new ExportPanel(EXPORT_FORMATS, (id) =>
    exportText(id, app.effective, app.info?.name ?? 'sh9 viewer', notes()),
  );
  const { renderer, note } = await pickRenderer(app.canvas(), backendParam(location.search), readbackParam(location.search), projectShaderConstants());
  app.setRenderer(renderer);
  app.gpuLighting = gpuRenderer() !== null;
  if (renderer instanceof WebGpuRenderer && renderer.projectorError) showError(`the GPU projector could not be built: ${renderer.projectorError}`);
  renderer.onLost = (m) => showError(m);
  document.body.dataset.backend = renderer.kind;
  $('status').textContent = `${renderer.kind === 'webgpu' ? 'WebGPU' : 'WebGL2'} — ${renderer.description}${note ? ` — ${note}` : ''}`;
  attachOrbit(app.canvas(), app.orbit, () => app.requestFrame());
  wireControls();
  startWorker();
  await initialMap();
}

/** Provenance lines for the exports. */
function notes(): string[] {
  const out: string[] = [];
  const edited = app.coeffs.some((v, k) => v !== app.original[k]);
  if (edited) out.push('coefficients edited in the sh9 viewer');
  if (app.yaw || app.pitch) out.push(`environment rotated: yaw ${app.yaw} deg about +y, then pitch ${app.pitch} deg about +x (R = Ry(yaw) Rx(pitch))`);
  return out;
}

main().catch((e) => {
  showError(`the viewer could not start: ${errorText(e)}`);
  document.body.dataset.state = 'failed';
});

// For the browser tests and the console.
/** The rendered view as the GPU made it (base64 RGBA8, row 0 at the top). */
async function capture(): Promise<{ width: number; height: number; rgba: string }> {
  const c = await app.renderer.capture(app.frame());
  let s = '';
  for (let i = 0; i < c.data.length; i += 0x8000) s += String.fromCharCode(...c.data.subarray(i, i + 0x8000));
  return { width: c.width, height: c.height, rgba: btoa(s) };
}

/** The coefficients the GPU shading last used (rotated on the GPU), read
 *  back, and how many frames were lit that way; null without a GPU path. */
async function gpuLit(): Promise<{ coeffs: number[]; frames: number } | null> {
  const g = gpuRenderer();
  if (!g) return null;
  await g.idle();
  return { coeffs: Array.from(await g.readLit()), frames: g.gpuLitFrames };
}

(window as unknown as { sh9: unknown }).sh9 = { app, fmtShort, bench, capture, gpuLit, idle: () => app.renderer.idle() };
