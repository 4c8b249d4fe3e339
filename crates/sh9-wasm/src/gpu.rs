//! What the viewer's WebGPU projector uploads (the page runs
//! `crates/sh9-render/src/shaders/project.wgsl`, the native projector's
//! shader): the map as texture layers and the core's weight tables
//! ([`sh9::gpu_tables`], the same the native projector uploads), so both run
//! one shader on the same data.

use crate::envmap::EnvMap;
use crate::ViewerError;
use sh9::gpu_tables;
use sh9::layout::{EnvLayout, Layout};

/// A map ready for `project.wgsl`.
#[derive(Clone, Debug)]
pub struct GpuUpload {
    /// `latlong` (one 2D layer, entry point `project_latlong`) or `cube`
    /// (six layers `+X -X +Y -Y +Z -Z`, entry point `project_cube`).
    pub shape: &'static str,
    /// Texture width and height of one layer.
    pub width: usize,
    pub height: usize,
    /// RGBA f32 (alpha 1), layer after layer, row 0 at the top.
    pub texels: Vec<f32>,
    /// Latlong: the row table (binding 3); cube: the solid angles (binding 5).
    pub table_a: Vec<f32>,
    /// Latlong: the column table (binding 4); cube: empty.
    pub table_b: Vec<f32>,
}

fn rgba(rgb: &[f32], out: &mut Vec<f32>) {
    for p in rgb.chunks_exact(3) {
        out.extend_from_slice(&[p[0], p[1], p[2], 1.0]);
    }
}

/// The upload of `map`, or why the GPU cannot project it (a layout the
/// shader does not read, or a layer wider than `max_dim`, the adapter's
/// texture limit); the page then keeps the wasm CPU projection.
pub fn upload(map: &EnvMap, max_dim: usize) -> Result<GpuUpload, ViewerError> {
    let img = map.view();
    let (shape, w, h) = match &map.layout {
        EnvLayout::LatLong(_) => ("latlong", img.width, img.height),
        EnvLayout::Cube(c) => ("cube", c.face_size(), c.face_size()),
        other => return Err(ViewerError::GpuLayout(other.kind())),
    };
    if w > max_dim || h > max_dim {
        return Err(ViewerError::GpuTooLarge {
            width: w,
            height: h,
            max: max_dim,
        });
    }
    let mut texels = Vec::new();
    let (table_a, table_b) = match &map.layout {
        EnvLayout::LatLong(ll) => {
            rgba(img.data, &mut texels);
            (gpu_tables::latlong_rows(ll), gpu_tables::latlong_cols(ll))
        }
        _ => {
            for face in gpu_tables::cube_faces(&img, &map.layout, w) {
                rgba(&face, &mut texels);
            }
            (gpu_tables::cube_omega(w), Vec::new())
        }
    };
    Ok(GpuUpload {
        shape,
        width: w,
        height: h,
        texels,
        table_a,
        table_b,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envmap::DecodeOptions;

    fn pfm(w: usize, h: usize) -> Vec<u8> {
        let mut b = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
        for i in 0..3 * w * h {
            b.extend_from_slice(&(i as f32).to_le_bytes());
        }
        b
    }

    fn decode(w: usize, h: usize, layout: &str) -> EnvMap {
        let opts = DecodeOptions {
            layout: Some(layout.into()),
            ..Default::default()
        };
        EnvMap::decode(&pfm(w, h), "t.pfm", &opts).unwrap()
    }

    #[test]
    fn latlong_upload_is_the_image_with_alpha_and_the_cores_tables() {
        let m = decode(8, 4, "latlong");
        let u = upload(&m, 8192).unwrap();
        assert_eq!((u.shape, u.width, u.height), ("latlong", 8, 4));
        assert_eq!(u.texels.len(), 4 * 32);
        // PFM rows are stored bottom-up; the image (and the upload) top-down:
        // compare with the decoded image, not the file order.
        assert_eq!(
            &u.texels[..4],
            &[m.image.data[0], m.image.data[1], m.image.data[2], 1.0]
        );
        assert_eq!((u.table_a.len(), u.table_b.len()), (12 * 4, 8 * 8));
    }

    #[test]
    fn cube_upload_has_six_layers_and_the_solid_angles() {
        let m = decode(12, 16, "vcross");
        let u = upload(&m, 8192).unwrap();
        assert_eq!((u.shape, u.width, u.height), ("cube", 4, 4));
        assert_eq!(u.texels.len(), 6 * 4 * 16);
        assert_eq!((u.table_a.len(), u.table_b.len()), (16, 0));
    }

    #[test]
    fn angular_and_oversized_maps_are_refused_with_the_reason() {
        let e = upload(&decode(8, 8, "angular"), 8192)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("latlong and cube") && e.contains("angular"),
            "{e}"
        );
        let e = upload(&decode(8, 4, "latlong"), 4).unwrap_err().to_string();
        assert!(e.contains("4-texel"), "{e}");
    }
}
