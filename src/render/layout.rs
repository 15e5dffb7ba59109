//! Where a scene's views go on a target: the main view and its insets as rectangles
//! of pixels, and how a point projects into one.

use super::camera::Camera;
use crate::scene::View;
use glam::DVec3;

/// A rectangle of the target in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewRect {
    /// Left.
    pub x: f32,
    /// Top.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
    /// Where the camera's line of sight (through its target) crosses the rectangle,
    /// across: −1 at its left edge, 0 at its centre, 1 at its right edge. The main
    /// view is centred on the room its insets leave it, not under them.
    pub center_x: f32,
    /// The same up the rectangle: −1 at its bottom edge, 0 at its centre, 1 at its
    /// top (a picture taller than wide has its insets along the bottom).
    pub center_y: f32,
    /// How large the picture is drawn, at most 1: a main view whose room (beside or
    /// above its insets) is narrow or low shows what a landscape one would, smaller,
    /// rather than cutting its sides off.
    pub zoom: f32,
}

impl ViewRect {
    /// Width over height.
    #[must_use]
    pub fn aspect(&self) -> f64 {
        f64::from(self.w / self.h)
    }

    /// The view-projection matrix of `camera` in this rectangle: its shape, its
    /// [`ViewRect::zoom`] and its line of sight through [`ViewRect::center_x`] and
    /// [`ViewRect::center_y`] (a scale and a shift of the picture, after the
    /// perspective, so every point moves the same number of pixels).
    #[must_use]
    pub fn view_proj(&self, camera: &Camera) -> glam::Mat4 {
        glam::Mat4::from_translation(glam::Vec3::new(self.center_x, self.center_y, 0.0))
            * glam::Mat4::from_scale(glam::Vec3::new(self.zoom, self.zoom, 1.0))
            * camera.view_proj(self.aspect())
    }

    /// The rectangle `x`, `y`, `w` × `h` with its line of sight through its centre,
    /// drawn at full size.
    #[must_use]
    pub fn new(x: f32, y: f32, w: f32, h: f32) -> Self {
        Self { x, y, w, h, center_x: 0.0, center_y: 0.0, zoom: 1.0 }
    }

    /// The width and height of the room the insets leave, from the top left: the
    /// part of the rectangle whose middle the line of sight runs through.
    #[must_use]
    pub fn room(&self) -> (f32, f32) {
        (self.w * (1.0 + self.center_x), self.h * (1.0 - self.center_y))
    }

    /// Where scene point `p` lands in target pixels through this view's
    /// view-projection matrix `view_proj`, or `None` behind the camera or nearer than
    /// its near plane, where nothing is drawn (a label there would float over nothing).
    #[must_use]
    pub fn project(&self, view_proj: &glam::Mat4, p: DVec3) -> Option<[f32; 2]> {
        self.project_clip(*view_proj * glam::Vec4::new(p.x as f32, p.y as f32, p.z as f32, 1.0))
    }

    /// Where clip-space point `c` (a point through this view's view-projection
    /// matrix) lands in target pixels, or `None` as for [`ViewRect::project`]: behind
    /// the camera or nearer than its near plane.
    #[must_use]
    pub fn project_clip(&self, c: glam::Vec4) -> Option<[f32; 2]> {
        // (wgpu's depth runs from 0 at the near plane)
        if c.w <= 1e-6 || c.z < 0.0 {
            return None;
        }
        Some([self.x + (c.x / c.w * 0.5 + 0.5) * self.w, self.y + (0.5 - c.y / c.w * 0.5) * self.h])
    }

    /// Whether the rectangle covers less than a pixel either way (an inset that
    /// does not fit on a tiny target): nothing is drawn there.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.w < 1.0 || self.h < 1.0
    }

    /// Whether target pixel `px` lies inside (never, for an empty rectangle).
    #[must_use]
    pub fn contains(&self, px: [f32; 2]) -> bool {
        !self.is_empty() && px[0] >= self.x && px[0] <= self.x + self.w && px[1] >= self.y && px[1] <= self.y + self.h
    }
}

/// Where each view of a scene goes: the main view fills the target, the others are
/// insets stacked down the right-hand side (side by side along the bottom of a
/// target taller than wide), and the main view's centre is that of the room they
/// leave it, its picture smaller where that room is narrow (so that what it shows is
/// not drawn under them, nor cut off). Every rectangle lies inside the target;
/// an inset with no room (a target a few pixels high) is empty (see
/// [`ViewRect::is_empty`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// One rectangle per scene view, in the scene's order.
    pub rects: Vec<ViewRect>,
}

impl Layout {
    /// The layout for a scene's `views` (the main one first) on a `width` × `height`
    /// target: the main view's picture fitted to its room by its [`View::across`].
    #[must_use]
    pub fn new(views: &[View], width: u32, height: u32) -> Self {
        let (w, h) = (width as f32, height as f32);
        let mut rects = vec![ViewRect::new(0.0, 0.0, w, h)];
        let insets = views.len().saturating_sub(1);
        let across = views.first().map_or(crate::scene::CONTENT_ACROSS, |v| v.across) as f32;
        // the room the insets leave the main view, from its top left
        let (mut room_w, mut room_h) = (w, h);
        if insets > 0 {
            let margin = (w.min(h) * 0.02).round().max(2.0);
            let n = insets as f32;
            let placed: Vec<ViewRect> = if w >= h {
                // stacked down the right-hand side
                let iw = (w * 0.27).round();
                let ih = ((h - margin * (n + 1.0)) / n).min(iw * 0.8).round();
                (0..insets).map(|k| ViewRect::new(w - iw - margin, margin + k as f32 * (ih + margin), iw, ih)).collect()
            } else {
                // taller than wide: side by side along the bottom
                let iw = ((w - margin * (n + 1.0)) / n).min(w * 0.45).round();
                let ih = (iw * 0.8).min(h * 0.3).round();
                (0..insets)
                    .map(|k| ViewRect::new(w - (n - k as f32) * (iw + margin), h - ih - margin, iw, ih))
                    .collect()
            };
            for r in placed {
                let fits = !r.is_empty() && r.x >= 0.0 && r.y >= 0.0 && r.x + r.w <= w && r.y + r.h <= h;
                rects.push(if fits { r } else { ViewRect::new(0.0, 0.0, 0.0, 0.0) });
            }
            if !rects[1].is_empty() {
                if w >= h {
                    room_w = rects[1].x - margin;
                } else {
                    room_h = rects[1].y - margin;
                }
            }
        }
        let main = &mut rects[0];
        if w > 0.0 && h > 0.0 {
            // the line of sight through the room's middle
            main.center_x = room_w / w - 1.0;
            main.center_y = 1.0 - room_h / h;
            // a scene's camera is set for a landscape picture: what it shows fills
            // most of the view's height and `across` of it across: where the room is
            // narrower than that, or less tall than the view, the picture is drawn
            // smaller to fit
            main.zoom = (room_w / (across * h)).min(room_h / h).clamp(0.05, 1.0);
        }
        Self { rects }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_main_view_looks_at_the_middle_of_the_room_its_insets_leave() {
        let cam = Camera::orbit(DVec3::new(0.2, -0.1, 0.3), 0.3, 0.2, 6.0);
        for (views, w, h) in [
            (1, 1280, 720),
            (2, 1280, 720),
            (3, 640, 360),
            (3, 720, 1280),
            (2, 900, 900),
            (2, 800, 1000),
            (1, 500, 900),
        ] {
            let l = Layout::new(&views_of(views, crate::scene::CONTENT_ACROSS), w, h);
            let main = l.rects[0];
            let [x, y] = main.project(&main.view_proj(&cam), cam.target).unwrap();
            // the free room runs from the top left to an inset's margin before it:
            // left of the insets, or above them on a target taller than wide
            let (right, bottom) = match l.rects.get(1) {
                Some(inset) if w >= h => (inset.x - (w as f32 - inset.x - inset.w), h as f32),
                Some(inset) => (w as f32, inset.y - (h as f32 - inset.y - inset.h)),
                None => (w as f32, h as f32),
            };
            assert_eq!(main.room(), (right, bottom), "{views} {w}x{h}");
            assert!((x - right / 2.0).abs() < 0.01 && (y - bottom / 2.0).abs() < 0.01, "{views} {w}x{h}: {x} {y}");
            // no inset lies in the room
            for r in &l.rects[1..] {
                assert!(r.x >= right - 0.5 || r.y >= bottom - 0.5, "{views} {w}x{h}: {r:?}");
            }
        }
    }

    /// `n` views whose main one shows `across` view heights across.
    fn views_of(n: usize, across: f64) -> Vec<View> {
        (0..n)
            .map(|k| View {
                name: "v",
                title: String::new(),
                eye_direction: DVec3::X,
                eye_distance: 6.0,
                target: DVec3::ZERO,
                main: k == 0,
                across: if k == 0 { across } else { 1.0 },
            })
            .collect()
    }

    #[test]
    fn what_a_landscape_view_shows_fits_the_room_of_any_shape() {
        // `across` view heights across and 0.9 of one up and down, seen from 6: the
        // most scenes' width, and the subgroups' joints
        for across in [crate::scene::CONTENT_ACROSS, 1.65] {
            fits_the_room_of_any_shape(across);
        }
    }

    fn fits_the_room_of_any_shape(across_views: f64) {
        let cam = Camera::orbit(DVec3::ZERO, 0.4, 0.3, 6.0);
        let height = 2.0 * 6.0 * (0.5 * cam.fov_y_rad).tan();
        let forward = (cam.target - cam.eye).normalize();
        let right = forward.cross(DVec3::Z).normalize();
        let up = right.cross(forward);
        let across = right * height * across_views * 0.5;
        for (views, w, h) in
            [(1, 1280, 720), (2, 1920, 1080), (3, 1024, 768), (2, 900, 900), (3, 720, 1280), (1, 400, 1000)]
        {
            let l = Layout::new(&views_of(views, across_views), w, h);
            let main = l.rects[0];
            let (room_w, room_h) = main.room();
            let vp = main.view_proj(&cam);
            for d in [across, -across, up * height * 0.45, -up * height * 0.45] {
                let [x, y] = main.project(&vp, d).unwrap();
                // (within a hundredth of a pixel: at the edge where the room is narrow)
                let inside = (-0.01..=room_w + 0.01).contains(&x) && (-0.01..=room_h + 0.01).contains(&y);
                assert!(inside, "{across_views} {views} {w}x{h}: {x} {y}");
            }
            // drawn at full size where the room allows
            if f64::from(main.room().0) >= across_views * f64::from(h) && main.room().1 >= h as f32 {
                assert_eq!(main.zoom, 1.0, "{across_views} {views} {w}x{h}");
            }
        }
    }

    #[test]
    fn a_point_nearer_than_the_near_plane_projects_nowhere() {
        let cam = Camera { eye: DVec3::new(0.0, -8.0, 0.0), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
        let rect = ViewRect::new(0.0, 0.0, 640.0, 360.0);
        let vp = rect.view_proj(&cam);
        let near = 8.0 * f64::from(crate::render::camera::NEAR_FRACTION);
        let at = |ahead: f64| rect.project(&vp, DVec3::new(0.0, -8.0 + ahead, 0.0));
        // straight ahead: the centre of the view, once past the near plane
        let centre = at(near * 1.01).expect("beyond the near plane");
        assert!((centre[0] - 320.0).abs() < 1e-3 && (centre[1] - 180.0).abs() < 1e-3, "{centre:?}");
        assert_eq!(at(near * 0.99), None, "nearer than the near plane");
        assert_eq!(at(-1.0), None, "behind the eye");
    }
}
