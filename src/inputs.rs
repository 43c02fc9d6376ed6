//! The plain core inputs a scenario resolves to (`resolve`): the loaded ship, where its
//! hydrodynamic coefficients come from, the roll damping, the wave, the speed, the heeling
//! moment and the solver options, in SI units and radians. The core (`simulation`,
//! `analysis`, `hydro_source`) reads these, never the scenario's serde schema.
//! Depends on: `ship`, `hydro_source` (the [`Hydrodynamics`] choice), `hydrostatics` (the
//! [`LeverSpec`]), `heeling_causes` (a moment from its cause), `criteria` (the officer's
//! inputs), `waves`, `integrate` (the [`Options`]), `roll_damping` (the roll damping and its
//! source), serde (the [`MomentShape`] names), `error`.

use crate::criteria::OfficerInputs;
use crate::heeling_causes::HeelingMoment;
use crate::hydro_source::Hydrodynamics;
use crate::hydrostatics::LeverSpec;
use crate::integrate::Options;
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Shape of the heeling moment in time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MomentShape {
    /// Switched on and kept.
    #[default]
    Step,
    /// Switched off after a number of natural roll periods.
    Pulse,
    /// The weather criterion's gust (a wind cause only): the gust lever 1.5 lw1 from the
    /// onset on the ship rolled to windward, at rest at φ0 − φ1.
    Gust,
}

/// When the moment switches on, after the start-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Onset {
    /// When the crest is at this position along the hull (x/Lpp from the AP).
    Crest(f64),
    /// When the wave phase at G is this (rad; 0 = crest at G, π = trough at G).
    PhaseAtG(f64),
}

/// The heeling moment: its size, shape and onset.
#[derive(Clone, Debug, PartialEq)]
pub struct Moment {
    /// The lever, given or sized for a target dynamic angle; `None` when the scenario gives
    /// neither (only the commands that need a moment refuse it: [`Inputs::lever`]).
    pub lever: Option<LeverSpec>,
    /// Step or pulse.
    pub shape: MomentShape,
    /// Length of a pulse in natural roll periods.
    pub pulse_roll_periods: f64,
    /// The crest position named in the scenario (x/Lpp from the AP): the onset unless
    /// `phase_at_g` is given, and where `gz-wave` puts the crest.
    pub crest_position: f64,
    /// Onset at this wave phase at G (rad) instead of at the crest position.
    pub phase_at_g: Option<f64>,
    /// The moment from a named cause (its lever curve over heel and rise of G); wins over
    /// `lever`. Its own time shape is not used: `shape` is.
    pub cause: Option<HeelingMoment>,
}

impl Moment {
    /// The onset rule: the phase at G when given, else the crest position.
    pub fn onset(&self) -> Onset {
        match self.phase_at_g {
            Some(p) => Onset::PhaseAtG(p),
            None => Onset::Crest(self.crest_position),
        }
    }
}

/// Everything the core computes with, resolved once from a scenario.
#[derive(Clone, Debug)]
pub struct Inputs {
    /// The hull with its loading in water.
    pub ship: Ship,
    /// What was assumed or repaired while resolving (hull file, loading).
    pub notes: Vec<String>,
    /// Where the radiation and diffraction coefficients come from.
    pub hydrodynamics: Hydrodynamics,
    /// Constant radiation coefficients or the heave–pitch radiation memory.
    pub radiation: crate::radiation::Radiation,
    /// Roll damping: linear α (1/s) and quadratic β (1/rad), where each comes from, and
    /// Ikeda's estimate when one is needed (computed on first use: [`Inputs::damping`]).
    pub roll_damping: crate::roll_damping::RollDamping,
    /// The regular wave, without the start-up ramp; `None` is still water (or the sea).
    pub wave: Option<RegularWave>,
    /// The irregular sea, without the start-up ramp (never together with `wave`).
    pub sea: Option<crate::sea_state::SeaInput>,
    /// Ship speed (m/s).
    pub speed: f64,
    /// The heeling moment.
    pub moment: Moment,
    /// Simulated time after the moment's onset (s).
    pub duration: f64,
    /// Heel at the start (rad).
    pub initial_heel: f64,
    /// Integrator options (the scenario's tolerances).
    pub solver: Options,
    /// What the officer knows for the rules' verdicts (free-surface moment included).
    pub officer: OfficerInputs,
    /// Rise of KG (m) by the free-surface moment, already in `ship.kg`.
    pub free_surface_rise_m: f64,
}

impl Inputs {
    /// The roll damping the time domain uses (α 1/s, β 1/rad) with its source; Ikeda's
    /// estimate at the scenario's speed is computed here the first time it is asked for.
    pub fn damping(&self) -> crate::roll_damping::DampingUsed {
        self.roll_damping.resolve(&self.ship, self.speed)
    }

    /// The wave of a command that runs in a regular wave only (`command` as named in
    /// [`crate::command_seas::COMMAND_SEAS`], `what` names it in the message), or the
    /// error [`crate::command_seas::check`] gives.
    pub fn require_wave(&self, command: &str, what: &str) -> Result<&RegularWave> {
        crate::command_seas::check(command, what, self)?;
        self.wave.as_ref().ok_or_else(|| {
            Error::field(
                "wave",
                "null",
                format!("{what} needs a wave: give wave.omega_rad_s and its height or steepness"),
            )
        })
    }

    /// The lever specification, or an error when the scenario gives neither a lever nor a
    /// target angle (a cause is read by [`Moment::cause`] first; with one, a lever of its
    /// value at upright stands in here).
    pub fn lever(&self) -> Result<LeverSpec> {
        if let Some(c) = &self.moment.cause {
            return Ok(LeverSpec::Lever(c.effective_lever(0.0)));
        }
        self.moment.lever.ok_or_else(|| {
            Error::field("heeling", "{}", "give lever_m or target_dynamic_angle_deg")
        })
    }

    /// Heading of the frequency-domain commands (rad): the wave's, head sea without one.
    pub fn heading(&self) -> f64 {
        match (&self.wave, &self.sea) {
            (Some(w), _) => w.heading,
            (None, Some(s)) => s.sea.heading,
            _ => 180f64.to_radians(),
        }
    }
}
