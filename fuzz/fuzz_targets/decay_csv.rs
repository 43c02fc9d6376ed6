//! Fuzz the roll-decay CSV parser.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = heelwave::analysis::roll_decay::parse_decay_csv(text);
    }
});
