//! The 3D picture inside the window: the issue-4 renderer draws the scene into an
//! offscreen target on egui's own device, and egui shows the resolved texture.
//! The texture is redrawn only when the scene, the camera or the size changed, so
//! a still scene costs nothing per frame; on a software rasterizer a picture that
//! keeps changing is drawn rough, and in full once it holds still, a pass of the
//! full picture per window frame so that the window keeps answering meanwhile.

use crate::render::{Camera, Frame, RenderError, Renderer, offscreen};
use crate::scene::Scene;
use eframe::egui_wgpu::RenderState;

/// What a texture currently shows.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Drawn {
    generation: u64,
    camera: Camera,
    size: (u32, u32),
}

/// One offscreen target and the egui texture showing it.
struct Shown {
    target: offscreen::Target,
    // The target's sRGB bytes as egui wants them: egui works in gamma space on
    // `Rgba8Unorm` textures, and sampling the sRGB texture itself would decode it
    // to linear (a picture much darker than `versor render`'s). A copy, because
    // reinterpreting the view (`view_formats`) is not there on GL.
    gamma: wgpu::Texture,
    texture: egui::TextureId,
    drawn: Option<Drawn>,
}

impl Shown {
    /// Keeps `slot` a `size` target registered with egui.
    fn ensure<'a>(slot: &'a mut Option<Self>, rs: &RenderState, size: (u32, u32)) -> Result<&'a mut Self, RenderError> {
        if slot.as_ref().map(|s| s.target.size()) != Some(size) {
            // the old picture's memory goes first (egui's hold on it too): a big
            // window's old and new pictures might not fit together
            if let Some(old) = slot.take() {
                rs.renderer.write().free_texture(&old.texture);
            }
            let target = offscreen::Target::new(&rs.device, size.0, size.1)?;
            let (gamma, view) = offscreen::allocating(&rs.device, size.0, size.1, || {
                let gamma = rs.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("shown"),
                    size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: offscreen::FORMAT.remove_srgb_suffix(),
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                let view = gamma.create_view(&Default::default());
                (gamma, view)
            })?;
            let texture = rs.renderer.write().register_native_texture(&rs.device, &view, wgpu::FilterMode::Linear);
            *slot = Some(Self { target, gamma, texture, drawn: None });
        }
        slot.as_mut().ok_or_else(|| RenderError::Readback("no target".into()))
    }

    /// Draws `scene` unless the texture already shows `want`, and copies the picture
    /// to the texture egui shows (the same bytes: the formats differ only in how
    /// sampling reads them). Whether it drew.
    fn show(&mut self, rs: &RenderState, renderer: &Renderer, scene: &Scene, camera: &Camera, want: Drawn) -> bool {
        if self.drawn == Some(want) {
            return false;
        }
        self.target.draw(&rs.device, &rs.queue, renderer, scene, camera);
        self.shown(rs, want);
        true
    }

    /// Copies what the target drew, `want`, to the texture egui shows.
    fn shown(&mut self, rs: &RenderState, want: Drawn) {
        self.drawn = Some(want);
        let mut enc = rs.device.create_command_encoder(&Default::default());
        let (width, height) = self.target.size();
        enc.copy_texture_to_texture(
            self.target.texture().as_image_copy(),
            self.gamma.as_image_copy(),
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        rs.queue.submit([enc.finish()]);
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
/// the rough picture is shown: about a third of a second on a software rasterizer,
/// so that the window keeps answering while a big scene is drawn in full.
const TRIANGLES_PER_STEP: u64 = 250_000;

/// The renderer, its targets and the egui textures showing them.
pub struct Viewport {
    renderer: Renderer,
    full: Option<Shown>,
    // half the size each way
    rough: Option<Shown>,
    // the full picture under way while the rough one is shown
    pending: Option<Pending>,
    last_want: Option<Drawn>,
    /// Draw a rougher picture (half the pixels each way, still anti-aliased) while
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
}

impl Viewport {
    /// Builds the pipelines on egui's device.
    #[must_use]
    pub fn new(rs: &RenderState) -> Self {
        Self {
            renderer: Renderer::new(&rs.device, offscreen::FORMAT, offscreen::SAMPLES),
            full: None,
            rough: None,
            pending: None,
            last_want: None,
            rough_while_moving: false,
            showing_rough: false,
            draws: 0,
            rough_draws: 0,
        }
    }

    /// The texture showing `scene` (identified by `generation`) through `camera` at
    /// `size` pixels, drawing it first if anything changed. With
    /// [`Viewport::rough_while_moving`], a picture that changed since the last frame is
    /// drawn rough and the full one follows on the first frame it is the same.
    pub fn texture(
        &mut self,
        rs: &RenderState,
        size: (u32, u32),
        scene: &Scene,
        generation: u64,
        camera: &Camera,
    ) -> Result<egui::TextureId, RenderError> {
        let max = rs.device.limits().max_texture_dimension_2d;
        let size = (size.0.clamp(1, max), size.1.clamp(1, max));
        let want = Drawn { generation, camera: *camera, size };
        let moving = self.last_want != Some(want);
        self.last_want = Some(want);
        let full_ok = self.full.as_ref().is_some_and(|f| f.drawn == Some(want));
        if self.rough_while_moving && moving && !full_ok {
            self.pending = None;
            let shown = Shown::ensure(&mut self.rough, rs, (size.0.div_ceil(2), size.1.div_ceil(2)))?;
            if shown.show(rs, &self.renderer, scene, camera, want) {
                self.rough_draws += 1;
            }
            self.showing_rough = true;
            return Ok(shown.texture);
        }
        let rough_shows_it = self.rough.as_ref().filter(|r| r.drawn == Some(want)).map(|r| r.texture);
        if let (true, false, Some(rough)) = (self.rough_while_moving, full_ok, rough_shows_it) {
            // held still after moving: the full picture a pass per frame, the rough
            // one shown until it is done
            let shown = Shown::ensure(&mut self.full, rs, size)?;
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
                    return Ok(shown.texture);
                }
                self.showing_rough = true;
                return Ok(rough);
            }
            // (a frame always has a pass; should one not, it is drawn whole below)
        }
        self.pending = None;
        let shown = Shown::ensure(&mut self.full, rs, size)?;
        if shown.show(rs, &self.renderer, scene, camera, want) {
            self.draws += 1;
        }
        self.showing_rough = false;
        Ok(shown.texture)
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
        let pixels = target.render(&rs.device, &rs.queue, &self.renderer, scene, camera)?;
        image::RgbaImage::from_raw(width, height, pixels).ok_or_else(|| RenderError::Readback("size mismatch".into()))
    }
}
