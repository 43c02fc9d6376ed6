//! The officer's scenario fields through the doors (issue 14): the free-surface moment
//! raising KG in every command, heeling moments from their causes in the statics and the
//! time domain, the weather criterion's gust in still water against the area balance, a hull
//! from its dimensions, a mesh's perpendiculars and the LCG from the AP, the study mode that
//! says it re-sizes the lever, and where the roll stands against the angles that matter.
//! The expected values are computed here independently (wall-sided GZ of the box barge,
//! atan(w d /(Δ GM)), the energy balance on the tool's own GZ curve).

use heelwave::api;
use heelwave::criteria::curve::RightingCurve;
use heelwave::scenario::Scenario;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

fn field_of(e: heelwave::Error) -> String {
    match e {
        heelwave::Error::InvalidField { field, .. } => field,
        other => panic!("expected a field error, got {other}"),
    }
}

// The built-in box barge: L 100 m, B 20 m, D 10 m, Δ 8200 t (T = 4 m), KG 5 m.
const BOX_GM: f64 = 4.0 / 2.0 + 20.0 * 20.0 / (12.0 * 4.0) - 5.0;
const BOX_DELTA_T: f64 = 8200.0;

#[test]
fn the_free_surface_moment_raises_kg_in_every_command() {
    // FSM 863.5 t·m on DTMB 5415 (Δ 8635 t): KG rises by 0.1 m.
    let fsm = r#"{"loading":{"free_surface_moment_t_m":863.5}}"#;
    let h = api::hydrostatics(&scenario(fsm), None).unwrap();
    let h0 = api::hydrostatics(&scenario("{}"), None).unwrap();
    assert!((h.kg_m - 7.655).abs() < 1e-9, "KG {}", h.kg_m);
    assert!(
        ((h0.table.gmt_m - h.table.gmt_m) - 0.1).abs() < 1e-6,
        "GM {} → {}",
        h0.table.gmt_m,
        h.table.gmt_m
    );
    assert!(h.notes.iter().any(|n| n.contains("free-surface moment")));
    let c = api::criteria(&scenario(fsm), false, None).unwrap();
    assert!((c.report.kg_m - 7.555).abs() < 1e-9);
    assert!((c.report.free_surface_correction_m - 0.1).abs() < 1e-9);
    assert!((c.report.kg_fluid_m - 7.655).abs() < 1e-9);
    assert!((c.report.gm_fluid_m - h.table.gmt_m).abs() < 1e-3);
    let lever = r#"{"loading":{"free_surface_moment_t_m":863.5},"heeling":{"lever_m":0.3}}"#;
    let a = api::heeling(&scenario(lever), None).unwrap();
    let b = api::heeling(
        &scenario(r#"{"loading":{"kg_m":7.655},"heeling":{"lever_m":0.3}}"#),
        None,
    )
    .unwrap();
    let (x, y) = (
        a.heeling.static_angle_deg.unwrap(),
        b.heeling.static_angle_deg.unwrap(),
    );
    assert!((x - y).abs() < 1e-9, "{x} vs {y}");
    // Above the deck: refused naming the field.
    let e = api::hydrostatics(
        &scenario(r#"{"loading":{"free_surface_moment_t_m":1e6}}"#),
        None,
    )
    .unwrap_err();
    assert_eq!(field_of(e), "loading.free_surface_moment_t_m");
}

#[test]
fn a_weight_shifted_on_the_box_barge_heels_as_atan_and_as_the_gz_crossing() {
    // Small: 20 t moved 5 m: tan φ = w d /(Δ GM) (the cos φ lever against GM sin φ, exact
    // while the wall-sided ½ BM tan² φ term is negligible: 1e-4 of GM at 0.8°).
    let s = scenario(
        r#"{"hull":"box_barge","heeling":{"cause":{"kind":"weight_shift","weight_t":20,"transverse_m":5}}}"#,
    );
    let h = api::heeling(&s, None).unwrap();
    let hand = (20.0 * 5.0 / (BOX_DELTA_T * BOX_GM)).atan().to_degrees();
    let got = h.heeling.static_angle_deg.unwrap();
    assert!((got - hand).abs() < 0.01 * hand, "{got} vs {hand}");
    assert!(h.moment_cause.contains("20 t moved 5 m across"));
    // Large: 400 t moved 9 m: the crossing of the full GZ with a cos φ, a = w d/Δ; on the
    // wall-sided GZ, tan φ (GM + ½ BM tan² φ) = a, solved here by bisection.
    let s = scenario(
        r#"{"hull":"box_barge","heeling":{"cause":{"kind":"weight_shift","weight_t":1500,"transverse_m":9}}}"#,
    );
    let h = api::heeling(&s, None).unwrap();
    let a = 1500.0 * 9.0 / BOX_DELTA_T;
    let bm = 20.0 * 20.0 / 48.0;
    let (mut lo, mut hi) = (0.0f64, 0.5f64);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if m.tan() * (BOX_GM + 0.5 * bm * m.tan().powi(2)) < a {
            lo = m;
        } else {
            hi = m;
        }
    }
    let got = h.heeling.static_angle_deg.unwrap();
    let small = (a / BOX_GM).atan().to_degrees();
    eprintln!(
        "weight shift 1500 t × 9 m: static {got:.4}° (wall-sided {:.4}°, small-angle {small:.4}°)",
        lo.to_degrees()
    );
    assert!(
        (got - lo.to_degrees()).abs() < 0.05,
        "{got} vs {}",
        lo.to_degrees()
    );
    assert!(
        small - got > 0.1,
        "the small-angle formula must overshoot here"
    );
}

#[test]
fn an_undamped_sudden_weight_shift_rolls_to_its_energy_balance() {
    let s = scenario(
        r#"{"hull":"box_barge","hydrodynamics":"none","damping":{"alpha_per_s":0,"beta_per_rad":0},
            "heeling":{"cause":{"kind":"weight_shift","weight_t":400,"transverse_m":9}},"duration_s":30,
            "solver":{"rtol":1e-8,"atol":1e-10}}"#,
    );
    let out = api::simulate(&s, None).unwrap();
    let dy = out.dynamic_angle_deg.unwrap();
    let eb = out.energy_balance_dynamic_angle_deg.unwrap();
    eprintln!("weight shift, undamped: first peak {dy:.4}°, energy balance {eb:.4}°");
    // The heeling moment follows cos φ in the time domain: the peak meets the balance of
    // ∫ (GZ − a cos φ) dφ, less what heave and pitch take (as for a constant lever).
    assert!((dy - eb).abs() < 0.3, "{dy} vs {eb}");
    // The lever shown is the upright one, w d/Δ; the series carries a cos φ.
    assert!((out.lever_m - 400.0 * 9.0 / BOX_DELTA_T).abs() < 1e-9);
    let k = out.series.heeling_lever_m.last().copied().unwrap();
    let phi = out.series.roll_deg.last().copied().unwrap().to_radians();
    assert!((k - out.lever_m * phi.cos()).abs() < 1e-9, "{k} at {phi}");
}

/// A weight shifted to port heels the ship to port: the moment sits wholly in the cos φ
/// term (no constant part), so the side of the swing must come from the lever at upright.
/// On the symmetric box barge every angle mirrors the starboard case.
#[test]
fn a_weight_shifted_to_port_mirrors_the_starboard_shift() {
    let case = |d: f64| {
        scenario(&format!(
            r#"{{"hull":"box_barge","heeling":{{"cause":{{"kind":"weight_shift","weight_t":200,"transverse_m":{d}}}}},"duration_s":20}}"#
        ))
    };
    let (sb, port) = (case(5.0), case(-5.0));
    let (hs, hp) = (
        api::heeling(&sb, None).unwrap(),
        api::heeling(&port, None).unwrap(),
    );
    let (ss, sp) = (
        hs.heeling.static_angle_deg.unwrap(),
        hp.heeling.static_angle_deg.unwrap(),
    );
    assert!(ss > 1.0 && (ss + sp).abs() < 1e-9, "static {ss} / {sp}");
    let (ds, dp) = (
        api::simulate(&sb, None).unwrap().dynamic_angle_deg.unwrap(),
        api::simulate(&port, None)
            .unwrap()
            .dynamic_angle_deg
            .unwrap(),
    );
    assert!(ds > 2.0 && dp < 0.0, "dynamic {ds} / {dp}");
    assert!((ds + dp).abs() < 1e-6 * ds, "dynamic {ds} / {dp}");
}

/// The box barge with a windage of 600 m² at 3 m above the waterline.
const WIND: &str = r#""criteria":{"windage_area_m2":600,"windage_height_m":3}"#;

#[test]
fn the_weather_gust_in_still_water_undamped_reaches_the_area_balance() {
    let s = scenario(&format!(
        r#"{{"hull":"box_barge","hydrodynamics":"none","damping":{{"alpha_per_s":0,"beta_per_rad":0}},
            "heeling":{{"cause":{{"kind":"wind"}},"shape":"gust"}},"duration_s":30,
            "solver":{{"rtol":1e-8,"atol":1e-10}},{WIND}}}"#
    ));
    let c = api::criteria(&s, false, None).unwrap();
    let w = c.report.weather.clone().unwrap();
    let start = w.roll_back_heel_deg.unwrap().to_radians();
    // Independently: the angle where the righting energy from φ0 − φ1 balances the gust's
    // work, ∫ (GZ − lw2) dφ = 0, by bisection on the tool's own GZ curve.
    let (ship, _) = api::resolve(&s, None).unwrap();
    let curve = RightingCurve::of(&ship).unwrap();
    let energy = |p: f64| curve.area(start, p) - w.lw2_m * (p - start);
    let intercept = w.gust_intercept_deg.unwrap().to_radians();
    let (mut lo, mut hi) = (intercept, 50f64.to_radians());
    assert!(energy(hi) > 0.0, "area b must exceed area a on this barge");
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if energy(m) < 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    let balance = lo.to_degrees();
    let out = api::simulate(&s, None).unwrap();
    let dy = out.dynamic_angle_deg.unwrap();
    let eb = out.energy_balance_dynamic_angle_deg.unwrap();
    eprintln!(
        "gust: φ0 {:.3}°, φ0 − φ1 {:.3}°, lw2 {:.4} m; area balance {balance:.4}° (by hand), {eb:.4}° (tool); time domain {dy:.4}°",
        w.phi0_deg.unwrap(),
        start.to_degrees(),
        w.lw2_m
    );
    assert!((eb - balance).abs() < 1e-3, "{eb} vs {balance}");
    // The roll starts at rest at φ0 − φ1.
    let i_on = out
        .series
        .t_s
        .iter()
        .position(|t| *t >= out.t_moment_s - 1e-9)
        .unwrap();
    assert!((out.series.roll_deg[i_on] - start.to_degrees()).abs() < 0.05);
    // Heave and pitch take a little of the energy (the ship sinks and trims as it heels):
    // the same allowance as for a constant lever (tests/dynamics.rs).
    assert!((dy - balance).abs() < 0.3, "{dy} vs {balance}");
    // The Code's scenario beside the balance, through the criteria door.
    let td = api::criteria(&s, true, None)
        .unwrap()
        .weather_time_domain
        .unwrap();
    assert!((td.area_balance_angle_deg.unwrap() - balance).abs() < 1e-3);
    assert!((td.still_water.dynamic_angle_deg.unwrap() - dy).abs() < 1e-9);
    assert!(td.wave.is_none());
}

#[test]
fn the_weather_gust_runs_in_a_regular_wave_too() {
    let s = scenario(&format!(
        r#"{{"hull":"box_barge","wave":{{"omega_rad_s":0.785,"steepness":0.02,"heading_deg":0}},"duration_s":40,{WIND}}}"#
    ));
    let td = api::criteria(&s, true, None)
        .unwrap()
        .weather_time_domain
        .unwrap();
    let wave = td.wave.unwrap();
    eprintln!(
        "gust: still water {:?}°, following wave {:?}° ({}), balance {:?}°",
        td.still_water.dynamic_angle_deg,
        wave.dynamic_angle_deg,
        wave.sea,
        td.area_balance_angle_deg
    );
    assert!(wave.sea.contains("following sea"));
    assert!(wave.dynamic_angle_deg.is_some());
    // With damping the still-water peak stays below the undamped balance.
    assert!(td.still_water.dynamic_angle_deg.unwrap() < td.area_balance_angle_deg.unwrap());
}

#[test]
fn causes_are_checked_naming_the_field() {
    for (json, field) in [
        (
            r#"{"heeling":{"cause":{"kind":"weight_shift","weight_t":20}}}"#,
            "heeling.cause.transverse_m",
        ),
        (
            r#"{"heeling":{"cause":{"kind":"moment","moment_kn_m":100,"weight_t":20}}}"#,
            "heeling.cause.weight_t",
        ),
        (
            r#"{"heeling":{"cause":{"kind":"wind"}}}"#,
            "criteria.windage_area_m2",
        ),
        (
            r#"{"heeling":{"shape":"gust","lever_m":0.1}}"#,
            "heeling.shape",
        ),
        (
            r#"{"criteria":{"windage_area_m2":600}}"#,
            "criteria.windage_height_m",
        ),
        (
            r#"{"criteria":{"passenger_ship":true}}"#,
            "criteria.crowding_persons",
        ),
        (
            r#"{"hull_spec":{"lpp_m":100,"beam_m":16,"draft_m":6,"depth_m":9,"block_coefficient":0.8}}"#,
            "hull_spec",
        ),
        (r#"{"hull":"dimensions"}"#, "hull_spec"),
        (r#"{"hull_lpp_m":140}"#, "hull_lpp_m"),
        (
            r#"{"heeling":{"cause":{"kind":"crane_lift","weight_t":1000,"load_kg_m":5,"load_y_m":0,"boom_head_height_m":250,"outreach_m":10}}}"#,
            "heeling.cause.boom_head_height_m",
        ),
    ] {
        let e = api::heeling(&scenario(json), None).unwrap_err();
        assert_eq!(field_of(e), field, "{json}");
    }
}

#[test]
fn a_moment_in_kilonewton_metres_is_its_lever_times_the_weight() {
    let s = scenario(r#"{"heeling":{"cause":{"kind":"moment","moment_kn_m":25000}}}"#);
    let h = api::heeling(&s, None).unwrap();
    let lever = 25000.0 / (8635.0 * 9.81);
    assert!((h.heeling.lever_m - lever).abs() < 1e-12);
    let l = api::heeling(
        &scenario(&format!(r#"{{"heeling":{{"lever_m":{lever}}}}}"#)),
        None,
    )
    .unwrap();
    assert!(
        (h.heeling.static_angle_deg.unwrap() - l.heeling.static_angle_deg.unwrap()).abs() < 1e-6
    );
    assert!(
        (h.heeling.dynamic_angle_deg.unwrap() - l.heeling.dynamic_angle_deg.unwrap()).abs() < 1e-6
    );
}

#[test]
fn a_crane_lift_raises_g_as_well() {
    // 100 t lifted from the centreline at KG 5 m to hang 12 m out from a boom head 20 m up:
    // G moves 100·12/8200 m across and rises 100·15/8200 m; on the wall-sided GZ of the
    // raised ship, tan φ (GM' + ½ BM tan² φ) = a.
    let s = scenario(
        r#"{"hull":"box_barge","heeling":{"cause":{"kind":"crane_lift","weight_t":100,"load_kg_m":5,"load_y_m":0,"boom_head_height_m":20,"outreach_m":12}}}"#,
    );
    let h = api::heeling(&s, None).unwrap();
    let a = 100.0 * 12.0 / BOX_DELTA_T;
    let gm = BOX_GM - 100.0 * 15.0 / BOX_DELTA_T;
    let bm = 20.0 * 20.0 / 48.0;
    let (mut lo, mut hi) = (0.0f64, 0.5f64);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if m.tan() * (gm + 0.5 * bm * m.tan().powi(2)) < a {
            lo = m;
        } else {
            hi = m;
        }
    }
    let got = h.heeling.static_angle_deg.unwrap();
    assert!(
        (got - lo.to_degrees()).abs() < 0.02,
        "{got} vs {}",
        lo.to_degrees()
    );
}

#[test]
fn the_study_mode_says_it_resizes_the_lever_with_the_loading() {
    let h = api::heeling(&scenario("{}"), None).unwrap();
    assert!(h
        .moment_cause
        .contains("re-sized whenever the loading changes"));
    let raised = api::heeling(&scenario(r#"{"loading":{"kg_m":8.2}}"#), None).unwrap();
    assert!(raised.heeling.lever_m < h.heeling.lever_m - 0.1);
    let given = api::heeling(&scenario(r#"{"heeling":{"lever_m":0.5}}"#), None).unwrap();
    assert!(!given.moment_cause.contains("re-sized"));
}

#[test]
fn the_time_domain_result_says_where_the_roll_stands() {
    let out = api::simulate(
        &scenario(r#"{"criteria":{"downflooding_angle_deg":35},"duration_s":40}"#),
        None,
    )
    .unwrap();
    let a = &out.angle_limits;
    let deck = a.deck_edge_immersion_deg.unwrap();
    eprintln!("{}", a.summary);
    assert_eq!(a.max_roll_deg, out.max_roll_deg);
    assert_eq!(a.forty_deg, 40.0);
    assert_eq!(a.downflooding_angle_deg, Some(35.0));
    assert_eq!(
        a.vanishing_angle_deg,
        Some(out.capsize_angle_deg).filter(|_| a.vanishing_angle_deg.is_some())
    );
    assert_eq!(
        a.reached.contains(&"deck_edge".to_string()),
        out.max_roll_deg >= deck
    );
    assert_eq!(
        a.reached.contains(&"downflooding".to_string()),
        out.max_roll_deg >= 35.0
    );
    assert!(!a.reached.contains(&"40".to_string()) || out.max_roll_deg >= 40.0);
    assert!(a.summary.contains("deck-edge"));
}

#[test]
fn a_hull_from_dimensions_is_a_hull_choice() {
    let s = scenario(
        r#"{"hull":"dimensions","hull_spec":{"lpp_m":120,"beam_m":20,"draft_m":7,"depth_m":11,
            "block_coefficient":0.75,"midship_coefficient":0.98,"parallel_middle_body":0.2}}"#,
    );
    let h = api::hydrostatics(&s, None).unwrap();
    let t = &h.table;
    eprintln!(
        "parametric 120 × 20 × 7: Δ {:.1} t, CB {:.4}, CM {:.4}, T {:.3} m",
        t.displacement_t, t.cb, t.cm, t.draft_m
    );
    // Floated at its own displacement with G over its LCB: even keel at the design draught.
    assert!((t.draft_m - 7.0).abs() < 0.005 * 7.0);
    assert!((t.cb / 0.75 - 1.0).abs() < 0.005);
    assert!((t.cm / 0.98 - 1.0).abs() < 0.005);
    assert!(t.trim_deg.abs() < 0.05);
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn a_mesh_takes_its_perpendiculars_and_lcg_from_the_ap() {
    use heelwave::hull::{box_barge_file, stl, MeshDensity};
    // The built-in box barge as an STL whose x runs from 10 to 110 m.
    let mut mesh = box_barge_file(100.0, 20.0, 10.0, 4.0, 5.0)
        .to_hull(MeshDensity::Coarse)
        .unwrap()
        .mesh;
    for v in &mut mesh.vertices {
        v.x += 10.0;
    }
    let text = stl::write_stl_ascii(&mesh, "shifted box");
    let with = |extra: &str| {
        let mut v =
            serde_json::json!({"hull": text, "loading": {"displacement_t": 8200, "kg_m": 5}});
        let e: serde_json::Value = serde_json::from_str(extra).unwrap();
        for (k, x) in e.as_object().unwrap() {
            if k == "loading" {
                for (kk, xx) in x.as_object().unwrap() {
                    v["loading"][kk] = xx.clone();
                }
            } else {
                v[k] = x.clone();
            }
        }
        api::hydrostatics(&Scenario::from_json(&v.to_string()).unwrap(), None).unwrap()
    };
    // From the AP given: LCG 50 m from the AP at x = 10 m floats level.
    let ap = with(r#"{"hull_ap_x_m":10,"loading":{"lcg_m":50}}"#);
    assert!(ap.table.trim_deg.abs() < 1e-3, "trim {}", ap.table.trim_deg);
    assert!(ap.notes.iter().any(|n| n.contains("as given")));
    // The deprecated reading: without hull_ap_x_m, lcg_m is still the mesh's x.
    let old = with(r#"{"loading":{"lcg_m":60}}"#);
    assert!(
        old.table.trim_deg.abs() < 1e-3,
        "trim {}",
        old.table.trim_deg
    );
    assert!(old
        .notes
        .iter()
        .any(|n| n.starts_with("deprecated: loading.lcg_m")));
    // Lpp given: CB is V/(Lpp B T) on it.
    let short = with(r#"{"hull_ap_x_m":15,"hull_lpp_m":90,"loading":{"lcg_m":45}}"#);
    assert!(
        (short.table.cb - ap.table.cb * 100.0 / 90.0).abs() < 1e-3,
        "{} vs {}",
        short.table.cb,
        ap.table.cb
    );
    // Outside the mesh: refused naming the field.
    let bad = serde_json::json!({"hull": text, "hull_ap_x_m": 200});
    let e = api::hydrostatics(&Scenario::from_json(&bad.to_string()).unwrap(), None).unwrap_err();
    assert_eq!(field_of(e), "hull_ap_x_m");
}
