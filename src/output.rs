//! Writing outputs whole or not at all, and the error a person can fix.

use std::path::{Path, PathBuf};

/// A mistake in what the user typed or supplied: reported as one line, exit 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UserError(pub String);

/// Shorthand for a [`UserError`] as an `anyhow::Error`.
pub fn user_error(msg: impl Into<String>) -> anyhow::Error {
    UserError(msg.into()).into()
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
