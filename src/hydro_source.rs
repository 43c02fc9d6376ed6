//! Where the radiation and diffraction coefficients come from: the scenario's
//! `hydrodynamics` text parsed once into [`Hydrodynamics`] (`strip`, `none`, or a path to
//! panel-code results in WAMIT format), a [`Source`] that gives the raw
//! [`Coefficients`] of that choice at any wave frequency and speed (strip theory computed from
//! the hull, or the panel-code files: `PATH.1` with two of `PATH.3`, `PATH.3fk`, `PATH.3sc`;
//! native only), and [`time_domain`], the constant coefficients the time-domain model runs
//! with: at the encounter frequency of the wave, in still water at the natural roll
//! frequency, where the heave and pitch that the heeling drives (through the heel-dependent
//! displacement, φ·Δφ about the mean heel) oscillate.
//! Depends on: `hydrodynamics` (coefficients, strip theory, WAMIT reading), `hydrostatics`
//! (GM for the still-water frequency), `ship`, `waves`, `error`.

use crate::hydrodynamics::{Coefficients, Stiffness, StripModel};
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::{Error, Result};
use nalgebra::Complex;

/// The `hydrodynamics` choice of a scenario, parsed once. The scenario field stays a string
/// (`"strip"`, `"none"`, or a path), the public contract; [`Hydrodynamics::parse`] reads it and
/// [`Hydrodynamics::as_str`] gives it back.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Hydrodynamics {
    /// Strip theory computed from the hull (Salvesen–Tuck–Faltinsen, Frank close-fit).
    Strip,
    /// No radiation and no diffraction: hydrostatics and Froude–Krylov only.
    None,
    /// Panel-code results in WAMIT format at this path (`PATH.1`, `PATH.3`, …; native only).
    PanelCode(String),
}

impl Hydrodynamics {
    /// Read the scenario's text: `strip`, `none`, or any other non-empty text as a path.
    pub fn parse(text: &str) -> Result<Hydrodynamics> {
        match text {
            "strip" => Ok(Hydrodynamics::Strip),
            "none" => Ok(Hydrodynamics::None),
            "" => Err(Error::field(
                "hydrodynamics",
                "\"\"",
                "must be `strip`, `none` or a path to WAMIT-format results",
            )),
            path => Ok(Hydrodynamics::PanelCode(path.to_string())),
        }
    }

    /// The scenario text of this choice.
    pub fn as_str(&self) -> &str {
        match self {
            Hydrodynamics::Strip => "strip",
            Hydrodynamics::None => "none",
            Hydrodynamics::PanelCode(path) => path,
        }
    }
}

/// A source of raw coefficients (as the source gives them, at any wave frequency, speed and
/// heading): what the `coefficients` command tabulates and what [`time_domain`] starts from.
pub enum Source {
    /// Strip theory with its sections and per-frequency cache.
    Strip(Box<StripModel>),
    /// Panel-code results with the water they are made dimensional for: ρ (kg/m³), g (m/s²).
    PanelCode(Box<crate::hydrodynamics::wamit::PanelCodeResults>, f64, f64),
}

impl Source {
    /// The source of `choice` for `ship`; `None` for [`Hydrodynamics::None`], which has no
    /// coefficients.
    pub fn new(ship: &Ship, choice: &Hydrodynamics) -> Result<Option<Source>> {
        Ok(match choice {
            Hydrodynamics::None => None,
            Hydrodynamics::Strip => Some(Source::Strip(Box::new(StripModel::new(ship)?))),
            Hydrodynamics::PanelCode(path) => {
                let results = wamit(path)?;
                let (lo, hi) = ship.hull.mesh.bounds();
                results.check_body((hi - lo).norm(), 1.0)?;
                Some(Source::PanelCode(Box::new(results), ship.rho, ship.g))
            }
        })
    }

    /// The coefficients at wave frequency `omega` (rad/s), speed (m/s) and heading (rad).
    pub fn at(&self, omega: f64, speed: f64, heading: f64) -> Result<Coefficients> {
        match self {
            Source::Strip(model) => model.coefficients(omega, speed, heading),
            Source::PanelCode(results, rho, g) => {
                results.coefficients(omega, speed, heading, *rho, *g, 1.0)
            }
        }
    }

    /// The diffraction force per metre of wave amplitude at wave frequency `omega` (rad/s),
    /// speed `speed` (m/s) and heading `heading` (rad): [surge (N/m), heave (N/m), pitch
    /// (N·m/m)], those of [`Source::at`], without the rest strip theory would also compute.
    pub fn diffraction(&self, omega: f64, speed: f64, heading: f64) -> Result<[Complex<f64>; 3]> {
        match self {
            Source::Strip(model) => model.diffraction(omega, speed, heading),
            Source::PanelCode(..) => {
                let c = self.at(omega, speed, heading)?;
                Ok([c.f1_diff, c.f3_diff, c.f5_diff])
            }
        }
    }

    /// The zero-speed heave–pitch added mass and damping at wave frequency `omega` (rad/s),
    /// row-major `[A33, A35, A53, A55]` and `[B33, B35, B53, B55]` (SI): those of
    /// [`Source::at`] at zero speed, without the excitation strip theory would also compute.
    pub fn zero_speed_radiation(&self, omega: f64) -> Result<([f64; 4], [f64; 4])> {
        match self {
            Source::Strip(model) => model.zero_speed_radiation(omega),
            Source::PanelCode(..) => {
                let c = self.at(omega, 0.0, std::f64::consts::PI)?;
                Ok(([c.a33, c.a35, c.a53, c.a55], [c.b33, c.b35, c.b53, c.b55]))
            }
        }
    }
}

/// The wave frequency (rad/s), speed (m/s) and heading (rad) at which the time domain takes
/// its coefficients: the wave's; in still water the natural roll frequency at zero speed.
fn condition(ship: &Ship, wave: Option<&RegularWave>, speed: f64) -> Result<(f64, f64, f64)> {
    Ok(match wave {
        Some(w) => (w.omega, speed, w.heading),
        None => {
            let (_, t) = crate::hydrostatics::hydrostatics(ship)?;
            let omega_roll = (ship.g * t.gmt_m.max(0.05)).sqrt() / ship.kxx;
            // Zero speed: the encounter frequency is the wave frequency.
            (omega_roll, 0.0, std::f64::consts::PI)
        }
    })
}

/// The constant coefficients of the time-domain model for `choice`, in `wave` (None: still
/// water) at `speed` (m/s), and the forward-speed restoring terms that go with them (zero at
/// zero speed and for `none`). `method` of the result says where they come from and at which
/// frequency.
pub fn time_domain(
    ship: &Ship,
    choice: &Hydrodynamics,
    wave: Option<&RegularWave>,
    speed: f64,
) -> Result<(Coefficients, Stiffness)> {
    time_domain_from(ship, Source::new(ship, choice)?.as_ref(), wave, speed)
}

/// [`time_domain`] from a source already made for `ship` (`None`: `hydrodynamics: none`), as
/// a campaign's shared set-up keeps it (`setup::SharedSetup`).
pub fn time_domain_from(
    ship: &Ship,
    source: Option<&Source>,
    wave: Option<&RegularWave>,
    speed: f64,
) -> Result<(Coefficients, Stiffness)> {
    let Some(source) = source else {
        let none = Coefficients {
            method: "none: hydrostatics and Froude–Krylov only (no radiation, no diffraction)"
                .into(),
            ..Coefficients::default()
        };
        return Ok((none, Stiffness::default()));
    };
    let (omega, speed, heading) = condition(ship, wave, speed)?;
    let mut c = source.at(omega, speed, heading)?;
    let mut restoring = Stiffness::default();
    if speed > 0.0 {
        // The forward-speed parts of STF's added masses carry 1/ω_e² (A35, A53:
        // ∓U B33/ω_e²; A55: U² A33/ω_e²). On accelerations in a constant-coefficient time
        // domain they make heave and pitch unstable at the low encounter frequencies of
        // following seas (measured with strip theory: heave grows to 8 m in 130 s at 7.8 m/s,
        // ω_e 0.31 rad/s; with the Capytaine files, whose B55 there is a twentieth of strip
        // theory's, to 14 m within 60 s). At the encounter frequency ΔA·ẍ = −ω_e² ΔA·x, so
        // they are applied as the equivalent restoring terms −ω_e² ΔA on the displacements,
        // and the added masses are the zero-speed ones at ω_e; the speed parts of the damping
        // stay as they are. The same for both sources: panel-code results get STF's speed
        // corrections on their zero-speed coefficients (`wamit::PanelCodeResults`).
        let z = source.at(c.omega_e, 0.0, heading)?;
        let w2 = c.omega_e * c.omega_e;
        restoring = Stiffness {
            c33: -w2 * (c.a33 - z.a33),
            c35: -w2 * (c.a35 - z.a35),
            c53: -w2 * (c.a53 - z.a53),
            c55: -w2 * (c.a55 - z.a55),
        };
        c.a33 = z.a33;
        c.a35 = z.a35;
        c.a53 = z.a53;
        c.a55 = z.a55;
        c.method.push_str(
            "; forward-speed added-mass terms applied as their restoring equivalents at ω_e",
        );
    }
    // The time domain computes the nonlinear Froude–Krylov force itself.
    let zero = nalgebra::Complex::new(0.0, 0.0);
    (c.f1_fk, c.f3_fk, c.f5_fk) = (zero, zero, zero);
    let at = match wave {
        None => {
            // No wave, no diffraction.
            (c.f1_diff, c.f3_diff, c.f5_diff) = (zero, zero, zero);
            format!("at the natural roll frequency {omega:.4} rad/s (still water)")
        }
        Some(_) => format!("at the encounter frequency {:.4} rad/s", c.omega_e),
    };
    c.method = format!("{} {at}", c.method);
    Ok((c, restoring))
}

#[cfg(not(target_arch = "wasm32"))]
/// The panel-code results at `path` (`PATH.1` with two of `PATH.3`, `PATH.3fk`, `PATH.3sc`).
fn wamit(path: &str) -> Result<crate::hydrodynamics::wamit::PanelCodeResults> {
    // The files' moments and phases are about G (the rotation centre given to the panel code,
    // as in tests/data/capytaine); ULEN = 1 m.
    Ok(crate::hydrodynamics::wamit::read_results(path)?.with_origin(0.0, 0.0))
}

#[cfg(target_arch = "wasm32")]
fn wamit(path: &str) -> Result<crate::hydrodynamics::wamit::PanelCodeResults> {
    Err(Error::field(
        "hydrodynamics",
        format!("\"{path}\""),
        "panel-code results are read from files by the command line; in the page use `strip` or `none`",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_choice_reads_back_as_its_text() {
        for text in ["strip", "none", "tests/data/capytaine/dtmb5415"] {
            assert_eq!(Hydrodynamics::parse(text).unwrap().as_str(), text);
        }
        assert_eq!(
            Hydrodynamics::parse("x.1").unwrap(),
            Hydrodynamics::PanelCode("x.1".into())
        );
        assert!(Hydrodynamics::parse("").is_err());
    }
}
