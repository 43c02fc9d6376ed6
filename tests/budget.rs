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

/// [`within_2x`] for the strip-theory work of `case`: its section solves, Green-function
/// terms and Froude–Krylov points.
fn strip_work_within_2x(case: &str, est: &Estimate, counted: &Counts, failures: &mut Vec<String>) {
    for (what, estimated, got) in [
        ("section solves", est.strip_solves, counted.section_solves),
        (
            "Green-function terms",
            est.green_function_terms,
            counted.green_terms,
        ),
        ("Froude–Krylov points", est.fk_points, counted.fk_points),
    ] {
        within_2x(what, case, estimated, got as f64, failures);
    }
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
        strip_work_within_2x(&case, &est, &counted, &mut failures);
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
        strip_work_within_2x(&case, &est, &counted, &mut failures);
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

/// A value other than the default for each option of the command table, by command and key
/// (valid, and keeping the run heavier than its equilibrium alone); `None` for an option the
/// test does not know, which fails it: a new option needs its case here.
fn other_value(command: &str, key: &str) -> Option<Value> {
    Some(match (command, key) {
        (_, "heel_max_deg") => json!(45.0),
        (_, "heel_step_deg") => json!(3.0),
        ("sweep" | "gm-wave", "from") => json!(0.2),
        ("sweep" | "gm-wave", "to") => json!(0.7),
        ("sweep" | "gm-wave", "step") => json!(0.1),
        ("coefficients" | "rao", "from") => json!(0.5),
        ("coefficients" | "rao", "to") => json!(2.0),
        ("coefficients" | "rao", "step") => json!(0.25),
        (_, "full") => json!(false),
        (_, "time_domain" | "loads") => json!(true),
        (_, "pressure") => json!("stretched"),
        (_, "onsets") => json!(20),
        (_, "seeds") => json!(3),
        (_, "record_s") => json!(300.0),
        (_, "thresholds_deg") => json!([25.0]),
        (_, "downflooding_deg") => json!(35.0),
        (_, "confidence") => json!(0.9),
        (_, "part") => json!({"index": 1, "count": 2}),
        _ => return None,
    })
}

/// Bad values of an option, by its kind (and the ones a range refuses).
fn bad_values(command: &str, key: &str, kind: heelwave::commands::OptionKind) -> Vec<Value> {
    use heelwave::commands::OptionKind::*;
    let mut v = match kind {
        Number | Integer => vec![json!("x"), json!(-1.0)],
        Boolean => vec![json!(1)],
        Numbers => vec![json!("x"), json!([-5.0])],
        Text => vec![json!(3), json!("wet")],
    };
    if key == "step" || key == "heel_step_deg" {
        v.push(json!(0.0));
    }
    if command == "probability" && key == "part" {
        v.push(json!({"index": 2, "count": 2}));
    }
    v
}

/// The scenario a command runs in: a sea state for the statistics, else a regular wave.
fn scenario_for(command: &str) -> Scenario {
    if ["probability", "roll-stats"].contains(&command) {
        sc(&json!({"sea_state": {}}))
    } else {
        sc(&json!({"wave": {"omega_rad_s": 0.6283, "steepness": 0.02}}))
    }
}

/// What a run and an estimate say of the same options: the run's error (an option's, or its
/// budget's refusal, which names the estimate it checked), or `None` if it ran; the estimate's
/// error, or its own refusal's message, or `None` if within the limit.
fn run_and_estimate(
    command: &str,
    s: &Scenario,
    options: &Value,
) -> (Option<String>, Option<String>) {
    let ran = heelwave::commands::run(command, s, options, &heelwave::commands::Context::default());
    let priced = api::estimate(command, s, options, None).and_then(|e| e.check());
    (
        ran.err().map(|e| e.to_string()),
        priced.err().map(|e| e.to_string()),
    )
}

/// Issue 25: every command of the table prices itself from the options its run reads. Under
/// a limit just above each scenario's equilibrium (so every run is refused by its budget
/// before it computes, and the refusal names the estimate it checked), the run and
/// `api::estimate` give the same message for the defaults (`{}`, `null`, spelt out), for
/// each option set to another value and for each bad value of it: the same refusals, the
/// same price. A command or an option without a case here fails.
#[test]
fn every_table_command_prices_the_options_its_run_reads() {
    let _lock = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    struct Restore;
    impl Drop for Restore {
        fn drop(&mut self) {
            heelwave::budget::set_limit_s(heelwave::budget::DEFAULT_LIMIT_S).unwrap();
        }
    }
    let _restore = Restore;
    let mut checked = 0;
    for c in heelwave::commands::TABLE {
        let s = scenario_for(c.name);
        heelwave::budget::set_limit_s(heelwave::budget::DEFAULT_LIMIT_S).unwrap();
        let floor = api::estimate("hydrostatics", &s, &json!({}), None).unwrap();
        heelwave::budget::set_limit_s(floor.seconds * 1.001).unwrap();
        let defaults = (c.defaults)();
        let (ran, priced) = run_and_estimate(c.name, &s, &json!({}));
        if c.name == "hydrostatics" {
            assert_eq!(
                (&ran, &priced),
                (&None, &None),
                "hydrostatics runs at its own price"
            );
        } else {
            let m = ran.clone().unwrap_or_default();
            assert!(
                m.starts_with(&format!(
                    "too much work: {}",
                    if c.name == "spectrum" {
                        "simulate"
                    } else {
                        c.name
                    }
                )),
                "{}: {m}",
                c.name
            );
        }
        let spelt = |o: &Value| {
            let e = api::estimate(c.name, &s, o, None).unwrap();
            serde_json::to_value(&e).unwrap()
        };
        let default_price = spelt(&json!({}));
        assert_eq!(spelt(&Value::Null), default_price, "{}: null", c.name);
        assert_eq!(spelt(&defaults), default_price, "{}: {defaults}", c.name);
        let same = |ran: &Option<String>, priced: &Option<String>, what: &str| {
            // `spectrum` runs a `simulate`, whose refusal names it.
            let priced = priced
                .as_ref()
                .map(|p| p.replacen("work: spectrum", "work: simulate", 1));
            assert_eq!(ran, &priced, "{} {what}", c.name);
        };
        same(&ran, &priced, "{}");
        for o in c.options {
            let v = other_value(c.name, o.key)
                .unwrap_or_else(|| panic!("{}: no other value of {} in this test", c.name, o.key));
            let given = json!({ o.key: v });
            let (ran, priced) = run_and_estimate(c.name, &s, &given);
            same(&ran, &priced, &given.to_string());
            assert!(
                ran.as_deref()
                    .is_some_and(|m| m.starts_with("too much work")),
                "{} {given}: {ran:?}",
                c.name
            );
            checked += 1;
            for bad in bad_values(c.name, o.key, o.kind) {
                let given = json!({ o.key: bad });
                let (ran, priced) = run_and_estimate(c.name, &s, &given);
                same(&ran, &priced, &given.to_string());
                checked += 1;
            }
        }
        let unknown = json!({"bogus": 1});
        let (ran, priced) = run_and_estimate(c.name, &s, &unknown);
        assert!(
            ran.as_deref().is_some_and(|m| m.contains("bogus")),
            "{}: {ran:?}",
            c.name
        );
        same(&ran, &priced, "{bogus: 1}");
    }
    assert!(checked > 60, "{checked}");
}

/// The options the earlier estimate read wrongly: gz-wave's `{}` is its own range (60° by
/// 5°), not the still-water curve's (90° by 2°), and gm-wave takes its `pressure`.
#[test]
fn gz_wave_and_gm_wave_are_priced_as_they_run() {
    let _lock = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let s = scenario_for("gz-wave");
    let price = |command: &str, o: Value| {
        serde_json::to_value(api::estimate(command, &s, &o, None).unwrap()).unwrap()
    };
    let own = price("gz-wave", json!({"heel_max_deg": 60, "heel_step_deg": 5}));
    assert_eq!(price("gz-wave", json!({})), own);
    assert_eq!(price("gz-wave", Value::Null), own);
    let still = price("gz-wave", json!({"heel_max_deg": 90, "heel_step_deg": 2}));
    let integrals = |v: &Value| v["pressure_integrals"].as_f64().unwrap();
    // 13 heels against 46: more integrals.
    assert!(integrals(&still) > integrals(&own) * 2.0, "{own} {still}");
    let stretched = price("gm-wave", json!({"pressure": "stretched"}));
    assert_eq!(stretched, price("gm-wave", json!({})));
    let m = api::estimate("gm-wave", &s, &json!({"pressure": "wet"}), None)
        .unwrap_err()
        .to_string();
    assert!(m.contains("options (pressure)"), "{m}");
    let m = api::estimate("launch", &s, &json!({}), None)
        .unwrap_err()
        .to_string();
    for name in heelwave::commands::NAMES {
        assert!(m.contains(name), "{m}");
    }
    assert!(m.contains("sweep-positions"), "{m}");
    let p = price(
        "sweep-positions",
        json!({"positions": [0.1, 0.2, 0.3], "full": false}),
    );
    assert_eq!(p["runs"], json!(3));
}
