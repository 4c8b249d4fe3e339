//! The renderer: uploads a [`Scene`](crate::Scene), draws it offscreen with
//! 4x MSAA and reads the image back.
//!
//! Output encoding:
//! - [`OutputKind::Srgb8`]: the shader tone-maps and the `Rgba8UnormSrgb`
//!   render target does the sRGB encoding (hardware). The result is 8-bit
//!   sRGB RGBA, ready for a PNG.
//! - [`OutputKind::LinearFloat`]: an `Rgba16Float` target, no tone mapping;
//!   the result is linear radiance times the exposure, for OpenEXR.
//!
//! One file per concern: [`settings`](RenderSettings) (what an image is
//! made of), `upload` (scene to GPU buffers), [`target`](Target) (the
//! offscreen attachments), `draw` (one frame), `readback` (GPU to
//! [`RenderedImage`]) and `compute` ([`Renderer::irradiance_at`]).

mod compute;
mod draw;
pub(crate) mod readback;
mod settings;
mod target;
mod upload;

pub use readback::{ImageData, RenderedImage};
pub use settings::{Lighting, OutputKind, RenderSettings};
pub use target::Target;
pub use upload::GpuScene;

use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::pipeline::Pipelines;
use crate::texture::{self, GpuTexture};

/// Headless renderer on one GPU.
pub struct Renderer {
    /// The device it renders on.
    pub gpu: Gpu,
    pipes: Pipelines,
    white: GpuTexture,
}

/// Largest image side accepted.
pub const MAX_SIZE: u32 = 16384;

impl Renderer {
    /// Builds the pipelines of `sh9.wgsl` on `gpu`.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error.
    pub fn new(gpu: Gpu) -> Result<Renderer, RenderError> {
        let pipes = Pipelines::new(&gpu.device)?;
        let white = texture::white(&gpu.device, &gpu.queue);
        gpu.take_errors()?;
        Ok(Renderer { gpu, pipes, white })
    }

    /// Waits for the GPU and reports any error it raised.
    ///
    /// # Errors
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error since the last check, or the wait fails.
    pub fn finish(&self) -> Result<(), RenderError> {
        self.gpu.wait()?;
        self.gpu.take_errors()
    }

    /// Draws and reads back one image.
    ///
    /// # Errors
    /// The errors of [`Renderer::target`], [`Renderer::draw`] and
    /// [`Renderer::read`].
    pub fn render(
        &self,
        scene: &GpuScene,
        settings: &RenderSettings,
    ) -> Result<RenderedImage, RenderError> {
        let mut target = self.target(settings)?;
        self.draw(&mut target, scene, settings)?;
        let img = self.read(&target)?;
        self.gpu.take_errors()?;
        Ok(img)
    }
}
