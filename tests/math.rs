//! The math core: identity suites over seeded random inputs and named edge
//! fixtures, run for each group; proptest round trips; scipy reference vectors.

mod common;

use common::gauss_linking_integral;
use glam::{DMat3, DQuat, DVec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::{FRAC_PI_2, PI};
use versor::math::lie::{LieGroup, So3};
use versor::math::se3::{self, Mat6, Screw, Se3, Twist};
use versor::math::{euler, gyro, hopf, quat, s3, so3};

fn rng() -> Pcg64 {
    Pcg64::seed_from_u64(0x5eed_2026)
}

fn random_unit(r: &mut impl Rng) -> DVec3 {
    loop {
        let v = DVec3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), r.random_range(-1.0..1.0));
        let n = v.length();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

fn random_quat(r: &mut impl Rng) -> DQuat {
    loop {
        let q = DQuat::from_xyzw(
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
        );
        let n = q.length();
        if n > 0.1 && n <= 1.0 {
            return q / n;
        }
    }
}

/// Rotation angles that every singular branch must survive (0.1: where the SE(3)
/// Jacobian turns to its series).
const EDGE_ANGLES: [f64; 9] = [0.0, 1e-12, 1e-8, 1e-4, 0.1 - 1e-9, 0.1, 1.0, PI - 1e-6, PI - 1e-9];

fn rotvec_fixtures() -> Vec<DVec3> {
    let mut r = rng();
    let mut out = Vec::new();
    for &a in &EDGE_ANGLES {
        for axis in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, 1.0, 1.0).normalize()] {
            out.push(a * axis);
        }
    }
    for _ in 0..200 {
        out.push(random_unit(&mut r) * r.random_range(0.0..PI));
    }
    out
}

// ---------------------------------------------------------------- Lie groups

trait Sample: LieGroup {
    fn sample(r: &mut Pcg64) -> Self;
    fn sample_tangent(r: &mut Pcg64, max_angle: f64) -> Self::Tangent;
    fn approx_eq(&self, other: &Self, tol: f64) -> bool;
}

impl Sample for So3 {
    fn sample(r: &mut Pcg64) -> Self {
        So3(quat::to_matrix(random_quat(r)))
    }
    fn sample_tangent(r: &mut Pcg64, max_angle: f64) -> DVec3 {
        random_unit(r) * r.random_range(0.0..max_angle)
    }
    fn approx_eq(&self, other: &Self, tol: f64) -> bool {
        self.0.abs_diff_eq(other.0, tol)
    }
}

impl Sample for DQuat {
    fn sample(r: &mut Pcg64) -> Self {
        random_quat(r)
    }
    fn sample_tangent(r: &mut Pcg64, max_angle: f64) -> DVec3 {
        // S³'s log reaches 2π; test the whole principal domain
        random_unit(r) * r.random_range(0.0..(2.0 * max_angle))
    }
    fn approx_eq(&self, other: &Self, tol: f64) -> bool {
        (*self - *other).length() <= tol
    }
}

impl Sample for Se3 {
    fn sample(r: &mut Pcg64) -> Self {
        let t = DVec3::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        Se3::new(quat::to_matrix(random_quat(r)), t)
    }
    fn sample_tangent(r: &mut Pcg64, max_angle: f64) -> Twist {
        let v = DVec3::new(r.random_range(-2.0..2.0), r.random_range(-2.0..2.0), r.random_range(-2.0..2.0));
        Twist::new(v, random_unit(r) * r.random_range(0.0..max_angle))
    }
    fn approx_eq(&self, other: &Self, tol: f64) -> bool {
        self.abs_diff_eq(other, tol)
    }
}

fn tangent_close<G: LieGroup>(a: G::Tangent, b: G::Tangent, tol: f64) -> bool {
    G::tangent_to_vec(a).iter().zip(G::tangent_to_vec(b)).all(|(x, y)| (x - y).abs() <= tol)
}

fn add<G: LieGroup>(a: G::Tangent, b: G::Tangent, s: f64) -> G::Tangent {
    let v: Vec<f64> = G::tangent_to_vec(a).iter().zip(G::tangent_to_vec(b)).map(|(x, y)| x + s * y).collect();
    G::tangent_from_slice(&v)
}

/// `(a − b) / d`, coordinate by coordinate.
fn difference_quotient<G: LieGroup>(a: G::Tangent, b: G::Tangent, d: f64) -> G::Tangent {
    let v: Vec<f64> = G::tangent_to_vec(a).iter().zip(G::tangent_to_vec(b)).map(|(x, y)| (x - y) / d).collect();
    G::tangent_from_slice(&v)
}

/// The Jacobians of exp at `tau` in the direction `delta` against central
/// differences (`J_r δ = d/dh log(exp(τ)⁻¹ exp(τ + hδ))`, `J_l δ = d/dh log(exp(τ +
/// hδ) exp(τ)⁻¹)`), their inverses, and `J_l = Ad_exp(τ) J_r`.
fn check_jacobians<G: LieGroup>(tau: G::Tangent, delta: G::Tangent) {
    let h = 1e-6;
    let (plus, minus) = (G::exp(add::<G>(tau, delta, h)), G::exp(add::<G>(tau, delta, -h)));
    let x = G::exp(tau);
    let inv = x.inverse();
    let right = difference_quotient::<G>(plus.minus(&x), minus.minus(&x), 2.0 * h);
    let left = difference_quotient::<G>(plus.compose(&inv).log(), minus.compose(&inv).log(), 2.0 * h);
    let jr = G::jacobian_apply(&G::right_jacobian(tau), delta);
    let jl = G::jacobian_apply(&G::left_jacobian(tau), delta);
    assert!(tangent_close::<G>(right, jr, 1e-7), "{}: J_r({tau:?}) δ = {jr:?}, differences {right:?}", G::NAME);
    assert!(tangent_close::<G>(left, jl, 1e-7), "{}: J_l({tau:?}) δ = {jl:?}, differences {left:?}", G::NAME);
    let back_r = G::jacobian_apply(&G::right_jacobian_inverse(tau), jr);
    let back_l = G::jacobian_apply(&G::left_jacobian_inverse(tau), jl);
    assert!(tangent_close::<G>(back_r, delta, 1e-12), "{}: J_r⁻¹ J_r at {tau:?}", G::NAME);
    assert!(tangent_close::<G>(back_l, delta, 1e-12), "{}: J_l⁻¹ J_l at {tau:?}", G::NAME);
    assert!(tangent_close::<G>(G::exp(tau).adjoint_apply(jr), jl, 1e-12), "{}: J_l = Ad J_r at {tau:?}", G::NAME);
}

/// The identity suite every group passes.
fn lie_suite<G: Sample>() {
    let mut r = rng();
    let e = G::identity();
    for _ in 0..300 {
        let (a, b, c) = (G::sample(&mut r), G::sample(&mut r), G::sample(&mut r));
        // inverse and identity
        assert!(a.compose(&a.inverse()).approx_eq(&e, 1e-13), "{}: a a⁻¹ = e", G::NAME);
        assert!(a.compose(&e).approx_eq(&a, 0.0), "{}: a e = a", G::NAME);
        // associativity
        assert!(a.compose(&b).compose(&c).approx_eq(&a.compose(&b.compose(&c)), 1e-13), "{}: associativity", G::NAME);
        // exp ∘ log
        assert!(G::exp(a.log()).approx_eq(&a, 1e-12), "{}: exp(log a) = a for {a:?}", G::NAME);
        // plus and minus undo each other: a ⊕ (b ⊖ a) = b
        assert!(a.plus(b.minus(&a)).approx_eq(&b, 1e-12), "{}: a ⊕ (b ⊖ a) = b", G::NAME);
        // log ∘ exp (inside the principal domain)
        let tau = G::sample_tangent(&mut r, PI - 1e-3);
        assert!(tangent_close::<G>(G::exp(tau).log(), tau, 1e-11), "{}: log(exp τ) = τ for {tau:?}", G::NAME);
        // adjoint vs conjugation: a exp(τ) a⁻¹ = exp(Ad_a τ)
        let small = G::sample_tangent(&mut r, 1.0);
        let lhs = a.compose(&G::exp(small)).compose(&a.inverse());
        assert!(lhs.approx_eq(&G::exp(a.adjoint_apply(small)), 1e-12), "{}: adjoint vs conjugation", G::NAME);
        // Ad is a homomorphism: Ad_ab = Ad_a Ad_b
        let ab = a.compose(&b).adjoint_apply(small);
        assert!(tangent_close::<G>(ab, a.adjoint_apply(b.adjoint_apply(small)), 1e-12), "{}: Ad_ab", G::NAME);
        // Jacobi identity of the bracket
        let (x, y, z) =
            (G::sample_tangent(&mut r, 2.0), G::sample_tangent(&mut r, 2.0), G::sample_tangent(&mut r, 2.0));
        let j1 = G::bracket(x, G::bracket(y, z));
        let j2 = G::bracket(y, G::bracket(z, x));
        let j3 = G::bracket(z, G::bracket(x, y));
        let sum = add::<G>(add::<G>(j1, j2, 1.0), j3, 1.0);
        assert!(G::tangent_to_vec(sum).iter().all(|s| s.abs() < 1e-12), "{}: Jacobi identity", G::NAME);
        // the bracket is the derivative of the adjoint: d/dt Ad_exp(tx) y = [x, y]
        let h = 1e-6;
        let plus = G::exp(G::tangent_from_slice(&G::tangent_to_vec(x).iter().map(|v| v * h).collect::<Vec<_>>()));
        let minus = plus.inverse();
        let d = add::<G>(plus.adjoint_apply(y), minus.adjoint_apply(y), -1.0);
        let d: Vec<f64> = G::tangent_to_vec(d).iter().map(|v| v / (2.0 * h)).collect();
        assert!(tangent_close::<G>(G::tangent_from_slice(&d), G::bracket(x, y), 1e-6), "{}: bracket = d Ad", G::NAME);
        check_jacobians::<G>(G::sample_tangent(&mut r, PI - 1e-3), G::sample_tangent(&mut r, 1.0));
    }
    // edge fixtures of the rotation part
    for phi in rotvec_fixtures() {
        let mut v = vec![0.0; G::DOF];
        let n = v.len();
        v[n - 3..].copy_from_slice(&phi.to_array());
        let tau = G::tangent_from_slice(&v);
        let back = G::exp(tau).log();
        assert!(G::exp(back).approx_eq(&G::exp(tau), 1e-12), "{}: exp(log(exp τ)) at {phi:?}", G::NAME);
        // the Jacobians there (series branches included), with a translation part
        // where there is one
        v[..n - 3].iter_mut().zip([1.0, -2.0, 0.5]).for_each(|(x, t)| *x = t);
        for delta in [G::sample_tangent(&mut r, 1.0), G::sample_tangent(&mut r, 1.0)] {
            check_jacobians::<G>(G::tangent_from_slice(&v), delta);
        }
    }
}

#[test]
fn lie_suite_so3() {
    lie_suite::<So3>();
}

#[test]
fn lie_suite_s3() {
    lie_suite::<DQuat>();
}

#[test]
fn lie_suite_se3() {
    lie_suite::<Se3>();
}

// ---------------------------------------------------------------- quaternions

#[test]
fn product_matrices_agree_with_the_product() {
    let mut r = rng();
    for _ in 0..200 {
        let (p, q) = (random_quat(&mut r), random_quat(&mut r));
        let pq = quat::to_wxyz_vec4(p * q);
        assert!((quat::left_matrix(p) * quat::to_wxyz_vec4(q) - pq).length() < 1e-15);
        assert!((quat::right_matrix(q) * quat::to_wxyz_vec4(p) - pq).length() < 1e-15);
        // our spelled-out product is glam's
        assert!((quat::mul(p, q) - p * q).length() < 1e-15);
        // left and right multiplications commute (they are the two SO(4) factors)
        let (l, rr) = (quat::left_matrix(p), quat::right_matrix(q));
        assert!((l * rr - rr * l).abs_diff_eq(glam::DMat4::ZERO, 1e-15));
        // p^L is orthogonal for unit p
        assert!((l.transpose() * l).abs_diff_eq(glam::DMat4::IDENTITY, 1e-14));
    }
    // Hamilton's relations i² = j² = k² = ijk = −1
    let i = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
    let j = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    let k = DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
    for x in [i * i, j * j, k * k, i * j * k] {
        assert_eq!(x, -DQuat::IDENTITY);
    }
}

#[test]
fn quaternion_basics() {
    let mut r = rng();
    for _ in 0..200 {
        let q = random_quat(&mut r);
        let s = q * 2.7;
        assert!((s * quat::inverse(s) - DQuat::IDENTITY).length() < 1e-15);
        assert!((quat::normalize(s).unwrap() - q).length() < 1e-15);
        assert_eq!(quat::canonical(q), quat::canonical(-q));
        assert!(quat::canonical(q).w >= 0.0);
        // q and −q give one matrix
        assert!(quat::to_matrix(q).abs_diff_eq(quat::to_matrix(-q), 1e-15));
        // action agrees with the matrix and with glam
        let v = random_unit(&mut r) * 3.0;
        assert!((quat::rotate(q, v) - quat::to_matrix(q) * v).length() < 1e-14);
        assert!((quat::rotate(q, v) - q * v).length() < 1e-14);
        // exp/log and power
        let t = r.random_range(-2.0..2.0);
        assert!((quat::pow(q, t) * quat::pow(q, 1.0 - t) - q).length() < 1e-13);
        // slerp endpoints, constant speed, short path
        let p = random_quat(&mut r);
        let (a, b) = (quat::slerp(q, p, 0.0), quat::slerp(q, p, 1.0));
        assert!((a - q).length() < 1e-14);
        assert!(quat::angle_between(b, p) < 1e-7);
        let total = quat::angle_between(q, p);
        let m = quat::slerp(q, p, 0.3);
        assert!((quat::angle_between(q, m) - 0.3 * total).abs() < 1e-12);
        assert!(quat::angle_between(q, m) <= PI / 2.0 * 0.3 + 1e-12 || total > PI / 2.0);
        // the two distances
        let d4 = quat::s3_distance(q, p);
        let d3 = quat::angle_between(q, p);
        assert!((d3 - 2.0 * d4.min(PI - d4)).abs() < 1e-12);
    }
    // canonical sign edge cases
    assert_eq!(quat::canonical(DQuat::from_xyzw(0.0, -0.6, 0.8, 0.0)), DQuat::from_xyzw(0.0, 0.6, -0.8, 0.0));
    assert_eq!(quat::canonical(DQuat::from_xyzw(0.0, 0.0, -1.0, 0.0)), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0));
    assert_eq!(quat::normalize(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)), None);
}

#[test]
fn exp_log_edges() {
    for &a in &EDGE_ANGLES {
        for axis in [DVec3::X, DVec3::new(0.0, 0.6, -0.8)] {
            let v = 0.5 * a * axis;
            let q = quat::exp(v);
            assert!((q.length() - 1.0).abs() < 1e-15);
            assert!((quat::log(q) - v).length() <= 1e-15 * (1.0 + a), "log(exp) at {a}");
            // independent formula: axis-angle
            assert!((q - quat::from_axis_angle(axis, a)).length() < 1e-15);
        }
    }
    // q = −1: log has length π
    assert!((quat::log(-DQuat::IDENTITY).length() - PI).abs() < 1e-15);
    // log near −1 keeps the axis
    let q = quat::from_axis_angle(DVec3::Y, 2.0 * PI - 1e-9);
    assert!((quat::log(q).normalize() - DVec3::Y).length() < 1e-6);
}

#[test]
fn huge_and_tiny_inputs_give_exact_unit_quaternions() {
    // MRP far out: θ = 4 atan|p| → 2π, so q → (−1, 2p/|p|²) (the formula's limit)
    let q = quat::from_mrp(DVec3::new(1e200, 0.0, 0.0));
    assert_eq!(q.w, -1.0);
    assert!((q.x - 2e-200).abs() < 1e-215, "{q:?}");
    // and just past |p| = 1 the shadow branch agrees with the direct formula
    let p = DVec3::new(0.6, -0.7, 0.5);
    let s = p.length_squared();
    let direct =
        DQuat::from_xyzw(2.0 * p.x / (1.0 + s), 2.0 * p.y / (1.0 + s), 2.0 * p.z / (1.0 + s), (1.0 - s) / (1.0 + s));
    assert!((quat::from_mrp(p) - direct).length() < 1e-15);
    // exp of a huge vector: θ = 1e300 exactly, so (cos θ, sin θ · x) from libm directly
    let t = 1e300_f64;
    assert_eq!(quat::exp(DVec3::new(t, 0.0, 0.0)), DQuat::from_xyzw(t.sin(), 0.0, 0.0, t.cos()));
    // (|v|² would overflow here; θ itself is ill-conditioned, so only unit and on the axis)
    let q = quat::exp(DVec3::new(0.0, -6e307, 8e307));
    assert!((q.length() - 1.0).abs() < 1e-15 && q.x == 0.0 && (q.y / q.z + 0.75).abs() < 1e-15, "{q:?}");
    // a tiny quaternion normalizes exactly instead of reading as zero
    let q = quat::normalize(DQuat::from_xyzw(3e-300, 0.0, 0.0, 4e-300)).unwrap();
    assert_eq!(quat::to_wxyz(q), [0.8, 0.6, 0.0, 0.0]);
}

#[test]
fn rotate_jacobian_matches_finite_differences() {
    let mut r = rng();
    for _ in 0..50 {
        let q = random_quat(&mut r);
        let p = random_unit(&mut r) * 2.0;
        let jac = quat::rotate_jacobian_wrt_q(q, p);
        let f = |q: DQuat| {
            // q p q* as a polynomial (no normalization): the Jacobian's function
            let pq = DQuat::from_xyzw(p.x, p.y, p.z, 0.0);
            (q * pq * quat::conjugate(q)).xyz()
        };
        let h = 1e-6;
        let dirs = [
            DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0),
            DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
            DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
            DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
        ];
        for (col, d) in jac.iter().zip(dirs) {
            let fd = (f(q + d * h) - f(q - d * h)) / (2.0 * h);
            assert!((fd - *col).length() < 1e-8, "column {col:?} vs {fd:?}");
        }
    }
}

// ---------------------------------------------------------------- SO(3)

#[test]
fn so3_hat_vee_exp_log() {
    let mut r = rng();
    for phi in rotvec_fixtures() {
        let v = random_unit(&mut r);
        assert_eq!(so3::vee(so3::hat(phi)), phi);
        assert!((so3::hat(phi) * v - phi.cross(v)).length() < 1e-15);
        let m = so3::exp(phi);
        // exp agrees with the quaternion route
        assert!(m.abs_diff_eq(quat::to_matrix(quat::from_rotvec(phi)), 1e-15));
        assert!(so3::orthogonality_error(m) < 4e-15, "{}", so3::orthogonality_error(m));
        let back = so3::log(m);
        let theta = phi.length();
        if theta < PI - 1e-6 {
            assert!((back - phi).length() < 1e-12 * (1.0 + theta), "log(exp φ) = φ at {phi:?}: {back:?}");
        } else {
            // near π: the same rotation, and the angle to full precision
            assert!((back.length() - theta).abs() < 1e-12);
            assert!(so3::exp(back).abs_diff_eq(m, 1e-12));
        }
        assert!((so3::distance(DMat3::IDENTITY, m) - theta).abs() < 1e-12);
    }
    // log at exactly π about a diagonal axis (trace = −1)
    let n = DVec3::new(1.0, -2.0, 2.0) / 3.0;
    let m = DMat3::IDENTITY + 2.0 * so3::hat(n) * so3::hat(n); // exp(π n) by Rodrigues
    let phi = so3::log(m);
    assert!((phi.length() - PI).abs() < 1e-15);
    assert!(phi.normalize().cross(n).length() < 1e-15);
}

#[test]
fn so3_jacobians_match_finite_differences() {
    let mut r = rng();
    let h = 1e-6;
    for phi in rotvec_fixtures().into_iter().filter(|p| p.length() < PI - 1e-3) {
        let jr = so3::right_jacobian(phi);
        let jl = so3::left_jacobian(phi);
        for k in 0..3 {
            let e = DVec3::AXES[k];
            // exp(φ)⁻¹ exp(φ + h e) ≈ exp(h J_r e)
            let dr = so3::log(so3::exp(phi).transpose() * so3::exp(phi + h * e)) / h;
            let dl = so3::log(so3::exp(phi + h * e) * so3::exp(phi).transpose()) / h;
            assert!((dr - jr.col(k)).length() < 1e-5, "J_r at {phi:?}");
            assert!((dl - jl.col(k)).length() < 1e-5, "J_l at {phi:?}");
        }
        assert!((jr * so3::right_jacobian_inverse(phi)).abs_diff_eq(DMat3::IDENTITY, 1e-12));
        assert!((jl * so3::left_jacobian_inverse(phi)).abs_diff_eq(DMat3::IDENTITY, 1e-12));
        // J_l = R J_r
        assert!(jl.abs_diff_eq(so3::exp(phi) * jr, 1e-13), "{:?}", jl - so3::exp(phi) * jr);
        let _ = r.random::<f64>();
    }
}

#[test]
fn nearest_rotation_projects_and_refuses() {
    let mut r = rng();
    for _ in 0..100 {
        let rot = quat::to_matrix(random_quat(&mut r));
        let noise = DMat3::from_cols_array(&std::array::from_fn(|_| r.random_range(-1e-7..1e-7)));
        let p = so3::nearest_rotation(rot + noise, 1e-6).unwrap();
        assert!(so3::orthogonality_error(p) < 1e-15);
        assert!(p.abs_diff_eq(rot, 1e-6));
        assert!(p.determinant() > 0.0);
    }
    // as far off as `convert` reads (entries to about three decimals): still the
    // nearest rotation, the one that maximizes tr(RᵀM) (the polar factor), checked
    // against small turns of it either way about each axis
    let tolerance = versor::convert::MATRIX_TOLERANCE;
    for _ in 0..100 {
        let rot = quat::to_matrix(random_quat(&mut r));
        let noise = DMat3::from_cols_array(&std::array::from_fn(|_| r.random_range(-1.5e-3..1.5e-3)));
        let m = rot + noise;
        assert!(so3::orthogonality_error(m) < tolerance);
        let p = so3::nearest_rotation(m, tolerance).unwrap();
        assert!(so3::orthogonality_error(p) < 1e-15 && p.determinant() > 0.0);
        let fit = |q: DMat3| (q.transpose() * m).to_cols_array().iter().step_by(4).sum::<f64>();
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            for turn in [-1e-5, 1e-5] {
                assert!(fit(so3::exp(turn * axis) * p) < fit(p), "a turn of {turn} about {axis} fits better");
            }
        }
    }
    assert!(matches!(so3::nearest_rotation(-DMat3::IDENTITY, 1e-6), Err(so3::NotARotation::Reflection { .. })));
    assert!(matches!(so3::nearest_rotation(2.0 * DMat3::IDENTITY, 1e-6), Err(so3::NotARotation::NotOrthogonal { .. })));
    assert!(matches!(so3::nearest_rotation(DMat3::ZERO, 1e-6), Err(so3::NotARotation::Reflection { .. })));
    let mut nan = DMat3::IDENTITY;
    nan.x_axis.x = f64::NAN;
    assert_eq!(so3::nearest_rotation(nan, 1e-6), Err(so3::NotARotation::NonFinite));
}

#[test]
fn gibbs_vectors_compose_and_end_at_a_half_turn() {
    // the composition rule of the classical Rodrigues parameters, an identity of its
    // own: g(q₂ q₁) = (g₁ + g₂ + g₂ × g₁) / (1 − g₂ · g₁)
    let g1 = DVec3::new(0.3, -0.2, 0.5);
    let g2 = DVec3::new(-0.4, 0.1, 0.25);
    let want = (g1 + g2 + g2.cross(g1)) / (1.0 - g2.dot(g1));
    let got = quat::to_gibbs(quat::from_gibbs(g2) * quat::from_gibbs(g1)).unwrap();
    assert!((got - want).length() < 1e-15, "{got:?} vs {want:?}");
    // the same for q and −q
    let q = quat::from_gibbs(g1);
    assert_eq!(quat::to_gibbs(-q), quat::to_gibbs(q));
    // a half-turn has none; one a hair short of it a huge one on its axis
    assert_eq!(quat::to_gibbs(DQuat::from_xyzw(0.0, 0.6, 0.8, 0.0)), None);
    assert_eq!(quat::to_gibbs(DQuat::from_xyzw(0.0, 0.6, 0.8, -0.0)), None);
    // 180° as f64 rounds it: w = cos(π/2) = 6.1e-17, not a size of 1.6e16 from rounding
    assert_eq!(quat::to_gibbs(quat::from_axis_angle(DVec3::Y, 180f64.to_radians())), None);
    let g = quat::to_gibbs(quat::from_axis_angle(DVec3::Z, PI - 1e-9)).unwrap();
    // (to w's relative error there, 1e-16 / 5e-10)
    assert!((g.z / 2e9 - 1.0).abs() < 1e-6 && g.x == 0.0, "{g:?}");
    // far out: |g|² would overflow, the rotation is all but a half-turn, and unit
    let q = quat::from_gibbs(DVec3::new(3e307, 4e307, 0.0));
    assert!((q.length() - 1.0).abs() < 1e-15 && q.w < 1e-307, "{q:?}");
    assert!((q.xyz() - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-15, "{q:?}");
    // and just past |g| = 1 the two branches agree with the formula as written
    let g = DVec3::new(0.6, -0.7, 0.5);
    let direct = DQuat::from_xyzw(g.x, g.y, g.z, 1.0) / (1.0 + g.length_squared()).sqrt();
    assert!((quat::from_gibbs(g) - direct).length() < 1e-15);
}

#[test]
fn representations_round_trip_at_the_edges() {
    for phi in rotvec_fixtures() {
        let q = quat::from_rotvec(phi);
        let m = quat::to_matrix(q);
        assert!(quat::angle_between(quat::from_matrix(m), q) < 1e-14, "matrix at {phi:?}");
        let (axis, angle) = quat::to_axis_angle(q);
        assert!((0.0..=PI).contains(&angle));
        assert!(quat::angle_between(quat::from_axis_angle(axis, angle), q) < 1e-14);
        let rv = quat::to_rotvec(q);
        assert!(rv.length() <= PI + 1e-15);
        assert!(quat::angle_between(quat::from_rotvec(rv), q) < 1e-14);
        let p = quat::to_mrp(q);
        assert!(p.length() <= 1.0 + 1e-15);
        assert!((p.length() - (angle / 4.0).tan()).abs() < 1e-14);
        assert!(quat::angle_between(quat::from_mrp(p), q) < 1e-14);
        // the MRP shadow set gives the same rotation
        if p.length() > 1e-3 {
            let shadow = -p / p.length_squared();
            assert!(quat::angle_between(quat::from_mrp(shadow), q) < 1e-13);
        }
        // the Gibbs vector n tan(θ/2), and from the MRP: g = 2p / (1 − |p|²)
        if angle < PI - 1e-3 {
            let g = quat::to_gibbs(q).unwrap();
            assert!((g.length() - (angle / 2.0).tan()).abs() <= 1e-14 * (1.0 + g.length()), "gibbs at {phi:?}");
            assert!((g - 2.0 * p / (1.0 - p.length_squared())).length() <= 1e-13 * (1.0 + g.length()), "{phi:?}");
            assert!(quat::angle_between(quat::from_gibbs(g), q) < 1e-14);
        }
    }
}

// ---------------------------------------------------------------- SE(3)

#[test]
fn subgroups_have_their_defining_properties() {
    let mut r = rng();
    for _ in 0..100 {
        let axis = random_unit(&mut r);
        let point = random_unit(&mut r) * 2.0;
        let (a, b) = (r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        let h = r.random_range(-1.0..1.0);
        let on_axis = point + axis * r.random_range(-5.0..5.0);
        // SO(2) about a line: fixes the line; one-parameter subgroup
        let rev = |t| Se3::from_revolute(point, axis, t);
        assert!((rev(a).transform_point(on_axis) - on_axis).length() < 1e-13);
        assert!(rev(a).compose(&rev(b)).abs_diff_eq(&rev(a + b), 1e-13));
        // T(1): no rotation, moves along the direction
        let pri = Se3::from_prismatic(axis, a);
        assert_eq!(pri.rotation, DMat3::IDENTITY);
        assert!(pri.translation.cross(axis).length() < 1e-14);
        assert!(
            Se3::from_prismatic(axis, a)
                .compose(&Se3::from_prismatic(axis, b))
                .abs_diff_eq(&Se3::from_prismatic(axis, a + b), 1e-13)
        );
        // T(2): translations within a plane, commutative
        let e1 = axis.any_orthonormal_vector();
        let e2 = axis.cross(e1);
        let t2 = Se3::from_planar_translation(e1, e2, a, b);
        let t2b = Se3::from_planar_translation(e1, e2, b, -a);
        assert!(t2.translation.dot(axis).abs() < 1e-14);
        assert!(t2.compose(&t2b).abs_diff_eq(&t2b.compose(&t2), 1e-14));
        // SE(2): maps the plane to itself, R fixes the normal
        let se2 = Se3::from_planar(point, axis, e1, a, b, h);
        let in_plane = point + e1 * 1.3 - e2 * 0.4;
        assert!((se2.transform_point(in_plane) - point).dot(axis).abs() < 1e-13);
        assert!((se2.rotation * axis - axis).length() < 1e-14);
        // cylindrical: the axis is mapped to itself, the two parameters commute
        let cyl = Se3::from_cylindrical(point, axis, a, b);
        let moved = cyl.transform_point(on_axis) - point;
        assert!(moved.cross(axis).length() < 1e-12);
        let c2 = Se3::from_cylindrical(point, axis, b, h);
        assert!(cyl.compose(&c2).abs_diff_eq(&c2.compose(&cyl), 1e-13));
        // helical H(1): A(θ₁)A(θ₂) = A(θ₁+θ₂), and its screw has pitch h
        let hel = |t| Se3::from_helical(point, axis, h, t);
        assert!(hel(a).compose(&hel(b)).abs_diff_eq(&hel(a + b), 1e-12));
        let t = r.random_range(0.1..3.0);
        match hel(t).to_screw() {
            Screw::Rotation { axis: ax, point: p, pitch, angle } => {
                assert!((ax - axis).length() < 1e-12);
                assert!((pitch - h).abs() < 1e-11, "pitch {pitch} vs {h}");
                assert!((angle - t).abs() < 1e-12);
                // the screw's point is on the original axis
                assert!((p - point).cross(axis).length() < 1e-11);
            }
            Screw::Translation { .. } => panic!("helical motion read as a translation"),
        }
        // T(3) and SO(3)
        let t3 = Se3::from_translation(point);
        assert!((t3.log().v - point).length() < 1e-15 && t3.log().omega == DVec3::ZERO);
        assert!(matches!(t3.to_screw(), Screw::Translation { .. }));
        let sph = Se3::from_rotation(so3::exp(axis * a));
        assert_eq!(sph.transform_point(DVec3::ZERO), DVec3::ZERO);
    }
}

#[test]
fn se3_exp_is_the_screw_motion() {
    // exp of a twist (v, ω) with |ω| = 1 is the helical motion about the axis
    // through ω × v with pitch ω·v: an independent construction.
    let mut r = rng();
    for _ in 0..100 {
        let w = random_unit(&mut r);
        let v = random_unit(&mut r) * 1.7;
        let t = r.random_range(-3.0..3.0);
        let m = Se3::exp(Twist::new(v * t, w * t));
        let point = w.cross(v);
        let pitch = w.dot(v);
        let expected = Se3::from_helical(point, w, pitch, t);
        assert!(m.abs_diff_eq(&expected, 1e-12), "{m:?} vs {expected:?}");
    }
}

#[test]
fn se3_exp_and_jacobian_are_their_series() {
    // independent constructions: 𝒥_l(ξ) = Σ (ad_ξ)ⁿ / (n+1)!, summed to convergence
    let series = |xi: Twist| {
        let (mut term, mut sum) = (Mat6::IDENTITY, Mat6::IDENTITY);
        for n in 1..60 {
            term = term * xi.ad();
            let scale = 1.0 / (1..=n + 1).map(f64::from).product::<f64>();
            let s = |m: DMat3, t: DMat3| m + t * scale;
            sum = Mat6 { a: s(sum.a, term.a), b: s(sum.b, term.b), c: s(sum.c, term.c), d: s(sum.d, term.d) };
        }
        sum
    };
    let mut r = rng();
    let mut cases: Vec<Twist> = EDGE_ANGLES
        .iter()
        .filter(|a| **a <= 1.0)
        .map(|a| Twist::new(DVec3::new(1.0, -2.0, 0.5), DVec3::new(1.0, 1.0, 1.0).normalize() * *a))
        .collect();
    for _ in 0..200 {
        cases.push(Twist::new(
            random_unit(&mut r) * r.random_range(0.0..2.0),
            random_unit(&mut r) * r.random_range(0.0..2.0),
        ));
    }
    for xi in cases {
        // and exp is the matrix exponential of hat: Σ hat(ξ)ⁿ / n!
        let (mut term, mut expm) = (glam::DMat4::IDENTITY, glam::DMat4::IDENTITY);
        for n in 1..60 {
            term = term * se3::hat(xi) * (1.0 / f64::from(n));
            expm += term;
        }
        assert!(Se3::exp(xi).to_homogeneous().abs_diff_eq(expm, 1e-13), "exp({xi:?})");
        assert_eq!(se3::vee(se3::hat(xi)), xi);
        let (got, want) = (se3::left_jacobian(xi), series(xi));
        assert!(got.abs_diff_eq(&want, 1e-13), "𝒥_l({xi:?}) = {got:?}, series {want:?}");
        assert!(se3::right_jacobian(xi).abs_diff_eq(&series(-xi), 1e-13), "𝒥_r({xi:?})");
    }
}

// ---------------------------------------------------------------- Euler angles

fn seqs() -> Vec<euler::EulerSequence> {
    euler::EulerSequence::all()
}

#[test]
fn euler_parse_and_reject() {
    assert_eq!(seqs().len(), 24);
    for s in seqs() {
        assert_eq!(s.to_string().parse::<euler::EulerSequence>().unwrap(), s);
    }
    for bad in ["", "XY", "XYZW", "XXY", "xYz", "abc", "XYY", "ZYX "] {
        assert!(bad.parse::<euler::EulerSequence>().is_err(), "{bad}");
    }
}

#[test]
fn euler_round_trips_and_lock() {
    let mut r = rng();
    for seq in seqs() {
        let (lo, hi) = if seq.is_proper() { (0.0, PI) } else { (-FRAC_PI_2, FRAC_PI_2) };
        // intrinsic ABC = extrinsic cba with the angles reversed
        let a = [r.random_range(-PI..PI), r.random_range(lo..hi), r.random_range(-PI..PI)];
        let name = seq.to_string();
        let flipped: euler::EulerSequence = if name.chars().all(|c| c.is_ascii_uppercase()) {
            name.chars().rev().collect::<String>().to_lowercase().parse().unwrap()
        } else {
            name.chars().rev().collect::<String>().to_uppercase().parse().unwrap()
        };
        assert!(quat::angle_between(euler::from_euler(seq, a), euler::from_euler(flipped, [a[2], a[1], a[0]])) < 1e-14);
        for _ in 0..300 {
            let q = random_quat(&mut r);
            let e = euler::to_euler(seq, q);
            assert!(!e.gimbal_lock);
            assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
            assert!((lo..=hi).contains(&e.angles[1]), "{seq} second angle {}", e.angles[1]);
            assert!(quat::angle_between(euler::from_euler(seq, e.angles), q) < 1e-13, "{seq}");
            // the matrix route gives the same angles
            let m = euler::matrix_to_euler(seq, quat::to_matrix(q));
            assert!(quat::angle_between(euler::from_euler(seq, m.angles), q) < 1e-13);
        }
        // exactly at lock, and within 1e-9 and 1e-12 of it
        for lock in seq.lock_angles() {
            let inward = if lock <= 0.0 { 1.0 } else { -1.0 };
            for offset in [0.0, 1e-12, 1e-9] {
                let second = lock + inward * offset;
                for _ in 0..20 {
                    let a = [r.random_range(-PI..PI), second, r.random_range(-PI..PI)];
                    let q = euler::from_euler(seq, a);
                    let e = euler::to_euler(seq, q);
                    assert!(e.gimbal_lock, "{seq} at {second}");
                    assert_eq!(e.angles[2], 0.0);
                    let err = quat::angle_between(euler::from_euler(seq, e.angles), q);
                    assert!(err < 1e-14 + 2.0 * offset, "{seq} lock reproduction error {err} at offset {offset}");
                }
            }
            // just outside the tolerance it is not locked and is exact
            let a = [0.3, lock + inward * 1e-6, -0.4];
            let e = euler::to_euler(seq, euler::from_euler(seq, a));
            assert!(!e.gimbal_lock);
            assert!(quat::angle_between(euler::from_euler(seq, e.angles), euler::from_euler(seq, a)) < 1e-14);
        }
    }
}

#[test]
fn euler_rate_matrix_matches_finite_differences() {
    let mut r = rng();
    let h = 1e-6;
    for seq in seqs() {
        for _ in 0..20 {
            let a = [
                r.random_range(-PI..PI),
                r.random_range(-1.2..1.2) + if seq.is_proper() { FRAC_PI_2 } else { 0.0 },
                r.random_range(-PI..PI),
            ];
            let rates = DVec3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), r.random_range(-1.0..1.0));
            let at =
                |t: f64| euler::matrix_from_euler(seq, [a[0] + t * rates.x, a[1] + t * rates.y, a[2] + t * rates.z]);
            let rdot = (at(h) - at(-h)) * (1.0 / (2.0 * h));
            let omega_world = so3::vee(rdot * at(0.0).transpose());
            let omega_body = so3::vee(at(0.0).transpose() * rdot);
            assert!((euler::rates_matrix_world(seq, a) * rates - omega_world).length() < 1e-8, "{seq} world");
            assert!((euler::rates_matrix_body(seq, a) * rates - omega_body).length() < 1e-8, "{seq} body");
            // det E = ±cos β (Tait–Bryan) or ±sin β (proper)
            let det = euler::rates_matrix_world(seq, a).determinant().abs();
            let expected = if seq.is_proper() { a[1].sin().abs() } else { a[1].cos().abs() };
            assert!((det - expected).abs() < 1e-14);
        }
        // condition number: ∞ at lock, large near it, finite away
        let lock = seq.lock_angles()[1];
        let at_lock = euler::rates_condition_number(seq, [0.2, lock, 0.1]);
        assert!(at_lock > 1e15, "{seq}: {at_lock}");
        let near = euler::rates_condition_number(seq, [0.2, lock - 1e-3, 0.1]);
        assert!(near > 1e3 && near.is_finite(), "{seq}: {near}");
        let far = euler::rates_condition_number(seq, [0.2, lock - FRAC_PI_2, 0.1]);
        assert!(far < 3.0, "{seq}: {far}");
    }
    // against a reference value: ZYX at β: E has singular values 1 ± sin β-ish;
    // the closed form for ZYX body rates gives κ = (1 + |sin β|)/|cos β|... check a number
    let zyx: euler::EulerSequence = "ZYX".parse().unwrap();
    let beta: f64 = 0.5;
    let k = euler::rates_condition_number(zyx, [0.0, beta, 0.0]);
    assert!((k - (1.0 + beta.sin()) / beta.cos()).abs() < 1e-12, "{k}");
}

#[test]
fn distance_to_lock_is_measured_on_the_second_angle() {
    let zyx: euler::EulerSequence = "ZYX".parse().unwrap();
    let zxz: euler::EulerSequence = "zxz".parse().unwrap();
    assert!((euler::distance_to_lock(zyx, 1.0) - (FRAC_PI_2 - 1.0)).abs() < 1e-15);
    assert!((euler::distance_to_lock(zyx, -1.5) - (FRAC_PI_2 - 1.5)).abs() < 1e-15);
    assert!((euler::distance_to_lock(zxz, 3.0) - (PI - 3.0)).abs() < 1e-15);
    assert!((euler::distance_to_lock(zxz, 0.25) - 0.25).abs() < 1e-15);
}

// ---------------------------------------------------------------- scipy reference

struct RefRow {
    kind: String,
    seq: String,
    nums: Vec<f64>,
}

fn reference() -> Vec<RefRow> {
    let text = include_str!("data/scipy_reference.csv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| {
            let mut parts = l.split(',');
            let kind = parts.next().unwrap().to_owned();
            let seq = parts.next().unwrap().to_owned();
            let nums = parts.map(|x| x.parse().unwrap()).collect();
            RefRow { kind, seq, nums }
        })
        .collect()
}

fn q_of(n: &[f64]) -> DQuat {
    quat::from_wxyz([n[0], n[1], n[2], n[3]])
}

#[test]
fn scipy_reference_euler_all_24_conventions() {
    let rows = reference();
    let mut per_seq = std::collections::BTreeMap::<String, (usize, usize)>::new();
    for row in rows.iter().filter(|r| r.kind == "to_euler") {
        let seq: euler::EulerSequence = row.seq.parse().unwrap();
        let q = q_of(&row.nums);
        let expected = [row.nums[4], row.nums[5], row.nums[6]];
        let scipy_lock = row.nums[7] != 0.0;
        let e = euler::to_euler(seq, q);
        assert_eq!(e.gimbal_lock, scipy_lock, "{seq} lock flag for {q:?}");
        let entry = per_seq.entry(row.seq.clone()).or_default();
        entry.0 += 1;
        if scipy_lock {
            entry.1 += 1;
            assert_eq!(e.angles[2], 0.0);
            assert_eq!(expected[2], 0.0, "scipy also zeroes the third angle");
            // the rotation is reproduced within the distance to lock
            let err = quat::angle_between(euler::from_euler(seq, e.angles), q);
            let dist = euler::distance_to_lock(seq, e.angles[1]);
            assert!(err < 2.0 * dist + 1e-14, "{seq} {q:?} {err} ours {:?} scipy {expected:?}", e.angles);
            assert!((e.angles[1] - expected[1]).abs() < 1e-8);
        } else {
            // away from lock the angles are unique, except ±π for the outer ones
            for k in 0..3 {
                let d = (e.angles[k] - expected[k]).abs();
                let d = d.min((d - 2.0 * PI).abs());
                assert!(d < 1e-9, "{seq} angle {k}: ours {:?} scipy {expected:?} for {q:?}", e.angles);
            }
            assert!(quat::angle_between(euler::from_euler(seq, e.angles), q) < 1e-13);
        }
    }
    assert_eq!(per_seq.len(), 24);
    for (seq, (n, locked)) in &per_seq {
        assert!(*n >= 70 && *locked >= 12, "{seq}: {n} rows, {locked} locked");
    }
    let mut from_rows = 0;
    for row in rows.iter().filter(|r| r.kind == "from_euler") {
        let seq: euler::EulerSequence = row.seq.parse().unwrap();
        let q = euler::from_euler(seq, [row.nums[0], row.nums[1], row.nums[2]]);
        assert!(quat::angle_between(q, q_of(&row.nums[3..])) < 1e-14, "{seq}");
        from_rows += 1;
    }
    assert_eq!(from_rows, 240);
}

#[test]
fn scipy_reference_matrix_rotvec_mrp() {
    let rows = reference();
    let mut counts = [0; 3];
    for row in &rows {
        let q = if row.kind == "to_euler" || row.kind == "from_euler" { continue } else { q_of(&row.nums) };
        let n = &row.nums[4..];
        match row.kind.as_str() {
            "matrix" => {
                let m = DMat3::from_cols_array(&[n[0], n[3], n[6], n[1], n[4], n[7], n[2], n[5], n[8]]);
                assert!(quat::to_matrix(q).abs_diff_eq(m, 1e-15));
                assert!(quat::angle_between(quat::from_matrix(m), q) < 1e-14);
                counts[0] += 1;
            }
            "rotvec" => {
                let expected = DVec3::new(n[0], n[1], n[2]);
                let ours = quat::to_rotvec(q);
                if (expected.length() - PI).abs() < 1e-9 {
                    // a half turn: φ and −φ are the same rotation
                    assert!((ours - expected).length() < 1e-12 || (ours + expected).length() < 1e-12);
                } else {
                    assert!((ours - expected).length() < 1e-14, "{ours:?} vs {expected:?}");
                }
                counts[1] += 1;
            }
            "mrp" => {
                let expected = DVec3::new(n[0], n[1], n[2]);
                let ours = quat::to_mrp(q);
                if (expected.length() - 1.0).abs() < 1e-9 {
                    assert!((ours - expected).length() < 1e-12 || (ours + expected).length() < 1e-12);
                } else {
                    assert!((ours - expected).length() < 1e-14);
                }
                counts[2] += 1;
            }
            other => panic!("unknown reference row kind {other}"),
        }
    }
    assert!(counts.iter().all(|c| *c >= 50), "{counts:?}");
}

// ---------------------------------------------------------------- S³ pictures

#[test]
fn stereographic_projection() {
    let mut r = rng();
    let poles = [s3::DEFAULT_POLE, random_quat(&mut r), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)];
    for pole in poles {
        for _ in 0..200 {
            let q = random_quat(&mut r);
            let p = s3::project(q, pole);
            assert!((s3::unproject(p, pole) - q).length() < 1e-12 * (1.0 + p.length_squared()));
        }
        // −pole goes to the origin
        assert!(s3::project(-pole, pole).length() < 1e-15);
    }
    for _ in 0..200 {
        let q = random_quat(&mut r);
        let p = s3::project(q, s3::DEFAULT_POLE);
        // P(q) = MRP of q's sign, = n tan(θ/4) with θ the S³ angle doubled
        let direct = q.xyz() / (1.0 + q.w);
        assert!((p - direct).length() < 1e-12 * (1.0 + p.length()));
        // q and −q land inside and outside the unit ball, inverse in the sphere
        let m = s3::project(-q, s3::DEFAULT_POLE);
        assert!((m + p / p.length_squared()).length() < 1e-10 * (1.0 + m.length()));
        assert!((p.length() < 1.0) == (q.w > 0.0));
    }
    // the pole itself goes to infinity
    assert!(!s3::project(s3::DEFAULT_POLE, s3::DEFAULT_POLE).is_finite());
    // rotations about one axis are lines through the origin
    for t in [0.1, 1.0, 3.0, 5.0] {
        let p = s3::project(quat::from_axis_angle(DVec3::new(0.0, 0.6, 0.8), t), s3::DEFAULT_POLE);
        assert!(p.cross(DVec3::new(0.0, 0.6, 0.8)).length() < 1e-15);
    }
}

fn assert_image_is_circle(c: &s3::S3Circle, pole: DQuat, tol: f64) {
    match s3::project_circle(c, pole) {
        s3::ProjectedCircle::Circle(img) => {
            for k in 0..24 {
                let p = s3::project(c.point(k as f64 * 0.2618 + 0.1), pole);
                assert!(((p - img.center).length() - img.radius).abs() < tol * (1.0 + img.radius), "round");
                assert!((p - img.center).dot(img.normal).abs() < tol * (1.0 + img.radius), "planar");
            }
        }
        s3::ProjectedCircle::Line { point, direction } => {
            for k in 0..24 {
                let p = s3::project(c.point(k as f64 * 0.2618 + 0.1), pole);
                if p.is_finite() && p.length() < 1e6 {
                    assert!((p - point).cross(direction).length() < tol * (1.0 + (p - point).length()), "on the line");
                }
            }
        }
    }
}

#[test]
fn projected_circles_are_exact() {
    let mut r = rng();
    for pole in [s3::DEFAULT_POLE, random_quat(&mut r)] {
        for _ in 0..50 {
            let (psi, theta, phi) = (r.random_range(0.1..3.0), r.random_range(0.1..3.0), r.random_range(0.0..6.2));
            assert_image_is_circle(&s3::S3Circle::parallel(psi, theta), pole, 1e-9);
            assert_image_is_circle(&s3::S3Circle::meridian(psi, phi), pole, 1e-9);
            assert_image_is_circle(&s3::S3Circle::hypermeridian(theta, phi), pole, 1e-9);
            let p = random_unit(&mut r);
            assert_image_is_circle(&hopf::fiber(p), pole, 1e-9);
        }
    }
    // the closed form for great circles agrees with the three-point construction
    for pole in [s3::DEFAULT_POLE, random_quat(&mut r)] {
        for _ in 0..200 {
            let p = random_unit(&mut r);
            let c = hopf::fiber(p);
            match (s3::project_great_circle(c.u, c.v, pole), s3::project_circle(&c, pole)) {
                (s3::ProjectedCircle::Circle(x), s3::ProjectedCircle::Circle(y)) => {
                    let tol = 1e-9 * (1.0 + y.radius * y.radius);
                    assert!((x.center - y.center).length() < tol && (x.radius - y.radius).abs() < tol);
                    assert!((x.normal - y.normal).length() < 1e-9, "same orientation");
                }
                (a, b) => panic!("closed form {a:?} vs three points {b:?}"),
            }
        }
    }
    // the Hopf fibers' own closed form for the default pole (centre (y, −x, 0)/(1 − z))
    // agrees with the three-point construction, near the north pole too
    let mut bases: Vec<DVec3> = (0..300).map(|_| random_unit(&mut r)).collect();
    for k in 1..=10 {
        let z = 1.0 - 10f64.powi(-k);
        let rho = (1.0 - z * z).sqrt();
        bases.extend([DVec3::new(rho, 0.0, z), DVec3::new(-0.6 * rho, 0.8 * rho, z), DVec3::new(rho, 0.0, -z)]);
    }
    bases.extend([-DVec3::Z, DVec3::X, DVec3::new(0.0, -1.0, 0.0)]);
    for p in bases {
        match (hopf::projected_fiber(p, s3::DEFAULT_POLE), s3::project_circle(&hopf::fiber(p), s3::DEFAULT_POLE)) {
            (s3::ProjectedCircle::Circle(x), s3::ProjectedCircle::Circle(y)) => {
                let tol = 1e-12 * (1.0 + y.radius * y.radius);
                assert!((x.center - y.center).length() < tol, "{p:?}: centre {:?} vs {:?}", x.center, y.center);
                assert!((x.radius - y.radius).abs() < tol, "{p:?}: radius {} vs {}", x.radius, y.radius);
                assert!((x.normal - y.normal).length() < 1e-9, "{p:?}: same orientation");
                assert!(
                    (x.normal.length() - 1.0).abs() < 4.0 * f64::EPSILON,
                    "{p:?}: |n| - 1 = {:e}",
                    x.normal.length() - 1.0
                );
            }
            (a, b) => panic!("{p:?}: closed form {a:?} vs three points {b:?}"),
        }
    }
    assert!(matches!(
        hopf::projected_fiber(DVec3::Z, s3::DEFAULT_POLE),
        s3::ProjectedCircle::Line { point: DVec3::ZERO, direction: DVec3::Z }
    ));
    // a great circle through the pole itself is a line, whatever the rounding of the
    // pole's own coordinates (the fiber over (0, 1, 0) from the pole (1 − i + j + k)/2
    // came out a circle of infinite radius and NaN centre)
    let mut poles: Vec<DQuat> = (0..500).map(|_| random_quat(&mut r)).collect();
    poles.push(DQuat::from_xyzw(-0.5, 0.5, 0.5, 0.5));
    for pole in poles {
        let c = hopf::fiber_through(pole);
        match s3::project_great_circle(c.u, c.v, pole) {
            s3::ProjectedCircle::Line { point, direction } => {
                assert!(point.is_finite() && (direction.length() - 1.0).abs() < 1e-12, "{pole:?}");
            }
            other => panic!("the fiber through the pole {pole:?} projects to {other:?}"),
        }
    }
    let pole = DQuat::from_xyzw(-0.5, 0.5, 0.5, 0.5);
    assert!(matches!(hopf::projected_fiber(DVec3::Y, pole), s3::ProjectedCircle::Line { .. }));
    // hypermeridians pass through −1: lines through the origin
    for _ in 0..20 {
        let c = s3::S3Circle::hypermeridian(r.random_range(0.0..3.0), r.random_range(0.0..6.0));
        let s3::ProjectedCircle::Line { point, direction } = s3::project_circle(&c, s3::DEFAULT_POLE) else {
            panic!("hypermeridian should project to a line")
        };
        assert!(point.cross(direction).length() < 1e-12);
    }
    // projected great circles have their plane through the origin and power −1:
    // r² = 1 + |c|² (P(−q) = −P(q)/|P(q)|²)
    for _ in 0..100 {
        let p = random_unit(&mut r);
        if let s3::ProjectedCircle::Circle(c) = hopf::projected_fiber(p, s3::DEFAULT_POLE) {
            assert!(c.center.dot(c.normal).abs() < 1e-12);
            assert!((c.radius * c.radius - 1.0 - c.center.length_squared()).abs() < 1e-10 * c.radius * c.radius);
        }
    }
}

#[test]
fn coordinate_circles_cross_at_right_angles() {
    let mut r = rng();
    for _ in 0..50 {
        let (psi, theta, phi) = (r.random_range(0.2..2.9), r.random_range(0.2..2.9), r.random_range(0.0..6.2));
        let q = s3::from_hyperspherical(psi, theta, phi);
        let h = 1e-6;
        let d = |f: &dyn Fn(f64) -> DQuat| {
            (s3::project(f(h), s3::DEFAULT_POLE) - s3::project(f(-h), s3::DEFAULT_POLE)) / (2.0 * h)
        };
        let dpsi = d(&|t| s3::from_hyperspherical(psi + t, theta, phi));
        let dtheta = d(&|t| s3::from_hyperspherical(psi, theta + t, phi));
        let dphi = d(&|t| s3::from_hyperspherical(psi, theta, phi + t));
        for (a, b) in [(dpsi, dtheta), (dtheta, dphi), (dpsi, dphi)] {
            assert!(a.normalize().dot(b.normalize()).abs() < 1e-6);
        }
        let (p2, t2, f2) = s3::to_hyperspherical(q);
        assert!((s3::from_hyperspherical(p2, t2, f2) - q).length() < 1e-14);
    }
}

#[test]
fn four_d_rotations_preserve_s3_and_circles() {
    let mut r = rng();
    for _ in 0..50 {
        let (l, rr, q) = (random_quat(&mut r), random_quat(&mut r), random_quat(&mut r));
        let m = s3::rotate4(l, q, rr);
        assert!((m.length() - 1.0).abs() < 1e-15);
        // (l, r) and (−l, −r) are the same rotation of R⁴
        assert!((s3::rotate4(-l, q, -rr) - m).length() < 1e-15);
        // the 4×4 matrix is l^L r^R
        let mat = quat::left_matrix(l) * quat::right_matrix(rr);
        assert!((mat * quat::to_wxyz_vec4(q) - quat::to_wxyz_vec4(m)).length() < 1e-15);
        let c = s3::S3Circle::parallel(1.0, 0.7).rotated(l, rr);
        assert!((c.point(0.3).length() - 1.0).abs() < 1e-14);
    }
}

// ---------------------------------------------------------------- Hopf

#[test]
fn hopf_fibers_lie_over_their_base_points() {
    let mut r = rng();
    let mut bases = vec![DVec3::Z, -DVec3::Z, DVec3::X, DVec3::Y, DVec3::new(0.0, 1e-9, -1.0).normalize()];
    for _ in 0..200 {
        bases.push(random_unit(&mut r));
    }
    for p in bases {
        let s = hopf::section(p);
        assert!((s.length() - 1.0).abs() < 1e-15);
        for k in 0..16 {
            let t = k as f64 * 0.4;
            let q = hopf::fiber_point(p, t);
            assert!((q.length() - 1.0).abs() < 1e-15, "fiber point on S³");
            assert!((hopf::hopf(q) - p).length() < 1e-14, "h(fiber(p)) = p at {p:?}");
            // the fiber is every orientation that points the body z axis at p
            assert!((quat::to_matrix(q) * DVec3::Z - p).length() < 1e-14);
        }
        // a great circle containing both q and −q
        assert!((hopf::fiber_point(p, PI) + s).length() < 1e-15);
    }
    // the mirror-image formula maps fibers elsewhere: h(q) = q* k q is not ours
    let q = quat::from_axis_angle(DVec3::X, 1.0);
    let mirror = quat::rotate(quat::conjugate(q), DVec3::Z);
    assert!((mirror - hopf::hopf(q)).length() > 0.5);
}

// ---------------------------------------------------------------- gyro

#[test]
fn gyro_integration_is_exact_for_constant_rates() {
    let w = DVec3::new(0.3, -0.2, 0.9);
    let dt = 0.01;
    let path = gyro::integrate(DMat3::IDENTITY, &vec![w; 500], dt);
    // constant body rate: C(t) = exp([ω t]×), exactly
    let expected = so3::exp(w * 5.0);
    assert!(path[499].abs_diff_eq(expected, 1e-12));
    assert!(so3::orthogonality_error(path[499]) < 1e-13);
}

#[test]
fn gyro_measurements_are_seeded_and_biased() {
    let bias = DVec3::new(0.01, 0.0, -0.02);
    let mut a = gyro::GyroModel::new(bias, 0.05, 42);
    let mut b = gyro::GyroModel::new(bias, 0.05, 42);
    let mut c = gyro::GyroModel::new(bias, 0.05, 43);
    let n = 20_000;
    let mut mean = DVec3::ZERO;
    let mut var = 0.0;
    let mut differs = false;
    for _ in 0..n {
        let (ya, yb, yc) = (a.measure(DVec3::X), b.measure(DVec3::X), c.measure(DVec3::X));
        assert_eq!(ya, yb);
        differs |= ya != yc;
        let e = ya - DVec3::X - bias;
        mean += e;
        var += e.length_squared();
    }
    assert!(differs);
    mean /= n as f64;
    let sigma = (var / (3.0 * n as f64)).sqrt();
    assert!(mean.length() < 4.0 * 0.05 / (n as f64).sqrt() * 3f64.sqrt());
    assert!((sigma - 0.05).abs() < 0.002, "σ = {sigma}");
}

/// `n` points around a circle, in the direction its normal orients it.
fn circle_points(c: &s3::Circle3, n: usize) -> Vec<DVec3> {
    let e1 = c.normal.any_orthonormal_vector();
    let e2 = c.normal.cross(e1);
    (0..n)
        .map(|k| {
            let t = k as f64 / n as f64 * 2.0 * PI;
            c.center + (e1 * t.cos() + e2 * t.sin()) * c.radius
        })
        .collect()
}

#[test]
fn the_linking_number_of_two_circles_is_the_gauss_integral() {
    let mut r = rng();
    let (mut linked, mut apart) = (0, 0);
    for _ in 0..200 {
        let mut random_circle = || s3::Circle3 {
            center: DVec3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), r.random_range(-1.0..1.0)),
            normal: random_unit(&mut r),
            radius: r.random_range(0.5..1.5),
        };
        let (a, b) = (random_circle(), random_circle());
        let (pa, pb) = (circle_points(&a, 300), circle_points(&b, 300));
        // (well apart, where the midpoint rule is good to a hundredth)
        let gap = pa.iter().flat_map(|x| pb.iter().map(move |y| (*x - *y).length())).fold(f64::MAX, f64::min);
        if gap < 0.15 {
            continue;
        }
        let (ca, cb) = (s3::ProjectedCircle::Circle(a), s3::ProjectedCircle::Circle(b));
        let lk = s3::linking_number(&ca, &cb).unwrap();
        let gauss = gauss_linking_integral(&pa, &pb);
        assert!((gauss - f64::from(lk)).abs() < 0.02, "{a:?} {b:?}: {lk} against {gauss}");
        // symmetric, and turned round with either orientation
        assert_eq!(s3::linking_number(&cb, &ca), Some(lk));
        let b_back = s3::ProjectedCircle::Circle(s3::Circle3 { normal: -b.normal, ..b });
        assert_eq!(s3::linking_number(&ca, &b_back), Some(-lk));
        if lk == 0 { apart += 1 } else { linked += 1 }
    }
    assert!(linked >= 20 && apart >= 20, "{linked} linked, {apart} apart");
}

#[test]
fn any_two_hopf_fibers_link_once_and_the_same_way_round() {
    let mut r = rng();
    let mut poles = vec![s3::DEFAULT_POLE];
    poles.extend((0..3).map(|_| random_quat(&mut r)));
    for pole in poles {
        for k in 0..200 {
            let (p, q) = (random_unit(&mut r), random_unit(&mut r));
            let (a, b) = (hopf::projected_fiber(p, pole), hopf::projected_fiber(q, pole));
            assert_eq!(s3::linking_number(&a, &b), Some(-1), "{p:?} {q:?} from {pole:?}");
            // the fibers' own points, projected and summed by Gauss, agree (their
            // orientation as the circles' normals give it), for a few
            if k < 5 {
                let points = |p: DVec3| -> Vec<DVec3> {
                    (0..400).map(|i| s3::project(hopf::fiber_point(p, i as f64 / 400.0 * 2.0 * PI), pole)).collect()
                };
                let (pa, pb) = (points(p), points(q));
                let far = pa.iter().chain(&pb).any(|x| x.length() > 30.0);
                if !far {
                    let gauss = gauss_linking_integral(&pa, &pb);
                    assert!((gauss + 1.0).abs() < 0.05, "{p:?} {q:?}: Gauss {gauss}");
                }
            }
        }
    }
    // the fiber through the pole is a line, and links the others too
    let line = hopf::projected_fiber(DVec3::Z, s3::DEFAULT_POLE);
    assert!(matches!(line, s3::ProjectedCircle::Line { .. }));
    for _ in 0..50 {
        let fiber = hopf::projected_fiber(random_unit(&mut r), s3::DEFAULT_POLE);
        assert_eq!(s3::linking_number(&fiber, &line), Some(-1));
    }
    // a fiber with itself meets itself
    let f = hopf::projected_fiber(DVec3::X, s3::DEFAULT_POLE);
    assert_eq!(s3::linking_number(&f, &f), None);
}

// ---------------------------------------------------------------- proptest

mod props {
    use super::*;
    use proptest::prelude::*;

    fn any_quat() -> impl Strategy<Value = DQuat> {
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
            .prop_filter("not too small", |(a, b, c, d)| a * a + b * b + c * c + d * d > 1e-3)
            .prop_map(|(a, b, c, d)| DQuat::from_xyzw(a, b, c, d).normalize())
    }

    fn any_seq() -> impl Strategy<Value = euler::EulerSequence> {
        (0..24usize).prop_map(|i| euler::EulerSequence::all()[i])
    }

    proptest! {
        #[test]
        fn euler_round_trip(q in any_quat(), seq in any_seq()) {
            let e = euler::to_euler(seq, q);
            prop_assert!(quat::angle_between(euler::from_euler(seq, e.angles), q) < 1e-12);
        }

        #[test]
        fn matrix_round_trip(q in any_quat()) {
            prop_assert!(quat::angle_between(quat::from_matrix(quat::to_matrix(q)), q) < 1e-14);
        }

        #[test]
        fn rotvec_and_mrp_round_trip(q in any_quat()) {
            prop_assert!(quat::angle_between(quat::from_rotvec(quat::to_rotvec(q)), q) < 1e-14);
            prop_assert!(quat::angle_between(quat::from_mrp(quat::to_mrp(q)), q) < 1e-14);
            // (away from a half-turn, where g grows as 2/(π − θ))
            if q.w.abs() > 1e-3 {
                let g = quat::to_gibbs(q).unwrap();
                prop_assert!(quat::angle_between(quat::from_gibbs(g), q) < 1e-13);
            }
        }

        #[test]
        fn projection_round_trip(q in any_quat()) {
            prop_assume!(q.w > -0.999);
            let p = s3::project(q, s3::DEFAULT_POLE);
            prop_assert!((s3::unproject(p, s3::DEFAULT_POLE) - q).length() < 1e-12);
        }

        #[test]
        fn se3_log_exp(vx in -3.0..3.0f64, vy in -3.0..3.0f64, vz in -3.0..3.0f64, q in any_quat()) {
            let m = Se3::new(quat::to_matrix(q), DVec3::new(vx, vy, vz));
            prop_assert!(Se3::exp(m.log()).abs_diff_eq(&m, 1e-11));
        }
    }

    proptest! {
        // (cheap, and most rows are refused: enough cases that some hundreds convert)
        #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]

        /// A row of what a person might type or paste, for any pair of kinds, in
        /// degrees or not, to any number of places: converted to finite numbers, as
        /// many as the kind writes, or refused naming row 1; never a panic.
        #[test]
        fn any_typed_row_converts_to_finite_numbers_or_is_refused(
            // (as many as the kinds take, mostly: 3, 4 and 9)
            tokens in prop::sample::select(&[0usize, 2, 3, 3, 3, 4, 4, 4, 5, 9, 9, 10][..]).prop_flat_map(|n| {
                prop::collection::vec(prop_oneof![12 => prop::sample::select(NUMBERS), 1 => prop::sample::select(JUNK)], n)
            }),
            sep in prop::sample::select(&[" ", ",", ", ", "\t", ";"][..]),
            from in 0..31usize, to in 0..31usize, degrees: bool, places in prop::option::of(0..18usize),
        ) {
            use versor::convert::{Converter, Kind, convert_stream};
            let kinds = Kind::all();
            let converter = Converter { from: kinds[from], to: kinds[to], degrees };
            let row = tokens.join(sep);
            let mut out = Vec::new();
            match convert_stream(format!("{row}\n").as_bytes(), &mut out, &converter, places) {
                Ok(summary) => {
                    let text = String::from_utf8(out).unwrap();
                    let line = text.lines().next().unwrap_or("");
                    if summary.rows == 1 {
                        let numbers: Vec<f64> = line.split([' ', ',']).filter(|w| !w.is_empty())
                            .map(|w| w.parse().unwrap_or(f64::NAN)).collect();
                        prop_assert_eq!(numbers.len(), kinds[to].arity(), "{} -> {:?}", row, line);
                        prop_assert!(numbers.iter().all(|x| x.is_finite()), "{} -> {:?}", row, line);
                    } else {
                        // (a blank row or a comment passes through as it is)
                        prop_assert_eq!(summary.rows, 0);
                        prop_assert_eq!(line.trim(), row.trim());
                    }
                }
                Err(e) => prop_assert!(e.to_string().starts_with("row 1: "), "{}: {}", row, e),
            }
        }
    }

    /// Numbers a row of `convert` may hold: small, huge, tiny and not finite.
    const NUMBERS: &[&str] =
        &["0", "1", "-1", "0.5", "-0.25", "3.14159", "90", "+2", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf"];
    /// What else it may hold: words, and what a paste brings (a Unicode minus, a
    /// full-width digit, a comment, brackets).
    const JUNK: &[&str] =
        &["abc", "", "1e", "--1", "0x10", "\u{2212}1", "\u{ff11}", "#", "[", "]", "(0.5", "°", "1_000"];
}
