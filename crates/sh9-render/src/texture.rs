//! Base colour textures on the GPU: `Rgba8UnormSrgb` (so sampling decodes
//! sRGB to linear), a full mip chain built on the CPU by 2x2 box filtering
//! in linear space, trilinear sampling with the material's wrap modes.

use crate::mesh::{TextureImage, Wrap};
use crate::tonemap;

/// A base-colour texture on the GPU with its view and sampler.
pub struct GpuTexture {
    /// `Rgba8UnormSrgb` with its full mip chain.
    pub texture: wgpu::Texture,
    /// The view bound to the surface pass.
    pub view: wgpu::TextureView,
    /// Trilinear, with the material's wrap modes.
    pub sampler: wgpu::Sampler,
}

fn address(w: Wrap) -> wgpu::AddressMode {
    match w {
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    }
}

/// The next mip level of an sRGB RGBA8 image: each texel the average of up
/// to 2x2 texels, colour averaged as linear light.
pub fn downsample(rgba: &[u8], w: u32, h: u32) -> (Vec<u8>, u32, u32) {
    let lut: Vec<f32> = (0..=255u8)
        .map(|v| tonemap::srgb_decode(f32::from(v) / 255.0))
        .collect();
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = Vec::with_capacity((nw * nh * 4) as usize);
    for y in 0..nh {
        for x in 0..nw {
            let mut acc = [0.0f32; 4];
            let mut n = 0.0;
            for dy in 0..2 {
                for dx in 0..2 {
                    let (sx, sy) = ((2 * x + dx).min(w - 1), (2 * y + dy).min(h - 1));
                    let i = ((sy * w + sx) * 4) as usize;
                    for c in 0..3 {
                        acc[c] += lut[rgba[i + c] as usize];
                    }
                    acc[3] += f32::from(rgba[i + 3]) / 255.0;
                    n += 1.0;
                }
            }
            out.extend(acc[..3].iter().map(|a| tonemap::encode_srgb8(a / n)));
            out.push((acc[3] / n * 255.0 + 0.5) as u8);
        }
    }
    (out, nw, nh)
}

/// Uploads a texture with its mip chain; images larger than the device's
/// limit are box-filtered down until they fit.
pub fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    img: &TextureImage,
    anisotropy: u16,
) -> GpuTexture {
    let max = device.limits().max_texture_dimension_2d.max(1);
    let (mut data, mut w, mut h) = (img.rgba8.clone(), img.width, img.height);
    while w > max || h > max {
        (data, w, h) = downsample(&data, w, h);
    }
    let levels = 32 - w.max(h).leading_zeros();
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(&img.name),
        size: wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        mip_level_count: levels,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8UnormSrgb,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for level in 0..levels {
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: level,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &data,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        if level + 1 < levels {
            (data, w, h) = downsample(&data, w, h);
        }
    }
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("base colour"),
        address_mode_u: address(img.wrap_u),
        address_mode_v: address(img.wrap_v),
        address_mode_w: wgpu::AddressMode::Repeat,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        mipmap_filter: wgpu::MipmapFilterMode::Linear,
        anisotropy_clamp: anisotropy.max(1),
        ..Default::default()
    });
    GpuTexture {
        texture,
        view,
        sampler,
    }
}

/// A 1x1 white texture for materials without one.
pub fn white(device: &wgpu::Device, queue: &wgpu::Queue) -> GpuTexture {
    let img = TextureImage {
        width: 1,
        height: 1,
        rgba8: vec![255; 4],
        wrap_u: Wrap::Repeat,
        wrap_v: Wrap::Repeat,
        name: "white".into(),
    };
    upload(device, queue, &img, 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downsample_averages_linear_light() {
        // Black and white texels average to linear 0.5 = sRGB 188, not 128.
        let img = [0, 0, 0, 255, 255, 255, 255, 255];
        let (d, w, h) = downsample(&img, 2, 1);
        assert_eq!((w, h), (1, 1));
        assert_eq!(&d, &[188, 188, 188, 255]);
        let (_, w, h) = downsample(&[0; 4 * 5 * 3], 5, 3);
        assert_eq!((w, h), (2, 1));
    }
}
