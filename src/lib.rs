//! # versor
//!
//! Make 3D rotations visible. One math core ([`math`]) drives every picture:
//! unit quaternions as the double cover S³ → SO(3), circles of S³ under
//! stereographic projection, the Hopf fibration, Euler angles and gimbal lock,
//! exp/log maps and the subgroups of SE(3).
//!
//! Conventions (see README for the full list):
//! - Hamilton quaternions `q = w + xi + yj + zk`; at every user-facing boundary a
//!   quaternion is written scalar first `w, x, y, z` (glam stores `x, y, z, w`).
//! - Active rotations acting on column vectors: `v' = R v = q v q*`.
//! - Radians inside; degrees only where a person reads or types them.

// stderr through `say!`, which cannot panic on a closed pipe, and stdout through
// writes whose errors are returned
#![deny(clippy::print_stderr, clippy::print_stdout)]

pub mod app;
pub mod cli;
pub mod convert;
pub mod math;
pub mod output;
pub mod process;
pub mod render;
pub mod rerun_sink;
pub mod scene;
pub mod text;
