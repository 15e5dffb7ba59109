//! The exponential map of SO(3): rotation vectors in the ball of radius π.

use super::params::{ExpMapParams, unit3};
use super::shapes::{aircraft, body_axes};
use super::{
    Arrow, Color, Content, Label, Line, Point, Polyline, Scene, SceneName, View, add_plus_minus_q, add_projected,
    main_view, plus_minus_q_view, sphere_wire,
};
use crate::math::{quat, s3};
use glam::{DQuat, DVec3};
use std::f64::consts::{PI, TAU};

const DESCRIPTION: &str = "Every rotation is exp(φ) for a rotation vector φ = θ n (turn by θ about \
n), and log brings it back: the rotation vectors of length at most π fill a ball, and the ball is \
SO(3) once each pair of opposite points on its surface is taken as one (a half-turn about n is the \
half-turn about −n). A body turning steadily about one axis, R(t) = exp(t n) R₀, traces log R(t) \
in the ball: from the identity a straight line, from any other start a curve; it leaves through \
the surface and comes back in at the opposite point, which is the same rotation. The grey line \
φ₀ + t n, and the grey body beside the turning one, are what adding rotation vectors would give: \
not the turn (exp(φ₀ + t n) ≠ exp(t n) exp(φ₀) unless n and φ₀ are parallel). Below right, the same turn on S³: q(t) runs along a great \
circle, and one turn of the body takes it only half-way round, from q₀ to −q₀.";

/// Samples of the path over one turn.
const PATH_SAMPLES: usize = 720;

const PATH_COLOR: Color = Color::rgb(235, 150, 50);
const NOW_COLOR: Color = Color::rgb(60, 190, 100);
const NAIVE_COLOR: Color = Color::rgb(150, 150, 160);
const SURFACE_COLOR: Color = Color::rgb(120, 170, 235);
/// Radii of the half-turns' points and of φ's.
const HALF_TURN_RADIUS: f64 = 0.09;
const NOW_RADIUS: f64 = 0.11;

/// The orientation `exp(s n) q₀` (world-frame turn by `s` about `n` after `q₀`).
fn turned(n: DVec3, s: f64, q0: DQuat) -> DQuat {
    quat::from_axis_angle(n, s) * q0
}

/// log R(s) over one whole turn, from the half-turn the turn passes through back to
/// it: one unbroken curve in the ball from a point of its surface to the opposite
/// one. `w(s) = cos(s/2) w₀ − sin(s/2) (n · v₀)` of `exp(s n) q₀` vanishes once a
/// turn, at `s* = 2 atan2(w₀, n · v₀)`: there R is a half-turn and log jumps
/// across the ball.
///
/// ```
/// # use versor::scene::exp_map::log_path;
/// use glam::{DQuat, DVec3};
/// use std::f64::consts::PI;
/// let path = log_path(DVec3::Z, DQuat::from_rotation_x(1.0));
/// let (first, last) = (path[0], path[path.len() - 1]);
/// // from a half-turn on the ball's surface to the opposite point, the same rotation
/// assert!((first.length() - PI).abs() < 1e-9 && (first + last).length() < 1e-9);
/// assert!(path.iter().all(|p| p.length() <= PI + 1e-9));
/// // no jump between neighbours: one unbroken curve
/// assert!(path.windows(2).all(|w| (w[1] - w[0]).length() < 0.2));
/// ```
#[must_use]
pub fn log_path(n: DVec3, q0: DQuat) -> Vec<DVec3> {
    let s_star = 2.0 * q0.w.atan2(n.dot(DVec3::new(q0.x, q0.y, q0.z)));
    let at = |k: usize| quat::to_rotvec(turned(n, s_star + TAU * k as f64 / PATH_SAMPLES as f64, q0));
    let mut points: Vec<DVec3> = (1..PATH_SAMPLES).map(at).collect();
    // the ends: the half-turn's two rotation vectors ±π u, each on the side its
    // neighbour approaches from
    let half = turned(n, s_star, q0);
    let u = DVec3::new(half.x, half.y, half.z).normalize_or(n);
    let side = |p: DVec3| if p.dot(u) >= 0.0 { PI * u } else { -PI * u };
    let (first, last) = (side(points[0]), side(points[points.len() - 1]));
    points.insert(0, first);
    points.push(last);
    points
}

/// The part of the line `a + t n` (t real) inside the ball of radius π, if any:
/// `|a + t n|² = π²` at `t = −a·n ± √((a·n)² − |a|² + π²)`.
fn chord(a: DVec3, n: DVec3) -> Option<(DVec3, DVec3)> {
    let b = a.dot(n);
    let disc = b * b - a.length_squared() + PI * PI;
    (disc > 0.0).then(|| {
        let r = disc.sqrt();
        (a + (-b - r) * n, a + (-b + r) * n)
    })
}

pub(super) fn build(p: &ExpMapParams, time_secs: f64) -> Scene {
    let n = unit3(p.axis);
    let phi0 = DVec3::from_array(p.start_deg) * 1f64.to_radians();
    let q0 = quat::from_rotvec(phi0);
    let mut scene = Scene::new(
        SceneName::ExpMap,
        "The exponential map: rotation vectors",
        DESCRIPTION,
        vec![
            main_view("log R in the ball |φ| ≤ π", DVec3::new(1.0, -1.5, 0.75), 14.0),
            View {
                name: "body",
                title: "The body, R(t) = exp(t n) R₀".to_owned(),
                eye_direction: DVec3::new(1.0, -1.3, 0.7),
                eye_distance: 4.8,
                target: DVec3::ZERO,
                main: false,
                across: super::CONTENT_ACROSS,
            },
            plus_minus_q_view(),
        ],
    );
    scene.animated = true;
    scene.period_secs = p.period_s;

    // the ball: a faint shell, its equator and two meridians, and the axes
    scene.add(
        "world",
        "ball/shell",
        false,
        Content::Points(vec![Point { position: DVec3::ZERO, color: SURFACE_COLOR.with_alpha(34), radius: PI }]),
    );
    let rim = |normal: DVec3| super::Circle {
        center: DVec3::ZERO,
        normal,
        radius: PI,
        color: SURFACE_COLOR.with_alpha(150),
        tube_radius: 0.012,
    };
    scene.add("world", "ball/rims", false, Content::Circles(vec![rim(DVec3::Z), rim(DVec3::X), rim(DVec3::Y)]));
    let axes = [
        (DVec3::X, Color::rgb(200, 80, 80)),
        (DVec3::Y, Color::rgb(80, 170, 90)),
        (DVec3::Z, Color::rgb(80, 120, 220)),
    ];
    scene.add(
        "world",
        "ball/axes",
        false,
        Content::Arrows(
            axes.iter()
                .map(|(v, c)| Arrow { origin: DVec3::ZERO, vector: *v * (PI + 0.5), color: *c, tube_radius: 0.015 })
                .collect(),
        ),
    );
    scene.add(
        "world",
        "ball/axis_labels",
        false,
        Content::Labels(
            axes.iter().zip(["x", "y", "z"]).map(|((v, c), text)| Label::new(*v * (PI + 0.8), text, *c)).collect(),
        ),
    );
    // the path of the turn, and where it crosses the surface
    let path = log_path(n, q0);
    let (enter, leave) = (path[0], path[path.len() - 1]);
    scene.add("world", "path", false, Content::Polylines(vec![Polyline::new(path, PATH_COLOR, 0.028)]));
    scene.add(
        "world",
        "half_turn",
        false,
        Content::Points(vec![
            Point { position: enter, color: PATH_COLOR, radius: HALF_TURN_RADIUS },
            Point { position: leave, color: PATH_COLOR, radius: HALF_TURN_RADIUS },
        ]),
    );
    // a start off the line along n: the path is a curve, and rotation vectors added
    // (φ₀ + t n) are not the turn
    let added_differs = phi0.cross(n).length() > 1e-9;
    // the curve's two ends are one rotation: opposite points, on a diameter (a
    // straight path is its own)
    if added_differs {
        scene.add(
            "world",
            "half_turn/diameter",
            false,
            Content::Polylines(vec![Polyline::new(vec![enter, leave], PATH_COLOR.with_alpha(110), 0.008)]),
        );
    }
    if let Some((a, b)) = chord(phi0, n).filter(|_| added_differs) {
        scene.add("world", "naive", false, Content::Polylines(vec![Polyline::new(vec![a, b], NAIVE_COLOR, 0.02)]));
    }

    // now
    let s = TAU * (time_secs / p.period_s).rem_euclid(1.0);
    let q = turned(n, s, q0);
    let phi = quat::to_rotvec(q);
    let theta = phi.length();
    scene.add(
        "world",
        "now/phi",
        true,
        Content::Arrows(vec![Arrow { origin: DVec3::ZERO, vector: phi, color: NOW_COLOR, tube_radius: 0.04 }]),
    );
    scene.add(
        "world",
        "now/point",
        true,
        Content::Points(vec![Point { position: phi, color: NOW_COLOR, radius: NOW_RADIUS }]),
    );
    let lift = DVec3::Z * 0.35;
    let mut labels = vec![
        Label::for_point(enter, HALF_TURN_RADIUS, "a half-turn, π u", PATH_COLOR),
        Label::for_point(leave, HALF_TURN_RADIUS, "−π u, the same half-turn", PATH_COLOR),
    ];
    // φ's own label, but where it would sit on a half-turn's (the note says it then)
    if (phi - enter).length().min((phi - leave).length()) > 0.9 {
        labels.push(Label::for_point(phi, NOW_RADIUS, "φ = log R", NOW_COLOR));
    }
    if phi0.length() > 1e-9 {
        // beside the line of rotation vectors added, which starts there
        let along = added_differs.then_some(Line { point: phi0, direction: n });
        labels.push(Label { along, ..Label::new(phi0 + lift, "φ₀", NAIVE_COLOR) });
        scene.add(
            "world",
            "start",
            false,
            Content::Points(vec![Point { position: phi0, color: NAIVE_COLOR, radius: 0.07 }]),
        );
    }
    scene.add("world", "labels", true, Content::Labels(labels));
    scene.legend = vec![
        ("log R(t) over one turn".to_owned(), PATH_COLOR),
        ("φ = log R now".to_owned(), NOW_COLOR),
        ("|φ| = π: opposite points are one rotation".to_owned(), SURFACE_COLOR),
    ];
    // and where they are now: φ₀ + s n (in the ball while it is), the body it would
    // turn, and how far that is from R(t)
    let mut off_note = String::new();
    let mut added_off = None;
    if added_differs {
        scene.legend.push(("φ₀ + t n: rotation vectors added".to_owned(), NAIVE_COLOR));
        let added = phi0 + s * n;
        let q_added = quat::from_rotvec(added);
        if added.length() <= PI {
            scene.add(
                "world",
                "now/added",
                true,
                Content::Points(vec![Point { position: added, color: NAIVE_COLOR, radius: 0.08 }]),
            );
        }
        scene.add(
            "body",
            "added",
            true,
            Content::Mesh(aircraft(1.0, NAIVE_COLOR.with_alpha(120), q_added, DVec3::ZERO)),
        );
        let off = quat::angle_between(q, q_added).to_degrees();
        added_off = Some(off);
        off_note = format!("; exp(φ₀ + t n) is {off:.0}° off");
    }

    // the body
    scene.add("body", "mesh", true, Content::Mesh(aircraft(1.0, Color::rgb(210, 210, 220), q, DVec3::ZERO)));
    scene.add("body", "axes", true, Content::Arrows(body_axes(q, DVec3::ZERO, 1.3, 0.02)));
    scene.add(
        "body",
        "turn_axis",
        false,
        Content::Arrows(vec![Arrow { origin: -n * 1.6, vector: n * 3.2, color: PATH_COLOR, tube_radius: 0.02 }]),
    );

    // the same turn on S³: q(s) = exp(s n / 2) q₀ = q₀ cos(s/2) + (n q₀) sin(s/2), a
    // great circle, of which one turn of the body covers half (q₀ to −q₀)
    let nq0 = DQuat::from_xyzw(n.x, n.y, n.z, 0.0) * q0;
    let path = s3::S3Circle::great(q0, nq0);
    let circle = s3::project_circle(&path, s3::DEFAULT_POLE);
    add_projected(&mut scene, "s3", "path", false, &circle, Color::rgb(150, 150, 160), 0.015);
    sphere_wire(&mut scene, "s3", "unit_sphere", Color::rgb(150, 150, 160).with_alpha(110));
    add_plus_minus_q(&mut scene, q, &path, true, 0.1, 0.28);

    let deg = theta.to_degrees();
    // as the note reads: the turn, |φ|, and how far the added vectors are off
    // (each in the colour of what it measures: the turn's path of log R(t), φ's
    // arrow, the line of the vectors added)
    scene.scalar_colored("log/turned_deg", "turned", s.to_degrees(), PATH_COLOR);
    scene.scalar_colored("log/angle_deg", "|φ|", deg, NOW_COLOR);
    if let Some(off) = added_off {
        scene.scalar_colored("log/added_off_deg", "exp(φ₀ + t n) off by", off, NAIVE_COLOR);
    }
    let axis = if theta > 0.0 { phi / theta } else { DVec3::ZERO };
    let fixed = |x: f64| crate::text::fixed(x, 2, false);
    scene.notes.push(format!(
        "turned {:.0}° about n: φ = {deg:.1}° × ({}, {}, {}){off_note}{}",
        s.to_degrees(),
        fixed(axis.x),
        fixed(axis.y),
        fixed(axis.z),
        if deg > 170.0 { " — near a half-turn: φ and −φ are the same rotation" } else { "" }
    ));
    scene
}
