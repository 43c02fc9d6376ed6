//! The options of the commands besides the scenario, as the CLI's flags and the wasm
//! functions' option objects give them: the heel range of `gz` and `gz-wave` with each
//! command's limits, the crest positions of `sweep` and `gm-wave`, the frequencies of
//! `coefficients` and `rao`, the loads export of `simulate`. Each checks itself with messages
//! naming its fields (the CLI says which option set them); the defaults here are the only
//! ones (the CLI's flags take theirs from them).
//! Depends on: serde, `hydrostatics` (the GZ defaults), `analysis::crest_sweep` (the check
//! of a crest position), `error`.

use crate::analysis::crest_sweep::check_position;
use crate::hydrostatics::GzOptions;
use crate::{Error, Result};

/// Options of `gz` and `gz-wave`: the heel range.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GzRequest {
    /// Largest heel (deg).
    pub heel_max_deg: f64,
    /// Heel step (deg).
    pub heel_step_deg: f64,
}

impl Default for GzRequest {
    /// The still-water curve's range (`gz`): 0 to 90° by 2°.
    fn default() -> Self {
        let d = GzOptions::default();
        GzRequest {
            heel_max_deg: d.heel_max_deg,
            heel_step_deg: d.heel_step_deg,
        }
    }
}

/// The heel range a command accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeelLimits {
    /// Largest `heel_max_deg` (deg).
    pub max_heel_deg: f64,
    /// Smallest `heel_step_deg` (deg).
    pub min_step_deg: f64,
}

/// `gz`: any heel up to 180°, steps down to 0.1°.
pub const GZ_LIMITS: HeelLimits = HeelLimits {
    max_heel_deg: 180.0,
    min_step_deg: 0.1,
};
/// `gz-wave`: heels up to 90° (the quasi-static balance on the wave is found upright-side
/// up), steps down to 0.5° (each heel is a balance in sinkage and trim on the wave).
pub const GZ_WAVE_LIMITS: HeelLimits = HeelLimits {
    max_heel_deg: 90.0,
    min_step_deg: 0.5,
};

impl GzRequest {
    /// The range of `gz-wave` when none is given: 0 to 60° by 5°.
    pub const IN_WAVE: GzRequest = GzRequest {
        heel_max_deg: 60.0,
        heel_step_deg: 5.0,
    };

    /// Check the range against a command's limits.
    pub fn check(&self, limits: HeelLimits) -> Result<()> {
        let (max, step) = (self.heel_max_deg, self.heel_step_deg);
        if !(max.is_finite() && max > 0.0 && max <= limits.max_heel_deg) {
            return Err(Error::field(
                "heel_max_deg",
                max,
                format!("must be in (0, {}] deg", limits.max_heel_deg),
            ));
        }
        if !(step.is_finite() && step >= limits.min_step_deg && step <= max) {
            return Err(Error::field(
                "heel_step_deg",
                step,
                format!(
                    "must be between {} deg and heel_max_deg",
                    limits.min_step_deg
                ),
            ));
        }
        Ok(())
    }
}

/// Options of `simulate` (`api::simulate_with`).
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulateOptions {
    /// Export the loads by origin (pressure, radiation, diffraction, roll damping, control)
    /// at every output sample. Off by default: it re-evaluates the model at each sample,
    /// about a third more pressure integrals than the run itself at the default tolerances.
    pub loads: bool,
}

/// Options of `sweep`: crest positions from..=to by step (x/Lpp).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepRequest {
    /// First crest position.
    pub from: f64,
    /// Last crest position.
    pub to: f64,
    /// Step.
    pub step: f64,
    /// Run each branch for the whole duration (max roll over the run); false stops each
    /// branch after its first swing (max roll is then over the first swing).
    pub full: bool,
}

impl Default for SweepRequest {
    fn default() -> Self {
        SweepRequest {
            from: 0.0,
            to: 1.0,
            step: 0.05,
            full: true,
        }
    }
}

impl SweepRequest {
    /// The crest positions, validated.
    pub fn positions(&self) -> Result<Vec<f64>> {
        check_position("crest.from", self.from)?;
        check_position("crest.to", self.to)?;
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= 1.0) {
            return Err(Error::field("crest.step", self.step, "must be in (0, 1]"));
        }
        if self.to < self.from {
            return Err(Error::field(
                "crest.to",
                self.to,
                "must not be below crest.from",
            ));
        }
        let n = ((self.to - self.from) / self.step + 1e-9).floor();
        let most = crate::budget::MAX_ITEMS;
        if n + 1.0 > most as f64 {
            return Err(Error::field(
                "crest.step",
                self.step,
                format!(
                    "gives {} crest positions from crest.from to crest.to, more than {most}",
                    crate::error::shown_number(n + 1.0)
                ),
            ));
        }
        Ok((0..=n as usize)
            .map(|i| ((self.from + i as f64 * self.step) * 1e9).round() / 1e9)
            .collect())
    }
}

/// Options of `gm-wave`: crest positions from..=to by step (x/Lpp).
pub type GmWaveRequest = SweepRequest;

/// Frequencies FROM..=TO by STEP (rad/s).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OmegaRange {
    /// First (rad/s).
    pub from: f64,
    /// Last (rad/s).
    pub to: f64,
    /// Step (rad/s).
    pub step: f64,
}

impl Default for OmegaRange {
    fn default() -> Self {
        OmegaRange {
            from: 0.3,
            to: 1.3,
            step: 0.1,
        }
    }
}

impl OmegaRange {
    /// The frequencies, validated.
    pub fn values(&self) -> Result<Vec<f64>> {
        if !(self.from.is_finite() && self.from > 0.0 && self.from <= 10.0) {
            return Err(Error::field(
                "omega.from",
                self.from,
                "must be in (0, 10] rad/s",
            ));
        }
        if !(self.to.is_finite() && self.to >= self.from && self.to <= 10.0) {
            return Err(Error::field(
                "omega.to",
                self.to,
                "must be between omega.from and 10 rad/s",
            ));
        }
        if !(self.step.is_finite() && self.step > 0.0) || (self.to - self.from) / self.step > 2000.0
        {
            return Err(Error::field(
                "omega.step",
                self.step,
                "must be positive, at most 2000 frequencies",
            ));
        }
        let n = ((self.to - self.from) / self.step + 1e-9).floor() as usize;
        Ok((0..=n).map(|i| self.from + i as f64 * self.step).collect())
    }
}

/// Options of `probability`: onsets, seeds, record, thresholds, confidence.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProbabilityRequest {
    /// Onsets on each realisation (1 to 10 000).
    pub onsets: usize,
    /// Realisations: the scenario's `sea_state.seed` and the next ones (1 to 1000).
    pub seeds: usize,
    /// Length of each realisation after the start-up, over which the onsets are drawn (s).
    pub record_s: f64,
    /// Thresholds besides 30°, 40°, deck edge and vanishing angle (deg, 0 to 180).
    pub thresholds_deg: Vec<f64>,
    /// Downflooding angle (deg), a threshold; when not given, the scenario's
    /// `criteria.downflooding_angle_deg` is used if it has one.
    pub downflooding_deg: Option<f64>,
    /// Confidence level of the intervals (0.5 to 0.999).
    pub confidence: f64,
    /// Only a share of the onsets (the page's workers split a run this way; null: all).
    pub part: Option<ProbabilityPart>,
}

/// One share of a probability run split over workers: of each realisation, the onsets
/// `index`, `index + count`, … (the same instants as the whole run); `probabilityMerge`
/// of all `count` shares gives the whole run's numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbabilityPart {
    /// Which share (0 to count − 1).
    pub index: usize,
    /// Into how many shares the onsets are dealt (1 to 64, at most the onsets).
    pub count: usize,
}

impl Default for ProbabilityRequest {
    fn default() -> Self {
        ProbabilityRequest {
            onsets: 50,
            seeds: 2,
            record_s: 600.0,
            thresholds_deg: Vec::new(),
            downflooding_deg: None,
            confidence: 0.95,
            part: None,
        }
    }
}

/// The record length, seed count and confidence checks both statistics commands share.
fn check_record_and_seeds(record_s: f64, seeds: usize) -> Result<()> {
    if !(record_s.is_finite() && (10.0..=36_000.0).contains(&record_s)) {
        return Err(Error::field(
            "record_s",
            record_s,
            "must be between 10 and 36000 s",
        ));
    }
    if !(1..=1000).contains(&seeds) {
        return Err(Error::field("seeds", seeds, "must be between 1 and 1000"));
    }
    Ok(())
}

impl ProbabilityRequest {
    /// Check the options (messages name the fields).
    pub fn check(&self) -> Result<()> {
        check_record_and_seeds(self.record_s, self.seeds)?;
        if !(1..=crate::budget::MAX_ITEMS).contains(&self.onsets) {
            return Err(Error::field(
                "onsets",
                self.onsets,
                format!("must be between 1 and {}", crate::budget::MAX_ITEMS),
            ));
        }
        if self.thresholds_deg.len() > 20 {
            return Err(Error::field(
                "thresholds_deg",
                self.thresholds_deg.len(),
                "at most 20 thresholds",
            ));
        }
        for (name, v) in self
            .thresholds_deg
            .iter()
            .map(|v| ("thresholds_deg", *v))
            .chain(self.downflooding_deg.map(|v| ("downflooding_deg", v)))
        {
            if !(v.is_finite() && v > 0.0 && v <= 180.0) {
                return Err(Error::field(name, v, "must be above 0 and at most 180 deg"));
            }
        }
        if !(self.confidence.is_finite() && (0.5..=0.999).contains(&self.confidence)) {
            return Err(Error::field(
                "confidence",
                self.confidence,
                "must be between 0.5 and 0.999",
            ));
        }
        if let Some(p) = self.part {
            if !(1..=64).contains(&p.count) || p.count > self.onsets {
                return Err(Error::field(
                    "part.count",
                    p.count,
                    "must be between 1 and 64 and at most the onsets",
                ));
            }
            if p.index >= p.count {
                return Err(Error::field(
                    "part.index",
                    p.index,
                    "must be below part.count",
                ));
            }
        }
        Ok(())
    }
}

/// Options of `roll-stats`: seeds and record.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RollStatsRequest {
    /// Realisations: the scenario's `sea_state.seed` and the next ones (1 to 1000).
    pub seeds: usize,
    /// Length of each realisation after the start-up (s).
    pub record_s: f64,
}

impl Default for RollStatsRequest {
    fn default() -> Self {
        RollStatsRequest {
            seeds: 1,
            record_s: 900.0,
        }
    }
}

impl RollStatsRequest {
    /// Check the options (messages name the fields).
    pub fn check(&self) -> Result<()> {
        check_record_and_seeds(self.record_s, self.seeds)
    }
}

/// Options of `criteria`: `time_domain` also runs the weather criterion's scenario in the
/// time domain (still water and the scenario's wave).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CriteriaOptions {
    /// Run the weather criterion in the time domain (`--time-domain`).
    pub time_domain: bool,
}
