//! The commands of `docs/interface.md` as plain functions from a [`Scenario`] to a serde
//! result: the CLI (`src/bin/heelwave.rs`) and the WebAssembly door (`src/wasm.rs`) are thin
//! adapters over exactly these, so the three doors print the same numbers and messages. Each
//! command resolves its scenario once (`resolve`), checks its own options, calls the core and
//! shapes the output (`outputs`); the computing happens in `simulation` and `analysis`.
//! Depends on: `scenario`, `requests`, `resolve`, `inputs`, `outputs`, `simulation`, `analysis`, `hydro_source`,
//! `hydrodynamics`, `hydrostatics`, `hull`, `ship`, `waves`, `pressure` (the benchmark
//! case), `setup` (the `*_in` variants take a campaign's shared set-up), `budget` (each
//! command's price, [`price`], checked before it computes), `commands` ([`estimate`] prices
//! through the command table), `error`.

pub use crate::analysis::crest_sweep::ProgressFn;
pub use crate::analysis::rao_time_domain::TimeDomainRao;
pub use crate::outputs::{
    AngleLimits, CoefficientsOut, CriteriaOut, HeelingOut, HydrostaticsOut, Loads, MathieuOut,
    RaoOut, Series, SimulationOut, SpectrumOut, StatsOut, SweepOut, WaveProfile, WeatherRun,
    WeatherTimeDomain,
};
pub use crate::requests::{
    CriteriaOptions, GmWaveRequest, GzRequest, HeelLimits, OmegaRange, ProbabilityRequest,
    RollStatsRequest, SimulateOptions, SweepRequest, GZ_LIMITS, GZ_WAVE_LIMITS,
};
pub use crate::resolve::HullReader;

use crate::analysis::{crest_sweep, gm_wave, mathieu as ince_strutt, rao_time_domain, spectrum};
use crate::budget::{Estimate, Work};
use crate::hydro_source::{Hydrodynamics, Source};
use crate::hydrodynamics::StripModel;
use crate::hydrostatics::{self, GzCurve, GzOptions};
use crate::inputs::Inputs;
use crate::scenario::Scenario;
use crate::setup::{Setup, SharedSetup};
use crate::ship::Ship;
use crate::simulation::{self, Case, Settled};
use crate::{Error, Result};

/// Resolve a scenario into a ship, with the notes of what was assumed.
pub fn resolve(scenario: &Scenario, read: HullReader) -> Result<(Ship, Vec<String>)> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    Ok((inputs.ship, inputs.notes))
}

/// `heelwave hydrostatics`.
pub fn hydrostatics(scenario: &Scenario, read: HullReader) -> Result<HydrostaticsOut> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::hydrostatics(&inputs)?.check()?;
    let Inputs { ship, notes, .. } = inputs;
    let (_, table) = hydrostatics::hydrostatics(&ship)?;
    Ok(HydrostaticsOut {
        table,
        kg_m: ship.kg,
        lcg_m: ship.lcg,
        hull: ship.hull.name.clone(),
        panels: ship.hull.mesh.panel_count(),
        notes,
    })
}

/// `heelwave gz`.
pub fn gz(scenario: &Scenario, request: &GzRequest, read: HullReader) -> Result<GzCurve> {
    request.check(GZ_LIMITS)?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::gz(&inputs, request)?.check()?;
    hydrostatics::gz_curve(
        &inputs.ship,
        &GzOptions {
            heel_max_deg: request.heel_max_deg,
            heel_step_deg: request.heel_step_deg,
        },
    )
}

/// Heels of a GZ request's grid.
fn heel_points(r: &GzRequest) -> usize {
    (r.heel_max_deg / r.heel_step_deg).round() as usize + 1
}

/// The inputs of `roll-stats`: no moment, the lever zero whatever the scenario says.
pub(crate) fn without_moment(inputs: &Inputs) -> Inputs {
    let mut quiet = inputs.clone();
    quiet.moment.lever = Some(crate::hydrostatics::LeverSpec::Lever(0.0));
    quiet
}

/// What each command costs on its resolved inputs with its parsed options (`budget`): the
/// one price its run checks before computing and the command table's `estimate` reports
/// (`commands::Command::estimate`, the page's `estimateCost`), so the two cannot differ.
pub mod price {
    use super::{heel_points, probability_work, Hydrodynamics, Inputs};
    use crate::budget::{estimate, Estimate, Work};
    use crate::requests::{GmWaveRequest, GzRequest, ProbabilityRequest, RollStatsRequest};
    use crate::Result;

    /// `hydrostatics`.
    pub fn hydrostatics(inputs: &Inputs) -> Result<Estimate> {
        estimate("hydrostatics", inputs, Work::Statics)
    }

    /// `gz` over the request's heels.
    pub fn gz(inputs: &Inputs, request: &GzRequest) -> Result<Estimate> {
        let points = heel_points(request);
        estimate("gz", inputs, Work::Gz { points })
    }

    /// `gz-wave` over the request's heels.
    pub fn gz_wave(inputs: &Inputs, request: &GzRequest) -> Result<Estimate> {
        let points = heel_points(request);
        estimate("gz-wave", inputs, Work::GzWave { points })
    }

    /// `heeling`.
    pub fn heeling(inputs: &Inputs) -> Result<Estimate> {
        estimate("heeling", inputs, Work::Heeling)
    }

    /// `criteria`, with the weather criterion's time-domain runs if asked.
    pub fn criteria(inputs: &Inputs, time_domain: bool) -> Result<Estimate> {
        estimate("criteria", inputs, Work::Criteria { time_domain })
    }

    /// One simulation, for `command` (`simulate`, and `spectrum` that runs one).
    pub fn simulate(command: &str, inputs: &Inputs) -> Result<Estimate> {
        estimate(command, inputs, Work::Simulate)
    }

    /// `sweep` (and `sweep-positions`) at `positions` crest positions.
    pub fn sweep(inputs: &Inputs, positions: usize, full: bool) -> Result<Estimate> {
        estimate("sweep", inputs, Work::Sweep { positions, full })
    }

    /// `gm-wave` at `positions` crest positions.
    pub fn gm_wave(inputs: &Inputs, positions: usize) -> Result<Estimate> {
        estimate("gm-wave", inputs, Work::GmWave { positions })
    }

    /// `mathieu`: the GM in the wave at the default sweep's crest positions.
    pub fn mathieu(inputs: &Inputs) -> Result<Estimate> {
        let positions = GmWaveRequest::default().positions()?.len();
        estimate("mathieu", inputs, Work::GmWave { positions })
    }

    /// `coefficients` at `omegas`, strip theory's solves when the scenario's source is strip.
    pub fn coefficients(inputs: &Inputs, omegas: &[f64]) -> Result<Estimate> {
        let strip = inputs.hydrodynamics == Hydrodynamics::Strip;
        let work = Work::Frequencies {
            omegas,
            strip,
            time_domain: false,
        };
        estimate("coefficients", inputs, work)
    }

    /// `rao` at `omegas` (strip theory), with the time-domain simulations if asked.
    pub fn rao(inputs: &Inputs, omegas: &[f64], time_domain: bool) -> Result<Estimate> {
        let work = Work::Frequencies {
            omegas,
            strip: true,
            time_domain,
        };
        estimate("rao", inputs, work)
    }

    /// `probability`: its share of the onsets on every realisation.
    pub fn probability(inputs: &Inputs, request: &ProbabilityRequest) -> Result<Estimate> {
        estimate("probability", inputs, probability_work(request))
    }

    /// `roll-stats` on inputs without the moment ([`super::roll_stats`]'s).
    pub fn roll_stats(quiet: &Inputs, request: &RollStatsRequest) -> Result<Estimate> {
        let work = Work::RollStats {
            seeds: request.seeds,
            record_s: request.record_s,
        };
        estimate("roll-stats", quiet, work)
    }
}

/// `heelwave heeling`: the lever (given, or sized for the target dynamic angle) with its
/// static and energy-balance dynamic angles.
pub fn heeling(scenario: &Scenario, read: HullReader) -> Result<HeelingOut> {
    heeling_in(scenario, read, None)
}

/// [`heeling`] with the still-water statics from a campaign's shared set-up, if given.
pub fn heeling_in(
    scenario: &Scenario,
    read: HullReader,
    shared: Option<&SharedSetup>,
) -> Result<HeelingOut> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::heeling(&inputs)?.check()?;
    let st = match shared {
        Some(shared) => shared.keyed().stability(&inputs.ship)?,
        None => hydrostatics::stability(&inputs.ship)?,
    };
    let m = simulation::moment_of(&inputs, &st)?;
    let mut notes = st.angle_notes();
    if let (Some(v), Some(s)) = (st.vanishing, m.heeling.static_angle_deg) {
        let s = s.abs().to_radians();
        if s > v {
            notes.push(match st.range_end(s) {
                Some(e) => format!(
                    "the static angle {:.1}° lies beyond the dip of GZ: the ship under this lever capsizes only past {:.1}°, the end of that positive range",
                    s.to_degrees(),
                    e.to_degrees()
                ),
                None => format!(
                    "the static angle {:.1}° lies beyond the dip of GZ, in a range positive to the end of the computed curve",
                    s.to_degrees()
                ),
            });
        }
    }
    // A null angle is said, with why (it was null without a word).
    let largest_gz = st
        .spline
        .gz
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let max_heel = st.spline.max_heel().to_degrees();
    let lever = m.heeling.lever_m.abs();
    if m.heeling.static_angle_deg.is_none() && st.spline.static_angle(lever).is_some() {
        notes.push(
            "static_angle_deg is null: GZ meets the heeling lever only beyond 90° of heel, which is no equilibrium of a ship that floats".to_string(),
        );
    } else if m.heeling.static_angle_deg.is_none() {
        notes.push(format!(
            "static_angle_deg is null: GZ (at most {} m) does not reach the heeling lever ({} m at upright) at any heel up to {max_heel:.0}°: no heel balances the moment, and the ship capsizes under it",
            crate::error::shown_number(largest_gz),
            crate::error::shown_number(m.heeling.lever_m)
        ));
    }
    if m.heeling.dynamic_angle_deg.is_none() && st.spline.dynamic_angle(lever).is_some() {
        notes.push(
            "dynamic_angle_deg is null: the righting energy reaches the work of the heeling lever only beyond 90° of heel: the ship capsizes under the sudden moment in still water".to_string(),
        );
    } else if m.heeling.dynamic_angle_deg.is_none() {
        notes.push(format!(
            "dynamic_angle_deg is null: the righting energy does not reach the work of the heeling lever at any heel up to {max_heel:.0}°: the ship capsizes under the sudden moment in still water"
        ));
    }
    Ok(HeelingOut {
        notes,
        lever_curve: crate::outputs::LeverCurveOut::of(|phi| m.lever_at(phi)),
        heeling: m.heeling,
        gm_m: st.gm,
        vanishing_angle_deg: st.vanishing.map(f64::to_degrees),
        moment_cause: m.words,
    })
}

/// `heelwave criteria`: the verdicts of IS Code 2008 Part A 2.2, 2.3 (with the windage),
/// 3.1 (a passenger ship) and the Level 1 checks of MSC.1/Circ.1627 on the scenario's
/// loading, the free-surface moment raising KG; with `time_domain` also the weather
/// criterion's scenario run in still water and in the scenario's wave.
pub fn criteria(scenario: &Scenario, time_domain: bool, read: HullReader) -> Result<CriteriaOut> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::criteria(&inputs, time_domain)?.check()?;
    let fluid = &inputs.ship;
    // The report shows KG as loaded and its free-surface correction: evaluate from the
    // solid KG with the moment.
    let solid = Ship::new(
        fluid.hull.clone(),
        fluid.mass,
        fluid.kg - inputs.free_surface_rise_m,
        fluid.lcg,
        fluid.kxx,
        fluid.kyy,
        fluid.rho,
        fluid.g,
    );
    let mut report = crate::criteria::evaluate(&solid, &inputs.officer)?;
    report.notes.splice(0..0, inputs.notes.iter().cloned());
    let weather_time_domain = match (&report.weather, time_domain) {
        (Some(w), true) => Some(weather_in_time_domain(scenario, w, read)?),
        (None, true) => {
            report.notes.push(
                "weather criterion in the time domain not run: give criteria.windage_area_m2 and criteria.windage_height_m".into(),
            );
            None
        }
        _ => None,
    };
    Ok(CriteriaOut {
        hull: fluid.hull.name.clone(),
        report,
        weather_time_domain,
    })
}

/// The weather criterion's scenario in the time domain: the wind cause with the gust shape,
/// in still water and in the scenario's wave, beside the a/b balance of `w`.
fn weather_in_time_domain(
    scenario: &Scenario,
    w: &crate::criteria::is_code::WeatherCriterion,
    read: HullReader,
) -> Result<WeatherTimeDomain> {
    let mut gust = scenario.clone();
    gust.heeling.cause = Some(crate::scenario::HeelingCause {
        kind: crate::scenario::CauseKind::Wind,
        ..Default::default()
    });
    gust.heeling.shape = crate::inputs::MomentShape::Gust;
    gust.heeling.lever_m = None;
    let run = |s: &Scenario| -> Result<(WeatherRun, Option<f64>)> {
        let out = simulate(s, read)?;
        let sea = match (out.wave_length_m, out.wave_height_m) {
            (Some(l), Some(h)) => format!(
                "regular wave λ {l:.1} m, H {h:.2} m, {}",
                crate::waves::heading_words(
                    s.wave.as_ref().map_or(0.0, |w| w.heading_deg.to_radians())
                )
            ),
            _ => "still water".into(),
        };
        Ok((
            WeatherRun {
                dynamic_angle_deg: out.dynamic_angle_deg,
                max_roll_deg: out.max_roll_deg,
                capsized: out.capsized,
                angle_limits: out.angle_limits,
                sea,
            },
            out.energy_balance_dynamic_angle_deg,
        ))
    };
    let mut still = gust.clone();
    still.wave = None;
    still.sea_state = None;
    let (still_water, balance) = run(&still)?;
    let mut notes = vec![
        "the Code's scenario: the ship under the steady wind lw1 rolled to windward to φ0 − φ1 and released at rest there under the gust lw2; the time domain adds what the Code leaves out (heave and pitch coupling, the roll damping, and in the wave the changing waterplane)".to_string(),
    ];
    let wave = match &scenario.wave {
        Some(_) => Some(run(&gust)?.0),
        None if scenario.sea_state.is_some() => {
            notes.push("the scenario's sea state is not used here: the gust runs in still water and in a regular wave (give wave); in an irregular sea the probability command gives the distribution of the dynamic angle".into());
            None
        }
        None => {
            notes.push("no wave in the scenario: give wave to run the gust in a regular head or following wave".into());
            None
        }
    };
    Ok(WeatherTimeDomain {
        roll_back_heel_deg: w.roll_back_heel_deg.unwrap_or(f64::NAN),
        gust_lever_m: w.lw2_m,
        area_balance_angle_deg: balance,
        phi2_deg: w.phi2_deg,
        still_water,
        wave,
        notes,
    })
}

/// Build the case of a scenario.
pub fn case(scenario: &Scenario, read: HullReader) -> Result<Case> {
    case_in(scenario, read, None)
}

/// [`case`] with the statics and coefficients from a campaign's shared set-up, if given
/// (the same case, built faster when another case had the same hull and loading).
pub fn case_in(
    scenario: &Scenario,
    read: HullReader,
    shared: Option<&SharedSetup>,
) -> Result<Case> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    case_of(&inputs, shared)
}

/// The case of a scenario's resolved `inputs`, with the shared set-up if given.
fn case_of(inputs: &Inputs, shared: Option<&SharedSetup>) -> Result<Case> {
    match shared {
        Some(shared) => Case::with_setup(inputs, &shared.keyed()),
        None => Case::new(inputs),
    }
}

/// `heelwave simulate`.
pub fn simulate(scenario: &Scenario, read: HullReader) -> Result<SimulationOut> {
    simulate_with(scenario, read, SimulateOptions::default())
}

/// Points of the wave profile along the hull in the output.
const PROFILE_POINTS: usize = 41;

/// The time-domain run of `simulate`, with options.
pub fn simulate_with(
    scenario: &Scenario,
    read: HullReader,
    options: SimulateOptions,
) -> Result<SimulationOut> {
    simulate_in(scenario, read, options, None)
}

/// [`simulate_with`] with the set-up from a campaign's shared set-up, if given.
pub fn simulate_in(
    scenario: &Scenario,
    read: HullReader,
    options: SimulateOptions,
    shared: Option<&SharedSetup>,
) -> Result<SimulationOut> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::simulate("simulate", &inputs)?.check()?;
    let case = case_of(&inputs, shared)?;
    let crest_position = scenario.heeling.crest_position;
    let run = simulation::run(&case)?;
    let r = &run.response;
    let mut series = Series::default();
    let mut loads = options.loads.then(Loads::default);
    // The loads at each sample, from the same model the integrator ran (for export/checks):
    // with radiation memory, the memory's equations with the memory states at the sample
    // (their force is in the radiation terms).
    let schedule = case.schedule(run.t_on);
    let mut model = case.model(schedule);
    let mut memory = case
        .memory
        .as_deref()
        .map(|m| crate::radiation::MemorySystem {
            model: case.memory_model(m, schedule),
            memory: m,
        });
    let ns = memory.as_ref().map_or(0, |m| m.memory.states());
    let mut dx = vec![0.0; ns];
    for (i, s) in run.samples.iter().enumerate() {
        series.push(simulation::series_row(&case, s));
        series
            .wave_elevation_at_g_m
            .push(case.elevation_at_g(s.0, &s.1));
        if let Some(l) = loads.as_mut() {
            l.push(&match memory.as_mut() {
                Some(m) => m.loads(s.0, &s.1, &run.sample_memory[i * ns..(i + 1) * ns], &mut dx),
                None => model.loads(s.0, &s.1),
            });
        }
    }
    let profile = simulation::wave_profile(&case, run.t_on, &run.y_on, PROFILE_POINTS);
    let g = case.ship.g;
    Ok(SimulationOut {
        dynamic_angle_deg: r.dynamic_angle.map(|d| d.0.to_degrees()),
        t_peak_s: r.dynamic_angle.map(|d| d.1),
        max_roll_deg: r.max_roll.to_degrees(),
        mean_roll_deg: r.mean_roll.to_degrees(),
        static_angle_deg: case.heeling.static_angle_deg,
        energy_balance_dynamic_angle_deg: case.heeling.dynamic_angle_deg,
        capsized: r.capsize.is_some(),
        capsize_time_s: r.capsize.map(|c| c.0),
        capsize_angle_deg: case.capsize_angle.to_degrees(),
        t_moment_s: run.t_on,
        lever_m: case.heeling.lever_m,
        moment_kn_m: case.heeling.moment_kn_m,
        crest_position,
        natural_roll_period_s: case.roll_period,
        gm_m: case.stability.gm,
        encounter_frequency_rad_s: case.omega_e,
        sea_state: inputs
            .sea
            .as_ref()
            .map(|s| crate::outputs::SeaStateOut::of(s, case.omega_e)),
        wave_length_m: case.wave.map(|w| crate::waves::wavelength(w.omega, g)),
        wave_height_m: case.wave.map(|w| 2.0 * w.amplitude),
        settle_time_s: case.t_settle,
        hydrodynamics: case.hydro.method.clone(),
        stats: run.stats().into(),
        series,
        loads,
        wave_profile: WaveProfile {
            x_m: profile.iter().map(|p| p.0).collect(),
            elevation_m: profile.iter().map(|p| p.1).collect(),
        },
        notes: case.notes.clone(),
        damping: damping_out(&case),
        moment_cause: case.moment_cause.clone(),
        angle_limits: crate::outputs::AngleLimits::of_run(
            r.dynamic_angle.map(|d| d.0.to_degrees()),
            r.max_roll.to_degrees(),
            case.stability.deck_edge.map(f64::to_degrees),
            case.downflooding.map(f64::to_degrees),
            case.range_end.map(f64::to_degrees),
            r.capsize.map(|_| case.capsize_angle.to_degrees()),
        ),
    })
}

/// `heelwave sweep`: the dynamic angle against crest position, every branch started from the
/// one shared start-up. `progress(done, total)` is called after each position.
pub fn sweep(
    scenario: &Scenario,
    request: &SweepRequest,
    read: HullReader,
    progress: &mut dyn ProgressFn,
) -> Result<SweepOut> {
    sweep_in(scenario, request, read, progress, None)
}

/// [`sweep`] with the set-up from a campaign's shared set-up, if given.
pub fn sweep_in(
    scenario: &Scenario,
    request: &SweepRequest,
    read: HullReader,
    progress: &mut dyn ProgressFn,
    shared: Option<&SharedSetup>,
) -> Result<SweepOut> {
    let positions = request.positions()?;
    sweep_at_in(scenario, &positions, request.full, read, progress, shared)
}

/// The sweep at an explicit list of crest positions (x/Lpp; what one Web Worker of the
/// page's pool runs): each checked, the scenario resolved and the start-up run once.
pub fn sweep_at(
    scenario: &Scenario,
    positions: &[f64],
    full: bool,
    read: HullReader,
    progress: &mut dyn ProgressFn,
) -> Result<SweepOut> {
    sweep_at_in(scenario, positions, full, read, progress, None)
}

/// [`sweep_at`] with the set-up from a campaign's shared set-up, if given.
pub fn sweep_at_in(
    scenario: &Scenario,
    positions: &[f64],
    full: bool,
    read: HullReader,
    progress: &mut dyn ProgressFn,
    shared: Option<&SharedSetup>,
) -> Result<SweepOut> {
    if positions.len() > crate::budget::MAX_ITEMS {
        return Err(Error::field(
            "positions",
            positions.len(),
            format!("at most {} crest positions", crate::budget::MAX_ITEMS),
        ));
    }
    for &c in positions {
        crest_sweep::check_position("crest_position", c)?;
    }
    let inputs = crate::resolve::resolve(scenario, read)?;
    crate::command_seas::check("sweep", "sweep", &inputs)?;
    price::sweep(&inputs, positions.len(), full)?.check()?;
    let case = case_of(&inputs, shared)?;
    let settled = simulation::settle(&case)?;
    sweep_positions(&case, &settled, positions, full, progress)
}

/// The sweep over given positions from a shared start-up.
pub fn sweep_positions(
    case: &Case,
    settled: &Settled,
    positions: &[f64],
    full: bool,
    progress: &mut dyn ProgressFn,
) -> Result<SweepOut> {
    let (branches, stats) = crest_sweep::branches(case, settled, positions, full, progress)?;
    let mut out = SweepOut {
        energy_balance_dynamic_angle_deg: case.heeling.dynamic_angle_deg,
        lever_m: case.heeling.lever_m,
        stats: Some(stats.into()),
        damping: damping_out(case),
        ..SweepOut::default()
    };
    for b in branches {
        let r = &b.response;
        out.crest_position.push(b.crest_position);
        out.dynamic_angle_deg
            .push(r.dynamic_angle.map(|d| d.0.to_degrees()));
        out.max_roll_deg.push(r.max_roll.to_degrees());
        out.capsized.push(r.capsize.is_some());
        out.t_moment_s.push(b.t_on);
    }
    Ok(out)
}

/// `heelwave gm-wave`: quasi-static GM on the scenario's wave against crest position, the
/// pressure hydrostatic below the local surface.
pub fn gm_wave(
    scenario: &Scenario,
    request: &GmWaveRequest,
    read: HullReader,
) -> Result<gm_wave::GmInWave> {
    gm_wave_with(scenario, request, gm_wave::WavePressure::Hydrostatic, read)
}

/// `heelwave gm-wave --pressure P`: [`gm_wave`] with the chosen pressure on the hull.
pub fn gm_wave_with(
    scenario: &Scenario,
    request: &GmWaveRequest,
    pressure: gm_wave::WavePressure,
    read: HullReader,
) -> Result<gm_wave::GmInWave> {
    let positions = request.positions()?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::gm_wave(&inputs, positions.len())?.check()?;
    let wave = inputs.require_wave("gm-wave", "gm-wave")?;
    gm_wave::gm_in_wave_with(&inputs.ship, wave, &positions, pressure)
}

/// `heelwave coefficients`: radiation and excitation coefficients at the scenario's speed
/// and heading (head sea when the scenario has no wave) over a range of wave frequencies, as
/// the scenario's source gives them (strip theory, or the panel-code files).
pub fn coefficients(
    scenario: &Scenario,
    range: &OmegaRange,
    read: HullReader,
) -> Result<CoefficientsOut> {
    let omegas = range.values()?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::coefficients(&inputs, &omegas)?.check()?;
    let Some(source) = Source::new(&inputs.ship, &inputs.hydrodynamics)? else {
        return Err(Error::field(
            "hydrodynamics",
            "\"none\"",
            "has no coefficients: use `strip` or a WAMIT path",
        ));
    };
    let mut out = CoefficientsOut::default();
    for &w in &omegas {
        out.push(&source.at(w, inputs.speed, inputs.heading())?);
    }
    Ok(out)
}

/// `heelwave rao`: heave and pitch RAOs from the linear equations with the scenario's
/// strip-theory coefficients at its speed and heading (head sea without a wave), and with
/// `time_domain` the same read off simulations of the nonlinear model at the scenario's wave
/// steepness (the default wave's without one), no heeling moment.
pub fn rao(
    scenario: &Scenario,
    range: &OmegaRange,
    time_domain: bool,
    read: HullReader,
) -> Result<RaoOut> {
    let omegas = range.values()?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    let (speed, heading) = (inputs.speed, inputs.heading());
    if inputs.hydrodynamics != Hydrodynamics::Strip {
        return Err(Error::field(
            "hydrodynamics",
            format!("\"{}\"", inputs.hydrodynamics.as_str()),
            "the linear RAOs need `strip` (WAMIT results: use the coefficients command)",
        ));
    }
    price::rao(&inputs, &omegas, time_domain)?.check()?;
    let model = StripModel::new(&inputs.ship)?;
    let raos = crate::hydrodynamics::rao(
        &inputs.ship,
        |w| model.coefficients(w, speed, heading),
        &omegas,
        speed,
        heading,
    )?;
    let steepness = scenario
        .wave
        .as_ref()
        .and_then(|w| w.steepness)
        .or(crate::scenario::Wave::default().steepness)
        .unwrap_or_default();
    let time_domain = if time_domain {
        Some(rao_time_domain::time_domain_raos(
            &inputs, &raos, heading, steepness,
        )?)
    } else {
        None
    };
    // Roll at an oblique heading: the linear roll equation of the time domain, its quadratic
    // damping linearised at the response to waves of the same steepness.
    let roll = if crate::waves::is_oblique(heading) {
        let d = inputs.damping();
        let g = inputs.ship.g;
        let roll = crate::hydrodynamics::roll_rao(
            &inputs.ship,
            &omegas,
            speed,
            heading,
            |w| 0.5 * steepness * crate::waves::wavelength(w, g),
            (d.alpha_per_s, d.beta_per_rad),
        )?;
        Some(roll)
    } else {
        None
    };
    Ok(RaoOut {
        omega_rad_s: omegas.clone(),
        omega_e_rad_s: raos.iter().map(|r| r.omega_e.abs()).collect(),
        heave_per_a: raos.iter().map(|r| r.heave_per_a).collect(),
        pitch_per_ka: raos.iter().map(|r| r.pitch_per_ka).collect(),
        heave_phase_deg: raos.iter().map(|r| r.heave_phase_deg).collect(),
        pitch_phase_deg: raos.iter().map(|r| r.pitch_phase_deg).collect(),
        time_domain,
        roll_per_ka: roll
            .as_ref()
            .map(|r| r.iter().map(|r| r.roll_per_ka).collect()),
        roll_phase_deg: roll
            .as_ref()
            .map(|r| r.iter().map(|r| r.roll_phase_deg).collect()),
        method: model.coefficients(omegas[0], speed, heading)?.method,
    })
}

/// Spectral peaks reported by `spectrum`.
const SPECTRUM_PEAKS: usize = 4;

/// `heelwave spectrum`: simulate the scenario and analyse the transient roll after the onset
/// (the paper's Fig. 11).
pub fn spectrum(scenario: &Scenario, read: HullReader) -> Result<SpectrumOut> {
    spectrum_in(scenario, read, None)
}

/// [`spectrum`] with the set-up from a campaign's shared set-up, if given.
pub fn spectrum_in(
    scenario: &Scenario,
    read: HullReader,
    shared: Option<&SharedSetup>,
) -> Result<SpectrumOut> {
    let sim = simulate_in(scenario, read, SimulateOptions::default(), shared)?;
    let s = &sim.series;
    let i0 = s.t_s.iter().position(|&t| t >= sim.t_moment_s).unwrap_or(0);
    let spec =
        spectrum::amplitude_spectrum(&s.t_s[i0..], &s.roll_deg[i0..], spectrum::Window::Hann)?;
    let peaks = spectrum::peaks(&spec, SPECTRUM_PEAKS);
    Ok(SpectrumOut {
        spectrum: spec,
        peaks,
        natural_roll_frequency_rad_s: 2.0 * std::f64::consts::PI / sim.natural_roll_period_s,
        encounter_frequency_rad_s: sim.encounter_frequency_rad_s,
    })
}

/// The δ grid of the `mathieu` chart: from, to, points.
pub const MATHIEU_DELTA: (f64, f64, usize) = (0.0, 2.5, 101);
/// The ε grid of the `mathieu` chart: from, to, points.
pub const MATHIEU_EPSILON: (f64, f64, usize) = (0.0, 1.0, 41);

/// `heelwave mathieu`: the operating point of the upright ship in the scenario's wave (mean
/// GM and its amplitude from the quasi-static GM in the wave at the crest positions of the
/// default sweep, the encounter frequency, the linear roll damping) on the Ince–Strutt chart
/// (the paper's Fig. 18); the GM with the pressure hydrostatic below the local surface (as
/// `gm-wave`'s default), said in the output's `pressure`.
pub fn mathieu(scenario: &Scenario, read: HullReader) -> Result<MathieuOut> {
    mathieu_with(scenario, gm_wave::WavePressure::Hydrostatic, read)
}

/// `heelwave mathieu --pressure P`: [`mathieu`] with the GM in the wave under the chosen
/// pressure.
pub fn mathieu_with(
    scenario: &Scenario,
    pressure: gm_wave::WavePressure,
    read: HullReader,
) -> Result<MathieuOut> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    let wave = inputs.require_wave("mathieu", "the Mathieu chart")?;
    let ship = &inputs.ship;
    let positions = GmWaveRequest::default().positions()?;
    price::mathieu(&inputs)?.check()?;
    let gm = gm_wave::gm_in_wave_with(ship, wave, &positions, pressure)?;
    let we = wave.encounter_frequency(inputs.speed);
    let (gm_m, gm_a) = (
        0.5 * (gm.gm_max_m + gm.gm_min_m),
        0.5 * (gm.gm_max_m - gm.gm_min_m),
    );
    let alpha = inputs.damping().alpha_per_s;
    let point = ince_strutt::operating_point(gm_m, gm_a, we, ship.kxx, ship.g, alpha)?;
    let chart = ince_strutt::stability_chart(MATHIEU_DELTA, MATHIEU_EPSILON, point.damping)?;
    Ok(MathieuOut {
        chart,
        operating_point: point,
        gm_mean_m: gm_m,
        gm_amplitude_m: gm_a,
        encounter_frequency_rad_s: we,
        pressure,
        pressure_model: pressure.describe(),
    })
}

/// The mesh of a scenario's hull and how it floats at the scenario's loading: panels,
/// enclosed volume, upright draft and GMt, GZ at 30° (`meshFigures` in the WebAssembly door,
/// which sets an imported mesh beside its time-domain mesh of `mesh_stations`).
pub fn mesh_figures(scenario: &Scenario, read: HullReader) -> Result<crate::outputs::MeshFigures> {
    let inputs = crate::resolve::resolve(scenario, read)?;
    crate::budget::estimate("mesh-figures", &inputs, Work::Gz { points: 0 })?.check()?;
    let ship = &inputs.ship;
    let (pose, table) = hydrostatics::hydrostatics(ship)?;
    let (_, gz_30) = hydrostatics::balance_at_heel(
        ship,
        30f64.to_radians(),
        Some((pose.z_g, pose.trim)),
        &mut crate::pressure::Workspace::default(),
    )?;
    Ok(crate::outputs::MeshFigures {
        panels: ship.hull.mesh.panel_count(),
        mesh_stations: scenario.mesh_stations,
        enclosed_volume_m3: ship.hull.mesh.volume_and_centroid().0,
        // In the scenario's own terms, so that it can be given back as a loading: KG before
        // the free-surface rise, LCG as `loading.lcg_m` reads it (from the AP, or the mesh's
        // own x for a bare mesh without `hull_ap_x_m`: `resolve`'s `lcg_of`).
        loading: crate::scenario::Loading {
            displacement_t: Some(ship.mass / 1000.0),
            draft_m: None,
            kg_m: Some(ship.kg - inputs.free_surface_rise_m),
            lcg_m: Some(if ship.hull.from_mesh && scenario.hull_ap_x_m.is_none() {
                ship.lcg
            } else {
                ship.lcg - ship.hull.ap_x_m
            }),
            kxx_m: Some(ship.kxx),
            kyy_m: Some(ship.kyy),
            free_surface_moment_t_m: scenario.loading.free_surface_moment_t_m,
        },
        draft_m: table.draft_m,
        gmt_m: table.gmt_m,
        gz_30_m: gz_30,
    })
}

/// `heelwave decay-fit`: fit α and β to a roll-decay record (CSV of t s, roll deg).
pub fn decay_fit(csv: &str) -> Result<crate::analysis::roll_decay::DecayFit> {
    let (t, roll) = crate::analysis::roll_decay::parse_decay_csv(csv)?;
    crate::analysis::roll_decay::fit_decay(&t, &roll)
}

/// `heelwave gz-wave`: the GZ curve on the scenario's wave with its crest at
/// `heeling.crest_position`, quasi-static (balanced in sinkage and trim), beside the
/// still-water curve.
pub fn gz_wave(
    scenario: &Scenario,
    request: &GzRequest,
    read: HullReader,
) -> Result<gm_wave::GzInWave> {
    gz_wave_with(scenario, request, gm_wave::WavePressure::Hydrostatic, read)
}

/// `heelwave gz-wave --pressure P`: [`gz_wave`] with the chosen pressure on the hull.
pub fn gz_wave_with(
    scenario: &Scenario,
    request: &GzRequest,
    pressure: gm_wave::WavePressure,
    read: HullReader,
) -> Result<gm_wave::GzInWave> {
    request.check(GZ_WAVE_LIMITS)?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    price::gz_wave(&inputs, request)?.check()?;
    gm_wave::gz_in_wave_with(
        &inputs.ship,
        inputs.require_wave("gz-wave", "gz-wave")?,
        inputs.moment.crest_position,
        (
            request.heel_max_deg.to_radians(),
            request.heel_step_deg.to_radians(),
        ),
        pressure,
    )
}

/// What a command would cost on a scenario with its options, without computing it: what the
/// page asks before it runs a linked case (`estimateCost`). `command` is a command of the
/// table (`commands::TABLE`) with the options object its run takes (`null` or `{}`: its
/// defaults), priced by its entry from the options as its run reads them (the same
/// refusals), or `sweep-positions` with `{positions: [...], full}` (the page's workers'
/// `sweepPositions`). `within_limit` false means the command would refuse it.
pub fn estimate(
    command: &str,
    scenario: &Scenario,
    options: &serde_json::Value,
    read: HullReader,
) -> Result<Estimate> {
    let empty = serde_json::Value::Object(Default::default());
    let options = if options.is_null() { &empty } else { options };
    if !options.is_object() {
        return Err(Error::option("options", options, "must be a JSON object"));
    }
    if command == SWEEP_POSITIONS {
        #[derive(serde::Deserialize, Default)]
        #[serde(deny_unknown_fields, default)]
        struct Positions {
            positions: Vec<f64>,
            full: bool,
        }
        let r: Positions = serde_json::from_value(options.clone()).map_err(|e| {
            Error::option(
                "sweep-positions options",
                "…",
                crate::error::quoted_user_text(&e.to_string()),
            )
        })?;
        let inputs = crate::resolve::resolve(scenario, read)?;
        return price::sweep(&inputs, r.positions.len(), r.full);
    }
    let context = crate::commands::Context { read, shared: None };
    match crate::commands::price_of(command) {
        Some(price) => price(scenario, options, &context),
        None => Err(Error::option(
            "command",
            format!("\"{}\"", crate::error::user_text(command)),
            format!(
                "must be one of {}, {SWEEP_POSITIONS}",
                crate::commands::NAMES.join(", ")
            ),
        )),
    }
}

/// The page's workers' sweep at explicit crest positions (`sweepPositions`), which
/// [`estimate`] prices beside the table's commands.
pub const SWEEP_POSITIONS: &str = "sweep-positions";

/// The wave-integral benchmark case of `BENCHMARKS.md`, shared by the criterion bench and the
/// WebAssembly timing script so both time the same thing: DTMB 5415 at the paper's loading on
/// the given mesh, a following wave of ω 0.6283 rad/s and H = λ/40, G 12 m along the wave,
/// heeled 0.3 rad and trimmed 0.01 rad, at t = 3 s.
pub fn wave_integral_benchmark(
    density: crate::hull::MeshDensity,
) -> Result<(Ship, crate::pressure::Pose, crate::waves::RegularWave, f64)> {
    let hull = crate::hull::builtin_hull("dtmb5415", density)?;
    let ship = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
    let wave = crate::waves::RegularWave::new(0.025 * 156.1, 0.6283, 0.0, 9.81);
    let pose = crate::pressure::Pose {
        x_g: 12.0,
        z_g: -1.39,
        heel: 0.3,
        trim: 0.01,
    };
    Ok((ship, pose, wave, 3.0))
}

/// The work of a probability request: its share of the onsets on every realisation.
fn probability_work(r: &crate::requests::ProbabilityRequest) -> Work<'static> {
    Work::Probability {
        seeds: r.seeds,
        onsets: share_of(r).of(r.onsets),
        record_s: r.record_s,
    }
}

/// The onsets a request runs: its `part`, or all.
fn share_of(
    r: &crate::requests::ProbabilityRequest,
) -> crate::analysis::dynamic_probability::OnsetShare {
    use crate::analysis::dynamic_probability::OnsetShare;
    r.part.map_or(OnsetShare::ALL, |p| OnsetShare {
        index: p.index,
        count: p.count,
    })
}

/// `heelwave probability`: the dynamic angle in an irregular sea as a probability
/// (`analysis::dynamic_probability`): the moment switched on at `request.onsets` instants of
/// each of `request.seeds` realisations, each branching from the realisation's dense output
/// (with `request.part`, only that share of the onsets).
/// `progress(done, total)` after each onset.
pub fn probability(
    scenario: &Scenario,
    request: &crate::requests::ProbabilityRequest,
    read: HullReader,
    progress: &mut dyn ProgressFn,
) -> Result<crate::outputs::ProbabilityOut> {
    probability_watched(scenario, request, read, progress, &mut |_, _| {})
}

/// [`probability`], with `record(k, fraction)` while realisation k (from 0) is simulated
/// before its onsets (the share of its start-up and record done, in hundredths, then 1):
/// the page's progress during a long record. The same numbers as [`probability`].
pub fn probability_watched(
    scenario: &Scenario,
    request: &crate::requests::ProbabilityRequest,
    read: HullReader,
    progress: &mut dyn ProgressFn,
    record: &mut dyn FnMut(usize, f64),
) -> Result<crate::outputs::ProbabilityOut> {
    use crate::analysis::dynamic_probability as dp;
    request.check()?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    crate::command_seas::check("probability", "probability", &inputs)?;
    price::probability(&inputs, request)?.check()?;
    let case = case_of(&inputs, None)?;
    let seeds = dp::seeds(&case, request.seeds)?;
    let extra: Vec<f64> = request
        .thresholds_deg
        .iter()
        .map(|d| d.to_radians())
        .collect();
    // The downflooding threshold: the request's when given, else the scenario's
    // `criteria.downflooding_angle_deg` (the one `simulate` and `criteria` use), else none.
    let (downflooding, downflooding_source) = match (request.downflooding_deg, case.downflooding) {
        (Some(d), _) => (Some(d.to_radians()), "option"),
        (None, Some(d)) => (Some(d), "scenario"),
        (None, None) => (None, "none"),
    };
    let mut notes = case.notes.clone();
    if let Some(w) = zero_damping_warning(&inputs, "the exceedance probabilities") {
        notes.insert(0, w);
    }
    match (request.downflooding_deg, case.downflooding) {
        (Some(d), Some(s)) if (d.to_radians() - s).abs() > 1e-12 => notes.push(format!(
            "downflooding threshold {}° from the option, not the scenario's criteria.downflooding_angle_deg {}°",
            crate::error::shown_number(d),
            crate::error::shown_number(s.to_degrees())
        )),
        (None, None) => notes.push(
            "no downflooding threshold: give criteria.downflooding_angle_deg in the scenario (or the downflooding_deg option)".into(),
        ),
        _ => {}
    }
    let thresholds = dp::thresholds(&case, downflooding, &extra);
    let plan = dp::OnsetPlan {
        onsets: request.onsets,
        record_s: request.record_s,
        confidence: request.confidence,
    };
    let p = dp::probability(
        &case,
        &inputs,
        &seeds,
        plan,
        share_of(request),
        &thresholds,
        &mut |d, t| progress(d, t),
        record,
    )?;
    let mut out = crate::outputs::ProbabilityOut {
        onsets: request.onsets,
        seeds,
        record_s: request.record_s,
        energy_balance_dynamic_angle_deg: case.heeling.dynamic_angle_deg,
        lever_m: case.heeling.lever_m,
        capsize_angle_deg: case.capsize_angle.to_degrees(),
        natural_roll_period_s: case.roll_period,
        settle_time_s: case.t_settle,
        sea_state: sea_out(&inputs, &case),
        hydrodynamics: case.hydro.method.clone(),
        downflooding_angle_deg: downflooding.map(f64::to_degrees),
        downflooding_source: downflooding_source.into(),
        notes,
        damping: damping_out(&case),
        part: request.part,
        ..Default::default()
    };
    fill_probability(&mut out, &p);
    Ok(out)
}

/// The samples and statistics of `p` into `out` (the rest of `out` is the caller's).
fn fill_probability(
    out: &mut crate::outputs::ProbabilityOut,
    p: &crate::analysis::dynamic_probability::Probability,
) {
    let deg = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
    out.dynamic_angle_deg = p.samples.iter().map(|s| s.angle.to_degrees()).collect();
    out.t_moment_s = p.samples.iter().map(|s| s.t_on).collect();
    out.roll_at_onset_deg = p.samples.iter().map(|s| s.roll_on.to_degrees()).collect();
    out.seed = p.samples.iter().map(|s| s.seed).collect();
    out.capsized = p.samples.iter().map(|s| s.capsized).collect();
    out.onset_index = p.samples.iter().map(|s| s.onset).collect();
    out.without_peak = p.samples.iter().map(|s| s.no_peak).collect();
    out.no_peak = p.samples.iter().filter(|s| s.no_peak).count();
    out.exceedance = p
        .exceedance
        .iter()
        .map(|(t, e)| crate::outputs::ExceedanceOut::of(&t.name, t.angle, e))
        .collect();
    out.convergence = p
        .convergence
        .iter()
        .map(|(t, c)| crate::outputs::ConvergenceOut {
            name: t.name.clone(),
            threshold_deg: t.angle.to_degrees(),
            n: c.iter().map(|e| e.n).collect(),
            probability: c.iter().map(|e| e.p).collect(),
            lower: c.iter().map(|e| e.lower).collect(),
            upper: c.iter().map(|e| e.upper).collect(),
        })
        .collect();
    out.histogram_edges_deg = deg(&p.histogram.0);
    out.histogram_counts = p.histogram.1.clone();
    out.exceedance_curve_deg = p
        .exceedance_curve
        .iter()
        .map(|e| e.0.to_degrees())
        .collect();
    out.exceedance_curve_probability = p.exceedance_curve.iter().map(|e| e.1).collect();
    out.exceedance_band_deg = p.exceedance_band.iter().map(|e| e.0.to_degrees()).collect();
    out.exceedance_band_lower = p.exceedance_band.iter().map(|e| e.1).collect();
    out.exceedance_band_upper = p.exceedance_band.iter().map(|e| e.2).collect();
    out.slot_s = p.slot_s;
    out.stats = p.stats.into();
}

/// `probabilityMerge`: the shares of a probability run split over workers (`part` 0 to
/// count − 1 of the same scenario and options, in any order) as one result, the numbers of
/// the whole run: the samples put back seed by seed in onset order and their statistics
/// made again (`dynamic_probability::summarise`).
pub fn probability_merge(
    parts: &[crate::outputs::ProbabilityOut],
) -> Result<crate::outputs::ProbabilityOut> {
    use crate::analysis::dynamic_probability as dp;
    let bad = |why: &str| Error::field("parts", parts.len(), why.to_string());
    let first = parts
        .first()
        .ok_or_else(|| bad("need at least one share"))?;
    let count = first.part.map_or(1, |p| p.count);
    let mut indices: Vec<usize> = parts
        .iter()
        .map(|p| p.part.map_or(0, |q| q.index))
        .collect();
    indices.sort_unstable();
    if parts.len() != count
        || indices.iter().enumerate().any(|(i, &k)| i != k)
        || parts.iter().any(|p| p.part.map_or(1, |q| q.count) != count)
    {
        return Err(bad("need every share of one run, each once"));
    }
    let confidence = first.exceedance.first().map_or(0.95, |e| e.confidence);
    for p in parts {
        if p.onsets != first.onsets
            || p.seeds != first.seeds
            || p.record_s != first.record_s
            || p.exceedance.len() != first.exceedance.len()
            || p.exceedance.iter().zip(&first.exceedance).any(|(a, b)| {
                a.name != b.name || a.threshold_deg != b.threshold_deg || a.confidence != confidence
            })
        {
            return Err(bad("the shares are of different runs (onsets, seeds, record, thresholds or confidence differ)"));
        }
    }
    let rank = |seed: u64| {
        first
            .seeds
            .iter()
            .position(|&s| s == seed)
            .unwrap_or(usize::MAX)
    };
    let mut samples = Vec::with_capacity(first.onsets * first.seeds.len());
    let mut stats = crate::integrate::Stats::default();
    for p in parts {
        for j in 0..p.dynamic_angle_deg.len() {
            samples.push(dp::OnsetSample {
                seed: p.seed[j],
                t_on: p.t_moment_s[j],
                roll_on: p.roll_at_onset_deg[j].to_radians(),
                angle: p.dynamic_angle_deg[j].to_radians(),
                capsized: p.capsized[j],
                no_peak: p.without_peak.get(j).copied().unwrap_or(false),
                onset: p.onset_index[j],
            });
        }
        stats.rhs_evaluations += p.stats.rhs_evaluations;
        stats.accepted_steps += p.stats.accepted_steps;
        stats.rejected_steps += p.stats.rejected_steps;
    }
    samples.sort_by_key(|s| (rank(s.seed), s.onset));
    let whole = samples.len() == first.onsets * first.seeds.len()
        && samples
            .iter()
            .enumerate()
            .all(|(i, s)| rank(s.seed) == i / first.onsets && s.onset == i % first.onsets);
    if !whole {
        return Err(bad("the shares do not hold every onset of every seed once"));
    }
    let thresholds: Vec<dp::Threshold> = first
        .exceedance
        .iter()
        .map(|e| dp::Threshold {
            name: e.name.clone(),
            angle: e.threshold_deg.to_radians(),
        })
        .collect();
    let p = dp::summarise(samples, &thresholds, confidence, first.slot_s, stats)?;
    let mut out = crate::outputs::ProbabilityOut {
        part: None,
        ..first.clone()
    };
    fill_probability(&mut out, &p);
    Ok(out)
}

/// `heelwave roll-stats`: roll maxima in an irregular sea without the moment, their
/// Rayleigh and Weibull fits and the most probable largest roll in an hour
/// (`analysis::dynamic_probability::roll_stats`). `progress(done, total)` after each seed.
pub fn roll_stats(
    scenario: &Scenario,
    request: &crate::requests::RollStatsRequest,
    read: HullReader,
    progress: &mut dyn ProgressFn,
) -> Result<crate::outputs::RollStatsOut> {
    use crate::analysis::dynamic_probability as dp;
    request.check()?;
    let inputs = crate::resolve::resolve(scenario, read)?;
    crate::command_seas::check("roll-stats", "roll-stats", &inputs)?;
    let quiet = without_moment(&inputs);
    price::roll_stats(&quiet, request)?.check()?;
    let case = case_of(&quiet, None)?;
    let seeds = dp::seeds(&case, request.seeds)?;
    let r = dp::roll_stats(&case, &quiet, &seeds, request.record_s, &mut |d, t| {
        progress(d, t)
    })?;
    let fit = |w: &crate::sea::statistics::Weibull, largest: f64| crate::outputs::MaximaFitOut {
        shape: w.shape,
        scale_deg: w.scale.to_degrees(),
        largest_in_an_hour_deg: largest.to_degrees(),
    };
    Ok(crate::outputs::RollStatsOut {
        maxima_deg: r.maxima.iter().map(|m| m.to_degrees()).collect(),
        mean_roll_deg: r.mean_roll.to_degrees(),
        std_roll_deg: r.std_roll.to_degrees(),
        significant_roll_amplitude_deg: 2.0 * r.std_roll.to_degrees(),
        tz_s: r.tz,
        rayleigh: fit(&r.rayleigh, r.largest_in_an_hour.0),
        weibull: fit(&r.weibull, r.largest_in_an_hour.1),
        maxima_per_hour: r.maxima_per_hour,
        largest_observed_deg: r.largest_observed.to_degrees(),
        analysed_s: r.analysed_s,
        seeds,
        sea_state: sea_out(&quiet, &case),
        natural_roll_period_s: case.roll_period,
        hydrodynamics: case.hydro.method.clone(),
        stats: r.stats.into(),
        notes: zero_damping_warning(&quiet, "the roll statistics")
            .into_iter()
            .chain(case.notes.iter().chain(&r.notes).cloned())
            .collect(),
        damping: damping_out(&case),
    })
}

/// The output's `damping`: the damping the case used, unless it is the hull file's (the
/// built-in hulls' outputs stay as they were).
fn damping_out(case: &Case) -> Option<crate::roll_damping::DampingUsed> {
    (case.damping_used.source != crate::roll_damping::Source::HullFile)
        .then(|| case.damping_used.clone())
}

/// The loud warning of an irregular-sea output whose roll damping is zero by the user's
/// choice (`damping` given as 0 and 0): `what` has no physical meaning then.
fn zero_damping_warning(inputs: &Inputs, what: &str) -> Option<String> {
    inputs.roll_damping.zero_by_choice().then(|| {
        format!(
            "WARNING: the roll damping is zero as given (damping.alpha_per_s = damping.beta_per_rad = 0): the roll is undamped and {what} have no physical meaning; remove the damping fields to use Ikeda's estimate from the hull form, or give measured values"
        )
    })
}

/// The summary of the scenario's sea (`inputs.sea` is known to be there).
fn sea_out(inputs: &Inputs, case: &Case) -> crate::outputs::SeaStateOut {
    inputs
        .sea
        .as_ref()
        .map(|s| crate::outputs::SeaStateOut::of(s, case.omega_e))
        .unwrap_or_default()
}
