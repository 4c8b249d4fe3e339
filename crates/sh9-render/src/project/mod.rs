//! The nine coefficients on the GPU: RH2001 eq. 10 as WGSL compute shaders
//! (`src/shaders/project.wgsl`) for a latlong texture and a cube texture.
//!
//! - The same exact texel solid angles as the core: latlong texels carry
//!   the exact integral of each basis function over their footprint (the
//!   core's per-row and per-column integrals), cube texels the four-corner
//!   arctan solid angle; both come from the core in f64 as tables
//!   ([`sh9::gpu_tables`], the same the browser viewer uploads), rounded
//!   once to f32.
//! - A fixed-order reduction (a workgroup tree, then more tree passes over
//!   the partials), so a map gives the same bits on every run.
//! - The result stays on the GPU ([`ProjectionPlan::output`]): nine RGB
//!   coefficients, the solid-angle sum and the three RH2001 eq. 12 matrices,
//!   laid out as [`OUTPUT_LAYOUT`] says, for a shading pass to read (or copy
//!   into its uniforms) with no readback; [`ProjectionPlan::read`] maps it
//!   when the CPU wants the numbers.
//!
//! ```no_run
//! use sh9_render::project::*;
//! use sh9_render::{Gpu, GpuOptions};
//! let gpu = Gpu::new(&GpuOptions::default())?;
//! let data = vec![1.0f32; 3 * 64 * 32];
//! let img = sh9::ImageView::new(64, 32, &data).unwrap();
//! let layout = sh9::EnvLayout::new(sh9::LayoutKind::LatLong, 64, 32).unwrap();
//! let p = project_image(&gpu, &img, &layout, EnvFormat::Rgba32Float)?;
//! println!("{:?}", p.coeffs);
//! # Ok::<(), sh9_render::RenderError>(())
//! ```

pub mod envmap;
pub mod plan;
pub mod rotate;
pub use sh9::gpu_tables as tables;

pub use envmap::{EnvFormat, EnvShape, GpuEnvMap};
pub use plan::{GpuProjection, ProjectionPlan, OUTPUT_LAYOUT};
pub use rotate::CoeffRotation;

use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::pipeline::checked;

/// The projection shader as written (without the constants the core adds).
pub const PROJECT_SHADER: &str = include_str!("../shaders/project.wgsl");

/// The complete WGSL module: the core's constants, then
/// [`PROJECT_SHADER`]. The browser viewer gets the same string from the
/// wasm module, so both run one shader.
pub fn shader_source() -> String {
    format!(
        "// Constants from the sh9 core (basis: RH2001 eq. 3; c1..c5: eq. 12).\n{}\n{}",
        tables::wgsl_constants(),
        PROJECT_SHADER
    )
}

/// Texels (or partials) one workgroup reduces: `WG * PER` of the shader.
pub const ITEMS_PER_GROUP: u32 = 256;

/// The compiled projection pipelines; build once per device.
#[derive(Debug, Clone)]
pub struct GpuProjector {
    pub(crate) latlong: wgpu::ComputePipeline,
    pub(crate) cube: wgpu::ComputePipeline,
    pub(crate) reduce: wgpu::ComputePipeline,
    pub(crate) finish: wgpu::ComputePipeline,
    pub(crate) rotate: wgpu::ComputePipeline,
    pub(crate) latlong_bgl: wgpu::BindGroupLayout,
    pub(crate) cube_bgl: wgpu::BindGroupLayout,
    pub(crate) reduce_bgl: wgpu::BindGroupLayout,
    pub(crate) finish_bgl: wgpu::BindGroupLayout,
    pub(crate) rotate_bgl: wgpu::BindGroupLayout,
}

fn entry(binding: u32, ty: wgpu::BindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty,
        count: None,
    }
}

fn storage(binding: u32, read_only: bool) -> wgpu::BindGroupLayoutEntry {
    entry(
        binding,
        wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
    )
}

fn params() -> wgpu::BindGroupLayoutEntry {
    entry(
        0,
        wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
    )
}

/// A float texture read with `textureLoad` only, so `rgba32float` (not
/// filterable in core WebGPU) binds as well as `rgba16float`.
fn texture(binding: u32, dim: wgpu::TextureViewDimension) -> wgpu::BindGroupLayoutEntry {
    entry(
        binding,
        wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: dim,
            multisampled: false,
        },
    )
}

impl GpuProjector {
    /// Compiles `project.wgsl` and builds its four compute pipelines
    /// (latlong, cube, reduce, finish).
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error.
    pub fn new(gpu: &Gpu) -> Result<GpuProjector, RenderError> {
        let device = &gpu.device;
        checked(device, "building the projection pipelines", || {
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("project.wgsl"),
                source: wgpu::ShaderSource::Wgsl(shader_source().into()),
            });
            let bgl = |label, entries: &[wgpu::BindGroupLayoutEntry]| {
                device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some(label),
                    entries,
                })
            };
            use wgpu::TextureViewDimension as D;
            let latlong_bgl = bgl(
                "project latlong",
                &[
                    params(),
                    texture(1, D::D2),
                    storage(3, true),
                    storage(4, true),
                    storage(7, false),
                ],
            );
            let cube_bgl = bgl(
                "project cube",
                &[
                    params(),
                    texture(2, D::D2Array),
                    storage(5, true),
                    storage(7, false),
                ],
            );
            let reduce_bgl = bgl(
                "project reduce",
                &[params(), storage(6, true), storage(7, false)],
            );
            let finish_bgl = bgl("project finish", &[storage(6, true), storage(8, false)]);
            let mut rot = params();
            rot.binding = 9;
            let rotate_bgl = bgl(
                "rotate coefficients",
                &[rot, storage(10, true), storage(8, false)],
            );
            let pipeline = |name: &str, layout: &wgpu::BindGroupLayout| {
                let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some(name),
                    bind_group_layouts: &[Some(layout)],
                    immediate_size: 0,
                });
                device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(name),
                    layout: Some(&pl),
                    module: &module,
                    entry_point: Some(name),
                    compilation_options: Default::default(),
                    cache: None,
                })
            };
            GpuProjector {
                latlong: pipeline("project_latlong", &latlong_bgl),
                cube: pipeline("project_cube", &cube_bgl),
                reduce: pipeline("reduce", &reduce_bgl),
                finish: pipeline("finish", &finish_bgl),
                rotate: pipeline("rotate", &rotate_bgl),
                latlong_bgl,
                cube_bgl,
                reduce_bgl,
                finish_bgl,
                rotate_bgl,
            }
        })
    }
}

impl GpuProjector {
    /// Uploads `img` (latlong or cube layout) as `format`, projects it and
    /// reads the result back: the GPU twin of `sh9::project`.
    ///
    /// # Errors
    /// The errors of [`GpuEnvMap::upload`] and [`ProjectionPlan::new`];
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error while running or reading back.
    pub fn project_image(
        &self,
        gpu: &Gpu,
        img: &sh9::ImageView,
        layout: &sh9::EnvLayout,
        format: EnvFormat,
    ) -> Result<GpuProjection, RenderError> {
        let env = GpuEnvMap::upload(gpu, img, layout, format)?;
        let plan = ProjectionPlan::new(gpu, self, &env)?;
        plan.run(gpu)?;
        plan.read(gpu)
    }
}

/// [`GpuProjector::project_image`] with a projector built for this call.
///
/// # Errors
/// As [`GpuProjector::new`] and [`GpuProjector::project_image`].
pub fn project_image(
    gpu: &Gpu,
    img: &sh9::ImageView,
    layout: &sh9::EnvLayout,
    format: EnvFormat,
) -> Result<GpuProjection, RenderError> {
    GpuProjector::new(gpu)?.project_image(gpu, img, layout, format)
}
