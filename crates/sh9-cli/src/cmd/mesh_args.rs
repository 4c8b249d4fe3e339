//! The mesh-loading flags of `sh9 render` (limits and path policy) and the
//! CLI's wording of the errors they govern. The limits themselves, their
//! defaults and what they bound live in `sh9_mesh::limits` (re-exported by
//! `sh9_render`).

use crate::error::CliError;
use clap::Args;
use sh9_render::{Limit, MeshError, MeshLimits};

/// Flags that raise the limits a mesh file is held to.
#[derive(Args, Debug, Clone)]
pub struct MeshArgs {
    /// Bytes a mesh load may hold: the files it reads, decoded textures and
    /// vertex data together (default 1 GiB).
    #[arg(long, value_name = "N", default_value_t = MeshLimits::DEFAULT_MAX_BYTES, requires = "mesh")]
    pub max_mesh_bytes: u64,

    /// glTF node instances walked (a node listed by several parents counts
    /// once per parent).
    #[arg(long, value_name = "N", default_value_t = MeshLimits::DEFAULT_MAX_INSTANCES, requires = "mesh")]
    pub max_instances: u64,

    /// Triangles drawn (each mesh's triangles times its instances).
    #[arg(long, value_name = "N", default_value_t = MeshLimits::DEFAULT_MAX_TRIANGLES, requires = "mesh")]
    pub max_triangles: u64,

    /// Let the mesh read files by absolute path or outside its own folder
    /// (buffers, images, mtllib, map_Kd); only regular files are ever read.
    #[arg(long, requires = "mesh")]
    pub allow_outside_paths: bool,
}

impl MeshArgs {
    pub fn limits(&self) -> MeshLimits {
        MeshLimits {
            max_bytes: self.max_mesh_bytes,
            max_instances: self.max_instances,
            max_triangles: self.max_triangles,
            allow_outside_paths: self.allow_outside_paths,
        }
    }
}

/// A mesh-loading error with the flag that lifts it, when one does.
pub fn mesh_error(e: MeshError) -> CliError {
    use sh9_render::Refusal;
    let hint = match &e {
        MeshError::Limit { limit, .. } => match limit {
            Limit::Bytes => Some("raise it with --max-mesh-bytes"),
            Limit::Instances => Some("raise it with --max-instances"),
            Limit::Triangles => Some("raise it with --max-triangles"),
            _ => None,
        },
        MeshError::Reference {
            refusal: Refusal::Absolute | Refusal::OutsideFolder,
            ..
        } => Some("pass --allow-outside-paths to read it"),
        _ => None,
    };
    match hint {
        Some(h) => CliError::runtime(format!("{e}; {h}")),
        None => CliError::runtime(e.to_string()),
    }
}
