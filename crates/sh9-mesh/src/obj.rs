//! Wavefront OBJ (+ MTL) scenes through `tobj`.
//!
//! - Polygons are triangulated; positions, normals and texture coordinates
//!   are merged to one index per vertex.
//! - Texture coordinates: OBJ puts v = 0 at the bottom of the image, the
//!   renderer at the top, so v is flipped on load.
//! - Materials: `Kd` is the base colour factor, `map_Kd` the base colour
//!   texture (relative to the MTL's directory); with a map and no `Kd` the
//!   factor is white. Objects without a material get a 0.8 grey.
//! - A missing or undecodable MTL file or `map_Kd` image is not fatal: the
//!   material falls back to its `Kd` colour and a warning is recorded in
//!   [`Scene::warnings`]. One the path policy refuses (absolute, outside the
//!   OBJ's folder, not a regular file: see [`crate::refs`]) or beyond the
//!   [`MeshLimits`] is an error.
//! - Faces without normals get smooth, area-weighted normals.

use crate::error::MeshError;
use crate::limits::{Budget, MeshLimits};
use crate::math;
use crate::mesh::{DrawItem, Material, Mesh, Scene, TextureImage, Vertex};
use crate::refs;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::Path;

/// Loads an OBJ file within the default [`MeshLimits`].
///
/// # Errors
/// As [`load_obj_with`].
pub fn load_obj(path: &Path) -> Result<Scene, MeshError> {
    load_obj_with(path, &MeshLimits::default())
}

/// Loads an OBJ file within `limits`; `mtllib` and `map_Kd` are read from
/// the file's folder under the path policy of [`crate::refs`].
///
/// # Errors
/// [`MeshError::Scene`] when the file cannot be read or parsed, or a face
/// index is out of range; [`MeshError::Limit`] beyond `limits` (bytes,
/// triangles); [`MeshError::Reference`] for an `mtllib` or `map_Kd` outside
/// the folder or not a regular file (a missing one is a warning);
/// [`MeshError::EmptyScene`] for a file without faces.
pub fn load_obj_with(path: &Path, limits: &MeshLimits) -> Result<Scene, MeshError> {
    let file = path.display().to_string();
    let mut budget = Budget::new(limits, &file);
    let bytes =
        refs::read_file(path, "the file", &mut budget).map_err(|e| e.into_file_error(&file))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    load(&bytes, Some(folder), budget)
}

/// Loads OBJ text from bytes within `limits` (the bytes count towards
/// [`MeshLimits::max_bytes`]); `mtllib` and `map_Kd` are resolved against
/// `base` (none: materials are not loaded, with a warning). `file` names
/// the source in messages.
///
/// # Errors
/// As [`load_obj_with`].
pub fn load_obj_bytes_with(
    bytes: &[u8],
    base: Option<&Path>,
    file: &str,
    limits: &MeshLimits,
) -> Result<Scene, MeshError> {
    let mut budget = Budget::new(limits, file);
    budget.take_bytes(bytes.len() as u64, "the file")?;
    load(bytes, base, budget)
}

/// An MTL library through the path policy: the parsed library, or why
/// not. A policy refusal or an exceeded budget is kept in `fatal` (tobj's
/// loader callback can only return its own error type).
fn load_mtl(
    folder: Option<&Path>,
    name: &Path,
    budget: &RefCell<&mut Budget>,
    fatal: &RefCell<Option<MeshError>>,
) -> tobj::MTLLoadResult {
    let Some(folder) = folder else {
        return Err(tobj::LoadError::OpenFileFailed);
    };
    let reference = name.to_string_lossy();
    match refs::read_reference(folder, &reference, &mut budget.borrow_mut()) {
        Ok(bytes) => tobj::load_mtl_buf(&mut std::io::Cursor::new(bytes)),
        Err(MeshError::Reference {
            refusal: refs::Refusal::Unreadable(_),
            ..
        }) => Err(tobj::LoadError::OpenFileFailed),
        Err(e) => {
            fatal.borrow_mut().get_or_insert(e);
            Err(tobj::LoadError::OpenFileFailed)
        }
    }
}

fn load(bytes: &[u8], folder: Option<&Path>, mut budget: Budget) -> Result<Scene, MeshError> {
    let file = budget.file.clone();
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    crate::obj_check::check_indices(bytes)
        .map_err(|e| MeshError::scene(&file, format!("malformed OBJ: {e}")))?;
    let fatal = RefCell::new(None);
    let parsed = {
        let cell = RefCell::new(&mut budget);
        tobj::load_obj_buf(&mut std::io::Cursor::new(bytes), &opts, |p| {
            load_mtl(folder, p, &cell, &fatal)
        })
    };
    if let Some(e) = fatal.into_inner() {
        return Err(e);
    }
    let (models, materials) =
        parsed.map_err(|e| MeshError::scene(&file, format!("malformed OBJ: {e}")))?;
    let mut scene = Scene::default();
    let dir = folder.unwrap_or(Path::new("."));
    let obj_materials = match materials {
        Ok(m) => m,
        Err(e) => {
            scene.warnings.push(format!(
                "{file}: material library not loaded ({e}); using default colours"
            ));
            Vec::new()
        }
    };
    let mut texture_cache: HashMap<String, Option<usize>> = HashMap::new();
    for m in &obj_materials {
        let texture = match &m.diffuse_texture {
            Some(name) if !name.trim().is_empty() => {
                if !texture_cache.contains_key(name) {
                    let t = load_texture(dir, name.trim(), &mut budget, &mut scene, &m.name)?;
                    texture_cache.insert(name.clone(), t);
                }
                texture_cache[name]
            }
            _ => None,
        };
        let kd = m.diffuse.unwrap_or(if m.diffuse_texture.is_some() {
            [1.0; 3]
        } else {
            [0.8; 3]
        });
        scene.materials.push(Material {
            name: m.name.clone(),
            base_color: [kd[0], kd[1], kd[2], 1.0],
            texture,
        });
    }
    let default_material = scene.materials.len();
    scene.materials.push(Material::default());

    for model in &models {
        let m = &model.mesh;
        let n = m.positions.len() / 3;
        if m.indices.is_empty() {
            continue;
        }
        let what = format!("object '{}'", model.name);
        budget.take_bytes(n as u64 * 32 + m.indices.len() as u64 * 4, &what)?;
        budget.take_triangles(m.indices.len() as u64 / 3)?;
        let has_normals = m.normals.len() == m.positions.len();
        let has_uvs = m.texcoords.len() / 2 == n;
        let vertices = (0..n)
            .map(|i| Vertex {
                position: [
                    m.positions[3 * i],
                    m.positions[3 * i + 1],
                    m.positions[3 * i + 2],
                ],
                normal: if has_normals {
                    [m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]]
                } else {
                    [0.0; 3]
                },
                uv: if has_uvs {
                    [m.texcoords[2 * i], 1.0 - m.texcoords[2 * i + 1]]
                } else {
                    [0.0, 0.0]
                },
            })
            .collect();
        let material = m
            .material_id
            .filter(|&id| id < obj_materials.len())
            .unwrap_or(default_material);
        let mut mesh = Mesh {
            vertices,
            indices: m.indices.clone(),
            material,
        };
        mesh.validate(&format!("{file} (object '{}')", model.name))?;
        if !mesh.has_usable_normals() {
            mesh.compute_smooth_normals();
        }
        scene.draws.push(DrawItem {
            mesh: scene.meshes.len(),
            transform: math::IDENTITY4,
        });
        scene.meshes.push(mesh);
    }
    scene.validate(&file)?;
    Ok(scene)
}

/// The `map_Kd` image `name` (relative to the MTL's folder, which tobj
/// takes as the OBJ's): its scene texture, or `None` with a warning when it
/// is missing or does not decode. A refusal of the path policy or the
/// budget is an error.
fn load_texture(
    dir: &Path,
    name: &str,
    budget: &mut Budget,
    scene: &mut Scene,
    material: &str,
) -> Result<Option<usize>, MeshError> {
    let file = budget.file.clone();
    let warn = |scene: &mut Scene, e: &dyn std::fmt::Display| {
        scene.warnings.push(format!(
            "{file}: material '{material}': {e}; using its base colour instead"
        ));
    };
    let bytes = match refs::read_reference(dir, name, budget) {
        Ok(b) => b,
        Err(MeshError::Reference {
            refusal: refs::Refusal::Unreadable(why),
            ..
        }) => {
            warn(scene, &format!("texture {name}: {why}"));
            return Ok(None);
        }
        Err(e) => return Err(e),
    };
    match TextureImage::decode_limited(&bytes, name, budget.bytes_left()) {
        Ok(t) => {
            budget.take_bytes(t.rgba8.len() as u64, &format!("texture {name}"))?;
            scene.textures.push(t);
            Ok(Some(scene.textures.len() - 1))
        }
        Err(e @ MeshError::Limit { .. }) => Err(e),
        Err(e) => {
            warn(scene, &e);
            Ok(None)
        }
    }
}
