//! Heeling moments from their causes, as an officer names them: the wind of the IS Code's
//! weather criterion (steady lw1 and gust lw2, constant over heel as the Code takes them), a
//! weight shifted across the ship, a crane lifting a load over the side (the load hangs from
//! the boom head, so G also rises), passengers crowding to one side, a turn at speed, and the
//! plain constant lever or moment. Each is a heeling-lever curve over heel l(φ) (m; the moment
//! is Δ g l(φ)) with the rise of G it brings and a time shape (step, pulse, or the Code's
//! steady wind followed by the gust).
//!
//! Statics on a still-water GZ curve: the static heel is the first crossing of GZ(φ) with
//! the effective lever l(φ) + ΔKG sin φ; the dynamic heel is the energy balance
//! ∫ (GZ − l_eff) dφ = 0 from the heel at onset. The time domain can use [`HeelingMoment::at`]
//! for K = Δ g l(φ) and either raise KG by `kg_rise_m` or apply the sin φ term: they are the
//! same at constant displacement.
//! Depends on: `criteria::curve` (the GZ curve), `criteria::is_code` (wind lever), `error`.

use crate::criteria::curve::RightingCurve;
use crate::criteria::is_code::{steady_wind_lever, GUST_FACTOR};
use crate::error::round_trip;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// A heeling lever over heel (m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LeverCurve {
    /// l(φ) = constant + cos·cos φ + sin·sin φ: every cause of this module.
    Trig {
        /// Part independent of heel (m): wind as the Code takes it, a constant moment.
        constant_m: f64,
        /// Coefficient of cos φ (m): a weight moved across the ship, a turn.
        cos_m: f64,
        /// Coefficient of sin φ (m): a rise of G acting as a lever.
        sin_m: f64,
    },
    /// A tabulated lever: heels (deg, increasing) and levers (m), linear between points and
    /// held at the end values.
    Table {
        /// Heels (deg).
        heel_deg: Vec<f64>,
        /// Levers (m).
        lever_m: Vec<f64>,
    },
}

/// A tabulated lever (m) at heel `deg` (deg): linear between the points of `heel_deg`
/// (increasing, at least one) and `lever_m`, held at the end values. The one rule of
/// [`LeverCurve::Table`] and of the output's lever curve (`outputs::LeverCurveOut`).
pub fn table_lever(heel_deg: &[f64], lever_m: &[f64], deg: f64) -> f64 {
    let n = heel_deg.len().min(lever_m.len());
    if n == 1 || deg <= heel_deg[0] {
        return lever_m[0];
    }
    if deg >= heel_deg[n - 1] {
        return lever_m[n - 1];
    }
    let k = heel_deg[..n].partition_point(|&h| h <= deg).clamp(1, n - 1);
    let t = (deg - heel_deg[k - 1]) / (heel_deg[k] - heel_deg[k - 1]);
    lever_m[k - 1] + t * (lever_m[k] - lever_m[k - 1])
}

impl LeverCurve {
    /// A lever independent of heel (m).
    pub fn constant(lever_m: f64) -> Self {
        LeverCurve::Trig {
            constant_m: lever_m,
            cos_m: 0.0,
            sin_m: 0.0,
        }
    }

    /// Lever (m) at heel `phi` (rad).
    pub fn at(&self, phi: f64) -> f64 {
        match self {
            LeverCurve::Trig {
                constant_m,
                cos_m,
                sin_m,
            } => constant_m + cos_m * phi.cos() + sin_m * phi.sin(),
            LeverCurve::Table { heel_deg, lever_m } => {
                table_lever(heel_deg, lever_m, phi.to_degrees())
            }
        }
    }

    /// Work of the lever from `a` to `b` (m·rad), ∫ l dφ: exact for both forms.
    pub fn work(&self, a: f64, b: f64) -> f64 {
        match self {
            LeverCurve::Trig {
                constant_m,
                cos_m,
                sin_m,
            } => constant_m * (b - a) + cos_m * (b.sin() - a.sin()) - sin_m * (b.cos() - a.cos()),
            LeverCurve::Table { heel_deg, .. } => {
                // Piecewise linear in φ: trapezoids between a, the table's points and b.
                let (lo, hi, sign) = if a <= b { (a, b, 1.0) } else { (b, a, -1.0) };
                let mut xs = vec![lo];
                xs.extend(
                    heel_deg
                        .iter()
                        .map(|h| h.to_radians())
                        .filter(|&x| x > lo && x < hi),
                );
                xs.push(hi);
                sign * xs
                    .windows(2)
                    .map(|w| 0.5 * (w[1] - w[0]) * (self.at(w[0]) + self.at(w[1])))
                    .sum::<f64>()
            }
        }
    }

    fn check(&self, what: &str) -> Result<()> {
        match self {
            LeverCurve::Trig {
                constant_m,
                cos_m,
                sin_m,
            } => {
                if [constant_m, cos_m, sin_m].iter().all(|v| v.is_finite()) {
                    Ok(())
                } else {
                    Err(Error::field(what, "lever", "coefficients must be finite"))
                }
            }
            LeverCurve::Table { heel_deg, lever_m } => {
                if heel_deg.len() < 2 || heel_deg.len() != lever_m.len() {
                    return Err(Error::field(
                        what,
                        heel_deg.len(),
                        "a lever table needs at least two heels and one lever per heel",
                    ));
                }
                if heel_deg.iter().chain(lever_m).any(|v| !v.is_finite())
                    || heel_deg.windows(2).any(|w| w[1] <= w[0])
                {
                    return Err(Error::field(
                        what,
                        "table",
                        "heels must increase and every value be finite",
                    ));
                }
                Ok(())
            }
        }
    }
}

/// When the moment acts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TimeShape {
    /// Switched on at `onset_s` and kept.
    Step {
        /// Onset (s).
        onset_s: f64,
    },
    /// On from `onset_s` for `duration_s`.
    Pulse {
        /// Onset (s).
        onset_s: f64,
        /// Duration (s).
        duration_s: f64,
    },
    /// The weather criterion's sequence: the steady lever from the start, multiplied by
    /// `gust_factor` (the Code's 1.5) from `gust_onset_s` on.
    Gust {
        /// When the gust strikes (s).
        gust_onset_s: f64,
        /// Gust lever over steady lever.
        gust_factor: f64,
    },
}

impl TimeShape {
    /// Factor on the lever at time `t` (s).
    pub fn factor(&self, t: f64) -> f64 {
        match *self {
            TimeShape::Step { onset_s } => {
                if t >= onset_s {
                    1.0
                } else {
                    0.0
                }
            }
            TimeShape::Pulse {
                onset_s,
                duration_s,
            } => {
                if t >= onset_s && t < onset_s + duration_s {
                    1.0
                } else {
                    0.0
                }
            }
            TimeShape::Gust {
                gust_onset_s,
                gust_factor,
            } => {
                if t >= gust_onset_s {
                    gust_factor
                } else {
                    1.0
                }
            }
        }
    }
}

/// A heeling moment from a named cause.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeelingMoment {
    /// The cause, in words.
    pub cause: String,
    /// Heeling lever l(φ) (m) on the ship as loaded; the moment is Δ g l(φ).
    pub lever: LeverCurve,
    /// Rise of G (m) the cause brings (a load hanging from a boom head); not in `lever`.
    pub kg_rise_m: f64,
    /// When it acts.
    pub shape: TimeShape,
}

impl HeelingMoment {
    /// A cause switched on as a step at t = 0 with lever l(φ) = `cos_m` cos φ + `constant_m`.
    fn step(cause: String, constant_m: f64, cos_m: f64, kg_rise_m: f64) -> Self {
        HeelingMoment {
            cause,
            lever: LeverCurve::Trig {
                constant_m,
                cos_m,
                sin_m: 0.0,
            },
            kg_rise_m,
            shape: TimeShape::Step { onset_s: 0.0 },
        }
    }

    /// Lever (m) at heel `phi` (rad) and time `t` (s): shape × l(φ), without the rise of G.
    pub fn at(&self, t: f64, phi: f64) -> f64 {
        self.shape.factor(t) * self.lever.at(phi)
    }

    /// The lever with the rise of G as a lever, l(φ) + ΔKG sin φ (m), for statics on the
    /// GZ curve of the ship as loaded (GZ − ΔKG sin φ is the curve with G raised).
    pub fn effective_lever(&self, phi: f64) -> f64 {
        self.lever.at(phi) + self.kg_rise_m * phi.sin()
    }

    /// Work of the effective lever from `a` to `b` (rad), m·rad.
    pub fn effective_work(&self, a: f64, b: f64) -> f64 {
        self.lever.work(a, b) - self.kg_rise_m * (b.cos() - a.cos())
    }

    /// A constant lever (m), switched on as a step at t = 0.
    pub fn constant_lever(lever_m: f64) -> Result<Self> {
        finite("heeling.lever_m", lever_m)?;
        Ok(Self::step(
            format!("constant lever {lever_m:.4} m"),
            lever_m,
            0.0,
            0.0,
        ))
    }

    /// A constant moment (kN·m) on a ship of `displacement_t` (t) under gravity `g` (m/s²).
    pub fn constant_moment(moment_kn_m: f64, displacement_t: f64, g: f64) -> Result<Self> {
        finite("heeling.moment_kn_m", moment_kn_m)?;
        positive("loading.displacement_t", displacement_t)?;
        let l = moment_kn_m / (displacement_t * g);
        Ok(Self::step(
            format!("constant moment {moment_kn_m:.1} kN·m (lever {l:.4} m)"),
            l,
            0.0,
            0.0,
        ))
    }

    /// The weather criterion's wind (2.3): steady lever lw1 = P A Z /(m g) from the start,
    /// the gust lw2 = 1.5 lw1 from `gust_onset_s`; constant over heel as the Code takes them.
    /// `area_m2` above the waterline, its centre `centroid_above_waterline_m` above it,
    /// `underwater_centre_depth_m` the depth of the underwater lateral centre (about half the
    /// mean draught), `weight_n` = m g.
    pub fn weather_wind(
        area_m2: f64,
        centroid_above_waterline_m: f64,
        underwater_centre_depth_m: f64,
        weight_n: f64,
        gust_onset_s: f64,
    ) -> Result<Self> {
        positive("wind.area_m2", area_m2)?;
        non_negative(
            "wind.centroid_above_waterline_m",
            centroid_above_waterline_m,
        )?;
        non_negative("wind.underwater_centre_depth_m", underwater_centre_depth_m)?;
        positive("weight", weight_n)?;
        finite("wind.gust_onset_s", gust_onset_s)?;
        let z = centroid_above_waterline_m + underwater_centre_depth_m;
        let lw1 = steady_wind_lever(area_m2, z, weight_n);
        Ok(HeelingMoment {
            cause: format!(
                "wind of the weather criterion: steady lw1 = {lw1:.4} m, gust lw2 = {:.4} m from t = {} s",
                GUST_FACTOR * lw1,
                round_trip(gust_onset_s)
            ),
            lever: LeverCurve::constant(lw1),
            kg_rise_m: 0.0,
            shape: TimeShape::Gust {
                gust_onset_s,
                gust_factor: GUST_FACTOR,
            },
        })
    }

    /// A weight of `weight_t` (t) moved `transverse_m` (m, positive to starboard) across a
    /// ship of `displacement_t` (t) at the same height: l(φ) = w d cos φ/Δ.
    pub fn weight_shift(weight_t: f64, transverse_m: f64, displacement_t: f64) -> Result<Self> {
        non_negative("weight_shift.weight_t", weight_t)?;
        finite("weight_shift.transverse_m", transverse_m)?;
        positive("loading.displacement_t", displacement_t)?;
        let a = weight_t * transverse_m / displacement_t;
        Ok(Self::step(
            format!(
                "{} t moved {} m across: {a:.4} m·cos φ",
                round_trip(weight_t),
                round_trip(transverse_m)
            ),
            0.0,
            a,
            0.0,
        ))
    }

    /// A crane lifting a load already aboard, `weight_t` (t) with its centre at
    /// `load_kg_m` (m above the baseline) and `load_y_m` (m from the centreline), so that
    /// it hangs from the boom head at `head_height_m` above the baseline and `outreach_m`
    /// from the centreline (positive to starboard): the load acts at the boom head, so G
    /// moves w (outreach − y)/Δ across and rises w (h_head − kg_load)/Δ.
    pub fn crane_lift(
        weight_t: f64,
        load_kg_m: f64,
        load_y_m: f64,
        head_height_m: f64,
        outreach_m: f64,
        displacement_t: f64,
    ) -> Result<Self> {
        non_negative("crane.weight_t", weight_t)?;
        finite("crane.load_kg_m", load_kg_m)?;
        finite("crane.load_y_m", load_y_m)?;
        finite("crane.head_height_m", head_height_m)?;
        finite("crane.outreach_m", outreach_m)?;
        positive("loading.displacement_t", displacement_t)?;
        if weight_t >= displacement_t {
            return Err(Error::field(
                "crane.weight_t",
                weight_t,
                format!("must be less than the displacement {displacement_t} t"),
            ));
        }
        let a = weight_t * (outreach_m - load_y_m) / displacement_t;
        let rise = weight_t * (head_height_m - load_kg_m) / displacement_t;
        Ok(Self::step(
            format!(
                "crane: {weight_t} t hanging from the boom head {outreach_m} m out and {head_height_m} m up: {a:.4} m·cos φ, G {rise:.4} m higher"
            ),
            0.0,
            a,
            rise,
        ))
    }

    /// `persons` of `mass_per_person_kg` crowding to one side, their centre moved
    /// `transverse_m` (m): a weight shift.
    pub fn passenger_crowding(
        persons: f64,
        mass_per_person_kg: f64,
        transverse_m: f64,
        displacement_t: f64,
    ) -> Result<Self> {
        non_negative("crowding.persons", persons)?;
        positive("crowding.mass_per_person_kg", mass_per_person_kg)?;
        let mut m = Self::weight_shift(
            persons * mass_per_person_kg / 1000.0,
            transverse_m,
            displacement_t,
        )?;
        m.cause = format!(
            "{persons} passengers crowding {} m to one side",
            round_trip(transverse_m)
        );
        Ok(m)
    }

    /// A steady turn at `speed_m_s` on a radius `radius_m`: the centrifugal force m V²/R at
    /// G against the lateral resistance at `resistance_height_m` above the baseline (about
    /// half the draught), l(φ) = V²/(g R) (KG − z_R) cos φ. Mechanics, not the Code's
    /// turning criterion (whose formula `docs/criteria.md` could not confirm).
    pub fn turn(
        speed_m_s: f64,
        radius_m: f64,
        kg_m: f64,
        resistance_height_m: f64,
        g: f64,
    ) -> Result<Self> {
        non_negative("turn.speed_m_s", speed_m_s)?;
        positive("turn.radius_m", radius_m)?;
        finite("turn.resistance_height_m", resistance_height_m)?;
        let a = speed_m_s * speed_m_s / (g * radius_m) * (kg_m - resistance_height_m);
        Ok(Self::step(
            format!(
                "turn at {} m/s on a {} m radius: {a:.4} m·cos φ",
                round_trip(speed_m_s),
                round_trip(radius_m)
            ),
            0.0,
            a,
            0.0,
        ))
    }

    /// Check the lever (finite, a valid table).
    pub fn validate(&self) -> Result<()> {
        self.lever.check("heeling.lever")?;
        finite("heeling.kg_rise_m", self.kg_rise_m)
    }
}

fn finite(field: &str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::field(field, v, "must be a finite number"))
    }
}

fn non_negative(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::field(field, v, "must be a finite number, 0 or more"))
    }
}

fn positive(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::field(field, v, "must be a positive finite number"))
    }
}

/// Static heel (rad) under `moment` at its full value on `curve`: the first heel beyond
/// upright where GZ(φ) reaches l(φ) + ΔKG sin φ. None when GZ never reaches it (capsize).
/// A negative effective lever at upright heels to port: the heel is then negative.
pub fn static_heel(curve: &RightingCurve, moment: &HeelingMoment) -> Option<f64> {
    let l0 = moment.effective_lever(0.0);
    let side = if l0 < 0.0 { -1.0 } else { 1.0 };
    let f = |p: f64| side * (curve.gz(side * p) - moment.effective_lever(side * p));
    if l0 == 0.0 {
        return Some(0.0);
    }
    curve
        .first_crossing(0.0, curve.max_heel(), f)
        .map(|p| side * p)
}

/// Dynamic heel (rad): released at rest at heel `from` (rad) under `moment`, the ship
/// rolls to the first heel beyond the static one where ∫_from^φ (GZ − l_eff) dφ = 0. None
/// when the righting energy never balances the work (capsize within the curve).
pub fn dynamic_heel(curve: &RightingCurve, moment: &HeelingMoment, from: f64) -> Option<f64> {
    let stat = static_heel(curve, moment)?;
    let side = if stat < from { -1.0 } else { 1.0 };
    // Net energy from `from` to `from + side u`; it is least at the static heel and
    // returns to zero at the dynamic heel.
    let energy = |u: f64| {
        let p = from + side * u;
        side * (curve.area(from, p) - moment.effective_work(from, p))
    };
    let lo = (stat - from).abs().max(1e-9);
    let top = curve.max_heel() - side * from;
    curve
        .first_crossing(lo, top, energy)
        .map(|u| from + side * u)
}
