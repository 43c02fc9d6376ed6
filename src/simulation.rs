//! Running the time-domain model: make the core inputs into a [`Case`] (ship, still-water
//! stability, the sized heeling lever, wave, hydrodynamic coefficients, start state), run the
//! start-up in waves once ([`settle`]), find the onset time at which the crest is at the
//! chosen position along the hull, and run the response with the moment on ([`respond`]),
//! measuring the dynamic angle (first peak), the largest roll, the mean roll it settles
//! around, and capsize. A sweep shares one start-up across all crest positions: each branches
//! from the stored dense output at its own onset; a single run's start-up stops at the step of
//! its own onset ([`settle_to_onset`]).
//!
//! Start-up in waves: the wave is ramped in over [`RAMP_PERIODS`] encounter periods and the
//! motions get [`SETTLE_PERIODS`] more before the moment may start, so that the heave and pitch
//! transients (damped by the radiation damping, about 1 % left after three periods at the
//! damping ratios of 0.2–0.3 typical of heave and pitch) have died out. With
//! `hydrodynamics: none` there is no radiation damping: the ramp keeps the transients small
//! but they do not decay, and the result says so in its notes.
//! The step model of the time domain ([`rate_at`], [`periods_of`]): right-hand-side
//! evaluations per simulated second from the shortest motion period and the tolerance; the
//! work budget (`budget`) prices runs with it and each integration gets a step allowance from
//! it ([`step_allowance`]). Runs that leave the model's range are errors ([`Case::diverged`],
//! [`check_settled`]), never capsizes.
//! A moment from a cause (`heeling_causes`) may vary with heel (cos φ, sin φ terms); the
//! weather criterion's gust starts the response from the roll-back heel φ0 − φ1 of
//! `criteria::weather_on`.
//! Depends on: `inputs` (what a case is built from), `setup` (its statics and coefficients,
//! fresh or shared), `heeling_causes`, `criteria` (the curve, the weather criterion),
//! `hydro_source` (the choice), `dynamics`, `radiation` (the memory: its states ride along
//! in [`Case::integrate`], the start-up keeps them for the onsets), `integrate`,
//! `hydrostatics`, `hydrodynamics` (the coefficient types), `waves`, `ship`, `error`.

use crate::criteria::curve::RightingCurve;
use crate::dynamics::{HeelingSchedule, Model, RadiationFrame, N, P, PHI, THETA, VX, X, Z};
use crate::heeling_causes::{dynamic_heel, static_heel, LeverCurve};
use crate::hydro_source::Hydrodynamics;
use crate::hydrodynamics::{Coefficients, Stiffness};
use crate::hydrostatics::{self, Heeling, LeverSpec, Stability};
use crate::inputs::{Inputs, MomentShape, Onset};
use crate::integrate::{
    find_crossing, integrate, interpolate_coefficients, Control, DenseOutput, Options, Stats, Step,
};
use crate::radiation::{HeavePitchMemory, MemoryRows, Radiation};
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::{Error, Result};
use std::f64::consts::PI;

/// Encounter periods over which the wave is ramped in.
pub const RAMP_PERIODS: f64 = 3.0;
/// Encounter periods after the ramp before the moment may start.
pub const SETTLE_PERIODS: f64 = 3.0;
/// Still-water lead time before the moment (s), so the plots show the ship at rest first.
pub const STILL_WATER_LEAD_S: f64 = 5.0;
/// Interval of the recorded time series (s).
pub const OUTPUT_INTERVAL_S: f64 = 0.2;

/// Lowest encounter frequency (rad/s) of a time-domain run in waves: below it the encounter
/// period passes 314 s and the start-up of six encounter periods more than half an hour.
pub const MIN_ENCOUNTER_FREQUENCY: f64 = 0.02;

/// The error of an encounter frequency below [`MIN_ENCOUNTER_FREQUENCY`], naming what makes
/// it low: the wave itself when its own frequency is that low (at any speed below the wave's
/// celerity), else the speed (the ship rides the wave).
fn slow_encounter(wave: &RegularWave, speed: f64, we: f64, g: f64) -> Error {
    let celerity = g / wave.omega;
    if wave.omega < MIN_ENCOUNTER_FREQUENCY || speed == 0.0 {
        Error::field(
            "wave.omega_rad_s",
            wave.omega,
            format!(
                "gives an encounter frequency of {} rad/s at speed {} m/s, below the {MIN_ENCOUNTER_FREQUENCY} rad/s the time domain needs (an encounter period of {} s)",
                crate::error::shown_number(we),
                crate::error::shown_number(speed),
                crate::error::shown_number(2.0 * PI / we.max(1e-300)),
            ),
        )
    } else {
        Error::field(
            "speed_m_s",
            speed,
            format!(
                "rides the wave: encounter frequency {we:.4} rad/s (below {MIN_ENCOUNTER_FREQUENCY}), so the crest hardly moves along the hull (wave celerity {celerity:.2} m/s)",
            ),
        )
    }
}

/// The core inputs made ready for the time domain; reusable across crest positions.
#[derive(Clone, Debug)]
pub struct Case {
    /// The ship.
    pub ship: Ship,
    /// Still-water stability (GZ spline, vanishing angle, upright equilibrium).
    pub stability: Stability,
    /// The heeling lever and its still-water angles.
    pub heeling: Heeling,
    /// The wave, ramp included (None: still water, or the irregular sea).
    pub wave: Option<RegularWave>,
    /// The irregular sea, ramp included, with each component's diffraction force (never
    /// together with `wave`).
    pub sea: Option<crate::sea::excitation::SeaExcitation>,
    /// Speed (m/s).
    pub speed: f64,
    /// Roll damping (α 1/s, β 1/rad).
    pub damping: (f64, f64),
    /// The same with its source and, when estimated, Ikeda's components (the outputs'
    /// `damping`).
    pub damping_used: crate::roll_damping::DampingUsed,
    /// Radiation and diffraction coefficients at the encounter frequency; `method` says where
    /// they come from.
    pub hydro: Coefficients,
    /// Forward-speed radiation terms applied as restoring (zero at zero speed).
    pub restoring: Stiffness,
    /// Step or pulse.
    pub shape: MomentShape,
    /// Pulse length in natural roll periods.
    pub pulse_roll_periods: f64,
    /// When the moment switches on after the start-up.
    pub onset: Onset,
    /// Natural roll period 2π kxx/√(g GM) (s).
    pub roll_period: f64,
    /// Encounter frequency (rad/s; 0 in still water).
    pub omega_e: f64,
    /// End of the start-up, the earliest onset (s).
    pub t_settle: f64,
    /// Response duration after the onset (s).
    pub duration: f64,
    /// Integrator options.
    pub options: Options,
    /// Run the models with the plain pressure integral (the reference path of
    /// [`reference_dynamic_angle`]); false for every user-facing run.
    pub plain_integral: bool,
    /// Which velocities the radiation terms act on: [`RadiationFrame::Advancing`] for every
    /// user-facing run; the paper's body-frame forms for `examples/paper_hypotheses.rs`.
    pub radiation_frame: RadiationFrame,
    /// Start state (equilibrium, with the initial heel).
    pub y0: [f64; N],
    /// Depth of G at the upright equilibrium (m).
    pub z_g0: f64,
    /// Roll angle (rad) at which the run counts as a capsize: `range_end`, or 90° if that
    /// is larger or absent.
    pub capsize_angle: f64,
    /// The run's angle of vanishing stability (rad): the end of the positive range of the
    /// still-water GZ that holds the lever's static angle (`Stability::capsize_range_end`),
    /// the vanishing angle for a lever whose static angle lies in the upright range.
    pub range_end: Option<f64>,
    /// What was assumed or left out.
    pub notes: Vec<String>,
    /// The heeling lever's terms (m): constant, coefficient of cos φ, of sin φ (the rise of
    /// G of a cause as a lever); the moment is Δ g times their sum.
    pub lever_terms: [f64; 3],
    /// The weather criterion's gust (`heeling.shape` gust): the heel φ0 − φ1 (rad) the ship
    /// is put at, at rest, at the onset.
    pub gust_start: Option<f64>,
    /// Where the moment comes from, in words (a sized lever says that it is re-sized with
    /// the loading).
    pub moment_cause: String,
    /// Downflooding angle (rad) the officer gave (`criteria.downflooding_angle_deg`).
    pub downflooding: Option<f64>,
    /// The heave–pitch radiation memory (`radiation: memory`); `None`: constant coefficients.
    pub memory: Option<std::sync::Arc<HeavePitchMemory>>,
}

impl Case {
    /// Make the inputs ready for the time domain: the still-water stability, the lever sized
    /// on it, the wave with its start-up ramp, the radiation and diffraction coefficients at
    /// the encounter frequency (`hydro_source::time_domain`), the start state.
    pub fn new(inputs: &Inputs) -> Result<Case> {
        Case::with_setup(inputs, &crate::setup::Fresh)
    }

    /// [`Case::new`] with the still-water statics, the coefficients, the coefficient source
    /// and the radiation-memory fit taken from `setup` (a campaign's shared set-up,
    /// `setup::Keyed`), in the same order and with the same checks.
    pub fn with_setup(inputs: &Inputs, setup: &dyn crate::setup::Setup) -> Result<Case> {
        let ship = inputs.ship.clone();
        let mut notes = inputs.notes.clone();
        let damping_used = inputs.damping();
        if damping_used.source != crate::roll_damping::Source::HullFile {
            notes.push(damping_used.note.clone());
        }
        let stability = setup.stability(&ship)?;
        let cause = CaseMoment::new(inputs, &ship, &stability)?;
        let heeling = cause.heeling;
        let g = ship.g;
        let speed = inputs.speed;
        // An irregular sea starts up and takes its constant coefficients as the regular wave
        // standing for it (`SeaInput::representative_wave`: the peak).
        let representative = inputs.sea.as_ref().map(|s| s.representative_wave(g));
        let coefficient_wave = inputs.wave.or(representative);
        let (wave, omega_e) = match &coefficient_wave {
            None => (None, 0.0),
            Some(base) => {
                let we = base.encounter_frequency(speed);
                if we < MIN_ENCOUNTER_FREQUENCY {
                    return Err(slow_encounter(base, speed, we, g));
                }
                let te = 2.0 * PI / we;
                (Some(base.with_ramp(0.0, RAMP_PERIODS * te)), we)
            }
        };
        let (mut hydro, restoring) = setup.time_domain(
            &ship,
            &inputs.hydrodynamics,
            coefficient_wave.as_ref(),
            speed,
        )?;
        // The coefficient source of the sea's diffraction and the memory's table: the one the
        // constant coefficients came from (its sections and their solutions are shared; in a
        // campaign, between its cases too).
        let source = if inputs.sea.is_some() || inputs.radiation == Radiation::Memory {
            setup.source(&ship, &inputs.hydrodynamics)?
        } else {
            None
        };
        let (wave, sea) = match (&inputs.sea, wave) {
            (Some(s), Some(w)) => {
                let ramped = s.sea.clone().with_ramp(w.ramp_start, w.ramp_duration);
                let heading = s.sea.heading;
                let at = source
                    .as_ref()
                    .map(|src| move |w: f64| src.diffraction(w, speed, heading));
                let at_dyn = at.as_ref().map(|f| f as &dyn Fn(f64) -> Result<_>);
                let (excitation, evaluated) =
                    crate::sea::excitation::SeaExcitation::new(ramped, at_dyn)?;
                let c = &s.sea.components;
                notes.push(format!(
                    "irregular sea: {} components over {:.3}–{:.3} rad/s, Hs {:.3} m ({} energy captured in the band), seed {}; {} at the encounter frequency of {:.4} rad/s; diffraction of each component at its own frequency{}",
                    c.components.len(),
                    c.band.0,
                    c.band.1,
                    c.hs(),
                    format_args!("{:.1} %", 100.0 * c.captured_fraction),
                    c.seed.map_or("none (explicit components)".to_string(), |s| s.to_string()),
                    match inputs.radiation {
                        Radiation::Constant => "constant radiation coefficients",
                        Radiation::Memory => "radiation memory for heave and pitch (below); surge radiation coefficients",
                    },
                    s.representative_omega,
                    if evaluated > 0 && evaluated < c.components.len() {
                        format!(" (interpolated between {evaluated} frequencies)")
                    } else {
                        String::new()
                    }
                ));
                // The components' own diffraction replaces the representative wave's.
                let zero = nalgebra::Complex::new(0.0, 0.0);
                (hydro.f1_diff, hydro.f3_diff, hydro.f5_diff) = (zero, zero, zero);
                (None, Some(excitation))
            }
            (_, w) => (w, None),
        };
        let memory = match inputs.radiation {
            Radiation::Constant => None,
            Radiation::Memory => {
                let source = source.as_ref().ok_or_else(|| {
                        Error::field(
                            "radiation",
                            "\"memory\"",
                            "needs radiation coefficients: hydrodynamics strip or a panel-code path, not none",
                        )
                    })?;
                // The fit to the zero-speed table is the ship's and the source's (shared in a
                // campaign); the speed parts of the damping are this case's.
                let zero = setup.memory_fit(&ship, &inputs.hydrodynamics, source)?;
                let m = HeavePitchMemory::from_fit(&zero, &ship, source, &hydro, speed)?;
                notes.push(m.summary());
                Some(std::sync::Arc::new(m))
            }
        };
        if let Some(w) = coefficient_wave.filter(|w| crate::waves::is_oblique(w.heading)) {
            notes.push(oblique_note(&w, speed, omega_e, &inputs.hydrodynamics));
        }
        if inputs.hydrodynamics == Hydrodynamics::None && omega_e > 0.0 {
            notes.push("hydrodynamics none: no radiation damping or added mass, no diffraction; heave and pitch start-up transients are kept small by the ramp but do not decay".into());
        }
        let gm = stability.gm;
        if gm <= 0.0 {
            return Err(Error::Loading(format!(
                "GMt = {gm:.3} m is not positive: the ship is unstable upright"
            )));
        }
        let roll_period = 2.0 * PI * ship.kxx / (g * gm).sqrt();
        let t_settle = if omega_e > 0.0 {
            (RAMP_PERIODS + SETTLE_PERIODS) * 2.0 * PI / omega_e
        } else {
            STILL_WATER_LEAD_S
        };
        inputs.solver.validate().map_err(Error::from)?;
        // Each integration's step allowance from the work budget's estimate (a run the
        // estimate misjudged stops with a clear error instead of running on).
        let mut options = inputs.solver.clone();
        let table = hydrostatics::table_at(&ship, &stability.upright);
        let te = (omega_e > 0.0).then(|| 2.0 * PI / omega_e);
        let longest_call = t_settle + 1.25 * te.unwrap_or(0.0) + inputs.duration;
        options.max_steps = step_allowance(periods_of(&ship, &table), te, &options, longest_call);
        let up = stability.upright;
        let y0 = [
            0.0,
            up.z_g,
            inputs.initial_heel,
            up.trim,
            speed,
            0.0,
            0.0,
            0.0,
        ];
        let range_end = stability.capsize_range_end(
            heeling
                .static_angle_deg
                .map(|d| d.abs().to_radians())
                .filter(|_| heeling.lever_m != 0.0),
        );
        let capsize_angle = range_end.unwrap_or(PI / 2.0).min(PI / 2.0);
        notes.extend(stability.angle_notes());
        Ok(Case {
            stability,
            heeling,
            wave,
            sea,
            speed,
            damping: (damping_used.alpha_per_s, damping_used.beta_per_rad),
            damping_used,
            hydro,
            restoring,
            shape: inputs.moment.shape,
            pulse_roll_periods: inputs.moment.pulse_roll_periods,
            onset: inputs.moment.onset(),
            roll_period,
            omega_e,
            t_settle,
            duration: inputs.duration,
            options,
            plain_integral: false,
            radiation_frame: RadiationFrame::Advancing,
            y0,
            z_g0: up.z_g,
            capsize_angle,
            range_end,
            notes,
            lever_terms: cause.terms,
            gust_start: cause.gust_start,
            moment_cause: cause.words,
            downflooding: inputs.officer.downflooding_angle_deg.map(f64::to_radians),
            memory,
            ship,
        })
    }

    /// The state the response starts from at the onset: the start-up's, except for the
    /// weather criterion's gust, which finds the ship rolled to windward at rest at φ0 − φ1
    /// (in still water with its sinkage and trim balanced at that heel; in a wave the
    /// start-up's heave and pitch are kept).
    pub fn onset_state(&self, mut y: [f64; N]) -> Result<[f64; N]> {
        if let Some(phi) = self.gust_start {
            y[PHI] = phi;
            y[P] = 0.0;
            if self.wave.is_none() {
                let mut ws = crate::pressure::Workspace::default();
                let (pose, _) = hydrostatics::balance_at_heel(
                    &self.ship,
                    phi,
                    Some((self.z_g0, self.stability.upright.trim)),
                    &mut ws,
                )?;
                y[Z] = pose.z_g;
                y[THETA] = pose.trim;
                y[crate::dynamics::VZ] = 0.0;
                y[crate::dynamics::Q] = 0.0;
            }
        }
        Ok(y)
    }

    /// The heeling moment (N·m).
    pub fn moment(&self) -> f64 {
        self.ship.weight() * self.heeling.lever_m
    }

    /// The side the moment heels the ship to: +1 starboard, −1 port, from the lever at
    /// upright (a cause's moment may sit wholly in its cos φ term, so not from the constant
    /// term alone).
    pub fn moment_sign(&self) -> f64 {
        if self.heeling.lever_m >= 0.0 {
            1.0
        } else {
            -1.0
        }
    }

    /// The model with a given heeling schedule.
    pub fn model(&self, heeling: HeelingSchedule) -> Model<'_> {
        let mut m = Model::new(
            &self.ship,
            self.wave,
            self.speed,
            self.damping,
            (&self.hydro, self.restoring),
            (self.stability.upright.z_g, self.stability.upright.trim),
            heeling,
        );
        m.plain_integral = self.plain_integral;
        m.radiation_frame = self.radiation_frame;
        m.sea = self.sea.as_ref();
        m
    }

    /// Integrate the case's equations with `schedule` from `t0` (s), state `y0` and, with
    /// radiation memory, memory states `x0` (empty: the fluid at rest) to `t_end` (s),
    /// landing on `stops`; the observer gets each accepted step (its physical part) and the
    /// memory states' dense-output rows (empty without memory). Returns the statistics and
    /// the memory states at the end. Without memory this is [`integrate`] of
    /// [`Case::model`], unchanged.
    #[allow(clippy::too_many_arguments)]
    pub fn integrate<F>(
        &self,
        schedule: HeelingSchedule,
        t0: f64,
        y0: [f64; N],
        x0: &[f64],
        t_end: f64,
        stops: &[f64],
        mut observer: F,
    ) -> Result<(Stats, Vec<f64>)>
    where
        F: FnMut(&Step<'_, N>, MemoryRows<'_>) -> Control,
    {
        match &self.memory {
            None => {
                let mut model = self.model(schedule);
                let out = integrate(&mut model, t0, y0, t_end, stops, &self.options, |s| {
                    observer(s, &[])
                })
                .map_err(|e| self.integrator_error(e))?;
                Ok((out.stats, Vec::new()))
            }
            Some(memory) => {
                let model = self.memory_model(memory, schedule);
                crate::radiation::integrate(
                    model,
                    memory,
                    t0,
                    y0,
                    x0,
                    t_end,
                    stops,
                    &self.options,
                    observer,
                )
                .map_err(|e| self.integrator_error(e))
            }
        }
    }

    /// The equations of motion that run beside the radiation `memory`: [`Case::model`]
    /// with the memory's coefficients (A∞, the speed parts of the damping).
    pub fn memory_model<'c>(
        &'c self,
        memory: &'c HeavePitchMemory,
        schedule: HeelingSchedule,
    ) -> Model<'c> {
        let mut model = Model::new(
            &self.ship,
            self.wave,
            self.speed,
            self.damping,
            (&memory.hydro, self.restoring),
            (self.stability.upright.z_g, self.stability.upright.trim),
            schedule,
        );
        model.plain_integral = self.plain_integral;
        model.sea = self.sea.as_ref();
        model
    }

    /// Whether the case runs in waves (a regular wave or an irregular sea).
    pub fn in_waves(&self) -> bool {
        self.wave.is_some() || self.sea.is_some()
    }

    /// The encounter period (s) of the wave, or of the sea's representative wave (its
    /// peak); `None` in still water.
    pub fn encounter_period(&self) -> Option<f64> {
        self.in_waves().then(|| 2.0 * PI / self.omega_e)
    }

    /// The regular wave whose phase the onset rules read: the wave, or the one component
    /// of a sea of one explicit component (with its phase offset, rad); `None` in still
    /// water and in an irregular sea of more components (the onset is then the end of the
    /// start-up, or random: `analysis::dynamic_probability`).
    pub fn phase_wave(&self) -> Option<(RegularWave, f64)> {
        if let Some(w) = self.wave {
            return Some((w, 0.0));
        }
        let sea = &self.sea.as_ref()?.sea;
        match sea.components.components.as_slice() {
            [c] => Some((
                RegularWave::new(2.0 * c.amplitude, c.omega, sea.heading, self.ship.g)
                    .with_ramp(sea.ramp_start, sea.ramp_duration),
                c.phase,
            )),
            _ => None,
        }
    }

    /// Wave elevation (m, positive up) at G at time t (s) and state y: the wave's or the
    /// sea's; 0 in still water.
    pub fn elevation_at_g(&self, t: f64, y: &[f64; N]) -> f64 {
        match (&self.wave, &self.sea) {
            (Some(w), _) => w.elevation(y[X], 0.0, t),
            (None, Some(s)) => s.sea.elevation_naive(y[X], t),
            _ => 0.0,
        }
    }

    /// The schedule for an onset at `t_on` (s).
    pub fn schedule(&self, t_on: f64) -> HeelingSchedule {
        let t_off = match self.shape {
            MomentShape::Step | MomentShape::Gust => f64::INFINITY,
            MomentShape::Pulse => t_on + self.pulse_roll_periods * self.roll_period,
        };
        let w = self.ship.weight();
        let [c0, c1, s1] = self.lever_terms;
        HeelingSchedule {
            moment: w * c0,
            t_on,
            t_off,
            cos_moment: w * c1,
            sin_moment: w * s1,
        }
    }

    /// Hull x (m) of the crest position c (x/Lpp from the AP).
    pub fn crest_x(&self, c: f64) -> f64 {
        self.ship.hull.ap_x_m + c * self.ship.hull.lpp_m
    }

    /// Wave phase (rad) at the hull point x (m) at time t and state y.
    pub fn phase_at(&self, wave: &RegularWave, x_hull: f64, t: f64, y: &[f64; N]) -> f64 {
        let x_earth = y[X] + (x_hull - self.ship.lcg) * y[THETA].cos();
        wave.phase(x_earth, 0.0, t) + self.phase_wave().map_or(0.0, |p| p.1)
    }
}

/// What the 4-DoF model does in the oblique wave `wave` at speed `speed` (m/s), encounter
/// frequency `omega_e` (rad/s), with the radiation and diffraction of `hydro`: the note every
/// output of a run at an oblique heading carries (`docs/model.md`, "Oblique seas").
fn oblique_note(wave: &RegularWave, speed: f64, omega_e: f64, hydro: &Hydrodynamics) -> String {
    let diffraction = match hydro {
        Hydrodynamics::Strip => "heave and pitch diffraction by strip theory (Salvesen–Tuck–Faltinsen, each section's diffraction with the transverse phase of the oblique wave), surge diffraction the long-wave estimate",
        Hydrodynamics::None => "no radiation and no diffraction (hydrodynamics none)",
        Hydrodynamics::PanelCode(_) => "surge, heave and pitch diffraction from the panel-code files at this heading",
    };
    format!(
        "{}: 4 degrees of freedom with sway and yaw restrained (their wave forces are not applied; the course is held at {} m/s); the roll excitation is the Froude–Krylov and hydrostatic moment of the pressure integral on the wetted surface, with no roll diffraction, no roll radiation and no sway–roll coupling (roll damping only from α and β); heave and pitch radiation at the encounter frequency ω_e = |ω − kV cos μ| = {:.4} rad/s; {diffraction}",
        crate::waves::heading_words(wave.heading),
        crate::error::shown_number(speed),
        omega_e,
    )
}

/// The heeling moment of a case: its `Heeling` (lever at upright, still-water angles), the
/// lever's terms over heel, the gust's start heel and the words for it.
pub struct CaseMoment {
    /// Lever at upright, moment, still-water static and dynamic angles.
    pub heeling: Heeling,
    /// The lever's terms (m): constant, cos φ, sin φ.
    pub terms: [f64; 3],
    /// Heel at the gust (rad), for the weather criterion's gust.
    pub gust_start: Option<f64>,
    /// Where the moment comes from, in words.
    pub words: String,
}

impl CaseMoment {
    /// The lever (m) at heel `phi` (rad): constant + cos φ + sin φ terms, the rise of G
    /// included (the lever the statics and the equations of motion take).
    pub fn lever_at(&self, phi: f64) -> f64 {
        let [c, a, b] = self.terms;
        c + a * phi.cos() + b * phi.sin()
    }
}

/// The heeling moment of `inputs` on the still-water stability `st` (what `heeling` shows
/// and a case runs).
pub fn moment_of(inputs: &Inputs, st: &Stability) -> Result<CaseMoment> {
    CaseMoment::new(inputs, &inputs.ship, st)
}

impl CaseMoment {
    fn new(inputs: &Inputs, ship: &Ship, st: &Stability) -> Result<CaseMoment> {
        let Some(cause) = &inputs.moment.cause else {
            let spec = inputs.lever()?;
            let heeling = hydrostatics::heeling(ship, st, spec)?;
            let words = match spec {
                LeverSpec::Lever(l) => format!("constant lever {} m as given", crate::error::round_trip(l)),
                LeverSpec::TargetDynamicAngle(a) => format!(
                    "study mode: lever {:.4} m sized so that the still-water energy balance gives a {:.1}° dynamic angle on this loading; it is re-sized whenever the loading changes, so it does not show what a change of loading does (give heeling.lever_m or heeling.cause for that)",
                    heeling.lever_m,
                    a.to_degrees()
                ),
            };
            return Ok(CaseMoment {
                terms: [heeling.lever_m, 0.0, 0.0],
                heeling,
                gust_start: None,
                words,
            });
        };
        let mut m = cause.clone();
        let mut from = inputs.initial_heel;
        let mut gust_start = None;
        let curve = if inputs.moment.shape == MomentShape::Gust {
            let curve = RightingCurve::of(ship)?;
            let table = hydrostatics::table_at(ship, &curve.upright);
            let mut officer = inputs.officer.clone();
            officer.free_surface_moment_t_m = 0.0;
            let (w, _) =
                crate::criteria::weather_on(ship, &curve, &table, &officer).ok_or_else(|| {
                    Error::field(
                        "criteria.windage_area_m2",
                        "null",
                        "the gust needs the windage",
                    )
                })?;
            let start = w.roll_back_heel_deg.ok_or_else(|| match w.phi0_deg {
                // No steady heel: the wind the user gave is larger than the ship can balance,
                // which is said of the windage, not of the loading.
                None if st.gm > 0.0 => Error::field(
                    "criteria.windage_area_m2",
                    officer
                        .windage_area_m2
                        .map_or("null".to_string(), crate::error::round_trip),
                    format!(
                        "gives a steady wind lever lw1 = {} m that no heel of this loading balances (the largest GZ is {} m): there is no steady heel φ0 under the wind, so no rolled-back heel φ0 − φ1 for the gust to start from",
                        crate::error::shown_number(w.lw1_m),
                        crate::error::shown_number(
                            st.spline.gz.iter().copied().fold(0.0, f64::max)
                        )
                    ),
                ),
                _ => Error::Loading(
                    "the weather criterion gives no roll-back heel φ0 − φ1 (no heel under the steady wind, or no positive GM): the gust cannot be run".into(),
                ),
            })?;
            from = start.to_radians();
            gust_start = Some(from);
            m.lever = LeverCurve::constant(w.lw2_m);
            m.cause = format!(
                "weather criterion gust: lw2 = {:.4} m (1.5 × lw1 = {:.4} m) on the ship rolled to windward at rest at φ0 − φ1 = {start:.2}°",
                w.lw2_m, w.lw1_m
            );
            curve
        } else {
            RightingCurve::from_samples(
                st.spline.heel.clone(),
                st.spline.gz.clone(),
                st.gm,
                st.vanishing,
                st.deck_edge,
            )
        };
        let terms = match &m.lever {
            LeverCurve::Trig {
                constant_m,
                cos_m,
                sin_m,
            } => [*constant_m, *cos_m, *sin_m + m.kg_rise_m],
            LeverCurve::Table { .. } => {
                return Err(Error::Loading(
                    "a tabulated heeling lever cannot be run in the time domain".into(),
                ))
            }
        };
        let l0 = m.effective_lever(0.0);
        let heeling = Heeling {
            lever_m: l0,
            moment_kn_m: ship.weight() * l0 / 1000.0,
            static_angle_deg: static_heel(&curve, &m).map(f64::to_degrees),
            dynamic_angle_deg: dynamic_heel(&curve, &m, from).map(f64::to_degrees),
        };
        Ok(CaseMoment {
            heeling,
            terms,
            gust_start,
            words: m.cause,
        })
    }
}

/// Pitch (rad) past which a run has left the model: 45°, several times what any ship pitches
/// in a regular wave (the model's pitch restoring and radiation terms are small-angle ones).
pub const MAX_PITCH_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// Where a time-domain run has left the range the model describes: heave of G from its
/// upright equilibrium beyond the hull's height plus the wave height (the ship would be out
/// of the water or wholly under it), pitch beyond [`MAX_PITCH_RAD`], surge from the course
/// point X − V·t beyond Lpp plus a wave length (the speed controller holds V within metres),
/// or a state that is no longer finite. Roll is not bounded here: past the capsize angle the
/// response is a capsize (`respond`).
#[derive(Clone, Copy, Debug)]
pub struct Bounds {
    /// Largest |heave| of G from the upright equilibrium (m).
    pub heave_m: f64,
    /// Largest |pitch| (rad).
    pub pitch_rad: f64,
    /// Largest |X − V t| (m).
    pub surge_m: f64,
}

impl Case {
    /// The bounds of a run of this case ([`Bounds`]).
    pub fn bounds(&self) -> Bounds {
        let (h, lambda) = match (&self.wave, &self.sea) {
            (Some(w), _) => (
                2.0 * w.amplitude,
                crate::waves::wavelength(w.omega, self.ship.g),
            ),
            // A sea: its crest bound Σa (at most Hs, the usual design height's half of
            // 2 Hs), the longest component's length.
            (None, Some(s)) => {
                let c = &s.sea.components;
                let sum: f64 = c.components.iter().map(|c| c.amplitude).sum();
                (
                    2.0 * sum.min(c.hs()),
                    crate::waves::wavelength(c.band.0, self.ship.g),
                )
            }
            _ => (0.0, 0.0),
        };
        Bounds {
            heave_m: self.ship.hull.height_m() + h,
            pitch_rad: MAX_PITCH_RAD,
            surge_m: self.ship.hull.lpp_m + lambda,
        }
    }

    /// The divergence error when the state `y` at time `t` (s) is outside the case's
    /// [`Bounds`]: the time, which motion ran away and the whole state, so it is never read
    /// as a capsize; `None` inside them.
    pub fn diverged(&self, t: f64, y: &[f64; N]) -> Option<Error> {
        use crate::error::shown_number as n;
        let b = self.bounds();
        let heave = -(y[Z] - self.z_g0);
        let surge = y[X] - self.speed * t;
        let what = if y.iter().any(|v| !v.is_finite()) {
            "the state is no longer finite".to_string()
        } else if heave.abs() > b.heave_m {
            format!(
                "heave {} m is beyond ±{} m (the hull's height plus the wave height)",
                n(heave),
                n(b.heave_m)
            )
        } else if y[THETA].abs() > b.pitch_rad {
            format!(
                "pitch {}° is beyond ±{}°",
                n(y[THETA].to_degrees()),
                n(b.pitch_rad.to_degrees())
            )
        } else if surge.abs() > b.surge_m {
            format!(
                "surge {} m from the course point is beyond ±{} m (Lpp plus a wave length)",
                n(surge),
                n(b.surge_m)
            )
        } else {
            return None;
        };
        Some(Error::Diverged(format!(
            "at t = {} s {what} (state: heave {} m, roll {}°, pitch {}°, surge {} m, speed {} m/s); {}",
            n(t),
            n(heave),
            n(y[PHI].to_degrees()),
            n(y[THETA].to_degrees()),
            n(surge),
            n(y[VX]),
            self.divergence_hint()
        )))
    }

    /// An integrator failure said in the user's terms: a step size that underflowed or a
    /// state that stopped being finite is a divergence (with its time); a run that used up
    /// its step allowance ([`step_allowance`]) is too much work; the rest as they are.
    pub fn integrator_error(&self, e: crate::integrate::IntegrateError) -> Error {
        use crate::error::shown_number as n;
        use crate::integrate::IntegrateError as E;
        match e {
            E::StepSizeUnderflow { t, h } => Error::Diverged(format!(
                "at t = {} s the integrator's step fell to {} s: the equations are too stiff or singular there; {}",
                n(t),
                n(h),
                self.divergence_hint()
            )),
            E::NonFinite { t } => Error::Diverged(format!(
                "at t = {} s the state is no longer finite; {}",
                n(t),
                self.divergence_hint()
            )),
            E::TooManySteps { t, max_steps } => Error::TooMuchWork(format!(
                "the run took more than {max_steps} integrator steps by t = {} s, many times the estimate it was admitted with: shorten duration_s or loosen solver.rtol",
                n(t)
            )),
            other => Error::Integrate(other),
        }
    }

    /// What to try after a divergence, in the user's fields.
    fn divergence_hint(&self) -> String {
        if self.in_waves() && self.omega_e < 0.1 {
            format!(
                "the encounter frequency {} rad/s is low (the time domain stops at 0.02 rad/s; the forward-speed radiation terms grow as 1/ω_e²): try another speed_m_s or wave.omega_rad_s",
                crate::error::shown_number(self.omega_e)
            )
        } else {
            "this is outside the model, not a capsize: check the loading and hydrodynamics, or tighten solver.rtol".into()
        }
    }
}

/// Growth of the heave or pitch range from one encounter period to the next above which the
/// start-up is not settled.
pub const SETTLE_GROWTH: f64 = 1.5;

/// Whether the start-up has settled by `t_settle` (how the onset's start-up is judged): the
/// run stayed within the case's [`Bounds`] (checked at every step while it ran), and over the
/// last two encounter periods before `t_settle` (after the ramp: the 5th and 6th) the range
/// of heave and of pitch did not grow by more than [`SETTLE_GROWTH`] times, ranges below half
/// the wave's height (heave) or half its slope 2ka (pitch) being taken as settled whatever
/// their growth. A growing motion means an unstable start-up: its onset would be read off a
/// run that is running away. An error naming the motion, both ranges and the times.
pub fn check_settled(case: &Case, settled: &Settled) -> Result<()> {
    // An irregular sea of many components has no steady range to judge; its run is held to
    // the case's bounds only.
    let Some((w, _)) = case.phase_wave() else {
        return Ok(());
    };
    let te = 2.0 * PI / case.omega_e;
    let range = |t0: f64, i: usize| -> Result<f64> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for j in 0..=48 {
            let y = settled.state_at(t0 + te * j as f64 / 48.0)?;
            lo = lo.min(y[i]);
            hi = hi.max(y[i]);
        }
        Ok(hi - lo)
    };
    let (t1, t2) = (case.t_settle - 2.0 * te, case.t_settle - te);
    for (i, name, unit, floor, scale) in [
        (Z, "heave", "m", w.amplitude, 1.0),
        (THETA, "pitch", "°", w.k * w.amplitude, PI / 180.0),
    ] {
        let (r1, r2) = (range(t1, i)?, range(t2, i)?);
        if r2 > floor && r2 > SETTLE_GROWTH * r1 {
            use crate::error::shown_number as n;
            return Err(Error::Diverged(format!(
                "the start-up in waves did not settle: the {name} range grew from {} {unit} ({} to {} s) to {} {unit} ({} to {} s), more than {SETTLE_GROWTH} times in one encounter period; {}",
                n(r1 / scale),
                n(t1),
                n(t2),
                n(r2 / scale),
                n(t2),
                n(case.t_settle),
                case.divergence_hint()
            )));
        }
    }
    Ok(())
}

/// The shared start-up: dense output from t = 0 until every crest position has had its onset.
#[derive(Clone, Debug)]
pub struct Settled {
    /// The start-up's accepted steps.
    pub dense: DenseOutput<N>,
    /// Integrator statistics of the start-up.
    pub stats: Stats,
    /// With radiation memory: the memory states' dense-output rows, `memory_states` per
    /// step of `dense` (step-major), so an onset branches with the fluid's history.
    pub memory_rows: Vec<[f64; 5]>,
    /// Memory states per step (0 without memory).
    pub memory_states: usize,
}

impl Settled {
    /// State at time t (s) from the dense output; an error outside the start-up (an onset
    /// can only branch from a time the start-up covered).
    pub fn state_at(&self, t: f64) -> Result<[f64; N]> {
        self.dense.state_at(t).ok_or_else(|| {
            let (t0, t1) = self.dense.span().unwrap_or((0.0, 0.0));
            Error::NoConvergence(format!(
                "t = {t:.3} s is outside the start-up run ({t0:.3} to {t1:.3} s)"
            ))
        })
    }

    /// The radiation memory states at time t (s) (empty without memory; an error outside
    /// the start-up).
    pub fn memory_at(&self, t: f64) -> Result<Vec<f64>> {
        let n = self.memory_states;
        if n == 0 {
            return Ok(Vec::new());
        }
        self.state_at(t)?;
        let segments = self.dense.segments();
        let (t0, t1) = self.dense.span().unwrap_or((0.0, 0.0));
        let i = segments
            .partition_point(|s| s.t1 < t)
            .min(segments.len() - 1);
        let s = &segments[i];
        let h = s.as_step().h();
        debug_assert!((t0..=t1).contains(&t));
        Ok(self.memory_rows[i * n..(i + 1) * n]
            .iter()
            .map(|r| {
                if t == s.t1 {
                    r[0] + r[1]
                } else {
                    interpolate_coefficients(r, s.t0, h, t)
                }
            })
            .collect())
    }
}

/// A memory state at `t` (s, inside the accepted step `s`) from its dense-output row `c`.
fn memory_state_at(c: &[f64; 5], s: &Step<'_, N>, t: f64) -> f64 {
    if t == s.t1 {
        c[0] + c[1]
    } else {
        interpolate_coefficients(c, s.t0, s.h(), t)
    }
}

/// Run the start-up without a moment, from 0 to the end of the onset window (one encounter
/// period and a bit after `t_settle`; in still water, to `t_settle`).
pub fn settle(case: &Case) -> Result<Settled> {
    let t_end = match case.encounter_period() {
        Some(te) => case.t_settle + 1.25 * te,
        None => case.t_settle,
    };
    settle_until(case, t_end)
}

/// [`settle`] to `t_end` (s): the start-up and, without a moment, as much of the record as
/// the onsets branching from it need (`analysis::dynamic_probability`).
pub fn settle_until(case: &Case, t_end: f64) -> Result<Settled> {
    settle_with(case, t_end, None, &mut |_| {})
}

/// [`settle_until`], calling `on_step(t)` with the end time (s) of each accepted step: the
/// same steps and the same record to the last bit (the hook only watches), for the progress
/// of a long record (a probability run's realisations).
pub fn settle_until_watched(
    case: &Case,
    t_end: f64,
    on_step: &mut dyn FnMut(f64),
) -> Result<Settled> {
    settle_with(case, t_end, None, on_step)
}

/// The start-up of a single run ([`run`]): [`settle`], but it stops at the accepted step in
/// which the case's own onset falls instead of running on through the whole onset window
/// (up to 1.25 encounter periods past `t_settle` that one onset never reads). The steps up
/// to the onset are the same ones, so the onset time, the state there and everything after
/// are the same to the last bit; only the start-up's evaluation count falls.
pub fn settle_to_onset(case: &Case) -> Result<Settled> {
    let t_end = match case.encounter_period() {
        Some(te) => case.t_settle + 1.25 * te,
        None => case.t_settle,
    };
    let onset = match case.onset {
        Onset::Crest(c) => (case.crest_x(c), 0.0),
        Onset::PhaseAtG(p) => (case.ship.lcg, p),
    };
    settle_with(case, t_end, Some(onset), &mut |_| {})
}

/// The start-up to `t_end` (s), stopping early at the step in which the onset at hull x (m)
/// and wave phase (rad) of `onset` falls (the test of [`onset_time_at_phase`], step by step).
/// `on_step(t)` after each accepted step (t: its end, s).
fn settle_with(
    case: &Case,
    t_end: f64,
    onset: Option<(f64, f64)>,
    on_step: &mut dyn FnMut(f64),
) -> Result<Settled> {
    let mut dense = DenseOutput::new();
    let mut memory_rows = Vec::new();
    let mut blown = None;
    let onset_wave = onset.and_then(|o| Some((case.phase_wave()?.0, o)));
    // (falling, target) of the phase once the run has passed t_settle; `reached`: the onset's
    // step has been stored.
    let mut aim: Option<(bool, f64)> = None;
    let mut reached = false;
    let (stats, _) = case.integrate(
        HeelingSchedule::none(),
        0.0,
        case.y0,
        &[],
        t_end,
        &[],
        |s, rows| {
            dense.push(s);
            memory_rows.extend_from_slice(rows);
            blown = case.diverged(s.t1, s.y1);
            on_step(s.t1);
            if let Some((wave, (x, phase))) = &onset_wave {
                if aim.is_none() && s.t1 >= case.t_settle {
                    let y_s = s.interpolate(case.t_settle);
                    aim = Some(onset_aim(case, wave, *x, *phase, &y_s));
                }
                if let Some((falling, target)) = aim {
                    if target.is_nan() {
                        reached = true; // the onset is at t_settle itself
                    } else if s.t1 > case.t_settle {
                        let g1 = case.phase_at(wave, *x, s.t1, s.y1) - phase - target;
                        reached = if falling { g1 <= 0.0 } else { g1 >= 0.0 };
                    }
                }
            }
            if blown.is_some() || reached {
                Control::Stop
            } else {
                Control::Continue
            }
        },
    )?;
    if let Some(e) = blown {
        return Err(e);
    }
    let settled = Settled {
        dense,
        stats,
        memory_rows,
        memory_states: case.memory.as_ref().map_or(0, |m| m.states()),
    };
    check_settled(case, &settled)?;
    Ok(settled)
}

/// Onset time (s) of the case's own onset rule ([`Case::onset`]): a crest position along the
/// hull, or a wave phase at G.
pub fn case_onset_time(case: &Case, settled: &Settled) -> Result<f64> {
    match case.onset {
        Onset::Crest(c) => onset_time(case, settled, c),
        Onset::PhaseAtG(p) => onset_time_at_phase(case, settled, case.ship.lcg, p),
    }
}

/// One recorded run: the start-up, the case's onset, the response with the moment on, and
/// the samples every [`OUTPUT_INTERVAL_S`] from t = 0 (start-up, then response).
#[derive(Clone, Debug)]
pub struct Run {
    /// The start-up.
    pub settled: Settled,
    /// Onset of the moment (s).
    pub t_on: f64,
    /// State at the onset.
    pub y_on: [f64; N],
    /// What the response measured (its samples are in `samples`).
    pub response: Response,
    /// Samples (t s, state, heeling moment N·m) from t = 0 to the end of the response.
    pub samples: Vec<(f64, [f64; N], f64)>,
    /// With radiation memory, the memory states at each sample ([`Response::sample_memory`],
    /// from t = 0); empty without memory.
    pub sample_memory: Vec<f64>,
}

impl Run {
    /// Integrator statistics of the run: the start-up and the response.
    pub fn stats(&self) -> Stats {
        self.settled.stats + self.response.stats
    }
}

/// The run of `simulate`: start-up, onset by the case's rule, the whole response recorded.
pub fn run(case: &Case) -> Result<Run> {
    let settled = settle_to_onset(case)?;
    let t_on = case_onset_time(case, &settled)?;
    let y_on = case.onset_state(settled.state_at(t_on)?)?;
    let x_on = settled.memory_at(t_on)?;
    let mut response = respond(case, t_on, y_on, &x_on, true, false)?;
    let mut samples = startup_samples(&settled, t_on)?;
    let mut sample_memory =
        Vec::with_capacity(settled.memory_states * samples.len() + response.sample_memory.len());
    for (t, ..) in &samples {
        sample_memory.extend(settled.memory_at(*t)?);
    }
    sample_memory.append(&mut response.sample_memory);
    samples.append(&mut response.samples);
    Ok(Run {
        settled,
        t_on,
        y_on,
        response,
        samples,
        sample_memory,
    })
}

/// Onset time (s): the first time at or after `t_settle` at which the crest is at position c
/// along the hull (from the ship's actual position in the start-up); `t_settle` in still water.
pub fn onset_time(case: &Case, settled: &Settled, c: f64) -> Result<f64> {
    onset_time_at_phase(case, settled, case.crest_x(c), 0.0)
}

/// Onset time (s): the first time at or after `t_settle` at which the wave phase at hull x
/// = `x_hull` (m) equals `phase` (rad) modulo 2π (0: a crest there, π: a trough there).
pub fn onset_time_at_phase(case: &Case, settled: &Settled, x_hull: f64, phase: f64) -> Result<f64> {
    let Some((wave, _)) = case.phase_wave() else {
        return Ok(case.t_settle);
    };
    let x = x_hull;
    let y_s = settled.state_at(case.t_settle)?;
    let (falling, target) = onset_aim(case, &wave, x, phase, &y_s);
    if target.is_nan() {
        return Ok(case.t_settle);
    }
    let segments = settled.dense.segments();
    let start = segments.partition_point(|s| s.t1 <= case.t_settle);
    for seg in &segments[start..] {
        let step = seg.as_step();
        let g = |t: f64, y: &[f64; N]| case.phase_at(&wave, x, t, y) - phase - target;
        let g1 = g(seg.t1, &seg.y1);
        let crossed = if falling { g1 <= 0.0 } else { g1 >= 0.0 };
        if crossed {
            if seg.t0 < case.t_settle {
                // The segment straddles t_settle: search from t_settle on.
                let (mut a, mut b) = (case.t_settle, seg.t1);
                for _ in 0..80 {
                    let m = 0.5 * (a + b);
                    let gm = g(m, &step.interpolate(m));
                    if (gm > 0.0) == falling {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                return Ok(0.5 * (a + b));
            }
            return Ok(find_crossing(&step, g).unwrap_or(seg.t1));
        }
    }
    Err(Error::NoConvergence(format!(
        "the wave phase {phase:.3} rad did not reach x = {x_hull:.2} m within the start-up window"
    )))
}

/// Whether the wave phase at hull x (m) falls in time, and the multiple of 2π it crosses next
/// after `t_settle` at the onset's `phase` (rad), from the state `y_s` at `t_settle`; NaN for
/// the target when the phase is there already (the onset is `t_settle`).
fn onset_aim(case: &Case, wave: &RegularWave, x: f64, phase: f64, y_s: &[f64; N]) -> (bool, f64) {
    let psi_s = case.phase_at(wave, x, case.t_settle, y_s) - phase;
    // The phase falls when ω > k V cos μ (the usual case) and rises when the ship outruns
    // the waves; the crest is where it passes a multiple of 2π.
    let falling = wave.omega - wave.k * case.speed * wave.heading.cos() > 0.0;
    let target = if falling {
        2.0 * PI * (psi_s / (2.0 * PI)).floor()
    } else {
        2.0 * PI * (psi_s / (2.0 * PI)).ceil()
    };
    if (psi_s - target).abs() < 1e-12 {
        (falling, f64::NAN)
    } else {
        (falling, target)
    }
}

/// What one response run measured.
#[derive(Clone, Debug, Default)]
pub struct Response {
    /// Onset of the moment (s).
    pub t_on: f64,
    /// First roll peak after the onset in the direction of the moment (rad, signed as the
    /// roll: negative for a moment to port), and its time (s).
    pub dynamic_angle: Option<(f64, f64)>,
    /// Largest |roll| after the onset (rad); after a capsize, up to the capsize time (so at
    /// most the capsize angle).
    pub max_roll: f64,
    /// Mean roll over the second half of the response (rad); of a response that ended early
    /// (a capsize), over the second half of what ran.
    pub mean_roll: f64,
    /// Capsize: time (s) and roll angle (rad) when the roll passed the capsize angle.
    pub capsize: Option<(f64, f64)>,
    /// Every roll extremum after the onset: (time s, roll rad), peaks and troughs.
    pub extrema: Vec<(f64, f64)>,
    /// Recorded samples (t, state, heeling moment N·m), when asked for.
    pub samples: Vec<(f64, [f64; N], f64)>,
    /// With radiation memory, the memory states at each recorded sample (the ODE's scaled
    /// states, `radiation` module docs), `memory_states` per sample, sample-major: what the
    /// loads at a sample need besides its physical state. Empty without memory.
    pub sample_memory: Vec<f64>,
    /// Integrator statistics of the response.
    pub stats: Stats,
}

/// Whether the roll-rate zero at `tc` (s) in step `s`, with roll `phi` (rad) there, is the
/// peak of a swing in the direction `sign` of the moment: the rate turns from +sign to −sign,
/// and the roll has moved at least 0.01° past the onset roll `phi_on` (a real swing, not
/// round-off around the onset state). The one rule of [`respond`] and
/// [`reference_dynamic_angle`].
fn is_swing_peak(s: &Step<'_, N>, tc: f64, phi: f64, phi_on: f64, sign: f64) -> bool {
    let before = s.interpolate_component(s.t0 + 0.5 * (tc - s.t0), P);
    before * sign > 0.0 && (phi - phi_on) * sign > 1e-4
}

/// Run the response from the state `y_on` at the onset `t_on` for the case's duration, with
/// the radiation memory states `x_on` there (empty without memory, or for the fluid at
/// rest; [`Settled::memory_at`] gives the start-up's). `first_swing_only` stops as soon as
/// the dynamic angle is known; `record` keeps samples every [`OUTPUT_INTERVAL_S`].
pub fn respond(
    case: &Case,
    t_on: f64,
    y_on: [f64; N],
    x_on: &[f64],
    record: bool,
    first_swing_only: bool,
) -> Result<Response> {
    let schedule = case.schedule(t_on);
    let sign = case.moment_sign();
    let t_end = t_on + case.duration;
    let stops: Vec<f64> = [schedule.t_off]
        .into_iter()
        .filter(|t| t.is_finite() && *t < t_end)
        .collect();
    let mut r = Response {
        t_on,
        ..Response::default()
    };
    let mut next_sample = t_on;
    let half = t_on + 0.5 * case.duration;
    let (mut mean_acc, mut mean_t, mut last_phi) = (0.0, 0.0, (t_on, y_on[PHI]));
    // The roll at every step end (to the capsize), for the mean of a run that ended early.
    let mut ends = vec![(t_on, y_on[PHI])];
    if y_on[PHI].abs() > r.max_roll {
        r.max_roll = y_on[PHI].abs();
    }
    let cap = case.capsize_angle;
    let mut blown = None;
    let (stats, _) = case.integrate(schedule, t_on, y_on, x_on, t_end, &stops, |s, rows| {
        blown = case.diverged(s.t1, s.y1);
        if blown.is_some() {
            return Control::Stop;
        }
        // A capsize ends the run at the time the roll passes the capsize angle: nothing
        // after it (peaks, the largest roll, samples) is measured or recorded.
        if s.y1[PHI].abs() > cap {
            let tc = find_crossing(s, |_, y| y[PHI].abs() - cap).unwrap_or(s.t1);
            r.capsize = Some((tc, s.interpolate_component(tc, PHI)));
        }
        let t_lim = r.capsize.map_or(s.t1, |c| c.0);
        // Peaks: zero crossings of the roll rate.
        if let Some(tc) = find_crossing(s, |_, y| y[P]).filter(|&tc| tc <= t_lim) {
            let y = s.interpolate(tc);
            r.max_roll = r.max_roll.max(y[PHI].abs());
            r.extrema.push((tc, y[PHI]));
            if r.dynamic_angle.is_none() && is_swing_peak(s, tc, y[PHI], y_on[PHI], sign) {
                r.dynamic_angle = Some((y[PHI], tc));
            }
        }
        let phi_end = match r.capsize {
            Some((_, phi)) => phi.abs().min(cap),
            None => s.y1[PHI].abs(),
        };
        r.max_roll = r.max_roll.max(phi_end);
        if record {
            while next_sample <= t_lim {
                let y = s.interpolate(next_sample);
                r.samples
                    .push((next_sample, y, schedule.at(next_sample, y[PHI])));
                r.sample_memory
                    .extend(rows.iter().map(|c| memory_state_at(c, s, next_sample)));
                next_sample += OUTPUT_INTERVAL_S;
            }
        }
        // Mean roll over the second half (trapezoid on the step ends).
        if s.t1 > half {
            let t0 = last_phi.0.max(half);
            let phi0 = if last_phi.0 >= half {
                last_phi.1
            } else {
                s.interpolate_component(half, PHI)
            };
            mean_acc += 0.5 * (phi0 + s.y1[PHI]) * (s.t1 - t0);
            mean_t += s.t1 - t0;
        }
        last_phi = (s.t1, s.y1[PHI]);
        ends.push(r.capsize.unwrap_or((s.t1, s.y1[PHI])));
        if r.capsize.is_some() || (first_swing_only && r.dynamic_angle.is_some()) {
            Control::Stop
        } else {
            Control::Continue
        }
    })?;
    if let Some(e) = blown {
        return Err(e);
    }
    r.mean_roll = if mean_t > 0.0 && r.capsize.is_none() {
        mean_acc / mean_t
    } else {
        // A run that ended before its second half (a capsize, a first swing): the mean over
        // the second half of what ran, to the capsize (trapezoid on the step ends).
        mean_of_second_half(&ends)
    };
    r.stats = stats;
    Ok(r)
}

/// Mean of a piecewise-linear record (t, value) over the second half of its span (the
/// trapezoid rule; the value at the start for a record of one point).
fn mean_of_second_half(points: &[(f64, f64)]) -> f64 {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return 0.0;
    };
    let half = 0.5 * (first.0 + last.0);
    if last.0 <= first.0 {
        return last.1;
    }
    let (mut acc, mut span) = (0.0, 0.0);
    for w in points.windows(2) {
        let ((t0, v0), (t1, v1)) = (w[0], w[1]);
        if t1 <= half || t1 <= t0 {
            continue;
        }
        let (a, va) = if t0 < half {
            (half, v0 + (v1 - v0) * (half - t0) / (t1 - t0))
        } else {
            (t0, v0)
        };
        acc += 0.5 * (va + v1) * (t1 - a);
        span += t1 - a;
    }
    if span > 0.0 {
        acc / span
    } else {
        last.1
    }
}

/// The dynamic angle (rad; None when the ship capsizes first) and onset time (s) at crest
/// position `c` by the unoptimised path, to check the fast one (issue 7): the plain pressure
/// integral, its own start-up for the onset time, then one integration from t = 0 straight
/// through the onset (a step ends exactly there) to the first peak, instead of a branch from
/// the shared start-up's dense output that stops after the first swing.
pub fn reference_dynamic_angle(case: &Case, c: f64) -> Result<(Option<f64>, f64)> {
    let mut case = case.clone();
    case.plain_integral = true;
    let settled = settle(&case)?;
    let t_on = onset_time(&case, &settled, c)?;
    let schedule = case.schedule(t_on);
    let sign = case.moment_sign();
    let stops: Vec<f64> = [t_on, schedule.t_off]
        .into_iter()
        .filter(|t| t.is_finite() && *t < t_on + case.duration)
        .collect();
    let mut phi_on = None;
    let mut peak = None;
    case.integrate(
        schedule,
        0.0,
        case.y0,
        &[],
        t_on + case.duration,
        &stops,
        |s, _| {
            if s.t1 <= t_on {
                if s.t1 == t_on {
                    phi_on = Some(s.y1[PHI]);
                }
                return Control::Continue;
            }
            let on = phi_on.unwrap_or(s.y0[PHI]);
            if s.y1[PHI].abs() > case.capsize_angle {
                return Control::Stop;
            }
            if let Some(tc) = find_crossing(s, |_, y| y[P]) {
                let phi = s.interpolate_component(tc, PHI);
                if is_swing_peak(s, tc, phi, on, sign) {
                    peak = Some(phi);
                    return Control::Stop;
                }
            }
            Control::Continue
        },
    )?;
    Ok((peak, t_on))
}

/// Samples of the start-up from 0 to `t_on` every [`OUTPUT_INTERVAL_S`].
pub fn startup_samples(settled: &Settled, t_on: f64) -> Result<Vec<(f64, [f64; N], f64)>> {
    let mut out = Vec::new();
    let mut t = 0.0;
    while t < t_on - 1e-9 {
        out.push((t, settled.state_at(t)?, 0.0));
        t += OUTPUT_INTERVAL_S;
    }
    Ok(out)
}

/// Wave elevation (m) along the hull at time t and state y: (hull x, ζ) at `n` points from
/// the AP to the FP.
pub fn wave_profile(case: &Case, t: f64, y: &[f64; N], n: usize) -> Vec<(f64, f64)> {
    if !case.in_waves() {
        return Vec::new();
    }
    (0..n)
        .map(|i| {
            let x = case.crest_x(i as f64 / (n - 1) as f64);
            let xe = y[X] + (x - case.ship.lcg) * y[THETA].cos();
            let mut at = *y;
            at[X] = xe;
            (x, case.elevation_at_g(t, &at))
        })
        .collect()
}

/// Convert a sample to the output series values: surge (m, X − V t), heave (m, up positive
/// from the upright equilibrium), roll (deg), pitch (deg, bow up), their rates, lever (m).
pub fn series_row(case: &Case, (t, y, moment): &(f64, [f64; N], f64)) -> [f64; 10] {
    [
        *t,
        y[X] - case.speed * t,
        -(y[Z] - case.z_g0),
        y[PHI].to_degrees(),
        y[THETA].to_degrees(),
        y[VX] - case.speed,
        -y[crate::dynamics::VZ],
        y[P].to_degrees(),
        y[crate::dynamics::Q].to_degrees(),
        moment / case.ship.weight(),
    ]
}

// ---- The time domain's step model: how many right-hand-side evaluations a run takes (the
// work budget, `budget`, prices commands with it; `Case::new` gives each integration a step
// allowance from it).

/// Right-hand-side evaluations per shortest motion period at the default tolerances:
/// calibrated on the integrator's counts (`tests/reliability.rs`), about ten accepted steps of six
/// evaluations and their rejections.
pub const EVALUATIONS_PER_PERIOD: f64 = 64.0;
/// Integrator tolerance of the defaults (atol + rtol × 1 m) the evaluation count is
/// calibrated at.
const REFERENCE_TOLERANCE: f64 = 1e-6 + 1e-4;
/// Roll, heave and pitch periods (s) of a ship from its upright hydrostatic table, without
/// added mass: 2π·kxx/√(g·GM), 2π·√(m/(ρ·g·Awp)), 2π·kyy/√(g·GML); infinite where the
/// stiffness is not positive.
pub fn periods_of(ship: &Ship, t: &hydrostatics::HydrostaticTable) -> [f64; 3] {
    let g = ship.g;
    let period = |stiffness_per_inertia: f64| {
        if stiffness_per_inertia > 0.0 {
            2.0 * PI / stiffness_per_inertia.sqrt()
        } else {
            f64::INFINITY
        }
    };
    [
        period(g * t.gmt_m / (ship.kxx * ship.kxx)),
        period(ship.rho * g * t.waterplane_area_m2 / ship.mass),
        period(g * t.gml_m / (ship.kyy * ship.kyy)),
    ]
}

/// Right-hand-side evaluations per simulated second of a run, and the shortest period (s):
/// [`EVALUATIONS_PER_PERIOD`] per shortest of the motion periods (s, [`periods_of`]) and the
/// encounter period, scaled by the solver's tolerance.
pub fn rate_at(periods: [f64; 3], encounter_period: Option<f64>, solver: &Options) -> (f64, f64) {
    let mut shortest = periods.into_iter().fold(f64::INFINITY, f64::min);
    if let Some(te) = encounter_period {
        shortest = shortest.min(te);
    }
    let tol = solver.atol + solver.rtol * 1.0;
    let tolerance_factor = (REFERENCE_TOLERANCE / tol).powf(0.2).max(1.0);
    (
        EVALUATIONS_PER_PERIOD * tolerance_factor / shortest,
        shortest,
    )
}

/// The most integrator step attempts one call may make for `simulated_s` seconds of a run
/// with these motion periods (s, [`periods_of`]), encounter period and solver options: ten
/// times the estimated steps (about six evaluations a step; the estimate is at least 0.8 of
/// the real count, `tests/reliability.rs`) and never fewer than 20 000, so a run the
/// estimate misjudged by far stops with a clear error instead of running on, and the
/// start-up's dense output (one segment a step) stays bounded.
pub fn step_allowance(
    periods: [f64; 3],
    encounter_period: Option<f64>,
    solver: &Options,
    simulated_s: f64,
) -> usize {
    let (rate, _) = rate_at(periods, encounter_period, solver);
    let steps = 10.0 * rate * simulated_s / 6.0;
    if steps.is_finite() {
        (steps as usize).clamp(20_000, 100_000_000)
    } else {
        100_000_000
    }
}
