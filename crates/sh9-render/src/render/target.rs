//! The offscreen render target: colour (multisampled and resolved), depth,
//! the readback buffer, and the background texture with its bindings.

use super::{OutputKind, RenderSettings, Renderer, MAX_SIZE};
use crate::background::EnvMap;
use crate::camera::Camera;
use crate::error::RenderError;
use crate::pipeline::{self, DEPTH_FORMAT};
use crate::uniforms::Uniforms;

/// An offscreen render target with its readback buffer.
pub struct Target {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// What it renders into (8-bit sRGB or linear float).
    pub output: OutputKind,
    /// Samples per pixel actually used (the adapter may lower the request).
    pub samples: u32,
    pub(super) msaa: Option<wgpu::TextureView>,
    pub(super) resolve: wgpu::Texture,
    pub(super) resolve_view: wgpu::TextureView,
    pub(super) depth: wgpu::TextureView,
    pub(super) readback: wgpu::Buffer,
    pub(super) padded_row: u32,
    pub(super) background: BackgroundTarget,
    /// The background of the last frame drawn (for readback fix-ups).
    pub(super) transparent: bool,
    pub(super) camera: Option<Camera>,
}

/// The background pass's texture (one texel per pixel, looked up on the
/// CPU), its uniforms and bind group.
pub(super) struct BackgroundTarget {
    pub(super) texture: wgpu::Texture,
    pub(super) uniforms: wgpu::Buffer,
    pub(super) group: wgpu::BindGroup,
    /// What the background texture holds now (to skip the CPU lookup when
    /// nothing changed).
    /// The map is held (not just its address) so a freed map's address
    /// cannot be mistaken for a new one.
    pub(super) key: Option<(std::sync::Arc<EnvMap>, [u64; 12], [u64; 9])>,
}

/// The colour, depth and readback resources of a `w` x `h` target.
struct Attachments {
    msaa: Option<wgpu::TextureView>,
    resolve: wgpu::Texture,
    resolve_view: wgpu::TextureView,
    depth: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    (w, h): (u32, u32),
    format: wgpu::TextureFormat,
    samples: u32,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

fn view(t: &wgpu::Texture) -> wgpu::TextureView {
    t.create_view(&wgpu::TextureViewDescriptor::default())
}

fn attachments(
    device: &wgpu::Device,
    size: (u32, u32),
    format: wgpu::TextureFormat,
    samples: u32,
) -> Attachments {
    use wgpu::TextureUsages as U;
    let msaa = (samples > 1).then(|| {
        view(&texture(
            device,
            "msaa colour",
            size,
            format,
            samples,
            U::RENDER_ATTACHMENT,
        ))
    });
    let resolve = texture(
        device,
        "colour",
        size,
        format,
        1,
        U::RENDER_ATTACHMENT | U::COPY_SRC,
    );
    let resolve_view = view(&resolve);
    let depth = view(&texture(
        device,
        "depth",
        size,
        DEPTH_FORMAT,
        samples,
        U::RENDER_ATTACHMENT,
    ));
    let bpp = format.block_copy_size(None).unwrap_or(4);
    // Rows of a texture-to-buffer copy are padded to 256 bytes (wgpu).
    let padded_row = (size.0 * bpp).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(padded_row) * u64::from(size.1),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    Attachments {
        msaa,
        resolve,
        resolve_view,
        depth,
        readback,
        padded_row,
    }
}

impl Renderer {
    /// A target of the size and kind the settings ask for.
    ///
    /// # Errors
    /// [`RenderError::Invalid`] for a zero size or one above
    /// [`super::MAX_SIZE`] or the adapter's largest texture.
    pub fn target(&self, settings: &RenderSettings) -> Result<Target, RenderError> {
        let (w, h) = (settings.width, settings.height);
        let max = self
            .gpu
            .device
            .limits()
            .max_texture_dimension_2d
            .min(MAX_SIZE);
        if w == 0 || h == 0 || w > max || h > max {
            return Err(RenderError::Invalid(format!(
                "image size {w}x{h}: each side must be 1..={max} on this adapter"
            )));
        }
        let format = settings.output.format();
        let mut samples = settings.msaa.max(1);
        if !self.gpu.supports_samples(format, samples)
            || !self.gpu.supports_samples(DEPTH_FORMAT, samples)
        {
            samples = 1;
        }
        let device = &self.gpu.device;
        pipeline::checked(device, "creating the render target", || {
            let a = attachments(device, (w, h), format, samples);
            Target {
                width: w,
                height: h,
                output: settings.output,
                samples,
                msaa: a.msaa,
                resolve: a.resolve,
                resolve_view: a.resolve_view,
                depth: a.depth,
                readback: a.readback,
                padded_row: a.padded_row,
                background: self.background_target((w, h)),
                transparent: false,
                camera: None,
            }
        })
    }

    fn background_target(&self, size: (u32, u32)) -> BackgroundTarget {
        let device = &self.gpu.device;
        let tex = texture(
            device,
            "background",
            size,
            wgpu::TextureFormat::Rgba32Float,
            1,
            wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        );
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("background uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("background"),
            layout: &self.pipes.background_bgl,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(&view(&tex)),
                },
            ],
        });
        BackgroundTarget {
            texture: tex,
            uniforms,
            group,
            key: None,
        }
    }
}
