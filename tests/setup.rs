//! A campaign's shared set-up (`setup::SharedSetup`) changes the speed of its cases, never
//! their numbers: the same case through a fresh set-up and through a shared one (first when
//! the cache is cold, then warm) gives the same output bit for bit, and the counts show what
//! was computed once. Here for `radiation: memory`, whose fit to the zero-speed table is the
//! ship's and the source's and so is shared between cases of other speeds, headings, waves
//! or seas. Native only (the page runs one case at a time through `setup::Fresh`).
#![cfg(not(target_arch = "wasm32"))]

use heelwave::api::{self, SimulateOptions};
use heelwave::scenario::Scenario;
use heelwave::setup::{SetupCounts, SharedSetup};

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

/// A short following-sea run of DTMB 5415 with radiation memory at `speed` (m/s).
fn regular(speed: f64) -> Scenario {
    scenario(&format!(
        r#"{{"radiation":"memory","wave":{{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0}},"speed_m_s":{speed},"heeling":{{"lever_m":0.45}},"duration_s":15}}"#
    ))
}

/// A short head-sea run in a coarse JONSWAP sea with radiation memory.
fn sea() -> Scenario {
    scenario(
        r#"{"radiation":"memory","sea_state":{"hs_m":3,"tp_s":10,"component_count":30,"seed":4},"speed_m_s":4,"heeling":{"lever_m":0.3},"duration_s":15}"#,
    )
}

/// The output of `simulate` as the command prints it (shortest round-trip numbers: two
/// outputs are the same text exactly when every number has the same bits).
fn simulate(s: &Scenario, shared: Option<&SharedSetup>) -> String {
    serde_json::to_string(&api::simulate_in(s, None, SimulateOptions::default(), shared).unwrap())
        .unwrap()
}

#[test]
fn a_memory_case_is_the_same_bit_for_bit_fresh_and_shared_and_the_fit_is_made_once() {
    let shared = SharedSetup::new();
    let cases = [regular(7.8), regular(5.0), sea()];
    for (i, case) in cases.iter().enumerate() {
        let fresh = simulate(case, None);
        assert!(
            fresh.contains("radiation memory (Cummins form)"),
            "case {i}: not a memory run"
        );
        let cold = simulate(case, Some(&shared));
        let warm = simulate(case, Some(&shared));
        assert_eq!(
            cold, fresh,
            "case {i}: shared (cold cache) differs from fresh"
        );
        assert_eq!(
            warm, fresh,
            "case {i}: shared (warm cache) differs from fresh"
        );
        let counts = shared.counts();
        // One ship, one source and one memory fit for all three cases; the constant
        // coefficients per wave frequency, heading and speed (the sea's at its peak).
        assert_eq!(
            counts,
            SetupCounts {
                files: 0,
                statics: 1,
                sources: 1,
                coefficients: i + 1,
                memory_fits: 1,
            },
            "case {i}"
        );
    }
    // The per-case part differs where it should: the speed parts of the damping.
    let at = |s: &Scenario| {
        api::case_in(s, None, Some(&shared))
            .unwrap()
            .memory
            .unwrap()
    };
    let (fast, slow) = (at(&cases[0]), at(&cases[1]));
    assert_eq!(
        fast.fit, slow.fit,
        "the zero-speed fit does not depend on the speed"
    );
    assert_ne!(fast.speed_damping, slow.speed_damping);
    let fresh = api::case(&cases[1], None).unwrap().memory.unwrap();
    assert_eq!(fresh.fit, slow.fit);
    assert_eq!(fresh.speed_damping, slow.speed_damping);
    assert_eq!(fresh.hydro, slow.hydro);
}

#[test]
fn a_constant_case_makes_no_memory_fit() {
    let shared = SharedSetup::new();
    let s = scenario(
        r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0},"speed_m_s":7.8,"heeling":{"lever_m":0.45},"duration_s":15}"#,
    );
    assert_eq!(simulate(&s, Some(&shared)), simulate(&s, None));
    assert_eq!(shared.counts().memory_fits, 0);
    assert_eq!(shared.counts().sources, 1);
}
