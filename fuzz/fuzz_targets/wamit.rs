//! Fuzz the WAMIT .1 and .3 readers.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = heelwave::hydrodynamics::wamit::read_wamit_1("fuzz.1", text);
        let _ = heelwave::hydrodynamics::wamit::read_wamit_3("fuzz.3", text);
    }
});
