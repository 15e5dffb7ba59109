//! Facts about this process that the benchmarks print, how it allocates,
//! whether it has a display to open windows on, and how it says things on stderr.

/// `eprintln!` that cannot panic: one line to stderr, dropped if stderr is closed.
///
/// `eprintln!` panics when its write fails, and `versor render --bench 3 … 2>&1 |
/// head -1` closes stderr after its first line: the next line aborted the render
/// before its picture was written. What versor says on stderr is for a person; with
/// no one left to read it, the work goes on.
///
/// ```
/// versor::say!("wrote {} frames", 3);
/// ```
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {{
        use ::std::io::Write as _;
        // (a control character from a file, an escape sequence, written as text)
        let line = ::std::format!($($arg)*);
        let _ = ::std::writeln!(::std::io::stderr(), "{}", $crate::text::printable(&line));
    }};
}

/// A memory figure of this process from `/proc/self/status` in MiB (Linux), if known:
/// `"VmRSS"` is the resident memory now, `"VmHWM"` its peak.
///
/// ```
/// # use versor::process::memory_mib;
/// if cfg!(target_os = "linux") {
///     assert!(memory_mib("VmRSS").is_some_and(|m| m > 0.0));
/// }
/// assert_eq!(memory_mib("NoSuchField"), None);
/// ```
#[must_use]
pub fn memory_mib(field: &str) -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.strip_prefix(field).is_some_and(|rest| rest.starts_with(':')))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// Whether the environment variable `name` is set to something: an empty value
/// counts as unset, as the display libraries read it.
///
/// ```
/// # use versor::process::env_is_set;
/// assert!(!env_is_set("VERSOR_NO_SUCH_VARIABLE"));
/// ```
#[must_use]
pub fn env_is_set(name: &str) -> bool {
    std::env::var_os(name).is_some_and(|v| !v.is_empty())
}

/// The variables through which a Linux process finds a display (X11, Wayland).
pub const DISPLAY_VARIABLES: [&str; 3] = ["DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"];

/// Whether a window could find a display: on Linux, one of [`DISPLAY_VARIABLES`]
/// is set and not empty (whether it answers is another matter); elsewhere, always.
///
/// ```
/// # use versor::process::has_display;
/// if !cfg!(target_os = "linux") {
///     assert!(has_display());
/// }
/// ```
#[must_use]
pub fn has_display() -> bool {
    !cfg!(target_os = "linux") || DISPLAY_VARIABLES.into_iter().any(env_is_set)
}

/// Tells glibc to keep freed memory for reuse: blocks up to 32 MiB (its ceiling for
/// this) come from the heap, and up to 256 MiB freed stays there. Call it first, while
/// the process has one thread; elsewhere than Linux with glibc it does nothing.
///
/// Why: glibc hands allocations above 128 KiB to the kernel as fresh pages and gives
/// them back when freed, so every frame of a recording (megabytes of line strips, and
/// the Arrow buffers made from them) paid for its pages again: 70,000–110,000 page
/// faults for four seconds of the spinning fibration. Keeping them cut that to
/// ~30,000 and the recording's CPU and wall time by about a fifth (medians of 8 runs
/// each). The `versor` binary calls it before anything else, and so do the benches,
/// to measure what it does.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets allocator parameters; the caller is the only thread.
    #[allow(unsafe_code)]
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 256 << 20);
    }
}
