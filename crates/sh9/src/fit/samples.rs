//! From images to fit samples: which pixels are used (mask, surface,
//! clipped and black pixels), each pixel's normal, and its weight — the
//! solid angle of normals it stands for, so that the fit approximates an
//! integral over the sphere of normals rather than over image area.

use super::error::{Exclusions, FitError};
use super::sphere::SphereGeometry;
use crate::image::ImageView;

/// One pixel of a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Unit surface normal, in the frame the coefficients will be in.
    pub normal: [f64; 3],
    /// Linear radiance, RGB.
    pub radiance: [f64; 3],
    /// Solid angle of normals (sr) this pixel stands for (> 0).
    pub weight: f64,
    /// Pixel index `y * width + x` in the input image.
    pub pixel: usize,
}

/// Which pixel values carry no usable signal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelPolicy {
    /// A pixel with any channel `>= clip` is saturated and left out
    /// (`f64::INFINITY`: none). 8-bit and 16-bit inputs clip at 1.0.
    pub clip: f64,
    /// A pixel with every channel `<= black` is left out (crushed
    /// shadow, background, or lighting clamped at zero).
    pub black: f64,
}

impl Default for PixelPolicy {
    fn default() -> Self {
        Self {
            clip: f64::INFINITY,
            black: 0.0,
        }
    }
}

/// The usable pixels of an image and what was left out.
#[derive(Clone, Debug, Default)]
pub struct SampleSet {
    /// The usable pixels, in row-major image order.
    pub samples: Vec<Sample>,
    /// Pixels left out, by reason.
    pub excluded: Exclusions,
    /// Width of the image the samples came from, in pixels.
    pub width: usize,
    /// Height of that image, in pixels.
    pub height: usize,
}

/// `Some(radiance)` when the pixel is usable, else counts why not.
fn classify(rgb: [f32; 3], policy: &PixelPolicy, ex: &mut Exclusions) -> Option<[f64; 3]> {
    let v = rgb.map(f64::from);
    if v.iter().any(|c| !c.is_finite()) {
        ex.nonfinite += 1;
        None
    } else if v.iter().any(|&c| c >= policy.clip) {
        ex.clipped += 1;
        None
    } else if v.iter().all(|&c| c <= policy.black) {
        ex.black += 1;
        None
    } else {
        Some(v)
    }
}

fn check_mask(mask: Option<&[bool]>, w: usize, h: usize) -> Result<(), FitError> {
    match mask {
        Some(m) if m.len() != w * h => Err(FitError::BadBuffer {
            what: "mask",
            reason: format!("{} entries, the {w}x{h} image needs {}", m.len(), w * h),
        }),
        _ => Ok(()),
    }
}

fn finish(set: SampleSet) -> Result<SampleSet, FitError> {
    if set.samples.is_empty() {
        return Err(FitError::NoPixels(set.excluded));
    }
    if set.samples.len() < 9 {
        return Err(FitError::TooFewPixels {
            used: set.samples.len(),
            needed: 9,
        });
    }
    Ok(set)
}

/// The samples of a sphere image. Pixels whose centre lies within `rim`
/// pixels of the outline are left out (their normals are the least certain
/// and, in a photograph, their colour mixes with the background).
///
/// # Errors
/// [`FitError::SizeMismatch`] when `geom` was made for another image size;
/// [`FitError::BadBuffer`] for a mask without one entry per pixel;
/// [`FitError::BadParameter`] for a `rim` that is negative, non-finite or
/// not below the radius; [`FitError::NoPixels`] or
/// [`FitError::TooFewPixels`] when fewer than nine pixels survive.
pub fn sphere_samples(
    img: &ImageView,
    geom: &SphereGeometry,
    mask: Option<&[bool]>,
    rim: f64,
    policy: &PixelPolicy,
) -> Result<SampleSet, FitError> {
    let (w, h) = (img.width, img.height);
    if (geom.width, geom.height) != (w, h) {
        return Err(FitError::SizeMismatch {
            what: "sphere geometry",
            expected: (w, h),
            got: (geom.width, geom.height),
        });
    }
    check_mask(mask, w, h)?;
    if !(rim.is_finite() && rim >= 0.0 && rim < geom.circle.r) {
        return Err(FitError::BadParameter {
            name: "rim",
            reason: format!("{rim} pixels: expected 0 <= rim < the radius"),
        });
    }
    let mut set = SampleSet {
        width: w,
        height: h,
        ..Default::default()
    };
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            let on = mask.is_none_or(|m| m[i]);
            let Some((normal, weight)) = geom.pixel(x, y, rim).filter(|_| on) else {
                set.excluded.masked += 1;
                continue;
            };
            if let Some(radiance) = classify(img.pixel(x, y), policy, &mut set.excluded) {
                set.samples.push(Sample {
                    normal,
                    radiance,
                    weight,
                    pixel: i,
                });
            }
        }
    }
    finish(set)
}

/// How far from unit length a normal may be and still be accepted (then
/// renormalised): 2%, above the rounding of half-float normal buffers
/// (2^-11 per component) and of 8-bit-quantised ones that were decoded
/// linearly (1/255), far below any normal that was not meant to be unit.
pub const UNIT_TOLERANCE: f64 = 0.02;

/// The samples of a radiance image with a normal buffer (signed unit
/// normals; zero marks "no surface"). Weights: the sphere of normals is cut
/// into equal-area bins (uniform in `z` and in azimuth, since
/// `dOmega = dz dphi`), and each occupied bin's solid angle is shared
/// equally among its pixels, so a large flat region counts as the one
/// direction it is. The number of bins follows the pixel count (about
/// eight pixels per bin of a full sphere, between 128 and 8192 bins).
///
/// # Errors
/// [`FitError::SizeMismatch`] when `normals` and `img` differ in size;
/// [`FitError::BadBuffer`] for a mask without one entry per pixel;
/// [`FitError::NonUnitNormals`] when some normal is neither zero nor unit
/// length (to the tolerance above); [`FitError::NoPixels`] or
/// [`FitError::TooFewPixels`] when fewer than nine pixels survive.
pub fn buffer_samples(
    img: &ImageView,
    normals: &ImageView,
    mask: Option<&[bool]>,
    policy: &PixelPolicy,
) -> Result<SampleSet, FitError> {
    let (w, h) = (img.width, img.height);
    if (normals.width, normals.height) != (w, h) {
        return Err(FitError::SizeMismatch {
            what: "the normal image",
            expected: (w, h),
            got: (normals.width, normals.height),
        });
    }
    check_mask(mask, w, h)?;
    let mut set = SampleSet {
        width: w,
        height: h,
        ..Default::default()
    };
    let mut bad: Option<(usize, (usize, usize), f64)> = None;
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            let n = normals.pixel(x, y).map(f64::from);
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if mask.is_some_and(|m| !m[i]) || len == 0.0 {
                set.excluded.masked += 1;
                continue;
            }
            if !len.is_finite() || (len - 1.0).abs() > UNIT_TOLERANCE {
                let b = bad.get_or_insert((0, (x, y), len));
                b.0 += 1;
                continue;
            }
            if let Some(radiance) = classify(img.pixel(x, y), policy, &mut set.excluded) {
                set.samples.push(Sample {
                    normal: n.map(|c| c / len),
                    radiance,
                    weight: 0.0,
                    pixel: i,
                });
            }
        }
    }
    if let Some((count, first, length)) = bad {
        return Err(FitError::NonUnitNormals {
            count,
            first,
            length,
        });
    }
    bin_weights(&mut set.samples);
    finish(set)
}

/// Equal-area bin weights (see [`buffer_samples`]).
fn bin_weights(samples: &mut [Sample]) {
    let bins = (samples.len() / 8).clamp(128, 8192);
    // nz bands in z, 2 nz sectors in azimuth: 2 nz^2 ~ bins.
    let nz = ((bins as f64 / 2.0).sqrt().round() as usize).max(1);
    let nphi = 2 * nz;
    let bin_of = |n: [f64; 3]| -> usize {
        let iz = (((n[2] + 1.0) / 2.0 * nz as f64) as usize).min(nz - 1);
        let phi = n[1].atan2(n[0]) + std::f64::consts::PI;
        let ip = ((phi / std::f64::consts::TAU * nphi as f64) as usize).min(nphi - 1);
        iz * nphi + ip
    };
    let mut count = vec![0u32; nz * nphi];
    for s in samples.iter() {
        count[bin_of(s.normal)] += 1;
    }
    let omega = 4.0 * std::f64::consts::PI / (nz * nphi) as f64;
    for s in samples.iter_mut() {
        s.weight = omega / f64::from(count[bin_of(s.normal)]);
    }
}
