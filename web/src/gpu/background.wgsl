// background.wgsl — the environment seen through every pixel, for
// sh9.wgsl's fs_background, which reads one texel per pixel of
// `background_tex` (linear radiance) and applies exposure and tone mapping.
//
// This is the browser's stand-in for sh9-render's CPU lookup
// (crates/sh9-render/src/background.rs): the same camera rays (pixel
// centres, `d = forward + nx tan aspect right + ny tan up`), the same
// rotation (`R^T d`), and the latlong mapping of crates/sh9/src/layout/
// latlong.rs (`phi = atan2(d.x, d.z)`, `u = phi / 2pi + 1/2`,
// `theta = acos(d.y)`, `v = theta / pi`, texel centres at half-integers,
// bilinear, x wraps). Any layout reaches the GPU as a latlong resampled by
// the same core mapping (sh9-wasm EnvMap::display_latlong).

struct Params {
    right: vec4<f32>,
    up: vec4<f32>,
    forward: vec4<f32>,
    // Rows of R^T (the inverse environment rotation).
    rt0: vec4<f32>,
    rt1: vec4<f32>,
    rt2: vec4<f32>,
    // width, height (pixels), tan(fov_y / 2), aspect
    view: vec4<f32>,
};

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var env: texture_2d<f32>;
@group(0) @binding(2) var out_tex: texture_storage_2d<rgba32float, write>;

const PI: f32 = 3.14159265358979;

fn texel(x: i32, y: i32, size: vec2<i32>) -> vec3<f32> {
    let xw = ((x % size.x) + size.x) % size.x;
    let yc = clamp(y, 0, size.y - 1);
    return textureLoad(env, vec2<i32>(xw, yc), 0).rgb;
}

// The environment's linear radiance through the pixel whose centre is
// `pixel` (in pixels from the top-left corner of the target).
fn env_radiance(pixel: vec2<f32>) -> vec3<f32> {
    let nx = 2.0 * pixel.x / p.view.x - 1.0;
    let ny = 1.0 - 2.0 * pixel.y / p.view.y;
    let t = p.view.z;
    let d = normalize(p.forward.xyz + p.right.xyz * (nx * t * p.view.w) + p.up.xyz * (ny * t));
    let l = normalize(vec3<f32>(dot(p.rt0.xyz, d), dot(p.rt1.xyz, d), dot(p.rt2.xyz, d)));
    let size = vec2<i32>(textureDimensions(env));
    let u = atan2(l.x, l.z) / (2.0 * PI) + 0.5;
    let v = acos(clamp(l.y, -1.0, 1.0)) / PI;
    let fx = u * f32(size.x) - 0.5;
    let fy = v * f32(size.y) - 0.5;
    let ix = i32(floor(fx));
    let iy = i32(floor(fy));
    let tx = fx - floor(fx);
    let ty = fy - floor(fy);
    let top = mix(texel(ix, iy, size), texel(ix + 1, iy, size), tx);
    let bot = mix(texel(ix, iy + 1, size), texel(ix + 1, iy + 1, size), tx);
    return mix(top, bot, ty);
}

// WebGPU: one invocation per pixel, into `out_tex`.
@compute @workgroup_size(8, 8)
fn cs_background(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = u32(p.view.x);
    let h = u32(p.view.y);
    if (id.x >= w || id.y >= h) {
        return;
    }
    let pixel = vec2<f32>(f32(id.x) + 0.5, f32(id.y) + 0.5);
    textureStore(out_tex, vec2<i32>(i32(id.x), i32(id.y)), vec4<f32>(env_radiance(pixel), 1.0));
}

// WebGL2 (no compute shaders): the same lookup as a fragment shader, drawn
// with sh9.wgsl's vs_background into an rgba32float target the size of the
// canvas, which fs_background then reads as its background_tex. A
// fragment's position is its pixel centre, as `pixel` above.
@fragment
fn fs_env(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(env_radiance(pos.xy), 1.0);
}
