//! What is wrong with a scenario, and the checks every section uses to say so: each
//! error names the key (a dotted path) and its allowed range.

/// An error in a scenario: the key (as a dotted path) and what is wrong with it.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read config {path}: {why}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
    /// Not TOML, an unknown key, or a value of the wrong type.
    #[error("config {origin}: key `{key}`: {message}")]
    Parse {
        /// The file or "built-in".
        origin: String,
        /// The dotted key path serde reached.
        key: String,
        /// The parser's message.
        message: String,
    },
    /// Not TOML or a value that fits no type, where the parser knows the line but not
    /// the key.
    #[error("config {origin}, line {line} (`{source_line}`): {message}")]
    ParseAt {
        /// The file or "built-in".
        origin: String,
        /// The line [1-based].
        line: usize,
        /// That line's text (trimmed, at most 80 characters).
        source_line: String,
        /// The parser's message.
        message: String,
    },
    /// A value outside its allowed range or inconsistent with another one.
    #[error("config key `{key}` = {value}: {allowed}")]
    Range {
        /// The dotted key path.
        key: String,
        /// The offending value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

/// The serde path of a TOML error, or, when the parser failed before reaching a key
/// (a malformed value such as an integer too large), the line and its text.
pub fn toml_error(origin: &str, text: &str, e: serde_path_to_error::Error<toml::de::Error>) -> ConfigError {
    let key = e.path().to_string();
    let inner = e.into_inner();
    if key.is_empty() || key == "." {
        if let Some(span) = inner.span() {
            let start = span.start.min(text.len());
            let line = text.as_bytes()[..start].iter().filter(|&&b| b == b'\n').count() + 1;
            let src = text.lines().nth(line - 1).unwrap_or("").trim();
            return ConfigError::ParseAt {
                origin: origin.to_string(),
                line,
                source_line: src.chars().take(80).collect(),
                message: inner.message().trim().to_string(),
            };
        }
    }
    ConfigError::Parse { origin: origin.to_string(), key, message: inner.message().trim().to_string() }
}

pub(super) fn range_err(key: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> ConfigError {
    ConfigError::Range { key: key.to_string(), value: value.to_string(), allowed: allowed.into() }
}

pub(super) fn pos(key: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(range_err(key, v, "must be a finite number > 0"))
    }
}

pub(super) fn within(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(range_err(key, v, format!("allowed range is [{lo}, {hi}]")))
    }
}

pub(super) fn within_u(key: &str, v: u32, lo: u32, hi: u32) -> Result<(), ConfigError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(range_err(key, v, format!("allowed range is [{lo}, {hi}]")))
    }
}

pub(super) fn check_positions(key: &str, ps: &[[f64; 2]], radius_m: f64) -> Result<(), ConfigError> {
    for (i, p) in ps.iter().enumerate() {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        if !p[0].is_finite() || !p[1].is_finite() || r > radius_m + 1e-9 {
            return Err(range_err(
                &format!("{key}[{i}]"),
                format!("[{}, {}]", p[0], p[1]),
                format!("must lie inside the circle of area.radius_m = {radius_m}"),
            ));
        }
    }
    Ok(())
}
