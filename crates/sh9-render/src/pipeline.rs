//! The shader module, bind group layouts and pipelines built from
//! `shaders/sh9.wgsl`.

use crate::error::RenderError;
use crate::mesh::Vertex;
use std::collections::HashMap;
use std::sync::Mutex;

/// The WGSL source, shared with the browser viewer.
pub const SHADER_SOURCE: &str = include_str!("shaders/sh9.wgsl");

/// Depth buffer format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Which fragment shader lights the surface.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Shading {
    /// `fs_main`: albedo * E(n) / pi.
    #[default]
    Irradiance,
    /// `fs_albedo`: albedo only (benchmark baseline).
    AlbedoOnly,
}

/// The pipelines of `sh9.wgsl` on one device: the shader module, its bind
/// group layouts, the `cs_irradiance` compute pipeline, and the surface and
/// background render pipelines, built on first use per target format and
/// sample count and cached.
pub struct Pipelines {
    /// `sh9.wgsl`, compiled once.
    pub module: wgpu::ShaderModule,
    /// Group 0 of the surface pass: uniforms (with the eq. 12 matrices),
    /// the base-colour texture (an sRGB format) and its sampler.
    pub surface_bgl: wgpu::BindGroupLayout,
    /// Group 0 of the background pass: uniforms and the per-pixel
    /// environment radiance (binding 3, rgba32float, no sampler).
    pub background_bgl: wgpu::BindGroupLayout,
    /// Group 0 of `cs_irradiance`: the uniforms.
    pub compute_bgl0: wgpu::BindGroupLayout,
    /// Group 1 of `cs_irradiance`: the normals in and the irradiance out.
    pub compute_bgl1: wgpu::BindGroupLayout,
    surface_layout: wgpu::PipelineLayout,
    background_layout: wgpu::PipelineLayout,
    /// `cs_irradiance`: E(n) for a buffer of normals (the tests' check of
    /// the quadratic form).
    pub compute: wgpu::ComputePipeline,
    surfaces: Mutex<HashMap<(wgpu::TextureFormat, u32, Shading), wgpu::RenderPipeline>>,
    backgrounds: Mutex<HashMap<(wgpu::TextureFormat, u32), wgpu::RenderPipeline>>,
}

fn uniform_entry(visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: 0,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: wgpu::BufferSize::new(
                std::mem::size_of::<crate::uniforms::Uniforms>() as u64,
            ),
        },
        count: None,
    }
}

fn storage_entry(binding: u32, read_only: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// Runs `f` inside a validation error scope and turns a captured error into
/// a [`RenderError::Gpu`].
pub(crate) fn checked<T>(
    device: &wgpu::Device,
    what: &str,
    f: impl FnOnce() -> T,
) -> Result<T, RenderError> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let out = f();
    match pollster::block_on(scope.pop()) {
        None => Ok(out),
        Some(e) => Err(RenderError::Gpu(format!("{what}: {e}"))),
    }
}

impl Pipelines {
    /// Compiles `sh9.wgsl` and builds the layouts and the compute pipeline.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation error.
    pub fn new(device: &wgpu::Device) -> Result<Pipelines, RenderError> {
        checked(device, "building the sh9.wgsl pipelines", || {
            Self::build(device)
        })
    }

    fn build(device: &wgpu::Device) -> Pipelines {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("sh9.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SHADER_SOURCE.into()),
        });
        let surface_bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("surface"),
            entries: &[
                uniform_entry(wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT),
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let background_bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("background"),
            entries: &[
                uniform_entry(wgpu::ShaderStages::FRAGMENT),
                wgpu::BindGroupLayoutEntry {
                    binding: 3,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        let compute_bgl0 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("compute uniforms"),
            entries: &[uniform_entry(wgpu::ShaderStages::COMPUTE)],
        });
        let compute_bgl1 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("compute buffers"),
            entries: &[storage_entry(0, true), storage_entry(1, false)],
        });
        let layout = |label: &str, bgls: &[Option<&wgpu::BindGroupLayout>]| {
            device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(label),
                bind_group_layouts: bgls,
                immediate_size: 0,
            })
        };
        let surface_layout = layout("surface", &[Some(&surface_bgl)]);
        let background_layout = layout("background", &[Some(&background_bgl)]);
        let compute_layout = layout("compute", &[Some(&compute_bgl0), Some(&compute_bgl1)]);
        let compute = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("cs_irradiance"),
            layout: Some(&compute_layout),
            module: &module,
            entry_point: Some("cs_irradiance"),
            compilation_options: Default::default(),
            cache: None,
        });
        Pipelines {
            module,
            surface_bgl,
            background_bgl,
            compute_bgl0,
            compute_bgl1,
            surface_layout,
            background_layout,
            compute,
            surfaces: Mutex::new(HashMap::new()),
            backgrounds: Mutex::new(HashMap::new()),
        }
    }

    fn targets(format: wgpu::TextureFormat) -> [Option<wgpu::ColorTargetState>; 1] {
        [Some(wgpu::ColorTargetState {
            format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })]
    }

    /// The surface pipeline for a target format and sample count.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu refuses the pipeline, or the cache's
    /// lock was poisoned by a panic in another thread.
    pub fn surface(
        &self,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        samples: u32,
        shading: Shading,
    ) -> Result<wgpu::RenderPipeline, RenderError> {
        let mut cache = self
            .surfaces
            .lock()
            .map_err(|_| RenderError::Gpu("pipeline cache poisoned".into()))?;
        if let Some(p) = cache.get(&(format, samples, shading)) {
            return Ok(p.clone());
        }
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];
        let fs = match shading {
            Shading::Irradiance => "fs_main",
            Shading::AlbedoOnly => "fs_albedo",
        };
        let p = checked(device, "creating the surface pipeline", || {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(fs),
                layout: Some(&self.surface_layout),
                vertex: wgpu::VertexState {
                    module: &self.module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: std::mem::size_of::<Vertex>() as u64,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &attributes,
                    })],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: wgpu::FrontFace::Ccw,
                    // Both sides are drawn; the shader flips the normal of
                    // back faces.
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: &self.module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &Self::targets(format),
                }),
                multiview_mask: None,
                cache: None,
            })
        })?;
        cache.insert((format, samples, shading), p.clone());
        Ok(p)
    }

    /// The background pipeline for a target format and sample count.
    ///
    /// # Errors
    /// As [`Pipelines::surface`].
    pub fn background(
        &self,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Result<wgpu::RenderPipeline, RenderError> {
        let mut cache = self
            .backgrounds
            .lock()
            .map_err(|_| RenderError::Gpu("pipeline cache poisoned".into()))?;
        if let Some(p) = cache.get(&(format, samples)) {
            return Ok(p.clone());
        }
        let p = checked(device, "creating the background pipeline", || {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("background"),
                layout: Some(&self.background_layout),
                vertex: wgpu::VertexState {
                    module: &self.module,
                    entry_point: Some("vs_background"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(false),
                    depth_compare: Some(wgpu::CompareFunction::Always),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: &self.module,
                    entry_point: Some("fs_background"),
                    compilation_options: Default::default(),
                    targets: &Self::targets(format),
                }),
                multiview_mask: None,
                cache: None,
            })
        })?;
        cache.insert((format, samples), p.clone());
        Ok(p)
    }
}
