//! The disc layouts' solid-angle tables against the previous table (4-node
//! Gauss-Legendre on every edge of every texel in sub-intervals of at most
//! 1/16, each edge integral recomputed with sqrt and sin, no symmetry),
//! kept here as an independent reference, and against the analytic total
//! 4 pi.

use sh9::layout::{solid_angle_sum, EnvLayout, Layout, LayoutKind};
use sh9::quadrature::GaussRule;
use std::f64::consts::PI;

/// `h = G / r^2` of each map by its closed form.
fn h_closed(kind: LayoutKind, r: f64) -> f64 {
    match kind {
        LayoutKind::Angular => {
            if r < 1e-6 {
                return 0.5 * PI * PI * (1.0 - PI * PI * r * r / 12.0);
            }
            let s = (0.5 * PI * r).sin();
            2.0 * s * s / (r * r)
        }
        _ => 2.0,
    }
}

/// Length of the unit circle inside `[xa, xb] x [ya, yb]`, as the measure
/// of the intersection of the angle sets `{cos t in [xa, xb]}` and
/// `{sin t in [ya, yb]}` on `[0, 2 pi]` (each a union of disjoint intervals).
fn arc_by_intervals(xa: f64, xb: f64, ya: f64, yb: f64) -> f64 {
    if xa > 1.0 || xb < -1.0 || ya > 1.0 || yb < -1.0 {
        return 0.0;
    }
    let cl = |v: f64| v.clamp(-1.0, 1.0);
    let (a, b) = (cl(xb).acos(), cl(xa).acos());
    let xs = [(a, b), (2.0 * PI - b, 2.0 * PI - a)];
    let (p, q) = (cl(ya).asin(), cl(yb).asin());
    let ys = [(p, q), (p + 2.0 * PI, q + 2.0 * PI), (PI - q, PI - p)];
    let mut arc = 0.0;
    for (x0, x1) in xs {
        for (y0, y1) in ys {
            arc += (x1.min(y1) - x0.max(y0)).max(0.0);
        }
    }
    arc
}

/// The previous implementation's table for the texels in `texels`.
fn previous_table(kind: LayoutKind, n: usize, texels: &[(usize, usize)]) -> Vec<f64> {
    let rule = GaussRule::new(4);
    let edge = |i: usize| 2.0 * i as f64 / n as f64 - 1.0;
    let yedge = |j: usize| 1.0 - 2.0 * j as f64 / n as f64;
    let line = |c: f64, a: f64, b: f64| -> f64 {
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        if c.abs() >= 1.0 {
            return 0.0;
        }
        let half = (1.0 - c * c).sqrt();
        let (lo, hi) = (lo.max(-half), hi.min(half));
        if hi <= lo {
            return 0.0;
        }
        let pieces = ((hi - lo) * 16.0).ceil().max(1.0) as usize;
        let step = (hi - lo) / pieces as f64;
        (0..pieces)
            .map(|k| {
                let a = lo + k as f64 * step;
                rule.integrate(a, a + step, |t| h_closed(kind, (c * c + t * t).sqrt()))
            })
            .sum()
    };
    texels
        .iter()
        .map(|&(i, j)| {
            let (xa, xb) = (edge(i), edge(i + 1));
            let (ya, yb) = (yedge(j + 1), yedge(j));
            let om = xb * line(xb, ya, yb) - xa * line(xa, ya, yb) + yb * line(yb, xa, xb)
                - ya * line(ya, xa, xb)
                + 2.0 * arc_by_intervals(xa, xb, ya, yb);
            om.max(0.0)
        })
        .collect()
}

/// Every texel of a few rows (top, rim-heavy, middle) and a diagonal.
fn sample_texels(n: usize) -> Vec<(usize, usize)> {
    let mut t = Vec::new();
    for j in [0, n / 7, n / 3, n / 2] {
        t.extend((0..n).map(|i| (i, j)));
    }
    t.extend((0..n).map(|i| (i, i)));
    t
}

#[test]
fn disc_tables_match_the_previous_table_per_texel() {
    for kind in [LayoutKind::Angular, LayoutKind::MirrorBall] {
        for n in [37, 100, 333] {
            let l = EnvLayout::with_size(kind, n).unwrap();
            let texels = sample_texels(n);
            let want = previous_table(kind, n, &texels);
            let mean = 4.0 * PI / (n * n) as f64;
            for (&(i, j), &w) in texels.iter().zip(&want) {
                let got = l.texel_solid_angle(i, j);
                // 1e-6 per texel, relative to the texel (the bound);
                // slivers the rim barely cuts are held to 1e-9 of an average
                // texel instead (their Green's sum cancels terms ~1e8 times
                // larger, so rounding alone is ~1e-16 of those terms).
                let err = (got - w).abs();
                assert!(
                    err <= 1e-6 * w.max(mean * 1e-3),
                    "{} n {n} texel ({i},{j}): {got} vs {w}",
                    kind.name()
                );
            }
        }
    }
}

#[test]
fn disc_tables_sum_to_4pi_and_are_symmetric() {
    for kind in [LayoutKind::Angular, LayoutKind::MirrorBall] {
        for n in [1, 2, 5, 64, 999, 1000] {
            let l = EnvLayout::with_size(kind, n).unwrap();
            let s = solid_angle_sum(&l);
            // Shared edge integrals telescope: only rounding remains (the
            // issue's bound is 1e-9).
            assert!((s - 4.0 * PI).abs() < 1e-9, "{} n {n}: {s}", kind.name());
            // The disc's 8-fold symmetry holds bit for bit (one edge table).
            for (i, j) in [(0, n / 2), (n / 3, n / 5), (n - 1, n / 2)] {
                let w = l.texel_solid_angle(i, j);
                assert_eq!(w, l.texel_solid_angle(n - 1 - i, j));
                assert_eq!(w, l.texel_solid_angle(i, n - 1 - j));
                assert_eq!(w, l.texel_solid_angle(n - 1 - j, n - 1 - i));
            }
        }
    }
}

#[test]
fn disc_directions_mirror_with_the_texels() {
    let l = EnvLayout::with_size(LayoutKind::Angular, 101).unwrap();
    for (i, j) in [(0, 50), (3, 30), (70, 12), (50, 50)] {
        let Some(d) = l.texel_direction(i, j) else {
            continue;
        };
        let m = l.texel_direction(100 - i, j).unwrap();
        assert_eq!([d[0], d[1], d[2]], [-m[0], m[1], m[2]]);
        if j != 50 {
            let m = l.texel_direction(i, 100 - j).unwrap();
            assert_eq!([d[0], d[1], d[2]], [m[0], -m[1], m[2]]);
        }
    }
}
