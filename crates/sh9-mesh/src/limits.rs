//! What a mesh file may make the loaders do: how much they read and hold,
//! how many node instances they walk, how many triangles they draw, and
//! which files a mesh may refer to. One [`MeshLimits`] goes to every loader
//! ([`crate::obj`], [`crate::gltf`]); a file beyond a limit is refused with
//! [`MeshError::Limit`] before the allocation it would need.
//!
//! The bound: a load holds at most `max_bytes` of file bytes, decoded
//! textures and vertex/index data together, plus the scene's draw list
//! (`max_instances` items of 136 bytes) and small per-object bookkeeping.
//! With the defaults that is about 1.2 GiB.

use crate::error::MeshError;

/// The limits of one mesh load. `Default` lets real assets through (the
/// Stanford bunny, Sponza, a 16k base colour texture) and refuses the
/// hostile files of docs/robustness.md.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshLimits {
    /// Bytes one load may hold: every file it reads (the mesh, its buffers,
    /// MTL libraries, encoded textures), decoded RGBA8 textures and the
    /// vertex (32 bytes each) and index (4 bytes each) data it builds.
    pub max_bytes: u64,
    /// glTF node instances visited while walking the node hierarchy (a node
    /// listed by several parents is visited once per parent).
    pub max_instances: u64,
    /// Triangles drawn: each mesh's triangles times the instances drawing it.
    pub max_triangles: u64,
    /// Whether a mesh may refer to files by an absolute path or outside its
    /// own folder (`..`, or a symbolic link leading out).
    pub allow_outside_paths: bool,
}

impl MeshLimits {
    /// 1 GiB: a 16384x16384 RGBA8 texture (exactly 1 GiB) is the largest
    /// single thing a real asset is expected to hold.
    pub const DEFAULT_MAX_BYTES: u64 = 1 << 30;
    /// One million node instances: 136 MB of draw items, well above the
    /// instanced scenes of the glTF sample assets (thousands).
    pub const DEFAULT_MAX_INSTANCES: u64 = 1_000_000;
    /// 50 million drawn triangles: a second or two of bounds and upload work
    /// on a CPU adapter, 25x Sponza.
    pub const DEFAULT_MAX_TRIANGLES: u64 = 50_000_000;
}

impl Default for MeshLimits {
    fn default() -> Self {
        MeshLimits {
            max_bytes: Self::DEFAULT_MAX_BYTES,
            max_instances: Self::DEFAULT_MAX_INSTANCES,
            max_triangles: Self::DEFAULT_MAX_TRIANGLES,
            allow_outside_paths: false,
        }
    }
}

/// Which limit of [`MeshLimits`] a file went beyond.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Limit {
    /// [`MeshLimits::max_bytes`].
    Bytes,
    /// [`MeshLimits::max_instances`].
    Instances,
    /// [`MeshLimits::max_triangles`].
    Triangles,
}

impl Limit {
    /// What is counted, for messages ("bytes", "node instances", ...).
    pub fn unit(self) -> &'static str {
        match self {
            Limit::Bytes => "bytes",
            Limit::Instances => "node instances",
            Limit::Triangles => "triangles",
        }
    }
}

/// The running count of one load against its limits.
#[derive(Debug)]
pub(crate) struct Budget {
    pub limits: MeshLimits,
    /// The mesh file, for messages.
    pub file: String,
    bytes: u64,
    instances: u64,
    triangles: u64,
}

impl Budget {
    pub fn new(limits: &MeshLimits, file: &str) -> Budget {
        Budget {
            limits: *limits,
            file: file.to_string(),
            bytes: 0,
            instances: 0,
            triangles: 0,
        }
    }

    /// Bytes still free (what a read may take at most).
    pub fn bytes_left(&self) -> u64 {
        self.limits.max_bytes.saturating_sub(self.bytes)
    }

    /// Takes `n` bytes (`what` names the claim), or refuses before the
    /// caller allocates them.
    pub fn take_bytes(&mut self, n: u64, what: &str) -> Result<(), MeshError> {
        self.bytes = self.add(self.bytes, n, Limit::Bytes, what)?;
        Ok(())
    }

    /// Counts one more node instance.
    pub fn take_instance(&mut self) -> Result<(), MeshError> {
        self.instances = self.add(self.instances, 1, Limit::Instances, "the node hierarchy")?;
        Ok(())
    }

    /// Counts `n` more drawn triangles.
    pub fn take_triangles(&mut self, n: u64) -> Result<(), MeshError> {
        self.triangles = self.add(self.triangles, n, Limit::Triangles, "the scene")?;
        Ok(())
    }

    fn add(&self, used: u64, n: u64, limit: Limit, what: &str) -> Result<u64, MeshError> {
        let max = match limit {
            Limit::Bytes => self.limits.max_bytes,
            Limit::Instances => self.limits.max_instances,
            Limit::Triangles => self.limits.max_triangles,
        };
        match used.checked_add(n) {
            Some(total) if total <= max => Ok(total),
            total => Err(MeshError::Limit {
                file: self.file.clone(),
                what: what.to_string(),
                limit,
                needed: total.unwrap_or(u64::MAX),
                max,
            }),
        }
    }
}
