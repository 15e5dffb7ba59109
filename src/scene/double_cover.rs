//! The double cover S³ → SO(3): a 720° turn.

use super::params::{DoubleCoverParams, unit3};
use super::shapes::{MeshBuilder, aircraft, body_axes};
use super::{
    Color, Content, Scene, SceneName, add_plus_minus_q, add_projected, main_view, plus_minus_q_view, sphere_wire,
};
use crate::math::{quat, s3};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

const DESCRIPTION: &str = "A body turns steadily about one axis through 720°. Its quaternion \
q(t) = (cos(θ/2), sin(θ/2) n) moves along a great circle of S³ (right: stereographic projection, \
where rotations about one axis are a line through the origin). After 360° the body is back where it \
started but q has become −q: it sits at the projection pole, infinitely far out, and comes back from \
the other side. Only after 720° is q back. The belt from the wall to the body shows the same thing: \
after one turn its twist cannot be undone without turning the body; after two it can (Dirac's belt \
trick).";

/// Where the belt starts and ends along −n: at the wall, and at the body's tail.
const BELT_FROM_TO: (f64, f64) = (-3.4, -0.85);

pub(super) fn build(p: &DoubleCoverParams, time_secs: f64) -> Scene {
    let n = unit3(p.axis);
    let mut main = main_view("The body", DVec3::new(0.6, -1.8, 0.9), 7.6);
    if p.belt {
        // the middle of the wall and the body (which reaches about 1 along n)
        main.target = n * (BELT_FROM_TO.0 + 1.0) * 0.5;
    }
    let mut scene =
        Scene::new(SceneName::DoubleCover, "The double cover: 720°", DESCRIPTION, vec![main, plus_minus_q_view()]);
    scene.animated = true;
    scene.period_secs = p.period_s;
    let theta = 2.0 * TAU * (time_secs / p.period_s).rem_euclid(1.0);
    // no canonical sign here: the sign is the point of the picture
    let q = quat::from_axis_angle(n, theta);
    scene.add("world", "body/mesh", true, Content::Mesh(aircraft(1.0, Color::rgb(210, 210, 220), q, DVec3::ZERO)));
    scene.add("world", "body/axes", true, Content::Arrows(body_axes(q, DVec3::ZERO, 1.3, 0.02)));
    if p.belt {
        scene.add("world", "belt", true, Content::Mesh(belt(n, theta)));
    }
    // S³ picture: the path is the great circle through ±1 in direction n
    let path = s3::S3Circle::great(DQuat::IDENTITY, DQuat::from_xyzw(n.x, n.y, n.z, 0.0));
    let projected = s3::project_circle(&path, s3::DEFAULT_POLE);
    add_projected(&mut scene, "s3", "path", false, &projected, Color::rgb(120, 120, 130), 0.015);
    sphere_wire(&mut scene, "s3", "unit_sphere", Color::rgb(150, 150, 160).with_alpha(120));
    add_plus_minus_q(&mut scene, q, &path, true, 0.12, 0.3);
    let deg = theta.to_degrees();
    scene.scalar("turn/angle_deg", "turned", deg);
    // (in the colour of q's point on S³)
    scene.scalar_colored("q/w", "w of q", q.w, super::Q_COLOR);
    scene.scalar(
        "turn/s3_distance_from_start_deg",
        "q from its start, on S³",
        quat::s3_distance(DQuat::IDENTITY, q).to_degrees(),
    );
    scene.scalar(
        "turn/so3_distance_from_start_deg",
        "the rotation from its start",
        quat::angle_between(DQuat::IDENTITY, q).to_degrees(),
    );
    scene.notes.push(format!(
        "turned {deg:.0}°: q = ({:.3}, {:.3}, {:.3}, {:.3}){}",
        q.w,
        q.x,
        q.y,
        q.z,
        if (deg - 360.0).abs() < 20.0 { " — the body is back, but q = −q₀" } else { "" }
    ));
    scene
}

/// A ribbon along −n from a wall to the body, twisted uniformly by θ along its length:
/// the helicoid p(s, t) = c(s) + t w(s), c(s) = n (start + L s), w(s) = R(n, θ s) w₀
/// (|w₀| its half-width), s and t in [0, 1] and [−1, 1]. One surface, shaded with its
/// exact normal ∂p/∂s × ∂p/∂t = L (n × w) − t θ |w|² n at the corners of each quad
/// (a quad of a twisted ribbon is not flat: drawn as two flat triangles, and once
/// more for the other face, it striped light and dark along the belt).
fn belt(n: DVec3, theta: f64) -> super::Mesh {
    let mut m = MeshBuilder::default();
    let (start, end) = BELT_FROM_TO;
    let side = n.any_orthonormal_vector();
    let half_width = 0.22;
    let steps = 64;
    // the two edges (t = −1, +1) of the cross-section at step k, with their normals
    let at = |k: usize| {
        let s = k as f64 / steps as f64;
        let c = n * (start + (end - start) * s);
        let w = quat::from_axis_angle(n, theta * s) * side * half_width;
        let normal = |t: f64| ((end - start) * n.cross(w) - t * theta * half_width * half_width * n).normalize();
        ((c - w, normal(-1.0)), (c + w, normal(1.0)))
    };
    for k in 0..steps {
        let ((a0, na0), (a1, na1)) = at(k);
        let ((b0, nb0), (b1, nb1)) = at(k + 1);
        // counter-clockwise seen from the side n × w faces
        m.smooth_quad([a0, b0, b1, a1], [na0, nb0, nb1, na1]);
    }
    // the wall
    let wall = n * start;
    let (u, v) = (side, n.cross(side));
    m.quad(wall + (u + v) * 0.8, wall + (v - u) * 0.8, wall - (u + v) * 0.8, wall + (u - v) * 0.8);
    m.build(Color::rgb(232, 160, 60), DQuat::IDENTITY, DVec3::ZERO)
}
