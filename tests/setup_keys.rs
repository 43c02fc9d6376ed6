//! A campaign's shared set-up is keyed on the resolved inputs the core computes from, never
//! on the scenario's text: a batch grid over any scenario field gives, for each case, the
//! bytes the case gives run alone, with the shared set-up on and off and on 1 and 2 threads.
//! First the grid that mixed three ships up (a hull from dimensions with B = 20, 22, 24 m:
//! GM 1.246, 2.011, 2.849 m alone, 2.011 m for all three in a batch keyed on `hull`, `mesh`,
//! `loading` and `water`), then random grids over every field `schema::FIELDS` lists.
//! Native only (the batch runs on a thread pool).
#![cfg(not(target_arch = "wasm32"))]

use heelwave::batch::{self, BatchOptions};
use heelwave::scenario::Scenario;
use heelwave::schema::{self, Kind};
use proptest::prelude::*;
use serde_json::{json, Value};

/// The 120 m ship of the issue, B to be set: 120 × B × 7 m, depth 12 m, CB 0.7, CM 0.97,
/// KG 6 m.
fn ship_from_dimensions() -> Value {
    json!({
        "hull": "dimensions",
        "hull_spec": {"lpp_m": 120, "beam_m": 22, "draft_m": 7, "depth_m": 12,
                      "block_coefficient": 0.7, "midship_coefficient": 0.97},
        "loading": {"kg_m": 6}
    })
}

/// The batch's output lines for `input` (one line per case).
fn batch_lines(input: &str, threads: usize, share_setup: bool) -> Vec<String> {
    let options = BatchOptions {
        threads,
        share_setup,
        window: 0,
    };
    let mut out = Vec::new();
    batch::run(
        // The batch reads its lines on a thread of its own: owned lines.
        input
            .lines()
            .map(|l| Ok(l.to_string()))
            .collect::<Vec<_>>()
            .into_iter(),
        &options,
        None,
        &mut |line| {
            out.push(line.to_string());
            Ok(())
        },
    )
    .unwrap();
    out
}

/// A case run alone, as the batch writes its `result` or `error`: the command's JSON text,
/// or its message.
fn alone(command: &str, scenario: &Value, options: &Value) -> Result<String, String> {
    Scenario::from_json(&scenario.to_string())
        .and_then(|s| batch::run_command(command, &s, options, None, None))
        .map(|v| serde_json::to_string(&v).unwrap())
        .map_err(|e| e.to_string())
}

/// Run one grid line four ways (shared set-up on and off, 1 and 2 threads) and check that
/// the four outputs are the same bytes and each case's result or error is the bytes of the
/// case run alone. Gives the cases' results, `None` for an error.
fn check_grid(
    command: &str,
    scenario: &Value,
    grid: &[(String, Vec<Value>)],
) -> Vec<Option<Value>> {
    let axes: Vec<Value> = grid
        .iter()
        .map(|(f, v)| json!({"field": format!("scenario.{f}"), "values": v}))
        .collect();
    let line = json!({"id": "g", "command": command, "scenario": scenario, "grid": axes});
    let input = line.to_string();
    let reference = batch_lines(&input, 1, false);
    for (threads, share) in [(1, true), (2, true), (2, false)] {
        assert_eq!(
            batch_lines(&input, threads, share),
            reference,
            "{threads} thread(s), shared set-up {share}: {input}"
        );
    }
    let mut results = Vec::new();
    for text in &reference {
        let out: Value = serde_json::from_str(text).unwrap();
        let mut case = scenario.clone();
        for (field, value) in out["set"].as_object().unwrap() {
            let path = field.strip_prefix("scenario.").unwrap();
            set_path(&mut case, path, value.clone());
        }
        // The result's own bytes, cut from the line (it is the line's last field): parsing
        // and writing it again could move a 17-digit number by one unit in the last place.
        let batched = match (text.split_once(r#""ok":true,"result":"#), &out["error"]) {
            (Some((_, r)), _) => Ok(r.strip_suffix('}').unwrap().to_string()),
            (None, Value::String(e)) => Err(e.clone()),
            _ => panic!("neither a result nor an error: {text}"),
        };
        let single = alone(command, &case, &json!({}));
        assert_eq!(batched, single, "case {} of {input}", out["id"]);
        results.push(out.get("result").cloned());
    }
    results
}

/// Set a dotted path in a JSON object, making the objects on the way (as the batch does).
fn set_path(root: &mut Value, path: &str, v: Value) {
    let mut at = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        if at.is_null() {
            *at = json!({});
        }
        let m = at.as_object_mut().unwrap();
        if i + 1 == parts.len() {
            m.insert(part.to_string(), v);
            return;
        }
        at = m.entry(part.to_string()).or_insert(Value::Null);
    }
}

#[test]
fn a_grid_over_the_beam_of_a_hull_from_dimensions_gives_each_ship_its_own_gm() {
    let beams = vec![json!(20), json!(22), json!(24)];
    let results = check_grid(
        "heeling",
        &ship_from_dimensions(),
        &[("hull_spec.beam_m".to_string(), beams)],
    );
    let gm: Vec<f64> = results
        .iter()
        .map(|r| r.as_ref().unwrap()["gm_m"].as_f64().unwrap())
        .collect();
    // The GMs of the three ships run alone (1.2459, 2.0113, 2.8497 m; the issue quotes them
    // cut to 1.246 / 2.011 / 2.849 m), held to 1 mm: the key bug gave 2.011 m for all three.
    for (got, want) in gm.iter().zip([1.246, 2.011, 2.849]) {
        assert!(
            (got - want).abs() < 1e-3,
            "GM {gm:?}, want 1.246 / 2.011 / 2.849 m"
        );
    }
}

/// Values to draw for a scenario field: a range inside its schema range around what a
/// 120 m ship can take (so that most cases run rather than all being refused), or a list of
/// valid choices. Every field of `schema::FIELDS` must have an entry (checked), so a new field
/// joins the property test when it joins the schema.
#[derive(Clone, Debug)]
enum Draw {
    Range(f64, f64),
    Integer(u64, u64),
    Pick(Vec<Value>),
}

fn draws(path: &str) -> Option<Draw> {
    use Draw::*;
    let pick = |v: &[Value]| Pick(v.to_vec());
    Some(match path {
        "hull" => pick(&[json!("dimensions"), json!("box_barge"), json!("wigley")]),
        "mesh" => pick(&[json!("coarse"), json!("medium")]),
        "mesh_stations" => Integer(5, 40),
        "loading.displacement_t" => Range(8_000.0, 11_000.0),
        "loading.draft_m" => Range(5.0, 8.0),
        "loading.kg_m" => Range(4.0, 8.0),
        "loading.lcg_m" => Range(55.0, 65.0),
        "loading.kxx_m" => Range(6.0, 10.0),
        "loading.kyy_m" => Range(25.0, 35.0),
        "loading.free_surface_moment_t_m" => Range(0.0, 2_000.0),
        "water.density_kg_m3" => Range(1_000.0, 1_030.0),
        "water.gravity_m_s2" => Range(9.7, 9.9),
        "damping.alpha_per_s" => Range(0.0, 0.1),
        "damping.beta_per_rad" => Range(0.0, 0.5),
        "wave" => pick(&[
            Value::Null,
            json!({"omega_rad_s": 0.6, "steepness": 0.02, "heading_deg": 0}),
            json!({"omega_rad_s": 0.8, "height_m": 2, "heading_deg": 180}),
        ]),
        "wave.omega_rad_s" => Range(0.4, 1.2),
        "wave.height_m" => Range(0.5, 4.0),
        "wave.steepness" => Range(0.005, 0.04),
        "wave.heading_deg" => Range(-180.0, 180.0),
        "sea_state" => pick(&[
            Value::Null,
            json!({"hs_m": 3, "tp_s": 10, "component_count": 10, "seed": 4}),
        ]),
        "sea_state.spectrum" => pick(&[json!("jonswap"), json!("ittc")]),
        "sea_state.hs_m" => Range(1.0, 5.0),
        "sea_state.tp_s" => Range(7.0, 14.0),
        "sea_state.tz_s" => Range(6.0, 11.0),
        "sea_state.gamma" => Range(1.0, 5.0),
        "sea_state.sigma_a" => Range(0.05, 0.1),
        "sea_state.sigma_b" => Range(0.07, 0.12),
        "sea_state.components"
        | "sea_state.components[].amplitude_m"
        | "sea_state.components[].omega_rad_s"
        | "sea_state.components[].phase_deg" => pick(&[
            json!([{"amplitude_m": 1, "omega_rad_s": 0.6, "phase_deg": 0}]),
            json!([{"amplitude_m": 0.5, "omega_rad_s": 0.7, "phase_deg": 30},
                   {"amplitude_m": 0.8, "omega_rad_s": 0.5, "phase_deg": -40}]),
        ]),
        "sea_state.component_count" => Integer(1, 12),
        "sea_state.omega_min_rad_s" => Range(0.2, 0.4),
        "sea_state.omega_max_rad_s" => Range(1.5, 2.5),
        "sea_state.seed" => Integer(0, 1 << 40),
        "sea_state.heading_deg" => Range(-180.0, 180.0),
        "speed_m_s" => Range(0.0, 8.0),
        "heeling.lever_m" => Range(0.0, 0.6),
        "heeling.target_dynamic_angle_deg" => Range(5.0, 40.0),
        "heeling.shape" => pick(&[json!("step"), json!("pulse"), json!("gust")]),
        "heeling.crest_position" => Range(0.0, 1.0),
        "heeling.pulse_roll_periods" => Range(0.2, 2.0),
        "heeling.phase_at_g_deg" => Range(-180.0, 180.0),
        "heeling.cause" => pick(&[
            Value::Null,
            json!({"kind": "weight_shift", "weight_t": 50, "transverse_m": 5}),
            json!({"kind": "moment", "moment_kn_m": 5000}),
        ]),
        "heeling.cause.kind" => pick(&[json!("moment"), json!("weight_shift")]),
        "heeling.cause.moment_kn_m" => Range(0.0, 20_000.0),
        "heeling.cause.weight_t" => Range(0.0, 200.0),
        "heeling.cause.transverse_m" => Range(-10.0, 10.0),
        "heeling.cause.load_kg_m" => Range(5.0, 20.0),
        "heeling.cause.load_y_m" => Range(-10.0, 10.0),
        "heeling.cause.boom_head_height_m" => Range(15.0, 30.0),
        "heeling.cause.outreach_m" => Range(-15.0, 15.0),
        "hydrodynamics" => pick(&[json!("strip"), json!("none")]),
        "radiation" => pick(&[json!("constant"), json!("memory")]),
        "duration_s" => Range(1.0, 4.0),
        "initial_heel_deg" => Range(-5.0, 5.0),
        "solver.rtol" => Range(1e-6, 1e-4),
        "solver.atol" => Range(1e-8, 1e-6),
        "hull_spec" => pick(&[
            ship_from_dimensions()["hull_spec"].clone(),
            json!({"lpp_m": 100, "beam_m": 18, "draft_m": 6, "depth_m": 10,
                   "displacement_t": 7000}),
        ]),
        "hull_spec.lpp_m" => Range(100.0, 140.0),
        "hull_spec.beam_m" => Range(18.0, 26.0),
        "hull_spec.draft_m" => Range(6.0, 8.0),
        "hull_spec.depth_m" => Range(11.0, 14.0),
        "hull_spec.block_coefficient" => Range(0.6, 0.8),
        "hull_spec.displacement_t" => Range(8_000.0, 14_000.0),
        "hull_spec.midship_coefficient" => Range(0.9, 0.99),
        "hull_spec.parallel_middle_body" => Range(0.0, 0.3),
        "hull_spec.form" => pick(&[json!("parametric"), json!("cargo"), json!("box_barge")]),
        "hull_spec.density_kg_m3" => Range(1_000.0, 1_030.0),
        "hull_lpp_m" => Range(100.0, 120.0),
        "hull_ap_x_m" => Range(0.0, 5.0),
        "bilge_keels" => pick(&[Value::Null, json!({"length_m": 30, "breadth_m": 0.4})]),
        "bilge_keels.length_m" => Range(10.0, 40.0),
        "bilge_keels.breadth_m" => Range(0.2, 0.6),
        "bilge_keels.distance_from_roll_axis_m" => Range(5.0, 12.0),
        "criteria.downflooding_angle_deg" => Range(30.0, 60.0),
        "criteria.windage_area_m2" => Range(500.0, 2_000.0),
        "criteria.windage_height_m" => Range(8.0, 15.0),
        "criteria.underwater_lateral_centre_depth_m" => Range(2.0, 4.0),
        "criteria.bilge_keel_area_m2" => Range(0.0, 40.0),
        "criteria.sharp_bilge" | "criteria.passenger_ship" | "criteria.second_generation" => {
            pick(&[json!(false), json!(true)])
        }
        "criteria.service_speed_m_s" => Range(5.0, 10.0),
        "criteria.full_load_draught_m" => Range(6.0, 8.0),
        "criteria.crowding_persons" => Integer(0, 500),
        "criteria.crowding_mass_per_person_kg" => Range(70.0, 80.0),
        "criteria.crowding_shift_m" => Range(0.0, 8.0),
        _ => return None,
    })
}

/// The grid field that sets `path` (an entry's field sets the whole list).
fn grid_field(path: &str) -> &str {
    path.split_once("[]").map_or(path, |(list, _)| list)
}

/// One value of `draw`, from a uniform number in [0, 1).
fn value_of(draw: &Draw, u: f64) -> Value {
    match draw {
        Draw::Range(lo, hi) => json!(lo + (hi - lo) * u),
        Draw::Integer(lo, hi) => json!(lo + ((hi - lo + 1) as f64 * u) as u64),
        Draw::Pick(v) => v[((v.len() as f64 * u) as usize).min(v.len() - 1)].clone(),
    }
}

#[test]
fn every_schema_field_has_values_to_draw_inside_its_range() {
    for f in schema::FIELDS {
        let draw = draws(f.path).unwrap_or_else(|| panic!("no values to draw for {}", f.path));
        if f.kind == Kind::Number {
            for u in [0.0, 0.5, 0.999_999] {
                if let Some(v) = value_of(&draw, u).as_f64() {
                    f.check(v).unwrap_or_else(|e| panic!("{}: {e}", f.path));
                }
            }
        }
    }
}

/// The base scenarios a grid varies: the 120 m ship from dimensions, the built-in Wigley hull
/// and box barge, all coarse, each in a regular following wave with a small lever for 2 s.
fn bases() -> Vec<Value> {
    let mut with_dimensions = ship_from_dimensions();
    with_dimensions["mesh"] = json!("coarse");
    let mut wigley = json!({"hull": "wigley", "mesh": "coarse"});
    let mut barge = json!({"hull": "box_barge", "mesh": "coarse"});
    for b in [&mut with_dimensions, &mut wigley, &mut barge] {
        let m = b.as_object_mut().unwrap();
        m.insert(
            "wave".into(),
            json!({"omega_rad_s": 0.6, "steepness": 0.02, "heading_deg": 0}),
        );
        m.insert("heeling".into(), json!({"lever_m": 0.2}));
        m.insert("duration_s".into(), json!(2));
    }
    vec![with_dimensions, wigley, barge]
}

proptest! {
    // Each case is a grid of 4 cases run 5 ways (alone and 4 batches): 12 cases take
    // seconds to tens of seconds with the ci profile.
    #![proptest_config(ProptestConfig { cases: 12, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_random_grid_over_any_schema_fields_gives_each_case_its_bytes_alone(
        base in 0usize..3,
        simulate in any::<bool>(),
        fields in proptest::collection::vec(0..schema::FIELDS.len(), 2),
        us in proptest::collection::vec(0.0f64..1.0, 4),
    ) {
        let grid: Vec<(String, Vec<Value>)> = fields
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                let path = schema::FIELDS[k].path;
                let draw = draws(path).unwrap();
                let values = vec![value_of(&draw, us[2 * i]), value_of(&draw, us[2 * i + 1])];
                (grid_field(path).to_string(), values)
            })
            .collect();
        // Two draws of one field, or of a field and one inside it (`wave` and
        // `wave.omega_rad_s`, which the batch refuses as overlapping axes, a line error with
        // no cases: the unit tests of src/batch.rs check that refusal): one axis is enough.
        let inside = |a: &str, b: &str| a == b || b.starts_with(&format!("{a}."));
        let overlap = inside(&grid[0].0, &grid[1].0) || inside(&grid[1].0, &grid[0].0);
        let grid = if overlap { grid[..1].to_vec() } else { grid };
        let command = if simulate { "simulate" } else { "heeling" };
        check_grid(command, &bases()[base], &grid);
    }
}
