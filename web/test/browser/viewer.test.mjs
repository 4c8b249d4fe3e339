// The viewer in a real browser (Debian's chromium, headless, SwiftShader for
// both WebGPU and WebGL2), served by `sh9 view` on loopback.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { connect } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { exr, pfm } from './formats.mjs';
import {
  repo, cliCoeffs, cliDoc, dropFile, launch, openPage, readShared, setField, shared, shotCanvas, shotPage, shownCoeffs,
  frameDistance, sphereDisc, startServer, startStatic, waitReady,
} from './harness.mjs';

// Real probes (see ../shared/probes/MANIFEST.md).
const GRACE = 'probes/latlong/grace_latlong_512x256.hdr';
const STPETERS_CROSS = 'probes/cross/stpeters_cross.hdr';

/** Shown values vs `sh9 coeffs --json`: 1e-5 relative. The page shows seven
 *  significant digits (at most 5e-7 relative rounding) of the same f64
 *  projection run single-threaded in wasm; the CLI sums rows in another
 *  order with rayon (~1e-15). A coefficient near zero is compared with 1e-5
 *  of the largest one of its channel instead of its own magnitude. */
function assertCoeffsClose(shown, want, what) {
  for (let ch = 0; ch < 3; ch++) {
    const scale = Math.max(...want.map((r) => Math.abs(r[ch])));
    for (let i = 0; i < 9; i++) {
      const tol = 1e-5 * Math.max(Math.abs(want[i][ch]), 1e-3 * scale);
      assert.ok(Math.abs(shown[i][ch] - want[i][ch]) <= tol, `${what}: coefficient ${i} channel ${ch}: shown ${shown[i][ch]}, sh9 coeffs ${want[i][ch]}`);
    }
  }
}

/** Luminance-ish value (mean of RGB) of pixel (x, y). */
const px = (img, x, y) => {
  const k = 4 * (Math.round(y) * img.width + Math.round(x));
  return (img.data[k] + img.data[k + 1] + img.data[k + 2]) / 3;
};

/** Pixels inside `frac` of the sphere's disc. */
function discPixels(img, frac) {
  const { cx, cy, r } = sphereDisc(img.width, img.height);
  const out = [];
  for (let y = 0; y < img.height; y++)
    for (let x = 0; x < img.width; x++) if (Math.hypot(x + 0.5 - cx, y + 0.5 - cy) < frac * r) out.push(px(img, x, y));
  return out;
}

// RH2001 constants from their closed forms (crates/sh9/src/basis.rs,
// irradiance.rs): Y00 = 1 / (2 sqrt(pi)), c2 = A1 k1 / 2 = (2 pi / 3)
// sqrt(3 / (4 pi)) / 2 = 0.511664.
const Y00 = 0.5 / Math.sqrt(Math.PI);
const C2 = ((2 * Math.PI) / 3) * Math.sqrt(3 / (4 * Math.PI)) / 2;

const srgb8 = (l) => {
  const x = Math.min(Math.max(l, 0), 1);
  return Math.round(255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055));
};

/** Every pixel inside 95% of the sphere's disc must be sRGB(E(n) / pi)
 *  (white albedo, linear tone map, exposure 1) for the normal n the camera
 *  sees there: the ray through the pixel centre (src/math/camera.ts: eye on
 *  the scene's +Z at the framing distance, fov 40) hits the unit sphere at
 *  n, a scene-frame normal (its probe-frame normal is (n_x, n_y, -n_z):
 *  README, "Rendering frame"). Tolerance
 *  2 levels: the GPU interpolates the normal across triangles of a 96x48
 *  UV sphere (its faceting changes n by < 1e-3), computes in f32, and the
 *  8-bit encoding rounds. */
function checkShading(img, E, what) {
  const { width: w, height: h } = img;
  const t = Math.tan((20 * Math.PI) / 180);
  const aspect = w / h;
  const D = frameDistance(w, h);
  const { cx, cy, r } = sphereDisc(w, h);
  let worst = 0, count = 0;
  for (let y = 0; y < h; y += 3)
    for (let x = 0; x < w; x += 3) {
      if (Math.hypot(x + 0.5 - cx, y + 0.5 - cy) > 0.95 * r) continue;
      const nx = (2 * (x + 0.5)) / w - 1, ny = 1 - (2 * (y + 0.5)) / h;
      let d = [nx * t * aspect, ny * t, -1];
      const l = Math.hypot(...d);
      d = d.map((v) => v / l);
      const b = D * d[2], c = D * D - 1;
      const s = -b - Math.sqrt(b * b - c);
      const n = [s * d[0], s * d[1], D + s * d[2]];
      const want = srgb8(E(n) / Math.PI);
      const k = 4 * (y * w + x);
      for (let ch = 0; ch < 3; ch++) worst = Math.max(worst, Math.abs(img.data[k + ch] - want));
      count++;
    }
  assert.ok(count > 1000, `${what}: too few sphere pixels (${count})`);
  assert.ok(worst <= 2, `${what}: a sphere pixel differs from sRGB(E(n)/pi) by ${worst} levels`);
}

async function greyMode(page) {
  await page.locator('input[name=mode][value=grey]').check();
}

/** Zero every coefficient, then set coefficient i to v (grey: all channels). */
async function only(page, i, v) {
  await page.locator('#zero').click();
  await setField(page, i, 0, v);
  await page.waitForFunction((k) => Number(document.querySelector(`input.coeff[data-i="${k}"][data-ch="0"]`).dataset.value) !== 0, i);
}

let server;
let browser;

before(async () => {
  server = await startServer();
  browser = await launch();
});

after(async () => {
  await browser?.close();
  if (server) {
    const r = await server.stop();
    // Ctrl-C (SIGINT) stops the server cleanly: exit 0 and a last line.
    assert.equal(r.code, 0, `sh9 view exit: ${JSON.stringify(r)}`);
    assert.match(r.stderr, /sh9 view: stopped/);
  }
});

describe('first load', () => {
  // Regression (issue 16, point 10): the page requested /favicon.ico and
  // the console logged a 404 on every load.
  test('the page loads with no console error and no failed request', async () => {
    const page = await browser.context.newPage();
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`${r.status()}: ${r.url()}`); });
    try {
      await page.goto(`${server.url}?present=readback`);
      await waitReady(page);
      // Late requests (the icon is fetched after load) have time to fail.
      await page.waitForTimeout(500);
      const icon = await page.evaluate(() => document.querySelector('link[rel=icon]')?.getAttribute('href'));
      assert.ok(icon, 'the page names its icon');
      assert.deepEqual(problems, []);
    } finally {
      await page.close();
    }
  });
});

describe('WebGPU path, and the shading of single coefficients on both back ends', () => {
  test('drop a real probe: the table shows what sh9 coeffs computes', async () => {
    const { page, logs } = await openPage(browser.context, server.url, { backend: 'webgpu' });
    try {
      assert.equal(await page.evaluate(() => document.body.dataset.backend), 'webgpu', 'WebGPU must be in use, not the WebGL2 fallback');
      await shotPage(page, 'webgpu-embedded-1280x800');
      for (const f of [GRACE, STPETERS_CROSS]) {
        const name = f.split('/').pop();
        await dropFile(page, name, readShared(f));
        await waitReady(page, name);
        assertCoeffsClose(await shownCoeffs(page), cliCoeffs(join(shared, f)), name);
      }
      await shotPage(page, 'webgpu-stpeters-cross');
      assert.equal(await page.locator('#error').isHidden(), true);
    } finally {
      await page.close();
      if (logs.some((l) => l.startsWith('pageerror'))) console.log(logs.join('\n'));
    }
  });

  for (const backend of ['webgpu', 'webgl2'])
  test(`one coefficient at a time shapes the sphere (${backend})`, async () => {
    const { page } = await openPage(browser.context, server.url, { backend });
    try {
      await greyMode(page);
      await page.locator('#background').uncheck();
      // Linear tone map, exposure 0 stops: a pixel is sRGB(E(n) / pi), so it
      // can be predicted from the normal the camera sees there.
      await page.locator('#tonemap').selectOption('linear');
      await page.locator('#exposure').fill('0');
      await page.locator('#exposure').dispatchEvent('input');

      // L00 alone: E(n) = pi Y00 L00 for every normal, so every pixel of the
      // sphere has one value. 8-bit rounding of one number: range 0; the
      // inner 90% of the disc avoids the rasterised silhouette.
      await only(page, 0, 1);
      let img = await shotCanvas(page, `${backend}-L00-only`);
      const d = discPixels(img, 0.9);
      assert.ok(Math.max(...d) - Math.min(...d) <= 1, `L00-only sphere not uniform: ${Math.min(...d)}..${Math.max(...d)}`);
      checkShading(img, (n) => Math.PI * Y00 * 1, 'L00');

      // L1-1 alone (Y1-1 = k1 y, y up): E = 2 c2 L1-1 n_y (RH2001 eq. 12),
      // bright on top, clamped to 0 below: a vertical gradient.
      await only(page, 1, 1);
      img = await shotCanvas(page, `${backend}-L1-1-only`);
      checkShading(img, (n) => 2 * C2 * n[1], 'L1-1');
      const { cx, cy, r } = sphereDisc(img.width, img.height);
      const col = [];
      for (let k = -0.9; k <= 0.9001; k += 0.1) col.push(px(img, cx, cy - k * r));
      for (let k = 1; k < col.length; k++) assert.ok(col[k] >= col[k - 1], `L1-1 profile not rising upward: ${col.map(Math.round)}`);

      // L10 alone (Y10 = k1 z): E = 2 c2 L10 z for the probe-frame normal.
      // The default camera looks towards the map's centre +z, so L10 = -1
      // (light from -z, behind the camera) makes the sphere brightest in
      // the middle seen from the front, E = 2 c2 n_Z of the scene normal;
      // seen from above (camera on +Y, screen-up = scene -Z = the probe's
      // +z) the same light is a vertical gradient, bright toward the bottom.
      await only(page, 2, -1);
      img = await shotCanvas(page, `${backend}-L10-front`);
      checkShading(img, (n) => 2 * C2 * n[2], 'L10');
      await page.locator('#view').focus();
      for (let k = 0; k < 6; k++) await page.keyboard.press('Shift+ArrowUp'); // pitch -> 89 degrees
      img = await shotCanvas(page, `${backend}-L10-from-above`);
      const colz = [];
      for (let k = -0.9; k <= 0.9001; k += 0.1) colz.push(px(img, cx, cy + k * r));
      for (let k = 1; k < colz.length; k++) assert.ok(colz[k] >= colz[k - 1], `L10 from above: not rising toward the bottom: ${colz.map(Math.round)}`);
      assert.ok(colz[colz.length - 1] - colz[0] > 80, `L10 from above: gradient too weak ${colz.map(Math.round)}`);
    } finally {
      await page.close();
    }
  });

  test('a probe that rings: the warning, the exact minimum, the automatic window', async () => {
    const { page } = await openPage(browser.context, server.url, { backend: 'webgpu' });
    try {
      const name = GRACE.split('/').pop();
      await dropFile(page, name, readShared(GRACE));
      await waitReady(page, name);
      await page.waitForFunction(() => !document.getElementById('ringing').hidden);
      // The page's exact min E (sh9::ringing via wasm) is the CLI's.
      const cli = cliDoc(join(shared, GRACE)).min_irradiance;
      const want = Math.min(...['R', 'G', 'B'].map((c) => cli.channels[c].value));
      const shown = Number(await page.evaluate(() => document.body.dataset.minIrradiance));
      assert.ok(want < 0 && Math.abs(shown - want) <= 1e-9 * Math.abs(want) + 1e-12, `min E ${shown} vs sh9 coeffs ${want}`);
      await shotPage(page, 'webgpu-grace-ringing');
      await page.locator('#win-auto').click();
      await page.waitForFunction(() => document.getElementById('ringing').hidden);
      // After the window: >= 0 up to the bisection's 1e-6 relative
      // tolerance on the cutoff (sh9::window::auto).
      const min = Number(await page.evaluate(() => document.body.dataset.minIrradiance));
      const l00 = (await shownCoeffs(page))[0][2];
      assert.ok(min >= -1e-5 * l00, `min E after the window: ${min}`);
      assert.match(await page.locator('#win-note').textContent(), /mildest/);
      await shotPage(page, 'webgpu-grace-windowed');
    } finally {
      await page.close();
    }
  });
});

describe('WebGL2 path', () => {
  test('same coefficients, and the same image as WebGPU within tolerance', async () => {
    const gl = await openPage(browser.context, server.url, { backend: 'webgl2' });
    const gpu = await openPage(browser.context, server.url, { backend: 'webgpu' });
    try {
      assert.equal(await gl.page.evaluate(() => document.body.dataset.backend), 'webgl2');
      const name = GRACE.split('/').pop();
      for (const p of [gl.page, gpu.page]) {
        await dropFile(p, name, readShared(GRACE));
        await waitReady(p, name);
      }
      assertCoeffsClose(await shownCoeffs(gl.page), cliCoeffs(join(shared, GRACE)), `${name} (WebGL2)`);
      const a = await shotCanvas(gl.page, 'webgl2-grace');
      const b = await shotCanvas(gpu.page, 'webgpu-grace');
      assert.equal(a.width, b.width);
      // Tolerance: both evaluate the same f32 math on different SwiftShader
      // back ends (ANGLE GLES vs Dawn Vulkan) whose pow/acos/atan2 may differ
      // in the last bits: every pixel within 2 levels (of 255), except where
      // the two rasterisers may disagree about coverage, within 1.5 px of the
      // sphere's silhouette. Those may differ by anything (sphere vs sky).
      const { cx, cy, r } = sphereDisc(a.width, a.height);
      let within = 0, worstInside = 0, sum = 0;
      const n = a.width * a.height;
      for (let k = 0; k < n; k++) {
        let m = 0;
        for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(a.data[4 * k + c] - b.data[4 * k + c]));
        if (m <= 2) within++;
        const x = (k % a.width) + 0.5, y = Math.floor(k / a.width) + 0.5;
        if (Math.abs(Math.hypot(x - cx, y - cy) - r) > 1.5) worstInside = Math.max(worstInside, m);
        sum += m;
      }
      console.log(`WebGPU vs WebGL2: ${(100 * within / n).toFixed(3)}% of pixels within 2 levels, worst off the silhouette ${worstInside}, mean ${(sum / n).toFixed(4)}`);
      assert.ok(worstInside <= 2, `a pixel off the silhouette differs by ${worstInside} levels`);
    } finally {
      await gl.page.close();
      await gpu.page.close();
    }
  });
});

/** Relative L2 distance of two flat coefficient lists (b the reference). */
function relL2(a, b) {
  let num = 0, den = 0;
  for (let k = 0; k < b.length; k++) {
    num += (a[k] - b[k]) ** 2;
    den += b[k] ** 2;
  }
  return Math.sqrt(num / den);
}

/** Largest channel difference off the sphere's silhouette (1.5 px band
 *  where the two rasterisers may disagree about coverage). */
function worstOffSilhouette(a, b) {
  const { cx, cy, r } = sphereDisc(a.width, a.height);
  let worst = 0;
  for (let k = 0; k < a.width * a.height; k++) {
    const x = (k % a.width) + 0.5, y = Math.floor(k / a.width) + 0.5;
    if (Math.abs(Math.hypot(x - cx, y - cy) - r) <= 1.5) continue;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a.data[4 * k + c] - b.data[4 * k + c]));
  }
  return worst;
}

describe('the coefficients on the GPU (issue 13)', () => {
  test('WebGPU projects the dropped map with project.wgsl and relights the sliders on the GPU; WebGL2 keeps the wasm path', async () => {
    const gpu = await openPage(browser.context, server.url, { backend: 'webgpu' });
    const gl = await openPage(browser.context, server.url, { backend: 'webgl2' });
    try {
      for (const f of [GRACE, STPETERS_CROSS]) {
        const name = f.split('/').pop();
        for (const p of [gpu.page, gl.page]) {
          await dropFile(p, name, readShared(f));
          await waitReady(p, name);
        }
        await gpu.page.waitForFunction(() => document.body.dataset.projection === 'gpu', null, { timeout: 60000 });
        // The GPU's coefficients against the wasm f64 projection the table
        // shows (7 significant digits: 5e-7 relative rounding): within the
        // issue's 1e-5 relative L2 (f32 sums on the GPU, a few 1e-7).
        const g = JSON.parse(await gpu.page.evaluate(() => document.body.dataset.gpuCoeffs));
        const cpu = (await shownCoeffs(gpu.page)).flat();
        const e = relL2(g, cpu);
        console.log(`${name}: GPU projection vs wasm: relative L2 ${e.toExponential(2)}`);
        assert.ok(e < 1e-5, `${name}: GPU vs wasm relative L2 ${e}`);
        assert.match(await gpu.page.locator('#gpu-info').textContent(), /projected on the GPU too \(WebGPU compute, sh9-render's project\.wgsl, .*\): [\d.]+ ms/);
        // WebGL2: no GPU projection, the wasm path alone.
        assert.equal(await gl.page.locator('#gpu-info').isHidden(), true);
        assert.equal(await gl.page.evaluate(() => document.body.dataset.projection ?? null), null);
      }
      // Turn the map on both pages: WebGPU rotates the coefficients on the
      // GPU (rotate in project.wgsl), WebGL2 uses the wasm rotation.
      for (const p of [gpu.page, gl.page])
        for (const [id, v] of [['yaw', '90'], ['pitch', '30']]) {
          await p.locator(`#${id}`).fill(v);
          await p.locator(`#${id}`).dispatchEvent('input');
        }
      const a = await shotCanvas(gpu.page, 'webgpu-gpu-lit-yaw90-pitch30');
      const b = await shotCanvas(gl.page, 'webgl2-cpu-lit-yaw90-pitch30');
      const lit = await gpu.page.evaluate(() => window.sh9.gpuLit());
      const eff = await gpu.page.evaluate(() => Array.from(window.sh9.app.effective));
      // What the shading used, read back: the wasm rotation of the table's
      // coefficients within 1e-5 (the projection's f32 error plus one f32
      // 9x9 product).
      const er = relL2(lit.coeffs, eff);
      console.log(`rotated on the GPU vs wasm rotation: relative L2 ${er.toExponential(2)}; ${lit.frames} GPU-lit frames`);
      assert.ok(er < 1e-5, `GPU rotation vs wasm: ${er}`);
      assert.ok(lit.frames > 0, 'no frame was lit through the GPU path');
      // Same picture as the CPU path: the WebGL2 comparison's tolerance.
      const worst = worstOffSilhouette(a, b);
      assert.ok(worst <= 2, `GPU-lit vs WebGL2 at yaw 90 pitch 30: a pixel differs by ${worst} levels`);
    } finally {
      await gpu.page.close();
      await gl.page.close();
    }
  });
});

/** One raw HTTP/1.1 request to the server (no client-side normalisation
 *  of the path, unlike fetch); resolves to the status code. */
function rawStatus(url, target, host) {
  const { hostname, port } = new URL(url);
  return new Promise((ok, fail) => {
    const s = connect(Number(port), hostname, () => s.write(`GET ${target} HTTP/1.1\r\nHost: ${host ?? `${hostname}:${port}`}\r\n\r\n`));
    let buf = '';
    s.on('data', (d) => (buf += d));
    s.on('end', () => ok(Number(buf.slice(9, 12))));
    s.on('error', fail);
  });
}

describe('robustness and the rest of the page', () => {
  test('sh9 view serves only its own files, on loopback', async () => {
    assert.equal(await rawStatus(server.url, '/'), 200);
    assert.equal(await rawStatus(server.url, '/index.html'), 200);
    for (const p of ['/../Cargo.toml', '/%2e%2e/Cargo.toml', '/assets/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd', '/..%5cREADME.md'])
      assert.equal(await rawStatus(server.url, p), 400, p);
    assert.equal(await rawStatus(server.url, '/Cargo.toml'), 404);
    assert.equal(await rawStatus(server.url, '/', 'attacker.example'), 421);
    assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
  });

  test('a malformed file shows an error, the next good file still works', async () => {
    const { page } = await openPage(browser.context, server.url);
    try {
      const before = await shownCoeffs(page);
      const truncated = Buffer.concat([Buffer.from('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 128\n'), Buffer.alloc(100, 7)]);
      await dropFile(page, 'broken.hdr', truncated);
      await page.waitForFunction(() => !document.getElementById('error').hidden);
      const msg = await page.locator('#error').textContent();
      assert.match(msg, /broken\.hdr/);
      assert.deepEqual(await shownCoeffs(page), before, 'the last good map stays shown');
      // A map with a NaN pixel is refused like the CLI refuses it; ticking
      // 'replace NaN/Inf' reads it again with the pixel set to 0.
      const nan = pfm(64, 32, (d) => (d[2] > 0.99 ? [NaN, NaN, NaN] : [1, 1, 1]));
      await dropFile(page, 'nan.pfm', nan);
      await page.waitForFunction(() => /nan\.pfm: .*NaN/.test(document.getElementById('error').textContent));
      await page.locator('#sanitize').check();
      await waitReady(page, 'nan.pfm');
      assert.equal(await page.locator('#error').isHidden(), true);
      assert.match(await page.locator('#messages').textContent(), /replaced \d+ NaN\/Inf pixel/);
      await page.locator('#sanitize').uncheck();
      await page.waitForFunction(() => !document.getElementById('error').hidden);
      await dropFile(page, 'junk.glb', Buffer.from('not a mesh'));
      await page.waitForFunction(() => /junk\.glb/.test(document.getElementById('error').textContent));
      await shotPage(page, 'error-shown');
      const name = GRACE.split('/').pop();
      await dropFile(page, name, readShared(GRACE));
      await waitReady(page, name);
      assert.equal(await page.locator('#error').isHidden(), true);
      assertCoeffsClose(await shownCoeffs(page), cliCoeffs(join(shared, GRACE)), name);
    } finally {
      await page.close();
    }
  });

  test('OpenEXR and PFM files: the page reads what sh9 coeffs reads', async () => {
    // A smooth sky, a coloured horizon term and a small bright lobe (+z).
    const f = (d) => [1 + d[1], 0.5 + 0.25 * d[0], 0.2 + 40 * Math.pow(Math.max(0, d[2]), 64)];
    const dir = mkdtempSync(join(tmpdir(), 'sh9-formats-'));
    const { page } = await openPage(browser.context, server.url);
    try {
      for (const [name, bytes] of [['sky.exr', exr(256, 128, f)], ['sky.pfm', pfm(128, 64, f)]]) {
        writeFileSync(join(dir, name), bytes);
        await dropFile(page, name, bytes);
        await waitReady(page, name);
        const shown = await shownCoeffs(page);
        assertCoeffsClose(shown, cliCoeffs(join(dir, name)), name);
        // Red is 1 + y: analytically L00 = 4 pi Y00 = 2 sqrt(pi) and
        // L1-1 = k1 * integral y^2 = sqrt(3 / (4 pi)) 4 pi / 3; the texels are
        // boxes of a linear function, so the discretisation error is
        // O(texel^2), below 1e-3 relative at 128 rows.
        assert.ok(Math.abs(shown[0][0] / (2 * Math.sqrt(Math.PI)) - 1) < 1e-3, `${name} L00 ${shown[0][0]}`);
        assert.ok(Math.abs(shown[1][0] / ((Math.sqrt(3 / (4 * Math.PI)) * 4 * Math.PI) / 3) - 1) < 1e-3, `${name} L1-1 ${shown[1][0]}`);
      }
      assert.match(await page.locator('#map-info').textContent(), /PFM/);
    } finally {
      await page.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test('sh9 view FILE opens that map; the file picker; a dropped GLB mesh', async () => {
    const file = join(shared, STPETERS_CROSS);
    const own = await startServer([file]);
    try {
      const { page } = await openPage(browser.context, own.url, { map: 'stpeters_cross.hdr' });
      assertCoeffsClose(await shownCoeffs(page), cliCoeffs(file), 'sh9 view FILE');
      await page.locator('#file').setInputFiles(join(shared, GRACE));
      await waitReady(page, 'grace_latlong_512x256.hdr');
      await page.locator('#file').setInputFiles(join(shared, 'meshes/gltf/BoxTextured.glb'));
      await page.waitForFunction(() => document.getElementById('object').value === 'mesh');
      await shotCanvas(page, 'mesh-box-textured');
      assert.equal(await page.locator('#error').isHidden(), true, await page.locator('#error').textContent());
      await page.close();
    } finally {
      assert.equal((await own.stop()).code, 0);
    }
  });

  test('the same page works as plain static files (embedded default map)', async () => {
    const st = await startStatic();
    try {
      const { page } = await openPage(browser.context, st.url, { map: 'royal_esplanade_1k.hdr' });
      const want = cliCoeffs(join(repo, 'assets/royal_esplanade_1k.hdr'));
      assertCoeffsClose(await shownCoeffs(page), want, 'static hosting, embedded map');
      await page.close();
    } finally {
      await st.stop();
    }
  });

  test('export: JSON holds the coefficients shown, three.js their frame change', async () => {
    const { page } = await openPage(browser.context, server.url);
    try {
      await page.locator('#export-json').click();
      const doc = JSON.parse(await page.locator('#export-text').inputValue());
      assert.equal(doc.schema, 'sh9.coeffs/1');
      assertCoeffsClose(await shownCoeffs(page), doc.coefficients, 'export JSON');
      await page.locator('#export-threejs').click();
      const three = JSON.parse(await page.locator('#export-text').inputValue());
      assert.equal(three.coefficients.length, 27);
      await page.locator('#export-gltf').click();
      assert.ok(JSON.parse(await page.locator('#export-text').inputValue()).extensions.EXT_lights_image_based);
      await page.locator('#export-babylon').click();
      assert.ok((await page.locator('#export-text').inputValue()).length > 50);
      // One click copies a format (here glTF, not the one shown): the
      // clipboard then holds exactly the export text.
      await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(server.url).origin });
      await page.locator('#copy-gltf').click();
      await page.waitForFunction(() => /glTF copied/.test(document.getElementById('copy-status').textContent));
      const clip = await page.evaluate(() => navigator.clipboard.readText());
      assert.equal(clip, await page.locator('#export-text').inputValue());
      assert.ok(JSON.parse(clip).extensions.EXT_lights_image_based);
    } finally {
      await page.close();
    }
  });

  test('phone width, keyboard orbit, rotation', async () => {
    const { page } = await openPage(browser.context, server.url);
    try {
      await page.setViewportSize({ width: 390, height: 844 });
      await shotPage(page, 'phone-390');
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `page is ${overflow}px wider than a phone screen`);
      const frames = Number(await page.evaluate(() => document.body.dataset.frames));
      await page.locator('#view').focus();
      await page.keyboard.press('ArrowLeft');
      await page.waitForFunction((f) => Number(document.body.dataset.frames) > f, frames);
      // Rotating the map by 90 degrees moves L10 (z) into L11 (x): the
      // exported (rotated) lighting must show that.
      const c0 = JSON.parse(await page.evaluate(() => (document.getElementById('export-json').click(), document.getElementById('export-text').value))).coefficients;
      await page.locator('#yaw').fill('90');
      await page.locator('#yaw').dispatchEvent('input');
      const c1 = JSON.parse(await page.locator('#export-text').inputValue()).coefficients;
      for (let ch = 0; ch < 3; ch++) assert.ok(Math.abs(c1[3][ch] - c0[2][ch]) < 1e-9 * Math.abs(c0[0][ch]) + 1e-12, 'yaw 90: L11 takes L10');
    } finally {
      await page.close();
    }
  });
});
