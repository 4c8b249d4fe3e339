// The orbit camera, a port of crates/sh9-render/src/camera.rs so the page
// and `sh9 render` frame a scene the same way: the same constants and
// formula, tested on the same cases (tests/framing/cases.json).
//
// The camera lives in the scene frame (a mesh's own axes, glTF's: +Y up,
// +Z its front). At yaw 0, pitch 0 it sits on the +Z side of the target
// looking down -Z, at the mesh's front; positive yaw orbits it toward +X,
// positive pitch raises it. The scene sits in the probe frame by
// PROBE_FROM_SCENE (math/mat.ts): the default view looks towards the map's
// centre +z, the map's right +x on the right, a latlong's seam behind.

import { type Box } from '../mesh/types';
import { type Mat4, type Vec3, add, cross, dot, length, normalize, scale, sub } from './mat';

export interface Orbit {
  yawDeg: number;
  pitchDeg: number;
  /** Distance as a multiple of the framing distance (1 = fits the object). */
  zoom: number;
  fovDeg: number;
}

export const defaultOrbit = (): Orbit => ({ yawDeg: 0, pitchDeg: 0, zoom: 1, fovDeg: 40 });

export interface Camera {
  eye: Vec3;
  right: Vec3;
  up: Vec3;
  forward: Vec3;
  fovYDeg: number;
  aspect: number;
  near: number;
  far: number;
}

/** sh9-render's framing constants (crates/sh9-render/src/camera.rs
 *  FRAME_FILL, FRAME_MIN_RADII): every corner of the box inside 95% of each
 *  half field of view, never nearer than 1.05 bounding-sphere radii. Both
 *  are tested on tests/framing/cases.json. */
export const FRAME_FILL = 0.95;
export const FRAME_MIN_RADII = 1.05;

/** The smallest distance from the box's centre along -forward at which
 *  every corner p (relative to the centre) projects inside FRAME_FILL of
 *  both half-extents: |p.right| <= t (D + p.forward) gives
 *  D >= |p.right| / t - p.forward, likewise for up (sh9-render's
 *  frame_box). */
function frameBox(b: Box, center: Vec3, right: Vec3, up: Vec3, forward: Vec3, halfH: number, halfV: number): number {
  const [th, tv] = [FRAME_FILL * halfH, FRAME_FILL * halfV];
  let d = 0;
  for (let k = 0; k < 8; k++) {
    const c: Vec3 = [k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]];
    const p = sub(c, center);
    const z = dot(p, forward);
    d = Math.max(d, Math.abs(dot(p, right)) / th - z, Math.abs(dot(p, up)) / tv - z);
  }
  return Math.max(d, FRAME_MIN_RADII * boxRadius(b));
}

const boxRadius = (b: Box): number => 0.5 * length(sub(b.max, b.min));

/** Resolves the orbit around the box's centre for a `width x height`
 *  viewport, as sh9-render's OrbitCamera::resolve with the default
 *  distance (times `zoom`): the same right vector (cos yaw, 0, -sin yaw),
 *  pitch limits, framing and depth range. */
export function resolve(o: Orbit, box: Box, width: number, height: number): Camera {
  const aspect = Math.max(width, 1) / Math.max(height, 1);
  const fov = Math.min(Math.max(o.fovDeg, 1), 170);
  const halfV = Math.tan((fov * Math.PI) / 360);
  const r = Math.max(boxRadius(box), 1e-6);
  const center = scale(add(box.min, box.max), 0.5);
  const yaw = (o.yawDeg * Math.PI) / 180;
  const pitch = (Math.min(Math.max(o.pitchDeg, -90), 90) * Math.PI) / 180;
  const dir: Vec3 = [Math.cos(pitch) * Math.sin(yaw), Math.sin(pitch), Math.cos(pitch) * Math.cos(yaw)];
  const forward = scale(dir, -1);
  const right: Vec3 = [Math.cos(yaw), 0, -Math.sin(yaw)];
  const up = normalize(cross(right, forward));
  const distance = Math.max(frameBox(box, center, right, up, forward, halfV * aspect, halfV) * o.zoom, 1e-6);
  const eye = add(center, scale(dir, distance));
  const far = (distance + r) * 1.01 + 1e-3;
  const near = Math.max(distance - r, far * 1e-4) * 0.99;
  return { eye, right, up, forward, fovYDeg: fov, aspect, near, far };
}

/** Camera-from-world (right-handed, looking down -z). */
export function view(c: Camera): Mat4 {
  const { right: r, up: u, forward: f, eye: e } = c;
  return [
    [r[0], r[1], r[2], -dot(r, e)],
    [u[0], u[1], u[2], -dot(u, e)],
    [-f[0], -f[1], -f[2], dot(f, e)],
    [0, 0, 0, 1],
  ];
}

/** Clip-from-camera with WebGPU's depth range [0, 1] (the WebGL2 vertex
 *  shader remaps z to [-1, 1]). */
export function projection(c: Camera): Mat4 {
  const t = 1 / Math.tan((c.fovYDeg * Math.PI) / 360);
  const n = c.near, f = c.far;
  return [
    [t / c.aspect, 0, 0, 0],
    [0, t, 0, 0],
    [0, 0, f / (n - f), (n * f) / (n - f)],
    [0, 0, -1, 0],
  ];
}

/** Unit world direction through the centre of pixel (x, y), row 0 at the top. */
export function ray(c: Camera, x: number, y: number, width: number, height: number): Vec3 {
  const t = Math.tan((c.fovYDeg * Math.PI) / 360);
  const nx = (2 * (x + 0.5)) / width - 1;
  const ny = 1 - (2 * (y + 0.5)) / height;
  return normalize(add(c.forward, add(scale(c.right, nx * t * c.aspect), scale(c.up, ny * t))));
}
