// WebGL2 fallback renderer: the same scene, uniform buffers and output
// encoding as the WebGPU path, drawn by GLSL that naga generated from the
// same WGSL (glsl.gen.ts; crates/sh9-shadergen writes it). Nothing here
// spells a shader name: the uniform blocks and samplers are bound by the
// WGSL @binding the generated file records next to naga's name (uniform
// buffer binding point = texture unit = that binding number).
//
// naga's ADJUST_COORDINATE_SPACE output flips clip-space y (as wgpu's GL
// back end does), so the frame is drawn into an offscreen framebuffer whose
// row 0 is the image's top row, as in WebGPU: gl_FragCoord then counts rows
// from the top like WGSL's @builtin(position), and the flipped winding is
// undone by frontFace(CW). The canvas gets the frame through a y-flipping
// blit; capture reads the framebuffer as it is.
//
// The background takes WebGPU's two steps: background.wgsl's lookup (here
// its fragment entry fs_env, WebGL2 having no compute) into an RGBA32F
// texture the size of the canvas, then sh9.wgsl's fs_background.

import { type Mesh } from '../mesh/types';
import { BACKGROUND, ENV_LOOKUP, type GlslProgram, SURFACE } from './glsl.gen';
import { FLAG_SRGB_IN_SHADER, type Frame, type Renderer } from './types';
import { PARAMS_BYTES, UNIFORM_BYTES, packParams, packUniforms, surfaceFlags } from './uniforms';

interface GlPart {
  vao: WebGLVertexArrayObject;
  buffers: WebGLBuffer[];
  count: number;
  tex: WebGLTexture;
  baseColor: number[];
}

/** The offscreen targets of one canvas size. */
interface Targets {
  width: number;
  height: number;
  /** The frame: RGBA8 colour and a 24-bit depth buffer. */
  frame: WebGLFramebuffer;
  /** background_tex (RGBA32F, linear radiance per pixel) and its framebuffer. */
  bgTex: WebGLTexture;
  bg: WebGLFramebuffer;
  renderbuffers: WebGLRenderbuffer[];
}

/** WGSL bindings of sh9.wgsl's and background.wgsl's resources. */
const BIND_UNIFORMS = 0;
const BIND_BASE_COLOR = 1;
const BIND_ENV = 1;
const BIND_BACKGROUND = 3;

function compile(gl: WebGL2RenderingContext, p: GlslProgram): WebGLProgram {
  const prog = gl.createProgram()!;
  for (const [type, src] of [[gl.VERTEX_SHADER, p.vertex], [gl.FRAGMENT_SHADER, p.fragment]] as const) {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`WebGL2 shader (${p.entryPoints}): ${gl.getShaderInfoLog(s)}`);
    gl.attachShader(prog, s);
  }
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(`WebGL2 program (${p.entryPoints}): ${gl.getProgramInfoLog(prog)}`);
  // Bind by WGSL binding: block -> uniform buffer binding point, sampler ->
  // texture unit, each the binding number.
  gl.useProgram(prog);
  for (const b of p.blocks) {
    const index = gl.getUniformBlockIndex(prog, b.name);
    if (index === gl.INVALID_INDEX) throw new Error(`WebGL2 program (${p.entryPoints}): no uniform block ${b.name}`);
    gl.uniformBlockBinding(prog, index, b.binding);
  }
  for (const s of p.samplers) {
    const loc = gl.getUniformLocation(prog, s.name);
    if (loc === null) throw new Error(`WebGL2 program (${p.entryPoints}): no sampler ${s.name}`);
    gl.uniform1i(loc, s.binding);
  }
  gl.useProgram(null);
  return prog;
}

export class WebGl2Renderer implements Renderer {
  readonly kind = 'webgl2' as const;
  description = '';
  private gl: WebGL2RenderingContext;
  private surface: WebGLProgram;
  private bgDraw: WebGLProgram;
  private envLookup: WebGLProgram;
  private env: WebGLTexture;
  private white: WebGLTexture;
  private parts: GlPart[] = [];
  private emptyVao: WebGLVertexArrayObject;
  private surfaceUbo: WebGLBuffer;
  private bgUbo: WebGLBuffer;
  private paramsUbo: WebGLBuffer;
  private targets: Targets | null = null;

  constructor(private canvas: HTMLCanvasElement) {
    // preserveDrawingBuffer: screenshots and toDataURL see the last frame.
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, alpha: false });
    if (!gl) throw new Error('this browser has neither WebGPU nor WebGL2');
    // background_tex is an RGBA32F render target.
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('WebGL2 without EXT_color_buffer_float (needed to draw the background)');
    this.gl = gl;
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    this.description = String(dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    this.surface = compile(gl, SURFACE);
    this.bgDraw = compile(gl, BACKGROUND);
    this.envLookup = compile(gl, ENV_LOOKUP);
    this.surfaceUbo = this.ubo(UNIFORM_BYTES);
    this.bgUbo = this.ubo(UNIFORM_BYTES);
    this.paramsUbo = this.ubo(PARAMS_BYTES);
    this.env = gl.createTexture()!;
    this.white = this.rgba8(new Uint8Array([255, 255, 255, 255]), 1, 1);
    this.emptyVao = gl.createVertexArray()!;
    this.setEnvironment(new Float32Array([0, 0, 0, 1]), 1, 1);
  }

  private ubo(bytes: number): WebGLBuffer {
    const gl = this.gl;
    const b = gl.createBuffer()!;
    gl.bindBuffer(gl.UNIFORM_BUFFER, b);
    gl.bufferData(gl.UNIFORM_BUFFER, bytes, gl.DYNAMIC_DRAW);
    gl.bindBuffer(gl.UNIFORM_BUFFER, null);
    return b;
  }

  private upload(ubo: WebGLBuffer, data: ArrayBuffer | Float32Array): void {
    const gl = this.gl;
    gl.bindBuffer(gl.UNIFORM_BUFFER, ubo);
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, data);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, BIND_UNIFORMS, ubo);
  }

  private bindTexture(binding: number, tex: WebGLTexture | null): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + binding);
    gl.bindTexture(gl.TEXTURE_2D, tex);
  }

  private rgba8(data: Uint8Array | ImageBitmap, w: number, h: number): WebGLTexture {
    const gl = this.gl;
    const t = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    if (data instanceof Uint8Array) gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    else gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    return t;
  }

  /** An RGBA32F texture read with texelFetch (no filtering). */
  private float32(tex: WebGLTexture, w: number, h: number, data: Float32Array | null): void {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, w, h, 0, gl.RGBA, gl.FLOAT, data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  }

  setEnvironment(rgba: Float32Array, width: number, height: number): void {
    this.float32(this.env, width, height, rgba);
  }

  setMesh(mesh: Mesh): void {
    const gl = this.gl;
    for (const p of this.parts) {
      gl.deleteVertexArray(p.vao);
      p.buffers.forEach((b) => gl.deleteBuffer(b));
      if (p.tex !== this.white) gl.deleteTexture(p.tex);
    }
    this.parts = mesh.parts.map((p) => {
      const vao = gl.createVertexArray()!;
      gl.bindVertexArray(vao);
      const buffers: WebGLBuffer[] = [];
      // sh9.wgsl VsIn: @location(0) position, (1) normal, (2) uv.
      ([[p.positions, 3], [p.normals, 3], [p.uvs, 2]] as const).forEach(([data, comps], loc) => {
        const b = gl.createBuffer()!;
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, comps, gl.FLOAT, false, 0, 0);
        buffers.push(b);
      });
      const ib = gl.createBuffer()!;
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, p.indices, gl.STATIC_DRAW);
      buffers.push(ib);
      gl.bindVertexArray(null);
      const tex = p.texture ? this.rgba8(p.texture, p.texture.width, p.texture.height) : this.white;
      return { vao, buffers, count: p.indices.length, tex, baseColor: p.baseColor };
    });
  }

  private framebuffer(attach: (gl: WebGL2RenderingContext) => void, label: string): WebGLFramebuffer {
    const gl = this.gl;
    const fb = gl.createFramebuffer()!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    attach(gl);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`WebGL2 ${label} framebuffer incomplete (0x${status.toString(16)})`);
    return fb;
  }

  private renderbuffer(format: number, w: number, h: number): WebGLRenderbuffer {
    const gl = this.gl;
    const rb = gl.createRenderbuffer()!;
    gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
    gl.renderbufferStorage(gl.RENDERBUFFER, format, w, h);
    return rb;
  }

  private ensureTargets(w: number, h: number): Targets {
    const t = this.targets;
    if (t && t.width === w && t.height === h) return t;
    const gl = this.gl;
    if (t) {
      gl.deleteFramebuffer(t.frame);
      gl.deleteFramebuffer(t.bg);
      gl.deleteTexture(t.bgTex);
      t.renderbuffers.forEach((r) => gl.deleteRenderbuffer(r));
    }
    const color = this.renderbuffer(gl.RGBA8, w, h);
    const depth = this.renderbuffer(gl.DEPTH_COMPONENT24, w, h);
    const frame = this.framebuffer((g) => {
      g.framebufferRenderbuffer(g.FRAMEBUFFER, g.COLOR_ATTACHMENT0, g.RENDERBUFFER, color);
      g.framebufferRenderbuffer(g.FRAMEBUFFER, g.DEPTH_ATTACHMENT, g.RENDERBUFFER, depth);
    }, 'frame');
    const bgTex = gl.createTexture()!;
    this.float32(bgTex, w, h, null);
    const bg = this.framebuffer((g) => g.framebufferTexture2D(g.FRAMEBUFFER, g.COLOR_ATTACHMENT0, g.TEXTURE_2D, bgTex, 0), 'background');
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.targets = { width: w, height: h, frame, bgTex, bg, renderbuffers: [color, depth] };
    return this.targets;
  }

  /** The environment through every pixel into background_tex, then drawn. */
  private drawBackground(f: Frame, t: Targets): void {
    const gl = this.gl;
    gl.disable(gl.DEPTH_TEST);
    gl.bindVertexArray(this.emptyVao);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.bg);
    gl.useProgram(this.envLookup);
    this.upload(this.paramsUbo, packParams(f));
    this.bindTexture(BIND_ENV, this.env);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.frame);
    gl.useProgram(this.bgDraw);
    this.upload(this.bgUbo, packUniforms(f, [1, 1, 1, 1], FLAG_SRGB_IN_SHADER));
    this.bindTexture(BIND_BACKGROUND, t.bgTex);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    // Unbound again: the same texture is the background pass's target.
    this.bindTexture(BIND_BACKGROUND, null);
  }

  /** Draws `f` into the offscreen frame (row 0 at the top). */
  private draw(f: Frame): Targets {
    const gl = this.gl;
    const { width: w, height: h } = f;
    const t = this.ensureTargets(w, h);
    gl.viewport(0, 0, w, h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.frame);
    const clear = f.clear.map((c) => Math.min(Math.max(c, 0), 1));
    gl.clearColor(clear[0], clear[1], clear[2], 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.disable(gl.CULL_FACE);
    if (f.showBackground) this.drawBackground(f, t);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.frame);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    // WebGPU's front face is counter-clockwise; the y flip reverses it.
    gl.frontFace(gl.CW);
    gl.useProgram(this.surface);
    const flags = surfaceFlags(f);
    for (const p of this.parts) {
      this.upload(this.surfaceUbo, packUniforms(f, p.baseColor, flags));
      this.bindTexture(BIND_BASE_COLOR, p.tex);
      gl.bindVertexArray(p.vao);
      gl.drawElements(gl.TRIANGLES, p.count, gl.UNSIGNED_INT, 0);
    }
    gl.bindVertexArray(null);
    return t;
  }

  render(f: Frame): void {
    const { width: w, height: h } = f;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    const t = this.draw(f);
    const gl = this.gl;
    // The frame holds row 0 at the top; the canvas's row 0 is its bottom.
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.frame);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, w, h, 0, h, w, 0, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** Drawing is synchronous. */
  async idle(): Promise<void> {}

  /** Renders `f` (also onto the canvas) and reads the frame back: RGBA8,
   *  row 0 at the top, as the offscreen frame holds it. */
  async capture(f: Frame): Promise<{ width: number; height: number; data: Uint8Array }> {
    this.render(f);
    const gl = this.gl;
    const { width: w, height: h } = f;
    const data = new Uint8Array(4 * w * h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.targets!.frame);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return { width: w, height: h, data };
  }
}
