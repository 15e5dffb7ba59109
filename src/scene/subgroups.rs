//! The subgroups of SE(3) as animated joints.

use super::params::SubgroupParams;
use super::shapes::{AXIS_COLORS, MeshBuilder, body_axes, floor_grid};
use super::{Color, Content, Label, Point, Polyline, Scene, SceneName, main_view};
use crate::math::se3::Se3;
use crate::math::{quat, so3};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

const DESCRIPTION: &str = "Every lower-pair joint of a mechanism is a subgroup of the rigid motions \
SE(3): revolute SO(2) (turn about a line), prismatic T(1) (slide along a line), cylindrical \
SO(2)×T(1) (turn and slide independently), helical H(1) (turn and slide locked together by the pitch \
h: A(θ₁)A(θ₂) = A(θ₁+θ₂)), planar SE(2) (move in a plane), and spherical SO(3) (turn about a point).";

// the joints' places in `build`'s list
const PRISMATIC: usize = 1;
const PLANAR: usize = 4;
const SPHERICAL: usize = 5;
// the prismatic rail runs from RAIL_START behind its joint's origin to RAIL_END in
// front, past where the slider's bar reaches (0.8 + 1.0)
const RAIL_START: f64 = 1.2;
const RAIL_END: f64 = 2.0;
// a joint's base: the height of its middle below the joint's origin, half its
// thickness, and its top
const BASE_Z: f64 = -0.9;
const BASE_HALF: f64 = 0.08;
const BASE_TOP: f64 = BASE_Z + BASE_HALF;
const BALL_RADIUS: f64 = 0.24;
// the floor, under the bases (their bottom is at BASE_Z - BASE_HALF)
const FLOOR: f64 = -0.99;
// the planar joint's table top: the height of its middle below the joint's origin,
// and half its sides and thickness
const TABLE_Z: f64 = -0.25;
const TABLE: DVec3 = DVec3::new(1.4, 1.1, 0.04);
const AXLE_COLOR: Color = Color::rgb(90, 90, 100);

struct Joint {
    name: &'static str,
    origin: DVec3,
    motion: Se3,
    axis: Option<DVec3>,
}

pub(super) fn build(p: &SubgroupParams, time_secs: f64) -> Scene {
    let mut scene = Scene::new(
        SceneName::Subgroups,
        "Subgroups of SE(3)",
        DESCRIPTION,
        // six joints in two rows of three: 1.8 view heights across with the helical
        // joint's arm swung out towards the eye (at the front left), the floor more
        vec![super::View { across: 1.85, ..main_view("Joints", DVec3::new(0.2, -1.6, 1.1), 12.0) }],
    );
    scene.animated = true;
    scene.period_secs = p.period_s;
    let phase = TAU * time_secs / p.period_s;
    let s = phase.sin();
    let slots = |i: usize| DVec3::new(-4.0 + 4.0 * (i % 3) as f64, if i < 3 { 2.2 } else { -2.2 }, 0.0);
    let z = DVec3::Z;
    let helix_angle = TAU * 0.5 * (1.0 - phase.cos());
    let joints = [
        Joint {
            name: "revolute SO(2)",
            origin: slots(0),
            motion: Se3::from_revolute(DVec3::ZERO, z, 1.3 * s),
            axis: Some(z),
        },
        Joint {
            name: "prismatic T(1)",
            origin: slots(1),
            motion: Se3::from_prismatic(DVec3::X, 0.8 * s),
            axis: Some(DVec3::X),
        },
        Joint {
            name: "cylindrical SO(2)×T(1)",
            origin: slots(2),
            motion: Se3::from_cylindrical(DVec3::ZERO, z, 1.5 * s, 0.6 * (2.0 * phase).sin()),
            axis: Some(z),
        },
        Joint {
            name: "helical H(1)",
            origin: slots(3),
            motion: Se3::from_helical(DVec3::ZERO, z, p.pitch, helix_angle),
            axis: Some(z),
        },
        Joint {
            name: "planar SE(2)",
            origin: slots(4),
            motion: Se3::from_planar(DVec3::ZERO, z, DVec3::X, 0.9 * s, 0.7 * phase.sin(), 0.5 * (2.0 * phase).sin()),
            axis: None,
        },
        Joint {
            name: "spherical SO(3)",
            origin: slots(5),
            motion: Se3::from_rotation(so3::exp(DVec3::new(
                0.5 * s,
                0.5 * (phase + 1.0).cos(),
                0.8 * (0.5 * phase).sin(),
            ))),
            axis: None,
        },
    ];
    let link_color = Color::rgb(200, 205, 220);
    let base_color = Color::rgb(120, 124, 138);
    let mut axles = Vec::new();
    let mut labels = Vec::new();
    let mut arrows = Vec::new();
    let mut balls = Vec::new();
    for (i, j) in joints.iter().enumerate() {
        let rot = quat::from_matrix(j.motion.rotation);
        let at = j.origin + j.motion.translation;
        let mut link = MeshBuilder::default();
        link.cuboid(DVec3::new(0.45, 0.0, 0.0), DVec3::new(0.55, 0.14, 0.14));
        // a ball joint's link turns on a ball, the others' on a block
        if i == SPHERICAL {
            balls.push(Point { position: at, color: link_color, radius: BALL_RADIUS });
        } else {
            link.cuboid(DVec3::ZERO, DVec3::splat(0.2));
        }
        scene.add("world", &format!("joints/{i}_link"), true, Content::Mesh(link.build(link_color, rot, at)));
        let mut base = MeshBuilder::default();
        match i {
            PLANAR => base.cuboid(DVec3::new(0.0, 0.0, TABLE_Z), TABLE),
            // long enough to carry the rail's two posts
            PRISMATIC => base.cuboid(
                DVec3::new(0.5 * (RAIL_END - RAIL_START), 0.0, BASE_Z),
                DVec3::new(0.5 * (RAIL_START + RAIL_END) + 0.15, 0.35, BASE_HALF),
            ),
            _ => base.cuboid(DVec3::new(0.0, 0.0, BASE_Z), DVec3::new(0.5, 0.5, BASE_HALF)),
        }
        scene.add(
            "world",
            &format!("joints/{i}_base"),
            false,
            Content::Mesh(base.build(base_color, DQuat::IDENTITY, j.origin)),
        );
        let rod = |from: DVec3, to: DVec3, tube_radius| Polyline::new(vec![from, to], AXLE_COLOR, tube_radius);
        let post = |from, to| rod(from, to, 0.05);
        match (i, j.axis) {
            // a rail held at both ends above its base, clear of the slider
            (PRISMATIC, Some(a)) => {
                let (back, front) = (j.origin - a * RAIL_START, j.origin + a * RAIL_END);
                axles.push(rod(back, front, 0.03));
                axles.push(post(back + BASE_TOP * z, back));
                axles.push(post(front + BASE_TOP * z, front));
            }
            (_, Some(a)) => axles.push(rod(j.origin - a * 1.0, j.origin + a * 1.4, 0.03)),
            // the ball's fixed point stands on a post
            (SPHERICAL, None) => axles.push(post(j.origin + BASE_TOP * z, j.origin - 0.8 * BALL_RADIUS * z)),
            // the plane of motion is a table on four legs
            (PLANAR, None) => {
                for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    let foot = j.origin + DVec3::new(sx * (TABLE.x - 0.12), sy * (TABLE.y - 0.12), FLOOR);
                    axles.push(post(foot, DVec3::new(foot.x, foot.y, j.origin.z + TABLE_Z - TABLE.z)));
                }
            }
            _ => {}
        }
        arrows.extend(body_axes(rot, at, 0.6, 0.018));
        labels.push(Label::new(j.origin + DVec3::new(0.0, 0.0, -1.3), j.name, Color::rgb(235, 235, 240)));
    }
    // the helix traced by the helical joint's link tip over one cycle
    let tip = DVec3::new(1.0, 0.0, 0.0);
    let helix: Vec<DVec3> = (0..=160)
        .map(|k| {
            let t = TAU * k as f64 / 160.0;
            slots(3) + Se3::from_helical(DVec3::ZERO, z, p.pitch, t).transform_point(tip)
        })
        .collect();
    axles.push(Polyline::new(helix, AXIS_COLORS[2].with_alpha(200), 0.015));
    scene.add("world", "axes", false, Content::Polylines(axles));
    scene.add("world", "floor", false, Content::Polylines(floor_grid(7, 5, FLOOR)));
    scene.add("world", "joints/ball", false, Content::Points(balls));
    scene.add("world", "frames", true, Content::Arrows(arrows));
    scene.add("world", "labels", false, Content::Labels(labels));
    let helical = joints[3].motion;
    scene.scalar("turn/helical_deg", "helical joint turned", helix_angle.to_degrees());
    scene.scalar("rise/helical", "helical joint risen", helical.translation.z);
    scene
}
