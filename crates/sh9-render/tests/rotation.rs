//! The environment rotation turns the lighting and the background the same
//! way: a bright patch at direction `v` of the map shows in the background
//! at `R v`, and the rotated coefficients light normals near `R v` most.

mod common;

use common::*;
use sh9_render::*;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[test]
fn lighting_and_background_rotate_together() {
    // A latlong map: dim everywhere, bright in a small cap around `v`.
    let (w, h) = (256usize, 128usize);
    let layout = sh9::EnvLayout::new(sh9::LayoutKind::LatLong, w, h).unwrap();
    let v = {
        let d = [0.3, 0.5, 0.8];
        let n = dot(d, d).sqrt();
        d.map(|c| c / n)
    };
    let mut data = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let d = sh9::Layout::texel_direction(&layout, x, y).unwrap();
            let b = if dot(d, v) > 0.97 { 50.0 } else { 0.05 };
            data.extend_from_slice(&[b, b, b]);
        }
    }
    let view = sh9::ImageView::new(w, h, &data).unwrap();
    let c = sh9::project(&view, &layout).unwrap();
    let env = EnvMap::new(data.clone(), w, h, layout).unwrap();
    for (yaw, pitch, roll) in [(90.0, 0.0, 0.0), (-40.0, 25.0, 60.0), (170.0, -70.0, 10.0)] {
        let r = sh9::rotation::from_yaw_pitch_roll(yaw, pitch, roll);
        let rv = sh9::frame::mat3_mul_vec(&r, v);
        let lit = Lighting::rotated(&c, &r);
        // Background: the patch is seen looking along R v, not along v
        // (probe-frame directions; a camera ray is in the scene frame,
        // taken to the probe by the mirror PROBE_FROM_SCENE, its own
        // inverse).
        let ray = sh9::frame::probe_from_scene;
        assert!(
            env.radiance(&lit.rotation, ray(rv))[0] > 40.0,
            "background at R v"
        );
        if dot(v, rv) < 0.9 {
            assert!(
                env.radiance(&lit.rotation, ray(v))[0] < 1.0,
                "background at v"
            );
        }
        // Lighting: the brightest normal is R v (the patch is round, so the
        // irradiance peaks on its axis).
        let best = fibonacci(20000)
            .into_iter()
            .max_by(|a, b| {
                let ea = sh9::irradiance::irradiance_matrix(&lit.matrices, *a)[0];
                let eb = sh9::irradiance::irradiance_matrix(&lit.matrices, *b)[0];
                ea.total_cmp(&eb)
            })
            .unwrap();
        let angle = dot(best, rv).clamp(-1.0, 1.0).acos().to_degrees();
        assert!(
            angle < 3.0,
            "yaw {yaw} pitch {pitch} roll {roll}: peak {angle:.2} deg from R v"
        );
    }
}
