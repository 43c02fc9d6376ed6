//! The dynamic angle in an irregular sea as a probability (issue 16), and the roll maxima
//! without the moment.
//!
//! # `probability`
//! For each of M seeds (the scenario's `sea_state.seed`, then the next M − 1: the same
//! components with new random phases, so the diffraction forces are computed once), one
//! realisation without the moment is run from rest: the start-up (ramp and settling, as
//! `simulate`) and then `record_s` seconds, kept as dense output. N onsets are drawn on the
//! record, one uniformly at random in each of N equal slots of it (jittered stratified
//! sampling from a ChaCha8 stream of the seed: the onsets cover the record evenly and are on
//! average a slot apart, where purely random instants would bunch; a slot shorter than a
//! few natural roll periods makes neighbouring onsets correlated, and the interval below
//! optimistic: the output gives the slot). Each onset branches from the dense output at its
//! instant, as the crest sweep does, and runs with the moment on to the first swing
//! (`simulation::respond`, first swing only). Its sample is the dynamic angle in the
//! moment's direction (deg, positive towards the moment); a capsize before the first peak
//! counts as exceeding every threshold.
//!
//! Of the N·M samples: the distribution (histogram, exceedance curve by Weibull's plotting
//! position), the probability of exceeding each threshold (30°, 40°, the deck-edge immersion
//! angle, a downflooding angle when given, the still-water vanishing angle, and any the user
//! adds) with its Clopper–Pearson interval (`sea::statistics`; independent samples
//! assumed), and how the estimate converges with the number of samples (seed by seed, onset
//! by onset, about ten points a decade).
//!
//! # `roll-stats`
//! Without a moment. Sway and yaw are restrained and the sea is long-crested head or
//! following, so an upright ship is excited in roll only parametrically (the GZ changing
//! with the wave along the hull): the run starts from `initial_heel_deg`, and a record whose
//! roll stays below 0.01° is refused with that explanation. For each seed the start-up and
//! `record_s` seconds; the roll sampled
//! every 0.1 s from the dense output after the start-up; one maximum per zero up-crossing
//! cycle on each side (starboard and port, about the mean roll), pooled; the Rayleigh and
//! Weibull fits by maximum likelihood, the zero up-crossing period Tz of roll, and the most
//! probable largest |roll| in an hour, the mode of the largest of N = 2·3600/Tz maxima
//! (both sides), for both fits, beside the largest observed. The fits assume steady roll:
//! the roll's mean square in the first and second halves of the records is compared against
//! its sampling scatter (`statistics::stationarity`), and a note says when they differ (a
//! start from `initial_heel_deg` that has not died out, or a roll still building up) and
//! what to do. The start-up excluded is the one every sea command has (ramp and settling,
//! six encounter periods), which does not wait for the roll to settle.
//!
//! Depends on: `simulation` (case, start-up, respond), `sea` (components, statistics),
//! `inputs`, `error`, rand (ChaCha8).

use crate::sea::statistics::{self, Empirical, Exceedance, Interval};
use crate::simulation::{self, Case};
use crate::{Error, Result};
use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};

/// A threshold of the probability, in degrees, with its name.
#[derive(Clone, Debug, PartialEq)]
pub struct Threshold {
    /// What it is: `30°`, `deck edge`, `downflooding`, `vanishing`, or the user's.
    pub name: String,
    /// Angle (rad).
    pub angle: f64,
}

/// One onset's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetSample {
    /// Seed of the realisation.
    pub seed: u64,
    /// Onset time (s).
    pub t_on: f64,
    /// Roll at the onset (rad).
    pub roll_on: f64,
    /// Dynamic angle in the moment's direction (rad); for a capsize, the capsize angle; for
    /// a branch that ended without a peak, the largest roll in the moment's direction.
    pub angle: f64,
    /// The branch capsized before its first peak.
    pub capsized: bool,
    /// The branch ended (duration) without a peak.
    pub no_peak: bool,
    /// Index of the onset on its realisation (0 to N − 1: its slot).
    pub onset: usize,
}

/// Everything `probability` measured.
#[derive(Clone, Debug)]
pub struct Probability {
    /// The samples, seed by seed, in onset order.
    pub samples: Vec<OnsetSample>,
    /// Exceedance of each threshold.
    pub exceedance: Vec<(Threshold, Exceedance)>,
    /// Convergence of each threshold's estimate with the number of samples.
    pub convergence: Vec<(Threshold, Vec<Exceedance>)>,
    /// Histogram of the angles of the samples that did not capsize (rad edges, counts).
    pub histogram: (Vec<f64>, Vec<usize>),
    /// Exceedance curve (angle rad, probability) of all samples (capsizes at the capsize
    /// angle).
    pub exceedance_curve: Vec<(f64, f64)>,
    /// The confidence band of the exceedance curve: (angle rad, lower, upper), the
    /// interval of the fraction of samples above the angle, at up to [`BAND_POINTS`] of
    /// the sorted angles.
    pub exceedance_band: Vec<(f64, f64, f64)>,
    /// Slot of the stratified onsets (s): the record divided by N.
    pub slot_s: f64,
    /// Integrator statistics of everything run.
    pub stats: crate::integrate::Stats,
}

/// The seeds of a request: the scenario's, then the next ones.
pub fn seeds(case: &Case, count: usize) -> Result<Vec<u64>> {
    let sea = case.sea.as_ref().ok_or_else(|| {
        Error::field(
            "sea_state",
            "null",
            "probability and roll-stats need an irregular sea: give sea_state",
        )
    })?;
    match sea.sea.components.seed {
        Some(s) => Ok((0..count as u64).map(|i| s.wrapping_add(i)).collect()),
        None if count == 1 => Ok(vec![0]),
        None => Err(Error::option(
            "--seeds",
            count,
            "explicit components have no random phases: use one seed",
        )),
    }
}

/// The case with the phases of `seed` (the same components, so the same diffraction
/// forces; `spectrum` and `disc` as the scenario resolved them). Explicit components are
/// kept as they are.
fn with_seed(case: &Case, seed: u64, inputs: &crate::inputs::Inputs) -> Result<Case> {
    let mut c = case.clone();
    let (Some(exc), Some(input)) = (c.sea.as_mut(), inputs.sea.as_ref()) else {
        return Ok(c);
    };
    if exc.sea.components.seed.is_none() {
        return Ok(c);
    }
    // Same amplitudes and frequencies, new phases: ChaCha8 of the seed, as
    // `WaveComponents::from_spectrum` draws them (one uniform per component, in order).
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for comp in &mut exc.sea.components.components {
        comp.phase = 2.0 * std::f64::consts::PI * rng.random::<f64>();
    }
    exc.sea.components.seed = Some(seed);
    debug_assert!(input.sea.components.components.len() == exc.sea.components.components.len());
    Ok(c)
}

/// The realisation of one seed without the moment: start-up and `record_s` seconds.
fn realisation(
    case: &Case,
    record_s: f64,
    on_step: &mut dyn FnMut(f64),
) -> Result<simulation::Settled> {
    let mut c = case.clone();
    let t_end = case.t_settle + record_s;
    let te = case.encounter_period();
    let (_, table) = crate::hydrostatics::hydrostatics(&case.ship)?;
    c.options.max_steps = simulation::step_allowance(
        simulation::periods_of(&case.ship, &table),
        te,
        &case.options,
        t_end,
    );
    simulation::settle_until_watched(&c, t_end, on_step)
}

/// The thresholds of a request: 30°, 40°, the deck-edge immersion angle and the vanishing
/// angle of the still-water stability (when the hull has them), the downflooding angle
/// when given, and `extra` (rad), sorted by angle.
pub fn thresholds(case: &Case, downflooding: Option<f64>, extra: &[f64]) -> Vec<Threshold> {
    let mut t = vec![
        Threshold {
            name: "30°".into(),
            angle: 30f64.to_radians(),
        },
        Threshold {
            name: "40°".into(),
            angle: 40f64.to_radians(),
        },
    ];
    if let Some(d) = case.stability.deck_edge {
        t.push(Threshold {
            name: "deck edge".into(),
            angle: d,
        });
    }
    if let Some(d) = downflooding {
        t.push(Threshold {
            name: "downflooding".into(),
            angle: d,
        });
    }
    if let Some(v) = case.stability.vanishing {
        t.push(Threshold {
            name: "vanishing".into(),
            angle: v,
        });
    }
    for &a in extra {
        t.push(Threshold {
            name: format!("{}°", crate::error::shown_number(a.to_degrees())),
            angle: a,
        });
    }
    t.sort_by(|a, b| a.angle.total_cmp(&b.angle));
    t
}

/// How the onsets are drawn and the intervals made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetPlan {
    /// Onsets on each realisation.
    pub onsets: usize,
    /// Length of each realisation after the start-up (s).
    pub record_s: f64,
    /// Confidence level of the intervals.
    pub confidence: f64,
}

/// Which onsets of each realisation one run computes: every `count`-th from `index`
/// (onsets `index`, `index + count`, …). The page splits a probability over its workers
/// this way: each worker runs every realisation and its share of the onsets, the same
/// instants as the whole run (every slot's random draw is made, used or not), and
/// [`summarise`] of the merged samples gives the whole run's numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OnsetShare {
    /// Which share (0 to count − 1).
    pub index: usize,
    /// Into how many shares the onsets are dealt.
    pub count: usize,
}

impl OnsetShare {
    /// All the onsets.
    pub const ALL: OnsetShare = OnsetShare { index: 0, count: 1 };

    /// Whether onset `i` is in this share.
    pub fn has(&self, i: usize) -> bool {
        i % self.count == self.index
    }

    /// How many of `onsets` onsets are in this share.
    pub fn of(&self, onsets: usize) -> usize {
        (0..onsets).filter(|&i| self.has(i)).count()
    }
}

/// `probability`: the plan's onsets on each realisation of each of `seeds` (those of
/// `share`), thresholds `thresholds`. `progress(done, total)` after each onset;
/// `record(k, fraction)` while realisation k (from 0) is simulated, before its onsets: the
/// share of its start-up and record done, at every hundredth and at 1 (the onsets wait for
/// the whole record, so without it a long record shows no progress at all).
#[allow(clippy::too_many_arguments)]
pub fn probability(
    case: &Case,
    inputs: &crate::inputs::Inputs,
    seeds: &[u64],
    plan: OnsetPlan,
    share: OnsetShare,
    thresholds: &[Threshold],
    progress: &mut dyn FnMut(usize, usize),
    record: &mut dyn FnMut(usize, f64),
) -> Result<Probability> {
    let OnsetPlan {
        onsets,
        record_s,
        confidence,
    } = plan;
    let mut samples = Vec::with_capacity(seeds.len() * share.of(onsets));
    let mut stats = crate::integrate::Stats::default();
    let slot = record_s / onsets as f64;
    let total = seeds.len() * share.of(onsets);
    let sign = if case.moment() >= 0.0 { 1.0 } else { -1.0 };
    for (k, &seed) in seeds.iter().enumerate() {
        let c = with_seed(case, seed, inputs)?;
        let t_end = c.t_settle + record_s;
        let mut shown = 0;
        let settled = realisation(&c, record_s, &mut |t| {
            let hundredths = ((t / t_end).clamp(0.0, 1.0) * 100.0) as usize;
            if hundredths > shown {
                shown = hundredths;
                record(k, hundredths as f64 / 100.0);
            }
        })?;
        if shown < 100 {
            record(k, 1.0);
        }
        stats += settled.stats;
        // The onsets' stream is the seed's, apart from the phases' (a fixed offset key).
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6f6e_7365_7473_0001);
        for i in 0..onsets {
            let draw = rng.random::<f64>();
            if !share.has(i) {
                continue;
            }
            let t_on = c.t_settle + slot * (i as f64 + draw);
            let t_on = t_on.min(c.t_settle + record_s);
            let y_on = settled.state_at(t_on)?;
            let x_on = settled.memory_at(t_on)?;
            let r = simulation::respond(&c, t_on, y_on, &x_on, false, true)?;
            stats += r.stats;
            let (angle, capsized, no_peak) = match (r.capsize, r.dynamic_angle) {
                (Some(_), _) => (c.capsize_angle, true, false),
                (None, Some((phi, _))) => (phi * sign, false, false),
                (None, None) => {
                    let most = r
                        .extrema
                        .iter()
                        .map(|e| e.1 * sign)
                        .fold(y_on[crate::dynamics::PHI] * sign, f64::max);
                    (most, false, true)
                }
            };
            samples.push(OnsetSample {
                seed,
                t_on,
                roll_on: y_on[crate::dynamics::PHI],
                angle,
                capsized,
                no_peak,
                onset: i,
            });
            progress(samples.len(), total);
        }
    }
    summarise(samples, thresholds, confidence, slot, stats)
}

/// The statistics of the samples (seed by seed, in onset order): exceedance of each
/// threshold with its interval at `confidence`, convergence, histogram and exceedance curve.
/// `probability` ends here, and so does the merge of a split run's shares.
pub fn summarise(
    samples: Vec<OnsetSample>,
    thresholds: &[Threshold],
    confidence: f64,
    slot: f64,
    stats: crate::integrate::Stats,
) -> Result<Probability> {
    // A capsize exceeds every threshold: its sample is +∞ for the counts.
    let values: Vec<f64> = samples
        .iter()
        .map(|s| if s.capsized { f64::INFINITY } else { s.angle })
        .collect();
    let mut exceedance = Vec::new();
    let mut convergence = Vec::new();
    for t in thresholds {
        exceedance.push((
            t.clone(),
            statistics::exceedance(&values, t.angle, confidence, Interval::ClopperPearson)?,
        ));
        convergence.push((
            t.clone(),
            statistics::convergence(&values, t.angle, confidence, Interval::ClopperPearson)?,
        ));
    }
    let finite: Vec<f64> = samples
        .iter()
        .filter(|s| !s.capsized)
        .map(|s| s.angle)
        .collect();
    let histogram = if finite.is_empty() {
        (Vec::new(), Vec::new())
    } else {
        Empirical::new(&finite)?.histogram(histogram_bins(finite.len()))
    };
    let all: Vec<f64> = samples.iter().map(|s| s.angle).collect();
    let empirical = Empirical::new(&all)?;
    let exceedance_curve = empirical.exceedance_curve();
    let exceedance_band = band(&empirical, confidence)?;
    Ok(Probability {
        samples,
        exceedance,
        convergence,
        histogram,
        exceedance_curve,
        exceedance_band,
        slot_s: slot,
        stats,
    })
}

/// Most points of the exceedance curve's confidence band (each is a Clopper–Pearson
/// interval, two inverse Beta distributions: a million samples must not cost minutes).
pub const BAND_POINTS: usize = 1000;

/// The Clopper–Pearson band of the fraction of samples above each of up to
/// [`BAND_POINTS`] sorted angles (evenly spaced in rank, the first and last included).
fn band(e: &Empirical, confidence: f64) -> Result<Vec<(f64, f64, f64)>> {
    let n = e.sorted.len();
    let points = n.min(BAND_POINTS);
    let mut out: Vec<(f64, f64, f64)> = Vec::with_capacity(points);
    for j in 0..points {
        let i = if points > 1 {
            j * (n - 1) / (points - 1)
        } else {
            0
        };
        let x = e.sorted[i];
        let above = n - e.sorted.partition_point(|&v| v <= x);
        let (lo, hi) =
            statistics::binomial_interval(above, n, confidence, Interval::ClopperPearson)?;
        out.push((x, lo, hi));
    }
    Ok(out)
}

/// Bins of a histogram of n samples: √n, 5 to 40.
fn histogram_bins(n: usize) -> usize {
    ((n as f64).sqrt().round() as usize).clamp(5, 40)
}

/// Sampling interval of the roll record of `roll-stats` (s).
pub const ROLL_SAMPLE_S: f64 = 0.1;

/// Largest |roll| (rad) below which a record counts as no roll at all: 0.01°. An upright
/// DTMB 5415 in a head sea of Hs 3 m rolls 0.0003° from the small asymmetry of its panelled
/// hull alone, numerical noise rather than a roll to make statistics of.
const ROLL_AT_REST: f64 = 0.01 * std::f64::consts::PI / 180.0;

/// What `roll-stats` measured.
#[derive(Clone, Debug)]
pub struct RollStats {
    /// Roll maxima (rad, about the mean), both sides pooled.
    pub maxima: Vec<f64>,
    /// Mean roll (rad).
    pub mean_roll: f64,
    /// Standard deviation of roll (rad).
    pub std_roll: f64,
    /// Zero up-crossing period of roll (s).
    pub tz: f64,
    /// Rayleigh fit of the maxima.
    pub rayleigh: statistics::Weibull,
    /// Weibull fit of the maxima.
    pub weibull: statistics::Weibull,
    /// Maxima in an hour (both sides): 2·3600/Tz.
    pub maxima_per_hour: f64,
    /// Most probable largest |roll| in an hour (rad): Rayleigh, Weibull.
    pub largest_in_an_hour: (f64, f64),
    /// Largest |roll| observed (rad).
    pub largest_observed: f64,
    /// Record analysed, in all seeds (s).
    pub analysed_s: f64,
    /// Integrator statistics.
    pub stats: crate::integrate::Stats,
    /// The comparison of the roll's level in the halves of the records
    /// ([`statistics::stationarity`]); `None` when too few cycles for it.
    pub stationarity: Option<statistics::Stationarity>,
    /// What the statistics should be read with: a note when the roll is not steady.
    pub notes: Vec<String>,
}

/// `roll-stats`: the roll maxima of `record_s` s after the start-up of each of `seeds`.
pub fn roll_stats(
    case: &Case,
    inputs: &crate::inputs::Inputs,
    seeds: &[u64],
    record_s: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RollStats> {
    use crate::dynamics::PHI;
    let mut maxima = Vec::new();
    let mut stats = crate::integrate::Stats::default();
    let (mut sum, mut sum2, mut count) = (0.0, 0.0, 0usize);
    let (mut crossings, mut span) = (0usize, 0.0);
    let mut largest: f64 = 0.0;
    let mut records = Vec::with_capacity(seeds.len());
    let mut t_start = 0.0;
    for (i, &seed) in seeds.iter().enumerate() {
        let c = with_seed(case, seed, inputs)?;
        let settled = realisation(&c, record_s, &mut |_| {})?;
        stats += settled.stats;
        let n = (record_s / ROLL_SAMPLE_S).floor() as usize + 1;
        let t: Vec<f64> = (0..n)
            .map(|k| c.t_settle + k as f64 * ROLL_SAMPLE_S)
            .collect();
        let x = t
            .iter()
            .map(|&t| settled.state_at(t).map(|y| y[PHI]))
            .collect::<Result<Vec<f64>>>()?;
        let mean = x.iter().sum::<f64>() / n as f64;
        sum += x.iter().sum::<f64>();
        sum2 += x.iter().map(|v| v * v).sum::<f64>();
        count += n;
        largest = x.iter().fold(largest, |m, v| m.max(v.abs()));
        let (k, _) = statistics::zero_upcrossings(&t, &x, mean);
        crossings += k;
        span += record_s;
        maxima.extend(statistics::cycle_maxima(&x, mean));
        let neg: Vec<f64> = x.iter().map(|v| -v).collect();
        maxima.extend(statistics::cycle_maxima(&neg, -mean));
        records.push((x, mean));
        t_start = c.t_settle;
        progress(i + 1, seeds.len());
    }
    let maxima: Vec<f64> = maxima.into_iter().filter(|m| *m > 0.0).collect();
    if largest < ROLL_AT_REST {
        return Err(Error::field(
            "initial_heel_deg",
            case.y0[PHI].to_degrees(),
            "the roll stays at zero: in a long-crested head or following sea an upright ship is excited in roll only parametrically, which needs a start; give initial_heel_deg (a few degrees), or use probability with the moment",
        ));
    }
    if maxima.len() < 10 || crossings < 2 {
        return Err(Error::option(
            "--record",
            record_s,
            format!(
                "the record has {} roll cycles: too few for the statistics of maxima (at least 10); record longer",
                crossings
            ),
        ));
    }
    let mean_roll = sum / count as f64;
    let std_roll = (sum2 / count as f64 - mean_roll * mean_roll)
        .max(0.0)
        .sqrt();
    let tz = span / crossings as f64;
    let rayleigh = statistics::fit_rayleigh(&maxima)?;
    let weibull = statistics::fit_weibull(&maxima)?;
    let per_hour = 2.0 * 3600.0 / tz;
    let cycle = (tz / ROLL_SAMPLE_S).round().max(1.0) as usize;
    let pairs: Vec<(&[f64], f64)> = records.iter().map(|(x, m)| (x.as_slice(), *m)).collect();
    let stationarity = statistics::stationarity(&pairs, cycle);
    let mut notes = Vec::new();
    if let Some(s) = stationarity.filter(|s| !s.stationary()) {
        notes.push(format!(
            "the roll is not steady: its RMS is {:.3}° in the first half of the analysed record and {:.3}° in the second, a change beyond its sampling scatter (p = {:.1e}, tested at a nominal {} %: a steady, lightly damped record of some 60 roll cycles is flagged 3 to 7 % of the time, so a p near that level is weak evidence); the fits and the largest roll in an hour read that change as a spread of the maxima. The record starts after the start-up ({} encounter periods of ramp and settling, t = {:.0} s), which does not wait for the roll started by initial_heel_deg ({:.1}°) to {}: use a longer --record (the transient then weighs less) or a smaller initial_heel_deg (enough to start the roll: 0.5° to 1°)",
            s.rms.0.to_degrees(),
            s.rms.1.to_degrees(),
            s.p_value,
            100.0 * statistics::STATIONARITY_SIGNIFICANCE,
            crate::simulation::RAMP_PERIODS + crate::simulation::SETTLE_PERIODS,
            t_start,
            case.y0[PHI].to_degrees(),
            if s.rms.0 > s.rms.1 { "die out" } else { "build up" },
        ));
        if s.rms.0 > s.rms.1 && s.rms.1 < 0.2 * s.rms.0 {
            notes.push("if the roll dies out altogether, this sea does not sustain roll (a long-crested head or following sea excites it only parametrically): the maxima then describe the decay of the start, not the sea, and no record length changes that".into());
        }
    }
    Ok(RollStats {
        stationarity,
        notes,
        largest_in_an_hour: (
            rayleigh.most_probable_largest(per_hour),
            weibull.most_probable_largest(per_hour),
        ),
        maxima,
        mean_roll,
        std_roll,
        tz,
        rayleigh,
        weibull,
        maxima_per_hour: per_hour,
        largest_observed: largest,
        analysed_s: span,
        stats,
    })
}
