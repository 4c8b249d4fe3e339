//! The one error type of the crate. Every failure of a mesh load — a file
//! that does not parse, a limit, a refused reference, nothing to draw, a
//! texture named on the command line that does not decode — comes back as a
//! [`MeshError`] whose message is one line naming the file. Messages name no
//! front-end flag: a front end adds its own hint from the variant (the
//! [`Limit`] passed, the [`Refusal`]).

use crate::limits::Limit;
use crate::refs::Refusal;
use std::fmt;

/// Every failure of the mesh loaders.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum MeshError {
    /// A scene file could not be read or parsed: `file`, then the reason
    /// (the parser's own message is kept in it as text).
    Scene {
        /// The mesh file (or the name given for bytes).
        file: String,
        /// What is wrong, one line.
        reason: String,
    },
    /// A mesh goes beyond one of its [`crate::MeshLimits`]: `what` (the mesh
    /// file, a buffer, a texture, ...) needs `needed` of `limit`, more than
    /// `max`. Raised before the allocation it would need.
    Limit {
        /// The mesh file.
        file: String,
        /// What made the claim ("'a.bin'", "the node hierarchy", ...).
        what: String,
        /// Which limit.
        limit: Limit,
        /// What the file needs (`u64::MAX`: more than 2^64).
        needed: u64,
        /// The limit's value.
        max: u64,
    },
    /// A mesh refers to a file (`reference`, as written in the mesh) that it
    /// may not read; the [`Refusal`] is the [`source`](std::error::Error::source).
    Reference {
        /// The mesh file.
        file: String,
        /// The reference as the mesh spells it.
        reference: String,
        /// Why it was not read.
        refusal: Refusal,
    },
    /// The scene holds no triangle to draw (what was loaded).
    EmptyScene(String),
    /// A texture image given by path could not be read or decoded.
    Texture {
        /// The texture file.
        file: String,
        /// What is wrong, one line.
        reason: String,
    },
}

impl MeshError {
    pub(crate) fn scene(file: impl fmt::Display, reason: impl fmt::Display) -> Self {
        MeshError::Scene {
            file: file.to_string(),
            reason: reason.to_string(),
        }
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::Scene { file, reason } => write!(f, "{file}: {reason}"),
            MeshError::Limit {
                file,
                what,
                limit,
                needed,
                max,
            } => {
                let unit = limit.unit();
                let needed = if *needed == u64::MAX {
                    "more than 2^64".to_string()
                } else {
                    needed.to_string()
                };
                write!(
                    f,
                    "{file}: {what} needs {needed} {unit}, above the limit of {max} {unit}"
                )
            }
            MeshError::Reference {
                file,
                reference,
                refusal,
            } => write!(f, "{file}: refers to '{reference}': {refusal}"),
            MeshError::EmptyScene(m) => write!(f, "nothing to render: {m}"),
            MeshError::Texture { file, reason } => write!(f, "texture {file}: {reason}"),
        }
    }
}

impl std::error::Error for MeshError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MeshError::Reference { refusal, .. } => Some(refusal),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[test]
    fn reference_keeps_its_refusal_as_source() {
        let e = MeshError::Reference {
            file: "a.gltf".into(),
            reference: "/dev/zero".into(),
            refusal: Refusal::Absolute,
        };
        let src = e.source().expect("a source");
        assert_eq!(src.to_string(), Refusal::Absolute.to_string());
        assert!(!e.to_string().contains('\n'));
    }

    #[test]
    fn limit_message_names_no_flag() {
        let e = MeshError::Limit {
            file: "a.glb".into(),
            what: "the scene".into(),
            limit: Limit::Triangles,
            needed: u64::MAX,
            max: 5,
        };
        let m = e.to_string();
        assert_eq!(
            m,
            "a.glb: the scene needs more than 2^64 triangles, above the limit of 5 triangles"
        );
        assert!(!m.contains("--"), "{m}");
    }
}
