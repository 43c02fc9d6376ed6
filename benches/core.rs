//! Criterion benchmarks of the core (BENCHMARKS.md): one pressure-integral evaluation on
//! DTMB 5415 at the time-domain and fine densities, one 150 s `simulate` (following sea,
//! 7.8 m/s, ω 0.6283, H = λ/40) and one 21-position `sweep`. Run: `cargo bench --bench core`.

use criterion::{criterion_group, criterion_main, Criterion};
use heelwave::api;
use heelwave::hull::{builtin_hull, MeshDensity};
use heelwave::pressure::{pressure_loads, wave_loads, Pose, WaveAt, Workspace};
use heelwave::scenario::Scenario;
use heelwave::ship::Ship;
use heelwave::waves::RegularWave;

const FOLLOWING: &str = r#"{"hydrodynamics":"none","speed_m_s":7.8,"wave":{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":0},"heeling":{"crest_position":0.7},"duration_s":150}"#;

fn pressure(c: &mut Criterion) {
    let wave = RegularWave::new(0.025 * 156.1, 0.6283, 0.0, 9.81);
    for d in [MeshDensity::Coarse, MeshDensity::Fine] {
        let hull = builtin_hull("dtmb5415", d).unwrap();
        let ship = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
        let pose = Pose {
            x_g: 12.0,
            z_g: -1.39,
            heel: 0.3,
            trim: 0.01,
        };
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
                    &WaveAt {
                        wave: &wave,
                        t: 3.0,
                    },
                    1025.0 * 9.81,
                    &mut ws,
                )
            })
        });
        c.bench_function(&format!("{name}/lean"), |b| {
            b.iter(|| wave_loads(&ship.body, &pose, &wave, 3.0, 1025.0 * 9.81, &mut ws))
        });
    }
}

fn runs(c: &mut Criterion) {
    let s = Scenario::from_json(FOLLOWING).unwrap();
    let mut g = c.benchmark_group("runs");
    g.sample_size(10);
    g.bench_function("simulate_150s_following_7.8", |b| {
        b.iter(|| api::simulate(&s, None).unwrap())
    });
    let req = api::SweepRequest {
        full: false,
        ..api::SweepRequest::default()
    };
    g.bench_function("sweep_21_first_swing", |b| {
        b.iter(|| api::sweep(&s, &req, None, &mut |_, _| {}).unwrap())
    });
    g.finish();
}

criterion_group!(benches, pressure, runs);
criterion_main!(benches);
