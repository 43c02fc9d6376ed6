//! The WebAssembly door (wasm-bindgen): the functions of `docs/interface.md` taking and
//! returning plain JS objects through serde-wasm-bindgen, over exactly the functions the CLI
//! calls (`api`). Errors arrive as thrown JS `Error`s with the CLI's one-line message; a
//! panic (which must not happen) is turned into a console error by the panic hook instead of
//! a silent blank. Only this file knows about wasm types.
//! Depends on: wasm-bindgen, js-sys, serde-wasm-bindgen, `api`, `outputs`, `scenario`, `schema`,
//! `waves` (the unit conversions), `hull`, `plot`, `analysis` and `hydrostatics` (chart
//! inputs), `pressure` (the benchmark), `input` (the size caps of `limits()`).
//! Hull files the page registers (`registerHullFile`) live here, in the module's memory of
//! each worker: read through the command layer's `HullReader` and parsed once, the loaded
//! hull lent to the resolves of each call (`resolve::with_loaded_hull`).

use crate::api;
use crate::hull::Hull;
use crate::scenario::Scenario;
use std::cell::RefCell;
use std::sync::Arc;
use wasm_bindgen::prelude::*;

/// Hull files registered by the page (`registerHullFile`), by file name: a big mesh crosses
/// into a worker once as bytes instead of as text inside every scenario.
const MAX_HULL_FILES: usize = 2;

/// A registered hull file: its bytes and the hulls loaded from it (parsed and checked once
/// per load key, `Scenario::hull_load_key`: a sections file at each panel density).
struct HullFile {
    name: String,
    bytes: Vec<u8>,
    loaded: Vec<(String, Arc<Hull>)>,
}

/// Most hulls kept per registered file (load keys: the panel densities).
const MAX_LOADED_PER_FILE: usize = 3;

thread_local! {
    static HULL_FILES: RefCell<Vec<HullFile>> = const { RefCell::new(Vec::new()) };
}

/// `registerHullFile(name, bytes)`: keep a hull file's bytes (STL ASCII or binary, GDF,
/// .hull.json) under its file name; a scenario whose `hull` is that name then reads it from
/// here (the format by the name's extension, its size cap checked when read), parsed and
/// checked on first use and kept so: later calls on it do not parse it again. The latest
/// two are kept; registering a name again replaces its bytes (and drops its parsed hulls).
#[wasm_bindgen(js_name = registerHullFile)]
pub fn register_hull_file(name: &str, bytes: Vec<u8>) {
    HULL_FILES.with(|files| {
        let mut files = files.borrow_mut();
        files.retain(|f| f.name != name);
        files.push(HullFile {
            name: name.to_string(),
            bytes,
            loaded: Vec::new(),
        });
        let extra = files.len().saturating_sub(MAX_HULL_FILES);
        files.drain(..extra);
    });
}

/// Run `f` with the hull reader of the registered files when the scenario's hull is one of
/// them, the file's hull loaded once and lent to every resolve inside `f`
/// (`resolve::with_loaded_hull`); otherwise the hull is a built-in name or the file contents
/// themselves, as before.
fn with_hull<T>(
    s: &Scenario,
    f: impl FnOnce(api::HullReader) -> crate::Result<T>,
) -> Result<T, JsValue> {
    let Some(loaded) = loaded_hull(s)? else {
        return f(None).map_err(js_error);
    };
    // Borrowed (not mutably) while the command runs: its progress callbacks reach the page.
    HULL_FILES.with(|files| {
        let files = files.borrow();
        let read = |name: &str| -> crate::Result<Vec<u8>> {
            files
                .iter()
                .find(|f| f.name == name)
                .map(|f| f.bytes.clone())
                .ok_or_else(|| crate::Error::Io(format!("the hull file {name} is not loaded")))
        };
        crate::resolve::with_loaded_hull(loaded, || f(Some(&read))).map_err(js_error)
    })
}

/// The hull of the registered file the scenario names, loaded (parsed and checked) on its
/// first use at this load key and kept; `None` when the scenario names no registered file.
fn loaded_hull(s: &Scenario) -> Result<Option<crate::resolve::LoadedHull>, JsValue> {
    HULL_FILES.with(|files| {
        let mut files = files.borrow_mut();
        let Some(file) = files.iter_mut().find(|f| f.name == s.hull) else {
            return Ok(None);
        };
        let key = s.hull_load_key();
        let hull = match file.loaded.iter().find(|(k, _)| *k == key) {
            Some((_, h)) => Arc::clone(h),
            None => {
                let bytes = &file.bytes;
                let read = |_: &str| -> crate::Result<Vec<u8>> { Ok(bytes.clone()) };
                let h = Arc::new(s.load_hull(Some(&read)).map_err(js_error)?);
                file.loaded.push((key.clone(), Arc::clone(&h)));
                let extra = file.loaded.len().saturating_sub(MAX_LOADED_PER_FILE);
                file.loaded.drain(..extra);
                h
            }
        };
        Ok(Some(crate::resolve::LoadedHull {
            name: file.name.clone(),
            key,
            hull,
        }))
    })
}

/// Install the panic hook once (called by the page on load; harmless to call again).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn js_error(e: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&e.to_string()).into()
}

/// Serialize results as plain JS objects (maps as objects, not `Map`s).
fn to_js<T: serde::Serialize>(v: &T) -> Result<JsValue, JsValue> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_error)
}

/// Read a scenario object; `undefined`/`null` means `{}`. Goes through JSON text so that the
/// messages for unknown fields and wrong types are the CLI's.
fn scenario_from(value: JsValue) -> Result<Scenario, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(Scenario::default());
    }
    let text = js_sys::JSON::stringify(&value)
        .map_err(|_| js_error("scenario: not a JSON-serialisable object"))?;
    Scenario::from_json(&String::from(text)).map_err(js_error)
}

fn options_from<T: serde::de::DeserializeOwned + Default>(
    value: JsValue,
    what: &str,
) -> Result<T, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    let text = js_sys::JSON::stringify(&value)
        .map_err(|_| js_error(format!("{what}: not a JSON-serialisable object")))?;
    serde_json::from_str(&String::from(text)).map_err(|e| js_error(format!("{what}: {e}")))
}

/// `hydrostatics(scenario)`: the hydrostatic table at the free-floating equilibrium.
#[wasm_bindgen]
pub fn hydrostatics(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    to_js(&with_hull(&s, |read| api::hydrostatics(&s, read))?)
}

/// `gz(scenario, options)`: the still-water GZ curve; options `{heel_max_deg, heel_step_deg}`.
#[wasm_bindgen]
pub fn gz(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::GzRequest = options_from(options, "gz options")?;
    to_js(&with_hull(&s, |read| api::gz(&s, &o, read))?)
}

/// `heeling(scenario)`: the heeling lever and its static and dynamic angles.
#[wasm_bindgen]
pub fn heeling(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    to_js(&with_hull(&s, |read| api::heeling(&s, read))?)
}

/// `criteria(scenario, options)`: the rules' verdicts on the scenario's loading, as
/// `heelwave criteria`; options `{time_domain}` (false) as `--time-domain`.
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn criteria(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::CriteriaOptions = options_from(options, "criteria options")?;
    to_js(&api::criteria(&s, o.time_domain, None).map_err(js_error)?)
}

/// `simulate(scenario)`: the time-domain run (dynamic angle, max roll, series, …).
#[wasm_bindgen]
pub fn simulate(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    to_js(&with_hull(&s, |read| api::simulate(&s, read))?)
}

/// `benchWaveLoads(mesh, repeats)`: evaluate the lean wave pressure integral `repeats` times
/// on the benchmark case of `api::wave_integral_benchmark` (`mesh`: "coarse" or "fine") and
/// return the last heave force (N); `scripts/bench-wasm.mjs` times it.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = benchWaveLoads)]
pub fn bench_wave_loads(mesh: &str, repeats: u32) -> Result<f64, JsValue> {
    let density: crate::hull::MeshDensity =
        serde_json::from_value(mesh.into()).map_err(|e| js_error(format!("mesh: {e}")))?;
    let (ship, pose, wave, t) = api::wave_integral_benchmark(density).map_err(js_error)?;
    let mut ws = crate::pressure::Workspace::default();
    let mut f = 0.0;
    for _ in 0..repeats {
        f = crate::pressure::wave_loads(&ship.body, &pose, &wave, t, ship.rho * ship.g, &mut ws)
            .force
            .z;
    }
    Ok(f)
}

/// `simulateWith(scenario, options)`: `simulate` with options, `{ loads: true }` adding the
/// loads by origin at every sample.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = simulateWith)]
pub fn simulate_with(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::SimulateOptions = options_from(options, "simulate options")?;
    to_js(&with_hull(&s, |read| api::simulate_with(&s, read, o))?)
}

/// `sweep(scenario, options, onProgress)`: dynamic angle against crest position; options
/// `{from, to, step, full}` (x/Lpp; default 0:1:0.05, full runs); `onProgress(done, total)`
/// is called after each position when given.
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn sweep(
    scenario: JsValue,
    options: JsValue,
    on_progress: Option<js_sys::Function>,
) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::SweepRequest = options_from(options, "sweep options")?;
    let mut progress = progress_to(on_progress);
    to_js(&with_hull(&s, |read| {
        api::sweep(&s, &o, read, &mut progress)
    })?)
}

/// `probability(scenario, options, onProgress)`: in the scenario's irregular sea, the
/// dynamic angle of the moment switched on at random instants and the probability of
/// exceeding each threshold (`api::probability`); options `{onsets, seeds, record_s,
/// thresholds_deg, downflooding_deg, confidence}` (`downflooding_deg` null: the scenario's
/// `criteria.downflooding_angle_deg`, the output's `downflooding_source` says which);
/// `onProgress(done, total)` after each onset when given; `onRecord(k, fraction)` when given,
/// while realisation k (from 0) is simulated before its onsets (the share done, in
/// hundredths, then 1: `api::probability_watched`).
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn probability(
    scenario: JsValue,
    options: JsValue,
    on_progress: Option<js_sys::Function>,
    on_record: Option<js_sys::Function>,
) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::ProbabilityRequest = options_from(options, "probability options")?;
    let mut progress = progress_to(on_progress);
    let mut record = move |k: usize, fraction: f64| {
        if let Some(f) = &on_record {
            let _ = f.call2(
                &JsValue::NULL,
                &JsValue::from(k as u32),
                &JsValue::from(fraction),
            );
        }
    };
    to_js(&with_hull(&s, |read| {
        api::probability_watched(&s, &o, read, &mut progress, &mut record)
    })?)
}

/// `probabilityMerge(parts)`: the shares of a probability run split over workers (each a
/// `probability()` result with options `part: {index, count}`) as one result with the
/// whole run's numbers (`api::probability_merge`).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = probabilityMerge)]
pub fn probability_merge(parts: JsValue) -> Result<JsValue, JsValue> {
    let parts: Vec<crate::outputs::ProbabilityOut> = chart_input(parts, "probability shares")?;
    to_js(&api::probability_merge(&parts).map_err(js_error)?)
}

/// `rollStats(scenario, options, onProgress)`: roll maxima in the scenario's irregular sea
/// without the moment, their Rayleigh and Weibull fits and the most probable largest roll in
/// an hour (`api::roll_stats`); options `{seeds, record_s}`; `onProgress(done, total)` after
/// each seed when given.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = rollStats)]
pub fn roll_stats(
    scenario: JsValue,
    options: JsValue,
    on_progress: Option<js_sys::Function>,
) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: api::RollStatsRequest = options_from(options, "roll-stats options")?;
    let mut progress = progress_to(on_progress);
    to_js(&with_hull(&s, |read| {
        api::roll_stats(&s, &o, read, &mut progress)
    })?)
}

/// A progress callback `(done, total)` that calls the page's `onProgress` when it gave one.
fn progress_to(on_progress: Option<js_sys::Function>) -> impl FnMut(usize, usize) {
    move |done: usize, total: usize| {
        if let Some(f) = &on_progress {
            let _ = f.call2(
                &JsValue::NULL,
                &JsValue::from(done as u32),
                &JsValue::from(total as u32),
            );
        }
    }
}

/// `sweepPositions(scenario, positions, full, onProgress)`: the sweep at an explicit list of
/// crest positions (what one Web Worker of the page's pool runs): `api::sweep_at`, which
/// checks the positions, resolves the scenario and runs the start-up once.
#[wasm_bindgen(js_name = sweepPositions)]
pub fn sweep_positions(
    scenario: JsValue,
    positions: Vec<f64>,
    full: bool,
    on_progress: Option<js_sys::Function>,
) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let mut progress = progress_to(on_progress);
    to_js(&with_hull(&s, |read| {
        api::sweep_at(&s, &positions, full, read, &mut progress)
    })?)
}

/// The default scenario with every field spelt out (for the page's form).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = defaultScenario)]
pub fn default_scenario() -> Result<JsValue, JsValue> {
    to_js(&Scenario::default())
}

/// `schema()`: every scenario field with its path, kind, unit, range (`min`/`max` as
/// `{value, exclusive}` or null), whether it may be absent, its choices, default and a
/// one-line description (`Scenario::schema`; a list adds `items`, the fields of one entry),
/// as `{fields: [...]}`: what the page builds its form, its links and its checks from.
#[wasm_bindgen]
pub fn schema() -> Result<JsValue, JsValue> {
    #[derive(serde::Serialize)]
    struct Schema {
        fields: Vec<crate::schema::Field>,
    }
    to_js(&Schema {
        fields: Scenario::schema(),
    })
}

/// `optionDefaults()`: the defaults of the commands' options, `{sweep, gm_wave, gz, gz_wave,
/// omega, probability, roll_stats}` (crest positions from/to/step and full runs, heel
/// ranges, frequency range, onsets, seeds, record and confidence of the statistics).
#[wasm_bindgen(js_name = optionDefaults)]
pub fn option_defaults() -> Result<JsValue, JsValue> {
    #[derive(serde::Serialize)]
    struct Defaults {
        sweep: api::SweepRequest,
        gm_wave: api::GmWaveRequest,
        gz: api::GzRequest,
        gz_wave: api::GzRequest,
        omega: api::OmegaRange,
        probability: api::ProbabilityRequest,
        roll_stats: api::RollStatsRequest,
    }
    to_js(&Defaults {
        sweep: api::SweepRequest::default(),
        gm_wave: api::GmWaveRequest::default(),
        gz: api::GzRequest::default(),
        gz_wave: api::GzRequest::IN_WAVE,
        omega: api::OmegaRange::default(),
        probability: api::ProbabilityRequest::default(),
        roll_stats: api::RollStatsRequest::default(),
    })
}

/// `commandSeas()`: which seas each command runs in, `[{command, still_water, regular_wave,
/// sea_state}]` (`command_seas::COMMAND_SEAS`, the table the commands' own checks read): the
/// page disables a button whose command would refuse the sea chosen.
#[wasm_bindgen(js_name = commandSeas)]
pub fn command_seas() -> Result<JsValue, JsValue> {
    to_js(&crate::command_seas::COMMAND_SEAS)
}

/// `commands()`: the command table as data (`commands::TABLE`): `[{name, summary, options:
/// [{key, flag, kind, unit, description}], defaults, seas: {command, still_water,
/// regular_wave, sea_state}}]`, the commands the generic [`run`] takes, for the page's lists.
// Whole module only: the table holds every command, and its run functions would link every
// command into the page's first module (2.11 MB against 1.51 MB after wasm-opt).
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn commands() -> Result<JsValue, JsValue> {
    to_js(&crate::commands::table_data())
}

/// `run(command, scenario, options)`: any command of `commands()` on a scenario with its
/// options object (`undefined`/`null`: the defaults), the result as the batch line's `result`
/// and the command line's JSON; errors as the batch's (options named `options (KEY)`). The
/// named functions (`gz`, `simulate`, …) stay, the same commands.
// Whole module only: the table holds every command, and its run functions would link every
// command into the page's first module (2.11 MB against 1.51 MB after wasm-opt).
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn run(command: &str, scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o = match options_from::<serde_json::Value>(options, "options")? {
        serde_json::Value::Null => serde_json::Value::Object(Default::default()),
        o => o,
    };
    let result = with_hull(&s, |read| {
        crate::commands::run(
            command,
            &s,
            &o,
            &crate::commands::Context { read, shared: None },
        )
    })?;
    to_js(&result)
}

/// `crestPositions(options)`: the crest positions (x/Lpp) a sweep with options `{from, to,
/// step}` runs (default 0:1:0.05), checked as the sweep checks them.
#[wasm_bindgen(js_name = crestPositions)]
pub fn crest_positions(options: JsValue) -> Result<Vec<f64>, JsValue> {
    let o: api::SweepRequest = options_from(options, "sweep options")?;
    o.positions().map_err(js_error)
}

/// A size cap as the page reads it.
#[derive(serde::Serialize)]
struct Cap {
    bytes: u64,
    why: &'static str,
}

impl From<crate::input::SizeCap> for Cap {
    fn from(c: crate::input::SizeCap) -> Cap {
        Cap {
            bytes: c.bytes,
            why: c.why,
        }
    }
}

/// `limits()`: the core's input caps, for the page to check before it sends work:
/// `{decay_csv: {bytes, why, samples}, hull_file: {stl_ascii, stl_binary, gdf, json}}`
/// (each `{bytes, why}`).
#[wasm_bindgen]
pub fn limits() -> Result<JsValue, JsValue> {
    use crate::analysis::roll_decay;
    use crate::hull::{hull_file_cap, stl};
    #[derive(serde::Serialize)]
    struct DecayCsv {
        bytes: u64,
        why: &'static str,
        samples: usize,
    }
    #[derive(serde::Serialize)]
    struct HullFiles {
        stl_ascii: Cap,
        stl_binary: Cap,
        gdf: Cap,
        json: Cap,
    }
    #[derive(serde::Serialize)]
    struct Limits {
        decay_csv: DecayCsv,
        hull_file: HullFiles,
    }
    to_js(&Limits {
        decay_csv: DecayCsv {
            bytes: roll_decay::CSV_CAP.bytes,
            why: roll_decay::CSV_CAP.why,
            samples: roll_decay::MAX_SAMPLES,
        },
        hull_file: HullFiles {
            stl_ascii: hull_file_cap("hull.stl", b"solid").into(),
            stl_binary: stl::BINARY_CAP.into(),
            gdf: hull_file_cap("hull.gdf", b"").into(),
            json: hull_file_cap("hull.json", b"{").into(),
        },
    })
}

/// Gravity (m/s²) of a conversion: the given one, else the default water's.
fn gravity(g: Option<f64>) -> Result<f64, JsValue> {
    let g = g.unwrap_or(crate::scenario::Water::default().gravity_m_s2);
    crate::schema::GRAVITY.check(g).map_err(js_error)?;
    Ok(g)
}

/// A positive finite argument of a conversion, or an error naming it.
fn positive(name: &str, v: f64) -> Result<f64, JsValue> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(js_error(format!("{name} = {v}: must be a positive number")))
    }
}

/// `periodOfOmega(omega)`: period T = 2π/ω (s) of a frequency (rad/s).
#[wasm_bindgen(js_name = periodOfOmega)]
pub fn period_of_omega(omega: f64) -> Result<f64, JsValue> {
    Ok(crate::waves::period(positive("omega", omega)?))
}

/// `omegaOfPeriod(period)`: frequency ω = 2π/T (rad/s) of a period (s).
#[wasm_bindgen(js_name = omegaOfPeriod)]
pub fn omega_of_period(period: f64) -> Result<f64, JsValue> {
    Ok(crate::waves::period(positive("period", period)?))
}

/// `wavelengthOfOmega(omega, g)`: deep-water wave length λ = 2π g/ω² (m) of a frequency
/// (rad/s); `g` (m/s²) defaults to the scenario's default 9.81.
#[wasm_bindgen(js_name = wavelengthOfOmega)]
pub fn wavelength_of_omega(omega: f64, g: Option<f64>) -> Result<f64, JsValue> {
    Ok(crate::waves::wavelength(
        positive("omega", omega)?,
        gravity(g)?,
    ))
}

/// `omegaOfWavelength(length, g)`: deep-water frequency ω = √(2π g/λ) (rad/s) of a wave
/// length (m); `g` (m/s²) as for `wavelengthOfOmega`.
#[wasm_bindgen(js_name = omegaOfWavelength)]
pub fn omega_of_wavelength(length: f64, g: Option<f64>) -> Result<f64, JsValue> {
    Ok(crate::waves::omega_of_wavelength(
        positive("wave length", length)?,
        gravity(g)?,
    ))
}

/// `encounterFrequency(omega, speed, headingDeg, g)`: ω_e = |ω − k V cos μ| (rad/s) of a
/// wave of frequency ω (rad/s) and heading μ (deg: 180 head, 0 following) for a ship at
/// speed V (m/s); `g` (m/s²) as for `wavelengthOfOmega`.
#[wasm_bindgen(js_name = encounterFrequency)]
pub fn encounter_frequency(
    omega: f64,
    speed: f64,
    heading_deg: f64,
    g: Option<f64>,
) -> Result<f64, JsValue> {
    crate::schema::SPEED.check(speed).map_err(js_error)?;
    crate::schema::HEADING
        .check(heading_deg)
        .map_err(js_error)?;
    Ok(crate::waves::encounter_frequency(
        positive("omega", omega)?,
        speed,
        heading_deg.to_radians(),
        gravity(g)?,
    ))
}

/// Names of the built-in hulls.
#[wasm_bindgen(js_name = builtinHulls)]
pub fn builtin_hulls() -> Result<JsValue, JsValue> {
    to_js(&crate::hull::builtin_names())
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

fn canvas_area(
    canvas_id: &str,
) -> Result<
    plotters::drawing::DrawingArea<plotters_canvas::CanvasBackend, plotters::coord::Shift>,
    JsValue,
> {
    use plotters::prelude::IntoDrawingArea;
    let backend = plotters_canvas::CanvasBackend::new(canvas_id)
        .ok_or_else(|| js_error(format!("no <canvas id=\"{canvas_id}\"> in the page")))?;
    Ok(backend.into_drawing_area())
}

/// Draw the GZ curve (a `gz()` result) and, when given, the heeling lever (a `heeling()`
/// result) into the canvas with id `canvas_id`.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawGz)]
pub fn draw_gz(canvas_id: &str, gz: JsValue, heeling: JsValue) -> Result<(), JsValue> {
    let gz: crate::hydrostatics::GzCurve = serde_wasm_bindgen::from_value(gz).map_err(js_error)?;
    let h: Option<crate::hydrostatics::Heeling> = if heeling.is_undefined() || heeling.is_null() {
        None
    } else {
        Some(serde_wasm_bindgen::from_value(heeling).map_err(js_error)?)
    };
    crate::plot::draw_gz(&canvas_area(canvas_id)?, &gz, h.as_ref()).map_err(js_error)
}

// ---- The page's charts (issue 5): each draws into `<canvas id=canvas_id>` with the canvas's
// own pixel size; `scale` (default 1) multiplies text, margins and lines, and the page passes
// its device pixel ratio so the charts stay readable on phones and sharp on 2× screens. The
// inputs are the plain objects the other functions return, passed back as they are.

fn chart_style(scale: Option<f64>) -> crate::plot::Style {
    crate::plot::Style::new(scale.unwrap_or(1.0))
}

fn chart_input<T: serde::de::DeserializeOwned>(value: JsValue, what: &str) -> Result<T, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Err(js_error(format!("{what}: missing")));
    }
    serde_wasm_bindgen::from_value(value).map_err(|e| js_error(format!("{what}: {e}")))
}

/// `drawRoll(canvasId, simulation, scale)`: roll time history of a `simulate()` result with
/// the onset, the static angle and the dynamic-angle peak marked.
#[wasm_bindgen(js_name = drawRoll)]
pub fn draw_roll(canvas_id: &str, simulation: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let sim: crate::outputs::SimulationOut = chart_input(simulation, "simulation")?;
    crate::plot::draw_roll(&canvas_area(canvas_id)?, &sim, &chart_style(scale)).map_err(js_error)
}

/// `drawMotions(canvasId, simulation, scale)`: heave and pitch of a `simulate()` result.
#[wasm_bindgen(js_name = drawMotions)]
pub fn draw_motions(
    canvas_id: &str,
    simulation: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    let sim: crate::outputs::SimulationOut = chart_input(simulation, "simulation")?;
    crate::plot::draw_motions(&canvas_area(canvas_id)?, &sim, &chart_style(scale)).map_err(js_error)
}

/// `drawSweep(canvasId, runs, scale)`: dynamic angle against crest position for an array of
/// named runs `{name, crest_position[], dynamic_angle_deg[], capsized[],
/// energy_balance_dynamic_angle_deg}` (a `sweep()` result with a `name` added).
#[wasm_bindgen(js_name = drawSweep)]
pub fn draw_sweep(canvas_id: &str, runs: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let runs: Vec<crate::plot::SweepRun> = if runs.is_undefined() || runs.is_null() {
        Vec::new()
    } else {
        chart_input(runs, "sweep runs")?
    };
    crate::plot::draw_sweep(&canvas_area(canvas_id)?, &runs, &chart_style(scale)).map_err(js_error)
}

/// `drawWaveProfile(canvasId, simulation, hydrostatics, outline, scale)`: the wave along the
/// hull at the onset with the hull (a `hullOutline()` result floated at the `hydrostatics()`
/// drafts and moved by the heave and pitch at the onset) and the crest position.
#[wasm_bindgen(js_name = drawWaveProfile)]
pub fn draw_wave_profile(
    canvas_id: &str,
    simulation: JsValue,
    hydrostatics: JsValue,
    outline: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    let sim: crate::outputs::SimulationOut = chart_input(simulation, "simulation")?;
    let fl: crate::outputs::HydrostaticsOut = chart_input(hydrostatics, "hydrostatics")?;
    let ol: crate::plot::HullOutline = chart_input(outline, "hull outline")?;
    crate::plot::draw_wave_profile(
        &canvas_area(canvas_id)?,
        &sim,
        &fl,
        &ol,
        &chart_style(scale),
    )
    .map_err(js_error)
}

/// `drawGzStyled(canvasId, gz, heeling, scale)`: `drawGz` with the page's sizing and the
/// legend below the plot; with `heeling()`'s `lever_curve` the lever is drawn as it varies
/// with heel.
#[wasm_bindgen(js_name = drawGzStyled)]
pub fn draw_gz_styled(
    canvas_id: &str,
    gz: JsValue,
    heeling: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    let gz: crate::hydrostatics::GzCurve = chart_input(gz, "gz")?;
    // `heeling()`'s output: the lever and its angles, and its `lever_curve` when there.
    #[derive(serde::Deserialize)]
    struct HeelingInput {
        #[serde(flatten)]
        heeling: crate::hydrostatics::Heeling,
        #[serde(default)]
        lever_curve: Option<crate::outputs::LeverCurveOut>,
    }
    let h: Option<HeelingInput> = if heeling.is_undefined() || heeling.is_null() {
        None
    } else {
        Some(chart_input(heeling, "heeling")?)
    };
    crate::plot::draw_gz_with_lever(
        &canvas_area(canvas_id)?,
        &gz,
        h.as_ref().map(|h| &h.heeling),
        h.as_ref().and_then(|h| h.lever_curve.as_ref()),
        &chart_style(scale),
    )
    .map_err(js_error)
}

/// `hullOutline(scenario)`: the side outline of the scenario's hull (keel and deck lines at
/// 81 stations), its name, Lpp, AP, depth, panels and the design loading its file carries
/// (`particulars`, null for a bare mesh): what the wave-profile chart draws and what the
/// page's form shows as the hull's own values.
#[wasm_bindgen(js_name = hullOutline)]
pub fn hull_outline(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let hull = with_hull(&s, |read| s.load_hull(read))?;
    to_js(&crate::plot::hull_outline(&hull, 81))
}

// ---- The paper's analyses (issue 6 item 7): the functions of `api` and their charts
// (`plot::analysis_charts`), each chart reading back the plain object its function returns.

/// `gmWave(scenario, options)`: quasi-static GM in the scenario's wave against the crest
/// position; options `{from, to, step}` (x/Lpp; default 0:1:0.05).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = gmWave)]
pub fn gm_wave(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    // `pressure` ("hydrostatic", the default, or "stretched") beside the crest range.
    let mut v: serde_json::Value = options_from(options, "gm-wave options")?;
    let pressure = take_pressure(&mut v, "gm-wave options")?;
    let o: api::GmWaveRequest = if v.is_null() {
        api::GmWaveRequest::default()
    } else {
        serde_json::from_value(v).map_err(|e| js_error(format!("gm-wave options: {e}")))?
    };
    to_js(&with_hull(&s, |read| {
        api::gm_wave_with(&s, &o, pressure, read)
    })?)
}

/// Take the `pressure` option ("hydrostatic", the default, or "stretched") out of an options
/// object.
#[cfg(feature = "extras")]
fn take_pressure(
    v: &mut serde_json::Value,
    what: &str,
) -> Result<crate::analysis::gm_wave::WavePressure, JsValue> {
    match v.as_object_mut().and_then(|o| o.remove("pressure")) {
        None | Some(serde_json::Value::Null) => {
            Ok(crate::analysis::gm_wave::WavePressure::Hydrostatic)
        }
        Some(p) => {
            serde_json::from_value(p).map_err(|e| js_error(format!("{what}: pressure: {e}")))
        }
    }
}

/// `estimateCost(command, scenario, options)`: what a command would cost on a scenario with
/// its options, without running it (`api::estimate`): `{command, seconds, limit_s,
/// within_limit, panels, pressure_integrals, evaluations, runs, simulated_s,
/// shortest_period_s, frequencies, strip_solves, fields}`. The page asks before it runs a
/// linked case; a command whose estimate is not `within_limit` refuses to run.
#[wasm_bindgen(js_name = estimateCost)]
pub fn estimate_cost(
    command: &str,
    scenario: JsValue,
    options: JsValue,
) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let o: serde_json::Value = options_from(options, "options")?;
    to_js(&with_hull(&s, |read| api::estimate(command, &s, &o, read))?)
}

/// `meshFigures(scenario)`: the mesh of the scenario's hull and how it floats at the
/// scenario's loading (`api::mesh_figures`): `{panels, mesh_stations, enclosed_volume_m3,
/// loading, draft_m, gmt_m, gz_30_m}`.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = meshFigures)]
pub fn mesh_figures(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    to_js(&with_hull(&s, |read| api::mesh_figures(&s, read))?)
}

/// `meshComparison(scenario)`: an imported mesh as it is (`full`) against the time-domain
/// mesh of the scenario's `mesh_stations` and `mesh` (`coarse`), both at the loading the full
/// mesh floats (the scenario's, completed on the full mesh): `{full, coarse}`, each as
/// `meshFigures`. Each mesh is loaded once and kept (`registerHullFile`).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = meshComparison)]
pub fn mesh_comparison(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let full_case = Scenario {
        mesh_stations: None,
        ..s.clone()
    };
    let full = with_hull(&full_case, |read| api::mesh_figures(&full_case, read))?;
    let coarse_case = Scenario {
        loading: full.loading.clone(),
        ..s
    };
    let coarse = with_hull(&coarse_case, |read| api::mesh_figures(&coarse_case, read))?;
    to_js(&crate::outputs::MeshComparison { full, coarse })
}

/// `spectrum(scenario)`: simulate the scenario and return the amplitude spectrum of the roll
/// after the onset, its peaks, the natural roll and the encounter frequencies.
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn spectrum(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    to_js(&with_hull(&s, |read| api::spectrum(&s, read))?)
}

/// `mathieu(scenario, options)`: the Ince–Strutt chart (101 × 41 grid) and the ship's
/// operating point with its verdict; options `{pressure}` (of the GM in the wave:
/// "hydrostatic", the default, or "stretched"), said in the result's `pressure`.
#[cfg(feature = "extras")]
#[wasm_bindgen]
pub fn mathieu(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let s = scenario_from(scenario)?;
    let mut v: serde_json::Value = options_from(options, "mathieu options")?;
    let pressure = take_pressure(&mut v, "mathieu options")?;
    if let Some(extra) = v.as_object().and_then(|o| o.keys().next()) {
        return Err(js_error(format!(
            "mathieu options: unknown field `{}`, expected `pressure`",
            crate::error::user_text(extra)
        )));
    }
    to_js(&with_hull(&s, |read| {
        api::mathieu_with(&s, pressure, read)
    })?)
}

/// `decayFit(csvText)`: α, β, the period and the residual fitted to a roll-decay record
/// (CSV of t s, roll deg).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = decayFit)]
pub fn decay_fit(csv_text: &str) -> Result<JsValue, JsValue> {
    to_js(&api::decay_fit(csv_text).map_err(js_error)?)
}

/// `drawGmWave(canvasId, gmWave, scale)`: GM against crest position of a `gmWave()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawGmWave)]
pub fn draw_gm_wave(canvas_id: &str, gm: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::analysis::gm_wave::GmInWave = chart_input(gm, "gm-wave")?;
    crate::plot::analysis_charts::draw_gm_wave(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawSpectrum(canvasId, spectrum, scale)`: the roll spectrum of a `spectrum()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawSpectrum)]
pub fn draw_spectrum(canvas_id: &str, spec: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::outputs::SpectrumOut = chart_input(spec, "spectrum")?;
    crate::plot::analysis_charts::draw_spectrum(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawMathieu(canvasId, mathieu, scale)`: the Ince–Strutt chart of a `mathieu()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawMathieu)]
pub fn draw_mathieu(canvas_id: &str, m: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::outputs::MathieuOut = chart_input(m, "mathieu")?;
    crate::plot::analysis_charts::draw_mathieu(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawDecayFit(canvasId, csvText, fit, scale)`: the decay record of the CSV text with the
/// extrema and the fitted decay of a `decayFit()` result (the record alone when `fit` is
/// null).
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawDecayFit)]
pub fn draw_decay_fit(
    canvas_id: &str,
    csv_text: &str,
    fit: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    use crate::plot::analysis_charts::{draw_decay, DecayFitView, DecayRecord};
    let record = DecayRecord::from_csv(csv_text).map_err(js_error)?;
    let f: Option<DecayFitView> = if fit.is_undefined() || fit.is_null() {
        None
    } else {
        Some(chart_input(fit, "decay fit")?)
    };
    draw_decay(
        &canvas_area(canvas_id)?,
        &record,
        f.as_ref(),
        &chart_style(scale),
    )
    .map_err(js_error)
}

/// `drawSeaRecord(canvasId, simulation, scale)`: the sea's elevation at G and the roll over
/// the whole run of a `simulate()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawSeaRecord)]
pub fn draw_sea_record(
    canvas_id: &str,
    simulation: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    let sim: crate::outputs::SimulationOut = chart_input(simulation, "simulation")?;
    crate::plot::sea_charts::draw_sea_record(&canvas_area(canvas_id)?, &sim, &chart_style(scale))
        .map_err(js_error)
}

/// `drawAngleHistogram(canvasId, probability, scale)`: the histogram of the dynamic angle
/// of a `probability()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawAngleHistogram)]
pub fn draw_angle_histogram(
    canvas_id: &str,
    p: JsValue,
    scale: Option<f64>,
) -> Result<(), JsValue> {
    let v: crate::outputs::ProbabilityOut = chart_input(p, "probability")?;
    crate::plot::sea_charts::draw_angle_histogram(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawExceedance(canvasId, probability, scale)`: P(angle > x) with its confidence band and
/// the thresholds of a `probability()` result.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawExceedance)]
pub fn draw_exceedance(canvas_id: &str, p: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::outputs::ProbabilityOut = chart_input(p, "probability")?;
    crate::plot::sea_charts::draw_exceedance(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawConvergence(canvasId, probability, scale)`: the estimates of a `probability()`
/// result against the number of samples.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawConvergence)]
pub fn draw_convergence(canvas_id: &str, p: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::outputs::ProbabilityOut = chart_input(p, "probability")?;
    crate::plot::sea_charts::draw_convergence(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `drawRollMaxima(canvasId, rollStats, scale)`: the roll maxima of a `rollStats()` result
/// as P(maximum > x) on a log scale, with the fitted Rayleigh and Weibull curves and the
/// largest roll in an hour of each.
#[cfg(feature = "extras")]
#[wasm_bindgen(js_name = drawRollMaxima)]
pub fn draw_roll_maxima(canvas_id: &str, r: JsValue, scale: Option<f64>) -> Result<(), JsValue> {
    let v: crate::outputs::RollStatsOut = chart_input(r, "roll statistics")?;
    crate::plot::sea_charts::draw_roll_maxima(&canvas_area(canvas_id)?, &v, &chart_style(scale))
        .map_err(js_error)
}

/// `seaFigures(scenario)`: the figures the page states under the sea-state fields, from the
/// core rather than a copy of its formulas: for a spectrum its significant height Hs (m), peak
/// period Tp (s; converted from Tz by the spectrum's moment ratio when Tz is given), peak
/// frequency ωp = 2π/Tp (rad/s) and deep-water peak wave length λp = 2πg/ωp² (m) under the
/// scenario's gravity; for explicit components the Hs = 4√m0 of the components (m) and the
/// others null. The sea state's own errors (`sea_state.*`) otherwise.
#[wasm_bindgen(js_name = seaFigures)]
pub fn sea_figures(scenario: JsValue) -> Result<JsValue, JsValue> {
    #[derive(serde::Serialize)]
    struct SeaFigures {
        hs_m: f64,
        tp_s: Option<f64>,
        omega_p_rad_s: Option<f64>,
        lambda_p_m: Option<f64>,
    }
    let s = scenario_from(scenario)?;
    let Some(sea) = s.sea_state.as_ref() else {
        return Err(js_error("seaFigures: the scenario has no sea_state"));
    };
    let g = s.water.gravity_m_s2;
    let out = match sea.spectrum().map_err(js_error)? {
        Some(spectrum) => {
            let wp = spectrum.peak_frequency();
            SeaFigures {
                hs_m: spectrum.hs(),
                tp_s: Some(spectrum.tp()),
                omega_p_rad_s: Some(wp),
                lambda_p_m: Some(crate::waves::wavelength(wp, g)),
            }
        }
        None => SeaFigures {
            hs_m: sea.resolve(g).map_err(js_error)?.hs(),
            tp_s: None,
            omega_p_rad_s: None,
            lambda_p_m: None,
        },
    };
    to_js(&out)
}

/// `criteriaChart(criteria, fromDeg, toDeg, lever)`: the data of the criteria card's GZ
/// chart, read on the core's own curve (the spline of `criteria::curve::RightingCurve`
/// through the result's 1° free-surface corrected samples, as the rules read it) rather than
/// an interpolation in the page. `criteria` is a `criteria()` result; the chart spans
/// `fromDeg`..`toDeg` (deg; the curve is odd about upright). Returns, as [heel_deg, value]
/// points: `curve` (GZ, m, every 0.5°); for the weather criterion `area_a` (lw2 above GZ, from
/// the roll back φ0 − φ1 to the gust's intercept) and `area_b` (GZ above lw2, from that
/// intercept to φ2), each closed along lw2; and `lever` (m, every 1° from upright or
/// `fromDeg`), the heeling cause's lever table `lever` ({heel_deg, lever_m}, the
/// `heeling()` output's `lever_curve`) by the core's table rule, when given.
#[wasm_bindgen(js_name = criteriaChart)]
pub fn criteria_chart(
    criteria: JsValue,
    from_deg: f64,
    to_deg: f64,
    lever: JsValue,
) -> Result<JsValue, JsValue> {
    use crate::criteria::curve::RightingCurve;
    #[derive(serde::Deserialize)]
    struct Weather {
        lw2_m: f64,
        phi0_deg: Option<f64>,
        phi1_deg: Option<f64>,
        roll_back_heel_deg: Option<f64>,
        gust_intercept_deg: Option<f64>,
        phi2_deg: f64,
    }
    #[derive(serde::Deserialize)]
    struct Criteria {
        curve: crate::criteria::CriteriaCurve,
        weather: Option<Weather>,
    }
    #[derive(serde::Deserialize)]
    struct Lever {
        heel_deg: Vec<f64>,
        lever_m: Vec<f64>,
    }
    #[derive(serde::Serialize)]
    struct Chart {
        curve: Vec<(f64, f64)>,
        area_a: Vec<(f64, f64)>,
        area_b: Vec<(f64, f64)>,
        lever: Vec<(f64, f64)>,
    }
    let c: Criteria = serde_wasm_bindgen::from_value(criteria)
        .map_err(|e| js_error(format!("criteriaChart: not a criteria result ({e})")))?;
    let n = c.curve.heel_deg.len().min(c.curve.gz_m.len());
    if n < 2 || !(from_deg.is_finite() && to_deg.is_finite() && to_deg > from_deg) {
        return Err(js_error(
            "criteriaChart: needs a curve of at least two points and fromDeg < toDeg",
        ));
    }
    let heel: Vec<f64> = c.curve.heel_deg[..n]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let rc = RightingCurve::from_samples(heel, c.curve.gz_m[..n].to_vec(), 0.0, None, None);
    let top = rc.max_heel().to_degrees();
    // GZ (m) at heel `deg` (deg), held at the curve's last sample beyond it.
    let gz = |deg: f64| rc.gz(deg.clamp(-top, top).to_radians());
    // Heels from `a` to `b` every `step` degrees, with both ends.
    let between = |a: f64, b: f64, step: f64| {
        let mut xs = vec![a];
        let mut p = (a / step).floor() * step + step;
        while p < b - 1e-9 {
            xs.push(p);
            p += step;
        }
        xs.push(b);
        xs
    };
    let curve = between(from_deg, to_deg, 0.5)
        .into_iter()
        .map(|p| (p, gz(p)))
        .collect();
    let area = |a: Option<f64>, b: Option<f64>, lw2: f64| match (a, b) {
        (Some(a), Some(b)) if b > a => {
            let mut pts: Vec<(f64, f64)> =
                between(a, b, 0.5).into_iter().map(|p| (p, gz(p))).collect();
            pts.push((b, lw2));
            pts.push((a, lw2));
            pts
        }
        _ => Vec::new(),
    };
    let (area_a, area_b) = match &c.weather {
        Some(w) => {
            let back = w.roll_back_heel_deg.or(match (w.phi0_deg, w.phi1_deg) {
                (Some(p0), Some(p1)) => Some(p0 - p1),
                _ => None,
            });
            (
                area(back, w.gust_intercept_deg, w.lw2_m),
                area(w.gust_intercept_deg, Some(w.phi2_deg), w.lw2_m),
            )
        }
        None => (Vec::new(), Vec::new()),
    };
    let lever = if lever.is_undefined() || lever.is_null() {
        Vec::new()
    } else {
        let l: Lever = serde_wasm_bindgen::from_value(lever)
            .map_err(|e| js_error(format!("criteriaChart: not a lever curve ({e})")))?;
        if l.heel_deg.is_empty() || l.lever_m.is_empty() {
            Vec::new()
        } else {
            between(from_deg.max(0.0), to_deg, 1.0)
                .into_iter()
                .map(|p| {
                    (
                        p,
                        crate::heeling_causes::table_lever(&l.heel_deg, &l.lever_m, p),
                    )
                })
                .collect()
        }
    };
    to_js(&Chart {
        curve,
        area_a,
        area_b,
        lever,
    })
}
