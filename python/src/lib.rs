//! `heelwave._native`: the Python door onto the heelwave crate, as thin as the command line.
//! Scenarios, options and results cross as JSON text (the schema of `docs/interface.md`);
//! the Python side (`py/heelwave/__init__.py`) turns dicts into that text and results into
//! dicts with NumPy arrays. Every command runs through `heelwave::batch::run_command`, the
//! function `heelwave batch` runs each case with, so Python, the batch and the command line
//! give the same numbers; errors raise `HeelwaveError` with the core's one-line message.
//! The GIL is released while the core computes, so Python threads (and Dask's threaded
//! workers) run cases side by side.
//! Depends on: pyo3, serde_json, the `heelwave` crate (`batch`, `setup`, `hull`).

use heelwave::batch::{self, BatchOptions};
use heelwave::scenario::Scenario;
use heelwave::setup::SharedSetup;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    _native,
    HeelwaveError,
    PyValueError,
    "Bad input or a case heelwave cannot run; the message is the command line's."
);

/// Files named in scenarios are read from disk, as the command line reads them.
fn read_file(path: &str) -> heelwave::Result<Vec<u8>> {
    heelwave::hull::read_hull_file(path)
}

fn error(e: heelwave::Error) -> PyErr {
    HeelwaveError::new_err(e.to_string())
}

/// Run a command on a scenario: the result as compact JSON text.
fn run_json(
    command: &str,
    scenario: &str,
    options: &str,
    shared: Option<&SharedSetup>,
) -> heelwave::Result<String> {
    let scenario = Scenario::from_json(scenario)?;
    let options: serde_json::Value = if options.trim().is_empty() {
        serde_json::json!({})
    } else {
        serde_json::from_str(options)
            .map_err(|e| heelwave::Error::option("options", "…", e.to_string()))?
    };
    let reader: &dyn Fn(&str) -> heelwave::Result<Vec<u8>> = &read_file;
    let value = batch::run_command(command, &scenario, &options, Some(reader), shared)?;
    serde_json::to_string(&value).map_err(|e| heelwave::Error::Io(e.to_string()))
}

/// run(command, scenario_json, options_json) -> result_json
///
/// Run one command of the command table (`commands()`: `hydrostatics`, `gz`, `heeling`,
/// `simulate`, `sweep`, `gm-wave`, `gz-wave`, `coefficients`, `rao`, `spectrum`, `mathieu`,
/// `probability`, `roll-stats`, `criteria`) on a scenario with its options,
/// both JSON text; the set-up is computed for this case alone, as the command line does.
#[pyfunction]
fn run(py: Python<'_>, command: &str, scenario: &str, options: &str) -> PyResult<String> {
    let (c, s, o) = (
        command.to_string(),
        scenario.to_string(),
        options.to_string(),
    );
    py.detach(move || run_json(&c, &s, &o, None)).map_err(error)
}

/// Run JSON Lines (`heelwave batch`'s format) on `threads` threads (0: every core), with the
/// set-up shared through `setup` when `share`; the output lines in input order.
fn run_lines(
    py: Python<'_>,
    lines: Vec<String>,
    threads: usize,
    share: bool,
    setup: &SharedSetup,
) -> PyResult<Vec<String>> {
    let options = BatchOptions {
        threads,
        share_setup: share,
        ..BatchOptions::default()
    };
    py.detach(move || {
        let mut out = Vec::with_capacity(lines.len());
        let reader: &(dyn Fn(&str) -> heelwave::Result<Vec<u8>> + Sync) = &read_file;
        batch::run_with(
            lines.into_iter().map(Ok),
            &options,
            Some(reader),
            setup,
            &mut |line: &str| {
                out.push(line.to_string());
                Ok(())
            },
        )
        .map(|_| out)
    })
    .map_err(error)
}

/// batch(lines, threads=0, share_setup=True) -> output lines
///
/// Run JSON Lines of cases (each an `id`, `command`, `scenario`, `options`, or a `grid`) as
/// `heelwave batch` does, on `threads` threads (0: every core); one output line per case in
/// input order. Cases with the same hull and loading share their set-up within the call.
#[pyfunction]
#[pyo3(signature = (lines, threads=0, share_setup=true))]
fn run_batch(
    py: Python<'_>,
    lines: Vec<String>,
    threads: usize,
    share_setup: bool,
) -> PyResult<Vec<String>> {
    run_lines(py, lines, threads, share_setup, &SharedSetup::new())
}

/// expand(line) -> case lines
///
/// The cases of one batch line (a grid expands into every combination, ids `ID/0`, `ID/1`,
/// …, labels in `set`), each as a batch line of its own; a line that cannot be read raises
/// `HeelwaveError` saying why. For spreading a campaign over a cluster.
#[pyfunction]
fn expand(line: &str) -> PyResult<Vec<String>> {
    batch::cases_of_line(1, line)
        .map(|case| {
            let mut m = serde_json::Map::new();
            m.insert("id".into(), case.id.clone());
            if !case.command.is_empty() {
                m.insert("command".into(), case.command.clone().into());
            }
            match &case.body {
                Ok((scenario, options)) => {
                    m.insert("scenario".into(), scenario.clone());
                    m.insert("options".into(), options.clone());
                }
                Err(why) => {
                    return Err(HeelwaveError::new_err(why.clone()));
                }
            }
            if let Some(set) = &case.set {
                m.insert("set".into(), serde_json::Value::Object(set.clone()));
            }
            serde_json::to_string(&m).map_err(|e| HeelwaveError::new_err(e.to_string()))
        })
        .collect()
}

/// A campaign session: the set-up (still-water statics, coefficient sources, coefficients at
/// each encounter frequency) shared by every case run through it, for as long as it lives;
/// files are read once per session. The numbers are those of a fresh run.
#[pyclass(frozen)]
struct Session {
    setup: SharedSetup,
}

#[pymethods]
impl Session {
    #[new]
    fn new() -> Self {
        Session {
            setup: SharedSetup::new(),
        }
    }

    /// run(command, scenario_json, options_json) -> result_json, with the shared set-up.
    fn run(
        &self,
        py: Python<'_>,
        command: &str,
        scenario: &str,
        options: &str,
    ) -> PyResult<String> {
        let (c, s, o) = (
            command.to_string(),
            scenario.to_string(),
            options.to_string(),
        );
        let setup = &self.setup;
        py.detach(move || run_json(&c, &s, &o, Some(setup)))
            .map_err(error)
    }

    /// batch(lines, threads=0) -> output lines, with the shared set-up.
    #[pyo3(signature = (lines, threads=0))]
    fn batch(&self, py: Python<'_>, lines: Vec<String>, threads: usize) -> PyResult<Vec<String>> {
        run_lines(py, lines, threads, true, &self.setup)
    }

    /// How many set-up entries the session holds, as JSON: files, statics, sources,
    /// coefficients.
    fn counts(&self) -> String {
        serde_json::to_string(&self.setup.counts()).unwrap_or_default()
    }
}

/// The crate version.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The commands `run` and the batch lines accept.
#[pyfunction]
fn commands() -> Vec<&'static str> {
    batch::COMMANDS.to_vec()
}

/// The extension module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("HeelwaveError", m.py().get_type::<HeelwaveError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(run_batch, m)?)?;
    m.add_function(wrap_pyfunction!(expand, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(commands, m)?)?;
    m.add_class::<Session>()?;
    Ok(())
}
