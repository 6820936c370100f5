//! An external-input record (external_inputs.jsonl) against a fixed scenario: every
//! line checked, an error naming it, never a panic; what parses renders back the same.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let c = v2x_core::config::Config::from_toml_str("duration_s = 3.0\n[vehicles]\ncount = 2\n[[vehicles.external]]\nid = \"ego\"\n", "fuzz")
        .expect("valid");
    let sc = v2x_core::scenario::Scenario::new(&c).expect("valid");
    if let Ok((inputs, end, partial)) = v2x_record::inputs::parse(&sc, text) {
        let again = v2x_record::inputs::render(&sc, &inputs, end, partial);
        let back = v2x_record::inputs::parse(&sc, &again).expect("a rendered record parses");
        assert_eq!(back.0, inputs);
    }
});
