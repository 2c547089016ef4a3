//! The process's peak resident memory, which batch commands print so that a cluster job's
//! memory request can be sized from a run's log.

/// The peak resident set size of this process in MB (`VmHWM` of `/proc/self/status`), where the
/// system reports it (Linux).
pub fn peak_resident_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// `; peak memory N MB` for the end of a command's last line, or nothing where it is unknown.
pub fn peak_memory_clause() -> String {
    peak_resident_mb()
        .map(|mb| format!("; peak memory {mb:.0} MB"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_grows_with_what_the_process_touched() {
        let Some(before) = peak_resident_mb() else {
            return; // Not Linux: nothing to read.
        };
        let touched = vec![1u8; 64 << 20];
        let after = peak_resident_mb().unwrap();
        assert!(touched.iter().all(|&b| b == 1));
        // The 64 MiB are resident at once, on top of whatever else is; the peak before may
        // have been reached by earlier tests of this process and freed since, so it is only
        // a lower bound.
        assert!(
            after >= before && after >= 64.0,
            "{before} MB, then {after} MB"
        );
    }
}
