//! The commands of `docs/interface.md` as plain functions from a [`Scenario`] to a serde
//! result: the CLI (`src/bin/heelwave.rs`) and the WebAssembly door (`src/wasm.rs`) are thin
//! adapters over exactly these, so the three doors print the same numbers and messages.
//! Depends on: `scenario`, `hydrostatics`, `ship`.

use crate::hydrostatics::{
    self, GzCurve, GzOptions, Heeling, HydrostaticTable, LeverSpec, Stability,
};
use crate::scenario::Scenario;
use crate::ship::Ship;
use crate::{Error, Result};
use serde::Serialize;

/// Reads the bytes of a hull file named in a scenario (the CLI reads paths; the page passes
/// file contents in the scenario itself and gives no reader).
pub type HullReader<'a> = Option<&'a dyn Fn(&str) -> Result<Vec<u8>>>;

/// Resolve a scenario into a ship, with the notes of what was assumed.
pub fn resolve(scenario: &Scenario, read: HullReader) -> Result<(Ship, Vec<String>)> {
    scenario.validate()?;
    let hull = scenario.load_hull(read)?;
    scenario.ship(hull)
}

/// Output of `hydrostatics`.
#[derive(Clone, Debug, Serialize)]
pub struct HydrostaticsOut {
    /// The table at the free-floating equilibrium.
    #[serde(flatten)]
    pub table: HydrostaticTable,
    /// KG used (m).
    pub kg_m: f64,
    /// LCG used (m).
    pub lcg_m: f64,
    /// Hull name.
    pub hull: String,
    /// Number of panels of the mesh.
    pub panels: usize,
    /// What was assumed or repaired.
    pub notes: Vec<String>,
}

/// `heelwave hydrostatics`.
pub fn hydrostatics(scenario: &Scenario, read: HullReader) -> Result<HydrostaticsOut> {
    let (ship, notes) = resolve(scenario, read)?;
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

/// Options of `gz`.
#[derive(Clone, Copy, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GzRequest {
    /// Largest heel (deg).
    pub heel_max_deg: f64,
    /// Heel step (deg).
    pub heel_step_deg: f64,
}

impl Default for GzRequest {
    fn default() -> Self {
        let d = GzOptions::default();
        GzRequest {
            heel_max_deg: d.heel_max_deg,
            heel_step_deg: d.heel_step_deg,
        }
    }
}

/// `heelwave gz`.
pub fn gz(scenario: &Scenario, request: &GzRequest, read: HullReader) -> Result<GzCurve> {
    if !(request.heel_max_deg.is_finite()
        && request.heel_max_deg > 0.0
        && request.heel_max_deg <= 180.0)
    {
        return Err(Error::field(
            "heel_max_deg",
            request.heel_max_deg,
            "must be in (0, 180] deg",
        ));
    }
    if !(request.heel_step_deg.is_finite()
        && request.heel_step_deg >= 0.1
        && request.heel_step_deg <= request.heel_max_deg)
    {
        return Err(Error::field(
            "heel_step_deg",
            request.heel_step_deg,
            "must be between 0.1 deg and heel_max_deg",
        ));
    }
    let (ship, _) = resolve(scenario, read)?;
    hydrostatics::gz_curve(
        &ship,
        &GzOptions {
            heel_max_deg: request.heel_max_deg,
            heel_step_deg: request.heel_step_deg,
        },
    )
}

/// The lever specification of a scenario.
pub fn lever_spec(scenario: &Scenario) -> Result<LeverSpec> {
    match (
        scenario.heeling.lever_m,
        scenario.heeling.target_dynamic_angle_deg,
    ) {
        (Some(l), _) => Ok(LeverSpec::Lever(l)),
        (None, Some(a)) => Ok(LeverSpec::TargetDynamicAngle(a.to_radians())),
        (None, None) => Err(Error::field(
            "heeling",
            "{}",
            "give lever_m or target_dynamic_angle_deg",
        )),
    }
}

/// Output of `heeling`.
#[derive(Clone, Debug, Serialize)]
pub struct HeelingOut {
    /// Lever, moment and angles.
    #[serde(flatten)]
    pub heeling: Heeling,
    /// Upright GMt (m).
    pub gm_m: f64,
    /// Vanishing angle (deg).
    pub vanishing_angle_deg: Option<f64>,
}

/// `heelwave heeling`: the lever (given, or sized for the target dynamic angle) with its
/// static and energy-balance dynamic angles.
pub fn heeling(scenario: &Scenario, read: HullReader) -> Result<HeelingOut> {
    let (ship, _) = resolve(scenario, read)?;
    let st: Stability = hydrostatics::stability(&ship)?;
    let h = hydrostatics::heeling(&ship, &st, lever_spec(scenario)?)?;
    Ok(HeelingOut {
        heeling: h,
        gm_m: st.gm,
        vanishing_angle_deg: st.vanishing.map(f64::to_degrees),
    })
}
