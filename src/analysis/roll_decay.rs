//! Roll-decay analysis (the paper's Fig. 6): fit the linear and quadratic roll damping of
//!
//! φ̈ + 2α φ̇ + β |φ̇| φ̇ + ω² (φ + c φ³) = 0
//!
//! to a free-decay record, and read such a record from a pasted or loaded CSV.
//!
//! Job: give α (1/s) and β (1/rad) in the form of the tool's `damping` fields (the model's
//! roll damping moment is −I'x (2α p + β |p| p)), with ω (rad/s) the small-amplitude natural
//! frequency, from a record that may be noisy, may be offset (a mean heel, a zero error of
//! the inclinometer) and may start anywhere in the swing.
//!
//! Method, in two stages:
//! 1. *Extinction curve* (start values): the interior roll extrema are found with a
//!    hysteresis band above the noise and refined by a local least-squares parabola; per
//!    half cycle the loss Δφ against the mean amplitude φ_m is fitted by
//!    Δφ = (π α/ω) φ_m + (4/3) β φ_m² (energy balance of one half cycle of a harmonic swing),
//!    ω from the mean half period (ω² = ω_d² + α²); the offset from the extrema,
//!    (φ_k + 2φ_{k+1} + φ_{k+2})/4, which cancels a linear decay.
//! 2. *Least squares on the whole record*: the 1-DoF decay is integrated with the crate's
//!    Dormand–Prince integrator (rtol 1e-9) together with its sensitivity (variational)
//!    equations, sampled at the record's times on the dense output, and α, β, ω, the initial
//!    roll and rate and the offset are refined by Levenberg–Marquardt with Marquardt's
//!    diagonal scaling. The sensitivities give the exact Jacobian of the integrated model
//!    (no finite-difference noise from the adaptive step choice).
//!
//! Cubic stiffness c (1/rad²): a real GZ curve is not linear (flare, deck edge, wall-sided
//! GZ = sin φ (GM + ½ BM tan² φ)), so the roll period depends on the amplitude; a fit with a
//! constant ω then trades damping for phase. The fit is done without and with c, and c is
//! kept when it is significant: F = (SSR₀ − SSR₁)/(SSR₁/(n − 7)) > 10 and it takes at least
//! 1 % off the sum of squares. `omega_rad_s` stays the small-amplitude (linear) frequency.
//! On the tool's own 4-DoF decay of DTMB 5415 from 10° (hydrodynamics none) the fit without
//! c is off by +0.9 % in α and −2.9 % in β; with c (≈ −0.45: the GZ softens slightly) by
//! +0.1 % and −1.0 %, the rest being the roll energy exchanged with the free heave and pitch.
//! With radiation damping on heave and pitch (hydrodynamics strip) the fit recovers the
//! *effective* damping of the coupled roll (β about 8 % above the input at 10°, the residual
//! 0.001°): the heave and pitch the roll excites radiate energy away.
//!
//! Depends on: `integrate` (Dormand–Prince with dense output), `nalgebra`, `error`.

use crate::integrate::{integrate, Control, Options};
use crate::{Error, Result};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;

/// Fewest samples a decay record may have.
pub const MIN_SAMPLES: usize = 20;

/// Most samples a decay record may have: a decay test lasts 10–20 roll periods (the motion
/// dies out), so 200 000 samples are 1 kHz over 200 s or 100 Hz over 33 minutes. The fit
/// integrates the model with its sensitivities at every sample in each iteration, so the
/// cap bounds its time and memory (in the page too).
pub const MAX_SAMPLES: usize = 200_000;

/// Most bytes of a decay CSV: [`MAX_SAMPLES`] lines of at most 64 bytes (two numbers in full
/// f64 precision and separators are 50), plus 64 KiB of header and comments.
pub const CSV_CAP: crate::input::SizeCap = crate::input::SizeCap {
    bytes: (64 * MAX_SAMPLES + 65_536) as u64,
    why: "200 000 samples × 64 bytes a line + 64 KiB",
};

/// Fewest roll extrema (peaks and troughs, above the noise) the fit needs.
pub const MIN_EXTREMA: usize = 3;

/// Start values from the extinction curve.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Extinction {
    /// Linear damping α (1/s).
    pub alpha_per_s: f64,
    /// Quadratic damping β (1/rad).
    pub beta_per_rad: f64,
    /// Natural frequency from the mean half period (rad/s).
    pub omega_rad_s: f64,
    /// Half cycles used.
    pub half_cycles: usize,
}

/// The fitted roll damping of a decay record.
#[derive(Clone, Debug, Serialize)]
pub struct DecayFit {
    /// Linear roll damping α (1/s): the term 2α φ̇.
    pub alpha_per_s: f64,
    /// Quadratic roll damping β (1/rad): the term β |φ̇| φ̇.
    pub beta_per_rad: f64,
    /// Standard error of α (1/s) from the least squares, s² (JᵀJ)⁻¹ with s² = SSR/(n − p):
    /// meaningful when the residual is white noise, an underestimate when it is model error.
    pub alpha_std_per_s: f64,
    /// Standard error of β (1/rad), as for α.
    pub beta_std_per_rad: f64,
    /// Small-amplitude undamped natural frequency ω (rad/s).
    pub omega_rad_s: f64,
    /// Undamped natural period 2π/ω (s); the damped one is 2π/√(ω² − α²).
    pub period_s: f64,
    /// Cubic stiffness c (1/rad²) of ω² (φ + c φ³); 0 when not fitted.
    pub cubic_per_rad2: f64,
    /// Whether the cubic stiffness was significant and kept.
    pub cubic_fitted: bool,
    /// Offset (mean heel) of the record (rad).
    pub offset_rad: f64,
    /// Roll about the offset at the first sample (rad).
    pub initial_roll_rad: f64,
    /// Roll rate at the first sample (rad/s).
    pub initial_rate_rad_s: f64,
    /// RMS of record − fitted model (deg).
    pub rms_residual_deg: f64,
    /// Interior roll extrema of the record: (time s, roll rad), offset included.
    pub peaks: Vec<(f64, f64)>,
    /// The start values from the extinction curve.
    pub extinction: Extinction,
    /// Levenberg–Marquardt iterations (both fits).
    pub iterations: usize,
    /// How the numbers were obtained.
    pub method: String,
}

/// Fit α, β, ω (and, if significant, a cubic stiffness) to a free roll decay: times `t` (s,
/// strictly increasing, not necessarily even) and roll `roll_rad` (rad), at least
/// [`MIN_SAMPLES`] samples with at least [`MIN_EXTREMA`] extrema above the noise.
///
/// # Errors
/// [`Error::InvalidField`] for a record that is too short, not finite, not increasing in
/// time or without enough swings; [`Error::NoConvergence`] if the least squares fail.
pub fn fit_decay(t: &[f64], roll_rad: &[f64]) -> Result<DecayFit> {
    check_record(t, roll_rad)?;
    let n = t.len();
    let sigma = noise_sigma(roll_rad);
    // Offset: the mean, then from the extrema (twice, since the extrema depend on it).
    let mut offset = roll_rad.iter().sum::<f64>() / n as f64;
    let mut ext = extrema(t, roll_rad, offset, sigma);
    for _ in 0..2 {
        if let Some(o) = offset_from_extrema(&ext) {
            offset += o;
            ext = extrema(t, roll_rad, offset, sigma);
        }
    }
    if ext.len() < MIN_EXTREMA {
        return Err(Error::field(
            "decay record",
            format!("{} extrema above the noise", ext.len()),
            format!("a decay fit needs at least {MIN_EXTREMA} roll peaks and troughs (one and a half cycles) clearly above the noise ({:.3} deg)", sigma.to_degrees()),
        ));
    }
    check_decays(&ext, sigma)?;
    let start = extinction(&ext, sigma);
    let (phi0, rate0) = initial_state(t, roll_rad, offset, start.omega_rad_s);
    let p0 = Params {
        alpha: start.alpha_per_s,
        beta: start.beta_per_rad,
        omega: start.omega_rad_s,
        phi0,
        rate0,
        offset,
        cubic: 0.0,
    };
    let lin = levenberg_marquardt(t, roll_rad, p0, false)?;
    let cub = levenberg_marquardt(t, roll_rad, lin.params, true)?;
    let f = if cub.ssr > 0.0 && n > 7 {
        (lin.ssr - cub.ssr) / (cub.ssr / (n - 7) as f64)
    } else {
        0.0
    };
    let keep_cubic = f > 10.0 && cub.ssr < 0.99 * lin.ssr;
    let iterations = lin.iterations + cub.iterations;
    let best = if keep_cubic { &cub } else { &lin };
    let (p, ssr) = (best.params, best.ssr);
    let (alpha_std, beta_std) = best.standard_errors(n);
    if !(alpha_std.is_finite() && beta_std.is_finite() && p.alpha.is_finite() && p.beta.is_finite())
    {
        return Err(Error::NoConvergence(format!(
            "decay fit: the standard errors of α and β cannot be computed from this record ({} samples): it does not determine them",
            n
        )));
    }
    // A record the free-decay model cannot follow (a square wave, steps, a forced roll) is
    // refused: its α and β would describe nothing. A clean decay leaves the noise (a few
    // hundredths of a degree); a square wave 30 % of its RMS ([`MAX_UNEXPLAINED`]).
    let rms_roll = (roll_rad.iter().map(|y| (y - p.offset).powi(2)).sum::<f64>() / n as f64).sqrt();
    let rms_residual = (ssr / n as f64).sqrt();
    if rms_residual > MAX_UNEXPLAINED * rms_roll {
        return Err(Error::field(
            "decay record",
            format!(
                "fit residual {} deg RMS of a roll of {} deg RMS",
                crate::error::shown_number(rms_residual.to_degrees()),
                crate::error::shown_number(rms_roll.to_degrees())
            ),
            format!(
                "the best free decay leaves more than {:.0} % of the roll unexplained: this is not a free decay (a square wave, steps or a forced roll?)",
                100.0 * MAX_UNEXPLAINED
            ),
        ));
    }
    let method = format!(
        "extinction curve over {} half cycles for the start values, then Levenberg–Marquardt on the integrated 1-DoF decay (Dormand–Prince with sensitivity equations) over {} samples; cubic stiffness {} (F = {:.3e})",
        start.half_cycles,
        n,
        if keep_cubic { "kept" } else { "not significant, left out" },
        f
    );
    Ok(DecayFit {
        alpha_per_s: p.alpha,
        beta_per_rad: p.beta,
        alpha_std_per_s: alpha_std,
        beta_std_per_rad: beta_std,
        omega_rad_s: p.omega,
        period_s: 2.0 * PI / p.omega,
        cubic_per_rad2: p.cubic,
        cubic_fitted: keep_cubic,
        offset_rad: p.offset,
        initial_roll_rad: p.phi0,
        initial_rate_rad_s: p.rate0,
        rms_residual_deg: (ssr / n as f64).sqrt().to_degrees(),
        peaks: ext.iter().map(|e| (e.0, e.1 + offset)).collect(),
        extinction: start,
        iterations,
        method,
    })
}

/// The common checks of a record: equal lengths, at least [`MIN_SAMPLES`], finite, times
/// strictly increasing.
fn check_record(t: &[f64], y: &[f64]) -> Result<()> {
    if t.len() != y.len() {
        return Err(Error::field(
            "decay record",
            format!("{} times, {} roll values", t.len(), y.len()),
            "times and roll values must have the same length",
        ));
    }
    if t.len() < MIN_SAMPLES {
        return Err(Error::field(
            "decay record",
            format!("{} samples", t.len()),
            format!("at least {MIN_SAMPLES} samples are needed"),
        ));
    }
    if t.len() > MAX_SAMPLES {
        return Err(Error::field(
            "decay record",
            format!("{} samples", t.len()),
            format!("at most {MAX_SAMPLES} samples: resample the record (a decay test lasts 10–20 roll periods)"),
        ));
    }
    for (i, (&ti, &yi)) in t.iter().zip(y).enumerate() {
        if !ti.is_finite() || !yi.is_finite() {
            return Err(Error::field(
                "decay record",
                format!("sample {i}: t = {ti}, roll = {yi}"),
                "times and roll values must be finite",
            ));
        }
        if i > 0 && ti <= t[i - 1] {
            return Err(Error::field(
                "decay record",
                format!("sample {i}: t = {ti} after {}", t[i - 1]),
                "times must be strictly increasing",
            ));
        }
        if yi.abs() > MAX_ROLL_DEG.to_radians() {
            return Err(Error::field(
                "decay record",
                format!(
                    "sample {i}: roll = {} deg",
                    crate::error::shown_number(yi.to_degrees())
                ),
                format!("a roll-decay record stays within ±{MAX_ROLL_DEG} deg"),
            ));
        }
    }
    let (lo, hi) = y
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if hi - lo < MIN_RANGE_DEG.to_radians() {
        return Err(Error::field(
            "decay record",
            format!(
                "roll range {} deg",
                crate::error::shown_number((hi - lo).to_degrees())
            ),
            format!("a decay fit needs a roll range of at least {MIN_RANGE_DEG} deg (is the roll column in degrees?)"),
        ));
    }
    Ok(())
}

/// Largest RMS of the fit's residual against the RMS of the roll about its offset: above
/// it the record is not a free decay. The fundamental of a square wave leaves
/// √(1 − 8/π²) = 44 % of its RMS, and the best decay with a softening cubic stiffness that
/// flattens its tops still 30 % (a 5° square wave of period 10.5 s); a decay with noise of a
/// tenth of its RMS leaves 10 %.
pub const MAX_UNEXPLAINED: f64 = 0.2;

/// Refuse a record whose swings grow: the mean amplitude of the last third of the extrema
/// above that of the first third by more than 5 % and 3σ of the noise (a constant swing,
/// undamped, passes; a decay with noise cannot grow by that much).
fn check_decays(ext: &[(f64, f64)], sigma: f64) -> Result<()> {
    let third = (ext.len() / 3).max(1);
    let mean = |e: &[(f64, f64)]| e.iter().map(|x| x.1.abs()).sum::<f64>() / e.len() as f64;
    let (first, last) = (mean(&ext[..third]), mean(&ext[ext.len() - third..]));
    if last > 1.05 * first + 3.0 * sigma {
        return Err(Error::field(
            "decay record",
            format!(
                "roll amplitude growing from {} deg to {} deg",
                crate::error::shown_number(first.to_degrees()),
                crate::error::shown_number(last.to_degrees())
            ),
            "a decay fit needs a free decay, whose swings shrink: this roll grows (a forced or unstable roll?)",
        ));
    }
    Ok(())
}

/// Largest |roll| (deg) of a decay record: a decay test starts well inside the range of
/// stability.
pub const MAX_ROLL_DEG: f64 = 90.0;
/// Smallest roll range (deg) a decay fit is made from: below it the record is round-off
/// (a record of amplitude 1e-300° fitted α = 1.8e-20 with undefined standard errors).
pub const MIN_RANGE_DEG: f64 = 0.01;

/// Standard deviation of white noise on a smooth record, from the fourth differences
/// (variance 70 σ² for white noise; a swing sampled 20 times a period contributes
/// (2π/20)⁴ ≈ 1 % of its amplitude), with the median absolute deviation for robustness.
fn noise_sigma(y: &[f64]) -> f64 {
    let mut d: Vec<f64> = y
        .windows(5)
        .map(|w| (w[0] - 4.0 * w[1] + 6.0 * w[2] - 4.0 * w[3] + w[4]).abs())
        .collect();
    if d.is_empty() {
        return 0.0;
    }
    d.sort_by(f64::total_cmp);
    1.4826 * d[d.len() / 2] / 70f64.sqrt()
}

/// Interior extrema of `y − offset`: (time s, value rad about the offset). Lobes are
/// separated by crossings of a hysteresis band of ±max(5σ, 0.1 % of the largest swing);
/// each lobe's extreme sample, unless it is the first or last of the record, is refined by a
/// least-squares parabola over a tenth of the typical period around it.
fn extrema(t: &[f64], y: &[f64], offset: f64, sigma: f64) -> Vec<(f64, f64)> {
    let n = y.len();
    let big = y.iter().map(|v| (v - offset).abs()).fold(0.0, f64::max);
    let band = (5.0 * sigma).max(1e-3 * big);
    // Lobes: (sign, index of the extreme sample, first index, last index).
    let mut lobes: Vec<(f64, usize, usize, usize)> = Vec::new();
    for (i, &yi) in y.iter().enumerate() {
        let v = yi - offset;
        let s = if v > band {
            1.0
        } else if v < -band {
            -1.0
        } else {
            0.0
        };
        match lobes.last_mut() {
            Some(l) if s == 0.0 || s == l.0 => {
                l.3 = i;
                if (y[i] - offset) * l.0 > (y[l.1] - offset) * l.0 {
                    l.1 = i;
                }
            }
            _ if s != 0.0 => lobes.push((s, i, i, i)),
            _ => {}
        }
    }
    // Typical half period from the lobes between two crossings.
    let mut spans: Vec<f64> = lobes.windows(2).map(|w| t[w[1].2] - t[w[0].2]).collect();
    spans.sort_by(f64::total_cmp);
    let half_period = spans
        .get(spans.len() / 2)
        .copied()
        .unwrap_or(t[n - 1] - t[0]);
    let w = 0.1 * half_period;
    lobes
        .iter()
        .filter(|l| l.1 > 0 && l.1 < n - 1)
        .map(|&(_, k, _, _)| refine_extremum(t, y, offset, k, w))
        .collect()
}

/// Vertex of the least-squares parabola through the samples within ±w (s) of sample k (at
/// least its two neighbours); the sample itself if the parabola has no interior vertex.
fn refine_extremum(t: &[f64], y: &[f64], offset: f64, k: usize, w: f64) -> (f64, f64) {
    let n = y.len();
    let mut lo = k - 1;
    while lo > 0 && t[k] - t[lo - 1] <= w {
        lo -= 1;
    }
    let mut hi = k + 1;
    while hi + 1 < n && t[hi + 1] - t[k] <= w {
        hi += 1;
    }
    // Fit v = a + b s + c s², s = t − t_k.
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for i in lo..=hi {
        let s = t[i] - t[k];
        let v = y[i] - offset;
        let b = nalgebra::Vector3::new(1.0, s, s * s);
        m += b * b.transpose();
        r += b * v;
    }
    let sample = (t[k], y[k] - offset);
    let Some(c) = m.lu().solve(&r) else {
        return sample;
    };
    if c[2] == 0.0 {
        return sample;
    }
    let s = -c[1] / (2.0 * c[2]);
    if !(t[lo] - t[k] <= s && s <= t[hi] - t[k]) || (c[2] > 0.0) == (sample.1 > 0.0) {
        return sample;
    }
    (t[k] + s, c[0] + c[1] * s + c[2] * s * s)
}

/// Offset from consecutive extrema: the median of (φ_k + 2φ_{k+1} + φ_{k+2})/4 (exact for a
/// linear decay of the amplitude).
fn offset_from_extrema(ext: &[(f64, f64)]) -> Option<f64> {
    let mut m: Vec<f64> = ext
        .windows(3)
        .map(|w| 0.25 * (w[0].1 + 2.0 * w[1].1 + w[2].1))
        .collect();
    if m.is_empty() {
        return None;
    }
    m.sort_by(f64::total_cmp);
    // The extrema were measured about the offset used to find them; the caller adds it.
    Some(m[m.len() / 2])
}

/// Start values from the extinction curve Δφ = (π α/ω) φ_m + (4/3) β φ_m² over the half
/// cycles whose amplitudes are both above 10σ; ω from the mean half period (damped) with
/// ω² = ω_d² + α².
fn extinction(ext: &[(f64, f64)], sigma: f64) -> Extinction {
    let k = ext.len();
    let omega_d = PI * (k - 1) as f64 / (ext[k - 1].0 - ext[0].0);
    let (mut saa, mut sab, mut sbb, mut sya, mut syb, mut used) = (0.0, 0.0, 0.0, 0.0, 0.0, 0);
    for w in ext.windows(2) {
        let (a0, a1) = (w[0].1.abs(), w[1].1.abs());
        if a0.min(a1) < 10.0 * sigma {
            continue;
        }
        let dphi = a0 - a1;
        let m = 0.5 * (a0 + a1);
        let (fa, fb) = (m, m * m);
        saa += fa * fa;
        sab += fa * fb;
        sbb += fb * fb;
        sya += dphi * fa;
        syb += dphi * fb;
        used += 1;
    }
    let det = saa * sbb - sab * sab;
    let (mut a, mut b) = if used >= 2 && det > 1e-30 * saa * sbb {
        ((sya * sbb - syb * sab) / det, (syb * saa - sya * sab) / det)
    } else {
        (0.0, -1.0)
    };
    if b < 0.0 {
        // Linear only.
        a = if saa > 0.0 { sya / saa } else { 0.0 };
        b = 0.0;
    }
    if a < 0.0 {
        a = 0.0;
        b = if sbb > 0.0 { (syb / sbb).max(0.0) } else { 0.0 };
    }
    // The linear part decays as exp(−α t) over the half period π/ω_d: a = π α/ω_d.
    let alpha = a * omega_d / PI;
    let omega = (omega_d * omega_d + alpha * alpha).sqrt();
    Extinction {
        alpha_per_s: alpha,
        beta_per_rad: 0.75 * b,
        omega_rad_s: omega,
        half_cycles: used,
    }
}

/// Roll about the offset and roll rate at the first sample, from a least-squares parabola
/// over the first tenth of a period (at least three samples).
fn initial_state(t: &[f64], y: &[f64], offset: f64, omega: f64) -> (f64, f64) {
    let w = 0.1 * 2.0 * PI / omega;
    let mut hi = 2;
    while hi + 1 < t.len() && t[hi + 1] - t[0] <= w {
        hi += 1;
    }
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for i in 0..=hi {
        let s = t[i] - t[0];
        let b = nalgebra::Vector3::new(1.0, s, s * s);
        m += b * b.transpose();
        r += b * (y[i] - offset);
    }
    match m.lu().solve(&r) {
        Some(c) => (c[0], c[1]),
        None => (y[0] - offset, 0.0),
    }
}

/// The fitted quantities.
#[derive(Clone, Copy, Debug)]
struct Params {
    alpha: f64,
    beta: f64,
    omega: f64,
    phi0: f64,
    rate0: f64,
    offset: f64,
    cubic: f64,
}

impl Params {
    fn to_vec(self, cubic: bool) -> Vec<f64> {
        let mut v = vec![
            self.alpha,
            self.beta,
            self.omega,
            self.phi0,
            self.rate0,
            self.offset,
        ];
        if cubic {
            v.push(self.cubic);
        }
        v
    }

    fn from_vec(v: &[f64], cubic: bool) -> Params {
        Params {
            alpha: v[0],
            beta: v[1],
            omega: v[2],
            phi0: v[3],
            rate0: v[4],
            offset: v[5],
            cubic: if cubic { v[6] } else { 0.0 },
        }
    }
}

/// Sensitivity state: x, v, then (∂x/∂p_j, ∂v/∂p_j) for p = α, β, ω, φ0, φ̇0, c.
const NS: usize = 14;

/// The 1-DoF decay at the record's times: the model roll (offset included) and, per sample,
/// its derivatives with respect to α, β, ω, φ0, φ̇0, c. None if the integration fails or the
/// roll runs away (a trial step of the least squares that went too far).
fn simulate(t: &[f64], p: &Params) -> Option<(Vec<f64>, Vec<[f64; 6]>)> {
    let Params {
        alpha,
        beta,
        omega,
        cubic,
        ..
    } = *p;
    let w2 = omega * omega;
    let mut rhs = |_t: f64, y: &[f64; NS], dy: &mut [f64; NS]| {
        let (x, v) = (y[0], y[1]);
        let restoring = x + cubic * x * x * x;
        dy[0] = v;
        dy[1] = -2.0 * alpha * v - beta * v.abs() * v - w2 * restoring;
        let fx = -w2 * (1.0 + 3.0 * cubic * x * x);
        let fv = -2.0 * alpha - 2.0 * beta * v.abs();
        let fp = [
            -2.0 * v,
            -v.abs() * v,
            -2.0 * omega * restoring,
            0.0,
            0.0,
            -w2 * x * x * x,
        ];
        for j in 0..6 {
            let (s, sv) = (y[2 + 2 * j], y[3 + 2 * j]);
            dy[2 + 2 * j] = sv;
            dy[3 + 2 * j] = fx * s + fv * sv + fp[j];
        }
    };
    let mut y0 = [0.0; NS];
    y0[0] = p.phi0;
    y0[1] = p.rate0;
    y0[2 + 2 * 3] = 1.0; // ∂x/∂φ0
    y0[3 + 2 * 4] = 1.0; // ∂v/∂φ̇0
    let n = t.len();
    let mut model = Vec::with_capacity(n);
    let mut jac = Vec::with_capacity(n);
    let options = Options {
        rtol: 1e-9,
        atol: 1e-12,
        ..Options::default()
    };
    let mut k = 0;
    let mut runaway = false;
    let out = integrate(&mut rhs, t[0], y0, t[n - 1], &[], &options, |s| {
        while k < n && t[k] <= s.t1 {
            let y = s.interpolate(t[k]);
            model.push(p.offset + y[0]);
            jac.push([y[2], y[4], y[6], y[8], y[10], y[12]]);
            k += 1;
        }
        if s.y1[0].abs() > 10.0 {
            runaway = true;
            Control::Stop
        } else {
            Control::Continue
        }
    });
    (out.is_ok() && !runaway && k == n).then_some((model, jac))
}

/// Sum of squared residuals of the model against the record.
fn ssr(model: &[f64], y: &[f64]) -> f64 {
    model.iter().zip(y).map(|(m, y)| (m - y) * (m - y)).sum()
}

/// Normal equations of the least squares at the current model: JᵀJ and Jᵀr, the columns
/// in the order of [`Params::to_vec`].
fn normal_equations(
    jac: &[[f64; 6]],
    model: &[f64],
    y: &[f64],
    cubic: bool,
) -> (DMatrix<f64>, DVector<f64>) {
    let np = if cubic { 7 } else { 6 };
    let mut a = DMatrix::<f64>::zeros(np, np);
    let mut g = DVector::<f64>::zeros(np);
    let mut row = [0.0; 7];
    for ((d, m), y) in jac.iter().zip(model).zip(y) {
        row[..5].copy_from_slice(&d[..5]);
        row[5] = 1.0; // the offset
        row[6] = d[5];
        let r = m - y;
        for j in 0..np {
            g[j] += row[j] * r;
            for l in 0..np {
                a[(j, l)] += row[j] * row[l];
            }
        }
    }
    (a, g)
}

/// Outcome of one least-squares fit.
struct LeastSquares {
    params: Params,
    /// Sum of squared residuals (rad²).
    ssr: f64,
    /// JᵀJ at the solution.
    normal: DMatrix<f64>,
    iterations: usize,
}

impl LeastSquares {
    /// Standard errors of α and β (1/s, 1/rad) from s² (JᵀJ)⁻¹, s² = SSR/(n − p).
    fn standard_errors(&self, n: usize) -> (f64, f64) {
        let np = self.normal.nrows();
        let s2 = self.ssr / (n.saturating_sub(np).max(1)) as f64;
        match self.normal.clone().try_inverse() {
            Some(c) => ((s2 * c[(0, 0)]).sqrt(), (s2 * c[(1, 1)]).sqrt()),
            None => (f64::NAN, f64::NAN),
        }
    }
}

/// Levenberg–Marquardt from `p0` over α, β, ω, φ0, φ̇0, offset (and c when `cubic`), with
/// Marquardt's scaling λ diag(JᵀJ).
fn levenberg_marquardt(t: &[f64], y: &[f64], p0: Params, cubic: bool) -> Result<LeastSquares> {
    let np = if cubic { 7 } else { 6 };
    let mut p = p0.to_vec(cubic);
    let (mut model, mut jac) = simulate(t, &Params::from_vec(&p, cubic)).ok_or_else(|| {
        Error::NoConvergence(
            "roll-decay fit: the start values from the extinction curve do not integrate".into(),
        )
    })?;
    let mut cost = ssr(&model, y);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    for _ in 0..200 {
        iterations += 1;
        let (a, g) = normal_equations(&jac, &model, y, cubic);
        let mut improved = false;
        let mut small_step = false;
        while lambda < 1e12 {
            let mut m = a.clone();
            for j in 0..np {
                m[(j, j)] += lambda * a[(j, j)].max(1e-300);
            }
            let Some(delta) = m.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            small_step = delta
                .iter()
                .zip(&p)
                .all(|(d, v)| d.abs() <= 1e-10 * (v.abs() + 1e-8));
            let trial: Vec<f64> = p.iter().zip(delta.iter()).map(|(v, d)| v + d).collect();
            if let Some((m2, j2)) = simulate(t, &Params::from_vec(&trial, cubic)) {
                let c2 = ssr(&m2, y);
                if c2 <= cost {
                    let gain = cost - c2;
                    p = trial;
                    model = m2;
                    jac = j2;
                    lambda = (lambda / 3.0).max(1e-12);
                    improved = gain > 1e-14 * cost;
                    cost = c2;
                    break;
                }
            }
            if small_step {
                break;
            }
            lambda *= 4.0;
        }
        if !improved || small_step {
            break;
        }
    }
    let (normal, _) = normal_equations(&jac, &model, y, cubic);
    Ok(LeastSquares {
        params: Params::from_vec(&p, cubic),
        ssr: cost,
        normal,
        iterations,
    })
}

/// Read a decay record from CSV text: two columns, time (s) and roll (deg); returns the
/// times (s) and the roll in radians, ready for [`fit_decay`].
///
/// Columns are separated by commas, semicolons (then a decimal comma is read as a point:
/// `0,2;9,87`), tabs or spaces. Blank lines and lines starting with `#` are skipped; the first
/// other line is a header if none of its fields is a number. At least [`MIN_SAMPLES`] and at
/// most [`MAX_SAMPLES`] samples, at most [`CSV_CAP`] bytes (checked first), finite values,
/// times strictly increasing. A byte-order mark is skipped.
///
/// # Errors
/// [`Error::InvalidField`] naming `decay_csv`, the line number and what is wrong.
pub fn parse_decay_csv(text: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    if text.len() as u64 > CSV_CAP.bytes {
        return Err(Error::field(
            "decay_csv",
            format!("{} bytes", text.len()),
            format!(
                "more than the cap of {} bytes ({})",
                CSV_CAP.bytes, CSV_CAP.why
            ),
        ));
    }
    let (mut t, mut roll) = (Vec::new(), Vec::new());
    // A line is echoed once the file has shown it is a record (a line of numbers read); a
    // file whose first data line is already text is not a decay record (a path to the wrong
    // file), and its lines, which may be anything, are not echoed.
    let bad = |line: usize, content: &str, reason: String, read: usize| {
        let shown = if read > 0
            || content
                .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
                .filter(|f| !f.is_empty())
                .all(|f| f.trim_matches('"').parse::<f64>().is_ok())
        {
            format!("line {line}: `{}`", crate::error::user_text(content))
        } else {
            format!("line {line}, the first after the header")
        };
        let reason = if shown.ends_with('`') {
            reason
        } else {
            "it is text, not a time (s) and a roll (deg): is this a roll-decay CSV?".to_string()
        };
        Error::field("decay_csv", shown, reason)
    };
    let mut first = true;
    let mut last_line = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.trim().trim_start_matches('\u{feff}').trim();
        if content.is_empty() || content.starts_with('#') {
            continue;
        }
        let fields: Vec<String> = if content.contains(';') {
            content
                .split(';')
                .map(|f| f.trim().replace(',', "."))
                .collect()
        } else if content.contains(',') {
            content.split(',').map(|f| f.trim().to_string()).collect()
        } else {
            content.split_whitespace().map(str::to_string).collect()
        };
        let mut fields: Vec<String> = fields
            .into_iter()
            .map(|f| f.trim_matches('"').trim().to_string())
            .collect();
        // A trailing separator leaves an empty last field.
        if fields.len() > 2 && fields.last().is_some_and(|f| f.is_empty()) {
            fields.pop();
        }
        let numbers: Vec<Option<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
        if first {
            first = false;
            if numbers.iter().all(Option::is_none) {
                continue; // header
            }
        }
        if fields.len() != 2 {
            return Err(bad(
                line,
                content,
                format!(
                    "{} columns; expected 2: time (s) and roll (deg)",
                    fields.len()
                ),
                t.len(),
            ));
        }
        let names = ["time", "roll"];
        let mut v = [0.0; 2];
        for c in 0..2 {
            match numbers[c] {
                Some(x) if x.is_finite() => v[c] = x,
                Some(_) => {
                    return Err(bad(
                        line,
                        content,
                        format!(
                            "the {} `{}` is not finite",
                            names[c],
                            crate::error::user_text(&fields[c])
                        ),
                        t.len(),
                    ))
                }
                None => {
                    return Err(bad(
                        line,
                        content,
                        format!(
                            "the {} `{}` is not a number",
                            names[c],
                            crate::error::user_text(&fields[c])
                        ),
                        t.len(),
                    ))
                }
            }
        }
        if let Some(&prev) = t.last() {
            if v[0] <= prev {
                return Err(bad(
                    line,
                    content,
                    format!(
                        "time {} s is not after the previous {} s: times must increase strictly",
                        crate::error::shown_number(v[0]),
                        crate::error::shown_number(prev)
                    ),
                    t.len(),
                ));
            }
        }
        if t.len() == MAX_SAMPLES {
            return Err(bad(
                line,
                content,
                format!("more than {MAX_SAMPLES} samples: resample the record (a decay test lasts 10–20 roll periods)"),
                t.len(),
            ));
        }
        t.push(v[0]);
        roll.push(v[1].to_radians());
        last_line = line;
    }
    if t.len() < MIN_SAMPLES {
        return Err(Error::field(
            "decay_csv",
            format!("{} samples (to line {last_line})", t.len()),
            format!(
                "a decay record needs at least {MIN_SAMPLES} samples of time (s) and roll (deg)"
            ),
        ));
    }
    Ok((t, roll))
}
