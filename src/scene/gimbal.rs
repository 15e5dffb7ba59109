//! The three-gimbal rig, gimbal lock, and the orientation's other pictures.

use super::params::{GimbalDemo, GimbalParams};
use super::shapes::{AXIS_COLORS, aircraft, body_axes};
use super::{
    Arrow, Circle, Color, Content, Label, Line, Point, Polyline, Scene, SceneName, View, add_plus_minus_q,
    add_projected, main_view, s2_globe, s2_view, sphere_wire,
};
use crate::math::euler::{self, Axis, EulerSequence, Frame};
use crate::math::{hopf, quat, s3};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

const DESCRIPTION: &str = "Three nested gimbals realise an Euler-angle sequence: the outer ring turns \
about its fixed axis by the first angle, the middle ring about the outer ring's second axis, the inner \
ring about the middle ring's third axis, and the body rides on the inner ring. When the middle angle \
brings the inner axis into line with the outer one (±90° for Tait–Bryan sequences, 0° or 180° for \
proper Euler ones), two rings turn about the same line: one degree of freedom is lost and only the \
sum or difference of the outer angles is determined. That is gimbal lock — of the angles, not of the \
rotation, which is still perfectly good: the right-hand views show the same orientation as ±q on S³, \
its Hopf fiber, and where the body's z axis points on S².";

/// Outer, middle, inner ring radii.
const RING_RADII: [f64; 3] = [2.0, 1.72, 1.44];
/// Within this distance (degrees) the rig shows the lock warning colours.
pub const LOCK_WARNING_DEG: f64 = 2.0;
/// Within this distance (degrees) the rig starts to blend toward the warning.
pub const LOCK_NEAR_DEG: f64 = 20.0;
const WARNING: Color = Color::rgb(240, 90, 40);
/// The lost axis of the out-of-lock demonstration: a colour of no ring's axis.
const LOST_AXIS: Color = Color::rgb(245, 215, 80);

/// The angles (radians) the rig shows at time t, for the chosen demonstration.
#[must_use]
pub fn angles_at(p: &GimbalParams, seq: EulerSequence, time_secs: f64) -> [f64; 3] {
    let base = p.angles_deg.map(f64::to_radians);
    let u = 0.5 * (1.0 - (TAU * time_secs / p.period_s).cos()); // 0 → 1 → 0
    match p.demo {
        GimbalDemo::None => base,
        GimbalDemo::IntoLock => {
            // swing the middle angle from its value through lock, 25° beyond, and back
            let target = if seq.is_proper() { -25f64.to_radians() } else { (90.0f64 + 25.0).to_radians() };
            [base[0], base[1] + (target - base[1]) * u, base[2]]
        }
        GimbalDemo::Interpolate => {
            let (a, b) = (p.from_deg.map(f64::to_radians), p.to_deg.map(f64::to_radians));
            std::array::from_fn(|k| a[k] + (b[k] - a[k]) * u)
        }
        GimbalDemo::OutOfLock => out_of_lock(p, seq, time_secs).angles,
    }
}

/// Where the out-of-lock demonstration starts each of its steps, as fractions of
/// the period (see [`OutOfLockStep`]); the last one ends at 1.
pub const OUT_OF_LOCK_STEPS: [f64; 6] = [0.0, 0.15, 0.275, 0.40, 0.60, 0.80];

/// How far the outer, then the inner, angle turns and back at lock (radians).
const TRY_TURN: f64 = 30.0 * std::f64::consts::PI / 180.0;
/// How far the middle angle leaves lock on the way out (radians).
const OUT_TURN: f64 = 35.0 * std::f64::consts::PI / 180.0;

/// The steps of [`GimbalDemo::OutOfLock`], in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutOfLockStep {
    /// The middle angle eases from its value into the nearest lock.
    IntoLock,
    /// At lock, the outer angle turns and back: the body turns about the outer axis.
    TurnOuter,
    /// At lock, the inner angle turns and back: the body turns about that same axis.
    TurnInner,
    /// The outer and inner angles a quarter turn against each other: the rings move
    /// and the body holds still.
    QuarterTurn,
    /// The middle angle leaves lock: the body turns about the lost axis.
    OutOfLock,
    /// Every angle eases back to where it started.
    Back,
}

/// One moment of the out-of-lock demonstration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutOfLock {
    /// The rig's angles (radians), in the order of the sequence.
    pub angles: [f64; 3],
    /// The step under way.
    pub step: OutOfLockStep,
    /// The lost axis at lock (world, unit): perpendicular to the three gimbal axes,
    /// which there span only a plane, so no angle rate turns the body about it.
    /// Oriented so that the way out turns the body positively about it.
    pub lost_axis: DVec3,
}

/// The out-of-lock demonstration at `time_secs` ([`GimbalDemo::OutOfLock`]): in the
/// order the rings nest (outer a, middle m, inner c: an extrinsic sequence's angles
/// reversed) from the angles `angles_deg` (a₀, m₀, c₀), over one period
/// ([`OUT_OF_LOCK_STEPS`]):
///
/// 1. m eases from m₀ to the nearest lock m_L (±90° for Tait–Bryan sequences, 0° or
///    180° for proper Euler ones);
/// 2. a turns 30° and back, then c does: both turn the body about the outer axis A;
/// 3. a turns +90° and c turns −s·90°, where s = ±1 says whether the inner axis lies
///    along A or against it: R = R_A(a + s c) R_B(m_L) at lock, so the body holds still;
/// 4. m eases from m_L 35° back towards m₀: the middle axis is now R_A(a₀ + 90°) B =
///    A × R_A(a₀) B, the axis that was lost, and the body turns about it;
/// 5. every angle eases back to (a₀, m₀, c₀).
///
/// Each step eases in and out (3x² − 2x³), so the angles move on without a jump.
///
/// ```
/// use versor::math::euler::{self, EulerSequence};
/// use versor::math::quat;
/// use versor::scene::{gimbal_out_of_lock, params::{GimbalDemo, GimbalParams}};
/// let p = GimbalParams {
///     demo: GimbalDemo::OutOfLock,
///     angles_deg: [30.0, 10.0, 20.0],
///     period_s: 10.0,
///     ..Default::default()
/// };
/// let seq: EulerSequence = "ZYX".parse().unwrap();
/// // at lock (step 2), and after the quarter turn (step 3): the same orientation
/// let (at_lock, turned) = (gimbal_out_of_lock(&p, seq, 1.5), gimbal_out_of_lock(&p, seq, 6.0));
/// assert!((at_lock.angles[1].to_degrees() - 90.0).abs() < 1e-9);
/// assert!((turned.angles[0] - at_lock.angles[0]).to_degrees() > 89.9);
/// let (q0, q1) = (euler::from_euler(seq, at_lock.angles), euler::from_euler(seq, turned.angles));
/// assert!(quat::angle_between(q0, q1) < 1e-9);
/// ```
#[must_use]
pub fn out_of_lock(p: &GimbalParams, seq: EulerSequence, time_secs: f64) -> OutOfLock {
    const QUARTER: f64 = std::f64::consts::FRAC_PI_2;
    let (axes, [a0, m0, c0]) = rig_order(seq, p.angles_deg.map(f64::to_radians));
    // the nearest lock: 90° + k·180° (Tait–Bryan) or k·180° (proper Euler)
    let offset = if seq.is_proper() { 0.0 } else { QUARTER };
    let m_lock = offset + std::f64::consts::PI * ((m0 - offset) / std::f64::consts::PI).round();
    // out of lock back towards the start (either way from a start at lock)
    let out = if m0 > m_lock { OUT_TURN } else { -OUT_TURN };
    let (a_axis, b_axis, c_axis) = (axes[0].unit(), axes[1].unit(), axes[2].unit());
    let at_lock = quat::from_axis_angle(a_axis, a0) * quat::from_axis_angle(b_axis, m_lock);
    let s = if (at_lock * c_axis).dot(a_axis) >= 0.0 { 1.0 } else { -1.0 };
    let lost_axis = a_axis.cross(quat::from_axis_angle(a_axis, a0) * b_axis) * out.signum();

    let u = (time_secs / p.period_s).rem_euclid(1.0);
    let k = OUT_OF_LOCK_STEPS.iter().rposition(|start| u >= *start).unwrap_or(0);
    let end = OUT_OF_LOCK_STEPS.get(k + 1).copied().unwrap_or(1.0);
    let x = ((u - OUT_OF_LOCK_STEPS[k]) / (end - OUT_OF_LOCK_STEPS[k])).clamp(0.0, 1.0);
    let ease = x * x * (3.0 - 2.0 * x);
    // there and back, easing in and out
    let bump = 0.5 * (1.0 - (TAU * x).cos());
    let turned = [a0 + QUARTER, m_lock, c0 - s * QUARTER];
    let (step, rig) = match k {
        0 => (OutOfLockStep::IntoLock, [a0, m0 + (m_lock - m0) * ease, c0]),
        1 => (OutOfLockStep::TurnOuter, [a0 + TRY_TURN * bump, m_lock, c0]),
        2 => (OutOfLockStep::TurnInner, [a0, m_lock, c0 + TRY_TURN * bump]),
        3 => (OutOfLockStep::QuarterTurn, [a0 + QUARTER * ease, m_lock, c0 - s * QUARTER * ease]),
        4 => (OutOfLockStep::OutOfLock, [turned[0], m_lock + out * ease, turned[2]]),
        _ => {
            let from = [turned[0], m_lock + out, turned[2]];
            let to = [a0, m0, c0];
            (OutOfLockStep::Back, std::array::from_fn(|i| from[i] + (to[i] - from[i]) * ease))
        }
    };
    // (the reversal of extrinsic sequences is its own inverse)
    let (_, angles) = rig_order(seq, rig);
    OutOfLock { angles, step, lost_axis }
}

/// The rig in gimbal order (outer first) for any sequence: intrinsic `ABC` is outer
/// A, middle B, inner C with angles (α, β, γ); extrinsic `abc` is the intrinsic
/// `CBA` with the angles reversed.
#[must_use]
pub fn rig_order(seq: EulerSequence, angles: [f64; 3]) -> ([Axis; 3], [f64; 3]) {
    match seq.frame {
        Frame::Intrinsic => (seq.axes, angles),
        Frame::Extrinsic => ([seq.axes[2], seq.axes[1], seq.axes[0]], [angles[2], angles[1], angles[0]]),
    }
}

/// The angle (radians) between the inner ring's pivot axis and the outer ring's
/// axis, folded to [0, π/2]: 0 exactly at gimbal lock. Computed from the geometry,
/// so it holds for any angle values, not only the principal ranges. For a
/// Tait–Bryan sequence it is π/2 − |β| (β the middle angle, within [−π/2, π/2]); for
/// a proper Euler sequence, β folded to [0, π/2] (lock at β = 0 or π).
///
/// ```
/// # use versor::scene::gimbal_lock_distance;
/// use std::f64::consts::FRAC_PI_2;
/// let zyx = "ZYX".parse().unwrap();
/// assert!(gimbal_lock_distance(zyx, [0.3, FRAC_PI_2, -0.2]).abs() < 1e-12);
/// assert!((gimbal_lock_distance(zyx, [0.3, 0.5, -0.2]) - (FRAC_PI_2 - 0.5)).abs() < 1e-12);
/// // extrinsic xyz is intrinsic ZYX with the angles reversed: the same rig
/// assert!(gimbal_lock_distance("xyz".parse().unwrap(), [-0.2, FRAC_PI_2, 0.3]).abs() < 1e-12);
/// let zxz = "ZXZ".parse().unwrap();
/// assert!(gimbal_lock_distance(zxz, [1.0, 0.0, 2.0]).abs() < 1e-12);
/// assert!((gimbal_lock_distance(zxz, [1.0, 2.8, 2.0]) - (std::f64::consts::PI - 2.8)).abs() < 1e-12);
/// ```
#[must_use]
pub fn lock_distance(seq: EulerSequence, angles: [f64; 3]) -> f64 {
    let (axes, ang) = rig_order(seq, angles);
    let r12 = quat::from_axis_angle(axes[0].unit(), ang[0]) * quat::from_axis_angle(axes[1].unit(), ang[1]);
    let inner = r12 * axes[2].unit();
    let outer = axes[0].unit();
    inner.cross(outer).length().atan2(inner.dot(outer).abs())
}

/// The names of a sequence's three angles as the rig and the plots show them:
/// yaw, pitch, roll for `ZYX` (and reversed for `xyz`), else αA, βB, γC.
///
/// ```
/// # use versor::scene::gimbal_angle_names;
/// assert_eq!(gimbal_angle_names("ZYX".parse().unwrap()), ["yaw", "pitch", "roll"]);
/// assert_eq!(gimbal_angle_names("ZXZ".parse().unwrap())[1], "βX");
/// ```
#[must_use]
pub fn angle_names(seq: EulerSequence) -> [String; 3] {
    let s = seq.to_string();
    if s == "ZYX" || s == "xyz" {
        let n = ["yaw", "pitch", "roll"];
        return if s == "ZYX" { n.map(str::to_owned) } else { [n[2], n[1], n[0]].map(str::to_owned) };
    }
    let letters: Vec<char> = s.chars().collect();
    [0, 1, 2].map(|k| format!("{}{}", ["α", "β", "γ"][k], letters[k]))
}

fn blend(a: Color, b: Color, t: f64) -> Color {
    let t = t.clamp(0.0, 1.0);
    let mix = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * t).round() as u8;
    Color([mix(a.0[0], b.0[0]), mix(a.0[1], b.0[1]), mix(a.0[2], b.0[2]), mix(a.0[3], b.0[3])])
}

pub(super) fn build(p: &GimbalParams, time_secs: f64) -> Scene {
    let seq: EulerSequence = p.sequence.parse().expect("validated sequence");
    let mut views = vec![main_view("Gimbal rig", DVec3::new(1.4, -1.9, 1.0), 8.5)];
    if p.linked_views {
        views.push(View {
            name: "s3",
            title: "±q on S³ and its Hopf fiber".to_owned(),
            eye_direction: DVec3::new(1.0, -1.4, 0.9),
            eye_distance: 6.5,
            target: DVec3::ZERO,
            main: false,
            across: super::CONTENT_ACROSS,
        });
        views.push(s2_view());
    }
    let mut scene = Scene::new(SceneName::Gimbal, &format!("Gimbal lock ({seq})"), DESCRIPTION, views);
    scene.animated = p.demo != GimbalDemo::None;
    scene.period_secs = p.period_s;
    let anim = scene.animated;
    let angles = angles_at(p, seq, time_secs);
    let q = euler::from_euler(seq, angles);
    let (axes, ang) = rig_order(seq, angles);
    let r1 = quat::from_axis_angle(axes[0].unit(), ang[0]);
    let r12 = r1 * quat::from_axis_angle(axes[1].unit(), ang[1]);
    let r123 = r12 * quat::from_axis_angle(axes[2].unit(), ang[2]);
    let dist = lock_distance(seq, angles);
    let dist_deg = dist.to_degrees();
    let warn = 1.0 - ((dist_deg - LOCK_WARNING_DEG) / (LOCK_NEAR_DEG - LOCK_WARNING_DEG)).clamp(0.0, 1.0);
    let locked = dist_deg <= LOCK_WARNING_DEG;

    // rings: outer in span{A, B}, middle in span{B, C}, inner holds the body
    let unit = |a: Axis| a.unit();
    let d = [DVec3::X, DVec3::Y, DVec3::Z][3 - axes[1] as usize - axes[2] as usize];
    let normals = [
        r1 * unit(axes[0]).cross(unit(axes[1])),
        r12 * unit(axes[1]).cross(unit(axes[2])),
        r123 * unit(axes[2]).cross(d),
    ];
    let base_colors = [AXIS_COLORS[axes[0] as usize], AXIS_COLORS[axes[1] as usize], AXIS_COLORS[axes[2] as usize]];
    // the outer and inner rings are the two whose axes line up at lock
    let colors = [blend(base_colors[0], WARNING, warn), base_colors[1], blend(base_colors[2], WARNING, warn)];
    let rings = (0..3)
        .map(|k| Circle {
            center: DVec3::ZERO,
            normal: normals[k].normalize(),
            radius: RING_RADII[k],
            color: colors[k],
            tube_radius: 0.055,
        })
        .collect();
    scene.add("world", "rig/rings", anim, Content::Circles(rings));
    // pivot axles: outer axis through the stand, middle and inner pivots
    let pivots = [
        (unit(axes[0]), RING_RADII[0] + 0.45),
        (r1 * unit(axes[1]), RING_RADII[0]),
        (r12 * unit(axes[2]), RING_RADII[1]),
    ];
    let axles = (0..3)
        .map(|k| {
            Polyline::new(
                vec![-pivots[k].0 * pivots[k].1, pivots[k].0 * pivots[k].1],
                colors[k].with_alpha(200),
                if k == 0 { 0.03 } else { 0.022 },
            )
        })
        .collect();
    scene.add("world", "rig/axles", anim, Content::Polylines(axles));
    scene.add("world", "body/mesh", anim, Content::Mesh(aircraft(0.95, Color::rgb(214, 214, 224), r123, DVec3::ZERO)));
    scene.add("world", "body/axes", anim, Content::Arrows(body_axes(q, DVec3::ZERO, 1.15, 0.018)));

    let names = angle_names(seq);
    // the angle of ring k (the rings are in rig order, the angles in the sequence's),
    // and, the same swap, the ring of angle k
    let swap = |k: usize| match seq.frame {
        Frame::Intrinsic => k,
        Frame::Extrinsic => 2 - k,
    };
    let mut labels: Vec<Label> = (0..3)
        .map(|k| {
            // label each ring at its angle, in rig order
            let (name, value) = (&names[swap(k)], angles[swap(k)]);
            let at = pivots[k].0 * (RING_RADII[k] + 0.25) + DVec3::Z * 0.15 * k as f64;
            // beside its axle, not over it: clear of the axle's direction through the
            // label (lifted off the axle itself, the inner ones, so that they part
            // where the axles meet on the screen)
            Label {
                along: Some(Line { point: at, direction: pivots[k].0 }),
                ..Label::new(at, format!("{name} {}°", crate::text::fixed(value.to_degrees(), 1, false)), colors[k])
            }
        })
        .collect();
    if locked {
        labels.push(Label::new(
            DVec3::new(0.0, 0.0, RING_RADII[0] + 0.5),
            if axes[0] == axes[2] {
                // a proper Euler sequence (ZXZ and the like): the two are one axis
                format!("GIMBAL LOCK: the outer and inner axes (both {:?}) are aligned", axes[0])
            } else {
                format!("GIMBAL LOCK: the {:?} and {:?} axes are aligned", axes[0], axes[2])
            },
            WARNING,
        ));
        // (the out-of-lock demonstration says what each of its steps shows instead)
        if p.demo != GimbalDemo::OutOfLock {
            scene.notes.push("gimbal lock: only a combination of the first and third angles is determined".to_owned());
        }
    }
    if p.demo == GimbalDemo::OutOfLock {
        let demo = out_of_lock(p, seq, time_secs);
        let [outer, middle, inner] = [0, 1, 2].map(|k| names[swap(k)].as_str());
        let (note, shown) = match demo.step {
            OutOfLockStep::IntoLock => (format!("{middle} driven into gimbal lock"), false),
            OutOfLockStep::TurnOuter | OutOfLockStep::TurnInner => (
                format!(
                    "at lock {outer} and {inner} turn the body about one and the same axis: \
                     no angle turns it about the lost axis (the arrow)"
                ),
                true,
            ),
            OutOfLockStep::QuarterTurn => (
                format!("{outer} and {inner} a quarter turn against each other: the rings move, the body does not"),
                true,
            ),
            OutOfLockStep::OutOfLock => {
                (format!("now the {middle} ring turns about the lost axis: the body turns out of lock"), true)
            }
            OutOfLockStep::Back => ("back to the start".to_owned(), false),
        };
        scene.notes.push(note);
        // the layer is there at every step (empty where the arrow is not shown), so
        // that a recording clears the arrow rather than keeping its last place
        let reach = RING_RADII[0] + 0.6;
        let arrows = if shown {
            let tip = demo.lost_axis * reach;
            labels.push(Label {
                along: Some(Line { point: tip, direction: demo.lost_axis }),
                ..Label::new(tip * 1.08, "lost axis", LOST_AXIS)
            });
            vec![Arrow { origin: -tip, vector: 2.0 * tip, color: LOST_AXIS, tube_radius: 0.03 }]
        } else {
            Vec::new()
        };
        scene.add("world", "rig/lost_axis", anim, Content::Arrows(arrows));
    }
    scene.add("world", "labels", anim, Content::Labels(labels));

    if p.demo == GimbalDemo::Interpolate {
        add_interpolation(&mut scene, p, seq, time_secs);
    }

    if p.linked_views {
        add_linked_views(&mut scene, q, anim);
    }

    for i in 0..3 {
        // in its ring's colour
        scene.scalar_colored(
            &format!("euler/{}_deg", names[i]),
            &names[i],
            angles[i].to_degrees(),
            base_colors[swap(i)],
        );
    }
    scene.scalar("lock/distance_deg", "from gimbal lock", dist_deg);
    let cond = euler::rates_condition_number(seq, angles);
    scene.scalar("condition/euler_rate_matrix", "condition number of the Euler-rate matrix", cond.min(1e3));
    scene
}

/// Euler-angle interpolation against slerp: the nose paths of both and a ghost body
/// following slerp.
fn add_interpolation(scene: &mut Scene, p: &GimbalParams, seq: EulerSequence, time_secs: f64) {
    let (a, b) = (p.from_deg.map(f64::to_radians), p.to_deg.map(f64::to_radians));
    let (qa, qb) = (euler::from_euler(seq, a), euler::from_euler(seq, b));
    let steps = 120;
    let euler_at = |u: f64| euler::from_euler(seq, std::array::from_fn(|k| a[k] + (b[k] - a[k]) * u));
    let slerp_at = |u: f64| quat::slerp(qa, qb, u);
    let nose = DVec3::X * 1.05;
    let path = |f: &dyn Fn(f64) -> DQuat| (0..=steps).map(|k| f(k as f64 / steps as f64) * nose).collect::<Vec<_>>();
    let euler_color = Color::rgb(240, 150, 40);
    let slerp_color = Color::rgb(40, 190, 210);
    scene.add(
        "world",
        "interpolation/paths",
        false,
        Content::Polylines(vec![
            Polyline::new(path(&euler_at), euler_color, 0.02),
            Polyline::new(path(&slerp_at), slerp_color, 0.02),
        ]),
    );
    // each path named halfway along, a little outside it, where the two part most,
    // and kept off it on that side
    let halfway = |f: &dyn Fn(f64) -> DQuat| {
        let (at, ahead) = (f(0.5) * nose, f(0.51) * nose);
        (at * 1.18, Line { point: at, direction: ahead - at })
    };
    let named = |f: &dyn Fn(f64) -> DQuat, text: &str, color| {
        let (at, line) = halfway(f);
        Label { along: Some(line), ..Label::new(at, text, color) }
    };
    scene.add(
        "world",
        "interpolation/labels",
        false,
        Content::Labels(vec![named(&euler_at, "Euler angles", euler_color), named(&slerp_at, "slerp", slerp_color)]),
    );
    let u = 0.5 * (1.0 - (TAU * time_secs / p.period_s).cos());
    let qs = slerp_at(u);
    scene.add(
        "world",
        "interpolation/slerp_body",
        true,
        Content::Mesh(aircraft(0.95, slerp_color.with_alpha(110), qs, DVec3::ZERO)),
    );
    scene.add(
        "world",
        "interpolation/noses",
        true,
        Content::Points(vec![
            Point { position: euler_at(u) * nose, color: euler_color, radius: 0.06 },
            Point { position: qs * nose, color: slerp_color, radius: 0.06 },
        ]),
    );
    scene.scalar_colored(
        "interpolation/euler_vs_slerp_deg",
        "Euler-angle path from slerp",
        quat::angle_between(euler_at(u), qs).to_degrees(),
        euler_color,
    );
}

/// ±q on S³ (stereographic), the fiber through q, and h(q) on S².
fn add_linked_views(scene: &mut Scene, q: DQuat, anim: bool) {
    let through = hopf::fiber_through(q);
    add_plus_minus_q(scene, q, &through, anim, 0.09, 0.25);
    let fiber = s3::project_circle(&through, s3::DEFAULT_POLE);
    let fiber_color = super::base_point_color(hopf::hopf(q));
    add_projected(scene, "s3", "fiber", anim, &fiber, fiber_color, 0.03);
    sphere_wire(scene, "s3", "unit_sphere", Color::rgb(150, 150, 160).with_alpha(110));
    let dir = hopf::hopf(q);
    scene.add("s2", "pointing", anim, Content::Points(vec![Point { position: dir, color: fiber_color, radius: 0.07 }]));
    scene.add(
        "s2",
        "body_z",
        anim,
        Content::Arrows(vec![Arrow { origin: DVec3::ZERO, vector: dir, color: AXIS_COLORS[2], tube_radius: 0.015 }]),
    );
    s2_globe(scene);
}
