//! GLSL, HLSL and WGSL: a ready `irradiance(n)` with the values baked in,
//! in the nine-term form (RH2001 eq. 8, constants folded into nine RGB
//! polynomial coefficients) and the matrix form `irradiance_matrix(n)`
//! (`E = n^T M n`, n = (x, y, z, 1), RH2001 eq. 11-12). Both return the
//! irradiance E (not E/pi) for a unit normal in the stated frame.

use crate::convention::poly_coeffs;
use crate::frames::{generic, to_frame};
use crate::num::lit;
use crate::Source;
use sh9::{matrices, Mat4};

/// Comment lines (without the comment marker) every shader export starts with.
pub fn header(src: &Source, lang: &str) -> Vec<String> {
    let f = generic(src.frame);
    let mut v = vec![
        format!("sh9 {} {lang} irradiance export of {}", env!("CARGO_PKG_VERSION"), src.name),
        "E(n) = irradiance at a surface with unit normal n (Ramamoorthi & Hanrahan 2001, eq. 8 = eq. 11-12), in input radiance x sr.".into(),
        "Lambertian outgoing radiance = albedo * E / pi (divide by pi yourself if your BRDF expects E/pi).".into(),
        format!("frame: {} = {}", f.name, f.description),
        "sign: sh9 basis without the Condon-Shortley phase; the constants are folded into the numbers, so no sign is left to choose.".into(),
        "scale: irradiance E (A_l * K_lm * L_lm), not raw L_lm, not E/pi.".into(),
        "irradiance(n): nine-term polynomial; irradiance_matrix(n): 4x4 quadratic form per channel. They agree to float rounding.".into(),
    ];
    v.extend(src.notes.iter().cloned());
    v
}

fn comment(lines: &[String]) -> String {
    lines.iter().map(|l| format!("// {l}\n")).collect()
}

struct Lang {
    vec3: &'static str,
    /// `irradiance` signature opening, with `{}` none: written per language.
    fn_open: &'static str,
    xyz: &'static str,
}

fn nine_term_body(src: &Source, lang: &Lang) -> String {
    let c = to_frame(&src.coeffs, &generic(src.frame));
    let f = poly_coeffs(&c, 1.0);
    let v = |i: usize| {
        format!(
            "{}({}, {}, {})",
            lang.vec3,
            lit(f[i][0]),
            lit(f[i][1]),
            lit(f[i][2])
        )
    };
    let terms = [
        "y",
        "z",
        "x",
        "(x * y)",
        "(y * z)",
        "(3.0 * z * z - 1.0)",
        "(x * z)",
        "(x * x - y * y)",
    ];
    let mut s = String::new();
    s.push_str(lang.fn_open);
    s.push_str(lang.xyz);
    s.push_str(&format!("    return {}\n", v(0)));
    for (k, t) in terms.iter().enumerate() {
        s.push_str(&format!("        + {} * {t}", v(k + 1)));
        s.push_str(if k + 1 == terms.len() { ";\n" } else { "\n" });
    }
    s.push_str("}\n");
    s
}

fn mat_entries(m: &Mat4) -> String {
    // M is symmetric, so row-major and column-major initialisers agree.
    m.iter()
        .flatten()
        .map(|v| lit(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

fn frame_matrices(src: &Source) -> [Mat4; 3] {
    matrices(&to_frame(&src.coeffs, &generic(src.frame)))
}

const RGB: [&str; 3] = ["R", "G", "B"];

/// GLSL (no `#version` line; `scripts/test.d/15-shaders.sh` compiles it as
/// 4.50 and ES 3.00/3.10): `vec3 irradiance(vec3 n)` and
/// `vec3 irradiance_matrix(vec3 n)`, both returning E for a unit normal in
/// `src.frame`, after a comment header stating frame, sign and scale.
pub fn glsl(src: &Source) -> String {
    let lang = Lang {
        vec3: "vec3",
        fn_open: "vec3 irradiance(vec3 n) {\n",
        xyz: "    float x = n.x, y = n.y, z = n.z;\n",
    };
    let mut s = comment(&header(src, "GLSL"));
    s.push('\n');
    s.push_str(&nine_term_body(src, &lang));
    s.push('\n');
    for (m, ch) in frame_matrices(src).iter().zip(RGB) {
        s.push_str(&format!(
            "const mat4 SH9_M_{ch} = mat4({});\n",
            mat_entries(m)
        ));
    }
    s.push_str("\nvec3 irradiance_matrix(vec3 n) {\n    vec4 v = vec4(n, 1.0);\n");
    s.push_str(
        "    return vec3(dot(v, SH9_M_R * v), dot(v, SH9_M_G * v), dot(v, SH9_M_B * v));\n}\n",
    );
    s
}

/// HLSL: `float3 irradiance(float3 n)` and `irradiance_matrix`, as
/// [`glsl`].
pub fn hlsl(src: &Source) -> String {
    let lang = Lang {
        vec3: "float3",
        fn_open: "float3 irradiance(float3 n) {\n",
        xyz: "    float x = n.x, y = n.y, z = n.z;\n",
    };
    let mut s = comment(&header(src, "HLSL"));
    s.push('\n');
    s.push_str(&nine_term_body(src, &lang));
    s.push('\n');
    for (m, ch) in frame_matrices(src).iter().zip(RGB) {
        s.push_str(&format!(
            "static const float4x4 SH9_M_{ch} = {{ {} }};\n",
            mat_entries(m)
        ));
    }
    s.push_str("\nfloat3 irradiance_matrix(float3 n) {\n    float4 v = float4(n, 1.0);\n");
    s.push_str("    return float3(dot(v, mul(SH9_M_R, v)), dot(v, mul(SH9_M_G, v)), dot(v, mul(SH9_M_B, v)));\n}\n");
    s
}

/// WGSL: `fn irradiance(n: vec3<f32>) -> vec3<f32>` and
/// `irradiance_matrix`, as [`glsl`].
pub fn wgsl(src: &Source) -> String {
    let lang = Lang {
        vec3: "vec3<f32>",
        fn_open: "fn irradiance(n: vec3<f32>) -> vec3<f32> {\n",
        xyz: "    let x = n.x;\n    let y = n.y;\n    let z = n.z;\n",
    };
    let mut s = comment(&header(src, "WGSL"));
    s.push('\n');
    s.push_str(&nine_term_body(src, &lang));
    s.push('\n');
    for (m, ch) in frame_matrices(src).iter().zip(RGB) {
        s.push_str(&format!(
            "const SH9_M_{ch} = mat4x4<f32>({});\n",
            mat_entries(m)
        ));
    }
    s.push_str(
        "\nfn irradiance_matrix(n: vec3<f32>) -> vec3<f32> {\n    let v = vec4<f32>(n, 1.0);\n",
    );
    s.push_str(
        "    return vec3<f32>(dot(v, SH9_M_R * v), dot(v, SH9_M_G * v), dot(v, SH9_M_B * v));\n}\n",
    );
    s
}
