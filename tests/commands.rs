//! The command table (`commands::TABLE`) walked door by door: every command is a subcommand of
//! the command line with each of its options' flags, a batch command (the list Python's
//! `commands()` returns), an entry of the WebAssembly door's `commands()` data with its seas
//! and defaults; and for the commands cheap enough to run here, the default case gives the
//! same bytes through the command line and through the table's dispatcher (the batch's,
//! Python's and the generic wasm `run`'s). Native only (the command line is a binary).
#![cfg(not(target_arch = "wasm32"))]

use heelwave::batch;
use heelwave::commands::{self, Context, TABLE};
use heelwave::scenario::Scenario;
use serde_json::json;
use std::process::Command;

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

/// Pretty JSON without the whitespace outside strings (the command line's output in the
/// batch's compact form).
fn compact(pretty: &str) -> String {
    let (mut out, mut in_string, mut escaped) = (String::new(), false, false);
    for c in pretty.chars() {
        if in_string {
            out.push(c);
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '"') => in_string = false,
                _ => {}
            }
        } else if c == '"' {
            in_string = true;
            out.push(c);
        } else if !c.is_whitespace() {
            out.push(c);
        }
    }
    out
}

#[test]
fn every_command_of_the_table_is_a_subcommand_with_its_flags_and_a_batch_and_wasm_command() {
    let data = commands::table_data();
    assert_eq!(data.len(), TABLE.len());
    for (c, d) in TABLE.iter().zip(&data) {
        let (code, help, err) = heelwave(&[c.name, "--help"]);
        assert_eq!(code, 0, "heelwave {} --help: {err}", c.name);
        for o in c.options.iter().filter(|o| !o.flag.is_empty()) {
            assert!(
                help.contains(o.flag),
                "heelwave {} has no {}",
                c.name,
                o.flag
            );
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

/// The default case of each command cheap enough for a test (the coarse DTMB 5415; a regular
/// wave where the command needs one): the command line's bytes are the dispatcher's. The
/// time-domain statistics and sweeps (`simulate`, `sweep`, `spectrum`, `probability`,
/// `roll-stats`) take minutes at their defaults and are checked by `tests/batch.rs` with
/// short cases instead.
#[test]
fn the_default_case_gives_the_same_bytes_through_the_command_line_and_the_table() {
    let still = r#"{"mesh":"coarse"}"#;
    let wave =
        r#"{"mesh":"coarse","wave":{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0}}"#;
    let cheap = [
        ("hydrostatics", still),
        ("gz", still),
        ("heeling", still),
        ("criteria", still),
        ("gz-wave", wave),
        ("gm-wave", wave),
        ("mathieu", wave),
        ("coefficients", still),
        ("rao", wave),
    ];
    for (name, scenario) in cheap {
        assert!(commands::find(name).is_some(), "{name} is not in the table");
        let file = std::env::temp_dir().join(format!("heelwave-doors-{name}.json"));
        std::fs::write(&file, scenario).unwrap();
        let (code, out, err) = heelwave(&[name, file.to_str().unwrap()]);
        assert_eq!(code, 0, "heelwave {name}: {err}");
        let s = Scenario::from_json(scenario).unwrap();
        let table = commands::run(name, &s, &json!({}), &Context::default()).unwrap();
        assert_eq!(
            serde_json::to_string(&table).unwrap(),
            compact(&out),
            "{name}: the table's bytes are not the command line's"
        );
    }
}
