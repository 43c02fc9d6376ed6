//! The radiation model of a time-domain run, the scenario's `radiation` choice: constant
//! added mass and damping at one frequency (`constant`, the default and the model of every
//! earlier result), or the Cummins form with radiation memory (`memory`) for the coupled
//! heave–pitch group: the infinite-frequency added mass A∞ in the mass matrix and the fitted
//! state-space model of the memory convolution (`sea::radiation_memory`) appended to the ODE
//! state, so a run is right at every frequency it meets, not only at the one the constant
//! coefficients were taken at.
//!
//! # What the memory covers
//! - Heave and pitch (the coupled 2 × 2 group): A∞ and Σ l lᵀ s/(s² + βs + γ) fitted to the
//!   zero-speed A(ω), B(ω) of the case's source (strip theory, or the panel-code files at
//!   their own frequencies) on a table of [`TABLE_FREQUENCIES`] frequencies over
//!   ω √(L/g) ∈ [`TABLE_BAND`] (from waves of 6 L to 0.05 L: every heave, pitch and
//!   encounter frequency the model meets). The memory acts on Ż_G and θ̇.
//! - Forward speed: the fit is of zero-speed coefficients (as Cummins' form is); the speed
//!   parts of the damping at the case's encounter frequency, B(ω_e, U) − B(ω_e, 0), stay as
//!   constant damping beside the memory, and the speed parts of the added mass stay the
//!   restoring terms of `hydro_source::time_domain`, as with constant coefficients.
//! - Surge keeps its constant A11, B11: strip theory's surge pair (Lamb's constant added
//!   mass, a Haskind damping) is not causal, the fit of its damping is off by up to 30 %
//!   past its main lobe (`sea::radiation_memory` tests), and the surge controller holds the
//!   speed anyway. Roll has no radiation coefficients in the 4-DoF model (its damping is the
//!   empirical α, β): unchanged.
//!
//! # The memory states in the ODE
//! Two states per section, appended after the 8 physical ones. They are stored scaled by
//! 1/√m (m the ship's mass): the section's storage ½(γx₁² + x₂²) is an energy, so x₂/√m is
//! the velocity (m/s) of a body of the ship's mass holding that energy, and x₁/√m a position
//! (m). So scaled, the states sit in the same integrator error norm as the physical states
//! (Hairer's RMS over all components, `atol` + `rtol`·|y| each) on a velocity scale of the
//! same order as the heave velocity, neither unresolved nor over-resolved. The number of
//! states is a const generic of the integrator (no allocation per step): [`integrate`]
//! dispatches on the fitted order (1 to 8 sections, 10 to 24 states).
//!
//! Depends on: `sea::radiation_memory`, `hydro_source` (the coefficients), `hydrodynamics`
//! (the coefficient type), `dynamics` (the equations of motion), `integrate`, `ship`,
//! serde, nalgebra, `error`.

use crate::dynamics::{LoadBreakdown, Model, N, Q, VZ};
use crate::hydro_source::Source;
use crate::hydrodynamics::Coefficients;
use crate::integrate::{self, Control, IntegrateError, Options, Stats, Step, System};
use crate::sea::radiation_memory::{FitOptions, FrequencyData, MemoryFit, MemoryModel};
use crate::ship::Ship;
use crate::{Error, Result};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// The scenario's `radiation` choice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Radiation {
    /// Constant added mass and damping at the encounter frequency (the wave's; an irregular
    /// sea's peak; in still water the natural roll frequency).
    #[default]
    Constant,
    /// A∞ and the fitted radiation memory for heave and pitch.
    Memory,
}

/// Frequencies in the memory fit's table.
pub const TABLE_FREQUENCIES: usize = 45;
/// The table's band in ω √(L/g) (L the length between perpendiculars).
pub const TABLE_BAND: (f64, f64) = (1.0, 11.5);
/// Most memory sections (each adds two states).
pub const MAX_SECTIONS: usize = 8;

/// The fitted heave–pitch radiation memory of a case, ready for the equations of motion.
#[derive(Clone, Debug)]
pub struct HeavePitchMemory {
    /// The fit (the model in SI, its errors over the table).
    pub fit: MemoryFit,
    /// The model with its weights scaled by 1/√m (the states the ODE carries).
    scaled: MemoryModel,
    /// The scale m (kg): the force on the body is m times the scaled model's.
    mass: f64,
    /// Speed parts of the damping at the encounter frequency, B(ω_e, U) − B(ω_e, 0):
    /// [B33, B35, B53, B55] (SI), zero at zero speed.
    pub speed_damping: [f64; 4],
    /// The table's band (rad/s).
    pub band: (f64, f64),
    /// The coefficients the equations of motion run with beside the memory
    /// ([`HeavePitchMemory::coefficients`] of the case's constant ones).
    pub hydro: Coefficients,
}

/// The part of the memory that depends on the ship and its coefficient source only: the fit
/// to the zero-speed table (not on the speed, the heading or the wave), what a campaign's
/// shared set-up keeps once per ship and source (`setup::Setup::memory_fit`).
#[derive(Clone, Debug, PartialEq)]
pub struct ZeroSpeedMemory {
    /// The fit (the model in SI, its errors over the table).
    pub fit: MemoryFit,
    /// The table's band (rad/s).
    pub band: (f64, f64),
}

impl ZeroSpeedMemory {
    /// Fit the heave–pitch memory of `ship` to the zero-speed coefficients of `source` on
    /// the table's frequencies ([`TABLE_FREQUENCIES`] over [`TABLE_BAND`] for strip theory,
    /// the files' own for a panel code).
    pub fn new(ship: &Ship, source: &Source) -> Result<Self> {
        let omega = table_frequencies(ship, source)?;
        let mut added_mass = Vec::with_capacity(omega.len());
        let mut damping = Vec::with_capacity(omega.len());
        for &w in &omega {
            let (a, b) = source.zero_speed_radiation(w)?;
            added_mass.push(DMatrix::from_row_slice(2, 2, &a));
            damping.push(DMatrix::from_row_slice(2, 2, &b));
        }
        let band = (omega[0], omega[omega.len() - 1]);
        let data = FrequencyData {
            omega,
            added_mass,
            damping,
        };
        let fit = MemoryFit::fit(&data, &FitOptions::default())?;
        Ok(ZeroSpeedMemory { fit, band })
    }
}

impl HeavePitchMemory {
    /// Fit the memory of `ship` from `source`, for a run at `speed` (m/s) whose constant
    /// coefficients `constant` (at its encounter frequency) are those of
    /// `hydro_source::time_domain`. The fit is of zero-speed coefficients, which do not
    /// depend on the heading.
    pub fn new(ship: &Ship, source: &Source, constant: &Coefficients, speed: f64) -> Result<Self> {
        Self::from_fit(
            &ZeroSpeedMemory::new(ship, source)?,
            ship,
            source,
            constant,
            speed,
        )
    }

    /// [`HeavePitchMemory::new`] from the zero-speed fit `zero` of `ship` and `source` made
    /// already ([`ZeroSpeedMemory::new`]): the case's own part (the speed parts of the
    /// damping at its encounter frequency, the scaling of the states).
    pub fn from_fit(
        zero: &ZeroSpeedMemory,
        ship: &Ship,
        source: &Source,
        constant: &Coefficients,
        speed: f64,
    ) -> Result<Self> {
        let ZeroSpeedMemory { fit, band } = zero.clone();
        let mass = ship.mass;
        let mut scaled = fit.model.clone();
        let s = mass.sqrt();
        for section in &mut scaled.sections {
            section.l.iter_mut().for_each(|l| *l /= s);
        }
        let speed_damping = if speed > 0.0 && constant.omega_e > 0.0 {
            let (_, z) = source.zero_speed_radiation(constant.omega_e)?;
            [
                constant.b33 - z[0],
                constant.b35 - z[1],
                constant.b53 - z[2],
                constant.b55 - z[3],
            ]
        } else {
            [0.0; 4]
        };
        let mut memory = HeavePitchMemory {
            fit,
            scaled,
            mass,
            speed_damping,
            band,
            hydro: Coefficients::default(),
        };
        memory.hydro = memory.coefficients(constant);
        Ok(memory)
    }

    /// Number of memory states (two per section).
    pub fn states(&self) -> usize {
        self.scaled.states()
    }

    /// The coefficients the equations of motion run with beside the memory: `constant`
    /// with the heave–pitch added mass replaced by A∞ and the heave–pitch damping by its
    /// speed parts (surge, the diffraction forces and the rest unchanged).
    pub fn coefficients(&self, constant: &Coefficients) -> Coefficients {
        let a = &self.fit.model.a_inf;
        let b = self.speed_damping;
        Coefficients {
            a33: a[(0, 0)],
            a35: a[(0, 1)],
            a53: a[(1, 0)],
            a55: a[(1, 1)],
            b33: b[0],
            b35: b[1],
            b53: b[2],
            b55: b[3],
            ..constant.clone()
        }
    }

    /// The energy (J) the fluid holds in the memory states `x` (as the ODE carries them).
    pub fn stored_energy(&self, x: &[f64]) -> f64 {
        self.mass * self.scaled.stored_energy(x)
    }

    /// The memory force on the body [heave N, pitch N·m] and the states' derivative, for
    /// states `x`, heave velocity Ż_G (m/s) and pitch rate θ̇ (rad/s).
    #[inline]
    pub fn force(&self, x: &[f64], vz: f64, q: f64, dx: &mut [f64]) -> [f64; 2] {
        let mut f = [0.0; 2];
        self.scaled.derivative(x, &[vz, q], dx, &mut f);
        [self.mass * f[0], self.mass * f[1]]
    }

    /// The fit in words, for a run's notes.
    pub fn summary(&self) -> String {
        let f = &self.fit;
        format!(
            "radiation memory (Cummins form) for heave and pitch: A∞ and {} sections fitted to the zero-speed coefficients on {:.3}–{:.3} rad/s (K(jω) within {:.1} % RMS, B within {:.1} %, A within {:.1} % of their scales); surge keeps constant coefficients{}",
            f.model.sections.len(),
            self.band.0,
            self.band.1,
            100.0 * f.relative_error,
            100.0 * f.damping_error,
            100.0 * f.added_mass_error,
            if self.speed_damping.iter().any(|b| *b != 0.0) {
                "; the speed parts of the heave–pitch damping at the encounter frequency stay constant"
            } else {
                ""
            }
        )
    }
}

/// The fit's frequencies (rad/s): [`TABLE_FREQUENCIES`] evenly over [`TABLE_BAND`] for strip
/// theory; the panel-code files' own frequencies inside that band (at least 6).
fn table_frequencies(ship: &Ship, source: &Source) -> Result<Vec<f64>> {
    let scale = (ship.g / ship.hull.lpp_m).sqrt();
    let (lo, hi) = (TABLE_BAND.0 * scale, TABLE_BAND.1 * scale);
    match source {
        Source::Strip(_) => Ok((0..TABLE_FREQUENCIES)
            .map(|i| lo + (hi - lo) * i as f64 / (TABLE_FREQUENCIES - 1) as f64)
            .collect()),
        Source::PanelCode(results, _, _) => {
            let mut w: Vec<f64> = results
                .radiation
                .frequencies
                .iter()
                .map(|f| f.omega)
                .filter(|w| w.is_finite() && *w > 0.0 && *w <= hi)
                .collect();
            w.sort_by(f64::total_cmp);
            w.dedup();
            if w.len() < 6 {
                return Err(Error::field(
                    "radiation",
                    "\"memory\"",
                    format!(
                        "the panel-code results have {} frequencies up to {hi:.2} rad/s; the memory fit needs at least 6",
                        w.len()
                    ),
                ));
            }
            Ok(w)
        }
    }
}

/// The equations of motion with the radiation memory: the 8 physical states of
/// [`crate::dynamics`] followed by the memory states.
pub struct MemorySystem<'m, 'a> {
    /// The equations of motion, made with [`HeavePitchMemory::coefficients`].
    pub model: Model<'a>,
    /// The memory.
    pub memory: &'m HeavePitchMemory,
}

impl MemorySystem<'_, '_> {
    /// The loads at `t` and the physical state `y`, the memory force included in the
    /// radiation terms, and the memory states' derivative `dx`.
    pub fn loads(&mut self, t: f64, y: &[f64; N], x: &[f64], dx: &mut [f64]) -> LoadBreakdown {
        let mut f = self.model.loads(t, y);
        let m = self.memory.force(x, y[VZ], y[Q], dx);
        f.radiation_damping[1] += m[0];
        f.radiation_damping[2] += m[1];
        f
    }
}

impl<const S: usize> System<S> for MemorySystem<'_, '_> {
    fn rhs(&mut self, t: f64, y: &[f64; S], dy: &mut [f64; S]) {
        let yp: [f64; N] = std::array::from_fn(|i| y[i]);
        let (dp, dx) = dy.split_at_mut(N);
        let f = self.loads(t, &yp, &y[N..], dx);
        let mut d = [0.0; N];
        self.model.accelerate(&yp, &f, &mut d);
        dp.copy_from_slice(&d);
    }
}

/// What [`integrate`] hands its observer besides the physical step: the dense-output
/// coefficients of each memory state (`integrate::interpolate_coefficients` on them with
/// the step's `t0` and `h()`).
pub type MemoryRows<'r> = &'r [[f64; 5]];

/// [`integrate::integrate`] of `model` with `memory` from `t0` (s), physical state `y0`
/// and memory states `x0` (empty: the fluid at rest) to `t_end` (s): the observer sees each
/// accepted step's physical part and the memory rows. Returns the statistics and the memory
/// states at the end.
#[allow(clippy::too_many_arguments)]
pub fn integrate<F>(
    model: Model<'_>,
    memory: &HeavePitchMemory,
    t0: f64,
    y0: [f64; N],
    x0: &[f64],
    t_end: f64,
    stops: &[f64],
    options: &Options,
    observer: F,
) -> std::result::Result<(Stats, Vec<f64>), IntegrateError>
where
    F: FnMut(&Step<'_, N>, MemoryRows<'_>) -> Control,
{
    let mut system = MemorySystem { model, memory };
    let a = (t0, y0, x0, t_end, stops, options);
    match memory.states() {
        2 => run::<10, F>(&mut system, a, observer),
        4 => run::<12, F>(&mut system, a, observer),
        6 => run::<14, F>(&mut system, a, observer),
        8 => run::<16, F>(&mut system, a, observer),
        10 => run::<18, F>(&mut system, a, observer),
        12 => run::<20, F>(&mut system, a, observer),
        14 => run::<22, F>(&mut system, a, observer),
        16 => run::<24, F>(&mut system, a, observer),
        n => Err(IntegrateError::InvalidOptions(format!(
            "a radiation memory of {n} states (1 to {MAX_SECTIONS} sections of two)"
        ))),
    }
}

type Span<'a> = (f64, [f64; N], &'a [f64], f64, &'a [f64], &'a Options);

fn run<const S: usize, F>(
    system: &mut MemorySystem<'_, '_>,
    (t0, y0, x0, t_end, stops, options): Span<'_>,
    mut observer: F,
) -> std::result::Result<(Stats, Vec<f64>), IntegrateError>
where
    F: FnMut(&Step<'_, N>, MemoryRows<'_>) -> Control,
{
    let ns = S - N;
    let mut y = [0.0; S];
    y[..N].copy_from_slice(&y0);
    if x0.len() == ns {
        y[N..].copy_from_slice(x0);
    }
    let mut rows = [[0.0; 5]; 2 * MAX_SECTIONS];
    let out = integrate::integrate(system, t0, y, t_end, stops, options, |s| {
        let physical = s.leading::<N>();
        for (i, r) in rows[..ns].iter_mut().enumerate() {
            *r = s.coefficients(N + i);
        }
        observer(&physical.as_step(), &rows[..ns])
    })?;
    Ok((out.stats, out.y[N..].to_vec()))
}
