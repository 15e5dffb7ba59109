//! The mouse on the picture: orbit, zoom, pan and reset the camera; in the hopf
//! scene, click on the S² view to add a fiber, drag a base point to move it, and
//! hover a fiber or a base point to highlight the pair.

use super::VersorApp;
use crate::math::hopf;
use crate::render::{Camera, Layout, ViewRect};
use crate::scene::{self, Color, SceneName, params::HopfPattern, params::unit_quat};
use glam::{DVec3, Vec4};
use rayon::prelude::*;

/// Above this many fibers, hovering does not search them: as many as the software
/// renderer draws in a second, and 1M points to project (22 ms a frame with S³
/// spinning, 9 for 10,000, on 2 cores beside the software renderer).
pub(super) const MAX_HOVER_FIBERS: usize = 20_000;

/// Screen positions of the fibers and base points, kept while the picture is the same.
#[derive(Default)]
pub(super) struct Cache {
    key: Option<(u64, [f64; 7], (u32, u32))>,
    /// Each fiber's points on the main view: target pixel, and the tube's radius on
    /// the screen there in pixels (the larger, the nearer the eye).
    /// Made when the pointer is first over the main view (while S³ spins, that is a
    /// frame's worth of work every frame).
    fibers: Option<Vec<Vec<[f32; 3]>>>,
    bases: Vec<Option<[f32; 2]>>,
}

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

    /// Projects the fibers onto the main view, if not yet done for this picture.
    fn project_fibers(&mut self, app: &VersorApp, layout: &Layout) {
        if self.fibers.is_some() {
            return;
        }
        let p = &app.doc.hopf;
        let bases = app.bases.points();
        let turn = scene::hopf_spin(p, app.time);
        let main = &layout.rects[0];
        let cam = app.orbit.to_camera();
        let vp = main.view_proj(&cam);
        // pixels a unit at unit distance from the eye
        let focal_px = 0.5 * main.h * main.zoom / (0.5 * cam.fov_y_rad).tan() as f32;
        let tube = p.tube_radius as f32;
        let mut fibers = Vec::new();
        if bases.len() <= MAX_HOVER_FIBERS {
            let pole = unit_quat(p.pole);
            let reach = scene::hopf_fiber_reach(p);
            // (on the cores side by side: while S³ spins this is every frame's)
            bases
                .par_iter()
                .with_min_len(512)
                .map(|b| {
                    let pc = hopf::projected_fiber(turn * *b, pole);
                    let on_screen = |x: DVec3| {
                        let [px, py] = main.project(&vp, x)?;
                        Some([px, py, tube * focal_px / cam.eye.distance(x) as f32])
                    };
                    // (one allocation a fiber, of its size: while S³ spins this is
                    // 10,000 fibers' every frame)
                    match scene::clip_projected(&pc, Color::rgb(0, 0, 0), p.tube_radius, reach) {
                        Some(Ok(c)) => {
                            let pts = c.points(48);
                            let mut out = Vec::with_capacity(pts.len());
                            out.extend(pts.filter_map(on_screen));
                            out
                        }
                        Some(Err(l)) => l.points.into_iter().filter_map(on_screen).collect(),
                        None => Vec::new(),
                    }
                })
                .collect_into_vec(&mut fibers);
        }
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
        // (fiber, squared distance on the screen) and (fiber, tube radius on the screen)
        let mut nearest: Option<(usize, f32)> = None;
        let mut front: Option<(usize, f32)> = None;
        for (i, pts) in self.fibers.iter().flatten().enumerate() {
            for w in pts.windows(2) {
                let (d, t) = segment_dist2(px, [w[0][0], w[0][1]], [w[1][0], w[1][1]]);
                if d > within * within {
                    continue;
                }
                if nearest.is_none_or(|b| d < b.1) {
                    nearest = Some((i, d));
                }
                let r = w[0][2] + t * (w[1][2] - w[0][2]);
                if d <= (r + slack).powi(2) && front.is_none_or(|b| r > b.1) {
                    front = Some((i, r));
                }
            }
        }
        front.or(nearest).map(|b| b.0)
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
}
