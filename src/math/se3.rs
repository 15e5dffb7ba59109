//! The group of rigid motions SE(3), its Lie algebra se(3), screws, and the
//! subgroups of SE(3) that appear as joints of mechanisms.
//!
//! A motion is `world_from_body = (R, t)` acting as `p ↦ R p + t`. Tangent vectors
//! are twists `ξ = (v, ω)` (translational part first, as in Sophus and manif).

use super::{EPS, so3};
use glam::{DMat3, DMat4, DVec3};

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

    /// The small adjoint `ad_ξ = [[ω]×, [v]×; 0, [ω]×]`, the matrix of `ζ ↦ [ξ, ζ]`.
    ///
    /// ```
    /// # use versor::math::se3::Twist;
    /// # use glam::DVec3;
    /// let (a, b) = (Twist::new(DVec3::X, DVec3::Z), Twist::new(DVec3::Y, DVec3::X));
    /// assert_eq!(a.ad().mul_twist(b), a.bracket(b));
    /// ```
    #[must_use]
    pub fn ad(self) -> Mat6 {
        let w = so3::hat(self.omega);
        Mat6 { a: w, b: so3::hat(self.v), c: DMat3::ZERO, d: w }
    }
}

impl std::ops::Neg for Twist {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.v, -self.omega)
    }
}

/// The 4×4 matrix of a twist, `hat(ξ) = [[ω]×, v; 0, 0]`, so that
/// `exp(ξ) = expm(hat ξ)` as homogeneous matrices.
///
/// ```
/// # use versor::math::se3::{Twist, hat};
/// # use glam::{DVec3, DVec4};
/// let m = hat(Twist::new(DVec3::new(1.0, 2.0, 3.0), DVec3::Z));
/// assert_eq!(m.w_axis, DVec4::new(1.0, 2.0, 3.0, 0.0));
/// assert_eq!(m.x_axis, DVec4::new(0.0, 1.0, 0.0, 0.0)); // [ẑ]× x̂ = ŷ
/// ```
#[must_use]
pub fn hat(xi: Twist) -> DMat4 {
    let w = so3::hat(xi.omega);
    DMat4::from_cols(w.x_axis.extend(0.0), w.y_axis.extend(0.0), w.z_axis.extend(0.0), xi.v.extend(0.0))
}

/// The inverse of [`hat`]: the twist of a 4×4 matrix `[[W, v]; [0, 0]]`, reading ω
/// from W's skew part (as [`so3::vee`]); the bottom row is ignored.
///
/// ```
/// # use versor::math::se3::{Twist, hat, vee};
/// # use glam::DVec3;
/// let xi = Twist::new(DVec3::new(0.5, -1.0, 2.0), DVec3::new(0.1, 0.2, -0.3));
/// assert_eq!(vee(hat(xi)), xi);
/// ```
#[must_use]
pub fn vee(m: DMat4) -> Twist {
    let w = DMat3::from_cols(m.x_axis.truncate(), m.y_axis.truncate(), m.z_axis.truncate());
    Twist::new(m.w_axis.truncate(), so3::vee(w))
}

/// Barfoot's `Q(ρ, φ)`: the top-right block of the SE(3) left Jacobian,
/// `Q = ½[ρ]× + c₁ (φρ + ρφ + φρφ) + c₂ (φφρ + ρφφ − 3 φρφ) + c₃ (φρφφ + φφρφ)`
/// (φ, ρ standing for their cross-product matrices), with
/// `c₁ = (θ − sin θ)/θ³`, `c₂ = (θ²/2 + cos θ − 1)/θ⁴`,
/// `c₃ = (2θ − 3 sin θ + θ cos θ)/(2θ⁵)`, θ = |φ|.
fn q_block(rho: DVec3, phi: DVec3) -> DMat3 {
    let theta = phi.length();
    // below 0.1 rad the closed forms lose digits to cancellation (c₃'s numerator
    // is θ⁵/60 out of terms of size θ): their series, to the θ⁶ terms, whose next
    // terms are under 1e-15 there
    let (c1, c2, c3) = if theta < 0.1 {
        let t2 = theta * theta;
        let series = |k: [f64; 4]| k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]));
        (
            series([1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362_880.0]),
            series([1.0 / 24.0, -1.0 / 720.0, 1.0 / 40_320.0, -1.0 / 3_628_800.0]),
            series([1.0 / 120.0, -2.0 / 5040.0, 3.0 / 362_880.0, -4.0 / 39_916_800.0]),
        )
    } else {
        let (s, c) = theta.sin_cos();
        let t2 = theta * theta;
        (
            (theta - s) / (t2 * theta),
            (0.5 * t2 + c - 1.0) / (t2 * t2),
            (2.0 * theta - 3.0 * s + theta * c) / (2.0 * t2 * t2 * theta),
        )
    };
    let (p, r) = (so3::hat(phi), so3::hat(rho));
    let (pr, rp, prp) = (p * r, r * p, p * r * p);
    0.5 * r + c1 * (pr + rp + prp) + c2 * (p * pr + rp * p - 3.0 * prp) + c3 * (prp * p + p * prp)
}

/// The left Jacobian of SE(3), `𝒥_l(ξ) = [[J_l(ω), Q(v, ω)]; [0, J_l(ω)]]` on twists
/// `(v, ω)` (Barfoot, *State Estimation for Robotics*, 7.1.5), so that
/// `exp(ξ + δ) ≈ exp(𝒥_l δ) exp(ξ)`; it is also `Σ adₙ ξ / (n+1)!`.
///
/// Domain: |ω| < 2π. Accuracy: about 1e-15 relative, with series for |ω| < 0.1.
///
/// ```
/// # use versor::math::se3::{Mat6, Twist, left_jacobian};
/// # use glam::DVec3;
/// assert_eq!(left_jacobian(Twist::default()), Mat6::IDENTITY);
/// // a pure translation moves nothing: 𝒥 = [[I, ½[v]×]; [0, I]]
/// let j = left_jacobian(Twist::new(DVec3::X, DVec3::ZERO));
/// assert_eq!(j.b.y_axis, DVec3::new(0.0, 0.0, 0.5));
/// ```
#[must_use]
pub fn left_jacobian(xi: Twist) -> Mat6 {
    let j = so3::left_jacobian(xi.omega);
    Mat6 { a: j, b: q_block(xi.v, xi.omega), c: DMat3::ZERO, d: j }
}

/// The right Jacobian `𝒥_r(ξ) = 𝒥_l(−ξ)`, so that `exp(ξ + δ) ≈ exp(ξ) exp(𝒥_r δ)`.
///
/// ```
/// # use versor::math::se3::{Se3, Twist, left_jacobian, right_jacobian};
/// # use glam::DVec3;
/// // 𝒥_l = Ad_exp(ξ) 𝒥_r
/// let xi = Twist::new(DVec3::new(1.0, -0.5, 0.2), DVec3::new(0.3, 0.8, -0.4));
/// let (l, r) = (left_jacobian(xi), Se3::exp(xi).adjoint() * right_jacobian(xi));
/// assert!(l.abs_diff_eq(&r, 1e-14));
/// ```
#[must_use]
pub fn right_jacobian(xi: Twist) -> Mat6 {
    left_jacobian(-xi)
}

/// The inverse left Jacobian,
/// `𝒥_l⁻¹ = [[J_l⁻¹, −J_l⁻¹ Q J_l⁻¹]; [0, J_l⁻¹]]` (J_l and Q as in [`left_jacobian`]).
/// Domain: |ω| < 2π.
///
/// ```
/// # use versor::math::se3::{Mat6, Twist, left_jacobian, left_jacobian_inverse};
/// # use glam::DVec3;
/// let xi = Twist::new(DVec3::new(0.4, 1.0, -2.0), DVec3::new(-1.0, 0.5, 1.5));
/// assert!((left_jacobian(xi) * left_jacobian_inverse(xi)).abs_diff_eq(&Mat6::IDENTITY, 1e-14));
/// ```
#[must_use]
pub fn left_jacobian_inverse(xi: Twist) -> Mat6 {
    let ji = so3::left_jacobian_inverse(xi.omega);
    Mat6 { a: ji, b: -(ji * q_block(xi.v, xi.omega) * ji), c: DMat3::ZERO, d: ji }
}

/// The inverse right Jacobian `𝒥_r⁻¹(ξ) = 𝒥_l⁻¹(−ξ)`. Domain: |ω| < 2π.
///
/// ```
/// # use versor::math::se3::{Mat6, Twist, right_jacobian, right_jacobian_inverse};
/// # use glam::DVec3;
/// let xi = Twist::new(DVec3::new(-3.0, 0.1, 0.7), DVec3::new(0.2, -2.5, 0.9));
/// assert!((right_jacobian_inverse(xi) * right_jacobian(xi)).abs_diff_eq(&Mat6::IDENTITY, 1e-14));
/// ```
#[must_use]
pub fn right_jacobian_inverse(xi: Twist) -> Mat6 {
    left_jacobian_inverse(-xi)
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
    /// The 6×6 identity.
    pub const IDENTITY: Self = Self { a: DMat3::IDENTITY, b: DMat3::ZERO, c: DMat3::ZERO, d: DMat3::IDENTITY };

    /// Whether every entry is within `tol` of `other`'s.
    ///
    /// ```
    /// # use versor::math::se3::Mat6;
    /// assert!(Mat6::IDENTITY.abs_diff_eq(&Mat6::IDENTITY, 0.0));
    /// ```
    #[must_use]
    pub fn abs_diff_eq(&self, other: &Self, tol: f64) -> bool {
        self.a.abs_diff_eq(other.a, tol)
            && self.b.abs_diff_eq(other.b, tol)
            && self.c.abs_diff_eq(other.c, tol)
            && self.d.abs_diff_eq(other.d, tol)
    }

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

/// The block product `[[a, b], [c, d]] · [[a', b'], [c', d']]`.
///
/// ```
/// # use versor::math::se3::{Mat6, Se3};
/// # use glam::DVec3;
/// let m = Se3::from_translation(DVec3::X).adjoint();
/// assert_eq!(m * Mat6::IDENTITY, m);
/// ```
impl std::ops::Mul for Mat6 {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self {
            a: self.a * o.a + self.b * o.c,
            b: self.a * o.b + self.b * o.d,
            c: self.c * o.a + self.d * o.c,
            d: self.c * o.b + self.d * o.d,
        }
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

    /// The homogeneous 4×4 matrix `[[R, t]; [0, 1]]`.
    ///
    /// ```
    /// # use versor::math::se3::Se3;
    /// # use glam::{DVec3, DVec4};
    /// let m = Se3::from_translation(DVec3::X).to_homogeneous();
    /// assert_eq!(m * DVec4::new(0.0, 0.0, 0.0, 1.0), DVec4::new(1.0, 0.0, 0.0, 1.0));
    /// ```
    #[must_use]
    pub fn to_homogeneous(&self) -> DMat4 {
        let r = self.rotation;
        DMat4::from_cols(r.x_axis.extend(0.0), r.y_axis.extend(0.0), r.z_axis.extend(0.0), self.translation.extend(1.0))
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
