//! The interactive viewer: an eframe (winit + egui) window whose central picture is
//! drawn by the issue-4 renderer ([`crate::render`]) and whose panels edit the scene
//! parameters ([`crate::scene::SceneDoc`]). The UI edits state; the picture is
//! rebuilt from that state only when something it depends on changed.

mod keys;
pub mod orbit;
pub mod orientation;
mod panels;
mod pick;
mod viewport;

pub use keys::KEYS;
pub use orbit::OrbitCamera;
pub use viewport::{
    ROUGH_DETAIL, ROUGH_ONE_SAMPLE_FROM, ROUGH_SCALE_MAX, ROUGH_SCALE_MIN, RoughPace, SMOOTH_ROUGH_DETAIL,
};

use crate::render::Theme;
use crate::scene::{self, Scene, SceneDoc};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, mpsc};
use std::time::Instant;

/// How the window is opened.
#[derive(Debug, Clone, Default)]
pub struct ViewOptions {
    /// The scene to open; `None` reopens the last one (or the default scene).
    pub doc: Option<SceneDoc>,
    /// What `doc` was loaded from (a scene name, a preset, a file), for the title.
    pub source: String,
    /// The `--set KEY=VALUE`s given with `source`, applied again when a scene file
    /// `source` names is read again after a change (see [`VersorApp::check_scene_file`]).
    pub sets: Vec<String>,
    /// A folder whose scene files are the lecture's slides, in file-name order (2
    /// before 10), that keys 1–9 and Page Down/Up step through
    /// ([`SceneDoc::slide_files`]); listed again every [`WATCH_INTERVAL`], so that a
    /// slide saved into it (`Ctrl+S` in a window run from it) joins at once. `None`:
    /// the nine presets.
    pub lecture_folder: Option<String>,
    /// Start in fullscreen.
    pub fullscreen: bool,
    /// Close after this many frames (for scripted runs and CI).
    pub exit_after_frames: Option<u64>,
    /// With `exit_after_frames`, save a screenshot of the whole window here first.
    pub screenshot: Option<PathBuf>,
    /// Print frame times and memory on exit.
    pub frame_stats: bool,
    /// Forget the saved settings (the scene, the UI scale, and the window's size,
    /// place and fullscreen that eframe keeps) and start afresh.
    pub reset_settings: bool,
    /// Inner size of the window in points (default: as last time, else 1280 × 800).
    pub window_size: Option<[f32; 2]>,
    /// Where the window first looks from: azimuth and elevation (degrees) and, if
    /// given, the distance, about the main view's target (`--camera`); `R` goes back
    /// to the scene's own camera.
    pub camera: Option<(f64, f64, Option<f64>)>,
    /// Open at this scene time (seconds), paused (`--time`; Space plays).
    pub time: Option<f64>,
    /// Start with the panels hidden (H shows them).
    pub hide_panels: bool,
    /// Never draw the rough picture while it moves (see Settings).
    pub full_quality: bool,
    /// Where F12 saves pictures (default: the current folder).
    pub pictures_dir: Option<PathBuf>,
    /// Draw in this theme (`--theme`); `None`: as last time, else dark.
    pub theme: Option<crate::render::Theme>,
}

/// Why the window could not be opened.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// No display, or no graphics adapter for it.
    #[error(
        "cannot open a window: {0}; `versor render` draws pictures with no window and `versor record` needs no GPU"
    )]
    NoWindow(String),
    /// Saving the window screenshot failed.
    #[error("{0}")]
    Screenshot(String),
    /// The saved settings could not be forgotten.
    #[error("{0}")]
    Settings(String),
    /// The screenshot asked for cannot be taken (the window is too large to read back).
    #[error("{0}")]
    ScreenshotTooLarge(String),
    /// Ctrl-C or SIGTERM closed the window, as its close button would: the settings
    /// saved, `--frame-stats` printed.
    #[error("the window closed, its settings saved")]
    Interrupted,
}

/// What persists between runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Settings {
    /// The last scene as a scene file (TOML).
    scene_toml: Option<String>,
    /// The UI scale.
    ui_scale: f32,
    /// The light theme (for a bright room); absent from older settings.
    #[serde(default)]
    light: bool,
    /// What the last scene was loaded from (a preset, a scene, a file), so that F12
    /// names it and only the edits since; absent from older settings.
    #[serde(default)]
    source: Option<String>,
    /// The folder of slides the last window stepped through (`--scene FOLDER`);
    /// absent from older settings.
    #[serde(default)]
    lecture: Option<String>,
    /// A typed quaternion is x y z w (*scalar last*), as a scipy user keeps it; absent
    /// from older settings.
    #[serde(default)]
    quat_scalar_last: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self { scene_toml: None, ui_scale: 1.0, light: false, source: None, lecture: None, quat_scalar_last: false }
    }
}

impl Settings {
    /// The folder of slides to step through again in a window opened on the last
    /// scene, `source`: the one saved, while it still lists that scene's file among
    /// its slides.
    fn lecture_for(&self, source: &str) -> Option<String> {
        self.lecture.clone().filter(|f| SceneDoc::slide_files(f).is_ok_and(|files| files.iter().any(|s| s == source)))
    }
}

const SETTINGS_KEY: &str = "versor-settings";

/// The UI scales the window offers (`+`/`−`, *Settings → UI scale*): from half size
/// for a small screen to three times for the back of a hall.
const UI_SCALES: std::ops::RangeInclusive<f32> = 0.5..=3.0;

/// `scale` within [`UI_SCALES`], and 1 for one that is not a number (a settings file
/// edited by hand: a NaN zoom makes winit panic, and `f32::clamp` keeps NaN).
fn sane_ui_scale(scale: f32) -> f32 {
    if scale.is_nan() { 1.0 } else { scale.clamp(*UI_SCALES.start(), *UI_SCALES.end()) }
}

/// How often the window looks at the scene file it shows for a change.
pub const WATCH_INTERVAL: std::time::Duration = std::time::Duration::from_millis(500);

/// A file's modification time and length: what changes when it is saved.
type FileStamp = (std::time::SystemTime, u64);

fn file_stamp(path: &std::path::Path) -> Option<FileStamp> {
    let meta = std::fs::metadata(path).ok()?;
    Some((meta.modified().ok()?, meta.len()))
}

/// What a lecture's scene is called in the window: a preset's or a scene's name,
/// a scene file's name without its folder and `.toml` (by its name alone: the top
/// bar asks every frame).
#[must_use]
pub fn slide_name(source: &str) -> &str {
    let path = std::path::Path::new(source);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        path.file_stem().and_then(|s| s.to_str()).unwrap_or(source)
    } else {
        source
    }
}

/// The lecture with no folder of slides: the nine presets, by name.
fn presets_lecture() -> Vec<String> {
    scene::params::PRESETS.iter().map(|p| p.name.to_owned()).collect()
}

/// The scene file a window shows, and how it stood when last read.
#[derive(Debug)]
struct Watched {
    path: PathBuf,
    stamp: Option<FileStamp>,
}

impl Watched {
    /// Watches what `source` names if it is a scene file (not a scene, a preset or
    /// a pipe).
    fn of(source: &str) -> Option<Self> {
        SceneDoc::is_file(source).then(|| {
            let path = PathBuf::from(source);
            Self { stamp: file_stamp(&path), path }
        })
    }
}

/// Frame timing for `--frame-stats`.
#[derive(Debug, Default)]
struct Stats {
    last: Option<Instant>,
    frame_ms: Vec<f64>,
    rss_start_mib: Option<f64>,
}

/// The viewer's state. The panels edit it; its `eframe::App::ui` turns it into a picture.
pub struct VersorApp {
    /// The scene parameters being shown.
    pub doc: SceneDoc,
    /// What the scene was loaded from.
    pub source: String,
    scene: Scene,
    built: Option<(SceneDoc, f64, Option<usize>)>,
    generation: u64,
    /// Bumped when the scene is built afresh (not when only the highlight moves or
    /// only the hopf tube radius changed, which is set on the scene as built).
    pub content_generation: u64,
    // the hopf pattern's base points, kept with the scene built from them, and
    // reused while the pattern is the same (animated frames, pole and tube edits)
    bases: scene::HopfBases,
    // a gyro run integrated so far, continued by the next frame
    resume: scene::Resume,
    /// How many times the hopf base points were drawn (not reused).
    pub base_point_builds: u64,
    /// Why the last edit could not be shown, if it could not.
    pub param_error: Option<String>,
    // the scene file shown, read again when it changes
    watched: Option<Watched>,
    // what keys 1–9 and Page Down/Up step through (`ViewOptions::lecture_folder`)
    lecture: Vec<String>,
    // when the scene file and the lecture's folder were last looked at
    last_check: Instant,
    /// Why the scene file shown could not be read again after it changed (the last
    /// good picture is kept), until it is read.
    pub reload_error: Option<String>,
    // the window's title as last asked of the platform (it follows the scene's)
    window_title: String,
    /// Scene time (seconds).
    pub time: f64,
    /// Whether time runs.
    pub playing: bool,
    /// Playback speed.
    pub speed: f64,
    /// Wrap at the end of the scene's period instead of stopping.
    pub looping: bool,
    /// The main view's camera.
    pub orbit: OrbitCamera,
    /// Panels shown (H hides them).
    pub panels: bool,
    /// The key overlay (?).
    pub help: bool,
    /// The screen blanked to black (B or `.`, as a presenter's clicker blanks it), until
    /// the next key or click.
    pub blank: bool,
    /// UI scale (+ and −).
    pub ui_scale: f32,
    /// The colours of the picture and the panels (Settings, `--theme`).
    pub theme: Theme,
    /// Whether a change of the Euler sequence keeps the rotation (its angles
    /// converted to the new sequence) rather than the three angle values.
    pub keep_rotation: bool,
    typed_quat: String,
    /// The typed quaternion is x y z w (scalar last, as scipy's `as_quat()` and ROS
    /// write it) rather than w x y z.
    pub typed_quat_scalar_last: bool,
    typed_matrix: String,
    typed_other: String,
    /// What the third typed field reads: axis-angle, a rotation vector, MRP or a
    /// Gibbs vector ([`orientation::Typed::OTHERS`]).
    pub typed_other_kind: orientation::Typed,
    /// What the last typed rotation did (or why it was refused).
    pub typed_message: Option<String>,
    /// The hopf base point whose fiber is highlighted.
    pub hover: Option<usize>,
    dragging_point: Option<usize>,
    viewport: Option<viewport::Viewport>,
    render_error: Option<String>,
    /// The last status line (screenshots saved, presets loaded).
    pub status: Option<String>,
    options: ViewOptions,
    frames: u64,
    stats: Stats,
    screenshot_rx: Option<mpsc::Receiver<Arc<egui::ColorImage>>>,
    // why a scripted run failed, handed to `run` (shared: eframe owns the app)
    exit_error: Arc<Mutex<Option<AppError>>>,
    /// Whether the window was told to close on Ctrl-C or SIGTERM.
    closing: bool,
    pick_cache: pick::Cache,
    /// Width / height of the picture last shown.
    aspect: f64,
    /// The camera is reset once the picture's size is known.
    fit_pending: bool,
    /// The picture's aspect and the orbit of the last fit: while the camera is still
    /// there, a picture of another shape (the window resized, panels shown or
    /// hidden) is fitted again, and a scene whose own camera moved is seen from
    /// there. The first frames of a window can be of another size than the one it
    /// settles at.
    fitted: Option<(f64, OrbitCamera)>,
    /// The picture's size in pixels last frame.
    pub picture_px: (u32, u32),
    /// The graphics adapter, in words.
    adapter: String,
    /// Whether it is a software rasterizer (big scenes are then slow to draw).
    software_adapter: bool,
    /// Where the labels stood last frame, so that an animated rig's labels keep their
    /// places (a cell: they are drawn from `&self`).
    labels_memory: std::cell::RefCell<crate::render::labels::Memory>,
    /// The texts the last frame wrote over the picture, and where (see
    /// [`VersorApp::overlay_text`]).
    overlay_text: std::cell::RefCell<Vec<(Overlaid, String, egui::Rect)>>,
}

/// What a text that the window writes over the picture is (see
/// [`VersorApp::overlay_text`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Overlaid {
    /// A view's title.
    Title,
    /// A line of the notes along the bottom (the hovered fiber's base point among
    /// them).
    Note,
    /// One of the scene's labels.
    Label,
    /// An inset view's frame (its title the text), which holds that view's labels and
    /// none of the main view's.
    Inset,
}

impl VersorApp {
    /// The app with `options`, on eframe's wgpu device when there is one (there is
    /// none under a test harness without a renderer: the picture then says so).
    pub fn new(cc: &eframe::CreationContext<'_>, mut options: ViewOptions) -> Self {
        let saved: Settings = if options.reset_settings {
            Settings::default()
        } else {
            cc.storage.and_then(|s| eframe::get_value(s, SETTINGS_KEY)).unwrap_or_default()
        };
        let (doc, source) = match &options.doc {
            Some(d) => (d.clone(), options.source.clone()),
            None => saved
                .scene_toml
                .as_deref()
                .and_then(|t| SceneDoc::from_toml(t, "settings").ok())
                .map(|d| {
                    // the source saved with it while it still loads that scene, else the
                    // scene's name (never a pipe, which would be read again: versor
                    // saves none, a settings file edited by hand may name one)
                    let s = saved
                        .source
                        .clone()
                        .filter(|s| !SceneDoc::reads_once(s))
                        .filter(|s| SceneDoc::load(s).is_ok_and(|from| from.scene == d.scene))
                        .unwrap_or_else(|| d.scene.as_str().to_owned());
                    (d, s)
                })
                .unwrap_or_else(|| (default_doc(), "nested-tori".to_owned())),
        };
        // (the last window's lecture, with its last scene)
        if options.doc.is_none() && options.lecture_folder.is_none() {
            options.lecture_folder = saved.lecture_for(&source);
        }
        let mut viewport = cc.wgpu_render_state.as_ref().map(viewport::Viewport::new);
        if let (Some(vp), Some(rs)) = (&mut viewport, &cc.wgpu_render_state) {
            // a scripted screenshot is of the full picture
            vp.rough_while_moving = !options.full_quality
                && options.screenshot.is_none()
                && rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
        }
        let mut stats = Stats::default();
        if options.frame_stats {
            stats.rss_start_mib = crate::process::memory_mib("VmRSS");
        }
        let ui_scale = sane_ui_scale(saved.ui_scale);
        cc.egui_ctx.set_zoom_factor(ui_scale);
        let theme = options.theme.unwrap_or(if saved.light { Theme::Light } else { Theme::Dark });
        cc.egui_ctx.set_visuals(visuals(theme));
        cc.egui_ctx.set_fonts(fonts());
        // (a moment asked for, on the command line or in the scene file, is shown paused)
        let time = options.time.or(doc.time_s).unwrap_or(0.0);
        let playing = options.time.is_none() && doc.time_s.is_none();
        let scene = scene::build(&doc, time);
        let orbit = OrbitCamera::from_camera(&crate::render::Camera::for_view(&scene.views[0]));
        let watched = Watched::of(&source);
        // (a folder with no slides yet: none, until Ctrl+S saves the first there)
        let lecture = options
            .lecture_folder
            .as_deref()
            .map_or_else(presets_lecture, |f| SceneDoc::slide_files(f).unwrap_or_default());
        let status = options
            .lecture_folder
            .as_deref()
            .filter(|_| lecture.is_empty())
            .map(|f| format!("{f}: no slides yet: Ctrl+S saves the view as the first"));
        Self {
            doc,
            source,
            scene,
            built: None,
            generation: 0,
            content_generation: 0,
            bases: scene::HopfBases::default(),
            resume: scene::Resume::default(),
            base_point_builds: 0,
            param_error: None,
            watched,
            lecture,
            last_check: Instant::now(),
            reload_error: None,
            window_title: String::new(),
            time,
            playing,
            speed: 1.0,
            looping: true,
            orbit,
            panels: !options.hide_panels,
            help: false,
            blank: false,
            ui_scale,
            theme,
            keep_rotation: true,
            typed_quat: String::new(),
            typed_quat_scalar_last: saved.quat_scalar_last,
            typed_matrix: String::new(),
            typed_other: String::new(),
            typed_other_kind: orientation::Typed::AxisAngle,
            typed_message: None,
            hover: None,
            dragging_point: None,
            viewport,
            render_error: None,
            status,
            options,
            frames: 0,
            stats,
            screenshot_rx: None,
            exit_error: Arc::default(),
            closing: false,
            pick_cache: pick::Cache::default(),
            aspect: 16.0 / 9.0,
            fit_pending: true,
            fitted: None,
            picture_px: (0, 0),
            labels_memory: std::cell::RefCell::default(),
            overlay_text: std::cell::RefCell::default(),
            adapter: cc
                .wgpu_render_state
                .as_ref()
                .map_or_else(|| "no renderer".to_owned(), |rs| crate::render::gpu::describe(&rs.adapter.get_info())),
            software_adapter: cc
                .wgpu_render_state
                .as_ref()
                .is_some_and(|rs| rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu),
        }
    }

    /// The scene as last built.
    #[must_use]
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The window's title: the title of the scene shown, and versor's name (`Gimbal
    /// lock in yaw, pitch, roll - versor`; an ASCII dash, since X's older title
    /// property, which some window managers still read, is not UTF-8).
    #[must_use]
    pub fn window_title(&self) -> &str {
        &self.window_title
    }

    /// The graphics adapter drawing the picture, in words (as `--frame-stats` names
    /// it), or "no renderer".
    #[must_use]
    pub fn adapter(&self) -> &str {
        &self.adapter
    }

    /// What [`VersorApp::window_title`] becomes for the scene as last built.
    fn window_title_for_scene(&self) -> String {
        // (one line for a task bar: a title's line ends and escapes as text)
        format!("{} - versor", crate::text::printable(&self.scene.title.replace('\n', " ")))
    }

    /// The lecture's scenes in order, what keys 1–9 and Page Down/Up load: the
    /// presets, or the slides of `versor view --scene FOLDER`.
    #[must_use]
    pub fn lecture(&self) -> &[String] {
        &self.lecture
    }

    /// Whether the lecture is a folder's slides rather than the presets.
    #[must_use]
    pub fn lecture_is_slides(&self) -> bool {
        self.options.lecture_folder.is_some()
    }

    /// Lists the lecture's folder again (a slide added, removed or renamed since);
    /// one that can no longer be listed keeps the last list.
    pub fn refresh_lecture(&mut self) {
        if let Some(files) = self.options.lecture_folder.as_deref().and_then(|f| SceneDoc::slide_files(f).ok()) {
            self.lecture = files;
        }
    }

    /// Loads a scene by name, preset or file (as `--scene` takes it), resetting time
    /// and the camera.
    pub fn load(&mut self, name: &str) -> Result<(), String> {
        let doc = SceneDoc::load(name).map_err(|e| e.0)?;
        self.set_doc(doc, name);
        Ok(())
    }

    /// Shows `doc`, resetting time and the camera.
    pub fn set_doc(&mut self, doc: SceneDoc, source: &str) {
        // (a scene file's moment shown paused, as `--time` does)
        self.time = doc.time_s.unwrap_or(0.0);
        self.playing = doc.time_s.is_none();
        self.doc = doc;
        self.source = source.to_owned();
        self.hover = None;
        self.param_error = None;
        self.rebuild();
        self.reset_camera();
        self.fit_pending = true;
        self.status = Some(format!("loaded {source}"));
        self.watched = Watched::of(source);
        self.reload_error = None;
    }

    /// Reads the scene file shown again if it changed on disk since it was read
    /// (its modification time or length), so that a scene file being written in an
    /// editor is seen as it is saved: the window checks every [`WATCH_INTERVAL`].
    /// The parameters are the file's (with the `--set`s given with it); the time
    /// stays, and so does a camera that was moved (one that was not follows the
    /// file's `[camera]`, as after any edit), unless the file names another scene,
    /// which is then loaded afresh. A file that does not load keeps the last good
    /// picture and says why (in [`VersorApp::reload_error`], on the picture and on
    /// stderr) until it loads. Returns whether the scene was read again.
    pub fn check_scene_file(&mut self) -> bool {
        let Some(w) = &mut self.watched else { return false };
        let stamp = file_stamp(&w.path);
        if stamp == w.stamp {
            return false;
        }
        w.stamp = stamp;
        let source = self.source.clone();
        let sets: &[String] = if source == self.options.source { &self.options.sets } else { &[] };
        // (a file become a pipe would hold the window until something wrote to it)
        let loaded = if std::path::Path::new(&source).exists() && !SceneDoc::is_file(&source) {
            Err(scene::params::ParamError(format!("{source}: no longer a regular file")))
        } else {
            // (checked as it is read: a file's bounds, and each --set's)
            SceneDoc::load_with(&source, sets)
        };
        match loaded {
            Ok(doc) if doc.scene == self.doc.scene => {
                // (a moment the file now names, shown paused; else the time runs on)
                if doc.time_s != self.doc.time_s
                    && let Some(t) = doc.time_s
                {
                    self.time = t;
                    self.playing = false;
                }
                self.doc = doc;
                self.reload_error = None;
                self.status = Some(format!("read {source} again"));
                crate::say!("read {source} again");
            }
            Ok(doc) => {
                self.set_doc(doc, &source);
                crate::say!("read {source} again: a {} scene", self.doc.scene.as_str());
            }
            Err(e) => {
                crate::say!("{}: kept the last picture", e.0);
                self.status = Some(format!("{source} did not load: the last picture is kept"));
                self.reload_error = Some(e.0);
            }
        }
        true
    }

    /// Takes egui's own zoom (Ctrl with `+`, `−` or `0`, as in a browser) as the UI
    /// scale, within [`UI_SCALES`], so that the slider shows it, `+`/`−` go on from
    /// it and the settings keep it (it had gone its own way: the UI at 2.3 with the
    /// slider and the next run at 1.1, and down to egui's 0.2).
    fn follow_zoom(&mut self, ctx: &egui::Context) {
        let zoom = ctx.zoom_factor();
        if zoom != self.ui_scale {
            self.ui_scale = sane_ui_scale(zoom);
            if self.ui_scale != zoom {
                ctx.set_zoom_factor(self.ui_scale);
            }
        }
    }

    /// Puts the camera back where the scene's main view asks for it (on a narrow
    /// picture the layout draws it smaller, as `versor render` does: see
    /// [`crate::render::Layout`]).
    pub fn reset_camera(&mut self) {
        let orbit = OrbitCamera::from_camera(&crate::render::Camera::for_view(&self.scene.views[0]));
        self.orbit = orbit;
        self.fitted = Some((self.aspect, orbit));
    }

    /// Rebuilds the scene if its parameters, its time (for an animated scene) or the
    /// highlight changed since the last build. Invalid parameters keep the last
    /// good picture and say why.
    fn rebuild(&mut self) {
        if let Err(e) = self.doc.validate() {
            self.param_error = Some(e.0);
            return;
        }
        self.param_error = None;
        let hopf = self.doc.scene == scene::SceneName::Hopf;
        let (content_changed, hover_changed, tube_only, same_bases) = match &self.built {
            None => (true, true, false, false),
            Some((doc, t, hover)) => {
                let time_moved = self.scene.animated && *t != self.time;
                let same_scene = doc.scene == self.doc.scene;
                // the one edit that moves nothing: set on the scene as built
                let tube_only = hopf && same_scene && !time_moved && {
                    let mut d = doc.clone();
                    d.hopf.tube_radius = self.doc.hopf.tube_radius;
                    d == self.doc && doc.hopf.tube_radius != self.doc.hopf.tube_radius
                };
                let same_bases = hopf && same_scene && scene::hopf_same_base_points(&doc.hopf, &self.doc.hopf);
                (*doc != self.doc || time_moved, *hover != self.hover, tube_only, same_bases)
            }
        };
        if !content_changed && !hover_changed {
            return;
        }
        if tube_only {
            scene::remove_hopf_highlight(&mut self.scene);
            scene::set_hopf_tube_radius(&mut self.scene, self.doc.hopf.tube_radius);
        } else if content_changed {
            self.content_generation += 1;
            if hopf && !same_bases {
                self.bases = scene::HopfBases::new(&self.doc.hopf);
                self.base_point_builds += 1;
            } else if !hopf {
                self.bases = scene::HopfBases::default();
            }
            self.scene = self.resume.build(&self.doc, self.time, hopf.then_some(&self.bases));
        } else {
            // only the hover moved: swap the highlight, keep the rest of the scene
            scene::remove_hopf_highlight(&mut self.scene);
        }
        // (a fiber kept lit is lit already: drawn twice, its hidden part showed twice as
        // strong)
        if hopf && let Some(b) = self.lit_by_pointer() {
            scene::add_hopf_highlight(&mut self.scene, &self.doc.hopf, self.time, b);
        }
        self.built = Some((self.doc.clone(), self.time, self.hover));
        self.generation += 1;
    }

    /// How often the picture was drawn so far, in full and rough, and whether the
    /// one shown now is the rough one (zeros without a renderer).
    #[must_use]
    pub fn picture_draws(&self) -> (u64, u64, bool) {
        self.viewport.as_ref().map_or((0, 0, false), |v| (v.draws, v.rough_draws, v.showing_rough))
    }

    /// The views' titles, the lines of notes, the scene's labels and the insets' frames
    /// that the last frame drew over the picture, each with what it is and the
    /// rectangle it took, in window points.
    #[must_use]
    pub fn overlay_text(&self) -> Vec<(Overlaid, String, egui::Rect)> {
        self.overlay_text.borrow().clone()
    }

    /// Samples a pixel of the rough picture last drawn, if one was: one for scenes
    /// of [`ROUGH_ONE_SAMPLE_FROM`] circles or more, 4 for smaller ones.
    #[must_use]
    pub fn rough_samples(&self) -> Option<u32> {
        self.viewport.as_ref().and_then(viewport::Viewport::rough_samples)
    }

    /// The level of detail ([`crate::render::Renderer::detail`]) of the rough picture
    /// last drawn, if one was: [`ROUGH_DETAIL`] for scenes of
    /// [`ROUGH_ONE_SAMPLE_FROM`] circles or more, [`SMOOTH_ROUGH_DETAIL`] for smaller
    /// ones.
    #[must_use]
    pub fn rough_detail(&self) -> Option<f64> {
        self.viewport.as_ref().and_then(viewport::Viewport::rough_detail)
    }

    /// Whether the rough picture, taking one sample a pixel, splats its thin fibers
    /// and small points (see [`crate::render::Renderer::splatting`]).
    #[must_use]
    pub fn rough_splats(&self) -> bool {
        self.viewport.as_ref().is_some_and(viewport::Viewport::rough_splats)
    }

    /// Whether a picture that keeps changing is drawn rough until it holds still (on
    /// by default on a software renderer; a setting in the panel).
    pub fn set_rough_while_moving(&mut self, on: bool) {
        if let Some(v) = &mut self.viewport {
            v.rough_while_moving = on;
        }
    }

    fn advance_time(&mut self, dt: f64) {
        if !self.playing || !self.scene.animated {
            return;
        }
        self.time += dt * self.speed;
        let period = self.scene.period_secs;
        if period > 0.0 && self.time > period {
            if self.looping {
                self.time = self.time.rem_euclid(period);
            } else {
                self.time = period;
                self.playing = false;
            }
        }
    }

    /// What is kept for the next run. A scene file's and a lecture folder's paths are
    /// kept whole (made absolute, links left as they are): kept as typed
    /// (`talk/01-link.toml`), `versor` run from another folder, or from a launcher,
    /// found neither and opened the scene without its lecture.
    fn settings(&self) -> Settings {
        let whole = |p: &str| std::path::absolute(p).ok().and_then(|a| a.to_str().map(str::to_owned));
        let source = if SceneDoc::is_file(&self.source) { whole(&self.source) } else { None };
        Settings {
            scene_toml: toml::to_string(&self.doc).ok(),
            ui_scale: self.ui_scale,
            light: self.theme == Theme::Light,
            source: source.or_else(|| Some(self.source.clone())),
            lecture: self.options.lecture_folder.as_deref().map(|f| whole(f).unwrap_or_else(|| f.to_owned())),
            quat_scalar_last: self.typed_quat_scalar_last,
        }
    }

    /// Forgets the saved settings: default scene, UI scale and theme.
    pub fn reset_settings(&mut self, ctx: &egui::Context) {
        self.ui_scale = 1.0;
        ctx.set_zoom_factor(1.0);
        self.set_theme(ctx, Theme::Dark);
        self.typed_quat_scalar_last = false;
        self.options.lecture_folder = None;
        self.lecture = presets_lecture();
        self.set_doc(default_doc(), "nested-tori");
        self.status = Some("settings reset".to_owned());
    }

    /// Draws the picture and the panels in `theme` from the next frame on.
    pub fn set_theme(&mut self, ctx: &egui::Context, theme: Theme) {
        self.theme = theme;
        ctx.set_visuals(visuals(theme));
    }

    /// The base point whose fiber the pointer lights, unless `hopf.highlight` keeps
    /// it lit already.
    fn lit_by_pointer(&self) -> Option<glam::DVec3> {
        self.hover.and_then(|k| self.bases.points().get(k)).copied().filter(|b| self.kept_lit(*b).is_none())
    }

    /// Where the fiber over `base` is in the list `hopf.highlight` keeps lit.
    pub(super) fn kept_lit(&self, base: glam::DVec3) -> Option<usize> {
        let b = base.normalize();
        self.doc.hopf.highlight.iter().position(|p| (glam::DVec3::from_array(*p).normalize() - b).length() < 1e-9)
    }

    /// The flags with which `versor render --scene SOURCE` (the scene, preset or
    /// file the window loaded, [`VersorApp::source`]) draws the picture shown now:
    /// its camera and time, and a `--set` for each parameter edited since it was
    /// loaded and for the fibers lit, e.g. `--camera 20.0,30.0,9.00 --time 3.38
    /// --set gimbal.period_s=16.0`; a camera panned off what the loaded scene looks
    /// at adds `--set camera.target=[X,Y,Z]`.
    #[must_use]
    pub fn render_flags(&self) -> String {
        let o = &self.orbit;
        let az = o.azimuth_deg();
        let time = format!("{:.3}", self.time);
        let time = time.trim_end_matches('0').trim_end_matches('.');
        let mut flags = format!("--camera {az:.1},{:.1},{:.2} --time {time}", o.elevation_rad.to_degrees(), o.distance);
        if self.theme != Theme::Dark {
            flags.push_str(&format!(" --theme {}", self.theme));
        }
        // the parameters edited since the scene was loaded, and the fibers lit (those
        // the scene names and the one under the pointer, to a millionth)
        let shown = self.view_as_doc();
        let loaded_doc = SceneDoc::load(&self.source)
            .ok()
            .filter(|d| d.scene == shown.scene)
            .or_else(|| SceneDoc::load(shown.scene.as_str()).ok());
        let loaded = loaded_doc.as_ref().map(SceneDoc::parameters).unwrap_or_default();
        for (key, value) in shown.parameters() {
            if !loaded.iter().any(|(k, v)| *k == key && *v == value) {
                // (a list as one word, where TOML writes it with spaces)
                let value = if value.starts_with('[') { value.replace(", ", ",") } else { value };
                let set = crate::text::shell_word(&format!("{}.{key}={value}", shown.scene.as_str()));
                flags.push_str(&format!(" --set {set}"));
            }
        }
        // (a target the loaded scene does not give: a pan, or a --set of its own)
        let target_of = |d: Option<&SceneDoc>| d.and_then(|d| d.camera).and_then(|c| c.target);
        if self.panned() || target_of(Some(&self.doc)) != target_of(loaded_doc.as_ref()) {
            let [x, y, z] = o.target.to_array().map(|x| crate::text::fixed(x, 4, false));
            flags.push_str(&format!(" --set {}", crate::text::shell_word(&format!("camera.target=[{x},{y},{z}]"))));
        }
        flags
    }

    /// Whether the camera was panned off what the scene looks at.
    fn panned(&self) -> bool {
        self.scene.views.first().is_some_and(|v| (self.orbit.target - v.target).length() > 1e-9)
    }

    /// The scene shown as a scene file would give it: its parameters (the points of
    /// the fibers and those lit to a millionth), the fibers lit (those the scene
    /// names and the one under the pointer), the moment shown as
    /// `time_s` (of a scene that moves), and the camera as it is now as `[camera]`
    /// (its `target` where it was panned, or where the scene's file set one).
    #[must_use]
    pub fn view_as_doc(&self) -> SceneDoc {
        let mut doc = self.doc.clone();
        if doc.scene == scene::SceneName::Hopf {
            let round = |p: [f64; 3]| p.map(|x| (x * 1e6).round() / 1e6);
            doc.hopf.highlight.extend(self.lit_by_pointer().map(|b| b.to_array()));
            doc.hopf.highlight = doc.hopf.highlight.iter().map(|p| round(*p)).collect();
            // (and the points clicked or dragged on S², which come to 16 digits)
            doc.hopf.points = doc.hopf.points.iter().map(|p| round(*p)).collect();
        }
        let o = &self.orbit;
        let round = |x: f64, places: i32| (x * 10f64.powi(places)).round() / 10f64.powi(places);
        // the moment shown, of a scene that moves
        doc.time_s = self.scene.animated.then(|| round(self.time, 3));
        // (within the bounds a scene file is held to, so that it loads)
        let (near, far) = scene::params::bounds::CAMERA_DISTANCE;
        let max_el = scene::params::bounds::CAMERA_ELEVATION_DEG;
        doc.camera = Some(scene::params::CameraSpec {
            azimuth_deg: Some(round(o.azimuth_deg(), 2)),
            elevation_deg: Some(round(o.elevation_rad.to_degrees(), 2).clamp(-max_el, max_el)),
            distance: Some(round(o.distance, 3).clamp(near, far)),
            target: (self.panned() || self.doc.camera.is_some_and(|c| c.target.is_some()))
                .then(|| o.target.to_array().map(|x| round(x, 4))),
        });
        doc
    }

    /// The first `versor-SCENE-N.EXT` not there yet in `dir` (the current folder for
    /// `None`).
    fn next_free_name(&self, dir: Option<&std::path::Path>, ext: &str) -> PathBuf {
        let at = |name: String| dir.map_or_else(|| PathBuf::from(&name), |d| d.join(&name));
        (1..10_000)
            .map(|n| at(format!("versor-{}-{n:03}.{ext}", self.doc.scene.as_str())))
            .find(|p| !p.exists())
            .unwrap_or_else(|| at(format!("versor-{}.{ext}", self.doc.scene.as_str())))
    }

    /// Saves the view as a scene file, `versor-SCENE-N.toml`
    /// ([`VersorApp::view_as_doc`]), and says how to open it again: into the folder of
    /// the slides shown, where it is one of the lecture's slides at once (the last
    /// after numbered ones, by its name), else beside F12's pictures.
    pub fn save_scene_file(&mut self) {
        let dir = self.options.lecture_folder.as_ref().map(PathBuf::from).or_else(|| self.options.pictures_dir.clone());
        let path = self.next_free_name(dir.as_deref(), "toml");
        let again = format!("versor view --scene {}", crate::text::shell_word(&path.to_string_lossy()));
        let header =
            format!("{}, saved from the window (from {}).\n{again} opens it again.", self.scene.title, self.source);
        let text = self.view_as_doc().to_scene_file(&header);
        let written = crate::output::AtomicFile::create(&path)
            .and_then(|f| {
                std::fs::write(f.path(), &text)?;
                f.commit()
            })
            .map_err(|e| e.to_string());
        self.status = Some(match written {
            Ok(()) => {
                crate::say!("saved {}; {again} opens it again", path.display());
                format!("saved {}", path.display())
            }
            Err(e) => format!("saving the scene file failed: {e}"),
        });
    }

    /// Saves what the picture shows through the same path as `versor render`, as
    /// `versor-SCENE-N.png` in the current folder, and says where.
    fn save_picture(&mut self, frame: &eframe::Frame, size: (u32, u32)) {
        let (Some(rs), Some(vp)) = (frame.wgpu_render_state(), &self.viewport) else {
            self.status = Some("no GPU: use `versor render` to make pictures".to_owned());
            return;
        };
        let path = self.next_free_name(self.options.pictures_dir.as_deref(), "png");
        let camera = self.orbit.to_camera();
        let result = vp
            .render_image(rs, &self.scene, &camera, size.0.max(1), size.1.max(1))
            .map_err(|e| e.to_string())
            .and_then(|mut img| {
                crate::render::labels::draw(&mut img, &self.scene, &camera, self.theme, None);
                save_png_atomically(&path, &img)
            });
        self.status = Some(match result {
            Ok(()) => {
                // how to draw it again with `versor render` (say, at another size, or
                // as an animation from here)
                crate::say!(
                    "saved {}; the same view: versor render --scene {} {}",
                    path.display(),
                    crate::text::shell_word(&self.source),
                    self.render_flags()
                );
                format!("saved {}", path.display())
            }
            Err(e) => format!("screenshot failed: {e}"),
        });
    }

    /// Ends a run of `--exit-after-frames`, taking the `--screenshot` first (read
    /// back through a buffer of at most `max_readback` bytes).
    fn finish_scripted_run(&mut self, ctx: &egui::Context, max_readback: u64) {
        let Some(n) = self.options.exit_after_frames else { return };
        if let Some(rx) = &self.screenshot_rx {
            if let Ok(img) = rx.try_recv() {
                if let Some(path) = &self.options.screenshot {
                    let rgba = image::RgbaImage::from_raw(
                        img.size[0] as u32,
                        img.size[1] as u32,
                        img.pixels.iter().flat_map(|c| c.to_array()).collect(),
                    );
                    match rgba
                        .ok_or_else(|| format!("{}: bad screenshot size", path.display()))
                        .and_then(|i| save_png_atomically(path, &i))
                    {
                        Ok(()) => crate::say!("saved {}", path.display()),
                        Err(e) => *lock(&self.exit_error) = Some(AppError::Screenshot(e)),
                    }
                }
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            return;
        }
        if self.frames >= n {
            // egui reads the window back in one buffer, and panics when the device
            // cannot make one that large
            let ppp = ctx.pixels_per_point();
            let r = ctx.content_rect();
            let (w, h) = ((r.width() * ppp).round() as u32, (r.height() * ppp).round() as u32);
            let bytes = u64::from(crate::render::offscreen::padded_row_bytes(w)) * u64::from(h);
            if self.options.screenshot.is_some() && bytes > max_readback {
                *lock(&self.exit_error) = Some(AppError::ScreenshotTooLarge(format!(
                    "--screenshot: the window is {w}x{h} pixels, more than this device reads back at once ({} MiB); make it smaller, or use `versor render` (which reads in strips)",
                    max_readback >> 20
                )));
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            } else if self.options.screenshot.is_some() {
                let (tx, rx) = mpsc::channel();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(egui::ScreenshotCallback::new(move |img| {
                    let _ = tx.send(img);
                })));
                self.screenshot_rx = Some(rx);
            } else {
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
    }

    /// Closes the window once Ctrl-C or SIGTERM has arrived (see [`run`]).
    fn close_on_interrupt(&mut self, ctx: &egui::Context) {
        if crate::output::interrupted() && !self.closing {
            self.closing = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    fn print_stats(&self) {
        let mut ms = self.stats.frame_ms.clone();
        if ms.is_empty() {
            return;
        }
        ms.sort_by(f64::total_cmp);
        let mean = ms.iter().sum::<f64>() / ms.len() as f64;
        let adapter = &self.adapter;
        // (the rough picture's size each way, as a share of the picture's: half, or
        // down to a third for a big scene whose frames ran slow)
        let scales = match self.viewport.as_ref().and_then(|v| v.rough_scales) {
            Some((a, b)) if (b - a).abs() < 0.005 => format!(" at {a:.2} of the size"),
            Some((a, b)) => format!(" at {a:.2} to {b:.2} of the size"),
            None => String::new(),
        };
        crate::say!(
            "frames: {} ({} drawn in full, {} rough{scales}), frame time mean {mean:.2} ms ({:.1} fps), median {:.2} ms, p95 {:.2} ms, {} circles, picture {}x{} px ({adapter})",
            ms.len(),
            self.viewport.as_ref().map_or(0, |v| v.draws),
            self.viewport.as_ref().map_or(0, |v| v.rough_draws),
            1000.0 / mean,
            ms[ms.len() / 2],
            ms[(ms.len() * 95 / 100).min(ms.len() - 1)],
            self.scene.circle_count(),
            self.picture_px.0,
            self.picture_px.1,
        );
        if let (Some(a), Some(b)) = (self.stats.rss_start_mib, crate::process::memory_mib("VmRSS")) {
            crate::say!("resident memory: {a:.0} MiB at start, {b:.0} MiB at exit");
        }
    }
}

/// The default scene: the nested tori of the Hopf fibration.
fn default_doc() -> SceneDoc {
    SceneDoc::load("nested-tori").unwrap_or_else(|_| SceneDoc::new(scene::SceneName::Hopf))
}

/// Writes a PNG whole or not at all (through [`AtomicFile`](crate::output::AtomicFile));
/// the error names the file.
fn save_png_atomically(path: &std::path::Path, img: &image::RgbaImage) -> Result<(), String> {
    let file = crate::output::AtomicFile::create(path).map_err(|e| e.to_string())?;
    img.save_with_format(file.path(), image::ImageFormat::Png).map_err(|e| format!("{}: {e}", path.display()))?;
    file.commit().map_err(|e| e.to_string())
}

impl eframe::App for VersorApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.close_on_interrupt(&ctx);
        if self.frames == 0 {
            if self.options.fullscreen {
                ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(true));
            }
            if let Some([w, h]) = self.options.window_size {
                // eframe restores the last window size over the builder's; a size asked
                // for wins, in pixels whatever the UI scale (egui's sizes are points,
                // its zoom more pixels each: at UI scale 2, 1920×1080 was 3840×2160)
                let points = egui::vec2(w, h) / ctx.zoom_factor();
                ctx.send_viewport_cmd(egui::ViewportCommand::InnerSize(points));
            }
        }
        let now = Instant::now();
        if let Some(last) = self.stats.last {
            self.stats.frame_ms.push((now - last).as_secs_f64() * 1e3);
        }
        self.stats.last = Some(now);
        let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
        self.advance_time(dt);
        self.follow_zoom(&ctx);
        let screenshot_size = keys::handle(self, &ctx);
        if self.watched.is_some() || self.lecture_is_slides() {
            if self.last_check.elapsed() >= WATCH_INTERVAL {
                self.last_check = Instant::now();
                self.check_scene_file();
                self.refresh_lecture();
            }
            // (a still window draws no frames of its own)
            ctx.request_repaint_after(WATCH_INTERVAL);
        }
        self.rebuild();
        // (so that a lecturer's task bar, or a window list, names what is shown)
        let title = self.window_title_for_scene();
        if title != self.window_title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.window_title = title;
        }
        if self.blank {
            // black, all of it, until a key (keys::handle) or a click brings it back
            let black = egui::Frame::NONE.fill(egui::Color32::BLACK);
            egui::CentralPanel::no_frame().frame(black).show(ui, |ui| {
                if ui.allocate_rect(ui.max_rect(), egui::Sense::click()).clicked() {
                    self.blank = false;
                }
            });
        } else {
            // (first: under the panels, which are not filled; set once the picture's
            // place is known)
            let fill_at = ui.painter().add(egui::Shape::Noop);
            if self.panels {
                panels::top_bar(self, ui);
                panels::time_bar(self, ui);
                panels::side_panel(self, ui);
            }
            let (size, picture) = self.central(ui, frame);
            if screenshot_size {
                self.save_picture(frame, size);
            }
            let (all, color) = (ui.ctx().content_rect(), panel_fill(self.theme));
            if self.viewport.is_some() {
                let fill = viewport::PaintFill { color, hole: picture };
                ui.painter().set(fill_at, eframe::egui_wgpu::Callback::new_paint_callback(all, fill));
            } else {
                ui.painter().set(fill_at, egui::Shape::rect_filled(all, 0.0, color));
            }
        }
        if self.help {
            keys::overlay(self, &ctx);
        }
        self.frames += 1;
        let max_readback = frame.wgpu_render_state().map_or(u64::MAX, |rs| rs.device.limits().max_buffer_size);
        self.finish_scripted_run(&ctx, max_readback);
        if (self.playing && self.scene.animated) || self.options.exit_after_frames.is_some() || self.options.frame_stats
        {
            ctx.request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, SETTINGS_KEY, &self.settings());
    }

    fn on_exit(&mut self) {
        if self.options.frame_stats {
            self.print_stats();
        }
    }
}

impl VersorApp {
    /// The picture: draws the scene into the central panel and handles the mouse.
    /// Returns the picture's size in pixels and its place in points.
    fn central(&mut self, ui: &mut egui::Ui, frame: &eframe::Frame) -> ((u32, u32), egui::Rect) {
        let mut size_px = (1, 1);
        let mut picture = egui::Rect::NOTHING;
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let rect = ui.max_rect();
            picture = rect;
            let ppp = ui.ctx().pixels_per_point();
            // rounded as egui rounds a paint callback's viewport, so that the picture
            // covers it texel for pixel
            let px = |a: f32, b: f32| ((b * ppp).round() - (a * ppp).round()).max(1.0) as u32;
            size_px = (px(rect.min.x, rect.max.x), px(rect.min.y, rect.max.y));
            self.aspect = f64::from(size_px.0) / f64::from(size_px.1);
            self.picture_px = size_px;
            // (and while it is still there, it follows the scene's own camera when an
            // edit moves it: many random fibers stand it back)
            let own = OrbitCamera::from_camera(&crate::render::Camera::for_view(&self.scene.views[0]));
            let still_fitted = self.fitted.is_some_and(|(a, o)| o == self.orbit && (a != self.aspect || o != own));
            if std::mem::take(&mut self.fit_pending) || still_fitted {
                self.reset_camera();
                // the first fit only: the camera asked for on the command line
                if let Some((az, el, dist)) = self.options.camera.take() {
                    let cam = crate::render::Camera::for_view_from(&self.scene.views[0], az, el, dist);
                    self.orbit = OrbitCamera::from_camera(&cam);
                    self.fitted = None;
                }
            }
            let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
            let camera = self.orbit.to_camera();
            match (frame.wgpu_render_state(), &mut self.viewport) {
                (Some(rs), Some(vp)) => {
                    match vp.set_theme(self.theme).picture(rs, size_px, &self.scene, self.generation, &camera) {
                        Ok(picture) => {
                            self.render_error = None;
                            if vp.showing_rough {
                                // the full picture follows on the first frame it holds still
                                ui.ctx().request_repaint();
                            }
                            ui.painter().add(eframe::egui_wgpu::Callback::new_paint_callback(rect, picture));
                        }
                        Err(e) => self.render_error = Some(e.to_string()),
                    }
                }
                _ => self.render_error = Some("no GPU renderer in this window".to_owned()),
            }
            if let Some(e) = &self.render_error {
                ui.painter().rect_filled(rect, 0.0, egui::Color32::from_gray(40));
                ui.painter().text(
                    rect.center(),
                    egui::Align2::CENTER_CENTER,
                    e,
                    egui::FontId::proportional(16.0),
                    egui::Color32::LIGHT_RED,
                );
            }
            if let Some(e) = &self.reload_error {
                // (on the picture, where it is seen with the panels hidden too)
                let font = egui::FontId::proportional(14.0);
                let text = format!("{e}\n(the last picture is kept until the file loads)");
                let galley = ui.painter().layout(text, font, egui::Color32::LIGHT_RED, rect.width() - 24.0);
                let at = rect.left_bottom() + egui::vec2(12.0, -12.0 - galley.size().y);
                let back = egui::Rect::from_min_size(at, galley.size()).expand(6.0);
                ui.painter().rect_filled(back, 4.0, egui::Color32::from_black_alpha(200));
                ui.painter().galley(at, galley, egui::Color32::LIGHT_RED);
            }
            let layout = crate::render::Layout::new(&self.scene.views, size_px.0, size_px.1);
            // picking first: it brings the cache of base points up to date for the overlay
            pick::interact(self, ui, &response, rect, &layout, ppp);
            panels::overlay_labels(self, ui, rect, &layout, ppp);
        });
        (size_px, picture)
    }
}

/// The window's fonts: egui's own, with its monospace face (Hack) behind the
/// proportional one, which lacks arrows a description uses ("S¹ → S³ → S²",
/// "q ↦ l q r"): without it they were drawn as empty boxes.
#[must_use]
pub fn fonts() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        family.insert(1.min(family.len()), "Hack".to_owned());
    }
    fonts
}

/// The application id: the window class, and the name of the folder eframe keeps
/// the settings in (`~/.local/share/versor` on Linux).
const APP_ID: &str = "versor";
/// The file in that folder (eframe's).
const STORAGE_FILE: &str = "app.ron";

/// Removes the stored state at `path`; one that is not there is already forgotten.
///
/// # Errors
/// A file that is there but cannot be removed, in one line naming it.
pub fn forget_stored_state(path: &std::path::Path) -> Result<(), String> {
    match std::fs::remove_file(path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(format!("--reset-settings: cannot remove {}: {e}", path.display())),
    }
}

/// eframe's key for egui's memory in its stored state.
const EGUI_MEMORY_KEY: &str = "egui";

/// Mends the stored state at `path` where eframe would trust it to a panic: egui's
/// zoom factor, kept in egui's memory, sizes the window before the app exists, and
/// winit panics on a zoom of 0 or NaN, or one so large that the window's pixels
/// overflow (a settings file edited by hand). A zoom outside [`UI_SCALES`] is set
/// within them, or to 1 if it is not a number; the file is then written again (to a
/// temporary name, renamed). Everything else is left as it is: eframe checks the
/// window's own size and place, our settings are checked as they are read, and a
/// file it cannot read eframe ignores.
///
/// # Errors
/// A file that needs mending but cannot be written, in one line naming it.
fn mend_stored_state(path: &std::path::Path) -> Result<(), String> {
    use std::collections::HashMap;
    use std::io::Write;
    let Ok(text) = std::fs::read_to_string(path) else { return Ok(()) };
    let Ok(mut stored) = ron::from_str::<HashMap<String, String>>(&text) else { return Ok(()) };
    let Some(mut memory) = stored.get(EGUI_MEMORY_KEY).and_then(|m| ron::from_str::<egui::Memory>(m).ok()) else {
        return Ok(());
    };
    let zoom = memory.options.zoom_factor;
    if UI_SCALES.contains(&zoom) {
        return Ok(());
    }
    memory.options.zoom_factor = sane_ui_scale(zoom);
    let cannot = |e: &dyn std::fmt::Display| format!("{}: cannot mend the stored settings: {e}", path.display());
    stored.insert(EGUI_MEMORY_KEY.to_owned(), ron::ser::to_string(&memory).map_err(|e| cannot(&e))?);
    let text = ron::ser::to_string_pretty(&stored, ron::ser::PrettyConfig::default()).map_err(|e| cannot(&e))?;
    // (these errors name the file already)
    let io = |e: anyhow::Error| format!("cannot mend the stored settings: {e}");
    let out = crate::output::AtomicFile::create(path).map_err(io)?;
    out.file().and_then(|mut f| Ok(f.write_all(text.as_bytes())?)).map_err(io)?;
    out.commit().map_err(io)
}

/// Why eframe could not open the window, in a user's words: where no backend could
/// make a surface for it (`WGPU_BACKEND` naming one with no adapter here, or none at
/// all), wgpu says so with an empty map of each backend's error.
fn window_error(e: &eframe::Error) -> String {
    if let eframe::Error::Wgpu(eframe::egui_wgpu::WgpuError::CreateSurfaceError(_)) = e {
        return match std::env::var("WGPU_BACKEND") {
            Ok(v) => {
                crate::render::RenderError::NoBackend(v, "has no adapter that can draw on this display").to_string()
            }
            Err(_) => "no graphics adapter can draw on this display".to_owned(),
        };
    }
    // (a display named but not there: which one was asked for)
    if let eframe::Error::WinitEventLoop(_) = e {
        let named: Vec<String> = crate::process::DISPLAY_VARIABLES
            .into_iter()
            .filter_map(|v| std::env::var(v).ok().filter(|s| !s.is_empty()).map(|s| format!("{v}={s}")))
            .collect();
        if !named.is_empty() {
            return format!("no display answers at {} ({e})", named.join(", "));
        }
    }
    e.to_string()
}

/// Opens the window and runs until it is closed.
pub fn run(options: ViewOptions) -> Result<(), AppError> {
    if !crate::process::has_display() {
        return Err(AppError::NoWindow(
            "no display (none of DISPLAY, WAYLAND_DISPLAY and WAYLAND_SOCKET is set)".to_owned(),
        ));
    }
    crate::render::gpu::backends_from_env().map_err(|e| AppError::NoWindow(e.to_string()))?;
    let mut wgpu_options = eframe::egui_wgpu::WgpuConfiguration::default();
    if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) = &mut wgpu_options.wgpu_setup {
        setup.native_adapter_selector = Some(Arc::new(|adapters, surface| {
            let usable: Vec<wgpu::Adapter> =
                adapters.iter().filter(|a| surface.is_none_or(|s| a.is_surface_supported(s))).cloned().collect();
            crate::render::gpu::choose(usable).map_err(|e| e.to_string())
        }));
        // the renderer's limits, not egui's own (which on GL are WebGL2's: no
        // storage buffers, so no circles)
        setup.device_descriptor = Arc::new(|adapter| wgpu::DeviceDescriptor {
            label: Some("versor window"),
            required_limits: crate::render::gpu::required_limits(adapter),
            ..Default::default()
        });
    }
    if let Some(dir) = eframe::storage_dir(APP_ID) {
        let stored = dir.join(STORAGE_FILE);
        if options.reset_settings {
            // eframe restores the window's size, place and fullscreen from its own
            // file before the app exists: forgetting the settings forgets that too
            forget_stored_state(&stored)
        } else {
            mend_stored_state(&stored)
        }
        .map_err(AppError::Settings)?;
    }
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("versor")
            .with_app_id(APP_ID)
            .with_inner_size(options.window_size.unwrap_or([1280.0, 800.0]))
            .with_min_inner_size([320.0, 240.0]),
        renderer: eframe::Renderer::Wgpu,
        wgpu_options,
        ..Default::default()
    };
    let screenshot = options.screenshot.clone();
    let exit_error: Arc<Mutex<Option<AppError>>> = Arc::default();
    let shared = exit_error.clone();
    // Ctrl-C in the terminal a lecturer started it from closes the window as its close
    // button does, so that the settings of this run are kept (killed, the last half
    // minute's were lost); a second one kills it
    crate::output::stop_on_interrupt();
    let result = eframe::run_native(
        APP_ID,
        native,
        Box::new(move |cc| {
            wake_on_interrupt(cc.egui_ctx.clone());
            let mut app = VersorApp::new(cc, options);
            app.exit_error = shared;
            Ok(Box::new(app))
        }),
    );
    result.map_err(|e| AppError::NoWindow(window_error(&e)))?;
    if let Some(e) = lock(&exit_error).take() {
        return Err(e);
    }
    if crate::output::interrupted() {
        return Err(AppError::Interrupted);
    }
    if let Some(p) = screenshot
        && !p.is_file()
    {
        return Err(AppError::Screenshot(format!("{}: the window closed before a screenshot was taken", p.display())));
    }
    Ok(())
}

/// Asks `ctx` for a frame once Ctrl-C or SIGTERM has arrived, so that a still window,
/// which draws only on an event, sees it at once and closes (see
/// [`VersorApp::close_on_interrupt`]).
fn wake_on_interrupt(ctx: egui::Context) {
    let _ = std::thread::Builder::new().name("versor-interrupt".into()).spawn(move || {
        while !crate::output::interrupted() {
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        ctx.request_repaint();
    });
}

/// The value behind `m`, even if a thread panicked holding it (it is a plain option).
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// egui's look for `theme`: its dark or light visuals, with panels not filled (their
/// background is [`panel_fill`], painted once under everything by
/// [`viewport::PaintFill`]).
fn visuals(theme: Theme) -> egui::Visuals {
    let mut v = egui_visuals(theme);
    v.panel_fill = egui::Color32::TRANSPARENT;
    v
}

/// egui's own dark or light visuals.
fn egui_visuals(theme: Theme) -> egui::Visuals {
    match theme {
        Theme::Dark => egui::Visuals::dark(),
        Theme::Light => egui::Visuals::light(),
    }
}

/// The panels' background in `theme`: egui's panel fill.
pub(super) fn panel_fill(theme: Theme) -> egui::Color32 {
    egui_visuals(theme).panel_fill
}

#[cfg(test)]
mod tests {
    use super::{EGUI_MEMORY_KEY, Settings, mend_stored_state, sane_ui_scale};
    use std::collections::HashMap;

    #[test]
    fn a_ui_scale_out_of_reach_is_brought_within_it() {
        assert_eq!(sane_ui_scale(1.5), 1.5);
        assert_eq!(sane_ui_scale(f32::NAN), 1.0);
        assert_eq!(sane_ui_scale(f32::INFINITY), 3.0);
        assert_eq!(sane_ui_scale(0.0), 0.5);
        assert_eq!(sane_ui_scale(-2.0), 0.5);
    }

    /// A stored state as eframe writes it, with egui's memory at `zoom`.
    fn stored_with_zoom(zoom: f32) -> String {
        let mut memory = egui::Memory::default();
        memory.options.zoom_factor = zoom;
        let stored: HashMap<String, String> = [
            (EGUI_MEMORY_KEY.to_owned(), ron::ser::to_string(&memory).unwrap()),
            ("versor-settings".to_owned(), "(ui_scale:2.0)".to_owned()),
        ]
        .into();
        ron::ser::to_string_pretty(&stored, ron::ser::PrettyConfig::default()).unwrap()
    }

    fn stored_zoom(text: &str) -> f32 {
        let stored: HashMap<String, String> = ron::from_str(text).unwrap();
        ron::from_str::<egui::Memory>(&stored[EGUI_MEMORY_KEY]).unwrap().options.zoom_factor
    }

    #[test]
    fn a_stored_zoom_that_would_panic_winit_is_mended_and_the_rest_kept() {
        let dir = std::env::temp_dir().join(format!("versor-mend-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("app.ron");
        // (ron writes NaN and inf as such, and eframe reads them back)
        for (zoom, mended) in [(f32::NAN, 1.0), (0.0, 0.5), (1e9, 3.0), (f32::INFINITY, 3.0), (-1.0, 0.5)] {
            std::fs::write(&path, stored_with_zoom(zoom)).unwrap();
            mend_stored_state(&path).unwrap();
            let text = std::fs::read_to_string(&path).unwrap();
            assert_eq!(stored_zoom(&text), mended, "zoom {zoom}");
            let stored: HashMap<String, String> = ron::from_str(&text).unwrap();
            assert_eq!(stored["versor-settings"], "(ui_scale:2.0)");
        }
        // a sound one, a file eframe cannot read and none at all are left as they are
        for text in [stored_with_zoom(1.25), "not ron".to_owned(), "{\"egui\": \"(options:5)\"}".to_owned()] {
            std::fs::write(&path, &text).unwrap();
            mend_stored_state(&path).unwrap();
            assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
        }
        std::fs::remove_file(&path).unwrap();
        mend_stored_state(&path).unwrap();
        assert!(!path.exists());
        std::fs::remove_dir(&dir).unwrap();
    }

    #[test]
    fn settings_saved_before_the_theme_existed_still_load() {
        // (serde's defaults are the same in eframe's RON as in TOML)
        let old: Settings = toml::from_str("scene_toml = \"scene = 'hopf'\"\nui_scale = 1.5").unwrap();
        assert_eq!(
            old,
            Settings {
                scene_toml: Some("scene = 'hopf'".into()),
                ui_scale: 1.5,
                light: false,
                source: None,
                lecture: None,
                quat_scalar_last: false,
            }
        );
        let new: Settings = toml::from_str("ui_scale = 1.0\nlight = true").unwrap();
        assert!(new.light && new.scene_toml.is_none());
        // (and what the last scene was loaded from, from this version on)
        let with: Settings = toml::from_str("ui_scale = 1.0\nsource = 'hopf-link'").unwrap();
        assert_eq!(with.source.as_deref(), Some("hopf-link"));
    }

    #[test]
    fn the_last_lecture_is_stepped_through_again_while_it_still_holds_the_last_scene() {
        let saved = Settings { lecture: Some("assets".into()), ..Settings::default() };
        assert_eq!(saved.lecture_for("assets/hopf-link.toml").as_deref(), Some("assets"));
        // a scene loaded since from elsewhere, or a folder gone: the presets
        assert_eq!(saved.lecture_for("hopf-link"), None);
        assert_eq!(saved.lecture_for("tests/data/x.toml"), None);
        let gone = Settings { lecture: Some("no/such/folder".into()), ..Settings::default() };
        assert_eq!(gone.lecture_for("no/such/folder/a.toml"), None);
    }
}
