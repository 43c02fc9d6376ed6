//! The time-domain radiation memory (`radiation: memory`, issue 16): a regular-wave run with
//! memory settles to the linear heave and pitch RAO of the frequency domain (A(ω), B(ω), C
//! at each frequency) at every frequency of a scan, where constant coefficients taken at one
//! frequency are right only there; a free decay with memory creates no energy; and with
//! memory off every result is what it was.

use heelwave::analysis::harmonic::harmonic_amplitude;
use heelwave::dynamics::{HeelingSchedule, N, Q, THETA, VZ, Z};
use heelwave::hydrodynamics::{rao, StripModel};
use heelwave::hydrostatics::LeverSpec;
use heelwave::integrate::{interpolate_coefficients, Control};
use heelwave::radiation::Radiation;
use heelwave::resolve::resolve;
use heelwave::scenario::Scenario;
use heelwave::simulation::{run, series_row, Case};
use heelwave::waves::{wavelength, RegularWave};
use std::f64::consts::PI;

/// Wave frequencies of the scan (rad/s): 0.35 to 1.0, across the heave–pitch band of
/// DTMB 5415 (resonance near 0.6–0.7 rad/s, response below 0.2 past 1 rad/s).
const SCAN: [f64; 6] = [0.35, 0.48, 0.61, 0.74, 0.87, 1.0];
/// Wave steepness H/λ of the runs: small, so the pressure-integrated Froude–Krylov force is
/// nearly linear (`tests/rao.rs`).
const STEEPNESS: f64 = 0.01;
/// The frequency the constant coefficients of the contrast are taken at (rad/s).
const FROZEN_AT: f64 = 0.61;

/// Heave per wave amplitude and pitch per wave slope read off a recorded run of `case`
/// (the amplitude of the encounter-frequency harmonic over the last 6 periods).
fn simulated_rao(case: &Case, w: &RegularWave) -> (f64, f64) {
    let rows: Vec<[f64; 10]> = run(case)
        .unwrap()
        .samples
        .iter()
        .map(|s| series_row(case, s))
        .collect();
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let heave: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    let pitch: Vec<f64> = rows.iter().map(|r| r[4].to_radians()).collect();
    let we = w.omega;
    (
        harmonic_amplitude(&t, &heave, we, 6.0) / w.amplitude,
        harmonic_amplitude(&t, &pitch, we, 6.0) / (w.k * w.amplitude),
    )
}

/// The inputs of a head-sea run at zero speed in a small regular wave of frequency `w`, no
/// moment, 8 encounter periods after the start-up.
fn inputs_at(radiation: Radiation, w: f64) -> heelwave::inputs::Inputs {
    let s =
        Scenario::from_json(r#"{"wave":{"omega_rad_s":0.6,"steepness":0.01,"heading_deg":180}}"#)
            .unwrap();
    let mut inputs = resolve(&s, None).unwrap();
    let g = inputs.ship.g;
    inputs.radiation = radiation;
    inputs.wave = Some(RegularWave::new(STEEPNESS * wavelength(w, g), w, PI, g));
    inputs.moment.lever = Some(LeverSpec::Lever(0.0));
    inputs.duration = 8.0 * 2.0 * PI / w;
    inputs
}

#[test]
fn memory_follows_the_linear_rao_at_every_frequency_constant_coefficients_at_one() {
    let base = inputs_at(Radiation::Constant, FROZEN_AT);
    let ship = &base.ship;
    let strip = StripModel::new(ship).unwrap();
    let linear = rao(ship, |w| strip.coefficients(w, 0.0, PI), &SCAN, 0.0, PI).unwrap();
    let frozen = strip.coefficients(FROZEN_AT, 0.0, PI).unwrap();
    let mut worst_memory: f64 = 0.0;
    let mut worst_frozen: f64 = 0.0;
    let mut errors = vec![];
    for (i, &w) in SCAN.iter().enumerate() {
        let lin = &linear[i];
        // With memory: one fit for the whole scan's band.
        let case = Case::new(&inputs_at(Radiation::Memory, w)).unwrap();
        let wave = case.wave.unwrap();
        let (h_mem, p_mem) = simulated_rao(&case, &wave);
        // Constant coefficients frozen at FROZEN_AT (the diffraction stays at ω: only the
        // radiation terms are frozen).
        let mut case = Case::new(&inputs_at(Radiation::Constant, w)).unwrap();
        let h = &mut case.hydro;
        (h.a33, h.a35, h.a53, h.a55) = (frozen.a33, frozen.a35, frozen.a53, frozen.a55);
        (h.b33, h.b35, h.b53, h.b55) = (frozen.b33, frozen.b35, frozen.b53, frozen.b55);
        let (h_fro, p_fro) = simulated_rao(&case, &wave);
        let rel = |x: f64, r: f64| (x - r).abs() / r.max(0.1);
        let e_mem = rel(h_mem, lin.heave_per_a).max(rel(p_mem, lin.pitch_per_ka));
        let e_fro = rel(h_fro, lin.heave_per_a).max(rel(p_fro, lin.pitch_per_ka));
        eprintln!(
            "ω {w}: linear heave {:.4} pitch {:.4}; memory {h_mem:.4} {p_mem:.4} (error {e_mem:.4}); frozen at {FROZEN_AT}: {h_fro:.4} {p_fro:.4} (error {e_fro:.4})",
            lin.heave_per_a, lin.pitch_per_ka
        );
        worst_memory = worst_memory.max(e_mem);
        errors.push((w, e_mem, e_fro));
        if (w - FROZEN_AT).abs() > 0.1 {
            worst_frozen = worst_frozen.max(e_fro);
        }
    }
    eprintln!("worst memory {worst_memory:.4}, worst frozen off its frequency {worst_frozen:.4}");
    // Memory: within 5 %, the bound of `tests/rao.rs` for constant coefficients taken at
    // each run's own frequency (the nonlinear Froude–Krylov force and the reading of the
    // harmonic; measured there 2.4 %, here 2.4 % with one fit for the scan, whose A and B
    // are within 2–3 % of the table). Frozen coefficients: off by 5–13 % away from their
    // frequency (measured), worse than memory at every such frequency.
    assert!(worst_memory < 0.05, "memory: {worst_memory}");
    assert!(worst_frozen > 0.08, "frozen: {worst_frozen}");
    for (w, e_mem, e_fro) in &errors {
        if (w - FROZEN_AT).abs() > 0.1 {
            assert!(e_mem < e_fro, "at {w}: memory {e_mem} vs frozen {e_fro}");
        }
    }
}

/// Free heave–pitch decay in still water with memory, from 0.4 m of heave and 0.4° of pitch
/// off equilibrium: the body's energy (kinetic with A∞, plus the work of the pressure and
/// gravity forces and of the surge controller's spring, as a potential) and the energy the
/// memory states hold never grow (beyond the quadrature's 1e-5 of the start), the radiation
/// work ∫ vᵀμ dt never falls below the stored energy (≥ 0), and the motion dies out.
#[test]
fn free_decay_with_memory_creates_no_energy() {
    let s = Scenario::from_json(r#"{"heeling":{"lever_m":0}}"#).unwrap();
    let mut inputs = resolve(&s, None).unwrap();
    inputs.radiation = Radiation::Memory;
    inputs.duration = 120.0;
    let mut case = Case::new(&inputs).unwrap();
    case.y0[Z] += 0.4;
    case.y0[THETA] += 0.4f64.to_radians();
    let memory = case.memory.clone().unwrap();
    let ship = &case.ship;
    let (m, iy, ixx) = (
        ship.mass,
        ship.mass * ship.kyy * ship.kyy,
        ship.mass * ship.kxx * ship.kxx,
    );
    let a = &memory.fit.model.a_inf;
    let surge_mass = m + memory.hydro.a11;
    let wx = 2.0 * PI / heelwave::dynamics::SURGE_CONTROL_PERIOD_S;
    let mut model = case.memory_model(&memory, HeelingSchedule::none());
    let kinetic = |y: &[f64; N]| {
        let (vz, q) = (y[VZ], y[Q]);
        0.5 * surge_mass * y[heelwave::dynamics::VX].powi(2)
            + 0.5 * ixx * y[heelwave::dynamics::P].powi(2)
            + 0.5
                * ((m + a[(0, 0)]) * vz * vz
                    + (a[(0, 1)] + a[(1, 0)]) * vz * q
                    + (iy + a[(1, 1)]) * q * q)
            + 0.5 * surge_mass * wx * wx * y[heelwave::dynamics::X].powi(2)
    };
    // Power of the conservative forces (pressure, gravity) and the memory's power vᵀμ.
    let mut powers = |t: f64, y: &[f64; N], x: &[f64]| {
        let f = model.loads(t, y);
        let mut dx = vec![0.0; x.len()];
        let mu = memory.force(x, y[VZ], y[Q], &mut dx);
        let conservative = y[heelwave::dynamics::VX] * f.pressure[0]
            + y[VZ] * (m * ship.g + f.pressure[1])
            + y[heelwave::dynamics::P] * f.pressure[2]
            + y[Q] * f.pressure[3];
        (conservative, -(y[VZ] * mu[0] + y[Q] * mu[1]))
    };
    let e0 = kinetic(&case.y0);
    let (mut work_conservative, mut work_radiation) = (0.0, 0.0);
    let mut record: Vec<(f64, f64, f64, f64)> = vec![];
    let (first_heave, mut last_heave) = (0.4, 0.0f64);
    case.integrate(
        HeelingSchedule::none(),
        0.0,
        case.y0,
        &[],
        case.duration,
        &[],
        |s, rows| {
            // Simpson's rule on 16 sub-intervals of the step's dense output.
            let h = s.h();
            let at = |t: f64| {
                let y = s.interpolate(t);
                let x: Vec<f64> = rows
                    .iter()
                    .map(|r| interpolate_coefficients(r, s.t0, h, t))
                    .collect();
                (y, x)
            };
            let (mut pc, mut pr) = (0.0, 0.0);
            for j in 0..=16 {
                let t = s.t0 + h * j as f64 / 16.0;
                let (y, x) = at(t);
                let (c, r) = powers(t, &y, &x);
                let wgt = if j == 0 || j == 16 {
                    1.0
                } else if j % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                pc += wgt * c;
                pr += wgt * r;
            }
            work_conservative += pc * h / 48.0;
            work_radiation += pr * h / 48.0;
            let (y1, x1) = at(s.t1);
            let stored = memory.stored_energy(&x1);
            let body = kinetic(&y1) - work_conservative;
            record.push((
                body + stored,
                work_radiation,
                stored,
                work_conservative.abs(),
            ));
            last_heave = (y1[Z] - case.z_g0).abs();
            Control::Continue
        },
    )
    .unwrap();
    // The energy scale: the largest work of the restoring forces (about the potential
    // energy of the start, ½ C33 z² + ½ C55 θ²). The body's energy is counted from the
    // start (where it is all potential, the datum of the work integral).
    let scale = record.iter().map(|r| r.3).fold(0.0, f64::max);
    let below: Vec<_> = record.iter().filter(|r| r.1 < r.2 - 1e-6 * scale).collect();
    let grew: Vec<(usize, f64)> = record
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[1].0 > w[0].0 + 1e-5 * scale)
        .map(|(i, w)| (i, (w[1].0 - w[0].0) / scale))
        .collect();
    let lost = -record.last().unwrap().0 / scale;
    eprintln!(
        "energy scale {scale:e} J (start {e0:e}), lost {lost:.4} of it, {} steps, growths {}, radiation work {:e} J, heave {first_heave} → {last_heave:.2e} m",
        record.len(),
        grew.len(),
        record.last().unwrap().1
    );
    assert!(
        below.is_empty(),
        "radiation work below the stored energy: {below:?}"
    );
    assert!(grew.is_empty(), "energy grew at {grew:?}");
    assert!(lost > 0.9 && last_heave < 0.01 * first_heave);
}

/// With `radiation` constant (the default, or given), a run is today's, bit for bit: the
/// simulation's path through `Case::integrate` against the integrator called directly on
/// the equations of motion as before the memory existed, in a regular wave with a moment,
/// and the default scenario's `simulate` with and without `"radiation": "constant"` written.
#[test]
fn constant_radiation_is_bit_identical() {
    use heelwave::integrate::integrate;
    let s = Scenario::from_json(
        r#"{"wave":{"omega_rad_s":0.6,"steepness":0.03,"heading_deg":180},"heeling":{"lever_m":0.3},"duration_s":40}"#,
    )
    .unwrap();
    let case = Case::new(&resolve(&s, None).unwrap()).unwrap();
    assert!(case.memory.is_none());
    let schedule = HeelingSchedule::constant(case.moment(), 30.0, f64::INFINITY);
    let stops = [30.0];
    let mut a: Vec<[u64; N]> = vec![];
    let (stats_a, x) = case
        .integrate(schedule, 0.0, case.y0, &[], 90.0, &stops, |s, rows| {
            assert!(rows.is_empty());
            a.push(s.y1.map(f64::to_bits));
            Control::Continue
        })
        .unwrap();
    assert!(x.is_empty());
    let mut b: Vec<[u64; N]> = vec![];
    let mut model = case.model(schedule);
    let out = integrate(&mut model, 0.0, case.y0, 90.0, &stops, &case.options, |s| {
        b.push(s.y1.map(f64::to_bits));
        Control::Continue
    })
    .unwrap();
    assert_eq!(stats_a, out.stats);
    assert_eq!(a, b);
    let plain = heelwave::api::simulate(&s, None).unwrap();
    let mut given = s.clone();
    given.radiation = Radiation::Constant;
    let explicit = heelwave::api::simulate(&given, None).unwrap();
    assert_eq!(
        serde_json::to_string(&plain).unwrap(),
        serde_json::to_string(&explicit).unwrap()
    );
    assert_eq!(s.radiation, Radiation::Constant);
}

/// An onset branches from the start-up with the fluid's history: with memory, the dynamic
/// angle of `run` (the response starts at the onset from the start-up's dense output, the
/// memory states included) equals that of one integration from t = 0 straight through the
/// onset (`reference_dynamic_angle`, with the plain pressure integral), while a branch that
/// forgot the memory (the fluid at rest at the onset) does not.
#[test]
fn onsets_branch_with_the_memory_states() {
    use heelwave::simulation::{case_onset_time, reference_dynamic_angle, respond, settle};
    let s = Scenario::from_json(
        r#"{"wave":{"omega_rad_s":0.6,"steepness":0.025,"heading_deg":180},"heeling":{"lever_m":0.3,"crest_position":0.5},"radiation":"memory","duration_s":30}"#,
    )
    .unwrap();
    let case = Case::new(&resolve(&s, None).unwrap()).unwrap();
    assert!(case.notes.iter().any(|n| n.contains("radiation memory")));
    let branched = run(&case).unwrap().response.dynamic_angle.unwrap().0;
    let (straight, _) = reference_dynamic_angle(&case, 0.5).unwrap();
    let straight = straight.unwrap();
    let settled = settle(&case).unwrap();
    let t_on = case_onset_time(&case, &settled).unwrap();
    let x_on = settled.memory_at(t_on).unwrap();
    assert_eq!(x_on.len(), case.memory.as_ref().unwrap().states());
    let forgot = respond(
        &case,
        t_on,
        settled.state_at(t_on).unwrap(),
        &[],
        false,
        true,
    )
    .unwrap()
    .dynamic_angle
    .unwrap()
    .0;
    let (b, st, f) = (
        branched.to_degrees(),
        straight.to_degrees(),
        forgot.to_degrees(),
    );
    eprintln!(
        "dynamic angle: branched {b:.5}°, straight through {st:.5}°, memory forgotten {f:.5}°"
    );
    assert!((b - st).abs() < 0.01, "{b} vs {st}");
    assert!(
        (f - st).abs() > 0.05,
        "forgetting the memory changed nothing: {f} vs {st}"
    );
}

#[test]
fn the_budget_prices_the_memory_fit_and_its_extra_steps() {
    use heelwave::budget::STRIP_SOLVES_PER_FREQUENCY;
    let null = serde_json::Value::Null;
    let of = |json: &str| {
        let s: Scenario = serde_json::from_str(json).unwrap();
        heelwave::api::estimate("simulate", &s, &null, None).unwrap()
    };
    let constant = of(r#"{"wave":{},"radiation":"constant"}"#);
    let memory = of(r#"{"wave":{},"radiation":"memory"}"#);
    // The fit's table and the speed term's zero-speed evaluation: 46 strip-theory frequencies.
    let table = (heelwave::radiation::TABLE_FREQUENCIES as f64 + 1.0) * STRIP_SOLVES_PER_FREQUENCY;
    assert!((memory.strip_solves - constant.strip_solves - table).abs() < 1e-9);
    assert!((memory.evaluations / constant.evaluations - 1.18).abs() < 1e-9);
    // Measured on a quiet machine: 1.17–1.29 s with memory against 0.12 s without, 1.05–1.17 s
    // more; the priced difference is the table's solves (priced by their influence pairs and
    // Green-function terms since issue 28) and the extra steps: within 2× of the measured
    // difference either way, the budget's rule (`tests/budget.rs`).
    let extra = memory.seconds - constant.seconds;
    assert!(extra > 0.5 * 1.05 && extra < 2.0 * 1.17, "{extra} s");
    // Without radiation coefficients nothing is fitted (and the run is refused anyway).
    let none = of(r#"{"wave":{},"hydrodynamics":"none"}"#);
    assert_eq!(none.strip_solves, 0.0);
}

/// The complex amplitude at ω (rad/s) of the samples `f` at times `t` (s): least squares of
/// f ≈ c0 + Re(F e^{iωt}) (the constant and the other harmonics fall out).
fn harmonic(t: &[f64], f: &[f64], w: f64) -> nalgebra::Complex<f64> {
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for (&ti, &fi) in t.iter().zip(f) {
        let b = nalgebra::Vector3::new(1.0, (w * ti).cos(), -(w * ti).sin());
        m += b * b.transpose();
        r += b * fi;
    }
    let x = m.lu().solve(&r).expect("a harmonic fit");
    nalgebra::Complex::new(x[1], x[2])
}

#[test]
fn exported_loads_with_memory_are_the_frequency_domain_radiation_force() {
    // A small regular head wave at zero speed with radiation memory and no moment: past the
    // settling the heave and pitch are periodic at ω, and the exported radiation heave force
    // and pitch moment are the memory's convolution (A∞ is in the mass matrix, not in the
    // export), whose harmonic at ω is F = −[B(ω) + iω(A(ω) − A∞)] V for the velocity
    // harmonic V = (Ż, θ̇) (Z down: Ż = −heave rate), with e^{iωt}. Harmonics by least
    // squares over the last 6 periods. Two references: the fitted model's own A(ω), B(ω)
    // (checks the export, the memory states carried to each sample; without them the force
    // would be zero), to 0.1 % of |F| (measured 0.007 %); and strip theory's, to the fit's 5 % (the RAO scan's
    // bound above).
    let w = 0.6283;
    let json = format!(
        r#"{{"wave":{{"omega_rad_s":{w},"steepness":0.01}},"duration_s":80,"heeling":{{"lever_m":0.0}},"radiation":"memory"}}"#
    );
    let s: Scenario = serde_json::from_str(&json).unwrap();
    let out =
        heelwave::api::simulate_with(&s, None, heelwave::api::SimulateOptions { loads: true })
            .unwrap();
    let loads = out.loads.as_ref().expect("loads asked for");
    let c = heelwave::api::coefficients(
        &s,
        &heelwave::api::OmegaRange {
            from: w,
            to: w,
            step: 1.0,
        },
        None,
    )
    .unwrap();
    let case = heelwave::api::case(&s, None).unwrap();
    let model = &case.memory.as_ref().expect("memory").fit.model;
    let t_end = *out.series.t_s.last().unwrap();
    let tail: Vec<usize> = (0..out.series.t_s.len())
        .filter(|&i| out.series.t_s[i] >= t_end - 6.0 * 2.0 * PI / w)
        .collect();
    assert!(tail.len() > 300 && out.series.t_s[tail[0]] > out.settle_time_s);
    let pick = |v: &[f64]| tail.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let t = pick(&out.series.t_s);
    let vz = harmonic(&t, &pick(&out.series.heave_rate_m_s), w) * -1.0;
    let q = harmonic(&t, &pick(&out.series.pitch_rate_deg_s), w) * PI / 180.0;
    let got = [
        harmonic(&t, &pick(&loads.radiation_heave_n), w),
        harmonic(&t, &pick(&loads.radiation_pitch_n_m), w),
    ];
    let iw = nalgebra::Complex::new(0.0, w);
    let force = |a: [[f64; 2]; 2], b: [[f64; 2]; 2]| {
        [0, 1].map(|r| {
            let k = |col: usize| b[r][col] + iw * (a[r][col] - model.a_inf[(r, col)]);
            -(k(0) * vz + k(1) * q)
        })
    };
    let (af, bf) = (model.added_mass(w), model.damping(w));
    let m2 = |m: &nalgebra::DMatrix<f64>| [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]];
    let fit = force(m2(&af), m2(&bf));
    let strip = force(
        [[c.a33[0], c.a35[0]], [c.a53[0], c.a55[0]]],
        [[c.b33[0], c.b35[0]], [c.b53[0], c.b55[0]]],
    );
    for k in 0..2 {
        let (e_fit, e_strip) = (
            (got[k] - fit[k]).norm() / fit[k].norm(),
            (got[k] - strip[k]).norm() / strip[k].norm(),
        );
        eprintln!(
            "{}: |F| {:.4e}, against the fitted model {:.3} %, against strip theory {:.2} %",
            ["heave N", "pitch N·m"][k],
            got[k].norm(),
            100.0 * e_fit,
            100.0 * e_strip
        );
        assert!(
            e_fit < 0.001 && e_strip < 0.05,
            "{k}: {e_fit:.4} {e_strip:.4}"
        );
    }
}
