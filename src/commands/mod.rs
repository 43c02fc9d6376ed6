//! The command table: one entry per scenario command with its name, summary, options (name,
//! type, unit, default, the command line's flag and the wasm/batch key), the seas it runs in
//! (`command_seas`) and its run function over a scenario, an options object and a
//! [`Context`] (the file reader, the campaign's shared set-up). The batch dispatcher
//! (`batch::run_command`, and through it the Python package's `run` and `commands()`), the
//! WebAssembly door's generic `run(command, scenario, options)` and its `commands()` list are
//! made from it, so a command added here runs through each of them.
//! Depends on: `api` (the commands), `requests` (their options), `command_seas`, `scenario`,
//! `setup`, `error`, serde_json.

use crate::api::{self, HullReader};
use crate::command_seas::{self, CommandSeas};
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

impl Command {
    /// The seas it runs in (`command_seas`'s table).
    pub fn seas(&self) -> Option<&'static CommandSeas> {
        command_seas::of(self.name)
    }
}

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

fn hydrostatics(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("hydrostatics", o)?;
    value(api::hydrostatics(s, c.read)?)
}

fn gz(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: GzRequest = options_of(GzRequest::default(), o)?;
    r.check(GZ_LIMITS).map_err(opt)?;
    value(api::gz(s, &r, c.read)?)
}

fn gz_wave(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: GzRequest = options_of(GzRequest::IN_WAVE, o)?;
    r.check(api::GZ_WAVE_LIMITS).map_err(opt)?;
    value(api::gz_wave(s, &r, c.read)?)
}

fn heeling(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("heeling", o)?;
    value(api::heeling_in(s, c.read, c.shared)?)
}

fn criteria(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: CriteriaOptions = options_of(CriteriaOptions::default(), o)?;
    value(api::criteria(s, r.time_domain, c.read)?)
}

fn simulate(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: SimulateOptions = options_of(SimulateOptions::default(), o)?;
    value(api::simulate_in(s, c.read, r, c.shared)?)
}

fn sweep(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: SweepRequest = options_of(SweepRequest::default(), o)?;
    r.positions().map_err(opt)?;
    value(api::sweep_in(s, &r, c.read, &mut |_, _| {}, c.shared)?)
}

fn gm_wave(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: SweepRequest = options_of(api::GmWaveRequest::default(), o)?;
    r.positions().map_err(opt)?;
    value(api::gm_wave(s, &r, c.read)?)
}

fn coefficients(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: OmegaRange = options_of(OmegaRange::default(), o)?;
    r.values().map_err(opt)?;
    value(api::coefficients(s, &r, c.read)?)
}

fn rao(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let o: RaoOptions = options_of(RaoOptions::default(), o)?;
    let r = OmegaRange {
        from: o.from,
        to: o.to,
        step: o.step,
    };
    r.values().map_err(opt)?;
    value(api::rao(s, &r, o.time_domain, c.read)?)
}

fn spectrum(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("spectrum", o)?;
    value(api::spectrum_in(s, c.read, c.shared)?)
}

fn mathieu(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    no_options("mathieu", o)?;
    value(api::mathieu(s, c.read)?)
}

// The statistics' options under the WebAssembly functions' names (`onsets`, `seeds`,
// `record_s`, `thresholds_deg`, `downflooding_deg`, `confidence`, `part`), checked first so an
// error names `options` and the field, as the command line names its flag.
fn probability(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: api::ProbabilityRequest = options_of(api::ProbabilityRequest::default(), o)?;
    r.check().map_err(opt)?;
    value(api::probability(s, &r, c.read, &mut |_, _| {})?)
}

fn roll_stats(s: &Scenario, o: &Value, c: &Context) -> Result<Value> {
    let r: api::RollStatsRequest = options_of(api::RollStatsRequest::default(), o)?;
    r.check().map_err(opt)?;
    value(api::roll_stats(s, &r, c.read, &mut |_, _| {})?)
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
    }
}

use OptionKind::{Boolean, Integer, Number, Numbers, Text};

const HEEL_OPTIONS: &[OptionSpec] = &[
    option("heel_max_deg", "--heel-max", Number, "deg", "largest heel"),
    option("heel_step_deg", "--heel-step", Number, "deg", "heel step"),
];

const CREST_OPTIONS: &[OptionSpec] = &[
    option(
        "from",
        "--crest",
        Number,
        "x/Lpp",
        "first crest position (FROM of --crest FROM:TO:STEP)",
    ),
    option("to", "--crest", Number, "x/Lpp", "last crest position (TO)"),
    option(
        "step",
        "--crest",
        Number,
        "x/Lpp",
        "step between positions (STEP)",
    ),
];

const OMEGA_OPTIONS: &[OptionSpec] = &[
    option(
        "from",
        "--omega",
        Number,
        "rad/s",
        "first wave frequency (FROM of --omega FROM:TO:STEP)",
    ),
    option("to", "--omega", Number, "rad/s", "last wave frequency (TO)"),
    option("step", "--omega", Number, "rad/s", "frequency step (STEP)"),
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
            option(
                "full",
                "--first-swing",
                Boolean,
                "",
                "run each case to the end (false: stop after the first swing, as --first-swing)",
            ),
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
        ],
        defaults: || json_of(api::GmWaveRequest::default()),
        run: gm_wave,
    },
    Command {
        name: "gz-wave",
        summary: "GZ curve on the scenario's wave with its crest at heeling.crest_position",
        options: HEEL_OPTIONS,
        defaults: || json_of(GzRequest::IN_WAVE),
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
        options: &[],
        defaults: none,
        run: mathieu,
    },
    Command {
        name: "probability",
        summary: "In an irregular sea: the probability that the moment, switched on at a random instant, rolls the ship past each threshold",
        options: &[
            option("onsets", "--onsets", Integer, "", "onsets on each realisation"),
            option("seeds", "--seeds", Integer, "", "realisations: the scenario's sea_state.seed and the next ones"),
            option("record_s", "--record", Number, "s", "length of each realisation after the start-up"),
            option("thresholds_deg", "--threshold", Numbers, "deg", "further thresholds"),
            option("downflooding_deg", "--downflooding", Number, "deg", "downflooding angle, a threshold"),
            option("confidence", "--confidence", Number, "", "confidence level of the intervals"),
            option("part", "", Text, "", "one part of a split run (the page's workers)"),
        ],
        defaults: || json_of(api::ProbabilityRequest::default()),
        run: probability,
    },
    Command {
        name: "roll-stats",
        summary: "In an irregular sea without the moment: roll maxima, their fits and the most probable largest roll in an hour",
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
}
