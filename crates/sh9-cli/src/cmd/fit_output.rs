//! What `sh9 fit` writes: the `sh9.coeffs/1` document of `sh9 coeffs`
//! (same writer: `output::convention_fields`, `coeffs_json`,
//! `matrices_json`, `export::extend_document`) with `fitted: true` and a
//! `fit` object; the same table with the fit's lines; or an export.

use crate::cmd::export::{self, OutForm, Shaping};
use crate::output;
use serde_json::{json, Map, Value};
use sh9::fit::{Albedo, Circle, Fit, FitOptions, PixelPolicy, SampleSet, SphereCamera};
use sh9::{basis, Frame};

/// Where the normals came from.
pub enum Source {
    Sphere {
        circle: Circle,
        camera: SphereCamera,
        rim: f64,
    },
    Buffer {
        space: String,
    },
}

/// Everything about one fit.
pub struct FitReport {
    pub name: String,
    pub img: sh9_io::Image,
    pub set: SampleSet,
    pub fit: Fit,
    pub opts: FitOptions,
    pub source: Source,
    pub policy: PixelPolicy,
    pub warnings: Vec<String>,
}

fn frame_text(r: &FitReport) -> String {
    match &r.source {
        Source::Sphere { .. } => "sh9's probe frame as sh9 render's default camera sees it: x right and y up on the sphere image, +z the direction the camera looks (the ball's visible side faces -z; README, Rendering frame)".into(),
        Source::Buffer { space } => format!("the frame of the normal buffer ({space} space, as stated by --normals-space)"),
    }
}

fn source_json(r: &FitReport) -> Value {
    match &r.source {
        Source::Sphere {
            circle,
            camera,
            rim,
        } => json!({
            "kind": "sphere",
            "circle": [circle.cx, circle.cy, circle.r],
            "circle_description": "centre x, centre y, radius in pixels; pixel (0,0) covers [0,1)x[0,1)",
            "camera": match camera {
                SphereCamera::Orthographic => json!({"projection": "orthographic"}),
                SphereCamera::Perspective { fov_y_deg } => json!({"projection": "perspective", "fov_y_degrees": fov_y_deg}),
            },
            "rim_pixels": rim,
            "weights": "solid angle of normals per pixel (area of the Gauss map, |dn/du x dn/dv|)",
        }),
        Source::Buffer { space } => json!({
            "kind": "normal buffer",
            "normals_space": space,
            "weights": "equal-area bins of the sphere of normals; each occupied bin's solid angle shared among its pixels",
        }),
    }
}

fn albedo_json(a: &Albedo) -> Value {
    match a {
        Albedo::Known(v) => {
            json!({"known": true, "values": v, "description": "linear albedo given with --albedo; the coefficients are the lighting"})
        }
        Albedo::Unknown => {
            json!({"known": false, "values": [1.0, 1.0, 1.0], "description": "albedo unknown: the coefficients are the lighting a white (albedo 1) surface needs to look like the image; divide each channel by the true albedo"})
        }
    }
}

fn rows(c: &sh9::ShCoeffs) -> Value {
    output::coeffs_json(c)
}

/// The `fit` object of the document.
fn fit_json(r: &FitReport) -> Value {
    let f = &r.fit;
    let c = &f.conditioning;
    let ex = &r.set.excluded;
    let res = &f.residuals;
    json!({
        "description": "weighted linear least squares for the 27 L_lm from B = albedo/pi * sum A_l L_lm Y_lm(n) (QR; Ramamoorthi & Hanrahan, JOSA A 2001)",
        "frame": frame_text(r),
        "source": source_json(r),
        "albedo": albedo_json(&r.opts.albedo),
        "robust": r.opts.robust.map(|rb| json!({"method": "Huber IRLS, scale 1.4826 * median |residual|", "k": rb.k, "iterations": res.iterations, "downweighted_pixels": res.downweighted})),
        "regularization": r.opts.tikhonov.map(|t| json!({"method": "Tikhonov: + lambda * trace(X^T W X)/9 * |L - prior|^2", "lambda": t.lambda, "prior": rows(&t.prior)})),
        "pixels": {
            "used": f.used,
            "excluded": {"off_surface_or_masked": ex.masked, "clipped": ex.clipped, "black": ex.black, "nonfinite": ex.nonfinite, "other": ex.other},
            "clip_level": if r.policy.clip.is_finite() { json!(r.policy.clip) } else { Value::Null },
            "black_level": r.policy.black,
        },
        "solid_angle_of_normals": c.solid_angle,
        "residuals": {
            "rms": res.rms, "relative_rms": res.relative_rms, "max_abs": res.max_abs, "sigma": res.sigma,
            "description": "per channel R,G,B over the used pixels, input radiance units; relative = over the mean radiance; sigma = the noise estimate behind the standard errors",
        },
        "condition_number": c.condition,
        "singular_values": c.singular_values,
        "singular_vectors": c.singular_vectors,
        "singular_description": "singular values of the weighted design sqrt(w) A_l Y_lm(n) (albedo left out; over the whole sphere of normals they would be A_l = pi, 2pi/3, pi/4) and their right singular vectors as combinations of L00..L22 (in order); a small value marks a combination the normals determine poorly",
        "standard_errors": rows(&f.std_errors),
        "standard_errors_description": "one standard error per coefficient, 9 rows of R,G,B, from the residuals (independent pixel noise, sandwich covariance)",
    })
}

/// The sh9.coeffs/1 document.
pub fn document(r: &FitReport, sh: &Shaping) -> Map<String, Value> {
    let mut m = output::convention_fields(Frame::Probe);
    m.insert("frame_description".into(), json!(frame_text(r)));
    m.insert("input".into(), json!(r.name));
    m.insert("width".into(), json!(r.img.width));
    m.insert("height".into(), json!(r.img.height));
    m.insert("fitted".into(), json!(true));
    m.insert("coefficients".into(), rows(&r.fit.coeffs));
    m.insert(
        "irradiance_matrices".into(),
        output::matrices_json(&r.fit.coeffs),
    );
    m.insert("warnings".into(), json!(r.warnings));
    m.insert("fit".into(), fit_json(r));
    export::extend_document(&mut m, sh, 3);
    m
}

/// The table: the coefficients (as `sh9 coeffs`), then the fit.
pub fn table(r: &FitReport, sh: &Shaping) -> String {
    use std::fmt::Write as _;
    let f = &r.fit;
    let mut s = format!(
        "{}  {}x{}  fitted from {} pixels  raw L_lm (input radiance x sr)\n",
        r.name, r.img.width, r.img.height, f.used
    );
    s.push_str(&output::coeffs_table(&f.coeffs));
    let _ = writeln!(s, "Standard errors:");
    for (i, name) in basis::NAMES.iter().enumerate() {
        let v = f.std_errors.c[i];
        let _ = writeln!(s, "{name:>6} {:>12.6} {:>12.6} {:>12.6}", v[0], v[1], v[2]);
    }
    let res = &f.residuals;
    let _ = writeln!(
        s,
        "residual rms {:.6} {:.6} {:.6} ({:.3}% {:.3}% {:.3}% of the mean)",
        res.rms[0],
        res.rms[1],
        res.rms[2],
        100.0 * res.relative_rms[0],
        100.0 * res.relative_rms[1],
        100.0 * res.relative_rms[2]
    );
    let c = &f.conditioning;
    let _ = writeln!(
        s,
        "condition number {:.2}; singular values {}",
        c.condition,
        c.singular_values
            .iter()
            .map(|v| format!("{v:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let worst = c.singular_vectors[8];
    let _ = writeln!(
        s,
        "least determined: {}",
        basis::NAMES
            .iter()
            .zip(worst)
            .filter(|(_, v)| v.abs() >= 0.1)
            .map(|(n, v)| format!("{v:+.3} {n}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(
        s,
        "albedo: {}",
        albedo_json(&r.opts.albedo)["description"]
            .as_str()
            .unwrap_or("")
    );
    let _ = writeln!(s, "frame: {}", frame_text(r));
    s.push_str(&export::table_lines(sh));
    s.trim_end().to_string()
}

/// Prints the chosen form on stdout.
pub fn print(r: &FitReport, form: OutForm) -> crate::error::Result<()> {
    let sh = Shaping {
        min: Some(export::min_nine(&r.fit.coeffs)),
        ..Default::default()
    };
    if let Some(w) = export::ringing_warning(&r.name, &sh) {
        eprintln!("warning: {w}");
    }
    let text = match form {
        OutForm::Export(f) => export::export_text(
            f,
            &r.name,
            &r.fit.coeffs,
            Frame::Probe,
            vec![format!("fitted by sh9 fit from {}", r.name)],
        ),
        OutForm::Json => {
            serde_json::to_string_pretty(&Value::Object(document(r, &sh))).unwrap_or_default()
                + "\n"
        }
        OutForm::Table => table(r, &sh) + "\n",
    };
    crate::stdout::write(&text)
}
