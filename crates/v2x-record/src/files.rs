//! Reading the files a user hands in (scenario and sweep files, a recorded run's
//! scenario): bounded in size, regular files only, valid UTF-8, every error naming the
//! file and what is wrong with it.

use std::path::Path;
use v2x_core::config::{Config, ConfigError};

/// Largest scenario or sweep file read [bytes]: parsing takes tens of times the text.
pub const MAX_FILE_BYTES: u64 = 4 << 20;

/// Read a TOML file of at most [`MAX_FILE_BYTES`]: a regular file (not a FIFO, a device
/// or a directory), valid UTF-8. Errors name the file and what is wrong, once.
pub fn read_text_file(path: &Path) -> Result<String, ConfigError> {
    use std::io::Read;
    let io = |why: String| ConfigError::Io { path: path.display().to_string(), why };
    let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
    if !meta.is_file() {
        let what = if meta.is_dir() { "a directory" } else { "not a regular file (a FIFO, socket or device)" };
        return Err(io(format!("{what}: give a TOML file")));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(io(format!("{} bytes: a scenario file is at most {} MiB", meta.len(), MAX_FILE_BYTES >> 20)));
    }
    let f = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
    let mut text = String::new();
    // The size may change after the check: read no more than the limit.
    f.take(MAX_FILE_BYTES + 1).read_to_string(&mut text).map_err(|e| io(e.to_string()))?;
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(io(format!("more than {} MiB: a scenario file is at most that", MAX_FILE_BYTES >> 20)));
    }
    Ok(text)
}

/// Read and parse a scenario file (not yet validated: [`v2x_core::scenario::Scenario::new`]
/// does that).
pub fn config_from_file(path: &Path) -> Result<Config, ConfigError> {
    let text = read_text_file(path)?;
    let mut c = Config::from_toml_str(&text, &path.display().to_string())?;
    locate_trace(&mut c, path.parent().unwrap_or(Path::new("")))?;
    Ok(c)
}

/// A scenario's trace file (`vehicles.trace.file`), relative to the scenario file's
/// directory `base`, made absolute (written scenarios and split processes read the same
/// file), and its SHA-256 filled in when the scenario does not give one: the trace's
/// content is part of the scenario.
pub fn locate_trace(c: &mut Config, base: &Path) -> Result<(), ConfigError> {
    use sha2::Digest;
    let t = &mut c.vehicles.trace;
    if t.file.is_empty() {
        return Ok(());
    }
    let io = |path: &Path, why: String| ConfigError::Io { path: path.display().to_string(), why };
    let p = base.join(&t.file);
    let p = std::path::absolute(&p).map_err(|e| io(&p, e.to_string()))?;
    if t.sha256.is_empty() {
        let mut f =
            std::fs::File::open(&p).map_err(|e| io(&p, format!("cannot read the trace (vehicles.trace.file): {e}")))?;
        let mut h = sha2::Sha256::new();
        std::io::copy(&mut f, &mut h).map_err(|e| io(&p, format!("cannot read the trace: {e}")))?;
        t.sha256 = crate::inputs::to_hex(&h.finalize());
    }
    t.file = p.display().to_string();
    Ok(())
}
