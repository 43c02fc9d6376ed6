//! The International Code on Intact Stability, 2008 (resolution MSC.267(85)), Part A, read
//! on heelwave's own GZ curve: the general criteria on the righting-lever curve (2.2), the
//! severe wind and rolling criterion (2.3, the "weather criterion": steady wind, roll to
//! windward, gust, energy balance b ≥ a) and the passenger-ship heel limits for crowding
//! and for turning at the service speed (3.1). Every constant here is the Code's, with its clause; `docs/criteria.md` says where
//! each was checked. GZ is taken with the free-surface correction already in KG.
//! Depends on: `criteria::curve` (the GZ curve), `criteria` (rows), `hydrostatics` (table).

use super::curve::RightingCurve;
use super::{CriterionRow, IS_CODE};
use serde::{Deserialize, Serialize};

/// 2.2.1: least area under GZ from 0° to 30° (m·rad).
pub const AREA_0_30: f64 = 0.055;
/// 2.2.1: least area under GZ from 0° to 40°, or to the downflooding angle if less (m·rad).
pub const AREA_0_40: f64 = 0.090;
/// 2.2.1: least area under GZ from 30° to 40°, or to the downflooding angle if less (m·rad).
pub const AREA_30_40: f64 = 0.030;
/// 2.2.2: least GZ at a heel of 30° or more (m).
pub const GZ_AT_30: f64 = 0.20;
/// 2.2.3: least angle of the maximum GZ (deg).
pub const ANGLE_OF_MAX_GZ_DEG: f64 = 25.0;
/// 2.2.4: least initial metacentric height GM0 (m).
pub const GM0: f64 = 0.15;

/// 2.3.2: wind pressure P (N/m²) of the steady wind lever lw1 = P A Z /(1000 g Δ).
pub const WIND_PRESSURE_PA: f64 = 504.0;
/// 2.3.2: the gust lever is lw2 = 1.5 lw1.
pub const GUST_FACTOR: f64 = 1.5;
/// 2.3.1.2: largest heel under the steady wind (deg), and at most this share of the
/// deck-edge immersion angle.
pub const STEADY_WIND_HEEL_DEG: f64 = 16.0;
/// 2.3.1.2: share of the deck-edge immersion angle the steady-wind heel may reach.
pub const STEADY_WIND_HEEL_DECK_SHARE: f64 = 0.8;
/// 2.3 (figure): area b ends at 50° at the latest (deg).
pub const AREA_B_LIMIT_DEG: f64 = 50.0;
/// 2.3.4: factor k of a sharp-bilged ship.
pub const K_SHARP_BILGE: f64 = 0.7;

/// 3.1: largest heel of a passenger ship from passengers crowding to one side (deg).
pub const PASSENGER_HEEL_DEG: f64 = 10.0;

/// 2.3.4, table of X1 against B/d (linear interpolation, held beyond the ends).
const X1_TABLE: [(f64, f64); 11] = [
    (2.4, 1.00),
    (2.5, 0.98),
    (2.6, 0.96),
    (2.7, 0.95),
    (2.8, 0.93),
    (2.9, 0.91),
    (3.0, 0.90),
    (3.1, 0.88),
    (3.2, 0.86),
    (3.4, 0.82),
    (3.5, 0.80),
];
/// 2.3.4, table of X2 against the block coefficient CB.
const X2_TABLE: [(f64, f64); 6] = [
    (0.45, 0.75),
    (0.50, 0.82),
    (0.55, 0.89),
    (0.60, 0.95),
    (0.65, 0.97),
    (0.70, 1.00),
];
/// 2.3.4, table of k against 100 Ak/(L B) (Ak the total bilge-keel area).
const K_TABLE: [(f64, f64); 8] = [
    (0.0, 1.00),
    (1.0, 0.98),
    (1.5, 0.95),
    (2.0, 0.88),
    (2.5, 0.79),
    (3.0, 0.74),
    (3.5, 0.72),
    (4.0, 0.70),
];
/// 2.3.4, table of s against the roll period T (s).
const S_TABLE: [(f64, f64); 8] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.035),
];

/// Linear interpolation in a table, held at the end values outside it.
fn table(t: &[(f64, f64)], x: f64) -> f64 {
    if x <= t[0].0 {
        return t[0].1;
    }
    for w in t.windows(2) {
        if x <= w[1].0 {
            let s = (x - w[0].0) / (w[1].0 - w[0].0);
            return w[0].1 + s * (w[1].1 - w[0].1);
        }
    }
    t[t.len() - 1].1
}

/// Factor X1 of 2.3.4 at breadth/draught ratio `b_over_d`.
pub fn factor_x1(b_over_d: f64) -> f64 {
    table(&X1_TABLE, b_over_d)
}

/// Factor X2 of 2.3.4 at block coefficient `cb`.
pub fn factor_x2(cb: f64) -> f64 {
    table(&X2_TABLE, cb)
}

/// Factor k of 2.3.4: 0.7 for a sharp bilge, 1.0 for a round bilge without bilge keels,
/// otherwise from the table at `bilge_keel_ratio_percent` = 100 Ak/(L B).
pub fn factor_k(sharp_bilge: bool, bilge_keel_ratio_percent: f64) -> f64 {
    if sharp_bilge {
        K_SHARP_BILGE
    } else {
        table(&K_TABLE, bilge_keel_ratio_percent)
    }
}

/// Factor s of 2.3.4 at roll period `period_s` (s).
pub fn factor_s(period_s: f64) -> f64 {
    table(&S_TABLE, period_s)
}

/// Roll period of 2.3.4 (s): T = 2 C B/√GM, C = 0.373 + 0.023 (B/d) − 0.043 (L_WL/100);
/// B moulded breadth, d mean draught, L_WL waterline length (m), GM with the free-surface
/// correction (m).
pub fn roll_period(beam_m: f64, draught_m: f64, lwl_m: f64, gm_m: f64) -> f64 {
    let c = 0.373 + 0.023 * (beam_m / draught_m) - 0.043 * (lwl_m / 100.0);
    2.0 * c * beam_m / gm_m.sqrt()
}

/// Steady wind heeling lever lw1 of 2.3.2 (m): P A Z/(m g) with P = 504 N/m², `area_m2`
/// the projected lateral area above the waterline, `z_m` from its centre to the centre of
/// the underwater lateral area (or about half the mean draught), `weight_n` = m g (N).
pub fn steady_wind_lever(area_m2: f64, z_m: f64, weight_n: f64) -> f64 {
    WIND_PRESSURE_PA * area_m2 * z_m / weight_n
}

/// The general criteria of 2.2, as values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeneralCriteria {
    /// Area under GZ from 0° to 30° (m·rad).
    pub area_0_30_m_rad: f64,
    /// Upper limit of the next two areas: 40° or the downflooding angle if less (deg).
    pub upper_limit_deg: f64,
    /// Area under GZ from 0° to the upper limit (m·rad).
    pub area_0_40_m_rad: f64,
    /// Area under GZ from 30° to the upper limit (m·rad); 0 when the limit is below 30°.
    pub area_30_40_m_rad: f64,
    /// Largest GZ at heels of 30° or more (m), and where (deg).
    pub gz_beyond_30_m: f64,
    /// Heel of that largest GZ beyond 30° (deg).
    pub gz_beyond_30_heel_deg: f64,
    /// Largest GZ of the curve (m).
    pub gz_max_m: f64,
    /// Heel of the largest GZ (deg).
    pub angle_of_max_gz_deg: f64,
    /// Initial metacentric height GM0 (m), free-surface corrected.
    pub gm0_m: f64,
}

/// Evaluate 2.2 on `curve` with downflooding angle `downflooding` (rad, if known).
pub fn general_criteria(
    curve: &RightingCurve,
    downflooding: Option<f64>,
) -> (GeneralCriteria, Vec<CriterionRow>) {
    let d30 = 30f64.to_radians();
    let d40 = 40f64.to_radians();
    let upper = downflooding.map_or(d40, |f| f.min(d40));
    let end = curve
        .vanishing
        .unwrap_or(curve.max_heel())
        .min(curve.max_heel());
    let (beyond_at, beyond) = curve.maximum(d30, curve.max_heel());
    let (max_at, max) = curve.maximum(0.0, end.max(1e-3));
    let g = GeneralCriteria {
        area_0_30_m_rad: curve.area(0.0, d30),
        upper_limit_deg: upper.to_degrees(),
        area_0_40_m_rad: curve.area(0.0, upper),
        area_30_40_m_rad: if upper > d30 {
            curve.area(d30, upper)
        } else {
            0.0
        },
        gz_beyond_30_m: beyond,
        gz_beyond_30_heel_deg: beyond_at.to_degrees(),
        gz_max_m: max,
        angle_of_max_gz_deg: max_at.to_degrees(),
        gm0_m: curve.gm_m,
    };
    let limit = if downflooding.is_some_and(|f| f < d40) {
        format!("φf = {:.1}°", upper.to_degrees())
    } else {
        "40°".to_string()
    };
    let mut rows = vec![
        CriterionRow::at_least(
            IS_CODE,
            "2.2.1",
            "area under GZ from 0° to 30°",
            g.area_0_30_m_rad,
            AREA_0_30,
            "m·rad",
        ),
        CriterionRow::at_least(
            IS_CODE,
            "2.2.1",
            &format!("area under GZ from 0° to {limit}"),
            g.area_0_40_m_rad,
            AREA_0_40,
            "m·rad",
        ),
        CriterionRow::at_least(
            IS_CODE,
            "2.2.1",
            &format!("area under GZ from 30° to {limit}"),
            g.area_30_40_m_rad,
            AREA_30_40,
            "m·rad",
        ),
        CriterionRow::at_least(
            IS_CODE,
            "2.2.2",
            "GZ at a heel of 30° or more",
            g.gz_beyond_30_m,
            GZ_AT_30,
            "m",
        ),
        CriterionRow::at_least(
            IS_CODE,
            "2.2.3",
            "angle of maximum GZ",
            g.angle_of_max_gz_deg,
            ANGLE_OF_MAX_GZ_DEG,
            "deg",
        ),
        CriterionRow::at_least(
            IS_CODE,
            "2.2.4",
            "initial metacentric height GM0",
            g.gm0_m,
            GM0,
            "m",
        ),
    ];
    if upper < d30 {
        rows[2].note = Some(format!(
            "the downflooding angle {:.1}° is below 30°: no area between 30° and it",
            upper.to_degrees()
        ));
    }
    (g, rows)
}

/// What the weather criterion needs beyond the GZ curve.
#[derive(Clone, Debug, PartialEq)]
pub struct WeatherInputs {
    /// Projected lateral area above the waterline A (m²).
    pub windage_area_m2: f64,
    /// Height of the centre of A above the waterline (m).
    pub windage_centroid_above_waterline_m: f64,
    /// Depth of the centre of the underwater lateral area below the waterline (m); the Code
    /// allows about half the mean draught, taken when None.
    pub underwater_lateral_centre_depth_m: Option<f64>,
    /// Total bilge-keel area Ak (m²).
    pub bilge_keel_area_m2: f64,
    /// Sharp-bilged ship (k = 0.7).
    pub sharp_bilge: bool,
    /// Downflooding angle φf (rad), if known.
    pub downflooding: Option<f64>,
    /// Moulded breadth B (m).
    pub beam_m: f64,
    /// Mean draught d (m).
    pub draught_m: f64,
    /// Waterline length L_WL (m).
    pub lwl_m: f64,
    /// Block coefficient CB at d.
    pub cb: f64,
    /// KG with the free-surface correction (m).
    pub kg_m: f64,
    /// Weight m g (N).
    pub weight_n: f64,
}

/// The weather criterion's quantities, for the verdict and for the chart of a, b, φ0, φ1, φ2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeatherCriterion {
    /// Lever arm Z from the centre of the windage to the underwater lateral centre (m).
    pub z_m: f64,
    /// Steady wind lever lw1 (m).
    pub lw1_m: f64,
    /// Gust lever lw2 = 1.5 lw1 (m).
    pub lw2_m: f64,
    /// Heel under the steady wind φ0 (deg); None when lw1 exceeds every GZ.
    pub phi0_deg: Option<f64>,
    /// Limit of φ0: 16° or 0.8 of the deck-edge immersion angle, whichever is less (deg).
    pub phi0_limit_deg: f64,
    /// Roll to windward φ1 (deg); None without a positive GM (no roll period).
    pub phi1_deg: Option<f64>,
    /// Heel the gust finds the ship at, φ0 − φ1 (deg, negative to windward).
    pub roll_back_heel_deg: Option<f64>,
    /// First intercept of lw2 with GZ, where area a ends and b begins (deg).
    pub gust_intercept_deg: Option<f64>,
    /// Second intercept of lw2 with GZ, φc (deg), if within the curve.
    pub second_intercept_deg: Option<f64>,
    /// End of area b: φ2 = the least of 50°, φf and φc (deg).
    pub phi2_deg: f64,
    /// Area a (m·rad): between lw2 and GZ from φ0 − φ1 to the first intercept; None
    /// without φ0, φ1 or the intercept.
    pub area_a_m_rad: Option<f64>,
    /// Area b (m·rad): between GZ and lw2 from the first intercept to φ2.
    pub area_b_m_rad: f64,
    /// Roll period T (s); None without a positive GM.
    pub roll_period_s: Option<f64>,
    /// Factor X1 (at B/d).
    pub x1: f64,
    /// Factor X2 (at CB).
    pub x2: f64,
    /// Factor k.
    pub k: f64,
    /// Factor s (at T); None without a roll period.
    pub s: Option<f64>,
    /// r = 0.73 + 0.6 OG/d.
    pub r: f64,
    /// OG = KG − d (m), positive with G above the waterline.
    pub og_m: f64,
    /// B/d.
    pub b_over_d: f64,
    /// 100 Ak/(L B) (%).
    pub bilge_keel_ratio_percent: f64,
    /// What was assumed or held at a table's end, one line each.
    pub notes: Vec<String>,
}

/// Evaluate 2.3 on `curve` (free-surface corrected) with `inputs`.
pub fn weather_criterion(
    curve: &RightingCurve,
    inputs: &WeatherInputs,
) -> (WeatherCriterion, Vec<CriterionRow>) {
    let mut notes = Vec::new();
    let d = inputs.draught_m;
    let depth = match inputs.underwater_lateral_centre_depth_m {
        Some(z) => z,
        None => {
            notes.push(format!(
                "Z taken to half the mean draught ({:.3} m below the waterline), as 2.3.2 allows",
                0.5 * d
            ));
            0.5 * d
        }
    };
    let z = inputs.windage_centroid_above_waterline_m + depth;
    let lw1 = steady_wind_lever(inputs.windage_area_m2, z, inputs.weight_n);
    let lw2 = GUST_FACTOR * lw1;
    let b_over_d = inputs.beam_m / d;
    let x1 = factor_x1(b_over_d);
    if b_over_d > X1_TABLE[X1_TABLE.len() - 1].0 {
        notes.push(format!(
            "B/d = {b_over_d:.2} is beyond the X1 table (3.5): X1 held at 0.80"
        ));
    }
    let x2 = factor_x2(inputs.cb);
    let ratio = 100.0 * inputs.bilge_keel_area_m2 / (inputs.lwl_m * inputs.beam_m);
    let k = factor_k(inputs.sharp_bilge, ratio);
    let og = inputs.kg_m - d;
    let r = 0.73 + 0.6 * og / d;
    let gm = curve.gm_m;
    let (period, s, phi1) = if gm > 0.0 {
        let t = roll_period(inputs.beam_m, d, inputs.lwl_m, gm);
        if t > S_TABLE[S_TABLE.len() - 1].0 {
            notes.push(format!(
                "roll period {t:.1} s is beyond the s table (20 s): s held at 0.035"
            ));
        }
        let s = factor_s(t);
        let rs = r * s;
        if rs < 0.0 {
            notes.push(format!(
                "r = {r:.3} is negative (G far below the waterline): φ1 taken as 0"
            ));
        }
        let phi1_deg = 109.0 * k * x1 * x2 * rs.max(0.0).sqrt();
        (Some(t), Some(s), Some(phi1_deg.to_radians()))
    } else {
        notes.push(format!(
            "GM = {gm:.3} m is not positive: the roll period of 2.3.4 does not exist"
        ));
        (None, None, None)
    };
    let top = curve.max_heel();
    let phi0 = curve.first_crossing(0.0, top, |p| curve.gz(p) - lw1);
    let deck = curve.deck_edge.map(f64::to_degrees);
    let phi0_limit = deck.map_or(STEADY_WIND_HEEL_DEG, |de| {
        STEADY_WIND_HEEL_DEG.min(STEADY_WIND_HEEL_DECK_SHARE * de)
    });
    let cross = curve.first_crossing(0.0, top, |p| curve.gz(p) - lw2);
    let second = cross.and_then(|x| curve.first_crossing(x + 1e-6, top, |p| curve.gz(p) - lw2));
    let mut phi2 = AREA_B_LIMIT_DEG.to_radians();
    if let Some(f) = inputs.downflooding {
        phi2 = phi2.min(f);
    }
    if let Some(c) = second {
        phi2 = phi2.min(c);
    }
    let roll_back = phi0.zip(phi1).map(|(p0, p1)| p0 - p1);
    let (area_a, area_b) = match (roll_back, cross) {
        (Some(rb), Some(x)) => {
            let a = lw2 * (x - rb) - curve.area(rb, x);
            let b = if phi2 > x {
                curve.area(x, phi2) - lw2 * (phi2 - x)
            } else {
                0.0
            };
            (Some(a), b)
        }
        _ => (None, 0.0),
    };
    let w = WeatherCriterion {
        z_m: z,
        lw1_m: lw1,
        lw2_m: lw2,
        phi0_deg: phi0.map(f64::to_degrees),
        phi0_limit_deg: phi0_limit,
        phi1_deg: phi1.map(f64::to_degrees),
        roll_back_heel_deg: roll_back.map(f64::to_degrees),
        gust_intercept_deg: cross.map(f64::to_degrees),
        second_intercept_deg: second.map(f64::to_degrees),
        phi2_deg: phi2.to_degrees(),
        area_a_m_rad: area_a,
        area_b_m_rad: area_b,
        roll_period_s: period,
        x1,
        x2,
        k,
        s,
        r,
        og_m: og,
        b_over_d,
        bilge_keel_ratio_percent: ratio,
        notes,
    };
    let mut heel_row = CriterionRow::at_most(
        IS_CODE,
        "2.3.1.2",
        "heel under the steady wind φ0",
        w.phi0_deg.unwrap_or(f64::INFINITY),
        phi0_limit,
        "deg",
    );
    if phi0.is_none() {
        heel_row.note = Some(format!(
            "the steady wind lever {lw1:.3} m exceeds every GZ: the ship does not stand the wind"
        ));
    } else if deck.is_some_and(|de| STEADY_WIND_HEEL_DECK_SHARE * de < STEADY_WIND_HEEL_DEG) {
        heel_row.note = Some(format!(
            "limit is 0.8 of the deck-edge immersion angle {:.1}°",
            deck.unwrap()
        ));
    }
    let mut energy_row = CriterionRow::at_least(
        IS_CODE,
        "2.3.1.4",
        "area b against area a (weather criterion)",
        w.area_b_m_rad,
        w.area_a_m_rad.unwrap_or(f64::NAN),
        "m·rad",
    );
    if cross.is_none() {
        energy_row.note = Some(format!(
            "the gust lever {lw2:.3} m exceeds every GZ: the ship capsizes in the gust"
        ));
        energy_row.pass = false;
    } else if phi1.is_none() {
        energy_row.note = Some("no roll angle φ1 without a positive GM".into());
    } else if phi0.is_none() {
        energy_row.note = Some("no heel under the steady wind: no area a".into());
    }
    (w, vec![heel_row, energy_row])
}

/// Passengers crowding to one side (3.1): `persons` of `mass_per_person_kg` each, their
/// centre moved `transverse_shift_m` towards one side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Crowding {
    /// Number of persons crowding.
    pub persons: f64,
    /// Mass of a person (kg): the Code's standard is 75 kg.
    #[serde(default = "standard_person_kg")]
    pub mass_per_person_kg: f64,
    /// Transverse distance their common centre moves towards the side (m).
    pub transverse_shift_m: f64,
}

fn standard_person_kg() -> f64 {
    PASSENGER_MASS_KG
}

/// Mass assumed for each passenger (kg): the IS Code's standard person (A.749(18) 3.5.2.6;
/// the same 75 kg as the HSC Code 2.10).
pub const PASSENGER_MASS_KG: f64 = 75.0;

/// The crowding heel and its row, on `curve`, for a ship of mass `mass_kg`.
pub fn passenger_crowding(
    curve: &RightingCurve,
    crowding: &Crowding,
    mass_kg: f64,
) -> (Option<f64>, CriterionRow) {
    let lever =
        crowding.persons * crowding.mass_per_person_kg * crowding.transverse_shift_m / mass_kg;
    let heel = curve.first_crossing(0.0, curve.max_heel(), |p| curve.gz(p) - lever * p.cos());
    let mut row = CriterionRow::at_most(
        IS_CODE,
        "3.1",
        "heel from passengers crowding to one side",
        heel.map_or(f64::INFINITY, f64::to_degrees),
        PASSENGER_HEEL_DEG,
        "deg",
    );
    row.note = Some(format!(
        "{} persons of {} kg moved {:.2} m: lever {:.4} m·cos φ",
        crowding.persons, crowding.mass_per_person_kg, crowding.transverse_shift_m, lever
    ));
    (heel.map(f64::to_degrees), row)
}

/// 3.1: largest heel of a passenger ship in a turn at its service speed (deg).
pub const TURNING_HEEL_DEG: f64 = 10.0;
/// 3.1: coefficient of the turning moment M_R = 0.200 (V0²/L_WL) Δ (KG − d/2) (kN·m, Δ in
/// t): the centrifugal force Δ V0²/R of a turn of radius R = 5 L_WL, acting at the height
/// KG − d/2 of G above the centre of the lateral resistance (taken at half the draught).
pub const TURNING_COEFFICIENT: f64 = 0.200;
/// Caveat on the turning verdict: the Code's own text of the formula could not be reached.
pub const TURNING_CAVEAT: &str = "formula from secondary sources per docs/criteria.md (not yet checked line by line against the Code's text)";

/// What the turning criterion needs beyond the GZ curve.
#[derive(Clone, Debug, PartialEq)]
pub struct TurningInputs {
    /// Service speed V0 (m/s).
    pub service_speed_m_s: f64,
    /// Waterline length L_WL (m).
    pub lwl_m: f64,
    /// Displacement Δ (t).
    pub displacement_t: f64,
    /// KG with the free-surface correction (m).
    pub kg_m: f64,
    /// Mean draught d (m).
    pub draught_m: f64,
    /// Gravity g (m/s²), to turn the moment into a lever.
    pub gravity_m_s2: f64,
}

/// The turning criterion's quantities.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Turning {
    /// Service speed V0 (m/s).
    pub service_speed_m_s: f64,
    /// Waterline length L_WL (m).
    pub lwl_m: f64,
    /// Mean draught d (m).
    pub draught_m: f64,
    /// Height of G above the centre of lateral resistance, KG − d/2 (m).
    pub lever_arm_m: f64,
    /// Heeling moment M_R = 0.200 (V0²/L_WL) Δ (KG − d/2) (kN·m).
    pub moment_kn_m: f64,
    /// Heeling lever M_R/(Δ g) (m), taken constant over heel.
    pub lever_m: f64,
    /// Heel where GZ meets the lever (deg); None when the lever exceeds every GZ.
    pub heel_deg: Option<f64>,
}

/// Turning moment of 3.1 (kN·m): M_R = 0.200 (V0²/L_WL) Δ (KG − d/2), V0 in m/s, L_WL, KG
/// and d in m, Δ in t.
pub fn turning_moment_kn_m(v0: f64, lwl_m: f64, displacement_t: f64, kg_m: f64, d_m: f64) -> f64 {
    TURNING_COEFFICIENT * v0 * v0 / lwl_m * displacement_t * (kg_m - 0.5 * d_m)
}

/// The heel in a turn at the service speed and its row (3.1) on `curve` (free-surface
/// corrected). The moment is taken constant over heel, as the Code gives it (a lever of
/// M_R/(Δ g)); with G below half the draught the moment is not a heeling one and the heel is 0.
pub fn turning(curve: &RightingCurve, inputs: &TurningInputs) -> (Turning, CriterionRow) {
    let arm = inputs.kg_m - 0.5 * inputs.draught_m;
    let moment = turning_moment_kn_m(
        inputs.service_speed_m_s,
        inputs.lwl_m,
        inputs.displacement_t,
        inputs.kg_m,
        inputs.draught_m,
    );
    let lever = moment / (inputs.displacement_t * inputs.gravity_m_s2);
    let heel = if lever <= 0.0 {
        Some(0.0)
    } else {
        curve.first_crossing(0.0, curve.max_heel(), |p| curve.gz(p) - lever)
    };
    let t = Turning {
        service_speed_m_s: inputs.service_speed_m_s,
        lwl_m: inputs.lwl_m,
        draught_m: inputs.draught_m,
        lever_arm_m: arm,
        moment_kn_m: moment,
        lever_m: lever,
        heel_deg: heel.map(f64::to_degrees),
    };
    let mut row = CriterionRow::at_most(
        IS_CODE,
        "3.1",
        "heel in a turn at the service speed",
        t.heel_deg.unwrap_or(f64::INFINITY),
        TURNING_HEEL_DEG,
        "deg",
    );
    let what = format!(
        "M_R = 0.200 V0²/L_WL Δ (KG − d/2) = {moment:.1} kN·m at V0 {:.2} m/s, L_WL {:.2} m, KG − d/2 {arm:.3} m: lever {lever:.4} m, constant over heel",
        inputs.service_speed_m_s, inputs.lwl_m
    );
    row.note = Some(match heel {
        None => format!("{what}; it exceeds every GZ: the ship does not stand the turn; {TURNING_CAVEAT}"),
        Some(_) if lever <= 0.0 => format!("{what}; G is not above half the draught, so the turn does not heel the ship outward; {TURNING_CAVEAT}"),
        Some(_) => format!("{what}; {TURNING_CAVEAT}"),
    });
    (t, row)
}
