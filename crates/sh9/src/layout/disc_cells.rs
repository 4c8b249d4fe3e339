//! Solid angles of the texels inside the disc (not cut by the rim) by a
//! corrected midpoint rule with a proven error bound, one evaluation of two
//! power series per texel instead of twelve of `h` on its four edges.
//!
//! ## The rule
//! A texel inside the disc is the square `[X0 - e, X0 + e] x [Y0 - e,
//! Y0 + e]`, `e = 1 / n` in disc units, and its solid angle is the integral
//! of the density `g(X, Y) = G(u)`, `u = X^2 + Y^2`, over it. In one
//! variable, by Taylor's theorem with the remainder in integral form,
//! `integral_{-e}^{e} f = 2e f(0) + e^3/3 f''(0) + e^5/60 f''''(0) + R`,
//! `|R| <= e^7/2520 max|f^(6)|`, and stopping one or two terms earlier
//! errs by at most `e^5/60 max|f''''|`, `e^3/3 max|f''|`. Applied in x, then
//! in y to each term (keeping the terms of order up to `e^6`), the square
//! gives
//!
//! `Omega = 4e^2 g + 2e^4/3 (g_xx + g_yy) + e^6/30 (g_xxxx + g_yyyy) + e^6/9 g_xxyy + E`,
//!
//! `|E| <= 2e (e^7/2520)(M_x6 + M_y6) + (e^3/3)(e^5/60)(M_x2y4 + M_x4y2)
//!        = e^8 (M6 / 630 + M24 / 90)`
//!
//! with `M6 = max|g_xxxxxx|` and `M24 = max|g_xxyyyy|` over the disc (equal
//! to their mirror images `g_yyyyyy`, `g_xxxxyy` by the symmetry). For a
//! radial `g`, by the chain rule (`' = d/du`):
//! `g_xx + g_yy = 4 (G' + u G'')`,
//! `g_xxxx + g_yyyy = 24 G'' + 48 u G''' + 16 (u^2 - 2 X^2 Y^2) G''''`,
//! `g_xxyy = 4 G'' + 8 u G''' + 16 X^2 Y^2 G''''`, so
//!
//! `Omega = P(u) + X0^2 Y0^2 Q(u)`,
//! `P = 4e^2 G + 8e^4/3 (G' + u G'') + e^6/45 (56 G'' + 112 u G''' + 24 u^2 G'''')`,
//! `Q = 32 e^6 / 45 G''''`,
//!
//! two power series in `u` whose coefficients follow from those of `G`
//! (`G = sum b_k u^k`, the [`super::radial`] series of `g`): the coefficient
//! of `u^j` in `G' + u G''` is `(j+1)^2 b_(j+1)`, in `56 G'' + 112 u G''' +
//! 24 u^2 G''''` it is `(j+1)(j+2)(56 + 112 j + 24 j (j-1)) b_(j+2)`, in
//! `G''''` it is `(j+1)(j+2)(j+3)(j+4) b_(j+4)`.
//!
//! ## The bound
//! `g` (as evaluated: the [`super::radial::TERMS`]-term series) is a
//! polynomial in `X^2, Y^2`; each of its partial derivatives, expanded in
//! monomials of `(X^2 + Y^2)^k`, has non-negative coefficients, so on
//! `|X|, |Y| <= 1` it is at most the same derivative of the majorant
//! `sum_k |b_k| (X^2 + Y^2)^k` at `(1, 1)`: [`majorants`]. For the angular
//! map `M6 < 2e4` and `M24 < 1e4`, so a texel of a 1000 x 1000 probe errs by
//! less than `1e-24 (M6 / 630 + M24 / 90) < 2e-22` sr (its solid angle is
//! 5e-8 sr or more). The rule is used when `n^2` times the bound is under
//! [`SUM_BOUND`] (n >= 140), so the total is within that of the exact
//! sum; smaller maps keep the edge integrals of [`super::disc_tables`]. The
//! mirror ball's density is the constant 4, so its inside texels are
//! `4 (2 / n)^2` exactly at every size. Texels the rim cuts always take the
//! edge integrals.

use super::radial::{Kernel, TERMS};

/// Texels evaluated side by side in [`CellRule::omega_many`].
const LANES: usize = 8;

/// The most the rule may err in total over all texels of a map (sr): a
/// hundredth of the 1e-9 the layout promises for the sum.
pub(super) const SUM_BOUND: f64 = 1e-11;

/// Solid angles of inside texels: `P(u) + X^2 Y^2 Q(u)` (module notes).
#[derive(Clone, Debug)]
pub(super) enum CellRule {
    /// A constant density: every inside texel has this solid angle.
    Constant(f64),
    /// The two series, in powers of `u`.
    Series {
        p: [f64; TERMS],
        q: [f64; TERMS - 4],
    },
}

impl CellRule {
    /// The rule for an `n x n` map of `k`, or `None` where its bound over
    /// the `n^2` texels is above [`SUM_BOUND`].
    pub fn new(n: usize, k: &Kernel) -> Option<Self> {
        let e = 1.0 / n as f64;
        let Some(b) = k.g_series() else {
            // g = 4 (the mirror ball): 4 times the texel's area (2 e)^2.
            return Some(CellRule::Constant(16.0 * e * e));
        };
        if (n * n) as f64 * bound(&b, e) > SUM_BOUND {
            return None;
        }
        Some(Self::series(&b, e))
    }

    /// The rule for the density `sum_k b_k u^k` and half-side `e`.
    fn series(b: &[f64; TERMS], e: f64) -> Self {
        let at = |j: usize| b.get(j).copied().unwrap_or(0.0);
        let (e2, e4, e6) = (e * e, e.powi(4), e.powi(6));
        let p = std::array::from_fn(|j| {
            let jf = j as f64;
            let lap = (jf + 1.0) * (jf + 1.0) * at(j + 1);
            let quad = (jf + 1.0) * (jf + 2.0) * (56.0 + 112.0 * jf + 24.0 * jf * (jf - 1.0));
            4.0 * e2 * at(j) + 8.0 * e4 / 3.0 * lap + e6 / 45.0 * quad * at(j + 2)
        });
        let q = std::array::from_fn(|j| {
            let jf = j as f64;
            32.0 * e6 / 45.0 * (jf + 1.0) * (jf + 2.0) * (jf + 3.0) * (jf + 4.0) * at(j + 4)
        });
        CellRule::Series { p, q }
    }

    /// `out[i]` = the solid angle of the inside texel centred at
    /// `(X, Y)` with `u[i] = X^2 + Y^2`, `xy2[i] = X^2 Y^2`.
    pub fn omega_many(&self, u: &[f64], xy2: &[f64], out: &mut [f64]) {
        match self {
            CellRule::Constant(w) => out.fill(*w),
            CellRule::Series { p, q } => series_many(p, q, u, xy2, out),
        }
    }
}

/// `out[i] = P(u[i]) + xy2[i] Q(u[i])`: [`LANES`] texels side by side,
/// independent Horner chains the compiler keeps in vector registers
/// (compiled for AVX2 and AVX-512 too, without fused multiply-adds: the
/// same bits on every CPU).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2", "x86_64+avx2"))]
fn series_many(p: &[f64; TERMS], q: &[f64; TERMS - 4], u: &[f64], xy2: &[f64], out: &mut [f64]) {
    let mut oc = out.chunks_exact_mut(LANES);
    let mut uc = u.chunks_exact(LANES);
    let mut mc = xy2.chunks_exact(LANES);
    for ((o, u), m) in (&mut oc).zip(&mut uc).zip(&mut mc) {
        let (mut sp, mut sq) = ([0.0; LANES], [0.0; LANES]);
        for j in (0..TERMS).rev() {
            for l in 0..LANES {
                sp[l] = sp[l] * u[l] + p[j];
            }
        }
        for j in (0..TERMS - 4).rev() {
            for l in 0..LANES {
                sq[l] = sq[l] * u[l] + q[j];
            }
        }
        for l in 0..LANES {
            o[l] = sp[l] + m[l] * sq[l];
        }
    }
    let rest = oc.into_remainder().iter_mut();
    for ((o, &u), &m) in rest.zip(uc.remainder()).zip(mc.remainder()) {
        *o = horner(p, u) + m * horner(q, u);
    }
}

#[inline]
fn horner(c: &[f64], u: f64) -> f64 {
    c.iter().rev().fold(0.0, |s, &ck| s * u + ck)
}

/// The rule's bound per texel (module notes) for half-side `e`.
pub(super) fn bound(b: &[f64; TERMS], e: f64) -> f64 {
    let (m6, m24) = majorants(b);
    e.powi(8) * (m6 / 630.0 + m24 / 90.0)
}

/// Bounds on `|g_xxxxxx|` and `|g_xxyyyy|` over `|X|, |Y| <= 1`: the same
/// derivatives of `sum_k |b_k| (X^2 + Y^2)^k` at `(1, 1)`. With
/// `(X^2 + Y^2)^k = sum_i C(k, i) X^2i Y^(2k - 2i)`, the derivative
/// `d^a/dX^a d^c/dY^c` of a term at `(1, 1)` is `C(k, i) (2i)_a (2k - 2i)_c`
/// (falling factorials).
pub(super) fn majorants(b: &[f64; TERMS]) -> (f64, f64) {
    let falling = |v: usize, a: usize| -> f64 {
        if v < a {
            0.0
        } else {
            (0..a).map(|q| (v - q) as f64).product()
        }
    };
    let (mut m6, mut m24) = (0.0, 0.0);
    for (k, bk) in b.iter().enumerate() {
        let mut binom = 1.0; // C(k, i)
        for i in 0..=k {
            m6 += bk.abs() * binom * falling(2 * i, 6);
            m24 += bk.abs() * binom * falling(2 * i, 2) * falling(2 * k - 2 * i, 4);
            binom = binom * (k - i) as f64 / (i + 1) as f64;
        }
    }
    (m6, m24)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::RadialMap;

    /// The majorants are what the module notes say, and the rule's bound
    /// decides the sizes as stated: a 1000 x 1000 probe's texels err by
    /// under 2e-22 sr; 139 px is left to the edge integrals, 140 px is not.
    #[test]
    fn bound_is_small_where_the_rule_is_used() {
        let k = Kernel::new(RadialMap::Angular);
        let b = k.g_series().expect("angular series");
        let (m6, m24) = majorants(&b);
        assert!(m6 > 1e3 && m6 < 2e4, "M6 {m6}");
        assert!(m24 > 1e2 && m24 < 1e4, "M24 {m24}");
        assert!(bound(&b, 1e-3) < 2e-22, "{}", bound(&b, 1e-3));
        assert!(CellRule::new(139, &k).is_none());
        assert!(CellRule::new(140, &k).is_some());
        let ball = Kernel::new(RadialMap::MirrorBall);
        assert!(matches!(
            CellRule::new(2, &ball),
            Some(CellRule::Constant(_))
        ));
    }

    /// The rule on `g = u^k` over `[X0 - e, X0 + e] x [Y0 - e, Y0 + e]`
    /// against the exact integral (`u^k = sum_i C(k, i) X^2i Y^(2k-2i)`,
    /// each monomial integrated in closed form): within the bound computed
    /// from the same majorants, plus 1e-16 of rounding (values ~1e-2);
    /// exact to rounding for k <= 2, where the neglected derivatives vanish.
    /// The bound is also not vacuous: the error for k = 4 is over a tenth of it.
    #[test]
    fn rule_meets_its_bound_on_monomials() {
        let (e, x0, y0) = (0.05, 0.6, 0.25);
        let mono = |p: usize, c: f64| {
            let f = |t: f64| t.powi(p as i32 + 1) / (p + 1) as f64;
            f(c + e) - f(c - e)
        };
        for k in 0..7 {
            let mut b = [0.0; TERMS];
            b[k] = 1.0;
            let mut want = 0.0;
            let mut binom = 1.0;
            for i in 0..=k {
                want += binom * mono(2 * i, x0) * mono(2 * (k - i), y0);
                binom = binom * (k - i) as f64 / (i + 1) as f64;
            }
            let u = [x0 * x0 + y0 * y0];
            let mut got = [0.0];
            CellRule::series(&b, e).omega_many(&u, &[x0 * x0 * y0 * y0], &mut got);
            let err = (got[0] - want).abs();
            let bnd = bound(&b, e);
            assert!(err <= bnd + 1e-16, "k {k}: {err} > {bnd}");
            if k <= 2 {
                assert_eq!(bnd, 0.0);
            }
            if k == 4 {
                assert!(err > 0.1 * bnd, "k 4: {err} vs {bnd}");
            }
        }
    }
}
