//! Scenes as plain data.
//!
//! A scene is `build(&params, time_secs) -> Scene`: pure and deterministic, with no
//! rendering or recording types. Time is an argument, never read from a clock, so a
//! frame at t = 2.5 s is the same in a window, a PNG and a recording.
//!
//! Circles are the atoms (stereographic projection maps circles of S³ to circles of
//! R³): most geometry is described analytically as [`Circle`]s (centre, normal,
//! radius) and drawn or sampled by the consumer. A circle through the projection pole
//! becomes a line, clipped here to the view volume ([`VIEW_RADIUS`]), so no huge
//! radius ever leaves this layer.

mod double_cover;
pub mod exp_map;
mod gimbal;
mod grid;
mod gyro;
mod hopf;
pub mod params;
pub mod shapes;
mod subgroups;

pub use gimbal::{
    LOCK_WARNING_DEG as GIMBAL_LOCK_WARNING_DEG, OUT_OF_LOCK_STEPS as GIMBAL_OUT_OF_LOCK_STEPS, OutOfLock,
    OutOfLockStep, angle_names as gimbal_angle_names, angles_at as gimbal_angles_at,
    lock_distance as gimbal_lock_distance, out_of_lock as gimbal_out_of_lock,
};
pub use hopf::{
    HopfBases, add_highlight as add_hopf_highlight, base_points as hopf_base_points, fiber_reach as hopf_fiber_reach,
    random_view_distance as hopf_random_view_distance, remove_highlight as remove_hopf_highlight,
    same_base_points as hopf_same_base_points, set_tube_radius as set_hopf_tube_radius, spin as hopf_spin,
};
pub use params::{SceneDoc, SceneName};

use crate::math::s3::{ProjectedCircle, S3Circle};
use glam::{DQuat, DVec3};

/// Half-size of the region a 3D view shows: lines and huge circles are clipped to
/// a ball of this radius about the origin.
pub const VIEW_RADIUS: f64 = 6.0;

/// A circle with more radius than this is drawn as its arc inside the view ball.
pub const MAX_CIRCLE_RADIUS: f64 = 40.0;

/// The radius of the ball that lines and huge circles are clipped to, for a view that
/// stands within [`VIEW_RADIUS`] or so of the origin (every scene's but that of many
/// random fibers, which passes its own to [`clip_projected`]).
pub const VIEW_REACH: f64 = VIEW_RADIUS * 1.5;

/// An sRGB colour with alpha, 0–255 per channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Color(pub [u8; 4]);

impl Color {
    /// An opaque colour.
    #[must_use]
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self([r, g, b, 255])
    }

    /// From HSL (hue in turns, saturation and lightness in [0, 1]).
    ///
    /// ```
    /// # use versor::scene::Color;
    /// assert_eq!(Color::from_hsl(0.0, 1.0, 0.5), Color::rgb(255, 0, 0));
    /// ```
    #[must_use]
    pub fn from_hsl(h: f64, s: f64, l: f64) -> Self {
        // CSS Color 4's form, channel n ∈ {0, 8, 4}: l − a·clamp(min(k − 3, 9 − k), −1, 1)
        // with k = (n + 12h) mod 12 and a = s·min(l, 1 − l). Branch-free, and no call
        // into libm (x86-64's baseline has no rounding instruction, so f64::floor is
        // one): this runs once per fiber, with hues in random order.
        let floor = |x: f64| {
            if x.abs() < 4.0e15 {
                // truncation is exact below 2⁵³; one down for negative non-integers
                let t = x as i64 as f64;
                t - f64::from(u8::from(t > x))
            } else {
                x.floor()
            }
        };
        let h12 = (h - floor(h)) * 12.0;
        let a = s * l.min(1.0 - l);
        let channel = |n: f64| {
            let k = n + h12;
            let k = k - 12.0 * f64::from(u8::from(k >= 12.0));
            let v = l - a * (k - 3.0).min(9.0 - k).clamp(-1.0, 1.0);
            (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
        };
        Self::rgb(channel(0.0), channel(8.0), channel(4.0))
    }

    /// The same colour with another alpha.
    #[must_use]
    pub const fn with_alpha(self, a: u8) -> Self {
        Self([self.0[0], self.0[1], self.0[2], a])
    }
}

/// A circle drawn as a tube: centre, unit normal, radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: DVec3,
    /// Unit normal of the circle's plane.
    pub normal: DVec3,
    /// Radius.
    pub radius: f64,
    /// Colour.
    pub color: Color,
    /// Radius of the tube drawn around it.
    pub tube_radius: f64,
}

impl Circle {
    /// The point at angle `t` (radians), measured from a fixed in-plane direction u:
    /// `centre + r (u cos t + (n × u) sin t)`, so that t increases anticlockwise
    /// seen from the side the normal n points to.
    ///
    /// ```
    /// # use versor::scene::{Circle, Color};
    /// use glam::DVec3;
    /// let c = Circle { center: DVec3::new(1.0, 2.0, 3.0), normal: DVec3::Z, radius: 2.0, color: Color::rgb(0, 0, 0), tube_radius: 0.1 };
    /// for t in [0.0, 1.0, 4.0] {
    ///     let p = c.point(t) - c.center;
    ///     assert!((p.length() - 2.0).abs() < 1e-12 && p.z.abs() < 1e-12);
    ///     // a quarter turn on is the point turned a quarter turn about n
    ///     let q = c.point(t + std::f64::consts::FRAC_PI_2) - c.center;
    ///     assert!((DVec3::Z.cross(p) - q).length() < 1e-12);
    /// }
    /// ```
    #[must_use]
    pub fn point(&self, t: f64) -> DVec3 {
        let (u, v) = self.basis();
        self.center + u * t.cos() + v * t.sin()
    }

    /// The in-plane directions `point` and `sample` measure angles from, scaled by
    /// the radius.
    pub(crate) fn basis(&self) -> (DVec3, DVec3) {
        let u = self.normal.any_orthonormal_vector() * self.radius;
        (u, self.normal.cross(u))
    }

    /// How many points a closed line strip needs so that its chord error (sagitta)
    /// stays below a tenth of the tube radius: `r (1 − cos(π/n)) ≤ tube/10`, within
    /// 24 to 2048.
    ///
    /// ```
    /// # use versor::scene::{Circle, Color};
    /// use glam::DVec3;
    /// let c = Circle { center: DVec3::ZERO, normal: DVec3::Z, radius: 1.0, color: Color::rgb(0, 0, 0), tube_radius: 0.01 };
    /// let n = c.adaptive_samples();
    /// let sagitta = |n: usize| 1.0 - (std::f64::consts::PI / n as f64).cos();
    /// assert!(sagitta(n) <= 0.001 && sagitta(n - 1) > 0.001, "{n}");
    /// let tiny = Circle { radius: 1e-3, ..c };
    /// assert_eq!(tiny.adaptive_samples(), 24);
    /// ```
    #[must_use]
    pub fn adaptive_samples(&self) -> usize {
        let tol = (self.tube_radius * 0.1).max(1e-6);
        let n = std::f64::consts::PI / (1.0 - tol / self.radius).clamp(-1.0, 1.0).acos().max(1e-9);
        (n.ceil() as usize).clamp(24, 2048)
    }

    /// `n` points around the circle, the first repeated at the end (a closed strip).
    #[must_use]
    pub fn sample(&self, n: usize) -> Vec<DVec3> {
        self.points(n).collect()
    }

    /// [`Circle::sample`] as an iterator, for a caller that keeps only some of the
    /// points or only what it makes of them: `n` (at least 3) points evenly round
    /// the circle from angle 0, then the first again.
    ///
    /// ```
    /// # use versor::scene::{Circle, Color};
    /// # use glam::DVec3;
    /// let c = Circle { center: DVec3::ZERO, normal: DVec3::Z, radius: 2.0, color: Color::rgb(0, 0, 0), tube_radius: 0.1 };
    /// let pts: Vec<DVec3> = c.points(4).collect();
    /// assert_eq!(pts.len(), 5);
    /// assert!(pts.iter().all(|p| (p.length() - 2.0).abs() < 1e-12 && p.z == 0.0));
    /// assert_eq!(pts[0], pts[4]);
    /// // a quarter turn a step
    /// assert!(pts[0].dot(pts[1]).abs() < 1e-12);
    /// ```
    pub fn points(&self, n: usize) -> impl ExactSizeIterator<Item = DVec3> + '_ {
        let n = n.max(3);
        let (u, v) = self.basis();
        // one sin_cos for the step, then exact rotations by it (error ~1e-15 over
        // a few thousand steps, far below any tube radius)
        let (s, c) = (std::f64::consts::TAU / n as f64).sin_cos();
        let mut at = (1.0f64, 0.0f64);
        (0..n + 1).map(move |k| {
            if k == n {
                // the first again, exactly
                return self.center + u;
            }
            let (x, y) = at;
            at = (x * c - y * s, x * s + y * c);
            self.center + u * x + v * y
        })
    }
}

/// An open or closed polyline drawn as a tube.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// The points in order.
    pub points: Vec<DVec3>,
    /// Colour.
    pub color: Color,
    /// Tube radius.
    pub tube_radius: f64,
    /// Where it fades out with distance from the origin: a line or huge circle cut
    /// at a view's reach ([`clip_projected`]), which goes on to infinity, so that
    /// its end does not read as an end. `None`: drawn whole.
    pub fade: Option<Fade>,
}

impl Polyline {
    /// A polyline through `points` in `color`, drawn whole as a tube of `tube_radius`
    /// (scene units): one that does not fade.
    ///
    /// ```
    /// # use versor::scene::{Color, Polyline};
    /// # use glam::DVec3;
    /// let axle = Polyline::new(vec![-DVec3::Z, DVec3::Z], Color::rgb(200, 200, 200), 0.02);
    /// assert!(axle.fade.is_none() && axle.seen() == axle.points);
    /// ```
    #[must_use]
    pub fn new(points: Vec<DVec3>, color: Color, tube_radius: f64) -> Self {
        Self { points, color, tube_radius, fade: None }
    }

    /// The part of it that shows at least half of each pixel (all of it where it does
    /// not fade): its points out to the radius at which its [`Fade`] covers half, each
    /// piece that crosses that sphere cut where it does. What a pointer can pick and a
    /// label keeps off; the rest of a fading line is too faint to be one's aim.
    ///
    /// ```
    /// # use versor::scene::{Color, Fade, Polyline};
    /// # use glam::DVec3;
    /// let line = Polyline {
    ///     points: vec![DVec3::new(-9.0, 1.0, 0.0), DVec3::new(9.0, 1.0, 0.0)],
    ///     color: Color::rgb(0, 0, 0),
    ///     tube_radius: 0.02,
    ///     fade: Some(Fade { from_radius: 5.0, to_radius: 9.0 }),
    /// };
    /// // half covered at |p| = 7: x = ±√48
    /// let seen = line.seen();
    /// assert_eq!(seen.len(), 2);
    /// assert!((seen[0].length() - 7.0).abs() < 1e-12 && (seen[1].x - 48f64.sqrt()).abs() < 1e-12);
    /// assert_eq!(Polyline { fade: None, ..line.clone() }.seen(), line.points);
    /// ```
    #[must_use]
    pub fn seen(&self) -> Vec<DVec3> {
        let Some(f) = self.fade else { return self.points.clone() };
        let r = if f.to_radius > f.from_radius { 0.5 * (f.from_radius + f.to_radius) } else { f.from_radius };
        let inside = |p: DVec3| p.length_squared() <= r * r;
        let mut out: Vec<DVec3> = Vec::new();
        let push = |p: DVec3, out: &mut Vec<DVec3>| {
            if out.last() != Some(&p) {
                out.push(p);
            }
        };
        for w in self.points.windows(2) {
            let (a, d) = (w[0], w[1] - w[0]);
            // |a + t d|² = r²: t² d·d + 2t a·d + a·a − r² = 0
            let (qa, qb, qc) = (d.length_squared(), a.dot(d), a.length_squared() - r * r);
            let disc = qb * qb - qa * qc;
            if qa == 0.0 || disc < 0.0 {
                if inside(a) {
                    push(a, &mut out);
                }
                continue;
            }
            let root = disc.sqrt();
            let (t0, t1) = (((-qb - root) / qa).max(0.0), ((-qb + root) / qa).min(1.0));
            if t0 <= t1 {
                push(a + d * t0, &mut out);
                push(a + d * t1, &mut out);
            }
        }
        if self.points.len() == 1 && inside(self.points[0]) {
            out.push(self.points[0]);
        }
        out
    }
}

/// How a [`Polyline`] fades with distance from the origin: seen whole out to
/// `from_radius`, not at all from `to_radius` on, and between them covering a share
/// `1 − smoothstep(from_radius, to_radius, |p|)` of each pixel at `p` (smoothstep
/// being `3t² − 2t³` of `t = (|p| − from) / (to − from)` clamped to [0, 1]).
/// Lengths in scene units; a fade with `to_radius <= from_radius` cuts at
/// `from_radius`.
///
/// ```
/// # use versor::scene::Fade;
/// let f = Fade { from_radius: 5.0, to_radius: 9.0 };
/// assert_eq!(f.coverage_at(4.0), 1.0);
/// assert_eq!(f.coverage_at(7.0), 0.5);
/// assert_eq!(f.coverage_at(9.5), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fade {
    /// Distance from the origin out to which it is drawn whole.
    pub from_radius: f64,
    /// Distance from the origin from which nothing of it is drawn.
    pub to_radius: f64,
}

impl Fade {
    /// The share of a pixel it covers at distance `r` from the origin (see [`Fade`]).
    #[must_use]
    pub fn coverage_at(&self, r: f64) -> f64 {
        if self.to_radius <= self.from_radius {
            return if r < self.from_radius { 1.0 } else { 0.0 };
        }
        let t = ((r - self.from_radius) / (self.to_radius - self.from_radius)).clamp(0.0, 1.0);
        1.0 - t * t * (3.0 - 2.0 * t)
    }
}

/// The share of a view's reach out to which a line cut there is seen whole; it fades
/// from there to nothing at the reach ([`Fade`]).
pub const FADE_FROM_REACH: f64 = 0.6;

/// A point drawn as a sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Position.
    pub position: DVec3,
    /// Colour.
    pub color: Color,
    /// Sphere radius.
    pub radius: f64,
}

/// An arrow from `origin` along `vector`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrow {
    /// Tail.
    pub origin: DVec3,
    /// Direction and length.
    pub vector: DVec3,
    /// Colour.
    pub color: Color,
    /// Shaft radius.
    pub tube_radius: f64,
}

/// A triangle mesh with per-vertex normals, placed by `world_from_body`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Vertex positions in the body frame.
    pub positions: Vec<DVec3>,
    /// Unit vertex normals in the body frame.
    pub normals: Vec<DVec3>,
    /// Triangles (counter-clockwise seen from outside).
    pub triangles: Vec<[u32; 3]>,
    /// Colour.
    pub color: Color,
    /// Rotation of the body.
    pub world_from_body_rotation: DQuat,
    /// Translation of the body.
    pub world_from_body_translation: DVec3,
}

impl Mesh {
    /// Vertex positions in the world frame.
    #[must_use]
    pub fn world_positions(&self) -> Vec<DVec3> {
        self.positions.iter().map(|p| self.world_from_body_rotation * *p + self.world_from_body_translation).collect()
    }

    /// Vertex normals in the world frame.
    #[must_use]
    pub fn world_normals(&self) -> Vec<DVec3> {
        self.normals.iter().map(|n| self.world_from_body_rotation * *n).collect()
    }
}

/// A text label anchored at a point.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// Anchor.
    pub position: DVec3,
    /// Text.
    pub text: String,
    /// Colour.
    pub color: Color,
    /// A line the label names and should not cover, such as a gimbal's axle or a
    /// path's tangent where the label names the path: the picture keeps the label
    /// clear of it as it runs on the screen, on the side its anchor is on (right of a
    /// line running up the screen, above one running across, when the anchor is on
    /// it). `None`: the label is centred on its anchor.
    pub along: Option<Line>,
    /// The radius of a point the label names, centred at `position` (scene units):
    /// the picture sets the label just outside it, in whichever of eight places
    /// round it is clear of the labels before it and has the least of the view's
    /// lines under it, above it first. `None` (with no `along`): the label is
    /// centred on its anchor.
    pub point_radius: Option<f64>,
}

/// A straight line in the world frame: through `point`, along `direction` (any
/// length, not zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// A point on it.
    pub point: DVec3,
    /// Its direction.
    pub direction: DVec3,
}

impl Label {
    /// A label centred on `position` (no line to stand beside).
    ///
    /// ```
    /// # use versor::scene::{Color, Label};
    /// let l = Label::new(glam::DVec3::Z, "q", Color::rgb(60, 200, 90));
    /// assert_eq!((l.text.as_str(), l.along), ("q", None));
    /// ```
    #[must_use]
    pub fn new(position: DVec3, text: impl Into<String>, color: Color) -> Self {
        Self { position, text: text.into(), color, along: None, point_radius: None }
    }

    /// A label that names the point of `radius` at `position`: it stands beside the
    /// point, not on it (see [`Label::point_radius`]).
    ///
    /// ```
    /// # use versor::scene::{Color, Label};
    /// let l = Label::for_point(glam::DVec3::Z, 0.1, "q", Color::rgb(60, 200, 90));
    /// assert_eq!((l.position, l.point_radius, l.along), (glam::DVec3::Z, Some(0.1), None));
    /// ```
    #[must_use]
    pub fn for_point(position: DVec3, radius: f64, text: impl Into<String>, color: Color) -> Self {
        Self { point_radius: Some(radius), ..Self::new(position, text, color) }
    }
}

/// What a layer holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Content {
    /// Circles (exact).
    Circles(Vec<Circle>),
    /// Polylines (including clipped lines).
    Polylines(Vec<Polyline>),
    /// Points.
    Points(Vec<Point>),
    /// Arrows.
    Arrows(Vec<Arrow>),
    /// One mesh.
    Mesh(Mesh),
    /// Labels.
    Labels(Vec<Label>),
}

/// A named group of primitives in one view.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    /// Path within the view, `/`-separated (e.g. `fibers`, `rig/outer`).
    pub path: String,
    /// The name of the [`View`] it belongs to.
    pub view: &'static str,
    /// Whether it changes with time (static layers are logged once).
    pub animated: bool,
    /// The primitives.
    pub content: Content,
    /// Whether its parts hidden behind others show faintly through them (a
    /// highlighted fiber among thousands, seen whole). Circles and polylines only.
    pub show_hidden: bool,
}

/// A 3D view of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// Short name, used in entity paths: `world`, `s2`, `s3`.
    pub name: &'static str,
    /// Title shown to the viewer.
    pub title: String,
    /// Where the camera looks from (direction from the target, any length).
    pub eye_direction: DVec3,
    /// Distance of the camera from the target.
    pub eye_distance: f64,
    /// The point the camera looks at: the middle of what the view shows (the
    /// origin, but for a scene drawn off it).
    pub target: DVec3,
    /// Whether the view is the main picture (the others are insets).
    pub main: bool,
    /// How wide what the view shows is at most, in view heights, seen from its own
    /// camera (which a scene sets for a landscape picture): where the room a picture
    /// leaves its main view is narrower than that, the renderer draws it smaller, so
    /// that nothing is cut off at the sides. [`CONTENT_ACROSS`] for most views.
    pub across: f64,
}

/// The vertical field of view, in degrees, that every view is drawn with (the
/// renderer's cameras take it; a scene places what must stay in sight by it).
pub const VIEW_FOV_Y_DEG: f64 = 35.0;

/// How wide most scenes' main views are at most, in view heights ([`View::across`]):
/// the gimbal rig 0.7 of its height, the nested tori 1.07.
pub const CONTENT_ACROSS: f64 = 1.1;

/// A named number at this time, plotted over time.
#[derive(Debug, Clone, PartialEq)]
pub struct Scalar {
    /// Plot name, `/`-separated, its unit last (e.g. `euler/pitch_deg`).
    pub name: String,
    /// What a reader calls it, without its unit (e.g. "pitch"): the window's
    /// Values panel.
    pub label: String,
    /// Value.
    pub value: f64,
    /// Where a reader meets it among the scene's values: the order the scene states
    /// them in, 0 first (the list itself is sorted by name, as a recording's plots are).
    pub rank: usize,
    /// The colour of what it measures in the picture, for its line in a plot (a rig
    /// angle takes its ring's); `None`: the plot's own.
    pub color: Option<Color>,
}

impl Scalar {
    /// The unit its value is written with: "°" for a name ending `_deg`, else none.
    ///
    /// ```
    /// # use versor::scene::Scalar;
    /// let s = Scalar { name: "lock/distance_deg".into(), label: "from gimbal lock".into(), value: 3.0, rank: 0, color: None };
    /// assert_eq!(s.unit(), "°");
    /// ```
    #[must_use]
    pub fn unit(&self) -> &'static str {
        if self.name.ends_with("_deg") { "°" } else { "" }
    }

    /// The value as a reader sees it: with its sign, three decimals and its unit (a
    /// value that rounds to zero as +0.000, whatever the sign of its rounding error),
    /// or as a whole number for a count (a name ending `_number`).
    ///
    /// ```
    /// # use versor::scene::Scalar;
    /// let s = Scalar { name: "lock/distance_deg".into(), label: "from gimbal lock".into(), value: 3.0, rank: 0, color: None };
    /// assert_eq!(s.shown(), "+3.000°");
    /// let z = Scalar { value: -1e-15, ..s };
    /// assert_eq!(z.shown(), "+0.000°");
    /// let n = Scalar { name: "hopf/linking_number".into(), label: "linking number".into(), value: -1.0, rank: 0, color: None };
    /// assert_eq!(n.shown(), "-1");
    /// ```
    #[must_use]
    pub fn shown(&self) -> String {
        if self.name.ends_with("_number") {
            format!("{:+}", self.value.round() as i64)
        } else {
            format!("{}{}", crate::text::fixed(self.value, 3, true), self.unit())
        }
    }
}

/// One frame of a scene: everything it shows at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The scene's name.
    pub name: SceneName,
    /// Title.
    pub title: String,
    /// A paragraph about what it shows.
    pub description: String,
    /// Its views, the main one first.
    pub views: Vec<View>,
    /// Layers sorted by (view, path).
    pub layers: Vec<Layer>,
    /// Plotted values, sorted by name.
    pub scalars: Vec<Scalar>,
    /// Whether anything changes with time.
    pub animated: bool,
    /// A natural length for an animation of it (seconds).
    pub period_secs: f64,
    /// What the picture is at this moment, a line each (the belt trick's turn and q,
    /// what gimbal lock leaves undetermined): drawn along the bottom of the main view.
    pub notes: Vec<String>,
    /// Points per circle in exports; `None` = adaptive ([`Circle::adaptive_samples`]).
    pub samples: Option<usize>,
    /// A key to the main view's colours, in order: what each colour stands for,
    /// drawn in the view's top-left corner (empty where labels say it).
    pub legend: Vec<(String, Color)>,
}

impl Scene {
    fn new(name: SceneName, title: &str, description: &str, views: Vec<View>) -> Self {
        Self {
            name,
            title: title.to_owned(),
            description: description.to_owned(),
            views,
            layers: Vec::new(),
            scalars: Vec::new(),
            animated: false,
            period_secs: 8.0,
            notes: Vec::new(),
            samples: None,
            legend: Vec::new(),
        }
    }

    fn add(&mut self, view: &'static str, path: &str, animated: bool, content: Content) -> &mut Layer {
        self.layers.push(Layer { path: path.to_owned(), view, animated, content, show_hidden: false });
        self.layers.last_mut().expect("just pushed")
    }

    fn scalar(&mut self, name: &str, label: &str, value: f64) {
        let rank = self.scalars.len();
        self.scalars.push(Scalar { name: name.to_owned(), label: label.to_owned(), value, rank, color: None });
    }

    /// [`Scene::scalar`], plotted in `color`.
    fn scalar_colored(&mut self, name: &str, label: &str, value: f64, color: Color) {
        self.scalar(name, label, value);
        if let Some(s) = self.scalars.last_mut() {
            s.color = Some(color);
        }
    }

    fn finish(mut self) -> Self {
        let order = |v: &str| self.views.iter().position(|x| x.name == v).unwrap_or(usize::MAX);
        let mut layers = std::mem::take(&mut self.layers);
        layers.sort_by(|a, b| (order(a.view), &a.path).cmp(&(order(b.view), &b.path)));
        self.layers = layers;
        self.scalars.sort_by(|a, b| a.name.cmp(&b.name));
        self.animated |= self.layers.iter().any(|l| l.animated);
        self
    }

    /// The scene's values in the order it states them ([`Scalar::rank`]; the list
    /// itself is sorted by name), as a reader meets them.
    ///
    /// ```
    /// # use versor::scene::{build, SceneDoc};
    /// let s = build(&SceneDoc::load("belt-trick").unwrap(), 1.0);
    /// assert_eq!(s.stated_scalars()[0].label, "turned");
    /// ```
    #[must_use]
    pub fn stated_scalars(&self) -> Vec<&Scalar> {
        let mut values: Vec<&Scalar> = self.scalars.iter().collect();
        values.sort_by_key(|v| v.rank);
        values
    }

    /// The layer at `view/path`, if any.
    #[must_use]
    pub fn layer(&self, view: &str, path: &str) -> Option<&Layer> {
        self.layers.iter().find(|l| l.view == view && l.path == path)
    }

    /// Number of circles in all layers.
    #[must_use]
    pub fn circle_count(&self) -> usize {
        self.layers.iter().map(|l| if let Content::Circles(c) = &l.content { c.len() } else { 0 }).sum()
    }
}

/// Builds the frame of `doc`'s scene at `time_secs`. Pure and deterministic;
/// `doc` must have passed [`SceneDoc::validate`].
#[must_use]
pub fn build(doc: &SceneDoc, time_secs: f64) -> Scene {
    build_reusing(doc, time_secs, None)
}

/// Builds the frames of one document in turn, keeping what does not change from
/// frame to frame (a hopf scene's base points and their colours): for an animation,
/// a recording or a window. Each frame is the one [`build`] gives.
///
/// ```
/// # use versor::scene::{build, Frames, SceneDoc};
/// let mut doc = SceneDoc::load("hopf").unwrap();
/// doc.set("hopf.spin_deg_per_s=30").unwrap();
/// let frames = Frames::new(&doc);
/// assert_eq!(frames.at(0.5), build(&doc, 0.5));
/// ```
#[derive(Debug)]
pub struct Frames<'a> {
    doc: &'a SceneDoc,
    bases: Option<HopfBases>,
    resume: std::sync::Mutex<Resume>,
}

/// What an animation keeps from one frame to the next so that the next builds
/// quicker: a gyro scene's run, integrated so far (from the start for each frame,
/// 1,000 s at 1 kHz recorded at 30 fps was 30,000 runs of up to a million samples).
#[derive(Debug, Default)]
pub struct Resume {
    gyro: Option<(params::GyroParams, gyro::GyroRun)>,
}

impl Resume {
    /// [`build_reusing`], a gyro scene continuing the run kept from the last frame
    /// of the same parameters (or starting one): the same scene, built in the time of
    /// the samples since.
    ///
    /// ```
    /// # use versor::scene::{build, Resume, SceneDoc};
    /// let doc = SceneDoc::load("gyro-drift").unwrap();
    /// let mut resume = Resume::default();
    /// for t in [1.0, 2.5, 9.0] {
    ///     assert_eq!(resume.build(&doc, t, None), build(&doc, t));
    /// }
    /// ```
    #[must_use]
    pub fn build(&mut self, doc: &SceneDoc, time_secs: f64, hopf_bases: Option<&HopfBases>) -> Scene {
        if doc.scene != SceneName::Gyro {
            return build_reusing(doc, time_secs, hopf_bases);
        }
        let p = &doc.gyro;
        let run = match &mut self.gyro {
            Some((kept, run)) if kept == p => run,
            slot => &mut slot.insert((p.clone(), gyro::GyroRun::new(p))).1,
        };
        run.advance_to(p, time_secs);
        finish_doc(doc, gyro::build_from_run(p, time_secs, run))
    }
}

impl<'a> Frames<'a> {
    /// The frames of `doc`, which must have passed [`SceneDoc::validate`].
    #[must_use]
    pub fn new(doc: &'a SceneDoc) -> Self {
        Self {
            doc,
            bases: (doc.scene == SceneName::Hopf).then(|| HopfBases::new(&doc.hopf)),
            resume: std::sync::Mutex::new(Resume::default()),
        }
    }

    /// The frame at `time_secs` (the same as [`build`]; frames asked for in order of
    /// time build quicker).
    #[must_use]
    pub fn at(&self, time_secs: f64) -> Scene {
        let mut resume = self.resume.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        resume.build(self.doc, time_secs, self.bases.as_ref())
    }
}

/// [`build`], for a hopf scene with its base points given (the [`HopfBases`] of
/// `doc.hopf`, kept from an earlier build for which [`hopf_same_base_points`]
/// holds); other scenes ignore them.
///
/// ```
/// # use versor::scene::{build, build_reusing, HopfBases, SceneDoc};
/// let mut doc = SceneDoc::load("hopf").unwrap();
/// let bases = HopfBases::new(&doc.hopf);
/// doc.set("hopf.spin_deg_per_s=30").unwrap();
/// assert_eq!(build_reusing(&doc, 1.5, Some(&bases)), build(&doc, 1.5));
/// ```
#[must_use]
pub fn build_reusing(doc: &SceneDoc, time_secs: f64, hopf_bases: Option<&HopfBases>) -> Scene {
    let scene = match (doc.scene, hopf_bases) {
        (SceneName::Hopf, Some(bases)) => hopf::build_from_bases(&doc.hopf, time_secs, bases),
        (SceneName::Hopf, None) => hopf::build(&doc.hopf, time_secs),
        (SceneName::S3Grid, _) => grid::build(&doc.s3_grid, time_secs),
        (SceneName::Gimbal, _) => gimbal::build(&doc.gimbal, time_secs),
        (SceneName::DoubleCover, _) => double_cover::build(&doc.double_cover, time_secs),
        (SceneName::ExpMap, _) => exp_map::build(&doc.exp_map, time_secs),
        (SceneName::Subgroups, _) => subgroups::build(&doc.subgroups, time_secs),
        (SceneName::Gyro, _) => gyro::build(&doc.gyro, time_secs),
    };
    finish_doc(doc, scene)
}

/// A built scene finished ([`Scene::finish`]) with what the document sets on it: its
/// title, description and camera.
fn finish_doc(doc: &SceneDoc, scene: Scene) -> Scene {
    let mut scene = scene.finish();
    if let Some(t) = &doc.title {
        scene.title.clone_from(t);
    }
    if let Some(d) = &doc.description {
        scene.description.clone_from(d);
    }
    if let (Some(c), Some(main)) = (&doc.camera, scene.views.first_mut()) {
        (main.eye_direction, main.eye_distance) = c.placed(main.eye_direction, main.eye_distance);
        if let Some(t) = c.target {
            main.target = DVec3::from_array(t);
        }
    }
    scene
}

/// Turns a projected circle into drawable geometry: a [`Circle`] when its radius is
/// moderate, otherwise (a line, or a huge circle) the part of it inside the ball of
/// radius `reach` about the origin ([`VIEW_REACH`] for most views) as a
/// [`Polyline`], an arc's points close enough that its chords stray from it by at
/// most half the tube's radius, fading out from [`FADE_FROM_REACH`] of `reach` to
/// nothing at `reach` (it goes on to infinity; cut sharp, its end read as an end).
/// Returns `None` when nothing of it is in that ball.
///
/// ```
/// # use versor::scene::{clip_projected, Color};
/// use versor::math::s3::{Circle3, ProjectedCircle};
/// use glam::DVec3;
/// let grey = Color::rgb(128, 128, 128);
/// let ring = ProjectedCircle::Circle(Circle3 { center: DVec3::X, normal: DVec3::Z, radius: 2.0 });
/// assert!(matches!(clip_projected(&ring, grey, 0.02, 9.0), Some(Ok(c)) if c.radius == 2.0));
/// // a line through the pole's image: its chord of the ball, never a radius of 1e12
/// let line = ProjectedCircle::Line { point: DVec3::new(0.0, 1.0, 0.0), direction: DVec3::X };
/// let Some(Err(chord)) = clip_projected(&line, grey, 0.02, 9.0) else { panic!("a line is clipped") };
/// assert!(chord.points.iter().all(|p| p.length() <= 9.0 * 1.05 && (p.y - 1.0).abs() < 1e-12));
/// assert!(chord.points.len() >= 2);
/// assert_eq!(chord.fade.map(|f| f.to_radius), Some(9.0));
/// // a line that passes outside the ball: nothing to draw
/// let far = ProjectedCircle::Line { point: DVec3::new(0.0, 20.0, 0.0), direction: DVec3::X };
/// assert!(clip_projected(&far, grey, 0.02, 9.0).is_none());
/// ```
#[must_use]
pub fn clip_projected(
    pc: &ProjectedCircle,
    color: Color,
    tube_radius: f64,
    reach: f64,
) -> Option<Result<Circle, Polyline>> {
    let fade = Fade { from_radius: FADE_FROM_REACH * reach, to_radius: reach };
    match *pc {
        ProjectedCircle::Circle(c) if c.radius <= MAX_CIRCLE_RADIUS => {
            Some(Ok(Circle { center: c.center, normal: c.normal, radius: c.radius, color, tube_radius }))
        }
        ProjectedCircle::Circle(c) => {
            // The arc of a huge circle within the ball: around the point nearest the
            // origin, where it is nearly straight.
            let to_origin = -c.center;
            let in_plane = to_origin - c.normal * to_origin.dot(c.normal);
            if in_plane.length() == 0.0 {
                return None;
            }
            let u = in_plane.normalize();
            let v = c.normal.cross(u);
            let nearest = c.center + u * c.radius;
            if nearest.length() > reach {
                return None;
            }
            let half = (2.0 * reach / c.radius).min(std::f64::consts::PI);
            // a chord of angle Δ strays r Δ²/8 from the arc (at least 96 of them, as
            // a view's own arcs take; a far-reaching one takes more)
            let step = (8.0 * (0.5 * tube_radius).max(0.005) / c.radius).sqrt();
            let n = ((2.0 * half / step).ceil() as usize).clamp(96, 2048);
            let points = (0..=n)
                .map(|k| {
                    let t = -half + 2.0 * half * k as f64 / n as f64;
                    c.center + c.radius * (u * t.cos() + v * t.sin())
                })
                .filter(|p| p.length() <= reach * 1.05)
                .collect::<Vec<_>>();
            (points.len() >= 2).then_some(Err(Polyline { points, color, tube_radius, fade: Some(fade) }))
        }
        ProjectedCircle::Line { point, direction } => {
            // The chord of the line inside the ball of radius reach.
            let closest = point - direction * point.dot(direction);
            let d2 = closest.length_squared();
            if d2 >= reach * reach {
                return None;
            }
            let half = (reach * reach - d2).sqrt();
            let points = vec![closest - direction * half, closest + direction * half];
            Some(Err(Polyline { points, color, tube_radius, fade: Some(fade) }))
        }
    }
}

/// Adds one projected circle at `view/path`: as a circle, or as its clipped line;
/// nothing when none of it is in view.
fn add_projected(
    scene: &mut Scene,
    view: &'static str,
    path: &str,
    animated: bool,
    pc: &ProjectedCircle,
    color: Color,
    tube_radius: f64,
) {
    match clip_projected(pc, color, tube_radius, VIEW_REACH) {
        Some(Ok(c)) => _ = scene.add(view, path, animated, Content::Circles(vec![c])),
        Some(Err(l)) => _ = scene.add(view, path, animated, Content::Polylines(vec![l])),
        None => {}
    }
}

/// The colour of q on S³ (green; −q is magenta), which a value of q's is plotted in.
const Q_COLOR: Color = Color::rgb(60, 190, 100);

/// Adds `q` (green) and `−q` (magenta) in stereographic projection from −1 to the
/// `s3` view, as points of `radius` labelled beside them (`s3/q`,
/// `s3/labels`). One of the two is often far out: the nearer of ±q to the pole
/// projects beyond the inset (|x| = |v| / (1 + w) grows without bound as w → −1, and
/// |P(q)| |P(−q)| = 1, so the other is inside the unit ball). So a point off the
/// view as it first stands ([`inset_reach`]) is marked by a smaller point
/// (`s3/off_view`) labelled, `label_lift` above it, how far out it is (`−q at |x| =
/// 6.3`, or `at ∞` at the pole or nearly): where `through`, a great circle of S³
/// through both (the fiber, the turn's path), leaves the view on its way there, or,
/// should it not pass through both, where its direction from the origin nears the
/// view's edge. The view never promises ±q and shows one.
fn add_plus_minus_q(scene: &mut Scene, q: DQuat, through: &S3Circle, animated: bool, radius: f64, label_lift: f64) {
    let view = scene.views.iter().find(|v| v.name == "s3").cloned();
    let mut points = Vec::new();
    let mut marks = Vec::new();
    let mut labels = Vec::new();
    for (sign, color, name) in [(1.0, Q_COLOR, "q"), (-1.0, Color::rgb(220, 70, 190), "−q")] {
        let x = crate::math::s3::project(q * sign, crate::math::s3::DEFAULT_POLE);
        let out = x.length();
        if out.is_finite() && out < MAX_CIRCLE_RADIUS {
            points.push(Point { position: x, color, radius });
        }
        // which way it went: the other point's opposite where this one is at the pole
        let toward = if out.is_finite() && out > 0.0 {
            x / out
        } else {
            -crate::math::s3::project(q * -sign, crate::math::s3::DEFAULT_POLE).normalize_or(DVec3::X)
        };
        let Some(view) = view.as_ref() else { continue };
        // (in sight: within the view's edges, with room round it for its label)
        if out.is_finite() && out <= inset_reach(view, toward, 0.95) {
            labels.push(Label::for_point(x, radius, name, color));
            continue;
        }
        // (and the way the path runs there, which its label keeps clear of)
        let (mark, running) = leaves_view(view, through, q * -sign, q * sign)
            .unwrap_or_else(|| (toward * inset_reach(view, toward, 0.8), toward));
        marks.push(Point { position: mark, color, radius: radius * 0.6 });
        let text = if out.is_finite() && out < 1e4 {
            format!("{name} at |x| = {}", if out < 10.0 { format!("{out:.1}") } else { format!("{out:.0}") })
        } else {
            format!("{name} at ∞ (the pole)")
        };
        labels.push(Label {
            along: Some(Line { point: mark, direction: running }),
            ..Label::new(mark + DVec3::Z * label_lift, text, color)
        });
    }
    scene.add("s3", "q", animated, Content::Points(points));
    scene.add("s3", "off_view", animated, Content::Points(marks));
    scene.add("s3", "labels", animated, Content::Labels(labels));
}

/// The last point of the great circle `c` of S³, projected from −1, that is within
/// 0.8 of `view`'s edges ([`inset_reach`]) as it runs from `from` (in the view) towards
/// `to`, and the way its image runs there: the way round that keeps away from the pole
/// (the other passes nearer it, out towards infinity and back); `None` where `c` does
/// not pass through both (to 1e-9) or `from` is not in the view.
fn leaves_view(view: &View, c: &S3Circle, from: DQuat, to: DQuat) -> Option<(DVec3, DVec3)> {
    let at = |p: DQuat| {
        let d = p - c.center;
        d.dot(c.v).atan2(d.dot(c.u))
    };
    let (t_from, t_to) = (at(from), at(to));
    if (c.point(t_from) - from).length() > 1e-9 || (c.point(t_to) - to).length() > 1e-9 {
        return None;
    }
    let image = |t: f64| crate::math::s3::project(c.point(t), crate::math::s3::DEFAULT_POLE);
    let in_view = |t: f64| {
        let x = image(t);
        let out = x.length();
        (out.is_finite() && (out == 0.0 || out <= inset_reach(view, x / out, 0.8))).then_some(x)
    };
    in_view(t_from)?;
    // two degrees a step to the first point out of view, then halving the last step
    // (to a two-thousandth of a degree)
    const STEP: f64 = std::f64::consts::PI / 90.0;
    let exit = |way: f64| {
        let span = (way * (t_to - t_from)).rem_euclid(std::f64::consts::TAU);
        let (mut inside, mut outside) = (0.0, span);
        let mut s = STEP;
        while s < span {
            if in_view(t_from + way * s).is_none() {
                outside = s;
                break;
            }
            inside = s;
            s += STEP;
        }
        for _ in 0..12 {
            let mid = 0.5 * (inside + outside);
            if in_view(t_from + way * mid).is_some() { inside = mid } else { outside = mid }
        }
        // with the image's direction there (a tiny step on: a chord of the circle)
        let at = in_view(t_from + way * inside)?;
        let onward = image(t_from + way * (inside + 1e-4)) - at;
        Some((at, onward.try_normalize().unwrap_or(at)))
    };
    // the way round that does not pass the circle's point nearest the pole (the other
    // runs out towards infinity and back): the two ways are halves of the circle, and
    // that point is in one of them; where it is `to` itself (at infinity: both halves
    // alike) always the same way, which is the way a rig's fiber takes as q comes to
    // the identity with q_z > 0, so that a demonstration resting there keeps its mark
    let t_pole = at(crate::math::s3::DEFAULT_POLE);
    let ahead = |t: f64| (t - t_from).rem_euclid(std::f64::consts::TAU);
    exit(if ahead(t_pole) <= ahead(t_to) + 1e-9 { -1.0 } else { 1.0 })
}

/// How far from `view`'s target along the unit direction `toward` a point stays
/// within the fraction `part` of the view's half-height up or down and of its
/// half-width (taken as [`INSET_ASPECT`] half-heights) across, seen from where the
/// view first stands, z up, with [`VIEW_FOV_Y_DEG`]. For each of the two screen
/// axes `a` (right, up) it is the `t` at which `t |d·a| = part · limit · tan(fov/2)
/// · (D − t d·e)`, with `e` the unit direction to the eye and `D` its distance (the
/// point's offset over its depth), the nearer of the two; infinite where the
/// direction never leaves that part (along the line of sight, or within its cone).
///
/// ```
/// # use versor::scene::{inset_reach, View, VIEW_FOV_Y_DEG};
/// # use glam::DVec3;
/// let view = View {
///     name: "s3",
///     title: String::new(),
///     eye_direction: DVec3::Y,
///     eye_distance: 7.0,
///     target: DVec3::ZERO,
///     main: false,
///     across: 1.1,
/// };
/// // square to the line of sight, straight up: `part` of the half-height at the target
/// let t = inset_reach(&view, DVec3::Z, 0.8);
/// assert!((t - 0.8 * 7.0 * (0.5 * VIEW_FOV_Y_DEG.to_radians()).tan()).abs() < 1e-12);
/// assert!(inset_reach(&view, DVec3::X, 0.8) > t); // wider than high
/// assert!(inset_reach(&view, DVec3::NEG_Y, 0.8).is_infinite()); // straight away from the eye
/// ```
#[must_use]
pub fn inset_reach(view: &View, toward: DVec3, part: f64) -> f64 {
    let e = view.eye_direction.normalize_or(DVec3::Y);
    // the renderer's camera: z up, or y where it looks straight up or down
    let world_up = if e.cross(DVec3::Z).length() < 1e-4 { DVec3::Y } else { DVec3::Z };
    let right = world_up.cross(e).normalize();
    let up = e.cross(right);
    let k = part * (0.5 * VIEW_FOV_Y_DEG.to_radians()).tan();
    let along = toward.dot(e);
    [(right, INSET_ASPECT), (up, 1.0)]
        .into_iter()
        .map(|(axis, limit)| {
            let denominator = toward.dot(axis).abs() + k * limit * along;
            if denominator <= 1e-12 { f64::INFINITY } else { k * limit * view.eye_distance / denominator }
        })
        .fold(f64::INFINITY, f64::min)
}

/// The width of an inset in heights, at the least (the renderer's are 1.25 wide).
pub const INSET_ASPECT: f64 = 1.2;

/// Splits projected circles into the circles and the polylines clipped to the ball
/// of radius `reach`.
fn split_projected(
    items: impl IntoIterator<Item = (ProjectedCircle, Color, f64)>,
    reach: f64,
) -> (Vec<Circle>, Vec<Polyline>) {
    let mut circles = Vec::new();
    let mut lines = Vec::new();
    for (pc, color, tube) in items {
        match clip_projected(&pc, color, tube, reach) {
            Some(Ok(c)) => circles.push(c),
            Some(Err(l)) => lines.push(l),
            None => {}
        }
    }
    (circles, lines)
}

fn main_view(title: &str, eye: DVec3, distance: f64) -> View {
    View {
        name: "world",
        title: title.to_owned(),
        eye_direction: eye,
        eye_distance: distance,
        target: DVec3::ZERO,
        main: true,
        across: CONTENT_ACROSS,
    }
}

/// The inset of a turn's ±q on S³ (stereographic), as [`add_plus_minus_q`] draws them.
fn plus_minus_q_view() -> View {
    View {
        name: "s3",
        title: "q(t) and −q(t) on S³".to_owned(),
        eye_direction: DVec3::new(1.0, -1.3, 0.8),
        eye_distance: 7.0,
        target: DVec3::ZERO,
        main: false,
        across: CONTENT_ACROSS,
    }
}

fn s2_view() -> View {
    View {
        name: "s2",
        title: "S² (pointing directions)".to_owned(),
        eye_direction: DVec3::new(1.0, 0.8, 0.6),
        eye_distance: 4.4,
        target: DVec3::ZERO,
        main: false,
        across: CONTENT_ACROSS,
    }
}

/// The S² view's sphere: its wire frame and a faint glass globe just inside it, so
/// that what lies on its far side is seen through it, dimmer, and what lies on the
/// near side in front of it (many thousand base points read as a speckle of both
/// sides' colours otherwise).
fn s2_globe(scene: &mut Scene) {
    let color = Color::rgb(150, 150, 160);
    sphere_wire(scene, "s2", "sphere", color.with_alpha(160));
    let globe = Point { position: DVec3::ZERO, color: color.with_alpha(70), radius: 0.995 };
    scene.add("s2", "shell", false, Content::Points(vec![globe]));
}

/// The unit sphere as a light wire frame (latitude and longitude circles) for the S²
/// view.
fn sphere_wire(scene: &mut Scene, view: &'static str, path: &str, color: Color) {
    scene.add(view, path, false, Content::Circles(sphere_wire_circles(1.0, color, 0.006)));
}

/// The sphere of `radius` about the origin as latitude circles every 30° and
/// longitude circles every 30°, tubes `tube_radius` thick.
fn sphere_wire_circles(radius: f64, color: Color, tube_radius: f64) -> Vec<Circle> {
    let mut circles = Vec::new();
    for k in -2..=2 {
        let lat = k as f64 * std::f64::consts::PI / 6.0;
        circles.push(Circle {
            center: DVec3::Z * (radius * lat.sin()),
            normal: DVec3::Z,
            radius: radius * lat.cos(),
            color,
            tube_radius,
        });
    }
    for k in 0..6 {
        let lon = k as f64 * std::f64::consts::PI / 6.0;
        circles.push(Circle {
            center: DVec3::ZERO,
            normal: DVec3::new(-lon.sin(), lon.cos(), 0.0),
            radius,
            color,
            tube_radius,
        });
    }
    circles
}

/// Colour of a base point of S²: hue from longitude, lightness from latitude
/// (the usual colouring of Hopf fibration pictures).
///
/// ```
/// # use versor::scene::base_point_color;
/// use glam::DVec3;
/// let c = |p: DVec3| base_point_color(p).0;
/// // longitude 0 is red; a point nearer the north pole is lighter
/// let [r, g, b, _] = c(DVec3::X);
/// assert!(r > g && r > b, "{r} {g} {b}");
/// let sum = |p: DVec3| c(p).iter().take(3).map(|&v| u32::from(v)).sum::<u32>();
/// assert!(sum(DVec3::new(0.6, 0.0, 0.8)) > sum(DVec3::X) && sum(DVec3::X) > sum(DVec3::new(0.6, 0.0, -0.8)));
/// ```
#[must_use]
pub fn base_point_color(p: DVec3) -> Color {
    color_from_lon_z(p.y.atan2(p.x) / std::f64::consts::TAU, p.z)
}

/// [`base_point_color`] of the point at longitude `lon_turns` (in turns) and height `z`.
fn color_from_lon_z(lon_turns: f64, z: f64) -> Color {
    let lat = z.clamp(-1.0, 1.0).asin() / std::f64::consts::PI; // [-0.5, 0.5]
    Color::from_hsl(lon_turns, 0.75, 0.52 + 0.3 * lat)
}
