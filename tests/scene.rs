//! Scene invariants on the plain data: fibers on S³ over their base points, exact
//! circles, linking, torus radii, grid orthogonality, gimbal lock flags, parameters.

mod common;

use common::gauss_linking_integral;
use glam::{DQuat, DVec3};
use std::f64::consts::PI;
use versor::math::euler::{self, EulerSequence};
use versor::math::{hopf, s3};
use versor::scene::{self, Circle, Content, Polyline, Scene, SceneDoc, SceneName};

fn circles<'a>(scene: &'a Scene, view: &str, path: &str) -> &'a [Circle] {
    match scene.layer(view, path).map(|l| &l.content) {
        Some(Content::Circles(c)) => c,
        other => panic!("{view}/{path}: expected circles, got {other:?}"),
    }
}

fn doc(name: &str, sets: &[&str]) -> SceneDoc {
    let mut d = SceneDoc::load(name).unwrap();
    for s in sets {
        d.set(s).unwrap();
    }
    d
}

#[test]
fn every_scene_and_preset_builds_deterministically() {
    let mut names: Vec<String> = SceneName::ALL.iter().map(|n| n.as_str().to_owned()).collect();
    names.extend(scene::params::PRESETS.iter().map(|p| p.name.to_owned()));
    for name in names {
        let d = doc(&name, &[]);
        for t in [0.0, 1.3, 7.9] {
            let a = scene::build(&d, t);
            let b = scene::build(&d, t);
            assert_eq!(a, b, "{name} at t = {t}");
            assert!(!a.layers.is_empty() && !a.description.is_empty() && !a.title.is_empty());
            // sorted output: layers by (view, path), scalars by name
            let mut scalars = a.scalars.clone();
            scalars.sort_by(|x, y| x.name.cmp(&y.name));
            assert_eq!(scalars, a.scalars);
            // nothing huge reaches a consumer
            for l in &a.layers {
                match &l.content {
                    Content::Circles(cs) => {
                        for c in cs {
                            assert!(c.radius.is_finite() && c.radius <= scene::MAX_CIRCLE_RADIUS, "{name}: {c:?}");
                            assert!((c.normal.length() - 1.0).abs() < 1e-9);
                        }
                    }
                    Content::Polylines(ls) => {
                        for p in ls.iter().flat_map(|l| &l.points) {
                            assert!(p.is_finite() && p.length() < 100.0, "{name}/{}: {p:?}", l.path);
                        }
                    }
                    _ => {}
                }
            }
        }
    }
}

/// Inverse stereographic projection of a scene point back to S³.
fn lift(x: DVec3) -> DQuat {
    s3::unproject(x, s3::DEFAULT_POLE)
}

#[test]
fn hopf_fibers_lie_over_their_base_points() {
    for pattern in ["latitudes", "random", "great-circle"] {
        let d = doc("hopf", &[&format!("hopf.pattern={pattern}"), "hopf.count=200"]);
        let s = scene::build(&d, 0.0);
        let bases = scene::hopf_base_points(&d.hopf);
        let cs = circles(&s, "world", "fibers/circles");
        let lines = match s.layer("world", "fibers/lines").map(|l| &l.content) {
            Some(Content::Polylines(l)) => l.len(),
            _ => 0,
        };
        assert_eq!(cs.len() + lines, bases.len());
        // map each circle back to S³: every point is a unit quaternion whose Hopf image
        // is one base point, the same all the way round
        for c in cs {
            let first = hopf::hopf(lift(c.point(0.0)));
            assert!(bases.iter().any(|b| (*b - first).length() < 1e-9), "{pattern}: {first:?} is no base point");
            for k in 0..12 {
                let q = lift(c.point(k as f64 * 0.52));
                assert!((q.length() - 1.0).abs() < 1e-12);
                assert!((hopf::hopf(q) - first).length() < 1e-9, "{pattern}: h is not constant on a fiber");
            }
            // a projected great circle: plane through the origin, r² = 1 + |c|²
            assert!(c.center.dot(c.normal).abs() < 1e-9);
            assert!((c.radius * c.radius - 1.0 - c.center.length_squared()).abs() < 1e-8 * c.radius * c.radius);
        }
    }
}

#[test]
fn fiber_samples_keep_the_chord_error_under_the_tube() {
    let d = doc("hopf", &["hopf.pattern=random", "hopf.count=300"]);
    let s = scene::build(&d, 0.0);
    for c in circles(&s, "world", "fibers/circles") {
        let n = c.adaptive_samples();
        let pts = c.sample(n);
        assert_eq!(pts.len(), n + 1);
        assert!((pts[0] - pts[n]).length() < 1e-12, "closed strip");
        for w in pts.windows(2) {
            let mid = (w[0] + w[1]) * 0.5;
            let sagitta = c.radius - (mid - c.center).length();
            assert!(sagitta <= c.tube_radius * 0.1 + 1e-12, "chord error {sagitta} vs tube {}", c.tube_radius);
        }
    }
}

#[test]
fn fibers_over_a_latitude_form_the_predicted_torus() {
    // For h(q) = q k q*, the z component of h is w² + z² − x² − y², so the fibers over
    // latitude z = c are |(w, z)|² = a² = (1 + c)/2, |(x, y)|² = b² = (1 − c)/2.
    // Projected from −1: a torus about the z axis with R = 1/b = √(2/(1 − c)) and
    // r = a/b = √((1 + c)/(1 − c)).
    for lat_deg in [-60.0_f64, -20.0, 0.0, 35.0, 70.0] {
        let d =
            doc("hopf", &["hopf.pattern=latitudes", &format!("hopf.latitudes_deg=[{lat_deg}]"), "hopf.per_ring=12"]);
        let s = scene::build(&d, 0.0);
        let c = lat_deg.to_radians().sin();
        let big_r = (2.0 / (1.0 - c)).sqrt();
        let small_r = ((1.0 + c) / (1.0 - c)).sqrt();
        for circle in circles(&s, "world", "fibers/circles") {
            for k in 0..16 {
                let x = circle.point(k as f64 * 0.39);
                let rho = x.x.hypot(x.y);
                let off = ((rho - big_r).powi(2) + x.z * x.z).sqrt() - small_r;
                assert!(off.abs() < 1e-9, "lat {lat_deg}: off the torus by {off}");
            }
        }
    }
}

#[test]
fn the_hopf_link_preset_links_once() {
    let s = scene::build(&doc("hopf-link", &[]), 0.0);
    let cs = circles(&s, "world", "fibers/circles");
    assert_eq!(cs.len(), 2);
    let lk = gauss_linking_integral(&cs[0].sample(600), &cs[1].sample(600));
    assert!((lk.abs() - 1.0).abs() < 0.01, "linking number {lk}");
    // the scene counts it itself, the same, for the circles it draws (oriented as
    // drawn); and again while S³ spins, and for the first two of a random pattern
    let counted = |s: &scene::Scene| s.scalars.iter().find(|v| v.name == "hopf/linking_number").map(|v| v.value);
    assert_eq!(counted(&s), Some(lk.round()));
    let spinning = doc("hopf-link", &["hopf.spin_deg_per_s=40"]);
    assert_eq!(counted(&scene::build(&spinning, 2.7)), Some(lk.round()));
    assert_eq!(counted(&scene::build(&doc("hopf", &["hopf.pattern=\"random\""]), 0.0)), Some(lk.round()));
    // one fiber: nothing to count
    assert_eq!(
        counted(&scene::build(&doc("hopf", &["hopf.pattern=\"points\"", "hopf.points=[[0, 0, 1]]"]), 0.0)),
        None
    );
    // and two concentric unlinked circles give 0: the integral can fail
    let far = Circle { center: DVec3::new(10.0, 0.0, 0.0), ..cs[0] };
    assert!(gauss_linking_integral(&cs[0].sample(300), &far.sample(300)).abs() < 0.01);
}

#[test]
fn spin_moves_fibers_and_keeps_them_fibers() {
    let d = doc("hopf", &["hopf.spin_deg_per_s=30"]);
    let (a, b) = (scene::build(&d, 0.0), scene::build(&d, 1.0));
    assert!(a.animated);
    assert_ne!(circles(&a, "world", "fibers/circles"), circles(&b, "world", "fibers/circles"));
    for c in circles(&b, "world", "fibers/circles") {
        let h0 = hopf::hopf(lift(c.point(0.0)));
        assert!((hopf::hopf(lift(c.point(2.0))) - h0).length() < 1e-9);
    }
    assert!(!scene::build(&doc("hopf", &[]), 0.0).animated);
}

/// Distance from x to a circle, and the circle's unit tangent nearest x.
fn near(c: &Circle, x: DVec3) -> (f64, DVec3) {
    let d = x - c.center;
    let in_plane = d - c.normal * d.dot(c.normal);
    let radial = in_plane.normalize();
    ((c.center + radial * c.radius - x).length(), c.normal.cross(radial))
}

#[test]
fn the_camera_stands_back_from_many_random_fibers() {
    // the tubes that pass within half the camera's distance from it: they look twice
    // as thick as at the target and more (thinned, but still across the picture)
    let near_the_eye = |count: u32| {
        let scene = scene::build(&doc("hopf", &["hopf.pattern=random", &format!("hopf.count={count}")]), 0.0);
        let v = &scene.views[0];
        let eye = v.target + v.eye_direction.normalize() * v.eye_distance;
        let near = circles(&scene, "world", "fibers/circles").iter().filter(|c| near(c, eye).0 < v.eye_distance / 2.0);
        near.count()
    };
    let (few, many) = (near_the_eye(1000), near_the_eye(100_000));
    // (at 16, a thousand put 9 there and a hundred thousand 681; at 74, 26)
    assert!(few > 0 && many < 10 * few, "{few} of 1,000 near the eye, {many} of 100,000");
}

#[test]
fn a_highlighted_fiber_is_the_fiber_over_its_base_point_seen_whole() {
    // two base points, the second +z, whose fiber runs through the projection pole
    // −1 and so is a line
    let sets = ["hopf.highlight=[[0, 1.2, 1.6], [0, 0, 1]]", "hopf.tube_radius=0.04"];
    let d = doc("nested-tori", &sets);
    let s = scene::build(&d, 0.0);
    let base = DVec3::new(0.0, 0.6, 0.8);
    let lit = circles(&s, "world", "fibers/highlighted");
    assert_eq!(lit.len(), 1, "one circle and one line");
    // on S³ over its base point: every point of it maps to the base by the Hopf map
    for x in lit[0].sample(64) {
        let q = s3::unproject(x, s3::DEFAULT_POLE);
        assert!((hopf::hopf(q) - base).length() < 1e-9, "{x} is over {}", hopf::hopf(q));
    }
    assert!((lit[0].tube_radius - 0.04 * 1.8).abs() < 1e-12, "thicker: {}", lit[0].tube_radius);
    let layer = |path| s.layer("world", path).unwrap_or_else(|| panic!("{path}"));
    assert!(layer("fibers/highlighted").show_hidden && layer("fibers/highlighted_lines").show_hidden);
    let Some(Content::Points(p)) = s.layer("s2", "base_points/highlighted").map(|l| &l.content) else {
        panic!("the base points")
    };
    assert!((p[0].position - base).length() < 1e-12 && (p[1].position - DVec3::Z).length() < 1e-12);
    // the plain fibers are as without it
    let plain = scene::build(&doc("nested-tori", &sets[1..]), 0.0);
    assert_eq!(s.layer("world", "fibers/circles"), plain.layer("world", "fibers/circles"));
    // and a tube radius set on the built scene is the one a build gives
    let mut thin = s.clone();
    scene::set_hopf_tube_radius(&mut thin, 0.01);
    let mut d2 = d.clone();
    d2.set("hopf.tube_radius=0.01").unwrap();
    assert_eq!(thin, scene::build(&d2, 0.0));
}

#[test]
fn fibers_that_run_off_far_are_cut_beyond_the_camera() {
    // near the projection pole a fiber is a huge circle or a line, drawn as its part
    // in a ball; from a camera standing back, an end well within it would show (the
    // ends at 9 showed, from 74, around the bundle)
    for count in [1000u32, 100_000] {
        let s = scene::build(&doc("hopf", &["hopf.pattern=random", &format!("hopf.count={count}")]), 0.0);
        let d = s.views[0].eye_distance;
        let Some(Content::Polylines(lines)) = s.layer("world", "fibers/lines").map(|l| &l.content) else {
            assert_eq!(count, 1000, "100,000 random fibers have some through or near the pole");
            continue;
        };
        for l in lines {
            let (a, b) = (l.points[0], *l.points.last().unwrap());
            let closed = (a - b).length() < 1e-6;
            assert!(closed || a.length().min(b.length()) > 1.4 * d, "{count}: ends at {a} and {b}, the camera at {d}");
        }
    }
}

#[test]
fn the_grid_legend_names_the_families_shown_in_their_colours() {
    let names = |sets: &[&str]| {
        let s = scene::build(&doc("s3-grid", sets), 0.0);
        // every entry's colour is the colour its family is drawn in
        for (name, color) in &s.legend {
            let shown = s.layers.iter().filter(|l| l.path.starts_with(name.as_str())).any(|l| match &l.content {
                scene::Content::Circles(c) => c.iter().all(|c| c.color == *color),
                scene::Content::Points(p) => p.iter().all(|p| p.color == *color),
                scene::Content::Polylines(p) => p.iter().all(|p| p.color == *color),
                _ => false,
            });
            assert!(shown, "{name} is not drawn in its legend colour");
        }
        s.legend.into_iter().map(|(n, _)| n).collect::<Vec<_>>()
    };
    assert_eq!(names(&[]), ["parallels", "meridians", "hypermeridians", "crossings"]);
    assert_eq!(names(&["s3-grid.meridians=false", "s3-grid.crossings=false"]), ["parallels", "hypermeridians"]);
}

#[test]
fn grid_families_cross_at_right_angles() {
    let s = scene::build(&doc("s3-grid", &["s3-grid.density=3"]), 0.0);
    let fams = [circles(&s, "world", "parallels/circles"), circles(&s, "world", "meridians/circles")];
    let lines: &[Polyline] = match s.layer("world", "hypermeridians/lines").map(|l| &l.content) {
        Some(Content::Polylines(l)) => l,
        other => panic!("hypermeridians should be lines through the origin: {other:?}"),
    };
    for l in lines {
        let dir = (l.points[1] - l.points[0]).normalize();
        assert!(l.points[0].cross(dir).length() < 1e-9, "through the origin");
    }
    let Some(Content::Points(points)) = s.layer("world", "crossings").map(|l| &l.content) else { panic!() };
    assert!(!points.is_empty());
    for p in points {
        let x = p.position;
        let mut tangents = Vec::new();
        for fam in fams {
            let (d, t) = fam.iter().map(|c| near(c, x)).min_by(|a, b| a.0.total_cmp(&b.0)).unwrap();
            assert!(d < 1e-9, "crossing {x:?} is {d} from the nearest circle");
            tangents.push(t);
        }
        let hyper = lines
            .iter()
            .map(|l| {
                let dir = (l.points[1] - l.points[0]).normalize();
                ((x - l.points[0]).cross(dir).length(), dir)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        assert!(hyper.0 < 1e-9);
        tangents.push(hyper.1);
        for i in 0..3 {
            for j in i + 1..3 {
                assert!(tangents[i].dot(tangents[j]).abs() < 1e-9, "families {i} and {j} not orthogonal at {x:?}");
            }
        }
    }
}

#[test]
fn gimbal_lock_is_flagged_exactly_where_it_belongs() {
    for seq in EulerSequence::all() {
        let lock: f64 = if seq.is_proper() { 0.0 } else { 90.0 };
        for (middle, locked) in [(lock, true), (lock + 1.0, true), (lock + 5.0, false), (lock - 30.0, false)] {
            let d =
                doc("gimbal", &[&format!("gimbal.sequence={seq}"), &format!("gimbal.angles_deg=[40, {middle}, -25]")]);
            let s = scene::build(&d, 0.0);
            let flagged = s.notes.iter().any(|n| n.contains("gimbal lock"));
            assert_eq!(flagged, locked, "{seq} middle {middle}");
            let dist = s.scalars.iter().find(|x| x.name == "lock/distance_deg").unwrap().value;
            assert!((dist - (middle - lock).abs()).abs() < 1e-9, "{seq}: distance {dist} at {middle}");
            // the warning on the rig names the two axes that line up: the sequence's
            // first and third letters, one letter twice in a proper sequence
            let warning = s.layers.iter().find_map(|l| match &l.content {
                Content::Labels(ls) => ls.iter().find(|x| x.text.starts_with("GIMBAL LOCK")).map(|x| x.text.clone()),
                _ => None,
            });
            assert_eq!(warning.is_some(), (middle - lock).abs() <= 1.0 + 1e-9, "{seq} middle {middle}");
            if let Some(w) = warning {
                let letters: Vec<String> = seq.to_string().to_uppercase().chars().map(String::from).collect();
                if seq.is_proper() {
                    assert!(w.contains(&format!("(both {})", letters[0])), "{seq}: {w}");
                } else {
                    let named = |a: &str| w.contains(&format!(" {a} ")) || w.contains(&format!(" {a}:"));
                    assert!(named(&letters[0]) && named(&letters[2]) && !named(&letters[1]), "{seq}: {w}");
                }
            }
        }
        // the rig's geometric distance agrees with the Euler definition in range
        let a = [0.4, if seq.is_proper() { 1.1 } else { 0.7 }, -0.2];
        let geo = scene::gimbal_lock_distance(seq, a);
        assert!((geo - euler::distance_to_lock(seq, a[1])).abs() < 1e-12, "{seq}");
    }
}

#[test]
fn the_lock_demo_passes_through_lock() {
    let d = doc("gimbal-lock-ypr", &[]);
    let period = d.gimbal.period_s;
    let dists: Vec<f64> = (0..=200)
        .map(|k| {
            let s = scene::build(&d, k as f64 * period / 200.0);
            s.scalars.iter().find(|x| x.name == "lock/distance_deg").unwrap().value
        })
        .collect();
    assert!(dists.iter().cloned().fold(f64::INFINITY, f64::min) < 1.0);
    assert!(dists[0] > 60.0);
}

#[test]
fn the_out_of_lock_demo_turns_the_body_about_the_axis_lock_lost() {
    use versor::math::quat;
    use versor::scene::{Arrow, GIMBAL_OUT_OF_LOCK_STEPS as STEPS};
    let steps_of = |u: f64| STEPS.iter().rposition(|s| u >= *s).unwrap();
    for seq in EulerSequence::all() {
        let lock: f64 = if seq.is_proper() { 0.0 } else { 90.0 };
        for middle in [lock + 50.0, lock - 50.0] {
            let d = doc(
                "gimbal",
                &[
                    &format!("gimbal.sequence={seq}"),
                    &format!("gimbal.angles_deg=[40, {middle}, -25]"),
                    "gimbal.demo=\"out-of-lock\"",
                    "gimbal.period_s=10",
                ],
            );
            let names = scene::gimbal_angle_names(seq);
            let at = |u: f64| {
                let s = scene::build(&d, u * 10.0);
                let value = |name: &str| s.scalars.iter().find(|x| x.name == name).unwrap().value;
                let angles: [f64; 3] = std::array::from_fn(|k| value(&format!("euler/{}_deg", names[k])).to_radians());
                let arrows: Vec<Arrow> = match &s.layer("world", "rig/lost_axis").expect("the arrow's layer").content {
                    Content::Arrows(a) => a.clone(),
                    other => panic!("{other:?}"),
                };
                (euler::from_euler(seq, angles), angles, value("lock/distance_deg"), arrows, s)
            };
            // at lock: the outer and inner axles (the rig's own, drawn) in line, and
            // the arrow across all three of them
            let (q_lock, _, dist, arrows, s) = at(STEPS[1]);
            assert!(dist < 1e-9, "{seq} {middle}: {dist}° from lock");
            let axles: Vec<DVec3> = match &s.layer("world", "rig/axles").unwrap().content {
                Content::Polylines(ls) => ls.iter().map(|l| (l.points[1] - l.points[0]).normalize()).collect(),
                other => panic!("{other:?}"),
            };
            assert!(axles[0].cross(axles[2]).length() < 1e-9, "{seq}: outer and inner axes in line at lock");
            let lost = arrows[0].vector.normalize();
            for a in &axles {
                assert!(lost.dot(*a).abs() < 1e-9, "{seq} {middle}: the lost axis {lost} across the axle {a}");
            }
            let rel_axis = |q: DQuat| {
                let r = q * q_lock.conjugate();
                let r = if r.w < 0.0 { -r } else { r };
                (DVec3::new(r.x, r.y, r.z), quat::angle_between(q, q_lock).to_degrees())
            };
            let mut last: Option<(DQuat, [f64; 3])> = None;
            for k in 0..=800 {
                let u = f64::from(k) / 800.0 * 0.999_999;
                let (q, angles, dist, arrows, _) = at(u);
                let step = steps_of(u);
                assert_eq!(!arrows.is_empty(), (1..=4).contains(&step), "{seq}: the arrow at u = {u}");
                let (axis, turned) = rel_axis(q);
                match step {
                    // yaw, then roll, at lock: the body about the outer axis only
                    1 | 2 => {
                        assert!(dist < 1e-9);
                        assert!(axis.cross(axles[0]).length() < 1e-9, "{seq} u = {u}: turned about {axis}");
                    }
                    // the quarter turn: the rings move and the body does not
                    3 => assert!(turned < 1e-9, "{seq} {middle} u = {u}: the body moved {turned}°"),
                    // out of lock: about the lost axis, the way the arrow points
                    4 => {
                        assert!(axis.cross(lost).length() < 1e-9, "{seq} {middle} u = {u}: turned about {axis}");
                        assert!(
                            turned < 1e-9 || axis.dot(lost) > 0.0,
                            "{seq} {middle} u = {u}: turned against the arrow"
                        );
                        assert!((dist - turned).abs() < 1e-6, "{seq}: {dist}° from lock after a {turned}° turn");
                    }
                    _ => {}
                }
                // no jump: every step eases in and out
                if let Some((q0, a0)) = last {
                    assert!(quat::angle_between(q0, q).to_degrees() < 2.0, "{seq} {middle} u = {u}: the body jumps");
                    for i in 0..3 {
                        assert!(
                            (angles[i] - a0[i]).abs().to_degrees() < 2.0,
                            "{seq} {middle} u = {u}: angle {i} jumps"
                        );
                    }
                }
                last = Some((q, angles));
            }
            // the end of the way out, 35° from lock; and the loop closes
            let (q_out, _, dist, _, _) = at(STEPS[5]);
            assert!((dist - 35.0).abs() < 1e-6 && (rel_axis(q_out).1 - 35.0).abs() < 1e-6, "{seq}: {dist}");
            let (start, end) = (at(0.0).0, at(0.999_999).0);
            assert!(quat::angle_between(start, end) < 1e-6);
            // the quarter turn's end: the outer and inner angles a quarter turn off
            let (_, turned, _, _, _) = at(STEPS[4]);
            let (_, at_lock, _, _, _) = at(STEPS[1]);
            for i in [0, 2] {
                assert!(((turned[i] - at_lock[i]).abs().to_degrees() - 90.0).abs() < 1e-9, "{seq}: angle {i}");
            }
        }
    }
}

#[test]
fn double_cover_turns_q_into_minus_q() {
    let d = doc("double-cover", &[]);
    let t = d.double_cover.period_s;
    let w = |time: f64| scene::build(&d, time).scalars.iter().find(|s| s.name == "q/w").unwrap().value;
    assert!((w(0.0) - 1.0).abs() < 1e-12);
    assert!((w(t / 2.0) + 1.0).abs() < 1e-12, "after 360°, q = −1");
    assert!((w(t * 0.999_999) - 1.0).abs() < 1e-9, "after 720°, q is back");
}

/// Asserts that `point` is inside the S³ inset as the renderer's camera draws it (its
/// own projection: glam's look-at and perspective), near its edge.
fn near_the_inset_edge(s: &Scene, point: DVec3) {
    let view = s.views.iter().find(|v| v.name == "s3").unwrap();
    let clip = versor::render::Camera::for_view(view).view_proj(1.25) * point.as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    assert!(ndc.x.abs() < 0.9 && ndc.y.abs() < 0.9 && ndc.x.abs().max(ndc.y.abs()) > 0.6, "{ndc:?}");
}

#[test]
fn an_inset_marks_plus_or_minus_q_where_it_went_off_view() {
    let d = doc("double-cover", &["double-cover.axis=[1,0,0]"]);
    let labels = |time: f64| -> Vec<scene::Label> {
        let s = scene::build(&d, time);
        s.layers
            .iter()
            .find_map(|l| match &l.content {
                Content::Labels(ls) if l.view == "s3" && l.path == "labels" => Some(ls.clone()),
                _ => None,
            })
            .expect("the inset's labels")
    };
    // turned 36° about x: q = (cos 18°, sin 18°, 0, 0), which projects from −1 to
    // (sin 18° / (1 + cos 18°), 0, 0) = 0.158 x, and −q to −sin 18° / (1 − cos 18°)
    // = −6.31 x, past the inset's edge (2.2 from its middle)
    let at_36 = labels(d.double_cover.period_s / 20.0);
    let q = at_36.iter().find(|l| l.text == "q").expect("q named where it is");
    assert!((q.position.x - 0.1584).abs() < 1e-3 && q.position.y.abs() < 1e-9, "{:?}", q.position);
    let minus = at_36.iter().find(|l| l.text.starts_with("−q")).expect("−q marked");
    assert_eq!(minus.text, "−q at |x| = 6.3");
    // marked on its way out, along −x, inside the inset near its edge
    let s = scene::build(&d, d.double_cover.period_s / 20.0);
    let Some(Content::Points(marks)) = s.layer("s3", "off_view").map(|l| &l.content) else { panic!("no marks") };
    assert_eq!(marks.len(), 1);
    let mark = marks[0].position;
    assert!(mark.x < -1.0 && mark.y.abs() < 1e-9 && mark.z.abs() < 1e-9, "{mark:?}");
    assert!((minus.position - mark).truncate().length() < 1e-9, "the label stands on the mark");
    near_the_inset_edge(&s, mark);
    // at the start q = 1 and −q is the pole itself
    let at_0 = labels(0.0);
    assert!(at_0.iter().any(|l| l.text == "−q at ∞ (the pole)"), "{at_0:?}");
    // turned 180°, q = i and −q = −i both project onto the unit sphere: both named there
    let at_180 = labels(d.double_cover.period_s / 4.0);
    let names: Vec<&str> = at_180.iter().map(|l| l.text.as_str()).collect();
    assert_eq!(names, ["q", "−q"]);
    // the rig's inset marks −q where q's fiber leaves it: a point of the fiber, the
    // great circle of S³ through q and q k (so through −q), found again from its image
    let d = doc("gimbal", &["gimbal.sequence=ZYX", "gimbal.angles_deg=[30, 10, 20]"]);
    let s = scene::build(&d, 0.0);
    let q = euler::from_euler("ZYX".parse().unwrap(), [30f64.to_radians(), 10f64.to_radians(), 20f64.to_radians()]);
    assert!(s3::project(-q, s3::DEFAULT_POLE).length() > 5.0, "−q far out");
    let Some(Content::Points(marks)) = s.layer("s3", "off_view").map(|l| &l.content) else { panic!("no marks") };
    assert_eq!(marks.len(), 1);
    let p = s3::unproject(marks[0].position, s3::DEFAULT_POLE);
    let qk = q * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
    let off_plane = p - q * p.dot(q) - qk * p.dot(qk);
    assert!(off_plane.length() < 1e-9, "the mark is off the fiber by {}", off_plane.length());
    near_the_inset_edge(&s, marks[0].position);
    // and as the demonstrations play, the mark glides: no jump from one side of the
    // inset to the other between frames (as one did when Euler vs slerp came to rest
    // at the identity, −q at the pole)
    for name in ["euler-vs-slerp", "gimbal-lock-ypr"] {
        let d = doc(name, &[]);
        let mark = |t: f64| match scene::build(&d, t).layer("s3", "off_view").map(|l| &l.content) {
            Some(Content::Points(p)) => p.first().map(|p| p.position),
            _ => None,
        };
        let frames = 800;
        let mut last = None;
        for k in 0..=frames {
            let t = d.gimbal.period_s * f64::from(k) / f64::from(frames);
            let now = mark(t);
            if let (Some(a), Some(b)) = (last, now) {
                let step: DVec3 = b - a;
                assert!(step.length() < 0.3, "{name}: the mark jumped {:.2} at t = {t:.3}", step.length());
            }
            last = now;
        }
    }
}

#[test]
fn the_belt_is_one_smooth_surface_shaded_with_its_own_normals() {
    let d = doc("double-cover", &[]);
    for time in [0.0, 1.3, d.double_cover.period_s * 0.3] {
        let s = scene::build(&d, time);
        let belt = s
            .layers
            .iter()
            .find_map(|l| match &l.content {
                Content::Mesh(m) if l.path == "belt" => Some(m),
                _ => None,
            })
            .expect("a belt");
        let (p, n) = (belt.world_positions(), belt.world_normals());
        // where triangles meet, their normals agree (no facets): one normal per place,
        // checked at the places the corners share
        let mut at: Vec<(DVec3, DVec3)> = Vec::new();
        for (pos, nrm) in p.iter().zip(&n) {
            assert!((nrm.length() - 1.0).abs() < 1e-9, "unit normals");
            match at.iter().find(|(q, _)| q.distance(*pos) < 1e-12) {
                Some((_, m)) => assert!(m.dot(*nrm) > 1.0 - 1e-9, "t = {time}: two normals at {pos}"),
                None => at.push((*pos, *nrm)),
            }
        }
        for t in &belt.triangles {
            let [a, b, c] = t.map(|i| i as usize);
            let flat = (p[b] - p[a]).cross(p[c] - p[a]).normalize();
            for (k, others) in [(a, [b, c]), (b, [c, a]), (c, [a, b])] {
                // on the side the winding faces (the renderer turns it for the back) …
                assert!(flat.dot(n[k]) > 0.0, "t = {time}: a normal against its triangle's winding");
                // … and square to the surface: to the edges leaving the corner, up to
                // the curvature of a rail over one step (a normal that leaves out the
                // twist's tilt is 47° off at the edges by the end of the turn)
                for o in others {
                    let e = (p[o] - p[k]).normalize();
                    assert!(n[k].dot(e).abs() < 0.1, "t = {time}: normal {:.3} along an edge", n[k].dot(e));
                }
            }
        }
        let mut centroids: Vec<[i64; 3]> = belt
            .triangles
            .iter()
            .map(|t| {
                let c = t.iter().map(|&i| p[i as usize]).sum::<DVec3>() / 3.0;
                [c.x, c.y, c.z].map(|x| (x * 1e6).round() as i64)
            })
            .collect();
        let count = centroids.len();
        centroids.sort_unstable();
        centroids.dedup();
        assert_eq!(centroids.len(), count, "t = {time}: a triangle drawn twice");
    }
}

#[test]
fn subgroups_scene_obeys_the_helical_law() {
    let d = doc("subgroups", &["subgroups.pitch=0.2"]);
    for k in 0..10 {
        let s = scene::build(&d, k as f64 * 0.37);
        let get = |n: &str| s.scalars.iter().find(|x| x.name == n).unwrap().value;
        assert!((get("rise/helical") - 0.2 * get("turn/helical_deg").to_radians()).abs() < 1e-12);
    }
}

#[test]
fn subgroups_joints_stand_on_the_floor_clear_of_their_supports_and_on_them() {
    use versor::scene::Content;
    let d = doc("subgroups", &[]);
    for k in 0..48 {
        let s = scene::build(&d, k as f64 * 6.0 / 48.0);
        let mesh = |path: &str| match &s.layer("world", path).unwrap().content {
            Content::Mesh(m) => m.world_positions(),
            _ => panic!("{path} is not a mesh"),
        };
        let Content::Polylines(axes) = &s.layer("world", "axes").unwrap().content else { panic!("axes") };
        // the prismatic slider, on the rail's line, between its two posts
        let slider = mesh("joints/1_link");
        let posts: Vec<_> =
            axes.iter().filter(|p| p.points.len() == 2 && (p.points[1] - p.points[0]).normalize().z > 0.99).collect();
        let rail =
            axes.iter().find(|p| p.points.len() == 2 && (p.points[1] - p.points[0]).normalize().x > 0.99).unwrap();
        let (back, front) = (rail.points[0].x, rail.points[1].x);
        let near = |x: f64| {
            posts.iter().any(|p| (p.points[1].x - x).abs() < 1e-9 && (p.points[1].y - rail.points[0].y).abs() < 1e-9)
        };
        assert!(near(back) && near(front), "t #{k}: the rail's ends stand on posts");
        let (lo, hi) = slider.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.x), hi.max(p.x)));
        assert!(
            lo > back + 0.05 && hi < front - 0.05,
            "t #{k}: the slider spans {lo}..{hi}, the posts stand at {back}, {front}"
        );
        // every base stands on the floor, the planar joint's table on four legs that do
        let Content::Polylines(floor) = &s.layer("world", "floor").unwrap().content else { panic!("floor") };
        let floor_z = floor[0].points[0].z;
        assert!(floor.iter().flat_map(|l| &l.points).all(|p| p.z == floor_z), "a flat floor");
        let lowest = |path: &str| mesh(path).iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
        for i in [0, 1, 2, 3, 5] {
            let gap = lowest(&format!("joints/{i}_base")) - floor_z;
            assert!((0.0..0.02).contains(&gap), "t #{k}: base {i} is {gap} above the floor");
        }
        let table = lowest("joints/4_base");
        let legs = posts.iter().filter(|p| p.points[0].z == floor_z && (p.points[1].z - table).abs() < 1e-9).count();
        assert_eq!(legs, 4, "t #{k}: the table's legs");
        // the ball joint's link turns about the ball's centre and reaches into it
        let Content::Points(balls) = &s.layer("world", "joints/ball").unwrap().content else { panic!("ball") };
        let [ball] = balls.as_slice() else { panic!("one ball") };
        let arm = mesh("joints/5_link");
        let nearest = arm.iter().map(|p| p.distance(ball.position)).fold(f64::INFINITY, f64::min);
        assert!(nearest < ball.radius, "t #{k}: the arm's nearest corner is {nearest} from the ball's centre");
    }
}

#[test]
fn frames_of_a_gyro_run_in_order_or_not_are_the_scenes_built_alone() {
    let d = doc("gyro", &["gyro.rate_hz=200"]);
    let frames = scene::Frames::new(&d);
    for t in [0.0, 0.5, 3.0, 7.25, 7.25, 20.0, 25.0, 1.0, 2.0] {
        assert!(frames.at(t) == scene::build(&d, t), "t = {t}");
    }
}

#[test]
fn gyro_error_grows() {
    let d = doc("gyro", &[]);
    let err = |t: f64| scene::build(&d, t).scalars.iter().find(|x| x.name == "gyro/error_deg").unwrap().value;
    assert_eq!(err(0.0), 0.0);
    let e: Vec<f64> = (0..=20).map(|k| err(k as f64)).collect();
    assert!(e[0] == 0.0 && e[5] > 0.0 && e[10] > e[5] && e[20] > e[10], "{e:?}");
    let quiet = doc("gyro", &["gyro.noise_deg_per_s=0", "gyro.bias_deg_per_s=[0, 0, 0]"]);
    assert!(scene::build(&quiet, 20.0).scalars.iter().find(|x| x.name == "gyro/error_deg").unwrap().value < 1e-9);
}

#[test]
fn a_scene_files_camera_places_the_main_view_and_nothing_else() {
    let text = "scene = \"gimbal\"\n[camera]\nazimuth_deg = 90\nelevation_deg = 30\ndistance = 12\n";
    let with = scene::build(&SceneDoc::from_toml(text, "c.toml").unwrap(), 0.0);
    let without = scene::build(&SceneDoc::load("gimbal").unwrap(), 0.0);
    let main = &with.views[0];
    // the eye 30° above the xy plane, over +y
    let d = main.eye_direction.normalize();
    let want = glam::DVec3::new(0.0, 30f64.to_radians().cos(), 0.5);
    assert!((d - want).length() < 1e-12 && main.eye_distance == 12.0, "{d} {}", main.eye_distance);
    assert_eq!(main.target, without.views[0].target);
    // the insets and what is drawn are the scene's own
    assert_eq!(with.views[1..], without.views[1..]);
    assert_eq!(with.layers, without.layers);
    // --set changes a [camera] there is
    let mut d = SceneDoc::from_toml(text, "c.toml").unwrap();
    d.set("camera.distance=6").unwrap();
    assert_eq!(scene::build(&d, 0.0).views[0].eye_distance, 6.0);
    // a key left out (or every key: no [camera]) keeps the scene's own
    let own = &without.views[0];
    let own_dir = own.eye_direction.normalize();
    let mut stepped = SceneDoc::load("gimbal").unwrap();
    stepped.set("camera.distance=20").unwrap();
    let partial = SceneDoc::from_toml("scene = \"gimbal\"\n[camera]\ndistance = 20\n", "c.toml").unwrap();
    for d in [&stepped, &partial] {
        let v = &scene::build(d, 0.0).views[0];
        assert!(v.eye_distance == 20.0 && v.eye_direction == own.eye_direction, "{v:?}");
    }
    // the elevation alone: the scene's own azimuth kept, 10° up
    let high = SceneDoc::from_toml("scene = \"gimbal\"\n[camera]\nelevation_deg = 10\n", "c.toml").unwrap();
    let v = &scene::build(&high, 0.0).views[0];
    let (d, flat_own) = (v.eye_direction, glam::DVec3::new(own_dir.x, own_dir.y, 0.0).normalize());
    assert!((d.z - 10f64.to_radians().sin()).abs() < 1e-12 && v.eye_distance == own.eye_distance, "{d}");
    assert!((glam::DVec3::new(d.x, d.y, 0.0).normalize() - flat_own).length() < 1e-12, "{d} {flat_own}");
    // a target: what the main view looks at moves there, seen from the scene's own side
    let mut looked = SceneDoc::load("gimbal").unwrap();
    looked.set("camera.target=[0, 0, 1.5]").unwrap();
    let from_file = SceneDoc::from_toml("scene = \"gimbal\"\n[camera]\ntarget = [0, 0, 1.5]\n", "c.toml").unwrap();
    for d in [&looked, &from_file] {
        let v = &scene::build(d, 0.0).views[0];
        assert_eq!(v.target, glam::DVec3::new(0.0, 0.0, 1.5));
        assert!(v.eye_direction == own.eye_direction && v.eye_distance == own.eye_distance, "{v:?}");
    }
    // an unknown key, a bad value, a distance out of range: refused, the key named
    for (bad, says) in [
        ("[camera]\ntarget = [0, 25, 0]\n", "c.toml:3:10: camera.target: 25 is outside ±24"),
        ("[camera]\ntarget = [0, 0]\n", "c.toml:3:10: invalid length 2, expected an array of 3 numbers"),
        ("[camera]\ntarget = [0, nan, 0]\n", "camera.target: NaN is outside ±24"),
        ("[camera]\nazimuth_deg = 1\nelevation_deg = 1\ndistance = 5\nfov = 3\n", "fov"),
        ("[camera]\nelevation_deg = 91\n", "c.toml:3:17: camera.elevation_deg = 91 is outside [-90, 90]"),
        ("[camera]\nelevation_deg = -90.5\n", "camera.elevation_deg = -90.5 is outside [-90, 90]"),
        ("[camera]\ndistance = 0\n", "distance"),
    ] {
        let e = SceneDoc::from_toml(&format!("scene = \"hopf\"\n{bad}"), "c.toml").unwrap_err().0;
        assert!(e.contains(says), "{bad}: {e}");
    }
    let e = SceneDoc::load("gimbal").unwrap().set("camera.fov=6").unwrap_err().0;
    assert!(e.contains("unknown key \"fov\"") && e.contains("azimuth_deg, distance, elevation_deg, target"), "{e}");
    let mut d = SceneDoc::load("gimbal").unwrap();
    assert!(d.set("camera.distance=1e9").is_err() && d.camera.is_none(), "a refused --set leaves no [camera]");
}

#[test]
fn a_scene_file_s_moment_is_read_bounded_and_written_back() {
    let doc =
        SceneDoc::from_toml("scene = \"gimbal\"\ntime_s = 2.5\n[gimbal]\ndemo = \"into-lock\"\n", "t.toml").unwrap();
    assert_eq!(doc.time_s, Some(2.5));
    // written back as it was read, by the window's Ctrl+S
    assert_eq!(SceneDoc::from_toml(&doc.to_scene_file("saved"), "saved").unwrap(), doc);
    assert!(doc.to_scene_file("").contains("time_s = 2.5\n"));
    for (bad, says) in [
        ("time_s = 1e10\n", "t.toml:2:1: time_s = 1e10 is outside ±1e9 seconds"),
        ("time_s = nan\n", "time_s = NaN is outside"),
        ("time_s = \"3\"\n", "t.toml:2:10: invalid type: string \"3\", expected a number"),
    ] {
        let e = SceneDoc::from_toml(&format!("scene = \"gimbal\"\n{bad}"), "t.toml").unwrap_err().0;
        assert!(e.contains(says), "{bad}: {e}");
    }
}

#[test]
fn parameters_refuse_bad_input_with_the_place_named() {
    let mut d = SceneDoc::load("hopf").unwrap();
    let e = d.set("hopf.cont=5").unwrap_err().0;
    assert!(e.contains("--set hopf.cont=5") && e.contains("unknown key \"cont\"") && e.contains("count"), "{e}");
    let e = d.set("hopf.count=lots").unwrap_err().0;
    assert!(e.contains("hopf.count=lots"), "{e}");
    d.set("hopf.pattern=random").unwrap();
    let e = d.set("hopf.count=300000").unwrap_err().0;
    assert!(e.contains("200000"), "{e}");
    let e = d.set("hopf.pattern=spiral").unwrap_err().0;
    assert!(e.contains("spiral"), "{e}");
    let e = d.set("nope.x=1").unwrap_err().0;
    assert!(e.contains("unknown scene"), "{e}");
    // a name mistyped: the one it most likely meant, where one is near
    for (typed, meant) in [("hopff", "hopf"), ("belt", "belt-trick"), ("Nested_Tori", "nested-tori")] {
        let e = SceneDoc::load(typed).unwrap_err().0;
        assert!(e.contains(&format!("unknown scene {typed:?} (did you mean {meant}?)")), "{e}");
    }
    let e = SceneDoc::load("torus").unwrap_err().0;
    assert!(!e.contains("did you mean"), "{e}");
    let e = d.set("hopf.cont=5").unwrap_err().0;
    assert!(e.contains("unknown key \"cont\" for hopf (did you mean hopf.count?)"), "{e}");
    let e = d.set("hpf.count=5").unwrap_err().0;
    assert!(e.contains("unknown scene \"hpf\" (did you mean hopf?)"), "{e}");
    let e = d.set("hopf.pattern=Random").unwrap_err().0;
    assert!(e.ends_with("`random`, `points` (did you mean random?)"), "{e}");
    let e = SceneDoc::from_toml("scene = \"hpof\"\n", "m.toml").unwrap_err().0;
    assert!(e.starts_with("m.toml:1:9: unknown variant `hpof`") && e.ends_with("(did you mean hopf?)"), "{e}");
    // in a file too: a field mistyped (toml lists the fields and guesses none), in a
    // table, at the top and in [camera]; a preset named as the scene
    for (file, says) in [
        ("[hopf]\ncont = 3\n", "m.toml:3:1: unknown field `cont`"),
        ("[hopf]\ncont = 3\n", "`highlight` (did you mean count?)"),
        ("titel = \"x\"\n", "(did you mean title?)"),
        ("[hopff]\ncount = 3\n", "m.toml:2:2: unknown field `hopff`"),
        ("[hopff]\ncount = 3\n", "(did you mean hopf?)"),
        ("[camera]\ndistanse = 3\n", "(did you mean distance?)"),
    ] {
        let e = SceneDoc::from_toml(&format!("scene = \"hopf\"\n{file}"), "m.toml").unwrap_err().0;
        assert!(e.contains(says), "{file}: {e}");
    }
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\nsomething = 3\n", "m.toml").unwrap_err().0;
    assert!(!e.contains("did you mean"), "{e}");
    let e = SceneDoc::from_toml("scene = \"gimbal-lock-ypr\"\n", "m.toml").unwrap_err().0;
    assert!(e.starts_with("m.toml:1:9: unknown variant `gimbal-lock-ypr`"), "{e}");
    assert!(e.contains("(gimbal-lock-ypr is a preset, not a scene: its file says `scene = \"gimbal\"`, and `versor scenes gimbal-lock-ypr --toml` prints"), "{e}");
    // (a preset's name as another key's value is no preset meant)
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\npattern = \"hopf-link\"\n", "m.toml").unwrap_err().0;
    assert!(!e.contains("is a preset"), "{e}");
    let e = d.set("count=3").unwrap_err().0;
    assert!(e.contains("SCENE.KEY=VALUE"), "{e}");
    let e = d.set("gimbal.sequence=ZZY").unwrap_err().0;
    assert!(e.contains("invalid Euler sequence"), "{e}");
    let e = d.set("gimbal.sequence=ypr").unwrap_err().0;
    assert!(e.contains("\"ypr\" (yaw, pitch, roll is ZYX: a sequence names axes, not angles)"), "{e}");
    let e = d.set("hopf.pole=[0,0,0,0]").unwrap_err().0;
    assert!(e.contains("hopf.pole"), "{e}");
    // numbers as a reader names them: a whole number, a range above 0
    let e = d.set("hopf.count=2.5").unwrap_err().0;
    assert!(e.ends_with("floating point `2.5`, expected a whole number, 0 or more"), "{e}");
    let e = d.set("hopf.count=-1").unwrap_err().0;
    assert!(e.ends_with("integer `-1`, expected a whole number, 0 or more"), "{e}");
    let e = d.set("hopf.count=5000000000").unwrap_err().0;
    assert!(e.ends_with("integer `5000000000`, expected a whole number up to 4294967295"), "{e}");
    let e = d.set("hopf.tube_radius=2").unwrap_err().0;
    assert!(e.contains("hopf.tube_radius = 2 is outside (0, 1]"), "{e}");
    // a key of a few names given a number or a list: the names it could be
    let e = d.set("hopf.pattern=3").unwrap_err().0;
    let patterns = "expected one of `latitudes`, `great-circle`, `random`, `points`";
    assert!(e.ends_with(&format!("invalid type: integer `3`, {patterns}")), "{e}");
    let e = d.set("gimbal.demo=[1]").unwrap_err().0;
    assert!(e.ends_with("expected one of `none`, `into-lock`, `out-of-lock`, `interpolate`"), "{e}");
    // a list, a table or a quoted string that does not parse says why, rather than that
    // it is a string where none was expected
    for (bad, why) in [
        ("hopf.points=[[1,0,0],[0,1,0]", "unclosed array"),
        ("hopf.points=[[1,0,0],[0,1,x]]", "string values must be quoted"),
        ("hopf.points={a=1", "unclosed inline table"),
        ("hopf.pattern=\"random", "invalid basic string"),
        ("hopf.pattern='random", "invalid literal string"),
    ] {
        let e = d.set(bad).unwrap_err().0;
        assert!(e.starts_with(&format!("--set {bad}: not a TOML value: {why}")), "{e}");
    }
    let deep = format!("hopf.points={}{}", "[".repeat(10_000), "]".repeat(10_000));
    let e = d.set(&deep).unwrap_err().0;
    assert!(e.contains("not a TOML value: cannot recurse further") && e.len() < 300, "{e}");
    // a list of the wrong length says both lengths, whichever way it is wrong (serde's
    // own said "expected fewer elements in array" for a long one)
    for (bad, says) in [
        ("hopf.pole=[1, 0, 0]", "invalid length 3, expected an array of 4 numbers"),
        ("gimbal.angles_deg=[1, 2, 3, 4]", "invalid length 4, expected an array of 3 numbers"),
        ("hopf.points=[[1, 0, 0], [0, 1, 0, 0, 0]]", "invalid length 5, expected an array of 3 numbers"),
        ("hopf.highlight=[[1, 0]]", "invalid length 2, expected an array of 3 numbers"),
        ("camera.target=[0, 0, 0, 0]", "invalid length 4, expected an array of 3 numbers"),
        ("exp-map.axis=[1, \"a\", 3]", "invalid type: string \"a\", expected a number"),
        ("s3-grid.left_axis=3", "invalid type: integer `3`, expected an array of 3 numbers"),
    ] {
        let e = d.set(bad).unwrap_err().0;
        assert!(e.ends_with(says), "{bad}: {e}");
    }
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\npoints = [[1, 0, 0, 0]]\n", "p.toml").unwrap_err().0;
    assert_eq!(e, "p.toml:3:11: invalid length 4, expected an array of 3 numbers");
    // a number with a fraction where a whole number goes: as short as it was typed,
    // not the 329 characters of its decimals
    let e = d.set("hopf.per_ring=5e-324").unwrap_err().0;
    assert!(e.ends_with("invalid type: floating point `5e-324`, expected a whole number, 0 or more"), "{e}");
    let e = d.set("hopf.count=2.5e-7").unwrap_err().0;
    assert!(e.ends_with("floating point `2.5e-7`, expected a whole number, 0 or more"), "{e}");
    // a bare list of numbers (as a shell passes `--set gimbal.angles_deg=30,20,10`)
    // where the key holds a list
    let mut g = SceneDoc::load("gimbal").unwrap();
    g.set("gimbal.angles_deg=30,20,10").unwrap();
    assert_eq!(g.gimbal.angles_deg, [30.0, 20.0, 10.0]);
    g.set("gimbal.to_deg=1 2 3").unwrap();
    assert_eq!(g.gimbal.to_deg, [1.0, 2.0, 3.0]);
    g.set("camera.target=0,0,1.5").unwrap();
    assert_eq!(g.camera.and_then(|c| c.target), Some([0.0, 0.0, 1.5]));
    let e = g.set("gimbal.angles_deg=30,20").unwrap_err().0;
    assert!(e.ends_with("invalid length 2, expected an array of 3 numbers"), "{e}");
    let e = g.set("gimbal.angles_deg=a,b,c").unwrap_err().0;
    assert!(e.ends_with("invalid type: string \"a,b,c\", expected an array of 3 numbers"), "{e}");
    // (a name stays a name)
    g.set("gimbal.sequence=zyx").unwrap();
    assert_eq!(g.gimbal.sequence, "zyx");
    // values that parse change the document
    d.set("hopf.pattern=random").unwrap();
    d.set("hopf.points=[[0, 0, 1]]").unwrap();
    assert_eq!(d.hopf.points, vec![[0.0, 0.0, 1.0]]);
    // `1e4` for a whole number: TOML's float, taken where the key holds whole numbers
    d.set("hopf.count=1e4").unwrap();
    assert_eq!(d.hopf.count, 10_000);
    d.set("hopf.seed=3e0").unwrap();
    assert_eq!(d.hopf.seed, 3);
    // and in a scene file, as on the command line
    let f = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 1e3\nper_ring = 12.0\n", "w.toml").unwrap();
    assert_eq!((f.hopf.count, f.hopf.per_ring), (1000, 12));
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 1e10\n", "w.toml").unwrap_err().0;
    assert_eq!(e, "w.toml:3:9: invalid value: floating point `1e10`, expected a whole number up to 4294967295");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 1e300\n", "w.toml").unwrap_err().0;
    assert_eq!(e, "w.toml:3:9: invalid value: floating point `1e300`, expected a whole number up to 4294967295");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = inf\n", "w.toml").unwrap_err().0;
    assert_eq!(e, "w.toml:3:9: invalid type: floating point `inf`, expected a whole number, 0 or more");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = -2.0\n", "w.toml").unwrap_err().0;
    assert_eq!(e, "w.toml:3:9: invalid value: floating point `-2`, expected a whole number, 0 or more");
    let e = SceneDoc::from_toml("scene = \"s3-grid\"\n[s3-grid]\ndensity = 2.5\n", "w.toml").unwrap_err().0;
    assert_eq!(e, "w.toml:3:11: invalid type: floating point `2.5`, expected a whole number, 0 or more");
    // a seed up to what a TOML file can hold again (its integers are signed 64-bit)
    d.set("hopf.seed=9223372036854775807").unwrap();
    let e = d.set("hopf.seed=1e19").unwrap_err().0;
    assert!(e.ends_with("floating point `1e19`, expected a whole number up to 9223372036854775807"), "{e}");
    let mut saved = SceneDoc::from_toml(&d.to_scene_file("saved"), "saved.toml").unwrap();
    assert_eq!(saved.hopf.seed, i64::MAX.unsigned_abs());
    saved.set("hopf.count=2e5").unwrap();
    assert_eq!(saved.hopf.count, 200_000);
    // scene files: line and column
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 3\nbogus = 1\n", "x.toml").unwrap_err().0;
    assert!(e.starts_with("x.toml:4:1:"), "{e}");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = \"three\"\n", "y.toml").unwrap_err().0;
    assert!(e.starts_with("y.toml:3:9:"), "{e}");
    let e = SceneDoc::from_toml("scene = \"torus\"\n", "z.toml").unwrap_err().0;
    assert!(e.starts_with("z.toml:1:9:"), "{e}");
    let e = SceneDoc::from_toml("scene = 3\n", "u.toml").unwrap_err().0;
    assert!(e.starts_with("u.toml:1:9: invalid type: integer `3`, expected one of `hopf`, `s3-grid`"), "{e}");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\npattern = [1]\n", "u.toml").unwrap_err().0;
    assert!(e.starts_with("u.toml:3:11: invalid type: sequence, expected one of `latitudes`"), "{e}");
    let e = SceneDoc::from_toml("scene = \"gimbal\"\n[gimbal]\ndemo = \"out-of-lock\"\n", "u.toml").unwrap();
    assert_eq!(e.gimbal.demo, versor::scene::params::GimbalDemo::OutOfLock);
    // a date where a number goes (toml reads it as a date-time)
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 1979-05-27\n", "t.toml").unwrap_err().0;
    assert_eq!(e, "t.toml:3:9: invalid type: date-time `1979-05-27`, expected a whole number, 0 or more");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = { a = 1 }\n", "t.toml").unwrap_err().0;
    assert!(e.starts_with("t.toml:3:9: invalid type: map,"), "{e}");
    // a key or a table given twice: which
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 3\ncount = 4\n", "d.toml").unwrap_err().0;
    assert_eq!(e, "d.toml:4:1: duplicate key `count`: it is given twice");
    let e = SceneDoc::from_toml("scene = \"hopf\"\n[hopf]\ncount = 3\n[hopf]\n", "d.toml").unwrap_err().0;
    assert_eq!(e, "d.toml:4:2: duplicate key `hopf`: it is given twice");
    let e = SceneDoc::from_toml("scene = [\n", "w.toml").unwrap_err().0;
    assert!(e.starts_with("w.toml:"), "{e}");
    // values that parse but break a bound: the line and column of the value too
    let cases = [
        ("scene = \"gimbal\"\n[gimbal]\nsequence = \"ZZY\"\n", "v.toml:3:12: gimbal.sequence"),
        ("scene = \"hopf\"\n[hopf]\npoints = [[1, 2, 3],\n  [0, 0, 0]]\n", "v.toml:4:3: hopf.points[1]"),
        ("scene = \"hopf\"\nhopf = { tube_radius = -1 }\n", "v.toml:2:24: hopf.tube_radius"),
        ("scene = \"gyro\"\n\n[gyro]\nrate_hz = 1e6\n", "v.toml:3:2: gyro:"),
        (
            "scene = \"hopf\"\n[camera]\nazimuth_deg = 0\nelevation_deg = 10\ndistance = 0.1\n",
            "v.toml:5:12: camera.distance",
        ),
        (
            "scene = \"hopf\"\n[camera]\nazimuth_deg = 0\nelevation_deg = 95\ndistance = 5\n",
            "v.toml:4:17: camera.elevation_deg",
        ),
    ];
    for (text, want) in cases {
        let e = SceneDoc::from_toml(text, "v.toml").unwrap_err().0;
        assert!(e.starts_with(want), "{e}");
    }
    let e = SceneDoc::load("torus").unwrap_err().0;
    assert!(e.contains("hopf") && e.contains("belt-trick"), "{e}");
    // a folder is no one scene: loading one says which commands take it
    let e = SceneDoc::load("assets").unwrap_err().0;
    assert!(
        e.starts_with("assets: is a folder, not a scene file") && e.contains("versor record --scene assets -o DIR/")
    );
}

#[test]
fn every_parameter_has_one_help_line_and_every_help_line_a_parameter() {
    use versor::scene::params::{PARAMETER_HELP, parameter_help};
    let mut keys = Vec::new();
    for name in SceneName::ALL {
        for (k, _) in SceneDoc::new(name).parameters() {
            assert!(parameter_help(name, &k).is_some_and(|h| !h.is_empty()), "{name}.{k} has no help");
            keys.push(format!("{name}.{k}"));
        }
    }
    keys.sort();
    let listed: Vec<String> = PARAMETER_HELP.iter().map(|(k, _)| (*k).to_owned()).collect();
    assert_eq!(listed, keys, "the table is sorted and holds exactly the parameters");
}

#[test]
fn every_preset_is_reachable_by_its_name() {
    use versor::scene::params::PRESETS;
    for p in PRESETS {
        // a preset named like a scene would be shadowed by the scene's defaults
        assert!(SceneName::parse(p.name).is_none(), "preset {} has a scene's name", p.name);
        let loaded = SceneDoc::load(p.name).unwrap();
        let own = SceneDoc::from_toml(p.text, p.name).unwrap();
        assert_eq!(loaded, own, "{} loads its own file", p.name);
    }
}

/// Every key of every scene set, one at a time, to values a person might type (or
/// mistype): each is refused with a message naming the key, or builds a scene whose
/// geometry is finite and bounded at any time — never a panic, never a NaN.
#[test]
fn any_single_parameter_value_is_refused_or_builds_finite_geometry() {
    const VALUES: &[&str] = &[
        "-1",
        "0",
        "1",
        "2",
        "3",
        "7",
        "90",
        "-90",
        "89.99999999",
        "360",
        "4096",
        "5000",
        "1e30",
        "1e308",
        "-1e308",
        "1e-320",
        "nan",
        "inf",
        "-inf",
        "\"\"",
        "zzz",
        "[]",
        "[0, 0, 0]",
        "[0, 0, 0, 0]",
        "[1e308, 1e308, 1e308]",
        "[1e308, -1e308, 1e308, 1e308]",
        "[1e-310, 0, 0]",
        "[[0, 0, 1]]",
        "[[1e-300, 0, 0]]",
        "[[0, 0, 0]]",
        "[[1e308, 1e308, 0]]",
        "[-90, 90]",
        "[90, 90, 90, 90]",
        "true",
        "random",
        "points",
        "great-circle",
        "XYZ",
        "ZXZ",
        "extrinsic",
    ];
    let finite = |name: &str, v: DVec3| assert!(v.is_finite() && v.length() < 1e6, "{name}: {v:?}");
    // each scene as it starts, and the hopf scene in each pattern (a key such as
    // hopf.points only matters in its own)
    let mut bases: Vec<SceneDoc> = SceneName::ALL.iter().map(|s| SceneDoc::new(*s)).collect();
    for pattern in ["points", "random", "great-circle"] {
        bases.push(doc("hopf", &[&format!("hopf.pattern={pattern}")]));
    }
    for base in bases {
        let scene = base.scene;
        for (key, _) in base.parameters() {
            for value in VALUES {
                let set = format!("{}.{key}={value}", scene.as_str());
                let mut d = base.clone();
                match d.set(&set) {
                    Err(e) => assert!(e.0.contains(&key), "{set}: the message names the key: {}", e.0),
                    Ok(()) => {
                        for t in [0.0, 3.7, 1e7] {
                            let name = format!("{set} at t = {t}");
                            let s = std::panic::catch_unwind(|| scene::build(&d, t))
                                .unwrap_or_else(|_| panic!("{name}: the build panicked"));
                            for l in &s.layers {
                                match &l.content {
                                    Content::Circles(cs) => cs.iter().for_each(|c| {
                                        finite(&name, c.center);
                                        assert!(c.radius.is_finite() && c.radius <= scene::MAX_CIRCLE_RADIUS, "{name}");
                                        assert!((c.normal.length() - 1.0).abs() < 1e-9, "{name}: {c:?}");
                                        assert!(c.tube_radius.is_finite() && c.tube_radius >= 0.0, "{name}");
                                    }),
                                    Content::Polylines(ls) => {
                                        ls.iter().flat_map(|l| &l.points).for_each(|p| finite(&name, *p));
                                    }
                                    Content::Points(ps) => ps.iter().for_each(|p| finite(&name, p.position)),
                                    Content::Arrows(a) => a.iter().for_each(|a| {
                                        finite(&name, a.origin);
                                        finite(&name, a.vector);
                                    }),
                                    Content::Mesh(m) => {
                                        m.positions.iter().chain(&m.normals).for_each(|p| finite(&name, *p));
                                        finite(&name, m.world_from_body_translation);
                                        let q = m.world_from_body_rotation;
                                        assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-9, "{name}: {q:?}");
                                    }
                                    Content::Labels(ls) => ls.iter().for_each(|l| finite(&name, l.position)),
                                }
                            }
                            assert!(s.scalars.iter().all(|x| x.value.is_finite()), "{name}: {:?}", s.scalars);
                        }
                    }
                }
            }
        }
    }
}

/// The number that starts `s` (digits, a point, an exponent), if any.
fn leading_number(s: &str) -> Option<f64> {
    let end = s.find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-')).unwrap_or(s.len());
    s[..end].trim_end_matches('.').parse().ok()
}

#[test]
fn the_ranges_the_help_lines_state_are_the_ones_enforced() {
    use versor::scene::params::PARAMETER_HELP;
    let mut checked = 0;
    for (full, help) in PARAMETER_HELP {
        let (scene, key) = full.split_once('.').unwrap();
        let mut doc = SceneDoc::load(scene).unwrap();
        // (the fiber count bounds the fibers built, so it needs a pattern that reads it)
        if scene == "hopf" {
            doc.set("hopf.pattern=random").unwrap();
        }
        let current: toml::Value = doc
            .parameters()
            .into_iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| toml::from_str::<toml::Table>(&format!("v = {v}")).unwrap()["v"].clone())
            .unwrap();
        // a value for the key: every element of an array, an integer where it is one
        let integer = matches!(&current, toml::Value::Integer(_))
            || matches!(&current, toml::Value::Array(a) if a.first().is_some_and(toml::Value::is_integer));
        let value = |v: f64| {
            let one = if integer { format!("{}", v as i64) } else { format!("{v:?}") };
            match &current {
                toml::Value::Array(a) => format!("[{}]", vec![one; a.len()].join(", ")),
                _ => one,
            }
        };
        let accepts = |v: f64| doc.clone().set(&format!("{full}={}", value(v))).is_ok();
        let step = |v: f64| if integer { 1.0 } else { v.abs().max(1e-3) * 0.01 };
        let mut ranges = Vec::new();
        if let Some(i) = help.find("within ±") {
            let x = leading_number(&help[i + "within ±".len()..]).unwrap();
            ranges.push((-x, x));
        }
        if let Some(i) = help.find(" to ") {
            let before = help[..i].rsplit([' ', ',', '(']).next().unwrap_or("");
            if let (Some(a), Some(b)) = (leading_number(before), leading_number(&help[i + 4..])) {
                ranges.push((a, b));
            }
        }
        if let (Some(i), false) = (help.find("at most "), matches!(current, toml::Value::Array(_))) {
            let x = leading_number(&help[i + "at most ".len()..]).unwrap();
            ranges.push((f64::NEG_INFINITY, x));
        }
        for (lo, hi) in ranges {
            assert!(accepts(hi), "{full} = {} is refused, its help says {help:?}", value(hi));
            assert!(!accepts(hi + step(hi)), "{full} = {} is taken, its help says {help:?}", value(hi + step(hi)));
            if lo.is_finite() {
                assert!(accepts(lo), "{full} = {} is refused, its help says {help:?}", value(lo));
                assert!(!accepts(lo - step(lo)), "{full} = {} is taken, its help says {help:?}", value(lo - step(lo)));
            }
            checked += 1;
        }
    }
    // the rates, angles, periods, pitch, tube radii, noise, fiber count and density
    assert!(checked >= 17, "only {checked} ranges read from the help lines");
}

#[test]
fn the_exp_map_traces_the_turn_through_the_ball() {
    use versor::math::{quat, so3};
    for (axis, start_deg) in [
        ([1.0, 0.6, 0.8], [0.0, 0.0, 90.0]),
        ([0.0, 0.0, 2.0], [0.0, 0.0, 0.0]),
        ([0.3, -0.5, 1.0], [170.0, 20.0, -40.0]),
        ([1.0, 0.0, 0.0], [180.0, 0.0, 0.0]),
    ] {
        let d = doc("exp-map", &[&format!("exp-map.axis={axis:?}"), &format!("exp-map.start_deg={start_deg:?}")]);
        let n = DVec3::from_array(axis).normalize();
        let phi0 = DVec3::from_array(start_deg) * PI / 180.0;
        let r0 = so3::exp(phi0);
        let s = scene::build(&d, 0.0);
        let Some(Content::Polylines(lines)) = s.layer("world", "path").map(|l| &l.content) else { panic!("a path") };
        let path = &lines[0].points;
        for (k, p) in path.iter().enumerate() {
            // in the ball, and on the turn: exp(φ) R₀⁻¹ is a rotation about n
            assert!(p.length() <= PI + 1e-12, "{axis:?} {start_deg:?}: |φ| = {}", p.length());
            let turn = so3::exp(*p) * r0.transpose();
            assert!((turn * n - n).length() < 1e-12, "{axis:?} {start_deg:?}: point {k} off the turn");
            // one unbroken curve: no jump across the ball inside it
            if k > 0 {
                assert!((*p - path[k - 1]).length() < 0.05, "{axis:?} {start_deg:?}: a jump at {k}");
            }
        }
        // its ends: the two rotation vectors of one half-turn, opposite on the surface
        let (a, b) = (path[0], path[path.len() - 1]);
        assert!((a.length() - PI).abs() < 1e-12 && (a + b).length() < 1e-12, "{axis:?} {start_deg:?}: {a} {b}");
        // through the identity a one-parameter subgroup is a straight line along n
        if start_deg == [0.0; 3] {
            assert!(path.iter().all(|p| p.cross(n).length() < 1e-12));
        }
        // rotation vectors added are another path, shown only where they differ; a
        // curved path's ends are joined by a diameter
        assert_eq!(s.layer("world", "naive").is_some(), phi0.cross(n).length() > 1e-9);
        match s.layer("world", "half_turn/diameter").map(|l| &l.content) {
            Some(Content::Polylines(d)) => assert_eq!(d[0].points, [a, b]),
            None => assert!(phi0.cross(n).length() <= 1e-9),
            other => panic!("{other:?}"),
        }
        // now: φ(t) = log(exp(2π t/T n) R₀), composed independently with matrices
        for t in [0.0, 2.5, 7.0] {
            let s = scene::build(&d, t);
            let Some(Content::Points(now)) = s.layer("world", "now/point").map(|l| &l.content) else { panic!() };
            let phi = now[0].position;
            let want = so3::exp(n * (std::f64::consts::TAU * t / d.exp_map.period_s)) * r0;
            assert!(so3::exp(phi).abs_diff_eq(want, 1e-12) && phi.length() <= PI + 1e-12, "t = {t}");
            assert!((phi - quat::to_rotvec(quat::from_matrix(want))).length() < 1e-9 || phi.length() > PI - 1e-9);
            // rotation vectors added: the grey body is exp(φ₀ + s n), as far from R(t) as
            // the plot says (0 at the start)
            let s_rad = std::f64::consts::TAU * t / d.exp_map.period_s;
            match s.layer("body", "added").map(|l| &l.content) {
                Some(Content::Mesh(m)) => {
                    let added = so3::exp(phi0 + n * s_rad);
                    assert!(quat::to_matrix(m.world_from_body_rotation).abs_diff_eq(added, 1e-12), "t = {t}");
                    let off = s.scalars.iter().find(|x| x.name == "log/added_off_deg").unwrap().value;
                    assert!((off.to_radians() - so3::distance(added, want)).abs() < 1e-9, "t = {t}: {off}°");
                    assert!(t > 0.0 || off.abs() < 1e-9);
                }
                None => assert!(phi0.cross(n).length() <= 1e-9, "a grey body where φ₀ + t n differs"),
                other => panic!("{other:?}"),
            }
            // on S³, ±q lie on the drawn great circle of the turn and are q's of R(t)
            let Some(Content::Points(qs)) = s.layer("s3", "q").map(|l| &l.content) else { panic!() };
            for p in qs {
                let q = s3::unproject(p.position, s3::DEFAULT_POLE);
                assert!(so3::exp(quat::to_rotvec(q)).abs_diff_eq(want, 1e-9), "t = {t}: ±q is not R(t)");
                let on_path = match s.layer("s3", "path").map(|l| &l.content) {
                    Some(Content::Circles(c)) => {
                        let d = p.position - c[0].center;
                        d.dot(c[0].normal).abs() < 1e-9 && (d.length() - c[0].radius).abs() < 1e-9
                    }
                    // through the projection pole: a line, clipped
                    Some(Content::Polylines(l)) => {
                        let (a, b) = (l[0].points[0], l[0].points[l[0].points.len() - 1]);
                        (p.position - a).cross((b - a).normalize()).length() < 1e-9
                    }
                    other => panic!("a circle or a line, got {other:?}"),
                };
                assert!(on_path, "t = {t}: q off its great circle");
            }
        }
    }
}

/// A preset's file edited at random, a few characters put in, taken out or changed
/// (among them what ends a string or a table, and characters of several bytes):
/// it loads, or is refused with one line that names the file and, where toml or a
/// bound can say it, the line and column, never a panic; what loads is a scene of
/// the kind its file names, which builds.
#[test]
fn a_preset_file_mistyped_at_random_loads_or_is_refused_with_its_place() {
    use proptest::prelude::*;
    use versor::scene::params::PRESETS;
    const TYPED: &[char] =
        &['"', '\'', '[', ']', '{', '}', '=', ',', '.', '-', '#', '\n', ' ', '0', '9', 'e', 'x', 'é', '∞', '\u{2212}'];
    let edit = (0..10_000usize, 0..3u8, prop::sample::select(TYPED));
    let config = ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() };
    proptest!(config, |(which in 0..PRESETS.len(), edits in prop::collection::vec(edit, 1..4))| {
        let mut text: Vec<char> = PRESETS[which].text.chars().collect();
        for (at, kind, c) in edits {
            let at = at % (text.len() + 1);
            match kind {
                0 => text.insert(at, c),
                1 if at < text.len() => { text.remove(at); }
                _ if at < text.len() => text[at] = c,
                _ => text.push(c),
            }
        }
        let text: String = text.into_iter().collect();
        match SceneDoc::from_toml(&text, "m.toml") {
            Ok(doc) => {
                // (a count typed larger builds for long: the kind is what is checked here)
                let name = doc.scene.as_str();
                prop_assert!(text.contains(&format!("\"{name}\"")) || text.contains(&format!("'{name}'")), "{text}");
                if doc.parameters().iter().all(|(k, v)| k != "count" || v.parse::<u32>().is_ok_and(|n| n <= 5000)) {
                    prop_assert!(!scene::build(&doc, 0.5).views.is_empty());
                }
            }
            Err(e) => {
                prop_assert!(e.0.starts_with("m.toml:") && !e.0.contains('\n'), "{text}\n{}", e.0);
            }
        }
    });
}

/// `--set` with what a person might type, key and value at random from a scene's
/// keys (and near misses) and from values that parse and that do not: each is taken,
/// and the scene builds, or refused with a message that quotes what was typed;
/// never a panic.
#[test]
fn a_set_typed_at_random_is_taken_or_refused_quoting_it() {
    use proptest::prelude::*;
    const KEYS: &[&str] = &[
        "hopf.count",
        "hopf.pattern",
        "hopf.points",
        "hopf.pole",
        "hopf.latitudes_deg",
        "hopf.highlight",
        "hopf.tube_radius",
        "gimbal.sequence",
        "gimbal.angles_deg",
        "gimbal.demo",
        "gimbal.period_s",
        "camera.distance",
        "camera.target",
        "camera.azimuth_deg",
        "exp-map.start_deg",
        "exp-map.axis",
        "s3-grid.density",
        "gyro.samples",
        "hopf",
        "hopf.",
        ".count",
        "hopf.cont",
        "=",
        "",
    ];
    const VALUES: &[&str] = &[
        "3",
        "-3",
        "0",
        "1e4",
        "1e400",
        "nan",
        "inf",
        "0.5",
        "[0,0,1]",
        "[[0,0,1]]",
        "[0,0,0,0]",
        "[",
        "]",
        "[1,2",
        "\"",
        "'",
        "random",
        "Random",
        "zyx",
        "ZXZ",
        "XXY",
        "true",
        "{a=1}",
        "1,2,3",
        "1, 2, 3",
        "é",
        "\u{2212}1",
        "",
        "\"\"\"",
        "#",
        "=1",
        "1979-05-27",
    ];
    let config = ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() };
    const SCENES: &[&str] = &["hopf", "gimbal", "exp-map", "s3-grid", "gyro"];
    proptest!(config, |(scene in prop::sample::select(SCENES), key in prop::sample::select(KEYS),
                        value in prop::collection::vec(prop::sample::select(VALUES), 1..3))| {
        let set = format!("{key}={}", value.concat());
        let mut d = SceneDoc::load(scene).unwrap();
        match d.set(&set) {
            Ok(()) => {
                let big = d.parameters().iter().any(|(k, v)| (k == "count" || k == "samples") && v.parse::<u32>().is_ok_and(|n| n > 5000));
                if !big {
                    prop_assert!(!scene::build(&d, 0.7).views.is_empty());
                }
            }
            Err(e) => prop_assert!(!e.0.contains('\n') && e.0.contains("--set"), "{set}: {}", e.0),
        }
    });
}
