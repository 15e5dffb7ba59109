//! The mouse on the picture: orbit, zoom, pan and reset the camera; in the hopf
//! scene, click on the S² view to add a fiber, drag a base point to move it, and
//! hover a fiber or a base point to highlight the pair.

use super::VersorApp;
use crate::math::hopf;
use crate::render::{Camera, Layout, ViewRect};
use crate::scene::{self, Color, SceneName, params::HopfPattern, params::unit_quat};
use glam::{DVec3, Vec4};
use rayon::prelude::*;

/// Where the ray through target pixel `px` meets the unit sphere (nearest hit).
fn sphere_hit(cam: &Camera, rect: &ViewRect, px: [f32; 2]) -> Option<DVec3> {
    let vp = rect.view_proj(cam);
    let inv = vp.inverse();
    let nx = (px[0] - rect.x) / rect.w * 2.0 - 1.0;
    let ny = 1.0 - (px[1] - rect.y) / rect.h * 2.0;
    let unproject = |z: f32| {
        let v = inv * Vec4::new(nx, ny, z, 1.0);
        (v.truncate() / v.w).as_dvec3()
    };
    let (a, b) = (unproject(0.0), unproject(1.0));
    let d = (b - a).normalize();
    // |a + t d|² = 1
    let bq = a.dot(d);
    let disc = bq * bq - (a.length_squared() - 1.0);
    if disc < 0.0 {
        return None;
    }
    let t = -bq - disc.sqrt();
    (t > 0.0).then(|| (a + d * t).normalize())
}

fn dist2(a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// The points a hovered fiber's circle is searched at: a 48-gon, whose chords stray
/// from the circle by 0.2 % of its radius (under a pixel for a circle 450 px across).
const RING_POINTS: usize = 48;

/// A fiber as the pointer is searched against on the main view.
enum Shape {
    /// A circle, kept whole: its points are projected only when the pointer may be
    /// near it (see [`Ring::farther_than`]).
    Ring(Ring),
    /// A line or a huge circle, clipped to an open polyline: its points on the view
    /// (target pixel, and the tube's radius on the screen there in pixels).
    Path(Vec<[f32; 3]>),
}

/// A fiber's circle in the main view's clip space, `c + cos u · a1 + sin u · a2`
/// (the projection is linear before the divide), and from the eye in the world the
/// same way: enough to bound how near its polygon comes to a pixel, and to project
/// its points, with a few multiply-adds each.
struct Ring {
    clip: [Vec4; 3],
    from_eye: [glam::Vec3; 3],
}

/// The cosines and sines of the turns of a [`RING_POINTS`]-gon, its first point again
/// at the end (exactly, so that the polygon closes).
static RING_TURNS: std::sync::LazyLock<Vec<(f32, f32)>> = std::sync::LazyLock::new(|| {
    let mut turns: Vec<(f32, f32)> = (0..RING_POINTS)
        .map(|k| {
            let (s, c) = (std::f64::consts::TAU * k as f64 / RING_POINTS as f64).sin_cos();
            (c as f32, s as f32)
        })
        .collect();
    turns.push(turns[0]);
    turns
});

impl Ring {
    fn new(circle: &scene::Circle, view_proj: &glam::Mat4, eye: DVec3) -> Self {
        let (u, v) = circle.basis();
        let (c, u, v) = (circle.center.as_vec3(), u.as_vec3(), v.as_vec3());
        let clip = [*view_proj * c.extend(1.0), *view_proj * u.extend(0.0), *view_proj * v.extend(0.0)];
        Self { clip, from_eye: [c - eye.as_vec3(), u, v] }
    }

    /// The [`RING_POINTS`]-gon's points on the view `rect` (as [`Fibers::on_screen`]
    /// places them, leaving out those nearer than the near plane) into `out`.
    fn points(&self, rect: &ViewRect, tube_px: f32, out: &mut Vec<[f32; 3]>) {
        let [c, a1, a2] = self.clip;
        let [e0, e1, e2] = self.from_eye;
        out.clear();
        out.extend(RING_TURNS.iter().filter_map(|&(cos, sin)| {
            let [x, y] = rect.project_clip(c + cos * a1 + sin * a2)?;
            Some([x, y, tube_px / (e0 + cos * e1 + sin * e2).length()])
        }));
    }

    /// Whether every point of the ring's [`RING_POINTS`]-gon, and every chord
    /// between them, lands farther than `within` pixels from target pixel `px` on
    /// the view `rect` (false when that cannot be told: the circle reaches behind
    /// the near plane).
    ///
    /// A point at angle u on the circle scaled by s about its centre (the polygon's
    /// chords lie between s = cos(π/n) and 1) is `s` times the clip columns; its
    /// offset from `px` in pixels is `g(u) / w(u)`, with g = S (xy − p w) linear in
    /// (s cos u, s sin u): g = g0 + s M (cos u, sin u), M's columns g1 and g2. Then
    /// |g| ≥ |g0| − σmax and |g| ≥ s σmin − |g0| (σ the singular values of M),
    /// while 0 < w ≤ w0 + |(w1, w2)|: so the offset is at least the larger bound over
    /// that largest w.
    fn farther_than(&self, rect: &ViewRect, px: [f32; 2], within: f32) -> bool {
        let [c, a1, a2] = self.clip.map(|v| v.as_dvec4());
        // (no `hypot`: its care for overflow costs, and these are pixels and depths)
        let len = |x: f64, y: f64| (x * x + y * y).sqrt();
        let reach_w = len(a1.w, a2.w);
        let (w_min, w_max) = (c.w - reach_w, c.w + reach_w);
        // (`ViewRect::project` drops points so near or nearer than the near plane,
        // and the segment across the gap is searched too)
        if w_min <= 1e-5 || c.z - len(a1.z, a2.z) < 0.0 {
            return false;
        }
        // the pixel in normalized device coordinates, and pixels an NDC unit
        let ndc = [f64::from((px[0] - rect.x) / rect.w) * 2.0 - 1.0, 1.0 - f64::from((px[1] - rect.y) / rect.h) * 2.0];
        let scale = [0.5 * f64::from(rect.w), 0.5 * f64::from(rect.h)];
        let g = |v: glam::DVec4| [scale[0] * (v.x - ndc[0] * v.w), scale[1] * (v.y - ndc[1] * v.w)];
        let (g0, g1, g2) = (g(c), g(a1), g(a2));
        let (a, b, d) = (g1[0].powi(2) + g1[1].powi(2), g1[0] * g2[0] + g1[1] * g2[1], g2[0].powi(2) + g2[1].powi(2));
        let spread = (0.25 * (a - d).powi(2) + b * b).sqrt();
        let sigma_max = (0.5 * (a + d) + spread).sqrt();
        let sigma_min = (0.5 * (a + d) - spread).max(0.0).sqrt();
        let g0_len = len(g0[0], g0[1]);
        let s_min = (std::f64::consts::PI / RING_POINTS as f64).cos();
        let nearest = (g0_len - sigma_max).max(s_min * sigma_min - g0_len);
        // (a margin for the rounding of f32 clip coordinates and pixels)
        nearest / w_max > f64::from(within) * (1.0 + 1e-3) + 0.05
    }
}

/// Screen positions of the fibers and base points, kept while the picture is the same.
#[derive(Default)]
pub(super) struct Cache {
    key: Option<(u64, [f64; 7], (u32, u32))>,
    /// Each fiber as the pointer is searched against on the main view, with what
    /// its points' tube radii on the screen are found from: the eye, and pixels a
    /// unit at unit distance. Made when the pointer is first over the main view
    /// (while S³ spins, that is every frame; so a circle is kept as a circle, its
    /// points projected only when the pointer is near it).
    fibers: Option<Fibers>,
    bases: Vec<Option<[f32; 2]>>,
}

/// The fibers on the main view (see [`Cache`]).
struct Fibers {
    shapes: Vec<Shape>,
    view_proj: glam::Mat4,
    rect: ViewRect,
    eye: DVec3,
    /// The tube's radius on the screen at unit distance from the eye, in pixels.
    tube_px: f32,
}

impl Fibers {
    /// A fiber's point `x` on the view: target pixel, and the tube's radius on
    /// the screen there, in pixels; `None` where nothing is drawn.
    fn on_screen(&self, x: DVec3) -> Option<[f32; 3]> {
        let [px, py] = self.rect.project(&self.view_proj, x)?;
        Some([px, py, self.tube_px / self.eye.distance(x) as f32])
    }
}

impl Cache {
    fn update(&mut self, app: &VersorApp, layout: &Layout, s2: Option<usize>, size: (u32, u32)) {
        let o = &app.orbit;
        let cam_key = [o.target.x, o.target.y, o.target.z, o.azimuth_rad, o.elevation_rad, o.distance, app.time];
        let key = (app.content_generation, cam_key, size);
        if self.key == Some(key) {
            return;
        }
        self.key = Some(key);
        let bases = app.bases.points();
        let turn = scene::hopf_spin(&app.doc.hopf, app.time);
        self.fibers = None;
        self.bases = match s2 {
            Some(k) => {
                let r = &layout.rects[k];
                let cam = Camera::for_view(&app.scene.views[k]);
                let vp = r.view_proj(&cam);
                // only the front half of the sphere can be pointed at
                let eye = cam.eye;
                bases
                    .iter()
                    .map(|b| {
                        let x = turn * *b;
                        if (eye - x).dot(x) > 0.0 { r.project(&vp, x) } else { None }
                    })
                    .collect()
            }
            None => Vec::new(),
        };
    }

    /// Places the fibers on the main view, if not yet done for this picture.
    fn project_fibers(&mut self, app: &VersorApp, layout: &Layout) {
        if self.fibers.is_some() {
            return;
        }
        let p = &app.doc.hopf;
        let bases = app.bases.points();
        let turn = scene::hopf_spin(p, app.time);
        let main = &layout.rects[0];
        let cam = app.orbit.to_camera();
        // pixels a unit at unit distance from the eye
        let focal_px = 0.5 * main.h * main.zoom / (0.5 * cam.fov_y_rad).tan() as f32;
        let mut fibers = Fibers {
            shapes: Vec::new(),
            view_proj: main.view_proj(&cam),
            rect: *main,
            eye: cam.eye,
            tube_px: p.tube_radius as f32 * focal_px,
        };
        let pole = unit_quat(p.pole);
        let reach = scene::hopf_fiber_reach(p);
        let mut shapes = Vec::new();
        // (on the cores side by side: while S³ spins this is every frame's)
        bases
            .par_iter()
            .with_min_len(512)
            .map(|b| {
                let pc = hopf::projected_fiber(turn * *b, pole);
                match scene::clip_projected(&pc, Color::rgb(0, 0, 0), p.tube_radius, reach) {
                    Some(Ok(c)) => Shape::Ring(Ring::new(&c, &fibers.view_proj, fibers.eye)),
                    // (the part of a fading line that shows: its faint ends are no aim)
                    Some(Err(l)) => Shape::Path(l.seen().into_iter().filter_map(|x| fibers.on_screen(x)).collect()),
                    None => Shape::Path(Vec::new()),
                }
            })
            .collect_into_vec(&mut shapes);
        fibers.shapes = shapes;
        self.fibers = Some(fibers);
    }

    fn nearest_base(&self, px: [f32; 2], within: f32) -> Option<usize> {
        self.bases
            .iter()
            .enumerate()
            .filter_map(|(i, b)| b.map(|b| (i, dist2(b, px))))
            .filter(|(_, d)| *d <= within * within)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }

    /// The fiber under pixel `px`: of those whose tube covers it (or passes within
    /// `slack` pixels), the one nearest the eye there, which is the one seen among
    /// many; failing that, the nearest on the screen within `within` pixels.
    fn nearest_fiber(&self, px: [f32; 2], slack: f32, within: f32) -> Option<usize> {
        let fibers = self.fibers.as_ref()?;
        // (on the cores side by side, each keeping the first of equals, as one
        // search in order would)
        let best = fibers
            .shapes
            .par_iter()
            .enumerate()
            .with_min_len(4096)
            .fold(
                || (Found::default(), Vec::with_capacity(RING_POINTS + 1)),
                |(mut found, mut ring_points), (i, shape)| {
                    match shape {
                        Shape::Path(pts) => found.search(i, pts, px, slack, within),
                        Shape::Ring(ring) if ring.farther_than(&fibers.rect, px, within) => {}
                        Shape::Ring(ring) => {
                            ring.points(&fibers.rect, fibers.tube_px, &mut ring_points);
                            found.search(i, &ring_points, px, slack, within);
                        }
                    }
                    (found, ring_points)
                },
            )
            .map(|(found, _)| found)
            .reduce(Found::default, Found::or);
        best.front.or(best.nearest).map(|b| b.0)
    }
}

/// What [`Cache::nearest_fiber`] found so far: the fiber nearest on the screen, with
/// its squared distance, and the one in front whose tube covers the pixel, with its
/// tube's radius there.
#[derive(Default)]
struct Found {
    nearest: Option<(usize, f32)>,
    front: Option<(usize, f32)>,
}

impl Found {
    /// Searches fiber `i`'s points on the screen `pts`.
    fn search(&mut self, i: usize, pts: &[[f32; 3]], px: [f32; 2], slack: f32, within: f32) {
        for w in pts.windows(2) {
            let (d, t) = segment_dist2(px, [w[0][0], w[0][1]], [w[1][0], w[1][1]]);
            if d > within * within {
                continue;
            }
            if self.nearest.is_none_or(|b| d < b.1) {
                self.nearest = Some((i, d));
            }
            let r = w[0][2] + t * (w[1][2] - w[0][2]);
            if d <= (r + slack).powi(2) && self.front.is_none_or(|b| r > b.1) {
                self.front = Some((i, r));
            }
        }
    }

    /// The better of two searches of fibers, `self`'s before `other`'s (of equals,
    /// the first).
    fn or(self, other: Self) -> Self {
        let nearest = match (self.nearest, other.nearest) {
            (Some(a), Some(b)) => Some(if b.1 < a.1 { b } else { a }),
            (a, b) => a.or(b),
        };
        let front = match (self.front, other.front) {
            (Some(a), Some(b)) => Some(if b.1 > a.1 { b } else { a }),
            (a, b) => a.or(b),
        };
        Self { nearest, front }
    }
}

/// The squared distance from `p` to the segment from `a` to `b`, and where along it
/// (0 at `a`, 1 at `b`) the nearest point is.
fn segment_dist2(p: [f32; 2], a: [f32; 2], b: [f32; 2]) -> (f32, f32) {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 > 0.0 { (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (dist2(p, [a[0] + t * ab[0], a[1] + t * ab[1]]), t)
}

/// Makes the hopf pattern an explicit list of points (so that one can be added or
/// moved), keeping every fiber that is shown; false, with the reason in the status
/// line, when there are more than the points pattern takes (it would drop some).
fn explicit_points(app: &mut VersorApp) -> bool {
    if app.doc.hopf.pattern == HopfPattern::Points {
        return true;
    }
    // the points shown, which the nearest-base index a drag starts from refers to
    let max = scene::params::bounds::MAX_POINTS;
    let bases = app.bases.points();
    if bases.len() >= max {
        app.status = Some(format!(
            "a fiber is added or moved in a pattern of fewer than {max} fibers; this one has {} (choose fewer)",
            bases.len()
        ));
        return false;
    }
    app.doc.hopf.points = bases.iter().map(|b| b.to_array()).collect();
    app.doc.hopf.pattern = HopfPattern::Points;
    true
}

/// Keeps the fiber over `base` lit (`hopf.highlight`), or lets it go if it is,
/// saying which in the status line.
fn keep_lit(app: &mut VersorApp, base: DVec3) {
    let b = base.normalize();
    let at = format!("({:.2}, {:.2}, {:.2})", b.x, b.y, b.z);
    let kept = app.kept_lit(b);
    let lit = &mut app.doc.hopf.highlight;
    app.status = Some(if let Some(i) = kept {
        lit.remove(i);
        format!("let go of the fiber over {at}")
    } else if lit.len() < scene::params::bounds::MAX_HIGHLIGHTS {
        lit.push(b.to_array());
        format!("keeping the fiber over {at} lit (click it again to let go)")
    } else {
        format!("at most {} fibers are kept lit", scene::params::bounds::MAX_HIGHLIGHTS)
    });
}

pub(super) fn interact(
    app: &mut VersorApp,
    ui: &egui::Ui,
    response: &egui::Response,
    rect: egui::Rect,
    layout: &Layout,
    ppp: f32,
) {
    let to_px = |p: egui::Pos2| [(p.x - rect.min.x) * ppp, (p.y - rect.min.y) * ppp];
    let size = ((rect.width() * ppp).round() as u32, (rect.height() * ppp).round() as u32);
    let hopf_scene = app.doc.scene == SceneName::Hopf;
    let s2 = if hopf_scene { app.scene.views.iter().position(|v| v.name == "s2") } else { None };
    let mut cache = std::mem::take(&mut app.pick_cache);
    if hopf_scene {
        cache.update(app, layout, s2, size);
    }
    let pointer = response.interact_pointer_pos().or(response.hover_pos()).map(to_px);
    let in_s2 = |px: [f32; 2]| s2.is_some_and(|k| layout.rects[k].contains(px));
    let s2_point = |app: &VersorApp, px: [f32; 2]| -> Option<DVec3> {
        let k = s2?;
        let hit = sphere_hit(&Camera::for_view(&app.scene.views[k]), &layout.rects[k], px)?;
        // undo the spin so the point stays where it was put
        Some(scene::hopf_spin(&app.doc.hopf, app.time).inverse() * hit)
    };
    let shift = ui.input(|i| i.modifiers.shift);
    if response.drag_started_by(egui::PointerButton::Primary)
        && !shift
        && let Some(px) = pointer
        && in_s2(px)
    {
        app.dragging_point = cache.nearest_base(px, 14.0 * ppp);
        if app.dragging_point.is_some() && !explicit_points(app) {
            app.dragging_point = None;
        }
    }
    if let Some(i) = app.dragging_point {
        if let Some(px) = pointer
            && let Some(p) = s2_point(app, px)
            && let Some(slot) = app.doc.hopf.points.get_mut(i)
        {
            *slot = p.to_array();
            app.hover = Some(i);
        }
        if !response.dragged() {
            app.dragging_point = None;
        }
    } else if response.clicked()
        && let Some(px) = pointer
        && in_s2(px)
    {
        if let Some(p) = s2_point(app, px)
            && explicit_points(app)
        {
            let max = scene::params::bounds::MAX_POINTS;
            if app.doc.hopf.points.len() < max {
                app.doc.hopf.points.push(p.to_array());
                app.status = Some(format!("added the fiber over ({:.2}, {:.2}, {:.2})", p.x, p.y, p.z));
            } else {
                app.status = Some(format!("the points pattern holds at most {max} fibers"));
            }
        }
    } else if hopf_scene
        && response.clicked()
        && let Some(px) = pointer
        && let Some(k) = {
            cache.project_fibers(app, layout);
            cache.nearest_fiber(px, ppp, 6.0 * ppp)
        }
        && let Some(base) = app.bases.points().get(k).copied()
    {
        keep_lit(app, base);
    } else {
        if response.dragged_by(egui::PointerButton::Primary) && !shift {
            let d = response.drag_delta();
            app.orbit.orbit(f64::from(d.x), f64::from(d.y));
        }
        if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
            || (response.dragged_by(egui::PointerButton::Primary) && shift)
        {
            let d = response.drag_delta();
            // (the picture's height as drawn: smaller where the main view is zoomed out)
            app.orbit.pan(f64::from(d.x), f64::from(d.y), f64::from(rect.height() * layout.rects[0].zoom));
        }
    }
    if response.hovered() {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        if scroll != 0.0 {
            app.orbit.zoom(f64::from(scroll * 0.003).exp());
        }
        if pinch != 1.0 {
            app.orbit.zoom(f64::from(pinch));
        }
    }
    if response.double_clicked() {
        app.reset_camera();
    }
    if hopf_scene && app.dragging_point.is_none() {
        app.hover = match response.hover_pos().map(to_px) {
            Some(px) if in_s2(px) => cache.nearest_base(px, 10.0 * ppp),
            Some(px) => {
                cache.project_fibers(app, layout);
                cache.nearest_fiber(px, ppp, 6.0 * ppp)
            }
            None => None,
        };
    }
    app.pick_cache = cache;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_through_the_centre_of_the_view_hits_the_near_side_of_the_sphere() {
        let cam = Camera::orbit(DVec3::ZERO, 0.3, 0.4, 3.6);
        let rect = ViewRect::new(10.0, 20.0, 200.0, 150.0);
        let hit = sphere_hit(&cam, &rect, [110.0, 95.0]).unwrap();
        let toward_eye = cam.eye.normalize();
        assert!((hit - toward_eye).length() < 1e-4, "{hit} vs {toward_eye}");
        // and the hit projects back to the pixel it came from
        let back = rect.project(&rect.view_proj(&cam), hit).unwrap();
        assert!(dist2(back, [110.0, 95.0]) < 1e-2);
    }

    #[test]
    fn a_ray_beside_the_sphere_misses() {
        let cam = Camera::orbit(DVec3::ZERO, 0.0, 0.0, 3.6);
        let rect = ViewRect::new(0.0, 0.0, 200.0, 200.0);
        assert!(sphere_hit(&cam, &rect, [2.0, 2.0]).is_none());
    }

    /// Random circles about the origin (some reaching past the eye), seen by an orbit
    /// camera in a 640 × 360 view: for each and random pixels, whether
    /// `Ring::farther_than` said so, and the nearest its projected polygon comes.
    fn rings_and_pixels(
        mut each: impl FnMut(bool, f32),
        mut each_ring: impl FnMut(&[[f32; 2]], &[[f32; 3]], &scene::Circle, DVec3),
    ) {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let rect = ViewRect::new(10.0, 20.0, 640.0, 360.0);
        for k in 0..400 {
            let cam = Camera::orbit(
                DVec3::ZERO,
                rng.random_range(-3.0..3.0),
                rng.random_range(-1.4..1.4),
                4.0 + (k % 5) as f64,
            );
            let vp = rect.view_proj(&cam);
            let mut unit =
                || DVec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let circle = scene::Circle {
                center: unit() * 3.0,
                normal: unit().try_normalize().unwrap_or(DVec3::Z),
                radius: 0.05 + 5.0 * unit().x.abs(),
                color: Color::rgb(0, 0, 0),
                tube_radius: 0.01,
            };
            let ring = Ring::new(&circle, &vp, cam.eye);
            // (the polygon's points projected from the world one by one)
            let pts: Vec<[f32; 2]> = circle.points(RING_POINTS).filter_map(|x| rect.project(&vp, x)).collect();
            let mut from_clip = Vec::new();
            ring.points(&rect, 1.0, &mut from_clip);
            each_ring(&pts, &from_clip, &circle, cam.eye);
            for _ in 0..25 {
                let px = [rng.random_range(0.0..660.0), rng.random_range(0.0..400.0)];
                let nearest =
                    pts.windows(2).map(|w| segment_dist2(px, w[0], w[1]).0.sqrt()).fold(f32::INFINITY, f32::min);
                each(ring.farther_than(&rect, px, 6.0), nearest);
            }
        }
    }

    #[test]
    fn a_ring_passed_over_has_no_point_or_chord_within_reach_of_the_pixel() {
        let (mut passed, mut near) = (0, 0);
        rings_and_pixels(
            |farther, nearest| {
                if farther {
                    passed += 1;
                    assert!(nearest > 6.0, "passed over a ring {nearest} px from the pixel");
                } else if nearest > 6.0 {
                    near += 1;
                }
            },
            |_, _, _, _| {},
        );
        // the bound tells most far rings apart (a bound that never passes one over
        // would hold the assertion above and save nothing)
        assert!(passed > 2 * near, "passed over {passed}; searched {near} that were far");
    }

    #[test]
    fn a_rings_points_from_its_clip_columns_are_its_circles_projected() {
        let mut rings = 0;
        rings_and_pixels(
            |_, _| {},
            |pts, from_clip, circle, eye| {
                assert_eq!(pts.len(), from_clip.len());
                for (k, (p, q)) in pts.iter().zip(from_clip).enumerate() {
                    // (to f32's rounding of points far off the view)
                    let tol = 0.01 + 1e-5 * p[0].abs().max(p[1].abs());
                    assert!(dist2(*p, [q[0], q[1]]) < tol * tol, "point {k}: {p:?} against {q:?}");
                }
                // the tube's radius on the screen: one over the distance from the eye
                let nearest = circle.points(RING_POINTS).map(|x| x.distance(eye)).fold(f64::INFINITY, f64::min);
                let widest = from_clip.iter().map(|q| q[2]).fold(0.0, f32::max);
                if !from_clip.is_empty() && from_clip.len() == RING_POINTS + 1 {
                    assert!((f64::from(widest) * nearest - 1.0).abs() < 1e-4, "{widest} at {nearest}");
                }
                rings += 1;
            },
        );
        assert_eq!(rings, 400);
    }
}
