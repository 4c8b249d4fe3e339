//! Environment maps as GPU textures: a latlong as a 2D texture, a cube as a
//! 6-layer texture (layers `+X -X +Y -Y +Z -Z`, each face in the OpenGL
//! cube-map orientation, the core's `CubeFace` convention), in `rgba16float`
//! or `rgba32float`.

use crate::error::RenderError;
use crate::gpu::Gpu;
use sh9::layout::{EnvLayout, Layout};
use sh9::ImageView;

/// Texel format of an environment texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum EnvFormat {
    /// Half floats: half the memory; radiance rounded to 11 significant bits.
    Rgba16Float,
    /// Full f32: the radiance exactly as decoded.
    #[default]
    Rgba32Float,
}

impl EnvFormat {
    /// The wgpu texture format (`rgba16float` or `rgba32float`).
    pub fn wgpu(self) -> wgpu::TextureFormat {
        match self {
            EnvFormat::Rgba16Float => wgpu::TextureFormat::Rgba16Float,
            EnvFormat::Rgba32Float => wgpu::TextureFormat::Rgba32Float,
        }
    }

    fn texel_bytes(self) -> u32 {
        match self {
            EnvFormat::Rgba16Float => 8,
            EnvFormat::Rgba32Float => 16,
        }
    }

    /// RGB f32 -> the texture's RGBA bytes (alpha 1).
    fn encode(self, rgb: &[f32]) -> Vec<u8> {
        match self {
            EnvFormat::Rgba32Float => {
                let v: Vec<f32> = rgb
                    .chunks_exact(3)
                    .flat_map(|p| [p[0], p[1], p[2], 1.0])
                    .collect();
                bytemuck::cast_slice(&v).to_vec()
            }
            EnvFormat::Rgba16Float => {
                let v: Vec<u16> = rgb
                    .chunks_exact(3)
                    .flat_map(|p| [p[0], p[1], p[2], 1.0])
                    .map(|x| half::f16::from_f32(x).to_bits())
                    .collect();
                bytemuck::cast_slice(&v).to_vec()
            }
        }
    }
}

/// Shape of an environment texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvShape {
    /// `width x height` (2:1), the core's latlong convention.
    LatLong {
        /// Width in texels.
        width: u32,
        /// Height in texels.
        height: u32,
    },
    /// Six faces of `face x face`.
    Cube {
        /// Face edge in texels.
        face: u32,
    },
}

impl EnvShape {
    /// Texels the projection visits.
    pub fn texel_count(self) -> u64 {
        match self {
            EnvShape::LatLong { width, height } => width as u64 * height as u64,
            EnvShape::Cube { face } => 6 * face as u64 * face as u64,
        }
    }

    fn extent(self) -> wgpu::Extent3d {
        let (width, height, depth_or_array_layers) = match self {
            EnvShape::LatLong { width, height } => (width, height, 1),
            EnvShape::Cube { face } => (face, face, 6),
        };
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers,
        }
    }
}

/// An environment map on the GPU, ready for the projector.
#[derive(Debug)]
pub struct GpuEnvMap {
    /// A 2D texture (latlong) or a 6-layer 2D array (cube, faces in the
    /// order `px nx py ny pz nz`).
    pub texture: wgpu::Texture,
    /// Its shape.
    pub shape: EnvShape,
    /// Its texel format.
    pub format: EnvFormat,
}

impl GpuEnvMap {
    /// An empty texture of `shape`, also writable from a compute shader
    /// (storage) or a render pass, for environments made on the GPU.
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when the shape is empty or larger than the
    /// adapter's largest 2D texture.
    pub fn new(gpu: &Gpu, shape: EnvShape, format: EnvFormat) -> Result<GpuEnvMap, RenderError> {
        let e = shape.extent();
        let max = gpu.device.limits().max_texture_dimension_2d;
        if e.width == 0 || e.height == 0 || e.width > max || e.height > max {
            return Err(RenderError::Invalid(format!(
                "environment {}x{} does not fit this adapter's textures (1..={max})",
                e.width, e.height
            )));
        }
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("sh9 environment"),
            size: e,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: format.wgpu(),
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::STORAGE_BINDING,
            view_formats: &[],
        });
        Ok(GpuEnvMap {
            texture,
            shape,
            format,
        })
    }

    /// Uploads `img`, laid out as `layout`: a latlong as it is, a cube map
    /// (faces, vertical or horizontal cross) face by face. Other layouts
    /// (angular, mirror ball) are refused with [`RenderError::Invalid`].
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when `img` is not the size of `layout`, the
    /// layout is neither latlong nor cube, or the texture does not fit the
    /// adapter (see [`GpuEnvMap::new`]).
    pub fn upload(
        gpu: &Gpu,
        img: &ImageView,
        layout: &EnvLayout,
        format: EnvFormat,
    ) -> Result<GpuEnvMap, RenderError> {
        if img.width != layout.width() || img.height != layout.height() {
            return Err(RenderError::Invalid(format!(
                "image is {}x{} but the layout is {}x{}",
                img.width,
                img.height,
                layout.width(),
                layout.height()
            )));
        }
        let (shape, layers) = match layout {
            EnvLayout::LatLong(_) => {
                let shape = EnvShape::LatLong {
                    width: img.width as u32,
                    height: img.height as u32,
                };
                (shape, vec![img.data.to_vec()])
            }
            EnvLayout::Cube(c) => {
                let f = c.face_size();
                let faces = sh9::gpu_tables::cube_faces(img, layout, f);
                (EnvShape::Cube { face: f as u32 }, faces.to_vec())
            }
            other => {
                return Err(RenderError::Invalid(format!(
                "the GPU projector takes latlong and cube maps, not {} (use the CPU projection)",
                other.kind().name()
            )))
            }
        };
        let env = GpuEnvMap::new(gpu, shape, format)?;
        let e = shape.extent();
        for (layer, rgb) in layers.iter().enumerate() {
            gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &env.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d {
                        x: 0,
                        y: 0,
                        z: layer as u32,
                    },
                    aspect: wgpu::TextureAspect::All,
                },
                &format.encode(rgb),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(format.texel_bytes() * e.width),
                    rows_per_image: Some(e.height),
                },
                wgpu::Extent3d {
                    width: e.width,
                    height: e.height,
                    depth_or_array_layers: 1,
                },
            );
        }
        gpu.take_errors()?;
        Ok(env)
    }

    /// A view of every layer as a 2D array (what the projector binds).
    pub fn array_view(&self) -> wgpu::TextureView {
        self.texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("sh9 environment view"),
            dimension: Some(match self.shape {
                EnvShape::LatLong { .. } => wgpu::TextureViewDimension::D2,
                EnvShape::Cube { .. } => wgpu::TextureViewDimension::D2Array,
            }),
            ..Default::default()
        })
    }
}
