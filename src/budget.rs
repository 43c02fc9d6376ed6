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
//! - strip theory at each frequency: the 2D section solves' influence pairs
//!   ([`PAIR_SECONDS`]) and their Green-function terms, fitted by wave number
//!   ([`green_terms_per_pair`], [`GREEN_TERM_SECONDS`]); the Froude–Krylov integrals'
//!   quadrature points, counted exactly from the wetted pieces' sizes
//!   (`hydrodynamics::fk_points_at`, [`FK_POINT_SECONDS`]): at 10 rad/s on DTMB 5415 one
//!   integral is 42 million points, the dearest part of a short-wave frequency.
//!
//! `tests/budget.rs` holds every count to the core's own (`work_count`, the integrator's
//! statistics) within 2× on a grid of frequencies, stiffnesses, meshes and sea bands, and
//! checks that a refused command did no work; `tests/reliability.rs` holds the
//! evaluations to the integrator's count on cases from a 1.4 s roll period to rtol 1e-8.
//! Nothing in the
//! core allocates in proportion to an input before its command has passed this check: the
//! sweep's positions and the frequencies are counted before they are listed, and each run's
//! integrator gets a step allowance (`simulation::step_allowance`, ten times the estimate)
//! from the same rate. When the mesh's own equilibrium (what the estimate computes for the
//! periods and the wetted pieces) is above the limit, the estimate stops before it.
//! Depends on: `inputs`, `hydrostatics` (the upright table), `simulation` (the start-up's
//! length and its evaluation rate, [`periods_of`], [`evaluation_rate_at`]), `analysis`
//! (the time-domain RAO's run length), `hydro_source`, `hydrodynamics` (the strip model's
//! sections, the Froude–Krylov pieces), `sea::strip` (the panels of the strip expansion),
//! `sea::excitation`, `radiation` (the memory fit's table), `waves`, serde, `error`.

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
/// Seconds of one influence pair of a 2D section solve beside its Green-function terms (the
/// Rankine parts, the assembly, the share of the LU) on the reference core. With
/// [`GREEN_TERM_SECONDS`], from a loaded 2-core machine's solves (`examples/budget_fit.rs`:
/// 1.5 µs a pair and 34 ns a term, from 2.1 µs a pair at 19 terms to 4.5 µs at 90) scaled
/// to the reference core's 0.75 µs a pair at about 30 terms (DTMB 5415's 121 frequencies
/// at zero speed in 2.6 s, 2026-12-18, `BENCHMARKS.md`).
pub const PAIR_SECONDS: f64 = 0.45e-6;
/// Seconds of one term of E1 in the wave Green function (a complex multiply-divide and its
/// test): see [`PAIR_SECONDS`].
pub const GREEN_TERM_SECONDS: f64 = 10e-9;
/// Seconds of one Froude–Krylov quadrature point (an exponential, a sine and cosine, four
/// complex accumulations, its share of the subdivision) on the reference core: 90–105 ns
/// measured on a loaded 2-core machine in deep subdivision, 50 ns on the reference core from
/// `coefficients --omega 5:10:0.1` on DTMB 5415 (179 s, 3.3e9 points: issue 28).
pub const FK_POINT_SECONDS: f64 = 50e-9;
/// Strips of the strip-theory model and its transom section: solves per frequency.
pub const STRIP_SOLVES_PER_FREQUENCY: f64 = 26.0;
/// Pressure integrals of the still-water stability (equilibrium, GZ on a 1° grid to past the
/// vanishing angle, deck-edge immersion).
pub const STABILITY_INTEGRALS: f64 = 1000.0;
/// Pressure integrals of the free-floating equilibrium and its hydrostatic table
/// (`hydrostatics::hydrostatics`): `hydrostatics` itself, and what the estimate computes for
/// the motion periods and the wetted pieces. Counted (`work_count`): 44–53 on the built-in
/// hulls, coarse and fine.
pub const EQUILIBRIUM_INTEGRALS: f64 = 50.0;
/// Pressure integrals of `heeling` (the still-water stability to the vanishing angle, the
/// lever's angles). Counted: 745 (box barge), 882–885 (DTMB 5415 coarse, fine), 1 838
/// (Wigley, whose curve is longer).
pub const HEELING_INTEGRALS: f64 = 1300.0;
/// Pressure integrals of `criteria` (the GZ curve, the weather criterion, the Level 1
/// checks of the second generation: GM and GZ in waves). Counted: 1 150 (box barge),
/// 1 626–1 635 (DTMB 5415 coarse, fine), 2 454 (Wigley).
pub const CRITERIA_INTEGRALS: f64 = 1800.0;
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
    /// Influence pairs of those solves' source systems (Σ (n + m)² over the sections, n hull
    /// and m lid segments), what their Rankine parts and assembly cost.
    pub influence_pairs: f64,
    /// Terms of the exponential integral E1 the wave Green function of those solves
    /// evaluates (series terms, continued-fraction steps): more as the wave number grows.
    pub green_function_terms: f64,
    /// Quadrature points of the Froude–Krylov integrals over the wetted mesh: 7 a piece,
    /// each piece halved until k·size ≤ 0.5 (up to 4 096 pieces a panel in short waves).
    pub fk_points: f64,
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
    /// `heeling`: the still-water stability and the lever.
    Heeling,
    /// `criteria`: the stability rules' statics, and with `time_domain` the weather
    /// criterion's two runs (still water, the scenario's wave).
    Criteria {
        /// The `--time-domain` runs.
        time_domain: bool,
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
    Ok(upright(inputs)?.0)
}

/// The motion periods (s, [`motion_periods`]), GM (m) and mean draught (m) of the upright
/// equilibrium.
fn upright(inputs: &Inputs) -> Result<([f64; 3], f64, f64)> {
    let (_, table) = hydrostatics::hydrostatics(&inputs.ship)?;
    Ok((periods_of(&inputs.ship, &table), table.gmt_m, table.draft_m))
}

/// The encounter period (s) the integrator resolves: the wave's, lengthened by e^(kT/5) for
/// a wave of number k (rad/m) that decays over the draught T (m) before it reaches the hull's
/// bottom: the wave's forcing is about e^(−kT) of its surface value, and the fifth-order
/// step-size law takes steps (tolerance / forcing)^(1/5) long. Without it a 10 rad/s wave
/// on the box barge was priced 7.6 times the evaluations its run made.
fn resolved_encounter_period(inputs: &Inputs, te: Option<f64>, draft: f64) -> Option<f64> {
    let representative = inputs
        .sea
        .as_ref()
        .map(|s| s.representative_wave(inputs.ship.g));
    let k = inputs
        .wave
        .as_ref()
        .or(representative.as_ref())
        .map_or(0.0, |w| w.k);
    te.map(|t| t * (k * draft.max(0.0) / 5.0).exp())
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

/// Simulated time (s) of the shared start-up: ramp and settling (six encounter periods) and
/// the onset window (1.25 more), or the still-water lead.
fn startup_s(te: Option<f64>) -> f64 {
    use crate::simulation::{RAMP_PERIODS, SETTLE_PERIODS, STILL_WATER_LEAD_S};
    match te {
        Some(te) => (RAMP_PERIODS + SETTLE_PERIODS + 1.25) * te,
        None => STILL_WATER_LEAD_S,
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

/// The strip-theory work of a command: the section solves at each encounter frequency,
/// their Green-function terms, and the Froude–Krylov integrals at each wave number.
struct StripWork<'a> {
    inputs: &'a Inputs,
    /// Sizes of the wetted pieces at the equilibrium (`hydrodynamics::fk_piece_sizes`),
    /// found on the first strip-theory frequency priced.
    sizes: Option<Vec<f64>>,
    /// The sections' influence pairs (`StripModel::influence_pairs`) and B/2 + T (m) of the
    /// widest and deepest section, for the Green function's price.
    pairs_size: Option<(f64, f64)>,
    solves: f64,
    pairs: f64,
    green_terms: f64,
    fk_points: f64,
}

impl<'a> StripWork<'a> {
    fn new(inputs: &'a Inputs) -> StripWork<'a> {
        StripWork {
            inputs,
            sizes: None,
            pairs_size: None,
            solves: 0.0,
            pairs: 0.0,
            green_terms: 0.0,
            fk_points: 0.0,
        }
    }

    /// The strip model's sections and the wetted pieces, cut once (the equilibrium and a
    /// cut a strip: no 2D solve, no quadrature).
    fn statics(&mut self) -> Result<()> {
        if self.sizes.is_none() {
            let ship = &self.inputs.ship;
            let model = crate::hydrodynamics::StripModel::new(ship)?;
            self.sizes = Some(crate::hydrodynamics::fk_piece_sizes(
                &ship.body,
                &model.pose(),
            ));
            let half_beam = model
                .stations()
                .iter()
                .map(|s| 0.5 * s.beam)
                .fold(0.0, f64::max);
            let draft = model.stations().iter().map(|s| s.draft).fold(0.0, f64::max);
            self.pairs_size = Some((model.influence_pairs(), half_beam + draft));
        }
        Ok(())
    }

    /// Every section solved at encounter frequency `sigma` (rad/s; the strip model's floor
    /// applied as it does).
    fn sections_at(&mut self, sigma: f64) -> Result<()> {
        self.statics()?;
        let (pairs, size) = self.pairs_size.unwrap_or((0.0, 0.0));
        let sigma =
            sigma.max(crate::hydrodynamics::StripOptions::default().min_encounter_frequency);
        let k = sigma * sigma / self.inputs.ship.g;
        self.solves += STRIP_SOLVES_PER_FREQUENCY;
        self.pairs += pairs;
        self.green_terms += pairs * green_terms_per_pair(k * size);
        Ok(())
    }

    /// One Froude–Krylov integral at wave number `k` (rad/m).
    fn froude_krylov_at(&mut self, k: f64) -> Result<()> {
        self.statics()?;
        let sizes = self.sizes.as_deref().unwrap_or(&[]);
        self.fk_points += crate::hydrodynamics::fk_points_at(sizes, k);
        Ok(())
    }

    /// `StripModel::coefficients` at wave frequency `omega` (rad/s), speed `speed` (m/s) and
    /// heading: the sections at the encounter frequency, the Froude–Krylov integral at the
    /// wave number and the Haskind one at the encounter wave number.
    fn coefficients_at(&mut self, omega: f64, speed: f64, heading: f64) -> Result<()> {
        let g = self.inputs.ship.g;
        let we = crate::waves::encounter_frequency(omega, speed, heading, g).abs();
        let floor = crate::hydrodynamics::StripOptions::default().min_encounter_frequency;
        self.sections_at(we)?;
        self.froude_krylov_at(omega * omega / g)?;
        self.froude_krylov_at(we.max(floor).powi(2) / g)
    }

    /// `StripModel::diffraction` at wave frequency `omega`: as [`Self::coefficients_at`]
    /// without the Haskind integral.
    fn diffraction_at(&mut self, omega: f64, heading: f64) -> Result<()> {
        let g = self.inputs.ship.g;
        let we = crate::waves::encounter_frequency(omega, self.inputs.speed, heading, g).abs();
        self.sections_at(we)?;
        self.froude_krylov_at(omega * omega / g)
    }

    /// The set-up's strip theory of a time-domain case (`hydro_source::time_domain_from`):
    /// the coefficients at the regular wave (or the sea's representative one) at the
    /// scenario's speed, or in still water at the natural roll frequency √(g·GM)/kxx (GM at
    /// least 0.05 m) at zero speed, and at speed the zero-speed ones at the encounter
    /// frequency (sections cached, two more Froude–Krylov integrals); an irregular sea's
    /// diffraction frequencies; the radiation memory's table.
    fn case_setup(&mut self, gm: f64) -> Result<()> {
        let inputs = self.inputs;
        if inputs.hydrodynamics != crate::hydro_source::Hydrodynamics::Strip {
            return Ok(());
        }
        let (g, heading) = (inputs.ship.g, inputs.heading());
        let representative = inputs.sea.as_ref().map(|s| s.representative_wave(g));
        let wave = inputs.wave.as_ref().or(representative.as_ref());
        match wave {
            Some(w) => {
                self.coefficients_at(w.omega, inputs.speed, w.heading)?;
                if inputs.speed > 0.0 {
                    let we = w.encounter_frequency(inputs.speed);
                    let floor =
                        crate::hydrodynamics::StripOptions::default().min_encounter_frequency;
                    let kk = we.max(floor).powi(2) / g;
                    self.froude_krylov_at(we * we / g)?;
                    self.froude_krylov_at(kk)?;
                }
            }
            None => {
                let omega_roll = (g * gm.max(0.05)).sqrt() / inputs.ship.kxx;
                self.coefficients_at(omega_roll, 0.0, PI)?;
            }
        }
        if let Some(sea) = &inputs.sea {
            for w in sea_diffraction_frequencies(sea) {
                self.diffraction_at(w, heading)?;
            }
        }
        if inputs.radiation == crate::radiation::Radiation::Memory {
            let scale = (g / inputs.ship.hull.lpp_m).sqrt();
            let (lo, hi) = crate::radiation::TABLE_BAND;
            let n = crate::radiation::TABLE_FREQUENCIES;
            for i in 0..n {
                let w = (lo + (hi - lo) * i as f64 / (n - 1) as f64) * scale;
                self.sections_at(w)?;
            }
            if let Some(w) = wave {
                self.sections_at(w.encounter_frequency(inputs.speed))?;
            }
        }
        Ok(())
    }
}

/// The frequencies (rad/s) an irregular sea's diffraction is computed at
/// (`sea::excitation`): each component's own, or [`GRID_FREQUENCIES`] evenly over the band.
///
/// [`GRID_FREQUENCIES`]: crate::sea::excitation::GRID_FREQUENCIES
fn sea_diffraction_frequencies(sea: &crate::sea_state::SeaInput) -> Vec<f64> {
    use crate::sea::excitation::{EXACT_COMPONENTS, GRID_FREQUENCIES};
    let omegas: Vec<f64> = sea
        .sea
        .components
        .components
        .iter()
        .map(|c| c.omega)
        .collect();
    if omegas.len() <= EXACT_COMPONENTS {
        return omegas;
    }
    let lo = omegas.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = omegas.iter().copied().fold(0.0, f64::max);
    let m = GRID_FREQUENCIES;
    (0..m)
        .map(|i| lo + (hi - lo) * i as f64 / (m - 1) as f64)
        .collect()
}

/// Terms of E1 per influence pair of a 2D section solve at x = K (B/2 + T) (K = σ²/g,
/// 1/m; B/2 + T of the widest and deepest section, m): `18 + 18 ln(1 + x)` up to x = 60,
/// then `92 (60/x)^0.7`. Why this form: the arguments K·(Y + i|X|) of a section's pairs
/// spread over |z| ≤ about 2x; the power series near the negative real axis and the
/// continued fraction elsewhere take more terms as |z| grows towards the asymptotic
/// radius 40, beyond which the asymptotic series takes fewer. Fitted to the counts of 48
/// solves (4 meshes: DTMB 5415 coarse and fine, box barge, Wigley; σ 0.2 to 12 rad/s,
/// `examples/budget_fit.rs`, `BENCHMARKS.md`): within 0.75–1.3 of every one.
pub fn green_terms_per_pair(x: f64) -> f64 {
    if x <= 60.0 {
        18.0 + 18.0 * x.max(0.0).ln_1p()
    } else {
        92.0 * (60.0 / x).powf(0.7)
    }
}

/// Estimate what `work` costs on the resolved `inputs` of command `command`. The mesh's
/// own statics come first: when the pressure integrals of the equilibrium alone (what the
/// estimate itself takes to find the periods and the wetted pieces) are above the limit,
/// the estimate stops there, before any of them is computed.
pub fn estimate(command: &str, inputs: &Inputs, work: Work<'_>) -> Result<Estimate> {
    let panels = inputs.ship.hull.mesh.panel_count();
    let mut e = Estimate {
        command: command.to_string(),
        panels,
        limit_s: limit_s(),
        ..Estimate::default()
    };
    let floor = EQUILIBRIUM_INTEGRALS * panels as f64 * PANEL_SECONDS;
    if floor > e.limit_s {
        e.pressure_integrals = EQUILIBRIUM_INTEGRALS;
        e.seconds = floor;
        e.within_limit = false;
        e.fields.push(format!(
            "hull ({panels} panels; its equilibrium alone, before the rest is estimated)"
        ));
        return Ok(e);
    }
    let mut field = |f: &str| e.fields.push(f.to_string());
    let te = encounter_period(inputs);
    let mut strip = StripWork::new(inputs);
    let mut integrals = 0.0;
    let mut evaluations = 0.0;
    let (mut runs, mut simulated, mut shortest, mut frequencies) = (0, 0.0, None, 0);
    match work {
        Work::Statics => integrals += EQUILIBRIUM_INTEGRALS,
        Work::Heeling => integrals += HEELING_INTEGRALS,
        Work::Criteria { time_domain } => {
            integrals += CRITERIA_INTEGRALS;
            if time_domain {
                // The gust in still water and in the scenario's wave, each a simulate.
                field("--time-domain");
                let one = estimate(command, inputs, Work::Simulate)?;
                let runs_of = if inputs.wave.is_some() { 2.0 } else { 1.0 };
                integrals += runs_of * one.pressure_integrals;
                evaluations += runs_of * one.evaluations;
                strip.solves += runs_of * one.strip_solves;
                strip.pairs += runs_of * one.influence_pairs;
                strip.green_terms += runs_of * one.green_function_terms;
                strip.fk_points += runs_of * one.fk_points;
                runs += runs_of as usize;
                simulated += runs_of * one.simulated_s;
                shortest = one.shortest_period_s;
            }
        }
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
            let (motions, gm, draft) = upright(inputs)?;
            let resolved = resolved_encounter_period(inputs, te, draft);
            let (rate, period) = evaluation_rate_at(motions, resolved, &inputs.solver);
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
            strip.case_setup(gm)?;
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
            let (motions, gm, draft) = upright(inputs)?;
            let resolved = resolved_encounter_period(inputs, te, draft);
            let (rate, period) = evaluation_rate_at(motions, resolved, &inputs.solver);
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
            strip.case_setup(gm)?;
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
            let heading = inputs.heading();
            if by_strip {
                for &w in omegas {
                    strip.coefficients_at(w, inputs.speed, heading)?;
                }
            }
            integrals += STABILITY_INTEGRALS / 2.0;
            if time_domain {
                // Each run: its own case (stability, coefficients at its frequency) and the
                // start-up plus RUN_PERIODS encounter periods at its own encounter frequency.
                field("--time-domain");
                let (g, v, mu) = (inputs.ship.g, inputs.speed, heading);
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
                        strip.coefficients_at(w, v, heading)?;
                    }
                }
                integrals += evaluations;
            }
        }
    }
    if strip.fk_points > 0.0 || strip.solves > 0.0 {
        // The estimate's own equilibrium for the wetted pieces.
        integrals += EQUILIBRIUM_INTEGRALS;
    }
    if strip.solves > 0.0 {
        e.fields.push(
            "the wave frequencies of strip theory (its price grows with the wave number)".into(),
        );
    }
    e.pressure_integrals = integrals;
    e.evaluations = evaluations;
    e.strip_solves = strip.solves;
    e.influence_pairs = strip.pairs;
    e.green_function_terms = strip.green_terms;
    e.fk_points = strip.fk_points;
    e.runs = runs;
    e.simulated_s = simulated;
    e.shortest_period_s = shortest;
    e.frequencies = frequencies;
    e.seconds = integrals * panels as f64 * PANEL_SECONDS
        + strip.pairs * PAIR_SECONDS
        + strip.green_terms * GREEN_TERM_SECONDS
        + strip.fk_points * FK_POINT_SECONDS;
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
                "{} strip-theory section solves with {} Green-function terms",
                n(self.strip_solves),
                n(self.green_function_terms)
            ));
        }
        if self.fk_points > 0.0 {
            parts.push(format!(
                "{} Froude–Krylov quadrature points",
                n(self.fk_points)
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
