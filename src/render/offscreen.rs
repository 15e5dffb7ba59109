//! Rendering to an image with no window.

use super::theme::{linear_to_srgb, srgb_to_linear};
use super::{
    Camera, RenderError, Renderer,
    renderer::{DEPTH_FORMAT, resolves_by_shader},
};
use crate::scene::Scene;

/// Colour format of offscreen targets (sRGB: the shaders write linear light).
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// MSAA samples of every picture `versor render` makes (and the window's full one).
pub const SAMPLES: u32 = 4;
/// About how many triangles one render pass holds before the frame goes on in the
/// next (see [`super::Frame::passes`]) on a software rasterizer: it keeps every
/// triangle of a pass in memory until the pass is done (100,000 fibers at 1920×1080
/// took 2.6 GB in one pass, 311 MiB in passes of this size).
pub const TRIANGLES_PER_PASS: u64 = 500_000;

/// The triangles a render pass on `device` holds: [`TRIANGLES_PER_PASS`] on a
/// software rasterizer; no bound on a GPU, which streams triangles through, and
/// where cutting a frame would only make the CPU wait for each pass in turn.
#[must_use]
pub fn triangles_per_pass(device: &wgpu::Device) -> u64 {
    if device.adapter_info().device_type == wgpu::DeviceType::Cpu { TRIANGLES_PER_PASS } else { u64::MAX }
}

/// An offscreen target of one size: MSAA colour, depth, the resolved image and a
/// read-back buffer. Reused across frames of an animation; the window draws into
/// one too and shows its resolved texture, so a screenshot and `versor render`
/// take the same path.
pub struct Target {
    width: u32,
    height: u32,
    // none with one sample a pixel: the passes draw into `resolved` itself
    msaa: Option<wgpu::TextureView>,
    samples: u32,
    // whether `msaa` is averaged into `resolved` by the renderer's shader
    // ([`resolves_by_shader`]) rather than by the last pass's resolve
    shader_resolve: bool,
    depth: wgpu::TextureView,
    resolved: wgpu::Texture,
    readback: wgpu::Buffer,
    padded_row: u32,
}

/// `make()`'s result, or why the device could not make it: out of memory for a
/// `width` × `height` picture of `samples` samples a pixel, or any other device
/// error it raised. A texture that could not be made is invalid, so making its view
/// is then a validation error: caught too (the window's device has no handler of its
/// own, and wgpu's default one panics).
pub fn allocating<T>(
    device: &wgpu::Device,
    width: u32,
    height: u32,
    samples: u32,
    make: impl FnOnce() -> T,
) -> Result<T, RenderError> {
    let invalid = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let out_of_memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let made = make();
    let oom = pollster::block_on(out_of_memory.pop()).is_some();
    let validation = pollster::block_on(invalid.pop());
    if oom {
        return Err(RenderError::OutOfMemory { width, height, samples });
    }
    match validation {
        Some(e) => Err(RenderError::Device(super::gpu::one_line(&e))),
        None => Ok(made),
    }
}

impl Target {
    /// Allocates a `width` × `height` target of [`SAMPLES`] samples a pixel; refuses
    /// sizes above the device limit.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_samples(device, width, height, SAMPLES)
    }

    /// [`Target::new`] with `samples` samples a pixel (1, or a count the device
    /// supports for [`FORMAT`], as 4 is everywhere): the window's rough picture takes
    /// 1, a third of the time on a software rasterizer. Draw into it with a
    /// [`Renderer`] made for the same count.
    pub fn with_samples(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Result<Self, RenderError> {
        let max = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::TooLarge { width, height, max });
        }
        // a large target may not fit in the device's memory: a clear error, not a panic
        allocating(device, width, height, samples, || {
            let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
            let tex = |label, format, samples, usage| {
                device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
            };
            let shader_resolve = resolves_by_shader(device, samples);
            let msaa = (samples > 1).then(|| {
                let usage = if shader_resolve {
                    // bound by the resolve shader
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING
                } else {
                    wgpu::TextureUsages::RENDER_ATTACHMENT
                };
                tex("msaa", FORMAT, samples, usage).create_view(&Default::default())
            });
            let depth = tex("depth", DEPTH_FORMAT, samples, wgpu::TextureUsages::RENDER_ATTACHMENT)
                .create_view(&Default::default());
            let resolved = tex(
                "resolved",
                FORMAT,
                1,
                wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let padded_row = padded_row_bytes(width);
            let readback = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("readback"),
                size: u64::from(padded_row) * u64::from(strip_rows(padded_row, height)),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            Self { width, height, msaa, samples, shader_resolve, depth, resolved, readback, padded_row }
        })
    }

    /// Samples a pixel.
    #[must_use]
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Width and height in pixels.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The resolved (single-sample, sRGB) image the last [`Target::draw`] made.
    #[must_use]
    pub fn texture(&self) -> &wgpu::Texture {
        &self.resolved
    }

    /// Draws `scene` through `camera` into the resolved texture, in passes of
    /// [`triangles_per_pass`], and submits the work; returns the triangles the frame
    /// handed to the rasterizer ([`super::Frame::triangles`]).
    pub fn draw(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        scene: &Scene,
        camera: &Camera,
    ) -> u64 {
        self.draw_in_passes(device, queue, renderer, scene, camera, triangles_per_pass(device)).1
    }

    /// [`Target::draw`] with render passes of about `max_triangles` each; returns
    /// how many passes it took and the triangles drawn.
    pub fn draw_in_passes(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        scene: &Scene,
        camera: &Camera,
        max_triangles: u64,
    ) -> (usize, u64) {
        let frame = renderer.prepare(device, scene, camera, self.width, self.height);
        (self.draw_frame(device, queue, renderer, &frame, max_triangles), frame.triangles())
    }

    /// Draws a prepared `frame` in passes of about `max_triangles`; returns how many.
    fn draw_frame(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        frame: &super::Frame,
        max_triangles: u64,
    ) -> usize {
        let passes = frame.passes(max_triangles);
        let count = passes.len();
        for (i, part) in passes.into_iter().enumerate() {
            let end = i + 1 == count;
            self.draw_pass(device, queue, renderer, frame, part, i == 0, end);
            // each pass finished before the next is recorded, so that only one
            // pass's triangles are held at a time
            if !end {
                let _ = device.poll(wgpu::PollType::wait_indefinitely());
            }
        }
        count
    }

    /// Records and submits one render pass of a prepared `frame` (made by
    /// [`Renderer::prepare`] for this target's size): the draws `part` (one of
    /// [`super::Frame::passes`]), clearing the target first when `first`, resolving
    /// into the texture when `end`. The passes of a frame in order, first to end, make
    /// the picture [`Target::draw`] makes; they may be spread over several window
    /// frames, the target keeping what the earlier ones drew.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_pass(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        frame: &super::Frame,
        part: std::ops::Range<usize>,
        first: bool,
        end: bool,
    ) {
        debug_assert_eq!(renderer.samples, self.samples, "a renderer for another sample count");
        let view = self.resolved.create_view(&Default::default());
        let store = if end { wgpu::StoreOp::Discard } else { wgpu::StoreOp::Store };
        // multisampled: drawn there and resolved into the picture at the end, by the
        // pass or by the renderer's shader (which needs the samples kept); one
        // sample: drawn into the picture, which is kept
        let (color, resolve, color_store) = match &self.msaa {
            Some(msaa) if self.shader_resolve => (msaa, None, wgpu::StoreOp::Store),
            Some(msaa) => (msaa, end.then_some(&view), store),
            None => (&view, None, wgpu::StoreOp::Store),
        };
        let mut enc = device.create_command_encoder(&Default::default());
        if first {
            renderer.record_splats(&mut enc, frame);
        }
        {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: color,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        // (transparent where the resolve composites the background)
                        load: if first { wgpu::LoadOp::Clear(renderer.clear_color()) } else { wgpu::LoadOp::Load },
                        store: color_store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: if first { wgpu::LoadOp::Clear(1.0) } else { wgpu::LoadOp::Load },
                        store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            renderer.draw_part(&mut pass, frame, part);
        }
        if let (true, true, Some(msaa)) = (end, self.shader_resolve, &self.msaa) {
            renderer.record_resolve(device, &mut enc, frame, msaa, &view);
        }
        queue.submit([enc.finish()]);
    }

    /// Renders `scene` through `camera` and returns the RGBA8 (sRGB) pixels, row by
    /// row from the top.
    pub fn render(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        scene: &Scene,
        camera: &Camera,
    ) -> Result<Vec<u8>, RenderError> {
        self.draw(device, queue, renderer, scene, camera);
        self.read(device, queue)
    }

    /// [`Target::render`] as an image.
    pub fn render_image(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        scene: &Scene,
        camera: &Camera,
    ) -> Result<image::RgbaImage, RenderError> {
        let pixels = self.render(device, queue, renderer, scene, camera)?;
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| RenderError::Readback("size mismatch".into()))
    }

    /// Renders `scene` with the main view's background left out: drawn over black
    /// and over white ([`Renderer::backdrop`]), `decorate` applied to each (the
    /// labels, so that they keep their halos), and the two matted ([`matte`]) into
    /// straight-alpha RGBA (sRGB). The insets keep their own backgrounds.
    pub fn render_transparent(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        renderer: &Renderer,
        scene: &Scene,
        camera: &Camera,
        decorate: impl Fn(&mut image::RgbaImage),
    ) -> Result<image::RgbaImage, RenderError> {
        let over = |rgb: [f32; 3]| -> Result<image::RgbaImage, RenderError> {
            let mut r = renderer.clone();
            r.backdrop = Some(rgb);
            let mut img = self.render_image(device, queue, &r, scene, camera)?;
            decorate(&mut img);
            Ok(img)
        };
        Ok(matte(&over([0.0; 3])?, &over([1.0; 3])?))
    }

    /// Reads the resolved texture back: RGBA8 (sRGB) pixels, row by row from the top.
    pub fn read(&self, device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Vec<u8>, RenderError> {
        // in strips of rows that fit the read-back buffer (a 16384² picture is 1 GiB,
        // four times the largest buffer every device allows)
        let strip_rows = strip_rows(self.padded_row, self.height);
        let mut pixels = Vec::with_capacity((self.width * self.height * 4) as usize);
        for y0 in (0..self.height).step_by(strip_rows as usize) {
            let rows = strip_rows.min(self.height - y0);
            let mut enc = device.create_command_encoder(&Default::default());
            enc.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.resolved,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: 0, y: y0, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &self.readback,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(self.padded_row),
                        rows_per_image: Some(rows),
                    },
                },
                wgpu::Extent3d { width: self.width, height: rows, depth_or_array_layers: 1 },
            );
            queue.submit([enc.finish()]);
            let slice = self.readback.slice(..u64::from(self.padded_row) * u64::from(rows));
            let (tx, rx) = std::sync::mpsc::channel();
            slice.map_async(wgpu::MapMode::Read, move |r| {
                let _ = tx.send(r);
            });
            device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| RenderError::Readback(e.to_string()))?;
            rx.recv()
                .map_err(|e| RenderError::Readback(e.to_string()))?
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            {
                let data = slice.get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
                for row in data.chunks(self.padded_row as usize).take(rows as usize) {
                    pixels.extend_from_slice(&row[..(self.width * 4) as usize]);
                }
            }
            self.readback.unmap();
        }
        Ok(pixels)
    }
}

/// Bytes of one row of a `width`-pixel RGBA8 picture as a texture-to-buffer copy lays
/// it out: padded to wgpu's row alignment (256 bytes).
#[must_use]
pub fn padded_row_bytes(width: u32) -> u32 {
    (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

/// Rows of a read-back strip for rows of `padded_row` bytes: as many as fit in
/// 64 MiB (below every device's largest buffer), at least one, at most `height`.
fn strip_rows(padded_row: u32, height: u32) -> u32 {
    ((64u32 << 20) / padded_row).clamp(1, height)
}

/// The picture with its background taken out, from the same picture drawn over
/// black and over white (sRGB, same size): a straight-alpha RGBA image whose every
/// pixel, laid over black or white in linear light, gives back those two.
///
/// Difference matting: a pixel of colour F and coverage α over a background B is
/// α F + (1 − α) B in linear light, so over black it is α F and over white
/// α F + 1 − α. Hence α = 1 − (white − black), the mean over the three channels,
/// and F = black / α. Exact for anything drawn by blending in linear light (the
/// anti-aliased edges, translucent surfaces); text blended in sRGB is near. A pixel
/// under 1/510 coverage is transparent black.
///
/// # Panics
/// If the two differ in size.
///
/// ```
/// use image::RgbaImage;
/// use versor::render::offscreen::matte;
/// // a background pixel, a red one of full coverage, and a grey one half covered
/// // (linear 0.5 over black is sRGB 188; over white it is white)
/// let black = RgbaImage::from_vec(3, 1, vec![0, 0, 0, 255, 200, 0, 0, 255, 188, 188, 188, 255]).unwrap();
/// let white = RgbaImage::from_vec(3, 1, vec![255, 255, 255, 255, 200, 0, 0, 255, 255, 255, 255, 255]).unwrap();
/// let m = matte(&black, &white);
/// assert_eq!(m.get_pixel(0, 0).0, [0, 0, 0, 0]);
/// assert_eq!(m.get_pixel(1, 0).0, [200, 0, 0, 255]);
/// assert_eq!(m.get_pixel(2, 0).0, [255, 255, 255, 128]);
/// ```
#[must_use]
pub fn matte(over_black: &image::RgbaImage, over_white: &image::RgbaImage) -> image::RgbaImage {
    assert_eq!(over_black.dimensions(), over_white.dimensions(), "matte of pictures of two sizes");
    // every byte's linear value once (a 1920×1080 picture is six million of them)
    static LINEAR: std::sync::LazyLock<[f32; 256]> =
        std::sync::LazyLock::new(|| std::array::from_fn(|v| srgb_to_linear(v as u8)));
    let mut out = image::RgbaImage::new(over_black.width(), over_black.height());
    for ((b, w), o) in over_black.pixels().zip(over_white.pixels()).zip(out.pixels_mut()) {
        // most pixels are wholly covered (the same over both) or bare
        if b.0[..3] == w.0[..3] {
            o.0 = [b.0[0], b.0[1], b.0[2], 255];
            continue;
        }
        if b.0[..3] == [0; 3] && w.0[..3] == [255; 3] {
            continue;
        }
        let lb = [0, 1, 2].map(|k| LINEAR[usize::from(b.0[k])]);
        let lw = [0, 1, 2].map(|k| LINEAR[usize::from(w.0[k])]);
        let alpha = (0..3).map(|k| 1.0 - (lw[k] - lb[k])).sum::<f32>() / 3.0;
        let alpha = alpha.clamp(0.0, 1.0);
        if alpha < 1.0 / 510.0 {
            continue;
        }
        let f = lb.map(|c| linear_to_srgb(c / alpha));
        o.0 = [f[0], f[1], f[2], (alpha * 255.0).round() as u8];
    }
    out
}
