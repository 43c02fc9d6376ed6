//! `heelwave batch`: each output line's result is byte for byte the result of the same case run
//! alone by its own command; the output is in input order, the same bytes whatever the number
//! of threads and with or without the shared set-up; a bad line gives an error line with the
//! message the command alone gives, and the batch goes on. Native only.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Stdio};

mod common;
use common::compact;

fn heelwave(args: &[&str], stdin: &str) -> (i32, String, String) {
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
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A short following-sea case of DTMB 5415 at the paper's speed (the time domain, with
/// coefficients at the encounter frequency and the forward-speed terms).
fn wave_case(kg: f64, crest: f64) -> String {
    format!(
        r#"{{"loading":{{"kg_m":{kg}}},"wave":{{"omega_rad_s":0.6283,"steepness":0.02,"heading_deg":0}},"speed_m_s":7.8,"heeling":{{"lever_m":0.45,"crest_position":{crest}}},"duration_s":15}}"#
    )
}

/// The batch input and, for each line, the command line that runs the case alone.
fn campaign() -> Vec<(String, Vec<String>)> {
    let s = |x: &str| x.to_string();
    let a = wave_case(7.555, 0.25);
    let b = wave_case(7.555, 0.75);
    let c = wave_case(7.9, 0.25);
    // A small sea for the statistics commands (20 components), with the moment and without
    // it (an initial heel for the roll to grow from).
    let sea = s(
        r#"{"sea_state":{"hs_m":4,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0.3}}"#,
    );
    let sea0 = s(
        r#"{"sea_state":{"hs_m":4,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0},"initial_heel_deg":3}"#,
    );
    vec![
        (
            format!(r#"{{"id":"a","command":"simulate","scenario":{a}}}"#),
            vec![s("simulate"), a.clone()],
        ),
        (
            format!(r#"{{"id":"b","scenario":{b}}}"#),
            vec![s("simulate"), b.clone()],
        ),
        (
            format!(r#"{{"id":3,"command":"simulate","scenario":{c},"options":{{"loads":true}}}}"#),
            vec![s("simulate"), c.clone(), s("--loads")],
        ),
        (
            format!(r#"{{"id":"sweep","command":"sweep","scenario":{a},"options":{{"from":0.2,"to":0.6,"step":0.2,"full":false}}}}"#),
            vec![s("sweep"), a.clone(), s("--crest"), s("0.2:0.6:0.2"), s("--first-swing")],
        ),
        (
            r#"{"id":"gz","command":"gz","scenario":{"loading":{"kg_m":7.9}},"options":{"heel_max_deg":60,"heel_step_deg":5}}"#.into(),
            vec![s("gz"), s(r#"{"loading":{"kg_m":7.9}}"#), s("--heel-max"), s("60"), s("--heel-step"), s("5")],
        ),
        (
            r#"{"id":"heel","command":"heeling","scenario":{"loading":{"kg_m":7.9}}}"#.into(),
            vec![s("heeling"), s(r#"{"loading":{"kg_m":7.9}}"#)],
        ),
        (
            r#"{"id":"hs","command":"hydrostatics","scenario":{"hull":"box_barge"}}"#.into(),
            vec![s("hydrostatics"), s(r#"{"hull":"box_barge"}"#)],
        ),
        (
            r#"{"id":"high","command":"simulate","scenario":{"loading":{"kg_m":40}}}"#.into(),
            vec![s("simulate"), s(r#"{"loading":{"kg_m":40}}"#)],
        ),
        (
            r#"{"id":"typo","command":"simulate","scenario":{"loading":{"kg":7}}}"#.into(),
            vec![s("simulate"), s(r#"{"loading":{"kg":7}}"#)],
        ),
        (
            r#"{"id":"crest","command":"sweep","options":{"from":0.5,"to":0.2}}"#.into(),
            vec![s("sweep"), s("{}"), s("--crest"), s("0.5:0.2:0.05")],
        ),
        (
            format!(r#"{{"id":"p","command":"probability","scenario":{sea},"options":{{"onsets":4,"seeds":1,"record_s":60,"thresholds_deg":[20]}}}}"#),
            vec![s("probability"), sea.clone(), s("--onsets"), s("4"), s("--seeds"), s("1"), s("--record"), s("60"), s("--threshold"), s("20")],
        ),
        (
            format!(r#"{{"id":"rs","command":"roll-stats","scenario":{sea0},"options":{{"seeds":1,"record_s":120}}}}"#),
            vec![s("roll-stats"), sea0.clone(), s("--seeds"), s("1"), s("--record"), s("120")],
        ),
        (
            format!(r#"{{"id":"p-bad","command":"probability","scenario":{sea},"options":{{"onsets":0}}}}"#),
            vec![s("probability"), sea.clone(), s("--onsets"), s("0")],
        ),
    ]
}

/// Run a case alone through its own command: the result as compact JSON, or the error text.
fn alone(args: &[String]) -> Result<String, String> {
    let mut argv: Vec<&str> = vec![&args[0], "-"];
    argv.extend(args[2..].iter().map(String::as_str));
    let (code, out, err) = heelwave(&argv, &args[1]);
    if code == 0 {
        Ok(compact(&out))
    } else {
        Err(err
            .trim_end()
            .strip_prefix("heelwave: error: ")
            .unwrap()
            .to_string())
    }
}

#[test]
fn batch_results_are_the_bytes_of_each_case_run_alone_in_input_order() {
    let cases = campaign();
    let mut input: String = cases.iter().map(|c| c.0.clone() + "\n").collect();
    input.push_str("\n{not json\n"); // a blank line (skipped) and a bad line (an error line)
    let (code, out, err) = heelwave(&["batch", "--threads", "2"], &input);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), cases.len() + 1, "{out}");
    for (i, ((text, args), line)) in cases.iter().zip(&lines).enumerate() {
        let v: Value = serde_json::from_str(line).unwrap();
        let input: Value = serde_json::from_str(text).unwrap();
        assert_eq!(v["id"], input["id"], "line {i}");
        assert_eq!(v["line"], i + 1);
        match alone(args) {
            Ok(result) => {
                assert_eq!(v["ok"], true, "{line}");
                // The result's bytes, not only its values: the line holds them verbatim.
                assert!(
                    line.contains(&format!(",\"result\":{result}}}")),
                    "{} differs from {args:?} alone",
                    v["id"]
                );
            }
            Err(message) => {
                assert_eq!(v["ok"], false, "{line}");
                let got = v["error"].as_str().unwrap();
                // Option errors name `options` where the command line names its flag
                // (`--crest (crest.to)`, `--onsets (onsets)`).
                let message = match message.split_once("option `--") {
                    Some((head, rest)) => match rest.split_once(" (") {
                        Some((_, tail)) => format!("{head}option `options ({tail}"),
                        None => message.clone(),
                    },
                    None => message.clone(),
                };
                assert_eq!(got, message, "{}", v["id"]);
            }
        }
    }
    let last: Value = serde_json::from_str(lines[cases.len()]).unwrap();
    assert_eq!(last["ok"], false);
    assert_eq!(last["line"], cases.len() + 2);
    assert!(last["id"].is_null());
    assert!(
        last["error"]
            .as_str()
            .unwrap()
            .starts_with(&format!("line {}: key must be a string", cases.len() + 2)),
        "{last}"
    );
    assert!(
        err.contains(&format!(
            "{} cases ({} ran, 5 error lines)",
            cases.len() + 1,
            cases.len() - 4
        )),
        "{err}"
    );
}

#[test]
fn the_same_input_gives_the_same_bytes_whatever_the_threads_and_the_cache() {
    let mut input = String::new();
    for (i, kg) in [7.555, 7.9].iter().enumerate() {
        for (j, crest) in [0.0, 0.5].iter().enumerate() {
            let sc = wave_case(*kg, *crest);
            input.push_str(&format!("{{\"id\":\"k{i}c{j}\",\"scenario\":{sc}}}\n"));
        }
    }
    input.push_str(r#"{"id":"grid","command":"heeling","scenario":{"heeling":{"lever_m":0.4}},"grid":[{"field":"scenario.loading.kg_m","values":[7.5,7.6]},{"field":"scenario.heeling.lever_m","values":[0.3,0.5]}]}"#);
    input.push('\n');
    let run = |args: &[&str]| {
        let (code, out, err) = heelwave(args, &input);
        assert_eq!(code, 0, "{err}");
        out
    };
    let two = run(&["batch", "--threads", "2"]);
    assert_eq!(two.lines().count(), 8);
    assert_eq!(run(&["batch", "--threads", "1"]), two);
    assert_eq!(run(&["batch", "--threads", "2", "--no-shared-setup"]), two);
    // The grid: the first field varies slowest, ids grid/0…grid/3, `set` names the values.
    let g: Vec<Value> = two
        .lines()
        .skip(4)
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(g[1]["id"], "grid/1");
    assert_eq!(g[1]["set"]["scenario.loading.kg_m"], 7.5);
    assert_eq!(g[1]["set"]["scenario.heeling.lever_m"], 0.5);
    assert_eq!(g[2]["set"]["scenario.loading.kg_m"], 7.6);
    assert_eq!(g[3]["result"]["lever_m"], 0.5);
    // A file gives what standard input gives.
    let dir = std::env::temp_dir().join(format!("heelwave-batch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("cases.jsonl");
    std::fs::write(&path, &input).unwrap();
    assert_eq!(run(&["batch", path.to_str().unwrap()]), two);
}

/// Issue 28: a client that writes one line and waits gets its answer while its standard input
/// stays open (the batch read, ran and wrote on one thread: each answer waited for the next
/// line, the last for the end of the input). Each wait is bounded, so the test cannot hang.
#[test]
fn a_client_gets_each_answer_while_its_input_stays_open() {
    use std::io::BufRead;
    use std::time::Duration;
    let mut child = Command::new(env!("CARGO_BIN_EXE_heelwave"))
        .args(["batch"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            if tx.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    for (id, hull) in [("first", "box_barge"), ("second", "wigley")] {
        writeln!(
            stdin,
            r#"{{"id":"{id}","command":"hydrostatics","scenario":{{"hull":"{hull}"}}}}"#
        )
        .unwrap();
        stdin.flush().unwrap();
        let answer = rx.recv_timeout(Duration::from_secs(60));
        let Ok(answer) = answer else {
            let _ = child.kill();
            let _ = child.wait();
            panic!("no answer to line {id:?} within 60 s while the input is open");
        };
        let v: Value = serde_json::from_str(&answer).unwrap();
        assert_eq!(v["id"], id, "{answer}");
        assert_eq!(v["ok"], true, "{answer}");
    }
    drop(stdin);
    let status = child.wait().unwrap();
    assert!(status.success());
    assert!(rx.recv_timeout(Duration::from_secs(10)).is_err());
}
