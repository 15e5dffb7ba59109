//! One interface for the matrix Lie groups of versor, so that one identity suite
//! (exp∘log, log∘exp, inverse, associativity, adjoint vs conjugation, Jacobi
//! identity, the Jacobians of exp against finite differences) runs for every group,
//! as in Sophus and manif.

use super::{quat, se3, so3};
use glam::{DMat3, DQuat, DVec3};

/// A Lie group with a vector tangent space.
pub trait LieGroup: Copy + std::fmt::Debug {
    /// Tangent vectors (elements of the Lie algebra in vector form).
    type Tangent: Copy + std::fmt::Debug + std::ops::Neg<Output = Self::Tangent>;
    /// Linear maps of tangents: the Jacobians.
    type Jacobian: Copy + std::fmt::Debug;
    /// Degrees of freedom (dimension of the tangent space).
    const DOF: usize;
    /// A short name for messages.
    const NAME: &'static str;

    /// The identity element.
    fn identity() -> Self;
    /// The group product `self · other`.
    fn compose(&self, other: &Self) -> Self;
    /// The inverse element.
    fn inverse(&self) -> Self;
    /// The exponential map.
    fn exp(tau: Self::Tangent) -> Self;
    /// The logarithm (principal branch).
    fn log(&self) -> Self::Tangent;
    /// The adjoint action `Ad_X τ`, defined by `X exp(τ) X⁻¹ = exp(Ad_X τ)`.
    fn adjoint_apply(&self, tau: Self::Tangent) -> Self::Tangent;
    /// The Lie bracket of the algebra.
    fn bracket(a: Self::Tangent, b: Self::Tangent) -> Self::Tangent;
    /// The left Jacobian of exp, `J_l(τ)`: `exp(τ + δ) ≈ exp(J_l δ) exp(τ)`.
    fn left_jacobian(tau: Self::Tangent) -> Self::Jacobian;
    /// The inverse of [`LieGroup::left_jacobian`].
    fn left_jacobian_inverse(tau: Self::Tangent) -> Self::Jacobian;
    /// The right Jacobian of exp, `J_r(τ) = J_l(−τ)`: `exp(τ + δ) ≈ exp(τ) exp(J_r δ)`.
    fn right_jacobian(tau: Self::Tangent) -> Self::Jacobian {
        Self::left_jacobian(-tau)
    }
    /// The inverse of [`LieGroup::right_jacobian`], `J_l⁻¹(−τ)`.
    fn right_jacobian_inverse(tau: Self::Tangent) -> Self::Jacobian {
        Self::left_jacobian_inverse(-tau)
    }
    /// A Jacobian applied to a tangent.
    fn jacobian_apply(j: &Self::Jacobian, tau: Self::Tangent) -> Self::Tangent;
    /// The tangent's coordinates.
    fn tangent_to_vec(tau: Self::Tangent) -> Vec<f64>;
    /// A tangent from coordinates (`DOF` of them).
    fn tangent_from_slice(c: &[f64]) -> Self::Tangent;
    /// The right plus of manif, `X ⊕ τ = X exp(τ)`: a step τ in the body's tangent.
    ///
    /// ```
    /// # use versor::math::lie::{LieGroup, So3};
    /// # use glam::DVec3;
    /// let x = So3::exp(DVec3::new(0.0, 0.0, 0.5));
    /// assert!((x.plus(DVec3::new(0.0, 0.0, 0.25)).log() - DVec3::new(0.0, 0.0, 0.75)).length() < 1e-15);
    /// ```
    #[must_use]
    fn plus(&self, tau: Self::Tangent) -> Self {
        self.compose(&Self::exp(tau))
    }
    /// The right minus, `Y ⊖ X = log(X⁻¹ Y)`, the step that [`LieGroup::plus`] takes
    /// from X to Y: `X ⊕ (Y ⊖ X) = Y`.
    ///
    /// ```
    /// # use versor::math::lie::{LieGroup, So3};
    /// # use glam::DVec3;
    /// let (x, y) = (So3::exp(DVec3::new(0.1, 0.0, 0.5)), So3::exp(DVec3::new(-0.3, 0.2, 0.0)));
    /// assert!((x.plus(y.minus(&x)).0 - y.0).abs_diff_eq(glam::DMat3::ZERO, 1e-15));
    /// ```
    #[must_use]
    fn minus(&self, other: &Self) -> Self::Tangent {
        other.inverse().compose(self).log()
    }
    /// A distance-like measure of how far `self` is from `other` (0 when equal):
    /// the norm of `log(self⁻¹ other)`.
    fn distance_to(&self, other: &Self) -> f64 {
        Self::tangent_to_vec(other.minus(self)).iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// A rotation matrix as an element of SO(3) (tangent: rotation vectors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct So3(pub DMat3);

fn v3(c: &[f64]) -> DVec3 {
    DVec3::new(c[0], c[1], c[2])
}

impl LieGroup for So3 {
    type Tangent = DVec3;
    type Jacobian = DMat3;
    const DOF: usize = 3;
    const NAME: &'static str = "SO(3)";
    fn identity() -> Self {
        Self(DMat3::IDENTITY)
    }
    fn compose(&self, other: &Self) -> Self {
        Self(self.0 * other.0)
    }
    fn inverse(&self) -> Self {
        Self(self.0.transpose())
    }
    fn exp(tau: DVec3) -> Self {
        Self(so3::exp(tau))
    }
    fn log(&self) -> DVec3 {
        so3::log(self.0)
    }
    fn adjoint_apply(&self, tau: DVec3) -> DVec3 {
        so3::adjoint(self.0) * tau
    }
    fn bracket(a: DVec3, b: DVec3) -> DVec3 {
        so3::bracket(a, b)
    }
    fn left_jacobian(tau: DVec3) -> DMat3 {
        so3::left_jacobian(tau)
    }
    fn left_jacobian_inverse(tau: DVec3) -> DMat3 {
        so3::left_jacobian_inverse(tau)
    }
    fn jacobian_apply(j: &DMat3, tau: DVec3) -> DVec3 {
        *j * tau
    }
    fn tangent_to_vec(tau: DVec3) -> Vec<f64> {
        tau.to_array().to_vec()
    }
    fn tangent_from_slice(c: &[f64]) -> DVec3 {
        v3(c)
    }
}

/// Unit quaternions as the group S³ = SU(2). The tangent is the rotation vector φ
/// with `q = exp(φ/2)`, so `exp` and `log` agree with SO(3) through the double
/// cover, but `log` reaches `|φ| < 2π`: `q` and `−q` stay apart. Near the identity
/// the two groups are one, so the Jacobians are SO(3)'s.
impl LieGroup for DQuat {
    type Tangent = DVec3;
    type Jacobian = DMat3;
    const DOF: usize = 3;
    const NAME: &'static str = "S3";
    fn identity() -> Self {
        DQuat::IDENTITY
    }
    fn compose(&self, other: &Self) -> Self {
        *self * *other
    }
    fn inverse(&self) -> Self {
        quat::conjugate(*self)
    }
    fn exp(tau: DVec3) -> Self {
        quat::exp(0.5 * tau)
    }
    fn log(&self) -> DVec3 {
        2.0 * quat::log(*self)
    }
    fn adjoint_apply(&self, tau: DVec3) -> DVec3 {
        quat::rotate(*self, tau)
    }
    fn bracket(a: DVec3, b: DVec3) -> DVec3 {
        a.cross(b)
    }
    fn left_jacobian(tau: DVec3) -> DMat3 {
        so3::left_jacobian(tau)
    }
    fn left_jacobian_inverse(tau: DVec3) -> DMat3 {
        so3::left_jacobian_inverse(tau)
    }
    fn jacobian_apply(j: &DMat3, tau: DVec3) -> DVec3 {
        *j * tau
    }
    fn tangent_to_vec(tau: DVec3) -> Vec<f64> {
        tau.to_array().to_vec()
    }
    fn tangent_from_slice(c: &[f64]) -> DVec3 {
        v3(c)
    }
}

impl LieGroup for se3::Se3 {
    type Tangent = se3::Twist;
    type Jacobian = se3::Mat6;
    const DOF: usize = 6;
    const NAME: &'static str = "SE(3)";
    fn identity() -> Self {
        Self::IDENTITY
    }
    fn compose(&self, other: &Self) -> Self {
        se3::Se3::compose(self, other)
    }
    fn inverse(&self) -> Self {
        se3::Se3::inverse(self)
    }
    fn exp(tau: se3::Twist) -> Self {
        se3::Se3::exp(tau)
    }
    fn log(&self) -> se3::Twist {
        se3::Se3::log(self)
    }
    fn adjoint_apply(&self, tau: se3::Twist) -> se3::Twist {
        self.adjoint().mul_twist(tau)
    }
    fn bracket(a: se3::Twist, b: se3::Twist) -> se3::Twist {
        a.bracket(b)
    }
    fn left_jacobian(tau: se3::Twist) -> se3::Mat6 {
        se3::left_jacobian(tau)
    }
    fn left_jacobian_inverse(tau: se3::Twist) -> se3::Mat6 {
        se3::left_jacobian_inverse(tau)
    }
    fn jacobian_apply(j: &se3::Mat6, tau: se3::Twist) -> se3::Twist {
        j.mul_twist(tau)
    }
    fn tangent_to_vec(tau: se3::Twist) -> Vec<f64> {
        tau.to_array().to_vec()
    }
    fn tangent_from_slice(c: &[f64]) -> se3::Twist {
        se3::Twist::new(v3(&c[..3]), v3(&c[3..6]))
    }
}
