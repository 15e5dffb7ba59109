//! The group of rigid motions SE(3), its Lie algebra se(3), screws, and the
//! subgroups of SE(3) that appear as joints of mechanisms.
//!
//! A motion is `world_from_body = (R, t)` acting as `p ↦ R p + t`. Tangent vectors
//! are twists `ξ = (v, ω)` (translational part first, as in Sophus and manif).

use super::{EPS, so3};
use glam::{DMat3, DVec3};

/// A rigid motion `p ↦ R p + t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Se3 {
    /// The rotation part R (a rotation matrix).
    pub rotation: DMat3,
    /// The translation part t.
    pub translation: DVec3,
}

/// An element of se(3): a twist `ξ = (v, ω)`; `hat(ξ) = [[ω]×, v; 0, 0]`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    /// Translational part v.
    pub v: DVec3,
    /// Rotational part ω (a rotation vector).
    pub omega: DVec3,
}

impl Twist {
    /// A twist from its two parts.
    ///
    /// ```
    /// # use versor::math::se3::Twist;
    /// # use glam::DVec3;
    /// assert_eq!(Twist::new(DVec3::X, DVec3::ZERO).v, DVec3::X);
    /// ```
    #[must_use]
    pub fn new(v: DVec3, omega: DVec3) -> Self {
        Self { v, omega }
    }

    /// The six numbers `(v, ω)`.
    ///
    /// ```
    /// # use versor::math::se3::Twist;
    /// # use glam::DVec3;
    /// assert_eq!(Twist::new(DVec3::X, DVec3::Z).to_array(), [1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[must_use]
    pub fn to_array(self) -> [f64; 6] {
        [self.v.x, self.v.y, self.v.z, self.omega.x, self.omega.y, self.omega.z]
    }

    /// Inverse of [`Twist::to_array`].
    ///
    /// ```
    /// # use versor::math::se3::Twist;
    /// let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    /// assert_eq!(Twist::from_array(a).to_array(), a);
    /// ```
    #[must_use]
    pub fn from_array(a: [f64; 6]) -> Self {
        Self::new(DVec3::new(a[0], a[1], a[2]), DVec3::new(a[3], a[4], a[5]))
    }

    /// The bracket of se(3): `[(v₁, ω₁), (v₂, ω₂)] = (ω₁ × v₂ − ω₂ × v₁, ω₁ × ω₂)`.
    ///
    /// ```
    /// # use versor::math::se3::Twist;
    /// # use glam::DVec3;
    /// let a = Twist::new(DVec3::X, DVec3::Z);
    /// assert_eq!(a.bracket(a), Twist::default());
    /// ```
    #[must_use]
    pub fn bracket(self, other: Self) -> Self {
        Self::new(self.omega.cross(other.v) - other.omega.cross(self.v), self.omega.cross(other.omega))
    }
}

/// A 6×6 matrix acting on twists `(v, ω)`, stored as four 3×3 blocks
/// `[[a, b], [c, d]]`: `(v, ω) ↦ (a v + b ω, c v + d ω)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mat6 {
    /// Top-left block (v → v).
    pub a: DMat3,
    /// Top-right block (ω → v).
    pub b: DMat3,
    /// Bottom-left block (v → ω).
    pub c: DMat3,
    /// Bottom-right block (ω → ω).
    pub d: DMat3,
}

impl Mat6 {
    /// Applies the matrix to a twist.
    ///
    /// ```
    /// # use versor::math::se3::{Mat6, Twist};
    /// # use glam::{DMat3, DVec3};
    /// let id = Mat6 { a: DMat3::IDENTITY, b: DMat3::ZERO, c: DMat3::ZERO, d: DMat3::IDENTITY };
    /// let xi = Twist::new(DVec3::X, DVec3::Y);
    /// assert_eq!(id.mul_twist(xi), xi);
    /// ```
    #[must_use]
    pub fn mul_twist(&self, x: Twist) -> Twist {
        Twist::new(self.a * x.v + self.b * x.omega, self.c * x.v + self.d * x.omega)
    }
}

/// The screw form of a motion: rotation by `angle` about the line through `point`
/// with unit direction `axis`, combined with translation `pitch · angle` along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Screw {
    /// A proper screw (angle > 0).
    Rotation {
        /// Unit direction of the screw axis.
        axis: DVec3,
        /// The point of the axis closest to the origin.
        point: DVec3,
        /// Translation per radian along the axis (0 for a pure rotation).
        pitch: f64,
        /// Rotation angle in `(0, π]` (radians).
        angle: f64,
    },
    /// A pure translation (infinite pitch) by `distance` along unit `direction`;
    /// the identity is a translation by 0 along x.
    Translation {
        /// Unit direction.
        direction: DVec3,
        /// Distance moved.
        distance: f64,
    },
}

impl Default for Se3 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Se3 {
    /// The identity motion.
    pub const IDENTITY: Self = Self { rotation: DMat3::IDENTITY, translation: DVec3::ZERO };

    /// A motion from its rotation and translation parts.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::{DMat3, DVec3};
    /// let m = Se3::new(DMat3::IDENTITY, DVec3::X);
    /// assert_eq!(m.transform_point(DVec3::ZERO), DVec3::X);
    /// ```
    #[must_use]
    pub fn new(rotation: DMat3, translation: DVec3) -> Self {
        Self { rotation, translation }
    }

    /// The action on points, `p ↦ R p + t`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let m = Se3::from_translation(DVec3::new(1.0, 2.0, 3.0));
    /// assert_eq!(m.transform_point(DVec3::ONE), DVec3::new(2.0, 3.0, 4.0));
    /// ```
    #[must_use]
    pub fn transform_point(&self, p: DVec3) -> DVec3 {
        self.rotation * p + self.translation
    }

    /// The action on free vectors (directions), `v ↦ R v`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// assert_eq!(Se3::from_translation(DVec3::ONE).transform_vector(DVec3::X), DVec3::X);
    /// ```
    #[must_use]
    pub fn transform_vector(&self, v: DVec3) -> DVec3 {
        self.rotation * v
    }

    /// Composition `(self ∘ other)(p) = self(other(p))`:
    /// `(R₁, t₁)(R₂, t₂) = (R₁R₂, R₁t₂ + t₁)`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let a = Se3::from_translation(DVec3::X);
    /// assert_eq!(a.compose(&a.inverse()), Se3::IDENTITY);
    /// ```
    #[must_use]
    pub fn compose(&self, other: &Self) -> Self {
        Self::new(self.rotation * other.rotation, self.rotation * other.translation + self.translation)
    }

    /// Inverse `(R, t)⁻¹ = (Rᵀ, −Rᵀ t)`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let m = Se3::from_revolute(DVec3::X, DVec3::Z, 1.0);
    /// assert!((m.inverse().transform_point(m.transform_point(DVec3::Y)) - DVec3::Y).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn inverse(&self) -> Self {
        let rt = self.rotation.transpose();
        Self::new(rt, -(rt * self.translation))
    }

    /// A pure translation (the subgroup T(3)).
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// assert_eq!(Se3::from_translation(DVec3::Y).translation, DVec3::Y);
    /// ```
    #[must_use]
    pub fn from_translation(t: DVec3) -> Self {
        Self::new(DMat3::IDENTITY, t)
    }

    /// A pure rotation about the origin (the subgroup SO(3), the spherical joint).
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::{DMat3, DVec3};
    /// assert_eq!(Se3::from_rotation(DMat3::IDENTITY), Se3::IDENTITY);
    /// ```
    #[must_use]
    pub fn from_rotation(r: DMat3) -> Self {
        Self::new(r, DVec3::ZERO)
    }

    /// SO(2) about a line: rotation by `angle` (radians) about the axis through
    /// `point` with unit direction `axis` (a revolute joint). Every point of the axis
    /// is fixed: `t = p − R p`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let m = Se3::from_revolute(DVec3::new(1.0, 0.0, 0.0), DVec3::Z, 2.0);
    /// assert!((m.transform_point(DVec3::new(1.0, 0.0, 5.0)) - DVec3::new(1.0, 0.0, 5.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_revolute(point: DVec3, axis: DVec3, angle: f64) -> Self {
        let r = so3::exp(angle * axis);
        Self::new(r, point - r * point)
    }

    /// T(1): translation by `distance` along the unit `direction` (a prismatic joint).
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// assert_eq!(Se3::from_prismatic(DVec3::Z, 2.0).translation, DVec3::new(0.0, 0.0, 2.0));
    /// ```
    #[must_use]
    pub fn from_prismatic(direction: DVec3, distance: f64) -> Self {
        Self::from_translation(distance * direction)
    }

    /// T(2): translation by `a e₁ + b e₂` within the plane spanned by the orthonormal
    /// `e1`, `e2`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// assert_eq!(Se3::from_planar_translation(DVec3::X, DVec3::Y, 1.0, 2.0).translation, DVec3::new(1.0, 2.0, 0.0));
    /// ```
    #[must_use]
    pub fn from_planar_translation(e1: DVec3, e2: DVec3, a: f64, b: f64) -> Self {
        Self::from_translation(a * e1 + b * e2)
    }

    /// SE(2): the planar motions of the plane through `origin` with unit `normal` and
    /// in-plane orthonormal `e1`, `e2 = normal × e1`: rotation by `angle` about the
    /// normal through `origin`, then translation `x e₁ + y e₂` (a planar joint). The
    /// plane is mapped onto itself.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let m = Se3::from_planar(DVec3::ZERO, DVec3::Z, DVec3::X, 0.5, 1.0, -2.0);
    /// assert!(m.transform_point(DVec3::new(3.0, 4.0, 0.0)).z.abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_planar(origin: DVec3, normal: DVec3, e1: DVec3, angle: f64, x: f64, y: f64) -> Self {
        let e2 = normal.cross(e1);
        Self::from_translation(x * e1 + y * e2).compose(&Self::from_revolute(origin, normal, angle))
    }

    /// SO(2)×T(1): the cylindrical joint, rotation by `angle` about the axis through
    /// `point` with unit `axis`, and slide by `distance` along it (the two commute).
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let m = Se3::from_cylindrical(DVec3::ZERO, DVec3::Z, 1.0, 3.0);
    /// assert!((m.transform_point(DVec3::ZERO) - DVec3::new(0.0, 0.0, 3.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_cylindrical(point: DVec3, axis: DVec3, angle: f64, distance: f64) -> Self {
        Self::from_prismatic(axis, distance).compose(&Self::from_revolute(point, axis, angle))
    }

    /// H(1): the helical (screw) joint with pitch `h` (length per radian): rotation by
    /// `angle` about the axis and translation `h · angle` along it. A one-parameter
    /// subgroup: `A(θ₁) A(θ₂) = A(θ₁ + θ₂)`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DVec3;
    /// let a = |t| Se3::from_helical(DVec3::X, DVec3::Z, 0.1, t);
    /// let (ab, c) = (a(0.4).compose(&a(0.9)), a(1.3));
    /// assert!((ab.translation - c.translation).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_helical(point: DVec3, axis: DVec3, pitch: f64, angle: f64) -> Self {
        Self::from_cylindrical(point, axis, angle, pitch * angle)
    }

    /// The exponential `exp(ξ) = (exp([ω]×), J_l(ω) v)`.
    ///
    /// ```
    /// # use versor::math::se3::{Se3, Twist};
    /// # use glam::DVec3;
    /// let m = Se3::exp(Twist::new(DVec3::new(1.0, 0.0, 0.0), DVec3::ZERO));
    /// assert_eq!(m.translation, DVec3::X);
    /// ```
    #[must_use]
    pub fn exp(xi: Twist) -> Self {
        Self::new(so3::exp(xi.omega), so3::left_jacobian(xi.omega) * xi.v)
    }

    /// The logarithm, inverse of [`Se3::exp`]: `ω = log R` with `|ω| ≤ π`,
    /// `v = J_l⁻¹(ω) t`.
    ///
    /// ```
    /// # use versor::math::se3::{Se3, Twist};
    /// # use glam::DVec3;
    /// let xi = Twist::new(DVec3::new(0.2, -1.0, 0.3), DVec3::new(0.5, 0.1, -0.7));
    /// let back = Se3::exp(xi).log();
    /// assert!((back.v - xi.v).length() < 1e-14 && (back.omega - xi.omega).length() < 1e-14);
    /// ```
    #[must_use]
    pub fn log(&self) -> Twist {
        let omega = so3::log(self.rotation);
        Twist::new(so3::left_jacobian_inverse(omega) * self.translation, omega)
    }

    /// The adjoint `Ad_(R,t) = [[R, [t]× R], [0, R]]` on twists `(v, ω)`, so that
    /// `X exp(ξ) X⁻¹ = exp(Ad_X ξ)`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::DMat3;
    /// assert_eq!(Se3::IDENTITY.adjoint().b, DMat3::ZERO);
    /// ```
    #[must_use]
    pub fn adjoint(&self) -> Mat6 {
        let r = self.rotation;
        Mat6 { a: r, b: so3::hat(self.translation) * r, c: DMat3::ZERO, d: r }
    }

    /// The screw form of the motion (Chasles' theorem): every rigid motion is a
    /// rotation about a line combined with a translation along it.
    ///
    /// From `ξ = log(self)`: `θ = |ω|`, `axis = ω/θ`, `pitch = axis·v/θ`,
    /// `point = axis × v / θ` (the axis point nearest the origin). With `ω = 0` the
    /// motion is a [`Screw::Translation`].
    ///
    /// ```
    /// # use versor::math::se3::{Screw, Se3};
    /// # use glam::DVec3;
    /// let m = Se3::from_helical(DVec3::new(1.0, 0.0, 0.0), DVec3::Z, 0.25, 1.0);
    /// let Screw::Rotation { axis, point, pitch, angle } = m.to_screw() else { panic!() };
    /// assert!((axis - DVec3::Z).length() < 1e-14 && (point - DVec3::X).length() < 1e-14);
    /// assert!((pitch - 0.25).abs() < 1e-14 && (angle - 1.0).abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn to_screw(&self) -> Screw {
        let xi = self.log();
        let theta = xi.omega.length();
        if theta < EPS {
            let d = self.translation.length();
            let direction = if d > 0.0 { self.translation / d } else { DVec3::X };
            return Screw::Translation { direction, distance: d };
        }
        let axis = xi.omega / theta;
        Screw::Rotation { axis, point: axis.cross(xi.v) / theta, pitch: axis.dot(xi.v) / theta, angle: theta }
    }

    /// Whether the two motions agree within `tol` in every entry.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// assert!(Se3::IDENTITY.abs_diff_eq(&Se3::IDENTITY, 0.0));
    /// ```
    #[must_use]
    pub fn abs_diff_eq(&self, other: &Self, tol: f64) -> bool {
        self.rotation.abs_diff_eq(other.rotation, tol) && self.translation.abs_diff_eq(other.translation, tol)
    }
}
