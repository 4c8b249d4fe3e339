//! One projection of one environment texture: the tables, the partial-sum
//! buffers and the dispatches, made once and recorded into any command
//! encoder as often as the environment changes.

use super::envmap::{EnvShape, GpuEnvMap};
use super::{tables, GpuProjector, ITEMS_PER_GROUP};
use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::pipeline::checked;
use wgpu::util::DeviceExt;

/// Byte layout of [`ProjectionPlan::output`] (the WGSL `ShOut`): nine
/// `vec4<f32>` coefficients (R, G, B, 0) in storage order at 0, the
/// solid-angle sum at 144, the three RH2001 eq. 12 matrices (R, G, B;
/// `mat4x4<f32>`, symmetric) at 160..352.
pub const OUTPUT_LAYOUT: &str =
    "coeffs: 9 x vec4<f32> (rgb, 0) @0; solid_angle: f32 @144; irradiance: 3 x mat4x4<f32> (R, G, B) @160";
/// Offset of the matrices in the output buffer.
pub const OUTPUT_MATRICES_OFFSET: u64 = 160;
/// Size of the output buffer.
pub const OUTPUT_SIZE: u64 = 352;

/// Floats per partial sum (27 coefficients + the solid angle).
const NV: u64 = 28;

/// Largest workgroup count along one dimension in core WebGPU.
const MAX_GROUPS_X: u32 = 65535;

/// What the GPU computed, read back.
#[derive(Clone, Copy, Debug)]
pub struct GpuProjection {
    /// Raw `L_lm` (RH2001 eq. 10), as `sh9::project` gives them.
    pub coeffs: sh9::ShCoeffs,
    /// Sum of the texel solid angles (4 pi).
    pub solid_angle_sum: f64,
    /// The matrices the shader built (RH2001 eq. 12), row-major.
    pub matrices: [sh9::Mat4; 3],
}

struct Pass {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    groups: (u32, u32),
}

/// The dispatches that project one [`GpuEnvMap`].
pub struct ProjectionPlan {
    passes: Vec<Pass>,
    output: wgpu::Buffer,
}

impl std::fmt::Debug for ProjectionPlan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ProjectionPlan")
            .field("passes", &self.passes.len())
            .finish_non_exhaustive()
    }
}

/// A 2D grid of `n` workgroups (x at most 65535) and its x extent.
fn grid(n: u32) -> (u32, u32) {
    let x = n.clamp(1, MAX_GROUPS_X);
    (x, n.div_ceil(x))
}

impl ProjectionPlan {
    /// The buffers, bind groups and dispatch sizes that project `env` with
    /// `projector` (weights from the core's exact texel integrals).
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when `env` has more than `2^32 - 1` texels;
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error.
    pub fn new(
        gpu: &Gpu,
        projector: &GpuProjector,
        env: &GpuEnvMap,
    ) -> Result<ProjectionPlan, RenderError> {
        let device = &gpu.device;
        let count = u32::try_from(env.shape.texel_count())
            .map_err(|_| RenderError::Invalid("environment too large to project".into()))?;
        checked(device, "setting up the GPU projection", || {
            let storage = |label, data: &[f32]| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(data),
                    usage: wgpu::BufferUsages::STORAGE,
                })
            };
            let partials = |n: u32| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("projection partials"),
                    size: n.max(1) as u64 * NV * 4,
                    usage: wgpu::BufferUsages::STORAGE,
                    mapped_at_creation: false,
                })
            };
            let params = |count: u32, w: u32, h: u32, gx: u32| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("projection params"),
                    contents: bytemuck::cast_slice(&[count, w, h, gx]),
                    usage: wgpu::BufferUsages::UNIFORM,
                })
            };
            let bind = |layout: &wgpu::BindGroupLayout, res: &[(u32, wgpu::BindingResource)]| {
                let entries: Vec<wgpu::BindGroupEntry> = res
                    .iter()
                    .map(|(b, r)| wgpu::BindGroupEntry {
                        binding: *b,
                        resource: r.clone(),
                    })
                    .collect();
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("projection"),
                    layout,
                    entries: &entries,
                })
            };
            let view = env.array_view();
            let mut groups = count.div_ceil(ITEMS_PER_GROUP);
            let mut out = partials(groups);
            let (gx, gy) = grid(groups);
            let first = match env.shape {
                EnvShape::LatLong { width, height } => {
                    let ll = sh9::layout::LatLong::new(width as usize, height as usize);
                    let rows = storage("latlong rows", &tables::latlong_rows(&ll));
                    let cols = storage("latlong cols", &tables::latlong_cols(&ll));
                    let p = params(count, width, height, gx);
                    Pass {
                        pipeline: projector.latlong.clone(),
                        bind_group: bind(
                            &projector.latlong_bgl,
                            &[
                                (0, p.as_entire_binding()),
                                (1, wgpu::BindingResource::TextureView(&view)),
                                (3, rows.as_entire_binding()),
                                (4, cols.as_entire_binding()),
                                (7, out.as_entire_binding()),
                            ],
                        ),
                        groups: (gx, gy),
                    }
                }
                EnvShape::Cube { face } => {
                    let omega = storage("cube omega", &tables::cube_omega(face as usize));
                    let p = params(count, face, face, gx);
                    Pass {
                        pipeline: projector.cube.clone(),
                        bind_group: bind(
                            &projector.cube_bgl,
                            &[
                                (0, p.as_entire_binding()),
                                (2, wgpu::BindingResource::TextureView(&view)),
                                (5, omega.as_entire_binding()),
                                (7, out.as_entire_binding()),
                            ],
                        ),
                        groups: (gx, gy),
                    }
                }
            };
            let mut passes = vec![first];
            while groups > 1 {
                let n = groups;
                groups = n.div_ceil(ITEMS_PER_GROUP);
                let next = partials(groups);
                let (gx, gy) = grid(groups);
                let p = params(n, 0, 0, gx);
                passes.push(Pass {
                    pipeline: projector.reduce.clone(),
                    bind_group: bind(
                        &projector.reduce_bgl,
                        &[
                            (0, p.as_entire_binding()),
                            (6, out.as_entire_binding()),
                            (7, next.as_entire_binding()),
                        ],
                    ),
                    groups: (gx, gy),
                });
                out = next;
            }
            let output = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("sh9 coefficients"),
                size: OUTPUT_SIZE,
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::UNIFORM,
                mapped_at_creation: false,
            });
            passes.push(Pass {
                pipeline: projector.finish.clone(),
                bind_group: bind(
                    &projector.finish_bgl,
                    &[
                        (6, out.as_entire_binding()),
                        (8, output.as_entire_binding()),
                    ],
                ),
                groups: (1, 1),
            });
            ProjectionPlan { passes, output }
        })
    }

    /// Records the projection into `encoder` (one compute pass).
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        self.encode_timed(encoder, None);
    }

    /// [`ProjectionPlan::encode`] with the pass's start and end timestamps
    /// written to `timestamps` (device with `Features::TIMESTAMP_QUERY`).
    pub fn encode_timed(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("sh9 projection"),
            timestamp_writes: timestamps,
        });
        for p in &self.passes {
            pass.set_pipeline(&p.pipeline);
            pass.set_bind_group(0, &p.bind_group, &[]);
            pass.dispatch_workgroups(p.groups.0, p.groups.1, 1);
        }
    }

    /// The result buffer ([`OUTPUT_LAYOUT`]); usable as storage, uniform or
    /// copy source.
    pub fn output(&self) -> &wgpu::Buffer {
        &self.output
    }

    /// Submits the projection alone and waits for it.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error or the wait fails.
    pub fn run(&self, gpu: &Gpu) -> Result<(), RenderError> {
        let mut enc = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("sh9 projection"),
            });
        self.encode(&mut enc);
        gpu.queue.submit([enc.finish()]);
        gpu.wait()?;
        gpu.take_errors()
    }

    /// Copies the result to the CPU (waits for the GPU).
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error, or mapping the readback buffer fails.
    pub fn read(&self, gpu: &Gpu) -> Result<GpuProjection, RenderError> {
        read_output(gpu, &self.output)
    }
}

/// Copies an output buffer ([`OUTPUT_LAYOUT`]) to the CPU (waits for the GPU).
///
/// # Errors
/// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory
/// error, or mapping the readback buffer fails.
pub fn read_output(gpu: &Gpu, output: &wgpu::Buffer) -> Result<GpuProjection, RenderError> {
    {
        let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sh9 coefficients readback"),
            size: OUTPUT_SIZE,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut enc = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("sh9 coefficients readback"),
            });
        enc.copy_buffer_to_buffer(output, 0, &staging, 0, OUTPUT_SIZE);
        gpu.queue.submit([enc.finish()]);
        let bytes = crate::render::readback::map_read(gpu, &staging)?;
        Ok(decode_output(bytemuck::cast_slice(&bytes)))
    }
}

/// The output buffer's floats as a [`GpuProjection`].
pub fn decode_output(f: &[f32]) -> GpuProjection {
    let mut coeffs = sh9::ShCoeffs::zero();
    for (k, row) in coeffs.c.iter_mut().enumerate() {
        for (ch, v) in row.iter_mut().enumerate() {
            *v = f[4 * k + ch] as f64;
        }
    }
    let m = |ch: usize| -> sh9::Mat4 {
        let base = (OUTPUT_MATRICES_OFFSET / 4) as usize + 16 * ch;
        // Column-major in WGSL; the matrices are symmetric, but read them
        // as columns anyway so a non-symmetric bug would show.
        std::array::from_fn(|r| std::array::from_fn(|c| f[base + 4 * c + r] as f64))
    };
    GpuProjection {
        coeffs,
        solid_angle_sum: f[36] as f64,
        matrices: [m(0), m(1), m(2)],
    }
}
