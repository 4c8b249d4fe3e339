//! The radial maps of the two disc layouts. A square image whose inscribed
//! disc of radius 1 (normalised coordinates `X = 2 (x / N) - 1` right,
//! `Y = 1 - 2 (y / N)` up) maps onto the sphere by `theta(r)` from +z and
//! `phi = atan2(Y, X)`; centre = +z, rim = -z, x right, y up in both.
//!
//! - **Angular** (Debevec light probe, RH2001's input format): `theta = pi r`,
//!   `d = (sin(theta) X / r, sin(theta) Y / r, cos(theta))` as in the RH2001
//!   prefilter program. Solid-angle density `g = sin(theta) theta' / r =
//!   pi sin(pi r) / r`, `G(r) = integral_0^r g s ds = 1 - cos(pi r)`.
//! - **Mirror ball** (sphere map): an orthographic photograph of a mirrored
//!   sphere seen from +z. The normal at disc point (X, Y) is
//!   `n = (X, Y, sqrt(1 - r^2))`; the view ray `v = (0, 0, -1)` reflects to
//!   `d = v - 2 (v.n) n = (2 nz X, 2 nz Y, 2 nz^2 - 1)`, so `theta = 2 asin r`.
//!   `sin(2 asin r) = 2 r sqrt(1 - r^2)` and `theta' = 2 / sqrt(1 - r^2)` give
//!   `g = 4` per unit disc area and `G(r) = 2 r^2`.
//!
//! Both `g` and `h = G / r^2` (the Green's-theorem weight of
//! [`super::disc_tables`]) are functions of `u = r^2` that are entire (the
//! angular map's are power series in `u`), so they are evaluated from `u`
//! without a square root or a sine: for the angular map
//! `cos(pi r) = sum_k (-1)^k pi^2k u^k / (2k)!`,
//! `sin(pi r) / r = pi sum_k (-1)^k pi^2k u^k / (2k+1)!` and
//! `h = (1 - cos(pi r)) / u = sum_{k>=1} (-1)^(k+1) pi^2k u^(k-1) / (2k)!`.
//! For `0 <= u <= 1` the terms alternate and shrink from k = 1 on (ratio
//! `pi^2 u / ((2k+1)(2k+2)) <= pi^2 / 12 < 1`), so truncating after
//! [`TERMS`] terms errs by less than the first omitted term,
//! `pi^(2 TERMS) / (2 TERMS)! < 4e-18`; Horner's rounding adds at most
//! `2 TERMS eps sum_k |c_k| <= 30 * 1.1e-16 * cosh(pi) < 4e-14` absolute.

use super::LayoutKind;
use std::f64::consts::PI;

/// Terms kept of each power series (see the module notes for the bound).
pub(crate) const TERMS: usize = 15;

/// The radial map of a disc layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RadialMap {
    /// Debevec angular light probe: `theta = pi r`.
    Angular,
    /// Mirror ball (sphere map): `theta = 2 asin(r)`.
    MirrorBall,
}

impl RadialMap {
    /// The layout this map belongs to.
    pub fn kind(self) -> LayoutKind {
        match self {
            RadialMap::Angular => LayoutKind::Angular,
            RadialMap::MirrorBall => LayoutKind::MirrorBall,
        }
    }

    /// The disc radius (1 = the rim) of a direction with `cos(theta) = z`.
    pub fn radius(self, z: f64) -> f64 {
        let z = z.clamp(-1.0, 1.0);
        match self {
            RadialMap::Angular => z.acos() / PI,
            // theta = 2 asin(r)  =>  r = sin(theta / 2) = sqrt((1 - cos theta) / 2)
            RadialMap::MirrorBall => (0.5 * (1.0 - z)).sqrt(),
        }
    }
}

/// The series coefficients of one radial map, computed once per table
/// build (the crate's minimum Rust has no floating-point `const fn`).
#[derive(Clone, Debug)]
pub(crate) struct Kernel {
    map: RadialMap,
    /// `cos(pi r)` in powers of `u`.
    cos: [f64; TERMS],
    /// `sin(pi r) / r` in powers of `u`.
    sinc: [f64; TERMS],
    /// `h(u) = (1 - cos(pi r)) / u` in powers of `u`.
    h: [f64; TERMS],
}

impl Kernel {
    pub fn new(map: RadialMap) -> Self {
        // a[k] = (-1)^k pi^2k / (2k)!,  b[k] = (-1)^k pi^(2k+1) / (2k+1)!
        let mut a = [0.0; TERMS + 1];
        let mut b = [0.0; TERMS];
        let mut t = 1.0; // pi^j / j!
        for j in 0..=2 * TERMS {
            let sign = if (j / 2) % 2 == 0 { 1.0 } else { -1.0 };
            if j % 2 == 0 {
                a[j / 2] = sign * t;
            } else if j / 2 < TERMS {
                b[j / 2] = sign * t;
            }
            t *= PI / (j + 1) as f64;
        }
        let mut cos = [0.0; TERMS];
        let mut h = [0.0; TERMS];
        cos.copy_from_slice(&a[..TERMS]);
        for k in 0..TERMS {
            h[k] = -a[k + 1];
        }
        Self {
            map,
            cos,
            sinc: b,
            h,
        }
    }

    /// The power series of the density `g` in `u = r^2` (`g = pi sin(pi
    /// r) / r`, [`TERMS`] terms: the module notes bound the rest), `None`
    /// for a constant density (the mirror ball's `g = 4`).
    pub fn g_series(&self) -> Option<[f64; TERMS]> {
        match self.map {
            RadialMap::Angular => Some(self.sinc.map(|c| PI * c)),
            RadialMap::MirrorBall => None,
        }
    }

    /// `h(u) = G(r) / r^2` at `u = r^2 <= 1` (the tables use [`Kernel::h_many`]
    /// on whole lines; the rim's few edges use this).
    pub fn h(&self, u: f64) -> f64 {
        match self.map {
            RadialMap::Angular => horner(&self.h, u),
            RadialMap::MirrorBall => 2.0,
        }
    }

    /// Solid-angle density `g` (sr per unit disc area) at `u = r^2 < 1`
    /// (the tables use [`Kernel::g_from_radial`]).
    #[cfg(test)]
    pub fn g(&self, u: f64) -> f64 {
        match self.map {
            RadialMap::Angular => PI * horner(&self.sinc, u),
            RadialMap::MirrorBall => 4.0,
        }
    }

    /// The density `g` from the radial part `s` of the direction at the
    /// same point ([`Kernel::radial_many`]): the bits of `Kernel::g`
    /// (the angular map's `g` is `pi` times the same series).
    #[inline]
    pub fn g_from_radial(&self, s: f64) -> f64 {
        match self.map {
            RadialMap::Angular => PI * s,
            RadialMap::MirrorBall => 4.0,
        }
    }

    /// Direction of disc point `(X, Y)` with `u = X^2 + Y^2 < 1` (the
    /// tables use [`Kernel::radial_many`], the same bits).
    #[cfg(test)]
    pub fn dir(&self, xx: f64, yy: f64, u: f64) -> [f64; 3] {
        match self.map {
            RadialMap::Angular => {
                let s = horner(&self.sinc, u);
                [s * xx, s * yy, horner(&self.cos, u)]
            }
            RadialMap::MirrorBall => {
                let nz = (1.0 - u).sqrt();
                [2.0 * nz * xx, 2.0 * nz * yy, 2.0 * nz * nz - 1.0]
            }
        }
    }
}

/// Independent lanes per batch of [`horner_many`]: enough chains to hide
/// the multiply-add latency, in lanes the compiler vectorises.
const LANES: usize = 8;

/// `out[i] = horner(c, u[i])`, the same arithmetic lane by lane (so a batch
/// gives the bits of the scalar call), evaluated 8 at a time; compiled
/// for AVX2 and AVX-512 too (the same operations without fused
/// multiply-adds, so the same bits on every CPU).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2", "x86_64+avx2"))]
fn horner_many(c: &[f64; TERMS], u: &[f64], out: &mut [f64]) {
    let mut uc = u.chunks_exact(LANES);
    let mut oc = out.chunks_exact_mut(LANES);
    for (u8, o8) in (&mut uc).zip(&mut oc) {
        let mut s = [c[TERMS - 1]; LANES];
        for k in (0..TERMS - 1).rev() {
            for l in 0..LANES {
                s[l] = s[l] * u8[l] + c[k];
            }
        }
        o8.copy_from_slice(&s);
    }
    for (x, o) in uc.remainder().iter().zip(oc.into_remainder()) {
        *o = horner(c, *x);
    }
}

impl Kernel {
    /// `h` at every `u` of a batch (the tests' edge table).
    #[cfg(test)]
    pub fn h_many(&self, u: &[f64], out: &mut [f64]) {
        match self.map {
            RadialMap::Angular => horner_many(&self.h, u, out),
            RadialMap::MirrorBall => out.fill(2.0),
        }
    }

    /// The radial parts `(s, c)` of the direction at each `u = r^2 < 1`
    /// of a batch: the direction of disc point `(X, Y)` is
    /// `(s X, s Y, c)`, the bits of `Kernel::dir`.
    pub fn radial_many(&self, u: &[f64], s: &mut [f64], c: &mut [f64]) {
        match self.map {
            RadialMap::Angular => {
                horner_many(&self.sinc, u, s);
                horner_many(&self.cos, u, c);
            }
            RadialMap::MirrorBall => {
                for ((u, s), c) in u.iter().zip(s.iter_mut()).zip(c.iter_mut()) {
                    let nz = (1.0 - u).sqrt();
                    *s = 2.0 * nz;
                    *c = 2.0 * nz * nz - 1.0;
                }
            }
        }
    }
}

#[inline]
fn horner(c: &[f64; TERMS], u: f64) -> f64 {
    let mut s = c[TERMS - 1];
    for k in (0..TERMS - 1).rev() {
        s = s * u + c[k];
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series against the closed forms they replace, over the disc.
    /// 1e-13: the truncation (< 4e-18) plus Horner's rounding (< 4e-14).
    #[test]
    fn series_match_closed_forms() {
        let k = Kernel::new(RadialMap::Angular);
        for i in 0..=1000 {
            let r = i as f64 / 1000.0;
            let u = r * r;
            let d = k.dir(r, 0.0, u);
            assert!((d[0] - (PI * r).sin()).abs() < 1e-13, "r {r}");
            assert!((d[2] - (PI * r).cos()).abs() < 1e-13, "r {r}");
            if r > 1e-3 {
                let h = 2.0 * (0.5 * PI * r).sin().powi(2) / u;
                assert!((k.h(u) - h).abs() < 1e-13, "r {r}");
                let g = PI * (PI * r).sin() / r;
                assert!((k.g(u) - g).abs() < 1e-12, "r {r}");
            }
        }
        assert!((k.h(0.0) - 0.5 * PI * PI).abs() < 1e-15);
        // The batched forms give the scalar forms' bits.
        let u: Vec<f64> = (0..37).map(|i| i as f64 / 37.0).collect();
        let mut h = vec![0.0; u.len()];
        k.h_many(&u, &mut h);
        let (mut rs, mut rc) = (vec![0.0; u.len()], vec![0.0; u.len()]);
        let xs: Vec<f64> = u.iter().map(|v| v.sqrt() * 0.6).collect();
        for map in [RadialMap::Angular, RadialMap::MirrorBall] {
            let k = Kernel::new(map);
            k.radial_many(&u, &mut rs, &mut rc);
            for i in 0..u.len() {
                assert_eq!([rs[i] * xs[i], rs[i] * 0.1, rc[i]], k.dir(xs[i], 0.1, u[i]));
            }
        }
        for i in 0..u.len() {
            assert_eq!(h[i], k.h(u[i]));
        }
        for map in [RadialMap::Angular, RadialMap::MirrorBall] {
            let k = Kernel::new(map);
            k.radial_many(&u, &mut rs, &mut rc);
            for i in 0..u.len() {
                assert_eq!(k.g_from_radial(rs[i]).to_bits(), k.g(u[i]).to_bits());
            }
        }
        assert!((k.g(0.0) - PI * PI).abs() < 1e-14);
    }

    /// 1e-10: acos and the mirror ball's `1 - z` lose a few digits near
    /// the poles, nothing more.
    #[test]
    fn radius_inverts_theta() {
        for i in 0..=100 {
            let r = i as f64 / 100.0;
            let za = (PI * r).cos();
            assert!((RadialMap::Angular.radius(za) - r).abs() < 1e-10);
            let zb = (2.0 * r.asin()).cos();
            assert!((RadialMap::MirrorBall.radius(zb) - r).abs() < 1e-10);
        }
    }
}
