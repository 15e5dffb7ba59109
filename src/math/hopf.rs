//! The Hopf fibration S¹ → S³ → S².
//!
//! `h(q) = q k q*`: the direction the rotation `q` sends the z axis to. The fiber
//! over `p ∈ S²` is every orientation that points the body's z axis at `p`,
//! `{ q_p (cos t + k sin t) : t ∈ [0, 2π) }`, a great circle of S³ (the body spun
//! about its own z axis; t = π gives `−q_p`). So an orientation, its point on S³,
//! its fiber and its pointing direction on S² are one picture.

use super::{quat, s3};
use glam::{DQuat, DVec3};

/// The Hopf map `h(q) = q k q*` (the image of the z axis under the rotation `q`).
/// `h(−q) = h(q)`, and `h(q e^{kt}) = h(q)`.
///
/// ```
/// # use versor::math::hopf::hopf;
/// # use glam::{DQuat, DVec3};
/// assert_eq!(hopf(DQuat::IDENTITY), DVec3::Z);
/// let q = DQuat::from_axis_angle(DVec3::X, std::f64::consts::FRAC_PI_2);
/// assert!((hopf(q) + DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn hopf(q: DQuat) -> DVec3 {
    quat::rotate(q, DVec3::Z)
}

/// A section of the Hopf map: a unit quaternion `q_p` with `h(q_p) = p`, for unit `p`.
///
/// For `p_z ≥ 0` it is the shortest-arc rotation from z to `p`,
/// `(1 + p_z, −p_y, p_x, 0)/√(2(1 + p_z))`; for `p_z < 0` it is the half turn about x
/// followed by the shortest arc from −z to `p`, `(−p_y, 1 − p_z, 0, p_x)/√(2(1 − p_z))`,
/// which stays accurate at the south pole. (No continuous section exists on all of
/// S²; this one jumps across the equator.) Precondition: `|p| = 1`.
///
/// ```
/// # use versor::math::hopf::{hopf, section};
/// # use glam::DVec3;
/// for p in [DVec3::Z, -DVec3::Z, DVec3::X, DVec3::new(0.0, 0.6, -0.8)] {
///     assert!((hopf(section(p)) - p).length() < 1e-15);
/// }
/// ```
#[must_use]
pub fn section(p: DVec3) -> DQuat {
    // glam order (x, y, z, w)
    if p.z >= 0.0 {
        let s = (2.0 * (1.0 + p.z)).sqrt();
        DQuat::from_xyzw(-p.y / s, p.x / s, 0.0, (1.0 + p.z) / s)
    } else {
        let s = (2.0 * (1.0 - p.z)).sqrt();
        DQuat::from_xyzw((1.0 - p.z) / s, 0.0, p.x / s, -p.y / s)
    }
}

/// The point of the fiber over `p` at parameter `t` (radians):
/// `q_p (cos t + k sin t)`; t ∈ [0, 2π) covers the fiber once.
///
/// ```
/// # use versor::math::hopf::{fiber_point, hopf};
/// # use glam::DVec3;
/// let p = DVec3::new(0.0, 0.8, 0.6);
/// assert!((hopf(fiber_point(p, 1.234)) - p).length() < 1e-15);
/// ```
#[must_use]
pub fn fiber_point(p: DVec3, t: f64) -> DQuat {
    let (s, c) = t.sin_cos();
    section(p) * DQuat::from_xyzw(0.0, 0.0, s, c)
}

/// The fiber over `p` as a great circle of S³ with `u = q_p`, `v = q_p k`.
///
/// ```
/// # use versor::math::hopf::{fiber, fiber_point};
/// # use glam::DVec3;
/// let p = DVec3::new(0.6, 0.0, -0.8);
/// assert!((fiber(p).point(0.5) - fiber_point(p, 0.5)).length() < 1e-15);
/// ```
#[must_use]
pub fn fiber(p: DVec3) -> s3::S3Circle {
    let a = section(p);
    s3::S3Circle::great(a, a * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0))
}

/// The fiber through a given orientation `q`: the great circle `{q e^{kt}}`, which
/// starts at `q` (t = 0) and lies over `h(q)`.
///
/// ```
/// # use versor::math::hopf::{fiber_through, hopf};
/// # use glam::{DQuat, DVec3};
/// let q = DQuat::from_axis_angle(DVec3::new(0.0, 0.6, 0.8), 1.0);
/// let c = fiber_through(q);
/// assert!((c.point(0.0) - q).length() < 1e-15);
/// assert!((hopf(c.point(2.0)) - hopf(q)).length() < 1e-15);
/// ```
#[must_use]
pub fn fiber_through(q: DQuat) -> s3::S3Circle {
    s3::S3Circle::great(q, q * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0))
}

/// The stereographic image (from `pole`) of the fiber over `p`: an exact circle, or
/// a line when the fiber passes through the pole (for the default pole −1, the fiber
/// over the north pole `p = z`, which contains ±1).
///
/// For the default pole it is, in closed form, with `d = 1 − z`: centre `(y, −x, 0)/d`,
/// radius `√(2/d)`, unit normal `(x, y, −d)/√(2d)` (so r² = 1 + |c|² and the plane
/// passes through the origin); a line along z through the origin when `d < 2·10⁻²⁴`. Other poles
/// go through [`s3::project_great_circle`]. Domain: `|p| = 1`; accurate to a few ulps of
/// the radius.
///
/// ```
/// # use versor::math::hopf::projected_fiber;
/// # use versor::math::s3::{ProjectedCircle, DEFAULT_POLE};
/// # use glam::DVec3;
/// assert!(matches!(projected_fiber(DVec3::Z, DEFAULT_POLE), ProjectedCircle::Line { .. }));
/// // the fiber over the south pole is the unit circle in the xy plane
/// let ProjectedCircle::Circle(c) = projected_fiber(-DVec3::Z, DEFAULT_POLE) else { panic!() };
/// assert!(c.center.length() < 1e-15 && (c.radius - 1.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn projected_fiber(p: DVec3, pole: DQuat) -> s3::ProjectedCircle {
    if pole == s3::DEFAULT_POLE {
        // The fiber a·e^{kt} with a = section(p) has a_w = √((1+z)/2) = m and
        // (a k)_w = 0, so the general construction's rotation is the identity and
        // its centre, radius and normal reduce to the expressions above: one
        // division and one square root per fiber (this runs once per fiber a frame).
        let d = 1.0 - p.z;
        // m = √(1 − d/2), so the general test 2(1 − m) < tol² is d < 2 tol² to first order
        if d.is_nan() || d < 2.0 * s3::THROUGH_POLE_TOLERANCE * s3::THROUGH_POLE_TOLERANCE {
            return s3::ProjectedCircle::Line { point: DVec3::ZERO, direction: DVec3::Z };
        }
        let inv = 1.0 / d;
        let radius = (2.0 * inv).sqrt();
        // |(x, y, −d)| = √(2d) only for |p| = 1 exactly; p a rounding away from unit
        // would leave it off by (|p|² − 1)/4d, so the normal is scaled by its own length
        let normal = DVec3::new(p.x, p.y, -d);
        return s3::ProjectedCircle::Circle(s3::Circle3 {
            center: DVec3::new(p.y * inv, -p.x * inv, 0.0),
            normal: normal / normal.length(),
            radius,
        });
    }
    let c = fiber(p);
    s3::project_great_circle(c.u, c.v, pole)
}

/// Unit point of S² from latitude and longitude (radians):
/// `(cos lat cos lon, cos lat sin lon, sin lat)`.
///
/// ```
/// # use versor::math::hopf::from_lat_lon;
/// assert!((from_lat_lon(std::f64::consts::FRAC_PI_2, 0.0) - glam::DVec3::Z).length() < 1e-15);
/// ```
#[must_use]
pub fn from_lat_lon(lat: f64, lon: f64) -> DVec3 {
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    DVec3::new(cl * co, cl * so, sl)
}
