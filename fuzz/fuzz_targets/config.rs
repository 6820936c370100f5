//! A scenario file: parse, validate, derive the scenario and its memory estimate. Any
//! input must give a value or an error, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(c) = v2x_core::config::Config::from_toml_str(text, "fuzz") else { return };
    if let Ok(sc) = v2x_core::scenario::Scenario::new(&c) {
        let _ = v2x_core::budget::estimate(&sc, v2x_core::budget::Hosting::Ros2 { hosted: sc.nodes() });
        // The scenario serialises back and parses to the same configuration.
        let again = toml::to_string(&c).map(|t| v2x_core::config::Config::from_toml_str(&t, "again"));
        assert!(matches!(again, Ok(Ok(ref d)) if *d == c), "round trip");
    }
});
