//! Heave and pitch RAOs read off simulations of the nonlinear time-domain model (`rao
//! --time-domain`): at each wave frequency a run in a regular wave of the given steepness with
//! no heeling moment, for 8 encounter periods after the start-up, and the Fourier coefficient
//! at the encounter frequency of the simulated heave and pitch over the last 6 whole periods.
//! They check the linear RAOs of `hydrodynamics::rao` (and so the radiation and diffraction
//! terms of the time domain) against the model itself.
//! Depends on: `inputs`, `simulation`, `hydrodynamics` (the linear [`Rao`]s for ω_e and k),
//! `hydrostatics` (a zero lever), `waves`, `analysis::harmonic`, serde, `error`.

use super::harmonic::harmonic_amplitude;
use crate::hydrodynamics::Rao;
use crate::hydrostatics::LeverSpec;
use crate::inputs::Inputs;
use crate::simulation::{run, series_row, Case};
use crate::waves::{wavelength, RegularWave};
use crate::Result;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Encounter periods simulated after the start-up.
pub const RUN_PERIODS: f64 = 8.0;
/// Whole encounter periods at the end of each run that the amplitudes are read over.
pub const FIT_PERIODS: f64 = 6.0;

/// RAOs read off simulations.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TimeDomainRao {
    /// Heave amplitude per wave amplitude.
    pub heave_per_a: Vec<f64>,
    /// Pitch amplitude per wave slope.
    pub pitch_per_ka: Vec<f64>,
    /// Wave steepness H/λ of the runs.
    pub steepness: f64,
}

/// The RAOs at the frequencies of the linear `raos` (which give each run's ω, ω_e and k),
/// from runs of the `inputs` ship at its speed and the `raos`' heading (rad), in waves of
/// steepness H/λ `steepness`.
pub fn time_domain_raos(
    inputs: &Inputs,
    raos: &[Rao],
    heading: f64,
    steepness: f64,
) -> Result<TimeDomainRao> {
    let g = inputs.ship.g;
    let mut out = TimeDomainRao {
        steepness,
        ..TimeDomainRao::default()
    };
    for r in raos {
        let we = r.omega_e.abs();
        let mut at = inputs.clone();
        at.wave = Some(RegularWave::new(
            steepness * wavelength(r.omega, g),
            r.omega,
            heading,
            g,
        ));
        // The RAO is of the regular wave alone, whatever sea the scenario gives.
        at.sea = None;
        at.moment.lever = Some(LeverSpec::Lever(0.0));
        at.duration = RUN_PERIODS * 2.0 * PI / we;
        let case = Case::new(&at)?;
        let rows: Vec<[f64; 10]> = run(&case)?
            .samples
            .iter()
            .map(|s| series_row(&case, s))
            .collect();
        let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let heave: Vec<f64> = rows.iter().map(|r| r[2]).collect();
        let pitch: Vec<f64> = rows.iter().map(|r| r[4].to_radians()).collect();
        let a = 0.5 * steepness * 2.0 * PI / r.k;
        let heave = harmonic_amplitude(&t, &heave, we, FIT_PERIODS);
        let pitch = harmonic_amplitude(&t, &pitch, we, FIT_PERIODS);
        out.heave_per_a.push(heave / a);
        out.pitch_per_ka.push(pitch / (r.k * a));
    }
    Ok(out)
}
