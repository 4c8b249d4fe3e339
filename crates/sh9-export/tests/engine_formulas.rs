//! Each export evaluated the way its engine's published code evaluates it,
//! at directions mapped through that engine's own equirectangular mapping,
//! against sh9's E(n) (or E/pi) at the probe-frame direction showing the same
//! texel. Engines that run here (three.js, Babylon.js) are also tested with
//! their own code in tests/engines/ (Node); Filament and Unity cannot run
//! here, so these formula tests are their check. Formulas cited per test.

use serde_json::Value;
use sh9::{Frame, ShCoeffs};
use sh9_export::{export, Format, Source};
use std::f64::consts::PI;

/// Any coefficients with every term present (a bright-sun-like mix).
fn coeffs() -> ShCoeffs {
    let mut c = ShCoeffs::zero();
    for i in 0..9 {
        for ch in 0..3 {
            c.c[i][ch] = ((i * 3 + ch) as f64 * 0.917 + 0.3).sin() * if i == 0 { 2.0 } else { 0.7 };
        }
    }
    c
}

fn src() -> Source<'static> {
    Source {
        name: "test",
        coeffs: coeffs(),
        frame: Frame::Probe,
        notes: vec![],
    }
}

/// sh9's latlong convention: image coordinates (u right, v down, in [0,1])
/// to the probe-frame direction (centre column +z, right of centre +x, top +y).
fn probe_dir_of_image(u: f64, v: f64) -> [f64; 3] {
    let phi = (u - 0.5) * 2.0 * PI;
    let el = (0.5 - v) * PI;
    [el.cos() * phi.sin(), el.sin(), el.cos() * phi.cos()]
}

fn dirs() -> Vec<[f64; 3]> {
    sh9::quadrature::fibonacci_sphere(500)
}

fn json(f: Format) -> Value {
    serde_json::from_str(&export(f, &src())).expect("export is valid JSON")
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

/// Relative agreement on values of order 1 (the exports are f64; 1e-12
/// leaves room for the frame change's rounding only).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn threejs_get_irradiance_at() {
    // three.js SphericalHarmonics3.getIrradianceAt: 0.886227 c0 + 2*0.511664
    // (c1 y + c2 z + c3 x) + 2*0.429043 (c4 xy + c5 yz + c7 xz)
    // + (0.743125 z^2 - 0.247708) c6 + 0.429043 (x^2 - y^2) c8 — here with the
    // full-precision values of the same constants (three.js rounds them to
    // six digits, which the Node test accounts for).
    // three.js equirectUv: u = atan2(d.z, d.x)/(2 pi) + 1/2, v = asin(d.y)/pi
    // + 1/2 with v = 1 at the image's top row (flipY).
    let doc = json(Format::ThreeJs);
    let a: Vec<f64> = doc["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .collect();
    assert_eq!(a.len(), 27);
    let [c1, c2, c3, c4, c5] = sh9::irradiance::matrix_constants();
    for d in dirs() {
        let [x, y, z] = d;
        let u = z.atan2(x) / (2.0 * PI) + 0.5;
        let v_top = 1.0 - (y.asin() / PI + 0.5);
        let p = probe_dir_of_image(u, v_top);
        let want = sh9::irradiance(&coeffs(), p);
        for ch in 0..3 {
            let k = |i: usize| a[3 * i + ch];
            let e = c4 * k(0)
                + 2.0 * c2 * (k(1) * y + k(2) * z + k(3) * x)
                + 2.0 * c1 * (k(4) * x * y + k(5) * y * z + k(7) * x * z)
                + (c3 * z * z - c5) * k(6)
                + c1 * (x * x - y * y) * k(8);
            assert!(close(e, want[ch]), "{d:?} ch{ch}: {e} vs {}", want[ch]);
        }
    }
}

#[test]
fn filament_irradiance_spherical_harmonics() {
    // Filament Irradiance_SphericalHarmonics / cmgen renderPreScaledSH3Bands:
    // sh0 + sh1 y + sh2 z + sh3 x + sh4 yx + sh5 yz + sh6 (3z^2-1) + sh7 zx
    // + sh8 (x^2-y^2) = E/pi. Direction: cmgen's default mirror (src(-x, y,
    // z)) then equirectangularToCubemap's toRectilinear: xf = (atan2(s.x,
    // s.z)/pi + 1)/2, yf = (1 - asin(s.y) * 2/pi)/2 (from the top).
    let text = export(Format::Filament, &src());
    let vals: Vec<[f64; 3]> = text
        .lines()
        .filter(|l| l.starts_with('('))
        .map(|l| {
            let inner = &l[1..l.find(')').unwrap()];
            let v: Vec<f64> = inner
                .split(',')
                .map(|t| t.trim().parse().unwrap())
                .collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    assert_eq!(vals.len(), 9);
    for d in dirs() {
        let [x, y, z] = d;
        let s = [-x, y, z]; // mirrorCubemap
        let xf = (s[0].atan2(s[2]) / PI + 1.0) * 0.5;
        let yf = (1.0 - s[1].asin() * 2.0 / PI) * 0.5;
        let want = sh9::irradiance(&coeffs(), probe_dir_of_image(xf, yf));
        for ch in 0..3 {
            let k = |i: usize| vals[i][ch];
            let e = k(0)
                + k(1) * y
                + k(2) * z
                + k(3) * x
                + k(4) * y * x
                + k(5) * y * z
                + k(6) * (3.0 * z * z - 1.0)
                + k(7) * z * x
                + k(8) * (x * x - y * y);
            // The text has 15 decimals: 1e-14 absolute per term.
            assert!(
                (e - want[ch] / PI).abs() < 1e-13,
                "{d:?} ch{ch}: {e} vs {}",
                want[ch] / PI
            );
        }
    }
}

#[test]
fn unity_shade_sh9() {
    // UnityCG.cginc ShadeSH9 = SHEvalLinearL0L1 + SHEvalLinearL2:
    // dot(unity_SHAr, (n, 1)) + dot(unity_SHBr, n.xyzz * n.yzzx)
    // + unity_SHC.r * (x^2 - y^2) = E/pi. Direction: Skybox/Panoramic
    // ToRadialCoords, uv = (0.5, 1) - (atan2(z, x)/(2 pi), acos(y)/pi), v = 1 at
    // the image's top.
    let doc = json(Format::Unity);
    let sc = &doc["shader_constants"];
    let v4 = |k: &str| -> [f64; 4] { std::array::from_fn(|i| num(&sc[k][i])) };
    let sha = [v4("unity_SHAr"), v4("unity_SHAg"), v4("unity_SHAb")];
    let shb = [v4("unity_SHBr"), v4("unity_SHBg"), v4("unity_SHBb")];
    let shc = v4("unity_SHC");
    let coef = &doc["coefficients"];
    for d in dirs() {
        let [x, y, z] = d;
        let u = 0.5 - z.atan2(x) / (2.0 * PI);
        let v = 1.0 - y.acos() / PI;
        let want = sh9::irradiance(&coeffs(), probe_dir_of_image(u, 1.0 - v));
        for ch in 0..3 {
            let n4 = [x, y, z, 1.0];
            let q = [x * y, y * z, z * z, z * x];
            let e = (0..4)
                .map(|i| sha[ch][i] * n4[i] + shb[ch][i] * q[i])
                .sum::<f64>()
                + shc[ch] * (x * x - y * y);
            assert!(
                close(e, want[ch] / PI),
                "{d:?} ch{ch}: {e} vs {}",
                want[ch] / PI
            );
            // The SphericalHarmonicsL2 values sum the same polynomial.
            let k = |i: usize| num(&coef[ch][i]);
            let e2 = k(0)
                + k(1) * y
                + k(2) * z
                + k(3) * x
                + k(4) * x * y
                + k(5) * y * z
                + k(6) * (3.0 * z * z - 1.0)
                + k(7) * x * z
                + k(8) * (x * x - y * y);
            assert!(close(e2, e));
        }
    }
}

/// Babylon's renderer on harmonics `h` (its sign): PBRMaterial's default
/// `brdf.useSphericalHarmonics` path, `preScaleForRendering` (times
/// `SH3ylmBasisConstants`, the basis constants with the Condon-Shortley
/// sign) then `computeEnvironmentIrradiance` (harmonicsFunctions.fx), which
/// sums them times `1, y, z, x, yx, yz, 3z^2-1, zx, x^2-y^2`: the Lambertian
/// outgoing radiance for albedo 1.
fn babylon_render_sh(h: impl Fn(usize) -> f64, [x, y, z]: [f64; 3]) -> f64 {
    let k = sh9_export::convention::poly_constants();
    let cs = sh9_export::convention::CS_SIGN;
    let mono = [
        1.0,
        y,
        z,
        x,
        x * y,
        y * z,
        3.0 * z * z - 1.0,
        x * z,
        x * x - y * y,
    ];
    (0..9).map(|i| h(i) * cs[i] * k[i] * mono[i]).sum()
}

#[test]
fn babylon_harmonics_render_as_e_over_pi_and_polynomial_is_from_harmonics() {
    // Frame = probe (checked with Babylon's own panorama code in the Node
    // test; the renders in tests/engines/render.test.mjs).
    let doc = json(Format::Babylon);
    let p = &doc["sphericalPolynomial"]["values"];
    let g = |k: usize, ch: usize| num(&p[k][ch]);
    let h = &doc["sphericalHarmonics"]["values"];
    let hv = |i: usize, ch: usize| num(&h[i][ch]);
    let [c1, c2, _, c4, c5] = sh9::irradiance::matrix_constants();
    for d in dirs() {
        let want = sh9::irradiance(&coeffs(), d);
        for ch in 0..3 {
            let e = babylon_render_sh(|i| hv(i, ch), d);
            assert!(close(e, want[ch] / PI), "{d:?} ch{ch}: {e}");
        }
    }
    for ch in 0..3 {
        // The polynomial is FromHarmonics of the harmonics (exact
        // constants): x = -l11 * 2 c2 (Babylon's 1.02333), zz = l00 c4 +
        // l20 * 2 c5 (0.886277 [sic], 0.495417), yz = -l2_1 * 2 c1
        // (0.858086), all / pi.
        assert!(close(-hv(3, ch) * 2.0 * c2 / PI, g(0, ch)));
        assert!(close(
            (hv(0, ch) * c4 + hv(6, ch) * 2.0 * c5) / PI,
            g(5, ch)
        ));
        assert!(close(-hv(5, ch) * 2.0 * c1 / PI, g(6, ch)));
        // And Babylon's SphericalHarmonics.FromPolynomial (six-digit
        // constants, so 1e-5) gives the harmonics back: what the renderer
        // uploads for a polynomial made with FromArray.
        let (xx, yy, zz) = (g(3, ch), g(4, ch), g(5, ch));
        let back = [
            PI * (0.376127 * xx + 0.376127 * yy + 0.376126 * zz),
            -PI * 0.977204 * g(1, ch),
            PI * 0.977204 * g(2, ch),
            -PI * 0.977204 * g(0, ch),
            PI * 1.16538 * g(8, ch),
            -PI * 1.16538 * g(6, ch),
            PI * (1.34567 * zz - 0.672834 * xx - 0.672834 * yy),
            -PI * 1.16538 * g(7, ch),
            PI * 1.16538 * (xx - yy),
        ];
        let scale = hv(0, ch).abs();
        for (i, b) in back.iter().enumerate() {
            assert!(
                (b - hv(i, ch)).abs() < 1e-5 * scale,
                "l{i} ch{ch}: {b} vs {}",
                hv(i, ch)
            );
        }
    }
}

#[test]
fn gltf_as_babylon_loader_and_renderer_read_it() {
    // Babylon EXT_lights_image_based loader: FromArray(irradianceCoefficients)
    // .scaleInPlace(intensity).convertIrradianceToLambertianRadiance() (/pi),
    // then FromHarmonics, which keeps those harmonics for the renderer
    // (babylon_render_sh). The result must be E/pi at the same direction
    // (frame = the one asked for).
    for frame in [Frame::Probe, Frame::ThreeJs] {
        let s = Source { frame, ..src() };
        let doc: Value = serde_json::from_str(&export(Format::Gltf, &s)).unwrap();
        let light = &doc["extensions"]["EXT_lights_image_based"]["lights"][0];
        let ic = &light["irradianceCoefficients"];
        let intensity = num(&light["intensity"]);
        let r = frame.from_probe();
        for d in dirs() {
            let df = sh9::frame::mat3_mul_vec(&r, d);
            let want = sh9::irradiance(&coeffs(), d);
            for ch in 0..3 {
                let e = babylon_render_sh(|i| num(&ic[i][ch]) * intensity / PI, df);
                assert!(close(e, want[ch] / PI), "{frame:?} {d:?} ch{ch}");
            }
        }
    }
}

#[test]
fn matrix_export_is_the_quadratic_form() {
    for frame in [Frame::Probe, Frame::ThreeJs] {
        let s = Source { frame, ..src() };
        let doc: Value = serde_json::from_str(&export(Format::Matrix, &s)).unwrap();
        let r = frame.from_probe();
        for d in dirs() {
            let df = sh9::frame::mat3_mul_vec(&r, d);
            let want = sh9::irradiance(&coeffs(), d);
            for (ch, key) in ["R", "G", "B"].iter().enumerate() {
                let m: sh9::Mat4 =
                    std::array::from_fn(|i| std::array::from_fn(|j| num(&doc[key][i][j])));
                assert!(close(sh9::irradiance::eval_matrix(&m, df), want[ch]));
            }
        }
    }
}
