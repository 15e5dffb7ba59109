//! The command line: `versor convert` (and the scene commands as they arrive).
//!
//! Errors a person can fix (a bad flag, a bad row, a missing folder) are
//! [`UserError`]s: one line on stderr and exit code 2. Anything else is exit 1.

use crate::convert::{self, Converter, Kind};
use anyhow::Context as _;
use clap::{Parser, Subcommand};
use std::io::{self, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};

/// A mistake in what the user typed or supplied: reported as one line, exit 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UserError(pub String);

/// Shorthand for a [`UserError`] as an `anyhow::Error`.
pub fn user_error(msg: impl Into<String>) -> anyhow::Error {
    UserError(msg.into()).into()
}

/// versor: make 3D rotations visible.
#[derive(Debug, Parser)]
#[command(name = "versor", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Convert rotations between quat, matrix, axis-angle, rotvec, mrp and euler:SEQ.
    ///
    /// With VALUES, converts one rotation. Without, reads one rotation per row from
    /// stdin (comma- or space-separated) and writes one row per input row.
    #[command(after_help = CONVERT_HELP)]
    Convert(ConvertArgs),
}

const CONVERT_HELP: &str = "\
KIND: quat (w x y z), matrix (9 numbers, row-major), axis-angle (x y z angle),
      rotvec, mrp, euler:SEQ with SEQ as in scipy (upper case intrinsic \"ZYX\",
      lower case extrinsic \"zyx\"; 12 sequences each).

Examples:
  versor convert --from euler:ZYX --to quat --degrees 90 0 0
  versor convert --from quat --to matrix 0.7071068 0 0 0.7071068
  versor convert --from matrix --to euler:zyx < rotations.csv > angles.csv";

/// Arguments of `versor convert`.
#[derive(Debug, clap::Args)]
pub struct ConvertArgs {
    /// Input representation.
    #[arg(long, value_name = "KIND", value_parser = parse_kind)]
    pub from: Kind,
    /// Output representation.
    #[arg(long, value_name = "KIND", value_parser = parse_kind)]
    pub to: Kind,
    /// Angles (Euler angles, the axis-angle angle, rotation vectors) in degrees.
    #[arg(long)]
    pub degrees: bool,
    /// Write the rows to FILE (complete or not at all) instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// One rotation's numbers; without them, rows are read from stdin.
    #[arg(value_name = "VALUES", allow_negative_numbers = true)]
    pub values: Vec<String>,
}

fn parse_kind(s: &str) -> Result<Kind, String> {
    s.parse().map_err(|e: convert::KindError| e.to_string())
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Convert(args) => run_convert(&args),
    }
}

fn run_convert(args: &ConvertArgs) -> anyhow::Result<()> {
    let converter = Converter { from: args.from, to: args.to, degrees: args.degrees };
    if !args.values.is_empty() {
        let joined = args.values.join(" ");
        let mut numbers = Vec::new();
        let result = convert::parse_numbers(&joined, &mut numbers)
            .and_then(|()| converter.convert(&numbers))
            .map_err(|e| user_error(format!("VALUES: {e}")))?;
        let sep = if joined.contains(',') { b',' } else { b' ' };
        let mut line = Vec::new();
        convert::format_row(result.as_slice(), sep, &mut line);
        write_output(args.output.as_deref(), |w| Ok(w.write_all(&line)?))?;
        if result.gimbal_lock {
            eprintln!("warning: gimbal lock: the third angle was set to 0; the angles still reproduce the rotation");
        }
        return Ok(());
    }
    if io::stdin().is_terminal() {
        eprintln!("reading rows from stdin (one rotation per row; Ctrl-D to end)");
    }
    let stdin = io::stdin().lock();
    let summary = write_output(args.output.as_deref(), |w| {
        convert::convert_stream(io::BufReader::with_capacity(1 << 16, stdin), w, &converter).map_err(|e| match e {
            convert::StreamError::Io(io) => anyhow::Error::from(io),
            other => user_error(other.to_string()),
        })
    })?;
    if let Some(first) = summary.first_locked_row {
        eprintln!(
            "warning: gimbal lock in {} of {} rows (first: row {first}): the third angle was set to 0; the angles still reproduce the rotation",
            summary.locked_rows, summary.rows
        );
    }
    Ok(())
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
            tmp.commit()?;
            Ok(value)
        }
    }
}

/// A file written under a temporary name in the target's folder and renamed onto
/// the target by [`AtomicFile::commit`]; dropped without commit, it is removed.
pub struct AtomicFile {
    tmp: PathBuf,
    target: PathBuf,
    committed: bool,
}

impl AtomicFile {
    /// Checks the target's folder and reserves a temporary path beside `target`.
    pub fn create(target: &Path) -> anyhow::Result<Self> {
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(user_error(format!(
                "{}: the output folder {} does not exist",
                target.display(),
                dir.display()
            )));
        }
        if target.is_dir() {
            return Err(user_error(format!("{}: is a folder, not a file", target.display())));
        }
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        Ok(Self { tmp, target: target.to_path_buf(), committed: false })
    }

    /// The temporary path being written.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Creates (truncates) the temporary file for writing.
    pub fn file(&self) -> anyhow::Result<std::fs::File> {
        std::fs::File::create(&self.tmp)
            .map_err(|e| user_error(format!("{}: cannot write: {e}", self.target.display())))
    }

    /// Renames the temporary file onto the target.
    pub fn commit(mut self) -> anyhow::Result<()> {
        std::fs::rename(&self.tmp, &self.target)
            .map_err(|e| user_error(format!("{}: cannot write: {e}", self.target.display())))?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}
