//! A view's instance records as the CPU finds them from the scene and the view's
//! camera: what [`Renderer::prepare`] uploads. Plain data, so that what a scene turns
//! into (which variant, which level of detail, what is splatted) is tested with no
//! GPU.

use super::*;
use crate::scene::{Arrow, Circle, Layer, Mesh, Point, Polyline};

/// What a view's camera and rectangle give each of its records.
pub(super) struct Sight {
    /// The view's camera.
    pub cam: Camera,
    /// The view's place on the target.
    pub rect: ViewRect,
    /// Pixels per scene unit at unit distance, as the picture has them (splatting
    /// and thinning).
    pub focal_true: f64,
    /// The same with [`Renderer::detail`] times the pixels across (the levels of
    /// detail).
    pub focal_px: f64,
    /// The view-projection matrix of `cam` in `rect`.
    pub view_proj: glam::Mat4,
    /// Where splatting: the depth buffer's value at clip w is a + b / w (clip z is
    /// affine in clip w along every line of sight), as (a, b). `None` where nothing
    /// is splatted: the renderer does not splat, the view's keys would not fit in
    /// one storage buffer, or the camera gives no such line (an eye on its target).
    pub splat_depth: Option<(f32, f32)>,
    /// Within this distance of the eye tubes and spheres thin (see `near_thinned`
    /// in common.wgsl): half the camera's from its target.
    pub thin_within: f64,
    /// The camera's near plane.
    pub near_plane: f64,
}

impl Sight {
    /// The sight of `cam` in `rect`, its levels of detail as if the picture had
    /// `detail` times its pixels across; `splat` whether the view's thin circles
    /// and small points may be splatted.
    pub fn new(cam: Camera, rect: ViewRect, detail: f64, splat: bool) -> Self {
        let focal_true = f64::from(rect.h * rect.zoom) * 0.5 / (0.5 * cam.fov_y_rad).tan();
        let view_proj = rect.view_proj(&cam);
        let splat_depth = splat.then_some(()).and_then(|()| {
            let forward = (cam.target - cam.eye).normalize_or_zero();
            let clip = |d: f64| view_proj * (cam.eye + forward * d).as_vec3().extend(1.0);
            let (c1, c2) = (clip(1.0), clip(2.0));
            let a = (c2.z - c1.z) / (c2.w - c1.w);
            let b = c1.z - a * c1.w;
            (a.is_finite() && b.is_finite()).then_some((a, b))
        });
        Self {
            cam,
            rect,
            focal_true,
            focal_px: focal_true * detail,
            view_proj,
            splat_depth,
            thin_within: 0.5 * (cam.eye - cam.target).length(),
            near_plane: f64::from(cam.near_plane()),
        }
    }

    /// The [`SplatView`] uniform of `splats` (at least one), or `None` where the
    /// view splats nothing.
    pub fn splat_view(&self, splats: &[CircleRecord]) -> Option<SplatView> {
        let (a, b) = self.splat_depth.filter(|_| !splats.is_empty())?;
        let eye = self.cam.eye.as_vec3();
        // the keys' depth steps from the near plane to the farthest point
        let far = splats
            .iter()
            .map(|c| {
                let [x, y, z, r] = c.center_radius;
                (glam::Vec3::new(x, y, z) - eye).length() + r
            })
            .fold(self.near_plane as f32, f32::max);
        let count = splats.len() as u32;
        let rect = self.rect;
        Some(SplatView {
            world_from_clip: self.view_proj.inverse().to_cols_array_2d(),
            rect: [rect.x, rect.y, rect.w, rect.h],
            depth: [self.near_plane as f32, far, a, b],
            // (index + 1 up to the count: its bits; the keys a pixel of the rectangle)
            bits_width: [u32::BITS - count.leading_zeros(), rect.w.ceil() as u32, rect.h.ceil() as u32, 0],
        })
    }
}

/// One view's records, per variant (opaque, translucent, a layer's hidden parts),
/// in the order the scene gives them, and the records of what is splatted.
#[derive(Default)]
pub(super) struct ViewRecords {
    pub circles: [Vec<CircleRecord>; VARIANTS],
    pub segments: [Vec<SegmentRecord>; VARIANTS],
    pub spheres: [Vec<SphereRecord>; VARIANTS],
    /// Three vertices a triangle.
    pub mesh: [Vec<MeshVertex>; VARIANTS],
    /// Thin opaque circles and small opaque points drawn as splats (a point a
    /// circle of radius 0).
    pub splats: Vec<CircleRecord>,
}

impl ViewRecords {
    /// The records of `layers` seen through `sight`, their colours through `theme`,
    /// thin tubes as ribbons and small spheres as billboards where `impostors`.
    pub fn collect<'a>(
        layers: impl IntoIterator<Item = &'a Layer>,
        sight: &Sight,
        theme: &Theme,
        impostors: bool,
    ) -> Self {
        let mut c = Collector { sight, theme, impostors, out: Self::default() };
        for layer in layers {
            match &layer.content {
                Content::Circles(cs) => c.circles(cs, layer.show_hidden),
                Content::Polylines(ls) => ls.iter().for_each(|l| c.polyline(l, layer.show_hidden)),
                Content::Points(ps) => c.points(ps),
                Content::Arrows(arrows) => arrows.iter().for_each(|a| c.arrow(a)),
                Content::Mesh(m) => c.mesh(m),
                Content::Labels(_) => {} // text is drawn by the caller's overlay
            }
        }
        c.out
    }

    /// The circles drawn, tubes and splats (not the splatted points, circles of
    /// radius 0).
    pub fn circle_count(&self) -> usize {
        self.circles[0].len() + self.circles[1].len() + self.splats.iter().filter(|c| c.center_radius[3] > 0.0).count()
    }
}

/// Which variant a colour is drawn in: opaque (0) or translucent (1).
fn slot(c: Color) -> usize {
    usize::from(c.0[3] < 255)
}

struct Collector<'a> {
    sight: &'a Sight,
    theme: &'a Theme,
    impostors: bool,
    out: ViewRecords,
}

impl Collector<'_> {
    /// Every colour through the theme.
    fn pack(&self, c: Color) -> u32 {
        pack(self.theme.color(c))
    }

    fn pack_hidden(&self, c: Color) -> u32 {
        pack(self.theme.color(c).with_alpha(HIDDEN_ALPHA))
    }

    /// Pixels per scene unit at the distance of a thing at `center` of `radius`
    /// (for the levels of detail only).
    fn px_per_unit(&self, center: DVec3, radius: f64) -> f64 {
        let dist = (center - self.sight.cam.eye).length().max(radius).max(1e-6);
        self.sight.focal_px / dist
    }

    /// The points a thin opaque circle takes as a splat, or `None` for a tube: its
    /// tube at most SPLAT_MAX_TUBE_PX where nearest (thinned as the tube shader thins
    /// it, see `near_thinned`), and at most SPLAT_MAX_POINTS for its radius in pixels
    /// where nearest.
    fn splat_points(&self, c: &Circle) -> Option<u32> {
        let s = self.sight;
        s.splat_depth?;
        let nearest = (c.center - s.cam.eye).length() - c.radius;
        let tube_px = c.tube_radius * s.focal_true / nearest.max(s.thin_within).max(1e-9);
        let radius_px = c.radius * s.focal_true / nearest.max(s.near_plane);
        let points = splat_points_for(radius_px).ceil();
        (c.radius > 0.0 && tube_px <= SPLAT_MAX_TUBE_PX && points <= f64::from(SPLAT_MAX_POINTS))
            .then(|| (points as u32).max(8))
    }

    /// A small opaque point splatted as a disc, or `None` for a sphere: its record a
    /// circle of radius 0 whose level of detail holds the disc's radius r in pixels
    /// (as f32 bits) and whose points are the side of the square of pixels it covers
    /// (a pixel whose centre is within r of the disc's is at most ⌊r + ½⌋ from the one
    /// that centre is in, either way).
    fn splat_dot(&self, p: &Point) -> Option<CircleRecord> {
        let s = self.sight;
        s.splat_depth?;
        let dist = (p.position - s.cam.eye).length();
        // (thinned as the sphere shader thins it)
        let px = p.radius * s.focal_true / dist.max(s.thin_within).max(1e-9);
        (p.radius > 0.0 && dist - p.radius > s.near_plane && px <= SPLAT_MAX_DOT_PX).then(|| CircleRecord {
            center_radius: f4(p.position, 0.0),
            normal_tube: f4(DVec3::Z, p.radius),
            color: self.pack(p.color),
            lod: (px as f32).to_bits(),
            pad: [0, 2 * (px + 0.5).floor() as u32 + 1],
        })
    }

    fn sphere(&self, center: DVec3, radius: f64, color: Color, lift: f32, axis: DVec3) -> SphereRecord {
        let px = radius * self.px_per_unit(center, radius);
        let (rings, segs) = if self.impostors && px < BILLBOARD_MAX_PX { BILLBOARD } else { sphere_lod(px) };
        SphereRecord {
            center_radius: f4(center, radius),
            color: self.pack(color),
            lod: rings | segs << 16,
            radius_px: px as f32,
            lift,
            axis: f3(axis),
        }
    }

    fn circle(&self, c: &Circle) -> CircleRecord {
        let eye = self.sight.cam.eye;
        let dist = (c.center - eye).length();
        let px = self.sight.focal_px / dist.max(c.radius).max(1e-6);
        // (seen edge-on, 0, a circle is never a ribbon)
        let cos_view = match dist {
            _ if !self.impostors => 0.0,
            d if d > 0.0 => c.normal.dot(c.center - eye).abs() / d,
            _ => 1.0,
        };
        let (major, minor) = circle_lod(c.radius * px, c.tube_radius * px, cos_view);
        // the distance of its nearest point, for the draw order (pad, unread by the
        // shader)
        let near = (dist - c.radius) as f32;
        CircleRecord {
            center_radius: f4(c.center, c.radius),
            normal_tube: f4(c.normal, c.tube_radius),
            color: self.pack(c.color),
            lod: major | (minor << 16),
            pad: [near.to_bits(), 0],
        }
    }

    fn circles(&mut self, cs: &[Circle], show_hidden: bool) {
        self.out.circles[0].reserve(cs.len());
        for c in cs {
            // (a layer's hidden parts are never splatted: a splat has no back to show)
            if slot(c.color) == 0
                && !show_hidden
                && let Some(points) = self.splat_points(c)
            {
                let r = self.circle(c);
                self.out.splats.push(CircleRecord { pad: [r.pad[0], points], ..r });
                continue;
            }
            let r = self.circle(c);
            self.out.circles[slot(c.color)].push(r);
            if show_hidden {
                self.out.circles[2].push(CircleRecord { color: self.pack_hidden(c.color), ..r });
            }
        }
    }

    fn polyline(&mut self, l: &Polyline, show_hidden: bool) {
        let s = slot(l.color);
        let fade = l.fade.map_or(NO_FADE, |f| [f.from_radius as f32, f.to_radius as f32]);
        let (color, hidden) = (self.pack(l.color), self.pack_hidden(l.color));
        for w in l.points.windows(2) {
            let record =
                |color| SegmentRecord { a_r0: f4(w[0], l.tube_radius), b_r1: f4(w[1], l.tube_radius), color, fade };
            self.out.segments[s].push(record(color));
            // (the joints' spheres not: blended twice over a segment's end, each
            // would show as a bead)
            if show_hidden {
                self.out.segments[2].push(record(hidden));
            }
        }
        for w in l.points.windows(3) {
            // (none where it fades: a joint would show through the samples its
            // segments leave out)
            if l.fade.is_some_and(|f| w[1].length() > f.from_radius) {
                continue;
            }
            // the tube's direction at the joint: between its two segments'
            let axis = ((w[1] - w[0]).normalize_or_zero() + (w[2] - w[1]).normalize_or_zero()).normalize_or_zero();
            let joint = self.sphere(w[1], l.tube_radius * JOINT_RADIUS, l.color, -1.0, axis);
            self.out.spheres[s].push(joint);
        }
    }

    fn points(&mut self, ps: &[Point]) {
        self.out.spheres[0].reserve(ps.len());
        for p in ps {
            if slot(p.color) == 0
                && let Some(dot) = self.splat_dot(p)
            {
                self.out.splats.push(dot);
                continue;
            }
            let sphere = self.sphere(p.position, p.radius, p.color, 1.0, DVec3::ZERO);
            self.out.spheres[slot(p.color)].push(sphere);
        }
    }

    /// A shaft and a cone: two segments, the second narrowing to nothing.
    fn arrow(&mut self, a: &Arrow) {
        let len = a.vector.length();
        if len == 0.0 {
            return;
        }
        let head = (len * 0.25).min(a.tube_radius * 9.0);
        let neck = a.origin + a.vector * ((len - head) / len);
        let color = self.pack(a.color);
        let segments = &mut self.out.segments[slot(a.color)];
        segments.push(SegmentRecord {
            a_r0: f4(a.origin, a.tube_radius),
            b_r1: f4(neck, a.tube_radius),
            color,
            fade: NO_FADE,
        });
        segments.push(SegmentRecord {
            a_r0: f4(neck, a.tube_radius * 2.6),
            b_r1: f4(a.origin + a.vector, 0.0),
            color,
            fade: NO_FADE,
        });
    }

    fn mesh(&mut self, m: &Mesh) {
        let (pos, nrm) = (m.world_positions(), m.world_normals());
        let color = self.pack(m.color);
        let out = &mut self.out.mesh[slot(m.color)];
        for t in &m.triangles {
            for &i in t {
                let i = i as usize;
                out.push(MeshVertex { position: f3(pos[i]), normal: f3(nrm[i]), color });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RED: Color = Color::rgb(220, 40, 40);

    fn layer(content: Content, show_hidden: bool) -> Layer {
        Layer { path: "test".into(), view: "world", animated: false, content, show_hidden }
    }

    /// A 640 × 360 view from 16 units off the origin, splatting or not.
    fn sight(splat: bool) -> Sight {
        let cam = Camera::orbit(DVec3::ZERO, 0.3, 0.4, 16.0);
        Sight::new(cam, ViewRect::new(0.0, 0.0, 640.0, 360.0), 1.0, splat)
    }

    fn collect(layers: &[Layer], splat: bool) -> ViewRecords {
        ViewRecords::collect(layers, &sight(splat), &Theme::Dark, true)
    }

    fn alpha(packed: u32) -> u8 {
        packed.to_le_bytes()[3]
    }

    #[test]
    fn a_polyline_is_a_segment_a_step_and_a_joint_a_bend_its_hidden_parts_without_joints() {
        let points = vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, 1.0, 1.0)];
        let r = collect(&[layer(Content::Polylines(vec![Polyline::new(points.clone(), RED, 0.05)]), true)], true);
        assert_eq!((r.segments[0].len(), r.segments[1].len(), r.segments[2].len()), (3, 0, 3));
        assert_eq!((r.spheres[0].len(), r.spheres[2].len()), (2, 0));
        for (s, w) in r.segments[0].iter().zip(points.windows(2)) {
            assert_eq!(s.a_r0, f4(w[0], 0.05));
            assert_eq!(s.b_r1, f4(w[1], 0.05));
            assert_eq!(alpha(s.color), 255);
        }
        assert!(r.segments[2].iter().all(|s| alpha(s.color) == HIDDEN_ALPHA));
        // each joint at its bend, turned halfway between its two segments, inside them
        let joint = &r.spheres[0][0];
        assert_eq!(joint.center_radius[..3], f3(DVec3::X));
        assert!(joint.center_radius[3] < 0.05);
        let half = (DVec3::X + DVec3::Y).normalize();
        assert!((DVec3::from(f3(half).map(f64::from)) - DVec3::from(joint.axis.map(f64::from))).length() < 1e-6);
    }

    #[test]
    fn a_translucent_colour_is_drawn_blended_and_never_splatted() {
        let thin = Circle { center: DVec3::ZERO, normal: DVec3::Z, radius: 1.0, color: RED, tube_radius: 1e-4 };
        let clear = Circle { color: RED.with_alpha(128), ..thin };
        let dot = Point { position: DVec3::ZERO, color: RED.with_alpha(128), radius: 1e-3 };
        let r = collect(&[layer(Content::Circles(vec![clear]), false), layer(Content::Points(vec![dot]), false)], true);
        assert_eq!((r.circles[0].len(), r.circles[1].len(), r.splats.len()), (0, 1, 0));
        assert_eq!((r.spheres[0].len(), r.spheres[1].len()), (0, 1));
    }

    #[test]
    fn a_thin_circle_far_off_is_splatted_where_the_view_splats_and_is_a_tube_where_it_shows_its_hidden_parts() {
        let thin = Circle { center: DVec3::ZERO, normal: DVec3::Z, radius: 1.0, color: RED, tube_radius: 1e-4 };
        let fat = Circle { tube_radius: 0.2, ..thin };
        let both = Content::Circles(vec![thin, fat]);
        let splatting = collect(&[layer(both.clone(), false)], true);
        assert_eq!((splatting.splats.len(), splatting.circles[0].len()), (1, 1));
        assert_eq!(splatting.splats[0].center_radius, f4(DVec3::ZERO, 1.0));
        assert!(splatting.splats[0].pad[1] >= 8, "a splat takes at least 8 points");
        assert_eq!(splatting.circle_count(), 2);
        let not = collect(&[layer(both.clone(), false)], false);
        assert_eq!((not.splats.len(), not.circles[0].len()), (0, 2));
        let hidden = collect(&[layer(both, true)], true);
        assert_eq!((hidden.splats.len(), hidden.circles[0].len(), hidden.circles[2].len()), (0, 2, 2));
    }

    #[test]
    fn a_small_point_is_splatted_as_a_circle_of_radius_zero_that_counts_as_no_circle() {
        let dot = Point { position: DVec3::ZERO, color: RED, radius: 1e-3 };
        let ball = Point { radius: 1.0, ..dot };
        let r = collect(&[layer(Content::Points(vec![dot, ball]), false)], true);
        assert_eq!((r.splats.len(), r.spheres[0].len()), (1, 1));
        assert_eq!(r.splats[0].center_radius[3], 0.0);
        assert_eq!(r.circle_count(), 0);
        // its square of pixels: an odd side, the disc's radius under 2.5 px
        assert_eq!(r.splats[0].pad[1] % 2, 1);
        assert!(f32::from_bits(r.splats[0].lod) <= SPLAT_MAX_DOT_PX as f32);
    }

    #[test]
    fn an_arrow_is_a_shaft_and_a_cone_to_its_tip_and_one_of_no_length_is_nothing() {
        let up = Arrow { origin: DVec3::X, vector: DVec3::Z * 2.0, color: RED, tube_radius: 0.02 };
        let none = Arrow { vector: DVec3::ZERO, ..up };
        let r = collect(&[layer(Content::Arrows(vec![up, none]), false)], true);
        let [shaft, cone] = &r.segments[0][..] else { panic!("{} segments, not 2", r.segments[0].len()) };
        assert_eq!(shaft.a_r0, f4(DVec3::X, 0.02));
        assert_eq!(shaft.b_r1[..3], cone.a_r0[..3], "the cone starts where the shaft ends");
        assert!(cone.a_r0[3] > shaft.b_r1[3], "the cone is wider than the shaft");
        assert_eq!(cone.b_r1, f4(DVec3::new(1.0, 0.0, 2.0), 0.0), "and ends in a point at the tip");
    }

    #[test]
    fn a_mesh_is_three_vertices_a_triangle_placed_by_its_pose() {
        let mesh = Mesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            normals: vec![DVec3::Z; 3],
            triangles: vec![[0, 1, 2], [2, 1, 0]],
            color: RED,
            world_from_body_rotation: glam::DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
            world_from_body_translation: DVec3::Z,
        };
        let r = collect(&[layer(Content::Mesh(mesh), false)], true);
        assert_eq!(r.mesh[0].len(), 6);
        // x turned a quarter turn about z is y, then lifted by one
        let v = DVec3::from(r.mesh[0][1].position.map(f64::from));
        assert!((v - DVec3::new(0.0, 1.0, 1.0)).length() < 1e-6, "{v}");
        assert_eq!(r.mesh[0][5].position, r.mesh[0][0].position);
    }

    #[test]
    fn the_splat_uniform_reaches_the_farthest_splat_and_holds_the_bits_of_its_count() {
        let s = sight(true);
        let at = |p: DVec3, r: f64| CircleRecord {
            center_radius: f4(p, r),
            normal_tube: f4(DVec3::Z, 1e-4),
            color: 0,
            lod: 0,
            pad: [0, 8],
        };
        let splats: Vec<_> = (0..5).map(|k| at(DVec3::X * f64::from(k), 0.5)).collect();
        let view = s.splat_view(&splats).expect("a view that splats");
        let farthest = (0..5).map(|k| (DVec3::X * f64::from(k) - s.cam.eye).length() + 0.5).fold(0.0, f64::max);
        assert!((f64::from(view.depth[1]) - farthest).abs() < 1e-4, "{} against {farthest}", view.depth[1]);
        // indices 1 to 5 take 3 bits
        assert_eq!(view.bits_width[..3], [3, 640, 360]);
        assert!(s.splat_view(&[]).is_none());
        assert!(sight(false).splat_view(&splats).is_none());
    }
}
