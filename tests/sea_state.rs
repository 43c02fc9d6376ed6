//! The scenario's irregular sea end to end (issue 16): one explicit component through the
//! scenario gives today's regular-wave run; the same seed gives the same numbers; the sea a
//! scenario resolves to reproduces its Hs over three hours; bad fields are named. Durations
//! are short and the seas small (few components) to keep the run time down.

use heelwave::api;
use heelwave::scenario::Scenario;

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

/// The default regular wave (ω 0.6283 rad/s, H/λ 0.02: H = 3.1225 m) and the same wave as
/// one explicit component, head and following seas.
#[test]
fn one_explicit_component_reproduces_the_regular_wave_run() {
    for (heading, speed) in [(180.0, 0.0), (180.0, 5.0), (0.0, 3.0)] {
        let g = 9.81;
        let omega: f64 = 0.6283;
        let h = 0.02 * 2.0 * std::f64::consts::PI * g / (omega * omega);
        let common = format!(r#""speed_m_s":{speed},"duration_s":25,"heeling":{{"lever_m":0.3}}"#);
        let regular = scenario(&format!(
            r#"{{"wave":{{"omega_rad_s":{omega},"height_m":{h},"heading_deg":{heading}}},{common}}}"#
        ));
        let one = scenario(&format!(
            r#"{{"sea_state":{{"spectrum":"components","components":[{{"amplitude_m":{},"omega_rad_s":{omega}}}],"heading_deg":{heading}}},{common}}}"#,
            0.5 * h
        ));
        let a = api::simulate(&regular, None).unwrap();
        let b = api::simulate(&one, None).unwrap();
        let (da, db) = (a.dynamic_angle_deg.unwrap(), b.dynamic_angle_deg.unwrap());
        eprintln!("heading {heading} speed {speed}: regular {da:.9}°, one component {db:.9}°");
        assert!((da - db).abs() < 1e-6, "{da} vs {db}");
        assert!((a.t_moment_s - b.t_moment_s).abs() < 1e-9);
        assert_eq!(a.settle_time_s, b.settle_time_s);
        assert_eq!(a.encounter_frequency_rad_s, b.encounter_frequency_rad_s);
        assert_eq!(a.series.t_s.len(), b.series.t_s.len());
        let worst = a
            .series
            .roll_deg
            .iter()
            .zip(&b.series.roll_deg)
            .chain(a.series.heave_m.iter().zip(&b.series.heave_m))
            .chain(
                a.series
                    .wave_elevation_at_g_m
                    .iter()
                    .zip(&b.series.wave_elevation_at_g_m),
            )
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "largest series difference {worst:e}");
        assert!(b.sea_state.is_some() && a.sea_state.is_none());
    }
}

const SEA: &str = r#"{"sea_state":{"hs_m":3,"tp_s":9,"component_count":24,"seed":7},"duration_s":20,"heeling":{"lever_m":0.3}}"#;

#[test]
fn the_same_seed_gives_the_same_numbers_and_another_seed_others() {
    let a = api::simulate(&scenario(SEA), None).unwrap();
    let b = api::simulate(&scenario(SEA), None).unwrap();
    assert_eq!(a.dynamic_angle_deg, b.dynamic_angle_deg);
    assert_eq!(a.series.roll_deg, b.series.roll_deg);
    assert_eq!(
        a.series.wave_elevation_at_g_m,
        b.series.wave_elevation_at_g_m
    );
    let c = api::simulate(&scenario(&SEA.replace("\"seed\":7", "\"seed\":8")), None).unwrap();
    assert_ne!(
        a.series.wave_elevation_at_g_m,
        c.series.wave_elevation_at_g_m
    );
    let s = a.sea_state.unwrap();
    assert_eq!(s.components, 24);
    assert!((s.hs_m - 3.0).abs() < 1e-9);
    assert_eq!(s.seed, Some(7));
    // The elevation in the series is the sea's at G: the start-up ramp brings it in, and it
    // stays within the crest bound.
    let e = &a.series.wave_elevation_at_g_m;
    assert_eq!(e[0], 0.0);
    assert!(e.iter().any(|v| v.abs() > 0.5), "a sea of Hs 3 m at G");
}

#[test]
fn the_resolved_sea_reproduces_its_significant_height_over_three_hours() {
    let s = scenario(r#"{"sea_state":{"hs_m":4,"tp_s":10,"seed":2026}}"#);
    let inputs = heelwave::resolve::resolve(&s, None).unwrap();
    let sea = &inputs.sea.as_ref().unwrap().sea;
    let (dt, n) = (0.5, 21_600);
    let m0 = (0..n)
        .map(|i| sea.at(i as f64 * dt, 0.0).elevation(0.0).powi(2))
        .sum::<f64>()
        / n as f64;
    let hs = 4.0 * m0.sqrt();
    assert!((hs / 4.0 - 1.0).abs() < 0.03, "Hs of the record {hs:.3} m");
}

#[test]
fn bad_sea_fields_are_named_and_other_commands_refuse_a_sea() {
    for (json, field) in [
        (r#"{"sea_state":{"hs_m":-1}}"#, "sea_state.hs_m"),
        (r#"{"sea_state":{"tp_s":50}}"#, "sea_state.tp_s"),
        (
            r#"{"sea_state":{"heading_deg":45}}"#,
            "sea_state.heading_deg",
        ),
        (
            r#"{"sea_state":{},"wave":{"omega_rad_s":0.6}}"#,
            "sea_state",
        ),
        (
            r#"{"sea_state":{"spectrum":"components","components":[{"amplitude_m":-2,"omega_rad_s":0.6}]}}"#,
            "sea_state.components[0].amplitude_m",
        ),
    ] {
        let e = api::simulate(&scenario(json), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains(&format!("`{field}`")), "{json}: {e}");
    }
    let e = api::sweep(
        &scenario(SEA),
        &heelwave::api::SweepRequest::default(),
        None,
        &mut |_, _| {},
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("`sea_state`") && e.contains("probability"),
        "{e}"
    );
    let e = Scenario::from_json(r#"{"sea_state":{"spectrum":"pm"}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("jonswap"), "{e}");
}

/// A small JONSWAP sea for the statistics commands: few components, short records.
const SMALL: &str =
    r#"{"sea_state":{"hs_m":HS,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0.3}}"#;

#[test]
fn probability_counts_its_samples_and_gives_the_same_numbers_twice() {
    let s = scenario(&SMALL.replace("HS", "4"));
    let req = api::ProbabilityRequest {
        onsets: 6,
        seeds: 2,
        record_s: 90.0,
        thresholds_deg: vec![20.0],
        ..Default::default()
    };
    let a = api::probability(&s, &req, None, &mut |_, _| {}).unwrap();
    let b = api::probability(&s, &req, None, &mut |_, _| {}).unwrap();
    assert_eq!(a.dynamic_angle_deg, b.dynamic_angle_deg);
    assert_eq!(a.dynamic_angle_deg.len(), 12);
    assert_eq!(a.seeds, vec![3, 4]);
    let names: Vec<&str> = a.exceedance.iter().map(|e| e.name.as_str()).collect();
    for n in ["20°", "30°", "40°", "deck edge", "vanishing"] {
        assert!(names.contains(&n), "{names:?}");
    }
    for e in &a.exceedance {
        let k = a
            .dynamic_angle_deg
            .iter()
            .zip(&a.capsized)
            .filter(|(d, c)| **c || **d > e.threshold_deg)
            .count();
        assert_eq!(e.exceed, k, "{}", e.name);
        assert_eq!(e.n, 12);
        assert!(e.lower <= e.probability && e.probability <= e.upper);
    }
    for c in &a.convergence {
        assert_eq!(*c.n.last().unwrap(), 12);
    }
    // Onsets: one in each slot of the record after the start-up.
    for (i, t) in a.t_moment_s[..6].iter().enumerate() {
        let lo = a.settle_time_s + i as f64 * a.slot_s;
        assert!(*t >= lo && *t <= lo + a.slot_s, "{t}");
    }
    eprintln!(
        "dynamic angles {:?}, still-water energy balance {:?}",
        a.dynamic_angle_deg, a.energy_balance_dynamic_angle_deg
    );
}

/// In a sea of 5 cm the onsets meet the ship upright and still: every dynamic angle is the
/// still-water one of `simulate` (within 0.3°).
#[test]
fn in_a_calm_sea_every_onset_gives_the_still_water_dynamic_angle() {
    let s = scenario(&SMALL.replace("HS", "0.05"));
    let req = api::ProbabilityRequest {
        onsets: 4,
        seeds: 1,
        record_s: 60.0,
        ..Default::default()
    };
    let p = api::probability(&s, &req, None, &mut |_, _| {}).unwrap();
    let still = api::simulate(
        &scenario(r#"{"heeling":{"lever_m":0.3},"duration_s":20}"#),
        None,
    )
    .unwrap()
    .dynamic_angle_deg
    .unwrap();
    for d in &p.dynamic_angle_deg {
        assert!((d - still).abs() < 0.3, "{d} vs still water {still}");
    }
}

/// In a head sea an upright ship is excited in roll only parametrically: roll-stats says
/// so for an upright start; from a heel of 5° the roll swings at its natural period, and the
/// statistics count its maxima (one a cycle on each side).
#[test]
fn roll_stats_need_a_start_and_count_the_maxima_of_the_roll() {
    let s = scenario(&SMALL.replace("HS", "3"));
    let req = api::RollStatsRequest {
        seeds: 1,
        record_s: 200.0,
    };
    let e = api::roll_stats(&s, &req, None, &mut |_, _| {})
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`initial_heel_deg`") && e.contains("parametric"),
        "{e}"
    );
    let heeled = scenario(&SMALL.replace("HS", "3").replace(
        r#""heeling""#,
        r#""initial_heel_deg":5,"damping":{"alpha_per_s":0.002,"beta_per_rad":0},"heeling""#,
    ));
    let r = api::roll_stats(&heeled, &req, None, &mut |_, _| {}).unwrap();
    eprintln!(
        "roll σ {:.3}°, Tz {:.2} s (natural {:.2} s), Rayleigh σ {:.3}°, Weibull k {:.2} λ {:.3}°, largest in an hour {:.2}° / {:.2}°, observed {:.2}°, {} maxima",
        r.std_roll_deg,
        r.tz_s,
        r.natural_roll_period_s,
        r.rayleigh.scale_deg / 2f64.sqrt(),
        r.weibull.shape,
        r.weibull.scale_deg,
        r.rayleigh.largest_in_an_hour_deg,
        r.weibull.largest_in_an_hour_deg,
        r.largest_observed_deg,
        r.maxima_deg.len()
    );
    assert!(
        (r.tz_s / r.natural_roll_period_s - 1.0).abs() < 0.2,
        "{}",
        r.tz_s
    );
    let cycles = r.analysed_s / r.tz_s;
    assert!((r.maxima_deg.len() as f64 / (2.0 * cycles) - 1.0).abs() < 0.1);
    assert!(r.largest_observed_deg <= 5.0 + 1e-9 && r.largest_observed_deg > 3.0);
    assert!((r.maxima_per_hour - 7200.0 / r.tz_s).abs() < 1e-9);
}

#[test]
fn the_statistics_commands_check_their_options_and_need_a_sea() {
    let s = scenario(&SMALL.replace("HS", "3"));
    let bad = api::ProbabilityRequest {
        confidence: 1.5,
        ..Default::default()
    };
    let e = api::probability(&s, &bad, None, &mut |_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("`confidence`"), "{e}");
    let e = api::roll_stats(&scenario("{}"), &Default::default(), None, &mut |_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("`sea_state`"), "{e}");
    // The work budget refuses a campaign far beyond the limit, naming what sets the cost.
    let big = api::ProbabilityRequest {
        onsets: 10_000,
        seeds: 1000,
        record_s: 36_000.0,
        ..Default::default()
    };
    let e = api::probability(&s, &big, None, &mut |_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("too much work") && e.contains("--onsets"), "{e}");
}

/// The downflooding threshold: the option's when given, else the scenario's
/// `criteria.downflooding_angle_deg`, else none; the output says which, and the count of
/// exceedances is of the angle it says.
#[test]
fn probability_takes_the_downflooding_angle_from_the_scenario_unless_the_option_gives_one() {
    let sea = SMALL.replace("HS", "2");
    let with_criteria = scenario(&sea.replace(
        r#""heeling""#,
        r#""criteria":{"downflooding_angle_deg":33},"heeling""#,
    ));
    let req = api::ProbabilityRequest {
        onsets: 2,
        seeds: 1,
        record_s: 20.0,
        ..Default::default()
    };
    let threshold = |p: &heelwave::outputs::ProbabilityOut| {
        p.exceedance
            .iter()
            .find(|e| e.name == "downflooding")
            .map(|e| e.threshold_deg)
    };
    let from_scenario = api::probability(&with_criteria, &req, None, &mut |_, _| {}).unwrap();
    assert_eq!(from_scenario.downflooding_source, "scenario");
    assert_eq!(from_scenario.downflooding_angle_deg, Some(33.0));
    assert!((threshold(&from_scenario).unwrap() - 33.0).abs() < 1e-12);

    let with_option = api::ProbabilityRequest {
        downflooding_deg: Some(27.0),
        ..req.clone()
    };
    let from_option = api::probability(&with_criteria, &with_option, None, &mut |_, _| {}).unwrap();
    assert_eq!(from_option.downflooding_source, "option");
    assert!((threshold(&from_option).unwrap() - 27.0).abs() < 1e-12);
    assert!(
        from_option
            .notes
            .iter()
            .any(|n| n.contains("from the option")),
        "{:?}",
        from_option.notes
    );
    // Same sea, same seed: the samples are the same, only the threshold moved.
    assert_eq!(
        from_option.dynamic_angle_deg,
        from_scenario.dynamic_angle_deg
    );

    let none = api::probability(&scenario(&sea), &req, None, &mut |_, _| {}).unwrap();
    assert_eq!(none.downflooding_source, "none");
    assert_eq!(none.downflooding_angle_deg, None);
    assert_eq!(threshold(&none), None);
    assert!(
        none.notes
            .iter()
            .any(|n| n.contains("criteria.downflooding_angle_deg")),
        "{:?}",
        none.notes
    );
}

/// The work budget prices an irregular sea's pressure integral by its components N and the
/// panels P of the strip expansion (`budget::IRREGULAR_BASE` …, measured in BENCHMARKS.md):
/// the P it counts is the one the integral makes, and the factor over a regular wave of the
/// same run is the priced one (about 5 for 200 components at Tp 10 s, not the 21 of the
/// old Horner-sum price).
#[test]
fn the_budget_prices_an_irregular_sea_by_its_components_and_the_strip_panels() {
    use heelwave::budget::{IRREGULAR_BASE, IRREGULAR_PER_COMPONENT_PANEL, IRREGULAR_PER_PANEL};
    let sea = scenario(
        r#"{"sea_state":{"hs_m":4,"tp_s":10,"gamma":3.3,"component_count":200,"seed":1},"duration_s":600}"#,
    );
    let inputs = heelwave::resolve::resolve(&sea, None).unwrap();
    let s = inputs.sea.as_ref().unwrap();
    // The panels the integral makes at the equilibrium.
    let pose = heelwave::hydrostatics::equilibrium(&inputs.ship, 0.0).unwrap();
    let mut ws = heelwave::sea::loads::IrregularWorkspace::default();
    let inst = s.sea.at(300.0, 0.0);
    let g = inputs.ship.rho * inputs.ship.g;
    heelwave::sea::loads::irregular_loads(&inputs.ship.body, &pose, &inst, g, &mut ws);
    let (used, (panels, _, _)) = ws.last_evaluation();
    assert!(used);
    let k_max = s
        .sea
        .components
        .components
        .iter()
        .map(|c| c.k)
        .fold(0.0, f64::max);
    let (lo, hi) = inputs.ship.hull.mesh.bounds();
    let counted = heelwave::sea::strip::panel_count(k_max, hi.x - lo.x);
    assert!(
        counted.abs_diff(panels) <= 1,
        "budget counts {counted} panels, the integral made {panels}"
    );
    let priced = IRREGULAR_BASE
        + IRREGULAR_PER_PANEL * counted as f64
        + IRREGULAR_PER_COMPONENT_PANEL * 200.0 * counted as f64;
    assert!((3.0..7.0).contains(&priced), "{priced}");
    // The estimate of the run against the same run in the sea's representative regular wave.
    let regular = scenario(r#"{"wave":{"omega_rad_s":0.6283,"height_m":4},"duration_s":600}"#);
    let null = serde_json::Value::Null;
    let a = api::estimate("simulate", &sea, &null, None).unwrap();
    let b = api::estimate("simulate", &regular, &null, None).unwrap();
    // The stability and the estimate's own equilibrium (for strip theory's wetted pieces).
    let stability = heelwave::budget::STABILITY_INTEGRALS + heelwave::budget::EQUILIBRIUM_INTEGRALS;
    let factor = (a.pressure_integrals - stability) / a.evaluations;
    assert!((factor / priced - 1.0).abs() < 1e-9, "{factor} vs {priced}");
    assert!(((b.pressure_integrals - stability) / b.evaluations - 1.0).abs() < 1e-9);
    eprintln!(
        "200 components, Tp 10 s: {counted} panels, priced {priced:.2}× a regular wave; estimates {:.2} s (sea) and {:.2} s (regular wave)",
        a.seconds, b.seconds
    );
}

/// The table of the seas each command runs in (`commandSeas()` of the page) is what the
/// commands do: every command the table says refuses a sea refuses it, naming the field the
/// page's messages read (`sea_state` or `wave`), and the statics run in every sea.
#[test]
fn every_command_refuses_exactly_the_seas_its_table_entry_refuses() {
    use heelwave::command_seas::{of, COMMAND_SEAS};
    let seas = [
        ("still water", "{}"),
        ("a regular wave", r#"{"wave":{"omega_rad_s":0.6283}}"#),
        ("a sea state", SEA),
    ];
    let run = |command: &str, s: &Scenario| -> Option<Result<(), String>> {
        let done = |r: heelwave::Result<()>| Some(r.map_err(|e| e.to_string()));
        match command {
            "hydrostatics" => done(api::hydrostatics(s, None).map(drop)),
            "gz" => done(api::gz(s, &Default::default(), None).map(drop)),
            "heeling" => done(api::heeling(s, None).map(drop)),
            "criteria" => done(api::criteria(s, false, None).map(drop)),
            "sweep" => done(api::sweep(s, &Default::default(), None, &mut |_, _| {}).map(drop)),
            "sweep-positions" => {
                done(api::sweep_at(s, &[0.5], false, None, &mut |_, _| {}).map(drop))
            }
            "gm-wave" => done(api::gm_wave(s, &Default::default(), None).map(drop)),
            "gz-wave" => done(api::gz_wave(s, &api::GzRequest::IN_WAVE, None).map(drop)),
            "mathieu" => done(api::mathieu(s, None).map(drop)),
            "probability" => {
                done(api::probability(s, &Default::default(), None, &mut |_, _| {}).map(drop))
            }
            "roll-stats" => {
                done(api::roll_stats(s, &Default::default(), None, &mut |_, _| {}).map(drop))
            }
            // Time-domain or frequency scans: they run in every sea (their table entries say
            // so, and tests/sea.rs, tests/rao.rs run them); not rerun here.
            _ => None,
        }
    };
    let mut refusals = 0;
    for c in COMMAND_SEAS {
        for (k, (name, json)) in seas.iter().enumerate() {
            let runs = [c.still_water, c.regular_wave, c.sea_state][k];
            let statics = ["hydrostatics", "gz", "heeling", "criteria"].contains(&c.command);
            if runs && !statics {
                continue; // a run: not repeated here
            }
            let Some(r) = run(c.command, &scenario(json)) else {
                continue;
            };
            if runs {
                assert!(r.is_ok(), "{} in {name}: {r:?}", c.command);
            } else {
                let e = r.expect_err(&format!("{} ran in {name}", c.command));
                let field = if k == 0 && c.regular_wave {
                    "`wave`"
                } else {
                    "`sea_state`"
                };
                assert!(e.contains(field), "{} in {name}: {e}", c.command);
                refusals += 1;
            }
        }
    }
    // sweep, sweep-positions, gm-wave, gz-wave, mathieu in a sea state; gm-wave, gz-wave,
    // mathieu in still water; probability and roll-stats in still water and a regular wave.
    assert_eq!(refusals, 5 + 3 + 4);
    assert!(of("mathieu").is_some_and(|c| c.regular_wave && !c.still_water && !c.sea_state));
}

/// The weather criterion's time-domain run is in still water and the regular wave only: a
/// sea state in the scenario is left out of its still-water run (the same numbers as the
/// scenario without it) and said in its notes.
#[test]
fn the_weather_criterion_in_the_time_domain_leaves_a_sea_state_out() {
    let windage = r#""criteria":{"windage_area_m2":1200,"windage_height_m":8},"hydrodynamics":"none","duration_s":30"#;
    let calm = scenario(&format!("{{{windage}}}"));
    let sea = scenario(&format!(
        r#"{{{windage},"sea_state":{{"hs_m":4,"tp_s":9,"component_count":16,"seed":7}}}}"#
    ));
    let a = api::criteria(&calm, true, None).unwrap();
    let b = api::criteria(&sea, true, None).unwrap();
    let (a, b) = (
        a.weather_time_domain.unwrap(),
        b.weather_time_domain.unwrap(),
    );
    assert_eq!(a.still_water.max_roll_deg, b.still_water.max_roll_deg);
    assert_eq!(a.still_water.sea, "still water");
    assert!(b.wave.is_none());
    assert!(
        b.notes.iter().any(|n| n.contains("sea state is not used")),
        "{:?}",
        b.notes
    );
}

/// roll-stats says when its maxima are not from a steady roll. From an initial heel of 5°
/// in a head sea that barely excites roll (Hs 4 m, Tp 10 s, 7.8 m/s) the roll decays
/// through the 600 s record (the Weibull shape falls below 1 and its largest roll in an
/// hour is far above the largest observed): the note says so and what to do. In a sea
/// that sustains parametric roll (Hs 5 m, Tp 7 s at 4.4 m/s: encounter period near half
/// the natural roll period) from a small start, the roll is steady and no note is given.
/// The check's false alarms on steady roll are measured in `sea::statistics` (3 % to 7 %
/// at its nominal 1 % on records of this length).
#[test]
fn roll_stats_note_a_roll_that_is_not_steady() {
    let req = api::RollStatsRequest {
        seeds: 1,
        record_s: 600.0,
    };
    let note = |r: &heelwave::outputs::RollStatsOut| {
        r.notes.iter().find(|n| n.contains("not steady")).cloned()
    };
    let decaying = scenario(r#"{"sea_state":{},"initial_heel_deg":5}"#);
    let r = api::roll_stats(&decaying, &req, None, &mut |_, _| {}).unwrap();
    eprintln!(
        "decaying: Weibull k {:.2}, largest in an hour {:.2}° against {:.2}° observed; {:?}",
        r.weibull.shape,
        r.weibull.largest_in_an_hour_deg,
        r.largest_observed_deg,
        note(&r)
    );
    let n = note(&r).expect("a decaying roll gets the note");
    assert!(
        n.contains("die out") && n.contains("--record") && n.contains("initial_heel_deg"),
        "{n}"
    );
    let steady =
        scenario(r#"{"sea_state":{"hs_m":5,"tp_s":7},"speed_m_s":4.4,"initial_heel_deg":0.5}"#);
    let r = api::roll_stats(
        &steady,
        &api::RollStatsRequest {
            seeds: 1,
            record_s: 900.0,
        },
        None,
        &mut |_, _| {},
    )
    .unwrap();
    eprintln!(
        "steady: Weibull k {:.2}, σ {:.2}°, largest in an hour {:.2}° against {:.2}° observed; {:?}",
        r.weibull.shape,
        r.std_roll_deg,
        r.weibull.largest_in_an_hour_deg,
        r.largest_observed_deg,
        note(&r)
    );
    assert!(note(&r).is_none(), "{:?}", r.notes);
}
