//! Fuzz the WAMIT GDF reader and the mesh checks.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(mut mesh) = heelwave::hull::gdf::read_gdf("fuzz.gdf", text) {
            let _ = heelwave::hull::check_mesh("fuzz.gdf", &mut mesh);
        }
    }
});
