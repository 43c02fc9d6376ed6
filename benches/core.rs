//! Criterion benchmarks of the core (BENCHMARKS.md): one pressure-integral evaluation on
//! DTMB 5415 at the time-domain and fine densities, one 150 s `simulate` (following sea,
//! 7.8 m/s, ω 0.6283, H = λ/40), one 21-position `sweep`, and the simulate of the NumPy/SciPy
//! comparison at rtol 1e-6. Run: `cargo bench --bench core`.

use criterion::{criterion_group, criterion_main, Criterion};
use heelwave::api;
use heelwave::hull::MeshDensity;
use heelwave::pressure::{pressure_loads, wave_loads, WaveAt, Workspace};
use heelwave::scenario::Scenario;

/// The issue-7 case with the default physics (strip-theory radiation and diffraction,
/// computed from the hull inside each run).
const FOLLOWING: &str = r#"{"speed_m_s":7.8,"wave":{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":0},"heeling":{"crest_position":0.7},"duration_s":150}"#;
/// The same without radiation or diffraction: heave and pitch are then undamped, and the
/// integrator takes about twice the steps.
const FOLLOWING_NONE: &str = r#"{"hydrodynamics":"none","speed_m_s":7.8,"wave":{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":0},"heeling":{"crest_position":0.7},"duration_s":150}"#;
/// The case of the NumPy/SciPy comparison (BENCHMARKS.md, issue 30) at that implementation's
/// own tolerances (rtol 1e-6, atol 1e-8): lever 0.5 m, crest at midship, no radiation.
const PEER_CASE: &str = r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":0},"speed_m_s":7.8,"heeling":{"lever_m":0.5,"crest_position":0.5},"duration_s":150,"hydrodynamics":"none","solver":{"rtol":1e-6,"atol":1e-8}}"#;

fn pressure(c: &mut Criterion) {
    for d in [MeshDensity::Coarse, MeshDensity::Fine] {
        let (ship, pose, wave, t) = api::wave_integral_benchmark(d).unwrap();
        let rho_g = ship.rho * ship.g;
        let mut ws = Workspace::default();
        let name = format!(
            "pressure_integral/{d:?}_{}_panels",
            ship.body.triangles.len()
        )
        .to_lowercase();
        c.bench_function(&format!("{name}/plain"), |b| {
            b.iter(|| {
                pressure_loads(
                    &ship.body,
                    &pose,
                    &WaveAt { wave: &wave, t },
                    rho_g,
                    &mut ws,
                )
            })
        });
        c.bench_function(&format!("{name}/lean"), |b| {
            b.iter(|| wave_loads(&ship.body, &pose, &wave, t, rho_g, &mut ws))
        });
    }
}

fn runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("runs");
    g.sample_size(10);
    let req = api::SweepRequest {
        full: false,
        ..api::SweepRequest::default()
    };
    for (label, json) in [("strip", FOLLOWING), ("none", FOLLOWING_NONE)] {
        let s = Scenario::from_json(json).unwrap();
        g.bench_function(format!("simulate_150s_following_7.8/{label}"), |b| {
            b.iter(|| api::simulate(&s, None).unwrap())
        });
        g.bench_function(format!("sweep_21_first_swing/{label}"), |b| {
            b.iter(|| api::sweep(&s, &req, None, &mut |_, _| {}).unwrap())
        });
    }
    let s = Scenario::from_json(PEER_CASE).unwrap();
    g.bench_function("simulate_150s_peer_case_rtol_1e-6/none", |b| {
        b.iter(|| api::simulate(&s, None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, pressure, runs);
criterion_main!(benches);
