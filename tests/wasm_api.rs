//! The WebAssembly API of interface.md, called as the page calls it (plain JS objects in and
//! out), checked against the same values as the native tests. Runs only in
//! `scripts/test-wasm.sh node`.
#![cfg(target_arch = "wasm32")]

use heelwave::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

fn obj(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap()
}

fn num(v: &JsValue, key: &str) -> f64 {
    js_sys::Reflect::get(v, &JsValue::from_str(key))
        .unwrap()
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

fn error_message(e: JsValue) -> String {
    let e: js_sys::Error = e.into();
    String::from(e.message())
}

#[wasm_bindgen_test]
fn hydrostatics_of_the_default_scenario() {
    let v = wasm::hydrostatics(JsValue::UNDEFINED).unwrap();
    assert!((num(&v, "volume_m3") - 8635.0 / 1.025).abs() < 1e-6 * 8424.0);
    assert!((num(&v, "kmt_m") - 9.493).abs() < 0.01 * 9.493);
    let gm = num(&v, "gmt_m");
    assert!((1.93..=1.95).contains(&gm), "GMt {gm}");
}

#[wasm_bindgen_test]
fn box_barge_through_the_wasm_door_is_exact() {
    let v = wasm::hydrostatics(obj(r#"{"hull":"box_barge"}"#)).unwrap();
    assert!((num(&v, "bmt_m") - 400.0 / 48.0).abs() < 1e-9);
    assert!((num(&v, "kb_m") - 2.0).abs() < 1e-9);
}

#[wasm_bindgen_test]
fn heeling_and_gz() {
    let h = wasm::heeling(JsValue::NULL).unwrap();
    assert!((num(&h, "lever_m") - 0.50).abs() < 0.025);
    assert!((num(&h, "static_angle_deg") - 15.0).abs() <= 1.0);
    let g = wasm::gz(
        JsValue::UNDEFINED,
        obj(r#"{"heel_max_deg":60,"heel_step_deg":10}"#),
    )
    .unwrap();
    let gz = js_sys::Reflect::get(&g, &JsValue::from_str("gz_m")).unwrap();
    let gz: Vec<f64> = serde_wasm_bindgen::from_value(gz).unwrap();
    assert_eq!(gz.len(), 7);
    assert!(gz[3] > 0.9 && gz[3] < 1.1, "GZ(30°) {}", gz[3]);
}

#[wasm_bindgen_test]
fn errors_are_thrown_with_the_cli_message() {
    let e = wasm::hydrostatics(obj(r#"{"loading":{"kg_m":40}}"#)).unwrap_err();
    let m = error_message(e);
    assert!(
        m.contains("loading.kg_m") && m.contains("above the deck"),
        "{m}"
    );
    let e = wasm::hydrostatics(obj(r#"{"wave":{"omega_rad_s":"fast"}}"#)).unwrap_err();
    assert!(error_message(e).starts_with("scenario:"));
    let e = wasm::gz(JsValue::UNDEFINED, obj(r#"{"heel_step":3}"#)).unwrap_err();
    assert!(error_message(e).contains("unknown field"));
}

#[wasm_bindgen_test]
fn the_schema_lists_every_field_with_its_default_and_range() {
    let v = wasm::schema().unwrap();
    let fields = js_sys::Reflect::get(&v, &JsValue::from_str("fields")).unwrap();
    let fields: Vec<serde_json::Value> = serde_wasm_bindgen::from_value(fields).unwrap();
    let get = |p: &str| {
        fields
            .iter()
            .find(|f| f["path"] == p)
            .unwrap_or_else(|| panic!("{p} not in the schema"))
            .clone()
    };
    let phase = get("heeling.phase_at_g_deg");
    assert_eq!(phase["unit"], "deg");
    assert!(phase["default"].is_null() && phase["optional"] == true);
    let crest = get("heeling.crest_position");
    assert_eq!(crest["default"], 0.494);
    assert_eq!(crest["max"]["value"], 1.0);
    assert_eq!(get("wave.steepness")["default"], 0.02);
    assert_eq!(
        get("heeling.shape")["choices"],
        serde_json::json!(["step", "pulse", "gust"])
    );
    let fsm = get("loading.free_surface_moment_t_m");
    assert_eq!(fsm["unit"], "t·m");
    assert_eq!(fsm["default"], 0.0);
    assert_eq!(get("criteria.sharp_bilge")["kind"], "boolean");
    assert_eq!(get("criteria.second_generation")["default"], true);
    assert!(get("hull")["choices"]
        .as_array()
        .unwrap()
        .contains(&serde_json::json!("dimensions")));
    let d = wasm::option_defaults().unwrap();
    let sweep = js_sys::Reflect::get(&d, &JsValue::from_str("sweep")).unwrap();
    assert!((num(&sweep, "step") - 0.05).abs() < 1e-15);
}

#[wasm_bindgen_test]
fn conversions_and_crest_positions_as_the_core_computes_them() {
    let w = 0.6283;
    let l = wasm::wavelength_of_omega(w, None).unwrap();
    assert!((l - 2.0 * std::f64::consts::PI * 9.81 / (w * w)).abs() < 1e-12 * l);
    assert!((wasm::omega_of_wavelength(l, None).unwrap() - w).abs() < 1e-12);
    let t = wasm::period_of_omega(w).unwrap();
    assert!((wasm::omega_of_period(t).unwrap() - w).abs() < 1e-12);
    let head = wasm::encounter_frequency(w, 7.8, 180.0, None).unwrap();
    assert!((head - (w + w * w / 9.81 * 7.8)).abs() < 1e-12);
    assert!(wasm::period_of_omega(0.0).is_err());
    let p = wasm::crest_positions(obj(r#"{"from":0,"to":1,"step":0.25}"#)).unwrap();
    assert_eq!(p, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    let e = wasm::crest_positions(obj(r#"{"to":2}"#)).unwrap_err();
    assert!(error_message(e).contains("crest.to"));
}

#[wasm_bindgen_test]
fn criteria_gives_the_rows_of_the_command_line() {
    let v = wasm::criteria(JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap();
    let v: serde_json::Value = serde_wasm_bindgen::from_value(v).unwrap();
    let native = heelwave::api::criteria(&Default::default(), false, None).unwrap();
    assert_eq!(
        v["rows"].as_array().unwrap().len(),
        native.report.rows.len()
    );
    assert_eq!(v["all_pass"], serde_json::json!(native.report.all_pass));
    assert_eq!(v["rows"][0]["clause"], "2.2.1");
    let e = wasm::criteria(JsValue::UNDEFINED, obj(r#"{"strict":true}"#)).unwrap_err();
    assert!(error_message(e).contains("unknown field"));
    let e = wasm::criteria(
        obj(r#"{"criteria":{"downflooding_angle_deg":95}}"#),
        JsValue::UNDEFINED,
    )
    .unwrap_err();
    assert!(error_message(e).contains("criteria.downflooding_angle_deg"));
}

/// Issue 18: the page asks the work estimate before a heavy linked case, and the commands
/// refuse what is above the limit with the CLI's message.
#[wasm_bindgen_test]
fn the_work_estimate_and_its_refusal() {
    let e = wasm::estimate_cost("simulate", JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap();
    assert!(num(&e, "seconds") > 0.0 && num(&e, "seconds") < 5.0);
    assert_eq!(num(&e, "limit_s"), 60.0);
    assert_eq!(num(&e, "panels"), 2274.0);
    let within = js_sys::Reflect::get(&e, &JsValue::from_str("within_limit")).unwrap();
    assert_eq!(within.as_bool(), Some(true));
    let heavy = obj(r#"{"loading":{"kxx_m":0.001}}"#);
    let e = wasm::estimate_cost("simulate", heavy.clone(), JsValue::UNDEFINED).unwrap();
    let within = js_sys::Reflect::get(&e, &JsValue::from_str("within_limit")).unwrap();
    assert_eq!(within.as_bool(), Some(false));
    let m = error_message(wasm::simulate(heavy).unwrap_err());
    assert!(m.starts_with("too much work: simulate"), "{m}");
    let m = error_message(
        wasm::estimate_cost("launch", JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap_err(),
    );
    assert!(m.contains("command"), "{m}");
    let s = wasm::estimate_cost(
        "sweep-positions",
        JsValue::UNDEFINED,
        obj(r#"{"positions":[0.1,0.2,0.3],"full":false}"#),
    )
    .unwrap();
    assert_eq!(num(&s, "runs"), 3.0);
}

/// `gmWave` takes the pressure on the hull beside the crest range and says which it used.
#[wasm_bindgen_test]
fn gm_wave_with_the_stretched_pressure() {
    let sc = obj(r#"{"hull":"box_barge","wave":{"omega_rad_s":0.5551,"height_m":2}}"#);
    let v = wasm::gm_wave(
        sc.clone(),
        obj(r#"{"from":0.5,"to":0.5,"step":0.1,"pressure":"stretched"}"#),
    )
    .unwrap();
    let p = js_sys::Reflect::get(&v, &JsValue::from_str("pressure")).unwrap();
    assert_eq!(p.as_string().as_deref(), Some("stretched"));
    let h = wasm::gm_wave(sc, obj(r#"{"from":0.5,"to":0.5,"step":0.1}"#)).unwrap();
    let p = js_sys::Reflect::get(&h, &JsValue::from_str("pressure")).unwrap();
    assert_eq!(p.as_string().as_deref(), Some("hydrostatic"));
}
