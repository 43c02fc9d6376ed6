//! Campaigns as JSON Lines (`heelwave batch`, the Python package's `batch`): each input line
//! is one case (an `id`, a `command`, a `scenario` and the command's `options`) or a grid
//! that expands into cases (`grid`: fields and their values, every combination); each case
//! runs through the same `api` command as the command line would run it alone, and gives one
//! output line, in input order, tagged by its id: `{"id", "line", "set"?, "command", "ok",
//! "result" | "error"}`. A line that cannot be read or a case that fails gives an error line
//! for that id and the batch goes on. The line format is `docs/interface.md`'s "Batch".
//!
//! Three parts run at once, so that a client that sends one line and waits gets its answer
//! while its input stays open: a reader thread takes the input lines (a [`LineReader`] over
//! standard input or a file, or the caller's lines) and expands them into cases; the cases
//! run on a rayon pool (all cores by default, at most [`MAX_THREADS`]), at most
//! [`BatchOptions::window`] at a time ahead of the oldest unwritten one; and the calling
//! thread writes each output line as soon as it and every line before it are ready, so the
//! output bytes do not depend on the number of threads or on timing. Cases with the same
//! hull and loading share their set-up (statics, coefficient source, coefficients at each
//! encounter frequency, the radiation-memory fit; `setup::SharedSetup`), and each file is
//! read once per batch.
//!
//! This module opens no files: the caller gives the input (lines, or a reader for
//! [`LineReader`]) and a sink for the output lines.
//! Depends on: `commands` (the command table), `api`, `scenario`, `setup`, `input` (the
//! size cap), `error`, serde_json, rayon.

use crate::api;
use crate::input::SizeCap;
use crate::scenario::Scenario;
use crate::setup::SharedSetup;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::collections::{BTreeMap, HashMap};
use std::sync::{mpsc, Arc, Condvar, Mutex};

/// The commands a batch line may name: those of the command table (`commands::TABLE`).
pub const COMMANDS: [&str; crate::commands::COUNT] = crate::commands::NAMES;

/// Most cases one grid line may expand into.
pub const MAX_GRID_CASES: u64 = 10_000_000;

/// Most segments of a grid field's dotted path (`scenario.loading.kg_m` has 3). The deepest
/// fields of a case are 4 segments down (`scenario.heeling.cause.outreach_m`), and a
/// case's scenario is read back by serde_json, which refuses nesting deeper than 128; a
/// deeper path could only fail, and one thousands of segments deep would overflow the stack
/// while the case is written out.
pub const MAX_GRID_PATH_SEGMENTS: usize = 32;

/// Most worker threads a batch may ask for (`--threads`, the Python package's `threads`, or
/// `RAYON_NUM_THREADS` when the batch asks for the default). The cases are computing work, so
/// threads beyond the cores only add memory (a stack each) and start-up time: 256 is more
/// than the cores of any machine the batch is meant for, and each thread costs its stack
/// before any case runs (100 000 threads took a minute to start and printed nothing).
pub const MAX_THREADS: usize = 256;

/// Most bytes of one input line (without its line break), the limit `docs/interface.md`
/// states. A line is a case, or a grid with its values: a scenario is under 1 kB, so a line
/// this long is a grid of a million values or a mistake, and holding one costs at most
/// 16 MiB (and the parsed JSON) at a time.
pub const LINE_CAP: SizeCap = SizeCap {
    bytes: 16 << 20,
    why: "a case is under 1 kB of JSON; 16 MiB holds a grid of a million values",
};

/// After a line longer than [`LINE_CAP`], most further bytes read looking for its end before
/// the input is taken as not JSON Lines at all (a binary file, `/dev/zero`) and the batch
/// stops: 16 times the cap.
pub const SKIP_CAP: u64 = 16 * (16 << 20);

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
        let depth = a.field.split('.').count();
        if depth > MAX_GRID_PATH_SEGMENTS {
            return Err(format!(
                "grid field `{}` is {depth} fields deep: at most {MAX_GRID_PATH_SEGMENTS} (the deepest field of a case, scenario.heeling.cause.outreach_m, is 4)",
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

/// Refuse a number of worker threads above [`MAX_THREADS`], naming `option` (`--threads`,
/// `threads`); 0 (the default: one per core) is checked as `RAYON_NUM_THREADS` sets it.
pub fn check_threads(threads: usize, option: &str) -> Result<()> {
    let why = format!(
        "at most {MAX_THREADS} worker threads (0: one per core); threads beyond the cores only add memory and start-up time"
    );
    if threads > MAX_THREADS {
        return Err(Error::option(option, threads, why));
    }
    if threads == 0 {
        if let Ok(text) = std::env::var("RAYON_NUM_THREADS") {
            if text
                .trim()
                .parse::<u128>()
                .is_ok_and(|n| n > MAX_THREADS as u128)
            {
                return Err(Error::option(
                    &format!("RAYON_NUM_THREADS (the default of {option})"),
                    text,
                    why,
                ));
            }
        }
    }
    Ok(())
}

/// The lines of a JSON Lines input read from `reader`, for [`run`]: each line at most
/// [`LINE_CAP`] bytes, without its line break (`\n` or `\r\n`). A line that is not UTF-8, or
/// longer than the cap, is given as an error (for its error line) as soon as it is found, so
/// an endless line is refused once the cap is passed, not when it ends; the reader then skips
/// to the end of that line, at most [`SKIP_CAP`] bytes. An input that cannot be read (a
/// directory, a read error) or that has no line break in that many bytes (not JSON Lines:
/// `/dev/zero`, a binary file) ends the lines, and [`LineReader::failure`] says why: the
/// batch has then not read its whole input, and the command line exits non-zero.
pub struct LineReader<R> {
    reader: R,
    name: String,
    line: usize,
    skipping: bool,
    failure: Arc<Mutex<Option<Error>>>,
}

impl<R: std::io::BufRead> LineReader<R> {
    /// Lines of `reader`; `name` names the input in messages (a path, "standard input").
    pub fn new(reader: R, name: &str) -> Self {
        LineReader {
            reader,
            name: crate::error::user_text(name),
            line: 0,
            skipping: false,
            failure: Arc::new(Mutex::new(None)),
        }
    }

    /// Where the reason the input ended early is kept (`None` while it is read, and after
    /// an end that is its true end); read it after the batch.
    pub fn failure(&self) -> Arc<Mutex<Option<Error>>> {
        Arc::clone(&self.failure)
    }

    fn fail(&mut self, e: Error) -> Option<Result<String>> {
        if let Ok(mut f) = self.failure.lock() {
            *f = Some(e);
        }
        None
    }

    /// Skip the rest of an overlong line; false (with the failure set) if it does not end
    /// within [`SKIP_CAP`] bytes or cannot be read.
    fn skip_rest(&mut self) -> bool {
        let mut skipped = 0u64;
        loop {
            let (found, used) = match self.reader.fill_buf() {
                Ok([]) => return true,
                Ok(buf) => match buf.iter().position(|&b| b == b'\n') {
                    Some(i) => (true, i + 1),
                    None => (false, buf.len()),
                },
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => {
                    self.fail(Error::Io(format!(
                        "cannot read {} in line {}: {e}",
                        self.name, self.line
                    )));
                    return false;
                }
            };
            self.reader.consume(used);
            if found {
                return true;
            }
            skipped += used as u64;
            if skipped > SKIP_CAP {
                self.fail(Error::Io(format!(
                    "{}: line {} goes on for more than {} bytes without a line break: this is not JSON Lines (a binary file or a device?); the batch stops there",
                    self.name,
                    self.line,
                    LINE_CAP.bytes + SKIP_CAP
                )));
                return false;
            }
        }
    }
}

impl<R: std::io::BufRead> Iterator for LineReader<R> {
    type Item = Result<String>;

    fn next(&mut self) -> Option<Result<String>> {
        use std::io::{BufRead, Read};
        if self.failure.lock().map_or(true, |f| f.is_some()) {
            return None;
        }
        if std::mem::take(&mut self.skipping) && !self.skip_rest() {
            return None;
        }
        let mut buf = Vec::new();
        let read = loop {
            match (&mut self.reader)
                .take(LINE_CAP.bytes + 2 - buf.len() as u64)
                .read_until(b'\n', &mut buf)
            {
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                other => break other,
            }
        };
        match read {
            Err(e) => {
                let after = match self.line {
                    0 => String::new(),
                    n => format!(" after line {n}"),
                };
                self.fail(Error::Io(format!("cannot read {}{after}: {e}", self.name)))
            }
            Ok(0) if buf.is_empty() => None,
            Ok(_) => {
                self.line += 1;
                let ended = buf.last() == Some(&b'\n');
                if ended {
                    buf.pop();
                }
                if buf.last() == Some(&b'\r') {
                    buf.pop();
                }
                if buf.len() as u64 > LINE_CAP.bytes {
                    self.skipping = !ended;
                    return Some(Err(Error::Io(format!(
                        "the line is longer than the limit of {} bytes (16 MiB: {}); it is skipped",
                        LINE_CAP.bytes, LINE_CAP.why
                    ))));
                }
                Some(String::from_utf8(buf).map_err(|e| {
                    Error::Io(format!(
                        "not UTF-8 text (invalid byte at offset {})",
                        e.utf8_error().valid_up_to()
                    ))
                }))
            }
        }
    }
}

/// Run a batch: every input line (`Err`: a line that could not be read, which becomes an
/// error line) expanded into cases, each case run on the pool, and `emit` called with each
/// output line (without its newline) in input order, as soon as it and the lines before it
/// are ready (the lines are read on a thread of their own, so a line's answer does not wait
/// for the next line). Blank lines are skipped. Stops early only if `emit` fails (its error
/// is returned, e.g. a closed output) or the reader thread fails.
pub fn run(
    lines: impl Iterator<Item = Result<String>> + Send + 'static,
    options: &BatchOptions,
    read: SyncReader,
    emit: &mut dyn FnMut(&str) -> Result<()>,
) -> Result<Summary> {
    run_with(lines, options, read, &SharedSetup::new(), emit)
}

/// What the reader thread and the workers tell the writer.
enum Msg {
    /// A case to run, in input order.
    Case(Box<Case>),
    /// The output line of case `k` and whether it ran.
    Done(usize, (String, bool)),
    /// Every case has been read.
    End,
    /// The reader thread failed (a panic: a bug), with why.
    ReaderFailed(String),
}

/// The window of cases in flight: the reader takes a place before it hands a case over, the
/// writer gives it back when the case's line is written.
struct Window {
    state: Mutex<(usize, bool)>,
    freed: Condvar,
    size: usize,
}

impl Window {
    /// Wait for a place; false once the batch has stopped.
    fn take(&self) -> bool {
        let Ok(mut st) = self.state.lock() else {
            return false;
        };
        while st.0 >= self.size && !st.1 {
            st = match self.freed.wait(st) {
                Ok(st) => st,
                Err(_) => return false,
            };
        }
        if st.1 {
            return false;
        }
        st.0 += 1;
        true
    }

    fn give_back(&self) {
        if let Ok(mut st) = self.state.lock() {
            st.0 = st.0.saturating_sub(1);
        }
        self.freed.notify_one();
    }

    fn stop(&self) {
        if let Ok(mut st) = self.state.lock() {
            st.1 = true;
        }
        self.freed.notify_all();
    }
}

/// The reader thread: the cases of every line, each handed over once the window has room.
fn read_cases(
    lines: impl Iterator<Item = Result<String>>,
    window: &Window,
    tx: &mpsc::Sender<Msg>,
) {
    let mut seen = HashMap::new();
    for (i, l) in lines.enumerate() {
        let cases: Box<dyn Iterator<Item = Case> + Send> = match l {
            Ok(text) if text.trim().is_empty() => continue,
            Ok(text) => cases_of_line(i + 1, &text),
            Err(e) => Box::new(std::iter::once(Case {
                id: Value::Null,
                line: i + 1,
                set: None,
                command: String::new(),
                body: Err(format!("line {}: {e}", i + 1)),
            })),
        };
        for mut case in cases {
            if !window.take() {
                return;
            }
            check_unique(&mut case, &mut seen);
            if tx.send(Msg::Case(Box::new(case))).is_err() {
                return;
            }
        }
    }
    let _ = tx.send(Msg::End);
}

/// [`run`] with the set-up shared through `setup`, which may outlive the batch (a Python
/// session, a Dask worker's process), when `options.share_setup`.
pub fn run_with(
    lines: impl Iterator<Item = Result<String>> + Send + 'static,
    options: &BatchOptions,
    read: SyncReader,
    setup: &SharedSetup,
    emit: &mut dyn FnMut(&str) -> Result<()>,
) -> Result<Summary> {
    check_threads(options.threads, "threads")?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads)
        .build()
        .map_err(|e| Error::Io(format!("cannot start the worker threads: {e}")))?;
    let size = if options.window > 0 {
        options.window
    } else {
        16 * pool.current_num_threads()
    };
    let window = Arc::new(Window {
        state: Mutex::new((0, false)),
        freed: Condvar::new(),
        size,
    });
    let shared = options.share_setup.then_some(setup);
    let (tx, rx) = mpsc::channel::<Msg>();
    // The reader is not joined: if the batch stops early (a closed output) it may be
    // waiting on an input that stays open; it ends at its next line or with the process.
    {
        let (tx, window) = (tx.clone(), Arc::clone(&window));
        std::thread::Builder::new()
            .name("heelwave-batch-reader".into())
            .spawn(move || {
                let reading = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    read_cases(lines, &window, &tx)
                }));
                if reading.is_err() {
                    let _ = tx.send(Msg::ReaderFailed(
                        "internal error: reading the input panicked (please report it with the input)"
                            .into(),
                    ));
                }
            })
            .map_err(|e| Error::Io(format!("cannot start the reader thread: {e}")))?;
    }
    let stopped = std::sync::atomic::AtomicBool::new(false);
    let mut summary = Summary::default();
    let mut pending: BTreeMap<usize, (String, bool)> = BTreeMap::new();
    let mut next_out = 0usize;
    let mut submitted = 0usize;
    let mut total = None;
    let mut failure = None;
    pool.in_place_scope(|scope| {
        while total != Some(next_out) {
            let Ok(msg) = rx.recv() else { break };
            match msg {
                Msg::Case(case) => {
                    let (k, tx, stopped) = (submitted, tx.clone(), &stopped);
                    submitted += 1;
                    scope.spawn(move |_| {
                        if stopped.load(std::sync::atomic::Ordering::Relaxed) {
                            return;
                        }
                        let text = run_guarded(&case, read, shared);
                        let _ = tx.send(Msg::Done(k, text));
                    });
                }
                Msg::Done(k, text) => {
                    pending.insert(k, text);
                    // Write every finished line that is next in order.
                    while let Some((text, ok)) = pending.remove(&next_out) {
                        next_out += 1;
                        window.give_back();
                        summary.cases += 1;
                        if ok {
                            summary.ok += 1;
                        } else {
                            summary.errors += 1;
                        }
                        if let Err(e) = emit(&text) {
                            failure = Some(e);
                            break;
                        }
                    }
                    if failure.is_some() {
                        break;
                    }
                }
                Msg::End => total = Some(submitted),
                Msg::ReaderFailed(why) => {
                    failure = Some(Error::Io(why));
                    break;
                }
            }
        }
        stopped.store(true, std::sync::atomic::Ordering::Relaxed);
        window.stop();
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(summary),
    }
}

/// [`run_case`] on a worker, with the reader of the batch's files (shared or not), a panic
/// turned into the case's error line.
fn run_guarded(case: &Case, read: SyncReader, shared: Option<&SharedSetup>) -> (String, bool) {
    let reader = |p: &str| match (shared, read) {
        (Some(s), Some(r)) => s.read_file(p, r),
        (None, Some(r)) => r(p),
        (_, None) => Err(Error::Io(format!(
            "cannot read {}: this batch reads no files",
            crate::error::user_text(p)
        ))),
    };
    let hull_reader: &dyn Fn(&str) -> Result<Vec<u8>> = &reader;
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        run_case(case, read.map(|_| hull_reader), shared)
    }))
    .unwrap_or_else(|_| {
        let failed = Case {
            body: Err("internal error: the case panicked (please report it with this line)".into()),
            ..case.clone()
        };
        run_case(&failed, None, None)
    })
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
    fn the_line_reader_refuses_an_endless_line_at_once_and_then_stops() {
        // An input with no line break at all (as /dev/zero): one error for the line as soon
        // as the limit is passed, then the end, with the reason kept.
        let mut lines = LineReader::new(
            std::io::BufReader::new(std::io::Read::take(std::io::repeat(b'x'), 1 << 40)),
            "endless",
        );
        let failure = lines.failure();
        let first = lines.next().unwrap().unwrap_err().to_string();
        assert!(
            first.contains("longer than the limit of 16777216 bytes"),
            "{first}"
        );
        assert!(failure.lock().unwrap().is_none());
        assert!(lines.next().is_none());
        let why = failure.lock().unwrap().clone().unwrap().to_string();
        assert!(
            why.contains("endless: line 1 goes on for more than"),
            "{why}"
        );
        assert!(why.contains("not JSON Lines"), "{why}");
        // Ordinary lines: CRLF and LF, a blank line, a last line without a break; a long
        // line that ends is skipped and the next one read.
        let long = "y".repeat(LINE_CAP.bytes as usize + 10);
        let text = format!("a\r\nb\n\n{long}\nc");
        let lines = LineReader::new(std::io::Cursor::new(text.into_bytes()), "x");
        let failure = lines.failure();
        let got: Vec<String> = lines
            .map(|l| l.unwrap_or_else(|e| format!("error: {e}")))
            .collect();
        assert_eq!(got.len(), 5);
        assert_eq!(got[..3], ["a", "b", ""]);
        assert!(got[3].starts_with("error: the line is longer than the limit"));
        assert_eq!(got[4], "c");
        assert!(failure.lock().unwrap().is_none());
    }

    #[test]
    fn threads_and_grid_depth_are_bounded() {
        assert!(check_threads(MAX_THREADS, "--threads").is_ok());
        let e = check_threads(MAX_THREADS + 1, "--threads").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("option `--threads` = 257: at most 256"),
            "{e}"
        );
        let field = |n: usize| format!("scenario{}", ".a".repeat(n - 1));
        let line = |n: usize| {
            format!(
                r#"{{"id":"g","grid":[{{"field":"{}","values":[1]}}]}}"#,
                field(n)
            )
        };
        assert!(ids(&line(MAX_GRID_PATH_SEGMENTS))[0].1.is_ok());
        let why = ids(&line(MAX_GRID_PATH_SEGMENTS + 1))[0]
            .1
            .clone()
            .unwrap_err();
        assert!(why.contains("is 33 fields deep: at most 32"), "{why}");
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
        // A wrong type names the option, in words (it named `options` and `usize`).
        let e = run_command(
            "probability",
            &sc,
            &serde_json::json!({"seeds": 2, "onsets": -1}),
            None,
            None,
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "option `options (onsets)` = -1: must be a whole number of onsets, 1 or more, in digits (no sign, fraction or exponent)"
        );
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
