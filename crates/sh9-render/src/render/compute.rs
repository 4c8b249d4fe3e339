//! The shader's `irradiance()` evaluated at given normals through the
//! `cs_irradiance` compute entry point (tests compare it with the CPU).

use super::readback::map_read;
use super::Renderer;
use crate::error::RenderError;
use crate::math;
use crate::uniforms::Uniforms;
use wgpu::util::DeviceExt;

/// The storage buffers of one evaluation: normals in, irradiance out, and
/// the mappable copy of the output.
struct Buffers {
    input: wgpu::Buffer,
    output: wgpu::Buffer,
    readback: wgpu::Buffer,
    size: u64,
}

fn buffers(device: &wgpu::Device, normals: &[[f32; 3]]) -> Buffers {
    let input: Vec<[f32; 4]> = normals.iter().map(|n| [n[0], n[1], n[2], 0.0]).collect();
    let inbuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("normals"),
        contents: bytemuck::cast_slice(&input),
        usage: wgpu::BufferUsages::STORAGE,
    });
    // One vec4<f32> (16 bytes) per normal, as the WGSL storage arrays are.
    let size = (normals.len() * 16) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("irradiance"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("irradiance readback"),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    Buffers {
        input: inbuf,
        output,
        readback,
        size,
    }
}

impl Renderer {
    /// Evaluates the shader's `irradiance()` (the WGSL quadratic form) at
    /// each normal on the GPU, through the `cs_irradiance` entry point.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error, or the readback fails.
    pub fn irradiance_at(
        &self,
        matrices: &[sh9::Mat4; 3],
        normals: &[[f32; 3]],
    ) -> Result<Vec<[f32; 3]>, RenderError> {
        if normals.is_empty() {
            return Ok(Vec::new());
        }
        let device = &self.gpu.device;
        let u = Uniforms::new(
            &math::IDENTITY4,
            &math::IDENTITY4,
            matrices,
            [1.0; 4],
            1.0,
            0,
            0,
        );
        let ubuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("irradiance uniforms"),
            contents: bytemuck::bytes_of(&u),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let b = buffers(device, normals);
        let g0 = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &self.pipes.compute_bgl0,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: ubuf.as_entire_binding(),
            }],
        });
        let g1 = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &self.pipes.compute_bgl1,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: b.input.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: b.output.as_entire_binding(),
                },
            ],
        });
        let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("irradiance"),
        });
        {
            let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("cs_irradiance"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.pipes.compute);
            pass.set_bind_group(0, &g0, &[]);
            pass.set_bind_group(1, &g1, &[]);
            // @workgroup_size(64) in sh9.wgsl.
            pass.dispatch_workgroups((normals.len() as u32).div_ceil(64), 1, 1);
        }
        enc.copy_buffer_to_buffer(&b.output, 0, &b.readback, 0, b.size);
        self.gpu.queue.submit([enc.finish()]);
        let bytes = map_read(&self.gpu, &b.readback)?;
        let v: &[[f32; 4]] = bytemuck::cast_slice(&bytes);
        Ok(v.iter().map(|e| [e[0], e[1], e[2]]).collect())
    }
}
