//! The 3D picture inside the window: the issue-4 renderer draws the scene into an
//! offscreen target on egui's own device, and egui shows the resolved texture.
//! The texture is redrawn only when the scene, the camera or the size changed, so
//! a still scene costs nothing per frame; on a software rasterizer a picture that
//! keeps changing is drawn rough and in full once it holds still.

use crate::render::{Camera, RenderError, Renderer, offscreen};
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
            let target = offscreen::Target::new(&rs.device, size.0, size.1)?;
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
            let mut egui_renderer = rs.renderer.write();
            let texture = match slot.take() {
                Some(old) => {
                    egui_renderer.update_egui_texture_from_wgpu_texture(
                        &rs.device,
                        &view,
                        wgpu::FilterMode::Linear,
                        old.texture,
                    );
                    old.texture
                }
                None => egui_renderer.register_native_texture(&rs.device, &view, wgpu::FilterMode::Linear),
            };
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
        self.drawn = Some(want);
        self.target.draw(&rs.device, &rs.queue, renderer, scene, camera);
        let mut enc = rs.device.create_command_encoder(&Default::default());
        let (width, height) = self.target.size();
        enc.copy_texture_to_texture(
            self.target.texture().as_image_copy(),
            self.gamma.as_image_copy(),
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        rs.queue.submit([enc.finish()]);
        true
    }
}

/// The renderer, its targets and the egui textures showing them.
pub struct Viewport {
    renderer: Renderer,
    full: Option<Shown>,
    // half the size each way
    rough: Option<Shown>,
    last_want: Option<Drawn>,
    /// Draw a rougher picture (half the pixels each way, still anti-aliased) while
    /// the picture keeps changing, and the full one once it holds still: for
    /// software rasterizers, where the full picture of a big scene takes seconds.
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
            let shown = Shown::ensure(&mut self.rough, rs, (size.0.div_ceil(2), size.1.div_ceil(2)))?;
            if shown.show(rs, &self.renderer, scene, camera, want) {
                self.rough_draws += 1;
            }
            self.showing_rough = true;
            return Ok(shown.texture);
        }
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
