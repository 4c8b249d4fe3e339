// The nine coefficients on the GPU in the page: the native projector's own
// compute shader, crates/sh9-render/src/shaders/project.wgsl (imported from
// that path at build time, not copied), with the constants and weight
// tables the sh9 core gives through wasm (sh9::gpu_tables), dispatched as
// sh9-render's ProjectionPlan does: one projection pass, tree reductions
// until one partial is left, `finish`. `rotate` then turns the coefficients
// on the GPU for the environment sliders, and the shading copies the result
// into its uniforms: no readback between the environment and the shading.

import projectWgsl from '../../../crates/sh9-render/src/shaders/project.wgsl?raw';

/** Texels (or partials) one workgroup reduces: WG * PER of project.wgsl. */
export const ITEMS_PER_GROUP = 256;
/** Bytes of project.wgsl's ShOut: 9 vec4 coefficients @0, the solid angle
 *  @144, three eq. 12 matrices @160 (see OUTPUT_LAYOUT in sh9-render). */
export const OUTPUT_BYTES = 352;
export const OUTPUT_MATRICES_OFFSET = 160;
/** Floats per partial (27 coefficients + the solid angle). */
const NV = 28;
/** Largest workgroup count along x in core WebGPU. */
const MAX_GROUPS_X = 65535;

/** A map as project.wgsl reads it (sh9-wasm's GpuUpload). */
export interface GpuUploadData {
  shape: 'latlong' | 'cube';
  width: number;
  height: number;
  /** RGBA f32, layer after layer (1 latlong layer or 6 cube faces). */
  texels: Float32Array;
  /** Latlong rows (binding 3) or cube solid angles (binding 5). */
  tableA: Float32Array;
  /** Latlong columns (binding 4); empty for a cube. */
  tableB: Float32Array;
}

interface Pass {
  pipeline: GPUComputePipeline;
  bind: GPUBindGroup;
  groups: [number, number];
}

function grid(n: number): [number, number] {
  const x = Math.min(Math.max(n, 1), MAX_GROUPS_X);
  return [x, Math.ceil(n / x)];
}

/** 27 coefficients (coefficient-major) read from a ShOut's floats. */
export function decodeCoeffs(f: Float32Array): Float64Array {
  const out = new Float64Array(27);
  for (let k = 0; k < 9; k++) for (let c = 0; c < 3; c++) out[3 * k + c] = f[4 * k + c];
  return out;
}

export class GpuProjector {
  /** The projection's result (ShOut); `rotate` reads it. */
  readonly projected: GPUBuffer;
  /** Coefficients edited on the page (ShOut layout), when they differ from
   *  the projection: what the user types is on the CPU by nature. */
  readonly edited: GPUBuffer;
  /** The rotated coefficients and their matrices: the shading's source. */
  readonly lit: GPUBuffer;
  private rotUniform: GPUBuffer;
  private rotBinds: { projected: GPUBindGroup; edited: GPUBindGroup };

  private constructor(
    private device: GPUDevice,
    private pipes: Record<'latlong' | 'cube' | 'reduce' | 'finish' | 'rotate', GPUComputePipeline>,
  ) {
    const d = device;
    const shOut = () => d.createBuffer({ size: OUTPUT_BYTES, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST });
    this.projected = shOut();
    this.edited = shOut();
    this.lit = shOut();
    this.rotUniform = d.createBuffer({ size: 27 * 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const rotBind = (src: GPUBuffer) =>
      d.createBindGroup({
        layout: pipes.rotate.getBindGroupLayout(0),
        entries: [
          { binding: 9, resource: { buffer: this.rotUniform } },
          { binding: 10, resource: { buffer: src } },
          { binding: 8, resource: { buffer: this.lit } },
        ],
      });
    this.rotBinds = { projected: rotBind(this.projected), edited: rotBind(this.edited) };
  }

  /** Compiles project.wgsl with the core's constants (`constants`:
   *  sh9-wasm's projectShaderConstants()). */
  static async create(device: GPUDevice, constants: string): Promise<GpuProjector> {
    const code = `// Constants from the sh9 core (basis: RH2001 eq. 3; c1..c5: eq. 12).\n${constants}\n${projectWgsl}`;
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ code, label: 'project.wgsl' });
    const pipe = (entryPoint: string) => device.createComputePipelineAsync({ label: entryPoint, layout: 'auto', compute: { module, entryPoint } });
    const [latlong, cube, reduce, finish, rotate] = await Promise.all(['project_latlong', 'project_cube', 'reduce', 'finish', 'rotate'].map(pipe));
    const err = await device.popErrorScope();
    if (err) throw new Error(`project.wgsl: ${err.message}`);
    return new GpuProjector(device, { latlong, cube, reduce, finish, rotate });
  }

  /** Uploads `up` and projects it into `projected`. Resolves with the wall
   *  time from the upload to the GPU's completion of the work (fenced with
   *  onSubmittedWorkDone: browsers do not all expose timestamp queries). */
  async project(up: GpuUploadData): Promise<{ ms: number }> {
    const d = this.device;
    const layers = up.shape === 'cube' ? 6 : 1;
    const count = up.width * up.height * layers;
    const made: (GPUBuffer | GPUTexture)[] = [];
    const storage = (data: Float32Array, usage = GPUBufferUsage.STORAGE) => {
      const b = d.createBuffer({ size: Math.max(16, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST });
      if (data.byteLength) d.queue.writeBuffer(b, 0, data as Float32Array<ArrayBuffer>);
      made.push(b);
      return b;
    };
    const partials = (n: number) => {
      const b = d.createBuffer({ size: Math.max(1, n) * NV * 4, usage: GPUBufferUsage.STORAGE });
      made.push(b);
      return b;
    };
    const params = (n: number, w: number, h: number, gx: number) => {
      const b = d.createBuffer({ size: 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      d.queue.writeBuffer(b, 0, new Uint32Array([n, w, h, gx]));
      made.push(b);
      return b;
    };
    await d.queue.onSubmittedWorkDone();
    const t0 = performance.now();
    const tex = d.createTexture({ size: [up.width, up.height, layers], format: 'rgba32float', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    made.push(tex);
    d.queue.writeTexture({ texture: tex }, up.texels as Float32Array<ArrayBuffer>, { bytesPerRow: 16 * up.width, rowsPerImage: up.height }, [up.width, up.height, layers]);
    let groups = Math.ceil(count / ITEMS_PER_GROUP);
    let out = partials(groups);
    const [gx, gy] = grid(groups);
    const passes: Pass[] = [];
    if (up.shape === 'latlong') {
      const p = this.pipes.latlong;
      passes.push({
        pipeline: p,
        groups: [gx, gy],
        bind: d.createBindGroup({
          layout: p.getBindGroupLayout(0),
          entries: [
            { binding: 0, resource: { buffer: params(count, up.width, up.height, gx) } },
            { binding: 1, resource: tex.createView({ dimension: '2d' }) },
            { binding: 3, resource: { buffer: storage(up.tableA) } },
            { binding: 4, resource: { buffer: storage(up.tableB) } },
            { binding: 7, resource: { buffer: out } },
          ],
        }),
      });
    } else {
      const p = this.pipes.cube;
      passes.push({
        pipeline: p,
        groups: [gx, gy],
        bind: d.createBindGroup({
          layout: p.getBindGroupLayout(0),
          entries: [
            { binding: 0, resource: { buffer: params(count, up.width, up.width, gx) } },
            { binding: 2, resource: tex.createView({ dimension: '2d-array' }) },
            { binding: 5, resource: { buffer: storage(up.tableA) } },
            { binding: 7, resource: { buffer: out } },
          ],
        }),
      });
    }
    while (groups > 1) {
      const n = groups;
      groups = Math.ceil(n / ITEMS_PER_GROUP);
      const next = partials(groups);
      const [rx, ry] = grid(groups);
      const p = this.pipes.reduce;
      passes.push({
        pipeline: p,
        groups: [rx, ry],
        bind: d.createBindGroup({
          layout: p.getBindGroupLayout(0),
          entries: [
            { binding: 0, resource: { buffer: params(n, 0, 0, rx) } },
            { binding: 6, resource: { buffer: out } },
            { binding: 7, resource: { buffer: next } },
          ],
        }),
      });
      out = next;
    }
    passes.push({
      pipeline: this.pipes.finish,
      groups: [1, 1],
      bind: d.createBindGroup({
        layout: this.pipes.finish.getBindGroupLayout(0),
        entries: [
          { binding: 6, resource: { buffer: out } },
          { binding: 8, resource: { buffer: this.projected } },
        ],
      }),
    });
    d.pushErrorScope('validation');
    const enc = d.createCommandEncoder({ label: 'sh9 projection' });
    const cp = enc.beginComputePass({ label: 'sh9 projection' });
    for (const p of passes) {
      cp.setPipeline(p.pipeline);
      cp.setBindGroup(0, p.bind);
      cp.dispatchWorkgroups(p.groups[0], p.groups[1]);
    }
    cp.end();
    d.queue.submit([enc.finish()]);
    await d.queue.onSubmittedWorkDone();
    const ms = performance.now() - t0;
    const err = await d.popErrorScope();
    for (const m of made) m.destroy();
    if (err) throw new Error(`GPU projection: ${err.message}`);
    return { ms };
  }

  /** Writes page-edited coefficients (27, coefficient-major) to `edited`. */
  setEdited(coeffs: ArrayLike<number>): void {
    const f = new Float32Array(OUTPUT_BYTES / 4);
    for (let k = 0; k < 9; k++) for (let c = 0; c < 3; c++) f[4 * k + c] = coeffs[3 * k + c];
    f[36] = 4 * Math.PI;
    this.device.queue.writeBuffer(this.edited, 0, f);
  }

  /** Records `rotate` (the uniform from sh9-wasm's rotationUniform) from
   *  the projection or the edited coefficients into `lit`. */
  encodeRotation(enc: GPUCommandEncoder, rotation: Float32Array, source: 'projected' | 'edited'): void {
    this.device.queue.writeBuffer(this.rotUniform, 0, rotation as Float32Array<ArrayBuffer>);
    const cp = enc.beginComputePass({ label: 'sh9 rotation' });
    cp.setPipeline(this.pipes.rotate);
    cp.setBindGroup(0, this.rotBinds[source]);
    cp.dispatchWorkgroups(1);
    cp.end();
  }

  /** Reads a ShOut buffer back (for the page's table of GPU values and the
   *  tests; never on the way to the shading). */
  async read(which: 'projected' | 'lit'): Promise<Float32Array> {
    const d = this.device;
    const staging = d.createBuffer({ size: OUTPUT_BYTES, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const enc = d.createCommandEncoder();
    enc.copyBufferToBuffer(this[which], 0, staging, 0, OUTPUT_BYTES);
    d.queue.submit([enc.finish()]);
    await staging.mapAsync(GPUMapMode.READ);
    const f = new Float32Array(staging.getMappedRange().slice(0));
    staging.unmap();
    staging.destroy();
    return f;
  }
}
