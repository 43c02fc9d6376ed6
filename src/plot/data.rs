//! What the charts read: the parts of the `api` results they draw, as serde types that can
//! be read back from the plain JS objects the page holds (the `api` outputs only serialise).
//! Unknown fields are ignored and absent ones default, so a whole `simulate()` or
//! `hydrostatics()` result can be passed as it is.
//! Depends on: serde, `api` (conversions from its results).

use crate::api::{HydrostaticsOut, SimulationOut, SweepOut};
use serde::{Deserialize, Serialize};

/// Time series of a run (the columns the charts use).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SeriesView {
    /// Time (s).
    pub t_s: Vec<f64>,
    /// Roll (deg), positive starboard down.
    pub roll_deg: Vec<f64>,
    /// Heave (m, up).
    pub heave_m: Vec<f64>,
    /// Pitch (deg, bow up).
    pub pitch_deg: Vec<f64>,
    /// Heeling lever applied (m).
    pub heeling_lever_m: Vec<f64>,
}

impl SeriesView {
    /// Linear interpolation of column `ys` at time `t` (clamped to the ends).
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
}

/// Wave elevation along the hull at the onset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ProfileView {
    /// Hull x from the AP (m).
    pub x_m: Vec<f64>,
    /// Elevation (m, up).
    pub elevation_m: Vec<f64>,
}

/// The parts of a `simulate()` result the charts draw.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SimulationView {
    /// First roll peak after the onset (deg).
    pub dynamic_angle_deg: Option<f64>,
    /// Time of that peak (s).
    pub t_peak_s: Option<f64>,
    /// Largest |roll| after the onset (deg).
    pub max_roll_deg: f64,
    /// Mean roll over the second half of the response (deg).
    pub mean_roll_deg: f64,
    /// Still-water static angle (deg).
    pub static_angle_deg: Option<f64>,
    /// Still-water energy-balance dynamic angle (deg).
    pub energy_balance_dynamic_angle_deg: Option<f64>,
    /// Capsized.
    pub capsized: bool,
    /// Time of capsize (s).
    pub capsize_time_s: Option<f64>,
    /// Capsize angle (deg).
    pub capsize_angle_deg: f64,
    /// Onset of the moment (s).
    pub t_moment_s: f64,
    /// Heeling lever (m).
    pub lever_m: f64,
    /// Crest position at the onset (x/Lpp).
    pub crest_position: f64,
    /// Wave length (m).
    pub wave_length_m: Option<f64>,
    /// Wave height (m).
    pub wave_height_m: Option<f64>,
    /// Time series.
    pub series: SeriesView,
    /// Wave along the hull at the onset.
    pub wave_profile: ProfileView,
}

impl From<&SimulationOut> for SimulationView {
    fn from(s: &SimulationOut) -> Self {
        SimulationView {
            dynamic_angle_deg: s.dynamic_angle_deg,
            t_peak_s: s.t_peak_s,
            max_roll_deg: s.max_roll_deg,
            mean_roll_deg: s.mean_roll_deg,
            static_angle_deg: s.static_angle_deg,
            energy_balance_dynamic_angle_deg: s.energy_balance_dynamic_angle_deg,
            capsized: s.capsized,
            capsize_time_s: s.capsize_time_s,
            capsize_angle_deg: s.capsize_angle_deg,
            t_moment_s: s.t_moment_s,
            lever_m: s.lever_m,
            crest_position: s.crest_position,
            wave_length_m: s.wave_length_m,
            wave_height_m: s.wave_height_m,
            series: SeriesView {
                t_s: s.series.t_s.clone(),
                roll_deg: s.series.roll_deg.clone(),
                heave_m: s.series.heave_m.clone(),
                pitch_deg: s.series.pitch_deg.clone(),
                heeling_lever_m: s.series.heeling_lever_m.clone(),
            },
            wave_profile: ProfileView {
                x_m: s.wave_profile.x_m.clone(),
                elevation_m: s.wave_profile.elevation_m.clone(),
            },
        }
    }
}

/// The equilibrium the wave-profile chart floats the hull at (from `hydrostatics()`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FloatingView {
    /// Draft at the AP (m).
    pub draft_aft_m: f64,
    /// Draft at the FP (m).
    pub draft_fwd_m: f64,
    /// Draft at midships (m).
    pub draft_m: f64,
    /// Trim (deg, bow up).
    pub trim_deg: f64,
    /// LCG from the AP (m).
    pub lcg_m: f64,
}

impl From<&HydrostaticsOut> for FloatingView {
    fn from(h: &HydrostaticsOut) -> Self {
        FloatingView {
            draft_aft_m: h.table.draft_aft_m,
            draft_fwd_m: h.table.draft_fwd_m,
            draft_m: h.table.draft_m,
            trim_deg: h.table.trim_deg,
            lcg_m: h.lcg_m,
        }
    }
}

/// One sweep drawn on the dynamic-angle chart: a named run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SweepRun {
    /// Name in the legend, e.g. "head 0 m/s H=λ/50".
    pub name: String,
    /// Crest positions (x/Lpp).
    pub crest_position: Vec<f64>,
    /// Dynamic angle (deg); null where the ship capsized before a peak.
    pub dynamic_angle_deg: Vec<Option<f64>>,
    /// Capsized at each position.
    pub capsized: Vec<bool>,
    /// Still-water energy-balance dynamic angle of the run's lever (deg).
    pub energy_balance_dynamic_angle_deg: Option<f64>,
}

impl SweepRun {
    /// A named run from a `sweep()` result.
    pub fn new(name: &str, s: &SweepOut) -> Self {
        SweepRun {
            name: name.to_string(),
            crest_position: s.crest_position.clone(),
            dynamic_angle_deg: s.dynamic_angle_deg.clone(),
            capsized: s.capsized.clone(),
            energy_balance_dynamic_angle_deg: s.energy_balance_dynamic_angle_deg,
        }
    }
}
