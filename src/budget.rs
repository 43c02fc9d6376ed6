//! The work budget: before a command computes, it estimates what it will cost and refuses
//! up front when that is more than the limit, naming the fields and options that set the
//! cost, the estimate and the limit (a crafted page link or a mistyped range cannot keep a
//! worker busy for minutes or exhaust memory). The page asks the same estimate
//! (`estimateCost` in the WebAssembly door) before it runs a linked case.
//!
//! The estimate counts what the time goes into and prices it at the speeds measured on the
//! reference machine of `BENCHMARKS.md` (one core, native release build; the WebAssembly
//! module is about 1.3 times slower):
//! - pressure integrals over the hull's panels, [`PANEL_SECONDS`] a panel each: a time-domain
//!   run makes one per right-hand-side evaluation, the statics a fixed number per balance;
//! - right-hand-side evaluations of a run: [`EVALUATIONS_PER_PERIOD`] per shortest period of
//!   the motions (roll 2π·kxx/√(g·GM), heave 2π·√(m/(ρ·g·Awp)) and pitch 2π·kyy/√(g·GML)
//!   without added mass, so shorter than the real ones, and the encounter period), times
//!   (tolerance of the defaults / the scenario's tolerance)^(1/5), the step-size law of the
//!   fifth-order integrator; the periods come from the upright hydrostatics;
//! - in an irregular sea, each of those integrals costs [`IRREGULAR_BASE`] + … times a
//!   regular wave's (the sea's components and the strip expansion's panels);
//! - 2D section solves of strip theory, [`STRIP_SOLVE_SECONDS`] each, one per strip and
//!   frequency.
//!
//! `tests/reliability.rs` holds the estimate to the integrator's own count of evaluations
//! (machine-independent) on cases from a 1.4 s roll period to rtol 1e-8. Nothing in the
//! core allocates in proportion to an input before its command has passed this check: the
//! sweep's positions and the frequencies are counted before they are listed, and each run's
//! integrator gets a step allowance (`simulation::step_allowance`, ten times the estimate)
//! from the same rate.
//! Depends on: `inputs`, `hydrostatics` (the upright table), `simulation` (the start-up's
//! length and its evaluation rate, [`periods_of`], [`evaluation_rate_at`]), `analysis`
//! (the time-domain RAO's run length), `hydro_source`, `sea::strip` (the panels of the
//! strip expansion), `sea::excitation`, `radiation` (the memory fit's table), `waves`, serde,
//! `error`.

use crate::hydrostatics;
use crate::inputs::Inputs;
pub use crate::simulation::{periods_of, rate_at as evaluation_rate_at, EVALUATIONS_PER_PERIOD};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicU64, Ordering};

/// Seconds per panel of one pressure integral on the reference core: 38–40 µs for the 2 274
/// panels of the coarse DTMB 5415 (`BENCHMARKS.md`), 17 ns a panel, rounded up to cover the
/// rest of a right-hand-side evaluation.
pub const PANEL_SECONDS: f64 = 20e-9;
/// Seconds of one 2D section solve of strip theory (about 24 segments) on the reference core,
/// with its share of the frequency's Froude–Krylov integrals: `coefficients` of DTMB 5415 at
/// 121 frequencies takes 2.6 s at zero speed and 4.5 s at 7.8 m/s (21 and 37 ms a frequency
/// of 26 solves, 2026-12-18); the radiation-only table of the memory fit 0.9 ms a solve.
pub const STRIP_SOLVE_SECONDS: f64 = 1.5e-3;
/// Strips of the strip-theory model and its transom section: solves per frequency.
pub const STRIP_SOLVES_PER_FREQUENCY: f64 = 26.0;
/// Pressure integrals of the still-water stability (equilibrium, GZ on a 1° grid to past the
/// vanishing angle, deck-edge immersion).
pub const STABILITY_INTEGRALS: f64 = 1000.0;
/// Pressure integrals of one balance in sinkage and trim at a fixed heel (Newton with a
/// finite-difference Jacobian).
pub const BALANCE_INTEGRALS: f64 = 15.0;
/// Default work limit (s on the reference core): what a user waits for without wondering
/// whether the tool hangs. A default simulate costs about 0.3 s, a default sweep 2 s.
pub const DEFAULT_LIMIT_S: f64 = 60.0;
/// Cost of the sea work of one right-hand side in an irregular sea (the instant's N
/// sin_cos and the batched integral, `sea::loads::irregular_loads`) relative to the
/// regular-wave integral: `IRREGULAR_BASE + IRREGULAR_PER_PANEL·P + IRREGULAR_PER_COMPONENT_PANEL·N·P`
/// with N components and P panels of the Chebyshev strip expansion (`sea::strip`: the hull's
/// length over 2a, a = min(3/k_max, 20 m)). Why this form: the per-point work (the
/// elevation and head series, some 20–35 terms whatever N) is the fixed part; the series'
/// coefficients are dot products over the components, order × N per panel, the N·P part;
/// the per-panel set-up the P part. Least squares (relative) over 21 points, coarse DTMB 5415,
/// JONSWAP Hs 4 m, γ 3.3, octave layout, Tp 6, 10 and 14 s × N = 1 … 800
/// (`cargo run --release --example sea_rhs_ratio -- scan`, least times of 60 rounds,
/// 2026-12-17, `BENCHMARKS.md`): within 0.66–1.35 of every measured ratio; e.g. Tp 10 s,
/// 200 components, P = 9: 4.8 measured, 5.1 priced (the old 1 + 0.1 N, from the Horner-sum
/// integral's 21×, priced it 21).
pub const IRREGULAR_BASE: f64 = 2.3;
/// Per panel of the strip expansion: see [`IRREGULAR_BASE`].
pub const IRREGULAR_PER_PANEL: f64 = 0.16;
/// Per component and panel of the strip expansion: see [`IRREGULAR_BASE`].
pub const IRREGULAR_PER_COMPONENT_PANEL: f64 = 7.7e-4;

/// Most crest positions of a sweep or gm-wave, and most frequencies, ever listed (the budget
/// refuses most such requests well before; this bounds the list itself).
pub const MAX_ITEMS: usize = 10_000;

static LIMIT_BITS: AtomicU64 = AtomicU64::new(0);

/// The work limit (s on the reference core) of this process: [`DEFAULT_LIMIT_S`] unless
/// [`set_limit_s`] changed it.
pub fn limit_s() -> f64 {
    match LIMIT_BITS.load(Ordering::Relaxed) {
        0 => DEFAULT_LIMIT_S,
        bits => f64::from_bits(bits),
    }
}

/// Set the work limit of this process (the command line's `--work-limit`); a positive
/// finite number of seconds.
pub fn set_limit_s(seconds: f64) -> Result<()> {
    if !(seconds.is_finite() && seconds > 0.0) {
        return Err(Error::option(
            "--work-limit",
            seconds,
            "must be a positive number of seconds",
        ));
    }
    LIMIT_BITS.store(seconds.to_bits(), Ordering::Relaxed);
    Ok(())
}

/// What a command will cost, as `estimateCost` returns it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Estimate {
    /// The command estimated.
    pub command: String,
    /// Estimated computing time on one core of the reference machine (s).
    pub seconds: f64,
    /// The limit it is held to (s).
    pub limit_s: f64,
    /// Whether it is within the limit (the command runs).
    pub within_limit: bool,
    /// Panels of the hull mesh.
    pub panels: usize,
    /// Pressure integrals over the mesh.
    pub pressure_integrals: f64,
    /// Right-hand-side evaluations of the time-domain runs.
    pub evaluations: f64,
    /// Time-domain runs (a sweep's branches, the time-domain RAO's frequencies).
    pub runs: usize,
    /// Simulated time of all runs together (s).
    pub simulated_s: f64,
    /// Shortest motion period the runs resolve (s; null without a run).
    pub shortest_period_s: Option<f64>,
    /// Frequencies computed by the frequency-domain commands.
    pub frequencies: usize,
    /// 2D section solves of strip theory.
    pub strip_solves: f64,
    /// The scenario fields and options that set the cost.
    pub fields: Vec<String>,
}

/// What a command does, for its estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Work<'a> {
    /// `hydrostatics`: the equilibrium.
    Statics,
    /// `gz` with this many heels, or `heeling` (0 heels).
    Gz {
        /// Heels of the output grid.
        points: usize,
    },
    /// `simulate` (and `spectrum`).
    Simulate,
    /// `sweep` over this many crest positions, each run for the whole duration or to the
    /// first swing.
    Sweep {
        /// Crest positions.
        positions: usize,
        /// Whole duration (false: to the first swing).
        full: bool,
    },
    /// `gm-wave` over this many crest positions (`mathieu` runs the default 21).
    GmWave {
        /// Crest positions.
        positions: usize,
    },
    /// `gz-wave` with this many heels.
    GzWave {
        /// Heels.
        points: usize,
    },
    /// `probability`: one realisation of `record_s` seconds after the start-up per seed,
    /// `onsets` branches on each, each to its first swing (priced as the first-swing
    /// sweep's: the duration or a natural roll period, the shorter).
    Probability {
        /// Seeds (realisations).
        seeds: usize,
        /// Onsets on each realisation.
        onsets: usize,
        /// Length of each realisation after the start-up (s).
        record_s: f64,
    },
    /// `roll-stats`: one realisation of `record_s` seconds after the start-up per seed,
    /// no moment.
    RollStats {
        /// Seeds (realisations).
        seeds: usize,
        /// Length of each realisation after the start-up (s).
        record_s: f64,
    },
    /// `coefficients` or `rao` at these frequencies, `rao --time-domain` with a run at each.
    Frequencies {
        /// Wave frequencies (rad/s).
        omegas: &'a [f64],
        /// Strip theory computes them (false: read from panel-code files, cheap).
        strip: bool,
        /// A time-domain run at each (`rao --time-domain`).
        time_domain: bool,
    },
}

/// The motion periods of a resolved case (s): roll, heave and pitch without added mass (so
/// shorter than the real ones), from the upright hydrostatics.
fn motion_periods(inputs: &Inputs) -> Result<[f64; 3]> {
    let (_, table) = hydrostatics::hydrostatics(&inputs.ship)?;
    Ok(periods_of(&inputs.ship, &table))
}

/// The encounter period (s) of the scenario's wave at its speed, None in still water or when
/// the encounter frequency is too low to run (`simulation` refuses that itself).
fn encounter_period(inputs: &Inputs) -> Option<f64> {
    let representative = inputs
        .sea
        .as_ref()
        .map(|s| s.representative_wave(inputs.ship.g));
    let w = inputs.wave.as_ref().or(representative.as_ref())?;
    let we = w.encounter_frequency(inputs.speed);
    (we >= crate::simulation::MIN_ENCOUNTER_FREQUENCY).then(|| 2.0 * PI / we)
}

/// The cost of one right-hand side in the scenario's sea relative to a regular wave (1
/// without an irregular sea).
fn sea_factor(inputs: &Inputs) -> f64 {
    inputs.sea.as_ref().map_or(1.0, |s| {
        let c = &s.sea.components.components;
        let k_max = c.iter().map(|c| c.k).fold(0.0, f64::max);
        let (lo, hi) = inputs.ship.hull.mesh.bounds();
        let panels = crate::sea::strip::panel_count(k_max, hi.x - lo.x) as f64;
        IRREGULAR_BASE
            + IRREGULAR_PER_PANEL * panels
            + IRREGULAR_PER_COMPONENT_PANEL * c.len() as f64 * panels
    })
}

/// Frequencies the coefficient source is evaluated at for an irregular sea's diffraction
/// (`sea::excitation`); 0 without one.
fn sea_frequencies(inputs: &Inputs) -> usize {
    use crate::sea::excitation::{EXACT_COMPONENTS, GRID_FREQUENCIES};
    inputs.sea.as_ref().map_or(0, |s| {
        let n = s.sea.components.components.len();
        if n <= EXACT_COMPONENTS {
            n
        } else {
            GRID_FREQUENCIES
        }
    })
}

/// Simulated time (s) of the shared start-up: ramp and settling (six encounter periods) and
/// the onset window (1.25 more), or the still-water lead.
fn startup_s(te: Option<f64>) -> f64 {
    use crate::simulation::{RAMP_PERIODS, SETTLE_PERIODS, STILL_WATER_LEAD_S};
    match te {
        Some(te) => (RAMP_PERIODS + SETTLE_PERIODS + 1.25) * te,
        None => STILL_WATER_LEAD_S,
    }
}

/// Strip-theory frequencies of the radiation memory's fit (`radiation::HeavePitchMemory`):
/// its table at zero speed and the encounter frequency once more at zero speed for the
/// speed part of the damping; 0 with constant radiation or panel-code coefficients (read,
/// not computed). Measured: the default regular-wave `simulate` takes 1.17–1.29 s with
/// memory against 0.12 s without (quiet machine, native), where this prices 46 × 26 solves,
/// 1.8 s (the table's solves skip the Froude–Krylov integral the price includes).
fn memory_frequencies(inputs: &Inputs) -> f64 {
    let strip = inputs.hydrodynamics == crate::hydro_source::Hydrodynamics::Strip;
    if strip && inputs.radiation == crate::radiation::Radiation::Memory {
        crate::radiation::TABLE_FREQUENCIES as f64 + 1.0
    } else {
        0.0
    }
}

/// [`MEMORY_STEP_FACTOR`] with the radiation memory, else 1.
fn memory_steps(inputs: &Inputs) -> f64 {
    if inputs.radiation == crate::radiation::Radiation::Memory {
        MEMORY_STEP_FACTOR
    } else {
        1.0
    }
}

/// More steps with the radiation memory: its states join the error norm (the 30-minute sea
/// of `examples/memory_sea_run.rs`: 22 334 right-hand sides against 18 974, 1.18×).
const MEMORY_STEP_FACTOR: f64 = 1.18;

/// Estimate what `work` costs on the resolved `inputs` of command `command`.
pub fn estimate(command: &str, inputs: &Inputs, work: Work<'_>) -> Result<Estimate> {
    let panels = inputs.ship.hull.mesh.panel_count();
    let mut e = Estimate {
        command: command.to_string(),
        panels,
        limit_s: limit_s(),
        ..Estimate::default()
    };
    let mut field = |f: &str| e.fields.push(f.to_string());
    let te = encounter_period(inputs);
    let strip = inputs.hydrodynamics == crate::hydro_source::Hydrodynamics::Strip;
    let mut integrals = 0.0;
    let mut solves = 0.0;
    let mut evaluations = 0.0;
    let (mut runs, mut simulated, mut shortest, mut frequencies) = (0, 0.0, None, 0);
    match work {
        Work::Statics => integrals += STABILITY_INTEGRALS / 2.0,
        Work::Gz { points } => {
            integrals += STABILITY_INTEGRALS + points as f64 * BALANCE_INTEGRALS;
            if points > 0 {
                field("--heel-max / --heel-step (heel_max_deg / heel_step_deg)");
            }
        }
        Work::GmWave { positions } => {
            integrals += STABILITY_INTEGRALS / 2.0 + 3.0 * positions as f64 * BALANCE_INTEGRALS;
            field("--crest (crest.from, crest.to, crest.step)");
        }
        Work::GzWave { points } => {
            integrals += STABILITY_INTEGRALS / 2.0 + 2.0 * points as f64 * BALANCE_INTEGRALS;
            field("--heel-max / --heel-step (heel_max_deg / heel_step_deg)");
        }
        Work::Simulate | Work::Sweep { .. } => {
            let motions = motion_periods(inputs)?;
            let (rate, period) = evaluation_rate_at(motions, te, &inputs.solver);
            shortest = Some(period);
            let roll_period = motions[0];
            let (branches, each) = match work {
                Work::Sweep { positions, full } => {
                    field("--crest (crest.from, crest.to, crest.step)");
                    let each = if full {
                        inputs.duration
                    } else {
                        inputs.duration.min(roll_period)
                    };
                    (positions, each)
                }
                _ => (1, inputs.duration),
            };
            runs = branches;
            simulated = startup_s(te) + branches as f64 * each;
            evaluations = rate * simulated * memory_steps(inputs);
            integrals += STABILITY_INTEGRALS + evaluations * sea_factor(inputs);
            if strip && te.is_some() {
                solves += STRIP_SOLVES_PER_FREQUENCY;
                solves += sea_frequencies(inputs) as f64 * STRIP_SOLVES_PER_FREQUENCY;
            }
            solves += memory_frequencies(inputs) * STRIP_SOLVES_PER_FREQUENCY;
            if inputs.sea.is_some() {
                field("sea_state.component_count");
            }
            for f in ["duration_s", "solver.rtol", "solver.atol"] {
                field(f);
            }
            if period < 0.5 {
                field("loading.kxx_m / loading.kyy_m (the shortest motion period)");
            }
        }
        Work::Probability { seeds, .. } | Work::RollStats { seeds, .. } => {
            let motions = motion_periods(inputs)?;
            let (rate, period) = evaluation_rate_at(motions, te, &inputs.solver);
            shortest = Some(period);
            let (record, branches, each) = match work {
                Work::Probability {
                    onsets, record_s, ..
                } => {
                    field("--onsets");
                    (record_s, onsets, inputs.duration.min(motions[0]))
                }
                Work::RollStats { record_s, .. } => (record_s, 0, 0.0),
                _ => (0.0, 0, 0.0),
            };
            field("--seeds");
            field("--record");
            runs = seeds * (1 + branches);
            simulated = seeds as f64 * (startup_s(te) + record + branches as f64 * each);
            evaluations = rate * simulated * memory_steps(inputs);
            integrals += STABILITY_INTEGRALS + evaluations * sea_factor(inputs);
            if strip {
                solves += sea_frequencies(inputs) as f64 * STRIP_SOLVES_PER_FREQUENCY;
            }
            solves += memory_frequencies(inputs) * STRIP_SOLVES_PER_FREQUENCY;
            for f in ["sea_state.component_count", "solver.rtol", "solver.atol"] {
                field(f);
            }
        }
        Work::Frequencies {
            omegas,
            strip: by_strip,
            time_domain,
        } => {
            frequencies = omegas.len();
            field("--omega (omega.from, omega.to, omega.step)");
            if by_strip {
                solves += omegas.len() as f64 * STRIP_SOLVES_PER_FREQUENCY;
            }
            integrals += STABILITY_INTEGRALS / 2.0;
            if time_domain {
                // Each run: its own case (stability, coefficients at its frequency) and the
                // start-up plus RUN_PERIODS encounter periods at its own encounter frequency.
                field("--time-domain");
                let (g, v, mu) = (inputs.ship.g, inputs.speed, inputs.heading());
                let periods = crate::analysis::rao_time_domain::RUN_PERIODS + startup_s(Some(1.0));
                let motions = motion_periods(inputs)?;
                for &w in omegas {
                    let we = crate::waves::encounter_frequency(w, v, mu, g);
                    if we < crate::simulation::MIN_ENCOUNTER_FREQUENCY {
                        continue;
                    }
                    let te = 2.0 * PI / we;
                    let (rate, period) = evaluation_rate_at(motions, Some(te), &inputs.solver);
                    shortest = Some(shortest.map_or(period, |s: f64| s.min(period)));
                    runs += 1;
                    simulated += periods * te;
                    evaluations += rate * periods * te;
                    integrals += STABILITY_INTEGRALS;
                    if by_strip {
                        solves += STRIP_SOLVES_PER_FREQUENCY;
                    }
                }
                integrals += evaluations;
            }
        }
    }
    e.pressure_integrals = integrals;
    e.evaluations = evaluations;
    e.strip_solves = solves;
    e.runs = runs;
    e.simulated_s = simulated;
    e.shortest_period_s = shortest;
    e.frequencies = frequencies;
    e.seconds = integrals * panels as f64 * PANEL_SECONDS + solves * STRIP_SOLVE_SECONDS;
    e.within_limit = e.seconds <= e.limit_s;
    Ok(e)
}

impl Estimate {
    /// Refuse an estimate above its limit: the command, the fields that set the cost, the
    /// estimate (with what it is made of) and the limit.
    pub fn check(&self) -> Result<()> {
        if self.within_limit {
            return Ok(());
        }
        use crate::error::shown_number as n;
        let mut parts = Vec::new();
        if self.runs > 0 {
            parts.push(format!(
                "{} run(s), {} s simulated in all, shortest motion period {} s",
                self.runs,
                n(self.simulated_s),
                n(self.shortest_period_s.unwrap_or(f64::NAN))
            ));
        }
        if self.frequencies > 0 {
            parts.push(format!("{} frequencies", self.frequencies));
        }
        parts.push(format!(
            "{} pressure integrals on {} panels",
            n(self.pressure_integrals),
            self.panels
        ));
        if self.strip_solves > 0.0 {
            parts.push(format!(
                "{} strip-theory section solves",
                n(self.strip_solves)
            ));
        }
        Err(Error::TooMuchWork(format!(
            "{} would take about {} s of computing ({}), more than the limit of {} s; the cost is set by {}",
            self.command,
            n(self.seconds),
            parts.join(", "),
            n(self.limit_s),
            self.fields.join(", ")
        )))
    }
}
