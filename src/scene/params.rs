//! Scene parameters: serde structs with defaults, loadable from scene files (TOML)
//! and editable with `--set SCENE.KEY=VALUE`. Unknown keys are errors; every count
//! has a named bound.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// The built-in scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SceneName {
    /// The Hopf fibration.
    Hopf,
    /// Coordinate circles of S³.
    S3Grid,
    /// The gimbal rig and gimbal lock.
    Gimbal,
    /// The 720° belt trick and q → −q.
    DoubleCover,
    /// The exponential map: rotation vectors in the ball of radius π.
    ExpMap,
    /// Subgroups of SE(3) as joints.
    Subgroups,
    /// Gyro integration drift.
    Gyro,
}

impl SceneName {
    /// All scenes, in the order they are listed.
    pub const ALL: [Self; 7] =
        [Self::Hopf, Self::S3Grid, Self::Gimbal, Self::DoubleCover, Self::ExpMap, Self::Subgroups, Self::Gyro];

    /// The name as typed (`hopf`, `s3-grid`, …).
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Hopf => "hopf",
            Self::S3Grid => "s3-grid",
            Self::Gimbal => "gimbal",
            Self::DoubleCover => "double-cover",
            Self::ExpMap => "exp-map",
            Self::Subgroups => "subgroups",
            Self::Gyro => "gyro",
        }
    }

    /// One line saying what the scene shows.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::Hopf => "Hopf fibration: great-circle fibers of S³ over points of S², stereographically projected",
            Self::S3Grid => "S³'s parallels, meridians and hypermeridians under stereographic projection",
            Self::Gimbal => {
                "three-gimbal rig for any Euler sequence, gimbal lock, and the same orientation on S³ and S²"
            }
            Self::DoubleCover => "a body turning 720°: after 360° it is back but q has become −q",
            Self::ExpMap => {
                "rotation vectors: the ball |φ| ≤ π with opposite points glued is SO(3); a turn's log R(t) in it"
            }
            Self::Subgroups => {
                "the subgroups of SE(3) as joints: revolute, prismatic, cylindrical, helical, planar, spherical"
            }
            Self::Gyro => "integrating a biased, noisy gyroscope: the estimate drifts from the true orientation",
        }
    }

    /// Whether the scene writes [`Scene::notes`](crate::scene::Scene::notes) at some
    /// time or setting (the belt trick and the exponential map always, the gimbal rig
    /// at lock): where a recording keeps a place for them.
    #[must_use]
    pub fn has_notes(self) -> bool {
        matches!(self, Self::Gimbal | Self::DoubleCover | Self::ExpMap)
    }

    /// Parses a scene name.
    #[must_use]
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|n| n.as_str() == s)
    }
}

impl fmt::Display for SceneName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How the Hopf scene picks its base points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum HopfPattern {
    /// `per_ring` points on each latitude in `latitudes_deg`: nested tori.
    Latitudes,
    /// `count` points on one great circle of S² (tilted 35° from the equator): their
    /// fibers lie on a Clifford torus, the one over that circle.
    GreatCircle,
    /// `count` uniformly random points (seeded).
    Random,
    /// The listed `points`.
    Points,
}

/// Parameters of the `hopf` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HopfParams {
    /// How base points are chosen.
    #[serde(deserialize_with = "one_of")]
    pub pattern: HopfPattern,
    /// Number of fibers for `great-circle` and `random`.
    #[serde(deserialize_with = "whole_u32")]
    pub count: u32,
    /// Latitudes (degrees) for `latitudes`.
    pub latitudes_deg: Vec<f64>,
    /// Fibers per latitude.
    #[serde(deserialize_with = "whole_u32")]
    pub per_ring: u32,
    /// Base points for `points` (normalized; need not be unit).
    #[serde(deserialize_with = "lists_of_numbers")]
    pub points: Vec<[f64; 3]>,
    /// Seed for `random`.
    #[serde(deserialize_with = "whole_u64")]
    pub seed: u64,
    /// Rotate S³ (base points about x) at this rate; 0 = still.
    pub spin_deg_per_s: f64,
    /// Projection pole, w x y z (normalized).
    #[serde(deserialize_with = "numbers")]
    pub pole: [f64; 4],
    /// Points per fiber in exports; 0 = adaptive (chord error < tube radius / 10).
    #[serde(deserialize_with = "whole_u32")]
    pub samples: u32,
    /// Tube radius of the fibers.
    pub tube_radius: f64,
    /// Base points whose fibers are drawn highlighted: thicker, lighter, and seen
    /// whole through the fibers in front (normalized; need not be of the pattern).
    #[serde(deserialize_with = "lists_of_numbers")]
    pub highlight: Vec<[f64; 3]>,
}

impl Default for HopfParams {
    fn default() -> Self {
        Self {
            pattern: HopfPattern::Latitudes,
            count: 64,
            latitudes_deg: vec![-70.0, -45.0, -20.0, 5.0],
            per_ring: 18,
            points: vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            seed: 1,
            spin_deg_per_s: 0.0,
            pole: [-1.0, 0.0, 0.0, 0.0],
            samples: 0,
            tube_radius: 0.025,
            highlight: Vec::new(),
        }
    }
}

/// Parameters of the `s3-grid` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GridParams {
    /// Coordinate values per family (circles per family = density²).
    #[serde(deserialize_with = "whole_u32")]
    pub density: u32,
    /// Show parallels (red).
    pub parallels: bool,
    /// Show meridians (blue).
    pub meridians: bool,
    /// Show hypermeridians (green).
    pub hypermeridians: bool,
    /// Show the crossing points (yellow).
    pub crossings: bool,
    /// 4D rotation q ↦ l q r: axis of l.
    #[serde(deserialize_with = "numbers")]
    pub left_axis: [f64; 3],
    /// Angle of l (degrees; l = exp(θ n / 2)).
    pub left_deg: f64,
    /// Axis of r.
    #[serde(deserialize_with = "numbers")]
    pub right_axis: [f64; 3],
    /// Angle of r (degrees).
    pub right_deg: f64,
    /// Added to `left_deg` per second; 0 = still.
    pub spin_deg_per_s: f64,
    /// Projection pole, w x y z.
    #[serde(deserialize_with = "numbers")]
    pub pole: [f64; 4],
    /// Tube radius.
    pub tube_radius: f64,
}

impl Default for GridParams {
    fn default() -> Self {
        Self {
            density: 4,
            parallels: true,
            meridians: true,
            hypermeridians: true,
            crossings: true,
            left_axis: [1.0, 0.0, 0.0],
            left_deg: 0.0,
            right_axis: [0.0, 0.0, 1.0],
            right_deg: 0.0,
            spin_deg_per_s: 0.0,
            pole: [-1.0, 0.0, 0.0, 0.0],
            tube_radius: 0.02,
        }
    }
}

/// Which classic demonstration the gimbal scene plays over time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GimbalDemo {
    /// Still, at `angles_deg`.
    None,
    /// The middle angle swings from `angles_deg` into and through lock and back.
    IntoLock,
    /// Into lock, and then out of it about the lost axis: at lock the outer and
    /// inner angles turn the body about one axis and none turns it about the lost
    /// one; the two turn a quarter turn against each other (the body holds still)
    /// and the middle angle then turns the body about the lost axis. See
    /// [`crate::scene::gimbal_out_of_lock`].
    OutOfLock,
    /// Euler-angle interpolation against slerp, from `from_deg` to `to_deg`.
    Interpolate,
}

/// Parameters of the `gimbal` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GimbalParams {
    /// Euler sequence as in scipy (`ZYX` intrinsic, `zyx` extrinsic).
    pub sequence: String,
    /// The three angles, degrees.
    #[serde(deserialize_with = "numbers")]
    pub angles_deg: [f64; 3],
    /// The demonstration played over time.
    #[serde(deserialize_with = "one_of")]
    pub demo: GimbalDemo,
    /// Start of the interpolation (degrees).
    #[serde(deserialize_with = "numbers")]
    pub from_deg: [f64; 3],
    /// End of the interpolation (degrees).
    #[serde(deserialize_with = "numbers")]
    pub to_deg: [f64; 3],
    /// Length of one demonstration cycle (seconds).
    pub period_s: f64,
    /// Show ±q, its fiber and its pointing direction in the S³ and S² views.
    pub linked_views: bool,
}

impl Default for GimbalParams {
    fn default() -> Self {
        Self {
            sequence: "ZYX".to_owned(),
            angles_deg: [30.0, 25.0, 15.0],
            demo: GimbalDemo::None,
            from_deg: [0.0, 0.0, 0.0],
            to_deg: [120.0, 80.0, 60.0],
            period_s: 8.0,
            linked_views: true,
        }
    }
}

/// Parameters of the `double-cover` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DoubleCoverParams {
    /// Axis of the turn (normalized).
    #[serde(deserialize_with = "numbers")]
    pub axis: [f64; 3],
    /// Time for the full 720° (seconds).
    pub period_s: f64,
    /// Show the belt: a ribbon from the fixed frame to the body.
    pub belt: bool,
}

impl Default for DoubleCoverParams {
    fn default() -> Self {
        Self { axis: [1.0, 0.0, 0.0], period_s: 8.0, belt: true }
    }
}

/// Parameters of the `exp-map` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExpMapParams {
    /// Axis n of the turn R(t) = exp(t n) R₀, in the world frame (normalized).
    #[serde(deserialize_with = "numbers")]
    pub axis: [f64; 3],
    /// The start R₀ as a rotation vector, degrees (θ n with θ in degrees).
    #[serde(deserialize_with = "numbers")]
    pub start_deg: [f64; 3],
    /// Seconds for one whole turn (360°).
    pub period_s: f64,
}

impl Default for ExpMapParams {
    fn default() -> Self {
        Self { axis: [1.0, 0.6, 0.8], start_deg: [0.0, 0.0, 90.0], period_s: 12.0 }
    }
}

/// Parameters of the `subgroups` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SubgroupParams {
    /// Pitch of the helical joint (length per radian).
    pub pitch: f64,
    /// Length of one motion cycle (seconds).
    pub period_s: f64,
}

impl Default for SubgroupParams {
    fn default() -> Self {
        Self { pitch: 0.12, period_s: 6.0 }
    }
}

/// Parameters of the `gyro` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GyroParams {
    /// Gyro bias (deg/s), body frame.
    #[serde(deserialize_with = "numbers")]
    pub bias_deg_per_s: [f64; 3],
    /// White noise σ per sample (deg/s).
    pub noise_deg_per_s: f64,
    /// Sample rate (Hz).
    pub rate_hz: f64,
    /// Seed of the noise.
    #[serde(deserialize_with = "whole_u64")]
    pub seed: u64,
    /// Length of the run (seconds); the scene shows [0, t].
    pub duration_s: f64,
}

impl Default for GyroParams {
    fn default() -> Self {
        Self { bias_deg_per_s: [1.5, -1.0, 0.8], noise_deg_per_s: 2.0, rate_hz: 100.0, seed: 7, duration_s: 20.0 }
    }
}

/// Where the main view's camera stands, as a scene file's `[camera]` gives it (a
/// preset's best side): it orbits the view's target, z up. A key left out keeps the
/// scene's own (`[camera] distance = 20` steps back from where the scene looks;
/// `target` moves what it looks at, as a pan in the window does).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Azimuth of the eye, degrees from +x toward +y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub azimuth_deg: Option<f64>,
    /// Elevation of the eye above the xy plane, degrees in [−90, 90]
    /// ([`bounds::CAMERA_ELEVATION_DEG`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elevation_deg: Option<f64>,
    /// Distance from the target, scene units, in [`bounds::CAMERA_DISTANCE`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// The point looked at, x y z in scene units, each within
    /// ±[`bounds::CAMERA_TARGET_REACH`]: where a pan in the window leaves it.
    #[serde(default, skip_serializing_if = "Option::is_none", deserialize_with = "some_numbers")]
    pub target: Option<[f64; 3]>,
}

impl CameraSpec {
    /// Its keys, as a scene file and `--set camera.KEY=VALUE` name them.
    pub const KEYS: [&'static str; 4] = ["azimuth_deg", "distance", "elevation_deg", "target"];

    /// What one of its [`CameraSpec::KEYS`] does and takes, in the words of the
    /// scenes' own parameter help (`versor scenes`); `None` for another key.
    ///
    /// ```
    /// # use versor::scene::params::CameraSpec;
    /// assert!(CameraSpec::help("distance").unwrap().ends_with("0.5 to 200"));
    /// assert!(CameraSpec::KEYS.iter().all(|k| CameraSpec::help(k).is_some()));
    /// assert_eq!(CameraSpec::help("fov"), None);
    /// ```
    #[must_use]
    pub fn help(key: &str) -> Option<String> {
        let (near, far) = bounds::CAMERA_DISTANCE;
        match key {
            "azimuth_deg" => Some("where the main view is seen from: degrees from +x toward +y".to_owned()),
            "elevation_deg" => Some(format!(
                "where the main view is seen from: degrees above the xy plane, in [-{max_el}, {max_el}]",
                max_el = bounds::CAMERA_ELEVATION_DEG
            )),
            "distance" => Some(format!("how far the main view stands from what it looks at, {near} to {far}")),
            "target" => Some(format!(
                "what the main view looks at: x y z, each within ±{}",
                crate::text::short_number(bounds::CAMERA_TARGET_REACH)
            )),
            _ => None,
        }
    }

    /// The eye's direction from the target and its distance, from a view's own
    /// (`own_direction`, any length but zero; `own_distance`) with the keys given
    /// put in their place. The direction is (cos el cos az, cos el sin az, sin el),
    /// unit; it is `own_direction` itself when neither angle is given.
    ///
    /// ```
    /// # use versor::scene::params::CameraSpec;
    /// # use glam::DVec3;
    /// let c = CameraSpec { azimuth_deg: Some(90.0), elevation_deg: Some(0.0), ..CameraSpec::default() };
    /// let (d, r) = c.placed(DVec3::new(1.0, 0.0, 1.0), 8.0);
    /// assert!((d - DVec3::Y).length() < 1e-15 && r == 8.0);
    /// // the elevation alone: the scene's own azimuth (here +x) kept
    /// let c = CameraSpec { elevation_deg: Some(30.0), ..CameraSpec::default() };
    /// let (d, _) = c.placed(DVec3::new(2.0, 0.0, 0.0), 8.0);
    /// assert!((d - DVec3::new(0.75f64.sqrt(), 0.0, 0.5)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn placed(&self, own_direction: DVec3, own_distance: f64) -> (DVec3, f64) {
        let distance = self.distance.unwrap_or(own_distance);
        if self.azimuth_deg.is_none() && self.elevation_deg.is_none() {
            return (own_direction, distance);
        }
        let own = own_direction.normalize_or(DVec3::X);
        let az = self.azimuth_deg.map_or(own.y.atan2(own.x), f64::to_radians);
        let el = self.elevation_deg.map_or(own.z.clamp(-1.0, 1.0).asin(), f64::to_radians);
        (DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin()), distance)
    }
}

/// A whole scene description: which scene, plus every scene's table (only the
/// chosen scene's is used) and, if given, the camera. This is the format of scene
/// files:
///
/// ```toml
/// scene = "hopf"
/// [hopf]
/// pattern = "points"
/// points = [[1, 0, 0], [0, 1, 0]]
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDoc {
    /// The scene.
    #[serde(deserialize_with = "one_of")]
    pub scene: SceneName,
    /// A title replacing the scene's own (presets use it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub title: Option<String>,
    /// A description replacing the scene's own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The moment shown, in seconds of scene time (within ±[`bounds::MAX_TIME_S`]):
    /// the window opens on it paused (Space plays), and `versor render` draws it
    /// where `--time` is not given. A recording still runs from 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_s: Option<f64>,
    /// `[hopf]`
    #[serde(default)]
    pub hopf: HopfParams,
    /// `[s3-grid]`
    #[serde(default, rename = "s3-grid")]
    pub s3_grid: GridParams,
    /// `[gimbal]`
    #[serde(default)]
    pub gimbal: GimbalParams,
    /// `[double-cover]`
    #[serde(default, rename = "double-cover")]
    pub double_cover: DoubleCoverParams,
    /// `[exp-map]`
    #[serde(default, rename = "exp-map")]
    pub exp_map: ExpMapParams,
    /// `[subgroups]`
    #[serde(default)]
    pub subgroups: SubgroupParams,
    /// `[gyro]`
    #[serde(default)]
    pub gyro: GyroParams,
    /// `[camera]`: where the main view is seen from, in place of the scene's own
    /// (each key left out keeps the scene's own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<CameraSpec>,
}

/// Bounds on counts, named in errors.
pub mod bounds {
    /// Most fibers the Hopf scene builds.
    pub const MAX_FIBERS: u64 = 200_000;
    /// Most latitudes.
    pub const MAX_LATITUDES: usize = 64;
    /// Most explicit points.
    pub const MAX_POINTS: usize = 10_000;
    /// Most highlighted fibers (`hopf.highlight`).
    pub const MAX_HIGHLIGHTS: usize = 16;
    /// Most samples per fiber in exports.
    pub const MAX_SAMPLES: u32 = 4096;
    /// Most coordinate values per family in `s3-grid`.
    pub const MAX_DENSITY: u32 = 24;
    /// Most gyro samples in one run (rate × duration).
    pub const MAX_GYRO_SAMPLES: f64 = 1_000_000.0;
    /// Largest rate of turn in degrees a second, either way (spins, gyro bias and
    /// noise): 2,800 turns a second, far past a picture, well short of overflow.
    pub const MAX_RATE_DEG_PER_S: f64 = 1e6;
    /// Largest angle in degrees, either way (Euler angles, rotation angles).
    pub const MAX_ANGLE_DEG: f64 = 1e6;
    /// Nearest and farthest a camera stands from its target, in scene units (the
    /// unit sphere has radius 1).
    pub const CAMERA_DISTANCE: (f64, f64) = (0.5, 200.0);
    /// Highest a camera's elevation goes, in degrees either way: straight down on
    /// the target from above (90) or below (−90).
    pub const CAMERA_ELEVATION_DEG: f64 = 90.0;
    /// Farthest a camera's target lies from the origin along each axis, in scene
    /// units: as far as a pan in the window takes it, four times the views' radius
    /// ([`crate::scene::VIEW_RADIUS`]).
    pub const CAMERA_TARGET_REACH: f64 = 4.0 * crate::scene::VIEW_RADIUS;
    /// Shortest and longest period of an animation, in seconds.
    pub const PERIOD_RANGE_S: (f64, f64) = (1e-3, 1e6);
    /// Thickest tube, in scene units (the unit sphere has radius 1).
    pub const MAX_TUBE_RADIUS: f64 = 1.0;
    /// Largest helical pitch, in scene units per radian, either way.
    pub const MAX_PITCH: f64 = 1e3;
    /// Latest (and earliest) time a frame is asked for, in seconds: 31 years, so that
    /// a rate times a time stays far inside f64.
    pub const MAX_TIME_S: f64 = 1e9;
}

/// One line of help for each parameter, `(scene.key, help)`, sorted: what it does,
/// its unit and its range (for `versor scenes` and the docs). Every key of every
/// scene is here, and nothing else (tested).
pub const PARAMETER_HELP: &[(&str, &str)] = &[
    ("double-cover.axis", "axis of the turn, x y z (normalized)"),
    ("double-cover.belt", "show the belt: a ribbon from the fixed frame to the body"),
    ("double-cover.period_s", "seconds for the whole 720°, 0.001 to 1e6"),
    ("exp-map.axis", "axis n of the turn R(t) = exp(t n) R₀, x y z in the world frame (normalized)"),
    ("exp-map.period_s", "seconds for one whole turn, 0.001 to 1e6"),
    (
        "exp-map.start_deg",
        "the start R₀ as a rotation vector θ n, θ in degrees (within ±1e6; [0, 0, 0] = the identity)",
    ),
    ("gimbal.angles_deg", "the three Euler angles, degrees, in the order of the sequence (within ±1e6)"),
    (
        "gimbal.demo",
        "what plays: \"none\", \"into-lock\", \"out-of-lock\" (in, then out about the lost axis) or \"interpolate\" (Euler vs slerp)",
    ),
    ("gimbal.from_deg", "start of the interpolation demo, degrees (within ±1e6)"),
    ("gimbal.linked_views", "show ±q on S³, its Hopf fiber and its pointing direction on S²"),
    ("gimbal.period_s", "seconds of one demonstration cycle, 0.001 to 1e6"),
    ("gimbal.sequence", "Euler sequence as in scipy: \"ZYX\" intrinsic, \"zyx\" extrinsic (any of 24)"),
    ("gimbal.to_deg", "end of the interpolation demo, degrees (within ±1e6)"),
    ("gyro.bias_deg_per_s", "gyro bias in the body frame, deg/s (within ±1e6)"),
    ("gyro.duration_s", "length of the run, seconds (rate × duration ≤ 1000000 samples)"),
    ("gyro.noise_deg_per_s", "white noise σ per sample, deg/s, 0 to 1e6"),
    ("gyro.rate_hz", "sample rate, Hz (> 0)"),
    ("gyro.seed", "seed of the noise"),
    ("hopf.count", "fibers of the \"great-circle\" and \"random\" patterns (at most 200000)"),
    (
        "hopf.highlight",
        "fibers drawn highlighted, seen whole through the others, over these base points, [x, y, z] each (normalized; at most 16)",
    ),
    ("hopf.latitudes_deg", "latitudes of the \"latitudes\" pattern, degrees in [-90, 90] (at most 64)"),
    ("hopf.pattern", "base points: \"latitudes\" (nested tori), \"great-circle\", \"random\" or \"points\""),
    ("hopf.per_ring", "fibers per latitude of the \"latitudes\" pattern"),
    ("hopf.points", "base points of the \"points\" pattern, [x, y, z] each (normalized; at most 10000)"),
    ("hopf.pole", "projection pole, w x y z (normalized; the default -1 is the usual picture)"),
    ("hopf.samples", "points per fiber in recordings; 0 = adaptive (chord error under a tenth of the tube)"),
    ("hopf.seed", "seed of the \"random\" pattern"),
    ("hopf.spin_deg_per_s", "turn S³ (the base points about x) at this rate, deg/s (within ±1e6); 0 = still"),
    ("hopf.tube_radius", "tube radius of the fibers, scene units (> 0, at most 1)"),
    ("s3-grid.crossings", "show the crossing points (yellow)"),
    ("s3-grid.density", "coordinate values per family, 1 to 24 (circles per family = density²)"),
    ("s3-grid.hypermeridians", "show the hypermeridians (green)"),
    ("s3-grid.left_axis", "the 4D rotation q ↦ l q r: axis of l, x y z"),
    ("s3-grid.left_deg", "angle of l, degrees (within ±1e6)"),
    ("s3-grid.meridians", "show the meridians (blue)"),
    ("s3-grid.parallels", "show the parallels (red)"),
    ("s3-grid.pole", "projection pole, w x y z (normalized)"),
    ("s3-grid.right_axis", "axis of r, x y z"),
    ("s3-grid.right_deg", "angle of r, degrees (within ±1e6)"),
    ("s3-grid.spin_deg_per_s", "added to left_deg each second, deg/s (within ±1e6); 0 = still"),
    ("s3-grid.tube_radius", "tube radius of the circles, scene units (> 0, at most 1)"),
    ("subgroups.period_s", "seconds of one motion cycle, 0.001 to 1e6"),
    ("subgroups.pitch", "pitch of the helical joint H(1), length per radian (within ±1000)"),
];

/// The help line of parameter `key` of `scene` (see [`PARAMETER_HELP`]).
///
/// ```
/// # use versor::scene::{params::parameter_help, SceneName};
/// assert!(parameter_help(SceneName::Hopf, "count").unwrap().contains("200000"));
/// assert_eq!(parameter_help(SceneName::Hopf, "nope"), None);
/// ```
#[must_use]
pub fn parameter_help(scene: SceneName, key: &str) -> Option<&'static str> {
    let full = format!("{}.{key}", scene.as_str());
    PARAMETER_HELP.binary_search_by(|(k, _)| (*k).cmp(full.as_str())).ok().map(|i| PARAMETER_HELP[i].1)
}

/// A key whose value is one of a few names (a unit enum, kebab-case): the names.
trait Choices {
    fn names() -> Vec<&'static str>;
}

impl Choices for SceneName {
    fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|n| n.as_str()).collect()
    }
}

impl Choices for HopfPattern {
    fn names() -> Vec<&'static str> {
        vec!["latitudes", "great-circle", "random", "points"]
    }
}

impl Choices for GimbalDemo {
    fn names() -> Vec<&'static str> {
        vec!["none", "into-lock", "out-of-lock", "interpolate"]
    }
}

/// serde's `deserialize_with` for a key of [`Choices`]: a name, read by the enum's
/// own `Deserialize`; any other value refused with the names it could be. (toml's
/// own messages for an enum given a number or a list, "wanted string or table" from
/// a file and "invalid type: unit variant, expected string only" from `--set`, name
/// neither the value nor the choices.)
fn one_of<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + Choices,
{
    struct Name<T>(std::marker::PhantomData<T>);
    impl<'de, T: Deserialize<'de> + Choices> serde::de::Visitor<'de> for Name<T> {
        type Value = T;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            let names: Vec<String> = T::names().iter().map(|n| format!("`{n}`")).collect();
            write!(f, "one of {}", names.join(", "))
        }
        fn visit_str<E: serde::de::Error>(self, name: &str) -> Result<T, E> {
            T::deserialize(serde::de::IntoDeserializer::<E>::into_deserializer(name)).map_err(|e| {
                match crate::text::did_you_mean(name, "", T::names()) {
                    guess if guess.is_empty() => e,
                    // (toml's message ends in a line end)
                    guess => E::custom(format!("{}{guess}", e.to_string().trim_end())),
                }
            })
        }
    }
    d.deserialize_any(Name(std::marker::PhantomData))
}

/// serde's `deserialize_with` for a key of `N` numbers (an axis, three angles, a
/// pole): a list of any other length refused with both lengths. (serde's own array
/// says "expected an array of length 3" for a short list but "expected fewer
/// elements in array" for a long one.)
fn numbers<'de, D, const N: usize>(d: D) -> Result<[f64; N], D::Error>
where
    D: serde::Deserializer<'de>,
{
    struct Numbers<const N: usize>;
    impl<'de, const N: usize> serde::de::Visitor<'de> for Numbers<N> {
        type Value = [f64; N];
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            write!(f, "an array of {N} numbers")
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; N], A::Error> {
            let mut out = [0.0; N];
            let mut len = 0;
            // (the whole list read, so that its length is said, not "more than N")
            while let Some(x) = seq.next_element::<f64>()? {
                if let Some(slot) = out.get_mut(len) {
                    *slot = x;
                }
                len += 1;
            }
            if len == N { Ok(out) } else { Err(serde::de::Error::invalid_length(len, &self)) }
        }
    }
    d.deserialize_seq(Numbers::<N>)
}

/// [`numbers`] for a key that may be left out (the camera's target).
fn some_numbers<'de, D, const N: usize>(d: D) -> Result<Option<[f64; N]>, D::Error>
where
    D: serde::Deserializer<'de>,
{
    numbers(d).map(Some)
}

/// [`numbers`] for a list of points, each of three numbers.
fn lists_of_numbers<'de, D>(d: D) -> Result<Vec<[f64; 3]>, D::Error>
where
    D: serde::Deserializer<'de>,
{
    #[derive(Deserialize)]
    struct Point(#[serde(deserialize_with = "numbers")] [f64; 3]);
    Ok(Vec::<Point>::deserialize(d)?.into_iter().map(|p| p.0).collect())
}

/// serde's `deserialize_with` for a count: a whole number from 0 to `u32::MAX`,
/// written as an integer or as a float with no fraction (TOML reads `1e4` as a float),
/// so that a scene file takes what `--set` takes.
fn whole_u32<'de, D>(d: D) -> Result<u32, D::Error>
where
    D: serde::Deserializer<'de>,
{
    // (within u32 by the visitor's bound)
    d.deserialize_any(Whole(u64::from(u32::MAX))).map(|n| n as u32)
}

/// [`whole_u32`] for a seed: up to `i64::MAX`, the largest integer a TOML file holds,
/// so that a scene with it can be saved again.
fn whole_u64<'de, D>(d: D) -> Result<u64, D::Error>
where
    D: serde::Deserializer<'de>,
{
    d.deserialize_any(Whole(i64::MAX.unsigned_abs()))
}

/// A whole number from 0 to its field's largest; the message says which bound a number
/// is past, as a reader would say it.
struct Whole(u64);

impl serde::de::Visitor<'_> for Whole {
    type Value = u64;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a whole number, 0 or more")
    }
    fn visit_u64<E: serde::de::Error>(self, n: u64) -> Result<u64, E> {
        if n <= self.0 {
            Ok(n)
        } else {
            let most = format!("a whole number up to {}", self.0);
            Err(E::invalid_value(serde::de::Unexpected::Unsigned(n), &most.as_str()))
        }
    }
    fn visit_i64<E: serde::de::Error>(self, n: i64) -> Result<u64, E> {
        match u64::try_from(n) {
            Ok(n) => self.visit_u64(n),
            Err(_) => Err(E::invalid_value(serde::de::Unexpected::Signed(n), &self)),
        }
    }
    fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<u64, E> {
        let unexpected = serde::de::Unexpected::Float(x);
        if x.fract() != 0.0 || x.is_nan() {
            // (a fraction, infinity or NaN)
            return Err(E::invalid_type(unexpected, &self));
        }
        if x < 0.0 {
            return Err(E::invalid_value(unexpected, &self));
        }
        // (2^64 is the first float past u64::MAX; every float below it with no
        // fraction is a whole number that a u64 holds exactly)
        match (x < 18_446_744_073_709_551_616.0).then_some(x as u64) {
            Some(n) if n <= self.0 => Ok(n),
            _ => Err(E::invalid_value(unexpected, &format!("a whole number up to {}", self.0).as_str())),
        }
    }
}

/// A scene that could not be loaded or is out of bounds: one line naming the place.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ParamError(pub String);

fn err(msg: impl Into<String>) -> ParamError {
    ParamError(msg.into())
}

/// A preset shipped with versor (the files in `assets/`).
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name (the file stem).
    pub name: &'static str,
    /// The file's text.
    pub text: &'static str,
}

/// The lecture presets, in the order of the lecture (keys 1–9 in the viewer).
pub const PRESETS: [Preset; 9] = [
    Preset { name: "nested-tori", text: include_str!("../../assets/nested-tori.toml") },
    Preset { name: "hopf-link", text: include_str!("../../assets/hopf-link.toml") },
    Preset { name: "clifford-torus", text: include_str!("../../assets/clifford-torus.toml") },
    Preset { name: "hopf-band", text: include_str!("../../assets/hopf-band.toml") },
    Preset { name: "s3-turning", text: include_str!("../../assets/s3-turning.toml") },
    Preset { name: "gimbal-lock-ypr", text: include_str!("../../assets/gimbal-lock-ypr.toml") },
    Preset { name: "euler-vs-slerp", text: include_str!("../../assets/euler-vs-slerp.toml") },
    Preset { name: "belt-trick", text: include_str!("../../assets/belt-trick.toml") },
    Preset { name: "gyro-drift", text: include_str!("../../assets/gyro-drift.toml") },
];

/// `line:column` (1-based) of a byte offset in `text`.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// What a scene file's error `message` (toml's) may add for its reader: the field
/// an unknown one most likely meant, from those the message lists (toml names them,
/// and guesses none), and where `scene =` (`at_scene`) names a preset, that a file
/// names a scene, with the preset's own and how to have the preset's file.
fn file_hint(message: &str, at_scene: bool) -> String {
    let quoted = |m: &str| -> Vec<String> { m.split('`').skip(1).step_by(2).map(str::to_owned).collect() };
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let names = quoted(message);
        let (typed, listed) = (rest.split('`').next().unwrap_or(""), names.get(1..).unwrap_or(&[]));
        return crate::text::did_you_mean(typed, "", listed.iter().map(String::as_str));
    }
    if let Some(rest) = message.strip_prefix("unknown variant `").filter(|_| at_scene) {
        let typed = rest.split('`').next().unwrap_or("");
        if let Some(p) = PRESETS.iter().find(|p| p.name == typed) {
            let scene = toml::from_str::<SceneDoc>(p.text).map_or("hopf", |d| d.scene.as_str());
            return format!(
                " ({typed} is a preset, not a scene: its file says `scene = \"{scene}\"`, and `versor scenes {typed} --toml` prints that file to start from)"
            );
        }
    }
    String::new()
}

/// The first line of a toml error message, without its own location prefix, and
/// with serde's names of number types said as a reader would say them.
fn toml_message(e: &toml::de::Error) -> String {
    let line = e.message().lines().next().unwrap_or("invalid scene file").trim();
    let line = line.replace("expected f64", "expected a number");
    short_floats(&line)
}

/// `message` with each float that serde quotes (`floating point `0.000…05``, written
/// out in full) as [`crate::text::short_number`] writes it (`5e-324`).
fn short_floats(message: &str) -> String {
    const QUOTE: &str = "floating point `";
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find(QUOTE) {
        let (before, after) = rest.split_at(at + QUOTE.len());
        out.push_str(before);
        rest = after;
        let Some(end) = after.find('`') else { break };
        let (number, tail) = after.split_at(end);
        match number.parse::<f64>() {
            Ok(x) => out.push_str(&crate::text::short_number(x)),
            Err(_) => out.push_str(number),
        }
        rest = tail;
    }
    out.push_str(rest);
    out
}

/// `text` read as one TOML value (`3`, `[1, 0, 0]`, `"random"`): what `--set` takes.
fn toml_value(text: &str) -> Result<toml::Value, toml::de::Error> {
    toml::from_str::<toml::Table>(&format!("v = {text}")).map(|mut t| t.remove("v").expect("parsed key"))
}

/// The most a scene file may hold: far beyond any (10,000 base points are under a
/// mebibyte), and a bound on what a device that never ends (`--scene /dev/zero`)
/// has read of it.
const MAX_SCENE_FILE_BYTES: u64 = 64 << 20;

/// Whether `scene` is a scene's or a preset's name, which [`SceneDoc::load`] takes
/// before any file or folder of that name.
fn is_built_in(scene: &str) -> bool {
    SceneName::parse(scene).is_some() || PRESETS.iter().any(|p| p.name == scene)
}

/// `a` against `b` character by character, except that where both have a run of
/// digits the runs are compared by value (`2` before `10`, `02` beside `2`); names
/// equal so (`02`, `2`) fall back to the plain order, so that no two names are equal.
fn natural_order(a: &str, b: &str) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let digits = |s: &str| s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
    let (mut x, mut y) = (a, b);
    loop {
        match (x.chars().next(), y.chars().next()) {
            (None, None) => return a.cmp(b),
            (None, Some(_)) => return Ordering::Less,
            (Some(_), None) => return Ordering::Greater,
            (Some(c), Some(d)) if c.is_ascii_digit() && d.is_ascii_digit() => {
                let (rx, ry) = (&x[..digits(x)], &y[..digits(y)]);
                let (vx, vy) = (rx.trim_start_matches('0'), ry.trim_start_matches('0'));
                let by_value = vx.len().cmp(&vy.len()).then_with(|| vx.cmp(vy));
                if by_value.is_ne() {
                    return by_value;
                }
                (x, y) = (&x[rx.len()..], &y[ry.len()..]);
            }
            (Some(c), Some(d)) if c != d => return c.cmp(&d),
            (Some(c), Some(_)) => (x, y) = (&x[c.len_utf8()..], &y[c.len_utf8()..]),
        }
    }
}

/// A scene file's text, read to its end or to [`MAX_SCENE_FILE_BYTES`].
fn read_scene_file(scene: &str, path: &Path) -> Result<String, ParamError> {
    let file = std::fs::File::open(path).map_err(|e| err(format!("{scene}: cannot read: {e}")))?;
    read_scene_text(scene, file)
}

/// A scene file's text from `from`, read to its end or to [`MAX_SCENE_FILE_BYTES`];
/// `scene` names it in errors.
fn read_scene_text(scene: &str, from: impl std::io::Read) -> Result<String, ParamError> {
    use std::io::Read;
    let cannot = |e: std::io::Error| err(format!("{scene}: cannot read: {e}"));
    let mut bytes = Vec::new();
    from.take(MAX_SCENE_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > MAX_SCENE_FILE_BYTES {
        return Err(err(format!("{scene}: over {} MiB: not a scene file", MAX_SCENE_FILE_BYTES >> 20)));
    }
    if crate::text::starts_utf16(&bytes) {
        return Err(err(format!("{scene}: {}", crate::text::UTF16_TEXT)));
    }
    String::from_utf8(bytes).map_err(|_| err(format!("{scene}: not UTF-8 text, so not a scene file (TOML text)")))
}

impl SceneDoc {
    /// The defaults of one scene.
    #[must_use]
    pub fn new(scene: SceneName) -> Self {
        Self {
            scene,
            title: None,
            description: None,
            time_s: None,
            hopf: HopfParams::default(),
            s3_grid: GridParams::default(),
            gimbal: GimbalParams::default(),
            double_cover: DoubleCoverParams::default(),
            exp_map: ExpMapParams::default(),
            subgroups: SubgroupParams::default(),
            gyro: GyroParams::default(),
            camera: None,
        }
    }

    /// Parses a scene file's text; `origin` names it in errors (`FILE:LINE:COL: …`).
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ParamError> {
        let doc: Self = toml::from_str(text).map_err(|e| match e.span() {
            Some(span) => {
                let (l, c) = line_col(text, span.start);
                let mut message = toml_message(&e);
                // (toml hands a date or time to serde as a map of one private key)
                let value = text.get(span.clone()).unwrap_or("").trim();
                if value.parse::<toml::value::Datetime>().is_ok() {
                    message = message.replacen("invalid type: map", &format!("invalid type: date-time `{value}`"), 1);
                }
                // (toml says only "duplicate key"; its place is the key, or the table)
                if message == "duplicate key" && !value.is_empty() {
                    message = format!("duplicate key `{}`: it is given twice", crate::text::short_text(value));
                }
                // (an empty file, or one of another program's, has no scene to name)
                if message == "missing field `scene`" {
                    message
                        .push_str(" (a scene file names its scene first, as `scene = \"hopf\"`: see `versor scenes`)");
                }
                let key = text.get(..span.start).and_then(|t| t.rsplit('\n').next()).unwrap_or("");
                message.push_str(&file_hint(&message, key.trim_start().starts_with("scene")));
                err(format!("{origin}:{l}:{c}: {message}"))
            }
            None => err(format!("{origin}: {}", toml_message(&e))),
        })?;
        doc.validate().map_err(|e| match key_offset(text, &e.0) {
            Some(at) => {
                let (l, c) = line_col(text, at);
                err(format!("{origin}:{l}:{c}: {}", e.0))
            }
            None => err(format!("{origin}: {}", e.0)),
        })?;
        Ok(doc)
    }

    /// Resolves `--scene`: a built-in scene name, a preset name, `-` for a scene file on
    /// standard input, or a path to a scene file (or to what reads as one: a pipe,
    /// /dev/stdin), read to at most 64 MiB.
    pub fn load(scene: &str) -> Result<Self, ParamError> {
        if let Some(name) = SceneName::parse(scene) {
            return Ok(Self::new(name));
        }
        if let Some(p) = PRESETS.iter().find(|p| p.name == scene) {
            return Self::from_toml(p.text, &format!("assets/{}.toml", p.name));
        }
        // `-`: a scene file on standard input, as `-o -` writes to standard output
        if scene == "-" {
            use std::io::IsTerminal;
            let stdin = std::io::stdin();
            if stdin.is_terminal() {
                return Err(err("--scene -: standard input is a terminal; pipe a scene file in (`make-slide | versor ... --scene -`)".to_owned()));
            }
            return Self::from_toml(&read_scene_text("stdin", stdin.lock())?, "stdin");
        }
        let path = Path::new(scene);
        if path.is_dir() {
            let word = crate::text::shell_word(scene);
            return Err(err(format!(
                "{scene}: is a folder, not a scene file (TOML; a folder of them is a lecture's slides: `versor view --scene {word}` shows them, `versor render --scene {word} -o DIR/` draws each, `versor record --scene {word} -o DIR/` records each)"
            )));
        }
        // a file, or what reads as one: a pipe (`--scene <(…)`, /dev/stdin)
        if path.exists() {
            let doc = Self::from_toml(&read_scene_file(scene, path)?, scene);
            // (a file of another format that TOML cannot read: say which it is not)
            let other = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
            let format = match other.as_deref() {
                Some("json") => Some("JSON"),
                Some("yaml" | "yml") => Some("YAML"),
                _ => None,
            };
            return match (doc, format) {
                (Err(e), Some(format)) => Err(err(format!("{} (a scene file is TOML, not {format})", e.0))),
                (doc, _) => doc,
            };
        }
        // a path (a folder in it, or a .toml name) was meant as a file
        if scene.contains(['/', '\\']) || path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
            // `assets/belt-trick.toml` from another folder: the preset is built in
            let stem = path.file_stem().and_then(|s| s.to_str());
            return Err(err(match PRESETS.iter().find(|p| Some(p.name) == stem) {
                Some(p) => format!("{scene}: no such scene file (the preset {0} is built in: --scene {0})", p.name),
                None => format!("{scene}: no such scene file"),
            }));
        }
        let names: Vec<&str> = SceneName::ALL.iter().map(|n| n.as_str()).collect();
        let presets: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
        let guess = crate::text::did_you_mean(scene, "", names.iter().chain(&presets).copied());
        Err(err(format!(
            "unknown scene {scene:?}{guess} (and no such file): scenes are {}; presets are {}",
            names.join(", "),
            presets.join(", ")
        )))
    }

    /// Whether [`SceneDoc::load`] of `scene` reads something that cannot be read
    /// again: standard input (`-`), a pipe or a device (`--scene <(…)`, /dev/stdin),
    /// not a scene's name, a preset's, a file or a folder.
    #[must_use]
    pub fn reads_once(scene: &str) -> bool {
        let path = Path::new(scene);
        scene == "-" || !is_built_in(scene) && path.exists() && !path.is_file() && !path.is_dir()
    }

    /// [`SceneDoc::load`] of `scene`, then each of `sets` applied with
    /// [`SceneDoc::set`], as `--scene` and `--set` take them. A key of another scene
    /// than the one loaded is refused: it would change nothing in the picture, a slip
    /// (`--scene gimbal --set hopf.count=3`) said rather than ignored.
    ///
    /// ```
    /// use versor::scene::SceneDoc;
    /// let doc = SceneDoc::load_with("hopf-link", &["hopf.tube_radius=0.1".into()]).unwrap();
    /// assert_eq!(doc.hopf.tube_radius, 0.1);
    /// let e = SceneDoc::load_with("gimbal", &["hopf.count=3".into()]).unwrap_err();
    /// assert!(e.0.contains("a parameter of the hopf scene, but the scene is gimbal"), "{}", e.0);
    /// ```
    ///
    /// # Errors
    /// What [`SceneDoc::load`] or [`SceneDoc::set`] refuses, and a key of another scene.
    pub fn load_with(scene: &str, sets: &[String]) -> Result<Self, ParamError> {
        let mut doc = Self::load(scene)?;
        for s in sets {
            let table = s.split_once('=').and_then(|(k, _)| k.trim().split_once('.')).map(|(t, _)| t);
            if let Some(other) = table.and_then(SceneName::parse).filter(|t| *t != doc.scene) {
                return Err(err(format!(
                    "--set {}: a parameter of the {other} scene, but the scene is {} (its parameters are {}.KEY; \
                     see `versor scenes`)",
                    crate::text::short_text(s),
                    doc.scene,
                    doc.scene
                )));
            }
            doc.set(s)?;
        }
        Ok(doc)
    }

    /// The scene files of a folder of slides, `dir`: the paths of its `.toml` files
    /// (the extension in any case; regular files only, not its subfolders, nor a pipe
    /// that would wait for a writer), sorted by file name with the
    /// numbers in it by value (`1-intro.toml`, `2-link.toml`, …, `10-lock.toml`, as a
    /// file manager lists them), not read.
    ///
    /// ```
    /// use versor::scene::SceneDoc;
    /// let files = SceneDoc::slide_files("assets").unwrap();
    /// assert_eq!(files.len(), 9);
    /// assert!(files[0].ends_with("belt-trick.toml"), "{files:?}");
    /// // a folder with none: no slides yet
    /// assert!(SceneDoc::slide_files("src").unwrap().is_empty());
    /// ```
    ///
    /// # Errors
    /// A folder that cannot be read, and a file name that is not UTF-8.
    pub fn slide_files(dir: &str) -> Result<Vec<String>, ParamError> {
        let entries = std::fs::read_dir(dir).map_err(|e| err(format!("{dir}: cannot read the folder: {e}")))?;
        let mut slides = Vec::new();
        for entry in entries {
            let path = entry.map_err(|e| err(format!("{dir}: cannot read the folder: {e}")))?.path();
            let toml = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml"));
            if !toml || !path.is_file() {
                continue;
            }
            let name = path.to_str().ok_or_else(|| {
                err(format!("{}: a scene file's name must be UTF-8", crate::text::short_text(&path.to_string_lossy())))
            })?;
            slides.push(name.to_owned());
        }
        slides.sort_by(|a, b| natural_order(a, b));
        Ok(slides)
    }

    /// The slides of a lecture kept as a folder of scene files, `dir`
    /// ([`SceneDoc::slide_files`]), each loaded: its path and its scene.
    ///
    /// # Errors
    /// What [`SceneDoc::slide_files`] refuses, a folder with no scene files, and the
    /// first file that does not load, with its `FILE:LINE:COLUMN:`.
    pub fn slides_in(dir: &str) -> Result<Vec<(String, Self)>, ParamError> {
        let files = Self::slide_files(dir)?;
        if files.is_empty() {
            let again = crate::text::shell_word(dir);
            return Err(err(format!(
                "{dir}: no scene files (.toml) in this folder (`versor view --scene {again}` opens a window whose Ctrl+S saves them there)"
            )));
        }
        files.into_iter().map(|path| Self::load(&path).map(|doc| (path, doc))).collect()
    }

    /// Whether [`SceneDoc::load`] of `scene` reads a scene file: a regular file that
    /// can be read again, as it changes (not a scene's name, a preset's, standard
    /// input, a pipe or a folder).
    ///
    /// ```
    /// use versor::scene::SceneDoc;
    /// assert!(SceneDoc::is_file("Cargo.toml"));
    /// assert!(!SceneDoc::is_file("hopf-link") && !SceneDoc::is_file("-") && !SceneDoc::is_file("src"));
    /// ```
    #[must_use]
    pub fn is_file(scene: &str) -> bool {
        scene != "-" && !is_built_in(scene) && Path::new(scene).is_file()
    }

    /// Whether `scene`, as `--scene` takes it, names a folder of scene files, a
    /// lecture's slides ([`SceneDoc::slides_in`]): a folder that is not a scene's or
    /// a preset's name (which [`SceneDoc::load`] takes first).
    ///
    /// ```
    /// use versor::scene::SceneDoc;
    /// assert!(SceneDoc::is_folder("assets") && !SceneDoc::is_folder("hopf-link") && !SceneDoc::is_folder("-"));
    /// ```
    #[must_use]
    pub fn is_folder(scene: &str) -> bool {
        scene != "-" && !is_built_in(scene) && Path::new(scene).is_dir()
    }

    /// Applies one `--set SCENE.KEY=VALUE`. VALUE is TOML (`3`, `[1, 0, 0]`, `true`,
    /// `"text"`); a bare word that is not TOML is taken as a string (`pattern=random`).
    pub fn set(&mut self, assignment: &str) -> Result<(), ParamError> {
        let fail = |m: String| err(format!("--set {}: {m}", crate::text::short_text(assignment)));
        let (key, value) =
            assignment.split_once('=').ok_or_else(|| fail("expected SCENE.KEY=VALUE, e.g. hopf.count=100".into()))?;
        let (table, field) =
            key.trim().split_once('.').ok_or_else(|| fail("expected SCENE.KEY=VALUE, e.g. hopf.count=100".into()))?;
        let value_text = value.trim();
        // (None: a bare word, read below by what the key holds)
        let typed = match toml_value(value_text) {
            Ok(v) => Some(v),
            // an array, a table or a quoted string that does not parse is a typo, not a
            // bare word: say what is wrong with it, not that a string was not expected
            Err(e) if value_text.starts_with(['[', '{', '"', '\'']) => {
                return Err(fail(format!("not a TOML value: {}", toml_message(&e))));
            }
            Err(_) => None,
        };
        // a camera key is set on the scene's own camera where there is no [camera]
        let mut base = self.clone();
        if table == "camera" {
            base.camera.get_or_insert_with(CameraSpec::default);
        }
        let mut whole = toml::Table::try_from(&base).map_err(|e| fail(e.to_string()))?;
        let Some(toml::Value::Table(section)) = whole.get_mut(table) else {
            let names: Vec<&str> = SceneName::ALL.iter().map(|n| n.as_str()).collect();
            let guess = crate::text::did_you_mean(table, "", names.iter().copied());
            return Err(fail(format!("unknown scene {table:?}{guess}: expected one of {}", names.join(", "))));
        };
        // (a [camera] holds only the keys given: its own list names them all)
        let mut keys: Vec<&str> =
            if table == "camera" { CameraSpec::KEYS.to_vec() } else { section.keys().map(String::as_str).collect() };
        if !keys.contains(&field) {
            keys.sort_unstable();
            let guess = crate::text::did_you_mean(field, &format!("{table}."), keys.iter().copied());
            return Err(fail(format!("unknown key {field:?} for {table}{guess}: expected one of {}", keys.join(", "))));
        }
        // a bare word is a string (`pattern=random`), but where the key holds a list,
        // `30,20,10` or `30 20 10` is that list (as a shell passes it without quotes);
        // (a [camera] holds only the keys given: its target, a list, may be absent)
        let holds_list =
            matches!(section.get(field), Some(toml::Value::Array(_))) || (table == "camera" && field == "target");
        let value = typed.unwrap_or_else(|| {
            let list = holds_list.then(|| {
                let items = if value_text.contains(',') {
                    value_text.to_owned()
                } else {
                    value_text.split_whitespace().collect::<Vec<_>>().join(",")
                };
                toml_value(&format!("[{items}]")).ok()
            });
            list.flatten().unwrap_or_else(|| toml::Value::String(value_text.to_owned()))
        });
        section.insert(field.to_owned(), value);
        let doc: Self = whole.try_into().map_err(|e: toml::de::Error| fail(toml_message(&e)))?;
        doc.validate().map_err(|e| fail(e.0))?;
        *self = doc;
        Ok(())
    }

    /// Checks every bound and domain; the message names the key.
    pub fn validate(&self) -> Result<(), ParamError> {
        use bounds::*;
        let finite = |name: &str, v: &[f64]| -> Result<(), ParamError> {
            if v.iter().all(|x| x.is_finite()) { Ok(()) } else { Err(err(format!("{name} must be finite"))) }
        };
        let nonzero = |name: &str, v: &[f64]| -> Result<(), ParamError> {
            finite(name, v)?;
            if v.iter().any(|x| *x != 0.0) { Ok(()) } else { Err(err(format!("{name} must not be zero"))) }
        };
        let positive = |name: &str, v: f64| -> Result<(), ParamError> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(err(format!("{name} = {} must be positive", crate::text::short_number(v))))
            }
        };
        // finite and at most `max` either way: the bound is named
        let within = |name: &str, v: &[f64], max: f64| -> Result<(), ParamError> {
            finite(name, v)?;
            match v.iter().find(|x| x.abs() > max) {
                Some(x) => {
                    Err(err(format!("{name}: {} is outside the bound of ±{max:e}", crate::text::short_number(*x))))
                }
                None => Ok(()),
            }
        };
        let in_range = |name: &str, v: f64, (lo, hi): (f64, f64)| -> Result<(), ParamError> {
            positive(name, v)?;
            if (lo..=hi).contains(&v) {
                Ok(())
            } else {
                // (a range from the smallest positive number is one above 0)
                let from = if lo <= f64::MIN_POSITIVE {
                    "(0".to_owned()
                } else {
                    format!("[{}", crate::text::short_number(lo))
                };
                Err(err(format!(
                    "{name} = {} is outside {from}, {}]",
                    crate::text::short_number(v),
                    crate::text::short_number(hi)
                )))
            }
        };
        let h = &self.hopf;
        let fibers = match h.pattern {
            HopfPattern::Latitudes => h.latitudes_deg.len() as u64 * u64::from(h.per_ring),
            HopfPattern::GreatCircle | HopfPattern::Random => u64::from(h.count),
            HopfPattern::Points => h.points.len() as u64,
        };
        if fibers > MAX_FIBERS {
            return Err(err(format!("hopf: {fibers} fibers is above the bound of {MAX_FIBERS}")));
        }
        if h.latitudes_deg.len() > MAX_LATITUDES {
            return Err(err(format!(
                "hopf.latitudes_deg has {} entries, above the bound of {MAX_LATITUDES}",
                h.latitudes_deg.len()
            )));
        }
        finite("hopf.latitudes_deg", &h.latitudes_deg)?;
        if let Some(l) = h.latitudes_deg.iter().find(|l| l.abs() > 90.0) {
            return Err(err(format!("hopf.latitudes_deg: {} is outside [-90, 90]", crate::text::short_number(*l))));
        }
        // base points: at most `max`, none zero
        let points = |name: &str, list: &[[f64; 3]], max: usize| -> Result<(), ParamError> {
            if list.len() > max {
                return Err(err(format!("{name} has {} entries, above the bound of {max}", list.len())));
            }
            list.iter().enumerate().try_for_each(|(i, p)| nonzero(&format!("{name}[{i}]"), p))
        };
        points("hopf.points", &h.points, MAX_POINTS)?;
        points("hopf.highlight", &h.highlight, MAX_HIGHLIGHTS)?;
        if h.samples > MAX_SAMPLES || (h.samples != 0 && h.samples < 3) {
            return Err(err(format!("hopf.samples = {} must be 0 (adaptive) or in 3..={MAX_SAMPLES}", h.samples)));
        }
        within("hopf.spin_deg_per_s", &[h.spin_deg_per_s], MAX_RATE_DEG_PER_S)?;
        nonzero("hopf.pole", &h.pole)?;
        in_range("hopf.tube_radius", h.tube_radius, (f64::MIN_POSITIVE, MAX_TUBE_RADIUS))?;
        let g = &self.s3_grid;
        if g.density == 0 || g.density > MAX_DENSITY {
            return Err(err(format!("s3-grid.density = {} must be in 1..={MAX_DENSITY}", g.density)));
        }
        nonzero("s3-grid.left_axis", &g.left_axis)?;
        nonzero("s3-grid.right_axis", &g.right_axis)?;
        within("s3-grid.left_deg", &[g.left_deg], MAX_ANGLE_DEG)?;
        within("s3-grid.right_deg", &[g.right_deg], MAX_ANGLE_DEG)?;
        within("s3-grid.spin_deg_per_s", &[g.spin_deg_per_s], MAX_RATE_DEG_PER_S)?;
        nonzero("s3-grid.pole", &g.pole)?;
        in_range("s3-grid.tube_radius", g.tube_radius, (f64::MIN_POSITIVE, MAX_TUBE_RADIUS))?;
        let gb = &self.gimbal;
        gb.sequence.parse::<crate::math::euler::EulerSequence>().map_err(|e| err(format!("gimbal.sequence: {e}")))?;
        within("gimbal.angles_deg", &gb.angles_deg, MAX_ANGLE_DEG)?;
        within("gimbal.from_deg", &gb.from_deg, MAX_ANGLE_DEG)?;
        within("gimbal.to_deg", &gb.to_deg, MAX_ANGLE_DEG)?;
        in_range("gimbal.period_s", gb.period_s, PERIOD_RANGE_S)?;
        nonzero("double-cover.axis", &self.double_cover.axis)?;
        in_range("double-cover.period_s", self.double_cover.period_s, PERIOD_RANGE_S)?;
        nonzero("exp-map.axis", &self.exp_map.axis)?;
        within("exp-map.start_deg", &self.exp_map.start_deg, MAX_ANGLE_DEG)?;
        in_range("exp-map.period_s", self.exp_map.period_s, PERIOD_RANGE_S)?;
        within("subgroups.pitch", &[self.subgroups.pitch], MAX_PITCH)?;
        in_range("subgroups.period_s", self.subgroups.period_s, PERIOD_RANGE_S)?;
        let y = &self.gyro;
        within("gyro.bias_deg_per_s", &y.bias_deg_per_s, MAX_RATE_DEG_PER_S)?;
        if !(y.noise_deg_per_s.is_finite() && y.noise_deg_per_s >= 0.0) {
            return Err(err(format!(
                "gyro.noise_deg_per_s = {} must be ≥ 0",
                crate::text::short_number(y.noise_deg_per_s)
            )));
        }
        within("gyro.noise_deg_per_s", &[y.noise_deg_per_s], MAX_RATE_DEG_PER_S)?;
        positive("gyro.rate_hz", y.rate_hz)?;
        positive("gyro.duration_s", y.duration_s)?;
        if y.rate_hz * y.duration_s > MAX_GYRO_SAMPLES {
            return Err(err(format!(
                "gyro: rate_hz × duration_s = {} samples is above the bound of {MAX_GYRO_SAMPLES}",
                crate::text::short_number(y.rate_hz * y.duration_s)
            )));
        }
        if let Some(t) = self.time_s.filter(|t| !(t.is_finite() && t.abs() <= MAX_TIME_S)) {
            return Err(err(format!("time_s = {} is outside ±{MAX_TIME_S:e} seconds", crate::text::short_number(t))));
        }
        if let Some(c) = &self.camera {
            within("camera.azimuth_deg", c.azimuth_deg.as_slice(), MAX_ANGLE_DEG)?;
            if let Some(e) = c.elevation_deg.filter(|e| e.is_nan() || e.abs() > CAMERA_ELEVATION_DEG) {
                return Err(err(format!(
                    "camera.elevation_deg = {} is outside [-{CAMERA_ELEVATION_DEG}, {CAMERA_ELEVATION_DEG}]",
                    crate::text::short_number(e)
                )));
            }
            let (near, far) = CAMERA_DISTANCE;
            if let Some(d) = c.distance.filter(|d| !(near..=far).contains(d)) {
                return Err(err(format!(
                    "camera.distance = {} is outside [{near}, {far}]",
                    crate::text::short_number(d)
                )));
            }
            let reach = CAMERA_TARGET_REACH;
            if let Some(x) = c.target.iter().flatten().find(|x| x.is_nan() || x.abs() > reach) {
                return Err(err(format!(
                    "camera.target: {} is outside ±{}",
                    crate::text::short_number(*x),
                    crate::text::short_number(reach)
                )));
            }
        }
        Ok(())
    }

    /// The scene file that loads this scene: `scene`, the title and description if
    /// set, the scene's own parameter table (every key, the others' tables left out)
    /// and `[camera]` if set, after `header` as comment lines.
    ///
    /// ```
    /// use versor::scene::SceneDoc;
    /// let mut doc = SceneDoc::load("hopf-link").unwrap();
    /// doc.hopf.tube_radius = 0.1;
    /// let text = doc.to_scene_file("my link");
    /// assert!(text.starts_with("# my link\n") && !text.contains("[gimbal]"));
    /// assert_eq!(SceneDoc::from_toml(&text, "saved").unwrap(), doc);
    /// ```
    #[must_use]
    pub fn to_scene_file(&self, header: &str) -> String {
        let whole = toml::Table::try_from(self).unwrap_or_default();
        let mut file = toml::Table::new();
        for key in ["scene", "title", "description", "time_s", self.scene.as_str(), "camera"] {
            if let Some(v) = whole.get(key) {
                file.insert(key.to_owned(), v.clone());
            }
        }
        let mut text: String = header.lines().map(|l| format!("{}\n", format!("# {l}").trim_end())).collect();
        text.push_str(&toml::to_string(&file).unwrap_or_default());
        text
    }

    /// The chosen scene's parameters as `(key, value)` pairs in TOML syntax, sorted
    /// by key (for `versor scenes` and readouts).
    #[must_use]
    pub fn parameters(&self) -> Vec<(String, String)> {
        let whole = toml::Table::try_from(self).unwrap_or_default();
        let mut out = Vec::new();
        if let Some(toml::Value::Table(t)) = whole.get(self.scene.as_str()) {
            for (k, v) in t {
                out.push((k.clone(), v.to_string()));
            }
        }
        out.sort();
        out
    }
}

/// Where in a scene file's `text` the key that a [`SceneDoc::validate`] message
/// starts with is written: `table.field[i]` at that array element, `table.field` at
/// its value, a bare `table` at its header. `None` when the file does not write it.
fn key_offset(text: &str, message: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let end = message.find(|ch: char| !(ch.is_ascii_alphanumeric() || "_-.[]".contains(ch))).unwrap_or(message.len());
    let key = &message[..end];
    let (path, index) = match key.split_once('[') {
        Some((p, rest)) => (p, rest.trim_end_matches(']').parse::<usize>().ok()),
        None => (key, None),
    };
    let (table, field) = match path.split_once('.') {
        Some((t, f)) => (t, Some(f)),
        None => (path, None),
    };
    let root = DeTable::parse(text).ok()?;
    let (name, section) = root.get_ref().iter().find(|(k, _)| k.get_ref() == table)?;
    let Some(field) = field else { return Some(name.span().start) };
    let DeValue::Table(t) = section.get_ref() else { return None };
    let (_, value) = t.iter().find(|(k, _)| k.get_ref() == field)?;
    match (index, value.get_ref()) {
        (Some(i), DeValue::Array(items)) => items.get(i).map(|v| v.span().start),
        _ => Some(value.span().start),
    }
}

/// Fixes up a 3-vector parameter to a unit `DVec3` (validated finite and non-zero;
/// scaled by its largest component first, so `[1e308, 1e308, 0]` and `[1e-310, 0, 0]`
/// are directions like any other). A zero or non-finite `v` gives `z`.
#[must_use]
pub fn unit3(v: [f64; 3]) -> glam::DVec3 {
    let v = glam::DVec3::from_array(v);
    let m = v.abs().max_element();
    if v.is_finite() && m > 0.0 { (v / m).normalize() } else { glam::DVec3::Z }
}

/// A `[w, x, y, z]` parameter as a unit quaternion (validated finite and non-zero;
/// exact for any size, see [`quat::normalize`](crate::math::quat::normalize)). A zero
/// or non-finite `v` gives the identity.
#[must_use]
pub fn unit_quat(v: [f64; 4]) -> glam::DQuat {
    crate::math::quat::normalize(crate::math::quat::from_wxyz(v)).unwrap_or(glam::DQuat::IDENTITY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::de::IntoDeserializer;

    /// A [`Choices`] list is the enum's own: each name reads as a variant, and the
    /// enum's derived message for an unknown name lists the same names in order.
    fn names_are_the_enums<T: for<'de> Deserialize<'de> + Choices>() {
        type Error = serde::de::value::Error;
        for name in T::names() {
            assert!(T::deserialize(IntoDeserializer::<Error>::into_deserializer(name)).is_ok(), "{name}");
        }
        let e = T::deserialize(IntoDeserializer::<Error>::into_deserializer("?")).err().unwrap().to_string();
        let names: Vec<String> = T::names().iter().map(|n| format!("`{n}`")).collect();
        assert!(e.ends_with(&format!("expected one of {}", names.join(", "))), "{e}");
    }

    #[test]
    fn a_folder_s_slides_are_its_regular_toml_files() {
        let dir = std::env::temp_dir().join(format!("versor-slide-files-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("sub.toml")).unwrap();
        for name in ["b.TOML", "a.toml", "notes.txt", "toml"] {
            std::fs::write(dir.join(name), "scene = \"hopf\"\n").unwrap();
        }
        // a pipe named as a scene file would wait for a writer when read: left out
        let fifo = std::process::Command::new("mkfifo").arg(dir.join("c.toml")).status();
        let files = SceneDoc::slide_files(dir.to_str().unwrap()).unwrap();
        let names: Vec<&str> = files.iter().filter_map(|f| Path::new(f).file_name()?.to_str()).collect();
        assert_eq!(names, ["a.toml", "b.TOML"], "(mkfifo: {fifo:?})");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn slides_are_ordered_as_a_file_manager_lists_them() {
        // the order a person numbering slides expects, written out by hand
        let want = [
            "lecture/1-intro.toml",
            "lecture/2-link.toml",
            "lecture/02-torus.toml",
            "lecture/9b.toml",
            "lecture/10-lock.toml",
            "lecture/10-lock2.toml",
            "lecture/100.toml",
            "lecture/appendix.toml",
            "lecture/appendix2.toml",
            "lecture/appendix10.toml",
        ];
        let mut names = want.to_vec();
        names.reverse();
        names.sort_by(|a, b| natural_order(a, b));
        assert_eq!(names, want);
        // a total order: no two different names compare equal
        assert_ne!(natural_order("a02", "a2"), std::cmp::Ordering::Equal);
        assert_eq!(natural_order("a02", "a2"), natural_order("a2", "a02").reverse());
    }

    #[test]
    fn every_choice_list_names_its_enums_variants() {
        names_are_the_enums::<SceneName>();
        names_are_the_enums::<HopfPattern>();
        names_are_the_enums::<GimbalDemo>();
    }
}
