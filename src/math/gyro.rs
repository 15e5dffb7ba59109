//! Integrating a gyroscope.
//!
//! A strapdown gyro measures the body-frame angular velocity ω. The attitude
//! `world_from_body = C` follows `Ċ = C [ω]×`, integrated exactly for a constant ω
//! over each step: `C(t + Δt) = C(t) exp([ω Δt]×)`. Real gyros add a bias and noise,
//! `y = ω + b + n`, and the estimate drifts away from the truth.

use super::so3;
use glam::{DMat3, DVec3};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

/// One integration step `C exp([ω Δt]×)` (ω in the body frame, rad/s; Δt in s).
///
/// ```
/// # use versor::math::gyro::step;
/// # use glam::{DMat3, DVec3};
/// let c = step(DMat3::IDENTITY, DVec3::new(0.0, 0.0, 1.0), std::f64::consts::FRAC_PI_2);
/// assert!((c * DVec3::X - DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn step(world_from_body: DMat3, omega_body_rad_per_s: DVec3, dt_secs: f64) -> DMat3 {
    world_from_body * so3::exp(omega_body_rad_per_s * dt_secs)
}

/// Integrates a sequence of body rates with a fixed step, returning the attitude
/// after each step (`rates.len()` matrices, not including the start).
///
/// ```
/// # use versor::math::gyro::integrate;
/// # use glam::{DMat3, DVec3};
/// let path = integrate(DMat3::IDENTITY, &[DVec3::Z; 4], 0.25);
/// assert!((path[3] * DVec3::X - DVec3::new(1.0f64.cos(), 1.0f64.sin(), 0.0)).length() < 1e-14);
/// ```
#[must_use]
pub fn integrate(start: DMat3, rates: &[DVec3], dt_secs: f64) -> Vec<DMat3> {
    let mut c = start;
    rates
        .iter()
        .map(|w| {
            c = step(c, *w, dt_secs);
            c
        })
        .collect()
}

/// The measurement model `y = ω + b + n`, `n ~ N(0, σ² I)` per sample, from a seeded
/// generator (PCG64), so a seed always gives the same measurements.
#[derive(Debug, Clone)]
pub struct GyroModel {
    /// Constant bias b (rad/s).
    pub bias_rad_per_s: DVec3,
    /// Standard deviation σ of the white noise per sample (rad/s).
    pub noise_rad_per_s: f64,
    rng: rand_pcg::Pcg64,
}

impl GyroModel {
    /// A model with the given bias, noise level (σ ≥ 0, rad/s) and seed.
    ///
    /// ```
    /// # use versor::math::gyro::GyroModel;
    /// # use glam::DVec3;
    /// let mut a = GyroModel::new(DVec3::ZERO, 0.01, 7);
    /// let mut b = GyroModel::new(DVec3::ZERO, 0.01, 7);
    /// assert_eq!(a.measure(DVec3::X), b.measure(DVec3::X));
    /// ```
    #[must_use]
    pub fn new(bias_rad_per_s: DVec3, noise_rad_per_s: f64, seed: u64) -> Self {
        Self { bias_rad_per_s, noise_rad_per_s, rng: rand_pcg::Pcg64::seed_from_u64(seed) }
    }

    /// One measurement of the true body rate `omega`.
    ///
    /// ```
    /// # use versor::math::gyro::GyroModel;
    /// # use glam::DVec3;
    /// let mut g = GyroModel::new(DVec3::new(0.0, 0.0, 0.1), 0.0, 1);
    /// assert_eq!(g.measure(DVec3::ZERO), DVec3::new(0.0, 0.0, 0.1));
    /// ```
    pub fn measure(&mut self, omega_rad_per_s: DVec3) -> DVec3 {
        let sigma = self.noise_rad_per_s.max(0.0);
        let noise = match Normal::new(0.0, sigma) {
            Ok(n) if sigma > 0.0 => {
                DVec3::new(n.sample(&mut self.rng), n.sample(&mut self.rng), n.sample(&mut self.rng))
            }
            _ => DVec3::ZERO,
        };
        omega_rad_per_s + self.bias_rad_per_s + noise
    }
}
