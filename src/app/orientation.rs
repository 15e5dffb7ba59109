//! The orientation panel's model: one rotation given by three Euler angles in a
//! sequence, its readouts in every representation, and the rotation typed as a
//! quaternion or a matrix. Plain data; the panel only edits and shows it.

use crate::convert::{Converter, Kind, parse_numbers};
use crate::math::euler::{self, EulerSequence, Frame};
use crate::math::quat;
use glam::{DMat3, DQuat, DVec3};

/// The twelve axis orders; each is intrinsic (upper case) or extrinsic (lower case).
pub const AXIS_ORDERS: [&str; 12] =
    ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];

/// The sequence for an axis order (upper case, from [`AXIS_ORDERS`]) and a frame.
///
/// ```
/// # use versor::app::orientation::sequence;
/// # use versor::math::euler::Frame;
/// assert_eq!(sequence("ZYX", Frame::Extrinsic).unwrap().to_string(), "zyx");
/// ```
pub fn sequence(order: &str, frame: Frame) -> Result<EulerSequence, euler::InvalidSequence> {
    match frame {
        Frame::Intrinsic => order.to_ascii_uppercase().parse(),
        Frame::Extrinsic => order.to_ascii_lowercase().parse(),
    }
}

/// The same rotation in every representation, and how close its angles are to lock.
#[derive(Debug, Clone, PartialEq)]
pub struct Readouts {
    /// `q` as the product of the three elementary turns gives it.
    pub q: DQuat,
    /// The rotation matrix.
    pub matrix: DMat3,
    /// Unit axis and angle in degrees, angle in [0, 180].
    pub axis: DVec3,
    /// The angle of the axis-angle form (degrees).
    pub angle_deg: f64,
    /// Rotation vector θ n (radians), |θ| ≤ π.
    pub rotvec: DVec3,
    /// Modified Rodrigues parameters n tan(θ/4).
    pub mrp: DVec3,
    /// Gibbs vector n tan(θ/2) (`None` at a half-turn, where it is infinite).
    pub gibbs: Option<DVec3>,
    /// Angle between the inner pivot and the outer axis (degrees): 0 at lock.
    pub lock_distance_deg: f64,
    /// Condition number of the Euler-rate matrix (∞ at lock).
    pub condition: f64,
}

impl Readouts {
    /// The readouts of angles (degrees) in `seq`.
    ///
    /// ```
    /// # use versor::app::orientation::Readouts;
    /// let r = Readouts::new("ZYX".parse().unwrap(), [0.0, 90.0, 0.0]);
    /// assert!(r.lock_distance_deg < 1e-9 && r.is_locked());
    /// ```
    #[must_use]
    pub fn new(seq: EulerSequence, angles_deg: [f64; 3]) -> Self {
        let rad = angles_deg.map(f64::to_radians);
        let q = euler::from_euler(seq, rad);
        let (axis, angle) = quat::to_axis_angle(q);
        Self {
            q,
            matrix: quat::to_matrix(q),
            axis,
            angle_deg: angle.to_degrees(),
            rotvec: quat::to_rotvec(q),
            mrp: quat::to_mrp(q),
            gibbs: quat::to_gibbs(q),
            lock_distance_deg: crate::scene::gimbal_lock_distance(seq, rad).to_degrees(),
            condition: euler::rates_condition_number(seq, rad),
        }
    }

    /// Within the rig's warning distance of lock ([`crate::scene::GIMBAL_LOCK_WARNING_DEG`]).
    #[must_use]
    pub fn is_locked(&self) -> bool {
        self.lock_distance_deg < crate::scene::GIMBAL_LOCK_WARNING_DEG
    }
}

/// Which representation a typed rotation is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Typed {
    /// `w x y z`, normalized.
    Quat,
    /// `x y z w`, scalar last (scipy's `as_quat()`, ROS), normalized.
    QuatXyzw,
    /// Nine numbers, row-major; a rotation within [`crate::convert::MATRIX_TOLERANCE`]
    /// (to three decimals or more), read as the nearest one.
    Matrix,
    /// `x y z angle`: the axis (normalized) and the angle in degrees, as the readout
    /// prints them.
    AxisAngle,
    /// The rotation vector `θ n` in radians, as the readout prints it.
    Rotvec,
    /// Modified Rodrigues parameters `n tan(θ/4)`.
    Mrp,
    /// The Gibbs vector `n tan(θ/2)` (classical Rodrigues parameters).
    Gibbs,
}

impl Typed {
    /// The kinds the window's third field reads, in its list's order.
    pub const OTHERS: [Self; 4] = [Self::AxisAngle, Self::Rotvec, Self::Mrp, Self::Gibbs];

    /// What the field takes, as its list names it.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Quat => "quaternion (w x y z)",
            Self::QuatXyzw => "quaternion (x y z w)",
            Self::Matrix => "matrix (9 numbers, row-major)",
            Self::AxisAngle => "axis, angle (x y z, °)",
            Self::Rotvec => "rotation vector (rad)",
            Self::Mrp => "MRP (n tan θ/4)",
            Self::Gibbs => "Gibbs vector (n tan θ/2)",
        }
    }

    /// The example its empty field shows: 90° about z (for the matrix, about x).
    #[must_use]
    pub fn hint(self) -> &'static str {
        match self {
            Self::Quat => "0.7071 0 0 0.7071",
            Self::QuatXyzw => "0 0 0.7071 0.7071",
            Self::Matrix => "1 0 0  0 0 -1  0 1 0",
            Self::AxisAngle => "0 0 1 90",
            Self::Rotvec => "0 0 1.5708",
            Self::Mrp => "0 0 0.4142",
            Self::Gibbs => "0 0 1",
        }
    }

    /// The representation [`crate::convert`] reads it as.
    #[must_use]
    pub fn kind(self) -> Kind {
        match self {
            Self::Quat => Kind::Quat,
            Self::QuatXyzw => Kind::QuatXyzw,
            Self::Matrix => Kind::Matrix,
            Self::AxisAngle => Kind::AxisAngle,
            Self::Rotvec => Kind::Rotvec,
            Self::Mrp => Kind::Mrp,
            Self::Gibbs => Kind::Gibbs,
        }
    }
}

/// A rotation typed into the window, and what its numbers said of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TypedRotation {
    /// The rotation, a unit quaternion.
    pub q: DQuat,
    /// For a matrix further off orthogonal than its digits' rounding leaves a
    /// rotation ([`crate::convert::MATRIX_ROUNDING`]), how far (max |MᵀM − I|): it
    /// was read as the nearest rotation.
    pub matrix_off: Option<f64>,
    /// For an angle so large that its float holds it only to a coarse step
    /// ([`crate::convert::Kind::coarse_angle`]): the angle and that step, in the unit
    /// it was typed in (degrees for an axis-angle, radians for a rotation vector).
    pub coarse_angle: Option<(f64, f64)>,
}

/// Parses a typed rotation: numbers separated by spaces or commas, as pasted from a
/// slide, Python or MATLAB too (see [`crate::text::plain_numbers`]), with what the
/// window should say of them ([`TypedRotation`]). A degree sign is refused but in an
/// axis-angle.
///
/// ```
/// # use versor::app::orientation::{parse_rotation, Typed};
/// let q = parse_rotation(Typed::Quat, "0.7071068, 0, 0, 0.7071068").unwrap().q;
/// assert!((q.z - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-6);
/// // the same as scipy's `as_quat()` prints it, scalar last
/// let xyzw = parse_rotation(Typed::QuatXyzw, "array([0., 0., 0.7071068, 0.7071068])").unwrap().q;
/// assert_eq!(xyzw, q);
/// assert!(parse_rotation(Typed::Matrix, "1 0 0 0 1 0 0 0 2").is_err());
/// // numpy's nested lists and MATLAB's rows: R_x(90°)
/// let numpy = parse_rotation(Typed::Matrix, "[[1., 0., 0.], [0., 0., -1.], [0., 1., 0.]]").unwrap();
/// let matlab = parse_rotation(Typed::Matrix, "[1 0 0; 0 0 -1; 0 1 0]").unwrap();
/// assert!((numpy.q.x - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12 && numpy == matlab);
/// assert_eq!(numpy.matrix_off, None, "orthogonal to its digits");
/// // the same as a Python prompt prints scipy's `as_matrix()`, pasted into one line
/// let prompt = "array([[ 1.,  0.,  0.],        [ 0.,  0., -1.],        [ 0.,  1.,  0.]])";
/// assert_eq!(parse_rotation(Typed::Matrix, prompt).unwrap(), numpy);
/// // to four decimals, as MATLAB's `format short` prints R_x(30°): read as the nearest
/// // rotation, R_x(30.00073°) (as scipy's `Rotation.from_matrix` reads it too)
/// let r = parse_rotation(Typed::Matrix, "[1 0 0; 0 0.8660 -0.5000; 0 0.5000 0.8660]").unwrap();
/// assert!(((2.0 * r.q.x.asin()).to_degrees() - 30.00072778).abs() < 1e-7 && r.matrix_off.unwrap() > 1e-6);
/// // 90° about z as each other readout prints it: axis and angle in degrees, the
/// // rotation vector in radians, MRP (tan 22.5°) and Gibbs vector (tan 45°)
/// let z90 = glam::DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
/// for (kind, text) in [
///     (Typed::AxisAngle, "(0, 0, 1), 90°"),
///     (Typed::Rotvec, "(0, 0, 1.5707963) rad"),
///     (Typed::Mrp, "(0, 0, 0.41421356)"),
///     (Typed::Gibbs, "0 0 1"),
/// ] {
///     let r = parse_rotation(kind, text).unwrap();
///     assert!(r.q.angle_between(z90) < 1e-7 && r.coarse_angle.is_none(), "{kind:?}");
/// }
/// // a degree sign is the axis-angle's alone (a rotation vector is in radians)
/// assert!(parse_rotation(Typed::Rotvec, "0 0 90°").unwrap_err().contains("takes radians"));
/// // 1e17° is a multiple of 16°: the turn it names is known to no better
/// assert_eq!(parse_rotation(Typed::AxisAngle, "0 0 1 1e17").unwrap().coarse_angle, Some((1e17, 16.0)));
/// ```
pub fn parse_rotation(kind: Typed, text: &str) -> Result<TypedRotation, String> {
    // (only the axis-angle's angle is typed in degrees: a degree sign elsewhere, as in
    // a rotation vector, would be taken for radians)
    if text.contains('°') && kind != Typed::AxisAngle {
        let unit = if kind == Typed::Rotvec { "radians, as its readout prints it" } else { "no unit" };
        return Err(format!("a degree sign, but the {} takes {unit}", kind.label()));
    }
    let mut values = Vec::new();
    parse_numbers(crate::text::plain_numbers(text).trim(), &mut values).map_err(|e| e.to_string())?;
    // (the axis-angle's angle in degrees and the rotation vector in radians, as the
    // readouts print them)
    let degrees = kind != Typed::Rotvec;
    let from = kind.kind();
    let (q, matrix_off) =
        Converter { from, to: Kind::Quat, degrees }.read_noting(&values).map_err(|e| e.to_string())?;
    Ok(TypedRotation { q, matrix_off, coarse_angle: from.coarse_angle(&values, degrees) })
}

/// The Euler angles (degrees) of `q` in `seq`, and whether they were at lock, where
/// the third angle is set to 0 and the first carries the whole turn about the
/// aligned axes.
#[must_use]
pub fn angles_of(seq: EulerSequence, q: DQuat) -> ([f64; 3], bool) {
    let e = euler::to_euler(seq, q);
    (e.angles.map(f64::to_degrees), e.gimbal_lock)
}
