//! The command table (`commands::TABLE`) walked door by door: every command is a subcommand of
//! the command line made from its entry (each option's flag, with its unit and default in
//! `--help`), a batch command (the list Python's `commands()` returns), an entry of the
//! WebAssembly door's `commands()` data with its seas and defaults; and every command, with its
//! default options and with each of its flags set otherwise, gives the same bytes through the
//! command line and through the table's dispatcher (the batch's, Python's and the generic wasm
//! `run`'s), its option errors the same words but for the flag's name. Native only (the
//! command line is a binary).
#![cfg(not(target_arch = "wasm32"))]

use heelwave::batch;
use heelwave::commands::{self, Context, OptionKind, TABLE};
use heelwave::scenario::Scenario;
use serde_json::{json, Value};
use std::process::Command;

mod common;
use common::compact;

fn heelwave(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_heelwave"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A scenario written to a file of its own (the command line reads a path).
fn scenario_file(tag: &str, text: &str) -> String {
    let file =
        std::env::temp_dir().join(format!("heelwave-doors-{}-{tag}.json", std::process::id()));
    std::fs::write(&file, text).unwrap();
    file.to_string_lossy().into_owned()
}

/// An option's default as its flag shows it in `--help` (`0:1:0.05` for a range).
fn shown(v: &Value) -> Option<String> {
    match v {
        Value::String(t) => Some(t.clone()),
        Value::Number(n) => Some(match n.as_u64() {
            Some(u) => u.to_string(),
            None => n.as_f64()?.to_string(),
        }),
        _ => None,
    }
}

#[test]
fn every_command_of_the_table_is_a_subcommand_with_its_flags_and_a_batch_and_wasm_command() {
    let data = commands::table_data();
    assert_eq!(data.len(), TABLE.len());
    for (c, d) in TABLE.iter().zip(&data) {
        let (code, help, err) = heelwave(&[c.name, "--help"]);
        assert_eq!(code, 0, "heelwave {} --help: {err}", c.name);
        assert!(help.contains(c.summary), "{}: {help}", c.name);
        let defaults = (c.defaults)();
        for o in c.options.iter().filter(|o| !o.flag.is_empty()) {
            // The flag's line of the help: its unit and its default (a range's, joined).
            let line = help
                .lines()
                .find(|l| l.trim_start().starts_with(o.flag))
                .unwrap_or_else(|| panic!("heelwave {} has no {}: {help}", c.name, o.flag));
            if !o.unit.is_empty() {
                assert!(
                    line.contains(&format!("in {}", o.unit)),
                    "{}: {line}",
                    c.name
                );
            }
            let shared: Vec<_> = c.options.iter().filter(|p| p.flag == o.flag).collect();
            let default: Option<Vec<String>> =
                shared.iter().map(|p| shown(&defaults[p.key])).collect();
            if let Some(d) = default.filter(|_| o.kind != OptionKind::Boolean) {
                let want = format!("[default: {}]", d.join(":"));
                assert!(
                    line.contains(&want),
                    "{} {}: {line} lacks {want}",
                    c.name,
                    o.flag
                );
            }
        }
        assert!(
            batch::COMMANDS.contains(&c.name),
            "{} is not a batch command",
            c.name
        );
        assert_eq!(d.name, c.name);
        assert!(d.seas.is_some(), "{} has no seas", c.name);
        assert!(d.defaults.is_object(), "{}'s defaults", c.name);
    }
    assert_eq!(batch::COMMANDS.len(), TABLE.len());
    let e = batch::run_command("simulat", &Scenario::default(), &json!({}), None, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains(&commands::NAMES.join(", ")), "{e}");
}

const STILL: &str = r#"{"mesh":"coarse"}"#;
const WAVE: &str =
    r#"{"mesh":"coarse","wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0}}"#;
/// A short run in a regular wave without radiation memory (the time-domain commands).
const RUN: &str = r#"{"mesh":"coarse","hydrodynamics":"none","wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0},"duration_s":15}"#;
/// A small sea (20 components) with the moment, and without it from an initial heel.
const SEA: &str = r#"{"mesh":"coarse","sea_state":{"hs_m":4,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0.3}}"#;
const SEA0: &str = r#"{"mesh":"coarse","sea_state":{"hs_m":4,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0},"initial_heel_deg":3}"#;

/// Each command of the table with its default options (`{}`, no flag), and with each of its
/// flags set otherwise: the flags and the options object that say the same.
fn door_cases() -> Vec<(&'static str, &'static str, Vec<&'static str>, Value)> {
    vec![
        ("hydrostatics", STILL, vec![], json!({})),
        ("gz", STILL, vec![], json!({})),
        (
            "gz",
            STILL,
            vec!["--heel-max", "60", "--heel-step", "10"],
            json!({"heel_max_deg": 60.0, "heel_step_deg": 10.0}),
        ),
        ("heeling", STILL, vec![], json!({})),
        ("simulate", RUN, vec![], json!({})),
        ("simulate", RUN, vec!["--loads"], json!({"loads": true})),
        ("sweep", RUN, vec![], json!({})),
        (
            "sweep",
            RUN,
            vec!["--crest", "0.2:0.6:0.2", "--first-swing"],
            json!({"from": 0.2, "to": 0.6, "step": 0.2, "full": false}),
        ),
        ("gm-wave", WAVE, vec![], json!({})),
        (
            "gm-wave",
            WAVE,
            vec!["--crest", "0:1:0.5", "--pressure", "stretched"],
            json!({"from": 0.0, "to": 1.0, "step": 0.5, "pressure": "stretched"}),
        ),
        ("gz-wave", WAVE, vec![], json!({})),
        (
            "gz-wave",
            WAVE,
            vec![
                "--heel-max",
                "30",
                "--heel-step",
                "10",
                "--pressure",
                "stretched",
            ],
            json!({"heel_max_deg": 30.0, "heel_step_deg": 10.0, "pressure": "stretched"}),
        ),
        ("coefficients", STILL, vec![], json!({})),
        (
            "coefficients",
            STILL,
            vec!["--omega", "0.4:0.8:0.2"],
            json!({"from": 0.4, "to": 0.8, "step": 0.2}),
        ),
        ("rao", WAVE, vec![], json!({})),
        (
            "rao",
            WAVE,
            vec!["--omega", "0.5:0.7:0.2", "--time-domain"],
            json!({"from": 0.5, "to": 0.7, "step": 0.2, "time_domain": true}),
        ),
        ("spectrum", RUN, vec![], json!({})),
        ("mathieu", WAVE, vec![], json!({})),
        (
            "mathieu",
            WAVE,
            vec!["--pressure", "stretched"],
            json!({"pressure": "stretched"}),
        ),
        ("probability", SEA, vec![], json!({})),
        (
            "probability",
            SEA,
            vec![
                "--onsets",
                "4",
                "--seeds",
                "1",
                "--record",
                "60",
                "--threshold",
                "20",
                "--threshold",
                "25",
                "--downflooding",
                "35",
                "--confidence",
                "0.9",
            ],
            json!({"onsets": 4, "seeds": 1, "record_s": 60.0, "thresholds_deg": [20.0, 25.0],
                   "downflooding_deg": 35.0, "confidence": 0.9}),
        ),
        ("roll-stats", SEA0, vec![], json!({})),
        (
            "roll-stats",
            SEA0,
            vec!["--seeds", "1", "--record", "120"],
            json!({"seeds": 1, "record_s": 120.0}),
        ),
        ("criteria", STILL, vec![], json!({})),
        (
            "criteria",
            STILL,
            vec!["--time-domain"],
            json!({"time_domain": true}),
        ),
    ]
}

/// The issue's door test: every command of the table, with its defaults and with each flag
/// set, prints through the command line the bytes the table's dispatcher gives.
#[test]
fn every_command_gives_the_same_bytes_through_the_command_line_and_the_table() {
    let cases = door_cases();
    for c in TABLE {
        assert!(
            cases.iter().any(|k| k.0 == c.name && k.2.is_empty()),
            "{}: no default case",
            c.name
        );
        for o in c.options.iter().filter(|o| !o.flag.is_empty()) {
            assert!(
                cases.iter().any(|k| k.0 == c.name && k.2.contains(&o.flag)),
                "{}: {} is not set in any case",
                c.name,
                o.flag
            );
        }
    }
    for (i, (name, scenario, flags, options)) in cases.iter().enumerate() {
        let file = scenario_file(&format!("{name}-{i}"), scenario);
        let mut args = vec![*name, file.as_str()];
        args.extend(flags);
        let (code, out, err) = heelwave(&args);
        let _ = std::fs::remove_file(&file);
        assert_eq!(code, 0, "heelwave {args:?}: {err}");
        let s = Scenario::from_json(scenario).unwrap();
        let table = commands::run(name, &s, options, &Context::default()).unwrap();
        assert_eq!(
            serde_json::to_string(&table).unwrap(),
            compact(&out),
            "{args:?}: the table's bytes are not the command line's"
        );
    }
}

/// A bad option gives the same words through both doors, the command line naming its flag
/// where the table names `options`; `criteria --strict` prints the table's bytes and exits 3.
#[test]
fn option_errors_and_strict_criteria_through_both_doors() {
    for (name, scenario, flags, options) in [
        (
            "gz",
            STILL,
            vec!["--heel-step", "0"],
            json!({"heel_step_deg": 0.0}),
        ),
        (
            "sweep",
            STILL,
            vec!["--crest", "0:2:0.1"],
            json!({"from": 0.0, "to": 2.0, "step": 0.1}),
        ),
        (
            "probability",
            SEA,
            vec!["--onsets", "0"],
            json!({"onsets": 0}),
        ),
        (
            "gm-wave",
            WAVE,
            vec!["--pressure", "smith"],
            json!({"pressure": "smith"}),
        ),
        (
            "rao",
            STILL,
            vec!["--omega", "0:1:0.1"],
            json!({"from": 0.0, "to": 1.0, "step": 0.1}),
        ),
    ] {
        let file = scenario_file(&format!("bad-{name}"), scenario);
        let mut args = vec![name, file.as_str()];
        args.extend(&flags);
        let (code, out, err) = heelwave(&args);
        assert_eq!(code, 1, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        let s = Scenario::from_json(scenario).unwrap();
        let table = commands::run(name, &s, &options, &Context::default())
            .unwrap_err()
            .to_string();
        let said = format!("option `{} (", flags[0]);
        assert!(err.contains(&said), "{args:?}: {err}");
        assert_eq!(
            err.trim_end().strip_prefix("heelwave: error: ").unwrap(),
            table.replace("option `options (", &said),
            "{args:?}"
        );
    }
    let weak = r#"{"loading":{"kg_m":9.4}}"#;
    let file = scenario_file("weak", weak);
    let (code, out, err) = heelwave(&["criteria", &file, "--strict"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("failed: 2.2"), "{err}");
    let s = Scenario::from_json(weak).unwrap();
    let table = commands::run("criteria", &s, &json!({}), &Context::default()).unwrap();
    assert_eq!(table["all_pass"], json!(false));
    assert_eq!(serde_json::to_string(&table).unwrap(), compact(&out));
}
