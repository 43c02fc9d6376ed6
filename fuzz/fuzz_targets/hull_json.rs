//! Fuzz the project's own hull file: parse, validate, and panel it at the coarse density.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(f) = heelwave::hull::HullFile::from_json("fuzz.hull.json", text) {
            let _ = f.to_hull(heelwave::hull::MeshDensity::Coarse);
        }
    }
});
