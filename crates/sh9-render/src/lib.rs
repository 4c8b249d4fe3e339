//! # sh9-render — the paper's procedural rendering on the GPU
//!
//! Ramamoorthi & Hanrahan 2001 render irradiance environment maps without
//! any irradiance texture: per pixel, `E(n) = (n, 1)^T M (n, 1)` with three
//! symmetric 4x4 matrices (RH2001 eq. 11-12). This crate does that with
//! wgpu, headless, on any adapter (GPUs, Mesa lavapipe/llvmpipe):
//!
//! - [`shaders`](SHADER_SOURCE): one self-contained WGSL file
//!   (`src/shaders/sh9.wgsl`), also loaded by the browser viewer;
//! - scenes: Wavefront OBJ/MTL ([`obj`]), glTF 2.0 / GLB ([`gltf`]),
//!   built-in spheres ([`shapes`]), loaded by the `sh9-mesh` crate (no GPU
//!   dependency) and re-exported here;
//! - an orbit [`camera`], 4x MSAA, the environment or a colour or nothing
//!   as [`background`], exposure and tone mapping, PNG / OpenEXR output;
//! - a CPU reference renderer of a sphere ([`cpu_ref`]) for the tests.
//!
//! ```no_run
//! use sh9_render::*;
//! let gpu = Gpu::new(&GpuOptions::default())?;
//! let renderer = Renderer::new(gpu)?;
//! let scene = renderer.upload(&Shape::Sphere.scene())?;
//! let mut c = sh9::ShCoeffs::zero();
//! c.c[0] = [1.0; 3];
//! let settings = RenderSettings::new(512, 512, Lighting::from_coeffs(&c));
//! renderer.render(&scene, &settings)?.save("sphere.png".as_ref())?;
//! # Ok::<(), RenderError>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

pub mod background;
pub mod camera;
pub mod cpu_ref;
pub mod dynamic;
pub mod error;
pub mod gpu;
pub mod headless;
pub mod output;
pub mod pipeline;
pub mod project;
pub mod render;
pub mod texture;
pub mod tonemap;
pub mod uniforms;

pub use background::{Background, EnvMap};
pub use camera::{Camera, OrbitCamera};
pub use error::RenderError;
pub use gpu::{list_adapters, AdapterChoice, AdapterSummary, Gpu, GpuOptions};
pub use headless::prepare_headless_env;
pub use output::output_kind_for;
pub use pipeline::{Shading, SHADER_SOURCE};
pub use render::{
    GpuScene, ImageData, Lighting, OutputKind, RenderSettings, RenderedImage, Renderer, Target,
};
pub use sh9_mesh::Refusal;
pub use sh9_mesh::{
    gltf, limits, math, mesh, obj, refs, scene, shapes, Limit, MeshError, MeshLimits,
};
pub use sh9_mesh::{load_scene, load_scene_with, Shape};
pub use sh9_mesh::{Material, Mesh, Scene, TextureImage};
pub use tonemap::ToneMap;
/// The wgpu this crate is built on (for `GpuOptions::backends`).
pub use wgpu;
