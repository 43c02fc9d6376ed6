//! The scenario's fields described once, for the checks, the page and the docs: for every
//! field its JSON path (`heeling.phase_at_g_deg`), kind, unit, range, whether it may be
//! absent, its choices and a one-line description ([`FieldSpec`], one `const` per field, all
//! in [`FIELDS`]). [`Scenario::validate`](crate::scenario::Scenario::validate) checks the
//! numbers against exactly these ranges ([`FieldSpec::check`]);
//! [`Scenario::schema`](crate::scenario::Scenario::schema) adds each field's default and the
//! WebAssembly door exports the list (`schema()`), so the page builds its form, its links and
//! its checks from it instead of a copy. A test (in `scenario`) walks a scenario with every
//! field set and holds the list to it both ways.
//! Depends on: serde, serde_json (the defaults' type), `error`.

use crate::{Error, Result};
use serde::Serialize;

/// What a field holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A number in the field's unit.
    Number,
    /// Free text (a hull name, path or file contents; a hydrodynamics choice or path).
    Text,
    /// One of the field's `choices`.
    Choice,
    /// A group of fields that may be absent as a whole (`wave`: still water without it).
    Object,
    /// A list of objects (`sea_state.components`); its entries' fields are in the
    /// description and, as fields of their own, in the exported field's `items`.
    List,
    /// `true` or `false`.
    Boolean,
}

/// One end of a number's range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bound {
    /// The limit, in the field's unit.
    pub value: f64,
    /// Whether the limit itself is outside the range.
    pub exclusive: bool,
}

impl Bound {
    /// A limit that belongs to the range.
    pub const fn at(value: f64) -> Bound {
        Bound {
            value,
            exclusive: false,
        }
    }

    /// A limit that does not belong to the range.
    pub const fn beyond(value: f64) -> Bound {
        Bound {
            value,
            exclusive: true,
        }
    }
}

/// The description of one scenario field.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FieldSpec {
    /// Dotted JSON path, e.g. `loading.kg_m`.
    pub path: &'static str,
    /// What it holds.
    pub kind: Kind,
    /// Unit of a number (SI, degrees at the edges; `""` for a pure number).
    pub unit: &'static str,
    /// Smallest allowed value of a number.
    pub min: Option<Bound>,
    /// Largest allowed value of a number.
    pub max: Option<Bound>,
    /// Whether it may be null or absent (then the hull file's value, an assumption, or not
    /// used: the description says which).
    pub optional: bool,
    /// The allowed values of a choice (empty otherwise; the hull's are the built-in names,
    /// besides any hull file); exported as [`Field::choices`].
    #[serde(skip)]
    pub choices: &'static [&'static str],
    /// One line for the user.
    pub description: &'static str,
}

const fn number(
    path: &'static str,
    unit: &'static str,
    min: Bound,
    max: Bound,
    optional: bool,
    description: &'static str,
) -> FieldSpec {
    FieldSpec {
        path,
        kind: Kind::Number,
        unit,
        min: Some(min),
        max: Some(max),
        optional,
        choices: &[],
        description,
    }
}

const fn other(
    path: &'static str,
    kind: Kind,
    optional: bool,
    choices: &'static [&'static str],
    description: &'static str,
) -> FieldSpec {
    FieldSpec {
        path,
        kind,
        unit: "",
        min: None,
        max: None,
        optional,
        choices,
        description,
    }
}

/// `hull`.
pub const HULL: FieldSpec = other(
    "hull",
    Kind::Text,
    false,
    &[],
    "built-in hull name, or a path (command line) or the contents (page) of an STL, GDF or .hull.json file",
);
/// `mesh`.
pub const MESH: FieldSpec = other(
    "mesh",
    Kind::Choice,
    false,
    &["coarse", "medium", "fine"],
    "panel density of a hull given by sections: coarse for the time domain, medium, fine",
);
/// `mesh_stations`.
pub const MESH_STATIONS: FieldSpec = number(
    "mesh_stations",
    "",
    Bound::at(MESH_STATIONS_MIN as f64),
    Bound::at(MESH_STATIONS_MAX as f64),
    true,
    "an imported mesh (STL, GDF) only: cut it into this many transverse sections and panel them at the `mesh` density, a time-domain mesh of that density (the hull's notes give its panels); absent: the mesh as it is",
);
/// Fewest sections `mesh_stations` may cut (a whole number).
pub const MESH_STATIONS_MIN: u32 = 5;
/// Most sections `mesh_stations` may cut (the fine density panels 161 stations).
pub const MESH_STATIONS_MAX: u32 = 401;
/// `loading.displacement_t`.
pub const DISPLACEMENT: FieldSpec = number(
    "loading.displacement_t",
    "t",
    Bound::beyond(0.0),
    Bound::at(1e7),
    true,
    "displacement; absent: from loading.draft_m, else the hull file's, else an even-keel draft of 40 % of the hull's height",
);
/// `loading.draft_m`.
pub const DRAFT: FieldSpec = number(
    "loading.draft_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(100.0),
    true,
    "even-keel draft to take the displacement from when loading.displacement_t is absent",
);
/// `loading.kg_m`.
pub const KG: FieldSpec = number(
    "loading.kg_m",
    "m",
    Bound::at(-100.0),
    Bound::at(200.0),
    true,
    "vertical centre of gravity above the baseline; absent: the hull file's, else half the hull's height",
);
/// `loading.lcg_m`.
pub const LCG: FieldSpec = number(
    "loading.lcg_m",
    "m",
    Bound::at(-1000.0),
    Bound::at(2000.0),
    true,
    "longitudinal centre of gravity from the aft perpendicular; absent: the hull file's, else the volume centroid",
);
/// `loading.kxx_m`.
pub const KXX: FieldSpec = number(
    "loading.kxx_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(200.0),
    true,
    "roll radius of gyration in water, added inertia included; absent: the hull file's, else 0.4 B",
);
/// `loading.kyy_m`.
pub const KYY: FieldSpec = number(
    "loading.kyy_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(1000.0),
    true,
    "pitch radius of gyration in air; absent: the hull file's, else 0.25 Lpp",
);
/// `water.density_kg_m3`.
pub const DENSITY: FieldSpec = number(
    "water.density_kg_m3",
    "kg/m³",
    Bound::at(500.0),
    Bound::at(2000.0),
    false,
    "water density",
);
/// `water.gravity_m_s2`.
pub const GRAVITY: FieldSpec = number(
    "water.gravity_m_s2",
    "m/s²",
    Bound::at(1.0),
    Bound::at(30.0),
    false,
    "acceleration of gravity",
);
/// `damping.alpha_per_s`.
pub const ALPHA: FieldSpec = number(
    "damping.alpha_per_s",
    "1/s",
    Bound::at(0.0),
    Bound::at(10.0),
    true,
    "linear roll damping α, the term 2α I'x φ̇; absent: the hull file's, else Ikeda's estimate from the hull form",
);
/// `damping.beta_per_rad`.
pub const BETA: FieldSpec = number(
    "damping.beta_per_rad",
    "1/rad",
    Bound::at(0.0),
    Bound::at(100.0),
    true,
    "quadratic roll damping β, the term β I'x |φ̇| φ̇; absent: the hull file's, else Ikeda's estimate from the hull form",
);
/// `bilge_keels`.
pub const BILGE_KEELS: FieldSpec = other(
    "bilge_keels",
    Kind::Object,
    true,
    &[],
    "bilge keels, one each side: in the roll damping (Ikeda) and, as their area 2 × length × breadth, in the criteria; absent or null: none",
);
/// `bilge_keels.length_m`.
pub const BILGE_KEEL_LENGTH: FieldSpec = number(
    "bilge_keels.length_m",
    "m",
    Bound::at(0.0),
    Bound::at(1000.0),
    false,
    "length of each bilge keel",
);
/// `bilge_keels.breadth_m`.
pub const BILGE_KEEL_BREADTH: FieldSpec = number(
    "bilge_keels.breadth_m",
    "m",
    Bound::at(0.0),
    Bound::at(10.0),
    false,
    "breadth (height) of each bilge keel, normal to the hull",
);
/// `bilge_keels.distance_from_roll_axis_m`.
pub const BILGE_KEEL_DISTANCE: FieldSpec = number(
    "bilge_keels.distance_from_roll_axis_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(100.0),
    true,
    "distance from the roll axis (G) to the bilge keel; absent: the 45° point of the midship bilge (ITTC 7.5-02-07-04.5)",
);
/// `wave`.
pub const WAVE: FieldSpec = other(
    "wave",
    Kind::Object,
    true,
    &[],
    "the regular wave; absent or null: still water",
);
/// `wave.omega_rad_s`.
pub const OMEGA: FieldSpec = number(
    "wave.omega_rad_s",
    "rad/s",
    Bound::beyond(0.0),
    Bound::at(10.0),
    false,
    "wave circular frequency in the Earth frame",
);
/// `wave.height_m`.
pub const HEIGHT: FieldSpec = number(
    "wave.height_m",
    "m",
    Bound::at(0.0),
    Bound::at(100.0),
    true,
    "crest-to-trough height; wins over wave.steepness (H/λ at most 1/7, the breaking limit)",
);
/// `wave.steepness`.
pub const STEEPNESS: FieldSpec = number(
    "wave.steepness",
    "",
    Bound::at(0.0),
    Bound::at(1.0),
    true,
    "steepness H/λ when wave.height_m is absent (at most 1/7, the breaking limit)",
);
/// `wave.heading_deg`.
pub const HEADING: FieldSpec = number(
    "wave.heading_deg",
    "deg",
    Bound::at(-360.0),
    Bound::at(360.0),
    false,
    "direction the waves travel towards, from the ship's course: 180 head sea, 0 following sea, 90 beam sea from starboard, −90 (or 270) from port; sway and yaw are restrained",
);
/// `sea_state`.
pub const SEA_STATE: FieldSpec = other(
    "sea_state",
    Kind::Object,
    true,
    &[],
    "a long-crested irregular head or following sea (instead of `wave`); absent or null: the regular wave, or still water",
);
/// `sea_state.spectrum`.
pub const SEA_SPECTRUM: FieldSpec = other(
    "sea_state.spectrum",
    Kind::Choice,
    false,
    &["jonswap", "ittc", "components"],
    "jonswap (γ, σa, σb), ittc (Bretschneider, two-parameter Pierson–Moskowitz), or the explicit sea_state.components",
);
/// `sea_state.hs_m`.
pub const HS: FieldSpec = number(
    "sea_state.hs_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(30.0),
    false,
    "significant wave height Hs = 4√m0 of the spectrum (the discretised sea has exactly this Hs)",
);
/// `sea_state.tp_s`.
pub const TP: FieldSpec = number(
    "sea_state.tp_s",
    "s",
    Bound::at(1.0),
    Bound::at(40.0),
    true,
    "peak period Tp; wins over sea_state.tz_s",
);
/// `sea_state.tz_s`.
pub const TZ: FieldSpec = number(
    "sea_state.tz_s",
    "s",
    Bound::at(1.0),
    Bound::at(30.0),
    true,
    "mean zero-upcrossing period Tz when sea_state.tp_s is null (Tp from the spectrum's exact moment ratio)",
);
/// `sea_state.gamma`.
pub const GAMMA: FieldSpec = number(
    "sea_state.gamma",
    "",
    Bound::at(1.0),
    Bound::at(20.0),
    false,
    "JONSWAP peak enhancement γ (1: Pierson–Moskowitz; 3.3 the JONSWAP mean)",
);
/// `sea_state.sigma_a`.
pub const SIGMA_A: FieldSpec = number(
    "sea_state.sigma_a",
    "",
    Bound::at(0.01),
    Bound::at(0.5),
    false,
    "JONSWAP spectral width below the peak σa (0.07 in JONSWAP)",
);
/// `sea_state.sigma_b`.
pub const SIGMA_B: FieldSpec = number(
    "sea_state.sigma_b",
    "",
    Bound::at(0.01),
    Bound::at(0.5),
    false,
    "JONSWAP spectral width above the peak σb (0.09 in JONSWAP)",
);
/// `sea_state.components`.
pub const SEA_COMPONENTS: FieldSpec = other(
    "sea_state.components",
    Kind::List,
    false,
    &[],
    "explicit components for spectrum `components`: a list of {amplitude_m (m, 0 to 50), omega_rad_s (rad/s, above 0, at most 10), phase_deg (deg, default 0)}, each ζ = a cos(k X cos μ − ω t + ε)",
);
/// An explicit component's `amplitude_m` (checked for each entry of `sea_state.components`).
pub const SEA_AMPLITUDE: FieldSpec = number(
    "sea_state.components[].amplitude_m",
    "m",
    Bound::at(0.0),
    Bound::at(50.0),
    false,
    "amplitude of an explicit component",
);
/// An explicit component's `omega_rad_s`.
pub const SEA_OMEGA: FieldSpec = number(
    "sea_state.components[].omega_rad_s",
    "rad/s",
    Bound::beyond(0.0),
    Bound::at(10.0),
    false,
    "frequency of an explicit component",
);
/// An explicit component's `phase_deg`.
pub const SEA_PHASE: FieldSpec = number(
    "sea_state.components[].phase_deg",
    "deg",
    Bound::at(-360.0),
    Bound::at(360.0),
    false,
    "phase of an explicit component",
);
/// The fields of one entry of `sea_state.components`, in the order of the schema.
pub const SEA_COMPONENT_FIELDS: &[FieldSpec] = &[SEA_AMPLITUDE, SEA_OMEGA, SEA_PHASE];
/// `sea_state.component_count`.
pub const COMPONENT_COUNT: FieldSpec = number(
    "sea_state.component_count",
    "",
    Bound::at(1.0),
    Bound::at(2000.0),
    false,
    "number of components of the spectrum's discretisation (octaves of wave number, evenly spaced in each: the record does not repeat; docs/model.md)",
);
/// `sea_state.omega_min_rad_s`.
pub const OMEGA_MIN: FieldSpec = number(
    "sea_state.omega_min_rad_s",
    "rad/s",
    Bound::beyond(0.0),
    Bound::at(10.0),
    true,
    "lowest frequency of the discretised band; null: the spectrum's 0.1 % energy point",
);
/// `sea_state.omega_max_rad_s`.
pub const OMEGA_MAX: FieldSpec = number(
    "sea_state.omega_max_rad_s",
    "rad/s",
    Bound::beyond(0.0),
    Bound::at(10.0),
    true,
    "highest frequency of the discretised band; null: the spectrum's 99 % energy point",
);
/// `sea_state.seed`.
pub const SEED: FieldSpec = number(
    "sea_state.seed",
    "",
    Bound::at(0.0),
    Bound::at(9007199254740991.0),
    false,
    "seed of the random phases (ChaCha8: the same seed gives the same sea natively and in the page)",
);
/// `sea_state.heading_deg`.
pub const SEA_HEADING: FieldSpec = number(
    "sea_state.heading_deg",
    "deg",
    Bound::at(-360.0),
    Bound::at(360.0),
    false,
    "180 head sea or 0 following sea (long-crested; irregular seas are not oblique yet, unlike wave.heading_deg)",
);
/// `speed_m_s`.
pub const SPEED: FieldSpec = number(
    "speed_m_s",
    "m/s",
    Bound::at(0.0),
    Bound::at(30.0),
    false,
    "ship speed",
);
/// `heeling.lever_m`.
pub const LEVER: FieldSpec = number(
    "heeling.lever_m",
    "m",
    Bound::at(-20.0),
    Bound::at(20.0),
    true,
    "heeling lever, the moment is Δ g lever; wins over heeling.target_dynamic_angle_deg",
);
/// `heeling.target_dynamic_angle_deg`.
pub const TARGET_ANGLE: FieldSpec = number(
    "heeling.target_dynamic_angle_deg",
    "deg",
    Bound::beyond(0.0),
    Bound::beyond(90.0),
    true,
    "size the lever for this dynamic angle in still water (energy balance) when heeling.lever_m is absent",
);
/// `heeling.shape`.
pub const SHAPE: FieldSpec = other(
    "heeling.shape",
    Kind::Choice,
    false,
    &["step", "pulse", "gust"],
    "step: switched on and kept; pulse: off after heeling.pulse_roll_periods natural roll periods; gust (wind cause): the weather criterion's gust on the ship rolled to windward",
);
/// `heeling.crest_position`.
pub const CREST: FieldSpec = number(
    "heeling.crest_position",
    "x/Lpp",
    Bound::at(0.0),
    Bound::at(1.0),
    false,
    "where the crest is along the hull at the moment's onset, from the aft perpendicular",
);
/// `heeling.pulse_roll_periods`.
pub const PULSE: FieldSpec = number(
    "heeling.pulse_roll_periods",
    "roll periods",
    Bound::beyond(0.0),
    Bound::at(100.0),
    false,
    "length of a pulse in natural roll periods",
);
/// `heeling.phase_at_g_deg`.
pub const PHASE_AT_G: FieldSpec = number(
    "heeling.phase_at_g_deg",
    "deg",
    Bound::at(-360.0),
    Bound::at(360.0),
    true,
    "instead of the crest position: switch the moment on when the wave phase at G is this (0 crest at G, 180 trough at G)",
);
/// `hydrodynamics`.
pub const HYDRODYNAMICS: FieldSpec = other(
    "hydrodynamics",
    Kind::Text,
    false,
    &["strip", "none"],
    "radiation and diffraction: strip (strip theory from the hull), none, or a path to WAMIT-format results (command line)",
);
/// `radiation` (issue 16).
pub const RADIATION: FieldSpec = other(
    "radiation",
    Kind::Choice,
    false,
    &["constant", "memory"],
    "radiation forces: constant (added mass and damping at the encounter frequency) or memory (heave and pitch in the Cummins form: A∞ and a fitted state-space memory, right at every frequency)",
);
/// `duration_s`.
pub const DURATION: FieldSpec = number(
    "duration_s",
    "s",
    Bound::beyond(0.0),
    Bound::at(7200.0),
    false,
    "simulated time after the moment's onset",
);
/// `initial_heel_deg`.
pub const INITIAL_HEEL: FieldSpec = number(
    "initial_heel_deg",
    "deg",
    Bound::at(-60.0),
    Bound::at(60.0),
    false,
    "heel at the start: a roll-decay test when the lever is 0",
);
/// `solver.rtol`.
pub const RTOL: FieldSpec = number(
    "solver.rtol",
    "",
    Bound::at(1e-12),
    Bound::at(1e-2),
    false,
    "relative tolerance of the integrator",
);
/// `solver.atol`.
pub const ATOL: FieldSpec = number(
    "solver.atol",
    "",
    Bound::at(1e-14),
    Bound::at(1e-2),
    false,
    "absolute tolerance of the integrator",
);

/// `hull_spec`.
pub const HULL_SPEC: FieldSpec = other(
    "hull_spec",
    Kind::Object,
    true,
    &[],
    "a hull from principal dimensions and form coefficients, used when hull is \"dimensions\"",
);
/// `hull_spec.lpp_m`.
pub const SPEC_LPP: FieldSpec = number(
    "hull_spec.lpp_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(1000.0),
    false,
    "length between perpendiculars",
);
/// `hull_spec.beam_m`.
pub const SPEC_BEAM: FieldSpec = number(
    "hull_spec.beam_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(200.0),
    false,
    "waterline breadth at the design draught (less than the length)",
);
/// `hull_spec.draft_m`.
pub const SPEC_DRAFT: FieldSpec = number(
    "hull_spec.draft_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(100.0),
    false,
    "design draught",
);
/// `hull_spec.depth_m`.
pub const SPEC_DEPTH: FieldSpec = number(
    "hull_spec.depth_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(100.0),
    false,
    "moulded depth (more than the draught)",
);
/// `hull_spec.block_coefficient`.
pub const SPEC_CB: FieldSpec = number(
    "hull_spec.block_coefficient",
    "",
    Bound::beyond(0.0),
    Bound::at(1.0),
    true,
    "block coefficient at the design draught; or give hull_spec.displacement_t (not both)",
);
/// `hull_spec.displacement_t`.
pub const SPEC_DISPLACEMENT: FieldSpec = number(
    "hull_spec.displacement_t",
    "t",
    Bound::beyond(0.0),
    Bound::at(1e7),
    true,
    "displacement at the design draught; instead of the block coefficient",
);
/// `hull_spec.midship_coefficient`.
pub const SPEC_CM: FieldSpec = number(
    "hull_spec.midship_coefficient",
    "",
    Bound::beyond(0.0),
    Bound::at(1.0),
    true,
    "midship section coefficient: needed by the parametric form (0.5 to below 1); a scaled parent keeps its own",
);
/// `hull_spec.parallel_middle_body`.
pub const SPEC_PMB: FieldSpec = number(
    "hull_spec.parallel_middle_body",
    "x/Lpp",
    Bound::at(0.0),
    Bound::beyond(0.9),
    false,
    "length of the parallel middle body over Lpp (parametric form only)",
);
/// `hull_spec.form`.
pub const SPEC_FORM: FieldSpec = other(
    "hull_spec.form",
    Kind::Choice,
    false,
    &["parametric", "dtmb5415", "box_barge", "cargo"],
    "the generalised Wigley form, or a parent hull scaled to the dimensions",
);
/// `hull_spec.density_kg_m3`.
pub const SPEC_DENSITY: FieldSpec = number(
    "hull_spec.density_kg_m3",
    "kg/m³",
    Bound::at(500.0),
    Bound::at(2000.0),
    false,
    "water density of hull_spec.displacement_t",
);
/// `hull_lpp_m`.
pub const HULL_LPP: FieldSpec = number(
    "hull_lpp_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(2000.0),
    true,
    "length between perpendiculars of an STL or GDF mesh; absent: its waterline length at 40 % of its height (said in the notes)",
);
/// `hull_ap_x_m`.
pub const HULL_AP: FieldSpec = number(
    "hull_ap_x_m",
    "m",
    Bound::at(-1000.0),
    Bound::at(1000.0),
    true,
    "x of the aft perpendicular in an STL or GDF mesh's coordinates; absent: the aft end of that waterline (said in the notes)",
);
/// `loading.free_surface_moment_t_m`.
pub const FREE_SURFACE: FieldSpec = number(
    "loading.free_surface_moment_t_m",
    "t·m",
    Bound::at(0.0),
    Bound::at(1e7),
    false,
    "free-surface moment of the slack tanks: raises KG by FSM/Δ in every command",
);
/// `heeling.cause`.
pub const CAUSE: FieldSpec = other(
    "heeling.cause",
    Kind::Object,
    true,
    &[],
    "the moment from a named cause; wins over heeling.lever_m and the target angle",
);
/// `heeling.cause.kind`.
pub const CAUSE_KIND: FieldSpec = other(
    "heeling.cause.kind",
    Kind::Choice,
    false,
    &["moment", "wind", "weight_shift", "crane_lift", "crowding"],
    "moment (kN·m), wind (the weather criterion's, from criteria.windage_*), weight_shift, crane_lift, crowding (criteria.crowding_*)",
);
/// `heeling.cause.moment_kn_m`.
pub const CAUSE_MOMENT: FieldSpec = number(
    "heeling.cause.moment_kn_m",
    "kN·m",
    Bound::at(-1e9),
    Bound::at(1e9),
    true,
    "heeling moment, positive to starboard (kind moment)",
);
/// `heeling.cause.weight_t`.
pub const CAUSE_WEIGHT: FieldSpec = number(
    "heeling.cause.weight_t",
    "t",
    Bound::at(0.0),
    Bound::at(1e6),
    true,
    "weight moved across or lifted (kinds weight_shift, crane_lift)",
);
/// `heeling.cause.transverse_m`.
pub const CAUSE_TRANSVERSE: FieldSpec = number(
    "heeling.cause.transverse_m",
    "m",
    Bound::at(-200.0),
    Bound::at(200.0),
    true,
    "distance the weight moves across, positive to starboard (kind weight_shift)",
);
/// `heeling.cause.load_kg_m`.
pub const CAUSE_LOAD_KG: FieldSpec = number(
    "heeling.cause.load_kg_m",
    "m",
    Bound::at(-100.0),
    Bound::at(200.0),
    true,
    "height of the load's centre above the baseline before the lift (kind crane_lift)",
);
/// `heeling.cause.load_y_m`.
pub const CAUSE_LOAD_Y: FieldSpec = number(
    "heeling.cause.load_y_m",
    "m",
    Bound::at(-200.0),
    Bound::at(200.0),
    true,
    "distance of the load's centre from the centreline before the lift, positive to starboard (kind crane_lift)",
);
/// `heeling.cause.boom_head_height_m`.
pub const CAUSE_HEAD_HEIGHT: FieldSpec = number(
    "heeling.cause.boom_head_height_m",
    "m",
    Bound::at(-100.0),
    Bound::at(300.0),
    true,
    "height of the boom head above the baseline, where the load hangs from (kind crane_lift)",
);
/// `heeling.cause.outreach_m`.
pub const CAUSE_OUTREACH: FieldSpec = number(
    "heeling.cause.outreach_m",
    "m",
    Bound::at(-200.0),
    Bound::at(200.0),
    true,
    "outreach of the boom head from the centreline, positive to starboard (kind crane_lift)",
);
/// `criteria.downflooding_angle_deg`.
pub const DOWNFLOODING: FieldSpec = number(
    "criteria.downflooding_angle_deg",
    "deg",
    Bound::beyond(0.0),
    Bound::at(90.0),
    true,
    "heel at which openings that cannot be closed weathertight immerse; absent: the areas run to 40° and 50°",
);
/// `criteria.windage_area_m2`.
pub const WINDAGE_AREA: FieldSpec = number(
    "criteria.windage_area_m2",
    "m²",
    Bound::beyond(0.0),
    Bound::at(1e6),
    true,
    "projected lateral area above the waterline (with criteria.windage_height_m); absent: no weather criterion",
);
/// `criteria.windage_height_m`.
pub const WINDAGE_HEIGHT: FieldSpec = number(
    "criteria.windage_height_m",
    "m",
    Bound::at(0.0),
    Bound::at(1000.0),
    true,
    "height of the centre of the windage area above the waterline",
);
/// `criteria.underwater_lateral_centre_depth_m`.
pub const UNDERWATER_DEPTH: FieldSpec = number(
    "criteria.underwater_lateral_centre_depth_m",
    "m",
    Bound::at(0.0),
    Bound::at(100.0),
    true,
    "depth of the centre of the underwater lateral area below the waterline; absent: half the mean draught",
);
/// `criteria.bilge_keel_area_m2`.
pub const BILGE_KEEL: FieldSpec = number(
    "criteria.bilge_keel_area_m2",
    "m²",
    Bound::at(0.0),
    Bound::at(1e5),
    false,
    "total area of the bilge keels",
);
/// `criteria.sharp_bilge`.
pub const SHARP_BILGE: FieldSpec = other(
    "criteria.sharp_bilge",
    Kind::Boolean,
    false,
    &[],
    "a sharp-bilged hull (a box, a hard chine): the weather criterion's k = 0.7",
);
/// `criteria.service_speed_m_s`.
pub const SERVICE_SPEED: FieldSpec = number(
    "criteria.service_speed_m_s",
    "m/s",
    Bound::at(0.0),
    Bound::at(30.0),
    true,
    "service speed, for the Froude number of the pure-loss check; absent: the check is made and its applicability not judged",
);
/// `criteria.full_load_draught_m`.
pub const FULL_LOAD_DRAUGHT: FieldSpec = number(
    "criteria.full_load_draught_m",
    "m",
    Bound::beyond(0.0),
    Bound::at(100.0),
    true,
    "draught of the full-load condition, for the Level 1 simplified formulas; absent: the loading's own",
);
/// `criteria.passenger_ship`.
pub const PASSENGER_SHIP: FieldSpec = other(
    "criteria.passenger_ship",
    Kind::Boolean,
    false,
    &[],
    "a passenger ship: evaluate the crowding heel of 3.1 (needs criteria.crowding_persons and criteria.crowding_shift_m)",
);
/// `criteria.crowding_persons`.
pub const CROWDING_PERSONS: FieldSpec = number(
    "criteria.crowding_persons",
    "persons",
    Bound::at(0.0),
    Bound::at(1e5),
    true,
    "passengers crowding to one side",
);
/// `criteria.crowding_mass_per_person_kg`.
pub const CROWDING_MASS: FieldSpec = number(
    "criteria.crowding_mass_per_person_kg",
    "kg",
    Bound::beyond(0.0),
    Bound::at(500.0),
    false,
    "mass of each (the Code's standard person: 75 kg)",
);
/// `criteria.crowding_shift_m`.
pub const CROWDING_SHIFT: FieldSpec = number(
    "criteria.crowding_shift_m",
    "m",
    Bound::at(-200.0),
    Bound::at(200.0),
    true,
    "distance their common centre moves towards the side",
);
/// `criteria.second_generation`.
pub const SECOND_GENERATION: FieldSpec = other(
    "criteria.second_generation",
    Kind::Boolean,
    false,
    &[],
    "run the Level 1 checks of the second generation criteria (pure loss of stability, parametric rolling)",
);

/// Every field of the scenario, in the order of the schema.
pub const FIELDS: &[FieldSpec] = &[
    HULL,
    HULL_SPEC,
    SPEC_LPP,
    SPEC_BEAM,
    SPEC_DRAFT,
    SPEC_DEPTH,
    SPEC_CB,
    SPEC_DISPLACEMENT,
    SPEC_CM,
    SPEC_PMB,
    SPEC_FORM,
    SPEC_DENSITY,
    HULL_LPP,
    HULL_AP,
    MESH,
    MESH_STATIONS,
    DISPLACEMENT,
    DRAFT,
    KG,
    LCG,
    KXX,
    KYY,
    FREE_SURFACE,
    DENSITY,
    GRAVITY,
    ALPHA,
    BETA,
    BILGE_KEELS,
    BILGE_KEEL_LENGTH,
    BILGE_KEEL_BREADTH,
    BILGE_KEEL_DISTANCE,
    WAVE,
    OMEGA,
    HEIGHT,
    STEEPNESS,
    HEADING,
    SEA_STATE,
    SEA_SPECTRUM,
    HS,
    TP,
    TZ,
    GAMMA,
    SIGMA_A,
    SIGMA_B,
    SEA_COMPONENTS,
    COMPONENT_COUNT,
    OMEGA_MIN,
    OMEGA_MAX,
    SEED,
    SEA_HEADING,
    SPEED,
    LEVER,
    TARGET_ANGLE,
    SHAPE,
    CREST,
    PULSE,
    PHASE_AT_G,
    CAUSE,
    CAUSE_KIND,
    CAUSE_MOMENT,
    CAUSE_WEIGHT,
    CAUSE_TRANSVERSE,
    CAUSE_LOAD_KG,
    CAUSE_LOAD_Y,
    CAUSE_HEAD_HEIGHT,
    CAUSE_OUTREACH,
    HYDRODYNAMICS,
    RADIATION,
    DURATION,
    INITIAL_HEEL,
    RTOL,
    ATOL,
    DOWNFLOODING,
    WINDAGE_AREA,
    WINDAGE_HEIGHT,
    UNDERWATER_DEPTH,
    BILGE_KEEL,
    SHARP_BILGE,
    SERVICE_SPEED,
    FULL_LOAD_DRAUGHT,
    PASSENGER_SHIP,
    CROWDING_PERSONS,
    CROWDING_MASS,
    CROWDING_SHIFT,
    SECOND_GENERATION,
];

impl FieldSpec {
    /// Check a number against the field's range, with a message naming the field, the value
    /// and the range.
    pub fn check(&self, v: f64) -> Result<()> {
        if !v.is_finite() {
            return Err(Error::field(self.path, v, "must be a finite number"));
        }
        let below = self
            .min
            .is_some_and(|b| v < b.value || (b.exclusive && v == b.value));
        let above = self
            .max
            .is_some_and(|b| v > b.value || (b.exclusive && v == b.value));
        if below || above {
            return Err(Error::field(self.path, v, self.range_text()));
        }
        Ok(())
    }

    /// The range in words, as the messages give it.
    pub fn range_text(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        match (self.min, self.max) {
            (Some(lo), Some(hi)) if lo.exclusive && lo.value == 0.0 && !hi.exclusive => {
                format!("must be positive and at most {}{unit}", hi.value)
            }
            (Some(lo), Some(hi)) if lo.exclusive && hi.exclusive => {
                format!(
                    "must be between {} and {}{unit} (exclusive)",
                    lo.value, hi.value
                )
            }
            (Some(lo), Some(hi)) => format!("must be between {} and {}{unit}", lo.value, hi.value),
            (Some(lo), None) => format!("must be at least {}{unit}", lo.value),
            (None, Some(hi)) => format!("must be at most {}{unit}", hi.value),
            (None, None) => String::new(),
        }
    }
}

/// A field with its default, as the schema export gives it (`Scenario::schema`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// The description.
    #[serde(flatten)]
    pub spec: FieldSpec,
    /// The allowed values (for `hull`, the built-in names and `dimensions`).
    pub choices: Vec<&'static str>,
    /// The default: the value of `Scenario::default()` (for the fields of `wave`, of the
    /// wave a scenario gets when it gives `wave` without them); null when absent by default.
    pub default: serde_json::Value,
    /// For a list, the fields of one entry, their paths relative to the entry
    /// (`amplitude_m`) and their defaults null where the entry must give them (not exported
    /// for other kinds).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub items: Vec<Field>,
}
