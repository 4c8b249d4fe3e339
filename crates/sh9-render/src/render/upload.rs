//! Uploading a [`Scene`]: vertex and index buffers per mesh, textures, and
//! one uniform buffer and bind group per draw.

use super::Renderer;
use crate::error::RenderError;
use crate::math;
use crate::mesh::{Bounds, Mesh, Scene};
use crate::texture::{self, GpuTexture};
use crate::uniforms::Uniforms;
use wgpu::util::DeviceExt;

/// One draw call of an uploaded scene.
pub(super) struct GpuDraw {
    pub(super) vertices: wgpu::Buffer,
    pub(super) indices: wgpu::Buffer,
    pub(super) index_count: u32,
    pub(super) uniforms: wgpu::Buffer,
    pub(super) bind_group: wgpu::BindGroup,
    pub(super) transform: math::Mat4,
    pub(super) base_color: [f32; 4],
}

/// A scene uploaded to the GPU.
pub struct GpuScene {
    pub(super) draws: Vec<GpuDraw>,
    _textures: Vec<GpuTexture>,
    /// Axis-aligned bounds of every vertex, world units (for framing).
    pub bounds: Bounds,
    /// Triangles drawn per frame.
    pub triangles: usize,
}

/// The vertex and index buffers of one mesh; `None` for a mesh without
/// triangles (its draws are skipped).
fn mesh_buffers(device: &wgpu::Device, i: usize, m: &Mesh) -> Option<(wgpu::Buffer, wgpu::Buffer)> {
    if m.indices.is_empty() {
        return None;
    }
    let v = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(&format!("mesh {i} vertices")),
        contents: bytemuck::cast_slice(&m.vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let ix = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(&format!("mesh {i} indices")),
        contents: bytemuck::cast_slice(&m.indices),
        usage: wgpu::BufferUsages::INDEX,
    });
    Some((v, ix))
}

impl Renderer {
    /// 8x anisotropic filtering where the adapter offers it, except on
    /// software rasterisers: Mesa lavapipe's anisotropic path blurs
    /// magnified textures along triangle edges (seen on a 2x2 checker), so
    /// CPU adapters sample plain trilinear.
    fn anisotropy(&self) -> u16 {
        let info = self.gpu.adapter.get_info();
        let flags = self.gpu.adapter.get_downlevel_capabilities().flags;
        if flags.contains(wgpu::DownlevelFlags::ANISOTROPIC_FILTERING)
            && info.device_type != wgpu::DeviceType::Cpu
        {
            8
        } else {
            1
        }
    }

    /// Uploads geometry and textures.
    ///
    /// # Errors
    /// The scene's own validation error (indices out of range, a missing
    /// material or texture); [`RenderError::EmptyScene`] for a scene
    /// without vertices.
    pub fn upload(&self, scene: &Scene) -> Result<GpuScene, RenderError> {
        scene.validate("scene")?;
        let bounds = scene
            .bounds()
            .ok_or_else(|| RenderError::EmptyScene("no vertices".into()))?;
        let device = &self.gpu.device;
        let aniso = self.anisotropy();
        let textures: Vec<GpuTexture> = scene
            .textures
            .iter()
            .map(|t| texture::upload(device, &self.gpu.queue, t, aniso))
            .collect();
        let buffers: Vec<_> = (scene.meshes.iter().enumerate())
            .map(|(i, m)| mesh_buffers(device, i, m))
            .collect();
        let mut draws = Vec::new();
        for d in &scene.draws {
            let mesh = &scene.meshes[d.mesh];
            let Some((v, ix)) = &buffers[d.mesh] else {
                continue;
            };
            let mat = &scene.materials[mesh.material];
            let tex = mat.texture.map(|t| &textures[t]).unwrap_or(&self.white);
            let (uniforms, bind_group) = self.draw_bindings(tex);
            draws.push(GpuDraw {
                vertices: v.clone(),
                indices: ix.clone(),
                index_count: mesh.indices.len() as u32,
                uniforms,
                bind_group,
                transform: d.transform,
                base_color: mat.base_color,
            });
        }
        self.gpu.take_errors()?;
        Ok(GpuScene {
            draws,
            _textures: textures,
            bounds,
            triangles: scene.triangle_count(),
        })
    }

    /// A draw's uniform buffer and its bind group with texture `tex`.
    fn draw_bindings(&self, tex: &GpuTexture) -> (wgpu::Buffer, wgpu::BindGroup) {
        let device = &self.gpu.device;
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("draw uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("draw"),
            layout: &self.pipes.surface_bgl,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&tex.view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&tex.sampler),
                },
            ],
        });
        (uniforms, bind_group)
    }
}
