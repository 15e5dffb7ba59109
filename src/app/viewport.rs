//! The 3D picture inside the window: the issue-4 renderer draws the scene into an
//! offscreen target on egui's own device, and egui shows the resolved texture.
//! The texture is redrawn only when the scene, the camera or the size changed, so
//! a still scene costs nothing per frame.

use crate::render::{Camera, RenderError, Renderer, offscreen};
use crate::scene::Scene;
use eframe::egui_wgpu::RenderState;

/// What the texture currently shows.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Drawn {
    generation: u64,
    camera: Camera,
    size: (u32, u32),
}

/// The renderer, its target and the egui texture showing it.
pub struct Viewport {
    renderer: Renderer,
    target: Option<offscreen::Target>,
    texture: Option<egui::TextureId>,
    drawn: Option<Drawn>,
    /// How many times the picture was drawn (not merely shown again).
    pub draws: u64,
}

impl Viewport {
    /// Builds the pipelines on egui's device.
    #[must_use]
    pub fn new(rs: &RenderState) -> Self {
        Self {
            renderer: Renderer::new(&rs.device, offscreen::FORMAT, offscreen::SAMPLES),
            target: None,
            texture: None,
            drawn: None,
            draws: 0,
        }
    }

    /// The texture showing `scene` (identified by `generation`) through `camera` at
    /// `size` pixels, drawing it first if anything changed.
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
        if self.target.as_ref().map(offscreen::Target::size) != Some(size) {
            let target = offscreen::Target::new(&rs.device, size.0, size.1)?;
            let view = target.texture().create_view(&Default::default());
            let mut egui_renderer = rs.renderer.write();
            match self.texture {
                Some(id) => {
                    egui_renderer.update_egui_texture_from_wgpu_texture(
                        &rs.device,
                        &view,
                        wgpu::FilterMode::Linear,
                        id,
                    );
                }
                None => {
                    self.texture =
                        Some(egui_renderer.register_native_texture(&rs.device, &view, wgpu::FilterMode::Linear));
                }
            }
            self.target = Some(target);
            self.drawn = None;
        }
        let (Some(target), Some(id)) = (&self.target, self.texture) else { unreachable!("set above") };
        let want = Drawn { generation, camera: *camera, size };
        if self.drawn != Some(want) {
            target.draw(&rs.device, &rs.queue, &self.renderer, scene, camera);
            self.drawn = Some(want);
            self.draws += 1;
        }
        Ok(id)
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
