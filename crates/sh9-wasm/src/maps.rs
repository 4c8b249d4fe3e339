//! The irradiance maps the page shows side by side: the nine-coefficient
//! approximation (RH2001 eq. 8) and the exact irradiance of the map
//! (RH2001 eq. 1 with a Lambertian kernel), both as latlong images in the
//! probe frame, and the error between them.

use crate::envmap::EnvMap;
use sh9::frame::{mat3_mul_vec, transpose, Mat3};
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::metrics;
use sh9::ShCoeffs;

use crate::ViewerError;

/// Unit direction of texel `(x, y)` of a `w x h` latlong.
fn latlong_dirs(w: usize, h: usize) -> Result<Vec<[f64; 3]>, ViewerError> {
    let ll = EnvLayout::new(LayoutKind::LatLong, w, h)?;
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            out.push(ll.texel_direction(x, y).unwrap_or([0.0, 1.0, 0.0]));
        }
    }
    Ok(out)
}

/// `E(n) = sum_lm A_l L_lm Y_lm(n)` (RH2001 eq. 8) at every texel of a
/// `w x h` latlong, RGB `f32`, row 0 at the top.
///
/// # Errors
/// [`ViewerError::Core`] for an empty size.
pub fn sh_irradiance_map(c: &ShCoeffs, w: usize, h: usize) -> Result<Vec<f32>, ViewerError> {
    let dirs = latlong_dirs(w, h)?;
    let mut out = Vec::with_capacity(3 * w * h);
    for d in dirs {
        let e = sh9::irradiance(c, d);
        out.extend(e.iter().map(|&v| v as f32));
    }
    Ok(out)
}

/// The map reduced to point lights: the texels of each cell of a coarse
/// latlong grid summed into one light, at the luminance-weighted mean
/// direction of its texels, with power `sum L dOmega` (radiance x sr).
#[derive(Clone, Debug)]
pub struct PointLights {
    pub dirs: Vec<[f64; 3]>,
    pub power: Vec<[f64; 3]>,
}

/// Luminance weights (Rec. 709 primaries), only used to place a cell's light.
const LUMA: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Bins every texel of `map` (any layout, exact texel solid angles) into a
/// `2n x n` latlong grid of cells.
///
/// Why this is accurate: E(n) = integral of L(w) max(0, n.w) dw. Inside a
/// cell the kernel max(0, n.w) is linear in w except where the cell
/// straddles the horizon of n, so replacing the cell by one light at its
/// weighted mean direction is exact up to the kernel's curvature there;
/// with n = 64 (cells of 2.8 degrees) that error is well under 1% of E.
///
/// # Errors
/// [`ViewerError::Core`] for `n = 0`.
pub fn bin_lights(map: &EnvMap, n: usize) -> Result<PointLights, ViewerError> {
    let grid = EnvLayout::new(LayoutKind::LatLong, 2 * n, n)?;
    let cells = 2 * n * n;
    let mut power = vec![[0.0f64; 3]; cells];
    let mut wdir = vec![[0.0f64; 3]; cells];
    let mut adir = vec![[0.0f64; 3]; cells];
    let view = map.view();
    for y in 0..map.image.height {
        let row = view.row(y);
        map.layout.for_each_in_row(y, &mut |x, d, dw| {
            let p = grid.direction_to_pixel(d);
            let cx = (p.x.floor() as usize).min(2 * n - 1);
            let cy = (p.y.floor() as usize).min(n - 1);
            let k = cy * 2 * n + cx;
            let l = [
                row[3 * x] as f64,
                row[3 * x + 1] as f64,
                row[3 * x + 2] as f64,
            ];
            let lum: f64 = (0..3).map(|c| LUMA[c] * l[c]).sum::<f64>().max(0.0);
            for c in 0..3 {
                power[k][c] += l[c] * dw;
                wdir[k][c] += d[c] * dw * lum;
                adir[k][c] += d[c] * dw;
            }
        });
    }
    let mut out = PointLights {
        dirs: Vec::new(),
        power: Vec::new(),
    };
    for k in 0..cells {
        if power[k] == [0.0; 3] {
            continue;
        }
        // A dark cell has no luminance to weight by: use its area centroid.
        let v = if wdir[k].iter().any(|&c| c != 0.0) {
            wdir[k]
        } else {
            adir[k]
        };
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if len > 0.0 {
            out.dirs.push([v[0] / len, v[1] / len, v[2] / len]);
            out.power.push(power[k]);
        }
    }
    Ok(out)
}

/// Exact irradiance `E(n) = sum_i P_i max(0, n . d_i)` of the lights,
/// rotated by `r` (a light at `d` of the map shines from `r d`), at every
/// texel of a `w x h` latlong: RGB `f32`, row 0 at the top.
///
/// # Errors
/// [`ViewerError::Core`] for an empty size.
pub fn exact_irradiance_map(
    lights: &PointLights,
    r: &Mat3,
    w: usize,
    h: usize,
) -> Result<Vec<f32>, ViewerError> {
    let dirs = latlong_dirs(w, h)?;
    // Rotating the lights by r equals evaluating the unrotated sum at r^T n.
    let rt = transpose(r);
    let mut out = Vec::with_capacity(3 * w * h);
    for n in dirs {
        let m = mat3_mul_vec(&rt, n);
        let mut e = [0.0f64; 3];
        for (d, p) in lights.dirs.iter().zip(lights.power.iter()) {
            let c = m[0] * d[0] + m[1] * d[1] + m[2] * d[2];
            if c > 0.0 {
                e[0] += c * p[0];
                e[1] += c * p[1];
                e[2] += c * p[2];
            }
        }
        out.extend(e.iter().map(|&v| v as f32));
    }
    Ok(out)
}

/// How far the nine-term irradiance is from the exact one over a `w x h`
/// latlong pair of maps: the luminance row of [`sh9::metrics`], the figures
/// `sh9 compare` prints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorStats {
    /// Solid-angle weighted mean |E_sh - E| over the sphere of normals,
    /// divided by the total intensity Phi (see [`sh9::metrics`]).
    pub mean: f64,
    /// Largest |E_sh - E| divided by Phi.
    pub max: f64,
    /// Smallest E_sh over the texels, per channel (negative = ringing).
    pub min_sh: [f64; 3],
}

/// [`ErrorStats`] of the nine-term map `sh` against the exact map `exact`
/// (RGB `f32`, row 0 at the top) of the lighting `c`, whose L00 gives Phi
/// ([`sh9::metrics::total_intensity`]; invariant under rotation).
///
/// # Errors
/// [`ViewerError::MapLength`] unless both maps hold `3 * w * h` floats;
/// [`ViewerError::Core`] for an empty size.
pub fn error_stats(
    sh: &[f32],
    exact: &[f32],
    w: usize,
    h: usize,
    c: &ShCoeffs,
) -> Result<ErrorStats, ViewerError> {
    if sh.len() != 3 * w * h || exact.len() != sh.len() {
        return Err(ViewerError::MapLength {
            expected: 3 * w * h,
        });
    }
    let ll = EnvLayout::new(LayoutKind::LatLong, w, h)?;
    let rgb = |v: &[f32]| -> Vec<[f64; 3]> {
        v.chunks_exact(3)
            .map(|p| [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])])
            .collect()
    };
    let report = metrics::compare_maps(&rgb(sh), &rgb(exact), &ll, metrics::total_intensity(c))?;
    let mut min_sh = [f64::INFINITY; 3];
    for p in sh.chunks_exact(3) {
        for c in 0..3 {
            min_sh[c] = min_sh[c].min(f64::from(p[c]));
        }
    }
    Ok(ErrorStats {
        mean: report.luminance().mean,
        max: report.luminance().max,
        min_sh,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envmap::DecodeOptions;
    use sh9::frame::IDENTITY;

    /// A latlong PFM of `L(d) = f(d)`.
    fn map_of(w: usize, h: usize, f: impl Fn([f64; 3]) -> f64) -> EnvMap {
        let ll = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
        let mut b = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
        for y in (0..h).rev() {
            for x in 0..w {
                let v = f(ll.texel_direction(x, y).unwrap()) as f32;
                for _ in 0..3 {
                    b.extend_from_slice(&v.to_le_bytes());
                }
            }
        }
        EnvMap::decode(&b, "f.pfm", &DecodeOptions::default()).unwrap()
    }

    #[test]
    fn band_limited_light_gives_matching_maps() {
        // L(d) = 1 + 0.5 y has only l <= 1 content, so its irradiance is
        // exactly E(n) = A0 * 1 + A1 * 0.5 n_y = pi + (pi / 3) n_y (RH2001
        // eq. 7-8 with the analytic L_lm). Both maps must agree with it: the
        // SH one to the projection's discretisation, the exact one to the
        // binning error (documented at bin_lights as < 1%).
        let m = map_of(256, 128, |d| 1.0 + 0.5 * d[1]);
        let (c, _) = m.project().unwrap();
        let (w, h) = (32, 16);
        let sh = sh_irradiance_map(&c, w, h).unwrap();
        let lights = bin_lights(&m, 64).unwrap();
        let ex = exact_irradiance_map(&lights, &IDENTITY, w, h).unwrap();
        let dirs = latlong_dirs(w, h).unwrap();
        let pi = std::f64::consts::PI;
        for (i, d) in dirs.iter().enumerate() {
            let want = pi + pi / 3.0 * d[1];
            // Projection of a 256x128 map with exact texel integrals of the
            // basis: the box reconstruction of a linear function is off by
            // O(texel^2) ~ 1e-4 relative.
            assert!(
                (sh[3 * i] as f64 - want).abs() < 1e-3 * want,
                "sh {} vs {want}",
                sh[3 * i]
            );
            assert!(
                (ex[3 * i] as f64 - want).abs() < 1e-2 * want,
                "exact {} vs {want}",
                ex[3 * i]
            );
        }
        let s = error_stats(&sh, &ex, w, h, &c).unwrap();
        assert!(s.mean < 1e-2 && s.min_sh[0] > 0.0, "{s:?}");
    }

    #[test]
    fn a_small_light_rotates_with_the_matrix() {
        // A bright cap around +z: exact E is largest facing it; rotated a
        // quarter turn about y (z -> x), largest facing +x.
        let m = map_of(256, 128, |d| if d[2] > 0.99 { 100.0 } else { 0.0 });
        let lights = bin_lights(&m, 64).unwrap();
        let r: Mat3 = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]];
        let (w, h) = (64, 32);
        let dirs = latlong_dirs(w, h).unwrap();
        for (rot, axis) in [(IDENTITY, 2usize), (r, 0usize)] {
            let ex = exact_irradiance_map(&lights, &rot, w, h).unwrap();
            let best = (0..w * h)
                .max_by(|&a, &b| ex[3 * a].total_cmp(&ex[3 * b]))
                .unwrap();
            assert!(dirs[best][axis] > 0.95, "{axis}: {:?}", dirs[best]);
        }
    }

    /// Largest |E_binned - E_reference| / Phi of the viewer's fast exact map
    /// against the core's brute-force integral ([`sh9::reference`]).
    fn binned_vs_reference(f: impl Fn([f64; 3]) -> f64) -> f64 {
        let m = map_of(256, 128, f);
        let (c, _) = m.project().unwrap();
        let (w, h) = (64, 32);
        let lights = bin_lights(&m, 64).unwrap();
        let ex = exact_irradiance_map(&lights, &IDENTITY, w, h).unwrap();
        let out = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
        let want = sh9::reference::reference_map(&m.view(), &m.layout, &out).unwrap();
        let phi = metrics::total_intensity(&c)[0];
        (0..w * h)
            .map(|i| (f64::from(ex[3 * i]) - want[i][0]).abs() / phi)
            .fold(0.0, f64::max)
    }

    #[test]
    fn binned_exact_map_matches_the_reference_on_smooth_and_sun_maps() {
        // Binning 2x2 texels into one light moves each texel's light by at
        // most half a cell (1.4 degrees); the kernel max(0, n.w) has slope
        // <= 1, so |dE| <= 0.025 rad times the power of the lights that
        // straddle the horizon of n. A smooth map spreads its power (measured
        // 1.6e-5 of Phi); a sun puts it all in a few cells (measured 1.1e-3).
        // The bounds are about 5x the measured values and below the 1% that
        // bin_lights documents.
        let smooth = binned_vs_reference(|d| 1.0 + 0.5 * d[1] + 0.25 * d[0] * d[2]);
        let sun = binned_vs_reference(|d| {
            let cos = (0.3 * d[0] + 0.8 * d[1] + 0.52 * d[2]) / 1.0004f64.sqrt();
            0.2 + if cos > 0.999 { 500.0 } else { 0.0 }
        });
        assert!(smooth < 1e-4, "smooth map: {smooth:e} of Phi");
        assert!(sun < 5e-3, "sun map: {sun:e} of Phi");
        eprintln!("binned vs reference, max |dE| / Phi: smooth {smooth:e}, sun {sun:e}");
    }

    #[test]
    fn error_stats_checks_sizes_and_finds_negatives() {
        let mut c = ShCoeffs::zero();
        c.c[0] = [1.0; 3];
        assert!(error_stats(&[0.0; 6], &[0.0; 3], 2, 1, &c).is_err());
        let sh = [-1.0f32, 2.0, 3.0, 1.0, 1.0, 1.0];
        let s = error_stats(&sh, &[1.0; 6], 2, 1, &c).unwrap();
        assert_eq!(s.min_sh, [-1.0, 1.0, 1.0]);
    }
}
