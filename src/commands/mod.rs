//! The command table: one entry per scenario command with its name, summary, options (name,
//! type, unit, default, the command line's flag and the wasm/batch key), the seas it runs in
//! (`command_seas`), its run function over a scenario, an options object and a [`Context`]
//! (the file reader, the campaign's shared set-up); and beside it, in the same order, each
//! command's price ([`PRICES`]): the work budget's estimate of the run its options give, read
//! by the same function as the run's (`api::estimate`, the page's `estimateCost`, prices
//! through it; a table of its own so that pricing links no command's run). The batch dispatcher
//! (`batch::run_command`, and through it the Python package's `run` and `commands()`), the
//! WebAssembly door's generic `run(command, scenario, options)` and its `commands()` list are
//! made from it, so a command added here runs through each of them.
//! The command line's scenario subcommands (`src/bin/heelwave.rs`) are made from it too: an
//! option's flag, its kind, unit, description and default give the subcommand's argument.
//! Depends on: `api` (the commands, and `api::price` their prices), `requests` (their
//! options), `analysis::gm_wave` (the pressure's names), `budget`, `resolve` and `inputs` (an
//! estimate's inputs), `command_seas`, `scenario`, `setup`, `error`, serde_json.

use crate::analysis::gm_wave::WavePressure;
use crate::api::{self, price, HullReader};
use crate::budget::Estimate;
use crate::command_seas::{self, CommandSeas};
use crate::inputs::Inputs;
use crate::requests::{
    CriteriaOptions, GzRequest, OmegaRange, SimulateOptions, SweepRequest, GZ_LIMITS,
};
use crate::scenario::Scenario;
use crate::setup::SharedSetup;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// What a command runs with besides its scenario and options.
#[derive(Clone, Copy, Default)]
pub struct Context<'a> {
    /// Reads the files a scenario names (`None`: the scenario carries its hull's contents).
    pub read: HullReader<'a>,
    /// The set-up shared with other cases of a campaign (`None`: computed for this case).
    pub shared: Option<&'a SharedSetup>,
}

/// What an option holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum OptionKind {
    /// A number in the option's unit.
    Number,
    /// A whole number.
    Integer,
    /// `true` or `false`.
    Boolean,
    /// A list of numbers.
    Numbers,
    /// Text (one of the choices the description names).
    Text,
}

/// One option of a command.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OptionSpec {
    /// Its key in a batch line's `options` and in the WebAssembly functions' options.
    pub key: &'static str,
    /// The command line's flag (`""`: the command line does not take it).
    pub flag: &'static str,
    /// What it holds.
    pub kind: OptionKind,
    /// Unit of a number (`""` for a pure number, a boolean or text).
    pub unit: &'static str,
    /// One line for the user, with the allowed range where it has one.
    pub description: &'static str,
    /// The flag sets a boolean option to `false` (`--first-swing` is `full: false`).
    #[serde(skip_serializing_if = "is_false")]
    pub negated: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// One scenario command.
#[derive(Clone, Copy)]
pub struct Command {
    /// Its name, as the command line, a batch line and `estimateCost` spell it.
    pub name: &'static str,
    /// One line for the user.
    pub summary: &'static str,
    /// Its options (their defaults: [`Command::defaults`]).
    pub options: &'static [OptionSpec],
    /// The options object with every default (`{}` for a command without options).
    pub defaults: fn() -> Value,
    /// Run it: the result as the JSON value the command line prints.
    pub run: fn(&Scenario, &Value, &Context) -> Result<Value>,
}

/// What a command would cost (the work budget) with the same options as its `run`, read and
/// checked as `run` reads them, without computing it ([`api::estimate`]).
pub type Price = fn(&Scenario, &Value, &Context) -> Result<Estimate>;

// The prices are a table of their own, in the order of [`TABLE`], not a field of
// [`Command`]: the page's first WebAssembly module prices every command (`estimateCost`) but
// runs only a few, and a table holding both would link every command's run into it. The test
// `every_command_has_its_price` holds the two tables to the same names.

impl Command {
    /// The seas it runs in (`command_seas`'s table).
    pub fn seas(&self) -> Option<&'static CommandSeas> {
        command_seas::of(self.name)
    }

    /// Whether its result has columns the command line's `--csv` writes (`false`: JSON
    /// only, [`JSON_ONLY`]).
    pub fn csv(&self) -> bool {
        !JSON_ONLY.contains(&self.name)
    }
}

/// The commands whose result is not columns (a grid, rows of verdicts): the command line
/// refuses their `--csv`.
pub const JSON_ONLY: &[&str] = &["mathieu", "criteria"];

/// The options object of a command merged over its defaults, read into its request type
/// (unknown option names are refused; errors name `options`).
fn options_of<T: Serialize + for<'de> Deserialize<'de>>(defaults: T, given: &Value) -> Result<T> {
    let base = serde_json::to_value(defaults).map_err(|e| Error::Io(e.to_string()))?;
    let mut merged = base.clone();
    if let (Value::Object(m), Value::Object(g)) = (&mut merged, given) {
        for (k, v) in g {
            m.insert(k.clone(), v.clone());
        }
    }
    serde_json::from_value(merged).map_err(|e| {
        // Name the option that failed (serde's error has no path): the first given field
        // that fails alone over the defaults, and the Rust type said in words.
        let culprit = given.as_object().and_then(|g| {
            g.iter().find(|(k, v)| {
                let mut one = base.clone();
                if let Value::Object(m) = &mut one {
                    m.insert((*k).clone(), (*v).clone());
                }
                serde_json::from_value::<T>(one).is_err()
            })
        });
        let why = crate::error::quoted_user_text(&crate::error::serde_words(&e.to_string()));
        match culprit {
            // The whole-number options at the top of a request are counts (onsets, seeds):
            // said as such, not as the type that holds them.
            Some((k, v)) if base.get(k).is_some_and(Value::is_u64) => Error::option(
                &format!("options ({})", crate::error::user_text(k)),
                v,
                format!(
                    "must be a whole number of {}, 1 or more, in digits (no sign, fraction or exponent)",
                    crate::error::user_text(k)
                ),
            ),
            Some((k, v)) => {
                Error::option(&format!("options ({})", crate::error::user_text(k)), v, why)
            }
            None => Error::option("options", given, why),
        }
    })
}

/// Refuse options for a command that takes none.
fn no_options(command: &str, given: &Value) -> Result<()> {
    match given {
        Value::Object(m) if m.is_empty() => Ok(()),
        _ => Err(Error::option(
            "options",
            given,
            format!("{command} takes no options"),
        )),
    }
}

/// A result as JSON.
fn value<T: Serialize>(v: T) -> Result<Value> {
    serde_json::to_value(v).map_err(|e| Error::Io(format!("cannot write the result: {e}")))
}

/// An option's error, named as an option.
fn opt(e: Error) -> Error {
    e.for_option("options")
}

/// The defaults of a request type as JSON.
fn json_of<T: Serialize>(v: T) -> Value {
    serde_json::to_value(v).unwrap_or_else(|_| Value::Object(Default::default()))
}

fn none() -> Value {
    Value::Object(Default::default())
}

/// Options of `rao`: the frequencies and the time-domain check.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RaoOptions {
    from: f64,
    to: f64,
    step: f64,
    time_domain: bool,
}

impl Default for RaoOptions {
    fn default() -> Self {
        let d = OmegaRange::default();
        RaoOptions {
            from: d.from,
            to: d.to,
            step: d.step,
            time_domain: false,
        }
    }
}

/// The pressure on the hull in a wave of `gm-wave`, `gz-wave` and `mathieu`, by name
/// (`hydrostatic` or `stretched`).
fn pressure_of(name: &str) -> Result<WavePressure> {
    WavePressure::parse(name, "options (pressure)")
}

/// The `pressure` option's default.
const HYDROSTATIC: &str = "hydrostatic";

/// Options of `gm-wave`: the crest positions and the pressure.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct GmWaveOptions {
    from: f64,
    to: f64,
    step: f64,
    full: bool,
    pressure: String,
}

impl Default for GmWaveOptions {
    fn default() -> Self {
        let d = api::GmWaveRequest::default();
        GmWaveOptions {
            from: d.from,
            to: d.to,
            step: d.step,
            full: d.full,
            pressure: HYDROSTATIC.into(),
        }
    }
}

/// Options of `gz-wave`: the heel range and the pressure.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct GzWaveOptions {
    heel_max_deg: f64,
    heel_step_deg: f64,
    pressure: String,
}

impl Default for GzWaveOptions {
    fn default() -> Self {
        GzWaveOptions {
            heel_max_deg: GzRequest::IN_WAVE.heel_max_deg,
            heel_step_deg: GzRequest::IN_WAVE.heel_step_deg,
            pressure: HYDROSTATIC.into(),
        }
    }
}

/// Options of `mathieu`: the pressure of its GM in the wave.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct MathieuOptions {
    pressure: String,
}

impl Default for MathieuOptions {
    fn default() -> Self {
        MathieuOptions {
            pressure: HYDROSTATIC.into(),
        }
    }
}

// Each command reads its options once, in one function its run and its estimate share: the
// estimate prices the run the options give, with the same refusals (`api::price`).

/// The resolved inputs of a scenario, for an estimate.
fn inputs(s: &Scenario, c: &Context) -> Result<Inputs> {
    crate::resolve::resolve(s, c.read)
}

fn hydrostatics(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("hydrostatics", o)?;
    value(api::hydrostatics(s, c.read)?)
}

fn hydrostatics_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    no_options("hydrostatics", o)?;
    price::hydrostatics(&inputs(s, c)?)
}

/// `gz`'s heels, checked.
fn gz_options(o: &Value) -> Result<GzRequest> {
    let r: GzRequest = options_of(GzRequest::default(), o)?;
    r.check(GZ_LIMITS).map_err(opt)?;
    Ok(r)
}

fn gz(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r = gz_options(o)?;
    value(api::gz(s, &r, c.read)?)
}

fn gz_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let r = gz_options(o)?;
    price::gz(&inputs(s, c)?, &r)
}

/// `gz-wave`'s heels, checked, and its pressure.
fn gz_wave_options(o: &Value) -> Result<(GzRequest, WavePressure)> {
    let o: GzWaveOptions = options_of(GzWaveOptions::default(), o)?;
    let r = GzRequest {
        heel_max_deg: o.heel_max_deg,
        heel_step_deg: o.heel_step_deg,
    };
    r.check(api::GZ_WAVE_LIMITS).map_err(opt)?;
    Ok((r, pressure_of(&o.pressure)?))
}

fn gz_wave(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let (r, p) = gz_wave_options(o)?;
    value(api::gz_wave_with(s, &r, p, c.read)?)
}

fn gz_wave_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let (r, _) = gz_wave_options(o)?;
    price::gz_wave(&inputs(s, c)?, &r)
}

fn heeling(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("heeling", o)?;
    value(api::heeling_in(s, c.read, c.shared)?)
}

fn heeling_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    no_options("heeling", o)?;
    price::heeling(&inputs(s, c)?)
}

fn criteria(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: CriteriaOptions = options_of(CriteriaOptions::default(), o)?;
    value(api::criteria(s, r.time_domain, c.read)?)
}

fn criteria_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let r: CriteriaOptions = options_of(CriteriaOptions::default(), o)?;
    price::criteria(&inputs(s, c)?, r.time_domain)
}

fn simulate(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: SimulateOptions = options_of(SimulateOptions::default(), o)?;
    value(api::simulate_in(s, c.read, r, c.shared)?)
}

fn simulate_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let _: SimulateOptions = options_of(SimulateOptions::default(), o)?;
    price::simulate("simulate", &inputs(s, c)?)
}

/// `sweep`'s crest positions, checked.
fn sweep_options(o: &Value) -> Result<(SweepRequest, Vec<f64>)> {
    let r: SweepRequest = options_of(SweepRequest::default(), o)?;
    let positions = r.positions().map_err(opt)?;
    Ok((r, positions))
}

fn sweep(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let (r, _) = sweep_options(o)?;
    value(api::sweep_in(s, &r, c.read, &mut |_, _| {}, c.shared)?)
}

fn sweep_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let (r, positions) = sweep_options(o)?;
    price::sweep(&inputs(s, c)?, positions.len(), r.full)
}

/// `gm-wave`'s crest positions, checked, and its pressure.
fn gm_wave_options(o: &Value) -> Result<(SweepRequest, Vec<f64>, WavePressure)> {
    let o: GmWaveOptions = options_of(GmWaveOptions::default(), o)?;
    let r = SweepRequest {
        from: o.from,
        to: o.to,
        step: o.step,
        full: o.full,
    };
    let positions = r.positions().map_err(opt)?;
    Ok((r, positions, pressure_of(&o.pressure)?))
}

fn gm_wave(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let (r, _, p) = gm_wave_options(o)?;
    value(api::gm_wave_with(s, &r, p, c.read)?)
}

fn gm_wave_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let (_, positions, _) = gm_wave_options(o)?;
    price::gm_wave(&inputs(s, c)?, positions.len())
}

/// `coefficients`' frequencies, checked.
fn coefficients_options(o: &Value) -> Result<(OmegaRange, Vec<f64>)> {
    let r: OmegaRange = options_of(OmegaRange::default(), o)?;
    let omegas = r.values().map_err(opt)?;
    Ok((r, omegas))
}

fn coefficients(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let (r, _) = coefficients_options(o)?;
    value(api::coefficients(s, &r, c.read)?)
}

fn coefficients_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let (_, omegas) = coefficients_options(o)?;
    price::coefficients(&inputs(s, c)?, &omegas)
}

/// `rao`'s frequencies, checked, and its time-domain check.
fn rao_options(o: &Value) -> Result<(OmegaRange, Vec<f64>, bool)> {
    let o: RaoOptions = options_of(RaoOptions::default(), o)?;
    let r = OmegaRange {
        from: o.from,
        to: o.to,
        step: o.step,
    };
    let omegas = r.values().map_err(opt)?;
    Ok((r, omegas, o.time_domain))
}

fn rao(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let (r, _, time_domain) = rao_options(o)?;
    value(api::rao(s, &r, time_domain, c.read)?)
}

fn rao_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let (_, omegas, time_domain) = rao_options(o)?;
    price::rao(&inputs(s, c)?, &omegas, time_domain)
}

fn spectrum(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("spectrum", o)?;
    value(api::spectrum_in(s, c.read, c.shared)?)
}

fn spectrum_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    no_options("spectrum", o)?;
    price::simulate("spectrum", &inputs(s, c)?)
}

/// `mathieu`'s pressure.
fn mathieu_options(o: &Value) -> Result<WavePressure> {
    let o: MathieuOptions = options_of(MathieuOptions::default(), o)?;
    pressure_of(&o.pressure)
}

fn mathieu(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    value(api::mathieu_with(s, mathieu_options(o)?, c.read)?)
}

fn mathieu_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    mathieu_options(o)?;
    price::mathieu(&inputs(s, c)?)
}

// The statistics' options under the WebAssembly functions' names (`onsets`, `seeds`,
// `record_s`, `thresholds_deg`, `downflooding_deg`, `confidence`, `part`), checked first so an
// error names `options` and the field, as the command line names its flag.
fn probability_options(o: &Value) -> Result<api::ProbabilityRequest> {
    let r: api::ProbabilityRequest = options_of(api::ProbabilityRequest::default(), o)?;
    r.check().map_err(opt)?;
    Ok(r)
}

fn probability(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r = probability_options(o)?;
    value(api::probability(s, &r, c.read, &mut |_, _| {})?)
}

fn probability_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let r = probability_options(o)?;
    price::probability(&inputs(s, c)?, &r)
}

fn roll_stats_options(o: &Value) -> Result<api::RollStatsRequest> {
    let r: api::RollStatsRequest = options_of(api::RollStatsRequest::default(), o)?;
    r.check().map_err(opt)?;
    Ok(r)
}

fn roll_stats(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r = roll_stats_options(o)?;
    value(api::roll_stats(s, &r, c.read, &mut |_, _| {})?)
}

fn roll_stats_cost(s: &Scenario, o: &Value, c: &Context) -> Result<Estimate> {
    let r = roll_stats_options(o)?;
    price::roll_stats(&api::without_moment(&inputs(s, c)?), &r)
}

const fn option(
    key: &'static str,
    flag: &'static str,
    kind: OptionKind,
    unit: &'static str,
    description: &'static str,
) -> OptionSpec {
    OptionSpec {
        key,
        flag,
        kind,
        unit,
        description,
        negated: false,
    }
}

use OptionKind::{Boolean, Integer, Number, Numbers, Text};

const PRESSURE: OptionSpec = option(
    "pressure",
    "--pressure",
    Text,
    "",
    "pressure on the hull: `hydrostatic` below the local surface, or `stretched` (the time domain's, with the Smith effect)",
);

const HEEL_OPTIONS: &[OptionSpec] = &[
    option("heel_max_deg", "--heel-max", Number, "deg", "largest heel"),
    option("heel_step_deg", "--heel-step", Number, "deg", "heel step"),
];

const CREST_OPTIONS: &[OptionSpec] = &[
    option("from", "--crest", Number, "x/Lpp", "first crest position"),
    option("to", "--crest", Number, "x/Lpp", "last crest position"),
    option(
        "step",
        "--crest",
        Number,
        "x/Lpp",
        "step between crest positions",
    ),
];

const OMEGA_OPTIONS: &[OptionSpec] = &[
    option("from", "--omega", Number, "rad/s", "first wave frequency"),
    option("to", "--omega", Number, "rad/s", "last wave frequency"),
    option("step", "--omega", Number, "rad/s", "frequency step"),
];

/// Every scenario command, in the order the batch's error message and Python's `commands()`
/// list them. `decay-fit` (a CSV record, no scenario), `batch`, `make-hulls` and
/// `reproduce` are the command line's own and not in it.
pub const TABLE: &[Command] = &[
    Command {
        name: "hydrostatics",
        summary: "Free-floating equilibrium and the hydrostatic table",
        options: &[],
        defaults: none,
        run: hydrostatics,
    },
    Command {
        name: "gz",
        summary: "Still-water GZ curve with free sinkage and trim",
        options: HEEL_OPTIONS,
        defaults: || json_of(GzRequest::default()),
        run: gz,
    },
    Command {
        name: "heeling",
        summary: "Heeling lever (given or sized for the target dynamic angle) and its angles",
        options: &[],
        defaults: none,
        run: heeling,
    },
    Command {
        name: "simulate",
        summary: "Time-domain simulation: the roll response to the heeling moment",
        options: &[option(
            "loads",
            "--loads",
            Boolean,
            "",
            "also export the loads by origin at every output sample",
        )],
        defaults: || json_of(SimulateOptions::default()),
        run: simulate,
    },
    Command {
        name: "sweep",
        summary: "Dynamic angle against the crest position at the moment's onset",
        options: &[
            CREST_OPTIONS[0],
            CREST_OPTIONS[1],
            CREST_OPTIONS[2],
            OptionSpec {
                negated: true,
                ..option(
                    "full",
                    "--first-swing",
                    Boolean,
                    "",
                    "run each case for the whole duration, max roll over the run (false: stop each run after its first swing, the dynamic angle, max roll then over the first swing)",
                )
            },
        ],
        defaults: || json_of(SweepRequest::default()),
        run: sweep,
    },
    Command {
        name: "gm-wave",
        summary: "Quasi-static GM on the scenario's wave against crest position",
        options: &[
            CREST_OPTIONS[0],
            CREST_OPTIONS[1],
            CREST_OPTIONS[2],
            option("full", "", Boolean, "", "accepted and not used (the sweep's option)"),
            PRESSURE,
        ],
        defaults: || json_of(GmWaveOptions::default()),
        run: gm_wave,
    },
    Command {
        name: "gz-wave",
        summary: "GZ curve on the scenario's wave with its crest at heeling.crest_position",
        options: &[HEEL_OPTIONS[0], HEEL_OPTIONS[1], PRESSURE],
        defaults: || json_of(GzWaveOptions::default()),
        run: gz_wave,
    },
    Command {
        name: "coefficients",
        summary: "Radiation and excitation coefficients against wave frequency",
        options: OMEGA_OPTIONS,
        defaults: || json_of(OmegaRange::default()),
        run: coefficients,
    },
    Command {
        name: "rao",
        summary: "Heave and pitch RAOs: linear, and with time_domain from simulations",
        options: &[
            OMEGA_OPTIONS[0],
            OMEGA_OPTIONS[1],
            OMEGA_OPTIONS[2],
            option(
                "time_domain",
                "--time-domain",
                Boolean,
                "",
                "also read the RAOs off time-domain simulations",
            ),
        ],
        defaults: || json_of(RaoOptions::default()),
        run: rao,
    },
    Command {
        name: "spectrum",
        summary: "Amplitude spectrum of the transient roll after the onset",
        options: &[],
        defaults: none,
        run: spectrum,
    },
    Command {
        name: "mathieu",
        summary: "Ince–Strutt chart with the ship's operating point in the scenario's wave",
        options: &[option(
            "pressure",
            "--pressure",
            Text,
            "",
            "pressure on the hull of the GM in the wave: `hydrostatic` below the local surface, or `stretched` (the time domain's, with the Smith effect)",
        )],
        defaults: || json_of(MathieuOptions::default()),
        run: mathieu,
    },
    Command {
        name: "probability",
        summary: "In an irregular sea (`sea_state`): the probability that the moment, switched on at a random instant, rolls the ship past 30°, 40°, the deck edge, downflooding, the vanishing angle or a further threshold, with Clopper–Pearson intervals",
        options: &[
            option("onsets", "--onsets", Integer, "", "onsets on each realisation"),
            option("seeds", "--seeds", Integer, "", "realisations: the scenario's sea_state.seed and the next ones"),
            option("record_s", "--record", Number, "s", "length of each realisation after the start-up"),
            option("thresholds_deg", "--threshold", Numbers, "deg", "further thresholds"),
            option("downflooding_deg", "--downflooding", Number, "deg", "downflooding angle, a threshold (not given: the scenario's criteria.downflooding_angle_deg, if it has one)"),
            option("confidence", "--confidence", Number, "", "confidence level of the intervals"),
            option("part", "", Text, "", "one part of a split run (the page's workers)"),
        ],
        defaults: || json_of(api::ProbabilityRequest::default()),
        run: probability,
    },
    Command {
        name: "roll-stats",
        summary: "In an irregular sea without the moment: roll maxima, their Rayleigh and Weibull fits and the most probable largest roll in an hour",
        options: &[
            option("seeds", "--seeds", Integer, "", "realisations: the scenario's sea_state.seed and the next ones"),
            option("record_s", "--record", Number, "s", "length of each realisation after the start-up"),
        ],
        defaults: || json_of(api::RollStatsRequest::default()),
        run: roll_stats,
    },
    Command {
        name: "criteria",
        summary: "Verdicts of the stability rules on the scenario's loading: IS Code 2008 Part A 2.2, 2.3 and 3.1, and the Level 1 checks of the second generation criteria",
        options: &[option(
            "time_domain",
            "--time-domain",
            Boolean,
            "",
            "also run the weather criterion's scenario in the time domain",
        )],
        defaults: || json_of(CriteriaOptions::default()),
        run: criteria,
    },
];

/// The number of commands in [`TABLE`].
/// The price of each command of [`TABLE`], by name, in its order.
pub const PRICES: &[(&str, Price)] = &[
    ("hydrostatics", hydrostatics_cost),
    ("gz", gz_cost),
    ("heeling", heeling_cost),
    ("simulate", simulate_cost),
    ("sweep", sweep_cost),
    ("gm-wave", gm_wave_cost),
    ("gz-wave", gz_wave_cost),
    ("coefficients", coefficients_cost),
    ("rao", rao_cost),
    ("spectrum", spectrum_cost),
    ("mathieu", mathieu_cost),
    ("probability", probability_cost),
    ("roll-stats", roll_stats_cost),
    ("criteria", criteria_cost),
];

/// The price of the command `name` (`None`: not a command of the table).
pub fn price_of(name: &str) -> Option<Price> {
    PRICES.iter().find(|(n, _)| *n == name).map(|&(_, p)| p)
}

/// How many commands [`TABLE`] holds.
pub const COUNT: usize = TABLE.len();

/// The names of the commands of [`TABLE`], in its order.
pub const NAMES: [&str; COUNT] = {
    let mut names = [""; COUNT];
    let mut i = 0;
    while i < COUNT {
        names[i] = TABLE[i].name;
        i += 1;
    }
    names
};

/// The entry of `name`, if it is a command of the table.
pub fn find(name: &str) -> Option<&'static Command> {
    TABLE.iter().find(|c| c.name == name)
}

/// Run `command` on a scenario with its options object (`{}` for the defaults), giving the
/// result as the JSON value the command line prints. Option errors name `options` and the
/// field; an unknown command names `command` and lists the table.
pub fn run(
    command: &str,
    scenario: &Scenario,
    options: &Value,
    context: &Context,
) -> Result<Value> {
    if !options.is_object() {
        return Err(Error::option("options", options, "must be a JSON object"));
    }
    match find(command) {
        Some(c) => (c.run)(scenario, options, context),
        None => Err(Error::option(
            "command",
            crate::error::user_text(command),
            format!("must be one of {}", NAMES.join(", ")),
        )),
    }
}

/// One command as data, for the page (`commands()` in the WebAssembly door).
#[derive(Serialize)]
pub struct CommandData {
    /// Its name.
    pub name: &'static str,
    /// One line for the user.
    pub summary: &'static str,
    /// Its options.
    pub options: &'static [OptionSpec],
    /// Their defaults.
    pub defaults: Value,
    /// The seas it runs in.
    pub seas: Option<&'static CommandSeas>,
}

/// The whole table as data.
pub fn table_data() -> Vec<CommandData> {
    TABLE
        .iter()
        .map(|c| CommandData {
            name: c.name,
            summary: c.summary,
            options: c.options,
            defaults: (c.defaults)(),
            seas: c.seas(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_command_has_its_seas_and_describes_every_option_it_defaults() {
        for c in TABLE {
            assert!(c.seas().is_some(), "{} is not in command_seas", c.name);
            let defaults = (c.defaults)();
            let keys: Vec<&str> = defaults
                .as_object()
                .unwrap()
                .keys()
                .map(String::as_str)
                .collect();
            for k in &keys {
                assert!(
                    c.options.iter().any(|o| o.key == *k),
                    "{}: option {k} is not described",
                    c.name
                );
            }
        }
    }

    #[test]
    fn every_command_has_its_price() {
        let priced: Vec<&str> = PRICES.iter().map(|(n, _)| *n).collect();
        assert_eq!(
            priced, NAMES,
            "PRICES must name the commands of TABLE, in its order"
        );
    }
}
