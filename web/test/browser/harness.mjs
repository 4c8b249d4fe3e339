// Shared pieces of the browser tests: the sh9 binary, `sh9 view` servers on
// loopback, Debian's chromium through playwright-core, dropping files, and
// screenshots kept in web/test-artifacts/.
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:http';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { encodePng } from './png.mjs';

const here = dirname(fileURLToPath(import.meta.url));
export const repo = resolve(here, '../../..');
export const shared = resolve(repo, '../shared');
export const artifacts = resolve(repo, 'web/test-artifacts');
mkdirSync(artifacts, { recursive: true });

export const sh9Bin = process.env.SH9_BIN || join(repo, 'target/debug/sh9');

/** The document of `sh9 coeffs --json FILE`. */
export function cliDoc(file) {
  return JSON.parse(execFileSync(sh9Bin, ['coeffs', '--json', file], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }));
}

/** `sh9 coeffs --json FILE` -> 9 x 3 raw L_lm (probe frame). */
export function cliCoeffs(file) {
  return cliDoc(file).coefficients;
}

/** Starts `sh9 view [args]` on a free port; resolves to { url, proc, stop }. */
export function startServer(args = []) {
  return new Promise((ok, fail) => {
    const proc = spawn(sh9Bin, ['view', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    const timer = setTimeout(() => fail(new Error(`sh9 view did not print its address: ${out} ${err}`)), 20000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /serving (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
      if (m) {
        clearTimeout(timer);
        const stop = () =>
          new Promise((done) => {
            if (proc.exitCode !== null) return done({ code: proc.exitCode, stderr: err });
            proc.once('exit', (code, signal) => done({ code, signal, stderr: err }));
            proc.kill('SIGINT');
          });
        ok({ url: m[1], proc, stop, stderr: () => err });
      }
    });
    proc.stderr.on('data', (d) => (err += d));
    proc.on('exit', (code) => {
      clearTimeout(timer);
      fail(new Error(`sh9 view exited (${code}): ${err}`));
    });
  });
}

/** Serves web/dist as plain static files (no /api/probe), as any static
 *  host would, on a free loopback port. */
export function startStatic() {
  const types = { html: 'text/html', js: 'text/javascript', css: 'text/css', wasm: 'application/wasm' };
  const root = resolve(repo, 'web/dist');
  const srv = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    const file = resolve(root, '.' + (path === '/' ? '/index.html' : path));
    if (!file.startsWith(root + '/')) {
      res.writeHead(400).end();
      return;
    }
    try {
      const body = readFileSync(file);
      res.writeHead(200, { 'Content-Type': types[file.split('.').pop()] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  return new Promise((ok) =>
    srv.listen(0, '127.0.0.1', () => ok({ url: `http://127.0.0.1:${srv.address().port}/`, stop: () => new Promise((r) => srv.close(r)) })),
  );
}

/** Chromium as the brief asks: Debian's binary, headless, a fresh profile.
 *  `webgpu` adds --enable-unsafe-webgpu (WebGPU on SwiftShader). */
export async function launch({ webgpu = true } = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'sh9-chromium-'));
  const args = [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
  ];
  if (webgpu) args.push('--enable-unsafe-webgpu');
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
  });
  const close = async () => {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { context, close };
}

/** Opens the page and waits until a map is shown; collects console errors. */
export async function openPage(context, url, { backend, map } = {}) {
  const page = await context.newPage();
  const logs = [];
  page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
  // WebGPU canvases lose their device in headless Chromium with
  // --disable-gpu, so the WebGPU page draws offscreen and shows the pixels
  // it reads back (same pipelines and shaders; see WebGpuRenderer.create).
  const q = backend === 'webgpu' ? '?backend=webgpu&present=readback' : backend ? `?backend=${backend}` : '?present=readback';
  await page.goto(`${url}${q}`);
  await waitReady(page, map);
  return { page, logs };
}

export async function waitReady(page, map, timeout = 60000) {
  await page.waitForFunction(
    (m) => document.body.dataset.state === 'ready' && (!m || document.body.dataset.map === m) || document.body.dataset.state === 'failed',
    map,
    { timeout },
  );
  const failed = await page.evaluate(() => document.body.dataset.state === 'failed' && document.getElementById('error').textContent);
  if (failed) throw new Error(`page failed to start: ${failed}`);
}

/** Drops a file on the page as a user would (a drop event with a File). */
export async function dropFile(page, name, bytes) {
  const dt = await page.evaluateHandle(
    ({ b64, name }) => {
      const bin = atob(b64);
      const u = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
      const dt = new DataTransfer();
      dt.items.add(new File([u], name));
      return dt;
    },
    { b64: Buffer.from(bytes).toString('base64'), name },
  );
  await page.dispatchEvent('body', 'drop', { dataTransfer: dt });
}

/** The 27 numbers the table shows (number fields, RGB mode). */
export async function shownCoeffs(page) {
  return page.$$eval('#coeff-table input.coeff', (els) => {
    const out = Array.from({ length: 9 }, () => [0, 0, 0]);
    for (const e of els) out[Number(e.dataset.i)][Number(e.dataset.ch)] = Number(e.value);
    return out;
  });
}

/** The view as the GPU rendered it (WebGPU: an offscreen copy of the same
 *  frame, since headless Chromium leaves WebGPU canvases out of
 *  screenshots; WebGL2: readPixels), saved as a PNG artifact. */
export async function shotCanvas(page, name) {
  await settle(page);
  const c = await page.evaluate(() => window.sh9.capture());
  const data = new Uint8Array(Buffer.from(c.rgba, 'base64'));
  writeFileSync(join(artifacts, `${name}.png`), encodePng(c.width, c.height, data));
  return { width: c.width, height: c.height, data };
}

export async function shotPage(page, name) {
  await settle(page);
  writeFileSync(join(artifacts, `${name}.png`), await page.screenshot({ fullPage: true }));
}

/** Waits for two animation frames and for the renderer to be idle, so the
 *  last change is on the canvas. */
export async function settle(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.evaluate(() => window.sh9.idle());
}

export const readShared = (p) => readFileSync(join(shared, p));

/** Sets one value in a number field (grey or RGB) and commits it. */
export async function setField(page, i, ch, value) {
  const f = page.locator(`#coeff-table input.coeff[data-i="${i}"][data-ch="${ch}"]`);
  await f.fill(String(value));
  await f.press('Enter');
  await f.dispatchEvent('change');
}

/** The camera distance of the default orbit (fov 40, front view) from the
 *  unit sphere, framed as src/math/camera.ts and sh9-render frame a mesh:
 *  its bounding box [-1, 1]^3 inside 95% of the narrower half field of view
 *  (FRAME_FILL), the nearest corner plane at depth D - 1, so
 *  D = 1 + 1 / (0.95 t_narrow), and at least 1.05 sqrt(3) (FRAME_MIN_RADII
 *  times the box's radius). */
export function frameDistance(w, h) {
  const t = Math.tan((20 * Math.PI) / 180);
  const narrow = w < h ? (t * w) / h : t;
  return Math.max(1 + 1 / (0.95 * narrow), 1.05 * Math.sqrt(3));
}

/** The sphere's disc in a W x H view at the default orbit: the tangent cone
 *  from the eye at frameDistance, projected. */
export function sphereDisc(w, h) {
  const t = Math.tan((20 * Math.PI) / 180);
  const d = frameDistance(w, h);
  const sinA = 1 / d;
  const tanA = sinA / Math.sqrt(1 - sinA * sinA);
  return { cx: w / 2, cy: h / 2, r: (tanA / t) * (h / 2) };
}
