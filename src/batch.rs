//! Campaigns as JSON Lines (`heelwave batch`, the Python package's `batch`): each input line
//! is one case (an `id`, a `command`, a `scenario` and the command's `options`) or a grid
//! that expands into cases (`grid`: fields and their values, every combination); each case
//! runs through the same `api` command as the command line would run it alone, and gives one
//! output line, in input order, tagged by its id: `{"id", "line", "set"?, "command", "ok",
//! "result" | "error"}`. A line that cannot be read or a case that fails gives an error line
//! for that id and the batch goes on. The line format is `docs/interface.md`'s "Batch".
//!
//! The cases run on a rayon pool (all cores by default), at most [`BatchOptions::window`]
//! at a time ahead of the oldest unfinished one, and the output is written in input order as
//! soon as the next line is ready, so the output bytes do not depend on the number of
//! threads or on timing. Cases with the same hull and loading share their set-up (statics,
//! coefficient source, coefficients at each encounter frequency, the radiation-memory fit;
//! `setup::SharedSetup`), and each file is read once per batch.
//!
//! This module holds no I/O: the caller gives the input lines and a sink for the output
//! lines (the CLI reads standard input or a file and writes standard output).
//! Depends on: `commands` (the command table), `api`, `scenario`, `setup`, `error`,
//! serde_json, rayon.

use crate::api;
use crate::scenario::Scenario;
use crate::setup::SharedSetup;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::collections::{BTreeMap, HashMap};

/// The commands a batch line may name: those of the command table (`commands::TABLE`).
pub const COMMANDS: [&str; crate::commands::COUNT] = crate::commands::NAMES;

/// Most cases one grid line may expand into.
pub const MAX_GRID_CASES: u64 = 10_000_000;

/// Reads the bytes of a file a scenario names, from any thread.
pub type SyncReader<'a> = Option<&'a (dyn Fn(&str) -> Result<Vec<u8>> + Sync)>;

/// How a batch runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchOptions {
    /// Worker threads (0: rayon's default, every core or `RAYON_NUM_THREADS`).
    pub threads: usize,
    /// Share the set-up between cases with the same hull and loading (`setup`).
    pub share_setup: bool,
    /// Most cases in flight ahead of the oldest unwritten one (0: 16 per thread); bounds the
    /// memory of results waiting for a slow case before them.
    pub window: usize,
}

impl Default for BatchOptions {
    fn default() -> Self {
        BatchOptions {
            threads: 0,
            share_setup: true,
            window: 0,
        }
    }
}

/// What a batch did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Summary {
    /// Output lines written (one per case, error lines included).
    pub cases: usize,
    /// Of those, the cases that ran.
    pub ok: usize,
    /// Of those, the error lines.
    pub errors: usize,
}

/// One axis of a grid: a field of the case line and the values it takes.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Axis {
    /// Dotted path from the line: `scenario.loading.kg_m`, `options.step`.
    field: String,
    /// Its values, in order.
    values: Vec<Value>,
}

/// An input line as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LineSpec {
    id: Option<Value>,
    #[serde(default)]
    command: Option<String>,
    #[serde(default)]
    scenario: Option<Value>,
    #[serde(default)]
    options: Option<Value>,
    #[serde(default)]
    grid: Option<Vec<Axis>>,
    #[serde(default)]
    set: Option<Map<String, Value>>,
}

/// One case to run: where it came from and what it runs.
#[derive(Clone, Debug)]
pub struct Case {
    /// Its id (a string or an integer, as written; `null` if the line has none).
    pub id: Value,
    /// Line number in the input (from 1).
    pub line: usize,
    /// Labels echoed in the output line: the line's own `set`, and for a case of a grid the
    /// value of each grid field.
    pub set: Option<Map<String, Value>>,
    /// The command.
    pub command: String,
    /// The scenario (a JSON object) and the options, or why the line cannot run.
    pub body: Body,
}

/// What a case runs: its scenario (a JSON object) and options, or why it cannot run.
pub type Body = std::result::Result<(Value, Value), String>;

/// The output line of a case.
#[derive(Serialize)]
struct OutLine<'a> {
    id: &'a Value,
    line: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    set: Option<&'a Map<String, Value>>,
    command: &'a str,
    ok: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    result: Option<Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

/// Run one command of the table (`commands::TABLE`) on a scenario with its options object
/// (`{}` for the defaults, the names of the WebAssembly functions' options:
/// `docs/interface.md`), giving the result as the JSON value the command line prints. Option
/// errors name `options` and the field. `shared` gives the set-up shared with other cases
/// (`None`: computed for this case alone; the numbers are the same either way).
pub fn run_command(
    command: &str,
    scenario: &Scenario,
    options: &Value,
    read: api::HullReader,
    shared: Option<&SharedSetup>,
) -> Result<Value> {
    crate::commands::run(
        command,
        scenario,
        options,
        &crate::commands::Context { read, shared },
    )
}

/// Set the value at a dotted path (`scenario.loading.kg_m`) inside a case line's object,
/// making the objects on the way (a `null` on the way becomes an object).
fn set_path(root: &mut Value, path: &str, v: Value) -> std::result::Result<(), String> {
    let mut at = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        if at.is_null() {
            *at = Value::Object(Map::new());
        }
        let Value::Object(m) = at else {
            return Err(format!(
                "grid field `{}`: `{}` is not an object",
                crate::error::user_text(path),
                parts[..i].join(".")
            ));
        };
        if i + 1 == parts.len() {
            m.insert(part.to_string(), v);
            return Ok(());
        }
        at = m.entry(part.to_string()).or_insert(Value::Null);
    }
    Ok(())
}

/// The grid of a line, checked: each field under `scenario.` or `options.`, each with values,
/// at most [`MAX_GRID_CASES`] combinations. Gives the number of cases.
fn check_grid(grid: &[Axis]) -> std::result::Result<u64, String> {
    if grid.is_empty() {
        return Err("`grid` must list at least one field".into());
    }
    let mut n: u64 = 1;
    for a in grid {
        let under = a
            .field
            .strip_prefix("scenario.")
            .or_else(|| a.field.strip_prefix("options."));
        if under.is_none_or(|rest| rest.is_empty() || rest.split('.').any(str::is_empty)) {
            return Err(format!(
                "grid field `{}` must be a dotted path under `scenario.` or `options.`, e.g. scenario.loading.kg_m",
                crate::error::user_text(&a.field)
            ));
        }
        if a.values.is_empty() {
            return Err(format!(
                "grid field `{}` has no values",
                crate::error::user_text(&a.field)
            ));
        }
        // Each field once, and none inside another: a second axis on the same field (or on
        // a group holding it) would overwrite the first's values in every case.
        if let Some(b) = grid.iter().take_while(|b| !std::ptr::eq(*b, a)).find(|b| {
            b.field == a.field
                || a.field.starts_with(&format!("{}.", b.field))
                || b.field.starts_with(&format!("{}.", a.field))
        }) {
            return Err(if b.field == a.field {
                format!(
                    "grid field `{}` is named twice: give each field once, with all its values",
                    crate::error::user_text(&a.field)
                )
            } else {
                format!(
                    "grid fields `{}` and `{}` overlap (one holds the other): give each field once",
                    crate::error::user_text(&b.field),
                    crate::error::user_text(&a.field)
                )
            });
        }
        n = n
            .checked_mul(a.values.len() as u64)
            .filter(|&n| n <= MAX_GRID_CASES)
            .ok_or_else(|| format!("the grid has more than {MAX_GRID_CASES} cases"))?;
    }
    Ok(n)
}

/// The cases of one input line (number `line`, from 1): one case, or every combination of a
/// grid (the first field varying slowest), or one case carrying why the line cannot run.
pub fn cases_of_line(line: usize, text: &str) -> Box<dyn Iterator<Item = Case> + Send> {
    let failed = |id: Value, command: String, why: String| {
        Box::new(std::iter::once(Case {
            id,
            line,
            set: None,
            command,
            body: Err(why),
        })) as Box<dyn Iterator<Item = Case> + Send>
    };
    let raw: Value = match serde_json::from_str(crate::input::strip_bom(text)) {
        Ok(v) => v,
        Err(e) => return failed(Value::Null, String::new(), format!("line {line}: {e}")),
    };
    // serde would read a struct from a positional array too (`[1]` as an id): refused.
    if !raw.is_object() {
        return failed(
            Value::Null,
            String::new(),
            format!("line {line}: a line must be a JSON object, e.g. {{\"id\": \"a\", \"scenario\": {{}}}}"),
        );
    }
    // The id and command as far as they can be read, for the error line of a bad line.
    let id_guess = raw.get("id").cloned().unwrap_or(Value::Null);
    let command_guess = raw
        .get("command")
        .and_then(Value::as_str)
        .unwrap_or("simulate")
        .to_string();
    let spec: LineSpec = match serde_json::from_value(raw) {
        Ok(s) => s,
        Err(e) => return failed(id_guess, command_guess, format!("line {line}: {e}")),
    };
    let command = spec.command.unwrap_or_else(|| "simulate".into());
    let id = match spec.id {
        Some(id @ Value::String(_)) => id,
        Some(Value::Number(n)) if n.is_i64() || n.is_u64() => Value::Number(n),
        Some(other) => {
            return failed(
                other.clone(),
                command,
                format!("line {line}: `id` = {other} must be a string or an integer"),
            )
        }
        None => {
            return failed(
                Value::Null,
                command,
                format!("line {line}: give each line an `id` (a string or an integer)"),
            )
        }
    };
    let scenario = match spec.scenario {
        None | Some(Value::Null) => Value::Object(Map::new()),
        Some(v @ Value::Object(_)) => v,
        Some(_) => {
            return failed(
                id,
                command,
                format!("line {line}: `scenario` must be a JSON object"),
            )
        }
    };
    let options = match spec.options {
        None | Some(Value::Null) => Value::Object(Map::new()),
        Some(v @ Value::Object(_)) => v,
        Some(_) => {
            return failed(
                id,
                command,
                format!("line {line}: `options` must be a JSON object"),
            )
        }
    };
    let labels = spec.set;
    let Some(grid) = spec.grid else {
        return Box::new(std::iter::once(Case {
            id,
            line,
            set: labels,
            command,
            body: Ok((scenario, options)),
        }));
    };
    let Value::String(prefix) = &id else {
        return failed(
            id,
            command,
            format!("line {line}: the `id` of a grid line must be a string (its cases are id/0, id/1, …)"),
        );
    };
    let n = match check_grid(&grid) {
        Ok(n) => n,
        Err(why) => return failed(id, command, format!("line {line}: {why}")),
    };
    let prefix = prefix.clone();
    let base = Value::Object(Map::from_iter([
        ("scenario".to_string(), scenario),
        ("options".to_string(), options),
    ]));
    Box::new((0..n).map(move |k| {
        let mut body = base.clone();
        let mut set = labels.clone().unwrap_or_default();
        let mut rest = k;
        let mut picks = vec![0usize; grid.len()];
        for (i, a) in grid.iter().enumerate().rev() {
            let len = a.values.len() as u64;
            picks[i] = (rest % len) as usize;
            rest /= len;
        }
        let mut result = Ok(());
        for (a, &p) in grid.iter().zip(&picks) {
            let v = a.values[p].clone();
            set.insert(a.field.clone(), v.clone());
            if result.is_ok() {
                result = set_path(&mut body, &a.field, v);
            }
        }
        let body = result
            .map(|()| {
                let mut m = match body {
                    Value::Object(m) => m,
                    _ => Map::new(),
                };
                (
                    m.remove("scenario").unwrap_or_default(),
                    m.remove("options").unwrap_or_default(),
                )
            })
            .map_err(|why| format!("line {line}: {why}"));
        Case {
            id: Value::String(format!("{prefix}/{k}")),
            line,
            set: Some(set),
            command: command.clone(),
            body,
        }
    }))
}

/// Run one case and give its output line (without the newline) and whether it ran.
pub fn run_case(
    case: &Case,
    read: api::HullReader,
    shared: Option<&SharedSetup>,
) -> (String, bool) {
    let outcome = match &case.body {
        Err(why) => Err(why.clone()),
        Ok((scenario, options)) => {
            let text = serde_json::to_string(scenario).unwrap_or_default();
            Scenario::from_json(&text)
                .and_then(|s| run_command(&case.command, &s, options, read, shared))
                .map_err(|e| e.to_string())
        }
    };
    let (result, error) = match outcome {
        Ok(v) => (Some(v), None),
        Err(e) => (None, Some(e)),
    };
    let line = OutLine {
        id: &case.id,
        line: case.line,
        set: case.set.as_ref(),
        command: &case.command,
        ok: result.is_some(),
        result,
        error,
    };
    let ok = line.ok;
    match serde_json::to_string(&line) {
        Ok(text) => (text, ok),
        Err(e) => {
            let failed = Case {
                body: Err(format!("cannot write the result: {e}")),
                ..case.clone()
            };
            run_case(&failed, None, None)
        }
    }
}

/// Mark a case whose id repeats an earlier one as an error (ids tag the output).
fn check_unique(case: &mut Case, seen: &mut HashMap<String, usize>) {
    if case.id.is_null() {
        return;
    }
    let key = case.id.to_string();
    match seen.get(&key) {
        Some(&first) => {
            case.body = Err(format!(
                "line {}: id {} repeats the id of line {first}",
                case.line, case.id
            ));
        }
        None => {
            seen.insert(key, case.line);
        }
    }
}

/// Run a batch: every input line (`Err`: a line that could not be read, which becomes an
/// error line) expanded into cases, each case run on the pool, and `emit` called with each
/// output line (without its newline) in input order. Blank lines are skipped. Stops early only
/// if `emit` fails (its error is returned, e.g. a closed output).
pub fn run(
    lines: impl Iterator<Item = Result<String>>,
    options: &BatchOptions,
    read: SyncReader,
    emit: &mut dyn FnMut(&str) -> Result<()>,
) -> Result<Summary> {
    run_with(lines, options, read, &SharedSetup::new(), emit)
}

/// [`run`] with the set-up shared through `setup`, which may outlive the batch (a Python
/// session, a Dask worker's process), when `options.share_setup`.
pub fn run_with(
    lines: impl Iterator<Item = Result<String>>,
    options: &BatchOptions,
    read: SyncReader,
    setup: &SharedSetup,
    emit: &mut dyn FnMut(&str) -> Result<()>,
) -> Result<Summary> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads)
        .build()
        .map_err(|e| Error::Io(format!("cannot start the worker threads: {e}")))?;
    let window = if options.window > 0 {
        options.window
    } else {
        16 * pool.current_num_threads()
    };
    let shared = options.share_setup.then_some(setup);
    let (tx, rx) = std::sync::mpsc::channel::<(usize, (String, bool))>();
    let mut summary = Summary::default();
    let mut pending: BTreeMap<usize, (String, bool)> = BTreeMap::new();
    let mut next_out = 0usize;
    let mut submitted = 0usize;
    let mut seen = HashMap::new();
    let mut failure = None;
    // Write every finished line that is next in order.
    let mut flush = |pending: &mut BTreeMap<usize, (String, bool)>,
                     next_out: &mut usize,
                     summary: &mut Summary|
     -> Result<()> {
        while let Some((text, ok)) = pending.remove(next_out) {
            *next_out += 1;
            summary.cases += 1;
            if ok {
                summary.ok += 1;
            } else {
                summary.errors += 1;
            }
            emit(&text)?;
        }
        Ok(())
    };
    pool.in_place_scope(|scope| {
        let mut cases =
            lines
                .enumerate()
                .flat_map(|(i, l)| -> Box<dyn Iterator<Item = Case> + Send> {
                    match l {
                        Ok(text) if text.trim().is_empty() => Box::new(std::iter::empty()),
                        Ok(text) => cases_of_line(i + 1, &text),
                        Err(e) => Box::new(std::iter::once(Case {
                            id: Value::Null,
                            line: i + 1,
                            set: None,
                            command: String::new(),
                            body: Err(format!("line {}: {e}", i + 1)),
                        })),
                    }
                });
        loop {
            while submitted - next_out >= window && failure.is_none() {
                match rx.recv() {
                    Ok((k, text)) => {
                        pending.insert(k, text);
                        if let Err(e) = flush(&mut pending, &mut next_out, &mut summary) {
                            failure = Some(e);
                        }
                    }
                    Err(_) => break,
                }
            }
            // Write what is ready before waiting for more input (a slow producer on a pipe).
            while let Ok((k, text)) = rx.try_recv() {
                pending.insert(k, text);
                if let Err(e) = flush(&mut pending, &mut next_out, &mut summary) {
                    failure = Some(e);
                    break;
                }
            }
            if failure.is_some() {
                break;
            }
            let Some(mut case) = cases.next() else { break };
            check_unique(&mut case, &mut seen);
            let (k, tx) = (submitted, tx.clone());
            submitted += 1;
            scope.spawn(move |_| {
                let reader = |p: &str| match (shared, read) {
                    (Some(s), Some(r)) => s.read_file(p, r),
                    (None, Some(r)) => r(p),
                    (_, None) => Err(Error::Io(format!(
                        "cannot read {}: this batch reads no files",
                        crate::error::user_text(p)
                    ))),
                };
                let hull_reader: &dyn Fn(&str) -> Result<Vec<u8>> = &reader;
                let text = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    run_case(&case, read.map(|_| hull_reader), shared)
                }))
                .unwrap_or_else(|_| {
                    let failed = Case {
                        body: Err(
                            "internal error: the case panicked (please report it with this line)"
                                .into(),
                        ),
                        ..case.clone()
                    };
                    run_case(&failed, None, None)
                });
                let _ = tx.send((k, text));
            });
        }
        drop(tx);
        while next_out < submitted && failure.is_none() {
            match rx.recv() {
                Ok((k, text)) => {
                    pending.insert(k, text);
                    if let Err(e) = flush(&mut pending, &mut next_out, &mut summary) {
                        failure = Some(e);
                    }
                }
                Err(_) => break,
            }
        }
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(summary),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(text: &str) -> Vec<(Value, Body)> {
        cases_of_line(7, text).map(|c| (c.id, c.body)).collect()
    }

    #[test]
    fn a_grid_expands_in_order_into_nested_fields() {
        let cases: Vec<Case> = cases_of_line(
            2,
            r#"{"id":"g","command":"sweep","scenario":{"wave":null},"grid":[{"field":"scenario.wave.omega_rad_s","values":[0.5,0.6]},{"field":"options.step","values":[0.1,0.2,0.5]}]}"#,
        )
        .collect();
        assert_eq!(cases.len(), 6);
        assert_eq!(cases[4].id, "g/4");
        assert_eq!(cases[4].line, 2);
        assert_eq!(cases[4].command, "sweep");
        let (sc, opt) = cases[4].body.clone().unwrap();
        assert_eq!(sc["wave"]["omega_rad_s"], 0.6);
        assert_eq!(opt["step"], 0.2);
        assert_eq!(cases[4].set.as_ref().unwrap()["options.step"], 0.2);
    }

    #[test]
    fn bad_lines_say_why_with_their_line_and_id() {
        let why = |t: &str| ids(t)[0].1.clone().unwrap_err();
        assert!(
            why("[1]").starts_with("line 7: a line must be a JSON object"),
            "{}",
            why("[1]")
        );
        assert!(why(r#"{"scenario":{}}"#).contains("give each line an `id`"));
        assert!(why(r#"{"id":1.5}"#).contains("string or an integer"));
        assert!(why(r#"{"id":"x","scenario":3}"#).contains("`scenario` must be a JSON object"));
        assert!(why(r#"{"id":"x","sceanrio":{}}"#).contains("unknown field `sceanrio`"));
        assert_eq!(ids(r#"{"id":"x","sceanrio":{}}"#)[0].0, "x");
        assert!(why(r#"{"id":1,"grid":[]}"#).contains("must be a string"));
        assert!(why(r#"{"id":"g","grid":[]}"#).contains("at least one field"));
        assert!(
            why(r#"{"id":"g","grid":[{"field":"loading.kg_m","values":[1]}]}"#)
                .contains("under `scenario.` or `options.`")
        );
        assert!(
            why(r#"{"id":"g","grid":[{"field":"scenario.hull","values":[]}]}"#)
                .contains("has no values")
        );
        let big = format!(
            r#"{{"id":"g","grid":[{{"field":"scenario.a","values":{a}}},{{"field":"scenario.b","values":{a}}},{{"field":"scenario.c","values":{a}}}]}}"#,
            a = serde_json::to_string(&vec![0; 300]).unwrap()
        );
        assert!(why(&big).contains("more than 10000000 cases"));
        assert!(why(
            r#"{"id":"g","grid":[{"field":"scenario.duration_s","values":[10]},{"field":"scenario.duration_s","values":[20]}]}"#
        )
        .contains("`scenario.duration_s` is named twice"));
        assert!(why(
            r#"{"id":"g","grid":[{"field":"scenario.wave","values":[{}]},{"field":"scenario.wave.omega_rad_s","values":[0.5]}]}"#
        )
        .contains("overlap"));
        assert!(why(
            r#"{"id":"g","scenario":{"hull":"x"},"grid":[{"field":"scenario.hull.name","values":[1]}]}"#
        )
        .contains("`scenario.hull` is not an object"));
    }

    #[test]
    fn an_unknown_command_or_option_is_refused_by_name() {
        let sc = Scenario::default();
        let e = run_command("simulat", &sc, &serde_json::json!({}), None, None).unwrap_err();
        assert!(e
            .to_string()
            .starts_with("option `command` = simulat: must be one of hydrostatics"));
        let e =
            run_command("gz", &sc, &serde_json::json!({"heel_max": 3}), None, None).unwrap_err();
        assert!(e.to_string().contains("unknown field `heel_max`"), "{e}");
        let e = run_command("heeling", &sc, &serde_json::json!({"x": 1}), None, None).unwrap_err();
        assert!(e.to_string().contains("heeling takes no options"), "{e}");
        let e = run_command(
            "gz",
            &sc,
            &serde_json::json!({"heel_step_deg": 0.01}),
            None,
            None,
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("option `options (heel_step_deg)` = 0.01"),
            "{e}"
        );
    }
}
