//! The one error type of the crate. Every failure — no GPU, a bad scene file
//! (a [`MeshError`] of `sh9-mesh`, kept as the source), a device error —
//! comes back as a [`RenderError`]; nothing panics on bad input.

use sh9_mesh::MeshError;
use std::fmt;

/// How to get a GPU adapter on a machine without one (Debian/Ubuntu).
pub const SOFTWARE_DRIVER_HINT: &str = "install a software driver, e.g. `apt-get install -y mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri` (Mesa lavapipe for Vulkan, llvmpipe for GL), or run on a machine with a GPU driver";

/// Every failure of the renderer. Messages name no front-end flag; the CLI
/// adds its own from the variant.
#[derive(Debug)]
#[non_exhaustive]
pub enum RenderError {
    /// wgpu found no adapter at all.
    NoAdapter,
    /// The adapter asked for (an index or part of a name) matched none of
    /// the adapters listed.
    AdapterNotFound {
        /// The index or name asked for.
        wanted: String,
        /// Every adapter found, one description each.
        available: Vec<String>,
    },
    /// The adapter refused to create a device.
    Device(String),
    /// A validation or out-of-memory error reported by wgpu while rendering.
    Gpu(String),
    /// A mesh load failed (kept as the
    /// [`source`](std::error::Error::source)).
    Mesh(MeshError),
    /// An uploaded scene holds nothing to draw.
    EmptyScene(String),
    /// An argument out of range (image size, camera, ...).
    Invalid(String),
    /// Writing the output image failed. Transparent: the message is the
    /// [`sh9_io::IoError`]'s, and its source (the operating system's error)
    /// is this error's [`source`](std::error::Error::source).
    Output(sh9_io::IoError),
    /// A computation of the math core refused its input (kept as the
    /// [`source`](std::error::Error::source)).
    Core(sh9::Error),
    /// A background spelled as none of `env`, `transparent`, `#rrggbb`.
    BadBackground(String),
    /// The `env` background was asked for without an environment map.
    BackgroundNeedsEnvironment,
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::NoAdapter => {
                write!(
                    f,
                    "no GPU adapter found (Vulkan, GL, Metal or DX12): {SOFTWARE_DRIVER_HINT}"
                )
            }
            RenderError::AdapterNotFound { wanted, available } => {
                write!(f, "no adapter matches '{wanted}'; available: ")?;
                if available.is_empty() {
                    write!(f, "none ({SOFTWARE_DRIVER_HINT})")
                } else {
                    write!(f, "{}", available.join("; "))
                }
            }
            RenderError::Device(m) => write!(f, "could not create a GPU device: {m}"),
            RenderError::Gpu(m) => write!(f, "GPU error: {m}"),
            RenderError::Mesh(e) => write!(f, "{e}"),
            RenderError::EmptyScene(m) => write!(f, "nothing to render: {m}"),
            RenderError::Invalid(m) => write!(f, "{m}"),
            RenderError::Output(e) => write!(f, "{e}"),
            RenderError::Core(e) => write!(f, "{e}"),
            RenderError::BadBackground(s) => {
                write!(f, "background '{s}': expected env, transparent or #rrggbb")
            }
            RenderError::BackgroundNeedsEnvironment => {
                f.write_str("the env background needs an environment map")
            }
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RenderError::Core(e) => Some(e),
            RenderError::Mesh(e) => Some(e),
            // Transparent: the message is the IoError's, so its source
            // (the operating system's error) is ours.
            RenderError::Output(e) => std::error::Error::source(e),
            _ => None,
        }
    }
}

impl From<sh9::Error> for RenderError {
    fn from(e: sh9::Error) -> Self {
        RenderError::Core(e)
    }
}

impl From<MeshError> for RenderError {
    fn from(e: MeshError) -> Self {
        RenderError::Mesh(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    /// Regression (issue 11, sources kept): a failed write used to become
    /// `Output(String)`, dropping the operating system's error. Now the
    /// message is the IoError's and its `io::Error` is the source.
    #[test]
    fn output_error_keeps_the_io_source() {
        let io = sh9_io::IoError::WriteFailed {
            file: "out.png".into(),
            source: std::io::Error::other("disk full"),
        };
        let text = io.to_string();
        let e = RenderError::Output(io);
        assert_eq!(e.to_string(), text);
        let src = e.source().expect("the io::Error is the source");
        assert_eq!(src.to_string(), "disk full");
        assert!(RenderError::from(sh9::Error::NegativeMean)
            .source()
            .is_some());
    }
}
