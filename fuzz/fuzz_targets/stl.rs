//! Fuzz the STL reader and the mesh checks: any bytes give a mesh or an error, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mut mesh) = heelwave::hull::stl::read_stl("fuzz.stl", data) {
        let _ = heelwave::hull::check_mesh("fuzz.stl", &mut mesh);
    }
});
