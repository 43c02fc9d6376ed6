//! The `heelwave` command line: JSON on stdout with the names of interface.md, and for bad
//! input a one-line error on stderr, a non-zero exit and never a panic. Native only.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Stdio};

fn run(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_heelwave"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn tmp(name: &str, bytes: &[u8]) -> String {
    let dir = std::env::temp_dir().join(format!("heelwave-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn commands_print_the_interface_fields() {
    let (code, out, err) = run(&["hydrostatics"], "");
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "draft_m",
        "trim_deg",
        "heel_deg",
        "volume_m3",
        "lcb_m",
        "kb_m",
        "bmt_m",
        "kmt_m",
        "gmt_m",
        "waterplane_area_m2",
        "lcf_m",
        "wetted_area_m2",
        "cb",
        "cp",
        "cm",
    ] {
        assert!(v[k].is_number(), "hydrostatics lacks {k}");
    }
    let (code, out, _) = run(&["gz", "-", "--heel-max", "60", "--heel-step", "5"], "{}");
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["heel_deg"].as_array().unwrap().len(), 13);
    for k in ["gz_m", "dynamic_lever_m_rad", "sinkage_m", "trim_deg"] {
        assert_eq!(v[k].as_array().unwrap().len(), 13, "{k}");
    }
    assert!(v["vanishing_angle_deg"].is_number() && v["deck_edge_immersion_deg"].is_number());
    let (code, out, _) = run(&["heeling"], "");
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "lever_m",
        "moment_kn_m",
        "static_angle_deg",
        "dynamic_angle_deg",
    ] {
        assert!(v[k].is_number(), "heeling lacks {k}");
    }
    let (code, out, _) = run(&["gz", "--csv", "--heel-step", "10"], "");
    assert_eq!(code, 0);
    assert!(
        out.lines()
            .any(|l| l.starts_with("dynamic_lever_m_rad,gz_m,heel_deg")),
        "{out}"
    );
}

#[test]
fn bad_input_gives_one_line_and_a_nonzero_exit() {
    let open_stl = {
        // A single triangle: an open surface.
        let mut s = String::from("solid x\n");
        s += "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 10 0 0\nvertex 0 10 0\nendloop\nendfacet\nendsolid x\n";
        tmp("open.stl", s.as_bytes())
    };
    let empty = tmp("empty.stl", b"");
    let truncated = {
        let mut b = vec![0u8; 80];
        b.extend_from_slice(&12u32.to_le_bytes());
        b.extend(vec![0u8; 50 * 11]);
        tmp("truncated.stl", &b)
    };
    let scen = |hull: &str| {
        format!(
            r#"{{"hull":{},"loading":{{"displacement_t":100,"kg_m":1}}}}"#,
            serde_json::to_string(hull).unwrap()
        )
    };
    let cases: Vec<(Vec<&str>, String, &str)> = vec![
        (vec!["hydrostatics", "-"], scen(&empty), "empty STL"),
        (vec!["hydrostatics", "-"], scen(&truncated), "12 triangles"),
        (vec!["hydrostatics", "-"], scen(&open_stl), "open mesh"),
        (
            vec!["hydrostatics", "-"],
            scen("/nonexistent/hull.stl"),
            "cannot read",
        ),
        (
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":-1}}"#.into(),
            "loading.displacement_t",
        ),
        (
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":40000}}"#.into(),
            "more than DTMB 5415 can float",
        ),
        (
            vec!["heeling", "-"],
            r#"{"loading":{"kg_m":17}}"#.into(),
            "above the deck",
        ),
        (vec!["hydrostatics", "-"], "{not json".into(), "scenario"),
        (
            vec!["hydrostatics", "-"],
            r#"{"colour":"red"}"#.into(),
            "unknown field `colour`",
        ),
        (
            vec!["gz", "-", "--heel-step", "0"],
            "{}".into(),
            "heel_step_deg",
        ),
        (
            vec!["hydrostatics", "/nonexistent.json"],
            String::new(),
            "cannot read",
        ),
    ];
    for (args, stdin, needle) in cases {
        let (code, out, err) = run(&args, &stdin);
        assert_ne!(code, 0, "{args:?} {stdin}: exit 0");
        assert!(out.is_empty(), "{args:?}: printed on stdout: {out}");
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?} {stdin}: not one line: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: panic: {err}");
        assert!(
            err.contains(needle),
            "{args:?} {stdin}: `{err}` lacks `{needle}`"
        );
    }
}

#[test]
fn shipped_hulls_are_reproducible_from_the_source_data_in_the_repository() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/hulls/source/dtmb5415");
    let dir = std::env::temp_dir().join(format!("heelwave-hulls-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (code, _, err) = run(
        &["make-hulls", "--data", data, "--out", dir.to_str().unwrap()],
        "",
    );
    assert_eq!(code, 0, "{err}");
    for name in ["dtmb5415", "box_barge", "wigley"] {
        let made = std::fs::read_to_string(dir.join(format!("{name}.hull.json"))).unwrap();
        let shipped = std::fs::read_to_string(
            concat!(env!("CARGO_MANIFEST_DIR"), "/hulls/").to_string() + name + ".hull.json",
        )
        .unwrap();
        assert!(
            made == shipped,
            "hulls/{name}.hull.json differs from what `heelwave make-hulls` makes"
        );
    }
}

#[test]
fn time_domain_and_analysis_commands_print_the_interface_fields() {
    let json = |args: &[&str], stdin: &str| -> serde_json::Value {
        let (code, out, err) = run(args, stdin);
        assert_eq!(code, 0, "{args:?}: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let v = json(&["simulate", "-"], r#"{"duration_s":20}"#);
    for k in [
        "dynamic_angle_deg",
        "max_roll_deg",
        "static_angle_deg",
        "t_moment_s",
    ] {
        assert!(v[k].is_number(), "simulate lacks {k}");
    }
    assert!(v["capsized"].is_boolean());
    for k in ["rhs_evaluations", "accepted_steps", "rejected_steps"] {
        assert!(v["stats"][k].as_u64().unwrap() > 0, "stats.{k}");
    }
    let n = v["series"]["t_s"].as_array().unwrap().len();
    for k in ["surge_m", "heave_m", "roll_deg", "pitch_deg"] {
        assert_eq!(v["series"][k].as_array().unwrap().len(), n, "series.{k}");
    }
    let wave = r#"{"hydrodynamics":"none","wave":{"omega_rad_s":0.6283,"steepness":0.02},"duration_s":15}"#;
    let v = json(&["sweep", "-", "--crest", "0:1:0.5", "--first-swing"], wave);
    for k in [
        "crest_position",
        "dynamic_angle_deg",
        "max_roll_deg",
        "capsized",
    ] {
        assert_eq!(v[k].as_array().unwrap().len(), 3, "sweep.{k}");
    }
    let v = json(&["gm-wave", "-", "--crest", "0:1:0.25"], wave);
    for k in ["crest_position", "gm_m", "sinkage_m", "trim_deg"] {
        assert_eq!(v[k].as_array().unwrap().len(), 5, "gm-wave.{k}");
    }
    assert!(v["gm_min_m"].as_f64().unwrap() < v["gm_max_m"].as_f64().unwrap());
    let v = json(&["coefficients", "-", "--omega", "0.4:0.8:0.2"], "{}");
    for k in [
        "omega_rad_s",
        "omega_e_rad_s",
        "a11",
        "a33",
        "a35",
        "a53",
        "a55",
        "b11",
        "b33",
        "b35",
        "b53",
        "b55",
        "f1_amplitude",
        "f3_phase_deg",
        "f5_amplitude",
    ] {
        assert_eq!(v[k].as_array().unwrap().len(), 3, "coefficients.{k}");
    }
    assert!(v["method"].as_str().unwrap().contains("strip theory"));
    let v = json(&["rao", "-", "--omega", "0.4:0.8:0.2"], "{}");
    for k in ["omega_rad_s", "heave_per_a", "pitch_per_ka"] {
        assert_eq!(v[k].as_array().unwrap().len(), 3, "rao.{k}");
    }
    let (code, _, err) = run(&["decay-fit", "-"], "t,roll\n0,1\n1,2\n");
    assert_ne!(code, 0);
    assert!(err.contains("decay record on standard input: "), "{err}");
    let (code, _, err) = run(&["sweep", "-", "--crest", "0:2:0.1"], "{}");
    assert_ne!(code, 0);
    assert!(err.contains("crest.to"), "{err}");
}

#[test]
fn panel_code_results_drive_the_time_domain() {
    // The Capytaine (3D BEM) results of tests/data/capytaine in place of strip theory: same
    // head-sea case, the dynamic angle within 1° of strip theory's (their B55 and heave
    // diffraction differ, tests/capytaine.rs).
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/capytaine/dtmb5415");
    let case = |h: &str| {
        format!(
            r#"{{"hydrodynamics":{},"wave":{{"omega_rad_s":0.6283,"steepness":0.02}},"duration_s":20}}"#,
            serde_json::to_string(h).unwrap()
        )
    };
    let angle = |h: &str| {
        let (code, out, err) = run(&["simulate", "-"], &case(h));
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        (
            v["dynamic_angle_deg"].as_f64().unwrap(),
            v["hydrodynamics"].as_str().unwrap().to_string(),
        )
    };
    let (bem, method) = angle(path);
    let (strip, _) = angle("strip");
    assert!(method.starts_with("panel-code results"), "{method}");
    assert!(
        (bem - strip).abs() < 1.0,
        "panel code {bem} vs strip {strip}"
    );
}

#[test]
fn option_errors_name_their_option_and_csv_is_written_or_refused() {
    // Each option's error names that option (and the request field it sets), never another.
    for (args, option, not) in [
        (
            vec!["coefficients", "-", "--omega", "1:2"],
            "--omega",
            "--crest",
        ),
        (vec!["rao", "-", "--omega", "0:1:0.1"], "--omega", "--crest"),
        (vec!["sweep", "-", "--crest", "0:1"], "--crest", "--omega"),
        (
            vec!["gm-wave", "-", "--crest", "0.5:0.2:0.1"],
            "--crest",
            "--omega",
        ),
        (
            vec!["gz", "-", "--heel-max", "270"],
            "--heel-max",
            "--heel-step",
        ),
        (
            vec!["gz", "-", "--heel-step", "0"],
            "--heel-step",
            "--heel-max",
        ),
        (
            vec!["gz-wave", "-", "--heel-max", "120"],
            "--heel-max",
            "--heel-step",
        ),
    ] {
        let (code, out, err) = run(&args, "{}");
        assert_ne!(code, 0, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(option), "{args:?}: {err}");
        assert!(!err.contains(not), "{args:?}: {err}");
        assert!(!err.contains("scenario field"), "{args:?}: {err}");
    }
    let (_, _, err) = run(&["coefficients", "-", "--omega", "1:2"], "{}");
    assert!(err.contains("FROM:TO:STEP, e.g. 0.3:1.3:0.1"), "{err}");
    // mathieu's result is a grid: --csv is refused with a reason, not ignored.
    let wave = r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.02}}"#;
    let (code, out, err) = run(&["mathieu", "-", "--csv"], wave);
    assert_ne!(code, 0);
    assert!(out.is_empty());
    assert!(err.contains("--csv") && err.contains("JSON only"), "{err}");
    // mathieu says which pressure its GM in the wave has, and takes gm-wave's --pressure.
    let hydro = r#"{"hydrodynamics":"none","wave":{"omega_rad_s":0.6283,"steepness":0.02}}"#;
    for (args, want) in [
        (&["mathieu", "-"][..], "hydrostatic"),
        (
            &["mathieu", "-", "--pressure", "stretched"][..],
            "stretched",
        ),
    ] {
        let (code, out, err) = run(args, hydro);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["pressure"], want, "{args:?}");
        assert!(
            v["pressure_model"].as_str().unwrap().contains(want),
            "{args:?}"
        );
    }
    let (code, _, err) = run(&["mathieu", "-", "--pressure", "wet"], hydro);
    assert_ne!(code, 0);
    assert!(
        err.contains("--pressure") && err.contains("stretched"),
        "{err}"
    );
    // The commands with columns write CSV.
    let (code, out, err) = run(&["gm-wave", "-", "--csv", "--crest", "0:1:0.5"], wave);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.lines().any(|l| l.starts_with("crest_position,")),
        "{out}"
    );
    assert_eq!(
        out.lines().filter(|l| !l.starts_with('#')).count(),
        4,
        "{out}"
    );
}

#[test]
fn option_defaults_are_the_api_defaults() {
    // `--help` shows the defaults clap takes from the api (one place for each).
    let (_, out, _) = run(&["sweep", "--help"], "");
    assert!(out.contains("[default: 0:1:0.05]"), "{out}");
    let (_, out, _) = run(&["coefficients", "--help"], "");
    assert!(out.contains("[default: 0.3:1.3:0.1]"), "{out}");
    let (_, out, _) = run(&["gz-wave", "--help"], "");
    assert!(
        out.contains("[default: 60]") && out.contains("[default: 5]"),
        "{out}"
    );
    let (_, out, _) = run(&["gz", "--help"], "");
    assert!(
        out.contains("[default: 90]") && out.contains("[default: 2]"),
        "{out}"
    );
}

#[test]
fn criteria_prints_the_verdicts_and_strict_sets_the_status() {
    let (code, out, err) = run(&["criteria", "-"], "{}");
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    for key in [
        "rule", "clause", "quantity", "value", "required", "unit", "margin", "pass",
    ] {
        assert!(
            rows.iter().all(|r| r.get(key).is_some()),
            "a row lacks `{key}`"
        );
    }
    assert!(rows.iter().any(|r| r["clause"] == "2.2.1"));
    assert_eq!(v["all_pass"], serde_json::json!(true));
    // KG 9.4 m leaves GM about 0.1 m: 2.2 fails, and --strict says so with status 3.
    let weak = r#"{"loading":{"kg_m":9.4}}"#;
    let (code, out, _) = run(&["criteria", "-"], weak);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["all_pass"], serde_json::json!(false));
    let (code, out, err) = run(&["criteria", "-", "--strict"], weak);
    assert_eq!(code, 3, "{err}");
    assert!(serde_json::from_str::<serde_json::Value>(&out).is_ok());
    assert!(err.contains("failed: 2.2"), "{err}");
    let (code, _, err) = run(&["criteria", "--csv"], "");
    assert_eq!(code, 1);
    assert!(err.contains("--csv"), "{err}");
}
