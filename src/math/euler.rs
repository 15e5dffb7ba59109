//! Euler angles: all 12 axis sequences, intrinsic and extrinsic (24 conventions).
//!
//! Sequence strings follow scipy: upper case is intrinsic (`"ZYX"`: turn about z,
//! then about the *new* y, then the newest x), lower case is extrinsic (`"zyx"`: about
//! the fixed z, then fixed y, then fixed x). So intrinsic `ABC` with angles
//! `(α, β, γ)` is `R = R_A(α) R_B(β) R_C(γ)` and extrinsic `abc` is
//! `R = R_c(γ) R_b(β) R_a(α)`.
//!
//! Ranges as scipy: first and third angles in `[−π, π]`, the second in `[−π/2, π/2]`
//! (Tait–Bryan, three different axes) or `[0, π]` (proper Euler, first axis = third).
//!
//! **Gimbal lock** is where the second angle reaches `±π/2` (Tait–Bryan) or `0, π`
//! (proper): the first and third axes line up and only their sum or difference is
//! determined. Within [`LOCK_TOLERANCE_RAD`] of it, [`to_euler`] sets the third
//! angle to 0, solves the first so that the rotation is still reproduced (exactly at
//! lock, to within the distance to lock near it), and reports `gimbal_lock = true`.

use super::quat;
use glam::{DMat3, DQuat, DVec3};
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

/// Distance to lock (radians, of the second angle) below which a decomposition is
/// reported as locked. The same value scipy uses.
pub const LOCK_TOLERANCE_RAD: f64 = 1e-7;

/// A coordinate axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// The x axis.
    X = 0,
    /// The y axis.
    Y = 1,
    /// The z axis.
    Z = 2,
}

impl Axis {
    /// The unit vector along the axis.
    ///
    /// ```
    /// # use versor::math::euler::Axis;
    /// assert_eq!(Axis::Y.unit(), glam::DVec3::Y);
    /// ```
    #[must_use]
    pub fn unit(self) -> DVec3 {
        match self {
            Self::X => DVec3::X,
            Self::Y => DVec3::Y,
            Self::Z => DVec3::Z,
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    fn letter(self) -> char {
        ['x', 'y', 'z'][self.index()]
    }
}

/// Whether the axes move with the body or stay fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Frame {
    /// Each turn is about an axis of the body as already turned (upper case).
    Intrinsic,
    /// Each turn is about an axis fixed in the world (lower case).
    Extrinsic,
}

/// One of the 24 Euler conventions: three axes (adjacent ones different) and a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EulerSequence {
    /// The axes in the order the angles are given.
    pub axes: [Axis; 3],
    /// Intrinsic or extrinsic.
    pub frame: Frame,
}

/// Why a sequence string was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "invalid Euler sequence {name:?}{hint}: expected three letters from x, y, z with no two adjacent equal, all upper case (intrinsic, e.g. \"ZYX\") or all lower case (extrinsic, e.g. \"zyx\")",
    name = .0,
    hint = sequence_hint(.0)
)]
pub struct InvalidSequence(pub String);

/// What a sequence named by its angles (`ypr`, `rpy`) most likely meant, as " (…)",
/// or "".
fn sequence_hint(name: &str) -> &'static str {
    match name.to_ascii_lowercase().as_str() {
        "ypr" => " (yaw, pitch, roll is ZYX: a sequence names axes, not angles)",
        "rpy" => " (roll, pitch, yaw about fixed axes, as ROS takes them, is xyz: a sequence names axes, not angles)",
        _ => "",
    }
}

impl std::str::FromStr for EulerSequence {
    type Err = InvalidSequence;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = || InvalidSequence(s.to_owned());
        let chars: Vec<char> = s.chars().collect();
        if chars.len() != 3 {
            return Err(err());
        }
        let frame = if chars.iter().all(char::is_ascii_uppercase) {
            Frame::Intrinsic
        } else if chars.iter().all(char::is_ascii_lowercase) {
            Frame::Extrinsic
        } else {
            return Err(err());
        };
        let mut axes = [Axis::X; 3];
        for (slot, c) in axes.iter_mut().zip(&chars) {
            *slot = match c.to_ascii_lowercase() {
                'x' => Axis::X,
                'y' => Axis::Y,
                'z' => Axis::Z,
                _ => return Err(err()),
            };
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(err());
        }
        Ok(Self { axes, frame })
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            let c = a.letter();
            let c = if self.frame == Frame::Intrinsic { c.to_ascii_uppercase() } else { c };
            write!(f, "{c}")?;
        }
        Ok(())
    }
}

impl EulerSequence {
    /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones, each
    /// in the order `XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ`.
    ///
    /// ```
    /// # use versor::math::euler::EulerSequence;
    /// let all = EulerSequence::all();
    /// assert_eq!(all.len(), 24);
    /// assert_eq!(all[5].to_string(), "ZYX");
    /// ```
    #[must_use]
    pub fn all() -> Vec<Self> {
        const NAMES: [&str; 12] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
        let intrinsic = NAMES.iter().map(|s| s.parse().expect("valid sequence"));
        let extrinsic = NAMES.iter().map(|s| s.to_ascii_lowercase().parse().expect("valid sequence"));
        intrinsic.chain(extrinsic).collect()
    }

    /// Proper Euler (first axis = third, e.g. ZXZ) rather than Tait–Bryan (XYZ).
    ///
    /// ```
    /// # use versor::math::euler::EulerSequence;
    /// assert!("zxz".parse::<EulerSequence>().unwrap().is_proper());
    /// assert!(!"ZYX".parse::<EulerSequence>().unwrap().is_proper());
    /// ```
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The values of the second angle at which this sequence is locked:
    /// `±π/2` (Tait–Bryan) or `0` and `π` (proper).
    ///
    /// ```
    /// # use versor::math::euler::EulerSequence;
    /// assert_eq!("ZYZ".parse::<EulerSequence>().unwrap().lock_angles(), [0.0, std::f64::consts::PI]);
    /// ```
    #[must_use]
    pub fn lock_angles(&self) -> [f64; 2] {
        if self.is_proper() { [0.0, PI] } else { [-FRAC_PI_2, FRAC_PI_2] }
    }
}

/// The result of [`to_euler`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngles {
    /// The three angles in radians, in the order of the sequence.
    pub angles: [f64; 3],
    /// True within [`LOCK_TOLERANCE_RAD`] of gimbal lock; the third angle is then 0.
    pub gimbal_lock: bool,
}

/// Rotation by `angle` about a coordinate axis, as a quaternion.
fn elementary(axis: Axis, angle: f64) -> DQuat {
    quat::from_axis_angle(axis.unit(), angle)
}

/// The rotation given by Euler angles (radians, any real values) in a sequence.
///
/// Intrinsic `ABC`: `q = q_A(α) q_B(β) q_C(γ)`; extrinsic `abc`:
/// `q = q_c(γ) q_b(β) q_a(α)`. The quaternion is returned as the product gives it
/// (not sign-normalized).
///
/// ```
/// # use versor::math::euler::{from_euler, EulerSequence};
/// # use versor::math::quat::angle_between;
/// let zyx: EulerSequence = "ZYX".parse().unwrap();
/// let xyz: EulerSequence = "xyz".parse().unwrap();
/// // intrinsic ZYX (yaw, pitch, roll) equals extrinsic xyz with the angles reversed
/// let a = from_euler(zyx, [0.3, -0.5, 1.2]);
/// let b = from_euler(xyz, [1.2, -0.5, 0.3]);
/// assert!(angle_between(a, b) < 1e-15);
/// ```
#[must_use]
pub fn from_euler(seq: EulerSequence, angles: [f64; 3]) -> DQuat {
    let [a, b, c] = seq.axes;
    let (q1, q2, q3) = (elementary(a, angles[0]), elementary(b, angles[1]), elementary(c, angles[2]));
    match seq.frame {
        Frame::Intrinsic => q1 * q2 * q3,
        Frame::Extrinsic => q3 * q2 * q1,
    }
}

/// The rotation matrix given by Euler angles; see [`from_euler`].
///
/// ```
/// # use versor::math::euler::{matrix_from_euler, EulerSequence};
/// # use glam::DVec3;
/// let r = matrix_from_euler("ZYX".parse().unwrap(), [std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
/// assert!((r * DVec3::X - DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn matrix_from_euler(seq: EulerSequence, angles: [f64; 3]) -> DMat3 {
    quat::to_matrix(from_euler(seq, angles))
}

fn wrap_pi(a: f64) -> f64 {
    if a < -PI {
        a + 2.0 * PI
    } else if a > PI {
        a - 2.0 * PI
    } else {
        a
    }
}

/// Euler angles of the unit quaternion `q` in the sequence `seq`, in scipy's ranges.
///
/// Method: Bernardes & Viollet (2022), "Quaternion to Euler angles conversion: a
/// direct, general and computationally efficient method" — one formula for all 24
/// conventions, using `atan2` only, so it is accurate everywhere including at and
/// near lock. Extrinsic sequences are computed directly; an intrinsic sequence is
/// the reversed extrinsic one with the angles reversed.
///
/// Within [`LOCK_TOLERANCE_RAD`] of lock the third angle is set to 0 and the first
/// is solved from `q` and the second angle, so that the angles reproduce `q` (up to
/// sign) exactly at lock and within the distance to lock near it; `gimbal_lock` is
/// set.
///
/// ```
/// # use versor::math::euler::{from_euler, to_euler, EulerSequence};
/// let seq: EulerSequence = "ZYX".parse().unwrap();
/// let e = to_euler(seq, from_euler(seq, [0.1, 0.2, 0.3]));
/// assert!((e.angles[0] - 0.1).abs() < 1e-15 && !e.gimbal_lock);
///
/// let locked = to_euler(seq, from_euler(seq, [0.4, std::f64::consts::FRAC_PI_2, 0.1]));
/// assert!(locked.gimbal_lock && locked.angles[2] == 0.0);
/// assert!((locked.angles[0] - 0.3).abs() < 1e-12); // only α − γ is determined here
/// ```
#[must_use]
pub fn to_euler(seq: EulerSequence, q: DQuat) -> EulerAngles {
    let extrinsic = seq.frame == Frame::Extrinsic;
    // Extrinsic order of the axes: for intrinsic ABC it is c b a.
    let axes = if extrinsic { seq.axes } else { [seq.axes[2], seq.axes[1], seq.axes[0]] };
    let (i, j) = (axes[0].index(), axes[1].index());
    let proper = axes[0] == axes[2];
    let k = if proper { 3 - i - j } else { axes[2].index() };
    // +1 for an even permutation (i, j, k), −1 for odd.
    let sign = ((i as i64 - j as i64) * (j as i64 - k as i64) * (k as i64 - i as i64) / 2) as f64;
    let v = [q.x, q.y, q.z];
    let w = q.w;
    let (a, b, c, d) = if proper {
        (w, v[i], v[j], v[k] * sign)
    } else {
        (w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i])
    };
    let mut second = 2.0 * c.hypot(d).atan2(a.hypot(b));
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    let first_ext = half_sum - half_diff;
    let mut third_ext = half_sum + half_diff;
    if !proper {
        third_ext *= sign;
        second -= FRAC_PI_2;
    }
    let second = wrap_pi(second);
    let lock = distance_to_lock(seq, second) <= LOCK_TOLERANCE_RAD;
    let mut angles = if extrinsic { [first_ext, second, third_ext] } else { [third_ext, second, first_ext] };
    if lock {
        // Third angle 0; the first absorbs everything, solved from the residual
        // rotation so that it reproduces q exactly at lock.
        let q2 = elementary(seq.axes[1], second);
        let residual = match seq.frame {
            // q = q_A(α) q_B(β)  ⇒  q_A(α) = q q_B(β)*
            Frame::Intrinsic => q * quat::conjugate(q2),
            // q = q_b(β) q_a(α)  ⇒  q_a(α) = q_b(β)* q
            Frame::Extrinsic => quat::conjugate(q2) * q,
        };
        let along = [residual.x, residual.y, residual.z][seq.axes[0].index()];
        angles = [2.0 * along.atan2(residual.w), second, 0.0];
    }
    angles[0] = wrap_pi(angles[0]);
    angles[2] = wrap_pi(angles[2]);
    EulerAngles { angles, gimbal_lock: lock }
}

/// Euler angles of a rotation matrix (through its quaternion); see [`to_euler`].
///
/// ```
/// # use versor::math::euler::{matrix_from_euler, matrix_to_euler, EulerSequence};
/// let seq: EulerSequence = "xyx".parse().unwrap();
/// let e = matrix_to_euler(seq, matrix_from_euler(seq, [-1.0, 2.0, 0.5]));
/// assert!((e.angles[1] - 2.0).abs() < 1e-14);
/// ```
#[must_use]
pub fn matrix_to_euler(seq: EulerSequence, r: DMat3) -> EulerAngles {
    to_euler(seq, quat::from_matrix(r))
}

/// How far the second angle `second` (radians) is from gimbal lock:
/// `π/2 − |β|` for Tait–Bryan sequences, `min(β, π − β)` for proper ones.
/// 0 at lock, π/2 at its farthest.
///
/// ```
/// # use versor::math::euler::{distance_to_lock, EulerSequence};
/// let zyx: EulerSequence = "ZYX".parse().unwrap();
/// assert_eq!(distance_to_lock(zyx, std::f64::consts::FRAC_PI_2), 0.0);
/// assert_eq!(distance_to_lock(zyx, 0.0), std::f64::consts::FRAC_PI_2);
/// ```
#[must_use]
pub fn distance_to_lock(seq: EulerSequence, second: f64) -> f64 {
    if seq.is_proper() { second.abs().min((PI - second).abs()) } else { (FRAC_PI_2 - second.abs()).abs() }
}

/// The matrix `E` with `ω = E (α̇, β̇, γ̇)`: the angular velocity in the **world**
/// frame produced by Euler-angle rates (so `Ṙ Rᵀ = [ω]×`).
///
/// Intrinsic `ABC`: columns `e_A`, `R_A(α) e_B`, `R_A(α) R_B(β) e_C`.
/// Extrinsic `abc`: columns `R_c(γ) R_b(β) e_a`, `R_c(γ) e_b`, `e_c`.
/// `det E = ±cos β` (Tait–Bryan) or `±sin β` (proper): singular exactly at lock.
///
/// ```
/// # use versor::math::euler::{rates_matrix_world, EulerSequence};
/// let e = rates_matrix_world("ZYX".parse().unwrap(), [0.3, std::f64::consts::FRAC_PI_2, 0.0]);
/// assert!(e.determinant().abs() < 1e-15);
/// ```
#[must_use]
pub fn rates_matrix_world(seq: EulerSequence, angles: [f64; 3]) -> DMat3 {
    let [a, b, c] = seq.axes;
    let m = |axis: Axis, angle: f64| quat::to_matrix(elementary(axis, angle));
    match seq.frame {
        Frame::Intrinsic => {
            let r1 = m(a, angles[0]);
            let r12 = r1 * m(b, angles[1]);
            DMat3::from_cols(a.unit(), r1 * b.unit(), r12 * c.unit())
        }
        Frame::Extrinsic => {
            let r3 = m(c, angles[2]);
            let r32 = r3 * m(b, angles[1]);
            DMat3::from_cols(r32 * a.unit(), r3 * b.unit(), c.unit())
        }
    }
}

/// The matrix with `ω_body = E_b (α̇, β̇, γ̇)`, the angular velocity in the **body**
/// frame: `E_b = Rᵀ E` (see [`rates_matrix_world`]).
///
/// ```
/// # use versor::math::euler::{rates_matrix_body, EulerSequence};
/// # use glam::DVec3;
/// // for intrinsic ZYX at zero angles the body rates are (roll, pitch, yaw) rates
/// let e = rates_matrix_body("ZYX".parse().unwrap(), [0.0; 3]);
/// assert_eq!(e * DVec3::new(1.0, 0.0, 0.0), DVec3::Z);
/// ```
#[must_use]
pub fn rates_matrix_body(seq: EulerSequence, angles: [f64; 3]) -> DMat3 {
    matrix_from_euler(seq, angles).transpose() * rates_matrix_world(seq, angles)
}

/// The 2-norm condition number `σ_max/σ_min` of a 3×3 matrix, from the eigenvalues
/// of `MᵀM` (closed-form for symmetric 3×3). `∞` for a singular matrix, 1 for a
/// rotation.
///
/// ```
/// # use versor::math::euler::condition_number;
/// # use glam::{DMat3, DVec3};
/// assert!((condition_number(DMat3::from_diagonal(DVec3::new(1.0, 2.0, 4.0))) - 4.0).abs() < 1e-12);
/// assert_eq!(condition_number(DMat3::ZERO), f64::INFINITY);
/// ```
#[must_use]
pub fn condition_number(m: DMat3) -> f64 {
    let [_, l1, l2] = symmetric_eigenvalues(m.transpose() * m);
    // σ_min from the determinant (σ₁σ₂σ₃ = |det M|), which stays accurate near a
    // singular matrix where the smallest eigenvalue itself is lost to rounding.
    let det = m.determinant();
    let (max, mid) = (l2.max(0.0), l1.max(0.0));
    if det == 0.0 || mid == 0.0 || !det.is_finite() {
        return f64::INFINITY;
    }
    let min = det * det / (max * mid);
    (max / min).sqrt()
}

/// Eigenvalues of a symmetric 3×3 matrix in ascending order (trigonometric method).
fn symmetric_eigenvalues(a: DMat3) -> [f64; 3] {
    let e = |r: usize, c: usize| a.col(c)[r];
    let p1 = e(0, 1).powi(2) + e(0, 2).powi(2) + e(1, 2).powi(2);
    let tr = e(0, 0) + e(1, 1) + e(2, 2);
    if p1 == 0.0 {
        let mut d = [e(0, 0), e(1, 1), e(2, 2)];
        d.sort_by(f64::total_cmp);
        return d;
    }
    let q = tr / 3.0;
    let p2 = (e(0, 0) - q).powi(2) + (e(1, 1) - q).powi(2) + (e(2, 2) - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = (1.0 / p) * (a - q * DMat3::IDENTITY);
    let r = (0.5 * b.determinant()).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let l_max = q + 2.0 * p * phi.cos();
    let l_min = q + 2.0 * p * (phi + 2.0 * PI / 3.0).cos();
    let l_mid = 3.0 * q - l_max - l_min;
    [l_min, l_mid, l_max]
}

/// The condition number of the Euler-rate matrix at `angles` (see
/// [`rates_matrix_world`]): how much a small angular velocity can be amplified in
/// the angle rates. It grows like `1/cos β` toward lock and is `∞` at lock.
///
/// ```
/// # use versor::math::euler::{rates_condition_number, EulerSequence};
/// let zyx: EulerSequence = "ZYX".parse().unwrap();
/// assert!(rates_condition_number(zyx, [0.0, 1.5, 0.0]) > 10.0);
/// ```
#[must_use]
pub fn rates_condition_number(seq: EulerSequence, angles: [f64; 3]) -> f64 {
    condition_number(rates_matrix_world(seq, angles))
}
