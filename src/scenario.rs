//! The scenario: the one serde schema of `docs/interface.md` that the CLI, the WebAssembly
//! API and the page all speak. Every field has a default (`{}` is the paper's DTMB 5415 case
//! in still water), unknown fields are refused, and [`Scenario::validate`] checks each field
//! against its physical range (the ranges of `schema`, the one list the page reads too) with
//! a message naming the field, the value and the range.
//! `resolve` turns a scenario into the core's inputs; this module only describes and checks.
//! Depends on: serde, serde_json, `schema` (the ranges), `waves` (wave length), `hull` (the
//! [`MeshDensity`] names, the built-in hulls of the schema), `inputs` (the [`MomentShape`]
//! names), `error`.

pub use crate::inputs::MomentShape;
pub use crate::sea_state::SeaState;

pub use crate::hull::parametric::{HullForm, HullSpec};
use crate::hull::MeshDensity;
use crate::schema;
use crate::{Error, Result};

/// The `hull` value that selects the hull of `hull_spec`.
pub const HULL_FROM_DIMENSIONS: &str = "dimensions";

/// The steepness H/λ above which a regular wave breaks (Michell's limit, about 1/7).
pub const BREAKING_STEEPNESS: f64 = 1.0 / 7.0;
use serde::{Deserialize, Serialize};

/// A complete case: ship, loading, water, damping, wave, speed, heeling moment, solver.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Built-in hull name, `dimensions` (the hull of `hull_spec`), or a path (CLI) / file
    /// contents (page) of a hull file.
    pub hull: String,
    /// A hull from principal dimensions and form coefficients, used when `hull` is
    /// `dimensions`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hull_spec: Option<HullSpec>,
    /// Length between perpendiculars of a mesh hull (STL, GDF) (m); `None`: its waterline
    /// length at 40 % of its height, said in the notes.
    pub hull_lpp_m: Option<f64>,
    /// x of the aft perpendicular in a mesh hull's own coordinates (m); `None`: the aft end
    /// of that waterline, said in the notes.
    pub hull_ap_x_m: Option<f64>,
    /// Panel density of a hull given by sections: `coarse` (time domain), `medium`, `fine`.
    pub mesh: MeshDensity,
    /// An imported mesh (STL, GDF) cut into this many sections and panelled at `mesh`
    /// density (`hull::resection`); `None`: the mesh as it is.
    pub mesh_stations: Option<u32>,
    /// Mass properties; absent fields come from the hull file.
    #[serde(deserialize_with = "objects::loading")]
    pub loading: Loading,
    /// Water density and gravity.
    #[serde(deserialize_with = "objects::water")]
    pub water: Water,
    /// Roll damping; absent fields come from the hull file, else from the hull form
    /// (Ikeda's component method, `roll_damping`).
    #[serde(deserialize_with = "objects::damping")]
    pub damping: Damping,
    /// Bilge keels, one each side; `None`: none (or only `criteria.bilge_keel_area_m2`).
    #[serde(
        deserialize_with = "objects::bilge_keels",
        skip_serializing_if = "Option::is_none"
    )]
    pub bilge_keels: Option<BilgeKeels>,
    /// Regular wave; `None` is still water.
    #[serde(deserialize_with = "objects::wave")]
    pub wave: Option<Wave>,
    /// Irregular sea (`sea_state`); `None`: the regular `wave`, or still water.
    #[serde(
        deserialize_with = "objects::sea_state",
        skip_serializing_if = "Option::is_none"
    )]
    pub sea_state: Option<SeaState>,
    /// Ship speed (m/s).
    pub speed_m_s: f64,
    /// The heeling moment.
    #[serde(deserialize_with = "objects::heeling")]
    pub heeling: HeelingSpec,
    /// `strip`, `none`, or a path to WAMIT-format results.
    pub hydrodynamics: String,
    /// `constant` (the default) or `memory`: the heave–pitch radiation memory (issue 16).
    pub radiation: crate::radiation::Radiation,
    /// Simulated time after the moment's onset (s).
    pub duration_s: f64,
    /// Heel at the start (deg): a roll-decay test when the lever is 0.
    pub initial_heel_deg: f64,
    /// Integrator tolerances.
    #[serde(deserialize_with = "objects::solver")]
    pub solver: Solver,
    /// What an officer knows of the ship for the rules' verdicts (and the wind cause).
    pub criteria: CriteriaSpec,
}

/// The groups of a scenario read only from JSON objects (serde would take a positional array
/// for a struct: `{"loading": [7.555]}` would silently be a displacement of 7.555 t).
mod objects {
    use super::*;
    use serde::Deserializer;

    macro_rules! object_field {
        ($name:ident, $t:ty, $what:literal) => {
            pub fn $name<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<$t, D::Error> {
                crate::input::object(d, $what)
            }
        };
    }
    object_field!(loading, Loading, "`loading`");
    object_field!(water, Water, "`water`");
    object_field!(damping, Damping, "`damping`");
    object_field!(heeling, HeelingSpec, "`heeling`");
    object_field!(solver, Solver, "`solver`");

    /// `wave`: null (still water) or an object.
    pub fn wave<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Option<Wave>, D::Error> {
        struct W(Wave);
        impl<'de> Deserialize<'de> for W {
            fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<W, D::Error> {
                crate::input::object(d, "`wave`").map(W)
            }
        }
        Option::<W>::deserialize(d).map(|w| w.map(|w| w.0))
    }

    /// `bilge_keels`: null (none) or an object.
    pub fn bilge_keels<'de, D: Deserializer<'de>>(
        d: D,
    ) -> std::result::Result<Option<BilgeKeels>, D::Error> {
        struct K(BilgeKeels);
        impl<'de> Deserialize<'de> for K {
            fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<K, D::Error> {
                crate::input::object(d, "`bilge_keels`").map(K)
            }
        }
        Option::<K>::deserialize(d).map(|k| k.map(|k| k.0))
    }

    /// `sea_state`: null (no irregular sea) or an object.
    pub fn sea_state<'de, D: Deserializer<'de>>(
        d: D,
    ) -> std::result::Result<Option<SeaState>, D::Error> {
        struct S(SeaState);
        impl<'de> Deserialize<'de> for S {
            fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<S, D::Error> {
                crate::input::object(d, "`sea_state`").map(S)
            }
        }
        Option::<S>::deserialize(d).map(|s| s.map(|s| s.0))
    }
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            hull: "dtmb5415".into(),
            hull_spec: None,
            hull_lpp_m: None,
            hull_ap_x_m: None,
            mesh: MeshDensity::Coarse,
            mesh_stations: None,
            loading: Loading::default(),
            water: Water::default(),
            damping: Damping::default(),
            bilge_keels: None,
            wave: None,
            sea_state: None,
            speed_m_s: 0.0,
            heeling: HeelingSpec::default(),
            hydrodynamics: "strip".into(),
            radiation: crate::radiation::Radiation::Constant,
            duration_s: 150.0,
            initial_heel_deg: 0.0,
            solver: Solver::default(),
            criteria: CriteriaSpec::default(),
        }
    }
}

/// Mass properties (absent: from the hull file).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Loading {
    /// Displacement (t).
    pub displacement_t: Option<f64>,
    /// Even-keel draft (m) to take the displacement from when `displacement_t` is absent.
    pub draft_m: Option<f64>,
    /// Vertical centre of gravity above the baseline (m).
    pub kg_m: Option<f64>,
    /// Longitudinal centre of gravity from the aft perpendicular (m).
    pub lcg_m: Option<f64>,
    /// Roll radius of gyration in water, added inertia included (m).
    pub kxx_m: Option<f64>,
    /// Pitch radius of gyration in air (m).
    pub kyy_m: Option<f64>,
    /// Free-surface moment of the slack tanks (t·m): raises KG by FSM/Δ in every command.
    pub free_surface_moment_t_m: f64,
}

/// Water properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Water {
    /// Density (kg/m³).
    pub density_kg_m3: f64,
    /// Gravity (m/s²).
    pub gravity_m_s2: f64,
}

impl Default for Water {
    fn default() -> Self {
        Water {
            density_kg_m3: 1025.0,
            gravity_m_s2: 9.81,
        }
    }
}

/// Roll damping (absent: from the hull file).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Damping {
    /// Linear roll damping α (1/s): the term 2α I'x p.
    pub alpha_per_s: Option<f64>,
    /// Quadratic roll damping β (1/rad): the term β I'x |p| p.
    pub beta_per_rad: Option<f64>,
}

/// Bilge keels, one each side of the hull (m).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BilgeKeels {
    /// Length of each keel (m).
    pub length_m: f64,
    /// Breadth (height) of each keel, normal to the hull (m).
    pub breadth_m: f64,
    /// Distance from the roll axis (G) to the keel (m); `None`: at the 45° point of the
    /// midship bilge, as the ITTC procedure places it.
    pub distance_from_roll_axis_m: Option<f64>,
}

impl BilgeKeels {
    /// The core's keels.
    pub fn to_core(&self) -> crate::roll_damping::BilgeKeels {
        crate::roll_damping::BilgeKeels {
            length_m: self.length_m,
            breadth_m: self.breadth_m,
            distance_from_roll_axis_m: self.distance_from_roll_axis_m,
        }
    }
}

/// A regular wave.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Wave {
    /// Wave circular frequency (rad/s), Earth frame.
    pub omega_rad_s: f64,
    /// Crest-to-trough height (m); wins over `steepness`.
    pub height_m: Option<f64>,
    /// Steepness H/λ.
    pub steepness: Option<f64>,
    /// Heading (deg): 180 head sea, 0 following sea, 90 beam sea from starboard, any angle
    /// from −360 to 360 (`docs/conventions.md`).
    pub heading_deg: f64,
}

impl Default for Wave {
    fn default() -> Self {
        Wave {
            omega_rad_s: 0.6283,
            height_m: None,
            steepness: Some(0.02),
            heading_deg: 180.0,
        }
    }
}

impl Wave {
    /// Wave length λ = 2π g/ω² (m).
    pub fn length(&self, g: f64) -> f64 {
        crate::waves::wavelength(self.omega_rad_s, g)
    }

    /// Check the wave's fields (their `schema` ranges, the heading's included), and its
    /// steepness against the breaking limit under gravity `g` (m/s²).
    pub fn validate(&self, g: f64) -> Result<()> {
        schema::OMEGA.check(self.omega_rad_s)?;
        if let Some(h) = self.height_m {
            schema::HEIGHT.check(h)?;
        }
        if let Some(s) = self.steepness {
            schema::STEEPNESS.check(s)?;
        }
        if self.height_m.is_none() {
            // The steepness sets the height: hold it to the height's own range.
            let h = self.height(g);
            let most = schema::HEIGHT.max.map_or(f64::INFINITY, |b| b.value);
            if h > most {
                return Err(Error::field(
                    "wave.steepness",
                    self.steepness.unwrap_or(0.0),
                    format!(
                        "gives a wave {} m high at wave.omega_rad_s = {} (λ = {} m), above the {most} m that wave.height_m allows",
                        crate::error::shown_number(h),
                        crate::error::shown_number(self.omega_rad_s),
                        crate::error::shown_number(self.length(g))
                    ),
                ));
            }
        }
        let steep = self.height(g) / self.length(g);
        if steep > BREAKING_STEEPNESS {
            let (field, value) = match self.height_m {
                Some(h) => ("wave.height_m", h),
                None => ("wave.steepness", self.steepness.unwrap_or(0.0)),
            };
            return Err(Error::field(
                field,
                value,
                format!("gives steepness H/λ = {steep:.3}, above the breaking limit 1/7 ≈ 0.143"),
            ));
        }
        // Any heading in the schema's range: 180 head sea, 0 following, 90 beam sea from
        // starboard (`docs/conventions.md`); the oblique model is stated in the run's notes.
        schema::HEADING.check(self.heading_deg)?;
        Ok(())
    }

    /// Crest-to-trough height (m): `height_m`, else steepness·λ.
    pub fn height(&self, g: f64) -> f64 {
        match (self.height_m, self.steepness) {
            (Some(h), _) => h,
            (None, Some(s)) => s * self.length(g),
            (None, None) => 0.0,
        }
    }
}

/// The heeling moment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeelingSpec {
    /// Heeling lever (m); wins over the target angle. The moment is Δ g lever.
    pub lever_m: Option<f64>,
    /// Size the lever for this dynamic angle in still water (deg).
    pub target_dynamic_angle_deg: Option<f64>,
    /// `step` or `pulse`.
    pub shape: MomentShape,
    /// Where the crest is along the hull at the moment's onset, x/Lpp from the AP.
    pub crest_position: f64,
    /// Length of a pulse in natural roll periods.
    pub pulse_roll_periods: f64,
    /// Instead of a crest position: switch the moment on when the wave phase at G is this
    /// (deg; 0 = crest at G, 180 = trough at G, as for the paper's Table 2 series).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phase_at_g_deg: Option<f64>,
    /// The moment from a named cause (wind, a weight shifted, a crane lift, crowding, a
    /// moment in kN·m); wins over `lever_m` and the target angle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cause: Option<HeelingCause>,
}

impl HeelingSpec {
    /// Check the moment's fields against their `schema` ranges (the target angle only when it
    /// is used, without a lever).
    pub fn validate(&self) -> Result<()> {
        if let Some(lv) = self.lever_m {
            schema::LEVER.check(lv)?;
        }
        if let (None, Some(a)) = (self.lever_m, self.target_dynamic_angle_deg) {
            schema::TARGET_ANGLE.check(a)?;
        }
        schema::CREST.check(self.crest_position)?;
        schema::PULSE.check(self.pulse_roll_periods)?;
        if let Some(p) = self.phase_at_g_deg {
            schema::PHASE_AT_G.check(p)?;
        }
        if let Some(c) = &self.cause {
            c.validate()?;
        }
        if self.shape == MomentShape::Gust
            && self.cause.as_ref().map(|c| c.kind) != Some(CauseKind::Wind)
        {
            return Err(Error::field(
                "heeling.shape",
                "\"gust\"",
                "is the weather criterion's sequence: it needs heeling.cause.kind \"wind\"",
            ));
        }
        Ok(())
    }
}

impl Default for HeelingSpec {
    fn default() -> Self {
        HeelingSpec {
            lever_m: None,
            target_dynamic_angle_deg: Some(30.0),
            shape: MomentShape::Step,
            crest_position: 0.494,
            pulse_roll_periods: 2.0,
            phase_at_g_deg: None,
            cause: None,
        }
    }
}

/// What a heeling moment comes from (`heeling.cause.kind`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CauseKind {
    /// A moment in kN·m (`moment_kn_m`), constant over heel.
    #[default]
    Moment,
    /// The wind of the IS Code's weather criterion (2.3) on `criteria.windage_area_m2` at
    /// `criteria.windage_height_m`: steady lever lw1, the gust 1.5 lw1.
    Wind,
    /// A weight `weight_t` moved `transverse_m` across the ship: w d cos φ/Δ.
    WeightShift,
    /// A crane lifting `weight_t` from (`load_y_m`, `load_kg_m`) to hang from its boom head
    /// at `outreach_m` and `boom_head_height_m`: G moves across and rises.
    CraneLift,
    /// The passengers of `criteria.crowding_*` crowding to one side.
    Crowding,
}

/// A heeling moment from its cause: `kind` names it, and the fields that kind uses must be
/// given (the others must be absent).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeelingCause {
    /// The cause.
    pub kind: CauseKind,
    /// Moment (kN·m, positive heeling to starboard), for `moment`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moment_kn_m: Option<f64>,
    /// Weight moved or lifted (t), for `weight_shift` and `crane_lift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weight_t: Option<f64>,
    /// Distance the weight moves across (m, positive to starboard), for `weight_shift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub transverse_m: Option<f64>,
    /// Height of the load's centre above the baseline before the lift (m), `crane_lift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub load_kg_m: Option<f64>,
    /// Distance of the load's centre from the centreline before the lift (m, positive to
    /// starboard), for `crane_lift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub load_y_m: Option<f64>,
    /// Height of the boom head above the baseline (m), for `crane_lift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boom_head_height_m: Option<f64>,
    /// Outreach of the boom head from the centreline (m, positive to starboard), for
    /// `crane_lift`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outreach_m: Option<f64>,
}

impl HeelingCause {
    /// The fields of each kind, in the order of the schema.
    fn fields_of(kind: CauseKind) -> &'static [&'static str] {
        match kind {
            CauseKind::Moment => &["moment_kn_m"],
            CauseKind::Wind | CauseKind::Crowding => &[],
            CauseKind::WeightShift => &["weight_t", "transverse_m"],
            CauseKind::CraneLift => &[
                "weight_t",
                "load_kg_m",
                "load_y_m",
                "boom_head_height_m",
                "outreach_m",
            ],
        }
    }

    /// Check every given field against its range, that the kind's fields are all given and
    /// the others absent, naming the field.
    pub fn validate(&self) -> Result<()> {
        let given = [
            ("moment_kn_m", self.moment_kn_m, &schema::CAUSE_MOMENT),
            ("weight_t", self.weight_t, &schema::CAUSE_WEIGHT),
            ("transverse_m", self.transverse_m, &schema::CAUSE_TRANSVERSE),
            ("load_kg_m", self.load_kg_m, &schema::CAUSE_LOAD_KG),
            ("load_y_m", self.load_y_m, &schema::CAUSE_LOAD_Y),
            (
                "boom_head_height_m",
                self.boom_head_height_m,
                &schema::CAUSE_HEAD_HEIGHT,
            ),
            ("outreach_m", self.outreach_m, &schema::CAUSE_OUTREACH),
        ];
        for (_, v, spec) in &given {
            v.map_or(Ok(()), |v| spec.check(v))?;
        }
        let wanted = Self::fields_of(self.kind);
        let kind = serde_json::to_value(self.kind).unwrap_or_default();
        for (name, v, _) in given {
            match (v, wanted.contains(&name)) {
                (Some(_), true) => {}
                (None, true) => {
                    return Err(Error::field(
                        &format!("heeling.cause.{name}"),
                        "null",
                        format!("must be given for the cause {kind}"),
                    ))
                }
                (Some(v), false) => {
                    return Err(Error::field(
                        &format!("heeling.cause.{name}"),
                        v,
                        format!(
                            "is not used by the cause {kind} (it takes {})",
                            if wanted.is_empty() {
                                "no field of its own".to_string()
                            } else {
                                wanted.join(", ")
                            }
                        ),
                    ))
                }
                (None, false) => {}
            }
        }
        Ok(())
    }
}

/// What an officer knows of the ship beyond the hull and its loading: the inputs of the
/// rules' verdicts (`heelwave criteria`) and of the wind and crowding causes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CriteriaSpec {
    /// Heel at which openings that cannot be closed weathertight immerse (deg).
    pub downflooding_angle_deg: Option<f64>,
    /// Projected lateral area above the waterline (m²).
    pub windage_area_m2: Option<f64>,
    /// Height of the centre of that area above the waterline (m).
    pub windage_height_m: Option<f64>,
    /// Depth of the centre of the underwater lateral area (m); `None`: half the mean draught.
    pub underwater_lateral_centre_depth_m: Option<f64>,
    /// Total area of the bilge keels (m²).
    pub bilge_keel_area_m2: f64,
    /// A sharp-bilged hull (a box, a hard chine).
    pub sharp_bilge: bool,
    /// Service speed (m/s), for the applicability of the pure-loss check.
    pub service_speed_m_s: Option<f64>,
    /// Draught of the full-load condition (m), for the Level 1 simplified formulas.
    pub full_load_draught_m: Option<f64>,
    /// A passenger ship: evaluate the crowding heel of 3.1.
    pub passenger_ship: bool,
    /// Passengers crowding to one side.
    pub crowding_persons: Option<f64>,
    /// Mass of each (kg).
    pub crowding_mass_per_person_kg: f64,
    /// Distance their common centre moves towards the side (m).
    pub crowding_shift_m: Option<f64>,
    /// Run the Level 1 checks of the second generation criteria.
    pub second_generation: bool,
}

impl Default for CriteriaSpec {
    fn default() -> Self {
        CriteriaSpec {
            downflooding_angle_deg: None,
            windage_area_m2: None,
            windage_height_m: None,
            underwater_lateral_centre_depth_m: None,
            bilge_keel_area_m2: 0.0,
            sharp_bilge: false,
            service_speed_m_s: None,
            full_load_draught_m: None,
            passenger_ship: false,
            crowding_persons: None,
            crowding_mass_per_person_kg: crate::criteria::is_code::PASSENGER_MASS_KG,
            crowding_shift_m: None,
            second_generation: true,
        }
    }
}

impl CriteriaSpec {
    /// Check every field against its `schema` range, and the pairs that go together.
    pub fn validate(&self) -> Result<()> {
        for (spec, v) in [
            (&schema::DOWNFLOODING, self.downflooding_angle_deg),
            (&schema::WINDAGE_AREA, self.windage_area_m2),
            (&schema::WINDAGE_HEIGHT, self.windage_height_m),
            (
                &schema::UNDERWATER_DEPTH,
                self.underwater_lateral_centre_depth_m,
            ),
            (&schema::BILGE_KEEL, Some(self.bilge_keel_area_m2)),
            (&schema::SERVICE_SPEED, self.service_speed_m_s),
            (&schema::FULL_LOAD_DRAUGHT, self.full_load_draught_m),
            (&schema::CROWDING_PERSONS, self.crowding_persons),
            (
                &schema::CROWDING_MASS,
                Some(self.crowding_mass_per_person_kg),
            ),
            (&schema::CROWDING_SHIFT, self.crowding_shift_m),
        ] {
            v.map_or(Ok(()), |v| spec.check(v))?;
        }
        if self.windage_area_m2.is_some() != self.windage_height_m.is_some() {
            let (field, given) = if self.windage_area_m2.is_some() {
                ("criteria.windage_height_m", "criteria.windage_area_m2")
            } else {
                ("criteria.windage_area_m2", "criteria.windage_height_m")
            };
            return Err(Error::field(
                field,
                "null",
                format!("must be given with {given}: the wind lever needs the windage area and the height of its centre above the waterline"),
            ));
        }
        if self.passenger_ship {
            for (field, v) in [
                ("criteria.crowding_persons", self.crowding_persons),
                ("criteria.crowding_shift_m", self.crowding_shift_m),
            ] {
                if v.is_none() {
                    return Err(Error::field(
                        field,
                        "null",
                        "must be given for a passenger ship (criteria.passenger_ship): the crowding heel of 3.1 needs the persons and how far they move",
                    ));
                }
            }
        }
        Ok(())
    }

    /// The crowding of the passengers, when both their number and shift are given.
    pub fn crowding(&self) -> Option<crate::criteria::is_code::Crowding> {
        Some(crate::criteria::is_code::Crowding {
            persons: self.crowding_persons?,
            mass_per_person_kg: self.crowding_mass_per_person_kg,
            transverse_shift_m: self.crowding_shift_m?,
        })
    }

    /// The core's officer inputs, with the free-surface moment `fsm_t_m` (t·m).
    pub fn officer_inputs(&self, fsm_t_m: f64) -> crate::criteria::OfficerInputs {
        crate::criteria::OfficerInputs {
            free_surface_moment_t_m: fsm_t_m,
            downflooding_angle_deg: self.downflooding_angle_deg,
            windage_area_m2: self.windage_area_m2,
            windage_centroid_above_waterline_m: self.windage_height_m,
            underwater_lateral_centre_depth_m: self.underwater_lateral_centre_depth_m,
            bilge_keel_area_m2: self.bilge_keel_area_m2,
            sharp_bilge: self.sharp_bilge,
            service_speed_m_s: self.service_speed_m_s,
            full_load_draught_m: self.full_load_draught_m,
            passenger_crowding: if self.passenger_ship {
                self.crowding()
            } else {
                None
            },
            passenger_ship: self.passenger_ship,
            second_generation: self.second_generation,
        }
    }
}

/// Integrator tolerances. Defaults rtol 1e-4, atol 1e-6 from the convergence study of the
/// README (`cargo run --release --example tolerances`): in four paper cases the dynamic angle
/// moves by at most 0.004° from rtol 1e-8, for 0.4 of the work of rtol 1e-6.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Solver {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            rtol: 1e-4,
            atol: 1e-6,
        }
    }
}

impl Scenario {
    /// Parse a scenario from JSON text, refusing unknown fields, wrong types and a document
    /// or group that is not an object (a positional array); a leading byte-order mark is
    /// skipped. Messages quote the user's text cleaned and cut (`error::quoted_user_text`).
    pub fn from_json(text: &str) -> Result<Scenario> {
        let text = crate::input::strip_bom(text);
        let text = if text.trim().is_empty() { "{}" } else { text };
        if !text.trim_start().starts_with('{') {
            let first: String = text.trim_start().chars().take(1).collect();
            return Err(Error::scenario(&format!(
                "must be a JSON object `{{\"field\": value, …}}`, not a document starting with `{first}`"
            )));
        }
        let s: Scenario = serde_json::from_str(text)
            .map_err(|e| Error::scenario(&crate::input::serde_json_words(text, &e)))?;
        Ok(s)
    }

    /// Every field of the schema with its default (`schema::FIELDS` with the values of
    /// `Scenario::default()`, and of `Wave::default()` for the fields of `wave`): what the
    /// page builds its form, links and checks from.
    pub fn schema() -> Vec<schema::Field> {
        let scenario = serde_json::to_value(Scenario::default()).unwrap_or_default();
        let wave = serde_json::to_value(Wave::default()).unwrap_or_default();
        let sea = serde_json::to_value(SeaState::default()).unwrap_or_default();
        schema::FIELDS
            .iter()
            .map(|spec| {
                let default = match (
                    spec.path.strip_prefix("wave."),
                    spec.path.strip_prefix("sea_state."),
                ) {
                    (Some(rest), _) => value_at(&wave, rest),
                    (_, Some(rest)) => value_at(&sea, rest),
                    _ => value_at(&scenario, spec.path),
                };
                let choices = if spec.path == schema::HULL.path {
                    // The built-in hulls and the hull from dimensions (`hull_spec`).
                    let mut names = crate::hull::builtin_names().to_vec();
                    names.push(HULL_FROM_DIMENSIONS);
                    names
                } else {
                    spec.choices.to_vec()
                };
                let items = if spec.kind == schema::Kind::List {
                    list_items(spec.path)
                } else {
                    Vec::new()
                };
                schema::Field {
                    spec: *spec,
                    choices,
                    default,
                    items,
                }
            })
            .collect()
    }

    /// Check every field against its physical range, the ranges of `schema` (the
    /// hull-dependent checks, such as displacement against capacity and KG against the deck,
    /// happen when the scenario is resolved: `resolve`).
    pub fn validate(&self) -> Result<()> {
        let l = &self.loading;
        for (spec, v) in [
            (&schema::MESH_STATIONS, self.mesh_stations.map(f64::from)),
            (&schema::DISPLACEMENT, l.displacement_t),
            (&schema::DRAFT, l.draft_m),
            (&schema::KG, l.kg_m),
            (&schema::LCG, l.lcg_m),
            (&schema::KXX, l.kxx_m),
            (&schema::KYY, l.kyy_m),
            (&schema::DENSITY, Some(self.water.density_kg_m3)),
            (&schema::GRAVITY, Some(self.water.gravity_m_s2)),
            (&schema::ALPHA, self.damping.alpha_per_s),
            (&schema::BETA, self.damping.beta_per_rad),
            (
                &schema::BILGE_KEEL_LENGTH,
                self.bilge_keels.as_ref().map(|k| k.length_m),
            ),
            (
                &schema::BILGE_KEEL_BREADTH,
                self.bilge_keels.as_ref().map(|k| k.breadth_m),
            ),
            (
                &schema::BILGE_KEEL_DISTANCE,
                self.bilge_keels
                    .as_ref()
                    .and_then(|k| k.distance_from_roll_axis_m),
            ),
            (&schema::FREE_SURFACE, Some(l.free_surface_moment_t_m)),
            (&schema::HULL_LPP, self.hull_lpp_m),
            (&schema::HULL_AP, self.hull_ap_x_m),
        ] {
            v.map_or(Ok(()), |v| spec.check(v))?;
        }
        if let Some(w) = &self.wave {
            w.validate(self.water.gravity_m_s2)?;
        }
        if let Some(sea) = &self.sea_state {
            sea.validate()?;
        }
        schema::SPEED.check(self.speed_m_s)?;
        self.heeling.validate()?;
        schema::DURATION.check(self.duration_s)?;
        schema::INITIAL_HEEL.check(self.initial_heel_deg)?;
        schema::RTOL.check(self.solver.rtol)?;
        schema::ATOL.check(self.solver.atol)?;
        self.criteria.validate()?;
        match (&self.hull_spec, self.hull == HULL_FROM_DIMENSIONS) {
            (Some(spec), true) => {
                for (f, v) in [
                    (&schema::SPEC_LPP, Some(spec.lpp_m)),
                    (&schema::SPEC_BEAM, Some(spec.beam_m)),
                    (&schema::SPEC_DRAFT, Some(spec.draft_m)),
                    (&schema::SPEC_DEPTH, Some(spec.depth_m)),
                    (&schema::SPEC_CB, spec.block_coefficient),
                    (&schema::SPEC_DISPLACEMENT, spec.displacement_t),
                    (&schema::SPEC_CM, spec.midship_coefficient),
                    (&schema::SPEC_PMB, Some(spec.parallel_middle_body)),
                    (&schema::SPEC_DENSITY, Some(spec.density_kg_m3)),
                ] {
                    v.map_or(Ok(()), |v| f.check(v))?;
                }
                spec.validate()?
            }
            (None, true) => {
                return Err(Error::field(
                    "hull_spec",
                    "null",
                    "must be given with hull \"dimensions\": Lpp, B, T, depth and CB or the displacement",
                ))
            }
            (Some(_), false) => {
                return Err(Error::field(
                    "hull_spec",
                    "{…}",
                    format!(
                        "is used only with hull \"dimensions\" (the hull is {})",
                        crate::error::user_text(&self.hull)
                    ),
                ))
            }
            (None, false) => {}
        }
        if self.heeling.cause.as_ref().map(|c| c.kind) == Some(CauseKind::Wind)
            && self.criteria.windage_area_m2.is_none()
        {
            return Err(Error::field(
                "criteria.windage_area_m2",
                "null",
                "must be given for the wind cause (heeling.cause.kind \"wind\"), with criteria.windage_height_m",
            ));
        }
        if self.heeling.cause.as_ref().map(|c| c.kind) == Some(CauseKind::Crowding)
            && self.criteria.crowding().is_none()
        {
            return Err(Error::field(
                "criteria.crowding_persons",
                format!("{:?}", self.criteria.crowding_persons),
                "the crowding cause needs criteria.crowding_persons and criteria.crowding_shift_m",
            ));
        }
        if self.hydrodynamics.is_empty() {
            return Err(Error::field(
                "hydrodynamics",
                "\"\"",
                "must be `strip`, `none` or a path to WAMIT-format results",
            ));
        }
        // After every field's own range, so that a message names the field that is out.
        if self.sea_state.is_some() && self.wave.is_some() {
            return Err(Error::field(
                "sea_state",
                "{…}",
                "give either a regular `wave` or an irregular `sea_state`, not both",
            ));
        }
        Ok(())
    }
}

/// The fields of one entry of the list field at `path`, as `Scenario::schema` exports them
/// in its `items`: paths relative to the entry, defaults from serde's (null where the entry
/// must give the field).
fn list_items(path: &str) -> Vec<schema::Field> {
    if path != schema::SEA_COMPONENTS.path {
        return Vec::new();
    }
    // The entry with only what it must give: what serde fills in is the default.
    let given = serde_json::json!({"amplitude_m": 0.0, "omega_rad_s": 1.0});
    let filled = serde_json::from_value::<crate::sea_state::Component>(given.clone())
        .ok()
        .and_then(|c| serde_json::to_value(c).ok())
        .unwrap_or_default();
    schema::SEA_COMPONENT_FIELDS
        .iter()
        .map(|item| {
            let name = item
                .path
                .rsplit_once("[].")
                .map_or(item.path, |(_, name)| name);
            let default = if given.get(name).is_some() {
                serde_json::Value::Null
            } else {
                value_at(&filled, name)
            };
            schema::Field {
                spec: schema::FieldSpec {
                    path: name,
                    ..*item
                },
                choices: Vec::new(),
                default,
                items: Vec::new(),
            }
        })
        .collect()
}

/// The value at a dotted path of a JSON document (null where absent).
fn value_at(doc: &serde_json::Value, path: &str) -> serde_json::Value {
    path.split('.')
        .try_fold(doc, |v, key| v.get(key))
        .cloned()
        .unwrap_or(serde_json::Value::Null)
}

#[cfg(test)]
mod schema_tests {
    use super::*;
    use crate::schema::{Kind, FIELDS};
    use std::collections::BTreeSet;

    /// A scenario with every optional field set.
    fn full() -> Scenario {
        Scenario::from_json(
            r#"{"hull":"dimensions",
                "hull_spec":{"lpp_m":100,"beam_m":16,"draft_m":6.4,"depth_m":9,"block_coefficient":0.8,
                             "displacement_t":8400,"midship_coefficient":0.99,"parallel_middle_body":0.3,
                             "form":"parametric","density_kg_m3":1025},
                "hull_lpp_m":100,"hull_ap_x_m":0,"mesh_stations":41,
                "loading":{"displacement_t":8635,"draft_m":6.2,"kg_m":7.5,"lcg_m":70,"kxx_m":6.9,"kyy_m":36.8,
                           "free_surface_moment_t_m":100},
                "damping":{"alpha_per_s":0.01,"beta_per_rad":0.1},
                "bilge_keels":{"length_m":40,"breadth_m":0.4,"distance_from_roll_axis_m":8},
                "wave":{"omega_rad_s":0.6,"height_m":2,"steepness":0.02,"heading_deg":0},
                "heeling":{"lever_m":0.5,"target_dynamic_angle_deg":30,"phase_at_g_deg":180,
                           "cause":{"kind":"crane_lift","moment_kn_m":1,"weight_t":50,"transverse_m":5,
                                    "load_kg_m":8,"load_y_m":0,"boom_head_height_m":25,"outreach_m":12}},
                "criteria":{"downflooding_angle_deg":45,"windage_area_m2":1200,"windage_height_m":6,
                            "underwater_lateral_centre_depth_m":3,"service_speed_m_s":15,
                            "full_load_draught_m":6.2,"crowding_persons":300,"crowding_shift_m":5},
                "sea_state":{"tz_s":8,"omega_min_rad_s":0.3,"omega_max_rad_s":2,"components":[{"amplitude_m":1,"omega_rad_s":0.5}]}}"#,
        )
        .unwrap()
    }

    /// Paths of the leaves of a JSON document, and of the objects that are null in `empty`
    /// (the groups that may be absent as a whole).
    fn paths(
        v: &serde_json::Value,
        empty: &serde_json::Value,
        at: &str,
        out: &mut BTreeSet<String>,
    ) {
        match v {
            serde_json::Value::Object(m) => {
                if !at.is_empty() && empty.is_null() {
                    out.insert(at.to_string());
                }
                for (k, child) in m {
                    let p = if at.is_empty() {
                        k.clone()
                    } else {
                        format!("{at}.{k}")
                    };
                    paths(
                        child,
                        empty.get(k).unwrap_or(&serde_json::Value::Null),
                        &p,
                        out,
                    );
                }
            }
            _ => {
                out.insert(at.to_string());
            }
        }
    }

    #[test]
    fn every_scenario_field_is_in_the_schema_and_back() {
        let s = full();
        for (name, v) in [
            ("displacement", s.loading.displacement_t),
            ("alpha", s.damping.alpha_per_s),
            ("height", s.wave.as_ref().and_then(|w| w.height_m)),
            ("phase", s.heeling.phase_at_g_deg),
        ] {
            assert!(v.is_some(), "{name} not set in the full scenario");
        }
        let mut walked = BTreeSet::new();
        let empty = serde_json::to_value(Scenario::default()).unwrap();
        paths(&serde_json::to_value(&s).unwrap(), &empty, "", &mut walked);
        let listed: BTreeSet<String> = FIELDS.iter().map(|f| f.path.to_string()).collect();
        assert_eq!(listed.len(), FIELDS.len(), "a path is listed twice");
        let missing: Vec<_> = walked.difference(&listed).collect();
        let extra: Vec<_> = listed.difference(&walked).collect();
        assert!(
            missing.is_empty(),
            "scenario fields not in the schema: {missing:?}"
        );
        assert!(
            extra.is_empty(),
            "schema fields not in the scenario: {extra:?}"
        );
    }

    #[test]
    fn defaults_come_from_the_default_scenario() {
        let f = Scenario::schema();
        let get = |p: &str| f.iter().find(|x| x.spec.path == p).unwrap().default.clone();
        assert_eq!(get("heeling.crest_position"), serde_json::json!(0.494));
        assert_eq!(
            get("heeling.target_dynamic_angle_deg"),
            serde_json::json!(30.0)
        );
        assert_eq!(get("heeling.pulse_roll_periods"), serde_json::json!(2.0));
        assert_eq!(get("wave.steepness"), serde_json::json!(0.02));
        assert_eq!(get("wave"), serde_json::Value::Null);
        assert_eq!(get("heeling.phase_at_g_deg"), serde_json::Value::Null);
        assert_eq!(get("hull"), serde_json::json!("dtmb5415"));
        assert!(f[0].choices.contains(&"box_barge"));
    }

    #[test]
    fn a_list_exports_the_fields_of_its_entries() {
        let f = Scenario::schema();
        let list = f
            .iter()
            .find(|x| x.spec.path == "sea_state.components")
            .unwrap();
        let items: Vec<_> = list
            .items
            .iter()
            .map(|i| (i.spec.path, i.spec.unit, i.default.clone()))
            .collect();
        assert_eq!(
            items,
            [
                ("amplitude_m", "m", serde_json::Value::Null),
                ("omega_rad_s", "rad/s", serde_json::Value::Null),
                ("phase_deg", "deg", serde_json::json!(0.0)),
            ]
        );
        // The entries' ranges are the ones the check of a scenario uses.
        assert_eq!(list.items[0].spec.max, crate::schema::SEA_AMPLITUDE.max);
        assert!(f
            .iter()
            .filter(|x| x.spec.kind != Kind::List)
            .all(|x| x.items.is_empty()));
        let json = serde_json::to_value(list).unwrap();
        assert_eq!(json["items"][1]["path"], "omega_rad_s");
        assert!(serde_json::to_value(&f[0]).unwrap().get("items").is_none());
    }

    #[test]
    fn every_default_lies_in_its_range_and_the_ends_are_checked() {
        for f in Scenario::schema() {
            let spec = f.spec;
            if let Some(v) = f.default.as_f64() {
                spec.check(v).unwrap();
            }
            if let Some(lo) = spec.min {
                assert_eq!(spec.check(lo.value).is_err(), lo.exclusive, "{}", spec.path);
                assert!(spec
                    .check(lo.value - 1e-3 * lo.value.abs().max(1e-9))
                    .is_err());
            }
            if let Some(hi) = spec.max {
                assert_eq!(spec.check(hi.value).is_err(), hi.exclusive, "{}", spec.path);
                assert!(spec
                    .check(hi.value + 1e-3 * hi.value.abs().max(1e-9))
                    .is_err());
            }
            assert!(spec.kind != Kind::Number || spec.check(f64::NAN).is_err());
        }
    }
}
