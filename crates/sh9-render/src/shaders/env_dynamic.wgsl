// sh9 dynamic environment: one latlong frame made on the GPU from a source
// latlong, (a) rotated about the vertical axis and (b) with a sun disc
// composited, written to a storage texture that the projector then reads.
//
// Rotation about +y by angle a (a feature at direction v moves to R v, the
// convention of `sh9::rotation`): with d = (sin t sin p, cos t, sin t cos p)
// the rotation maps p to p + a and keeps t, so L'(t, p) = L(t, p - a): every
// output texel reads its own row of the source, shifted by a W / (2 pi)
// texels. The shift is split on the CPU (f64) into whole texels and a
// fraction; the fraction is interpolated with the Catmull-Rom cubic (exact
// for cubics; its gain at azimuthal frequency m <= 2 is 1 - O((m dphi)^4),
// so the nine coefficients rotate as `sh9::rotation` says to ~1e-7 at
// W = 256). Catmull-Rom can undershoot next to a sharp edge; values are
// not clamped, so the resampling stays linear.
//
// Sun: every texel whose centre direction lies within the disc's angular
// radius of `sun.xyz` (dot >= sun.w = cos radius) gains `sun_radiance`.

struct EnvParams {
    // Whole texels of the shift (x), the fraction in [0, 1) as bits (y);
    // width (z), height (w).
    shift: vec4<u32>,
    // Unit direction of the sun's centre (xyz), cos of its angular radius (w).
    sun: vec4<f32>,
    // Radiance added inside the disc (rgb); w unused.
    sun_radiance: vec4<f32>,
}

@group(0) @binding(0) var<uniform> p: EnvParams;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var dst: texture_storage_2d<rgba32float, write>;

const PI: f32 = 3.14159265358979;

fn src_at(x: i32, y: u32) -> vec3<f32> {
    let w = i32(p.shift.z);
    let xw = ((x % w) + w) % w;
    return textureLoad(src, vec2<i32>(xw, i32(y)), 0).rgb;
}

@compute @workgroup_size(8, 8)
fn make_env(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = p.shift.z;
    let h = p.shift.w;
    if id.x >= w || id.y >= h {
        return;
    }
    // Source position x - whole - frac = (k + t) with k = x - whole - 1 and
    // t = 1 - frac; taps k - 1 .. k + 2.
    let frac = bitcast<f32>(p.shift.y);
    let t = 1.0 - frac;
    let k = i32(id.x) - i32(p.shift.x % w) - 1;
    let t2 = t * t;
    let t3 = t2 * t;
    let w0 = 0.5 * (-t + 2.0 * t2 - t3);
    let w1 = 0.5 * (2.0 - 5.0 * t2 + 3.0 * t3);
    let w2 = 0.5 * (t + 4.0 * t2 - 3.0 * t3);
    let w3 = 0.5 * (-t2 + t3);
    var l = w0 * src_at(k - 1, id.y) + w1 * src_at(k, id.y) + w2 * src_at(k + 1, id.y)
        + w3 * src_at(k + 2, id.y);
    // Texel centre direction, the core's latlong convention.
    let phi = 2.0 * PI * ((f32(id.x) + 0.5) / f32(w) - 0.5);
    let theta = PI * (f32(id.y) + 0.5) / f32(h);
    let d = vec3<f32>(sin(theta) * sin(phi), cos(theta), sin(theta) * cos(phi));
    if dot(d, p.sun.xyz) >= p.sun.w {
        l += p.sun_radiance.rgb;
    }
    textureStore(dst, vec2<u32>(id.x, id.y), vec4<f32>(l, 1.0));
}
