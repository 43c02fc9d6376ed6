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
