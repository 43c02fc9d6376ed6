//! Verdicts of the stability rules on a loaded ship, one row each (rule, clause, quantity,
//! value, required value, unit, margin, pass): the IS Code 2008 Part A general criteria
//! (2.2), weather criterion (2.3) and passenger crowding and turning heels (3.1) in `is_code`; the Level 1
//! checks of the second generation criteria for pure loss of stability and parametric
//! rolling in `sgisc`. [`evaluate`] takes the ship as loaded and what an officer knows of it
//! ([`OfficerInputs`]: free-surface moment, downflooding angle, windage, bilge keels, speed),
//! raises KG by FSM/Δ and reads every rule on the corrected GZ curve.
//! Depends on: `criteria::curve`, `hydrostatics`, `ship`, `error`.

pub mod curve;
pub mod is_code;
pub mod sgisc;

use crate::hydrostatics::table_at;
use crate::ship::Ship;
use crate::{Error, Result};
use curve::RightingCurve;
use serde::{Deserialize, Serialize};

/// Name of the IS Code in the rows.
pub const IS_CODE: &str = "IS Code 2008 (MSC.267(85)) Part A";
/// Name of the second generation criteria in the rows.
pub const SGISC: &str = "MSC.1/Circ.1627";

/// `v` if it is a finite number.
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// How a value is held against its required value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// The value must be at least the required value.
    AtLeast,
    /// The value must be at most the required value.
    AtMost,
}

/// One verdict.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriterionRow {
    /// The instrument, e.g. "IS Code 2008 (MSC.267(85)) Part A".
    pub rule: String,
    /// Its clause, e.g. "2.2.1".
    pub clause: String,
    /// What is measured, in words.
    pub quantity: String,
    /// The ship's value (in `unit`); None when the quantity does not exist (no heel where
    /// GZ meets the lever: the ship does not stand the load).
    pub value: Option<f64>,
    /// The rule's required value (in `unit`); None when it cannot be formed (area a of the
    /// weather criterion without a steady-wind heel).
    pub required: Option<f64>,
    /// `at_least` or `at_most`.
    pub comparison: Comparison,
    /// Unit of value and required: "m", "m·rad", "deg", "-".
    pub unit: String,
    /// By how much the value clears the requirement (in `unit`): negative when it fails;
    /// None without a value or a requirement.
    pub margin: Option<f64>,
    /// Whether the ship meets the requirement.
    pub pass: bool,
    /// What the reader must know about this row (assumptions, applicability).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Rows sharing this key are alternative ways to one verdict (the Level 1 checks' wave
    /// and simplified ways): the verdict passes when any of them does.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alternative: Option<String>,
}

impl CriterionRow {
    /// A row whose value must be at least `required`; a value or requirement that is not a
    /// finite number is taken as absent and the row fails.
    pub fn at_least(
        rule: &str,
        clause: &str,
        quantity: &str,
        value: f64,
        required: f64,
        unit: &str,
    ) -> Self {
        let (value, required) = (finite(value), finite(required));
        let margin = value.zip(required).map(|(v, r)| v - r);
        CriterionRow {
            rule: rule.into(),
            clause: clause.into(),
            quantity: quantity.into(),
            value,
            required,
            comparison: Comparison::AtLeast,
            unit: unit.into(),
            margin,
            pass: margin.is_some_and(|m| m >= 0.0),
            note: None,
            alternative: None,
        }
    }

    /// A row whose value must be at most `required` (absent values as for
    /// [`CriterionRow::at_least`]).
    pub fn at_most(
        rule: &str,
        clause: &str,
        quantity: &str,
        value: f64,
        required: f64,
        unit: &str,
    ) -> Self {
        let row = Self::at_least(rule, clause, quantity, value, required, unit);
        let margin = row.value.zip(row.required).map(|(v, r)| r - v);
        CriterionRow {
            comparison: Comparison::AtMost,
            margin,
            pass: margin.is_some_and(|m| m >= 0.0),
            ..row
        }
    }
}

/// What a ship officer knows beyond the hull and its loading. SI units (m, m², t·m, m/s)
/// and degrees for angles, as the names say.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OfficerInputs {
    /// Free-surface moment of the slack tanks (t·m): raises KG by FSM/Δ.
    pub free_surface_moment_t_m: f64,
    /// Angle at which openings that cannot be closed weathertight immerse (deg).
    pub downflooding_angle_deg: Option<f64>,
    /// Projected lateral area above the waterline (m²).
    pub windage_area_m2: Option<f64>,
    /// Height of its centre above the waterline (m).
    pub windage_centroid_above_waterline_m: Option<f64>,
    /// Depth of the centre of the underwater lateral area (m); half the mean draught if None.
    pub underwater_lateral_centre_depth_m: Option<f64>,
    /// Total bilge-keel area (m²).
    pub bilge_keel_area_m2: f64,
    /// Sharp-bilged hull (a box, a chine hull).
    pub sharp_bilge: bool,
    /// Service speed (m/s).
    pub service_speed_m_s: Option<f64>,
    /// Draught of the full-load condition (m), for the Level 1 simplified formulas.
    pub full_load_draught_m: Option<f64>,
    /// Passengers crowding to one side (passenger ships, 3.1).
    pub passenger_crowding: Option<is_code::Crowding>,
    /// A passenger ship: the turning heel of 3.1 is evaluated (with the service speed).
    pub passenger_ship: bool,
    /// Run the Level 1 checks of the second generation criteria (GM on two waves).
    pub second_generation: bool,
}

impl Default for OfficerInputs {
    fn default() -> Self {
        OfficerInputs {
            free_surface_moment_t_m: 0.0,
            downflooding_angle_deg: None,
            windage_area_m2: None,
            windage_centroid_above_waterline_m: None,
            underwater_lateral_centre_depth_m: None,
            bilge_keel_area_m2: 0.0,
            sharp_bilge: false,
            service_speed_m_s: None,
            full_load_draught_m: None,
            passenger_crowding: None,
            passenger_ship: false,
            second_generation: true,
        }
    }
}

impl OfficerInputs {
    /// Check every field's range; the error names the field in `prefix.field` form.
    pub fn validate(&self, prefix: &str) -> Result<()> {
        let f = |name: &str| format!("{prefix}.{name}");
        let non_negative = |name: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(Error::field(
                    &f(name),
                    v,
                    "must be a finite number, 0 or more",
                ))
            }
        };
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::field(
                    &f(name),
                    v,
                    "must be a positive finite number",
                ))
            }
        };
        non_negative("free_surface_moment_t_m", self.free_surface_moment_t_m)?;
        if let Some(a) = self.downflooding_angle_deg {
            if !(a.is_finite() && a > 0.0 && a <= 90.0) {
                return Err(Error::field(
                    &f("downflooding_angle_deg"),
                    a,
                    "must be between 0 and 90°",
                ));
            }
        }
        if let Some(a) = self.windage_area_m2 {
            positive("windage_area_m2", a)?;
        }
        if let Some(h) = self.windage_centroid_above_waterline_m {
            non_negative("windage_centroid_above_waterline_m", h)?;
        }
        if let Some(z) = self.underwater_lateral_centre_depth_m {
            non_negative("underwater_lateral_centre_depth_m", z)?;
        }
        if self.windage_area_m2.is_some() != self.windage_centroid_above_waterline_m.is_some() {
            return Err(Error::field(
                &f("windage_area_m2"),
                format!("{:?}", self.windage_area_m2),
                "the weather criterion needs both the windage area and the height of its centre above the waterline",
            ));
        }
        non_negative("bilge_keel_area_m2", self.bilge_keel_area_m2)?;
        if let Some(v) = self.service_speed_m_s {
            non_negative("service_speed_m_s", v)?;
        }
        if let Some(d) = self.full_load_draught_m {
            positive("full_load_draught_m", d)?;
        }
        if let Some(c) = &self.passenger_crowding {
            non_negative("passenger_crowding.persons", c.persons)?;
            positive(
                "passenger_crowding.mass_per_person_kg",
                c.mass_per_person_kg,
            )?;
            if !c.transverse_shift_m.is_finite() {
                return Err(Error::field(
                    &f("passenger_crowding.transverse_shift_m"),
                    c.transverse_shift_m,
                    "must be a finite number",
                ));
            }
        }
        Ok(())
    }
}

/// The GZ curve the verdicts were read on, for the chart.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriteriaCurve {
    /// Heel (deg).
    pub heel_deg: Vec<f64>,
    /// GZ with the free-surface correction (m).
    pub gz_m: Vec<f64>,
}

/// Whether every verdict of `rows` passes: each row on its own, or for rows that are
/// alternatives to one another, at least one of them.
pub fn all_pass(rows: &[CriterionRow]) -> bool {
    rows.iter().all(|r| match &r.alternative {
        None => r.pass,
        Some(key) => rows
            .iter()
            .any(|o| o.alternative.as_deref() == Some(key) && o.pass),
    })
}

/// Everything [`evaluate`] finds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriteriaReport {
    /// The verdicts.
    pub rows: Vec<CriterionRow>,
    /// Whether every verdict passes ([`all_pass`]): false as soon as one rule fails.
    pub all_pass: bool,
    /// KG as loaded (m).
    pub kg_m: f64,
    /// Free-surface correction FSM/Δ (m).
    pub free_surface_correction_m: f64,
    /// KG with the free-surface correction (m).
    pub kg_fluid_m: f64,
    /// Upright GM with the free-surface correction (m).
    pub gm_fluid_m: f64,
    /// Deck-edge immersion angle (deg).
    pub deck_edge_immersion_deg: Option<f64>,
    /// Angle of vanishing stability (deg).
    pub vanishing_angle_deg: Option<f64>,
    /// Downflooding angle used (deg).
    pub downflooding_angle_deg: Option<f64>,
    /// 2.2 values.
    pub general: is_code::GeneralCriteria,
    /// 2.3 values, with a, b, φ0, φ1, φ2 for the chart.
    pub weather: Option<is_code::WeatherCriterion>,
    /// 3.1 crowding heel (deg).
    pub crowding_heel_deg: Option<f64>,
    /// 3.1 turning heel of a passenger ship at its service speed, with its quantities.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turning: Option<is_code::Turning>,
    /// Level 1 checks.
    pub second_generation: Option<sgisc::Level1>,
    /// GZ curve (free-surface corrected), 1° steps.
    pub curve: CriteriaCurve,
    /// What was assumed or not evaluated, one line each.
    pub notes: Vec<String>,
}

/// The ship with KG raised by `fsm_t_m`/Δ (the free-surface correction).
pub fn with_free_surface(ship: &Ship, fsm_t_m: f64) -> Result<Ship> {
    let rise = fsm_t_m * 1000.0 / ship.mass;
    let kg = ship.kg + rise;
    let top = ship.hull.height_m();
    if kg >= top {
        return Err(Error::field(
            "criteria.free_surface_moment_t_m",
            fsm_t_m,
            format!(
                "raises KG by {rise:.3} m to {kg:.3} m, above the deck of {} ({top:.3} m)",
                ship.hull.name
            ),
        ));
    }
    Ok(Ship::new(
        ship.hull.clone(),
        ship.mass,
        kg,
        ship.lcg,
        ship.kxx,
        ship.kyy,
        ship.rho,
        ship.g,
    ))
}

/// The weather criterion (2.3) on the free-surface corrected ship `fluid`, its curve and its
/// upright hydrostatic table; None without the windage area and height.
pub fn weather_on(
    fluid: &Ship,
    curve: &RightingCurve,
    table: &crate::hydrostatics::HydrostaticTable,
    inputs: &OfficerInputs,
) -> Option<(is_code::WeatherCriterion, Vec<CriterionRow>)> {
    let (a, h) = (
        inputs.windage_area_m2?,
        inputs.windage_centroid_above_waterline_m?,
    );
    let (lo, hi) = fluid.hull.mesh.bounds();
    let w = is_code::WeatherInputs {
        windage_area_m2: a,
        windage_centroid_above_waterline_m: h,
        underwater_lateral_centre_depth_m: inputs.underwater_lateral_centre_depth_m,
        bilge_keel_area_m2: inputs.bilge_keel_area_m2,
        sharp_bilge: inputs.sharp_bilge,
        downflooding: inputs.downflooding_angle_deg.map(f64::to_radians),
        beam_m: hi.y - lo.y,
        draught_m: 0.5 * (table.draft_aft_m + table.draft_fwd_m),
        lwl_m: table.lwl_m,
        cb: table.cb,
        kg_m: fluid.kg,
        weight_n: fluid.weight(),
    };
    Some(is_code::weather_criterion(curve, &w))
}

/// The weather criterion (2.3) on `fluid` (KG already free-surface corrected), with its
/// own curve; None without the windage.
pub fn weather(
    fluid: &Ship,
    inputs: &OfficerInputs,
) -> Result<Option<(is_code::WeatherCriterion, Vec<CriterionRow>)>> {
    let curve = RightingCurve::of(fluid)?;
    let table = table_at(fluid, &curve.upright);
    Ok(weather_on(fluid, &curve, &table, inputs))
}

/// Read every rule the inputs allow on `ship` as loaded.
pub fn evaluate(ship: &Ship, inputs: &OfficerInputs) -> Result<CriteriaReport> {
    inputs.validate("criteria")?;
    let mut notes = Vec::new();
    let fluid = with_free_surface(ship, inputs.free_surface_moment_t_m)?;
    let curve = RightingCurve::of(&fluid)?;
    let table = table_at(&fluid, &curve.upright);
    notes.extend(curve.notes.iter().cloned());
    let downflooding = inputs.downflooding_angle_deg.map(f64::to_radians);
    if downflooding.is_none() {
        notes.push(
            "no downflooding angle given: areas run to 40° and area b to 50° (give it: openings that immerse earlier cut both)"
                .into(),
        );
    }
    let (general, mut rows) = is_code::general_criteria(&curve, downflooding);
    let (lo, hi) = fluid.hull.mesh.bounds();
    let beam = hi.y - lo.y;
    let weather = match weather_on(&fluid, &curve, &table, inputs) {
        Some((w, r)) => {
            rows.extend(r);
            Some(w)
        }
        None => {
            notes.push(
                "weather criterion (2.3) not evaluated: give the windage area and the height of its centre above the waterline"
                    .into(),
            );
            None
        }
    };
    let crowding_heel_deg = match &inputs.passenger_crowding {
        Some(c) => {
            let (h, r) = is_code::passenger_crowding(&curve, c, fluid.mass);
            rows.push(r);
            h
        }
        None => None,
    };
    let turning = match (inputs.passenger_ship, inputs.service_speed_m_s) {
        (true, Some(v)) => {
            let t = is_code::TurningInputs {
                service_speed_m_s: v,
                lwl_m: table.lwl_m,
                displacement_t: fluid.mass / 1000.0,
                kg_m: fluid.kg,
                draught_m: 0.5 * (table.draft_aft_m + table.draft_fwd_m),
                gravity_m_s2: fluid.g,
            };
            let (t, r) = is_code::turning(&curve, &t);
            rows.push(r);
            Some(t)
        }
        (true, None) => {
            notes.push(
                "turning heel (3.1) not evaluated: give the service speed (criteria.service_speed_m_s)"
                    .into(),
            );
            None
        }
        (false, _) => None,
    };
    let second_generation = if inputs.second_generation {
        let l1 = sgisc::Level1Inputs {
            service_speed_m_s: inputs.service_speed_m_s,
            bilge_keel_area_m2: inputs.bilge_keel_area_m2,
            sharp_bilge: inputs.sharp_bilge,
            full_load_draught_m: inputs.full_load_draught_m,
        };
        let (r, rs) = sgisc::level1(&fluid, &table, curve.gm_m, beam, &l1)?;
        rows.extend(rs);
        Some(r)
    } else {
        None
    };
    let (heel, gz) = curve.samples();
    Ok(CriteriaReport {
        all_pass: all_pass(&rows),
        rows,
        kg_m: ship.kg,
        free_surface_correction_m: fluid.kg - ship.kg,
        kg_fluid_m: fluid.kg,
        gm_fluid_m: curve.gm_m,
        deck_edge_immersion_deg: curve.deck_edge.map(f64::to_degrees),
        vanishing_angle_deg: curve.vanishing.map(f64::to_degrees),
        downflooding_angle_deg: inputs.downflooding_angle_deg,
        general,
        weather,
        crowding_heel_deg,
        turning,
        second_generation,
        curve: CriteriaCurve {
            // The 1° grid, without the round-off of the radian round trip.
            heel_deg: heel
                .iter()
                .map(|p| (p.to_degrees() * 1e9).round() / 1e9)
                .collect(),
            gz_m: gz.to_vec(),
        },
        notes,
    })
}
