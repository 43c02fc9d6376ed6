//! Where the radiation and diffraction coefficients of a scenario come from, for the
//! `hydrodynamics` choices other than `none`: `strip` (computed from the hull) or a path to
//! panel-code results in WAMIT format. Depends on: `hydrodynamics` (when built), `scenario`.

use crate::dynamics::Hydrodynamics;
use crate::scenario::Scenario;
use crate::ship::Ship;
use crate::{Error, Result};

/// Coefficients for `hydrodynamics = choice`.
pub fn coefficients(
    _ship: &Ship,
    _scenario: &Scenario,
    choice: &str,
) -> Result<(Hydrodynamics, String)> {
    Err(Error::field(
        "hydrodynamics",
        format!("\"{choice}\""),
        "is not available in this build yet: use \"none\" (strip theory and WAMIT files arrive with the hydrodynamics module)",
    ))
}
