//! The outputs of the commands of `docs/interface.md` (`api` fills them; `api` re-exports
//! them): serde types whose field names are the public contract (never renamed). They read back too (every field defaults when absent, and
//! unknown fields are ignored), so the charts take the plain objects the page holds as they
//! are, with no mirror types.
//! Depends on: serde, `hydrostatics`, `hydrodynamics`, `dynamics`, `integrate` and `analysis`
//! (the result types they wrap), `heeling_causes` (the lever table's interpolation).

use crate::analysis::rao_time_domain::TimeDomainRao;
use crate::hydrodynamics::Coefficients;
use crate::hydrostatics::{Heeling, HydrostaticTable};
use serde::{Deserialize, Serialize};

/// Output of `hydrostatics`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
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

/// Output of `heeling`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct HeelingOut {
    /// Lever, moment and angles.
    #[serde(flatten)]
    pub heeling: Heeling,
    /// Upright GMt (m).
    pub gm_m: f64,
    /// Vanishing angle (deg).
    pub vanishing_angle_deg: Option<f64>,
    /// Where the moment comes from, in words: a cause, a lever as given, or the study mode
    /// that sizes the lever for a dynamic angle on this loading (and says so).
    pub moment_cause: String,
    /// The heeling lever against heel, as the statics and the time domain take it.
    pub lever_curve: LeverCurveOut,
    /// What the reader must know about the angles: why an angle is null (no heel where GZ
    /// reaches the lever, or the righting energy its work), the angle of loll, a GZ that dips
    /// below zero and rises again, and then where the run capsizes; absent when nothing.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// The heeling lever against heel: constant for a lever or moment as given, l cos φ for a
/// weight moved across (a crowd, a crane's load), plus ΔKG sin φ where a lift raises G.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LeverCurveOut {
    /// Heel (deg, signed as the roll: positive to starboard), −180° to 180° by 1°.
    pub heel_deg: Vec<f64>,
    /// The lever at that heel (m, positive heeling to starboard); the moment is Δ g times it.
    pub lever_m: Vec<f64>,
}

impl LeverCurveOut {
    /// The curve of `lever` (m, at heel φ rad) on the output's grid.
    pub fn of(lever: impl Fn(f64) -> f64) -> Self {
        let heel_deg: Vec<f64> = (-180..=180).map(f64::from).collect();
        let lever_m = heel_deg.iter().map(|d| lever(d.to_radians())).collect();
        LeverCurveOut { heel_deg, lever_m }
    }

    /// The lever (m) at heel `deg` (deg), linear between the grid's points, held at its ends
    /// (`heeling_causes::table_lever`); `None` for an empty curve.
    pub fn at(&self, deg: f64) -> Option<f64> {
        if self.heel_deg.is_empty() || self.lever_m.is_empty() {
            return None;
        }
        Some(crate::heeling_causes::table_lever(
            &self.heel_deg,
            &self.lever_m,
            deg,
        ))
    }
}

/// Integrator statistics in the output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StatsOut {
    /// Right-hand-side evaluations.
    pub rhs_evaluations: usize,
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Rejected steps.
    pub rejected_steps: usize,
}

impl From<crate::integrate::Stats> for StatsOut {
    fn from(s: crate::integrate::Stats) -> Self {
        StatsOut {
            rhs_evaluations: s.rhs_evaluations,
            accepted_steps: s.accepted_steps,
            rejected_steps: s.rejected_steps,
        }
    }
}

/// Time series of a simulation, every `OUTPUT_INTERVAL_S` from t = 0.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Series {
    /// Time (s).
    pub t_s: Vec<f64>,
    /// Surge: X_G − V t (m).
    pub surge_m: Vec<f64>,
    /// Heave of G from the still-water equilibrium, positive up (m).
    pub heave_m: Vec<f64>,
    /// Roll (deg), positive starboard down.
    pub roll_deg: Vec<f64>,
    /// Pitch (deg), positive bow up.
    pub pitch_deg: Vec<f64>,
    /// Surge velocity relative to the speed (m/s).
    pub surge_rate_m_s: Vec<f64>,
    /// Heave velocity, positive up (m/s).
    pub heave_rate_m_s: Vec<f64>,
    /// Roll rate (deg/s).
    pub roll_rate_deg_s: Vec<f64>,
    /// Pitch rate (deg/s).
    pub pitch_rate_deg_s: Vec<f64>,
    /// Heeling lever applied (m): moment/(Δ g).
    pub heeling_lever_m: Vec<f64>,
    /// Wave elevation at G (m, positive up): of the regular wave or the irregular sea; 0 in
    /// still water. Filled by `simulate` (empty in series other commands build).
    pub wave_elevation_at_g_m: Vec<f64>,
}

impl Series {
    /// Linear interpolation of column `ys` (one of this series' columns) at time `t` (s),
    /// clamped to the ends; `None` for an empty series.
    pub fn at(&self, ys: &[f64], t: f64) -> Option<f64> {
        let n = self.t_s.len().min(ys.len());
        if n == 0 {
            return None;
        }
        let i = self.t_s[..n].partition_point(|&x| x < t);
        if i == 0 {
            return Some(ys[0]);
        }
        if i >= n {
            return Some(ys[n - 1]);
        }
        let (t0, t1) = (self.t_s[i - 1], self.t_s[i]);
        let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
        Some(ys[i - 1] + f * (ys[i] - ys[i - 1]))
    }

    pub(crate) fn push(&mut self, r: [f64; 10]) {
        let cols = [
            &mut self.t_s,
            &mut self.surge_m,
            &mut self.heave_m,
            &mut self.roll_deg,
            &mut self.pitch_deg,
            &mut self.surge_rate_m_s,
            &mut self.heave_rate_m_s,
            &mut self.roll_rate_deg_s,
            &mut self.pitch_rate_deg_s,
            &mut self.heeling_lever_m,
        ];
        for (c, v) in cols.into_iter().zip(r) {
            c.push(v);
        }
    }
}

/// Loads along a simulation's series, split by origin (Earth axes, heave force positive
/// down, pitch moment positive bow up, roll moment about the body x axis): for checking the
/// radiation and diffraction terms and the pressure integral.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Loads {
    /// Hydrostatic + Froude–Krylov heave force (N), weight not included.
    pub pressure_heave_n: Vec<f64>,
    /// Hydrostatic + Froude–Krylov pitch moment (N·m).
    pub pressure_pitch_n_m: Vec<f64>,
    /// Hydrostatic + Froude–Krylov roll moment (N·m).
    pub pressure_roll_n_m: Vec<f64>,
    /// Radiation (damping and speed-restoring) heave force (N).
    pub radiation_heave_n: Vec<f64>,
    /// Radiation pitch moment (N·m).
    pub radiation_pitch_n_m: Vec<f64>,
    /// Diffraction surge force (N).
    pub diffraction_surge_n: Vec<f64>,
    /// Diffraction heave force (N).
    pub diffraction_heave_n: Vec<f64>,
    /// Diffraction pitch moment (N·m).
    pub diffraction_pitch_n_m: Vec<f64>,
    /// Roll damping moment (N·m).
    pub roll_damping_n_m: Vec<f64>,
    /// Surge control force (N).
    pub control_surge_n: Vec<f64>,
}

impl Loads {
    pub(crate) fn push(&mut self, l: &crate::dynamics::LoadBreakdown) {
        self.pressure_heave_n.push(l.pressure[1]);
        self.pressure_pitch_n_m.push(l.pressure[3]);
        self.pressure_roll_n_m.push(l.pressure[2]);
        self.radiation_heave_n.push(l.radiation_damping[1]);
        self.radiation_pitch_n_m.push(l.radiation_damping[2]);
        self.diffraction_surge_n.push(l.diffraction[0]);
        self.diffraction_heave_n.push(l.diffraction[1]);
        self.diffraction_pitch_n_m.push(l.diffraction[2]);
        self.roll_damping_n_m.push(l.roll_damping);
        self.control_surge_n.push(l.control);
    }
}

/// Wave elevation along the hull at the moment's onset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WaveProfile {
    /// Hull x from the AP (m).
    pub x_m: Vec<f64>,
    /// Elevation (m, positive up).
    pub elevation_m: Vec<f64>,
}

/// Output of `simulate`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SimulationOut {
    /// First roll peak after the moment, in its direction (deg); null if none came.
    pub dynamic_angle_deg: Option<f64>,
    /// Time of that peak (s).
    pub t_peak_s: Option<f64>,
    /// Largest |roll| after the onset (deg).
    pub max_roll_deg: f64,
    /// Mean roll over the second half of the response (deg).
    pub mean_roll_deg: f64,
    /// Still-water static angle of the lever (deg).
    pub static_angle_deg: Option<f64>,
    /// Still-water energy-balance dynamic angle of the lever (deg).
    pub energy_balance_dynamic_angle_deg: Option<f64>,
    /// Whether the roll passed the capsize angle.
    pub capsized: bool,
    /// Time of capsize (s).
    pub capsize_time_s: Option<f64>,
    /// Capsize angle used (deg): the still-water angle of vanishing stability of the
    /// positive range of GZ that holds the lever's static angle (the upright range without
    /// a static angle), at most 90°.
    pub capsize_angle_deg: f64,
    /// Onset of the moment (s).
    pub t_moment_s: f64,
    /// Heeling lever (m).
    pub lever_m: f64,
    /// Heeling moment (kN·m).
    pub moment_kn_m: f64,
    /// Crest position at the onset (x/Lpp).
    pub crest_position: f64,
    /// Natural roll period 2π kxx/√(g GM) (s).
    pub natural_roll_period_s: f64,
    /// Upright GMt (m).
    pub gm_m: f64,
    /// Encounter frequency (rad/s; 0 in still water).
    pub encounter_frequency_rad_s: f64,
    /// The irregular sea the run met (null for a regular wave or still water).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sea_state: Option<SeaStateOut>,
    /// Wave length (m), height (m).
    pub wave_length_m: Option<f64>,
    /// Wave height crest to trough (m).
    pub wave_height_m: Option<f64>,
    /// End of the start-up (s): ramp plus settling.
    pub settle_time_s: f64,
    /// Source of the radiation and diffraction terms.
    pub hydrodynamics: String,
    /// Integrator statistics (start-up and response).
    pub stats: StatsOut,
    /// Time series.
    pub series: Series,
    /// The loads along the same times, by origin: only when asked for
    /// (`SimulateOptions::loads`), as each sample costs one more pressure integral.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loads: Option<Loads>,
    /// Wave along the hull at the onset.
    pub wave_profile: WaveProfile,
    /// What was assumed or left out.
    pub notes: Vec<String>,
    /// The roll damping used, its source and (when estimated) Ikeda's components; absent
    /// when it is the hull file's (the built-in DTMB 5415: the paper's α and β).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<crate::roll_damping::DampingUsed>,
    /// Where the moment comes from, in words (as for `heeling`).
    pub moment_cause: String,
    /// Where the roll stands against the angles that matter.
    pub angle_limits: AngleLimits,
}

/// The largest roll of a run against the deck-edge immersion, downflooding, 40° and
/// vanishing angles (still water, the loading as given).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AngleLimits {
    /// Dynamic angle (deg): the first peak, as `dynamic_angle_deg`.
    pub dynamic_angle_deg: Option<f64>,
    /// Largest |roll| after the onset (deg), as `max_roll_deg`.
    pub max_roll_deg: f64,
    /// Heel at which the deck edge immerses in still water (deg); null if not within 90°.
    pub deck_edge_immersion_deg: Option<f64>,
    /// Downflooding angle given (`criteria.downflooding_angle_deg`); null if not given.
    pub downflooding_angle_deg: Option<f64>,
    /// The 40° of the IS Code's areas and GZ range (deg).
    pub forty_deg: f64,
    /// Still-water angle of vanishing stability (deg); null if none.
    pub vanishing_angle_deg: Option<f64>,
    /// The angles the largest roll reached or passed: `deck_edge`, `downflooding`, `40`,
    /// `vanishing`.
    pub reached: Vec<String>,
    /// One sentence saying where the roll stands.
    pub summary: String,
}

impl AngleLimits {
    /// The roll of a run (deg) that did not capsize against the angles (deg).
    pub fn new(
        dynamic_angle_deg: Option<f64>,
        max_roll_deg: f64,
        deck_edge_immersion_deg: Option<f64>,
        downflooding_angle_deg: Option<f64>,
        vanishing_angle_deg: Option<f64>,
    ) -> AngleLimits {
        Self::of_run(
            dynamic_angle_deg,
            max_roll_deg,
            deck_edge_immersion_deg,
            downflooding_angle_deg,
            vanishing_angle_deg,
            None,
        )
    }

    /// The roll of a run (deg) against the angles (deg); `capsize_angle_deg` when the run
    /// capsized, at that angle. A capsized ship goes past every angle, whatever its largest
    /// roll before the run stopped (which is the capsize angle, and may sit a hair below a
    /// mark equal to it): the sentence then says it capsized and every mark is reached, so
    /// it never reads "passed the capsize angle … stays below" the same angle.
    pub fn of_run(
        dynamic_angle_deg: Option<f64>,
        max_roll_deg: f64,
        deck_edge_immersion_deg: Option<f64>,
        downflooding_angle_deg: Option<f64>,
        vanishing_angle_deg: Option<f64>,
        capsize_angle_deg: Option<f64>,
    ) -> AngleLimits {
        let marks = [
            (
                "deck_edge",
                "the deck-edge immersion angle",
                deck_edge_immersion_deg,
            ),
            (
                "downflooding",
                "the downflooding angle",
                downflooding_angle_deg,
            ),
            ("40", "40°", Some(40.0)),
            (
                "vanishing",
                "the angle of vanishing stability",
                vanishing_angle_deg,
            ),
        ];
        let mut reached = Vec::new();
        let (mut past, mut below) = (Vec::new(), Vec::new());
        for (key, name, angle) in marks {
            // "40°" is its own value; the other marks are named and given.
            let words = |a: f64| {
                if key == "40" {
                    name.to_string()
                } else {
                    format!("{name} ({a:.1}°)")
                }
            };
            match angle {
                Some(a) if capsize_angle_deg.is_some() || max_roll_deg >= a => {
                    reached.push(key.to_string());
                    past.push(words(a));
                }
                Some(a) => below.push(words(a)),
                None => {}
            }
        }
        let mut summary = match capsize_angle_deg {
            Some(c) => format!("the ship capsized: the roll passed the capsize angle {c:.1}°"),
            None => format!("largest roll {max_roll_deg:.1}°"),
        };
        if !past.is_empty() {
            summary.push_str(&format!(
                "{} {}",
                if capsize_angle_deg.is_some() {
                    ", so it went past"
                } else {
                    " reaches or passes"
                },
                past.join(", ")
            ));
        }
        if !below.is_empty() {
            summary.push_str(&format!(
                "{} stays below {}",
                if past.is_empty() { "" } else { "; it" },
                below.join(", ")
            ));
        }
        if downflooding_angle_deg.is_none() {
            summary.push_str(" (downflooding angle not given: criteria.downflooding_angle_deg)");
        }
        AngleLimits {
            dynamic_angle_deg,
            max_roll_deg,
            deck_edge_immersion_deg,
            downflooding_angle_deg,
            forty_deg: 40.0,
            vanishing_angle_deg,
            reached,
            summary,
        }
    }
}

/// The irregular sea as it was discretised.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SeaStateOut {
    /// Number of components.
    pub components: usize,
    /// Significant wave height of the discretised sea, 4√m0 (m).
    pub hs_m: f64,
    /// Peak period of the spectrum (s); null for explicit components.
    pub tp_s: Option<f64>,
    /// Mean zero-upcrossing period of the spectrum (s); null for explicit components.
    pub tz_s: Option<f64>,
    /// Band the components cover (rad/s).
    pub band_rad_s: (f64, f64),
    /// Fraction of the spectrum's m0 inside the band.
    pub captured_fraction: f64,
    /// Effective number of components (Σa²)²/Σa⁴.
    pub effective_components: f64,
    /// Seed of the phases; null for explicit components.
    pub seed: Option<u64>,
    /// Heading (deg): 180 head sea, 0 following sea.
    pub heading_deg: f64,
    /// Encounter frequency of the peak (rad/s), where the constant radiation
    /// coefficients are taken.
    pub peak_encounter_frequency_rad_s: f64,
}

impl SeaStateOut {
    /// The summary of a resolved sea, met at `omega_e` (rad/s).
    pub fn of(sea: &crate::sea_state::SeaInput, omega_e: f64) -> SeaStateOut {
        let c = &sea.sea.components;
        SeaStateOut {
            components: c.components.len(),
            hs_m: c.hs(),
            tp_s: sea.spectrum.map(|s| s.tp()),
            tz_s: sea.spectrum.map(|s| s.zero_upcrossing_period()),
            band_rad_s: c.band,
            captured_fraction: c.captured_fraction,
            effective_components: c.effective_count(),
            seed: c.seed,
            heading_deg: sea.sea.heading.to_degrees(),
            peak_encounter_frequency_rad_s: omega_e,
        }
    }
}

/// Output of `sweep`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SweepOut {
    /// Crest positions (x/Lpp).
    pub crest_position: Vec<f64>,
    /// Dynamic angle at each (deg); null when no peak came (capsize first).
    pub dynamic_angle_deg: Vec<Option<f64>>,
    /// Largest |roll| (deg).
    pub max_roll_deg: Vec<f64>,
    /// Capsized.
    pub capsized: Vec<bool>,
    /// Onset times (s).
    pub t_moment_s: Vec<f64>,
    /// Still-water energy-balance dynamic angle of the lever (deg), the reference line.
    pub energy_balance_dynamic_angle_deg: Option<f64>,
    /// Heeling lever (m).
    pub lever_m: f64,
    /// Integrator statistics of the whole sweep (shared start-up once).
    pub stats: Option<StatsOut>,
    /// The roll damping used, its source and (when estimated) Ikeda's components; absent
    /// when it is the hull file's (the built-in DTMB 5415: the paper's α and β).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<crate::roll_damping::DampingUsed>,
}

/// Output of `coefficients`: arrays aligned with `omega_rad_s`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CoefficientsOut {
    /// Wave frequency (rad/s).
    pub omega_rad_s: Vec<f64>,
    /// Encounter frequency (rad/s).
    pub omega_e_rad_s: Vec<f64>,
    /// Added masses (kg, kg·m, kg·m²).
    pub a11: Vec<f64>,
    #[allow(missing_docs)]
    pub a33: Vec<f64>,
    #[allow(missing_docs)]
    pub a35: Vec<f64>,
    #[allow(missing_docs)]
    pub a53: Vec<f64>,
    #[allow(missing_docs)]
    pub a55: Vec<f64>,
    /// Damping (N·s/m, N·s, N·m·s).
    pub b11: Vec<f64>,
    #[allow(missing_docs)]
    pub b33: Vec<f64>,
    #[allow(missing_docs)]
    pub b35: Vec<f64>,
    #[allow(missing_docs)]
    pub b53: Vec<f64>,
    #[allow(missing_docs)]
    pub b55: Vec<f64>,
    /// Total excitation (Froude–Krylov + diffraction) per metre of wave amplitude: amplitude
    /// (N/m, N/m, N·m/m) and phase (deg) relative to the wave at G, F = a|f|cos(ψ_G + phase);
    /// heave positive down, pitch bow up.
    pub f1_amplitude: Vec<f64>,
    #[allow(missing_docs)]
    pub f1_phase_deg: Vec<f64>,
    #[allow(missing_docs)]
    pub f3_amplitude: Vec<f64>,
    #[allow(missing_docs)]
    pub f3_phase_deg: Vec<f64>,
    #[allow(missing_docs)]
    pub f5_amplitude: Vec<f64>,
    #[allow(missing_docs)]
    pub f5_phase_deg: Vec<f64>,
    /// Diffraction part alone, same convention.
    pub f3_diffraction_amplitude: Vec<f64>,
    #[allow(missing_docs)]
    pub f3_diffraction_phase_deg: Vec<f64>,
    #[allow(missing_docs)]
    pub f5_diffraction_amplitude: Vec<f64>,
    #[allow(missing_docs)]
    pub f5_diffraction_phase_deg: Vec<f64>,
    /// Source of the coefficients.
    pub method: String,
}

impl CoefficientsOut {
    /// Append the coefficients at one frequency; `method` becomes theirs.
    pub(crate) fn push(&mut self, c: &Coefficients) {
        let ex = c.excitation();
        self.omega_rad_s.push(c.omega);
        self.omega_e_rad_s.push(c.omega_e);
        for (v, x) in [
            (&mut self.a11, c.a11),
            (&mut self.a33, c.a33),
            (&mut self.a35, c.a35),
            (&mut self.a53, c.a53),
            (&mut self.a55, c.a55),
            (&mut self.b11, c.b11),
            (&mut self.b33, c.b33),
            (&mut self.b35, c.b35),
            (&mut self.b53, c.b53),
            (&mut self.b55, c.b55),
            (&mut self.f1_amplitude, ex[0].norm()),
            (&mut self.f1_phase_deg, ex[0].arg().to_degrees()),
            (&mut self.f3_amplitude, ex[1].norm()),
            (&mut self.f3_phase_deg, ex[1].arg().to_degrees()),
            (&mut self.f5_amplitude, ex[2].norm()),
            (&mut self.f5_phase_deg, ex[2].arg().to_degrees()),
            (&mut self.f3_diffraction_amplitude, c.f3_diff.norm()),
            (
                &mut self.f3_diffraction_phase_deg,
                c.f3_diff.arg().to_degrees(),
            ),
            (&mut self.f5_diffraction_amplitude, c.f5_diff.norm()),
            (
                &mut self.f5_diffraction_phase_deg,
                c.f5_diff.arg().to_degrees(),
            ),
        ] {
            v.push(x);
        }
        self.method = c.method.clone();
    }
}

/// Output of `rao`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RaoOut {
    /// Wave frequency (rad/s).
    pub omega_rad_s: Vec<f64>,
    /// Encounter frequency (rad/s).
    pub omega_e_rad_s: Vec<f64>,
    /// Heave amplitude per wave amplitude, from the linear equations.
    pub heave_per_a: Vec<f64>,
    /// Pitch amplitude per wave slope k a, from the linear equations.
    pub pitch_per_ka: Vec<f64>,
    /// Heave phase (deg) relative to the wave crest at G, heave down positive.
    pub heave_phase_deg: Vec<f64>,
    /// Pitch phase (deg) relative to the wave crest at G, bow up positive.
    pub pitch_phase_deg: Vec<f64>,
    /// The same from the time domain (Fourier coefficient at ω_e of the simulated motion
    /// over the last whole encounter periods), when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_domain: Option<TimeDomainRao>,
    /// Roll amplitude per wave slope k a from the linear roll equation of the time domain
    /// (`hydrodynamics::roll_rao`), at an oblique heading only (none in head and following
    /// seas, where a symmetric hull does not roll at first order).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub roll_per_ka: Option<Vec<f64>>,
    /// Roll phase (deg, starboard down positive) relative to the wave crest at G, with
    /// `roll_per_ka`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub roll_phase_deg: Option<Vec<f64>>,
    /// Source of the coefficients.
    pub method: String,
}

/// Output of `spectrum`: the amplitude spectrum of the roll after the moment's onset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SpectrumOut {
    /// The spectrum (roll amplitude in deg per bin).
    #[serde(flatten)]
    pub spectrum: crate::analysis::spectrum::Spectrum,
    /// The largest peaks (ω rad/s, amplitude deg), interpolated.
    pub peaks: Vec<(f64, f64)>,
    /// Natural roll frequency 2π/T_n (rad/s).
    pub natural_roll_frequency_rad_s: f64,
    /// Encounter frequency (rad/s; 0 in still water).
    pub encounter_frequency_rad_s: f64,
}

/// Output of `mathieu`: the Ince–Strutt chart and the ship's point on it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MathieuOut {
    /// Stability chart on a δ–ε grid.
    pub chart: crate::analysis::mathieu::Chart,
    /// The ship's operating point and verdict.
    pub operating_point: crate::analysis::mathieu::OperatingPoint,
    /// Mean GM in the wave (m).
    pub gm_mean_m: f64,
    /// Amplitude of the GM variation (m), half its range.
    pub gm_amplitude_m: f64,
    /// Encounter frequency (rad/s).
    pub encounter_frequency_rad_s: f64,
    /// The pressure on the hull of the GM in the wave: `hydrostatic` (below the local
    /// surface, the default) or `stretched` (the time domain's), as `gm-wave`'s.
    pub pressure: crate::analysis::gm_wave::WavePressure,
    /// The same in words.
    pub pressure_model: String,
}

/// A hull's mesh and what it floats like at one loading (`meshFigures`): the numbers the
/// page sets side by side for an imported mesh and its time-domain mesh (`mesh_stations`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeshFigures {
    /// Panels of the mesh.
    pub panels: usize,
    /// Sections an imported mesh was cut into (null: the mesh as it is).
    pub mesh_stations: Option<u32>,
    /// Volume the closed mesh encloses (m³).
    pub enclosed_volume_m3: f64,
    /// The loading floated (displacement t, KG, LCG, kxx, kyy m), every field given.
    pub loading: crate::scenario::Loading,
    /// Draft at midships of the upright equilibrium (m).
    pub draft_m: f64,
    /// Upright GMt (m).
    pub gmt_m: f64,
    /// GZ at 30° of heel, free in sinkage and trim (m).
    pub gz_30_m: f64,
}

/// An imported mesh against its time-domain mesh at the same loading (`meshComparison`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeshComparison {
    /// The mesh as it is.
    pub full: MeshFigures,
    /// The mesh cut into `mesh_stations` sections and panelled at `mesh` density.
    pub coarse: MeshFigures,
}

/// Output of `criteria`: the verdicts of the rules on the scenario's loading
/// ([`CriteriaReport`](crate::criteria::CriteriaReport), flattened), and with
/// `--time-domain` the weather criterion's scenario run in the time domain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriteriaOut {
    /// The verdicts and the quantities behind them.
    #[serde(flatten)]
    pub report: crate::criteria::CriteriaReport,
    /// Hull name.
    pub hull: String,
    /// The weather criterion in the time domain (with `--time-domain` and the windage).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weather_time_domain: Option<WeatherTimeDomain>,
}

/// The weather criterion's scenario (steady wind, rolled to windward by φ1, then the gust)
/// run in the time domain beside the Code's a/b balance.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WeatherTimeDomain {
    /// Heel the gust finds the ship at, φ0 − φ1 (deg).
    pub roll_back_heel_deg: f64,
    /// Gust lever lw2 (m).
    pub gust_lever_m: f64,
    /// Where the righting energy from φ0 − φ1 balances the gust's work, the angle at which
    /// area b has matched area a (deg); null if it never does within the curve.
    pub area_balance_angle_deg: Option<f64>,
    /// End of area b, φ2 (deg).
    pub phi2_deg: f64,
    /// The run in still water with the scenario's damping.
    pub still_water: WeatherRun,
    /// The run in the scenario's wave (null without one).
    pub wave: Option<WeatherRun>,
    /// What the runs assumed.
    pub notes: Vec<String>,
}

/// One time-domain run of the weather scenario.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WeatherRun {
    /// First roll peak after the gust (deg); null if none came.
    pub dynamic_angle_deg: Option<f64>,
    /// Largest |roll| after the gust (deg).
    pub max_roll_deg: f64,
    /// Whether it capsized.
    pub capsized: bool,
    /// Where the roll stands against the deck-edge, downflooding, 40° and vanishing angles.
    pub angle_limits: AngleLimits,
    /// The wave, in words ("still water", or length, height and heading).
    pub sea: String,
}

/// One threshold's exceedance probability with its confidence interval.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ExceedanceOut {
    /// What the threshold is: `30°`, `40°`, `deck edge`, `downflooding`, `vanishing`, or
    /// the user's.
    pub name: String,
    /// Threshold (deg).
    pub threshold_deg: f64,
    /// Samples that exceeded it (capsizes included).
    pub exceed: usize,
    /// Samples.
    pub n: usize,
    /// Estimated probability k/n.
    pub probability: f64,
    /// Lower end of the Clopper–Pearson interval.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Confidence level of the interval.
    pub confidence: f64,
}

impl ExceedanceOut {
    pub(crate) fn of(name: &str, threshold: f64, e: &crate::sea::statistics::Exceedance) -> Self {
        ExceedanceOut {
            name: name.to_string(),
            threshold_deg: threshold.to_degrees(),
            exceed: e.exceed,
            n: e.n,
            probability: e.p,
            lower: e.lower,
            upper: e.upper,
            confidence: e.confidence,
        }
    }
}

/// How one threshold's estimate converges with the number of samples.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ConvergenceOut {
    /// The threshold's name.
    pub name: String,
    /// Threshold (deg).
    pub threshold_deg: f64,
    /// Number of samples (seed by seed, onset by onset).
    pub n: Vec<usize>,
    /// Estimate after n samples.
    pub probability: Vec<f64>,
    /// Lower end of its interval.
    pub lower: Vec<f64>,
    /// Upper end.
    pub upper: Vec<f64>,
}

/// Output of `probability`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ProbabilityOut {
    /// The dynamic angle of each onset in the moment's direction (deg); a capsize gives
    /// the capsize angle (and `capsized`).
    pub dynamic_angle_deg: Vec<f64>,
    /// Onset times (s).
    pub t_moment_s: Vec<f64>,
    /// Roll at each onset (deg).
    pub roll_at_onset_deg: Vec<f64>,
    /// Seed of each onset's realisation.
    pub seed: Vec<u64>,
    /// Whether each branch capsized before its first peak.
    pub capsized: Vec<bool>,
    /// Index of each onset on its realisation (its slot, 0 to `onsets` − 1).
    pub onset_index: Vec<usize>,
    /// Whether each branch ended without a peak.
    pub without_peak: Vec<bool>,
    /// Branches that ended without a peak (their sample is the largest roll towards the
    /// moment).
    pub no_peak: usize,
    /// Exceedance of each threshold, by angle.
    pub exceedance: Vec<ExceedanceOut>,
    /// Convergence of each threshold's estimate.
    pub convergence: Vec<ConvergenceOut>,
    /// Histogram of the dynamic angles of the branches that did not capsize: bin edges
    /// (deg).
    pub histogram_edges_deg: Vec<f64>,
    /// Counts per bin.
    pub histogram_counts: Vec<usize>,
    /// Exceedance curve: angles (deg), sorted …
    pub exceedance_curve_deg: Vec<f64>,
    /// … and the probability of exceeding each (Weibull plotting position i/(n+1)).
    pub exceedance_curve_probability: Vec<f64>,
    /// Confidence band of the exceedance curve: angles (deg, up to 1000 of the sorted
    /// ones) …
    pub exceedance_band_deg: Vec<f64>,
    /// … and the Clopper–Pearson interval of the fraction of samples above each.
    pub exceedance_band_lower: Vec<f64>,
    /// (upper end)
    pub exceedance_band_upper: Vec<f64>,
    /// The share of the onsets this result holds (null: all of them).
    pub part: Option<crate::requests::ProbabilityPart>,
    /// Onsets per realisation.
    pub onsets: usize,
    /// Realisations' seeds.
    pub seeds: Vec<u64>,
    /// Length of each realisation after the start-up (s).
    pub record_s: f64,
    /// The record divided by the onsets: one onset is drawn in each slot (s).
    pub slot_s: f64,
    /// Still-water energy-balance dynamic angle of the lever (deg), for reference.
    pub energy_balance_dynamic_angle_deg: Option<f64>,
    /// Heeling lever (m).
    pub lever_m: f64,
    /// Capsize angle (deg).
    pub capsize_angle_deg: f64,
    /// Natural roll period (s).
    pub natural_roll_period_s: f64,
    /// End of the start-up (s).
    pub settle_time_s: f64,
    /// The sea.
    pub sea_state: SeaStateOut,
    /// Source of the radiation and diffraction terms.
    pub hydrodynamics: String,
    /// Integrator statistics.
    pub stats: StatsOut,
    /// The downflooding threshold used (deg); null when neither the option nor the scenario
    /// gave one.
    pub downflooding_angle_deg: Option<f64>,
    /// Where it came from: `option` (the request's `downflooding_deg`, CLI
    /// `--downflooding`), `scenario` (`criteria.downflooding_angle_deg`) or `none`.
    pub downflooding_source: String,
    /// What was assumed or left out.
    pub notes: Vec<String>,
    /// The roll damping used, its source and (when estimated) Ikeda's components; absent
    /// when it is the hull file's (the built-in DTMB 5415: the paper's α and β).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<crate::roll_damping::DampingUsed>,
}

/// A fitted distribution of roll maxima.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MaximaFitOut {
    /// Weibull shape k (2 for Rayleigh).
    pub shape: f64,
    /// Weibull scale λ (deg); Rayleigh σ = λ/√2.
    pub scale_deg: f64,
    /// Most probable largest |roll| in an hour (deg).
    pub largest_in_an_hour_deg: f64,
}

/// Output of `roll-stats`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RollStatsOut {
    /// Roll maxima about the mean, one a cycle on each side (deg), pooled.
    pub maxima_deg: Vec<f64>,
    /// Mean roll (deg).
    pub mean_roll_deg: f64,
    /// Standard deviation of roll (deg).
    pub std_roll_deg: f64,
    /// Significant roll amplitude 2σ (deg).
    pub significant_roll_amplitude_deg: f64,
    /// Zero up-crossing period of roll (s).
    pub tz_s: f64,
    /// Rayleigh fit (maximum likelihood).
    pub rayleigh: MaximaFitOut,
    /// Weibull fit (maximum likelihood).
    pub weibull: MaximaFitOut,
    /// Maxima in an hour, both sides: 2·3600/Tz.
    pub maxima_per_hour: f64,
    /// Largest |roll| observed (deg).
    pub largest_observed_deg: f64,
    /// Record analysed over all seeds (s).
    pub analysed_s: f64,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// The sea.
    pub sea_state: SeaStateOut,
    /// Natural roll period (s).
    pub natural_roll_period_s: f64,
    /// Source of the radiation and diffraction terms.
    pub hydrodynamics: String,
    /// Integrator statistics.
    pub stats: StatsOut,
    /// What was assumed or left out.
    pub notes: Vec<String>,
    /// The roll damping used, its source and (when estimated) Ikeda's components; absent
    /// when it is the hull file's (the built-in DTMB 5415: the paper's α and β).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<crate::roll_damping::DampingUsed>,
}
