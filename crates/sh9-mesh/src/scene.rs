//! Loading a scene file by its extension, plus the built-in shapes.

use crate::error::MeshError;
use crate::limits::MeshLimits;
use crate::mesh::{Scene, TextureImage};
use crate::shapes;
use std::path::Path;

/// The built-in scenes of `--shape`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// One unit sphere, albedo 0.8.
    Sphere,
    /// A row of five unit spheres of different albedos.
    Spheres,
}

impl Shape {
    /// The shape named `s` (`sphere`, `spheres`; any case), if any.
    pub fn from_name(s: &str) -> Option<Shape> {
        match s.to_ascii_lowercase().as_str() {
            "sphere" => Some(Shape::Sphere),
            "spheres" => Some(Shape::Spheres),
            _ => None,
        }
    }

    /// The shape's scene, ready to draw.
    pub fn scene(self) -> Scene {
        match self {
            Shape::Sphere => {
                shapes::sphere_scene(shapes::SPHERE_SEGMENTS, shapes::SPHERE_RINGS, [0.8; 3])
            }
            Shape::Spheres => shapes::sphere_grid(5, 5),
        }
    }
}

/// Loads `.obj`, `.gltf` or `.glb` within the default [`MeshLimits`].
/// `texture` (if given) is bound to every material without a texture of its
/// own (e.g. an OBJ without MTL).
///
/// # Errors
/// As [`load_scene_with`].
pub fn load_scene(path: &Path, texture: Option<&Path>) -> Result<Scene, MeshError> {
    load_scene_with(path, texture, &MeshLimits::default())
}

/// [`load_scene`] within `limits` (also for `texture`, which is read as
/// given: a command-line path is not held to the mesh's folder).
///
/// # Errors
/// [`MeshError::Scene`] for an extension other than `.obj`, `.gltf` or
/// `.glb`; the errors of [`crate::obj::load_obj_with`] or
/// [`crate::gltf::load_gltf_with`]; the errors of
/// [`TextureImage::load_limited`] for `texture`.
pub fn load_scene_with(
    path: &Path,
    texture: Option<&Path>,
    limits: &MeshLimits,
) -> Result<Scene, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let mut scene = match ext.as_str() {
        "obj" => crate::obj::load_obj_with(path, limits)?,
        "gltf" | "glb" => crate::gltf::load_gltf_with(path, limits)?,
        _ => {
            return Err(MeshError::scene(
                path.display(),
                "unknown mesh format: use .obj, .gltf or .glb",
            ))
        }
    };
    if let Some(t) = texture {
        scene.bind_texture_to_untextured(TextureImage::load_limited(t, limits)?);
    }
    Ok(scene)
}
