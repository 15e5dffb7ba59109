//! The Hopf fibration scene.

use super::params::{HopfParams, HopfPattern, unit_quat, unit3};
use super::{
    Content, Point, Scene, SceneName, base_point_color, clip_projected, color_from_lon_z, main_view, s2_globe, s2_view,
    split_projected,
};
use crate::math::{hopf, quat, s3};
use glam::{DQuat, DVec3};
use rand::{RngCore, SeedableRng};
use rayon::prelude::*;

const DESCRIPTION: &str = "The Hopf fibration S¹ → S³ → S². Each point p of the sphere on the right is \
the direction the body's z axis points in; every orientation that points it there, h(q) = q k q* = p, \
forms a great circle of S³ (the fiber over p). Stereographic projection from −1 draws these circles in \
space: any two fibers link exactly once, and the fibers over a circle of latitude fill a torus, so \
latitudes give nested tori. The fiber over the north pole passes through the projection pole and is \
the vertical line.";

/// The base points of the pattern (unit vectors, before any spin).
#[must_use]
pub fn base_points(p: &HopfParams) -> Vec<DVec3> {
    match p.pattern {
        HopfPattern::Latitudes => {
            let mut out = Vec::new();
            for (ring, lat) in p.latitudes_deg.iter().enumerate() {
                for k in 0..p.per_ring {
                    // stagger alternate rings so fibers of neighbouring tori interleave
                    let lon = (f64::from(k) + 0.5 * (ring % 2) as f64) * std::f64::consts::TAU / f64::from(p.per_ring);
                    out.push(hopf::from_lat_lon(lat.to_radians(), lon));
                }
            }
            out
        }
        HopfPattern::GreatCircle => {
            // a great circle tilted 35° from the equator
            let tilt = quat::from_axis_angle(DVec3::X, 35f64.to_radians());
            (0..p.count)
                .map(|k| {
                    tilt * hopf::from_lat_lon(0.0, f64::from(k) * std::f64::consts::TAU / f64::from(p.count.max(1)))
                })
                .collect()
        }
        HopfPattern::Random => random_bases(p, false).points,
        HopfPattern::Points => p.points.iter().map(|v| unit3(*v)).collect(),
    }
}

/// The base points of a pattern with their colours: what a frame of the hopf scene
/// needs that does not change with time, the pole or the tube radius, so made once
/// and kept while [`same_base_points`] holds (the colour, from the point's latitude
/// and longitude, cost as much as projecting its fiber).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HopfBases {
    // private, so that the two always have the same length
    points: Vec<DVec3>,
    colors: Vec<super::Color>,
}

impl HopfBases {
    /// The base points of `p` and their colours.
    ///
    /// ```
    /// # use versor::scene::{HopfBases, base_point_color, hopf_base_points, params::HopfParams};
    /// let p = HopfParams::default();
    /// let b = HopfBases::new(&p);
    /// assert_eq!(b.points(), hopf_base_points(&p));
    /// assert_eq!(b.colors()[3], base_point_color(b.points()[3]));
    /// ```
    #[must_use]
    pub fn new(p: &HopfParams) -> Self {
        if p.pattern == HopfPattern::Random {
            return random_bases(p, true);
        }
        let points = base_points(p);
        let colors = points.par_iter().with_min_len(4096).map(|b| base_point_color(*b)).collect();
        Self { points, colors }
    }

    /// The base points ([`base_points`] of the parameters).
    #[must_use]
    pub fn points(&self) -> &[DVec3] {
        &self.points
    }

    /// The [`base_point_color`] of each point, in the same order.
    #[must_use]
    pub fn colors(&self) -> &[super::Color] {
        &self.colors
    }
}

/// Base points per parallel chunk of the random pattern.
const RANDOM_CHUNK: usize = 4096;

/// The random pattern's points, and their colours when `colors` (else none).
/// Uniform on S² (Archimedes: z uniform in [−1, 1), longitude uniform), two words
/// of the generator per point. Chunks are filled in parallel, each with the
/// generator jumped ahead to its first word: the same points for a seed as one
/// pass in order, whatever the threads.
fn random_bases(p: &HopfParams, colors: bool) -> HopfBases {
    let rng = rand_pcg::Pcg64::seed_from_u64(p.seed);
    let n = p.count as usize;
    let draws = |c: usize| {
        let mut rng = rng.clone();
        rng.advance(2 * (c * RANDOM_CHUNK) as u128);
        std::iter::repeat_with(move || random_point(rng.next_u64(), rng.next_u64()))
    };
    let mut out = HopfBases { points: vec![DVec3::ZERO; n], colors: Vec::new() };
    if colors {
        // the colour from the longitude drawn: no atan2 to find it again (the
        // colour base_point_color gives, but for rounding at a channel's step)
        out.colors = vec![super::Color::rgb(0, 0, 0); n];
        let chunks = out.points.par_chunks_mut(RANDOM_CHUNK).zip(out.colors.par_chunks_mut(RANDOM_CHUNK));
        chunks.enumerate().for_each(|(c, (ps, cs))| {
            for ((p, col), (point, lon_turns)) in ps.iter_mut().zip(cs).zip(draws(c)) {
                (*p, *col) = (point, color_from_lon_z(lon_turns, point.z));
            }
        });
    } else {
        out.points.par_chunks_mut(RANDOM_CHUNK).enumerate().for_each(|(c, ps)| {
            ps.iter_mut().zip(draws(c)).for_each(|(p, (point, _))| *p = point);
        });
    }
    out
}

/// The point of S² that two generator words give, and its longitude in turns:
/// `z = 2u − 1`, longitude `2πv`, with `u`, `v` the words' top 53 bits as doubles
/// in [0, 1).
fn random_point(a: u64, b: u64) -> (DVec3, f64) {
    let unit = |w: u64| (w >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    let z = 2.0 * unit(a) - 1.0;
    let v = unit(b);
    let (sin, cos) = (std::f64::consts::TAU * v).sin_cos();
    let r = (1.0 - z * z).max(0.0).sqrt();
    (DVec3::new(r * cos, r * sin, z), v)
}

/// The spin of S³ at time t: base points turn about x (a rotation q ↦ l q of S³).
///
/// ```
/// # use versor::scene::{hopf_spin, params::HopfParams};
/// let p = HopfParams { spin_deg_per_s: 90.0, ..Default::default() };
/// assert!((hopf_spin(&p, 1.0).angle_between(glam::DQuat::IDENTITY) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
#[must_use]
pub fn spin(p: &HopfParams, time_secs: f64) -> DQuat {
    quat::from_axis_angle(DVec3::X, (p.spin_deg_per_s * time_secs).to_radians())
}

/// Whether `a` and `b` give the same [`base_points`] (the pattern and the
/// parameters it reads are equal), so that points made for one serve the other.
#[must_use]
pub fn same_base_points(a: &HopfParams, b: &HopfParams) -> bool {
    a.pattern == b.pattern
        && match a.pattern {
            HopfPattern::Latitudes => a.latitudes_deg == b.latitudes_deg && a.per_ring == b.per_ring,
            HopfPattern::GreatCircle => a.count == b.count,
            HopfPattern::Random => a.count == b.count && a.seed == b.seed,
            HopfPattern::Points => a.points == b.points,
        }
}

/// The layers whose tubes are `tube_radius` thick: (view, path).
const TUBE_LAYERS: [(&str, &str); 2] = [("world", "fibers/circles"), ("world", "fibers/lines")];

/// Sets the tube radius of a built hopf scene's fibers: the scene a build would
/// make with `tube_radius` changed and nothing else, without projecting a fiber
/// again. The pointer's highlight is not touched (remove and add it again); the
/// fibers `hopf.highlight` names are.
pub fn set_tube_radius(scene: &mut Scene, tube_radius: f64) {
    let distance = scene.views[0].eye_distance;
    for layer in &mut scene.layers {
        let at = (layer.view, layer.path.as_str());
        let tube_radius = if TUBE_LAYERS.contains(&at) {
            tube_radius
        } else if PARAMETER_HIGHLIGHT_LAYERS[..2].contains(&at) {
            highlight_tube(tube_radius, distance)
        } else {
            continue;
        };
        match &mut layer.content {
            Content::Circles(cs) => cs.iter_mut().for_each(|c| c.tube_radius = tube_radius),
            Content::Polylines(ls) => ls.iter_mut().for_each(|l| l.tube_radius = tube_radius),
            _ => {}
        }
    }
}

/// How far the main view stands back from `count` random fibers: 16 up to a
/// thousand, and from there as the cube root of the count (34.5 for 10,000, 74 for
/// 100,000), so the fibers in the view's volume stay about as many as a thousand
/// at 16.
///
/// Random fibers run through all of space: from 8 the camera stands among a
/// thousand of them, and from 16 among a hundred thousand, facing a wall of tubes.
///
/// ```
/// # use versor::scene::hopf_random_view_distance;
/// assert_eq!(hopf_random_view_distance(64), 16.0);
/// assert!((hopf_random_view_distance(8000) - 32.0).abs() < 1e-12);
/// ```
#[must_use]
pub fn random_view_distance(count: u32) -> f64 {
    16.0 * (f64::from(count) / 1000.0).max(1.0).cbrt()
}

/// How far the main view stands from what it looks at.
fn view_distance(p: &HopfParams) -> f64 {
    match p.pattern {
        HopfPattern::Latitudes | HopfPattern::Points => 8.0,
        HopfPattern::GreatCircle => 12.5,
        HopfPattern::Random => random_view_distance(p.count),
    }
}

/// The radius of the ball about the origin that the scene's fibers are clipped to
/// where they run off far (through or near the projection pole): one and a half
/// times the camera's distance, and at least [`super::VIEW_REACH`], so that the
/// clipped ends are out of the picture where the camera stands back (or so far
/// behind what it looks at that their tubes are under a pixel; cut farther, the
/// tubes ran on as dotted threads).
///
/// ```
/// # use versor::scene::{SceneDoc, SceneName, hopf_fiber_reach};
/// let doc = SceneDoc::new(SceneName::Hopf);
/// assert_eq!(hopf_fiber_reach(&doc.hopf), 12.0); // the camera at 8
/// ```
#[must_use]
pub fn fiber_reach(p: &HopfParams) -> f64 {
    (1.5 * view_distance(p)).max(super::VIEW_REACH)
}

pub(super) fn build(p: &HopfParams, time_secs: f64) -> Scene {
    build_from_bases(p, time_secs, &HopfBases::new(p))
}

/// [`build`] with the base points given (they are [`HopfBases::new`] of `p`, or of
/// parameters for which [`same_base_points`] holds): an animated frame or a pole
/// or tube edit need not draw them again.
pub(super) fn build_from_bases(p: &HopfParams, time_secs: f64, kept: &HopfBases) -> Scene {
    let bases = &kept.points;
    let distance = view_distance(p);
    let mut scene = Scene::new(
        SceneName::Hopf,
        "The Hopf fibration",
        DESCRIPTION,
        vec![main_view("Fibers in stereographic projection", DVec3::new(1.0, -1.6, 1.1), distance), s2_view()],
    );
    let animated = p.spin_deg_per_s != 0.0;
    scene.animated = animated;
    scene.samples = (p.samples > 0).then_some(p.samples as usize);
    let pole = unit_quat(p.pole);
    let turn = spin(p, time_secs);
    // Each fiber on its own, in parallel for large counts (the order, and so the
    // scene, is the same whatever the threads), straight into the circle list: a
    // fiber that is not a circle on screen (through or near the pole, so rare) is
    // marked with a NaN radius, drawn as its line below, then dropped.
    let tube = p.tube_radius;
    let reach = fiber_reach(p);
    // base points big enough to see when there are few (the Hopf link's two), small
    // enough not to merge when there are thousands
    let radius = match bases.len() {
        0..=16 => 0.06,
        17..=2000 => 0.035,
        _ => 0.012,
    };
    let (mut circles, mut points) = (Vec::new(), Vec::new());
    bases
        .par_iter()
        .zip(&kept.colors)
        .with_min_len(2048)
        .map(|(b, &color)| {
            let base = turn * *b;
            let circle = match clip_projected(&hopf::projected_fiber(base, pole), color, tube, reach) {
                Some(Ok(c)) => c,
                _ => {
                    super::Circle { center: DVec3::ZERO, normal: DVec3::Z, radius: f64::NAN, color, tube_radius: tube }
                }
            };
            (circle, Point { position: base, color, radius })
        })
        .unzip_into_vecs(&mut circles, &mut points);
    let lines: Vec<super::Polyline> = (0..bases.len())
        .filter(|&k| circles[k].radius.is_nan())
        .filter_map(|k| {
            clip_projected(&hopf::projected_fiber(turn * bases[k], pole), circles[k].color, tube, reach)?.err()
        })
        .collect();
    circles.retain(|c| !c.radius.is_nan());
    scene.add("world", "fibers/circles", animated, Content::Circles(circles));
    if !lines.is_empty() {
        scene.add("world", "fibers/lines", animated, Content::Polylines(lines));
    }
    scene.add("s2", "base_points", animated, Content::Points(points));
    s2_globe(&mut scene);
    // any two fibers link once (−1 as versor orients them): counted, exactly, for the
    // first two (none where they are one fiber)
    if let [a, b, ..] = bases[..] {
        let fiber = |base: DVec3| hopf::projected_fiber(turn * base, pole);
        if let Some(lk) = s3::linking_number(&fiber(a), &fiber(b)) {
            scene.scalar("hopf/linking_number", "linking number of the first two fibers", f64::from(lk));
        }
    }
    if !p.highlight.is_empty() {
        let bases: Vec<DVec3> = p.highlight.iter().map(|b| unit3(*b)).collect();
        add_highlights(&mut scene, p, time_secs, &bases, PARAMETER_HIGHLIGHT_LAYERS, animated);
    }
    scene
}

/// A highlighted fiber's tube radius, for fibers of `tube_radius` seen from
/// `distance`: 1.8 times theirs, and at least some 4 pixels across at that distance
/// (where the camera stands back from many fibers, theirs are a pixel or two).
fn highlight_tube(tube_radius: f64, distance: f64) -> f64 {
    (tube_radius * 1.8).max(0.004 * distance)
}

/// The layers of the fibers `hopf.highlight` names: (view, path), as
/// [`HIGHLIGHT_LAYERS`] (kept apart, so that the pointer's comes and goes alone).
const PARAMETER_HIGHLIGHT_LAYERS: [(&str, &str); 3] =
    [("world", "fibers/highlighted"), ("world", "fibers/highlighted_lines"), ("s2", "base_points/highlighted")];

/// The layers [`add_highlight`] adds: (view, path).
const HIGHLIGHT_LAYERS: [(&str, &str); 3] =
    [("world", "fibers/highlight"), ("world", "fibers/highlight_line"), ("s2", "base_points/highlight")];

/// Removes what [`add_highlight`] added, leaving the scene as it was built.
pub fn remove_highlight(scene: &mut Scene) {
    scene.layers.retain(|l| !HIGHLIGHT_LAYERS.contains(&(l.view, l.path.as_str())));
}

/// Adds a highlight of the fiber over `base` (a base point of the pattern, before
/// spin) to a built hopf scene: the fiber drawn thicker and lighter at
/// `fibers/highlight` (its hidden parts faintly through what hides them), its base
/// point larger at `base_points/highlight`.
pub fn add_highlight(scene: &mut Scene, p: &HopfParams, time_secs: f64, base: DVec3) {
    add_highlights(scene, p, time_secs, &[unit3(base.to_array())], HIGHLIGHT_LAYERS, true);
}

/// The fibers over the unit `bases` (before spin) highlighted at `layers`: circles,
/// lines (through the pole) and base points, `animated` or not.
fn add_highlights(
    scene: &mut Scene,
    p: &HopfParams,
    time_secs: f64,
    bases: &[DVec3],
    layers: [(&'static str, &str); 3],
    animated: bool,
) {
    let turn = spin(p, time_secs);
    let pole = unit_quat(p.pole);
    // (the distance `set_tube_radius` reads too)
    let tube = highlight_tube(p.tube_radius, scene.views[0].eye_distance);
    let mut points = Vec::new();
    let items: Vec<_> = bases
        .iter()
        .map(|&base| {
            let b = turn * base;
            let c = base_point_color(base);
            // (its own hue, pale: among thousands of its neighbours' colours, a
            // lighter shade of theirs was lost)
            let mix = |v: u8| (f64::from(v) + (255.0 - f64::from(v)) * 0.55).round() as u8;
            let light = super::Color::rgb(mix(c.0[0]), mix(c.0[1]), mix(c.0[2]));
            points.push(Point { position: b, color: light, radius: 0.08 });
            (hopf::projected_fiber(b, pole), light, tube)
        })
        .collect();
    let (circles, lines) = split_projected(items, fiber_reach(p));
    // (seen whole: where they pass behind other fibers, faintly through them)
    scene.add(layers[0].0, layers[0].1, animated, Content::Circles(circles)).show_hidden = true;
    if !lines.is_empty() {
        scene.add(layers[1].0, layers[1].1, animated, Content::Polylines(lines)).show_hidden = true;
    }
    scene.add(layers[2].0, layers[2].1, animated, Content::Points(points));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_points_filled_in_parallel_chunks_are_the_ones_drawn_in_order() {
        let p = HopfParams {
            pattern: HopfPattern::Random,
            count: 3 * RANDOM_CHUNK as u32 + 17,
            seed: 7,
            ..Default::default()
        };
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let in_order: Vec<DVec3> = (0..p.count).map(|_| random_point(rng.next_u64(), rng.next_u64()).0).collect();
        assert_eq!(base_points(&p), in_order);
        assert!(in_order.iter().all(|b| (b.length() - 1.0).abs() < 1e-12));
    }

    #[test]
    fn kept_colours_are_the_base_points_colours() {
        // the random pattern's colours come from the longitude drawn, not atan2
        let random = HopfParams { pattern: HopfPattern::Random, count: 100_000, seed: 3, ..Default::default() };
        let patterns =
            [random, HopfParams::default(), HopfParams { pattern: HopfPattern::GreatCircle, ..Default::default() }];
        for p in patterns {
            let b = HopfBases::new(&p);
            assert_eq!(b.points, base_points(&p));
            let want: Vec<_> = b.points.iter().map(|x| base_point_color(*x)).collect();
            assert!(b.colors == want, "{:?}", p.pattern);
        }
    }

    #[test]
    fn hsl_agrees_with_pythons_colorsys() {
        use super::super::Color;
        // colorsys.hls_to_rgb(h, l, s), channels as floor(255 v + 0.5)
        let want = [
            (0.0, 1.0, 0.5, [255, 0, 0]),
            (0.05, 0.75, 0.52, [224, 96, 41]),
            (0.2, 0.75, 0.37, [137, 165, 24]),
            (0.37, 0.75, 0.67, [108, 234, 136]),
            (0.5, 0.3, 0.8, [189, 219, 219]),
            (0.61, 0.75, 0.45, [29, 87, 201]),
            (0.75, 1.0, 0.25, [64, 0, 128]),
            (0.9, 0.5, 0.5, [191, 64, 140]),
            (0.999, 0.75, 0.6, [230, 76, 77]),
            (0.125, 0.0, 0.4, [102, 102, 102]),
            (0.3, 1.0, 1.0, [255, 255, 255]),
            (0.7, 1.0, 0.0, [0, 0, 0]),
        ];
        for (h, s, l, rgb) in want {
            assert_eq!(Color::from_hsl(h, s, l), Color::rgb(rgb[0], rgb[1], rgb[2]), "hsl({h}, {s}, {l})");
        }
    }

    #[test]
    fn hsl_hues_wrap_by_whole_turns() {
        use super::super::Color;
        for (h, want) in [(0.0, [255, 0, 0]), (1.0 / 3.0, [0, 255, 0]), (-1.0 / 3.0, [0, 0, 255]), (2.5, [0, 255, 255])]
        {
            for turns in [-3.0, 0.0, 1.0, 7.0] {
                let c = Color::from_hsl(h + turns, 1.0, 0.5);
                assert_eq!(c.0[..3], want, "hue {h} + {turns} turns");
            }
        }
    }
}
