//! The 3D picture inside the window: the issue-4 renderer draws the scene into an
//! offscreen target on egui's own device, and a paint callback copies it into
//! egui's render pass, texel for pixel. The picture is redrawn only when the scene,
//! the camera or the size changed, so a still scene costs one copy per frame; on a
//! software rasterizer a picture that keeps changing is drawn rough, and in full
//! once it holds still, a pass of the full picture per window frame so that the
//! window keeps answering meanwhile.

use crate::render::{
    Camera, Frame, RenderError, Renderer, Theme, full_target_pipeline, offscreen, shader_module, uniform_layout,
};
use crate::scene::Scene;
use eframe::egui_wgpu::{self, RenderState};

/// What a texture currently shows.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Drawn {
    generation: u64,
    camera: Camera,
    size: (u32, u32),
}

/// The two pipelines of `shaders/picture.wgsl` for the window's format, kept in
/// egui's callback resources for [`PaintPicture`].
struct PicturePipelines {
    layout: wgpu::BindGroupLayout,
    // bilinear (`fs_smooth`) and nearest (`fs_main`)
    sampler: wgpu::Sampler,
    nearest: wgpu::Sampler,
    // texel for pixel; sampled bilinearly (the rough picture)
    exact: wgpu::RenderPipeline,
    smooth: wgpu::RenderPipeline,
}

impl PicturePipelines {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("picture"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let module = shader_module(device, "picture");
        let pipeline =
            |entry: &str| full_target_pipeline(device, "picture", &[&layout], &module, entry, &[], format, None);
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("picture"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        // (the default filters are nearest)
        let nearest = device.create_sampler(&wgpu::SamplerDescriptor { label: Some("picture"), ..Default::default() });
        Self { exact: pipeline("fs_main"), smooth: pipeline("fs_smooth"), layout, sampler, nearest }
    }
}

/// The picture to show this frame: a paint callback that draws it into egui's
/// render pass at the painted rectangle's top left corner, `size_px` pixels.
pub struct PaintPicture {
    bind: wgpu::BindGroup,
    exact: bool,
    size_px: (u32, u32),
}

impl egui_wgpu::CallbackTrait for PaintPicture {
    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(p) = resources.get::<PicturePipelines>() else { return };
        let vp = info.viewport_in_pixels();
        let (screen_w, screen_h) = (info.screen_size_px[0], info.screen_size_px[1]);
        let (x, y) = (vp.left_px.max(0) as u32, vp.top_px.max(0) as u32);
        // the viewport is the picture's own size, so that texel k lands on pixel k
        // (within the window: a viewport past its edge is an error)
        let (w, h) = (self.size_px.0.min(screen_w.saturating_sub(x)), self.size_px.1.min(screen_h.saturating_sub(y)));
        if w == 0 || h == 0 {
            return;
        }
        pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
        pass.set_pipeline(if self.exact { &p.exact } else { &p.smooth });
        pass.set_bind_group(0, &self.bind, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The pipeline of `shaders/fill.wgsl` for the window's format and the uniform of
/// its colour, kept in egui's callback resources for [`PaintFill`].
struct FillPipeline {
    pipeline: wgpu::RenderPipeline,
    color: wgpu::Buffer,
    bind: wgpu::BindGroup,
    // whether the window's format is sRGB (it takes linear colour then)
    srgb: bool,
}

impl FillPipeline {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let layout = uniform_layout(device, "fill", wgpu::ShaderStages::FRAGMENT);
        let color = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("fill"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("fill"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: color.as_entire_binding() }],
        });
        let module = shader_module(device, "fill");
        let pipeline = full_target_pipeline(device, "fill", &[&layout], &module, "fs_main", &[], format, None);
        Self { pipeline, color, bind, srgb: format.is_srgb() }
    }
}

/// The panels' background, painted first, over the whole window but `hole` (the
/// picture, which covers its own): `color` (egui's panel fill, which
/// [`super::visuals`] makes transparent so that egui does not paint it again at
/// every panel's pixel with its costlier shader).
pub struct PaintFill {
    /// The colour, as egui names it (sRGB-encoded, opaque).
    pub color: egui::Color32,
    /// Where not to fill, in points.
    pub hole: egui::Rect,
}

impl egui_wgpu::CallbackTrait for PaintFill {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(f) = resources.get::<FillPipeline>() {
            let rgba = if f.srgb {
                egui::Rgba::from(self.color).to_array()
            } else {
                self.color.to_array().map(|c| f32::from(c) / 255.0)
            };
            queue.write_buffer(&f.color, 0, bytemuck::cast_slice(&rgba));
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(f) = resources.get::<FillPipeline>() else { return };
        // (egui's viewports in pixels are within the window, as a viewport must be)
        let px =
            |v: egui::epaint::ViewportInPixels| [v.left_px, v.top_px, v.left_px + v.width_px, v.top_px + v.height_px];
        let all = px(info.viewport_in_pixels());
        // rounded as egui rounds the picture's own viewport, so that the two meet
        let hole =
            px(egui::epaint::ViewportInPixels::from_points(&self.hole, info.pixels_per_point, info.screen_size_px));
        pass.set_pipeline(&f.pipeline);
        pass.set_bind_group(0, &f.bind, &[]);
        for [x0, y0, x1, y1] in around(all, hole) {
            pass.set_viewport(x0 as f32, y0 as f32, (x1 - x0) as f32, (y1 - y0) as f32, 0.0, 1.0);
            pass.draw(0..3, 0..1);
        }
    }
}

/// The rectangles (`[x0, y0, x1, y1]`, ends excluded) that cover `all` but `hole`:
/// the bands above and below it, and on its left and right between them (all of it
/// where the hole misses it). None is empty.
fn around(all: [i32; 4], hole: [i32; 4]) -> Vec<[i32; 4]> {
    let [x0, y0, x1, y1] = all;
    let [hx0, hy0, hx1, hy1] = hole;
    // the hole within `all`
    let (hx0, hx1) = (hx0.clamp(x0, x1), hx1.clamp(x0, x1));
    let (hy0, hy1) = (hy0.clamp(y0, y1), hy1.clamp(y0, y1));
    if hx0 >= hx1 || hy0 >= hy1 {
        return if x0 < x1 && y0 < y1 { vec![all] } else { vec![] };
    }
    [[x0, y0, x1, hy0], [x0, hy1, x1, y1], [x0, hy0, hx0, hy1], [hx1, hy0, x1, hy1]]
        .into_iter()
        .filter(|[a, b, c, d]| a < c && b < d)
        .collect()
}

/// One offscreen target and how the window's pipelines read it.
struct Shown {
    target: offscreen::Target,
    // Where the window's format is not sRGB (egui's usual `Bgra8Unorm`), a copy of
    // the target's sRGB bytes as plain `Rgba8Unorm`, read as they are: reading the
    // sRGB texture would decode it to linear. A copy, because reinterpreting the
    // view (`view_formats`) is not there on GL.
    gamma: Option<wgpu::Texture>,
    bind: wgpu::BindGroup,
    drawn: Option<Drawn>,
}

impl Shown {
    /// Keeps `slot` a `size` target that the window's pipelines read.
    fn ensure<'a>(
        slot: &'a mut Option<Self>,
        rs: &RenderState,
        size: (u32, u32),
        samples: u32,
    ) -> Result<&'a mut Self, RenderError> {
        if slot.as_ref().map(|s| (s.target.size(), s.target.samples())) != Some((size, samples)) {
            // the old picture's memory goes first: a big window's old and new
            // pictures might not fit together
            *slot = None;
            let target = offscreen::Target::with_samples(&rs.device, size.0, size.1, samples)?;
            let gamma = if rs.target_format.is_srgb() {
                None
            } else {
                Some(offscreen::allocating(&rs.device, size.0, size.1, 1, || {
                    rs.device.create_texture(&wgpu::TextureDescriptor {
                        label: Some("shown"),
                        size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
                        mip_level_count: 1,
                        sample_count: 1,
                        dimension: wgpu::TextureDimension::D2,
                        format: offscreen::FORMAT.remove_srgb_suffix(),
                        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                        view_formats: &[],
                    })
                })?)
            };
            let view = gamma.as_ref().unwrap_or(target.texture()).create_view(&Default::default());
            let renderer = rs.renderer.read();
            let Some(p) = renderer.callback_resources.get::<PicturePipelines>() else {
                return Err(RenderError::Readback("the window's picture pipelines are missing".into()));
            };
            let bind = rs.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("picture"),
                layout: &p.layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&p.sampler) },
                    wgpu::BindGroupEntry { binding: 2, resource: wgpu::BindingResource::Sampler(&p.nearest) },
                ],
            });
            *slot = Some(Self { target, gamma, bind, drawn: None });
        }
        slot.as_mut().ok_or_else(|| RenderError::Readback("no target".into()))
    }

    /// Draws `scene` unless the texture already shows `want`, and copies the picture
    /// to the texture the window reads where it needs one. Whether it drew.
    fn show(&mut self, rs: &RenderState, renderer: &Renderer, scene: &Scene, camera: &Camera, want: Drawn) -> bool {
        if self.drawn == Some(want) {
            return false;
        }
        self.target.draw(&rs.device, &rs.queue, renderer, scene, camera);
        self.shown(rs, want);
        true
    }

    /// Marks what the target drew, `want`, as shown, copying it to the texture the
    /// window reads where it needs one.
    fn shown(&mut self, rs: &RenderState, want: Drawn) {
        self.drawn = Some(want);
        let Some(gamma) = &self.gamma else { return };
        let mut enc = rs.device.create_command_encoder(&Default::default());
        let (width, height) = self.target.size();
        enc.copy_texture_to_texture(
            self.target.texture().as_image_copy(),
            gamma.as_image_copy(),
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        rs.queue.submit([enc.finish()]);
    }

    /// The paint callback showing this picture at `size_px` (its own size, or twice
    /// it for the rough picture).
    fn paint(&self, size_px: (u32, u32)) -> PaintPicture {
        PaintPicture { bind: self.bind.clone(), exact: self.target.size() == size_px, size_px }
    }
}

/// A full picture being drawn a pass per window frame.
struct Pending {
    want: Drawn,
    frame: Frame,
    parts: Vec<std::ops::Range<usize>>,
    next: usize,
}

/// About how many triangles of a full picture are drawn in one window frame while
/// the rough picture is shown, so that the window keeps answering while a big scene
/// is drawn in full: about a seventh of a second on a software rasterizer (10,000
/// still fibers in a 1280×720 window, 100 frames: frames of 24 ms median and 140 ms
/// p95, where 250k, right for tubes, gave 210 ms once thin tubes became ribbons,
/// whose triangles are all drawn and cover more pixels each; 80k gave 120 ms, the
/// full picture taking more frames).
const TRIANGLES_PER_STEP: u64 = 100_000;

/// Scenes of this many circles or more draw their rough picture with one sample a
/// pixel, smaller ones with [`offscreen::SAMPLES`]. On a software rasterizer 4×
/// MSAA costs 2.5× (1,000 fibers at 640×360: 177 ms against 71 ms a frame); with
/// [`ROUGH_DETAIL`] a big scene turns about 4× faster under the mouse (1,000
/// spinning fibers at 1280×720: 3.9 → 16 fps). The stair-steps of one sample are
/// shown only while it moves, and the full picture has none. Small scenes (the
/// demonstrations, the nested tori) keep their smooth rough picture: it is drawn
/// in a few milliseconds anyway, and an animation shows nothing else.
pub const ROUGH_ONE_SAMPLE_FROM: usize = 500;

/// [`Renderer::detail`] of those rough pictures: polygons within a pixel of the
/// true circles instead of half, a third fewer triangles (1,000 fibers at 640×360,
/// one sample: 249k → 167k triangles, 71 → 43 ms). Tubes keep their thickness with
/// fewer sides (their polygon has the round tube's mean width), and more of them
/// are ribbons.
pub const ROUGH_DETAIL: f64 = 0.5;

/// [`Renderer::detail`] of a small scene's rough picture (fewer than
/// [`ROUGH_ONE_SAMPLE_FROM`] circles): the full picture's polygons, as if the half
/// size picture had the window's pixels. At half the pixels' own detail a circle's
/// polygon is within a window pixel, not half of one, and scaled up its corners
/// showed as lumps along the gimbal's rings; those few triangles cost little (the
/// gimbal lock and belt trick demonstrations in a 1280×720 window: the same frame
/// rates within the noise).
pub const SMOOTH_ROUGH_DETAIL: f64 = 2.0;

/// The most of the window's pixels, each way, that a big scene's rough picture takes
/// (a smaller scene's always takes this).
pub const ROUGH_SCALE_MAX: f64 = 0.5;
/// The fewest: a third each way, where a big scene's rough frames keep taking longer
/// than [`RoughPace::SLOW_MS`].
pub const ROUGH_SCALE_MIN: f64 = 1.0 / 3.0;

/// How much of the window's pixels a big scene's rough picture takes, from how long
/// its frames take: a step smaller when they keep running slower than 30 a second,
/// a step back towards [`ROUGH_SCALE_MAX`] when they keep running quicker than
/// about 42. Only while the picture moves frame after frame; between the two rates,
/// and through a pause, the size is kept, so it does not flicker. (A software
/// rasterizer's speed swings by the hour: 10,000 spinning fibers ran at 31–37 fps at
/// half the pixels and 41–46 at 0.4 of them in one sitting.)
#[derive(Debug, Clone, PartialEq)]
pub struct RoughPace {
    scale: f64,
    // the last rough frame's time, and the intervals since the last step: their sum
    // (ms) and how many
    last: Option<std::time::Instant>,
    total_ms: f64,
    frames: u32,
}

impl Default for RoughPace {
    fn default() -> Self {
        Self { scale: ROUGH_SCALE_MAX, last: None, total_ms: 0.0, frames: 0 }
    }
}

impl RoughPace {
    /// A frame interval over this keeps the rough picture stepping smaller.
    pub const SLOW_MS: f64 = 1000.0 / 30.0;
    /// One under this steps it back towards [`ROUGH_SCALE_MAX`].
    pub const QUICK_MS: f64 = 24.0;
    /// Frames over which the interval is taken before a step, and after one.
    pub const FRAMES_A_STEP: u32 = 8;
    /// The factor of a step.
    pub const STEP: f64 = 0.9;
    /// A gap between rough frames longer than this is a pause, not a slow frame.
    pub const PAUSE_MS: f64 = 250.0;

    /// The scale each way, in [[`ROUGH_SCALE_MIN`], [`ROUGH_SCALE_MAX`]].
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Notes a rough frame drawn at `now`, and steps the scale where the last
    /// [`Self::FRAMES_A_STEP`] intervals' mean calls for it.
    pub fn frame_at(&mut self, now: std::time::Instant) {
        let since = self.last.replace(now).map(|t| now.duration_since(t).as_secs_f64() * 1000.0);
        let Some(ms) = since.filter(|ms| *ms < Self::PAUSE_MS) else {
            // (the first frame of a motion, or the first after a pause: no interval)
            (self.total_ms, self.frames) = (0.0, 0);
            return;
        };
        self.total_ms += ms;
        self.frames += 1;
        if self.frames < Self::FRAMES_A_STEP {
            return;
        }
        let mean_ms = self.total_ms / f64::from(self.frames);
        if mean_ms > Self::SLOW_MS {
            self.scale = (self.scale * Self::STEP).max(ROUGH_SCALE_MIN);
        } else if mean_ms < Self::QUICK_MS {
            self.scale = (self.scale / Self::STEP).min(ROUGH_SCALE_MAX);
        }
        (self.total_ms, self.frames) = (0.0, 0);
    }

    /// The rough picture's size for a window picture of `size` pixels.
    #[must_use]
    pub fn size_for(&self, size: (u32, u32)) -> (u32, u32) {
        let at = |n: u32| ((f64::from(n) * self.scale).ceil() as u32).max(1);
        (at(size.0), at(size.1))
    }
}

/// The renderers, their targets and the paint callbacks showing them.
pub struct Viewport {
    renderer: Renderer,
    // the same at SMOOTH_ROUGH_DETAIL: small scenes' rough pictures
    renderer_smooth_rough: Renderer,
    // one sample a pixel, made for the first big scene's rough picture (its
    // pipelines take a while to compile on a software rasterizer, and a hardware
    // one never draws rough)
    renderer_one_sample: Option<Renderer>,
    full: Option<Shown>,
    // half the size each way, or less (`rough_pace`)
    rough: Option<Shown>,
    // the full picture under way while the rough one is shown
    pending: Option<Pending>,
    last_want: Option<Drawn>,
    /// Draw a rougher picture (half the pixels each way; one sample a pixel from
    /// [`ROUGH_ONE_SAMPLE_FROM`] circles on) while
    /// the picture keeps changing, and the full one once it holds still, a pass per
    /// window frame (the rough one shown until it is done): for software
    /// rasterizers, where the full picture of a big scene takes seconds.
    pub rough_while_moving: bool,
    /// Whether the picture shown last is the rough one (it is to be redrawn in full
    /// when the picture holds still, so the caller asks for another frame).
    pub showing_rough: bool,
    /// How many times the picture was drawn in full (not merely shown again).
    pub draws: u64,
    /// How many times the rough picture was drawn.
    pub rough_draws: u64,
    // the level of detail the rough picture was last drawn at
    rough_detail: Option<f64>,
    /// How much of the window's pixels a big scene's rough picture takes.
    pub rough_pace: RoughPace,
    /// The smallest and largest scale a rough picture was drawn at, each way.
    pub rough_scales: Option<(f64, f64)>,
}

impl Viewport {
    /// Builds the pipelines on egui's device (and the window's own, for the paint
    /// callback, in egui's callback resources).
    #[must_use]
    pub fn new(rs: &RenderState) -> Self {
        let mut egui_renderer = rs.renderer.write();
        egui_renderer.callback_resources.insert(PicturePipelines::new(&rs.device, rs.target_format));
        egui_renderer.callback_resources.insert(FillPipeline::new(&rs.device, rs.target_format));
        drop(egui_renderer);
        let renderer = Renderer::new(&rs.device, offscreen::FORMAT, offscreen::SAMPLES);
        let mut renderer_smooth_rough = renderer.clone();
        renderer_smooth_rough.detail = SMOOTH_ROUGH_DETAIL;
        Self {
            renderer,
            renderer_smooth_rough,
            renderer_one_sample: None,
            full: None,
            rough: None,
            pending: None,
            last_want: None,
            rough_while_moving: false,
            showing_rough: false,
            draws: 0,
            rough_draws: 0,
            rough_detail: None,
            rough_pace: RoughPace::default(),
            rough_scales: None,
        }
    }

    /// The picture of `scene` (identified by `generation`) through `camera` at `size`
    /// pixels, as a paint callback, drawing it first if anything changed. With
    /// [`Viewport::rough_while_moving`], a picture that changed since the last frame is
    /// drawn rough and the full one follows on the first frame it is the same.
    pub fn picture(
        &mut self,
        rs: &RenderState,
        size: (u32, u32),
        scene: &Scene,
        generation: u64,
        camera: &Camera,
    ) -> Result<PaintPicture, RenderError> {
        let max = rs.device.limits().max_texture_dimension_2d;
        let size = (size.0.clamp(1, max), size.1.clamp(1, max));
        let want = Drawn { generation, camera: *camera, size };
        let moving = self.last_want != Some(want);
        self.last_want = Some(want);
        let full_ok = self.full.as_ref().is_some_and(|f| f.drawn == Some(want));
        if self.rough_while_moving && moving && !full_ok {
            self.pending = None;
            let big = scene.circle_count() >= ROUGH_ONE_SAMPLE_FROM;
            // (a big scene's at the pace's scale; a small one's, sharp at little
            // cost, always at half)
            let rough_size = if big {
                self.rough_pace.frame_at(std::time::Instant::now());
                self.rough_pace.size_for(size)
            } else {
                RoughPace::default().size_for(size)
            };
            let renderer = if big {
                let theme = self.renderer.theme;
                self.renderer_one_sample.get_or_insert_with(|| {
                    // thin fibers and small points splatted (see `Renderer::splatting`)
                    let mut r = Renderer::new(&rs.device, offscreen::FORMAT, 1).splatting(&rs.device);
                    r.detail = ROUGH_DETAIL;
                    r.theme = theme;
                    r
                })
            } else {
                &self.renderer_smooth_rough
            };
            let shown = Shown::ensure(&mut self.rough, rs, rough_size, renderer.samples)?;
            if shown.show(rs, renderer, scene, camera, want) {
                self.rough_draws += 1;
                self.rough_detail = Some(renderer.detail);
                let scale = f64::from(rough_size.0) / f64::from(size.0.max(1));
                self.rough_scales =
                    Some(self.rough_scales.map_or((scale, scale), |(a, b)| (a.min(scale), b.max(scale))));
            }
            self.showing_rough = true;
            return Ok(shown.paint(size));
        }
        let rough_shows_it = self.rough.as_ref().filter(|r| r.drawn == Some(want)).map(|r| r.paint(size));
        if let (true, false, Some(rough)) = (self.rough_while_moving, full_ok, rough_shows_it) {
            // held still after moving: the full picture a pass per frame, the rough
            // one shown until it is done
            let shown = Shown::ensure(&mut self.full, rs, size, offscreen::SAMPLES)?;
            if self.pending.as_ref().map(|p| p.want) != Some(want) {
                let frame = self.renderer.prepare(&rs.device, scene, camera, size.0, size.1);
                let parts = frame.passes(TRIANGLES_PER_STEP);
                self.pending = Some(Pending { want, frame, parts, next: 0 });
            }
            if let Some(p) = self.pending.as_mut()
                && let Some(part) = p.parts.get(p.next).cloned()
            {
                let (first, end) = (p.next == 0, p.next + 1 == p.parts.len());
                shown.target.draw_pass(&rs.device, &rs.queue, &self.renderer, &p.frame, part, first, end);
                p.next += 1;
                if end {
                    shown.shown(rs, want);
                    self.pending = None;
                    self.draws += 1;
                    self.showing_rough = false;
                    return Ok(shown.paint(size));
                }
                self.showing_rough = true;
                return Ok(rough);
            }
            // (a frame always has a pass; should one not, it is drawn whole below)
        }
        self.pending = None;
        let shown = Shown::ensure(&mut self.full, rs, size, offscreen::SAMPLES)?;
        if shown.show(rs, &self.renderer, scene, camera, want) {
            self.draws += 1;
        }
        self.showing_rough = false;
        Ok(shown.paint(size))
    }

    /// Draws in `theme` from now on (a change draws the picture afresh); returns the
    /// viewport, for the picture.
    pub fn set_theme(&mut self, theme: Theme) -> &mut Self {
        if self.renderer.theme != theme {
            self.renderer.theme = theme;
            self.renderer_smooth_rough.theme = theme;
            if let Some(r) = &mut self.renderer_one_sample {
                r.theme = theme;
            }
            (self.full, self.rough, self.pending, self.last_want) = (None, None, None, None);
        }
        self
    }

    /// Samples a pixel of the rough picture last drawn, if one was.
    #[must_use]
    pub fn rough_samples(&self) -> Option<u32> {
        self.rough.as_ref().map(|r| r.target.samples())
    }

    /// The [`Renderer::detail`] the rough picture was last drawn at, if it was:
    /// [`ROUGH_DETAIL`] for scenes of [`ROUGH_ONE_SAMPLE_FROM`] circles or more,
    /// [`SMOOTH_ROUGH_DETAIL`] for smaller ones.
    #[must_use]
    pub fn rough_detail(&self) -> Option<f64> {
        self.rough_detail
    }

    /// Whether the rough picture, when it takes one sample a pixel, splats its thin
    /// fibers and small points (see [`Renderer::splatting`]).
    #[must_use]
    pub fn rough_splats(&self) -> bool {
        self.rough_samples() == Some(1) && self.renderer_one_sample.as_ref().is_some_and(Renderer::is_splatting)
    }

    /// The picture as `versor render` makes it: `scene` through `camera` at `width` ×
    /// `height`, read back as an image.
    pub fn render_image(
        &self,
        rs: &RenderState,
        scene: &Scene,
        camera: &Camera,
        width: u32,
        height: u32,
    ) -> Result<image::RgbaImage, RenderError> {
        let target = offscreen::Target::new(&rs.device, width, height)?;
        target.render_image(&rs.device, &rs.queue, &self.renderer, scene, camera)
    }
}

#[cfg(test)]
mod tests {
    use super::{ROUGH_SCALE_MAX, ROUGH_SCALE_MIN, RoughPace, around};
    use std::time::{Duration, Instant};

    /// `pace` after `frames` rough frames `ms` apart from `at`, and the time of the last.
    fn frames(pace: &mut RoughPace, at: Instant, frames: u32, ms: u64) -> Instant {
        let mut t = at;
        for _ in 0..frames {
            t += Duration::from_millis(ms);
            pace.frame_at(t);
        }
        t
    }

    #[test]
    fn the_rough_picture_steps_smaller_while_its_frames_run_slow_and_back_while_quick() {
        let mut pace = RoughPace::default();
        assert_eq!(pace.size_for((1280, 720)), (640, 360));
        // 25 fps: a step of 0.9 every eight intervals (the first frame has none)
        let t = frames(&mut pace, Instant::now(), 8, 40);
        assert_eq!(pace.scale(), ROUGH_SCALE_MAX, "seven intervals are not yet eight");
        let t = frames(&mut pace, t, 1, 40);
        assert!((pace.scale() - 0.45).abs() < 1e-12, "{}", pace.scale());
        // on down to a third, and no further
        let t = frames(&mut pace, t, 80, 40);
        assert_eq!(pace.scale(), ROUGH_SCALE_MIN);
        assert_eq!(pace.size_for((1280, 720)), (427, 240));
        // between 30 and about 42 fps the size stays
        let t = frames(&mut pace, t, 80, 28);
        assert_eq!(pace.scale(), ROUGH_SCALE_MIN);
        // quicker: back up to half, and no further
        let t = frames(&mut pace, t, 8, 15);
        assert!((pace.scale() - ROUGH_SCALE_MIN / 0.9).abs() < 1e-12, "{}", pace.scale());
        let t = frames(&mut pace, t, 80, 15);
        assert_eq!(pace.scale(), ROUGH_SCALE_MAX);
        // a pause is no slow frame, and starts the count again: seven slow intervals,
        // a second's pause, seven more: no step
        let t = frames(&mut pace, t, 7, 40);
        let t = frames(&mut pace, t, 1, 1000);
        frames(&mut pace, t, 7, 40);
        assert_eq!(pace.scale(), ROUGH_SCALE_MAX);
        // (a picture of a pixel stays a pixel)
        assert_eq!(RoughPace::default().size_for((1, 1)), (1, 1));
    }

    #[test]
    fn the_fill_around_the_picture_covers_every_other_pixel_once() {
        let all = [0, 0, 40, 30];
        // (an empty hole, and one wholly outside: all of it filled)
        for hole in [[0, 0, 0, 0], [10, 5, 30, 25], [0, 2, 40, 30], [-5, -5, 50, 50], [50, 0, 60, 10]] {
            let parts = around(all, hole);
            for y in 0..30 {
                for x in 0..40 {
                    let covering =
                        parts.iter().filter(|[a, b, c, d]| (*a..*c).contains(&x) && (*b..*d).contains(&y)).count();
                    let [a, b, c, d] = hole;
                    let in_hole = (a..c).contains(&x) && (b..d).contains(&y);
                    assert_eq!(covering, usize::from(!in_hole), "pixel ({x}, {y}), hole {hole:?}: {parts:?}");
                }
            }
        }
        assert!(around([0, 0, 0, 10], [0, 0, 0, 0]).is_empty());
    }
}
