#![doc = include_str!("../README.md")]

/// El pico de memoria residente de este proceso, en MiB (`VmHWM` de
/// `/proc/self/status`), o `None` fuera de Linux.
pub fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}
