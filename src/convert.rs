//! `versor convert`: one rotation, or a stream of rows, from one representation to
//! another. Built on [`crate::math`] only; the CLI wraps it in flags and files.

use crate::math::euler::{self, EulerSequence};
use crate::math::{quat, so3};
use glam::{DMat3, DQuat, DVec3};
use std::io::{BufRead, Read, Write};
use std::str::FromStr;

/// How far from orthogonal (max |MᵀM − I|) an input matrix may be and still be
/// read, as the nearest rotation ([`so3::nearest_rotation`]): a rotation's entries
/// rounded to 3 decimals or more (MATLAB's `format short` prints 4, as the window's
/// readout does) are well within it; a matrix scaled by 1 % or more, sheared, or nine
/// numbers that are no rotation's are not.
pub const MATRIX_TOLERANCE: f64 = 1e-2;

/// The most a matrix read may be off orthogonal (max |MᵀM − I|) and pass as one to
/// its digits: past this, [`Converted::matrix_off`] says how far it was, and `versor
/// convert` says that it was taken as the nearest rotation.
pub const MATRIX_ROUNDING: f64 = 1e-6;

/// A rotation representation at the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `quat` (or `quat:wxyz`): w, x, y, z (Hamilton, scalar first); normalized on
    /// input.
    Quat,
    /// `quat:xyzw`: the same quaternion scalar last, x, y, z, w, the order of scipy's
    /// `as_quat()`, ROS messages and Eigen's `coeffs()`; normalized on input.
    QuatXyzw,
    /// `matrix`: 9 numbers, row-major.
    Matrix,
    /// `axis-angle`: x, y, z, angle (angle in `[0, π]` on output).
    AxisAngle,
    /// `rotvec`: θ n, norm ≤ π on output.
    Rotvec,
    /// `mrp`: modified Rodrigues parameters n tan(θ/4), norm ≤ 1 on output.
    Mrp,
    /// `gibbs`: the Gibbs vector (classical Rodrigues parameters) n tan(θ/2); a
    /// half-turn has none.
    Gibbs,
    /// `euler:SEQ`: three angles in the scipy sequence SEQ.
    Euler(EulerSequence),
}

/// An unknown representation name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum KindError {
    /// Not one of the names.
    #[error(
        "unknown rotation kind {name:?}{hint}: expected quat, quat:xyzw, matrix, axis-angle, rotvec, mrp, gibbs or euler:SEQ (e.g. euler:ZYX)",
        name = .0,
        hint = kind_hint(.0)
    )]
    Unknown(String),
    /// `euler:` with a bad sequence.
    #[error(transparent)]
    Sequence(#[from] euler::InvalidSequence),
}

/// What an unknown kind's name most likely meant, as " (…)", or "": another program's
/// name for one of versor's, or an Euler sequence named by its angles.
fn kind_hint(name: &str) -> String {
    let plain = crate::text::plain_name(name);
    let meant = match plain.as_str() {
        "quat" | "quaternion" | "q" | "wxyz" => "quat",
        "quat:xyzw" | "xyzw" => "quat:xyzw",
        "matrix" | "rotation-matrix" | "rotmat" | "dcm" | "mat" => "matrix",
        "axis-angle" | "axisangle" | "angle-axis" | "angleaxis" => "axis-angle",
        "rotvec" | "rotation-vector" | "rotationvector" => "rotvec",
        "mrp" | "modified-rodrigues" => "mrp",
        "gibbs" | "crp" => "gibbs",
        "rodrigues" => {
            return " (the classical Rodrigues parameters n tan(θ/2) are gibbs; OpenCV's Rodrigues vector is rotvec)"
                .to_owned();
        }
        "euler" => return " (an Euler kind names its sequence: euler:ZYX intrinsic, euler:zyx extrinsic)".to_owned(),
        // `Euler:ZYX`: the prefix in another case, the sequence kept as typed (its case
        // is intrinsic or extrinsic)
        _ if plain.starts_with("euler:") => {
            return format!(" (did you mean euler:{}?)", name.split_once(':').map_or("", |(_, seq)| seq));
        }
        // `axis-angle:deg`: a unit asked of the name, which the flag says
        _ if plain.ends_with(":deg") || plain.ends_with(":degrees") => {
            return " (degrees are a flag: --degrees, for every angle in and out)".to_owned();
        }
        // (another name with a `:`, as `quat:wxzy`: no guess)
        _ if plain.contains(':') => return String::new(),
        "ypr" | "yaw-pitch-roll" => {
            return " (yaw, pitch, roll is euler:ZYX: a sequence names axes, not angles)".to_owned();
        }
        "rpy" | "roll-pitch-yaw" => {
            return " (roll, pitch, yaw about fixed axes, as ROS takes them, is euler:xyz: a sequence names axes, not angles)"
                .to_owned();
        }
        // a typo of one of the names: `matirx`, `rotvek`
        _ => return crate::text::did_you_mean(&plain, "", ["quat", "matrix", "axis-angle", "rotvec", "mrp", "gibbs"]),
    };
    format!(" (did you mean {meant}?)")
}

impl FromStr for Kind {
    type Err = KindError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "quat" | "quat:wxyz" => Ok(Self::Quat),
            "quat:xyzw" => Ok(Self::QuatXyzw),
            "matrix" => Ok(Self::Matrix),
            "axis-angle" => Ok(Self::AxisAngle),
            "rotvec" => Ok(Self::Rotvec),
            "mrp" => Ok(Self::Mrp),
            "gibbs" => Ok(Self::Gibbs),
            _ => match s.strip_prefix("euler:") {
                Some(seq) => Ok(Self::Euler(seq.parse()?)),
                None => Err(KindError::Unknown(s.to_owned())),
            },
        }
    }
}

impl std::fmt::Display for Kind {
    /// The name `--from` and `--to` take (`quat`, `quat:xyzw`, `matrix`, `axis-angle`,
    /// `rotvec`, `mrp`, `gibbs`, `euler:SEQ`), which parses back to the same kind.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Quat => f.write_str("quat"),
            Self::QuatXyzw => f.write_str("quat:xyzw"),
            Self::Matrix => f.write_str("matrix"),
            Self::AxisAngle => f.write_str("axis-angle"),
            Self::Rotvec => f.write_str("rotvec"),
            Self::Mrp => f.write_str("mrp"),
            Self::Gibbs => f.write_str("gibbs"),
            Self::Euler(seq) => write!(f, "euler:{seq}"),
        }
    }
}

impl Kind {
    /// Every representation, in the order `versor convert --to all` prints them: the
    /// quaternion both ways, the matrix, axis-angle, the rotation vector, the MRP, the
    /// Gibbs vector, then
    /// the 24 Euler conventions (the 12 intrinsic sequences, then the 12 extrinsic).
    ///
    /// ```
    /// # use versor::convert::Kind;
    /// let all = Kind::all();
    /// assert_eq!(all.len(), 31);
    /// assert!(all.iter().all(|k| k.to_string().parse::<Kind>() == Ok(*k)));
    /// ```
    #[must_use]
    pub fn all() -> Vec<Self> {
        let fixed = [Self::Quat, Self::QuatXyzw, Self::Matrix, Self::AxisAngle, Self::Rotvec, Self::Mrp, Self::Gibbs];
        fixed.into_iter().chain(EulerSequence::all().into_iter().map(Self::Euler)).collect()
    }

    /// Whether this is a quaternion, in either order.
    ///
    /// ```
    /// # use versor::convert::Kind;
    /// assert!("quat:xyzw".parse::<Kind>().unwrap().is_quat());
    /// assert!(!"mrp".parse::<Kind>().unwrap().is_quat());
    /// ```
    #[must_use]
    pub fn is_quat(&self) -> bool {
        matches!(self, Self::Quat | Self::QuatXyzw)
    }

    /// How many numbers one rotation takes in this representation.
    ///
    /// ```
    /// # use versor::convert::Kind;
    /// assert_eq!("matrix".parse::<Kind>().unwrap().arity(), 9);
    /// assert_eq!("euler:zxz".parse::<Kind>().unwrap().arity(), 3);
    /// ```
    #[must_use]
    pub fn arity(&self) -> usize {
        match self {
            Self::Quat | Self::QuatXyzw | Self::AxisAngle => 4,
            Self::Matrix => 9,
            Self::Rotvec | Self::Mrp | Self::Gibbs | Self::Euler(_) => 3,
        }
    }

    /// The largest angle among one rotation's `values` in this representation, in the
    /// unit they were typed in: an Euler angle's size, the axis-angle's angle, a
    /// rotation vector's length (by [`quat::length`]: Σx² overflows past 1e154, which
    /// is still an angle); `None` for a kind that holds no angle, or for fewer
    /// numbers than the kind's [`Kind::arity`].
    ///
    /// ```
    /// # use versor::convert::Kind;
    /// let rotvec: Kind = "rotvec".parse().unwrap();
    /// assert_eq!(rotvec.largest_angle(&[3.0, 0.0, -4.0]), Some(5.0));
    /// assert_eq!("euler:ZYX".parse::<Kind>().unwrap().largest_angle(&[10.0, -80.0, 5.0]), Some(80.0));
    /// assert_eq!(Kind::Quat.largest_angle(&[1.0, 0.0, 0.0, 0.0]), None);
    /// assert_eq!(Kind::AxisAngle.largest_angle(&[0.0, 0.0, 1.0]), None, "an angle short");
    /// ```
    #[must_use]
    pub fn largest_angle(&self, values: &[f64]) -> Option<f64> {
        match (self, values) {
            (Self::Euler(_), [a, b, c, ..]) => Some(a.abs().max(b.abs()).max(c.abs())),
            (Self::AxisAngle, [_, _, _, angle, ..]) => Some(angle.abs()),
            (Self::Rotvec, [x, y, z, ..]) => Some(quat::length(DVec3::new(*x, *y, *z))),
            _ => None,
        }
    }

    /// Where one rotation's `values` hold an angle whose float is coarser than
    /// [`ANGLE_STEP_RAD`]: that angle ([`Kind::largest_angle`]) and its step
    /// ([`coarse_angle_step`]), in the unit it was typed in (degrees where `degrees`).
    /// What `versor convert` warns of and the window says of a typed rotation.
    ///
    /// ```
    /// # use versor::convert::Kind;
    /// assert_eq!(Kind::AxisAngle.coarse_angle(&[0.0, 0.0, 1.0, 1e17], true), Some((1e17, 16.0)));
    /// assert_eq!(Kind::AxisAngle.coarse_angle(&[0.0, 0.0, 1.0, 90.0], true), None);
    /// ```
    #[must_use]
    pub fn coarse_angle(&self, values: &[f64], degrees: bool) -> Option<(f64, f64)> {
        let angle = self.largest_angle(values)?;
        Some((angle, coarse_angle_step(angle, degrees)?))
    }
}

/// The finest step, in radians, of an angle that [`coarse_angle_step`] lets pass:
/// the conversions are good to about 1e-15 rad, and an angle whose float has coarser
/// steps than this is further off than rounding in any readout.
pub const ANGLE_STEP_RAD: f64 = 1e-9;

/// The step between `angle` (a finite number of degrees, or of radians when
/// `degrees` is false) and the next float up, in the same unit, where it is coarser
/// than [`ANGLE_STEP_RAD`]: the rotation such an angle names is known no closer than
/// that, and so the value was most likely a slip. `None` where the float holds it
/// finely enough (from 2²³ rad, 2²⁸° on, it does not).
///
/// ```
/// # use versor::convert::coarse_angle_step;
/// assert_eq!(coarse_angle_step(1e17, true), Some(16.0));
/// assert_eq!(coarse_angle_step(1e6, true), None);
/// assert_eq!(coarse_angle_step(1e7, false), Some(2f64.powi(-29)));
/// assert_eq!(coarse_angle_step(f64::INFINITY, false), None);
/// ```
#[must_use]
pub fn coarse_angle_step(angle: f64, degrees: bool) -> Option<f64> {
    let angle = angle.abs();
    // (the gap to the next float up: a power of two, 2⁻⁵² of the number's own)
    let step = angle.next_up() - angle;
    let in_radians = if degrees { step.to_radians() } else { step };
    (in_radians > ANGLE_STEP_RAD && angle.is_finite()).then_some(step)
}

/// What to say of an `angle` whose float holds it only to `step` (both as
/// [`coarse_angle_step`] takes and gives them, in degrees where `degrees`, else in
/// radians): `versor convert` warns of it, and the window says it of a typed rotation.
///
/// ```
/// # use versor::convert::coarse_angle_note;
/// assert_eq!(
///     coarse_angle_note(1e17, 16.0, true),
///     "an angle of 1e17° is held by its float only to steps of 16°, so the rotation it names is not known any closer"
/// );
/// ```
#[must_use]
pub fn coarse_angle_note(angle: f64, step: f64, degrees: bool) -> String {
    let unit = if degrees { "°" } else { " rad" };
    format!(
        "an angle of {}{unit} is held by its float only to steps of {}{unit}, so the rotation it names is not known any closer",
        crate::text::rounded_number(angle),
        crate::text::rounded_number(step)
    )
}

/// What is wrong with one rotation's numbers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ValueError {
    /// A token that is not a number.
    #[error("{0:?} is not a number")]
    NotANumber(String),
    /// Nothing between two commas (or before the first, or after the last).
    #[error("field {index} is empty")]
    EmptyField {
        /// 1-based position among the comma-separated fields.
        index: usize,
    },
    /// Wrong count of numbers.
    #[error("expected {expected} numbers for {kind}, got {got}")]
    Count {
        /// Numbers the kind takes.
        expected: usize,
        /// Numbers found.
        got: usize,
        /// The kind's name.
        kind: &'static str,
    },
    /// NaN or infinity.
    #[error("value {index} is not finite")]
    NonFinite {
        /// 1-based position.
        index: usize,
    },
    /// A result that is not finite (a guard: no finite input is known to give one).
    #[error("the result is not finite")]
    NonFiniteResult,
    /// A zero quaternion.
    #[error("the quaternion is zero and cannot be normalized")]
    ZeroQuaternion,
    /// A zero rotation axis with an angle that is not zero.
    #[error("the rotation axis is zero (only a zero angle may go with it)")]
    ZeroAxis,
    /// A half-turn asked for as a Gibbs vector, which is infinite there.
    #[error("a half-turn (180°) has no Gibbs vector: n tan(θ/2) is infinite there (mrp and rotvec have one)")]
    GibbsHalfTurn,
    /// A matrix that is not (close to) a rotation.
    #[error(transparent)]
    Matrix(#[from] so3::NotARotation),
}

fn kind_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Quat => "quat (w x y z)",
        Kind::QuatXyzw => "quat:xyzw (x y z w)",
        Kind::Matrix => "matrix (row-major 3x3)",
        Kind::AxisAngle => "axis-angle (x y z angle)",
        Kind::Rotvec => "rotvec",
        Kind::Mrp => "mrp",
        Kind::Gibbs => "gibbs",
        Kind::Euler(_) => "euler angles",
    }
}

/// `degrees` in radians, reduced modulo 720° first (Euler angles, the axis-angle's
/// angle, a rotation vector's length): `%` on floats is exact, and the
/// product with π/180 is not, so that a large angle keeps its exact part of a turn
/// (1e17°, 280° past a whole number of turns, came out 284.4° through
/// `1e17f64.to_radians()`). 720° rather than 360°, so that the quaternion's sign is the
/// same as from the angle itself: its half-angle turns once in 720°.
fn radians_from_degrees(degrees: f64) -> f64 {
    (degrees % 720.0).to_radians()
}

/// Converts rotations between two representations.
#[derive(Debug, Clone, Copy)]
pub struct Converter {
    /// Input representation.
    pub from: Kind,
    /// Output representation.
    pub to: Kind,
    /// Angles (Euler, axis-angle angle, rotation vector) in degrees on both sides.
    pub degrees: bool,
}

/// One converted rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Converted {
    /// The output numbers; the first `len` are used.
    pub values: [f64; 9],
    /// How many numbers.
    pub len: usize,
    /// Euler output at gimbal lock (third angle set to 0).
    pub gimbal_lock: bool,
    /// For a matrix read more than [`MATRIX_ROUNDING`] off orthogonal (and taken as
    /// the nearest rotation): its max |MᵀM − I|.
    pub matrix_off: Option<f64>,
}

impl Converted {
    /// The used numbers.
    #[must_use]
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

/// Splits a row at commas and whitespace and parses each token; with commas, every
/// comma-separated field must hold a number.
///
/// ```
/// # use versor::convert::parse_numbers;
/// let mut out = Vec::new();
/// parse_numbers("1, 2 3,-4e-1", &mut out).unwrap();
/// assert_eq!(out, [1.0, 2.0, 3.0, -0.4]);
/// // an empty field is a value left out
/// assert!(parse_numbers("1,,0,0", &mut out).is_err());
/// assert!(parse_numbers("1,0,0,", &mut out).is_err());
/// ```
pub fn parse_numbers(row: &str, out: &mut Vec<f64>) -> Result<(), ValueError> {
    out.clear();
    if !row.is_ascii() {
        // (any Unicode space separates too; the ASCII path below is the fast one)
        return parse_fields(row, out);
    }
    // one pass over the bytes (a fifth quicker for a million rows than splitting
    // into fields, then tokens): `1,,0,0` or a trailing comma is a value left out,
    // not a separator to skip
    let bytes = row.as_bytes();
    let (mut i, mut field, mut filled, mut commas) = (0, 1, false, false);
    while i < bytes.len() {
        match bytes[i] {
            b',' => {
                if !filled {
                    return Err(ValueError::EmptyField { index: field });
                }
                (field, filled, commas) = (field + 1, false, true);
                i += 1;
            }
            b if b.is_ascii_whitespace() => i += 1,
            _ => {
                let start = i;
                while i < bytes.len() && bytes[i] != b',' && !bytes[i].is_ascii_whitespace() {
                    i += 1;
                }
                out.push(parse_number(&row[start..i])?);
                filled = true;
            }
        }
    }
    if commas && !filled {
        return Err(ValueError::EmptyField { index: field });
    }
    Ok(())
}

fn parse_number(token: &str) -> Result<f64, ValueError> {
    token.parse().map_err(|_| ValueError::NotANumber(crate::text::short_text(token)))
}

/// [`parse_numbers`] by splitting: into comma-separated fields, each into tokens at
/// any Unicode space.
fn parse_fields(row: &str, out: &mut Vec<f64>) -> Result<(), ValueError> {
    out.clear();
    let commas = row.contains(',');
    for (k, field) in row.split(',').enumerate() {
        let before = out.len();
        for token in field.split_whitespace() {
            out.push(parse_number(token)?);
        }
        if commas && out.len() == before {
            return Err(ValueError::EmptyField { index: k + 1 });
        }
    }
    Ok(())
}

impl Converter {
    /// Reads one rotation in the `from` representation (angles as configured).
    ///
    /// ```
    /// # use versor::convert::Converter;
    /// let c = Converter { from: "quat".parse().unwrap(), to: "rotvec".parse().unwrap(), degrees: false };
    /// let q = c.read(&[2.0, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(q, glam::DQuat::IDENTITY);
    /// ```
    pub fn read(&self, v: &[f64]) -> Result<DQuat, ValueError> {
        self.read_noting(v).map(|(q, _)| q)
    }

    /// [`Converter::read`], and for a matrix more than [`MATRIX_ROUNDING`] off
    /// orthogonal, how far (max |MᵀM − I|): it was read as the nearest rotation.
    ///
    /// ```
    /// # use versor::convert::Converter;
    /// let c = Converter { from: "matrix".parse().unwrap(), to: "quat".parse().unwrap(), degrees: false };
    /// // R_z(45°) to four decimals, as MATLAB's `format short` prints it: 0.99998 R_z(45°),
    /// // whose nearest rotation is R_z(45°) itself
    /// let (q, off) = c.read_noting(&[0.7071, -0.7071, 0.0, 0.7071, 0.7071, 0.0, 0.0, 0.0, 1.0]).unwrap();
    /// assert!((q.z - 22.5f64.to_radians().sin()).abs() < 1e-15);
    /// assert!(off.unwrap() > 1e-5);
    /// assert_eq!(c.read_noting(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap().1, None);
    /// ```
    pub fn read_noting(&self, v: &[f64]) -> Result<(DQuat, Option<f64>), ValueError> {
        let expected = self.from.arity();
        if v.len() != expected {
            return Err(ValueError::Count { expected, got: v.len(), kind: kind_name(self.from) });
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(ValueError::NonFinite { index: i + 1 });
        }
        let angle = |a: f64| if self.degrees { radians_from_degrees(a) } else { a };
        let v3 = DVec3::new(v[0], v[1], v[2]);
        // (the matrix's distance from orthogonal, as its projection measured it)
        let mut off = None;
        let q = match self.from {
            Kind::Quat | Kind::QuatXyzw => {
                let wxyz = if self.from == Kind::Quat { [v[0], v[1], v[2], v[3]] } else { [v[3], v[0], v[1], v[2]] };
                quat::normalize(quat::from_wxyz(wxyz)).ok_or(ValueError::ZeroQuaternion)?
            }
            Kind::Matrix => {
                let (r, error) = so3::nearest_rotation_noting(row_major(v), MATRIX_TOLERANCE)?;
                off = Some(error).filter(|e| *e > MATRIX_ROUNDING);
                quat::from_matrix(r)
            }
            Kind::AxisAngle => {
                let n = quat::length(v3);
                // (no turn about no axis: the identity, as a log may write it)
                if n == 0.0 && v[3] == 0.0 {
                    DQuat::IDENTITY
                } else if n == 0.0 {
                    return Err(ValueError::ZeroAxis);
                } else {
                    quat::from_axis_angle(v3 / n, angle(v[3]))
                }
            }
            Kind::Rotvec => match quat::length(v3) {
                // (many turns in degrees: its length reduced, as an angle is)
                n if self.degrees && n >= 720.0 && n.is_finite() => {
                    quat::from_axis_angle(v3 / n, radians_from_degrees(n))
                }
                _ => quat::from_rotvec(if self.degrees { v3 * 1f64.to_radians() } else { v3 }),
            },
            Kind::Mrp => quat::from_mrp(v3),
            Kind::Gibbs => quat::from_gibbs(v3),
            Kind::Euler(seq) => euler::from_euler(seq, [angle(v[0]), angle(v[1]), angle(v[2])]),
        };
        Ok((q, off))
    }

    /// Writes the rotation `q` in the `to` representation;
    /// [`ValueError::GibbsHalfTurn`] for a half-turn asked for as a Gibbs vector, which
    /// has none.
    ///
    /// ```
    /// # use versor::convert::{Converter, ValueError};
    /// let c = Converter { from: "quat".parse().unwrap(), to: "euler:ZYX".parse().unwrap(), degrees: true };
    /// let out = c.write(glam::DQuat::from_rotation_z(0.5f64.to_radians())).unwrap();
    /// assert!((out.as_slice()[0] - 0.5).abs() < 1e-12);
    /// let gibbs = Converter { to: "gibbs".parse().unwrap(), ..c };
    /// assert_eq!(gibbs.write(glam::DQuat::from_rotation_x(std::f64::consts::PI)), Err(ValueError::GibbsHalfTurn));
    /// ```
    pub fn write(&self, q: DQuat) -> Result<Converted, ValueError> {
        let deg = |a: f64| if self.degrees { a.to_degrees() } else { a };
        let mut values = [0.0; 9];
        let mut gimbal_lock = false;
        let len = self.to.arity();
        match self.to {
            Kind::Quat | Kind::QuatXyzw => {
                // a quaternion read keeps its sign (a change of order only reorders it);
                // any other rotation gets the canonical one of its two
                let q = if self.from.is_quat() { q } else { quat::canonical(q) };
                let [w, x, y, z] = quat::to_wxyz(q);
                values[..4].copy_from_slice(&if self.to == Kind::Quat { [w, x, y, z] } else { [x, y, z, w] });
            }
            Kind::Matrix => {
                let m = quat::to_matrix(q).transpose(); // columns of Mᵀ = rows of M
                values.copy_from_slice(&m.to_cols_array());
            }
            Kind::AxisAngle => {
                let (axis, angle) = quat::to_axis_angle(q);
                values[..4].copy_from_slice(&[axis.x, axis.y, axis.z, deg(angle)]);
            }
            Kind::Rotvec => {
                let r = quat::to_rotvec(q);
                let r = if self.degrees { r * 1f64.to_degrees() } else { r };
                values[..3].copy_from_slice(&r.to_array());
            }
            Kind::Mrp => values[..3].copy_from_slice(&quat::to_mrp(q).to_array()),
            Kind::Gibbs => {
                values[..3].copy_from_slice(&quat::to_gibbs(q).ok_or(ValueError::GibbsHalfTurn)?.to_array());
            }
            Kind::Euler(seq) => {
                let e = euler::to_euler(seq, q);
                gimbal_lock = e.gimbal_lock;
                values[..3].copy_from_slice(&e.angles.map(deg));
            }
        }
        Ok(Converted { values, len, gimbal_lock, matrix_off: None })
    }

    /// Converts one rotation's numbers ([`ValueError::GibbsHalfTurn`] for a half-turn
    /// asked for as a Gibbs vector).
    ///
    /// ```
    /// # use versor::convert::Converter;
    /// let c = Converter { from: "rotvec".parse().unwrap(), to: "quat".parse().unwrap(), degrees: false };
    /// let out = c.convert(&[0.0, 0.0, std::f64::consts::PI]).unwrap();
    /// assert!((out.as_slice()[3] - 1.0).abs() < 1e-15);
    /// ```
    pub fn convert(&self, values: &[f64]) -> Result<Converted, ValueError> {
        let (q, matrix_off) = self.read_noting(values)?;
        let mut out = self.write(q)?;
        out.matrix_off = matrix_off;
        // never reached for finite input; a guard, so no NaN is ever written
        if out.as_slice().iter().any(|x| !x.is_finite()) {
            return Err(ValueError::NonFiniteResult);
        }
        Ok(out)
    }
}

/// The matrix of nine numbers in row-major order (as `matrix` rows are written).
fn row_major(v: &[f64]) -> DMat3 {
    DMat3::from_cols_array(&[v[0], v[3], v[6], v[1], v[4], v[7], v[2], v[5], v[8]])
}

/// Appends numbers separated by `sep` and a line end: with `places` of `None`, each
/// with the shortest digits that round-trip the f64 exactly; with `Some(n)`, to n
/// decimals, for a person to read (a value that rounds to zero without a minus).
///
/// ```
/// # use versor::convert::format_row;
/// let mut s = Vec::new();
/// format_row(&[0.1, -2.0, 1e-300], b',', None, &mut s);
/// assert_eq!(s, b"0.1,-2.0,1e-300\n");
/// s.clear();
/// format_row(&[std::f64::consts::FRAC_1_SQRT_2, -1e-17, 0.5], b' ', Some(4), &mut s);
/// assert_eq!(s, b"0.7071 0.0000 0.5000\n");
/// ```
pub fn format_row(values: &[f64], sep: u8, places: Option<usize>, out: &mut Vec<u8>) {
    let mut buf = ryu::Buffer::new();
    for (i, x) in values.iter().enumerate() {
        if i > 0 {
            out.push(sep);
        }
        match places {
            // −0 prints as "-0.0": keep it, it is what the computation gave.
            None => out.extend_from_slice(buf.format(*x).as_bytes()),
            Some(n) => out.extend_from_slice(crate::text::fixed(*x, n, false).as_bytes()),
        }
    }
    out.push(b'\n');
}

/// The most decimals `versor convert --digits` writes: past 17 an f64 has no more.
pub const MAX_PLACES: usize = 17;

/// A row that could not be converted.
#[derive(Debug, thiserror::Error)]
pub enum StreamError {
    /// Bad numbers on a row (1-based).
    #[error("row {row}: {error}")]
    Row {
        /// 1-based row (line) number.
        row: u64,
        /// What is wrong.
        error: ValueError,
    },
    /// A row that is not UTF-8 text.
    #[error("row {row}: not UTF-8 text")]
    Utf8 {
        /// 1-based row number.
        row: u64,
    },
    /// Text in UTF-16 (its byte-order mark opens the first row), as Windows
    /// PowerShell's `>` writes it.
    #[error("row {row}: {}", crate::text::UTF16_TEXT)]
    Utf16 {
        /// 1-based row number (1).
        row: u64,
    },
    /// A row longer than [`MAX_ROW_BYTES`]: no rows of numbers (`< /dev/zero`).
    #[error("row {row}: over {} KiB without a line's end: not rows of numbers", MAX_ROW_BYTES >> 10)]
    TooLong {
        /// 1-based row number.
        row: u64,
    },
    /// Reading or writing failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

/// The longest row [`convert_stream`] reads: hundreds of times a row of nine numbers
/// written out in full, and a bound on what it holds of an input with no line ends.
pub const MAX_ROW_BYTES: u64 = 64 << 10;

/// What a stream conversion saw.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StreamSummary {
    /// Rows converted.
    pub rows: u64,
    /// Rows whose Euler output was at gimbal lock.
    pub locked_rows: u64,
    /// The first such row (1-based).
    pub first_locked_row: Option<u64>,
    /// Matrix rows more than [`MATRIX_ROUNDING`] off orthogonal, taken as the nearest
    /// rotation ([`Converted::matrix_off`]).
    pub projected_rows: u64,
    /// The first such row (1-based).
    pub first_projected_row: Option<u64>,
    /// The largest max |MᵀM − I| among them.
    pub most_off: f64,
}

/// Converts every row of `input` and writes one row per input row to `output`, in
/// order. A blank row stays blank and a `#` comment row is copied (so that output
/// row N always answers input row N). The separator of each output row follows its
/// input row: a comma if it had one, else a space; its numbers as [`format_row`]
/// writes them with `places`. Stops at the first bad row (or one over
/// [`MAX_ROW_BYTES`]).
///
/// ```
/// # use versor::convert::{convert_stream, Converter};
/// let c = Converter { from: "quat".parse().unwrap(), to: "rotvec".parse().unwrap(), degrees: false };
/// let mut out = Vec::new();
/// let s = convert_stream(&b"# w x y z\n1,0,0,0\n\n1 0 0 0\n"[..], &mut out, &c, None).unwrap();
/// assert_eq!(s.rows, 2);
/// assert_eq!(String::from_utf8(out).unwrap(), "# w x y z\n0.0,0.0,0.0\n\n0.0 0.0 0.0\n");
/// ```
pub fn convert_stream<R: BufRead, W: Write>(
    mut input: R,
    mut output: W,
    converter: &Converter,
    places: Option<usize>,
) -> Result<StreamSummary, StreamError> {
    let mut line = Vec::with_capacity(256);
    let mut numbers = Vec::with_capacity(9);
    let mut out = Vec::with_capacity(1 << 16);
    let mut summary = StreamSummary::default();
    let mut row = 0u64;
    loop {
        line.clear();
        if (&mut input).take(MAX_ROW_BYTES + 1).read_until(b'\n', &mut line)? == 0 {
            break;
        }
        row += 1;
        if line.len() as u64 > MAX_ROW_BYTES {
            return Err(StreamError::TooLong { row });
        }
        if row == 1 && crate::text::starts_utf16(&line) {
            return Err(StreamError::Utf16 { row });
        }
        let text = std::str::from_utf8(&line).map_err(|_| StreamError::Utf8 { row })?;
        // a byte-order mark opens the CSV files spreadsheets save
        let text = if row == 1 { text.strip_prefix('\u{feff}').unwrap_or(text) } else { text };
        // a blank line or a `#` comment (numpy's savetxt header) passes through, so
        // that output line n still answers input line n
        let trimmed = text.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            out.extend_from_slice(trimmed.as_bytes());
            out.push(b'\n');
            continue;
        }
        parse_numbers(text, &mut numbers).map_err(|error| StreamError::Row { row, error })?;
        let converted = converter.convert(&numbers).map_err(|error| StreamError::Row { row, error })?;
        if converted.gimbal_lock {
            summary.locked_rows += 1;
            summary.first_locked_row.get_or_insert(row);
        }
        if let Some(off) = converted.matrix_off {
            summary.projected_rows += 1;
            summary.first_projected_row.get_or_insert(row);
            summary.most_off = summary.most_off.max(off);
        }
        let sep = if text.contains(',') { b',' } else { b' ' };
        format_row(converted.as_slice(), sep, places, &mut out);
        if out.len() >= 1 << 16 {
            output.write_all(&out)?;
            out.clear();
        }
        summary.rows += 1;
    }
    output.write_all(&out)?;
    output.flush()?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        // (its failures kept beside the other property tests' in tests/, not in a
        // folder of their own at the top)
        #![proptest_config(ProptestConfig {
            failure_persistence: Some(Box::new(proptest::test_runner::FileFailurePersistence::Direct(
                "tests/convert.proptest-regressions",
            ))),
            ..ProptestConfig::default()
        })]

        // the one-pass ASCII reader against splitting into fields and tokens: the
        // same numbers, or the same error, for rows of numbers, commas and spaces
        #[test]
        fn the_ascii_reader_agrees_with_splitting(row in "[0-9a-z.,\t +-]{0,40}") {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            let (ra, rb) = (parse_numbers(&row, &mut a), parse_fields(&row, &mut b));
            prop_assert_eq!(&ra, &rb);
            if ra.is_ok() {
                prop_assert_eq!(a, b);
            }
        }
    }

    #[test]
    fn fields_are_counted_from_one_across_spaces_and_commas() {
        let mut out = Vec::new();
        assert_eq!(parse_numbers(" 1 ,  , 2", &mut out), Err(ValueError::EmptyField { index: 2 }));
        assert_eq!(parse_numbers("1,2,3, ", &mut out), Err(ValueError::EmptyField { index: 4 }));
        assert_eq!(parse_numbers(",1", &mut out), Err(ValueError::EmptyField { index: 1 }));
        assert_eq!(parse_numbers("1 2, 3 4", &mut out), Ok(()));
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0]);
        // a Unicode space separates too (the other path)
        assert_eq!(parse_numbers("1\u{a0}2\u{3000}3", &mut out), Ok(()));
        assert_eq!(out, [1.0, 2.0, 3.0]);
    }
}
