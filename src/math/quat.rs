//! Unit quaternions: the group S³ ≅ SU(2), the double cover of SO(3).
//!
//! Hamilton convention, `q = w + xi + yj + zk`, `ij = k`. glam's [`DQuat`] stores
//! `(x, y, z, w)`; the 4×4 matrices here act on **scalar-first** column vectors
//! `(w, x, y, z)` (see [`to_wxyz`]), as in the lecture notes and at every boundary.
//!
//! A unit quaternion acts on a vector by `v' = q v q*` (active rotation). `q` and
//! `-q` give the same rotation: functions that return a rotation pick the
//! [`canonical`] sign, functions that work on S³ keep the sign.

use super::SMALL_ANGLE;
use glam::{DMat4, DQuat, DVec3, DVec4};

/// The quaternion's components scalar first, `[w, x, y, z]`.
///
/// ```
/// # use versor::math::quat::to_wxyz;
/// # use glam::DQuat;
/// assert_eq!(to_wxyz(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0)), [4.0, 1.0, 2.0, 3.0]);
/// ```
#[must_use]
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// Builds a quaternion from scalar-first components `[w, x, y, z]` (not normalized).
///
/// ```
/// # use versor::math::quat::from_wxyz;
/// assert_eq!(from_wxyz([1.0, 0.0, 0.0, 0.0]), glam::DQuat::IDENTITY);
/// ```
#[must_use]
pub fn from_wxyz(wxyz: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(wxyz[1], wxyz[2], wxyz[3], wxyz[0])
}

/// The quaternion as a scalar-first 4-vector `(w, x, y, z)` for use with
/// [`left_matrix`] and [`right_matrix`].
///
/// ```
/// # use versor::math::quat::to_wxyz_vec4;
/// # use glam::{DQuat, DVec4};
/// assert_eq!(to_wxyz_vec4(DQuat::IDENTITY), DVec4::new(1.0, 0.0, 0.0, 0.0));
/// ```
#[must_use]
pub fn to_wxyz_vec4(q: DQuat) -> DVec4 {
    DVec4::new(q.w, q.x, q.y, q.z)
}

/// Inverse of [`to_wxyz_vec4`]: reads `(w, x, y, z)` from a 4-vector.
///
/// ```
/// # use versor::math::quat::{from_wxyz_vec4, to_wxyz_vec4};
/// # use glam::DQuat;
/// let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9);
/// assert_eq!(from_wxyz_vec4(to_wxyz_vec4(q)), q);
/// ```
#[must_use]
pub fn from_wxyz_vec4(v: DVec4) -> DQuat {
    DQuat::from_xyzw(v.y, v.z, v.w, v.x)
}

/// Builds a 4×4 matrix from its rows (glam is column-major).
fn from_rows(r: [[f64; 4]; 4]) -> DMat4 {
    DMat4::from_cols_array_2d(&r).transpose()
}

/// The left-multiplication matrix `p^L`, so that `p ⊙ q = p^L q` on scalar-first
/// vectors:
///
/// ```text
///        ⎡ w  -x  -y  -z ⎤
/// p^L =  ⎢ x   w  -z   y ⎥
///        ⎢ y   z   w  -x ⎥
///        ⎣ z  -y   x   w ⎦
/// ```
///
/// For a unit `p` it is orthogonal: left multiplication is a rotation of R⁴.
///
/// ```
/// # use versor::math::quat::*;
/// # use glam::DQuat;
/// let p = DQuat::from_xyzw(0.1, -0.4, 0.2, 0.8);
/// let q = DQuat::from_xyzw(0.5, 0.3, -0.2, 0.1);
/// assert!((left_matrix(p) * to_wxyz_vec4(q) - to_wxyz_vec4(p * q)).length() < 1e-15);
/// ```
#[must_use]
pub fn left_matrix(p: DQuat) -> DMat4 {
    let DQuat { x, y, z, w } = p;
    from_rows([[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]])
}

/// The right-multiplication matrix `q^R`, so that `p ⊙ q = q^R p` on scalar-first
/// vectors:
///
/// ```text
///        ⎡ w  -x  -y  -z ⎤
/// q^R =  ⎢ x   w   z  -y ⎥
///        ⎢ y  -z   w   x ⎥
///        ⎣ z   y  -x   w ⎦
/// ```
///
/// ```
/// # use versor::math::quat::*;
/// # use glam::DQuat;
/// let p = DQuat::from_xyzw(0.1, -0.4, 0.2, 0.8);
/// let q = DQuat::from_xyzw(0.5, 0.3, -0.2, 0.1);
/// assert!((right_matrix(q) * to_wxyz_vec4(p) - to_wxyz_vec4(p * q)).length() < 1e-15);
/// ```
#[must_use]
pub fn right_matrix(q: DQuat) -> DMat4 {
    let DQuat { x, y, z, w } = q;
    from_rows([[w, -x, -y, -z], [x, w, z, -y], [y, -z, w, x], [z, y, -x, w]])
}

/// Hamilton product `p ⊙ q = (p_w q_w − p_v·q_v, p_w q_v + q_w p_v + p_v × q_v)`.
///
/// Same as glam's `p * q`; spelled out so that the convention is visible.
///
/// ```
/// # use versor::math::quat::mul;
/// # use glam::DQuat;
/// let (i, j, k) = (DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0));
/// assert_eq!(mul(i, j), k); // Hamilton: ij = k
/// ```
#[must_use]
pub fn mul(p: DQuat, q: DQuat) -> DQuat {
    let (pv, qv) = (p.xyz(), q.xyz());
    let v = p.w * qv + q.w * pv + pv.cross(qv);
    DQuat::from_xyzw(v.x, v.y, v.z, p.w * q.w - pv.dot(qv))
}

/// Conjugate `q* = w − xi − yj − zk`.
///
/// ```
/// # use versor::math::quat::conjugate;
/// # use glam::DQuat;
/// assert_eq!(conjugate(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0)), DQuat::from_xyzw(-1.0, -2.0, -3.0, 4.0));
/// ```
#[must_use]
pub fn conjugate(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, -q.z, q.w)
}

/// Inverse `q⁻¹ = q* / |q|²`; for a unit quaternion it equals the conjugate.
///
/// Precondition: `q ≠ 0` (returns non-finite components otherwise).
///
/// ```
/// # use versor::math::quat::inverse;
/// # use glam::DQuat;
/// let q = DQuat::from_xyzw(0.0, 0.0, 2.0, 0.0);
/// assert!((q * inverse(q) - DQuat::IDENTITY).length() < 1e-15);
/// ```
#[must_use]
pub fn inverse(q: DQuat) -> DQuat {
    let n2 = q.length_squared();
    let c = conjugate(q);
    DQuat::from_xyzw(c.x / n2, c.y / n2, c.z / n2, c.w / n2)
}

/// Scales `q` to unit length; `None` when `q` is zero or not finite. Exact for
/// every finite `q` (scaled by its largest component first, so `|q|²` neither
/// overflows near 1e154 nor underflows near 1e-154).
///
/// ```
/// # use versor::math::quat::normalize;
/// # use glam::DQuat;
/// assert_eq!(normalize(DQuat::from_xyzw(0.0, 0.0, 0.0, 2.0)), Some(DQuat::IDENTITY));
/// assert_eq!(normalize(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
/// assert_eq!(normalize(DQuat::from_xyzw(0.0, 0.0, 0.0, 1e-300)), Some(DQuat::IDENTITY));
/// ```
#[must_use]
pub fn normalize(q: DQuat) -> Option<DQuat> {
    let m = q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs());
    if !(q.is_finite() && m > 0.0) {
        return None;
    }
    let q = q / m;
    Some(q / q.length())
}

/// `|v|` without overflow or underflow in `|v|²`, for any finite `v` (scaled by its
/// largest component first). Overflows only where `|v|` itself exceeds `f64::MAX`.
///
/// ```
/// # use versor::math::quat::length;
/// # use glam::DVec3;
/// assert_eq!(length(DVec3::new(3e300, 4e300, 0.0)), 5e300);
/// assert_eq!(length(DVec3::new(3e-320, 0.0, 0.0)), 3e-320);
/// ```
#[must_use]
pub fn length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !v.is_finite() { v.length() } else { m * (v / m).length() }
}

/// Whether `| |q| − 1 | ≤ tol`.
///
/// ```
/// # use versor::math::quat::is_unit;
/// assert!(is_unit(glam::DQuat::IDENTITY, 1e-12));
/// ```
#[must_use]
pub fn is_unit(q: DQuat, tol: f64) -> bool {
    (q.length() - 1.0).abs() <= tol
}

/// The canonical sign of a rotation: `w > 0`, or when `w = 0` the first non-zero of
/// `x, y, z` positive. `q` and `-q` map to the same quaternion.
///
/// ```
/// # use versor::math::quat::canonical;
/// # use glam::DQuat;
/// let q = DQuat::from_xyzw(0.0, -1.0, 0.0, 0.0);
/// assert_eq!(canonical(q), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
/// assert_eq!(canonical(-q), canonical(q));
/// ```
#[must_use]
pub fn canonical(q: DQuat) -> DQuat {
    let first = [q.w, q.x, q.y, q.z].into_iter().find(|c| *c != 0.0).unwrap_or(1.0);
    if first < 0.0 { -q } else { q }
}

/// Whether `q` already has the [`canonical`] sign.
///
/// ```
/// # use versor::math::quat::is_canonical;
/// assert!(is_canonical(glam::DQuat::IDENTITY));
/// assert!(!is_canonical(-glam::DQuat::IDENTITY));
/// ```
#[must_use]
pub fn is_canonical(q: DQuat) -> bool {
    canonical(q) == q
}

/// `sin(θ)/θ`, with a Taylor branch below [`SMALL_ANGLE`].
pub(crate) fn sinc(theta: f64) -> f64 {
    if theta.abs() < SMALL_ANGLE {
        let t2 = theta * theta;
        1.0 - t2 / 6.0 + t2 * t2 / 120.0
    } else {
        theta.sin() / theta
    }
}

/// Quaternion exponential of a pure quaternion `v = (0, v)`:
/// `exp(v) = (cos|v|, sin|v| · v/|v|)`.
///
/// This is the group exponential of S³: `exp(θn/2)` is the rotation by θ about `n`
/// (note the half angle; [`from_rotvec`] takes the full angle). Exact for all `v`,
/// with a Taylor branch for `|v| < 1e-4`.
///
/// ```
/// # use versor::math::quat::exp;
/// # use glam::DVec3;
/// let q = exp(DVec3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
/// assert!((q.z - 1.0).abs() < 1e-15 && q.w.abs() < 1e-15); // k
/// ```
#[must_use]
pub fn exp(v: DVec3) -> DQuat {
    let theta = length(v);
    // sin θ · (v/θ) rather than (sin θ/θ) · v: the same, and finite for huge v
    let s = if theta < SMALL_ANGLE { sinc(theta) * v } else { theta.sin() * (v / theta) };
    DQuat::from_xyzw(s.x, s.y, s.z, theta.cos())
}

/// Quaternion logarithm of a unit quaternion: the pure quaternion `v` with
/// `exp(v) = q` and `|v| ∈ [0, π]`, computed as `atan2(|q_v|, w) · q_v/|q_v|`
/// (never `acos w`, which loses half the digits near `|v| = 0` and `π`).
///
/// Precondition: `q` is a unit quaternion. At `q = −1` the axis is undefined and
/// `(π, 0, 0)` is returned.
///
/// ```
/// # use versor::math::quat::{exp, log};
/// # use glam::DVec3;
/// let v = DVec3::new(0.3, -1.1, 0.4);
/// assert!((log(exp(v)) - v).length() < 1e-15);
/// ```
#[must_use]
pub fn log(q: DQuat) -> DVec3 {
    let v = q.xyz();
    let n = v.length();
    if n == 0.0 {
        return if q.w >= 0.0 { DVec3::ZERO } else { DVec3::new(std::f64::consts::PI, 0.0, 0.0) };
    }
    let theta = n.atan2(q.w);
    // For tiny |v| with w > 0, atan2(n, w)/n → 1/w (1 − n²/(3w²)); both branches
    // agree to rounding, the direct one keeps the formula visibly exact.
    v * (theta / n)
}

/// Power `q^t = exp(t log q)` of a unit quaternion; `t` real.
///
/// Follows the path that `log` picks (`|log q| ≤ π`), so `q^t` for `t ∈ [0, 1]`
/// moves along the shorter S³ arc from 1 to `q` (not necessarily the shorter
/// rotation: use [`canonical`] first for that).
///
/// ```
/// # use versor::math::quat::pow;
/// # use glam::{DQuat, DVec3};
/// let q = DQuat::from_axis_angle(DVec3::Z, 1.2);
/// assert!((pow(q, 0.5) * pow(q, 0.5) - q).length() < 1e-15);
/// ```
#[must_use]
pub fn pow(q: DQuat, t: f64) -> DQuat {
    exp(t * log(q))
}

/// Spherical linear interpolation on the short path:
/// `slerp(a, b, t) = a (a* b')^t` with `b' = ±b` chosen so that `a·b' ≥ 0`.
///
/// Constant angular speed; `t = 0` gives `a`, `t = 1` gives `b'` (the same rotation
/// as `b`). Stable for `a ≈ b` (no division by `sin θ`).
///
/// ```
/// # use versor::math::quat::{slerp, angle_between};
/// # use glam::{DQuat, DVec3};
/// let a = DQuat::IDENTITY;
/// let b = DQuat::from_axis_angle(DVec3::X, 3.0);
/// let m = slerp(a, -b, 0.5); // −b is the same rotation; the short path is taken
/// assert!((angle_between(a, m) - 1.5).abs() < 1e-14);
/// ```
#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    mul(a, pow(mul(conjugate(a), b), t))
}

/// The rotation angle of `a* b`, in `[0, π]`: the geodesic distance in SO(3)
/// between the rotations of `a` and `b` (so `angle_between(q, -q) = 0`).
///
/// Computed as `2 atan2(|v|, |w|)` of `a* b`: accurate near 0 and near π.
///
/// ```
/// # use versor::math::quat::angle_between;
/// # use glam::{DQuat, DVec3};
/// let q = DQuat::from_axis_angle(DVec3::Y, 0.7);
/// assert!((angle_between(DQuat::IDENTITY, q) - 0.7).abs() < 1e-15);
/// assert!(angle_between(q, -q) < 1e-15);
/// ```
#[must_use]
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    let d = mul(conjugate(a), b);
    2.0 * d.xyz().length().atan2(d.w.abs())
}

/// Great-circle distance on S³ between `a` and `b`, in `[0, π]`; keeps `q` and `−q`
/// apart (`s3_distance(q, −q) = π`). Equals half the rotation angle of `a* b` when
/// `a·b ≥ 0`. Computed as `2 atan2(|a − b|, |a + b|)`.
///
/// ```
/// # use versor::math::quat::s3_distance;
/// # use glam::DQuat;
/// assert!((s3_distance(DQuat::IDENTITY, -DQuat::IDENTITY) - std::f64::consts::PI).abs() < 1e-15);
/// ```
#[must_use]
pub fn s3_distance(a: DQuat, b: DQuat) -> f64 {
    2.0 * (a - b).length().atan2((a + b).length())
}

/// Rotates `v` by the unit quaternion `q`: `v' = q v q*`.
///
/// ```
/// # use versor::math::quat::rotate;
/// # use glam::{DQuat, DVec3};
/// let q = DQuat::from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2);
/// assert!((rotate(q, DVec3::X) - DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn rotate(q: DQuat, v: DVec3) -> DVec3 {
    // q v q* = v + 2w (q_v × v) + 2 q_v × (q_v × v)
    let u = q.xyz();
    let t = 2.0 * u.cross(v);
    v + q.w * t + u.cross(t)
}

/// Jacobian of `f(q) = q p q*` with respect to the four components of `q`
/// (scalar first: columns `∂f/∂w, ∂f/∂x, ∂f/∂y, ∂f/∂z`), the bilinear formula
/// evaluated at any `q` (unit or not):
///
/// ```text
/// ∂(q p q*)/∂q = 2 [ w p + q_v × p  |  (q_v·p) I + q_v pᵀ − p q_vᵀ − w [p]× ]
/// ```
///
/// ```
/// # use versor::math::quat::rotate_jacobian_wrt_q;
/// # use glam::{DQuat, DVec3};
/// let cols = rotate_jacobian_wrt_q(DQuat::IDENTITY, DVec3::X);
/// assert_eq!(cols[0], 2.0 * DVec3::X);            // scaling q scales q p q* by |q|²
/// assert_eq!(cols[3], 2.0 * DVec3::Y);            // a small z-turn moves x toward y
/// ```
#[must_use]
pub fn rotate_jacobian_wrt_q(q: DQuat, p: DVec3) -> [DVec3; 4] {
    let v = q.xyz();
    let w = q.w;
    let col = |e: DVec3, vj: f64, pj: f64| 2.0 * (v.dot(p) * e + v * pj - p * vj - w * p.cross(e));
    [2.0 * (w * p + v.cross(p)), col(DVec3::X, v.x, p.x), col(DVec3::Y, v.y, p.y), col(DVec3::Z, v.z, p.z)]
}

/// Rotation by `angle` (radians, any real) about the unit `axis`:
/// `q = (cos(θ/2), sin(θ/2) n)`.
///
/// Precondition: `axis` has unit length.
///
/// ```
/// # use versor::math::quat::from_axis_angle;
/// # use glam::DVec3;
/// let q = from_axis_angle(DVec3::X, std::f64::consts::PI);
/// assert!((q.x - 1.0).abs() < 1e-15 && q.w.abs() < 1e-15);
/// ```
#[must_use]
pub fn from_axis_angle(axis: DVec3, angle: f64) -> DQuat {
    let (s, c) = (0.5 * angle).sin_cos();
    let v = s * axis;
    DQuat::from_xyzw(v.x, v.y, v.z, c)
}

/// Unit axis and angle in `[0, π]` of the rotation `q` (unit). The identity gives
/// axis `(1, 0, 0)` and angle 0; a half turn gives the axis of the canonical sign.
///
/// ```
/// # use versor::math::quat::{from_axis_angle, to_axis_angle};
/// # use glam::DVec3;
/// let (axis, angle) = to_axis_angle(from_axis_angle(-DVec3::Z, 0.5));
/// assert!((axis + DVec3::Z).length() < 1e-15 && (angle - 0.5).abs() < 1e-15);
/// ```
#[must_use]
pub fn to_axis_angle(q: DQuat) -> (DVec3, f64) {
    let q = canonical(q);
    let v = q.xyz();
    let n = v.length();
    if n == 0.0 {
        return (DVec3::X, 0.0);
    }
    (v / n, 2.0 * n.atan2(q.w))
}

/// Rotation from a rotation vector `φ = θ n` (angle θ = |φ| radians about `n`):
/// `q = exp(φ/2)`.
///
/// ```
/// # use versor::math::quat::{from_rotvec, from_axis_angle};
/// # use glam::DVec3;
/// let q = from_rotvec(DVec3::new(0.0, 2.0, 0.0));
/// assert!((q - from_axis_angle(DVec3::Y, 2.0)).length() < 1e-15);
/// ```
#[must_use]
pub fn from_rotvec(phi: DVec3) -> DQuat {
    exp(0.5 * phi)
}

/// Rotation vector of `q` with norm in `[0, π]`: `φ = 2 log(canonical(q))`.
///
/// ```
/// # use versor::math::quat::{from_rotvec, to_rotvec};
/// # use glam::DVec3;
/// let phi = DVec3::new(0.1, -0.2, 0.3);
/// assert!((to_rotvec(from_rotvec(phi)) - phi).length() < 1e-15);
/// ```
#[must_use]
pub fn to_rotvec(q: DQuat) -> DVec3 {
    2.0 * log(canonical(q))
}

/// Rotation from modified Rodrigues parameters `p = n tan(θ/4)`:
/// `q = ((1 − |p|²), 2p) / (1 + |p|²)`. Any finite `p` is valid; `p` and its
/// shadow `−p/|p|²` give the same rotation (and opposite quaternions: for
/// `|p| > 1` this is computed as `−from_mrp(shadow)`, so `|p|²` never overflows).
///
/// ```
/// # use versor::math::quat::{from_mrp, from_axis_angle};
/// # use glam::DVec3;
/// let q = from_mrp(DVec3::new(0.0, 0.0, 1.0)); // tan(θ/4) = 1: θ = π
/// assert!((q - from_axis_angle(DVec3::Z, std::f64::consts::PI)).length() < 1e-15);
/// ```
#[must_use]
pub fn from_mrp(p: DVec3) -> DQuat {
    let n = length(p);
    if n > 1.0 {
        let shadow = -(p / n) / n;
        return -from_mrp(shadow);
    }
    let s = p.length_squared();
    let v = 2.0 * p / (1.0 + s);
    DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - s) / (1.0 + s))
}

/// Modified Rodrigues parameters `p = q_v / (1 + w)` of the canonical sign, so
/// `|p| = tan(θ/4) ≤ 1`. This is also the stereographic projection of `q` from −1.
///
/// ```
/// # use versor::math::quat::{from_mrp, to_mrp};
/// # use glam::DVec3;
/// let p = DVec3::new(0.2, 0.1, -0.3);
/// assert!((to_mrp(from_mrp(p)) - p).length() < 1e-15);
/// ```
#[must_use]
pub fn to_mrp(q: DQuat) -> DVec3 {
    let q = canonical(q);
    q.xyz() / (1.0 + q.w)
}

/// Rotation from a Gibbs vector (the classical Rodrigues parameters) `g = n tan(θ/2)`:
/// `q = (1, g) / √(1 + |g|²)`. Any finite `g` is valid; a half-turn (θ = π) is its
/// limit as `|g| → ∞` and has none. (OpenCV's "Rodrigues" vector is the rotation
/// vector θ n, not this.) For `|g| > 1` this is computed as `(1/|g|, ĝ) / √(1 +
/// 1/|g|²)`, so `|g|²` never overflows.
///
/// ```
/// # use versor::math::quat::{from_gibbs, from_axis_angle};
/// # use glam::DVec3;
/// let q = from_gibbs(DVec3::new(0.0, 0.0, 1.0)); // tan(θ/2) = 1: θ = 90°
/// assert!((q - from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2)).length() < 1e-15);
/// ```
#[must_use]
pub fn from_gibbs(g: DVec3) -> DQuat {
    let n = length(g);
    if n > 1.0 {
        let v = g / n;
        let w = 1.0 / n;
        return DQuat::from_xyzw(v.x, v.y, v.z, w) * (1.0 / (1.0 + w * w).sqrt());
    }
    DQuat::from_xyzw(g.x, g.y, g.z, 1.0) * (1.0 / (1.0 + n * n).sqrt())
}

/// Gibbs vector (classical Rodrigues parameters) `g = q_v / w = n tan(θ/2)` of the
/// unit quaternion `q`, the same for `q` and `−q`; `None` for a half-turn, where it is
/// infinite. Its size grows as `2/(π − θ)` near one, with the relative error of `w`,
/// so a `w` within `f64::EPSILON` of 0 (θ within 4.4e-16 rad of π, as 180° in degrees
/// is once converted: cos 90° is 6.1e-17 in f64) is taken as the half-turn it rounds.
///
/// ```
/// # use versor::math::quat::{from_axis_angle, to_gibbs};
/// # use glam::DVec3;
/// let axis = DVec3::ONE.normalize();
/// let g = to_gibbs(from_axis_angle(axis, 120f64.to_radians())).unwrap(); // tan 60° = √3
/// assert!((g - DVec3::ONE).length() < 1e-14);
/// assert_eq!(to_gibbs(from_axis_angle(DVec3::X, std::f64::consts::PI)), None);
/// ```
#[must_use]
pub fn to_gibbs(q: DQuat) -> Option<DVec3> {
    (q.w.abs() > f64::EPSILON).then(|| q.xyz() / q.w)
}

/// Rotation matrix of the unit quaternion `q` (`R v = q v q*`).
///
/// ```
/// # use versor::math::quat::to_matrix;
/// # use glam::{DMat3, DQuat};
/// assert_eq!(to_matrix(DQuat::IDENTITY), DMat3::IDENTITY);
/// ```
#[must_use]
pub fn to_matrix(q: DQuat) -> glam::DMat3 {
    let DQuat { x, y, z, w } = q;
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz) = (x * y, x * z, y * z);
    let (wx, wy, wz) = (w * x, w * y, w * z);
    glam::DMat3::from_cols(
        DVec3::new(1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)),
        DVec3::new(2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)),
        DVec3::new(2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)),
    )
}

/// Unit quaternion (canonical sign) of a rotation matrix, by Shepperd's method:
/// the largest of `w², x², y², z²` is taken from the diagonal and the others from
/// off-diagonal sums, so the result is accurate for any trace (including half
/// turns, where `1 + tr R → 0`).
///
/// Precondition: `r` is a rotation (use [`crate::math::so3::nearest_rotation`] first
/// for data). The result is normalized, so a slightly non-orthogonal input still
/// gives a unit quaternion.
///
/// ```
/// # use versor::math::quat::{from_matrix, to_matrix, angle_between};
/// # use glam::{DQuat, DVec3};
/// let q = DQuat::from_axis_angle(DVec3::new(0.0, 0.6, 0.8), 3.14159);
/// assert!(angle_between(from_matrix(to_matrix(q)), q) < 1e-15);
/// ```
#[must_use]
pub fn from_matrix(r: glam::DMat3) -> DQuat {
    let m = |row: usize, col: usize| r.col(col)[row];
    let (m00, m11, m22) = (m(0, 0), m(1, 1), m(2, 2));
    let tr = m00 + m11 + m22;
    let q = if tr >= m00 && tr >= m11 && tr >= m22 {
        let w4 = 2.0 * (1.0 + tr).sqrt();
        DQuat::from_xyzw((m(2, 1) - m(1, 2)) / w4, (m(0, 2) - m(2, 0)) / w4, (m(1, 0) - m(0, 1)) / w4, 0.25 * w4)
    } else if m00 >= m11 && m00 >= m22 {
        let x4 = 2.0 * (1.0 + m00 - m11 - m22).sqrt();
        DQuat::from_xyzw(0.25 * x4, (m(0, 1) + m(1, 0)) / x4, (m(0, 2) + m(2, 0)) / x4, (m(2, 1) - m(1, 2)) / x4)
    } else if m11 >= m22 {
        let y4 = 2.0 * (1.0 - m00 + m11 - m22).sqrt();
        DQuat::from_xyzw((m(0, 1) + m(1, 0)) / y4, 0.25 * y4, (m(1, 2) + m(2, 1)) / y4, (m(0, 2) - m(2, 0)) / y4)
    } else {
        let z4 = 2.0 * (1.0 - m00 - m11 + m22).sqrt();
        DQuat::from_xyzw((m(0, 2) + m(2, 0)) / z4, (m(1, 2) + m(2, 1)) / z4, 0.25 * z4, (m(1, 0) - m(0, 1)) / z4)
    };
    canonical(q.normalize())
}
