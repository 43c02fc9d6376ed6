//! Same seed, same sea, natively and in WebAssembly (issue 16): the phases of a seeded
//! JONSWAP sea bit for bit (the ChaCha8 stream is portable) and the elevation and pressure
//! head it gives at fixed points to round-off (std's transcendental functions may differ by
//! an ulp between platforms' maths libraries). And a short irregular `simulate` end to end. The same constants are checked by
//! `cargo test --test sea_seed` and by `wasm-pack test --node`.

use heelwave::sea::spectrum::{Discretisation, Spectrum, WaveComponents};
use heelwave::sea::IrregularSea;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn sea() -> IrregularSea {
    let s = Spectrum::jonswap(4.0, 10.0, 3.3).unwrap();
    let c = WaveComponents::from_spectrum(&s, &Discretisation::default(), 2026, 9.81).unwrap();
    IrregularSea::new(c, std::f64::consts::PI).unwrap()
}

/// Bits of the phases of components 0, 57, 123 and 199.
const PHASE_BITS: [u64; 4] = [
    0x400e_2459_486b_391f,
    0x3fb4_40f4_381a_061b,
    0x3fec_cb09_fcd0_ce39,
    0x4007_6c85_d37f_de27,
];
/// ζ (m) at X = 100 m, t = 600 s and the head (m) at Z = 3 m below it.
const FIELD: (f64, f64) = (1.011_599_582_742_726, 3.669_474_456_275_343);

#[test]
fn same_seed_same_sea() {
    let sea = sea();
    let c = &sea.components.components;
    let bits = [c[0].phase, c[57].phase, c[123].phase, c[199].phase].map(f64::to_bits);
    let inst = sea.at(600.0, 100.0);
    let (head, zeta) = inst.head(100.0, 3.0);
    assert_eq!(bits, PHASE_BITS);
    assert!(
        (zeta - FIELD.0).abs() < 1e-12 * 4.0,
        "ζ {zeta} vs {}",
        FIELD.0
    );
    assert!(
        (head - FIELD.1).abs() < 1e-12 * 4.0,
        "head {head} vs {}",
        FIELD.1
    );
}

/// A short irregular `simulate` end to end (resolve, the seeded sea, strip theory's
/// coefficients and per-component diffraction, the adaptive integrator, the moment's onset):
/// the dynamic angle and the roll, heave and elevation at G 6 s after the onset (t = 60 s), the same literals
/// natively and in WebAssembly. What may differ between the two builds is the last bit of a
/// transcendental function (std's maths library natively, Rust's libm-based one in wasm),
/// carried through some thousand steps: the dynamic angle measured 6.2e-13 relative apart
/// (17.899341329942 against 17.899341329953°, not bit for bit); the bound is 1e-10
/// relative, with 1e-12 m or deg absolute for values near zero.
const SIMULATE: [f64; 4] = [
    17.899_341_329_952_996,
    16.194_991_916_772_643,
    0.379_210_928_944_231_03,
    -0.602_771_825_749_147_3,
];

#[test]
fn same_seed_same_simulation() {
    let s = heelwave::scenario::Scenario::from_json(
        r#"{"sea_state":{"hs_m":3,"tp_s":9,"component_count":12,"seed":2026},"duration_s":12,"heeling":{"lever_m":0.3}}"#,
    )
    .unwrap();
    let out = heelwave::api::simulate(&s, None).unwrap();
    let at = |ys: &[f64]| out.series.at(ys, 60.0).unwrap();
    let got = [
        out.dynamic_angle_deg.unwrap(),
        at(&out.series.roll_deg),
        at(&out.series.heave_m),
        at(&out.series.wave_elevation_at_g_m),
    ];
    println!("SIMULATE {got:?} (t_moment {} s)", out.t_moment_s);
    for (i, (g, e)) in got.iter().zip(SIMULATE).enumerate() {
        assert!(
            (g - e).abs() <= 1e-10 * e.abs() + 1e-12,
            "value {i}: {g:e} vs {e:e}"
        );
    }
}
