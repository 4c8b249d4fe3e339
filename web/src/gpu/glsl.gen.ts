// GENERATED FILE, do not edit: `cargo run -p sh9-shadergen` writes it from
// crates/sh9-render/src/shaders/sh9.wgsl and web/src/gpu/background.wgsl
// with naga's GLSL back end (GLSL ES 3.00, WebGL2, ADJUST_COORDINATE_SPACE:
// clip y flipped and z mapped to [-1, 1], so render targets hold the image
// top row first, as in WebGPU). scripts/test.d/15-shaders.sh fails when it
// is stale. The names are naga's; each comes with the WGSL @binding (group 0)
// it stands for.

/** A WebGL2 program: naga's GLSL for two WGSL entry points. */
export interface GlslProgram {
  /** The WGSL entry points it was generated from. */
  readonly entryPoints: string;
  /** Uniform blocks (one per stage that reads the buffer). */
  readonly blocks: readonly { readonly name: string; readonly binding: number }[];
  /** Samplers: the texture's binding (a sampled texture and its sampler are one sampler2D). */
  readonly samplers: readonly { readonly name: string; readonly binding: number }[];
  readonly vertex: string;
  readonly fragment: string;
}

/** The lit surface: sh9.wgsl vs_main + fs_main (attributes at locations 0, 1, 2: position, normal, uv). */
export const SURFACE: GlslProgram = {
  entryPoints: 'crates/sh9-render/src/shaders/sh9.wgsl:vs_main + crates/sh9-render/src/shaders/sh9.wgsl:fs_main',
  blocks: [{ name: 'Uniforms_block_0Vertex', binding: 0 }, { name: 'Uniforms_block_0Fragment', binding: 0 }],
  samplers: [{ name: '_group_0_binding_1_fs', binding: 1 }],
  vertex: `#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
struct VsIn {
    vec3 position;
    vec3 normal;
    vec2 uv;
};
struct VsOut {
    vec4 clip;
    vec3 normal;
    vec2 uv;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Vertex { Uniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec2 _p2vs_location2;
smooth out vec3 _vs2fs_location0;
smooth out vec2 _vs2fs_location1;

void main() {
    VsIn v = VsIn(_p2vs_location0, _p2vs_location1, _p2vs_location2);
    VsOut out_ = VsOut(vec4(0.0), vec3(0.0), vec2(0.0));
    mat4x4 _e4 = _group_0_binding_0_vs.model;
    vec4 world = (_e4 * vec4(v.position, 1.0));
    mat4x4 _e12 = _group_0_binding_0_vs.view_proj;
    out_.clip = (_e12 * world);
    mat4x4 _e17 = _group_0_binding_0_vs.normal_matrix;
    out_.normal = (_e17 * vec4(v.normal, 0.0)).xyz;
    out_.uv = v.uv;
    VsOut _e25 = out_;
    gl_Position = _e25.clip;
    _vs2fs_location0 = _e25.normal;
    _vs2fs_location1 = _e25.uv;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,
  fragment: `#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
struct VsOut {
    vec4 clip;
    vec3 normal;
    vec2 uv;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Fragment { Uniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec3 sh9_irradiance(mat4x4 m_r, mat4x4 m_g, mat4x4 m_b, vec3 n) {
    vec4 v = vec4(n, 1.0);
    return vec3(dot(v, (m_r * v)), dot(v, (m_g * v)), dot(v, (m_b * v)));
}

vec3 irradiance(vec3 n_1) {
    mat4x4 _e3 = _group_0_binding_0_fs.irr_r;
    mat4x4 _e6 = _group_0_binding_0_fs.irr_g;
    mat4x4 _e9 = _group_0_binding_0_fs.irr_b;
    vec3 _e10 = sh9_irradiance(_e3, _e6, _e9, n_1);
    return _e10;
}

vec3 tonemap(vec3 c, uint mode) {
    vec3 y = vec3(0.0);
    if ((mode == TONEMAP_NONE)) {
        return c;
    }
    vec3 x = clamp(c, vec3(0.0), vec3(1e18));
    if ((mode == TONEMAP_REINHARD)) {
        y = (x / (vec3(1.0) + x));
    } else {
        if ((mode == TONEMAP_ACES)) {
            y = ((x * ((2.51 * x) + vec3(0.03))) / ((x * ((2.43 * x) + vec3(0.59))) + vec3(0.14)));
        } else {
            y = x;
        }
    }
    vec3 _e34 = y;
    return clamp(_e34, vec3(0.0), vec3(1.0));
}

vec3 srgb_encode(vec3 c_1) {
    vec3 l = clamp(c_1, vec3(0.0), vec3(1.0));
    vec3 hi = ((1.055 * pow(l, vec3(0.41666666))) - vec3(0.055));
    vec3 lo = (12.92 * l);
    return mix(hi, lo, lessThanEqual(l, vec3(0.0031308)));
}

vec3 finish(vec3 radiance) {
    vec3 c_2 = vec3(0.0);
    float _e3 = _group_0_binding_0_fs.exposure;
    uint _e7 = _group_0_binding_0_fs.tonemap;
    vec3 _e8 = tonemap((radiance * _e3), _e7);
    c_2 = _e8;
    uint _e12 = _group_0_binding_0_fs.flags;
    if (((_e12 & FLAG_SRGB_IN_SHADER) != 0u)) {
        vec3 _e17 = c_2;
        vec3 _e18 = srgb_encode(_e17);
        c_2 = _e18;
    }
    vec3 _e19 = c_2;
    return _e19;
}

vec3 albedo(vec2 uv) {
    vec4 _e3 = texture(_group_0_binding_1_fs, vec2(uv));
    vec4 _e7 = _group_0_binding_0_fs.base_color;
    return (_e3.xyz * _e7.xyz);
}

vec3 shading_normal(vec3 n_interp, bool front_facing_1) {
    vec3 n_2 = vec3(0.0);
    n_2 = normalize(n_interp);
    uint _e6 = _group_0_binding_0_fs.flags;
    bool mirrored = ((_e6 & FLAG_MIRRORED) != 0u);
    if ((front_facing_1 == mirrored)) {
        vec3 _e12 = n_2;
        n_2 = -(_e12);
    }
    vec3 _e14 = n_2;
    return _e14;
}

void main() {
    VsOut in_ = VsOut(gl_FragCoord, _vs2fs_location0, _vs2fs_location1);
    bool front_facing = gl_FrontFacing;
    vec3 _e3 = albedo(in_.uv);
    vec3 _e5 = shading_normal(in_.normal, front_facing);
    vec3 _e6 = irradiance(_e5);
    vec3 e = max(_e6, vec3(0.0));
    vec3 _e14 = finish(((_e3 * e) / vec3(3.1415927)));
    _fs2p_location0 = vec4(_e14, 1.0);
    return;
}

`,
};

/** The background draw: sh9.wgsl vs_background + fs_background (one texel of background_tex per pixel). */
export const BACKGROUND: GlslProgram = {
  entryPoints: 'crates/sh9-render/src/shaders/sh9.wgsl:vs_background + crates/sh9-render/src/shaders/sh9.wgsl:fs_background',
  blocks: [{ name: 'Uniforms_block_0Fragment', binding: 0 }],
  samplers: [{ name: '_group_0_binding_3_fs', binding: 3 }],
  vertex: `#version 300 es

precision highp float;
precision highp int;

const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;


void main() {
    uint i = uint(gl_VertexID);
    float x = ((float(((i << 1u) & 2u)) * 2.0) - 1.0);
    float y = ((float((i & 2u)) * 2.0) - 1.0);
    gl_Position = vec4(x, y, 1.0, 1.0);
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,
  fragment: `#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Fragment { Uniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_3_fs;

layout(location = 0) out vec4 _fs2p_location0;

vec3 tonemap(vec3 c, uint mode) {
    vec3 y = vec3(0.0);
    if ((mode == TONEMAP_NONE)) {
        return c;
    }
    vec3 x = clamp(c, vec3(0.0), vec3(1e18));
    if ((mode == TONEMAP_REINHARD)) {
        y = (x / (vec3(1.0) + x));
    } else {
        if ((mode == TONEMAP_ACES)) {
            y = ((x * ((2.51 * x) + vec3(0.03))) / ((x * ((2.43 * x) + vec3(0.59))) + vec3(0.14)));
        } else {
            y = x;
        }
    }
    vec3 _e34 = y;
    return clamp(_e34, vec3(0.0), vec3(1.0));
}

vec3 srgb_encode(vec3 c_1) {
    vec3 l = clamp(c_1, vec3(0.0), vec3(1.0));
    vec3 hi = ((1.055 * pow(l, vec3(0.41666666))) - vec3(0.055));
    vec3 lo = (12.92 * l);
    return mix(hi, lo, lessThanEqual(l, vec3(0.0031308)));
}

vec3 finish(vec3 radiance) {
    vec3 c_2 = vec3(0.0);
    float _e3 = _group_0_binding_0_fs.exposure;
    uint _e7 = _group_0_binding_0_fs.tonemap;
    vec3 _e8 = tonemap((radiance * _e3), _e7);
    c_2 = _e8;
    uint _e12 = _group_0_binding_0_fs.flags;
    if (((_e12 & FLAG_SRGB_IN_SHADER) != 0u)) {
        vec3 _e17 = c_2;
        vec3 _e18 = srgb_encode(_e17);
        c_2 = _e18;
    }
    vec3 _e19 = c_2;
    return _e19;
}

void main() {
    vec4 p = gl_FragCoord;
    ivec2 texel = ivec2(floor(p.xy));
    vec4 _e6 = texelFetch(_group_0_binding_3_fs, texel, 0);
    vec3 radiance_1 = _e6.xyz;
    vec3 _e8 = finish(radiance_1);
    _fs2p_location0 = vec4(_e8, 1.0);
    return;
}

`,
};

/** The environment lookup into background_tex: sh9.wgsl vs_background + background.wgsl fs_env. */
export const ENV_LOOKUP: GlslProgram = {
  entryPoints: 'crates/sh9-render/src/shaders/sh9.wgsl:vs_background + web/src/gpu/background.wgsl:fs_env',
  blocks: [{ name: 'Params_block_0Fragment', binding: 0 }],
  samplers: [{ name: '_group_0_binding_1_fs', binding: 1 }],
  vertex: `#version 300 es

precision highp float;
precision highp int;

const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;


void main() {
    uint i = uint(gl_VertexID);
    float x = ((float(((i << 1u) & 2u)) * 2.0) - 1.0);
    float y = ((float((i & 2u)) * 2.0) - 1.0);
    gl_Position = vec4(x, y, 1.0, 1.0);
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,
  fragment: `#version 300 es

precision highp float;
precision highp int;

struct Params {
    vec4 right;
    vec4 up;
    vec4 forward;
    vec4 rt0_;
    vec4 rt1_;
    vec4 rt2_;
    vec4 view;
};
const float PI = 3.1415927;

layout(std140) uniform Params_block_0Fragment { Params _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_1_fs;

layout(location = 0) out vec4 _fs2p_location0;

vec3 texel(int x, int y, ivec2 size) {
    int xw = (((x % size.x) + size.x) % size.x);
    int yc = min(max(y, 0), (size.y - 1));
    vec4 _e17 = texelFetch(_group_0_binding_1_fs, ivec2(xw, yc), 0);
    return _e17.xyz;
}

vec3 env_radiance(vec2 pixel) {
    float _e7 = _group_0_binding_0_fs.view.x;
    float nx = (((2.0 * pixel.x) / _e7) - 1.0);
    float _e17 = _group_0_binding_0_fs.view.y;
    float ny = (1.0 - ((2.0 * pixel.y) / _e17));
    float t = _group_0_binding_0_fs.view.z;
    vec4 _e27 = _group_0_binding_0_fs.forward;
    vec4 _e31 = _group_0_binding_0_fs.right;
    float _e37 = _group_0_binding_0_fs.view.w;
    vec4 _e43 = _group_0_binding_0_fs.up;
    vec3 d = normalize(((_e27.xyz + (_e31.xyz * ((nx * t) * _e37))) + (_e43.xyz * (ny * t))));
    vec4 _e51 = _group_0_binding_0_fs.rt0_;
    vec4 _e56 = _group_0_binding_0_fs.rt1_;
    vec4 _e61 = _group_0_binding_0_fs.rt2_;
    vec3 l = normalize(vec3(dot(_e51.xyz, d), dot(_e56.xyz, d), dot(_e61.xyz, d)));
    ivec2 size_1 = ivec2(uvec2(textureSize(_group_0_binding_1_fs, 0).xy));
    float u = ((atan(l.x, l.z) / 6.2831855) + 0.5);
    float v = (acos(clamp(l.y, -1.0, 1.0)) / PI);
    float fx = ((u * float(size_1.x)) - 0.5);
    float fy = ((v * float(size_1.y)) - 0.5);
    int ix = int(floor(fx));
    int iy = int(floor(fy));
    float tx = (fx - floor(fx));
    float ty = (fy - floor(fy));
    vec3 _e101 = texel(ix, iy, size_1);
    vec3 _e104 = texel((ix + 1), iy, size_1);
    vec3 top = mix(_e101, _e104, tx);
    vec3 _e108 = texel(ix, (iy + 1), size_1);
    vec3 _e113 = texel((ix + 1), (iy + 1), size_1);
    vec3 bot = mix(_e108, _e113, tx);
    return mix(top, bot, ty);
}

void main() {
    vec4 pos = gl_FragCoord;
    vec3 _e2 = env_radiance(pos.xy);
    _fs2p_location0 = vec4(_e2, 1.0);
    return;
}

`,
};
