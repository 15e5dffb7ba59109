//! The 3-sphere S³ of unit quaternions and its pictures in R³.
//!
//! Points of S³ are [`DQuat`]s. Stereographic projection from the pole −1,
//! `P(q) = (x, y, z)/(1 + w)`, puts the identity at the origin, sends `q` and `−q`
//! inside and outside the unit ball (`P(−q) = −P(q)/|P(q)|²`), equals the modified
//! Rodrigues parameters `n tan(θ/4)`, and maps every circle of S³ to a circle of R³,
//! or to a line when the circle passes through the pole. A movable pole `N` is
//! handled by first rotating S³ with `q ↦ −N* q`, which sends `N` to −1.

use super::quat;
use glam::{DQuat, DVec3};

/// The default projection pole, −1.
pub const DEFAULT_POLE: DQuat = DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0);

/// The rotation of S³ that sends `pole` to −1 (and −pole to +1): `q ↦ −pole* q`.
fn to_default_pole(pole: DQuat, q: DQuat) -> DQuat {
    // the identity for the default pole (exactly: only signs flip), and the common case
    if pole == DEFAULT_POLE { q } else { -(quat::conjugate(pole) * q) }
}

/// Stereographic projection of `q ∈ S³` from `pole`:
/// `P_N(q) = v/(1 + w)` where `(w, v) = −N* q`. For `N = −1` this is
/// `(x, y, z)/(1 + w)`.
///
/// Domain: `q ≠ pole` (the pole itself goes to infinity: non-finite components).
///
/// ```
/// # use versor::math::s3::{project, DEFAULT_POLE};
/// # use glam::{DQuat, DVec3};
/// assert_eq!(project(DQuat::IDENTITY, DEFAULT_POLE), DVec3::ZERO);
/// let i = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
/// assert_eq!(project(i, DEFAULT_POLE), DVec3::X); // the equator S² stays put
/// ```
#[must_use]
pub fn project(q: DQuat, pole: DQuat) -> DVec3 {
    let m = to_default_pole(pole, q);
    m.xyz() / (1.0 + m.w)
}

/// Inverse stereographic projection onto S³ from `pole`:
/// for `N = −1`, `P⁻¹(p) = ((1 − |p|²), 2p)/(1 + |p|²)`.
///
/// ```
/// # use versor::math::s3::{project, unproject, DEFAULT_POLE};
/// # use glam::DVec3;
/// let p = DVec3::new(0.5, -2.0, 3.0);
/// assert!((project(unproject(p, DEFAULT_POLE), DEFAULT_POLE) - p).length() < 1e-14);
/// ```
#[must_use]
pub fn unproject(p: DVec3, pole: DQuat) -> DQuat {
    let s = p.length_squared();
    let v = 2.0 * p / (1.0 + s);
    let m = DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - s) / (1.0 + s));
    // inverse of q ↦ −N* q is m ↦ −N m
    -(pole * m)
}

/// A point of S³ from hyperspherical coordinates (radians):
/// `q = (cos ψ, sin ψ cos θ, sin ψ sin θ cos φ, sin ψ sin θ sin φ)` (w, x, y, z), with
/// ψ ∈ [0, π] the angle from the identity, θ ∈ [0, π], φ ∈ [0, 2π).
///
/// ```
/// # use versor::math::s3::from_hyperspherical;
/// # use glam::DQuat;
/// assert_eq!(from_hyperspherical(0.0, 0.3, 0.2), DQuat::IDENTITY);
/// ```
#[must_use]
pub fn from_hyperspherical(psi: f64, theta: f64, phi: f64) -> DQuat {
    let (sp, cp) = psi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sf, cf) = phi.sin_cos();
    DQuat::from_xyzw(sp * ct, sp * st * cf, sp * st * sf, cp)
}

/// Hyperspherical coordinates `(ψ, θ, φ)` of a unit quaternion, inverse of
/// [`from_hyperspherical`], computed with `atan2` (ψ, θ ∈ [0, π], φ ∈ (−π, π]).
/// Where an angle is undefined (ψ ∈ {0, π}, θ ∈ {0, π}) the later ones are 0.
///
/// ```
/// # use versor::math::s3::{from_hyperspherical, to_hyperspherical};
/// let (psi, theta, phi) = to_hyperspherical(from_hyperspherical(1.0, 2.0, -0.5));
/// assert!((psi - 1.0).abs() < 1e-15 && (theta - 2.0).abs() < 1e-15 && (phi + 0.5).abs() < 1e-15);
/// ```
#[must_use]
pub fn to_hyperspherical(q: DQuat) -> (f64, f64, f64) {
    let yz = q.y.hypot(q.z);
    let xyz = q.x.hypot(yz);
    (xyz.atan2(q.w), yz.atan2(q.x), q.z.atan2(q.y))
}

/// A circle in R⁴, lying on S³: the points `c + r (u cos t + v sin t)`, t ∈ [0, 2π),
/// with `u`, `v` orthonormal and orthogonal to `c`, and `|c|² + r² = 1`.
/// (4-vectors are stored as quaternions.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct S3Circle {
    /// Centre (inside the ball; 0 for a great circle).
    pub center: DQuat,
    /// Radius (1 for a great circle).
    pub radius: f64,
    /// First unit direction of the circle's plane.
    pub u: DQuat,
    /// Second unit direction, orthogonal to `u`.
    pub v: DQuat,
}

impl S3Circle {
    /// The point at parameter `t` (radians).
    ///
    /// ```
    /// # use versor::math::s3::S3Circle;
    /// # use glam::DQuat;
    /// let c = S3Circle { center: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), radius: 1.0,
    ///     u: DQuat::IDENTITY, v: DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0) };
    /// assert_eq!(c.point(0.0), DQuat::IDENTITY);
    /// ```
    #[must_use]
    pub fn point(&self, t: f64) -> DQuat {
        let (s, c) = t.sin_cos();
        self.center + (self.u * c + self.v * s) * self.radius
    }

    /// A parallel of hyperspherical coordinates: ψ, θ fixed, φ varies.
    /// Centre `(cos ψ, sin ψ cos θ, 0, 0)`, radius `sin ψ sin θ`.
    ///
    /// ```
    /// # use versor::math::s3::{S3Circle, from_hyperspherical};
    /// let c = S3Circle::parallel(1.0, 0.5);
    /// assert!((c.point(0.7) - from_hyperspherical(1.0, 0.5, 0.7)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn parallel(psi: f64, theta: f64) -> Self {
        let (sp, cp) = psi.sin_cos();
        let (st, ct) = theta.sin_cos();
        Self {
            center: DQuat::from_xyzw(sp * ct, 0.0, 0.0, cp),
            radius: sp * st,
            u: DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
            v: DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
        }
    }

    /// A meridian: ψ, φ fixed, θ runs once around (θ ∈ [0, 2π) covers the whole
    /// circle, both halves θ and −θ). Centre `(cos ψ, 0, 0, 0)`, radius `sin ψ`.
    ///
    /// ```
    /// # use versor::math::s3::{S3Circle, from_hyperspherical};
    /// let c = S3Circle::meridian(1.0, 0.5);
    /// assert!((c.point(0.7) - from_hyperspherical(1.0, 0.7, 0.5)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn meridian(psi: f64, phi: f64) -> Self {
        let (sp, cp) = psi.sin_cos();
        let (sf, cf) = phi.sin_cos();
        Self {
            center: DQuat::from_xyzw(0.0, 0.0, 0.0, cp),
            radius: sp,
            u: DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
            v: DQuat::from_xyzw(0.0, cf, sf, 0.0),
        }
    }

    /// A hypermeridian: θ, φ fixed, ψ runs once around: the great circle through
    /// ±1 in the direction `(cos θ, sin θ cos φ, sin θ sin φ)`. It passes through the
    /// default pole, so it projects to a line through the origin.
    ///
    /// ```
    /// # use versor::math::s3::{S3Circle, from_hyperspherical};
    /// let c = S3Circle::hypermeridian(0.5, 2.0);
    /// assert!((c.point(0.7) - from_hyperspherical(0.7, 0.5, 2.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn hypermeridian(theta: f64, phi: f64) -> Self {
        let (st, ct) = theta.sin_cos();
        let (sf, cf) = phi.sin_cos();
        Self {
            center: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
            radius: 1.0,
            u: DQuat::IDENTITY,
            v: DQuat::from_xyzw(ct, st * cf, st * sf, 0.0),
        }
    }

    /// The great circle through the orthonormal `a` and `b`: `a cos t + b sin t`.
    ///
    /// ```
    /// # use versor::math::s3::S3Circle;
    /// # use glam::DQuat;
    /// let c = S3Circle::great(DQuat::IDENTITY, DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0));
    /// assert_eq!(c.radius, 1.0);
    /// ```
    #[must_use]
    pub fn great(a: DQuat, b: DQuat) -> Self {
        Self { center: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), radius: 1.0, u: a, v: b }
    }

    /// The circle moved by the rotation `q ↦ l q r` of R⁴.
    ///
    /// ```
    /// # use versor::math::s3::S3Circle;
    /// # use glam::DQuat;
    /// let c = S3Circle::parallel(1.0, 1.0).rotated(DQuat::IDENTITY, DQuat::IDENTITY);
    /// assert_eq!(c, S3Circle::parallel(1.0, 1.0));
    /// ```
    #[must_use]
    pub fn rotated(&self, l: DQuat, r: DQuat) -> Self {
        Self { center: l * self.center * r, radius: self.radius, u: l * self.u * r, v: l * self.v * r }
    }
}

/// A circle in R³: centre, unit normal of its plane, radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle3 {
    /// Centre.
    pub center: DVec3,
    /// Unit normal of the circle's plane (orientation follows the parametrization).
    pub normal: DVec3,
    /// Radius (> 0).
    pub radius: f64,
}

/// The stereographic image of a circle of S³: a circle, or a line when the circle
/// passes through the pole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ProjectedCircle {
    /// A circle of R³.
    Circle(Circle3),
    /// A line of R³ through `point` with unit `direction`.
    Line {
        /// A point of the line: the image of the circle's point farthest from the pole.
        point: DVec3,
        /// Unit direction.
        direction: DVec3,
    },
}

/// A circle of S³ whose distance to the pole (in R⁴) is below this is treated as
/// passing through it.
pub const THROUGH_POLE_TOLERANCE: f64 = 1e-12;

/// The exact stereographic image (from `pole`) of a circle of S³.
///
/// Method: the image circle is the circumcircle of the images of three points of
/// the circle, chosen as the point farthest from the pole and the two a quarter
/// turn either side, so that no image point is near infinity. A circle within
/// [`THROUGH_POLE_TOLERANCE`] of the pole gives a [`ProjectedCircle::Line`].
///
/// ```
/// # use versor::math::s3::{project_circle, ProjectedCircle, S3Circle, DEFAULT_POLE};
/// # use glam::{DQuat, DVec3};
/// // the great circle through 1 and j: passes through −1, so a line (the y axis)
/// let c = S3Circle::great(DQuat::IDENTITY, DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
/// let ProjectedCircle::Line { direction, .. } = project_circle(&c, DEFAULT_POLE) else { panic!() };
/// assert!(direction.cross(DVec3::Y).length() < 1e-15);
/// ```
#[must_use]
pub fn project_circle(circle: &S3Circle, pole: DQuat) -> ProjectedCircle {
    let to_pole = pole - circle.center;
    let (mu, mv) = (to_pole.dot(circle.u), to_pole.dot(circle.v));
    let far = if mu.hypot(mv) > 0.0 { (-mv).atan2(-mu) } else { 0.0 };
    // Distance from the pole to the nearest point of the circle (at far + π).
    let nearest = circle.point(far + std::f64::consts::PI);
    let through_pole = (nearest - pole).length() < THROUGH_POLE_TOLERANCE;
    let quarter = std::f64::consts::FRAC_PI_2;
    let a = project(circle.point(far), pole);
    let b = project(circle.point(far + quarter), pole);
    let c = project(circle.point(far - quarter), pole);
    if through_pole {
        let d = b - c;
        return ProjectedCircle::Line { point: a, direction: d / d.length() };
    }
    ProjectedCircle::Circle(circumcircle(a, b, c))
}

/// The exact stereographic image (from `pole`) of the great circle
/// `a cos t + b sin t` (`a`, `b` orthonormal), in closed form — the fast path for
/// Hopf fibers. Rotate the basis so that `a''` has the largest w = m ≥ 0 (after moving
/// the pole to −1) and `b''` has w = 0; with `s = √(1 − m²)` and `u = a''_v / s` the image
/// has centre `−u m/s`, radius `1/s` (so r² = 1 + |c|², the plane through the origin),
/// normal `a''_v × b''_v`. When the circle passes through the pole (m = 1) it is the line
/// through the origin along `b''_v`. Agrees with [`project_circle`] to rounding.
///
/// ```
/// # use versor::math::s3::{project_great_circle, project_circle, ProjectedCircle, S3Circle, DEFAULT_POLE};
/// # use glam::DQuat;
/// let (a, b) = (DQuat::from_xyzw(0.6, 0.0, 0.0, 0.8), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
/// let (ProjectedCircle::Circle(x), ProjectedCircle::Circle(y)) =
///     (project_great_circle(a, b, DEFAULT_POLE), project_circle(&S3Circle::great(a, b), DEFAULT_POLE)) else { panic!() };
/// assert!((x.center - y.center).length() < 1e-12 && (x.radius - y.radius).abs() < 1e-12);
/// ```
#[must_use]
pub fn project_great_circle(a: DQuat, b: DQuat, pole: DQuat) -> ProjectedCircle {
    let (a, b) = (to_default_pole(pole, a), to_default_pole(pole, b));
    // |w| ≤ 1 for unit quaternions: no overflow to guard against, and sqrt is several
    // times faster than hypot
    let m = (a.w * a.w + b.w * b.w).sqrt();
    let (a2, b2) = if m > 0.0 {
        let (c, s) = (a.w / m, b.w / m);
        (a * c + b * s, b * c - a * s)
    } else {
        (a, b)
    };
    let (av, bv) = (a2.xyz(), b2.xyz());
    // s = √(1 − m²) is the nearest point's distance from the pole to first order;
    // taken from a''_v itself, not from m, whose rounding (m = 1 − ulp for a
    // circle through the pole) would leave s = 0 and an infinite radius
    let s = av.length();
    if s < THROUGH_POLE_TOLERANCE || 2.0 * (1.0 - m) < THROUGH_POLE_TOLERANCE * THROUGH_POLE_TOLERANCE {
        return ProjectedCircle::Line { point: DVec3::ZERO, direction: bv.normalize() };
    }
    let u = av / s;
    let n = av.cross(bv);
    ProjectedCircle::Circle(Circle3 { center: -u * (m / s), normal: n / n.length(), radius: 1.0 / s })
}

/// The linking number of two disjoint oriented curves of R³ that are each a circle or
/// a line (a line is a circle through infinity, as a stereographic image may be), exactly:
/// the signed count of the points where `b` passes through the disc that `a` bounds, +1
/// where it passes the way `a`'s normal points (a circle's orientation follows its
/// normal by the right-hand rule, a line's its direction). It is symmetric, flips with
/// either orientation, and is the Gauss linking integral's value. `None` where the two
/// meet (within 10⁻⁹ of `a`'s radius, or of 1), are both lines (which meet at infinity),
/// or are not finite.
///
/// ```
/// # use versor::math::s3::{linking_number, Circle3, ProjectedCircle};
/// # use glam::DVec3;
/// let a = ProjectedCircle::Circle(Circle3 { center: DVec3::ZERO, normal: DVec3::Z, radius: 1.0 });
/// // the Hopf link: a second unit circle through a's centre, in the xz plane
/// let b = ProjectedCircle::Circle(Circle3 { center: DVec3::X, normal: DVec3::Y, radius: 1.0 });
/// assert_eq!(linking_number(&a, &b), Some(1));
/// assert_eq!(linking_number(&b, &a), Some(1));
/// // the z axis through a's disc, upwards
/// let z = ProjectedCircle::Line { point: DVec3::ZERO, direction: DVec3::Z };
/// assert_eq!(linking_number(&a, &z), Some(1));
/// // the same circle moved clear of a
/// let far = ProjectedCircle::Circle(Circle3 { center: DVec3::X * 3.0, normal: DVec3::Y, radius: 1.0 });
/// assert_eq!(linking_number(&a, &far), Some(0));
/// // a circle with itself: they meet
/// assert_eq!(linking_number(&a, &a), None);
/// ```
#[must_use]
pub fn linking_number(a: &ProjectedCircle, b: &ProjectedCircle) -> Option<i32> {
    let ProjectedCircle::Circle(disc) = *a else {
        return match b {
            ProjectedCircle::Circle(_) => linking_number(b, a),
            ProjectedCircle::Line { .. } => None,
        };
    };
    let n = disc.normal;
    let tol = 1e-9 * disc.radius.max(1.0);
    // b at p in a's plane, moving along v: +1 or −1 inside the disc, 0 outside or
    // moving along the plane, none on the rim (where the two meet)
    let crossing = |p: DVec3, v: DVec3| {
        let from_centre = (p - disc.center).length();
        // (not a number: a curve of NaN or infinite parts, which has no count)
        if !from_centre.is_finite() || (from_centre - disc.radius).abs() <= tol {
            return None;
        }
        let along = n.dot(v);
        Some(if from_centre > disc.radius || along == 0.0 {
            0
        } else if along > 0.0 {
            1
        } else {
            -1
        })
    };
    match *b {
        ProjectedCircle::Line { point, direction } => {
            let across = n.dot(direction);
            if across == 0.0 {
                // along the plane: no crossing, unless in the plane (then it cuts the rim)
                return if n.dot(point - disc.center).abs() <= tol { None } else { Some(0) };
            }
            crossing(point + direction * (n.dot(disc.center - point) / across), direction)
        }
        ProjectedCircle::Circle(c) => {
            // b(t) = centre + r (e1 cos t + e2 sin t), e1 × e2 = b's normal; in a's plane
            // where α cos t + β sin t = −γ
            let e1 = c.normal.any_orthonormal_vector();
            let e2 = c.normal.cross(e1);
            let (alpha, beta, gamma) = (c.radius * n.dot(e1), c.radius * n.dot(e2), n.dot(c.center - disc.center));
            let rho = alpha.hypot(beta);
            if rho <= tol && gamma.abs() <= tol {
                // in a's plane: apart, one inside the other, or meeting
                let d = (c.center - disc.center).length();
                let meet = d <= disc.radius + c.radius + tol && d + tol >= (disc.radius - c.radius).abs();
                return (!meet).then_some(0);
            }
            if rho < gamma.abs() || rho <= tol {
                return Some(0);
            }
            let (phase, spread) = (beta.atan2(alpha), (-gamma / rho).clamp(-1.0, 1.0).acos());
            let mut sum = 0;
            for t in [phase + spread, phase - spread] {
                let (sin, cos) = t.sin_cos();
                let p = c.center + (e1 * cos + e2 * sin) * c.radius;
                sum += crossing(p, (e2 * cos - e1 * sin) * c.radius)?;
            }
            Some(sum)
        }
    }
}

/// The circle through three non-collinear points (orientation `a → b → c`).
///
/// ```
/// # use versor::math::s3::circumcircle;
/// # use glam::DVec3;
/// let c = circumcircle(DVec3::X, DVec3::Y, -DVec3::X);
/// assert!(c.center.length() < 1e-15 && (c.radius - 1.0).abs() < 1e-15 && c.normal == DVec3::Z);
/// ```
#[must_use]
pub fn circumcircle(a: DVec3, b: DVec3, c: DVec3) -> Circle3 {
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    let n2 = n.length_squared();
    let offset = (u.length_squared() * v - v.length_squared() * u).cross(n) / (2.0 * n2);
    let center = a + offset;
    Circle3 { center, normal: n / n2.sqrt(), radius: offset.length() }
}

/// The rotation of R⁴ (an element of SO(4)) given by a pair of unit quaternions:
/// `q ↦ l q r`. Left and right multiplications are the two isoclinic families;
/// every rotation of S³ is one of these, and `(l, r)`, `(−l, −r)` give the same one.
///
/// ```
/// # use versor::math::s3::rotate4;
/// # use glam::DQuat;
/// let l = DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
/// assert_eq!(rotate4(l, DQuat::IDENTITY, DQuat::IDENTITY), l);
/// ```
#[must_use]
pub fn rotate4(l: DQuat, q: DQuat, r: DQuat) -> DQuat {
    l * q * r
}
