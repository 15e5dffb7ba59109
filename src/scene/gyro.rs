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
constant bias b and white noise n. Both noses' trails run on the faint sphere of pointing \
directions. The error grows without bound: mostly linearly, from the bias, with a random walk from \
the noise on top.";

/// The true body rate at time t (rad/s): a slow rocking motion with no net spin, so
/// the bias error accumulates. `ω(t) = (0.5 sin 0.5t, 0.35 cos 0.7t, 0.3 sin 0.4t)`.
#[must_use]
pub fn true_rate(t: f64) -> DVec3 {
    DVec3::new(0.5 * (0.5 * t).sin(), 0.35 * (0.7 * t).cos(), 0.3 * (0.4 * t).sin())
}

/// Most points of a nose trail, over the whole run.
const TRAIL_POINTS: usize = 2000;

/// A gyro run integrated up to some sample, resumable: the true and estimated
/// attitudes after the last sample, and the noses' trails so far. An animation
/// advances one run through its frames instead of integrating from the start for
/// each (1,000 s at 1 kHz recorded at 30 fps was 30,000 runs of up to a million
/// samples).
#[derive(Debug, Clone)]
pub(super) struct GyroRun {
    dt: f64,
    model: GyroModel,
    // samples taken, and the attitudes after them
    steps: usize,
    truth: DMat3,
    est: DMat3,
    // a trail point every `stride` samples (from the start), over the whole run
    stride: usize,
    trails: (Vec<DVec3>, Vec<DVec3>),
}

/// The point whose path the trails draw: the aircraft's nose, in body coordinates.
const NOSE: DVec3 = DVec3::new(1.15, 0.0, 0.0);

/// The truth's trail, nose and label.
const TRUE_COLOR: Color = Color::rgb(70, 120, 225);
/// The estimate's body, trail, nose and label.
const ESTIMATE_COLOR: Color = Color::rgb(240, 150, 50);

/// The measurement model of `p`: its bias and noise in radians, its seed.
fn model(p: &GyroParams) -> GyroModel {
    GyroModel::new(DVec3::from_array(p.bias_deg_per_s.map(f64::to_radians)), p.noise_deg_per_s.to_radians(), p.seed)
}

impl GyroRun {
    /// A run of `p` before its first sample.
    pub(super) fn new(p: &GyroParams) -> Self {
        let total = (p.duration_s * p.rate_hz).floor() as usize;
        Self {
            dt: 1.0 / p.rate_hz,
            model: model(p),
            steps: 0,
            truth: DMat3::IDENTITY,
            est: DMat3::IDENTITY,
            stride: total.div_ceil(TRAIL_POINTS).max(1),
            trails: (vec![NOSE], vec![NOSE]),
        }
    }

    /// Samples taken by `time_secs` (at most the run's duration).
    fn steps_at(p: &GyroParams, time_secs: f64) -> usize {
        (time_secs.clamp(0.0, p.duration_s) * p.rate_hz).floor() as usize
    }

    /// Integrates on to the sample `time_secs` reaches; a run already past it
    /// starts again from the beginning.
    pub(super) fn advance_to(&mut self, p: &GyroParams, time_secs: f64) {
        let target = Self::steps_at(p, time_secs);
        if target < self.steps {
            *self = Self::new(p);
        }
        while self.steps < target {
            let w = true_rate((self.steps as f64 + 0.5) * self.dt);
            self.truth *= so3::exp(w * self.dt);
            self.est *= so3::exp(self.model.measure(w) * self.dt);
            self.steps += 1;
            if self.steps.is_multiple_of(self.stride) {
                self.trails.0.push(self.truth * NOSE);
                self.trails.1.push(self.est * NOSE);
            }
        }
    }
}

pub(super) fn build(p: &GyroParams, time_secs: f64) -> Scene {
    let mut run = GyroRun::new(p);
    run.advance_to(p, time_secs);
    build_from_run(p, time_secs, &run)
}

/// [`build`] from a run advanced to `time_secs` ([`GyroRun::advance_to`]).
pub(super) fn build_from_run(p: &GyroParams, time_secs: f64, run: &GyroRun) -> Scene {
    let mut scene = Scene::new(
        SceneName::Gyro,
        "Integrating a gyroscope",
        DESCRIPTION,
        vec![main_view("True and estimated attitude", DVec3::new(1.2, -1.6, 1.0), 5.0)],
    );
    scene.animated = true;
    scene.period_secs = p.duration_s;
    let (qt, qe) = (quat::from_matrix(run.truth), quat::from_matrix(run.est));
    scene.add("world", "truth/body", true, Content::Mesh(aircraft(1.0, Color::rgb(205, 205, 215), qt, DVec3::ZERO)));
    scene.add(
        "world",
        "estimate/body",
        true,
        Content::Mesh(aircraft(1.0, ESTIMATE_COLOR.with_alpha(150), qe, DVec3::ZERO)),
    );
    // the sphere the noses' trails run on, faint: what a trail's turns are turns on
    scene.add(
        "world",
        "nose_sphere",
        false,
        Content::Circles(super::sphere_wire_circles(NOSE.length(), Color::rgb(150, 150, 160).with_alpha(45), 0.004)),
    );
    // the trail's points so far, and the nose now
    let trail = |points: &[DVec3], now: DMat3| {
        let mut pts = points.to_vec();
        if !run.steps.is_multiple_of(run.stride) {
            pts.push(now * NOSE);
        }
        pts
    };
    for (path, points, now, color) in [
        ("truth/trail", &run.trails.0, run.truth, TRUE_COLOR),
        ("estimate/trail", &run.trails.1, run.est, ESTIMATE_COLOR),
    ] {
        let line = Polyline::new(trail(points, now), color, 0.012);
        scene.add("world", path, true, Content::Polylines(vec![line]));
    }
    let err = quat::angle_between(qt, qe).to_degrees();
    // which body is which, beside the noses (at the start they are one, and the
    // second label takes another place round it)
    const NOSE_RADIUS: f64 = 0.035;
    scene.add(
        "world",
        "noses",
        true,
        Content::Points(vec![
            Point { position: qt * NOSE, color: TRUE_COLOR, radius: NOSE_RADIUS },
            Point { position: qe * NOSE, color: ESTIMATE_COLOR, radius: NOSE_RADIUS },
        ]),
    );
    scene.add(
        "world",
        "labels",
        true,
        Content::Labels(vec![
            Label::for_point(qt * NOSE, NOSE_RADIUS, "true", TRUE_COLOR),
            Label::for_point(qe * NOSE, NOSE_RADIUS, format!("estimate, {err:.1}° off"), ESTIMATE_COLOR),
        ]),
    );
    scene.scalar_colored("gyro/error_deg", "estimate off by", err, ESTIMATE_COLOR);
    let bias = DVec3::from_array(p.bias_deg_per_s).length();
    scene.scalar_colored(
        "gyro/bias_only_bound_deg",
        "bias alone would give at most",
        bias * time_secs.clamp(0.0, p.duration_s),
        Color::rgb(160, 160, 170),
    );
    scene
}

#[cfg(test)]
mod tests {
    use super::*;

    /// True and estimated attitudes after each sample up to `time_secs`, integrated
    /// in one go: the plain loop a resumable run must agree with.
    fn run(p: &GyroParams, time_secs: f64) -> (Vec<DMat3>, Vec<DMat3>) {
        let dt = 1.0 / p.rate_hz;
        let steps = GyroRun::steps_at(p, time_secs);
        let mut model = model(p);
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

    #[test]
    fn a_run_advanced_in_steps_agrees_with_one_integration() {
        let p = GyroParams { rate_hz: 50.0, duration_s: 12.0, ..GyroParams::default() };
        let (truth, est) = run(&p, 12.0);
        let mut r = GyroRun::new(&p);
        for t in [0.0, 0.37, 0.37, 2.0, 5.55, 11.9, 12.0, 30.0] {
            r.advance_to(&p, t);
            let k = GyroRun::steps_at(&p, t);
            assert_eq!(r.steps, k);
            if k > 0 {
                assert_eq!((r.truth, r.est), (truth[k - 1], est[k - 1]), "t = {t}");
            }
            // a trail point every `stride` samples from the start
            assert_eq!(r.trails.0.len(), 1 + k / r.stride);
            if let Some(&last) = r.trails.1.last().filter(|_| k >= r.stride) {
                assert_eq!(last, est[(k / r.stride) * r.stride - 1] * NOSE);
            }
        }
        // back in time: integrated again from the start
        r.advance_to(&p, 1.0);
        assert_eq!(r.truth, truth[GyroRun::steps_at(&p, 1.0) - 1]);
    }
}
