//! Scene data on the CPU: triangle meshes, materials, textures, draw items,
//! bounds, smooth normals. Loaders ([`crate::obj`], [`crate::gltf`],
//! [`crate::shapes`]) produce a [`Scene`]; `sh9-render` uploads it.

use crate::error::MeshError;
use crate::limits::{Budget, Limit, MeshLimits};
use crate::math::{self, Mat4, Vec3};
use crate::refs;
use std::collections::HashMap;

/// One vertex as the shader reads it (`VsIn`): 32 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Model-space position.
    pub position: [f32; 3],
    /// Model-space unit normal (zero when the file has none: see [`Mesh::has_usable_normals`]).
    pub normal: [f32; 3],
    /// Texture coordinate, v = 0 at the top row of the image.
    pub uv: [f32; 2],
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// The vertices the indices refer to.
    pub vertices: Vec<Vertex>,
    /// Three per triangle, counter-clockwise seen from the front.
    pub indices: Vec<u32>,
    /// Index into [`Scene::materials`].
    pub material: usize,
}

impl Mesh {
    /// Triangles in the index list.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Checks indices and finiteness; what a loader calls before handing
    /// the mesh over.
    ///
    /// # Errors
    /// [`MeshError::Scene`], naming `what`, when the index count is not a
    /// multiple of 3, an index is out of range or a vertex has a NaN or
    /// infinite value.
    pub fn validate(&self, what: &str) -> Result<(), MeshError> {
        if !self.indices.len().is_multiple_of(3) {
            return Err(MeshError::scene(what, "index count is not a multiple of 3"));
        }
        let n = self.vertices.len() as u64;
        if let Some(bad) = self.indices.iter().find(|&&i| u64::from(i) >= n) {
            return Err(MeshError::scene(
                what,
                format!("index {bad} out of range ({n} vertices)"),
            ));
        }
        if self.vertices.iter().any(|v| {
            v.position
                .iter()
                .chain(&v.normal)
                .chain(&v.uv)
                .any(|c| !c.is_finite())
        }) {
            return Err(MeshError::scene(what, "non-finite vertex data"));
        }
        Ok(())
    }

    /// Computes smooth, area-weighted vertex normals. Vertices at the same
    /// position share one normal, so UV seams (vertices split by a loader)
    /// do not show as shading seams.
    ///
    /// # Panics
    /// When an index is out of range (call [`Mesh::validate`] first).
    pub fn compute_smooth_normals(&mut self) {
        let key = |p: [f32; 3]| p.map(f32::to_bits);
        let mut slot: HashMap<[u32; 3], usize> = HashMap::new();
        let ids: Vec<usize> = self
            .vertices
            .iter()
            .map(|v| {
                let next = slot.len();
                *slot.entry(key(v.position)).or_insert(next)
            })
            .collect();
        let mut acc = vec![[0.0f64; 3]; slot.len()];
        for t in self.indices.chunks_exact(3) {
            let p = |k: usize| self.vertices[t[k] as usize].position.map(f64::from);
            // Cross product length = twice the area: area weighting.
            let n = math::cross(math::sub(p(1), p(0)), math::sub(p(2), p(0)));
            for &i in t {
                let a = &mut acc[ids[i as usize]];
                *a = math::add(*a, n);
            }
        }
        for (v, &id) in self.vertices.iter_mut().zip(&ids) {
            let n = math::normalize(acc[id]);
            v.normal = if math::length(n) > 0.5 {
                n.map(|c| c as f32)
            } else {
                [0.0, 1.0, 0.0]
            };
        }
    }

    /// Whether every vertex has a non-zero normal (else loaders compute
    /// smooth ones).
    pub fn has_usable_normals(&self) -> bool {
        !self.vertices.is_empty()
            && self
                .vertices
                .iter()
                .all(|v| v.normal.iter().map(|c| c * c).sum::<f32>() > 1e-12)
    }
}

/// How a texture coordinate outside [0, 1] is treated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Wrap {
    #[default]
    /// Wrap around (glTF `REPEAT`, the default).
    Repeat,
    /// Wrap around, every other repeat mirrored (glTF `MIRRORED_REPEAT`).
    MirroredRepeat,
    /// Clamp to the edge texel (glTF `CLAMP_TO_EDGE`).
    ClampToEdge,
}

/// An 8-bit sRGB-encoded RGBA image, row 0 at the top (texture coordinate
/// v = 0 is row 0, as in glTF and WebGPU).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height` RGBA pixels, 4 bytes each, row 0 first.
    pub rgba8: Vec<u8>,
    /// Wrap mode along u.
    pub wrap_u: Wrap,
    /// Wrap mode along v.
    pub wrap_v: Wrap,
    /// Where it came from, for messages.
    pub name: String,
}

impl TextureImage {
    /// Decodes a PNG/JPEG file (a regular file, within the default
    /// [`MeshLimits::max_bytes`]).
    ///
    /// # Errors
    /// As [`TextureImage::load_limited`] with the default limits.
    pub fn load(path: &std::path::Path) -> Result<TextureImage, MeshError> {
        Self::load_limited(path, &MeshLimits::default())
    }

    /// Decodes a PNG/JPEG file: only a regular file is read, and the file
    /// and the decoded image each within `limits.max_bytes`. The path is
    /// taken as given (a command-line path, not a mesh's reference).
    ///
    /// # Errors
    /// [`MeshError::Texture`] for a file that is missing, not a regular
    /// file, unreadable or not a decodable PNG/JPEG; [`MeshError::Limit`]
    /// for a file or image above the limit.
    pub fn load_limited(
        path: &std::path::Path,
        limits: &MeshLimits,
    ) -> Result<TextureImage, MeshError> {
        let name = path.display().to_string();
        let mut budget = Budget::new(limits, &name);
        let bytes = refs::read_file(path, "the texture", &mut budget).map_err(|e| match e {
            refs::ReadError::Refused(r) => MeshError::Texture {
                file: name.clone(),
                reason: r.to_string(),
            },
            refs::ReadError::Limit(e) => e,
        })?;
        Self::decode_limited(&bytes, &name, limits.max_bytes)
    }

    /// Decodes PNG/JPEG bytes (within the default [`MeshLimits::max_bytes`]).
    ///
    /// # Errors
    /// As [`TextureImage::decode_limited`].
    pub fn decode(bytes: &[u8], name: &str) -> Result<TextureImage, MeshError> {
        Self::decode_limited(bytes, name, MeshLimits::DEFAULT_MAX_BYTES)
    }

    /// Decodes PNG/JPEG bytes whose RGBA8 image (4 bytes a pixel) fits in
    /// `max_bytes`; the size in the header is checked before decoding.
    ///
    /// # Errors
    /// [`MeshError::Limit`] when the header's size needs more than
    /// `max_bytes`; [`MeshError::Texture`] when the bytes are no PNG/JPEG,
    /// fail to decode or give an empty image.
    pub fn decode_limited(
        bytes: &[u8],
        name: &str,
        max_bytes: u64,
    ) -> Result<TextureImage, MeshError> {
        let fail = |reason: String| MeshError::Texture {
            file: name.to_string(),
            reason,
        };
        let reader = || {
            image::ImageReader::new(std::io::Cursor::new(bytes))
                .with_guessed_format()
                .map_err(|e| fail(e.to_string()))
        };
        let (w, h) = reader()?
            .into_dimensions()
            .map_err(|e| fail(e.to_string()))?;
        let needed = u64::from(w) * u64::from(h) * 4;
        if needed > max_bytes {
            return Err(MeshError::Limit {
                file: name.to_string(),
                what: format!("a {w}x{h} texture"),
                limit: Limit::Bytes,
                needed,
                max: max_bytes,
            });
        }
        let mut r = reader()?;
        let mut lim = image::Limits::default();
        // The decoder's own buffers: at most the RGBA8 size again (16-bit
        // or float PNGs decode wider before the 8-bit conversion).
        lim.max_alloc = Some(max_bytes.saturating_mul(2));
        r.limits(lim);
        let img = r.decode().map_err(|e| fail(e.to_string()))?;
        let rgba = img.to_rgba8();
        let (width, height) = rgba.dimensions();
        if width == 0 || height == 0 {
            return Err(fail("empty image".into()));
        }
        Ok(TextureImage {
            width,
            height,
            rgba8: rgba.into_raw(),
            wrap_u: Wrap::Repeat,
            wrap_v: Wrap::Repeat,
            name: name.to_string(),
        })
    }
}

/// A diffuse material: albedo = `base_color * texture(uv)` (texture
/// sRGB-decoded to linear, white when absent).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The material's name in the file (for messages).
    pub name: String,
    /// Linear RGBA (alpha is carried but the renderer draws opaque).
    pub base_color: [f32; 4],
    /// Index into [`Scene::textures`].
    pub texture: Option<usize>,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            name: "default".into(),
            base_color: [0.8, 0.8, 0.8, 1.0],
            texture: None,
        }
    }
}

/// One mesh drawn with one world-from-model transform.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawItem {
    /// Index into [`Scene::meshes`].
    pub mesh: usize,
    /// Row-major world-from-model matrix.
    pub transform: Mat4,
}

/// Axis-aligned bounds in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Smallest x, y, z.
    pub min: Vec3,
    /// Largest x, y, z.
    pub max: Vec3,
}

impl Bounds {
    /// The centre of the box.
    pub fn center(&self) -> Vec3 {
        math::scale(math::add(self.min, self.max), 0.5)
    }

    /// Radius of the sphere through the corners around the centre.
    pub fn radius(&self) -> f64 {
        0.5 * math::length(math::sub(self.max, self.min))
    }
}

/// Everything to draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Triangle meshes, each with one material.
    pub meshes: Vec<Mesh>,
    /// Materials the meshes refer to.
    pub materials: Vec<Material>,
    /// Decoded textures the materials refer to.
    pub textures: Vec<TextureImage>,
    /// What is drawn: each a mesh and its world transform.
    pub draws: Vec<DrawItem>,
    /// Non-fatal problems met while loading (missing textures, ...).
    pub warnings: Vec<String>,
}

impl Scene {
    /// A scene of one mesh drawn once with the identity transform.
    pub fn single(mesh: Mesh, material: Material) -> Scene {
        let mut mesh = mesh;
        mesh.material = 0;
        Scene {
            meshes: vec![mesh],
            materials: vec![material],
            textures: Vec::new(),
            draws: vec![DrawItem {
                mesh: 0,
                transform: math::IDENTITY4,
            }],
            warnings: Vec::new(),
        }
    }

    /// Triangles drawn: each draw's mesh counted once per draw.
    ///
    /// # Panics
    /// When a draw refers to a missing mesh (see [`Scene::validate`]).
    pub fn triangle_count(&self) -> usize {
        self.draws
            .iter()
            .map(|d| self.meshes[d.mesh].triangle_count())
            .sum()
    }

    /// Turns the whole scene about its +Y axis (through the origin) by
    /// `degrees`, counter-clockwise seen from +Y (+Z towards +X, as
    /// [`sh9::rotation::rot_y`]): every draw's transform is pre-multiplied,
    /// so bounds, framing and normals follow. For an asset whose front is
    /// not glTF's +Z (the shared `spot` OBJ faces -Z: 180 degrees).
    pub fn turn_about_y(&mut self, degrees: f64) {
        let r = sh9::rotation::rot_y(degrees.to_radians());
        let mut turn = math::IDENTITY4;
        for (i, row) in r.iter().enumerate() {
            turn[i][..3].copy_from_slice(row);
        }
        for d in &mut self.draws {
            d.transform = math::mul4(&turn, &d.transform);
        }
    }

    /// World-space bounds of every drawn vertex; `None` when nothing is drawn.
    pub fn bounds(&self) -> Option<Bounds> {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        let mut any = false;
        for d in &self.draws {
            let m = &self.meshes[d.mesh];
            // Only vertices that some triangle uses.
            for &i in &m.indices {
                let p = math::transform_point(
                    &d.transform,
                    m.vertices[i as usize].position.map(f64::from),
                );
                for k in 0..3 {
                    min[k] = min[k].min(p[k]);
                    max[k] = max[k].max(p[k]);
                }
                any = true;
            }
        }
        any.then_some(Bounds { min, max })
    }

    /// Binds `texture` to every material that has none (OBJ files without
    /// an MTL, `--texture`); the factor of such materials becomes white so
    /// the texture shows as it is.
    pub fn bind_texture_to_untextured(&mut self, texture: TextureImage) {
        let id = self.textures.len();
        self.textures.push(texture);
        for m in &mut self.materials {
            if m.texture.is_none() {
                m.texture = Some(id);
                m.base_color = [1.0, 1.0, 1.0, m.base_color[3]];
            }
        }
    }

    /// Checks that there is something to draw and that every reference is
    /// in range. Called by the loaders and by the renderer.
    ///
    /// # Errors
    /// [`MeshError::Scene`] for a mesh that fails [`Mesh::validate`], a
    /// missing material, texture or mesh, or a non-finite transform;
    /// [`MeshError::EmptyScene`] when nothing has a triangle.
    pub fn validate(&self, what: &str) -> Result<(), MeshError> {
        for (i, m) in self.meshes.iter().enumerate() {
            m.validate(&format!("{what} (mesh {i})"))?;
            if m.material >= self.materials.len() {
                return Err(MeshError::scene(
                    what,
                    format!("mesh {i} has no material {}", m.material),
                ));
            }
        }
        for m in &self.materials {
            if let Some(t) = m.texture {
                if t >= self.textures.len() {
                    return Err(MeshError::scene(
                        what,
                        format!("material '{}' has no texture {t}", m.name),
                    ));
                }
            }
        }
        for d in &self.draws {
            if d.mesh >= self.meshes.len() {
                return Err(MeshError::scene(
                    what,
                    format!("draw of missing mesh {}", d.mesh),
                ));
            }
            if d.transform.iter().flatten().any(|v| !v.is_finite()) {
                return Err(MeshError::scene(what, "non-finite node transform"));
            }
        }
        if self.triangle_count() == 0 {
            return Err(MeshError::EmptyScene(format!("{what} holds no triangles")));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> Mesh {
        let v = |x: f32, y: f32| Vertex {
            position: [x, y, 0.0],
            normal: [0.0; 3],
            uv: [x, y],
        };
        Mesh {
            // Two copies of a corner (a UV seam) must share a normal.
            vertices: vec![
                v(0.0, 0.0),
                v(1.0, 0.0),
                v(1.0, 1.0),
                v(0.0, 1.0),
                v(0.0, 0.0),
            ],
            indices: vec![0, 1, 2, 4, 2, 3],
            material: 0,
        }
    }

    #[test]
    fn smooth_normals_face_ccw_front() {
        let mut m = quad();
        assert!(!m.has_usable_normals());
        m.compute_smooth_normals();
        for v in &m.vertices {
            assert_eq!(v.normal, [0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn empty_scene_is_an_error() {
        let s = Scene::single(Mesh::default(), Material::default());
        assert!(matches!(s.validate("x"), Err(MeshError::EmptyScene(_))));
        assert!(s.bounds().is_none());
    }

    #[test]
    fn a_half_turn_about_y_takes_the_front_to_the_back() {
        // The quad spans x 0..1, y 0..1 at z = 0; a vertex at (0, 0, 1)
        // marks its front. A half turn about +Y maps (x, y, z) to
        // (-x, y, -z) exactly up to the rounding of sin(pi) (1.2e-16).
        let mut m = quad();
        m.vertices[4].position = [0.0, 0.0, 1.0];
        m.indices = vec![0, 1, 2, 4, 2, 3];
        let mut s = Scene::single(m, Material::default());
        s.turn_about_y(180.0);
        let b = s.bounds().unwrap();
        let near = |a: [f64; 3], e: [f64; 3]| (0..3).all(|k| (a[k] - e[k]).abs() < 1e-12);
        assert!(near(b.min, [-1.0, 0.0, -1.0]), "{b:?}");
        assert!(near(b.max, [0.0, 1.0, 0.0]), "{b:?}");
        // Back a quarter turn, 90 degrees in all: +Z goes to +X
        // (counter-clockwise seen from +Y), +X to -Z.
        s.turn_about_y(-90.0);
        let b = s.bounds().unwrap();
        assert!(
            near(b.min, [0.0, 0.0, -1.0]) && near(b.max, [1.0, 1.0, 0.0]),
            "{b:?}"
        );
    }

    #[test]
    fn bad_index_is_an_error() {
        let mut m = quad();
        m.indices[0] = 99;
        assert!(matches!(m.validate("x"), Err(MeshError::Scene { .. })));
    }
}
