//! Recording one frame: per-draw uniforms, the background texture (looked
//! up on the CPU, cached per camera and rotation), and the render pass.

use super::target::Target;
use super::upload::GpuScene;
use super::{OutputKind, RenderSettings, Renderer};
use crate::background::{self, Background, EnvMap};
use crate::camera::Camera;
use crate::error::RenderError;
use crate::math::{self, Mat4};
use crate::tonemap;
use crate::uniforms::{self, Uniforms};
use std::sync::Arc;

/// The per-frame uniform values shared by every draw.
struct FrameUniforms<'a> {
    view_proj: Mat4,
    settings: &'a RenderSettings,
    tonemap_code: u32,
    flags: u32,
}

impl FrameUniforms<'_> {
    fn for_draw(&self, model: &Mat4, base_color: [f32; 4]) -> Uniforms {
        Uniforms::new(
            &self.view_proj,
            model,
            &self.settings.lighting.matrices,
            base_color,
            self.settings.exposure,
            self.tonemap_code,
            self.flags,
        )
    }
}

/// The pipelines of one frame: the surface and, with an environment
/// background, the background pass.
struct FramePipelines {
    surface: wgpu::RenderPipeline,
    background: Option<wgpu::RenderPipeline>,
}

fn check_settings(target: &Target, s: &RenderSettings) -> Result<(), RenderError> {
    if (s.width, s.height, s.output) != (target.width, target.height, target.output) {
        return Err(RenderError::Invalid(
            "settings do not match the target".into(),
        ));
    }
    if !s.exposure.is_finite() || s.exposure < 0.0 {
        return Err(RenderError::Invalid(format!(
            "exposure multiplier {} is not >= 0",
            s.exposure
        )));
    }
    Ok(())
}

/// The clear colour: black under an environment (every pixel is drawn),
/// transparent, or the sRGB background colour decoded to linear (the
/// target encodes it back).
fn clear_color(b: &Background) -> wgpu::Color {
    match b {
        Background::Environment(_) => wgpu::Color::BLACK,
        Background::Transparent => wgpu::Color::TRANSPARENT,
        Background::Color(c) => {
            let l = c.map(|v| f64::from(tonemap::srgb_decode(f32::from(v) / 255.0)));
            wgpu::Color {
                r: l[0],
                g: l[1],
                b: l[2],
                a: 1.0,
            }
        }
    }
}

fn camera_key(c: &Camera) -> [u64; 12] {
    let v = [
        c.eye[0],
        c.eye[1],
        c.eye[2],
        c.forward[0],
        c.forward[1],
        c.forward[2],
        c.up[0],
        c.up[1],
        c.up[2],
        c.fov_y_deg,
        c.aspect,
        0.0,
    ];
    v.map(f64::to_bits)
}

impl Renderer {
    /// Records and submits one frame into `target` (no readback, no wait).
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when `s` asks for another size or output
    /// than `target` was made for, or for a negative or non-finite
    /// exposure; [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error.
    pub fn draw(
        &self,
        target: &mut Target,
        scene: &GpuScene,
        s: &RenderSettings,
    ) -> Result<Camera, RenderError> {
        self.draw_after(target, scene, s, |_, _| {})
    }

    /// [`Renderer::draw`] with the lighting made on the GPU in the same
    /// submission: `dynamic` makes frame `f`'s environment and projects it,
    /// and its RH2001 eq. 12 matrices are copied into every draw's uniforms
    /// (replacing `s.lighting.matrices`) before the render pass — no
    /// readback between the environment and the shading.
    ///
    /// # Errors
    /// As [`Renderer::draw`].
    pub fn draw_dynamic(
        &self,
        target: &mut Target,
        scene: &GpuScene,
        s: &RenderSettings,
        dynamic: &crate::dynamic::DynamicLighting,
        f: &crate::dynamic::EnvFrame,
    ) -> Result<Camera, RenderError> {
        self.draw_after(target, scene, s, |enc, draws| {
            dynamic.encode(&self.gpu, enc, f);
            for u in draws {
                dynamic.copy_matrices(enc, u);
            }
        })
    }

    /// `draw`, with `pre` recorded into the frame's encoder before the
    /// render pass (given each draw's uniform buffer).
    fn draw_after(
        &self,
        target: &mut Target,
        scene: &GpuScene,
        s: &RenderSettings,
        pre: impl FnOnce(&mut wgpu::CommandEncoder, &[&wgpu::Buffer]),
    ) -> Result<Camera, RenderError> {
        check_settings(target, s)?;
        let cam = s.camera.resolve(&scene.bounds, s.width, s.height);
        let (tonemap_code, flags) = match s.output {
            OutputKind::Srgb8 => (uniforms::tonemap_code(s.tonemap), 0),
            OutputKind::LinearFloat => (uniforms::TONEMAP_NONE, 0),
        };
        let frame = FrameUniforms {
            view_proj: cam.view_proj(),
            settings: s,
            tonemap_code,
            flags,
        };
        for d in &scene.draws {
            let u = frame.for_draw(&d.transform, d.base_color);
            self.gpu
                .queue
                .write_buffer(&d.uniforms, 0, bytemuck::bytes_of(&u));
        }
        let env = match &s.background {
            Background::Environment(env) => Some(env),
            _ => None,
        };
        if let Some(env) = env {
            self.update_background(target, env, &cam, &frame);
        }
        let format = s.output.format();
        let pipes = FramePipelines {
            surface: (self.pipes).surface(&self.gpu.device, format, target.samples, s.shading)?,
            background: match env {
                Some(_) => Some(
                    self.pipes
                        .background(&self.gpu.device, format, target.samples)?,
                ),
                None => None,
            },
        };
        self.encode_frame(target, scene, &pipes, clear_color(&s.background), pre);
        target.transparent = matches!(s.background, Background::Transparent);
        target.camera = Some(cam);
        Ok(cam)
    }

    /// Fills the background texture for this camera and rotation (unless it
    /// already holds them) and writes the background uniforms.
    fn update_background(
        &self,
        target: &mut Target,
        env: &Arc<EnvMap>,
        cam: &Camera,
        frame: &FrameUniforms,
    ) {
        let s = frame.settings;
        let q = &self.gpu.queue;
        let bg = &mut target.background;
        let view_key = (
            camera_key(cam),
            std::array::from_fn(|k| s.lighting.rotation[k / 3][k % 3].to_bits()),
        );
        let cached = match &bg.key {
            Some((e, c, r)) => Arc::ptr_eq(e, env) && (*c, *r) == view_key,
            None => false,
        };
        if !cached {
            let px =
                background::environment_pixels(env, &s.lighting.rotation, cam, s.width, s.height);
            q.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &bg.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                bytemuck::cast_slice(&px),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(16 * s.width),
                    rows_per_image: Some(s.height),
                },
                wgpu::Extent3d {
                    width: s.width,
                    height: s.height,
                    depth_or_array_layers: 1,
                },
            );
            bg.key = Some((env.clone(), view_key.0, view_key.1));
        }
        let u = frame.for_draw(&math::IDENTITY4, [1.0; 4]);
        q.write_buffer(&bg.uniforms, 0, bytemuck::bytes_of(&u));
    }

    /// Encodes the render pass (background first, then every draw) and
    /// submits it.
    fn encode_frame(
        &self,
        target: &Target,
        scene: &GpuScene,
        pipes: &FramePipelines,
        clear: wgpu::Color,
        pre: impl FnOnce(&mut wgpu::CommandEncoder, &[&wgpu::Buffer]),
    ) {
        let mut enc = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        let uniforms: Vec<&wgpu::Buffer> = scene.draws.iter().map(|d| &d.uniforms).collect();
        pre(&mut enc, &uniforms);
        {
            let (view, resolve) = match &target.msaa {
                Some(m) => (m, Some(&target.resolve_view)),
                None => (&target.resolve_view, None),
            };
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("frame"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(clear),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &target.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if let Some(p) = &pipes.background {
                pass.set_pipeline(p);
                pass.set_bind_group(0, &target.background.group, &[]);
                pass.draw(0..3, 0..1);
            }
            pass.set_pipeline(&pipes.surface);
            for d in &scene.draws {
                pass.set_bind_group(0, &d.bind_group, &[]);
                pass.set_vertex_buffer(0, d.vertices.slice(..));
                pass.set_index_buffer(d.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..d.index_count, 0, 0..1);
            }
        }
        self.gpu.queue.submit([enc.finish()]);
    }
}
