//! Heave and pitch RAOs of DTMB 5415 in head sea at zero speed: the linear equations with the
//! strip-theory coefficients against the nonlinear time domain at small steepness (where the
//! pressure-integrated Froude–Krylov force is nearly linear), and against the paper's Figs.
//! 4–5 (heave → 1 in long waves, pitch/(ka) → 1, both falling past ω ≈ 0.7 rad/s).

use heelwave::api;
use heelwave::scenario::Scenario;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn frequency_and_time_domain_raos_agree() {
    let s =
        Scenario::from_json(r#"{"wave":{"omega_rad_s":0.6,"steepness":0.01,"heading_deg":180}}"#)
            .unwrap();
    let range = api::OmegaRange {
        from: 0.3,
        to: 1.0,
        step: 0.1,
    };
    let out = api::rao(&s, &range, true, None).unwrap();
    let td = out.time_domain.unwrap();
    for i in 0..out.omega_rad_s.len() {
        let w = out.omega_rad_s[i];
        // Where the response is not tiny, within 5 % (measured: 2.4 % at most).
        if out.heave_per_a[i] > 0.1 {
            let e = (td.heave_per_a[i] - out.heave_per_a[i]).abs() / out.heave_per_a[i];
            assert!(
                e < 0.05,
                "heave at {w}: time domain {} vs linear {}",
                td.heave_per_a[i],
                out.heave_per_a[i]
            );
        }
        if out.pitch_per_ka[i] > 0.1 {
            let e = (td.pitch_per_ka[i] - out.pitch_per_ka[i]).abs() / out.pitch_per_ka[i];
            assert!(
                e < 0.05,
                "pitch at {w}: time domain {} vs linear {}",
                td.pitch_per_ka[i],
                out.pitch_per_ka[i]
            );
        }
    }
    // Long waves: the ship follows the surface.
    assert!(out.heave_per_a[0] > 0.9 && out.pitch_per_ka[0] > 0.9);
    // Short waves: little response.
    assert!(*out.heave_per_a.last().unwrap() < 0.2 && *out.pitch_per_ka.last().unwrap() < 0.2);
}
