//! Writing outputs whole or not at all, and the error a person can fix.

use std::path::{Path, PathBuf};

/// A mistake in what the user typed or supplied: reported as one line, exit 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UserError(pub String);

/// A run stopped by Ctrl-C (or SIGTERM) before it finished; the exit code is 130. It
/// says what became of the output: by default ([`Interrupted::default`]) nothing was
/// written (a file being written is removed); a stream already sent says how much.
#[derive(Debug, thiserror::Error)]
#[error("interrupted: {0}")]
pub struct Interrupted(pub std::borrow::Cow<'static, str>);

impl Default for Interrupted {
    fn default() -> Self {
        Self("nothing was written".into())
    }
}

static STOP: std::sync::OnceLock<std::sync::Arc<std::sync::atomic::AtomicBool>> = std::sync::OnceLock::new();

/// From now on, Ctrl-C and SIGTERM ask the run to stop (see [`interrupted`]) instead of
/// killing it at once, so that a half-written output can be removed; a second one
/// kills it (exit 130).
pub fn stop_on_interrupt() {
    #[cfg(unix)]
    {
        let flag = STOP.get_or_init(Default::default);
        for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // the second signal exits; the first only sets the flag
            let _ = signal_hook::flag::register_conditional_shutdown(signal, 130, std::sync::Arc::clone(flag));
            let _ = signal_hook::flag::register(signal, std::sync::Arc::clone(flag));
        }
    }
}

/// Whether Ctrl-C or SIGTERM arrived since [`stop_on_interrupt`].
#[must_use]
pub fn interrupted() -> bool {
    STOP.get().is_some_and(|f| f.load(std::sync::atomic::Ordering::SeqCst))
}

/// `Err(Interrupted)` once Ctrl-C or SIGTERM arrived: for the loops of long runs.
pub fn check_interrupt() -> anyhow::Result<()> {
    if interrupted() { Err(Interrupted::default().into()) } else { Ok(()) }
}

/// Shorthand for a [`UserError`] as an `anyhow::Error`.
pub fn user_error(msg: impl Into<String>) -> anyhow::Error {
    UserError(msg.into()).into()
}

/// A file written under a temporary name in the target's folder and renamed onto
/// the target by [`AtomicFile::commit`]; dropped without commit, it is removed. A
/// target that is a link is written through it (the file it names is replaced, as a
/// shell's `>` writes it). A target that is a stream, not a file (`/dev/null`,
/// `/dev/stdout`, a named pipe), is written as it is, in place: renaming a file onto
/// it would put a file where the device or the pipe was.
pub struct AtomicFile {
    tmp: PathBuf,
    target: PathBuf,
    dest: PathBuf,
    stream: bool,
    committed: bool,
}

impl AtomicFile {
    /// Checks that the target's folder exists and takes a new file, and reserves a
    /// temporary path beside `target` (beside the file it links to, for a link); a
    /// stream is taken as it is.
    pub fn create(target: &Path) -> anyhow::Result<Self> {
        if target.is_dir() {
            return Err(user_error(format!("{}: is a folder, not a file", target.display())));
        }
        // (a link that names nothing yet is replaced, as one that names a file would
        // be if it could not be followed)
        let is_link = target.symlink_metadata().is_ok_and(|m| m.file_type().is_symlink());
        let dest = if is_link {
            std::fs::canonicalize(target).unwrap_or_else(|_| target.to_path_buf())
        } else {
            target.to_path_buf()
        };
        if std::fs::metadata(&dest).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
            return Ok(Self { tmp: dest.clone(), target: target.to_path_buf(), dest, stream: true, committed: false });
        }
        let tmp = temporary_beside(target, &dest)?;
        // a folder that exists but takes no files (read-only, /proc, no permission)
        // is found now, before minutes of work, not when the output is written
        std::fs::File::create(&tmp)
            .and_then(|f| {
                drop(f);
                std::fs::remove_file(&tmp)
            })
            .map_err(|e| user_error(format!("{}: cannot write: {e}", target.display())))?;
        Ok(Self { tmp, target: target.to_path_buf(), dest, stream: false, committed: false })
    }

    /// Reserves a temporary folder beside `folder` (beside the folder it links to,
    /// for a link), for output that [`AtomicFile::commit`] renames onto it: `folder`
    /// may exist, empty (the caller checks that), or not yet; anything else there is
    /// refused.
    pub fn for_folder(folder: &Path) -> anyhow::Result<Self> {
        // (`frames/` as `frames`: a file there is found now, not when it is renamed onto)
        let plain: PathBuf = folder.components().collect();
        let real = std::fs::canonicalize(&plain).unwrap_or(plain);
        if real.exists() && !real.is_dir() {
            return Err(user_error(format!("{}: is not a folder", folder.display())));
        }
        let tmp = temporary_beside(folder, &real)?;
        // (a folder that takes no new folders is found now, as in `create`)
        std::fs::create_dir(&tmp)
            .and_then(|()| std::fs::remove_dir(&tmp))
            .map_err(|e| user_error(format!("{}: cannot write: {e}", folder.display())))?;
        Ok(Self { tmp, target: folder.to_path_buf(), dest: real, stream: false, committed: false })
    }

    /// The temporary path being written (a stream's own path).
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Creates (truncates) the temporary file for writing, or opens the stream.
    pub fn file(&self) -> anyhow::Result<std::fs::File> {
        std::fs::File::create(&self.tmp)
            .map_err(|e| user_error(format!("{}: cannot write: {e}", self.target.display())))
    }

    /// Renames the temporary file onto the target (a stream has been written already;
    /// an empty folder there is replaced).
    pub fn commit(mut self) -> anyhow::Result<()> {
        if self.dest.is_dir() {
            std::fs::remove_dir(&self.dest)
                .map_err(|e| user_error(format!("{}: cannot write: {e}", self.target.display())))?;
        }
        if !self.stream {
            std::fs::rename(&self.tmp, &self.dest)
                .map_err(|e| user_error(format!("{}: cannot write: {e}", self.target.display())))?;
        }
        self.committed = true;
        Ok(())
    }
}

/// A temporary name beside `path`, in its folder, which must exist (said of `shown`,
/// the output as the user named it).
fn temporary_beside(shown: &Path, path: &Path) -> anyhow::Result<PathBuf> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(user_error(format!("{}: the output folder {} does not exist", shown.display(), dir.display())));
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    Ok(dir.join(format!(".{name}.{}.tmp", std::process::id())))
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.committed && !self.stream {
            // a file, or the folder of numbered frames
            if self.tmp.is_dir() {
                let _ = std::fs::remove_dir_all(&self.tmp);
            } else {
                let _ = std::fs::remove_file(&self.tmp);
            }
        }
    }
}
