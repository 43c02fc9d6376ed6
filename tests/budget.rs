//! The work budget against the work the core really does (issue 28): each estimate's
//! counts — pressure-integral panel visits, 2D section solves, their Green-function terms,
//! Froude–Krylov quadrature points, right-hand-side evaluations — held within 2× of the
//! counts the core keeps itself (`work_count`, and the integrator's statistics), on a grid
//! of frequencies (0.5 to 10 rad/s, at speed), stiffnesses (a 1 m to a 0.3 m roll radius),
//! meshes (box barge, Wigley, DTMB 5415 coarse and fine) and sea bands (up to 9.9–10
//! rad/s); and every command refused before any of that work starts. Machine-independent:
//! no timing. The counters are process-wide, so the cases run one at a time under a lock.

use heelwave::api;
use heelwave::budget::Estimate;
use heelwave::scenario::Scenario;
use heelwave::work_count::{snapshot, Counts};
use serde_json::{json, Value};
use std::sync::Mutex;

static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

fn sc(v: &Value) -> Scenario {
    Scenario::from_json(&v.to_string()).unwrap()
}

/// Run `command` on `scenario` with `options` through the api, returning its estimate, the
/// counts it made and its evaluations (the integrator's own count, 0 without a run).
fn measure(command: &str, scenario: &Value, options: &Value) -> (Estimate, Counts, f64) {
    let s = sc(scenario);
    let est = api::estimate(command, &s, options, None).unwrap();
    assert!(est.within_limit, "{command} {scenario}: {est:?}");
    let before = snapshot();
    let evaluations = match command {
        "hydrostatics" => {
            api::hydrostatics(&s, None).unwrap();
            0.0
        }
        "heeling" => {
            api::heeling(&s, None).unwrap();
            0.0
        }
        "criteria" => {
            api::criteria(&s, false, None).unwrap();
            0.0
        }
        "gz" => {
            let r = serde_json::from_value(options.clone()).unwrap_or_default();
            api::gz(&s, &r, None).unwrap();
            0.0
        }
        "coefficients" => {
            let r = serde_json::from_value(options.clone()).unwrap();
            api::coefficients(&s, &r, None).unwrap();
            0.0
        }
        "simulate" => api::simulate(&s, None).unwrap().stats.rhs_evaluations as f64,
        other => panic!("no runner for {other}"),
    };
    (est, snapshot().since(&before), evaluations)
}

/// `estimated / counted` within [1/2, 2], or both zero.
fn within_2x(what: &str, case: &str, estimated: f64, counted: f64, failures: &mut Vec<String>) {
    let ratio = estimated / counted;
    let ok = (estimated == 0.0 && counted == 0.0) || (0.5..=2.0).contains(&ratio);
    eprintln!(
        "{case}: {what}: estimated {estimated:.4e}, counted {counted:.4e} (ratio {ratio:.3})"
    );
    if !ok {
        failures.push(format!(
            "{case}: {what}: estimated {estimated:.4e}, counted {counted:.4e} (ratio {ratio:.3})"
        ));
    }
}

#[test]
fn every_estimate_is_within_2x_of_the_counted_work() {
    let _lock = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut failures = Vec::new();
    // Strip theory by frequency: the Green function and the Froude–Krylov integrals.
    let frequency_cases = [
        (json!({}), 0.5),
        (json!({}), 2.0),
        (json!({}), 5.0),
        (json!({"hull": "box_barge"}), 10.0),
        (json!({"hull": "wigley"}), 7.0),
        (json!({"speed_m_s": 7.8}), 1.0),
        (json!({"mesh": "fine"}), 1.5),
    ];
    for (scenario, omega) in &frequency_cases {
        let options = json!({"from": omega, "to": omega, "step": 0.1});
        let case = format!("coefficients {scenario} at {omega} rad/s");
        let (est, counted, _) = measure("coefficients", scenario, &options);
        within_2x(
            "section solves",
            &case,
            est.strip_solves,
            counted.section_solves as f64,
            &mut failures,
        );
        within_2x(
            "Green-function terms",
            &case,
            est.green_function_terms,
            counted.green_terms as f64,
            &mut failures,
        );
        within_2x(
            "Froude–Krylov points",
            &case,
            est.fk_points,
            counted.fk_points as f64,
            &mut failures,
        );
    }
    // The statics commands by mesh: panel visits of the pressure integrals.
    for hull in [
        json!({"hull": "box_barge"}),
        json!({"hull": "wigley"}),
        json!({}),
        json!({"mesh": "fine"}),
    ] {
        for command in ["hydrostatics", "heeling", "criteria", "gz"] {
            let case = format!("{command} {hull}");
            let (est, counted, _) = measure(command, &hull, &Value::Null);
            within_2x(
                "panel visits",
                &case,
                est.pressure_integrals * est.panels as f64,
                counted.panel_visits as f64,
                &mut failures,
            );
        }
    }
    // Stiffness and short waves in the time domain: the integrator's evaluations, and the
    // set-up's strip theory (a regular wave at 10 rad/s, a sea band at 9.9–10 rad/s).
    let sea_band = json!({"hs_m": 0.05, "tp_s": 1.0, "omega_min_rad_s": 9.9, "omega_max_rad_s": 10.0, "component_count": 20});
    let time_cases = [
        json!({"hull": "box_barge", "duration_s": 20}),
        json!({"loading": {"kxx_m": 1.0}, "duration_s": 10}),
        json!({"loading": {"kxx_m": 0.3}, "duration_s": 5}),
        json!({"hull": "box_barge", "duration_s": 10, "wave": {"omega_rad_s": 10.0, "steepness": 0.02}}),
        json!({"hull": "box_barge", "duration_s": 10, "sea_state": sea_band}),
    ];
    for scenario in &time_cases {
        let case = format!("simulate {scenario}");
        let (est, counted, evaluations) = measure("simulate", scenario, &Value::Null);
        within_2x(
            "evaluations",
            &case,
            est.evaluations,
            evaluations,
            &mut failures,
        );
        within_2x(
            "section solves",
            &case,
            est.strip_solves,
            counted.section_solves as f64,
            &mut failures,
        );
        within_2x(
            "Green-function terms",
            &case,
            est.green_function_terms,
            counted.green_terms as f64,
            &mut failures,
        );
        within_2x(
            "Froude–Krylov points",
            &case,
            est.fk_points,
            counted.fk_points as f64,
            &mut failures,
        );
    }
    assert!(
        failures.is_empty(),
        "{} estimates off by more than 2×:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The cases the issue found priced far below their cost are now refused under the default
/// limit, naming the frequencies; and under a limit of 1e-300 s every command is refused
/// before its work starts: no section solve, no Froude–Krylov point, no pressure integral.
#[test]
fn commands_are_refused_before_any_work_starts() {
    let _lock = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let s = sc(&json!({}));
    let e = api::estimate(
        "coefficients",
        &s,
        &json!({"from": 5.0, "to": 10.0, "step": 0.1}),
        None,
    )
    .unwrap();
    assert!(!e.within_limit, "coefficients 5:10:0.1 took 179 s: {e:?}");
    let msg = e.check().unwrap_err().to_string();
    assert!(msg.contains("Froude–Krylov"), "{msg}");
    heelwave::budget::set_limit_s(1e-300).unwrap();
    let wave = json!({"wave": {"omega_rad_s": 0.6283, "steepness": 0.02}});
    let sea = json!({"sea_state": {}});
    type Refused<'a> = Box<dyn Fn() -> bool + 'a>;
    let runs: Vec<(&str, Refused)> = vec![
        (
            "hydrostatics",
            Box::new(|| api::hydrostatics(&s, None).is_err()),
        ),
        ("heeling", Box::new(|| api::heeling(&s, None).is_err())),
        (
            "criteria",
            Box::new(|| api::criteria(&s, false, None).is_err()),
        ),
        (
            "gz",
            Box::new(|| api::gz(&s, &Default::default(), None).is_err()),
        ),
        ("simulate", Box::new(|| api::simulate(&s, None).is_err())),
        (
            "coefficients",
            Box::new(|| api::coefficients(&s, &Default::default(), None).is_err()),
        ),
        (
            "gm-wave",
            Box::new(|| api::gm_wave(&sc(&wave), &Default::default(), None).is_err()),
        ),
        (
            "mathieu",
            Box::new(|| api::mathieu(&sc(&wave), None).is_err()),
        ),
        (
            "roll-stats",
            Box::new(|| {
                api::roll_stats(&sc(&sea), &Default::default(), None, &mut |_, _| {}).is_err()
            }),
        ),
    ];
    let mut failures = Vec::new();
    for (command, run) in &runs {
        let before = snapshot();
        let refused = run();
        let work = snapshot().since(&before);
        if !refused || work != Counts::default() {
            failures.push(format!("{command}: refused {refused}, work {work:?}"));
        }
    }
    heelwave::budget::set_limit_s(heelwave::budget::DEFAULT_LIMIT_S).unwrap();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
