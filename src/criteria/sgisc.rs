//! Level 1 vulnerability checks of the second generation intact stability criteria
//! (MSC.1/Circ.1627, chapter 2) for pure loss of stability and parametric rolling, each in
//! both of the ways the guidelines give:
//!
//! - on the wave: heelwave's GM with the ship balanced in sinkage and trim on a frozen wave
//!   of length λ = L, crest at the LCG and at every 0.1 L fore and aft of it
//!   (`analysis::gm_wave`); pure loss of stability takes the least GM on a wave of height
//!   0.0334 L, parametric rolling half the range of GM, δGM1 = (GM_max − GM_min)/2, on a
//!   wave of height 0.0167 L;
//! - by the simplified waterplane formulas, allowed when (V_D − V)/(A_W (D − d)) ≥ 1:
//!   GM_min = KB + I_L/V − KG with I_L at d_L = d − δd_L, δd_L = min(d − d_full/4, L S_W/2),
//!   and δGM1 = (I_H − I_L)/(2V) with I_H at d_H = d + δd_H, δd_H = min(D − d, L S_W/2).
//!
//! Standards: GM_min > R_PL1 = 0.05 m (applies when the service Froude number exceeds 0.24);
//! δGM1/GM ≤ R_PR, R_PR = 1.87 for a sharp bilge, otherwise from CM and 100 Ak/(L B).
//! `docs/criteria.md` says which of these numbers could be checked against the circular's
//! text and which could not; the rows carry the same caveat.
//! Depends on: `analysis::gm_wave`, `pressure::immersed`, `hydrostatics` (table), `ship`.

use super::{CriterionRow, SGISC};
use crate::analysis::gm_wave::{gm_in_wave, GmInWave};
use crate::hydrostatics::HydrostaticTable;
use crate::pressure::{immersed, Pose, Workspace};
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::Result;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Pure loss of stability applies above this service Froude number.
pub const PURE_LOSS_FROUDE: f64 = 0.24;
/// Pure loss of stability, Level 1 standard R_PL1 (m): GM_min must exceed it.
pub const R_PL1: f64 = 0.05;
/// Wave steepness S_W = H/λ of the pure-loss check (λ = L).
pub const PURE_LOSS_STEEPNESS: f64 = 0.0334;
/// Wave steepness S_W of the parametric-rolling check (λ = L).
pub const PARAMETRIC_STEEPNESS: f64 = 0.0167;
/// R_PR of a sharp-bilged ship.
pub const R_PR_SHARP_BILGE: f64 = 1.87;
/// R_PR without bilge keels (or with CM ≤ 0.94).
pub const R_PR_BASE: f64 = 0.17;
/// Cap on 100 Ak/(L B) in R_PR (%).
pub const BILGE_KEEL_RATIO_CAP: f64 = 4.0;
/// Step of the crest positions along the hull (fraction of L).
pub const CREST_STEP: f64 = 0.1;
/// Least value of (V_D − V)/(A_W (D − d)) for the simplified formulas.
pub const SIMPLIFIED_APPLICABILITY: f64 = 1.0;

/// Key of the two alternative pure-loss rows (the wave way and the simplified way).
pub const PURE_LOSS_KEY: &str = "sgisc-pure-loss-level-1";
/// Key of the two alternative parametric-rolling rows.
pub const PARAMETRIC_KEY: &str = "sgisc-parametric-rolling-level-1";

/// Caveat on the standards of this module until they are checked against the circular.
const CAVEAT: &str = "standard as MSC.1/Circ.1627 states it per docs/criteria.md (not yet checked line by line against the circular's text)";

/// What the Level 1 checks need beyond the ship.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Level1Inputs {
    /// Service speed (m/s), for the Froude number of the pure-loss applicability.
    pub service_speed_m_s: Option<f64>,
    /// Total bilge-keel area Ak (m²).
    pub bilge_keel_area_m2: f64,
    /// Sharp-bilged ship.
    pub sharp_bilge: bool,
    /// Draught of the full-load condition (m), for δd_L; the loading's own draught if None.
    pub full_load_draught_m: Option<f64>,
}

/// GM on one of the prescribed waves at each crest position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WaveGm {
    /// Wave length λ = L (m).
    pub wave_length_m: f64,
    /// Wave height H = S_W L (m).
    pub wave_height_m: f64,
    /// Crest positions (x/Lpp from the AP): at the LCG and every 0.1 L fore and aft.
    pub crest_position: Vec<f64>,
    /// GM at each crest position (m).
    pub gm_m: Vec<f64>,
    /// Least GM (m).
    pub gm_min_m: f64,
    /// Largest GM (m).
    pub gm_max_m: f64,
    /// GM in still water by the same central difference (m).
    pub gm_still_water_m: f64,
}

impl From<(f64, f64, GmInWave)> for WaveGm {
    fn from((l, h, g): (f64, f64, GmInWave)) -> WaveGm {
        WaveGm {
            wave_length_m: l,
            wave_height_m: h,
            crest_position: g.crest_position,
            gm_m: g.gm_m,
            gm_min_m: g.gm_min_m,
            gm_max_m: g.gm_max_m,
            gm_still_water_m: g.gm_still_water_m,
        }
    }
}

/// The waterplane quantities of the simplified formulas (even keel at each draught).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Simplified {
    /// Mean draught d of the loading (m).
    pub draught_m: f64,
    /// Full-load draught used for δd_L (m).
    pub full_load_draught_m: f64,
    /// Moulded depth D (m).
    pub depth_m: f64,
    /// Displaced volume V of the loading (m³).
    pub volume_m3: f64,
    /// Volume at a waterline at the depth D, V_D (m³).
    pub volume_to_depth_m3: f64,
    /// Waterplane area at d, A_W (m²).
    pub waterplane_area_m2: f64,
    /// KB of the loading (m).
    pub kb_m: f64,
    /// (V_D − V)/(A_W (D − d)): the formulas are allowed at 1 or more.
    pub applicability_ratio: f64,
    /// Whether the simplified formulas may be used.
    pub applicable: bool,
    /// Pure loss: d_L (m), I_L (m⁴) and GM_min = KB + I_L/V − KG (m).
    pub pure_loss_draught_low_m: f64,
    /// Transverse waterplane inertia at the pure-loss d_L (m⁴).
    pub pure_loss_inertia_low_m4: f64,
    /// GM_min by the simplified formula (m).
    pub pure_loss_gm_min_m: f64,
    /// Parametric rolling: d_H, d_L (m).
    pub parametric_draught_high_m: f64,
    /// Lower draught of the parametric-rolling formula (m).
    pub parametric_draught_low_m: f64,
    /// Transverse waterplane inertia at d_H (m⁴).
    pub parametric_inertia_high_m4: f64,
    /// Transverse waterplane inertia at d_L (m⁴).
    pub parametric_inertia_low_m4: f64,
    /// δGM1 = (I_H − I_L)/(2V) (m).
    pub parametric_delta_gm1_m: f64,
}

/// Both Level 1 checks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Level1 {
    /// Length L (m): the hull's Lpp.
    pub length_m: f64,
    /// Service Froude number V/√(g L), if the speed is known.
    pub froude_number: Option<f64>,
    /// Whether pure loss of stability applies (Fn > 0.24); None without a speed.
    pub pure_loss_applies: Option<bool>,
    /// Calm-water GM of the loading, free-surface corrected (m).
    pub gm_m: f64,
    /// GM on the pure-loss wave (H = 0.0334 L).
    pub pure_loss_wave: WaveGm,
    /// GM on the parametric-rolling wave (H = 0.0167 L).
    pub parametric_wave: WaveGm,
    /// δGM1/GM on the wave: (GM_max − GM_min)/(2 GM); None without a positive GM.
    pub parametric_ratio_wave: Option<f64>,
    /// The simplified formulas.
    pub simplified: Simplified,
    /// δGM1/GM by the simplified formula; None without a positive GM.
    pub parametric_ratio_simplified: Option<f64>,
    /// 100 Ak/(L B) (%), capped at 4.
    pub bilge_keel_ratio_percent: f64,
    /// Midship section coefficient CM of the loading.
    pub cm: f64,
    /// Standard R_PR.
    pub r_pr: f64,
    /// Not vulnerable to pure loss of stability at Level 1: the wave way or the simplified
    /// way (where allowed) meets R_PL1, the two being alternatives.
    pub pure_loss_not_vulnerable: bool,
    /// Not vulnerable to parametric rolling at Level 1, either way.
    pub parametric_not_vulnerable: bool,
    /// What was assumed, one line each.
    pub notes: Vec<String>,
}

/// R_PR from the bilge, CM and 100 Ak/(L B) (%, capped at 4).
///
/// The bilge-keel factor is 0.425 for CM ≥ 0.96 and 0.2125 for CM ≤ 0.94, with the linear
/// blend 10.625 CM − 9.775 between them. The blend's own end values (0.2125 at CM = 0.94,
/// 0.425 at 0.96) fix the lower branch: a factor of zero there, as this project's first
/// reading of the rule had it, would make R_PR jump at CM = 0.94, which a blend written to
/// join two branches does not do.
pub fn r_pr(sharp_bilge: bool, cm: f64, bilge_keel_ratio_percent: f64) -> f64 {
    let ratio = bilge_keel_ratio_percent.min(BILGE_KEEL_RATIO_CAP);
    if sharp_bilge {
        R_PR_SHARP_BILGE
    } else if cm >= 0.96 {
        R_PR_BASE + 0.425 * ratio
    } else if cm > 0.94 {
        R_PR_BASE + (10.625 * cm - 9.775) * ratio
    } else {
        R_PR_BASE + 0.2125 * ratio
    }
}

/// Displaced volume (m³), waterplane area (m²) and transverse waterplane inertia about the
/// centre of flotation (m⁴) of `ship` upright at even keel with its baseline at depth
/// `draught` (m).
pub fn even_keel_waterplane(ship: &Ship, draught: f64, ws: &mut Workspace) -> (f64, f64, f64) {
    let pose = Pose {
        x_g: 0.0,
        z_g: draught - ship.kg,
        heel: 0.0,
        trim: 0.0,
    };
    let im = immersed(&ship.body, &pose, ws);
    let awp = im.waterplane_area;
    let it = im.waterplane_moments[0] - awp * im.flotation[1].powi(2);
    (im.volume, awp, it)
}

/// The Level 1 checks of `ship` (KG free-surface corrected) in the loading whose
/// hydrostatic table is `table` and calm-water GM `gm_m`.
pub fn level1(
    ship: &Ship,
    table: &HydrostaticTable,
    gm_m: f64,
    beam_m: f64,
    inputs: &Level1Inputs,
) -> Result<(Level1, Vec<CriterionRow>)> {
    let mut notes = Vec::new();
    let l = ship.hull.lpp_m;
    let g = ship.g;
    let froude = inputs.service_speed_m_s.map(|v| v / (g * l).sqrt());
    let applies = froude.map(|f| f > PURE_LOSS_FROUDE);
    // Crest at the LCG and at every 0.1 L fore and aft: ten distinct positions on λ = L.
    let c0 = (ship.lcg - ship.hull.ap_x_m) / l;
    let positions: Vec<f64> = (-5..5).map(|k| c0 + CREST_STEP * k as f64).collect();
    let omega = (g * 2.0 * PI / l).sqrt();
    let wave_gm = |steepness: f64| -> Result<WaveGm> {
        let h = steepness * l;
        let wave = RegularWave::new(h, omega, 0.0, g);
        Ok((l, h, gm_in_wave(ship, &wave, &positions)?).into())
    };
    let pure = wave_gm(PURE_LOSS_STEEPNESS)?;
    let para = wave_gm(PARAMETRIC_STEEPNESS)?;
    let ratio = |dgm: f64| (gm_m > 0.0).then(|| dgm / gm_m);
    let ratio_wave = ratio(0.5 * (para.gm_max_m - para.gm_min_m));

    // Simplified formulas.
    let mut ws = Workspace::default();
    let d = 0.5 * (table.draft_aft_m + table.draft_fwd_m);
    let d_full = match inputs.full_load_draught_m {
        Some(v) => v,
        None => {
            notes.push(format!(
                "full-load draught taken as this loading's mean draught {d:.3} m (give it for δd_L)"
            ));
            d
        }
    };
    let depth = ship.hull.depth_m;
    let v = table.volume_m3;
    let (v_d, _, _) = even_keel_waterplane(ship, depth, &mut ws);
    let a_w = table.waterplane_area_m2;
    let applicability = (v_d - v) / (a_w * (depth - d));
    let low = |sw: f64| (d - 0.25 * d_full).min(l * sw / 2.0);
    let pl_low = d - low(PURE_LOSS_STEEPNESS);
    let (_, _, i_pl) = even_keel_waterplane(ship, pl_low, &mut ws);
    let gm_min_simplified = table.kb_m + i_pl / v - ship.kg;
    let pr_high = d + (depth - d).min(l * PARAMETRIC_STEEPNESS / 2.0);
    let pr_low = d - low(PARAMETRIC_STEEPNESS);
    let (_, _, i_h) = even_keel_waterplane(ship, pr_high, &mut ws);
    let (_, _, i_l) = even_keel_waterplane(ship, pr_low, &mut ws);
    let dgm1 = (i_h - i_l) / (2.0 * v);
    notes.push("simplified formulas evaluated at even keel at each draught".into());
    let simplified = Simplified {
        draught_m: d,
        full_load_draught_m: d_full,
        depth_m: depth,
        volume_m3: v,
        volume_to_depth_m3: v_d,
        waterplane_area_m2: a_w,
        kb_m: table.kb_m,
        applicability_ratio: applicability,
        applicable: applicability >= SIMPLIFIED_APPLICABILITY,
        pure_loss_draught_low_m: pl_low,
        pure_loss_inertia_low_m4: i_pl,
        pure_loss_gm_min_m: gm_min_simplified,
        parametric_draught_high_m: pr_high,
        parametric_draught_low_m: pr_low,
        parametric_inertia_high_m4: i_h,
        parametric_inertia_low_m4: i_l,
        parametric_delta_gm1_m: dgm1,
    };
    let bk_ratio = 100.0 * inputs.bilge_keel_area_m2 / (l * beam_m);
    if bk_ratio > BILGE_KEEL_RATIO_CAP {
        notes.push(format!(
            "100 Ak/(L B) = {bk_ratio:.2} capped at {BILGE_KEEL_RATIO_CAP} in R_PR"
        ));
    }
    let rpr = r_pr(inputs.sharp_bilge, table.cm, bk_ratio);
    let allowed = simplified.applicable;
    let pure_ok = pure.gm_min_m > R_PL1 || (allowed && gm_min_simplified > R_PL1);
    let ratio_simplified = ratio(dgm1);
    let para_ok = ratio_wave.is_some_and(|r| r <= rpr)
        || (allowed && ratio_simplified.is_some_and(|r| r <= rpr));
    let report = Level1 {
        pure_loss_not_vulnerable: pure_ok,
        parametric_not_vulnerable: para_ok,
        length_m: l,
        froude_number: froude,
        pure_loss_applies: applies,
        gm_m,
        pure_loss_wave: pure,
        parametric_wave: para,
        parametric_ratio_wave: ratio_wave,
        parametric_ratio_simplified: ratio_simplified,
        simplified,
        bilge_keel_ratio_percent: bk_ratio.min(BILGE_KEEL_RATIO_CAP),
        cm: table.cm,
        r_pr: rpr,
        notes,
    };
    Ok((report.clone(), rows(&report)))
}

/// The rows of the Level 1 checks.
fn rows(r: &Level1) -> Vec<CriterionRow> {
    let applies_note = match (r.froude_number, r.pure_loss_applies) {
        (Some(f), Some(false)) => format!(
            "applies only above Fn {PURE_LOSS_FROUDE}: Fn = {f:.3}, shown for information; {CAVEAT}"
        ),
        (Some(f), _) => format!("Fn = {f:.3}; {CAVEAT}"),
        (None, _) => format!(
            "no service speed given: applicability (Fn > {PURE_LOSS_FROUDE}) not checked; {CAVEAT}"
        ),
    };
    let strictly = |mut row: CriterionRow| {
        // GM_min must exceed R_PL1 (strict).
        row.pass = row.value.zip(row.required).is_some_and(|(v, r)| v > r);
        row
    };
    let mut out = Vec::new();
    let mut w = strictly(CriterionRow::at_least(
        SGISC,
        "2, pure loss of stability, Level 1 (wave)",
        &format!(
            "least GM on the wave λ = L, H = {:.3} m (0.0334 L)",
            r.pure_loss_wave.wave_height_m
        ),
        r.pure_loss_wave.gm_min_m,
        R_PL1,
        "m",
    ));
    w.note = Some(applies_note.clone());
    w.alternative = Some(PURE_LOSS_KEY.into());
    out.push(w);
    let s = &r.simplified;
    let mut ws = strictly(CriterionRow::at_least(
        SGISC,
        "2, pure loss of stability, Level 1 (simplified)",
        &format!(
            "GM_min = KB + I_L/V − KG at d_L = {:.3} m",
            s.pure_loss_draught_low_m
        ),
        s.pure_loss_gm_min_m,
        R_PL1,
        "m",
    ));
    ws.note = Some(simplified_note(s, &applies_note));
    if !s.applicable {
        ws.pass = false;
    }
    ws.alternative = Some(PURE_LOSS_KEY.into());
    out.push(ws);
    let mut p = CriterionRow::at_most(
        SGISC,
        "2, parametric rolling, Level 1 (wave)",
        &format!(
            "δGM1/GM on the wave λ = L, H = {:.3} m (0.0167 L)",
            r.parametric_wave.wave_height_m
        ),
        r.parametric_ratio_wave.unwrap_or(f64::NAN),
        r.r_pr,
        "-",
    );
    // δGM1/GM without a positive GM is 0/0 or of the wrong sign: the value is null, said why.
    let no_ratio = |row: &CriterionRow| {
        row.value.is_none().then(|| {
            if r.gm_m > 0.0 {
                "value null: δGM1/GM is not a finite number (GM in the wave could not be formed) and the row fails; ".to_string()
            } else {
                format!(
                    "value null: GM = {} m is not positive, so δGM1/GM has no meaning (the ship is not stable upright) and the row fails; ",
                    crate::error::shown_number(r.gm_m)
                )
            }
        })
    };
    p.note = Some(format!("{}{CAVEAT}", no_ratio(&p).unwrap_or_default()));
    p.alternative = Some(PARAMETRIC_KEY.into());
    out.push(p);
    let mut ps = CriterionRow::at_most(
        SGISC,
        "2, parametric rolling, Level 1 (simplified)",
        &format!(
            "δGM1/GM = (I_H − I_L)/(2 V GM) at d_H = {:.3} m, d_L = {:.3} m",
            s.parametric_draught_high_m, s.parametric_draught_low_m
        ),
        r.parametric_ratio_simplified.unwrap_or(f64::NAN),
        r.r_pr,
        "-",
    );
    ps.note = Some(format!(
        "{}{}",
        no_ratio(&ps).unwrap_or_default(),
        simplified_note(s, CAVEAT)
    ));
    if !s.applicable {
        ps.pass = false;
    }
    ps.alternative = Some(PARAMETRIC_KEY.into());
    out.push(ps);
    out
}

fn simplified_note(s: &Simplified, tail: &str) -> String {
    if s.applicable {
        format!(
            "(V_D − V)/(A_W (D − d)) = {:.2} ≥ 1: formula allowed, an alternative to the wave row (either meeting the standard is enough); {tail}",
            s.applicability_ratio
        )
    } else {
        format!(
            "(V_D − V)/(A_W (D − d)) = {:.2} < 1: the simplified formula is not allowed for this hull, use the wave row; {tail}",
            s.applicability_ratio
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R_PR is continuous in CM across both ends of the blend, and the bilge keels count
    /// on a fine ship too (DTMB 5415 has CM 0.818).
    #[test]
    fn r_pr_is_continuous_in_cm_and_counts_bilge_keels_below_0_94() {
        let r = 2.0;
        for cm in [0.94, 0.96] {
            let (lo, hi) = (r_pr(false, cm - 1e-9, r), r_pr(false, cm + 1e-9, r));
            assert!((lo - hi).abs() < 1e-6, "CM {cm}: {lo} / {hi}");
        }
        assert!((r_pr(false, 0.818, r) - (0.17 + 0.2125 * 2.0)).abs() < 1e-12);
        assert!((r_pr(false, 0.818, 0.0) - 0.17).abs() < 1e-12);
        // 100 Ak/(L B) is capped at 4: 0.17 + 0.425 × 4 = 1.87, the sharp-bilge value.
        assert!((r_pr(false, 0.98, 10.0) - 1.87).abs() < 1e-12);
        assert_eq!(r_pr(true, 0.5, 0.0), R_PR_SHARP_BILGE);
    }
}
