//! Built-in shapes: a UV sphere and a row/grid of spheres.

use crate::math;
use crate::mesh::{DrawItem, Material, Mesh, Scene, Vertex};
use std::f64::consts::PI;

/// Default tessellation of built-in spheres: longitude segments.
pub const SPHERE_SEGMENTS: u32 = 128;
/// Default tessellation of built-in spheres: latitude rings.
pub const SPHERE_RINGS: u32 = 64;

/// A UV sphere of `radius` at the origin with exact outward normals.
/// Vertex `(ring i, segment j)` sits at polar angle `theta = pi i / rings`
/// from +y and azimuth `phi = 2 pi j / segments` from +z towards +x:
/// `(sin theta sin phi, cos theta, sin theta cos phi)`; texture coordinates
/// `u = j / segments`, `v = i / rings` (v = 0 at the top). Triangles are
/// counter-clockwise seen from outside; the degenerate ones at the poles are
/// left out.
pub fn uv_sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
    let segments = segments.max(3);
    let rings = rings.max(2);
    let mut vertices = Vec::with_capacity(((rings + 1) * (segments + 1)) as usize);
    for i in 0..=rings {
        let theta = PI * f64::from(i) / f64::from(rings);
        for j in 0..=segments {
            let phi = 2.0 * PI * f64::from(j) / f64::from(segments);
            let n = [
                theta.sin() * phi.sin(),
                theta.cos(),
                theta.sin() * phi.cos(),
            ];
            vertices.push(Vertex {
                position: n.map(|c| (c * f64::from(radius)) as f32),
                normal: n.map(|c| c as f32),
                uv: [j as f32 / segments as f32, i as f32 / rings as f32],
            });
        }
    }
    let idx = |i: u32, j: u32| i * (segments + 1) + j;
    let mut indices = Vec::with_capacity((6 * rings * segments) as usize);
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            if i + 1 < rings {
                indices.extend([a, b, c]);
            }
            if i > 0 {
                indices.extend([a, c, d]);
            }
        }
    }
    Mesh {
        vertices,
        indices,
        material: 0,
    }
}

/// A unit sphere with a white (albedo 1) material: the scene of the paper's
/// figures and of the tests.
pub fn sphere_scene(segments: u32, rings: u32, albedo: [f32; 3]) -> Scene {
    Scene::single(
        uv_sphere(1.0, segments, rings),
        Material {
            name: "sphere".into(),
            base_color: [albedo[0], albedo[1], albedo[2], 1.0],
            texture: None,
        },
    )
}

/// Albedos of the sphere row, left to right (linear RGB).
pub const SPHERE_ROW_ALBEDO: [[f32; 3]; 5] = [
    [0.9, 0.9, 0.9],
    [0.8, 0.15, 0.1],
    [0.15, 0.7, 0.15],
    [0.1, 0.25, 0.8],
    [0.3, 0.3, 0.3],
];

/// `count` unit spheres in a grid of `columns` columns (left to right, then
/// top to bottom), centres 2.5 apart in the z = 0 plane, cycling through
/// [`SPHERE_ROW_ALBEDO`].
pub fn sphere_grid(count: usize, columns: usize) -> Scene {
    let count = count.max(1);
    let columns = columns.clamp(1, count);
    let rows = count.div_ceil(columns);
    let spacing = 2.5;
    let mut scene = Scene::default();
    scene
        .meshes
        .push(uv_sphere(1.0, SPHERE_SEGMENTS / 2, SPHERE_RINGS / 2));
    for (k, a) in SPHERE_ROW_ALBEDO.iter().enumerate() {
        scene.materials.push(Material {
            name: format!("sphere{k}"),
            base_color: [a[0], a[1], a[2], 1.0],
            texture: None,
        });
    }
    for k in 0..count {
        let (r, c) = (k / columns, k % columns);
        let x = (c as f64 - (columns as f64 - 1.0) / 2.0) * spacing;
        let y = ((rows as f64 - 1.0) / 2.0 - r as f64) * spacing;
        let mut t = math::IDENTITY4;
        t[0][3] = x;
        t[1][3] = y;
        // One mesh per material: copy the geometry for the k-th colour.
        let mat = k % SPHERE_ROW_ALBEDO.len();
        let mesh = if k < SPHERE_ROW_ALBEDO.len() {
            if k > 0 {
                let mut m = scene.meshes[0].clone();
                m.material = mat;
                scene.meshes.push(m);
            }
            k
        } else {
            mat
        };
        scene.draws.push(DrawItem { mesh, transform: t });
    }
    scene
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_is_closed_and_outward() {
        let m = uv_sphere(2.0, 16, 8);
        m.validate("sphere").unwrap();
        assert_eq!(m.triangle_count(), 2 * 16 * 8 - 2 * 16);
        for t in m.indices.chunks_exact(3) {
            let p = |k: usize| m.vertices[t[k] as usize].position.map(f64::from);
            let n = math::cross(math::sub(p(1), p(0)), math::sub(p(2), p(0)));
            let c = math::scale(math::add(math::add(p(0), p(1)), p(2)), 1.0 / 3.0);
            assert!(math::dot(n, c) > 0.0, "inward triangle {t:?}");
        }
        for v in &m.vertices {
            let r = math::length(v.position.map(f64::from));
            assert!((r - 2.0).abs() < 1e-5);
        }
    }

    #[test]
    fn grid_layout() {
        let s = sphere_grid(7, 7);
        s.validate("grid").unwrap();
        assert_eq!(s.draws.len(), 7);
        let b = s.bounds().unwrap();
        assert!((b.min[0] + 8.5).abs() < 1e-6 && (b.max[0] - 8.5).abs() < 1e-6);
        assert_eq!(s.draws[5].mesh, 0);
    }
}
