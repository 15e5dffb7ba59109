//! The command line: `versor` (the window), `view`, `convert`, `scenes`, `record`
//! and `render`.
//!
//! Errors a person can fix (a bad flag, a bad row, a missing folder) are
//! [`UserError`]s: one line on stderr and exit code 2. Anything else is exit 1.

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
  versor scenes hopf-link --toml > my-link.toml   # a scene file to start one's own from";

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
                Some(dir) if crate::scene::SceneDoc::is_folder(dir) => slides_listing(dir)?,
                Some(scene) if args.toml => scene_file(scene)?,
                Some(scene) => scene_listing(&crate::scene::SceneDoc::load(scene).map_err(|e| user_error(e.0))?, scene),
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
    })
}

fn run_convert(args: &ConvertArgs) -> anyhow::Result<()> {
    let to = match args.to {
        ConvertTo::One(kind) => kind,
        ConvertTo::All => return convert_to_all(args),
    };
    let converter = Converter { from: args.from, to, degrees: args.degrees };
    if !args.values.is_empty() {
        let joined = args.values.join(" ");
        let numbers = values_numbers(&joined, args.degrees)?;
        let result = converter.convert(&numbers).map_err(|e| user_error(format!("VALUES: {e}")))?;
        let sep = if joined.contains(',') { b',' } else { b' ' };
        let mut line = Vec::new();
        convert::format_row(result.as_slice(), sep, args.digits, &mut line);
        write_output(args.output.as_deref(), |w| Ok(w.write_all(&line)?))?;
        if result.gimbal_lock {
            crate::say!("warning: gimbal lock: the third angle was set to 0; the angles still reproduce the rotation");
        }
        warn_values(args, &numbers, result.matrix_off);
        return Ok(());
    }
    if io::stdin().is_terminal() {
        crate::say!("reading rows from stdin (one rotation per row; Ctrl-D to end)");
    }
    let stdin = io::stdin().lock();
    let summary = write_output(args.output.as_deref(), |w| {
        convert::convert_stream(io::BufReader::with_capacity(1 << 16, stdin), w, &converter, args.digits).map_err(|e| {
            match e {
                convert::StreamError::Io(io) => anyhow::Error::from(io),
                other => user_error(format!("{other}{}", stream_hint(&other))),
            }
        })
    })?;
    // "the one row", or "2 of 5 rows (first: row 3)"
    let rows = |count: u64, first: u64| {
        if summary.rows == 1 {
            "the one row".to_owned()
        } else {
            format!("{count} of {} rows (first: row {first})", summary.rows)
        }
    };
    if let Some(first) = summary.first_locked_row {
        crate::say!(
            "warning: gimbal lock in {}: the third angle was set to 0; the angles still reproduce the rotation",
            rows(summary.locked_rows, first)
        );
    }
    if let Some(first) = summary.first_projected_row {
        let what = if summary.projected_rows == 1 { "is" } else { "are" };
        let off = if summary.projected_rows == 1 { "=" } else { "up to" };
        warn_projected(&format!("{} {what}", rows(summary.projected_rows, first)), off, summary.most_off);
    }
    Ok(())
}

/// How to mend a bad row that is most likely something else's way of writing rows of
/// numbers ("" when nothing is known): a spreadsheet's fields between semicolons or
/// numbers in quotes, a header on the first row, or a matrix as three rows of three
/// (numpy's `savetxt` of one).
fn stream_hint(e: &convert::StreamError) -> &'static str {
    use convert::{StreamError, ValueError};
    match e {
        StreamError::Row { error: ValueError::Count { expected: 9, got: 3, .. }, .. } => {
            " (a matrix is one row of 9 numbers, row-major: `paste -d' ' - - -` joins rows of 3 in threes)"
        }
        StreamError::Row { row, error: ValueError::NotANumber(t) } => {
            if t.contains(';') {
                " (fields are separated by commas or spaces: `tr ';' ','` changes semicolons)"
            } else if t.contains('"') {
                " (numbers are read without quotes: `tr -d '\"'` removes them)"
            } else if t.contains(['[', ']', '(', ')']) {
                " (numbers are read without brackets: `tr -d '[]()'` removes them)"
            } else if *row == 1 && t.starts_with(|c: char| c.is_alphabetic() || c == '_') {
                // (a word, as a header names a column: not `0x1` or `1.2.3`)
                " (a header row is read as a comment when it starts with #)"
            } else {
                ""
            }
        }
        _ => "",
    }
}

/// The warnings one rotation given as VALUES may call for: a matrix read as the
/// nearest rotation (`matrix_off`, [`convert::Converted::matrix_off`]) and angles over
/// a turn read as radians.
fn warn_values(args: &ConvertArgs, numbers: &[f64], matrix_off: Option<f64>) {
    if let Some(off) = matrix_off {
        warn_projected("the matrix is", "=", off);
    }
    warn_radians(args, numbers);
    warn_imprecise(args, numbers);
}

/// Says, for one rotation given as VALUES, that an angle is so large that its float
/// holds it only to a coarse step (1e17° is a multiple of 16°), so that the rotation
/// it names is known to no better than that: the value was most likely a slip.
fn warn_imprecise(args: &ConvertArgs, v: &[f64]) {
    let Some(most) = args.from.largest_angle(v) else { return };
    let Some(step) = convert::coarse_angle_step(most, args.degrees) else { return };
    let unit = if args.degrees { "°" } else { " rad" };
    crate::say!(
        "warning: an angle of {}{unit} is held by its float only to steps of {}{unit}, so the rotation it names is not known any closer",
        crate::text::rounded_number(most),
        crate::text::rounded_number(step)
    );
}

/// Says, for one rotation given as VALUES in radians with an angle over a whole turn
/// (`90 0 0` for a yaw of 90°, most likely), that they were read as radians and how
/// `--degrees` reads them. Rows are left alone: an angle unwrapped over many turns is
/// data as it is.
fn warn_radians(args: &ConvertArgs, v: &[f64]) {
    if args.degrees {
        return;
    }
    let Some(most) = args.from.largest_angle(v) else { return };
    // as typed, or (a rotation vector's length, computed) to six digits
    let shown: fn(f64) -> String = if args.from == Kind::Rotvec { crate::text::rounded_number } else { short };
    if !(most > std::f64::consts::TAU && most.is_finite()) {
        return;
    }
    let degrees = most.to_degrees().round();
    // a whole number of degrees as it is; past 1e9 its last digits are rounding, and
    // past 1.8e306 rad it is more than an f64 holds (the radians are said alone)
    let in_degrees = match degrees {
        d if d < 1e9 => format!(" is {}°", short(d)),
        d if d.is_finite() => format!(" is {}°", crate::text::rounded_number(d)),
        _ => String::new(),
    };
    crate::say!(
        "warning: the angles were read as radians ({} rad{in_degrees}, over a whole turn); --degrees reads them as degrees",
        shown(most)
    );
}

/// Says that the matrices `what` names ("the matrix is", "2 of 5 rows (first: row
/// 3) are") were further from orthogonal than rounding leaves a rotation's digits
/// (`off` "=" or "up to" `most_off`), and were read as the nearest rotation.
fn warn_projected(what: &str, off: &str, most_off: f64) {
    crate::say!(
        "warning: {what} not orthogonal to {:.0e} (max |M^T M − I| {off} {most_off:.1e}): read as the nearest rotation",
        convert::MATRIX_ROUNDING
    );
}

/// `convert`'s VALUES, joined by spaces, as numbers, or the line that says why not.
fn values_numbers(joined: &str, degrees: bool) -> anyhow::Result<Vec<f64>> {
    // (a degree sign without --degrees would be read as radians, a small angle silently)
    if joined.contains('°') && !degrees {
        return Err(user_error(format!(
            "VALUES: {} has a degree sign: add --degrees (angles are radians without it)",
            crate::text::short_text(joined.trim())
        )));
    }
    let mut numbers = Vec::new();
    // (one rotation pasted from Python, numpy or a slide: `"[1, 0, 0, 0]"`, `(0.5, −0.5)`)
    let plain = crate::text::plain_numbers(joined);
    convert::parse_numbers(plain.trim(), &mut numbers).map_err(|e| user_error(format!("VALUES: {e}")))?;
    Ok(numbers)
}

/// `versor convert --to all VALUES`: the one rotation in every representation, a line
/// each, named as `--to` names it and aligned, a convention at gimbal lock marked.
fn convert_to_all(args: &ConvertArgs) -> anyhow::Result<()> {
    if args.values.is_empty() {
        return Err(user_error(
            "--to all: one rotation at a time, given as VALUES (a stream of rows takes one --to KIND)",
        ));
    }
    let numbers = values_numbers(&args.values.join(" "), args.degrees)?;
    let kinds = Kind::all();
    let width = kinds.iter().map(|k| k.to_string().len()).max().unwrap_or(0);
    let mut text = Vec::new();
    let mut matrix_off = None;
    for kind in kinds {
        let converter = Converter { from: args.from, to: kind, degrees: args.degrees };
        let value = match converter.convert(&numbers) {
            Ok(result) => {
                let mut row = Vec::new();
                convert::format_row(result.as_slice(), b' ', args.digits, &mut row);
                matrix_off = result.matrix_off;
                let lock = if result.gimbal_lock { "   (gimbal lock: the third angle set to 0)" } else { "" };
                format!("{}{lock}", String::from_utf8_lossy(&row).trim_end())
            }
            Err(convert::ValueError::GibbsHalfTurn) => "none: infinite at a half-turn".to_owned(),
            Err(e) => return Err(user_error(format!("VALUES: {e}"))),
        };
        text.extend_from_slice(format!("{:<width$}  {value}\n", kind.to_string()).as_bytes());
    }
    write_output(args.output.as_deref(), |w| Ok(w.write_all(&text)?))?;
    warn_values(args, &numbers, matrix_off);
    Ok(())
}

/// `versor scenes NAME|FILE`: what the scene, preset or file `doc` was loaded from
/// (`source`) starts from: its scene, title and every parameter's value, with the
/// parameters' help, and the `[camera]` keys it gives.
#[must_use]
pub fn scene_listing(doc: &crate::scene::SceneDoc, source: &str) -> String {
    let name = doc.scene;
    let mut s = if source == name.as_str() {
        format!("{name}\n  {}\n", name.description())
    } else {
        let title = doc.title.as_deref().map(|t| format!(": {t}")).unwrap_or_default();
        format!("{source} (scene {name}{title})\n  {}\n", name.description())
    };
    let mut rows = parameter_rows(doc);
    if let Some(t) = doc.time_s {
        rows.push((format!("time_s = {}", short(t)), "the moment shown: the window opens on it paused".to_owned()));
    }
    // (only the keys the [camera] gives: the rest are the scene's own)
    let camera = doc.camera.as_ref().and_then(|c| toml::Table::try_from(c).ok()).unwrap_or_default();
    for (k, v) in &camera {
        let help = crate::scene::params::CameraSpec::help(k).unwrap_or_default();
        rows.push((format!("camera.{k} = {v}"), help));
    }
    push_aligned(&mut s, &rows);
    s
}

/// `versor scenes SCENE --toml`: a scene file to start from. A preset's is its own
/// file, comments and all; a scene's or a file's names every parameter (a scene's at
/// its default) under a comment of what it does, so that each can be edited where it
/// stands, and where it gives no `[camera]`, the scene's own, commented out.
fn scene_file(scene: &str) -> anyhow::Result<String> {
    use crate::scene::params::{CameraSpec, parameter_help};
    if let Some(p) = crate::scene::params::PRESETS.iter().find(|p| p.name == scene) {
        return Ok(p.text.to_owned());
    }
    let doc = crate::scene::SceneDoc::load(scene).map_err(|e| user_error(e.0))?;
    let name = doc.scene;
    let header = match scene == name.as_str() {
        true => format!("{}\n\nEvery parameter at its default; a key left out keeps it.", name.description()),
        false => format!("from {scene}"),
    };
    let file = doc.to_scene_file(&header);
    // (the tables come after the top level's keys, whose strings may hold lines that
    // read as a table or a key: only what follows the first table's header is read
    // for keys; the tables' values are numbers, lists and names, one a line)
    let header_at = |table: &str| file.rfind(&format!("\n[{table}]\n")).map(|i| i + 1);
    let at = [header_at(name.as_str()), header_at("camera")].into_iter().flatten().min().unwrap_or(file.len());
    let mut text = file[..at].to_owned();
    let mut table = String::new();
    for line in file[at..].lines() {
        if let Some(t) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            table = t.to_owned();
        }
        let key = line.split_once(" = ").map(|(k, _)| k);
        match key.and_then(|k| if table == name.as_str() { parameter_help(name, k) } else { None }) {
            Some(help) => text.push_str(&format!("# {help}\n")),
            None if table == "camera" => {
                if let Some(help) = key.and_then(CameraSpec::help) {
                    text.push_str(&format!("# {help}\n"));
                }
            }
            None => {}
        }
        text.push_str(line.trim_end());
        text.push('\n');
    }
    if doc.camera.is_none() {
        let view = &crate::scene::build(&doc, doc.time_s.unwrap_or(0.0)).views[0];
        let d = view.eye_direction.normalize_or_zero();
        // (to a tenth of a degree and a hundredth of a unit, as F12's command says it)
        let rounded = |x: f64, steps_a_unit: f64| short((x * steps_a_unit).round() / steps_a_unit);
        let rows = [
            ("azimuth_deg", rounded(d.y.atan2(d.x).to_degrees(), 10.0)),
            ("elevation_deg", rounded(d.z.clamp(-1.0, 1.0).asin().to_degrees(), 10.0)),
            ("distance", rounded(view.eye_distance, 100.0)),
        ];
        text.push_str(
            "\n# where the main view is seen from: the scene's own, which a key left out keeps\n# [camera]\n",
        );
        let width = rows.iter().map(|(k, v)| k.len() + v.len()).max().unwrap_or(0) + 3;
        for (k, v) in rows {
            let help = CameraSpec::help(k).unwrap_or_default();
            let help = help.trim_start_matches("where the main view is seen from: ");
            text.push_str(&format!("# {:<width$}  # {help}\n", format!("{k} = {v}")));
        }
    }
    Ok(text)
}

/// Each of `doc`'s parameters as `SCENE.KEY = VALUE`, with its help.
fn parameter_rows(doc: &crate::scene::SceneDoc) -> Vec<(String, String)> {
    let name = doc.scene;
    doc.parameters()
        .into_iter()
        .map(|(k, v)| {
            let help = crate::scene::params::parameter_help(name, &k).unwrap_or_default();
            (format!("{name}.{k} = {v}"), help.to_string())
        })
        .collect()
}

/// `rows` of an assignment and its help, one a line, the helps aligned.
fn push_aligned(s: &mut String, rows: &[(String, String)]) {
    let width = rows.iter().map(|(a, _)| a.chars().count()).max().unwrap_or(0);
    for (a, help) in rows {
        s.push_str(&format!("    {a:<width$}  {help}\n"));
    }
}

/// `versor scenes FOLDER`: a lecture's slides in the order the window steps through
/// them, each with its key (1–9 for the first nine), file, scene and title.
///
/// # Errors
/// What [`crate::scene::SceneDoc::slides_in`] refuses, as a [`UserError`].
pub fn slides_listing(dir: &str) -> anyhow::Result<String> {
    let slides = lecture_slides(dir)?;
    let mut s = format!(
        "Slides of {dir} ({}, in file-name order, 2 before 10: `versor view --scene {}` steps through them):\n",
        slides.len(),
        crate::text::shell_word(dir)
    );
    let width = slides.iter().map(|(p, _)| p.chars().count()).max().unwrap_or(0);
    for (k, (path, doc)) in slides.iter().enumerate() {
        let key = if k < 9 { format!("{}", k + 1) } else { String::new() };
        let title = doc.title.clone().unwrap_or_default();
        s.push_str(format!("  {key:>2}  {path:<width$}  {:<14} {title}", doc.scene.as_str()).trim_end());
        s.push('\n');
    }
    Ok(s)
}

/// The text of `versor scenes`.
#[must_use]
pub fn scenes_listing() -> String {
    use crate::scene::{SceneDoc, SceneName, params::PRESETS};
    let mut s = String::from("Scenes (--scene NAME; parameters with --set NAME.KEY=VALUE, defaults shown):\n");
    for name in SceneName::ALL {
        s.push_str(&format!("\n{name}\n  {}\n", name.description()));
        push_aligned(&mut s, &parameter_rows(&SceneDoc::new(name)));
    }
    s.push_str("\nPresets (--scene NAME, or the file in assets/):\n");
    for p in PRESETS {
        let doc = SceneDoc::from_toml(p.text, p.name).expect("shipped presets are valid");
        let title = doc.title.clone().unwrap_or_default();
        s.push_str(&format!("  {:<18} {:<14} {title}   (assets/{}.toml)\n", p.name, doc.scene.as_str(), p.name));
    }
    s.push_str(
        "\nA scene file (--scene FILE.toml) holds `scene = \"NAME\"`, optionally `title`, `description` and\n\
         `time_s` (the moment shown: the window opens on it paused, render draws it unless --time),\n\
         a [NAME] table of the parameters above, and optionally where the main view is seen from:\n\
         [camera] azimuth_deg = …, elevation_deg = …, distance = …, target = [x, y, z] (a key left out\n\
         keeps the scene's own). --set camera.distance=20 and the like change it too. The presets\n\
         are examples: `versor scenes hopf-link --toml > mine.toml` writes one to start from, and\n\
         `versor scenes hopf --toml` a scene with every parameter.\n",
    );
    s
}

/// `x` with two decimals, or in exponent form where that would be a long row of digits.
fn short_fixed(x: f64) -> String {
    if x.abs() < 1e9 { format!("{x:.2}") } else { format!("{x:e}") }
}

/// Checks `--fps`.
fn check_fps(fps: f64) -> anyhow::Result<()> {
    if fps.is_finite() && fps > 0.0 && fps <= 1000.0 {
        Ok(())
    } else {
        Err(user_error(format!("--fps {}: must be in (0, 1000]", short(fps))))
    }
}

/// The frame rates a GIF can play: its delays are whole hundredths of a second, a
/// delay under 2 is slowed to 10 by browsers, and one is at most 65535.
const GIF_FPS: std::ops::RangeInclusive<f64> = 0.002..=50.0;

/// The delay of each of `frames` GIF frames at `fps`, in hundredths of a second:
/// frame i lasts from round(100 i / fps) to round(100 (i + 1) / fps), so the
/// animation keeps its rate over any number of frames (30 fps is 3, 4, 3, 3, 4,
/// 3, … rather than 3 throughout, which would play 11 % fast) and every frame is
/// within half a hundredth of its time. `fps` is within [`GIF_FPS`].
fn gif_delays_cs(fps: f64, frames: u64) -> impl Iterator<Item = u16> {
    let at = move |i: u64| (100.0 * i as f64 / fps).round();
    (0..frames).map(move |i| (at(i + 1) - at(i)) as u16)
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

/// The most points (line-strip vertices and positions, 12 bytes each) one recording
/// may hold: about 12 GB.
pub const MAX_RECORD_POINTS: u64 = 1_000_000_000;

/// Whether an executable named `name` is on PATH.
fn on_path(name: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| std::env::split_paths(&paths).any(|d| d.join(name).is_file()))
}

/// A recording's timing for `doc` with `args`' `--fps` and `--duration`, and whether
/// its scene moves, checked against [`MAX_RECORD_POINTS`].
fn record_timing(args: &RecordArgs, doc: &crate::scene::SceneDoc) -> anyhow::Result<(crate::rerun_sink::Timing, bool)> {
    let natural = crate::scene::build(doc, 0.0);
    let timing = timing(args.fps, args.duration, if natural.animated { natural.period_secs } else { 0.0 })?;
    // a recording is bounded too: 200k fibers for a minute at 30 fps would be 270 GB
    let frames = if natural.animated { timing.frames() } else { 1 };
    let per_frame = crate::rerun_sink::points_per_frame(&natural);
    let points = per_frame.saturating_mul(frames);
    if points > MAX_RECORD_POINTS {
        return Err(user_error(format!(
            "{per_frame} points per frame × {frames} frames is {points} points (about {} GB), above the bound of \
             {MAX_RECORD_POINTS}; fewer fibers, frames (--duration, --fps) or points per fiber (hopf.samples)",
            points * 12 / 1_000_000_000
        )));
    }
    Ok((timing, natural.animated))
}

/// A Rerun recording named `name` (a preset's, a scene file's or a slide's), of the
/// application `versor-NAME` (Rerun puts any character it does not take in an
/// application id as `-`, with a hash). Rerun keeps one blueprint (the layout) for
/// all the recordings of an application: with one for every versor recording, a
/// lecture's recordings opened together, or a second scene streamed to a viewer, all
/// took the layout of the last (the Hopf link's views laid out as the gimbal rig's).
fn recording_builder(name: &str) -> rerun::RecordingStreamBuilder {
    // (a view Ctrl+S saved is versor-SCENE-N already)
    let id = if name.starts_with("versor-") { name.to_owned() } else { format!("versor-{name}") };
    let app = rerun::ApplicationId::try_new(id).unwrap_or_else(|_| "versor".into());
    rerun::RecordingStreamBuilder::new(app).recording_name(name)
}

/// With `--spawn`: a viewer can be started (`rerun` on PATH, a display for its
/// window), said in one line where it cannot; nothing to check for `--connect`.
fn check_spawn(args: &RecordArgs) -> anyhow::Result<()> {
    if !args.spawn {
        return Ok(());
    }
    if !on_path("rerun") {
        return Err(user_error(
            "--spawn: no Rerun viewer (`rerun`) on PATH; install one with `pip install rerun-sdk==0.36.3`, \
             or write a file with -o OUT.rrd and open it later",
        ));
    }
    // the viewer is a window: without a display it cannot start, and says so at
    // length; one line here instead
    if !crate::process::has_display() {
        return Err(user_error(
            "--spawn: no display for the Rerun viewer (none of DISPLAY, WAYLAND_DISPLAY and WAYLAND_SOCKET is set); \
             write a file with -o OUT.rrd, or --serve and connect from a machine with one",
        ));
    }
    Ok(())
}

/// The stream `builder` makes to a viewer: one `--spawn` starts (or finds running),
/// or the one `--connect` names.
fn viewer_stream(args: &RecordArgs, builder: rerun::RecordingStreamBuilder) -> anyhow::Result<rerun::RecordingStream> {
    match &args.connect {
        Some(url) if !args.spawn => {
            builder.connect_grpc_opts(url.clone()).map_err(|e| user_error(format!("--connect {url}: {e}")))
        }
        _ => builder.spawn().map_err(|e| user_error(format!("--spawn: {e}"))),
    }
}

/// Why a viewer did not take what was sent to it, as one line.
fn viewer_error(args: &RecordArgs, e: impl std::fmt::Display) -> anyhow::Error {
    match &args.connect {
        Some(url) => {
            user_error(format!("--connect {url}: {e}; is a Rerun viewer running there? (start one with `rerun`)"))
        }
        None if args.spawn => user_error(format!("--spawn: the Rerun viewer did not take the recording: {e}")),
        None => anyhow::anyhow!("rerun: {e}"),
    }
}

/// `versor record --scene FOLDER -o DIR/`: each of a lecture's slides (the scene
/// files of FOLDER, [`crate::scene::SceneDoc::slides_in`]) as one recording,
/// `DIR/NAME.rrd` after the file's name and named so in the viewer, each what
/// recording its file alone with the same flags gives. Everything is checked before
/// the first is written, and the folder appears whole or not at all. With
/// `--connect` or `--spawn`, each is sent to the one viewer instead.
fn record_slides(args: &RecordArgs, dir: &str) -> anyhow::Result<()> {
    refuse_sets_with_folder(&args.scene.sets)?;
    let refuse = |what: String| {
        Err(user_error(format!(
            "{what}: a folder of slides is recorded to a folder of .rrd files, one a slide (-o DIR/), \
             or sent to a viewer, a recording a slide (--connect, --spawn)"
        )))
    };
    if args.serve {
        return refuse("--serve".to_owned());
    }
    let to_viewer = args.spawn || args.connect.is_some();
    let text = args.output.as_ref().map(|o| o.to_string_lossy()).unwrap_or_default();
    if let Some(out) = args.output.as_ref()
        && (text == "-" || !names_a_folder(out))
    {
        return refuse(format!("-o {text}"));
    }
    // (the flags first, so that a bad one is not taken for a slide's fault)
    timing(args.fps, args.duration, 0.0)?;
    let slides = lecture_slides(dir)?;
    let names = slide_names(&slides)?;
    let mut plans = Vec::with_capacity(slides.len());
    for ((path, doc), name) in slides.iter().zip(names) {
        let (timing, _) = record_timing(args, doc).map_err(|e| user_error(format!("{path}: {e:#}")))?;
        plans.push((name, doc, timing));
    }
    let rerr = |e: rerun::RecordingStreamError| anyhow::anyhow!("rerun: {e}");
    if to_viewer {
        // a recording a slide, each of its own application (one layout each), sent in
        // turn to the one viewer
        check_spawn(args)?;
        let bar = progress_bar(plans.len() as u64, "slides");
        for (i, (name, doc, timing)) in plans.iter().enumerate() {
            let rec = viewer_stream(args, recording_builder(name))?;
            let stats = crate::rerun_sink::record_until(&rec, doc, *timing, interrupted).map_err(rerr)?;
            if stats.stopped {
                let sent = format!("{i} of {} sent whole, {name} in part", count(plans.len() as u64, "slide"));
                return Err(Interrupted(sent.into()).into());
            }
            rec.flush_blocking().map_err(|e| viewer_error(args, e))?;
            bar.inc(1);
        }
        bar.finish_and_clear();
        let to = args.connect.as_ref().map_or_else(|| "the Rerun viewer".to_owned(), |url| url.clone());
        crate::say!("sent {} to {to}, a recording each", count(plans.len() as u64, "slide"));
        return Ok(());
    }
    let out = args.output.as_ref().context("an output")?;
    let dest = new_folder(out, None)?;
    let tmp = dest.path().to_path_buf();
    std::fs::create_dir_all(&tmp).map_err(|e| user_error(format!("-o {}: cannot create: {e}", out.display())))?;
    let bar = progress_bar(plans.len() as u64, "slides");
    for (name, doc, timing) in &plans {
        let file = tmp.join(format!("{name}.rrd"));
        let rec = recording_builder(name)
            .save(&file)
            .map_err(|e| user_error(format!("{}: cannot write: {e}", out.display())))?;
        let stats = crate::rerun_sink::record_until(&rec, doc, *timing, interrupted).map_err(rerr)?;
        if stats.stopped {
            return Err(Interrupted::default().into()); // the folder goes with `dest`
        }
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: flushing {}: {e}", file.display()))?;
        drop(rec); // writes the footer
        bar.inc(1);
    }
    check_interrupt()?;
    dest.commit()?;
    bar.finish_and_clear();
    crate::say!(
        "wrote {} to {}, a recording each; open them with `rerun {}*.rrd`",
        count(plans.len() as u64, "slide"),
        out.display(),
        crate::text::shell_word(&format!("{}/", text.trim_end_matches('/')))
    );
    Ok(())
}

fn run_record(args: &RecordArgs) -> anyhow::Result<()> {
    use crate::rerun_sink;
    if crate::scene::SceneDoc::is_folder(&args.scene.scene) {
        return record_slides(args, &args.scene.scene);
    }
    let doc = args.scene.load()?;
    let (timing, animated) = record_timing(args, &doc)?;
    // (named after the preset or file, or the scene for standard input)
    let source = &args.scene.scene;
    let name = Path::new(source).file_stem().and_then(|s| s.to_str()).filter(|_| source != "-");
    let builder = recording_builder(name.unwrap_or(doc.scene.as_str()));
    let rerr = |e: rerun::RecordingStreamError| anyhow::anyhow!("rerun: {e}");
    if args.output.as_deref() == Some(std::path::Path::new("-")) {
        // (rerun would keep a recording meant for a terminal in memory and drop it)
        refuse_terminal_stdout("versor record ... -o - | rerun -", "a file with -o OUT.rrd")?;
        let rec = builder.stdout().map_err(|e| user_error(format!("-o -: {e}")))?;
        let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: writing to standard output: {e}"))?;
        drop(rec); // writes the footer
        let frames = count(stats.frames, "frame");
        if stats.stopped {
            // (what was sent is a whole recording, only shorter)
            return Err(Interrupted(format!("{frames} of {} written to standard output", doc.scene).into()).into());
        }
        crate::say!("wrote {frames} of {} to standard output", doc.scene);
        return Ok(());
    }
    if let Some(path) = &args.output {
        if !path.extension().is_some_and(|e| e.eq_ignore_ascii_case("rrd")) {
            return Err(user_error(format!("-o {}: a Rerun recording is written as OUT.rrd", path.display())));
        }
        let tmp = AtomicFile::create(path)?;
        let rec = builder.save(tmp.path()).map_err(|e| user_error(format!("{}: cannot write: {e}", path.display())))?;
        let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
        if stats.stopped {
            return Err(Interrupted::default().into()); // the temporary file goes with `tmp`
        }
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: flushing {}: {e}", path.display()))?;
        drop(rec); // writes the footer
        check_interrupt()?;
        tmp.commit()?;
        // (a still scene is its one frame, whatever --duration asked)
        let span = if animated {
            format!("{} s at {} fps", short_fixed(timing.duration_secs), short(timing.fps))
        } else {
            "a still scene".to_owned()
        };
        crate::say!(
            "wrote {}: scene {}, {} ({span}), {} strips per frame; open it with `rerun {}`",
            path.display(),
            doc.scene,
            count(stats.frames, "frame"),
            stats.strips,
            crate::text::shell_word(&path.to_string_lossy())
        );
        return Ok(());
    }
    // the recording stream, and for --serve the host as a URL writes it
    let (rec, serve_host) = if args.spawn || args.connect.is_some() {
        check_spawn(args)?;
        (viewer_stream(args, builder)?, None)
    } else {
        let addr = args
            .bind
            .parse::<std::net::IpAddr>()
            .map_err(|_| user_error(format!("--bind {}: not an IP address", args.bind)))?;
        if args.port == 0 {
            // the port the system would pick could not be told to the viewer
            return Err(user_error("--port 0: choose a port in 1..=65535 (the viewer must be told it)"));
        }
        // rerun's server binds on its own thread, and a failure there (the port taken,
        // an address not of this machine) only ends the recording later as "server
        // thread shut down": try the address here first, and say why
        drop(
            std::net::TcpListener::bind((addr, args.port))
                .map_err(|e| user_error(format!("--serve on {}:{}: cannot listen there: {e}", args.bind, args.port)))?,
        );
        // rerun joins "host:port", as a URL does, so an IPv6 host goes in brackets
        let host = if addr.is_ipv6() { format!("[{addr}]") } else { addr.to_string() };
        let rec = builder
            .serve_grpc_opts(host.clone(), args.port, Default::default())
            .map_err(|e| user_error(format!("--serve on {}:{}: {e}", args.bind, args.port)))?;
        (rec, Some(host))
    };
    let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
    if stats.stopped {
        return Err(Interrupted(format!("{} of {} sent", count(stats.frames, "frame"), doc.scene).into()).into());
    }
    rec.flush_blocking().map_err(|e| viewer_error(args, e))?;
    crate::say!("sent {} of {}", count(stats.frames, "frame"), doc.scene);
    if let Some(host) = serve_host {
        let url = format!("rerun+http://{host}:{}/proxy", args.port);
        crate::say!("serving on {url} — connect with `rerun --connect {url}`; Ctrl-C to stop");
        while !interrupted() {
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        crate::say!("stopped serving");
    }
    Ok(())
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

/// `-o -` where standard output is a terminal: refused, since the bytes would only
/// scramble it, naming the pipe (`pipe`) and the file (`file`) to write instead.
fn refuse_terminal_stdout(pipe: &str, file: &str) -> anyhow::Result<()> {
    if io::stdout().is_terminal() {
        return Err(user_error(format!("-o -: standard output is a terminal; pipe it (`{pipe}`) or write {file}")));
    }
    Ok(())
}

/// What draws `versor render`'s pictures: the device, the renderer and the target
/// of the size and samples asked for, and the device's errors caught as they come.
struct Drawing<'a> {
    args: &'a RenderArgs,
    gpu: crate::render::Gpu,
    renderer: crate::render::Renderer,
    target: crate::render::offscreen::Target,
    device_error: std::sync::Arc<std::sync::Mutex<Option<String>>>,
}

impl<'a> Drawing<'a> {
    /// The adapter, the pipelines and the target for `args` (its size, samples,
    /// theme; `--verbose` names the adapter).
    fn new(args: &'a RenderArgs) -> anyhow::Result<Self> {
        use crate::render::{Gpu, Renderer, offscreen};
        let gpu = Gpu::new(args.verbose).map_err(|e| user_error(e.to_string()))?;
        let device_error = gpu.capture_errors();
        let mut renderer = Renderer::new(&gpu.device, offscreen::FORMAT, args.samples);
        renderer.theme = args.theme;
        let target = offscreen::Target::with_samples(&gpu.device, args.width, args.height, args.samples)
            .map_err(|e| user_error(format!("--width/--height: {e}")))?;
        Ok(Self { args, gpu, renderer, target, device_error })
    }

    /// What the device reported instead of panicking, as one line.
    fn check_device(&self) -> anyhow::Result<()> {
        match self.device_error.lock().ok().and_then(|mut e| e.take()) {
            Some(e) => {
                Err(user_error(format!("the graphics device failed at {}x{}: {e}", self.args.width, self.args.height)))
            }
            None => Ok(()),
        }
    }

    /// `scene` from `camera`: the picture, then its labels (unless `--no-text`) from
    /// where `memory` has them last frame, which it then keeps; `--transparent` draws
    /// it over black and over white.
    fn picture(
        &self,
        scene: &crate::scene::Scene,
        camera: &crate::render::Camera,
        memory: &std::cell::RefCell<crate::render::labels::Memory>,
    ) -> anyhow::Result<image::RgbaImage> {
        let (args, gpu) = (self.args, &self.gpu);
        // (each drawing of the frame's labels from the frames before's places: a
        // transparent frame draws them twice, over black and over white)
        let before = memory.take();
        let labels = |img: &mut image::RgbaImage| {
            if !args.no_text {
                let mut m = before.clone();
                crate::render::labels::draw(img, scene, camera, args.theme, Some(&mut m));
                *memory.borrow_mut() = m;
            }
        };
        if args.transparent {
            let img = self.target.render_transparent(&gpu.device, &gpu.queue, &self.renderer, scene, camera, labels);
            self.check_device()?;
            return Ok(img?);
        }
        let img = self.target.render_image(&gpu.device, &gpu.queue, &self.renderer, scene, camera);
        self.check_device()?;
        let mut img = img?;
        labels(&mut img);
        Ok(img)
    }
}

/// Checks that `args` can make a GIF: its sides are u16, its delays whole hundredths
/// of a second ([`GIF_FPS`]), and it has no partial transparency. `slides`: the GIFs
/// are a folder of slides' animations, whose refusals say how to make pictures of
/// them instead.
fn check_gif(args: &RenderArgs, slides: bool) -> anyhow::Result<()> {
    let (gif, rate, transparent) = if slides {
        (
            "a slide that moves is drawn as a GIF, which",
            "leave out --frames for a picture a slide",
            "leave out --frames",
        )
    } else {
        ("a GIF", "write numbered PNGs (-o DIR/) for another rate", "write -o OUT.png or numbered PNGs (-o DIR/)")
    };
    if u16::try_from(args.width).is_err() || u16::try_from(args.height).is_err() {
        return Err(user_error(format!(
            "--width/--height: {gif} is at most {} pixels a side, not {}x{}",
            u16::MAX,
            args.width,
            args.height
        )));
    }
    if !GIF_FPS.contains(&args.fps) {
        return Err(user_error(format!(
            "--fps {}: {gif} plays {} to {} frames a second (its delays are whole hundredths of a second); {rate}",
            short(args.fps),
            GIF_FPS.start(),
            GIF_FPS.end()
        )));
    }
    if args.transparent {
        return Err(user_error(format!("--transparent: {gif} has no partial transparency; {transparent}")));
    }
    Ok(())
}

/// Writes `frames` frames drawn by `frame_at` to `file` as a looping GIF of
/// `args`' size at its `--fps` (checked by [`check_gif`]), reduced to 256 colours
/// on another thread as the next is drawn ([`draw_and_encode`]).
fn write_gif(
    args: &RenderArgs,
    file: std::fs::File,
    frames: u64,
    frame_at: impl FnMut(u64) -> anyhow::Result<image::RgbaImage>,
) -> anyhow::Result<()> {
    let (gw, gh) = u16::try_from(args.width).ok().zip(u16::try_from(args.height).ok()).context("a GIF's sides")?;
    let mut enc = gif::Encoder::new(io::BufWriter::new(file), gw, gh, &[])
        .and_then(|mut enc| enc.set_repeat(gif::Repeat::Infinite).map(|()| enc))
        .context("writing the gif")?;
    let delays: Vec<u16> = gif_delays_cs(args.fps, frames).collect();
    draw_and_encode(
        frames,
        frame_at,
        |i, img| {
            // 256 colours and LZW, the slow part, away from the file
            let mut rgba = img.into_raw();
            let mut f = gif::Frame::from_rgba_speed(gw, gh, &mut rgba, 10);
            f.delay = delays[i as usize];
            f.dispose = gif::DisposalMethod::Background;
            f.make_lzw_pre_encoded();
            Ok(f)
        },
        |f| enc.write_lzw_pre_encoded_frame(&f).context("writing the gif"),
    )?;
    enc.into_inner().and_then(|mut out| Ok(out.flush()?)).context("writing the gif")
}

/// Where `versor render` writes, as named by `-o`, with `F` the file it writes to
/// (`()` while the arguments are checked, before anything is made on disk, then
/// the [`AtomicFile`] committed when the picture is whole; standard output has none).
enum RenderOutput<F = ()> {
    /// `-o -`: one PNG to standard output
    Stdout,
    Png(PathBuf, F),
    Gif(PathBuf, F),
    Dir(PathBuf, F),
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

/// `--samples N`: the multisampled picture or the one-sample draft.
fn check_samples(samples: u32) -> anyhow::Result<()> {
    use crate::render::offscreen::SAMPLES;
    if !matches!(samples, 1 | SAMPLES) {
        return Err(user_error(format!(
            "--samples {samples}: must be {SAMPLES} (anti-aliased) or 1 (a quicker draft)"
        )));
    }
    Ok(())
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

/// The slides of the folder `dir` ([`crate::scene::SceneDoc::slides_in`]), loaded.
fn lecture_slides(dir: &str) -> anyhow::Result<Vec<(String, crate::scene::SceneDoc)>> {
    crate::scene::SceneDoc::slides_in(dir).map_err(|e| user_error(e.0))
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

/// `versor render --scene FOLDER -o DIR/`: each of a lecture's slides (the scene
/// files of FOLDER, [`crate::scene::SceneDoc::slides_in`]) as one picture at
/// `--time`, `DIR/NAME.png` after the file's name, for a handout or another
/// program's slides; with `--frames N`, a slide whose scene moves as
/// `DIR/NAME.gif`, N frames from that moment (a still one stays a picture). Each
/// is what rendering its file alone to that name with the same flags draws.
/// Everything is checked before the first is drawn, and the folder appears whole
/// or not at all.
fn render_slides(args: &RenderArgs, dir: &str) -> anyhow::Result<()> {
    refuse_sets_with_folder(&args.scene.sets)?;
    // (a folder is all it can be)
    let text = args.output.to_string_lossy();
    if text == "-" || !names_a_folder(&args.output) {
        return Err(user_error(format!(
            "-o {text}: a folder of slides is drawn to a folder of pictures, one a slide: -o DIR/"
        )));
    }
    let frames = args.frames.unwrap_or(1);
    if frames == 0 {
        return Err(user_error("--frames 0: must be at least 1"));
    }
    if frames > MAX_FRAMES {
        return Err(user_error(format!("--frames {frames}: above the bound of {MAX_FRAMES}")));
    }
    if frames > 1 {
        check_fps(args.fps)?;
        check_gif(args, true)?;
    }
    if let Some(t) = args.time {
        check_time(t)?;
    }
    check_samples(args.samples)?;
    let slides = lecture_slides(dir)?;
    /// A slide as it is drawn.
    struct Shot<'d> {
        /// `NAME.png`, or `NAME.gif` for an animation
        file: String,
        frames_of: crate::scene::Frames<'d>,
        /// its moment (the first frame's), and the scene then
        time: f64,
        first: crate::scene::Scene,
        camera: crate::render::Camera,
        moving: bool,
    }
    let names = slide_names(&slides)?;
    let mut shots = Vec::with_capacity(slides.len());
    for ((_, doc), name) in slides.iter().zip(names) {
        let frames_of = crate::scene::Frames::new(doc);
        let time = args.time.or(doc.time_s).unwrap_or(0.0);
        let first = frames_of.at(time);
        let camera = parse_camera(args.camera.as_deref(), &first.views[0])?;
        let moving = frames > 1 && first.animated;
        let file = format!("{name}.{}", if moving { "gif" } else { "png" });
        shots.push(Shot { file, frames_of, time, first, camera, moving });
    }
    let dest = new_folder(&args.output, None)?;
    let drawing = Drawing::new(args)?;
    let tmp = dest.path().to_path_buf();
    std::fs::create_dir_all(&tmp)
        .map_err(|e| user_error(format!("-o {}: cannot create: {e}", args.output.display())))?;
    if frames == 1 {
        // pictures only: each drawn as the one before is encoded
        let bar = progress_bar(shots.len() as u64, "slides");
        draw_and_encode(
            shots.len() as u64,
            |i| {
                check_interrupt()?;
                let shot = &shots[i as usize];
                // (each slide's labels placed afresh)
                let img = drawing.picture(&shot.first, &shot.camera, &std::cell::RefCell::default())?;
                bar.inc(1);
                Ok(img)
            },
            |i, img| Ok(img.save_with_format(tmp.join(&shots[i as usize].file), image::ImageFormat::Png)?),
            |()| Ok(()),
        )?;
        bar.finish_and_clear();
    } else {
        let total = shots.iter().map(|s| if s.moving { frames } else { 1 }).sum();
        let bar = progress_bar(total, "frames");
        for shot in &shots {
            // the labels' places from frame to frame, as `versor render` keeps them
            let memory = std::cell::RefCell::new(crate::render::labels::Memory::default());
            let frame_at = |i: u64| -> anyhow::Result<image::RgbaImage> {
                check_interrupt()?;
                let scene =
                    if i == 0 { shot.first.clone() } else { shot.frames_of.at(shot.time + i as f64 / args.fps) };
                let img = drawing.picture(&scene, &shot.camera, &memory)?;
                bar.inc(1);
                Ok(img)
            };
            let path = tmp.join(&shot.file);
            if shot.moving {
                let f = std::fs::File::create(&path).with_context(|| format!("writing {}", path.display()))?;
                write_gif(args, f, frames, frame_at)?;
            } else {
                frame_at(0)?.save_with_format(&path, image::ImageFormat::Png)?;
            }
        }
        bar.finish_and_clear();
    }
    dest.commit()?;
    let (w, h) = (args.width, args.height);
    // (each at its file's moment unless --time named one)
    let at = args.time.map(|t| format!(", t = {} s", short(t))).unwrap_or_default();
    let moving = shots.iter().filter(|s| s.moving).count() as u64;
    let animations = if frames > 1 {
        format!(", {} of {} at {} fps", count(moving, "animation"), count(frames, "frame"), short(args.fps))
    } else {
        String::new()
    };
    crate::say!("wrote {} to {} ({w}x{h}{at}{animations})", count(shots.len() as u64, "slide"), args.output.display());
    Ok(())
}

fn run_render(args: &RenderArgs) -> anyhow::Result<()> {
    // a folder: a lecture's slides, a picture each
    let scene = &args.scene.scene;
    if crate::scene::SceneDoc::is_folder(scene) {
        return render_slides(args, scene);
    }
    let doc = args.scene.load()?;
    let time = check_time(args.time.or(doc.time_s).unwrap_or(0.0))?;
    let frames_of = crate::scene::Frames::new(&doc);
    let first = frames_of.at(time);
    let camera = parse_camera(args.camera.as_deref(), &first.views[0])?;
    let text = args.output.to_string_lossy();
    let extension = args.output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    // (a folder named as a picture, `-o out.png` where out.png is a folder, is refused
    // as one rather than filled with frames)
    let picture = matches!(extension.as_deref(), Some("png" | "gif"));
    let out = if text == "-" {
        // (checked before any GPU work)
        refuse_terminal_stdout("versor render ... -o - | display", "-o OUT.png")?;
        RenderOutput::Stdout
    } else if text.ends_with('/') || (args.output.is_dir() && !picture) {
        RenderOutput::Dir(args.output.clone(), ())
    } else {
        match extension.as_deref() {
            Some("png") => RenderOutput::Png(args.output.clone(), ()),
            Some("gif") => RenderOutput::Gif(args.output.clone(), ()),
            // (a name with no extension is most likely a folder meant for frames)
            None => {
                return Err(user_error(format!(
                    "-o {text}: expected OUT.png, OUT.gif or DIR/ (numbered PNGs in a new folder: -o {text}/)"
                )));
            }
            Some(_) => return Err(user_error(format!("-o {text}: expected OUT.png, OUT.gif or DIR/"))),
        }
    };
    let frames = match (&out, args.frames) {
        (_, Some(0)) => return Err(user_error("--frames 0: must be at least 1")),
        (RenderOutput::Png(..), Some(n)) if n > 1 => {
            return Err(user_error(format!("--frames {n} with a .png: use -o OUT.gif or -o DIR/ for an animation")));
        }
        (RenderOutput::Stdout, Some(n)) if n > 1 => {
            return Err(user_error(format!(
                "--frames {n} to standard output: one PNG goes there; use -o OUT.gif or -o DIR/ for an animation"
            )));
        }
        (RenderOutput::Png(..) | RenderOutput::Stdout, _) => 1,
        (_, Some(n)) => n,
        (_, None) => timing(args.fps, None, if first.animated { first.period_secs } else { 0.0 })?.frames(),
    };
    if frames > MAX_FRAMES {
        return Err(user_error(format!("--frames {frames}: above the bound of {MAX_FRAMES}")));
    }
    check_fps(args.fps)?;
    check_samples(args.samples)?;
    if matches!(out, RenderOutput::Gif(..)) {
        check_gif(args, false)?;
    }
    // check the destination before any GPU work
    let out = match out {
        RenderOutput::Stdout => RenderOutput::Stdout,
        RenderOutput::Png(p, ()) => {
            let f = AtomicFile::create(&p)?;
            RenderOutput::Png(p, f)
        }
        RenderOutput::Gif(p, ()) => {
            let f = AtomicFile::create(&p)?;
            RenderOutput::Gif(p, f)
        }
        RenderOutput::Dir(d, ()) => {
            let f = new_folder(&d, Some("NAME.png"))?;
            RenderOutput::Dir(d, f)
        }
    };
    let drawing = Drawing::new(args)?;
    let (gpu, target) = (&drawing.gpu, &drawing.target);
    let (w, h) = (args.width, args.height);
    let bar = progress_bar(frames, "frames");
    // the labels' places from frame to frame (see `labels::Memory`)
    let memory = std::cell::RefCell::new(crate::render::labels::Memory::default());
    let frame_at = |i: u64| -> anyhow::Result<image::RgbaImage> {
        check_interrupt()?;
        let t = time + i as f64 / args.fps;
        let scene = if i == 0 { first.clone() } else { frames_of.at(t) };
        drawing.picture(&scene, &camera, &memory)
    };
    if let Some(n) = args.bench {
        let (mut times, mut triangles) = (Vec::new(), 0);
        for _ in 0..n.max(1) {
            let t0 = std::time::Instant::now();
            // render's two halves, to keep the frame's triangle count
            triangles = target.draw(&gpu.device, &gpu.queue, &drawing.renderer, &first, &camera);
            let pixels = target.read(&gpu.device, &gpu.queue);
            drawing.check_device()?;
            pixels?;
            times.push(t0.elapsed().as_secs_f64() * 1e3);
        }
        times.sort_by(f64::total_cmp);
        let mean = times.iter().sum::<f64>() / times.len() as f64;
        crate::say!(
            "frame time over {} at {w}x{h}: mean {mean:.2} ms, median {:.2} ms, min {:.2} ms ({} circles, {} triangles) on {}",
            count(times.len() as u64, "frame"),
            times[times.len() / 2],
            times[0],
            first.circle_count(),
            triangles,
            crate::render::gpu::describe(&gpu.adapter.get_info())
        );
        if let Some(rss) = crate::process::memory_mib("VmHWM") {
            crate::say!("peak resident memory: {rss:.0} MiB");
        }
    }
    // an animation's frame, counted on the progress bar
    let counted = |i: u64| -> anyhow::Result<image::RgbaImage> {
        let img = frame_at(i)?;
        bar.inc(1);
        Ok(img)
    };
    match out {
        RenderOutput::Stdout => {
            let img = frame_at(0)?;
            // (encoded whole first: an error leaves nothing half written on the pipe)
            let mut png = Vec::new();
            img.write_to(&mut io::Cursor::new(&mut png), image::ImageFormat::Png).context("encoding the PNG")?;
            let mut stdout = io::stdout().lock();
            stdout.write_all(&png).and_then(|()| stdout.flush()).context("writing to stdout")?;
            crate::say!("wrote a PNG to standard output ({w}x{h}, t = {} s)", short(time));
        }
        RenderOutput::Png(p, dest) => {
            let img = frame_at(0)?;
            img.save_with_format(dest.path(), image::ImageFormat::Png)
                .with_context(|| format!("writing {}", p.display()))?;
            dest.commit()?;
            crate::say!("wrote {} ({w}x{h}, t = {} s)", p.display(), short(time));
        }
        RenderOutput::Gif(p, dest) => {
            write_gif(args, dest.file()?, frames, counted)?;
            dest.commit()?;
            bar.finish_and_clear();
            crate::say!("wrote {} ({}, {w}x{h}, {} fps)", p.display(), count(frames, "frame"), short(args.fps));
        }
        RenderOutput::Dir(d, dest) => {
            let tmp = dest.path().to_path_buf();
            std::fs::create_dir_all(&tmp).map_err(|e| user_error(format!("-o {}: cannot create: {e}", d.display())))?;
            // (the folder of frames goes with `dest` if this fails)
            draw_and_encode(
                frames,
                counted,
                |i, img| Ok(img.save_with_format(tmp.join(format!("frame_{i:04}.png")), image::ImageFormat::Png)?),
                |()| Ok(()),
            )?;
            dest.commit()?;
            bar.finish_and_clear();
            crate::say!("wrote {} to {} ({w}x{h}, {} fps)", count(frames, "frame"), d.display(), short(args.fps));
        }
    }
    Ok(())
}

/// Draws frames 0..`frames` with `frame_at` on this thread while another thread
/// encodes them (`encode`, frames that wait for it side by side on the cores) and
/// hands the results to `consume` in frame order.
///
/// Why: encoding can take longer than drawing (a 1280×720 frame of the belt trick:
/// about 35 ms to draw, 60 ms more to reduce to 256 colours and compress for a GIF),
/// and one after the other left a core idle (60 such frames: 5.6 → 3.7 s). Each
/// frame is encoded on its own, so the output does not depend on how frames were
/// grouped. The first error, drawing or encoding, stops both.
fn draw_and_encode<T: Send>(
    frames: u64,
    mut frame_at: impl FnMut(u64) -> anyhow::Result<image::RgbaImage>,
    encode: impl Fn(u64, image::RgbaImage) -> anyhow::Result<T> + Sync,
    mut consume: impl FnMut(T) -> anyhow::Result<()> + Send,
) -> anyhow::Result<()> {
    use rayon::prelude::*;
    let batch = rayon::current_num_threads().max(1);
    let (tx, rx) = std::sync::mpsc::sync_channel::<(u64, image::RgbaImage)>(batch);
    std::thread::scope(|scope| {
        let encode = &encode;
        let encoder = scope.spawn(move || -> anyhow::Result<()> {
            let mut waiting = Vec::with_capacity(batch);
            while let Ok(first) = rx.recv() {
                waiting.push(first);
                waiting.extend(rx.try_iter().take(batch - 1));
                let done: Vec<anyhow::Result<T>> = waiting.par_drain(..).map(|(i, img)| encode(i, img)).collect();
                for t in done {
                    consume(t?)?;
                }
            }
            Ok(())
        });
        let mut drawn = Ok(());
        for i in 0..frames {
            match frame_at(i) {
                // a closed channel: the encoder stopped on an error, reported below
                Ok(img) => {
                    if tx.send((i, img)).is_err() {
                        break;
                    }
                }
                Err(e) => {
                    drawn = Err(e);
                    break;
                }
            }
        }
        drop(tx);
        let encoded = encoder.join().unwrap_or_else(|_| Err(anyhow::anyhow!("the encoder stopped")));
        drawn.and(encoded)
    })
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

    #[test]
    fn gif_delays_keep_the_rate_in_whole_hundredths() {
        // 30 fps: frames end at 3.33, 6.67, 10 hundredths, rounded 3, 7, 10
        assert_eq!(gif_delays_cs(30.0, 6).collect::<Vec<_>>(), [3, 4, 3, 3, 4, 3]);
        // 12 fps: 8.33, 16.67, 25
        assert_eq!(gif_delays_cs(12.0, 3).collect::<Vec<_>>(), [8, 9, 8]);
        assert_eq!(gif_delays_cs(2.5, 2).collect::<Vec<_>>(), [40, 40]);
        // ten seconds of frames last ten seconds, whether the rate divides 100 or not
        for fps in [7.0, 24.0, 29.97, 30.0, 50.0] {
            let n = (fps * 10.0_f64).round() as u64;
            let total: u64 = gif_delays_cs(fps, n).map(u64::from).sum();
            assert!((total as f64 - 100.0 * n as f64 / fps).abs() <= 0.5, "{fps}: {total}");
        }
        // the ends of the playable rates: no delay under 2 (slowed by viewers) or past u16
        for fps in [*GIF_FPS.start(), *GIF_FPS.end()] {
            assert!(gif_delays_cs(fps, 20).all(|d| d >= 2), "{fps}");
        }
        assert_eq!(gif_delays_cs(*GIF_FPS.start(), 1).next(), Some(50_000));
    }
}
