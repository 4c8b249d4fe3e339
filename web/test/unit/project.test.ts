// The page's GPU projector must dispatch project.wgsl as the shader is
// written (sh9-render's ProjectionPlan does the same on the native side).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ITEMS_PER_GROUP, OUTPUT_BYTES, OUTPUT_MATRICES_OFFSET, decodeCoeffs } from '../../src/gpu/project';

const wgsl = readFileSync(new URL('../../../crates/sh9-render/src/shaders/project.wgsl', import.meta.url), 'utf8');
const plan = readFileSync(new URL('../../../crates/sh9-render/src/project/plan.rs', import.meta.url), 'utf8');

describe('project.wgsl as the page dispatches it', () => {
  it('has the entry points the page builds pipelines for', () => {
    for (const e of ['project_latlong', 'project_cube', 'reduce', 'finish', 'rotate']) expect(wgsl).toMatch(new RegExp(`fn ${e}\\(`));
  });

  it('reduces WG * PER items per workgroup, as the page assumes', () => {
    const wg = Number(/const WG: u32 = (\d+)u;/.exec(wgsl)![1]);
    const per = Number(/const PER: u32 = (\d+)u;/.exec(wgsl)![1]);
    expect(wg * per).toBe(ITEMS_PER_GROUP);
  });

  it('lays out ShOut as sh9-render documents it', () => {
    expect(plan).toMatch(new RegExp(`OUTPUT_SIZE: u64 = ${OUTPUT_BYTES};`));
    expect(plan).toMatch(new RegExp(`OUTPUT_MATRICES_OFFSET: u64 = ${OUTPUT_MATRICES_OFFSET};`));
  });

  it('reads the coefficients out of the vec4 rows', () => {
    const f = new Float32Array(OUTPUT_BYTES / 4);
    for (let k = 0; k < 9; k++) f.set([10 * k, 10 * k + 1, 10 * k + 2, -1], 4 * k);
    const c = decodeCoeffs(f);
    expect(Array.from(c.slice(0, 6))).toEqual([0, 1, 2, 10, 11, 12]);
    expect(c[26]).toBe(82);
  });
});
