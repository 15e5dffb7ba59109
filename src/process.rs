//! Facts about this process that the benchmarks print.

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
