//! The rotation group SO(3) and its Lie algebra so(3).
//!
//! Tangent vectors are rotation vectors `φ = θ n` (radians). `hat(φ) = [φ]×` is the
//! skew matrix with `[φ]× v = φ × v`; `exp([φ]×)` is the rotation by θ about `n`.
//! Perturbations follow the usual convention: right `R exp([δ]×)` (body frame),
//! left `exp([δ]×) R` (world frame).

use super::{SMALL_ANGLE, quat};
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// The skew-symmetric matrix `[ω]×` with `[ω]× v = ω × v`:
///
/// ```text
///        ⎡  0  -z   y ⎤
/// [ω]× = ⎢  z   0  -x ⎥
///        ⎣ -y   x   0 ⎦
/// ```
///
/// ```
/// # use versor::math::so3::hat;
/// # use glam::DVec3;
/// let (w, v) = (DVec3::new(1.0, 2.0, 3.0), DVec3::new(-1.0, 0.5, 2.0));
/// assert_eq!(hat(w) * v, w.cross(v));
/// ```
#[must_use]
pub fn hat(w: DVec3) -> DMat3 {
    DMat3::from_cols(DVec3::new(0.0, w.z, -w.y), DVec3::new(-w.z, 0.0, w.x), DVec3::new(w.y, -w.x, 0.0))
}

/// The inverse of [`hat`]: `vee([ω]×) = ω`. Reads the skew part
/// `(M − Mᵀ)/2` of any matrix.
///
/// ```
/// # use versor::math::so3::{hat, vee};
/// # use glam::DVec3;
/// let w = DVec3::new(0.3, -2.0, 1.5);
/// assert_eq!(vee(hat(w)), w);
/// ```
#[must_use]
pub fn vee(m: DMat3) -> DVec3 {
    let e = |r: usize, c: usize| m.col(c)[r];
    0.5 * DVec3::new(e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1))
}

/// Coefficients `a = sin θ/θ`, `b = (1 − cos θ)/θ²`, `c = (θ − sin θ)/θ³` with Taylor
/// branches for small θ.
fn rodrigues_coefficients(theta: f64) -> (f64, f64, f64) {
    if theta < SMALL_ANGLE {
        let t2 = theta * theta;
        (1.0 - t2 / 6.0 + t2 * t2 / 120.0, 0.5 - t2 / 24.0 + t2 * t2 / 720.0, 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0)
    } else {
        let s = theta.sin();
        // 1 − cos θ = 2 sin²(θ/2): no cancellation for small θ
        let h = (0.5 * theta).sin();
        (s / theta, 2.0 * h * h / (theta * theta), (theta - s) / (theta * theta * theta))
    }
}

/// Rodrigues' formula `exp([φ]×) = I + (sin θ/θ)[φ]× + ((1 − cos θ)/θ²)[φ]×²`,
/// θ = |φ|, with Taylor terms below θ = 1e-4. Any real φ.
///
/// ```
/// # use versor::math::so3::exp;
/// # use glam::DVec3;
/// let r = exp(DVec3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
/// assert!((r * DVec3::X - DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn exp(phi: DVec3) -> DMat3 {
    let (a, b, _) = rodrigues_coefficients(phi.length());
    let k = hat(phi);
    DMat3::IDENTITY + a * k + b * (k * k)
}

/// Logarithm of a rotation: the rotation vector `φ` with `exp([φ]×) = R` and
/// `|φ| ∈ [0, π]`. Goes through Shepperd's quaternion and `atan2`, so it is accurate
/// at θ → 0 and at θ → π (where the usual `acos((tr R − 1)/2)` and the
/// `(R − Rᵀ)/(2 sin θ)` axis both fail). At θ = π the axis sign is the canonical one.
///
/// Precondition: `r` is a rotation matrix.
///
/// ```
/// # use versor::math::so3::{exp, log};
/// # use glam::DVec3;
/// let phi = DVec3::new(0.0, 3.14159265, 0.0); // almost a half turn
/// assert!((log(exp(phi)) - phi).length() < 1e-14);
/// ```
#[must_use]
pub fn log(r: DMat3) -> DVec3 {
    quat::to_rotvec(quat::from_matrix(r))
}

/// The Lie bracket of so(3): `[a, b] = a × b` (`hat([a,b]) = [â, b̂]`, the
/// matrix commutator).
///
/// ```
/// # use versor::math::so3::{bracket, hat};
/// # use glam::DVec3;
/// let (a, b) = (DVec3::new(1.0, 2.0, 0.5), DVec3::new(-0.3, 0.2, 1.0));
/// let commutator = hat(a) * hat(b) - hat(b) * hat(a);
/// assert!((hat(bracket(a, b)) - commutator).abs_diff_eq(glam::DMat3::ZERO, 1e-15));
/// ```
#[must_use]
pub fn bracket(a: DVec3, b: DVec3) -> DVec3 {
    a.cross(b)
}

/// The adjoint `Ad_R`: the matrix with `R [φ]× Rᵀ = [Ad_R φ]×`. For SO(3) it is `R`
/// itself.
///
/// ```
/// # use versor::math::so3::{adjoint, exp, hat};
/// # use glam::DVec3;
/// let r = exp(DVec3::new(0.4, -0.2, 0.9));
/// let phi = DVec3::new(0.1, 0.2, 0.3);
/// assert!((r * hat(phi) * r.transpose() - hat(adjoint(r) * phi)).abs_diff_eq(glam::DMat3::ZERO, 1e-15));
/// ```
#[must_use]
pub fn adjoint(r: DMat3) -> DMat3 {
    r
}

/// Left Jacobian `J_l(φ) = I + ((1 − cos θ)/θ²)[φ]× + ((θ − sin θ)/θ³)[φ]×²`, so
/// that `exp(φ + δ) ≈ exp([J_l δ]×) exp(φ)`. Also `J_l(φ) ρ` is the translation of
/// the SE(3) exponential.
///
/// ```
/// # use versor::math::so3::left_jacobian;
/// # use glam::{DMat3, DVec3};
/// assert_eq!(left_jacobian(DVec3::ZERO), DMat3::IDENTITY);
/// ```
#[must_use]
pub fn left_jacobian(phi: DVec3) -> DMat3 {
    let (_, b, c) = rodrigues_coefficients(phi.length());
    let k = hat(phi);
    DMat3::IDENTITY + b * k + c * (k * k)
}

/// Right Jacobian `J_r(φ) = J_l(−φ) = J_l(φ)ᵀ`, so that
/// `exp(φ + δ) ≈ exp(φ) exp([J_r δ]×)`.
///
/// ```
/// # use versor::math::so3::{left_jacobian, right_jacobian};
/// # use glam::DVec3;
/// let phi = DVec3::new(0.3, 0.5, -1.0);
/// assert!(right_jacobian(phi).abs_diff_eq(left_jacobian(phi).transpose(), 1e-15));
/// ```
#[must_use]
pub fn right_jacobian(phi: DVec3) -> DMat3 {
    left_jacobian(-phi)
}

/// Inverse left Jacobian
/// `J_l⁻¹(φ) = I − ½[φ]× + (1/θ² − (1 + cos θ)/(2θ sin θ))[φ]×²`.
///
/// Domain: `|φ| < 2π` (it is singular at θ = 2π); Taylor branch
/// `1/12 + θ²/720 + θ⁴/30240` for small θ.
///
/// ```
/// # use versor::math::so3::{left_jacobian, left_jacobian_inverse};
/// # use glam::{DMat3, DVec3};
/// let phi = DVec3::new(1.0, -2.0, 0.5);
/// assert!((left_jacobian(phi) * left_jacobian_inverse(phi)).abs_diff_eq(DMat3::IDENTITY, 1e-14));
/// ```
#[must_use]
pub fn left_jacobian_inverse(phi: DVec3) -> DMat3 {
    let theta = phi.length();
    let d = if theta < SMALL_ANGLE {
        let t2 = theta * theta;
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        let half = 0.5 * theta;
        // (1/θ²)(1 − (θ/2) cot(θ/2)), the same coefficient written without 1/sin θ.
        (1.0 - half / half.tan()) / (theta * theta)
    };
    let k = hat(phi);
    DMat3::IDENTITY - 0.5 * k + d * (k * k)
}

/// Inverse right Jacobian `J_r⁻¹(φ) = J_l⁻¹(−φ)`. Domain `|φ| < 2π`.
///
/// ```
/// # use versor::math::so3::{right_jacobian, right_jacobian_inverse};
/// # use glam::{DMat3, DVec3};
/// let phi = DVec3::new(-0.2, 2.0, 0.4);
/// assert!((right_jacobian(phi) * right_jacobian_inverse(phi)).abs_diff_eq(DMat3::IDENTITY, 1e-14));
/// ```
#[must_use]
pub fn right_jacobian_inverse(phi: DVec3) -> DMat3 {
    left_jacobian_inverse(-phi)
}

/// Geodesic distance `‖log(Aᵀ B)‖ ∈ [0, π]` between two rotations (radians).
///
/// ```
/// # use versor::math::so3::{distance, exp};
/// # use glam::DVec3;
/// let a = exp(DVec3::new(0.0, 0.0, 0.5));
/// let b = exp(DVec3::new(0.0, 0.0, -0.25));
/// assert!((distance(a, b) - 0.75).abs() < 1e-15);
/// ```
#[must_use]
pub fn distance(a: DMat3, b: DMat3) -> f64 {
    log(a.transpose() * b).length()
}

/// Largest absolute entry of `MᵀM − I`: 0 for an orthogonal matrix.
///
/// ```
/// # use versor::math::so3::orthogonality_error;
/// assert_eq!(orthogonality_error(glam::DMat3::IDENTITY), 0.0);
/// ```
#[must_use]
pub fn orthogonality_error(m: DMat3) -> f64 {
    let e = m.transpose() * m - DMat3::IDENTITY;
    e.to_cols_array().iter().fold(0.0_f64, |acc, x| acc.max(x.abs()))
}

/// Why a 3×3 matrix is not accepted as a rotation.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum NotARotation {
    /// Some entry is NaN or infinite.
    #[error("the matrix has a non-finite entry")]
    NonFinite,
    /// `det M < 0`: a reflection, not a rotation.
    #[error("the matrix is a reflection (det = {det:.6})")]
    Reflection {
        /// The determinant found.
        det: f64,
    },
    /// `MᵀM − I` has an entry larger than the tolerance.
    #[error("the matrix is not orthogonal: max |M^T M − I| = {error:.3e} exceeds {tolerance:.0e}")]
    NotOrthogonal {
        /// The orthogonality error found ([`orthogonality_error`]).
        error: f64,
        /// The tolerance it was compared with.
        tolerance: f64,
    },
}

/// Projects a matrix within `tolerance` of SO(3) onto the nearest rotation (in the
/// Frobenius norm: the orthogonal polar factor), by Newton–Schulz iteration
/// `R ← R (3I − RᵀR)/2`, which converges quadratically from that close.
///
/// Errors when an entry is not finite, when `det M ≤ 0`, or when
/// `max |MᵀM − I| > tolerance`.
///
/// ```
/// # use versor::math::so3::{nearest_rotation, orthogonality_error};
/// # use glam::{DMat3, DVec3};
/// let m = DMat3::from_diagonal(DVec3::new(1.0 + 1e-7, 1.0, 1.0 - 1e-7));
/// let r = nearest_rotation(m, 1e-6).unwrap();
/// assert!(orthogonality_error(r) < 1e-15);
/// assert!(nearest_rotation(DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0)), 1e-6).is_err());
/// ```
pub fn nearest_rotation(m: DMat3, tolerance: f64) -> Result<DMat3, NotARotation> {
    nearest_rotation_noting(m, tolerance).map(|(r, _)| r)
}

/// [`nearest_rotation`], and how far `m` was from orthogonal
/// ([`orthogonality_error`] of `m`, which the tolerance was checked against).
///
/// ```
/// # use versor::math::so3::{nearest_rotation, nearest_rotation_noting, orthogonality_error};
/// # use glam::{DMat3, DVec3};
/// let m = DMat3::from_diagonal(DVec3::new(1.0 + 1e-7, 1.0, 1.0 - 1e-7));
/// let (r, error) = nearest_rotation_noting(m, 1e-6).unwrap();
/// assert_eq!((r, error), (nearest_rotation(m, 1e-6).unwrap(), orthogonality_error(m)));
/// ```
pub fn nearest_rotation_noting(m: DMat3, tolerance: f64) -> Result<(DMat3, f64), NotARotation> {
    if !m.is_finite() {
        return Err(NotARotation::NonFinite);
    }
    let det = m.determinant();
    if det <= 0.0 {
        return Err(NotARotation::Reflection { det });
    }
    let error = orthogonality_error(m);
    if error > tolerance {
        return Err(NotARotation::NotOrthogonal { error, tolerance });
    }
    let mut r = m;
    // Already orthogonal to rounding: leave the input bit-for-bit alone.
    let mut err = error;
    let mut iterations = 0;
    while err > 4.0 * f64::EPSILON && iterations < 6 {
        r = r * (0.5 * (3.0 * DMat3::IDENTITY - r.transpose() * r));
        err = orthogonality_error(r);
        iterations += 1;
    }
    Ok((r, error))
}

/// The rotation angle θ ∈ [0, π] of `R`, computed stably (see [`log`]).
///
/// ```
/// # use versor::math::so3::{angle, exp};
/// # use glam::DVec3;
/// assert!((angle(exp(DVec3::new(0.0, 0.0, -PI_ISH))) - PI_ISH).abs() < 1e-15);
/// # const PI_ISH: f64 = 3.0;
/// ```
#[must_use]
pub fn angle(r: DMat3) -> f64 {
    log(r).length().min(PI)
}
