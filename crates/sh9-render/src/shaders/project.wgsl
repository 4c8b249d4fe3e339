// sh9 GPU projector: RH2001 eq. 10, L_lm = sum over texels of L Y_lm dOmega,
// for a latlong texture and a cube texture, reduced in a fixed order.
//
// The constants K00..K22 (basis, RH2001 eq. 3) and C1..C5 (RH2001 eq. 12)
// are not written here: the Rust side prepends them from the sh9 core
// (`project::shader_source`), so the shader and the core cannot disagree.
//
// Reduction (deterministic: the order of every sum is fixed by the sizes
// alone, never by scheduling): each workgroup of WG threads owns WG * PER
// consecutive items; thread t sums items t, t + WG, t + 2 WG, t + 3 WG in
// that order, then the workgroup sums its WG partials pairwise (a tree:
// stride WG/2, WG/4, ... 1) and writes one partial. `reduce` applies the
// same step to the partials until one is left; `finish` writes the result.
// Every sum is f32; the tree keeps the rounding error growing with log2 of
// the texel count rather than with the count.
//
// An accumulator is 28 f32: index 3 k + c is coefficient k (storage order
// L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22), channel c (R, G, B);
// index 27 is the solid angle.

const WG: u32 = 64u;
const PER: u32 = 4u;
const NV: u32 = 28u;

struct Params {
    // Items (texels or partials) this pass reads.
    count: u32,
    // Latlong: width; cube: face edge.
    width: u32,
    // Latlong: height; cube: face edge.
    height: u32,
    // Workgroups along x of the dispatch (the grid is 2D past 65535).
    groups_x: u32,
}

// The result the shading reads directly: coefficients (rgb, w = 0), the
// solid-angle sum, and the three RH2001 eq. 12 matrices (R, G, B; symmetric,
// so column-major equals row-major).
struct ShOut {
    coeffs: array<vec4<f32>, 9>,
    solid_angle: vec4<f32>,
    irradiance: array<mat4x4<f32>, 3>,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var latlong_tex: texture_2d<f32>;
@group(0) @binding(2) var cube_tex: texture_2d_array<f32>;
// Latlong per-row factors, 3 vec4 per row (see `project/tables.rs`).
@group(0) @binding(3) var<storage, read> row_tab: array<vec4<f32>>;
// Latlong per-column integrals, 2 vec4 per column.
@group(0) @binding(4) var<storage, read> col_tab: array<vec4<f32>>;
// Cube: exact solid angle of each texel of one face (four-corner formula).
@group(0) @binding(5) var<storage, read> omega_tab: array<f32>;
@group(0) @binding(6) var<storage, read> partials_in: array<f32>;
@group(0) @binding(7) var<storage, read_write> partials_out: array<f32>;
@group(0) @binding(8) var<storage, read_write> result: ShOut;

var<workgroup> red: array<array<f32, 28>, 64>;

fn group_index(wg: vec3<u32>) -> u32 {
    return wg.x + wg.y * params.groups_x;
}

// Adds radiance `l` with per-coefficient weights `w` (Y_lm dOmega, or its
// exact integral over the texel) and solid angle `omega`.
fn add_texel(acc: ptr<function, array<f32, 28>>, w: array<f32, 9>, l: vec3<f32>, omega: f32) {
    for (var k = 0u; k < 9u; k++) {
        (*acc)[3u * k] += w[k] * l.r;
        (*acc)[3u * k + 1u] += w[k] * l.g;
        (*acc)[3u * k + 2u] += w[k] * l.b;
    }
    (*acc)[27] += omega;
}

// The workgroup's pairwise tree; thread 0 writes partial `g`.
fn tree_store(lid: u32, g: u32, acc: array<f32, 28>) {
    red[lid] = acc;
    workgroupBarrier();
    for (var s = WG / 2u; s > 0u; s = s / 2u) {
        if lid < s {
            for (var q = 0u; q < NV; q++) {
                red[lid][q] += red[lid + s][q];
            }
        }
        workgroupBarrier();
    }
    if lid == 0u {
        for (var q = 0u; q < NV; q++) {
            partials_out[g * NV + q] = red[0][q];
        }
    }
}

// Latlong: texel (x, y) carries the exact integral of each Y_lm over its
// footprint, the separable form of the core (`sh9::projection`): polar
// integrals per row times azimuthal integrals per column.
@compute @workgroup_size(64)
fn project_latlong(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            let x = n % params.width;
            let y = n / params.width;
            let l = textureLoad(latlong_tex, vec2<u32>(x, y), 0).rgb;
            let r0 = row_tab[3u * y];
            let r1 = row_tab[3u * y + 1u];
            let r2 = row_tab[3u * y + 2u];
            let c0 = col_tab[2u * x];
            let c1 = col_tab[2u * x + 1u];
            var w: array<f32, 9>;
            w[0] = r0.x;
            w[1] = r0.y;
            w[2] = r0.z * c0.x;
            w[3] = r0.z * c0.y;
            w[4] = r0.w * c0.y;
            w[5] = r0.w * c0.x;
            w[6] = r1.x * c0.z - r1.y;
            w[7] = r1.z * c0.w;
            w[8] = r1.w * c1.x - r2.x;
            add_texel(&acc, w, l, r2.y);
        }
    }
    tree_store(lid, g, acc);
}

// Direction (not normalised) of face coordinates (s, t), OpenGL cube-map
// convention (the core's `CubeFace::dir`; layers +X -X +Y -Y +Z -Z).
fn face_dir(face: u32, s: f32, t: f32) -> vec3<f32> {
    switch face {
        case 0u: { return vec3<f32>(1.0, -t, -s); }
        case 1u: { return vec3<f32>(-1.0, -t, s); }
        case 2u: { return vec3<f32>(s, 1.0, t); }
        case 3u: { return vec3<f32>(s, -1.0, -t); }
        case 4u: { return vec3<f32>(s, -t, 1.0); }
        default: { return vec3<f32>(-s, -t, -1.0); }
    }
}

// RH2001 eq. 3, no Condon-Shortley phase.
fn basis(d: vec3<f32>) -> array<f32, 9> {
    return array<f32, 9>(
        K00,
        K1 * d.y,
        K1 * d.z,
        K1 * d.x,
        K2M * d.x * d.y,
        K2M * d.y * d.z,
        K20 * (3.0 * d.z * d.z - 1.0),
        K2M * d.x * d.z,
        K22 * (d.x * d.x - d.y * d.y),
    );
}

// Cube: the basis at the texel centre times the texel's exact solid angle.
@compute @workgroup_size(64)
fn project_cube(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    let f = params.width;
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            let face = n / (f * f);
            let r = n % (f * f);
            let i = r % f;
            let j = r / f;
            let s = f32(2u * i + 1u) / f32(f) - 1.0;
            let t = f32(2u * j + 1u) / f32(f) - 1.0;
            let d = normalize(face_dir(face, s, t));
            let omega = omega_tab[r];
            let l = textureLoad(cube_tex, vec2<u32>(i, j), face, 0).rgb;
            var w = basis(d);
            for (var q = 0u; q < 9u; q++) {
                w[q] *= omega;
            }
            add_texel(&acc, w, l, omega);
        }
    }
    tree_store(lid, g, acc);
}

// One more level of the tree over the partials of the previous pass.
@compute @workgroup_size(64)
fn reduce(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            for (var q = 0u; q < NV; q++) {
                acc[q] += partials_in[n * NV + q];
            }
        }
    }
    tree_store(lid, g, acc);
}

// RH2001 eq. 12: the symmetric matrix of channel `c` of an accumulator.
fn channel_matrix(acc: array<f32, 28>, c: u32) -> mat4x4<f32> {
    var v = acc;
    let l00 = v[c];
    let l1m1 = v[3u + c];
    let l10 = v[6u + c];
    let l11 = v[9u + c];
    let l2m2 = v[12u + c];
    let l2m1 = v[15u + c];
    let l20 = v[18u + c];
    let l21 = v[21u + c];
    let l22 = v[24u + c];
    return mat4x4<f32>(
        vec4<f32>(C1 * l22, C1 * l2m2, C1 * l21, C2 * l11),
        vec4<f32>(C1 * l2m2, -C1 * l22, C1 * l2m1, C2 * l1m1),
        vec4<f32>(C1 * l21, C1 * l2m1, C3 * l20, C2 * l10),
        vec4<f32>(C2 * l11, C2 * l1m1, C2 * l10, C4 * l00 - C5 * l20),
    );
}

// An accumulator (27 coefficients, then the solid angle) as the result.
fn write_result(acc: array<f32, 28>) {
    var v = acc;
    for (var k = 0u; k < 9u; k++) {
        result.coeffs[k] = vec4<f32>(v[3u * k], v[3u * k + 1u], v[3u * k + 2u], 0.0);
    }
    result.solid_angle = vec4<f32>(v[27], 0.0, 0.0, 0.0);
    for (var c = 0u; c < 3u; c++) {
        result.irradiance[c] = channel_matrix(v, c);
    }
}

// The last partial becomes the result.
@compute @workgroup_size(1)
fn finish() {
    var v: array<f32, 28>;
    for (var q = 0u; q < NV; q++) {
        v[q] = partials_in[q];
    }
    write_result(v);
}

// Rotation of coefficients already on the GPU (a projector's result, or
// coefficients the page edited): the core's `sh9::rotation::matrix`, a 9x9
// block-diagonal matrix M in storage order (row i at m[3i .. 3i + 2], 12
// floats of which the first 9 are used: uniform arrays step by 16 bytes).
// L'_i = sum_j M[i][j] L_j per channel: the lighting turned by R, exact for
// l <= 2 (the closed form in `sh9::rotation`). The matrices are rebuilt
// from the rotated coefficients, so a shading pass that reads `result`
// relights with no readback.
struct Rotation {
    m: array<vec4<f32>, 27>,
}

@group(0) @binding(9) var<uniform> rot: Rotation;
@group(0) @binding(10) var<storage, read> sh_in: ShOut;

@compute @workgroup_size(1)
fn rotate() {
    var v: array<f32, 28>;
    for (var i = 0u; i < 9u; i++) {
        for (var j = 0u; j < 9u; j++) {
            let m = rot.m[3u * i + j / 4u][j % 4u];
            let l = sh_in.coeffs[j];
            v[3u * i] += m * l.r;
            v[3u * i + 1u] += m * l.g;
            v[3u * i + 2u] += m * l.b;
        }
    }
    v[27] = sh_in.solid_angle.x;
    write_result(v);
}
