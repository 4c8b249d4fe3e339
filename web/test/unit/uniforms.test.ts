// The uniform buffers the page packs (src/gpu/uniforms.ts) against the WGSL
// structs as naga lays them out: uniforms.gen.json is written by
// crates/sh9-shadergen from sh9.wgsl and background.wgsl (and checked
// current by scripts/test.d/15-shaders.sh), so a field moved in the WGSL
// fails here until the packing follows.
import { describe, expect, it } from 'vitest';
import layout from '../../src/gpu/uniforms.gen.json';
import { PARAMS_BYTES, UNIFORM_BYTES, UNIFORM_MATRICES_OFFSET, packParams, packUniforms } from '../../src/gpu/uniforms';
import { identity4 } from '../../src/math/mat';
import { defaultOrbit, resolve } from '../../src/math/camera';
import { type Frame } from '../../src/gpu/types';

type Struct = { size: number; members: { name: string; offset: number; size: number }[] };
const member = (s: Struct, name: string) => {
  const m = s.members.find((x) => x.name === name);
  if (!m) throw new Error(`no member ${name} in the WGSL struct`);
  return m;
};

function frame(): Frame {
  const irr = Array.from({ length: 48 }, (_, i) => i + 0.5);
  // A model matrix with distinct entries, to see column-major order.
  const model = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [0, 0, 0, 1]];
  return {
    width: 64, height: 48, camera: resolve(defaultOrbit(), { min: [-1, -1, -1], max: [1, 1, 1] }, 64, 48), viewProj: identity4(), model,
    irradiance: irr, exposure: 2.5, tonemap: 2, envRotation: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], showBackground: true, clear: [0, 0, 0],
  };
}

describe('sh9.wgsl Uniforms, as naga lays it out', () => {
  const u = layout.Uniforms as Struct;
  it('has the size the page allocates', () => {
    expect(u.size).toBe(UNIFORM_BYTES);
    expect(u.members.map((m) => m.name)).toEqual(['view_proj', 'model', 'normal_matrix', 'irr_r', 'irr_g', 'irr_b', 'base_color', 'exposure', 'tonemap', 'flags', '_pad']);
  });

  it('has the three irradiance matrices where the GPU lighting copies them', () => {
    // WebGpuRenderer copies 192 bytes (irr_r, irr_g, irr_b) from the
    // projector's output to this offset; they must be contiguous.
    expect(member(u, 'irr_r').offset).toBe(UNIFORM_MATRICES_OFFSET);
    expect(member(u, 'irr_g').offset).toBe(UNIFORM_MATRICES_OFFSET + 64);
    expect(member(u, 'irr_b').offset).toBe(UNIFORM_MATRICES_OFFSET + 128);
    expect(member(u, 'irr_b').size).toBe(64);
  });

  it('packs every field at the offset naga gives it', () => {
    const buf = packUniforms(frame(), [0.1, 0.2, 0.3, 1], 2);
    const fl = new Float32Array(buf);
    const u32 = new Uint32Array(buf);
    const at = (name: string) => member(u, name).offset / 4;
    // model column 0 is (1, 5, 9, 0): WGSL matrices are column-major.
    expect(Array.from(fl.subarray(at('model'), at('model') + 4))).toEqual([1, 5, 9, 0]);
    expect(fl[at('view_proj')]).toBe(1);
    // irr_r starts with the first coefficient, irr_b ends with the last.
    expect(fl[at('irr_r')]).toBe(0.5);
    expect(fl[at('irr_g')]).toBe(16.5);
    expect(fl[at('irr_b') + 15]).toBe(47.5);
    // 0.3 rounded to f32: 7 digits.
    expect(fl[at('base_color') + 2]).toBeCloseTo(0.3, 7);
    expect(fl[at('exposure')]).toBe(2.5);
    expect(u32[at('tonemap')]).toBe(2);
    expect(u32[at('flags')]).toBe(2);
  });
});

describe('background.wgsl Params, as naga lays it out', () => {
  const p = layout.Params as Struct;
  it('packs the rays, R^T and the view at the offsets naga gives them', () => {
    expect(p.size).toBe(PARAMS_BYTES);
    const f = frame();
    const fl = packParams(f);
    const at = (name: string) => member(p, name).offset / 4;
    expect(Array.from(fl.subarray(at('right'), at('right') + 3))).toEqual(f.camera.right.map(Math.fround));
    expect(Array.from(fl.subarray(at('forward'), at('forward') + 3))).toEqual(f.camera.forward.map(Math.fround));
    // The rows of R^T P, P = diag(1, 1, -1) (the scene's -Z is the probe's
    // +z): row 0 of R^T is column 0 of R, (0, -1, 0); row 2 (0, 0, 1)
    // becomes (0, 0, -1).
    expect(Array.from(fl.subarray(at('rt0'), at('rt0') + 3))).toEqual([0, -1, 0]);
    expect(Array.from(fl.subarray(at('rt1'), at('rt1') + 3))).toEqual([1, 0, 0]);
    expect(Array.from(fl.subarray(at('rt2'), at('rt2') + 3))).toEqual([0, 0, -1]);
    expect(fl[at('view')]).toBe(64);
    expect(fl[at('view') + 1]).toBe(48);
    expect(fl[at('view') + 3]).toBeCloseTo(64 / 48, 6);
  });
});
