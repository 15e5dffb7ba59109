//! Gyro integration: truth against a biased, noisy estimate.

use super::params::GyroParams;
use super::shapes::aircraft;
use super::{Color, Content, Label, Point, Polyline, Scene, SceneName, main_view};
use crate::math::gyro::GyroModel;
use crate::math::{quat, so3};
use glam::{DMat3, DVec3};

const DESCRIPTION: &str = "A strapdown gyro measures the body's angular velocity and the attitude is \
integrated step by step, C(t+Δt) = C(t) exp([ω Δt]×). The true motion (grey body, blue nose trail) \
is integrated from the true rates; the estimate (orange) from measurements y = ω + b + n with a \
constant bias b and white noise n. The error grows without bound: mostly linearly, from the bias, \
with a random walk from the noise on top.";

/// The true body rate at time t (rad/s): a slow rocking motion with no net spin, so the bias error accumulates.
#[must_use]
pub fn true_rate(t: f64) -> DVec3 {
    DVec3::new(0.5 * (0.5 * t).sin(), 0.35 * (0.7 * t).cos(), 0.3 * (0.4 * t).sin())
}

/// True and estimated attitudes after each sample up to `time_secs` (at most the
/// run's duration), starting from the identity.
#[must_use]
pub fn run(p: &GyroParams, time_secs: f64) -> (Vec<DMat3>, Vec<DMat3>) {
    let dt = 1.0 / p.rate_hz;
    let steps = (time_secs.clamp(0.0, p.duration_s) * p.rate_hz).floor() as usize;
    let mut model = GyroModel::new(
        DVec3::from_array(p.bias_deg_per_s.map(f64::to_radians)),
        p.noise_deg_per_s.to_radians(),
        p.seed,
    );
    let (mut truth, mut est) = (DMat3::IDENTITY, DMat3::IDENTITY);
    let mut out_t = Vec::with_capacity(steps);
    let mut out_e = Vec::with_capacity(steps);
    for k in 0..steps {
        let w = true_rate((k as f64 + 0.5) * dt);
        truth *= so3::exp(w * dt);
        est *= so3::exp(model.measure(w) * dt);
        out_t.push(truth);
        out_e.push(est);
    }
    (out_t, out_e)
}

pub(super) fn build(p: &GyroParams, time_secs: f64) -> Scene {
    let mut scene = Scene::new(
        SceneName::Gyro,
        "Integrating a gyroscope",
        DESCRIPTION,
        vec![main_view("True and estimated attitude", DVec3::new(1.2, -1.6, 1.0), 5.0)],
    );
    scene.animated = true;
    scene.period_secs = p.duration_s;
    let (truth, est) = run(p, time_secs);
    let last = |v: &[DMat3]| v.last().copied().unwrap_or(DMat3::IDENTITY);
    let (qt, qe) = (quat::from_matrix(last(&truth)), quat::from_matrix(last(&est)));
    scene.add("world", "truth/body", true, Content::Mesh(aircraft(1.0, Color::rgb(205, 205, 215), qt, DVec3::ZERO)));
    scene.add(
        "world",
        "estimate/body",
        true,
        Content::Mesh(aircraft(1.0, Color::rgb(240, 150, 50).with_alpha(150), qe, DVec3::ZERO)),
    );
    let nose = DVec3::X * 1.15;
    let stride = (truth.len() / 600).max(1);
    let trail = |v: &[DMat3]| {
        let mut pts: Vec<DVec3> = std::iter::once(nose).chain(v.iter().step_by(stride).map(|c| *c * nose)).collect();
        if let Some(c) = v.last() {
            pts.push(*c * nose);
        }
        pts
    };
    scene.add(
        "world",
        "truth/trail",
        true,
        Content::Polylines(vec![Polyline {
            points: trail(&truth),
            color: Color::rgb(70, 120, 225),
            tube_radius: 0.012,
        }]),
    );
    scene.add(
        "world",
        "estimate/trail",
        true,
        Content::Polylines(vec![Polyline { points: trail(&est), color: Color::rgb(240, 150, 50), tube_radius: 0.012 }]),
    );
    let err = quat::angle_between(qt, qe).to_degrees();
    // which body is which, at the noses (one above, one below: at the start they
    // are one)
    let lift = DVec3::Z * 0.22;
    let (blue, orange) = (Color::rgb(70, 120, 225), Color::rgb(240, 150, 50));
    scene.add(
        "world",
        "noses",
        true,
        Content::Points(vec![
            Point { position: qt * nose, color: blue, radius: 0.035 },
            Point { position: qe * nose, color: orange, radius: 0.035 },
        ]),
    );
    scene.add(
        "world",
        "labels",
        true,
        Content::Labels(vec![
            Label { position: qt * nose + lift, text: "true".to_owned(), color: blue },
            Label { position: qe * nose - lift, text: format!("estimate, {err:.1}° off"), color: orange },
        ]),
    );
    scene.scalar("gyro/error_deg", err);
    let bias = DVec3::from_array(p.bias_deg_per_s).length();
    scene.scalar("gyro/bias_only_bound_deg", bias * time_secs.clamp(0.0, p.duration_s));
    scene
}
