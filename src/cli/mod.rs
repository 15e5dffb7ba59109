//! The command line: `versor` (the window), `view`, `convert`, `scenes`, `record`
//! and `render`.
//!
//! Errors a person can fix (a bad flag, a bad row, a missing folder) are
//! [`UserError`]s: one line on stderr and exit code 2. Anything else is exit 1.
//!
//! Here: the arguments and their checks, `view`, and what the commands share (a
//! folder of slides, a camera, output written whole). Each other command's work is
//! in a module of its own.

mod conversion;
mod record;
mod render;
mod scenes;

use conversion::run_convert;
pub use record::MAX_RECORD_POINTS;
use record::run_record;
use render::run_render;
use scenes::scene_file;
pub use scenes::{scene_listing, scenes_listing, slides_listing};

use crate::convert::{self, Converter, Kind};
use anyhow::Context as _;
use clap::{Parser, Subcommand};
use std::io::{self, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};

pub use crate::output::{AtomicFile, Interrupted, UserError, user_error};
use crate::output::{check_interrupt, interrupted, stop_on_interrupt};
use crate::text::{count, short_number as short};

/// versor: make 3D rotations visible. With no command, opens the window.
#[derive(Debug, Parser)]
#[command(name = "versor", version, about, long_about = None)]
pub struct Cli {
    /// What to do (default: open the window on the last or the default scene).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// A usage error from parsing the command line `args`, as the one line versor prints:
/// clap's message with its tips ([`crate::text::one_line_usage_error`]), and where an
/// option was given before any command (`versor --scene hopf`), which commands take
/// it, or where a `--set`'s value was given apart (`--set hopf.count 100`), how to join
/// it.
///
/// ```
/// use clap::Parser;
/// let args = ["versor", "--scene", "hopf"];
/// let e = versor::cli::Cli::try_parse_from(args).unwrap_err();
/// assert_eq!(
///     versor::cli::usage_error(&e, &args),
///     "error: unexpected argument '--scene' found (tip: the window's options follow `view`: \
///      `versor view --scene …`; `versor record` and `versor render` take it too); try '--help'"
/// );
/// let args = ["versor", "render", "--set", "hopf.count", "100", "-o", "x.png"];
/// let e = versor::cli::Cli::try_parse_from(args).unwrap_err();
/// assert!(versor::cli::usage_error(&e, &args).contains("(tip: `--set hopf.count=100`: SCENE.KEY=VALUE is one word)"));
/// ```
#[must_use]
pub fn usage_error(e: &clap::Error, args: &[impl AsRef<str>]) -> String {
    let rendered = e.render().to_string();
    let tip = unknown_argument(e).and_then(|arg| command_tip(arg, &rendered).or_else(|| set_apart_tip(arg, args)));
    crate::text::one_line_usage_error(&rendered, tip.as_slice())
}

/// The argument clap did not expect, for an error that is one.
fn unknown_argument(e: &clap::Error) -> Option<&str> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    match (e.kind(), e.get(ContextKind::InvalidArg)) {
        (ErrorKind::UnknownArgument, Some(ContextValue::String(arg))) => Some(arg),
        _ => None,
    }
}

/// How to join a `--set` whose VALUE was given as the next argument (`--set hopf.count
/// 100`, which clap finds as an unexpected `100`, `stray`), as a tip.
fn set_apart_tip(stray: &str, args: &[impl AsRef<str>]) -> Option<String> {
    let args: Vec<&str> = args.iter().map(AsRef::as_ref).collect();
    args.windows(3).find_map(|w| {
        (w[0] == "--set" && !w[1].contains('=') && w[2] == stray)
            .then(|| format!("`--set {}={stray}`: SCENE.KEY=VALUE is one word", w[1].trim()))
    })
}

/// Which commands take `arg`, the option clap found before any command (its
/// `rendered` error's usage is the top level's), as a tip.
fn command_tip(arg: &str, rendered: &str) -> Option<String> {
    use clap::CommandFactory;
    // an option of a command, given after it, is the command's own error
    if !rendered.contains("Usage: versor [COMMAND]") {
        return None;
    }
    let flag = arg.split_once('=').map_or(arg, |(f, _)| f);
    let matches = |a: &clap::Arg| match (flag.strip_prefix("--"), flag.strip_prefix('-')) {
        (Some(long), _) => a.get_long() == Some(long),
        (None, Some(short)) => short.chars().count() == 1 && short.chars().next() == a.get_short(),
        (None, None) => false,
    };
    let mut takes_value = false;
    let mut names = Vec::new();
    for c in Cli::command().get_subcommands() {
        if let Some(a) = c.get_arguments().find(|a| matches(a)) {
            takes_value |= a.get_action().takes_values();
            names.push(format!("`versor {}`", c.get_name()));
        }
    }
    let list = |names: &[String]| match names {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    };
    match names.split_first() {
        None => None,
        Some((first, rest)) if first == "`versor view`" => {
            let also = match rest.len() {
                0 => String::new(),
                1 => format!("; {} takes it too", list(rest)),
                _ => format!("; {} take it too", list(rest)),
            };
            let example = if takes_value { format!("{flag} …") } else { flag.to_owned() };
            Some(format!("the window's options follow `view`: `versor view {example}`{also}"))
        }
        Some(_) => Some(format!("`{flag}` is an option of {}", list(&names))),
    }
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open the interactive window on a scene (what `versor` alone does).
    #[command(after_help = VIEW_HELP)]
    View(ViewArgs),
    /// Convert rotations between quat (either order), matrix, axis-angle, rotvec, mrp, gibbs and euler:SEQ.
    ///
    /// With VALUES, converts one rotation. Without, reads one rotation per row from
    /// stdin (comma- or space-separated) and writes one row per input row.
    #[command(after_help = CONVERT_HELP)]
    Convert(ConvertArgs),
    /// List the scenes, their parameters and the presets, or what one scene, preset or file starts from.
    #[command(after_help = SCENES_HELP)]
    Scenes(ScenesArgs),
    /// Record a scene to Rerun: an .rrd file, a spawned or running viewer, or a gRPC server.
    #[command(after_help = RECORD_HELP)]
    Record(RecordArgs),
    /// Render a scene to a PNG, an animated GIF or numbered PNGs, with no window.
    #[command(after_help = RENDER_HELP)]
    Render(RenderArgs),
}

const VIEW_HELP: &str = "\
Examples:
  versor view                                   (the last scene, or the nested tori)
  versor view --scene gimbal-lock-ypr --fullscreen
  versor view --scene hopf --set hopf.pattern=random --set hopf.count=10000
  versor view --scene s3-grid --exit-after-frames 300 --screenshot window.png --frame-stats
  versor view --scene hopf-link --camera 20,35,7.5      (looking from there; as F12 prints it)
  versor view --scene gimbal-lock-ypr --time 3.38       (at the lock, paused: Space plays)
  versor view --scene assets/hopf-link.toml             (a scene file: read again when saved)
  versor view --scene assets/                           (a folder of scene files: the slides)

Keys: 1-9 presets (or slides), Page Down/Up next/previous (a presenter's clicker), B or .
blank the screen, Space play/pause, Left/Right step a frame (Shift: a second), Home/End
start/end, R reset camera, H hide panels, +/- UI scale, F11 (or F5, Esc) fullscreen, F12
save the picture, Ctrl+S save the view as a scene file, ? list the keys.";

/// Arguments of `versor view`.
#[derive(Debug, Clone, clap::Parser)]
pub struct ViewArgs {
    /// A built-in scene, a preset (see `versor scenes`) or a scene file (TOML; `-` reads
    /// one from standard input; a file is read again each time it is saved), or a folder
    /// of scene files: a lecture's slides in file-name order (2 before 10), for keys 1-9 and Page
    /// Down/Up, where Ctrl+S saves new ones (an empty folder: a new lecture); default: the
    /// last scene shown.
    #[arg(long, value_name = "NAME|FILE|FOLDER")]
    pub scene: Option<String>,
    /// Set a parameter, e.g. `--set hopf.count=1000` (repeatable; VALUE is TOML).
    #[arg(long = "set", value_name = "SCENE.KEY=VALUE", requires = "scene", value_parser = assignment)]
    pub sets: Vec<String>,
    /// Open fullscreen.
    #[arg(long)]
    pub fullscreen: bool,
    /// Close after N frames (scripted runs, CI).
    #[arg(long, value_name = "N", value_parser = whole::<u64, 1, { u64::MAX as i128 }>, allow_negative_numbers = true)]
    pub exit_after_frames: Option<u64>,
    /// With --exit-after-frames, save a screenshot of the whole window to FILE.png (the picture
    /// drawn in full, as with --full-quality).
    #[arg(long, value_name = "FILE.png", requires = "exit_after_frames")]
    pub screenshot: Option<PathBuf>,
    /// Print frame times and resident memory when the window closes.
    #[arg(long)]
    pub frame_stats: bool,
    /// Forget the saved settings (last scene, UI scale, the window's size, place and fullscreen)
    #[arg(long)]
    pub reset_settings: bool,
    /// Window width in pixels, at any UI scale (default: as last time, else 1280).
    #[arg(long, value_parser = window_width, requires = "height", allow_negative_numbers = true)]
    pub width: Option<u32>,
    /// Window height in pixels, at any UI scale (default: as last time, else 800).
    #[arg(long, value_parser = window_height, requires = "width", allow_negative_numbers = true)]
    pub height: Option<u32>,
    /// Start with every panel hidden (H shows them).
    #[arg(long)]
    pub hide_panels: bool,
    /// Always draw the full picture, even on a software renderer while it moves (which
    /// otherwise draws a rougher one until the picture holds still).
    #[arg(long)]
    pub full_quality: bool,
    /// Draw in `dark` or `light` colours (as `versor render --theme`; the Settings panel
    /// switches it, and it is kept for the next run); default: as last time, else dark.
    #[arg(long, value_name = "dark|light", value_parser = parse_theme)]
    pub theme: Option<crate::render::Theme>,
    /// Open looking from `AZ,EL[,DIST]` (as `versor render --camera`, and as F12 prints
    /// it); R goes back to the scene's own camera.
    #[arg(long, value_name = "AZ,EL[,DIST]", allow_hyphen_values = true)]
    pub camera: Option<String>,
    /// Open at this scene time, seconds (within ±1e9), paused: Space plays (as F12
    /// prints it, with `--camera`).
    #[arg(long, value_name = "SECS", value_parser = seconds, allow_negative_numbers = true)]
    pub time: Option<f64>,
}

const RENDER_HELP: &str = "\
Examples:
  versor render --scene hopf -o hopf.png
  versor render --scene gimbal-lock-ypr --time 2.5 --width 1280 --height 720 -o lock.png
  versor render --scene hopf --camera 30,20,10 -o side.png        (azimuth°, elevation°, distance)
  versor render --scene belt-trick --frames 60 --fps 12 --width 640 --height 360 -o belt.gif
  versor render --scene s3-grid --frames 120 -o frames/            (frames/frame_0000.png …)
  versor render --scene s3-grid --frames 120 --samples 1 -o draft.gif   (a quick draft, not anti-aliased)
  versor render --scene belt-trick --time 5 --no-text -o plain.png     (no labels, key, notes or titles)
  versor render --scene gimbal-lock-ypr --time 5 --theme light -o slide.png   (dark on pale grey)
  versor render --scene hopf-link -o - > link.png                  (one PNG to standard output)
  versor render --scene assets/ --width 1280 --height 720 -o slides/   (a folder of scene files: a PNG each)
  versor render --scene assets/ --frames 60 --fps 15 -o moving/        (and a GIF each that moves)";

/// Arguments of `versor render`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// OUT.png (one frame), OUT.gif (animation), DIR/ (numbered PNGs; for a folder of
    /// scene files, NAME.png for each), or - (one PNG to standard output).
    #[arg(short, long, value_name = "OUT")]
    pub output: PathBuf,
    /// Image width in pixels.
    #[arg(long, default_value_t = 1920, value_parser = image_side, allow_negative_numbers = true)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 1080, value_parser = image_side, allow_negative_numbers = true)]
    pub height: u32,
    /// Scene time of the (first) frame, seconds (within ±1e9; default: the scene file's
    /// `time_s`, else 0).
    #[arg(long, value_name = "SECS", value_parser = seconds, allow_negative_numbers = true)]
    pub time: Option<f64>,
    /// Camera as `AZ,EL[,DIST]`: azimuth and elevation in degrees, distance in scene units.
    #[arg(long, value_name = "AZ,EL[,DIST]", allow_hyphen_values = true)]
    pub camera: Option<String>,
    /// Number of frames of an animation (GIF or DIR/; for a folder of slides, a GIF
    /// each that moves).
    #[arg(long, value_name = "N", value_parser = whole::<u64, 0, { u64::MAX as i128 }>, allow_negative_numbers = true)]
    pub frames: Option<u64>,
    /// Frames per second of an animation.
    #[arg(long, value_name = "F", default_value_t = 30.0, value_parser = per_second, allow_negative_numbers = true)]
    pub fps: f64,
    /// Samples a pixel: 4 (multisample anti-aliasing) or 1 (jagged edges: a draft, in
    /// about a third of the time on a software rasterizer).
    #[arg(long, value_name = "N", default_value_t = offscreen_samples(), value_parser = whole::<u32, 0, { u32::MAX as i128 }>, allow_negative_numbers = true)]
    pub samples: u32,
    /// Draw no text: no labels, key, notes or inset titles (for a slide that has its
    /// own).
    #[arg(long)]
    pub no_text: bool,
    /// Colours around the scene's own: `dark` (a slate background for a projector) or
    /// `light` (a pale one, dark text: for a white slide or a page).
    #[arg(long, value_name = "dark|light", default_value = "dark", value_parser = parse_theme)]
    pub theme: crate::render::Theme,
    /// Leave the background out: a PNG with an alpha channel, for a slide of any
    /// colour (the scene drawn over black and over white, its coverage taken from the
    /// difference; the insets keep theirs). PNG and DIR/ only.
    #[arg(long)]
    pub transparent: bool,
    /// Say which graphics adapter is used.
    #[arg(long)]
    pub verbose: bool,
    /// Also render the first frame N more times and print the frame time and peak
    /// memory (a benchmark; the image written is unchanged).
    #[arg(long, value_name = "N", value_parser = whole::<u32, 0, { u32::MAX as i128 }>, allow_negative_numbers = true)]
    pub bench: Option<u32>,
}

/// `versor render`'s default `--samples`.
const fn offscreen_samples() -> u32 {
    crate::render::offscreen::SAMPLES
}

const RECORD_HELP: &str = "\
Examples:
  versor record --scene hopf -o hopf.rrd
  versor record --scene hopf --set hopf.pattern=random --set hopf.count=1000 --set hopf.spin_deg_per_s=30 -o spin.rrd --duration 4
  versor record --scene gimbal-lock-ypr --spawn
  versor record --scene assets/belt-trick.toml --connect rerun+http://127.0.0.1:9876/proxy
  versor record --scene s3-grid --serve --port 9877
  versor record --scene assets/ -o lecture/      (a folder of scene files: a recording each)
  versor record --scene assets/ --connect        (each to a running viewer)";

/// Which scene, and parameter overrides.
#[derive(Debug, Clone, clap::Args)]
pub struct SceneArgs {
    /// A built-in scene (hopf, s3-grid, gimbal, double-cover, exp-map, subgroups, gyro), a preset
    /// (see `versor scenes`), or a scene file (TOML; `-` reads one from standard input;
    /// `versor render` and `versor record` also take a folder of them, a PNG or a
    /// recording each, with `-o DIR/`).
    #[arg(long, value_name = "NAME|FILE", default_value = "hopf")]
    pub scene: String,
    /// Set a parameter, e.g. `--set hopf.count=1000` (repeatable; VALUE is TOML).
    #[arg(long = "set", value_name = "SCENE.KEY=VALUE", value_parser = assignment)]
    pub sets: Vec<String>,
}

impl SceneArgs {
    /// Loads the scene and applies the `--set`s ([`crate::scene::SceneDoc::load_with`]);
    /// errors are [`UserError`]s.
    pub fn load(&self) -> anyhow::Result<crate::scene::SceneDoc> {
        crate::scene::SceneDoc::load_with(&self.scene, &self.sets).map_err(|e| user_error(e.0))
    }
}

/// The default address of a running Rerun viewer.
pub const DEFAULT_CONNECT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// Arguments of `versor record`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("sink").required(true).args(["output", "spawn", "connect", "serve"])))]
pub struct RecordArgs {
    /// The scene.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Write an .rrd file (complete, or not at all), or `-` to stream it to standard
    /// output (`versor record ... -o - | rerun -`); for a folder of scene files, a
    /// folder DIR/ of them, one a slide (or --connect, --spawn: a recording a slide).
    #[arg(short, long, value_name = "OUT.rrd")]
    pub output: Option<PathBuf>,
    /// Start a Rerun viewer and stream to it.
    #[arg(long)]
    pub spawn: bool,
    /// Stream to a running Rerun viewer.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_CONNECT_URL)]
    pub connect: Option<String>,
    /// Serve the recording over gRPC until interrupted; viewers connect with
    /// `rerun --connect rerun+http://ADDR:PORT/proxy`.
    #[arg(long)]
    pub serve: bool,
    /// Address to bind with --serve.
    #[arg(long, value_name = "ADDR", default_value = "127.0.0.1", requires = "serve")]
    pub bind: String,
    /// Port for --serve.
    #[arg(long, value_name = "N", default_value_t = 9876, requires = "serve", value_parser = whole::<u16, 0, 65535>, allow_negative_numbers = true)]
    pub port: u16,
    /// Length in seconds (default: the scene's natural period; a still scene is one frame).
    #[arg(long, value_name = "SECS", value_parser = seconds, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Frames per second.
    #[arg(long, value_name = "N", default_value_t = 30.0, value_parser = per_second, allow_negative_numbers = true)]
    pub fps: f64,
}

/// Most frames one recording or animation may have.
pub const MAX_FRAMES: u64 = 100_000;

const CONVERT_HELP: &str = "\
KIND: quat (w x y z), quat:xyzw (scalar last, as scipy's as_quat and ROS),
      matrix (9 numbers, row-major), axis-angle (x y z angle), rotvec (θ n),
      mrp (n tan(θ/4)), gibbs (n tan(θ/2), the classical Rodrigues parameters;
      none for a half-turn), euler:SEQ with SEQ as in scipy (upper case
      intrinsic \"ZYX\", lower case extrinsic \"zyx\"; 12 sequences each).
      A matrix within 1e-2 of orthogonal (to 3 decimals or more) is read as
      the nearest rotation (a warning past 1e-6).

Examples:
  versor convert --from euler:ZYX --to quat --degrees 90 0 0
  versor convert --from quat --to matrix 0.7071068 0 0 0.7071068
  versor convert --from matrix --to euler:zyx < rotations.csv > angles.csv
  versor convert --from quat --to all 0.9238795 0 0 0.3826834     (every representation)
  versor convert --from quat --to euler:ZYX --degrees --digits 2 0.9238795 0 0 0.3826834   (45.00 0.00 0.00)";

const SCENES_HELP: &str = "\
Examples:
  versor scenes                    # every scene, its parameters and their defaults; the presets
  versor scenes gimbal             # one scene's parameters
  versor scenes gimbal-lock-ypr    # the values a preset (or a scene file) starts from
  versor scenes assets/            # a folder of scene files: the slides, in order
  versor scenes hopf-link --toml > my-link.toml   # a scene file to start one's own from
  versor scenes hopf --set hopf.pattern=random --set hopf.count=1000 --toml > many.toml
                                   # the same, with parameters set as render and record set them";

/// Arguments of `versor scenes`.
#[derive(Debug, clap::Args)]
pub struct ScenesArgs {
    /// A scene, preset or scene file: list the parameters it starts from, with their
    /// values (without, every scene's defaults and the presets); a folder of scene
    /// files: its slides, in order.
    #[arg(value_name = "NAME|FILE|FOLDER")]
    pub scene: Option<String>,
    /// Print the scene, preset or file as a scene file to start one's own from
    /// (`versor scenes hopf-link --toml > my-link.toml`): a preset's own file, a scene's
    /// every parameter at its default.
    #[arg(long, requires = "scene")]
    pub toml: bool,
    /// Set a parameter first, as `versor render` and `versor record` do, e.g. `--set
    /// hopf.count=1000` (repeatable; VALUE is TOML): the listing or the file has it.
    #[arg(long = "set", value_name = "SCENE.KEY=VALUE", value_parser = assignment, requires = "scene")]
    pub sets: Vec<String>,
}

/// Arguments of `versor convert`.
#[derive(Debug, clap::Args)]
pub struct ConvertArgs {
    /// Input representation.
    #[arg(long, value_name = "KIND", value_parser = parse_kind)]
    pub from: Kind,
    /// Output representation, or `all`: every one, a line each, for one rotation given
    /// as VALUES.
    #[arg(long, value_name = "KIND|all", value_parser = parse_to)]
    pub to: ConvertTo,
    /// Angles (Euler angles, the axis-angle angle, rotation vectors) in degrees.
    #[arg(long)]
    pub degrees: bool,
    /// Write each number to N decimals, for reading (0 to 17; default: the shortest
    /// digits that read back as the same f64).
    #[arg(long, value_name = "N", value_parser = whole::<usize, 0, { convert::MAX_PLACES as i128 }>)]
    pub digits: Option<usize>,
    /// Write the rows to FILE (complete or not at all) instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// One rotation's numbers; without them, rows are read from stdin.
    #[arg(value_name = "VALUES", allow_negative_numbers = true)]
    pub values: Vec<String>,
}

/// A `--set` as given: `SCENE.KEY=VALUE`, one word, checked for its `=` here so that
/// `--set hopf.count 100` is told so, rather than that `100` was not expected.
fn assignment(s: &str) -> Result<String, String> {
    if s.contains('=') {
        Ok(s.to_owned())
    } else {
        Err(format!("expected SCENE.KEY=VALUE as one word, as in `--set {}=…`", crate::text::short_text(s.trim())))
    }
}

fn parse_theme(s: &str) -> Result<crate::render::Theme, String> {
    crate::render::Theme::from_name(s).ok_or_else(|| {
        format!("unknown theme {s:?}{}: expected dark or light", crate::text::did_you_mean(s, "", ["dark", "light"]))
    })
}

/// A side of a picture or window in pixels, within `lo..=hi`. A size written whole
/// (`1920x1080`) is named as two flags.
fn pixels(s: &str, lo: u32, hi: u32) -> Result<u32, String> {
    let size = s.split_once(['x', 'X', '×']).filter(|(w, h)| w.parse::<u32>().is_ok() && h.parse::<u32>().is_ok());
    if let Some((w, h)) = size {
        return Err(format!("one side in pixels: for {w}x{h}, --width {w} --height {h}"));
    }
    // (`640px`: the unit the flag names anyway)
    let t = s.trim();
    in_range(t.strip_suffix("px").unwrap_or(t), lo.into(), hi.into(), "pixels")
}

/// A whole number within `lo..=hi`, as a `T` that holds that range (a flag's value
/// parser). A negative or out-of-range number is named with the range, not taken
/// for a flag or refused as a digit it did not expect.
fn whole<T: TryFrom<i128>, const LO: i128, const HI: i128>(s: &str) -> Result<T, String> {
    in_range(s, LO, HI, "")
}

/// `s` as a whole number in `lo..=hi`, converted to `T`; `what` names its unit.
fn in_range<T: TryFrom<i128>>(s: &str, lo: i128, hi: i128, what: &str) -> Result<T, String> {
    let unit = if what.is_empty() { String::new() } else { format!(" of {what}") };
    // (a bound of 20 digits is no help to a reader: below, only the lower one is named)
    let range = if hi >= i128::from(u32::MAX) { format!("{lo} or more") } else { format!("{lo} to {hi}") };
    match s.trim().parse::<i128>() {
        Ok(n) if n > hi => Err(format!("{n}: expected a whole number{unit}, at most {hi}")),
        Ok(n) if n < lo => Err(format!("{n}: expected a whole number{unit}, {range}")),
        Ok(n) => T::try_from(n).map_err(|_| format!("{n}: expected a whole number{unit}, {range}")),
        Err(_) => Err(format!("expected a whole number{unit}, {range}")),
    }
}

/// A number, with `unit` after it or not (`2.5s`, `12fps`), or `expected`, what goes
/// there (its bounds are the command's to check and name).
fn number_in(s: &str, unit: &str, expected: &str) -> Result<f64, String> {
    let t = s.trim();
    t.strip_suffix(unit).unwrap_or(t).trim_end().parse().map_err(|_| expected.to_owned())
}

/// A number of seconds, as `2.5` or `2.5s`.
fn seconds(s: &str) -> Result<f64, String> {
    number_in(s, "s", "expected a number of seconds, as 2.5 (or 2.5s)")
}

/// A number of frames a second, as `30` or `30fps`.
fn per_second(s: &str) -> Result<f64, String> {
    number_in(s, "fps", "expected a number of frames a second, as 30 (or 30fps)")
}

fn image_side(s: &str) -> Result<u32, String> {
    pixels(s, 1, u32::MAX)
}

fn window_width(s: &str) -> Result<u32, String> {
    pixels(s, 320, 16384)
}

fn window_height(s: &str) -> Result<u32, String> {
    pixels(s, 240, 16384)
}

/// What `versor convert --to` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConvertTo {
    /// One representation.
    One(Kind),
    /// Every representation ([`Kind::all`]), a line each.
    All,
}

fn parse_to(s: &str) -> Result<ConvertTo, String> {
    if s == "all" { Ok(ConvertTo::All) } else { parse_kind(s).map(ConvertTo::One) }
}

fn parse_kind(s: &str) -> Result<Kind, String> {
    let parts: Vec<&str> = s.split([',', ' ', '\t']).filter(|p| !p.is_empty()).collect();
    if parts.len() > 1 && parts.iter().all(|p| *p == "all" || p.parse::<Kind>().is_ok()) {
        return Err(format!(
            "{} kinds: --from and --to take one each (`--to all` writes every kind of one rotation)",
            parts.len()
        ));
    }
    s.parse().map_err(|e: convert::KindError| e.to_string())
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        None => run_view(&ViewArgs::parse_from(["view"])),
        Some(Command::View(args)) => run_view(&args),
        Some(Command::Convert(args)) => {
            if args.output.is_some() {
                // a piped run cut short by Ctrl-C must not leave a complete-looking file
                stop_on_interrupt();
            }
            run_convert(&args)
        }
        Some(Command::Scenes(args)) => {
            let text = match &args.scene {
                None => scenes_listing(),
                Some(dir) if crate::scene::SceneDoc::is_folder(dir) && args.toml => {
                    return Err(user_error(format!(
                        "--toml: {dir} is a folder; --toml prints one scene as a file (its slides are files already)"
                    )));
                }
                Some(dir) if crate::scene::SceneDoc::is_folder(dir) => {
                    refuse_sets_with_folder(&args.sets)?;
                    slides_listing(dir)?
                }
                Some(scene) if args.toml => scene_file(scene, &args.sets)?,
                Some(scene) => scene_listing(
                    &crate::scene::SceneDoc::load_with(scene, &args.sets).map_err(|e| user_error(e.0))?,
                    scene,
                ),
            };
            // (print! panics on a full disk or a closed pipe; this says so)
            let mut out = io::stdout().lock();
            // (a title or a file name from elsewhere may hold an escape sequence)
            let text = crate::text::printable(&text);
            out.write_all(text.as_bytes()).and_then(|()| out.flush()).context("writing to stdout")?;
            Ok(())
        }
        Some(Command::Record(args)) => {
            stop_on_interrupt();
            run_record(&args)
        }
        Some(Command::Render(args)) => {
            stop_on_interrupt();
            run_render(&args)
        }
    }
}

/// `--time`, if it is a number of seconds within the bound.
fn check_time(t: f64) -> anyhow::Result<f64> {
    let max_t = crate::scene::params::bounds::MAX_TIME_S;
    if t.is_finite() && t.abs() <= max_t {
        Ok(t)
    } else {
        Err(user_error(format!("--time {}: must be a number of seconds within ±{max_t:e}", short(t))))
    }
}

fn run_view(args: &ViewArgs) -> anyhow::Result<()> {
    // a folder: a lecture's slides, the first shown
    let (scene, doc, lecture_folder) = match &args.scene {
        Some(dir) if crate::scene::SceneDoc::is_folder(dir) => {
            refuse_sets_with_folder(&args.sets)?;
            let files = crate::scene::SceneDoc::slide_files(dir).map_err(|e| user_error(e.0))?;
            if files.is_empty() {
                // a new lecture: the last scene (or the nested tori), whose view Ctrl+S
                // saves into the folder as its first slide (the window says so)
                (None, None, Some(dir.clone()))
            } else {
                let (path, doc) = lecture_slides(dir)?.into_iter().next().context("the first slide")?;
                (Some(path), Some(doc), Some(dir.clone()))
            }
        }
        Some(name) => {
            (Some(name.clone()), Some(SceneArgs { scene: name.clone(), sets: args.sets.clone() }.load()?), None)
        }
        None => (None, None, None),
    };
    if let Some(p) = &args.screenshot {
        if p.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() != Some("png") {
            return Err(user_error(format!("--screenshot {}: expected a .png file", p.display())));
        }
        // fail before opening a window, not after
        drop(AtomicFile::create(p)?);
    }
    // (a scene read from a pipe cannot be read again, for F12's flags or the next run:
    // named by its scene instead, F12's flags then carry all it set)
    let source = match (&scene, &doc) {
        (Some(s), Some(d)) if crate::scene::SceneDoc::reads_once(s) => d.scene.as_str().to_owned(),
        (s, _) => s.clone().unwrap_or_default(),
    };
    let options = crate::app::ViewOptions {
        doc,
        source,
        sets: args.sets.clone(),
        lecture_folder,
        fullscreen: args.fullscreen,
        exit_after_frames: args.exit_after_frames,
        screenshot: args.screenshot.clone(),
        frame_stats: args.frame_stats,
        reset_settings: args.reset_settings,
        window_size: args.width.zip(args.height).map(|(w, h)| [w as f32, h as f32]),
        hide_panels: args.hide_panels,
        full_quality: args.full_quality,
        pictures_dir: None,
        theme: args.theme,
        camera: args.camera.as_deref().map(parse_orbit).transpose()?,
        time: args.time.map(check_time).transpose()?,
    };
    crate::app::run(options).map_err(|e| match e {
        crate::app::AppError::NoWindow(_) | crate::app::AppError::ScreenshotTooLarge(_) => user_error(e.to_string()),
        crate::app::AppError::Screenshot(_) | crate::app::AppError::Settings(_) => anyhow::Error::from(e),
        crate::app::AppError::Interrupted => Interrupted(e.to_string().into()).into(),
    })
}

/// Checks `--fps` and `--duration` and returns the timing to record.
pub fn timing(fps: f64, duration: Option<f64>, natural_secs: f64) -> anyhow::Result<crate::rerun_sink::Timing> {
    check_fps(fps)?;
    let duration_secs = duration.unwrap_or(natural_secs);
    if !(duration_secs.is_finite() && duration_secs >= 0.0) {
        return Err(user_error(format!("--duration {}: must be a number of seconds ≥ 0", short(duration_secs))));
    }
    let t = crate::rerun_sink::Timing { duration_secs, fps };
    if t.frames() > MAX_FRAMES {
        return Err(user_error(format!(
            "--duration {} at --fps {} is {} frames, above the bound of {MAX_FRAMES}",
            short(duration_secs),
            short(fps),
            t.frames()
        )));
    }
    Ok(t)
}

/// Parses `--camera AZ,EL[,DIST]` against the main view's default camera.
pub fn parse_camera(spec: Option<&str>, view: &crate::scene::View) -> anyhow::Result<crate::render::Camera> {
    let Some(spec) = spec else { return Ok(crate::render::Camera::for_view(view)) };
    let (az, el, dist) = parse_orbit(spec)?;
    Ok(crate::render::Camera::for_view_from(view, az, el, dist))
}

/// Checks `--camera AZ,EL[,DIST]`: azimuth and elevation in degrees, the distance if
/// given.
fn parse_orbit(spec: &str) -> anyhow::Result<(f64, f64, Option<f64>)> {
    let (near, far) = crate::render::camera::DISTANCE_RANGE;
    let max_el = crate::scene::params::bounds::CAMERA_ELEVATION_DEG;
    let bad = || {
        user_error(format!(
            "--camera {spec}: expected AZ,EL or AZ,EL,DIST (degrees, degrees in [-{max_el}, {max_el}], distance in [{near}, {far}])"
        ))
    };
    // (commas or spaces between the numbers, a degree sign after an angle: `30°, 20°`)
    let plain = spec.replace('°', " ");
    let parts: Vec<f64> = plain
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|p| !p.is_empty())
        .map(str::parse::<f64>)
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    if plain.contains(',') && plain.split(',').any(|p| p.trim().is_empty()) {
        return Err(bad()); // `30,,20`: a value left out
    }
    let (az, el, dist) = match parts[..] {
        [a, e] => (a, e, None),
        [a, e, d] => (a, e, Some(d)),
        _ => return Err(bad()),
    };
    let max_az = crate::scene::params::bounds::MAX_ANGLE_DEG;
    let outside = |what: &str, v: f64, range: String| {
        user_error(format!("--camera {spec}: the {what} {} is outside {range}", crate::text::short_number(v)))
    };
    if !(az.is_finite() && az.abs() <= max_az) {
        return Err(outside("azimuth", az, format!("±{max_az:e} degrees")));
    }
    if el.is_nan() || el.abs() > max_el {
        return Err(outside("elevation", el, format!("[-{max_el}, {max_el}] degrees")));
    }
    if let Some(d) = dist.filter(|d| !(near..=far).contains(d)) {
        return Err(outside("distance", d, format!("[{near}, {far}]")));
    }
    Ok((az, el, dist))
}

/// Runs `body` against stdout, or against a temporary file beside `path` that is
/// renamed onto `path` only when `body` succeeds (so a failure leaves no half file).
fn write_output<T>(path: Option<&Path>, body: impl FnOnce(&mut dyn Write) -> anyhow::Result<T>) -> anyhow::Result<T> {
    match path {
        None => {
            let stdout = io::stdout().lock();
            let mut w = BufWriter::with_capacity(1 << 16, stdout);
            let value = body(&mut w)?;
            w.flush()?;
            Ok(value)
        }
        Some(path) => {
            let tmp = AtomicFile::create(path)?;
            let mut w = BufWriter::with_capacity(1 << 16, tmp.file()?);
            let value = body(&mut w)?;
            w.flush().with_context(|| format!("writing {}", path.display()))?;
            drop(w);
            check_interrupt()?;
            tmp.commit()?;
            Ok(value)
        }
    }
}

/// Checks `--fps`.
fn check_fps(fps: f64) -> anyhow::Result<()> {
    if fps.is_finite() && fps > 0.0 && fps <= 1000.0 {
        Ok(())
    } else {
        Err(user_error(format!("--fps {}: must be in (0, 1000]", short(fps))))
    }
}

/// The slides of the folder `dir` ([`crate::scene::SceneDoc::slides_in`]), loaded.
fn lecture_slides(dir: &str) -> anyhow::Result<Vec<(String, crate::scene::SceneDoc)>> {
    crate::scene::SceneDoc::slides_in(dir).map_err(|e| user_error(e.0))
}

/// Whether `-o OUT` names a folder for a folder of slides' outputs: `DIR/`, a folder
/// there already, or a name with no extension (`-o slides` taken as `-o slides/`).
fn names_a_folder(out: &Path) -> bool {
    out.to_string_lossy().ends_with('/') || out.is_dir() || out.extension().is_none()
}

/// The folder `-o DIR/` names, made whole or not at all: refused if it holds
/// anything already, saying so, and where `one` (`NAME.png`) is given, that it would
/// name one file in it.
fn new_folder(d: &Path, one: Option<&str>) -> anyhow::Result<AtomicFile> {
    if d.exists() && std::fs::read_dir(d).map(|mut r| r.next().is_some()).unwrap_or(true) {
        let instead = one.map_or_else(String::new, |name| format!("; -o {} writes one in it", d.join(name).display()));
        return Err(user_error(format!(
            "-o {}: the folder exists and is not empty (files are written only into a new or empty folder{instead})",
            d.display()
        )));
    }
    AtomicFile::for_folder(d).map_err(|e| user_error(format!("-o {e}")))
}

/// A progress bar of `len` `things` on a terminal (none for one, and none when
/// stderr is piped: a script's log stays clean).
fn progress_bar(len: u64, things: &str) -> indicatif::ProgressBar {
    if len > 1 && io::stderr().is_terminal() {
        indicatif::ProgressBar::new(len).with_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{{bar:40}} {{pos}}/{{len}} {things} {{elapsed}} (eta {{eta}})"
            ))
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        )
    } else {
        indicatif::ProgressBar::hidden()
    }
}

/// A `--set` (of `sets`) given with a folder of slides: refused, the parameters
/// belonging in its files.
fn refuse_sets_with_folder(sets: &[String]) -> anyhow::Result<()> {
    match sets.first() {
        Some(s) => Err(user_error(format!(
            "--set {}: with a folder of slides, set the parameters in its files",
            crate::text::short_text(s)
        ))),
        None => Ok(()),
    }
}

/// `-o -` where standard output is a terminal: refused, since the bytes would only
/// scramble it, naming the pipe (`pipe`) and the file (`file`) to write instead.
fn refuse_terminal_stdout(pipe: &str, file: &str) -> anyhow::Result<()> {
    if io::stdout().is_terminal() {
        return Err(user_error(format!("-o -: standard output is a terminal; pipe it (`{pipe}`) or write {file}")));
    }
    Ok(())
}

/// The name each of `slides` is written under (`NAME.png`, `NAME.gif`, `NAME.rrd`):
/// its file's name without the extension. Two that would share one (`a.toml` and `a.TOML`, or
/// names apart only in case, one file where a file system ignores case) are
/// refused, where the second would have replaced the first.
fn slide_names(slides: &[(String, crate::scene::SceneDoc)]) -> anyhow::Result<Vec<String>> {
    let mut names: Vec<String> = Vec::with_capacity(slides.len());
    for (path, _) in slides {
        let name = Path::new(path).file_stem().and_then(|s| s.to_str()).unwrap_or("slide").to_owned();
        if let Some(i) = names.iter().position(|n| n.to_lowercase() == name.to_lowercase()) {
            return Err(user_error(format!("{} and {path} would both be written as {name}; rename one", slides[i].0)));
        }
        names.push(name);
    }
    Ok(names)
}

/// `x` with two decimals, or in exponent form where that would be a long row of digits.
fn short_fixed(x: f64) -> String {
    if x.abs() < 1e9 { format!("{x:.2}") } else { format!("{x:e}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_rates_and_sizes_may_carry_their_unit() {
        assert_eq!((seconds("2.5"), seconds("2.5s"), seconds(" -1e3 s ")), (Ok(2.5), Ok(2.5), Ok(-1000.0)));
        assert_eq!((per_second("12"), per_second("12fps")), (Ok(12.0), Ok(12.0)));
        assert_eq!((image_side("640"), image_side("640px")), (Ok(640), Ok(640)));
        for bad in ["1:30", "s", "2.5 min", "twelve"] {
            assert!(seconds(bad).is_err() && per_second(bad).is_err(), "{bad}");
        }
        assert!(seconds("1:30").unwrap_err().contains("a number of seconds, as 2.5"));
        assert!(image_side("640pt").is_err());
    }

    #[test]
    fn a_camera_is_read_with_commas_spaces_or_degree_signs() {
        for spec in ["30,20,8", "30 20 8", "30°, 20°, 8", " 30 , 20 , 8 "] {
            assert_eq!(parse_orbit(spec).unwrap(), (30.0, 20.0, Some(8.0)), "{spec}");
        }
        assert_eq!(parse_orbit("-30,-20").unwrap(), (-30.0, -20.0, None));
        // a value left out is not skipped, nor is a fourth taken
        for spec in ["30,,20", "30,20,", "30;20", "30,20,8,1", "", "az=30,el=20"] {
            assert!(parse_orbit(spec).is_err(), "{spec}");
        }
    }
}
