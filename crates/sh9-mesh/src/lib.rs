//! # sh9-mesh — scene files for sh9, within limits, without a GPU
//!
//! Loads the meshes `sh9 render` draws into a plain [`Scene`] on the CPU:
//! Wavefront OBJ/MTL ([`obj`]), glTF 2.0 and GLB ([`gltf`]) and the
//! built-in spheres ([`shapes`]). Every load is held to one [`MeshLimits`]
//! (bytes held, node instances walked, triangles drawn) and one path policy
//! ([`refs`]: only regular files, inside the mesh's folder), checked before
//! the allocation or read they guard; every failure is a [`MeshError`] of
//! one line that names the file. Bad input never panics: glTF ranges and
//! accessor types are checked before the `gltf` crate's readers see them.
//!
//! The crate has no GPU dependency (`sh9-render` uploads what it returns),
//! so the fuzz targets of `fuzz/` build it alone under a sanitizer.
//!
//! ```no_run
//! let scene = sh9_mesh::load_scene("spot.obj".as_ref(), None)?;
//! println!("{} triangles", scene.triangle_count());
//! # Ok::<(), sh9_mesh::MeshError>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

pub mod error;
pub mod gltf;
mod gltf_check;
mod gltf_data;
pub mod limits;
pub mod math;
pub mod mesh;
pub mod obj;
mod obj_check;
pub mod refs;
pub mod scene;
pub mod shapes;

pub use error::MeshError;
pub use limits::{Limit, MeshLimits};
pub use mesh::{Bounds, DrawItem, Material, Mesh, Scene, TextureImage, Vertex, Wrap};
pub use refs::Refusal;
pub use scene::{load_scene, load_scene_with, Shape};
