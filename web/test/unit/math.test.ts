// Camera and matrix helpers: analytic cases.
import { describe, expect, it } from 'vitest';
import framing from '../../../tests/framing/cases.json';
import { defaultOrbit, projection, ray, resolve, view } from '../../src/math/camera';
import { PROBE_FROM_SCENE, mul4, mul4Vec, normalMatrix, probeNormalMatrix, scaleTranslate, toColumns } from '../../src/math/mat';

describe('camera', () => {
  it('default view sits on +z looking down -z with +x to the right', () => {
    const c = resolve(defaultOrbit(), { min: [-1, -1, -1], max: [1, 1, 1] }, 100, 100);
    expect(c.eye[2]).toBeGreaterThan(1);
    expect(c.forward[2]).toBeCloseTo(-1, 12);
    expect(c.right[0]).toBeCloseTo(1, 12);
    expect(c.up[1]).toBeCloseTo(1, 12);
  });

  it('rays project back to their pixel centres (the shaders rely on it)', () => {
    const c = resolve({ ...defaultOrbit(), yawDeg: 30, pitchDeg: 20 }, { min: [-1, -1, -1], max: [1, 1, 1] }, 320, 200);
    const vp = mul4(projection(c), view(c));
    for (const [x, y] of [[0, 0], [160, 100], [319, 17]]) {
      const d = ray(c, x, y, 320, 200);
      // A point on the ray as far as the box's centre: inside the depth range.
      const t = Math.hypot(...c.eye);
      const p = [c.eye[0] + t * d[0], c.eye[1] + t * d[1], c.eye[2] + t * d[2], 1];
      const clip = mul4Vec(vp, p);
      // Double precision throughout: 1e-9 px is rounding.
      expect(((clip[0] / clip[3] + 1) / 2) * 320 - 0.5).toBeCloseTo(x, 9);
      expect(((1 - clip[1] / clip[3]) / 2) * 200 - 0.5).toBeCloseTo(y, 9);
      const z = clip[2] / clip[3];
      expect(z).toBeGreaterThanOrEqual(0);
      expect(z).toBeLessThanOrEqual(1);
    }
  });

  it('places the scene in the probe frame as sh9-render does (tests/framing/cases.json)', () => {
    expect(PROBE_FROM_SCENE).toEqual(framing.probe_from_scene);
    // A normal facing the default camera (+Z) is the probe's -z, where the
    // light behind the camera comes from; X and Y stay.
    const n = probeNormalMatrix(scaleTranslate(2, [1, 2, 3]));
    expect(n.slice(0, 3).map((r) => r.slice(0, 3))).toEqual([[0.5, 0, 0], [0, 0.5, 0], [0, 0, -0.5]]);
  });

  it('frames the shared cases as sh9-render does (tests/framing/cases.json)', () => {
    // The same file is read by crates/sh9-render/tests/framing.rs; its
    // expected values were computed independently from the definition.
    expect(framing.cases.length).toBe(5);
    for (const k of framing.cases) {
      const box = { min: k.min as [number, number, number], max: k.max as [number, number, number] };
      const c = resolve({ ...defaultOrbit(), yawDeg: k.yaw_deg, pitchDeg: k.pitch_deg, fovDeg: k.fov_deg }, box, k.width, k.height);
      const centre = [0, 1, 2].map((i) => (k.min[i] + k.max[i]) / 2);
      const d = Math.hypot(...[0, 1, 2].map((i) => c.eye[i] - centre[i]));
      // f64 trigonometry on both sides: 1e-12 relative is rounding.
      expect(Math.abs(d - k.distance), k.name).toBeLessThanOrEqual(1e-12 * k.distance);
      for (let i = 0; i < 3; i++) expect(Math.abs(c.eye[i] - k.eye[i]), k.name).toBeLessThanOrEqual(1e-12 * k.distance);
    }
  });

  it('the poles are well defined: at pitch -90 +x is right and +z up on screen', () => {
    const c = resolve({ ...defaultOrbit(), pitchDeg: -90 }, { min: [-1, -1, -1], max: [1, 1, 1] }, 100, 100);
    expect(c.right).toEqual([1, 0, -0]);
    expect(c.up[2]).toBeCloseTo(1, 12);
  });
});

describe('matrices', () => {
  it('toColumns transposes a row-major matrix', () => {
    const m = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]];
    expect(Array.from(toColumns(m)).slice(0, 4)).toEqual([1, 5, 9, 13]);
  });

  it('normalMatrix is the inverse transpose of the upper 3x3', () => {
    const m = scaleTranslate(2, [1, 2, 3]);
    m[0][1] = 0.5; // a shear, so the inverse transpose differs from m
    const n = normalMatrix(m);
    // (M^-T)^T M = M^-1 M = I on the 3x3 block.
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += n[k][i] * m[k][j];
        expect(s).toBeCloseTo(i === j ? 1 : 0, 12);
      }
  });
});
