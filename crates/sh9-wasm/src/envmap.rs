//! A decoded environment map with its layout: decoding from bytes,
//! projection, and the latlong the page draws as the background.

use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::projection::project_detailed;
use sh9::{ImageView, ShCoeffs};
use sh9_io::env::{Hint, LoadOptions, PixelPolicy, Source};
use sh9_io::Image;

use crate::ViewerError;

/// How to read a dropped file.
#[derive(Clone, Debug, Default)]
pub struct DecodeOptions {
    /// Layout name (`latlong`, `angular`, ...); `None` detects it from the
    /// aspect ratio like the CLI (a square image is an angular probe).
    pub layout: Option<String>,
    /// Replace NaN/Inf pixels by 0 and clamp negative ones instead of
    /// refusing the file (the CLI's `--sanitize`).
    pub sanitize: bool,
    /// Refuse images with more pixels than this before decoding (`None`:
    /// sh9-io's default, 16384 x 8192).
    pub max_pixels: Option<u64>,
}

/// A decoded, validated environment map.
#[derive(Clone, Debug)]
pub struct EnvMap {
    pub name: String,
    pub format: String,
    pub image: Image,
    pub layout: EnvLayout,
    pub warnings: Vec<String>,
}

impl EnvMap {
    /// Decodes `bytes` (Radiance HDR, OpenEXR, PFM, PNG or JPEG, found from
    /// the content) and picks the layout, through sh9-io's one loading API.
    /// Errors are one line naming `name`, with the viewer's hints.
    ///
    /// # Errors
    /// [`ViewerError::UnknownLayout`] for a layout name the core does not
    /// know; [`ViewerError::Load`] with any error of [`sh9_io::load_env`]
    /// (unreadable or too large content, refused pixels, a size that fits
    /// no layout) and the viewer's words for its hint.
    pub fn decode(bytes: &[u8], name: &str, opts: &DecodeOptions) -> Result<EnvMap, ViewerError> {
        let layout = match &opts.layout {
            // The core's one list of names and aliases words the error.
            Some(s) => Some(
                s.parse::<LayoutKind>()
                    .map_err(ViewerError::UnknownLayout)?,
            ),
            None => None,
        };
        let mut limits = sh9_io::Limits::default();
        if let Some(n) = opts.max_pixels {
            limits.max_pixels = n.max(1);
        }
        let load = LoadOptions {
            layout,
            exposure: 1.0,
            pixels: if opts.sanitize {
                PixelPolicy::Sanitize
            } else {
                PixelPolicy::Refuse
            },
            limits,
            ..LoadOptions::default()
        };
        let env = sh9_io::load_env(Source::Bytes { bytes, name }, &load).map_err(|e| {
            let hint = match &e {
                sh9_io::LoadError::Io(io) if io.is_too_large() => hint(Hint::MaxPixels),
                _ => e.hint().and_then(hint),
            };
            ViewerError::Load { error: e, hint }
        })?;
        Ok(EnvMap {
            name: env.name,
            format: env.format.map(|f| f.long_name()).unwrap_or("").to_owned(),
            image: env.image,
            layout: env.layout,
            warnings: env.warnings.iter().map(|w| w.with_hint(hint)).collect(),
        })
    }

    /// The map built into sh9 (Poly Haven "Royal Esplanade", CC0).
    pub fn embedded_default() -> EnvMap {
        let (name, bytes) = sh9_io::embedded_default();
        // The embedded file is a valid 2:1 map; sh9-io's tests decode it.
        Self::decode(bytes, name, &DecodeOptions::default()).expect("embedded map decodes")
    }

    /// The pixels as the core's borrowed image.
    pub fn view(&self) -> ImageView<'_> {
        ImageView {
            width: self.image.width,
            height: self.image.height,
            data: &self.image.data,
        }
    }

    /// Raw L_lm (RH2001 eq. 10) in the probe frame, and the solid-angle sum
    /// of the texels (4 pi for a complete layout).
    ///
    /// # Errors
    /// [`ViewerError::Core`], naming the map, when the image and its layout
    /// differ in size (only possible if the fields were changed by hand).
    pub fn project(&self) -> Result<(ShCoeffs, f64), ViewerError> {
        let p =
            project_detailed(&self.view(), &self.layout).map_err(|source| ViewerError::Core {
                map: Some(self.name.clone()),
                source,
            })?;
        Ok((p.coeffs, p.solid_angle_sum))
    }

    /// This map resampled (area-weighted box filter, [`Image::resample_box`])
    /// to another size of the same layout, e.g. a 2k latlong made from a 1k
    /// one for the benchmark.
    ///
    /// # Errors
    /// [`ViewerError::Core`] when `width x height` does not fit the layout.
    pub fn resampled(&self, width: usize, height: usize) -> Result<EnvMap, ViewerError> {
        let layout = EnvLayout::new(self.layout.kind(), width, height)?;
        Ok(EnvMap {
            name: format!("{} at {width}x{height}", self.name),
            format: self.format.clone(),
            image: self.image.resample_box(width, height),
            layout,
            warnings: Vec::new(),
        })
    }

    /// The environment as a `2h x h` latlong, RGBA `f32` (alpha 1), row 0 at
    /// the top, for the page's background texture. Every texel is looked up
    /// with the layout's own direction -> texel mapping
    /// ([`sh9::layout::sample_bilinear`]), the one the projection used, so
    /// any layout appears where its coefficients say it is.
    ///
    /// # Errors
    /// [`ViewerError::Core`] when `2h` overflows (a latlong of that height
    /// cannot be built).
    pub fn display_latlong(&self, h: usize) -> Result<Vec<f32>, ViewerError> {
        let h = h.max(1);
        let target = EnvLayout::new(LayoutKind::LatLong, 2 * h, h)?;
        let view = self.view();
        let mut out = Vec::with_capacity(8 * h * h);
        for y in 0..h {
            for x in 0..2 * h {
                let d = target.texel_direction(x, y).unwrap_or([0.0, 1.0, 0.0]);
                let c = sh9::layout::sample_bilinear(&view, &self.layout, d);
                out.extend_from_slice(&[c[0], c[1], c[2], 1.0]);
            }
        }
        Ok(out)
    }
}

/// The viewer's words for a hint of sh9-io (its controls, not CLI flags).
fn hint(h: Hint) -> Option<&'static str> {
    Some(match h {
        Hint::Layout => "choose the layout in the menu",
        Hint::SanitizeNonFinite => "tick 'replace NaN/Inf' to read it with them set to 0",
        Hint::MaxPixels => "raise the viewer's pixel limit to read it",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pfm(w: usize, h: usize, f: impl Fn(usize, usize) -> [f32; 3]) -> Vec<u8> {
        // Little-endian colour PFM, rows bottom to top (the PFM convention).
        let mut b = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
        for y in (0..h).rev() {
            for x in 0..w {
                for v in f(x, y) {
                    b.extend_from_slice(&v.to_le_bytes());
                }
            }
        }
        b
    }

    #[test]
    fn constant_map_projects_to_l00_only() {
        // L = 1 everywhere: L00 = integral Y00 = 4 pi / (2 sqrt(pi)) = 2 sqrt(pi),
        // every other coefficient 0 (orthogonality).
        let bytes = pfm(64, 32, |_, _| [1.0; 3]);
        let m = EnvMap::decode(&bytes, "c.pfm", &DecodeOptions::default()).unwrap();
        assert_eq!(m.layout.kind(), LayoutKind::LatLong);
        let (c, sa) = m.project().unwrap();
        // Exact texel integrals: the solid angle is summed in f64.
        assert!((sa - 4.0 * std::f64::consts::PI).abs() < 1e-9);
        // The coefficients are summed in f32 lanes (README, "Precision of
        // the sums"): |error| <= g(21) C_lm F with g(21) = 1.25e-6, F = 4 pi
        // (L = 1) and C_lm at most 4 k20 = 1.262: 2e-5 (measured 1.3e-8).
        let bound = 1.25e-6 * 4.0 * std::f64::consts::PI * 1.262;
        let want = 2.0 * std::f64::consts::PI.sqrt();
        for ch in 0..3 {
            assert!((c.c[0][ch] - want).abs() < bound);
            for i in 1..9 {
                assert!(c.c[i][ch].abs() < bound, "{i} {}", c.c[i][ch]);
            }
        }
    }

    /// Regression: the viewer's layout error kept its own hand-written list
    /// (no `ball`) after the core's one list of names landed.
    #[test]
    fn unknown_layout_error_lists_the_cores_names_and_aliases() {
        let bytes = pfm(8, 8, |_, _| [1.0; 3]);
        let opts = DecodeOptions {
            layout: Some("cube-ish".into()),
            ..DecodeOptions::default()
        };
        let e = EnvMap::decode(&bytes, "c.pfm", &opts)
            .err()
            .unwrap()
            .to_string();
        assert_eq!(
            e,
            format!(
                "unknown layout 'cube-ish' (expected {})",
                LayoutKind::names_text()
            )
        );
        assert!(e.contains("ball"), "{e}");
        let ball = DecodeOptions {
            layout: Some("ball".into()),
            ..DecodeOptions::default()
        };
        let m = EnvMap::decode(&bytes, "c.pfm", &ball).unwrap();
        assert_eq!(m.layout.kind(), LayoutKind::MirrorBall);
    }

    #[test]
    fn bad_bytes_and_nan_give_one_line_errors() {
        let e = EnvMap::decode(
            b"not an image at all",
            "junk.hdr",
            &DecodeOptions::default(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("junk.hdr") && !e.contains('\n'), "{e}");
        let bytes = pfm(8, 4, |x, _| if x == 3 { [f32::NAN; 3] } else { [1.0; 3] });
        let e = EnvMap::decode(&bytes, "n.pfm", &DecodeOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("NaN"), "{e}");
        let opts = DecodeOptions {
            sanitize: true,
            ..Default::default()
        };
        let m = EnvMap::decode(&bytes, "n.pfm", &opts).unwrap();
        assert!(m.image.data.iter().all(|v| v.is_finite()));
        assert_eq!(m.warnings.len(), 1);
        let bad_layout = DecodeOptions {
            layout: Some("nope".into()),
            ..Default::default()
        };
        assert!(EnvMap::decode(&bytes, "n.pfm", &bad_layout).is_err());
        let odd = pfm(5, 3, |_, _| [1.0; 3]);
        assert!(EnvMap::decode(&odd, "odd.pfm", &DecodeOptions::default()).is_err());
    }

    #[test]
    fn display_latlong_of_a_latlong_is_the_map() {
        // Same size: every target texel centre is a source texel centre, so
        // the bilinear lookup returns the texel itself (to f32 rounding of
        // the direction round trip).
        let bytes = pfm(16, 8, |x, y| [x as f32, y as f32, 1.0]);
        let m = EnvMap::decode(&bytes, "r.pfm", &DecodeOptions::default()).unwrap();
        let d = m.display_latlong(8).unwrap();
        for y in 0..8 {
            for x in 0..16 {
                let i = 4 * (y * 16 + x);
                assert!(
                    (d[i] - x as f32).abs() < 1e-3 && (d[i + 1] - y as f32).abs() < 1e-3,
                    "{x} {y}"
                );
            }
        }
    }

    #[test]
    fn resample_keeps_the_layout() {
        let bytes = pfm(16, 8, |_, _| [2.0; 3]);
        let m = EnvMap::decode(&bytes, "r.pfm", &DecodeOptions::default()).unwrap();
        let r = m.resampled(32, 16).unwrap();
        assert_eq!((r.image.width, r.layout.kind()), (32, LayoutKind::LatLong));
        assert!(m.resampled(30, 16).is_err());
    }
}
