//! Rotating coefficients that are already on the GPU (`rotate` in
//! `project.wgsl`): the lighting turned by `R` with no readback, for a
//! scene (or the browser viewer) whose environment turns while its
//! coefficients stay where the projector left them.

use super::plan::{read_output, GpuProjection, OUTPUT_SIZE};
use super::GpuProjector;
use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::pipeline::checked;

/// Bytes of the shader's `Rotation` uniform: 27 `vec4<f32>`.
const ROTATION_BYTES: u64 = 27 * 16;

/// One rotation pass: reads an output buffer of the projector (the
/// coefficients, [`super::OUTPUT_LAYOUT`]) and writes the rotated
/// coefficients and their RH2001 eq. 12 matrices into its own output, laid
/// out the same way.
pub struct CoeffRotation {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    uniform: wgpu::Buffer,
    output: wgpu::Buffer,
}

impl std::fmt::Debug for CoeffRotation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoeffRotation").finish_non_exhaustive()
    }
}

impl CoeffRotation {
    /// A pass that rotates the coefficients in `input` (a buffer of
    /// [`OUTPUT_SIZE`] bytes with `STORAGE` usage), initially by the identity.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu refuses the buffers or the bind group.
    pub fn new(
        gpu: &Gpu,
        projector: &GpuProjector,
        input: &wgpu::Buffer,
    ) -> Result<CoeffRotation, RenderError> {
        let device = &gpu.device;
        let r = checked(device, "setting up the coefficient rotation", || {
            let uniform = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("sh9 rotation"),
                size: ROTATION_BYTES,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let output = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("sh9 rotated coefficients"),
                size: OUTPUT_SIZE,
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::UNIFORM,
                mapped_at_creation: false,
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("sh9 rotation"),
                layout: &projector.rotate_bgl,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 9,
                        resource: uniform.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 10,
                        resource: input.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 8,
                        resource: output.as_entire_binding(),
                    },
                ],
            });
            CoeffRotation {
                pipeline: projector.rotate.clone(),
                bind_group,
                uniform,
                output,
            }
        })?;
        r.set(gpu, &sh9::rotation::from_yaw_pitch_roll(0.0, 0.0, 0.0));
        Ok(r)
    }

    /// The rotation the next [`CoeffRotation::encode`] applies (`r`
    /// orthogonal; the convention of [`sh9::rotation::rotate`]).
    pub fn set(&self, gpu: &Gpu, r: &sh9::frame::Mat3) {
        let u = sh9::gpu_tables::rotation_uniform(r);
        gpu.queue
            .write_buffer(&self.uniform, 0, bytemuck::cast_slice(&u));
    }

    /// Records the rotation into `encoder` (one compute pass).
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("sh9 rotation"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }

    /// The rotated result (storage, uniform or copy source).
    pub fn output(&self) -> &wgpu::Buffer {
        &self.output
    }

    /// Copies the rotated result to the CPU (waits for the GPU).
    ///
    /// # Errors
    /// As [`read_output`].
    pub fn read(&self, gpu: &Gpu) -> Result<GpuProjection, RenderError> {
        read_output(gpu, &self.output)
    }
}
