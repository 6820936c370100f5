//! `v2x-emu config`: print a complete scenario file, list the presets, or check a file.

use anyhow::{Context, Result};
use clap::Args;
use std::path::PathBuf;
use v2x_core::config::Config;
use v2x_core::scenario::Scenario;

#[derive(Args)]
pub(crate) struct ConfigArgs {
    /// Print this preset instead of the built-in default.
    #[arg(long)]
    pub(crate) preset: Option<String>,
    /// Check a scenario file and report the first error.
    #[arg(long)]
    pub(crate) check: Option<PathBuf>,
    /// List the shipped presets with what each one is.
    #[arg(long)]
    pub(crate) list: bool,
}

pub(crate) fn cmd_config(a: ConfigArgs) -> Result<()> {
    if a.list {
        for (name, text) in v2x_core::config::PRESETS {
            // A preset's leading comment says what it is.
            let about: Vec<&str> =
                text.lines().take_while(|l| l.starts_with('#')).map(|l| l.trim_start_matches('#').trim()).collect();
            println!("{name}\n    {}\n", about.join("\n    "));
        }
        return Ok(());
    }
    if let Some(path) = a.check {
        let c = v2x_record::files::config_from_file(&path)?;
        let sc = Scenario::new(&c)?;
        let direct = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Direct);
        let ros2 = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Ros2 { hosted: sc.nodes() });
        let limit = crate::sys::limit(None);
        v2x_core::budget::check(&ros2, limit.as_ref())
            .or_else(|_| v2x_core::budget::check(&direct, limit.as_ref()))
            .with_context(|| format!("{}", path.display()))?;
        println!(
            "{}: ok; a run needs about {} on the direct transport, {} on ros2 in one process",
            path.display(),
            v2x_core::budget::human(direct.total()),
            v2x_core::budget::human(ros2.total())
        );
        if let Some(why) = sc.config().measures_nothing() {
            eprintln!("warning: this run would measure nothing ({why}); `run` would exit 3 with blr null");
        }
        return Ok(());
    }
    let c = match a.preset {
        Some(name) => Config::preset(&name).with_context(|| format!("unknown preset `{name}`"))?,
        None => Config::default(),
    };
    print!("{}", complete_toml(&c)?);
    Ok(())
}

/// The whole scenario as TOML, every key with its value: the sections a written
/// scenario leaves out at their defaults (`[beacons]`, `[geo]`,
/// `external.udp_btp_header`, so that older scenarios keep their digests) are put back.
fn complete_toml(c: &Config) -> Result<String> {
    let mut text = toml::to_string_pretty(c)?;
    if c.external.udp_btp_header {
        // At the end of the [external] table (before the next table, if any).
        let at = text.find("\n[external]\n").map(|i| i + "\n[external]\n".len());
        if let Some(start) = at {
            let end = text[start..].find("\n[").map_or(text.len(), |k| start + k + 1);
            text.insert_str(end, "udp_btp_header = true\n");
        }
    }
    #[derive(serde::Serialize)]
    struct Defaults<'a> {
        #[serde(skip_serializing_if = "Option::is_none")]
        beacons: Option<&'a v2x_core::config::BeaconsConfig>,
        #[serde(skip_serializing_if = "Option::is_none")]
        geo: Option<&'a v2x_core::config::GeoConfig>,
    }
    let d =
        Defaults { beacons: c.beacons.is_default().then_some(&c.beacons), geo: c.geo.is_default().then_some(&c.geo) };
    if d.beacons.is_some() || d.geo.is_some() {
        text.push('\n');
        text.push_str(&toml::to_string_pretty(&d)?);
    }
    Ok(text)
}
