//! Dynamic lighting with no readback: per frame, a compute pass makes the
//! environment (the source latlong rotated about the vertical axis, a sun
//! disc composited; `src/shaders/env_dynamic.wgsl`), the projector
//! ([`crate::project`]) turns it into nine coefficients and the RH2001
//! eq. 12 matrices in a GPU buffer, and the shading reads them — all
//! recorded into one command encoder, one submission per frame.

use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::pipeline::checked;
use crate::project::{EnvFormat, EnvShape, GpuEnvMap, GpuProjector, ProjectionPlan};
use wgpu::util::DeviceExt;

/// The environment shader.
pub const ENV_SHADER: &str = include_str!("../shaders/env_dynamic.wgsl");

/// A sun disc added to the sky.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sun {
    /// Direction of the disc's centre (probe frame; normalised here).
    pub dir: [f64; 3],
    /// Angular radius in radians.
    pub radius: f64,
    /// Radiance added inside the disc (linear RGB).
    pub radiance: [f32; 3],
}

impl Sun {
    /// Adds the disc to a latlong RGB image (`w x h`, row 0 at the top) on
    /// the CPU, with the test `env_dynamic.wgsl` applies on the GPU: a texel
    /// gains `radiance` when its centre direction (the core's latlong
    /// convention) is within `radius` of `dir`. The animated render draws
    /// its background from this, so the sun that lights the mesh is the one
    /// seen behind it (texels on the rim may differ by the f32 rounding of
    /// the GPU's test).
    pub fn composite(&self, data: &mut [f32], w: usize, h: usize) {
        use sh9::Layout;
        let ll = sh9::layout::LatLong::new(w, h);
        let n = (self.dir[0].powi(2) + self.dir[1].powi(2) + self.dir[2].powi(2)).sqrt();
        let c = self.dir.map(|v| v / n);
        let cos_r = self.radius.cos();
        for y in 0..h {
            for x in 0..w {
                let Some(d) = ll.texel_direction(x, y) else {
                    continue;
                };
                if d[0] * c[0] + d[1] * c[1] + d[2] * c[2] >= cos_r {
                    let k = 3 * (w * y + x);
                    for ch in 0..3 {
                        data[k + ch] += self.radiance[ch];
                    }
                }
            }
        }
    }
}

/// One frame's environment: the source rotated by `yaw` radians about +y
/// (a feature at `v` moves to `R_y(yaw) v`, as `sh9::rotation` and
/// `sh9 render --rotate-env` turn it), plus an optional sun.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvFrame {
    /// Rotation about +y in radians (positive turns +z towards +x).
    pub yaw: f64,
    /// A sun disc added to the rotated map, or none.
    pub sun: Option<Sun>,
}

impl EnvFrame {
    /// The rotation of this frame, row-major (for `sh9::rotation::rotate`
    /// and the background lookup).
    pub fn rotation(&self) -> sh9::frame::Mat3 {
        sh9::rotation::rot_y(self.yaw)
    }

    /// The shader's parameters for a map `w x h`.
    fn params(&self, w: u32, h: u32) -> [u32; 12] {
        // Shift of yaw * W / (2 pi) texels, reduced to [0, W) in f64.
        let shift = (self.yaw / (2.0 * std::f64::consts::PI) * w as f64).rem_euclid(w as f64);
        let mut whole = shift.floor();
        let mut frac = (shift - whole) as f32;
        if frac >= 1.0 {
            whole += 1.0;
            frac = 0.0;
        }
        let (sun, rad) = match self.sun {
            Some(s) => {
                let n = (s.dir[0].powi(2) + s.dir[1].powi(2) + s.dir[2].powi(2)).sqrt();
                let d = s.dir.map(|v| (v / n) as f32);
                ([d[0], d[1], d[2], s.radius.cos() as f32], s.radiance)
            }
            // cos > 1: no texel is inside.
            None => ([0.0, 1.0, 0.0, 2.0], [0.0; 3]),
        };
        [
            (whole as u32) % w,
            frac.to_bits(),
            w,
            h,
            sun[0].to_bits(),
            sun[1].to_bits(),
            sun[2].to_bits(),
            sun[3].to_bits(),
            rad[0].to_bits(),
            rad[1].to_bits(),
            rad[2].to_bits(),
            0,
        ]
    }
}

/// The per-frame environment and its projection, set up once for a source
/// latlong.
#[derive(Debug)]
pub struct DynamicLighting {
    source: GpuEnvMap,
    frame_env: GpuEnvMap,
    pipeline: wgpu::ComputePipeline,
    params: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    plan: ProjectionPlan,
}

impl DynamicLighting {
    /// Uploads `img` (a latlong, `w x h`, f32 RGB) as the source.
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when `img` is not a latlong size;
    /// [`RenderError::Gpu`] when wgpu refuses a texture, buffer or pipeline
    /// (too large for the adapter, out of memory).
    pub fn new(
        gpu: &Gpu,
        projector: &GpuProjector,
        img: &sh9::ImageView,
    ) -> Result<DynamicLighting, RenderError> {
        let layout =
            sh9::EnvLayout::new(sh9::LayoutKind::LatLong, img.width, img.height).map_err(|e| {
                RenderError::Invalid(format!("dynamic lighting needs a latlong map: {e}"))
            })?;
        let source = GpuEnvMap::upload(gpu, img, &layout, EnvFormat::Rgba32Float)?;
        let shape = EnvShape::LatLong {
            width: img.width as u32,
            height: img.height as u32,
        };
        let frame_env = GpuEnvMap::new(gpu, shape, EnvFormat::Rgba32Float)?;
        let plan = ProjectionPlan::new(gpu, projector, &frame_env)?;
        let device = &gpu.device;
        let (pipeline, params, bind_group) =
            checked(device, "building the dynamic environment", || {
                let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("env_dynamic.wgsl"),
                    source: wgpu::ShaderSource::Wgsl(ENV_SHADER.into()),
                });
                let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("env_dynamic"),
                    entries: &[
                        wgpu::BindGroupLayoutEntry {
                            binding: 0,
                            visibility: wgpu::ShaderStages::COMPUTE,
                            ty: wgpu::BindingType::Buffer {
                                ty: wgpu::BufferBindingType::Uniform,
                                has_dynamic_offset: false,
                                min_binding_size: None,
                            },
                            count: None,
                        },
                        wgpu::BindGroupLayoutEntry {
                            binding: 1,
                            visibility: wgpu::ShaderStages::COMPUTE,
                            ty: wgpu::BindingType::Texture {
                                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                                view_dimension: wgpu::TextureViewDimension::D2,
                                multisampled: false,
                            },
                            count: None,
                        },
                        wgpu::BindGroupLayoutEntry {
                            binding: 2,
                            visibility: wgpu::ShaderStages::COMPUTE,
                            ty: wgpu::BindingType::StorageTexture {
                                access: wgpu::StorageTextureAccess::WriteOnly,
                                format: wgpu::TextureFormat::Rgba32Float,
                                view_dimension: wgpu::TextureViewDimension::D2,
                            },
                            count: None,
                        },
                    ],
                });
                let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("env_dynamic"),
                    bind_group_layouts: &[Some(&bgl)],
                    immediate_size: 0,
                });
                let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some("make_env"),
                    layout: Some(&pl),
                    module: &module,
                    entry_point: Some("make_env"),
                    compilation_options: Default::default(),
                    cache: None,
                });
                let params = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("env_dynamic params"),
                    contents: bytemuck::cast_slice(&EnvFrame::default().params(1, 1)),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                });
                let (sv, dv) = (source.array_view(), frame_env.array_view());
                let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("env_dynamic"),
                    layout: &bgl,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: params.as_entire_binding(),
                        },
                        wgpu::BindGroupEntry {
                            binding: 1,
                            resource: wgpu::BindingResource::TextureView(&sv),
                        },
                        wgpu::BindGroupEntry {
                            binding: 2,
                            resource: wgpu::BindingResource::TextureView(&dv),
                        },
                    ],
                });
                (pipeline, params, bind_group)
            })?;
        Ok(DynamicLighting {
            source,
            frame_env,
            pipeline,
            params,
            bind_group,
            plan,
        })
    }

    /// Records frame `f`: the environment pass, then the projection. The
    /// parameters are written to the queue now, so record one frame per
    /// submission.
    pub fn encode(&self, gpu: &Gpu, encoder: &mut wgpu::CommandEncoder, f: &EnvFrame) {
        let (w, h) = match self.source.shape {
            EnvShape::LatLong { width, height } => (width, height),
            EnvShape::Cube { face } => (face, face),
        };
        gpu.queue
            .write_buffer(&self.params, 0, bytemuck::cast_slice(&f.params(w, h)));
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("sh9 dynamic environment"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.dispatch_workgroups(w.div_ceil(8), h.div_ceil(8), 1);
        }
        self.plan.encode(encoder);
    }

    /// Records the copy of the projected matrices (RH2001 eq. 12, R G B)
    /// into a draw's uniform buffer, where the shader's `irr_r/g/b` are.
    pub fn copy_matrices(&self, encoder: &mut wgpu::CommandEncoder, uniforms: &wgpu::Buffer) {
        encoder.copy_buffer_to_buffer(
            self.plan.output(),
            crate::project::plan::OUTPUT_MATRICES_OFFSET,
            uniforms,
            crate::uniforms::IRRADIANCE_OFFSET,
            3 * 64,
        );
    }

    /// The frame's environment texture (latlong, rgba32float).
    pub fn frame_env(&self) -> &GpuEnvMap {
        &self.frame_env
    }

    /// The projection of the frame's environment: its output buffer holds
    /// the coefficients and matrices ([`crate::project::OUTPUT_LAYOUT`]).
    pub fn plan(&self) -> &ProjectionPlan {
        &self.plan
    }

    /// Runs frame `f` alone and reads its coefficients back (for tests and
    /// tools; rendering reads the buffer on the GPU instead).
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports an error or the readback fails.
    pub fn project_frame(
        &self,
        gpu: &Gpu,
        f: &EnvFrame,
    ) -> Result<crate::project::GpuProjection, RenderError> {
        let mut enc = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("sh9 dynamic frame"),
            });
        self.encode(gpu, &mut enc, f);
        gpu.queue.submit([enc.finish()]);
        gpu.wait()?;
        gpu.take_errors()?;
        self.plan.read(gpu)
    }
}
