//! A sweep file: parse, validate, list its points with their scenarios.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(sw) = v2x_emu::lab::sweep::SweepConfig::from_toml_str(text, "fuzz") else { return };
    if sw.validate().is_ok() && sw.points().len() <= 10_000 {
        let base = v2x_core::config::Config::default();
        for p in sw.points().iter().take(50) {
            let _ = v2x_core::scenario::Scenario::new(&p.config(&base, sw.duration_s));
        }
    }
});
