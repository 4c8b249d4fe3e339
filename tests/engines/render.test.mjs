// The engines' own renderers as judges: three.js's WebGLRenderer,
// Babylon.js's PBRMaterial and Filament's web build (in Debian's headless
// Chromium, WebGL2 on SwiftShader) each draw a unit sphere of albedo 0.8 lit
// only by sh9's --format threejs / babylon / filament export, and each image
// is compared
// pixel by pixel with `sh9 render` of the same scene (same sphere, camera,
// linear float output). Maps: two shared probes and two synthetic sun maps.
// A deliberately mirrored export must fail. Images (EXR from sh9, PFM from
// the engine, a difference image and a PNG figure) go to
// tests/engines/test-artifacts/. Figures: docs/conventions.md.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { createServer } from "node:http";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { chromium } from "playwright-core";
import * as THREE from "three";
import { EXRLoader } from "three/examples/jsm/loaders/EXRLoader.js";
import { encodePng } from "../../web/test/browser/png.mjs";
import { probes, repo, sh9, work } from "./common.mjs";

const here = resolve(repo, "tests/engines");
const artifacts = resolve(here, "test-artifacts");
mkdirSync(artifacts, { recursive: true });

// The scene: sh9 render's unit sphere (128 x 64 UV sphere, albedo 0.8) at
// distance 3 with a 40 degree vertical field of view, 160 x 160 pixels.
const SIZE = 160;
const DISTANCE = 3;
const FOV = 40;

/**
 * A synthetic sun map: a 256 x 128 latlong PFM (probe frame) of a dim sky
 * gradient and a sun disc of 2.5 degrees radius and radiance 4000 at the
 * direction `sun` -- the hardest case for nine coefficients (strong bands 1
 * and 2, ringing on the far side).
 */
function sunMap(name, sun) {
  const w = 256, h = 128;
  const n = Math.hypot(...sun);
  const s = sun.map((v) => v / n);
  const cosR = Math.cos((2.5 * Math.PI) / 180);
  const data = new Float32Array(w * h * 3);
  for (let row = 0; row < h; row++) {
    const theta = (Math.PI * (row + 0.5)) / h; // from +y, top row first
    for (let col = 0; col < w; col++) {
      const phi = 2 * Math.PI * ((col + 0.5) / w - 0.5);
      const d = [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
      const sky = 0.3 + 0.2 * d[1];
      const v = d[0] * s[0] + d[1] * s[1] + d[2] * s[2] > cosR ? 4000 : sky;
      // PFM rows run bottom to top.
      const o = ((h - 1 - row) * w + col) * 3;
      data[o] = v;
      data[o + 1] = v * 0.9;
      data[o + 2] = row < h / 2 ? sky * 1.5 : v * 0.8;
    }
  }
  const header = Buffer.from(`PF\n${w} ${h}\n-1.0\n`, "ascii");
  const p = join(work, `${name}.pfm`);
  writeFileSync(p, Buffer.concat([header, Buffer.from(data.buffer)]));
  return p;
}

/** Float RGBA pixels, bottom row first, of an EXR written by sh9 render. */
function readExr(path) {
  const loader = new EXRLoader();
  loader.setDataType(THREE.FloatType);
  const b = readFileSync(path);
  const tex = loader.parse(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
  assert.equal(tex.width, SIZE);
  assert.equal(tex.height, SIZE);
  return tex.data;
}

/** A colour PFM (bottom row first, as the pixels are) for the artifacts. */
function writePfm(path, rgba) {
  const rgb = new Float32Array(SIZE * SIZE * 3);
  for (let i = 0; i < SIZE * SIZE; i++) for (let c = 0; c < 3; c++) rgb[3 * i + c] = rgba[4 * i + c];
  writeFileSync(path, Buffer.concat([Buffer.from(`PF\n${SIZE} ${SIZE}\n-1.0\n`), Buffer.from(rgb.buffer)]));
}

/** Static server for tests/engines (the page and node_modules/three). */
function serve() {
  const types = { html: "text/html", js: "text/javascript", mjs: "text/javascript" };
  const srv = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
    const file = resolve(here, "." + path);
    if (!file.startsWith(here + "/")) return res.writeHead(400).end();
    let body;
    try {
      body = readFileSync(file);
    } catch {
      return res.writeHead(404).end();
    }
    res.writeHead(200, { "Content-Type": types[file.split(".").pop()] ?? "application/octet-stream" }).end(body);
  });
  return new Promise((ok) => srv.listen(0, "127.0.0.1", () => ok({ url: `http://127.0.0.1:${srv.address().port}/`, srv })));
}

let server, context, page, profile;
before(async () => {
  server = await serve();
  profile = mkdtempSync(join(tmpdir(), "sh9-engines-chromium-"));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(server.url + "render/index.html");
  await page.waitForFunction(() => window.ready === true, null, { timeout: 30000 }).catch(() => {
    throw new Error(`render page did not load: ${errors.join("; ")}`);
  });
});
after(async () => {
  await context?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
  server?.srv.close();
});

/** sh9 render of the scene from a coefficients JSON: float RGBA, bottom row first. */
function sh9Render(cj, name) {
  const out = join(artifacts, `${name}.sh9.exr`);
  sh9(["render", "--coeffs", cj, "--shape", "sphere", "--yaw", "0", "--pitch", "0", "--distance", String(DISTANCE), "--fov", String(FOV),
    "--size", `${SIZE}x${SIZE}`, "--background", "transparent", "-o", out]);
  return readExr(out);
}

/**
 * Compares an engine image with sh9's over the sphere's pixels, split at 90%
 * of its radius on screen (r/R = sin of the angle between the normal and the
 * view ray): the "disc" inside and the "rim" outside, where the view grazes
 * the faceted surface and a pixel's normal error grows as 1/cos of that
 * angle. Pixels partly covered in either image (anti-aliased silhouette),
 * and their neighbours, are left out. The images are compared pixel for
 * pixel: each engine's camera looks from where sh9 render's does, and
 * screen right is the probe's +x in all four (README, "Rendering frame").
 * Returns the largest and mean |difference|
 * as fractions of sh9's brightest pixel, and writes the difference image.
 */
function compare(engine, ours, name) {
  const at = (x, y) => 4 * (y * SIZE + x);
  let peak = 0, covered = 0;
  for (let i = 0; i < SIZE * SIZE; i++) {
    if (ours[4 * i + 3] < 1) continue;
    covered++;
    peak = Math.max(peak, ours[4 * i], ours[4 * i + 1], ours[4 * i + 2]);
  }
  const radius = Math.sqrt(covered / Math.PI); // of the sphere's disc, pixels
  const c0 = (SIZE - 1) / 2;
  // Fully covered in both images, with its eight neighbours: sh9's 4x MSAA
  // averages several normals in the pixels along the silhouette.
  const inside = (x, y) => {
    for (let dy = -1; dy <= 1; dy++)
      for (let dx = -1; dx <= 1; dx++) {
        const xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= SIZE || yy >= SIZE) return false;
        if (ours[at(xx, yy) + 3] < 1 || engine[at(xx, yy) + 3] < 1) return false;
      }
    return true;
  };
  const diff = new Float32Array(SIZE * SIZE * 4);
  const stats = { disc: { max: 0, sum: 0, n: 0 }, rim: { max: 0, sum: 0, n: 0 } };
  for (let y = 0; y < SIZE; y++)
    for (let x = 0; x < SIZE; x++) {
      if (!inside(x, y)) continue;
      const s = Math.hypot(x - c0, y - c0) <= 0.9 * radius ? stats.disc : stats.rim;
      s.n++;
      diff[at(x, y) + 3] = 1;
      for (let c = 0; c < 3; c++) {
        // sh9 render clamps E at 0 (ringing can make the polynomial
        // negative); three.js writes the negative value into the float
        // target. On screen both are black: compare max(0, engine).
        const d = Math.abs(Math.max(0, engine[at(x, y) + c]) - ours[at(x, y) + c]) / peak;
        diff[at(x, y) + c] = d;
        s.max = Math.max(s.max, d);
        s.sum += d / 3;
      }
    }
  writePfm(join(artifacts, `${name}.diff.pfm`), diff);
  for (const s of Object.values(stats)) s.mean = s.sum / Math.max(1, s.n);
  return stats;
}

/**
 * The figure: sh9 render | the engine | |difference| x 100,
 * side by side, each scaled by 1/peak and sRGB-encoded, as an 8-bit PNG.
 */
function writeFigure(path, ours, engine) {
  let peak = 0;
  for (let i = 0; i < SIZE * SIZE; i++) if (ours[4 * i + 3] >= 1) peak = Math.max(peak, ours[4 * i], ours[4 * i + 1], ours[4 * i + 2]);
  const W = 3 * SIZE;
  const out = new Uint8Array(W * SIZE * 4);
  const srgb = (v) => {
    const x = Math.min(1, Math.max(0, v));
    return Math.round(255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055));
  };
  for (let y = 0; y < SIZE; y++)
    for (let x = 0; x < SIZE; x++) {
      const src = 4 * (y * SIZE + x); // bottom row first
      const e = src;
      const row = SIZE - 1 - y; // PNG: top row first
      for (let c = 0; c < 3; c++) {
        const a = ours[src + c] / peak, b = Math.max(0, engine[e + c]) / peak;
        out[4 * (row * W + x) + c] = srgb(a);
        out[4 * (row * W + SIZE + x) + c] = srgb(b);
        out[4 * (row * W + 2 * SIZE + x) + c] = ours[src + 3] >= 1 ? srgb(100 * Math.abs(a - b)) : 0;
      }
      for (let k = 0; k < 3; k++) out[4 * (row * W + k * SIZE + x) + 3] = 255;
    }
  writeFileSync(path, encodePng(W, SIZE, out));
}

const MAPS = [
  ["grace", () => join(probes, "angular/grace_probe.hdr")],
  ["stpeters", () => join(probes, "cross/stpeters_cross.hdr")],
  ["sun-high", () => sunMap("sun-high", [0.4, 0.8, 0.45])],
  ["sun-low", () => sunMap("sun-low", [-0.7, 0.15, 0.7])],
];

// Tolerances, as fractions of sh9's brightest sphere pixel. Both renderers
// evaluate the same nine-term polynomial in float32 (1e-6); three.js's
// getIrradianceAt constants have six digits (1e-5 of E, tested in
// threejs.test.mjs); what remains is geometry. Both spheres are 128 x 64 UV
// spheres with different vertex placement, so the surface point a pixel sees
// differs by up to the faceting sagitta, (2 pi / 128)^2 / 8 = 3e-4 of the
// radius, i.e. a normal error of about 3e-4 / cos(a) rad for a view ray at
// angle a to the normal; nine-coefficient irradiance changes by at most
// about 2 E_max per radian. Disc (sin a <= 0.9, cos a >= 0.44): 1.4e-3,
// bound 2e-3. Rim (up to the last fully covered pixel, cos a ~ 0.15): 4e-3,
// bound 1e-2. A mirrored export differs by tens of percent.
const TOL_DISC = 2e-3;
const TOL_RIM = 1e-2;
// Babylon: the same geometry, plus two things of its own. Its harmonics
// come from SphericalHarmonics.FromPolynomial (six-digit constants, 2e-5,
// babylon.test.mjs). And PBRMaterial evaluates the irradiance per vertex by
// default (USESPHERICALINVERTEX) and interpolates it across each facet:
// linear interpolation over an edge of h = 2 pi / 128 = 0.049 rad errs by at
// most h^2 / 8 max|E''|, and the second derivative of a band-2 function
// along the sphere is at most l (l + 1) = 6 times its amplitude, itself at
// most E_max: 1.8e-3, on top of the 1.4e-3 above. Disc bound 4e-3; rim
// 1.2e-2.
const TOL_DISC_BABYLON = 4e-3;
const TOL_RIM_BABYLON = 1.2e-2;
// Filament: the same geometry (its sphere is a GLB of the same 128 x 64
// layout), irradiance per fragment in float32 from the export's nine
// pre-scaled float3, and an 8-bit colour buffer: the lighting is scaled so
// that sh9's brightest pixel lands at 0.9 of the range, so rounding to the
// nearest of 255 codes errs by at most 0.5 / (255 x 0.9) = 2.2e-3 of the
// peak, on top of the 1.4e-3 above. Disc bound 4e-3; rim 1.2e-2.
const TOL_DISC_FILAMENT = 4e-3;
const TOL_RIM_FILAMENT = 1.2e-2;
const FILAMENT_PEAK = 0.9;

// The mirrored export (x -> -x in the engine's frame: the coefficients odd
// in x, L11 L2-2 L21, negated) must fail. Each engine's export lists them
// in its own order.
function mirrorThree(coefficients) {
  const m = coefficients.slice();
  for (const i of [3, 4, 7]) for (let c = 0; c < 3; c++) m[3 * i + c] = -m[3 * i + c];
  return m;
}
// Babylon's polynomial order x, y, z, xx, yy, zz, yz, zx, xy: x and xy, zx.
const mirrorBabylon = (values) => values.map((v, k) => ([0, 7, 8].includes(k) ? v.map((e) => -e) : v));

const ENGINES = [
  {
    name: "three.js",
    tag: "threejs",
    tol: [TOL_DISC, TOL_RIM],
    light: (cj) => {
      const exported = JSON.parse(sh9(["export", cj, "--format", "threejs"]));
      return exported.coefficients ?? exported;
    },
    mirror: mirrorThree,
    render: (coefficients) => page.evaluate((a) => window.renderThree(a), { coefficients, size: SIZE, distance: DISTANCE, fov: FOV }),
    version: (info) => `r${info.three}`,
  },
  {
    name: "Babylon.js",
    tag: "babylon",
    tol: [TOL_DISC_BABYLON, TOL_RIM_BABYLON],
    light: (cj) => JSON.parse(sh9(["export", cj, "--format", "babylon"])).sphericalPolynomial.values,
    mirror: mirrorBabylon,
    render: (polynomial) => page.evaluate((a) => window.renderBabylon(a), { polynomial, size: SIZE, distance: DISTANCE, fov: FOV }),
    version: (info) => info.babylon,
  },
  {
    name: "Filament",
    tag: "filament",
    tol: [TOL_DISC_FILAMENT, TOL_RIM_FILAMENT],
    // The nine `(r, g, b);` lines of cmgen's --sh-shader form, in sh9's order.
    light: (cj) => [...sh9(["export", cj, "--format", "filament"]).matchAll(/^\(([^)]*)\);/gm)].flatMap((m) => m[1].split(",").map(Number)),
    mirror: mirrorThree, // the same order and monomials as three.js's
    render: (sh, peak) => page.evaluate((a) => window.renderFilament(a), { sh, gain: FILAMENT_PEAK / peak, size: SIZE, distance: DISTANCE, fov: FOV }),
    version: (info) => info.filament,
  },
];

/** sh9's brightest sphere pixel (the scale of every comparison). */
function peakOf(ours) {
  let peak = 0;
  for (let i = 0; i < SIZE * SIZE; i++) if (ours[4 * i + 3] >= 1) peak = Math.max(peak, ours[4 * i], ours[4 * i + 1], ours[4 * i + 2]);
  return peak;
}

const pct = (v) => `${(100 * v).toFixed(3)}%`;
for (const engine of ENGINES)
  for (const [name, map] of MAPS) {
    test(`${engine.name} renders sh9's ${engine.tag} export like sh9 render (${name})`, async () => {
      const cj = join(work, `render-${name}.json`);
      writeFileSync(cj, sh9(["coeffs", "--json", map()]));
      const ours = sh9Render(cj, `${engine.tag}-${name}`);
      const light = engine.light(cj);
      assert.equal(light.flat().length, 27, "nine RGB coefficients");
      const got = await engine.render(light, peakOf(ours));
      const img = Float32Array.from(got.pixels);
      writePfm(join(artifacts, `${engine.tag}-${name}.engine.pfm`), img);
      // Pixel for pixel, no mirror: sh9's scene frame is a mirror of the
      // probe frame (sh9::frame::PROBE_FROM_SCENE), and so is each engine's
      // frame of the export (three.js's axes, det -1; Babylon's left-handed
      // scene; Filament's X = -x_probe), so the same camera sees the same
      // image in all four. Until session 4 each engine's image was the
      // left-right mirror of sh9 render's.
      const { disc, rim } = compare(img, ours, `${engine.tag}-${name}`);
      writeFigure(join(artifacts, `${engine.tag}-${name}.png`), ours, img);
      console.log(`${engine.name} ${engine.version(got.info)} vs sh9 render, ${name}: disc max ${pct(disc.max)} mean ${pct(disc.mean)} (${disc.n} px), rim max ${pct(rim.max)} (${rim.n} px), of the peak`);
      const [tolDisc, tolRim] = engine.tol;
      assert.ok(disc.n > 0.15 * SIZE * SIZE, `${name}: too few sphere pixels (${disc.n})`);
      assert.ok(disc.max < tolDisc, `${name}: disc ${disc.max}`);
      assert.ok(rim.max < tolRim, `${name}: rim ${rim.max}`);

      const bad = await engine.render(engine.mirror(light), peakOf(ours));
      const rm = compare(Float32Array.from(bad.pixels), ours, `${engine.tag}-${name}-mirrored`);
      console.log(`  the mirrored export: disc max ${pct(rm.disc.max)}`);
      assert.ok(rm.disc.max > 10 * tolDisc, `${name}: the mirrored export passed (${rm.disc.max})`);
    });
  }
