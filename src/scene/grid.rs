//! Coordinate circles of S³ under stereographic projection.

use super::params::{GridParams, unit_quat, unit3};
use super::{Color, Content, Point, Scene, SceneName, VIEW_REACH, main_view, split_projected};
use crate::math::{quat, s3};
use std::f64::consts::PI;

const DESCRIPTION: &str = "Hyperspherical coordinates q = (cos ψ, sin ψ cos θ, sin ψ sin θ cos φ, \
sin ψ sin θ sin φ) on S³. Parallels (red, φ varies), meridians (blue, θ varies) and hypermeridians \
(green, ψ varies) are circles of S³, and stereographic projection keeps them circles and keeps their \
right angles (yellow crossings), because it is conformal. Hypermeridians pass through the pole −1, so \
they become straight lines through the origin.";

/// Red, blue, green, yellow as in the classic picture.
pub const FAMILY_COLORS: [Color; 4] =
    [Color::rgb(214, 64, 60), Color::rgb(58, 108, 226), Color::rgb(54, 170, 88), Color::rgb(240, 196, 40)];

/// The coordinate values: ψ and θ in (0, π), φ in [0, π) (φ and φ + π give the same
/// meridian).
fn values(d: u32) -> (Vec<f64>, Vec<f64>) {
    let open: Vec<f64> = (1..=d).map(|k| f64::from(k) * PI / f64::from(d + 1)).collect();
    let half: Vec<f64> = (0..d).map(|k| f64::from(k) * PI / f64::from(d)).collect();
    (open, half)
}

pub(super) fn build(p: &GridParams, time_secs: f64) -> Scene {
    let mut scene = Scene::new(
        SceneName::S3Grid,
        "Coordinate circles of S³",
        DESCRIPTION,
        vec![main_view("Stereographic projection of S³", glam::DVec3::new(1.2, -1.5, 1.0), 8.0)],
    );
    let animated = p.spin_deg_per_s != 0.0;
    scene.animated = animated;
    let pole = unit_quat(p.pole);
    let l = quat::from_axis_angle(unit3(p.left_axis), (p.left_deg + p.spin_deg_per_s * time_secs).to_radians());
    let r = quat::from_axis_angle(unit3(p.right_axis), p.right_deg.to_radians());
    let (open, half) = values(p.density);
    let tube = p.tube_radius;
    let mut family = |path: &str, enabled: bool, color: Color, circles: Vec<s3::S3Circle>| {
        if !enabled {
            return;
        }
        scene.legend.push((path.to_owned(), color));
        let (c, lines) = split_projected(
            circles.iter().map(|c| (s3::project_circle(&c.rotated(l, r), pole), color, tube)),
            VIEW_REACH,
        );
        scene.add("world", &format!("{path}/circles"), animated, Content::Circles(c));
        if !lines.is_empty() {
            scene.add("world", &format!("{path}/lines"), animated, Content::Polylines(lines));
        }
    };
    let pairs = |a: &[f64], b: &[f64]| a.iter().flat_map(|x| b.iter().map(move |y| (*x, *y))).collect::<Vec<_>>();
    family(
        "parallels",
        p.parallels,
        FAMILY_COLORS[0],
        pairs(&open, &open).into_iter().map(|(psi, th)| s3::S3Circle::parallel(psi, th)).collect(),
    );
    family(
        "meridians",
        p.meridians,
        FAMILY_COLORS[1],
        pairs(&open, &half).into_iter().map(|(psi, ph)| s3::S3Circle::meridian(psi, ph)).collect(),
    );
    family(
        "hypermeridians",
        p.hypermeridians,
        FAMILY_COLORS[2],
        pairs(&open, &half).into_iter().map(|(th, ph)| s3::S3Circle::hypermeridian(th, ph)).collect(),
    );
    if p.crossings {
        let mut points = Vec::new();
        for psi in &open {
            for th in &open {
                for ph in &half {
                    for phi in [*ph, *ph + PI] {
                        let q = s3::rotate4(l, s3::from_hyperspherical(*psi, *th, phi), r);
                        let x = s3::project(q, pole);
                        if x.is_finite() && x.length() < VIEW_REACH {
                            points.push(Point { position: x, color: FAMILY_COLORS[3], radius: tube * 2.2 });
                        }
                    }
                }
            }
        }
        scene.add("world", "crossings", animated, Content::Points(points));
        scene.legend.push(("crossings".to_owned(), FAMILY_COLORS[3]));
    }
    scene
}
