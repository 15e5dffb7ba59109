//! The math core: plain `f64` geometry on top of glam (`DQuat`, `DVec3`, `DMat3`).
//!
//! Nothing here knows about rendering or recording. Every formula with a
//! singularity (θ → 0, θ → π, gimbal lock, the projection pole, the south pole of
//! S²) has its own branch and its own test.
//!
//! | module | contents |
//! |---|---|
//! | [`quat`] | unit quaternions: product matrices, exp/log, power, slerp, distances, canonical sign, action and its Jacobian |
//! | [`so3`] | SO(3): hat/vee, Rodrigues exp, stable log, bracket, adjoint, Jacobians, conversions |
//! | [`se3`] | SE(3): hat/vee, exp/log, adjoint and small adjoint, Jacobians, screw form, action, and the subgroups of SE(3) |
//! | [`euler`] | all 24 Euler conventions, gimbal lock, Euler-rate matrix |
//! | [`s3`] | stereographic projection, hyperspherical coordinates, coordinate circles, 4D rotations |
//! | [`hopf`] | the Hopf map, a section, fibers, and fibers as exact projected circles |
//! | [`gyro`] | gyro integration and a seeded measurement model |
//! | [`lie`] | the [`lie::LieGroup`] trait shared by S³, SO(3) and SE(3): exp, log, ⊕, ⊖, adjoint, bracket, Jacobians |

pub mod euler;
pub mod gyro;
pub mod hopf;
pub mod lie;
pub mod quat;
pub mod s3;
pub mod se3;
pub mod so3;

pub use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};

/// Below this rotation angle (radians) exp/log/Jacobians switch to Taylor series.
///
/// At θ = 1e-4 the Taylor error of the series used is below 1e-17, so the branches
/// agree to rounding.
pub const SMALL_ANGLE: f64 = 1e-4;

/// Numerical tolerance used when deciding whether a vector is zero.
pub const EPS: f64 = 1e-12;
