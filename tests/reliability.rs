//! Regression tests of issue 18's scenario-level and run-level causes, each against a number
//! that can be checked: the work budget against the integrator's own count of evaluations,
//! divergence reported as an error (never a capsize), a moment to port against the mirror of
//! the same moment to starboard, a tiny lever against the small-angle energy balance
//! (dynamic angle = 2 × static), the series and the largest roll after a capsize, the dynamic
//! lever at every heel against the trapezoid of GZ, GM on the wave with both pressures
//! (equal in still water and in a very long wave, the Smith effect in a ship-length wave),
//! and the scenario reader's refusals.

use heelwave::analysis::gm_wave::WavePressure;
use heelwave::api;
use heelwave::scenario::Scenario;
use heelwave::Error;

fn sc(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

fn no_reader() -> api::HullReader<'static> {
    None
}

/// The budget's evaluation count against the integrator's, on cases from a 1.4 s roll period
/// to rtol 1e-8: never below 0.8 of it (it may not let a case through that costs more than
/// it said) and at most 4 times it (it may not refuse cases that are far cheaper).
#[test]
fn the_work_estimate_follows_the_integrators_count() {
    let w = r#""wave":{"omega_rad_s":0.6283,"steepness":0.02}"#;
    let cases = [
        r#"{"hull":"box_barge"}"#.to_string(),
        "{}".to_string(),
        format!("{{{w}}}"),
        format!(r#"{{{w},"solver":{{"rtol":1e-8}}}}"#),
        r#"{"loading":{"kxx_m":1}}"#.to_string(),
        r#"{"wave":{"omega_rad_s":0.6283,"heading_deg":0},"speed_m_s":7.8}"#.to_string(),
        format!(r#"{{{w},"duration_s":40}}"#),
    ];
    for c in &cases {
        let s = sc(c);
        let est = api::estimate("simulate", &s, &serde_json::Value::Null, no_reader()).unwrap();
        let run = api::simulate(&s, no_reader()).unwrap();
        let actual = run.stats.rhs_evaluations as f64;
        let ratio = est.evaluations / actual;
        eprintln!(
            "{c}: estimated {:.0} evaluations, the run made {actual} (ratio {ratio:.2}), {:.3} s",
            est.evaluations, est.seconds
        );
        assert!(
            (0.8..=4.0).contains(&ratio),
            "{c}: estimated {} evaluations, the run made {actual} (ratio {ratio:.2})",
            est.evaluations
        );
        assert!(est.within_limit && est.seconds < 2.0, "{c}: {est:?}");
    }
}

#[test]
fn heavy_commands_are_refused_up_front_naming_fields_cost_and_limit() {
    let cases: Vec<(&str, Scenario, serde_json::Value, &str)> = vec![
        (
            "simulate",
            sc(r#"{"loading":{"kxx_m":0.001}}"#),
            serde_json::Value::Null,
            "loading.kxx_m",
        ),
        (
            "sweep",
            sc(r#"{"duration_s":7200,"solver":{"rtol":1e-12},"wave":{"omega_rad_s":0.6283}}"#),
            serde_json::json!({"from":0,"to":1,"step":0.05,"full":true}),
            "--crest",
        ),
        (
            "coefficients",
            sc("{}"),
            serde_json::json!({"from":0.3,"to":10,"step":0.005}),
            "--omega",
        ),
        (
            "rao",
            sc("{}"),
            serde_json::json!({"from":0.3,"to":10,"step":0.005,"time_domain":true}),
            "--time-domain",
        ),
    ];
    for (command, s, options, field) in cases {
        let est = api::estimate(command, &s, &options, no_reader()).unwrap();
        assert!(!est.within_limit, "{command}: {est:?}");
        let msg = est.check().unwrap_err().to_string();
        assert!(msg.starts_with("too much work: "), "{msg}");
        assert!(msg.contains(field), "{msg}");
        assert!(msg.contains("more than the limit of 60 s"), "{msg}");
    }
    // The commands themselves refuse before computing.
    let e = api::simulate(&sc(r#"{"loading":{"kxx_m":0.001}}"#), no_reader()).unwrap_err();
    assert!(matches!(e, Error::TooMuchWork(_)), "{e}");
    let range = api::OmegaRange {
        from: 0.3,
        to: 10.0,
        step: 0.005,
    };
    let e = api::coefficients(&sc("{}"), &range, no_reader()).unwrap_err();
    assert!(matches!(e, Error::TooMuchWork(_)), "{e}");
    // A crest step of 1e-9 is refused before a billion positions are listed.
    let r = api::SweepRequest {
        step: 1e-9,
        ..api::SweepRequest::default()
    };
    let e = r.positions().unwrap_err().to_string();
    assert!(e.contains("more than 10000"), "{e}");
}

/// Issue 18 cause 2: a following sea at 15.09 m/s (ω_e 0.021) diverged in the start-up and
/// was reported as a capsize at the onset; at 14 m/s heave reached 2.5 km.
#[test]
fn a_diverging_run_is_an_error_with_time_and_state_never_a_capsize() {
    for v in [15.09, 14.0] {
        let s = sc(&format!(
            r#"{{"speed_m_s":{v},"wave":{{"omega_rad_s":0.6283,"heading_deg":0}}}}"#
        ));
        let e = api::simulate(&s, no_reader()).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, Error::Diverged(_)), "{v} m/s: {msg}");
        assert!(
            msg.contains("at t = ") && msg.contains("state: heave"),
            "{msg}"
        );
        assert!(!msg.contains("capsize"), "{msg}");
        let sweep = api::sweep(
            &s,
            &api::SweepRequest::default(),
            no_reader(),
            &mut |_, _| {},
        );
        assert!(matches!(sweep, Err(Error::Diverged(_))), "{v} m/s sweep");
    }
    // A settled following-sea case still runs (7.8 m/s, the paper's).
    let ok = api::simulate(
        &sc(r#"{"speed_m_s":7.8,"wave":{"omega_rad_s":0.6283,"heading_deg":0}}"#),
        no_reader(),
    )
    .unwrap();
    assert!(!ok.capsized && ok.dynamic_angle_deg.is_some());
}

/// Issue 18 cause 9: a moment to port gave null angles in `heeling` and +28.02° in `simulate`
/// while the roll went to −28.01°. On the symmetric box barge the port-side run is the mirror
/// of the starboard one.
#[test]
fn a_moment_to_port_mirrors_the_moment_to_starboard() {
    let lever = 0.3;
    let at = |l: f64| {
        sc(&format!(
            r#"{{"hull":"box_barge","heeling":{{"lever_m":{l}}},"duration_s":60}}"#
        ))
    };
    let (hp, hn) = (
        api::heeling(&at(lever), no_reader()).unwrap(),
        api::heeling(&at(-lever), no_reader()).unwrap(),
    );
    let (sp, dp) = (
        hp.heeling.static_angle_deg.unwrap(),
        hp.heeling.dynamic_angle_deg.unwrap(),
    );
    assert!(sp > 0.0 && dp > sp);
    assert!((hn.heeling.static_angle_deg.unwrap() + sp).abs() < 1e-9);
    assert!((hn.heeling.dynamic_angle_deg.unwrap() + dp).abs() < 1e-9);
    let (rp, rn) = (
        api::simulate(&at(lever), no_reader()).unwrap(),
        api::simulate(&at(-lever), no_reader()).unwrap(),
    );
    let (ap, an) = (rp.dynamic_angle_deg.unwrap(), rn.dynamic_angle_deg.unwrap());
    assert!(ap > 0.0 && an < 0.0, "{ap} {an}");
    // The mirror image to the integrator's tolerance.
    assert!((ap + an).abs() < 0.01 * ap, "{ap} {an}");
    // `simulate` and `heeling` agree in sign, and the roll goes where the angle says.
    assert_eq!(an.signum(), hn.heeling.dynamic_angle_deg.unwrap().signum());
    let min_roll = rn
        .series
        .roll_deg
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!((min_roll - an).abs() < 0.05 * ap, "{min_roll} {an}");
    assert!(rn.mean_roll_deg < 0.0 && rn.static_angle_deg.unwrap() < 0.0);
}

/// A lever of 1 µm gave a null dynamic angle: on the linear part of GZ the energy balance
/// GM φ²/2 = l φ gives φ_d = 2 l/GM, twice the static angle l/GM.
#[test]
fn a_tiny_lever_has_the_small_angle_energy_balance() {
    let h = api::heeling(
        &sc(r#"{"hull":"box_barge","heeling":{"lever_m":1e-6}}"#),
        no_reader(),
    )
    .unwrap();
    let st = h.heeling.static_angle_deg.unwrap().to_radians();
    let dy = h.heeling.dynamic_angle_deg.unwrap().to_radians();
    assert!(
        (st - 1e-6 / h.gm_m).abs() < 1e-3 * st,
        "{st} vs {}",
        1e-6 / h.gm_m
    );
    assert!((dy / st - 2.0).abs() < 1e-3, "{dy} / {st}");
    let z = api::heeling(
        &sc(r#"{"hull":"box_barge","heeling":{"lever_m":0}}"#),
        no_reader(),
    )
    .unwrap();
    assert_eq!(z.heeling.dynamic_angle_deg, Some(0.0));
}

/// Issue 18 cause 10: after a capsize the series ran on and max_roll_deg read 91.9° against
/// a capsize angle of 78.55°.
#[test]
fn a_capsize_ends_the_series_and_bounds_the_largest_roll() {
    let s = sc(r#"{"hull":"box_barge","heeling":{"lever_m":3},"duration_s":60}"#);
    let r = api::simulate(&s, no_reader()).unwrap();
    assert!(r.capsized, "a 3 m lever capsizes the box barge");
    let tc = r.capsize_time_s.unwrap();
    assert!(r.max_roll_deg <= r.capsize_angle_deg + 1e-9, "{r:?}");
    assert!((r.max_roll_deg - r.capsize_angle_deg).abs() < 1e-6);
    let last = *r.series.t_s.last().unwrap();
    assert!(last <= tc && tc - last < 0.2 + 1e-9, "{last} {tc}");
    assert!(r
        .series
        .roll_deg
        .iter()
        .all(|a| a.abs() <= r.capsize_angle_deg + 1e-9));
    // The mean roll of the run that capsized is a number (it was NaN, `null` in the JSON),
    // between the onset and the capsize angle.
    assert!(r.mean_roll_deg.is_finite() && r.mean_roll_deg > 0.0);
    assert!(r.mean_roll_deg < r.capsize_angle_deg, "{}", r.mean_roll_deg);
    let json = serde_json::to_string(&r).unwrap();
    assert!(!json.contains("\"mean_roll_deg\":null"));
}

/// Issue 18 cause 6: the default `gz` put five nulls in `dynamic_lever_m_rad` at 82–90°.
#[test]
fn the_dynamic_lever_is_a_number_at_every_heel() {
    for (hull, max) in [("dtmb5415", 90.0), ("box_barge", 180.0)] {
        let r = api::GzRequest {
            heel_max_deg: max,
            heel_step_deg: 2.0,
        };
        let g = api::gz(&sc(&format!(r#"{{"hull":"{hull}"}}"#)), &r, no_reader()).unwrap();
        let e = &g.dynamic_lever_m_rad;
        assert!(e.iter().all(|v| v.is_finite()), "{hull}: {e:?}");
        // Against the trapezoid of GZ on the 2° grid (error of order h² GZ'').
        let h = 2f64.to_radians();
        for i in 1..e.len() {
            let trap = 0.5 * h * (g.gz_m[i] + g.gz_m[i - 1]);
            assert!(
                (e[i] - e[i - 1] - trap).abs() < 2e-3 * h + 0.02 * trap.abs(),
                "{hull} at {}°: {} vs {trap}",
                g.heel_deg[i],
                e[i] - e[i - 1]
            );
        }
        let json = serde_json::to_string(&g).unwrap();
        assert!(!json.contains("null,") && !json.contains("[null"), "{json}");
    }
}

/// Issue 18 cause 11: GM on the wave with both pressures, the outputs saying which, against
/// the wall-sided box barge (100 × 20 m, draft 4 m, KG 5 m) with the crest at midships in a
/// wave of twice its length (no trim by symmetry), computed here on a fine grid along the
/// hull: the bottom's depth z_b balances the weight when the mean pressure head on the
/// bottom is the still-water draft T. Hydrostatic head ζ + z_b gives z_b = T − mean ζ; the
/// stretched head ζ e^(−k(z_b+ζ)) + z_b (the Smith effect) is solved by iteration. And the
/// hydrostatic GM = KB + BM − KG with the local draft T(x) = z_b + ζ(x): KB = ∫T²/2 / ∫T,
/// BM = (B³/12)·L / ∇. On a wave of zero height both give the still-water GM.
#[test]
fn gm_on_the_wave_with_both_pressures() {
    use std::f64::consts::PI;
    let (l, b, t, kg, a) = (100.0_f64, 20.0_f64, 4.0_f64, 5.0_f64, 1.0_f64);
    let k = 2.0 * PI / (2.0 * l);
    let omega = (9.81 * k).sqrt();
    let req = api::GmWaveRequest {
        from: 0.5,
        to: 0.5,
        step: 0.1,
        full: true,
    };
    let run = |height: f64, p: WavePressure| {
        let s = sc(&format!(
            r#"{{"hull":"box_barge","wave":{{"omega_rad_s":{omega},"height_m":{height}}}}}"#
        ));
        api::gm_wave_with(&s, &req, p, no_reader()).unwrap()
    };
    let (h, st) = (WavePressure::Hydrostatic, WavePressure::Stretched);
    let flat = run(0.0, st);
    assert_eq!(flat.pressure, st);
    assert!(flat.pressure_model.contains("stretched"));
    assert!((flat.gm_m[0] - flat.gm_still_water_m).abs() < 1e-6 * flat.gm_still_water_m);
    // The independent balance on 2001 points along the hull.
    let n = 2001;
    let zeta: Vec<f64> = (0..n)
        .map(|i| a * (k * (l * i as f64 / (n - 1) as f64 - l / 2.0)).cos())
        .collect();
    let mean = |f: &dyn Fn(f64) -> f64| {
        let v: Vec<f64> = zeta.iter().map(|&z| f(z)).collect();
        // Trapezoid.
        (v.iter().sum::<f64>() - 0.5 * (v[0] + v[n - 1])) / (n - 1) as f64
    };
    let zb_hydro = t - mean(&|z| z);
    let mut zb_str = t;
    for _ in 0..100 {
        zb_str = t - mean(&|z| z * (-k * (zb_str + z)).exp());
    }
    let (ho, so) = (run(2.0 * a, h), run(2.0 * a, st));
    assert_eq!(ho.pressure, h);
    assert!(so.pressure_model.contains("Smith"));
    assert!(
        (ho.sinkage_m[0] - (zb_hydro - t)).abs() < 2e-3,
        "hydrostatic sinkage {} vs {}",
        ho.sinkage_m[0],
        zb_hydro - t
    );
    assert!(
        (so.sinkage_m[0] - (zb_str - t)).abs() < 2e-3,
        "stretched sinkage {} vs {}",
        so.sinkage_m[0],
        zb_str - t
    );
    // The two differ by far more than the tolerance: the Smith effect is there.
    assert!((zb_str - zb_hydro).abs() > 0.05);
    let kb = mean(&|z| (zb_hydro + z).powi(2) / 2.0) / mean(&|z| zb_hydro + z);
    let bm = b.powi(3) / 12.0 / (b * t);
    let gm = kb + bm - kg;
    assert!(
        (ho.gm_m[0] - gm).abs() < 5e-3,
        "hydrostatic GM on the crest {} vs {gm}",
        ho.gm_m[0]
    );
}

#[test]
fn the_scenario_reader_refuses_lists_and_shows_short_clean_values() {
    for (json, needle) in [
        (r#"{"loading":[7.555]}"#, "not a list"),
        (r#"{"wave":[0.6]}"#, "`wave` must be an object"),
        (r#"{"heeling":[0.5]}"#, "`heeling` must be an object"),
        ("[]", "must be a JSON object"),
        ("[{}]", "must be a JSON object"),
    ] {
        let e = Scenario::from_json(json).unwrap_err().to_string();
        assert!(e.contains(needle), "{json}: {e}");
    }
    // A byte-order mark is skipped.
    assert_eq!(
        Scenario::from_json("\u{feff}{}").unwrap(),
        Scenario::default()
    );
    // Field names with escapes are cleaned; long ones cut.
    let e = Scenario::from_json("{\"a\\u001b[31m\\nb\":1}")
        .unwrap_err()
        .to_string();
    assert!(!e.chars().any(char::is_control), "{e:?}");
    let long = format!(r#"{{"{}":1}}"#, "k".repeat(100_000));
    let e = Scenario::from_json(&long).unwrap_err().to_string();
    assert!(e.len() < 1000, "{} bytes", e.len());
    // Numbers short.
    let e = sc(r#"{"speed_m_s":1e300}"#)
        .validate()
        .unwrap_err()
        .to_string();
    assert!(e.contains("= 1e300:"), "{e}");
    let e = sc(r#"{"heeling":{"phase_at_g_deg":1e308}}"#)
        .validate()
        .unwrap_err()
        .to_string();
    assert!(e.contains("= 1e308:"), "{e}");
    // A steepness whose wave is higher than height_m allows (493 m at ω 0.1115).
    let e = sc(r#"{"wave":{"omega_rad_s":0.1115,"steepness":0.1}}"#)
        .validate()
        .unwrap_err()
        .to_string();
    assert!(e.contains("wave.steepness") && e.contains("100 m"), "{e}");
}

#[test]
fn messages_name_what_is_wrong() {
    // ω 0.01 at zero speed: the wave, not the speed.
    let e = api::simulate(
        &sc(r#"{"wave":{"omega_rad_s":0.01,"height_m":1}}"#),
        no_reader(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("`wave.omega_rad_s` = 0.01: gives an encounter frequency")
            && !e.contains("rides"),
        "{e}"
    );
    // Riding the wave: the speed.
    let e = api::simulate(
        &sc(r#"{"speed_m_s":15.61,"wave":{"omega_rad_s":0.6283,"heading_deg":0}}"#),
        no_reader(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("speed_m_s") && e.contains("rides the wave"),
        "{e}"
    );
    // A 1 kg ship: the displacement, in tonnes.
    let e = api::hydrostatics(&sc(r#"{"loading":{"displacement_t":0.001}}"#), no_reader())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("loading.displacement_t") && e.contains("too light"),
        "{e}"
    );
    // Nearly sunk: not "is the ship stable upright?".
    let e = api::hydrostatics(&sc(r#"{"loading":{"displacement_t":21200}}"#), no_reader())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("nearly sunk") && !e.contains("stable upright"),
        "{e}"
    );
}
