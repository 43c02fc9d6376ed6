//! The time-domain model against the statics and analytic oscillators: still-water step
//! response (paper: overshoot slightly under 30°, settling at 15°), energy balance with
//! damping off, roll decay period and logarithmic decrement, convergence in tolerance and
//! panels, and the refusal of bad scenarios. Runs natively and in `scripts/test-wasm.sh node`.

use heelwave::api;
use heelwave::scenario::Scenario;
use heelwave::simulation::{onset_time, respond, settle};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

#[test]
fn still_water_step_of_half_a_metre() {
    let out = api::simulate(
        &scenario(r#"{"hydrodynamics":"none","heeling":{"lever_m":0.5}}"#),
        None,
    )
    .unwrap();
    let dy = out.dynamic_angle_deg.unwrap();
    // Paper: "peak overshoot is slightly below 30°" with the actual damping. The damping of
    // Table 1 (α 0.0085 1/s plus the quadratic β 0.1237, equivalent to α ≈ 0.009 at this
    // amplitude) takes about 1.2° off the undamped 29.8° over the first half period.
    assert!((28.5..30.0).contains(&dy), "dynamic angle {dy}");
    assert!(
        (out.mean_roll_deg - 15.0).abs() <= 1.0,
        "settles at {}",
        out.mean_roll_deg
    );
    assert!(!out.capsized);
    assert!((out.static_angle_deg.unwrap() - 15.0).abs() <= 1.0);
}

#[test]
fn undamped_first_peak_is_the_energy_balance_angle() {
    let s = scenario(
        r#"{"hydrodynamics":"none","heeling":{"lever_m":0.5},"damping":{"alpha_per_s":0,"beta_per_rad":0}}"#,
    );
    let out = api::simulate(&s, None).unwrap();
    let dy = out.dynamic_angle_deg.unwrap();
    let eb = out.energy_balance_dynamic_angle_deg.unwrap();
    // The statics (GZ curve, energy balance) and the integrator agree; what is left is the
    // energy the heave and pitch take (the ship sinks and trims as it heels).
    assert!(
        (dy - eb).abs() < 0.3,
        "first peak {dy} vs energy balance {eb}"
    );
}

fn decay(alpha: f64, beta: f64) -> (Vec<(f64, f64)>, f64, f64) {
    let s = scenario(&format!(
        r#"{{"hydrodynamics":"none","heeling":{{"lever_m":0}},"initial_heel_deg":10,"duration_s":60,
            "damping":{{"alpha_per_s":{alpha},"beta_per_rad":{beta}}},"solver":{{"rtol":1e-8,"atol":1e-10}}}}"#
    ));
    let case = api::case(&s, None).unwrap();
    let settled = settle(&case).unwrap();
    let t_on = onset_time(&case, &settled, 0.5).unwrap();
    let r = respond(
        &case,
        t_on,
        settled.state_at(t_on).unwrap(),
        &[],
        false,
        false,
    )
    .unwrap();
    let peaks: Vec<(f64, f64)> = r.extrema.iter().copied().filter(|e| e.1 > 0.0).collect();
    (peaks, case.roll_period, case.stability.gm)
}

#[test]
fn roll_decay_period_and_logarithmic_decrement() {
    let alpha = 0.0085;
    let (peaks, t_linear, _) = decay(alpha, 0.0);
    assert!(peaks.len() >= 4, "{peaks:?}");
    let periods: Vec<f64> = peaks.windows(2).map(|w| w[1].0 - w[0].0).collect();
    let t_d = periods.iter().sum::<f64>() / periods.len() as f64;
    // 2π kxx/√(g GM): the small-amplitude period of the tool's own GM; at 10° the GZ curve's
    // stiffening (the ½ BM tan²φ term) shortens it by about 1 %.
    assert!(
        (t_d - t_linear).abs() / t_linear < 0.03,
        "period {t_d} vs {t_linear}"
    );
    // Linear damping only: the peaks decay as exp(−α t). Heave and pitch (undamped with
    // `hydrodynamics: none`) trade a little energy with the roll from one swing to the next
    // (single-swing decrements scatter by ±8 %), so the decrement is the least-squares slope
    // of ln φ over all the peaks, as a decay test is analysed.
    let n = peaks.len() as f64;
    let (st, sl) = peaks
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1.ln()));
    let (mt, ml) = (st / n, sl / n);
    let num: f64 = peaks.iter().map(|p| (p.0 - mt) * (p.1.ln() - ml)).sum();
    let den: f64 = peaks.iter().map(|p| (p.0 - mt).powi(2)).sum();
    let a = -num / den;
    assert!(
        (a - alpha).abs() / alpha < 0.02,
        "decrement gives α = {a} vs {alpha}"
    );
}

#[test]
fn quadratic_damping_decays_faster_at_large_amplitude() {
    let (lin, _, _) = decay(0.0085, 0.0);
    let (quad, _, _) = decay(0.0085, 0.1237);
    assert!(quad[1].1 < lin[1].1 && quad[3].1 < lin[3].1);
}

#[test]
fn results_converge_in_tolerance_and_panels() {
    let base = r#""hydrodynamics":"none","heeling":{"lever_m":0.5},"duration_s":30"#;
    let dy = |extra: &str| {
        let s = scenario(&format!("{{{base}{extra}}}"));
        api::simulate(&s, None).unwrap().dynamic_angle_deg.unwrap()
    };
    let d0 = dy("");
    let d_tol = dy(r#","solver":{"rtol":5e-7,"atol":5e-9}"#);
    let d_mesh = dy(r#","mesh":"medium""#);
    assert!((d0 - d_tol).abs() < 0.2, "tolerance: {d0} vs {d_tol}");
    assert!((d0 - d_mesh).abs() < 0.2, "panels: {d0} vs {d_mesh}");
}

#[test]
fn head_sea_run_is_periodic_at_the_encounter_frequency_before_the_moment() {
    let s = scenario(
        r#"{"hydrodynamics":"none","wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":180},"duration_s":20}"#,
    );
    let out = api::simulate(&s, None).unwrap();
    assert!((out.encounter_frequency_rad_s - 0.6283).abs() < 1e-12);
    assert!(out.t_moment_s >= out.settle_time_s);
    // The roll is exactly zero before the moment (symmetric hull, head sea).
    let i_on = out
        .series
        .t_s
        .iter()
        .position(|&t| t >= out.t_moment_s)
        .unwrap();
    // Round-off seeds it; at ω_e ≈ ω_roll (a Mathieu instability region) it may grow, but
    // stays negligible over the start-up.
    assert!(out.series.roll_deg[..i_on].iter().all(|r| r.abs() < 1e-2));
    assert!(out.dynamic_angle_deg.unwrap() > 20.0);
}

#[test]
fn crest_is_where_it_was_asked_at_the_onset() {
    for (heading, speed) in [(180.0, 0.0), (0.0, 7.8), (180.0, 7.8)] {
        for c in [0.0, 0.3, 0.494, 0.9] {
            let s = scenario(&format!(
                r#"{{"hydrodynamics":"none","speed_m_s":{speed},"wave":{{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":{heading}}},
                   "heeling":{{"crest_position":{c}}},"duration_s":5}}"#
            ));
            let out = api::simulate(&s, None).unwrap();
            let p = &out.wave_profile;
            // The profile has 41 points from AP to FP; the crest is at c·Lpp, so the point
            // nearest it is within one spacing of the profile's maximum.
            let (imax, _) =
                p.elevation_m
                    .iter()
                    .enumerate()
                    .fold(
                        (0, f64::NEG_INFINITY),
                        |a, (i, &e)| if e > a.1 { (i, e) } else { a },
                    );
            let x_max = p.x_m[imax];
            let spacing = p.x_m[1] - p.x_m[0];
            assert!(
                (x_max - c * 142.0).abs() <= spacing + 1e-6,
                "heading {heading} speed {speed} c {c}: crest at {x_max}"
            );
        }
    }
}

#[test]
fn bad_scenarios_are_refused_before_running() {
    for (json, needle) in [
        (r#"{"wave":{"omega_rad_s":-0.5}}"#, "wave.omega_rad_s"),
        (
            r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.15}}"#,
            "breaking limit",
        ),
        (
            r#"{"wave":{"omega_rad_s":0.6283,"height_m":40}}"#,
            "breaking limit",
        ),
        (r#"{"duration_s":0}"#, "duration_s"),
        (
            r#"{"heeling":{"crest_position":-0.1}}"#,
            "heeling.crest_position",
        ),
        (
            r#"{"heeling":{"crest_position":1.01}}"#,
            "heeling.crest_position",
        ),
        (r#"{"speed_m_s":null}"#, "scenario"),
        (
            r#"{"wave":{"omega_rad_s":0.6283,"heading_deg":400}}"#,
            "wave.heading_deg",
        ),
        (r#"{"solver":{"rtol":0}}"#, "solver.rtol"),
        (
            r#"{"hydrodynamics":"none","speed_m_s":15.61,"wave":{"omega_rad_s":0.6283,"heading_deg":0}}"#,
            "rides the wave",
        ),
    ] {
        let err = Scenario::from_json(json)
            .and_then(|s| api::simulate(&s, None).map(|_| ()))
            .unwrap_err()
            .to_string();
        assert!(err.contains(needle), "{json}: `{err}` lacks `{needle}`");
    }
}

#[test]
fn heave_and_pitch_settle_to_the_encounter_period_before_the_moment() {
    // With strip-theory radiation damping the start-up transients die out: after the ramp
    // and settling, heave and pitch repeat every encounter period to within 5 % of their
    // amplitude (head sea at rest, following and head sea at 7.8 m/s).
    for (speed, heading) in [(0.0, 180.0), (7.8, 0.0), (7.8, 180.0)] {
        let s = scenario(&format!(
            r#"{{"speed_m_s":{speed},"wave":{{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":{heading}}},"duration_s":5}}"#
        ));
        let out = api::simulate(&s, None).unwrap();
        let te = 2.0 * std::f64::consts::PI / out.encounter_frequency_rad_s;
        let t = &out.series.t_s;
        let at = |v: &[f64], x: f64| {
            let i = t.partition_point(|&ti| ti < x).clamp(1, t.len() - 1);
            v[i - 1] + (v[i] - v[i - 1]) * (x - t[i - 1]) / (t[i] - t[i - 1])
        };
        for (name, v) in [
            ("heave", &out.series.heave_m),
            ("pitch", &out.series.pitch_deg),
        ] {
            let window: Vec<f64> = t
                .iter()
                .copied()
                .filter(|&x| x > 4.0 * te && x < out.t_moment_s - te)
                .collect();
            assert!(window.len() > 10);
            let amp = window.iter().map(|&x| at(v, x).abs()).fold(0.0, f64::max);
            let diff = window
                .iter()
                .map(|&x| (at(v, x + te) - at(v, x)).abs())
                .fold(0.0, f64::max);
            assert!(diff < 0.05 * amp, "{name} at {speed} m/s, heading {heading}: period-to-period {diff} of amplitude {amp}");
        }
    }
}

#[test]
fn strip_theory_still_water_step() {
    // Default hydrodynamics (strip): heave and pitch radiation damping take a little more
    // energy than roll damping alone.
    let out = api::simulate(&scenario(r#"{"heeling":{"lever_m":0.5}}"#), None).unwrap();
    let dy = out.dynamic_angle_deg.unwrap();
    assert!((27.5..30.0).contains(&dy), "dynamic angle {dy}");
    assert!((out.mean_roll_deg - 15.0).abs() <= 1.0);
    assert!(out.hydrodynamics.starts_with("strip theory"));
}

#[test]
fn exported_radiation_and_diffraction_loads_follow_the_coefficients() {
    // Head sea at zero speed, strip hydrodynamics, a small wave: after the ramp the exported
    // diffraction heave force must swing with amplitude a·|f3_diffraction| (the surge motion
    // only shifts its phase), and the radiation heave force must equal −B33 Ż − B35 θ̇ with
    // the velocities of the exported series (Z down: Ż = −heave rate). Loads are only there
    // when asked for.
    let json = r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.01},"duration_s":60,"heeling":{"lever_m":0.0}}"#;
    let s = scenario(json);
    assert!(api::simulate(&s, None).unwrap().loads.is_none());
    let out = api::simulate_with(&s, None, api::SimulateOptions { loads: true }).unwrap();
    let loads = out.loads.as_ref().expect("loads asked for");
    let c = api::coefficients(
        &s,
        &api::OmegaRange {
            from: 0.6283,
            to: 0.6283,
            step: 1.0,
        },
        None,
    )
    .unwrap();
    let a = out.wave_height_m.unwrap() / 2.0;
    let n = out.series.t_s.len();
    assert_eq!(loads.diffraction_heave_n.len(), n);
    // The last 40 s are past the ramp and the settling (settle time ≥ 3 encounter periods).
    let tail: Vec<usize> = (0..n)
        .filter(|&i| out.series.t_s[i] > out.settle_time_s)
        .collect();
    assert!(
        tail.len() > 150,
        "{} samples after the settling",
        tail.len()
    );
    let peak = tail
        .iter()
        .map(|&i| loads.diffraction_heave_n[i].abs())
        .fold(0.0, f64::max);
    let expect = a * c.f3_diffraction_amplitude[0];
    assert!(
        (peak / expect - 1.0).abs() < 0.01,
        "diffraction heave peak {peak:.4e} N against a|f3| {expect:.4e} N"
    );
    let (b33, b35) = (c.b33[0], c.b35[0]);
    let mut worst: f64 = 0.0;
    let scale = tail
        .iter()
        .map(|&i| loads.radiation_heave_n[i].abs())
        .fold(0.0, f64::max);
    for &i in &tail {
        let zdot = -out.series.heave_rate_m_s[i];
        let q = out.series.pitch_rate_deg_s[i].to_radians();
        let expect = -b33 * zdot - b35 * q;
        worst = worst.max((loads.radiation_heave_n[i] - expect).abs());
    }
    assert!(
        scale > 0.0 && worst < 1e-9 * scale,
        "radiation heave off by {worst:.3e} N of {scale:.3e} N"
    );
}

#[test]
fn forward_speed_restoring_acts_about_the_still_water_equilibrium() {
    // STF's 1/ω_e² added-mass terms, applied as restoring at forward speed, stand for
    // −ω_e² ΔA x on the oscillation x: at the equilibrium the ship oscillates about they
    // must give no load at all (acting from Z = 0, θ = 0 they gave a constant pitch moment
    // −C53 Z_eq − C55 θ_eq and heave force −C35 θ_eq).
    let case = api::case(
        &scenario(
            r#"{"speed_m_s":7.8,"wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0}}"#,
        ),
        None,
    )
    .unwrap();
    let r = case.restoring;
    // STF's A33 has no speed term; A35, A53 and A55 have.
    assert!(
        r.c35.abs() > 1e5 && r.c53.abs() > 1e5 && r.c55.abs() > 1e7,
        "{r:?}"
    );
    let up = case.stability.upright;
    assert!(
        up.z_g.abs() > 0.1,
        "G {} m from the still water plane",
        up.z_g
    );
    let mut model = case.model(heelwave::dynamics::HeelingSchedule::none());
    let loads = model.loads(0.0, &case.y0);
    assert_eq!(loads.radiation_damping, [0.0; 3]);
    // A displacement from it is restored by −C Δx.
    let mut y = case.y0;
    y[heelwave::dynamics::THETA] += 0.01;
    let pitch = model.loads(0.0, &y).radiation_damping[2];
    assert!(
        (pitch + 0.01 * r.c55).abs() <= 1e-9 * pitch.abs(),
        "{pitch}"
    );
}
