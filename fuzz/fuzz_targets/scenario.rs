//! Fuzz the scenario JSON: parse and validate (no simulation: that is bounded work checked
//! elsewhere).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(s) = heelwave::scenario::Scenario::from_json(text) {
            let _ = s.validate();
        }
    }
});
