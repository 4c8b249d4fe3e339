// WebGPU renderer. The lit surface and the background are drawn by the
// native renderer's own shader file, crates/sh9-render/src/shaders/sh9.wgsl
// (imported from that path at build time, not copied): vs_main/fs_main and
// vs_background/fs_background, with the Uniforms layout documented there.
// Only the per-pixel background lookup (background.wgsl) is the page's own:
// sh9-render does it on the CPU. The coefficients are projected and rotated
// on the GPU by sh9-render's project.wgsl (./project.ts); the shading reads
// them from there (a buffer copy into its uniforms) with no readback.

import sh9Wgsl from '../../../crates/sh9-render/src/shaders/sh9.wgsl?raw';
import backgroundWgsl from './background.wgsl?raw';
import { type Mesh } from '../mesh/types';
import { FLAG_SRGB_IN_SHADER, type Frame, type GpuProjected, type Renderer } from './types';
import { PARAMS_BYTES, UNIFORM_BYTES, UNIFORM_MATRICES_OFFSET, packParams, packUniforms, surfaceFlags } from './uniforms';
import { GpuProjector, type GpuUploadData, OUTPUT_MATRICES_OFFSET, decodeCoeffs } from './project';

interface GpuPart {
  pos: GPUBuffer;
  nrm: GPUBuffer;
  uv: GPUBuffer;
  idx: GPUBuffer;
  count: number;
  uniforms: GPUBuffer;
  bind: GPUBindGroup;
  baseColor: number[];
}

export class WebGpuRenderer implements Renderer {
  readonly kind = 'webgpu' as const;
  description = '';
  onLost?: (msg: string) => void;
  private device!: GPUDevice;
  private context: GPUCanvasContext | null = null;
  /** Readback mode: draw offscreen and show the pixels in a 2D canvas. */
  private ctx2d: CanvasRenderingContext2D | null = null;
  private busy = false;
  private pending: Frame | null = null;
  private format!: GPUTextureFormat;
  private surface!: GPURenderPipeline;
  private bgDraw!: GPURenderPipeline;
  private bgCompute!: GPUComputePipeline;
  private sampler!: GPUSampler;
  private white!: GPUTexture;
  private env: GPUTexture | null = null;
  private parts: GpuPart[] = [];
  private bgUniforms!: GPUBuffer;
  private bgParams!: GPUBuffer;
  private bgTex: GPUTexture | null = null;
  private bgBinds: { draw: GPUBindGroup; compute: GPUBindGroup } | null = null;
  private depth: GPUTexture | null = null;
  /** The GPU projector, when project.wgsl compiled on this device. */
  private projector: GpuProjector | null = null;
  /** Why there is no projector (shown by the page). */
  projectorError = '';
  /** Frames whose lighting came through the GPU rotation (tests, page). */
  gpuLitFrames = 0;
  /** Whether `projector.projected` holds the current map's coefficients. */
  private hasProjection = false;

  private constructor(private canvas: HTMLCanvasElement) {}

  /** Throws when WebGPU or an adapter is unavailable. `readback`: never
   *  configure the canvas for WebGPU; render offscreen, read the pixels back
   *  and show them through a 2D context (slower; for headless Chromium,
   *  whose WebGPU canvases lose their device when run with --disable-gpu). */
  static async create(canvas: HTMLCanvasElement, readback = false, projectConstants?: string): Promise<WebGpuRenderer> {
    if (!('gpu' in navigator) || !navigator.gpu) throw new Error('this browser has no WebGPU (navigator.gpu is missing)');
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) throw new Error('WebGPU is present but no adapter is available');
    const r = new WebGpuRenderer(canvas);
    r.device = await adapter.requestDevice();
    const info = adapter.info;
    r.description = [info?.vendor, info?.architecture, info?.description].filter(Boolean).join(' ') || 'WebGPU adapter';
    r.device.lost.then((l) => r.onLost?.(`WebGPU device lost: ${l.message || l.reason}`));
    r.device.addEventListener('uncapturederror', (e) => r.onLost?.(`WebGPU error: ${(e as GPUUncapturedErrorEvent).error.message}`));
    await r.init(readback);
    if (projectConstants !== undefined)
      try {
        r.projector = await GpuProjector.create(r.device, projectConstants);
      } catch (e) {
        r.projectorError = e instanceof Error ? e.message : String(e);
      }
    return r;
  }

  /** Projects a map on the GPU (project.wgsl) into the buffer the shading
   *  reads; resolves with the fenced wall time and, read back for the
   *  page's display only, the coefficients. */
  async project(up: GpuUploadData): Promise<GpuProjected> {
    if (!this.projector) throw new Error(this.projectorError || 'no GPU projector');
    this.hasProjection = false;
    const { ms } = await this.projector.project(up);
    this.hasProjection = true;
    const f = await this.projector.read('projected');
    return { ms, coeffs: decodeCoeffs(f), solidAngle: f[36] };
  }

  /** A new map is on its way: its projection is not in the buffer yet. */
  forgetProjection(): void {
    this.hasProjection = false;
  }

  get canProject(): boolean {
    return this.projector !== null;
  }

  /** The largest texture layer this device takes. */
  get maxTextureDim(): number {
    return this.device.limits.maxTextureDimension2D;
  }

  /** The rotated coefficients the shading last used, read back (tests). */
  async readLit(): Promise<Float64Array> {
    if (!this.projector) throw new Error('no GPU projector');
    return decodeCoeffs(await this.projector.read('lit'));
  }

  /** Resolves when no readback frame is in flight. */
  async idle(): Promise<void> {
    while (this.busy) await new Promise((r) => setTimeout(r, 5));
  }

  private async init(readback: boolean): Promise<void> {
    const d = this.device;
    if (readback) {
      this.format = 'rgba8unorm';
      this.ctx2d = this.canvas.getContext('2d');
      if (!this.ctx2d) throw new Error('could not get a 2D canvas context for WebGPU readback');
      this.description += ' (readback display)';
    } else {
      const ctx = this.canvas.getContext('webgpu');
      if (!ctx) throw new Error('could not get a WebGPU canvas context');
      this.context = ctx;
      this.format = navigator.gpu.getPreferredCanvasFormat();
      ctx.configure({ device: d, format: this.format, alphaMode: 'opaque' });
    }
    d.pushErrorScope('validation');
    const sh9 = d.createShaderModule({ code: sh9Wgsl, label: 'sh9.wgsl' });
    const bg = d.createShaderModule({ code: backgroundWgsl, label: 'background.wgsl' });
    const vtx = (loc: number, comps: 2 | 3): GPUVertexBufferLayout => ({
      arrayStride: 4 * comps,
      attributes: [{ shaderLocation: loc, offset: 0, format: comps === 3 ? 'float32x3' : 'float32x2' }],
    });
    this.surface = d.createRenderPipeline({
      label: 'surface',
      layout: 'auto',
      vertex: { module: sh9, entryPoint: 'vs_main', buffers: [vtx(0, 3), vtx(1, 3), vtx(2, 2)] },
      fragment: { module: sh9, entryPoint: 'fs_main', targets: [{ format: this.format }] },
      // Both sides are drawn; fs_main picks the seen side (front_facing).
      primitive: { topology: 'triangle-list', cullMode: 'none', frontFace: 'ccw' },
      depthStencil: { format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less' },
    });
    this.bgDraw = d.createRenderPipeline({
      label: 'background',
      layout: 'auto',
      vertex: { module: sh9, entryPoint: 'vs_background' },
      fragment: { module: sh9, entryPoint: 'fs_background', targets: [{ format: this.format }] },
      primitive: { topology: 'triangle-list' },
      depthStencil: { format: 'depth24plus', depthWriteEnabled: false, depthCompare: 'always' },
    });
    this.bgCompute = d.createComputePipeline({ label: 'background lookup', layout: 'auto', compute: { module: bg, entryPoint: 'cs_background' } });
    const err = await d.popErrorScope();
    if (err) throw new Error(`WebGPU pipeline creation failed: ${err.message}`);
    this.sampler = d.createSampler({ magFilter: 'linear', minFilter: 'linear', addressModeU: 'repeat', addressModeV: 'repeat' });
    this.white = this.rgba8Texture(new Uint8Array([255, 255, 255, 255]), 1, 1);
    this.bgUniforms = d.createBuffer({ size: UNIFORM_BYTES, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.bgParams = d.createBuffer({ size: PARAMS_BYTES, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    // A 1x1 black environment until a map arrives.
    this.setEnvironment(new Float32Array([0, 0, 0, 1]), 1, 1);
  }

  private rgba8Texture(data: Uint8Array, w: number, h: number): GPUTexture {
    const t = this.device.createTexture({ size: [w, h], format: 'rgba8unorm-srgb', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    this.device.queue.writeTexture({ texture: t }, data as Uint8Array<ArrayBuffer>, { bytesPerRow: 4 * w }, [w, h]);
    return t;
  }

  setEnvironment(rgba: Float32Array, width: number, height: number): void {
    this.env?.destroy();
    this.env = this.device.createTexture({ size: [width, height], format: 'rgba32float', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    this.device.queue.writeTexture({ texture: this.env }, rgba as Float32Array<ArrayBuffer>, { bytesPerRow: 16 * width }, [width, height]);
    this.bgBinds = null;
  }

  setMesh(mesh: Mesh): void {
    for (const p of this.parts) [p.pos, p.nrm, p.uv, p.idx, p.uniforms].forEach((b) => b.destroy());
    const d = this.device;
    const buffer = (data: Float32Array | Uint32Array, usage: number): GPUBuffer => {
      const b = d.createBuffer({ size: Math.max(4, Math.ceil(data.byteLength / 4) * 4), usage: usage | GPUBufferUsage.COPY_DST });
      d.queue.writeBuffer(b, 0, data as Float32Array<ArrayBuffer>);
      return b;
    };
    this.parts = mesh.parts.map((p) => {
      const uniforms = d.createBuffer({ size: UNIFORM_BYTES, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      let tex = this.white;
      if (p.texture) {
        tex = d.createTexture({ size: [p.texture.width, p.texture.height], format: 'rgba8unorm-srgb', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT });
        d.queue.copyExternalImageToTexture({ source: p.texture }, { texture: tex }, [p.texture.width, p.texture.height]);
      }
      const bind = d.createBindGroup({
        layout: this.surface.getBindGroupLayout(0),
        entries: [
          { binding: 0, resource: { buffer: uniforms } },
          { binding: 1, resource: tex.createView() },
          { binding: 2, resource: this.sampler },
        ],
      });
      return {
        pos: buffer(p.positions, GPUBufferUsage.VERTEX),
        nrm: buffer(p.normals, GPUBufferUsage.VERTEX),
        uv: buffer(p.uvs, GPUBufferUsage.VERTEX),
        idx: buffer(p.indices, GPUBufferUsage.INDEX),
        count: p.indices.length,
        uniforms,
        bind,
        baseColor: p.baseColor,
      };
    });
  }

  private ensureTargets(w: number, h: number): void {
    if (this.depth && this.depth.width === w && this.depth.height === h && this.bgBinds) return;
    const d = this.device;
    if (!this.depth || this.depth.width !== w || this.depth.height !== h) {
      this.depth?.destroy();
      this.bgTex?.destroy();
      this.depth = d.createTexture({ size: [w, h], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT });
      this.bgTex = d.createTexture({ size: [w, h], format: 'rgba32float', usage: GPUTextureUsage.STORAGE_BINDING | GPUTextureUsage.TEXTURE_BINDING });
    }
    this.bgBinds = {
      draw: d.createBindGroup({
        layout: this.bgDraw.getBindGroupLayout(0),
        entries: [
          { binding: 0, resource: { buffer: this.bgUniforms } },
          { binding: 3, resource: this.bgTex!.createView() },
        ],
      }),
      compute: d.createBindGroup({
        layout: this.bgCompute.getBindGroupLayout(0),
        entries: [
          { binding: 0, resource: { buffer: this.bgParams } },
          { binding: 1, resource: this.env!.createView() },
          { binding: 2, resource: this.bgTex!.createView() },
        ],
      }),
    };
  }

  render(f: Frame): void {
    if (this.context) {
      this.draw(f, this.context.getCurrentTexture().createView());
      return;
    }
    // Readback display: one frame in flight, the latest request wins.
    this.pending = f;
    if (this.busy) return;
    this.busy = true;
    void (async () => {
      while (this.pending) {
        const next = this.pending;
        this.pending = null;
        try {
          const c = await this.capture(next);
          this.ctx2d!.putImageData(new ImageData(new Uint8ClampedArray(c.data), c.width, c.height), 0, 0);
        } catch (e) {
          this.onLost?.(`WebGPU readback failed: ${e instanceof Error ? e.message : e}`);
        }
      }
      this.busy = false;
    })();
  }

  /** Renders `f` into an offscreen texture of the canvas format and reads
   *  it back: RGBA8, row 0 at the top. (Headless Chromium does not composite
   *  WebGPU canvases into screenshots, so the tests read the GPU output.) */
  async capture(f: Frame): Promise<{ width: number; height: number; data: Uint8Array }> {
    const d = this.device;
    const { width: w, height: h } = f;
    const tex = d.createTexture({ size: [w, h], format: this.format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
    this.draw(f, tex.createView());
    const row = Math.ceil((4 * w) / 256) * 256;
    const buf = d.createBuffer({ size: row * h, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const enc = d.createCommandEncoder();
    enc.copyTextureToBuffer({ texture: tex }, { buffer: buf, bytesPerRow: row }, [w, h]);
    d.queue.submit([enc.finish()]);
    await buf.mapAsync(GPUMapMode.READ);
    const src = new Uint8Array(buf.getMappedRange());
    const data = new Uint8Array(4 * w * h);
    const bgra = this.format.startsWith('bgra');
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) {
        const i = y * row + 4 * x, o = 4 * (y * w + x);
        data[o] = src[i + (bgra ? 2 : 0)];
        data[o + 1] = src[i + 1];
        data[o + 2] = src[i + (bgra ? 0 : 2)];
        data[o + 3] = src[i + 3];
      }
    buf.unmap();
    buf.destroy();
    tex.destroy();
    return { width: w, height: h, data };
  }

  private draw(f: Frame, target: GPUTextureView): void {
    const { width: w, height: h } = f;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this.ensureTargets(w, h);
    const d = this.device;
    const flags = surfaceFlags(f);
    for (const p of this.parts) d.queue.writeBuffer(p.uniforms, 0, packUniforms(f, p.baseColor, flags));
    d.queue.writeBuffer(this.bgUniforms, 0, packUniforms(f, [1, 1, 1, 1], FLAG_SRGB_IN_SHADER));
    d.queue.writeBuffer(this.bgParams, 0, packParams(f));

    const enc = d.createCommandEncoder();
    const g = f.gpuLighting;
    if (g && this.projector && (g.source !== 'projected' || this.hasProjection)) {
      // Lighting on the GPU: rotate the coefficients where the projector
      // left them (or the page's edited values), then copy the matrices
      // into every part's uniforms, over the CPU matrices written above.
      if (g.source !== 'projected') this.projector.setEdited(g.source);
      this.projector.encodeRotation(enc, g.rotation, g.source === 'projected' ? 'projected' : 'edited');
      for (const p of this.parts) enc.copyBufferToBuffer(this.projector.lit, OUTPUT_MATRICES_OFFSET, p.uniforms, UNIFORM_MATRICES_OFFSET, 192);
      this.gpuLitFrames++;
    }
    if (f.showBackground) {
      const cp = enc.beginComputePass();
      cp.setPipeline(this.bgCompute);
      cp.setBindGroup(0, this.bgBinds!.compute);
      cp.dispatchWorkgroups(Math.ceil(w / 8), Math.ceil(h / 8));
      cp.end();
    }
    const clear = f.clear.map((c) => Math.min(Math.max(c, 0), 1));
    const pass = enc.beginRenderPass({
      colorAttachments: [{ view: target, loadOp: 'clear', storeOp: 'store', clearValue: { r: clear[0], g: clear[1], b: clear[2], a: 1 } }],
      depthStencilAttachment: { view: this.depth!.createView(), depthLoadOp: 'clear', depthClearValue: 1, depthStoreOp: 'discard' },
    });
    if (f.showBackground) {
      pass.setPipeline(this.bgDraw);
      pass.setBindGroup(0, this.bgBinds!.draw);
      pass.draw(3);
    }
    pass.setPipeline(this.surface);
    for (const p of this.parts) {
      pass.setBindGroup(0, p.bind);
      pass.setVertexBuffer(0, p.pos);
      pass.setVertexBuffer(1, p.nrm);
      pass.setVertexBuffer(2, p.uv);
      pass.setIndexBuffer(p.idx, 'uint32');
      pass.drawIndexed(p.count);
    }
    pass.end();
    d.queue.submit([enc.finish()]);
  }
}
