//! Statistics of the dynamic angle and of roll in irregular seas: the probability of
//! exceeding a threshold with its confidence interval and how it converges, the empirical
//! distribution, Rayleigh and Weibull fits of maxima by maximum likelihood, the most
//! probable largest value in a duration, zero up-crossings and cycle maxima of a record,
//! a check that a record's level is steady before its maxima are fitted, and Welch's
//! spectral density estimate.
//!
//! # Confidence interval of an exceedance probability
//! k of n samples exceed: p̂ = k/n. The default interval is **Clopper–Pearson** (the
//! "exact" binomial interval, from the Beta quantiles B(α/2; k, n−k+1) and
//! B(1−α/2; k+1, n−k)): its coverage is at least the nominal level for every p and n, which
//! is what a decision needs when the probability is small (a capsize-type event in a few
//! hundred onsets), at the cost of being conservative. **Wilson's** score interval is
//! offered too: closer to nominal on average, but below it for some (p, n). Both are for
//! independent samples: onsets branched from one realisation are nearly independent when
//! they are further apart than the roll's correlation time (a few natural periods); closer
//! ones make the interval optimistic (the integration plan spreads onsets accordingly and
//! combines seeds).
//!
//! # Maxima
//! Rayleigh: σ̂² = Σx²/(2n) (the MLE). Weibull F = 1 − exp(−(x/λ)^k): the MLE's shape solves
//! Σx^k ln x / Σx^k − 1/k − mean(ln x) = 0 (Newton from the moment estimate, bracketed),
//! λ̂ = (Σx^k/n)^{1/k}. The most probable largest of N independent maxima is the mode of
//! N f F^{N−1}: the root of f'/f + (N−1) f/F = 0, solved by bisection (for the exponential
//! case k = 1 it is exactly λ ln N, a test holds it; for Rayleigh it tends to σ√(2 ln N)).
//! N in a duration D is D/Tz with Tz the mean zero up-crossing period of the record.
//!
//! Depends on: statrs (Beta and normal quantiles), rustfft (Welch), `error`.

use crate::{Error, Result};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use statrs::distribution::{Beta, ContinuousCDF, Normal, StudentsT};
use std::f64::consts::PI;

/// Binomial confidence interval.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Interval {
    /// Clopper–Pearson (coverage ≥ nominal): the default.
    #[default]
    ClopperPearson,
    /// Wilson score interval (coverage near nominal on average).
    Wilson,
}

/// An exceedance probability with its confidence interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exceedance {
    /// Samples that exceed the threshold.
    pub exceed: usize,
    /// Samples.
    pub n: usize,
    /// k/n.
    pub p: f64,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Confidence level (e.g. 0.95).
    pub confidence: f64,
}

/// The interval for `k` successes in `n` trials at `confidence` ∈ (0, 1).
pub fn binomial_interval(
    k: usize,
    n: usize,
    confidence: f64,
    method: Interval,
) -> Result<(f64, f64)> {
    if n == 0 || k > n {
        return Err(Error::field(
            "samples",
            n,
            "need at least one sample and at most n exceedances",
        ));
    }
    if !(confidence > 0.0 && confidence < 1.0) {
        return Err(Error::field("confidence", confidence, "must be in (0, 1)"));
    }
    let alpha = 1.0 - confidence;
    let (kf, nf) = (k as f64, n as f64);
    Ok(match method {
        Interval::ClopperPearson => {
            let lo = if k == 0 {
                0.0
            } else {
                Beta::new(kf, nf - kf + 1.0)
                    .map(|b| b.inverse_cdf(alpha / 2.0))
                    .unwrap_or(0.0)
            };
            let hi = if k == n {
                1.0
            } else {
                Beta::new(kf + 1.0, nf - kf)
                    .map(|b| b.inverse_cdf(1.0 - alpha / 2.0))
                    .unwrap_or(1.0)
            };
            (lo, hi)
        }
        Interval::Wilson => {
            let z = Normal::new(0.0, 1.0)
                .map(|d| d.inverse_cdf(1.0 - alpha / 2.0))
                .unwrap_or(1.96);
            let p = kf / nf;
            let z2 = z * z;
            let centre = (p + z2 / (2.0 * nf)) / (1.0 + z2 / nf);
            let half = z / (1.0 + z2 / nf) * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
            ((centre - half).max(0.0), (centre + half).min(1.0))
        }
    })
}

/// Probability that a sample exceeds `threshold` (strictly), with its interval.
pub fn exceedance(
    samples: &[f64],
    threshold: f64,
    confidence: f64,
    method: Interval,
) -> Result<Exceedance> {
    let k = samples.iter().filter(|&&x| x > threshold).count();
    let (lower, upper) = binomial_interval(k, samples.len(), confidence, method)?;
    Ok(Exceedance {
        exceed: k,
        n: samples.len(),
        p: k as f64 / samples.len().max(1) as f64,
        lower,
        upper,
        confidence,
    })
}

/// How the estimate converges: the exceedance after the first n samples (in the order
/// given), at n = 1, 2, 3, 5, 8, … (about 10 per decade) and at the end.
pub fn convergence(
    samples: &[f64],
    threshold: f64,
    confidence: f64,
    method: Interval,
) -> Result<Vec<Exceedance>> {
    let mut out = Vec::new();
    let mut k = 0;
    let mut next = 1.0f64;
    for (i, &x) in samples.iter().enumerate() {
        if x > threshold {
            k += 1;
        }
        let n = i + 1;
        if n as f64 >= next || n == samples.len() {
            let (lower, upper) = binomial_interval(k, n, confidence, method)?;
            out.push(Exceedance {
                exceed: k,
                n,
                p: k as f64 / n as f64,
                lower,
                upper,
                confidence,
            });
            while next <= n as f64 {
                next = (next * 10f64.powf(0.1)).max(next + 1.0);
            }
        }
    }
    Ok(out)
}

/// The empirical distribution of samples.
#[derive(Clone, Debug, PartialEq)]
pub struct Empirical {
    /// The samples, sorted ascending (NaN refused).
    pub sorted: Vec<f64>,
}

impl Empirical {
    /// Sort the samples; NaNs are an error.
    pub fn new(samples: &[f64]) -> Result<Empirical> {
        if samples.is_empty() || samples.iter().any(|x| x.is_nan()) {
            return Err(Error::field(
                "samples",
                samples.len(),
                "need at least one sample and no NaN",
            ));
        }
        let mut sorted = samples.to_vec();
        sorted.sort_by(f64::total_cmp);
        Ok(Empirical { sorted })
    }

    /// Fraction of samples ≤ x.
    pub fn cdf(&self, x: f64) -> f64 {
        self.sorted.partition_point(|&v| v <= x) as f64 / self.sorted.len() as f64
    }

    /// The exceedance curve: (x_(i), 1 − i/(n + 1)) for the i-th smallest (1-based):
    /// Weibull's plotting position, E[F(x_(i))] = i/(n + 1), so that the curve never claims
    /// a probability of 0 or 1 from a finite sample.
    pub fn exceedance_curve(&self) -> Vec<(f64, f64)> {
        let n = self.sorted.len() as f64;
        self.sorted
            .iter()
            .enumerate()
            .map(|(i, &x)| (x, 1.0 - (i as f64 + 1.0) / (n + 1.0)))
            .collect()
    }

    /// Histogram over `bins` equal bins from the smallest to the largest sample:
    /// (bin edges, counts).
    pub fn histogram(&self, bins: usize) -> (Vec<f64>, Vec<usize>) {
        let bins = bins.max(1);
        let (lo, hi) = (
            self.sorted[0],
            *self.sorted.last().unwrap_or(&self.sorted[0]),
        );
        let w = if hi > lo {
            (hi - lo) / bins as f64
        } else {
            1.0
        };
        let edges = (0..=bins).map(|i| lo + i as f64 * w).collect();
        let mut counts = vec![0; bins];
        for &x in &self.sorted {
            let i = (((x - lo) / w) as usize).min(bins - 1);
            counts[i] += 1;
        }
        (edges, counts)
    }
}

/// A Weibull distribution F(x) = 1 − exp(−(x/λ)^k), x ≥ 0 (Rayleigh: k = 2, λ = σ√2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weibull {
    /// Shape k.
    pub shape: f64,
    /// Scale λ (units of the samples).
    pub scale: f64,
}

impl Weibull {
    /// The Rayleigh distribution of parameter σ.
    pub fn rayleigh(sigma: f64) -> Weibull {
        Weibull {
            shape: 2.0,
            scale: sigma * std::f64::consts::SQRT_2,
        }
    }

    /// Rayleigh σ for a Weibull of shape 2.
    pub fn rayleigh_sigma(&self) -> f64 {
        self.scale / std::f64::consts::SQRT_2
    }

    /// P(X ≤ x).
    pub fn cdf(&self, x: f64) -> f64 {
        if x <= 0.0 {
            0.0
        } else {
            1.0 - (-(x / self.scale).powf(self.shape)).exp()
        }
    }

    /// P(X > x).
    pub fn exceedance(&self, x: f64) -> f64 {
        if x <= 0.0 {
            1.0
        } else {
            (-(x / self.scale).powf(self.shape)).exp()
        }
    }

    /// x with P(X ≤ x) = p.
    pub fn quantile(&self, p: f64) -> f64 {
        self.scale * (-(1.0 - p).ln()).powf(1.0 / self.shape)
    }

    /// The most probable largest of `n` independent samples: the mode of n f F^{n−1}.
    pub fn most_probable_largest(&self, n: f64) -> f64 {
        let (k, l) = (self.shape, self.scale);
        if n <= 1.0 {
            // Mode of the distribution itself.
            return if k > 1.0 {
                l * ((k - 1.0) / k).powf(1.0 / k)
            } else {
                0.0
            };
        }
        // d/dx ln(n f F^{n−1}) = (k−1)/x − (k/l)(x/l)^{k−1} + (n−1) f/F, decreasing through
        // its root; f/F = (k/l)(x/l)^{k−1} e^{−u}/(1 − e^{−u}), u = (x/l)^k.
        let g = |x: f64| {
            let u = (x / l).powf(k);
            let hz = k / l * (x / l).powf(k - 1.0);
            let ratio = if u < 1e-12 {
                1.0 / u
            } else {
                (-u).exp() / (-(-u).exp_m1())
            };
            (k - 1.0) / x - hz + (n - 1.0) * hz * ratio
        };
        let (mut lo, mut hi) = (l * 1e-6, l * ((n.ln() + 20.0).powf(1.0 / k)) * 2.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g(mid) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    }
}

fn check_positive(samples: &[f64]) -> Result<()> {
    if samples.len() < 2 || samples.iter().any(|&x| !(x.is_finite() && x > 0.0)) {
        return Err(Error::field(
            "maxima",
            samples.len(),
            "need at least two maxima, all positive and finite",
        ));
    }
    Ok(())
}

/// Rayleigh fit by maximum likelihood: σ̂ = √(Σx²/(2n)).
pub fn fit_rayleigh(samples: &[f64]) -> Result<Weibull> {
    check_positive(samples)?;
    let s2 = samples.iter().map(|x| x * x).sum::<f64>() / (2.0 * samples.len() as f64);
    Ok(Weibull::rayleigh(s2.sqrt()))
}

/// Two-parameter Weibull fit by maximum likelihood.
pub fn fit_weibull(samples: &[f64]) -> Result<Weibull> {
    check_positive(samples)?;
    let n = samples.len() as f64;
    let logs: Vec<f64> = samples.iter().map(|x| x.ln()).collect();
    let mean_log = logs.iter().sum::<f64>() / n;
    // Scale the samples by their largest so x^k cannot overflow.
    let xmax = samples.iter().cloned().fold(0.0, f64::max);
    let ln_max = xmax.ln();
    let eq = |k: f64| {
        let (mut s0, mut s1) = (0.0, 0.0);
        for l in &logs {
            let w = (k * (l - ln_max)).exp();
            s0 += w;
            s1 += w * l;
        }
        s1 / s0 - 1.0 / k - mean_log
    };
    if logs.iter().all(|l| (l - mean_log).abs() < 1e-12) {
        return Err(Error::field(
            "maxima",
            samples.len(),
            "all maxima are equal: no spread to fit",
        ));
    }
    // eq is increasing in k: bracket and bisect (robust; 100 halvings reach round-off).
    let (mut lo, mut hi) = (1e-3, 1.0);
    while eq(hi) < 0.0 && hi < 1e4 {
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if eq(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let k = 0.5 * (lo + hi);
    let mean_xk = logs.iter().map(|l| (k * (l - ln_max)).exp()).sum::<f64>() / n;
    Ok(Weibull {
        shape: k,
        scale: xmax * mean_xk.powf(1.0 / k),
    })
}

/// Zero up-crossings of a record about `mean`: (count, mean period s) over the record's
/// span; period NaN with fewer than two crossings. Times `t` (s) increasing.
pub fn zero_upcrossings(t: &[f64], x: &[f64], mean: f64) -> (usize, f64) {
    let mut times = Vec::new();
    for i in 1..x.len().min(t.len()) {
        let (a, b) = (x[i - 1] - mean, x[i] - mean);
        if a < 0.0 && b >= 0.0 {
            times.push(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
        }
    }
    let period = if times.len() >= 2 {
        (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64
    } else {
        f64::NAN
    };
    (times.len(), period)
}

/// The largest value of the record above `mean` between successive zero up-crossings
/// (one maximum per cycle; for roll to port pass the negated record), relative to `mean`.
pub fn cycle_maxima(x: &[f64], mean: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut started = false;
    let mut best = f64::NEG_INFINITY;
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - mean, x[i] - mean);
        if a < 0.0 && b >= 0.0 {
            if started && best > 0.0 {
                out.push(best);
            }
            started = true;
            best = f64::NEG_INFINITY;
        }
        best = best.max(b);
    }
    out
}

/// Nominal significance level of [`stationarity`]. On steady narrow-band records of 60
/// cycles the false alarms measured are 3 % to 7 % (more for lighter damping: `tests`).
pub const STATIONARITY_SIGNIFICANCE: f64 = 0.01;

/// The comparison of the level of a record's first and second halves (a check that the roll
/// is steady before a distribution is fitted to its maxima).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stationarity {
    /// RMS about the record's mean in the first and the second halves (units of the record).
    pub rms: (f64, f64),
    /// The difference of the halves' mean log cycle mean squares over its standard error.
    pub z: f64,
    /// Degrees of freedom of that standard error (Welch–Satterthwaite, of the effective
    /// numbers of independent cycles).
    pub dof: f64,
    /// Two-sided p-value of z against Student's t with `dof`.
    pub p_value: f64,
}

impl Stationarity {
    /// Whether the halves agree at [`STATIONARITY_SIGNIFICANCE`].
    pub fn stationary(&self) -> bool {
        self.p_value >= STATIONARITY_SIGNIFICANCE
    }
}

/// Whether records are stationary in level: each of `records` is an evenly sampled record
/// with its mean, `cycle` the samples in one roll cycle (the zero up-crossing period over
/// the step); the mean square about the mean in the first halves (pooled over the records)
/// is compared with that in the second halves. `None` when a half has fewer than 8 cycles
/// or no variation.
///
/// Why this test: a decaying (or growing) transient changes the level of the roll across
/// the record, which the fits of its maxima then read as a spread (a decaying start-up gives
/// a Weibull shape below 1 and a largest roll in an hour far above any observed). The mean
/// square is what the Rayleigh fit estimates (the maxima's mean square is 2σ² for a
/// narrow-band roll); it is compared between the halves on the log scale, z = ln(m₁/m₂)/
/// √(V₁ + V₂), Vₕ = Var(mₕ)/mₕ² (the delta method), approximately standard normal for a
/// stationary record. Roll comes in groups as long as its decay time, so successive cycles
/// are far from independent: the record is cut into cycles, and the cycles' mean squares
/// eⱼ are taken as an AR(1) sequence, the exact correlation of the squared envelope of a
/// linear oscillator's response to a broad excitation (|r(τ)|² = e^{−2ζωₙ|τ|}), so Var(mₕ)
/// = s²(1 + ρ)/(n(1 − ρ)), ρ the lag-one correlation of the eⱼ corrected for its
/// small-sample bias ((nρ̂ + 1)/(n − 3), Marriott–Pope), s and ρ taken about a straight line
/// fitted to each half (under stationarity that removes almost nothing, while a trend would
/// otherwise count as scatter and hide itself). Simpler tests were weighed: a Weibull shape
/// below 1 is also what a stationary but intermittent (parametric) roll can give, and a
/// Mann–Kendall trend test on the maxima assumes them independent, which grouped roll is
/// not (its false alarms would be far above its level). A nonparametric long-run variance
/// (Newey–West) was tried and rejected: on records of a few decay times its own scatter
/// gave 18 % false alarms at a 1 % level. The false alarms of this test are measured in
/// `tests`.
pub fn stationarity(records: &[(&[f64], f64)], cycle: usize) -> Option<Stationarity> {
    let cycle = cycle.max(1);
    // Each record's halves as sequences of cycle mean squares.
    let halves: Vec<(Vec<f64>, Vec<f64>)> = records
        .iter()
        .map(|(x, mean)| {
            let e: Vec<f64> = x
                .chunks_exact(cycle)
                .map(|c| {
                    let e = c.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / cycle as f64;
                    e.max(f64::MIN_POSITIVE).ln()
                })
                .collect();
            let mid = e.len() / 2;
            (e[..mid].to_vec(), e[mid..].to_vec())
        })
        .collect();
    // Residuals about each run's straight line.
    // Residuals about each run's straight line.
    let detrend = |y: &[f64]| -> Vec<f64> {
        let m = y.len() as f64;
        let mean = y.iter().sum::<f64>() / m;
        let ti = (m - 1.0) / 2.0;
        let (mut sty, mut stt) = (0.0, 0.0);
        for (i, v) in y.iter().enumerate() {
            let d = i as f64 - ti;
            sty += d * (v - mean);
            stt += d * d;
        }
        let slope = if stt > 0.0 { sty / stt } else { 0.0 };
        y.iter()
            .enumerate()
            .map(|(i, v)| v - mean - slope * (i as f64 - ti))
            .collect()
    };
    let runs: Vec<[Vec<f64>; 2]> = halves
        .iter()
        .map(|(a, b)| [detrend(a), detrend(b)])
        .collect();
    // One ρ for both halves (the same process under stationarity), from all the residuals,
    // corrected for its small-sample bias.
    let (mut c0, mut c1, mut n, mut pieces) = (0.0, 0.0, 0usize, 0usize);
    for r in runs.iter().flatten() {
        c0 += r.iter().map(|v| v * v).sum::<f64>();
        c1 += r.iter().zip(&r[1..]).map(|(a, b)| a * b).sum::<f64>();
        n += r.len();
        pieces += 1;
    }
    if c0.is_nan() || c0 <= 0.0 {
        return None;
    }
    let per_piece = n as f64 / pieces as f64;
    let rho = ((per_piece * c1 / c0 + 1.0) / (per_piece - 3.0)).clamp(0.0, 0.99);
    let inflation = (1.0 + rho) / (1.0 - rho);
    let half = |h: usize| -> Option<(f64, f64, f64, f64)> {
        let count: usize = halves
            .iter()
            .map(|p| if h == 0 { p.0.len() } else { p.1.len() })
            .sum();
        if count < 8 * halves.len() {
            return None;
        }
        let sum: f64 = halves
            .iter()
            .map(|p| if h == 0 { &p.0 } else { &p.1 }.iter().sum::<f64>())
            .sum();
        let ss: f64 = runs
            .iter()
            .map(|r| r[h].iter().map(|v| v * v).sum::<f64>())
            .sum();
        let squares: f64 = records
            .iter()
            .map(|(x, mean)| {
                let (nb, mid) = (x.len() / cycle, x.len() / cycle / 2);
                let part = if h == 0 {
                    &x[..mid * cycle]
                } else {
                    &x[mid * cycle..nb * cycle]
                };
                part.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>()
            })
            .sum();
        let m = count as f64;
        // Sample size n/inflation: what s²/n_eff needs; and its degrees of freedom.
        Some((
            squares / (m * cycle as f64),
            sum / m,
            ss / m * inflation / m,
            m / inflation,
        ))
    };
    let (m1, l1, v1, n1) = half(0)?;
    let (m2, l2, v2, n2) = half(1)?;
    if !(m1 > 0.0 && m2 > 0.0) {
        return None;
    }
    let v = v1 + v2;
    let ratio = l1 - l2;
    let z = if v > 0.0 {
        ratio / v.sqrt()
    } else if ratio == 0.0 {
        0.0
    } else {
        ratio.signum() * f64::INFINITY
    };
    // Welch–Satterthwaite degrees of freedom of the effective sizes (the scatter is
    // estimated from few independent cycles: a normal reference would give too many false
    // alarms).
    let dof = if v1 > 0.0 && v2 > 0.0 {
        ((v1 + v2).powi(2) / (v1 * v1 / (n1 - 1.0).max(1.0) + v2 * v2 / (n2 - 1.0).max(1.0)))
            .max(1.0)
    } else {
        1.0
    };
    let t = StudentsT::new(0.0, 1.0, dof).ok()?;
    Some(Stationarity {
        rms: (m1.sqrt(), m2.sqrt()),
        z,
        dof,
        p_value: 2.0 * (1.0 - t.cdf(z.abs())),
    })
}

/// Welch's estimate of the one-sided spectral density of an evenly sampled record (step
/// `dt` s): Hann-windowed segments of `segment` samples overlapping by half, mean removed
/// per segment. Returns (ω rad/s, S(ω) units²·s/rad), normalised so Σ S Δω ≈ variance.
pub fn welch(x: &[f64], dt: f64, segment: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    if segment < 8 || x.len() < segment || !(dt.is_finite() && dt > 0.0) {
        return Err(Error::field(
            "segment",
            segment,
            "need at least 8 samples per segment and a record at least as long",
        ));
    }
    let w: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let half = segment / 2;
    let mut acc = vec![0.0; half + 1];
    let mut count = 0;
    let mut start = 0;
    let mut buf = vec![Complex::new(0.0, 0.0); segment];
    while start + segment <= x.len() {
        let s = &x[start..start + segment];
        let mean = s.iter().sum::<f64>() / segment as f64;
        for i in 0..segment {
            buf[i] = Complex::new((s[i] - mean) * w[i], 0.0);
        }
        fft.process(&mut buf);
        for (k, a) in acc.iter_mut().enumerate() {
            *a += buf[k].norm_sqr();
        }
        count += 1;
        start += segment / 2;
    }
    let dw = 2.0 * PI / (segment as f64 * dt);
    // Two-sided |X|²·dt/(U·2π) per rad/s; doubled for the one-sided density except at 0
    // and Nyquist.
    let omega = (0..=half).map(|k| k as f64 * dw).collect();
    let s = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let two = if k == 0 || k == half { 1.0 } else { 2.0 };
            two * a / count as f64 * dt / (u * 2.0 * PI)
        })
        .collect();
    Ok((omega, s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::ChaCha8Rng;
    use rand::{RngExt, SeedableRng};

    /// A narrow-band Gaussian roll: a damped oscillator (natural frequency `wn` rad/s,
    /// damping ratio `zeta`) driven by white noise, discretised exactly as an AR(2) process
    /// at step `dt`, started after ten decay times so it is stationary; plus the free decay
    /// from `start` (units of the stationary standard deviation). `n` samples, unit variance.
    fn oscillator(
        rng: &mut ChaCha8Rng,
        wn: f64,
        zeta: f64,
        dt: f64,
        n: usize,
        start: f64,
    ) -> Vec<f64> {
        let r = (-zeta * wn * dt).exp();
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let (a1, a2) = (2.0 * r * (wd * dt).cos(), -r * r);
        let mut gauss = || {
            let (u, v): (f64, f64) = (rng.random(), rng.random());
            (-2.0 * (1.0 - u).ln()).sqrt() * (2.0 * PI * v).cos()
        };
        let burn = (10.0 / (zeta * wn * dt)) as usize;
        let (mut x1, mut x2) = (0.0, 0.0);
        let mut x = Vec::with_capacity(n);
        for i in 0..burn + n {
            let x0 = a1 * x1 + a2 * x2 + gauss();
            (x2, x1) = (x1, x0);
            if i >= burn {
                x.push(x0);
            }
        }
        let sd = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        x.iter()
            .enumerate()
            .map(|(i, v)| {
                let t = i as f64 * dt;
                v / sd + start * (-zeta * wn * t).exp() * (wd * t).cos()
            })
            .collect()
    }

    /// The stationarity check on narrow-band records of 600 s with a 10 s period (60 cycles)
    /// and damping ratios ζ 0.01, 0.02, 0.05, 0.1 (groups of many to a few cycles), 400
    /// records each. Stationary, the false alarms measured are 7.3 %, 5.5 %, 2.8 % and 3.3 %
    /// at a nominal 1 %: a 600 s record of light damping holds only a few decay times, and
    /// the AR(1) inflation is an approximation. A free decay from 10⁴ times the steady
    /// standard deviation (what roll-stats meets when the sea hardly sustains roll and the
    /// initial heel does all) is seen in 100 %, 89 %, 73 % and 0 % of records (at ζ 0.1 it
    /// is over in the first 150 s, and the fits barely see it); a decay from 20σ over a steady
    /// roll in 53 %, 64 %, 5 % and 2 %.
    #[test]
    fn stationarity_keeps_near_its_level_and_sees_a_decay() {
        let mut rng = ChaCha8Rng::seed_from_u64(16);
        let (wn, dt, n) = (2.0 * PI / 10.0, 0.2, 3000);
        let trials = 400;
        let flagged = |x: &[f64]| {
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            !stationarity(&[(x, mean)], (10.0 / dt) as usize)
                .unwrap()
                .stationary()
        };
        let mut results = Vec::new();
        for (zeta, bound) in [(0.01, 0.10), (0.02, 0.08), (0.05, 0.05), (0.1, 0.05)] {
            let count = |rng: &mut ChaCha8Rng, start: f64| {
                (0..trials)
                    .filter(|_| flagged(&oscillator(rng, wn, zeta, dt, n, start)))
                    .count()
            };
            let steady = count(&mut rng, 0.0);
            let over_steady = count(&mut rng, 20.0);
            let pure = count(&mut rng, 1e4);
            eprintln!(
                "ζ {zeta}: false alarms {steady}/{trials}; decays from 20σ seen {over_steady}/{trials}, from 10⁴σ {pure}/{trials}"
            );
            results.push((zeta, bound, steady, pure));
        }
        for (zeta, bound, steady, pure) in results {
            assert!(
                (steady as f64) < bound * trials as f64,
                "ζ {zeta}: {steady} false alarms of {trials}"
            );
            // A decay that spans the record is seen always; one that reaches the steady level
            // inside it leaves a knee that the straight line does not take out, which raises
            // the estimated scatter (measured: 89 % at ζ 0.02, 73 % at 0.05).
            if zeta == 0.01 {
                assert_eq!(pure, trials, "ζ {zeta}: {pure} of {trials} decays seen");
            } else if zeta == 0.02 {
                assert!(
                    pure as f64 > 0.85 * trials as f64,
                    "ζ {zeta}: {pure} of {trials}"
                );
            }
        }
    }

    #[test]
    fn clopper_pearson_covers_at_least_the_nominal_level() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let trials = 2000;
        let mut wilson_mean = 0.0;
        let ps = [0.01, 0.05, 0.1, 0.3, 0.5];
        for &p in &ps {
            for n in [30usize, 200] {
                let (mut cp, mut wi) = (0, 0);
                for _ in 0..trials {
                    let k = (0..n).filter(|_| rng.random::<f64>() < p).count();
                    let (lo, hi) = binomial_interval(k, n, 0.95, Interval::ClopperPearson).unwrap();
                    cp += (lo <= p && p <= hi) as usize;
                    let (lo, hi) = binomial_interval(k, n, 0.95, Interval::Wilson).unwrap();
                    wi += (lo <= p && p <= hi) as usize;
                }
                let (cp, wi) = (cp as f64 / trials as f64, wi as f64 / trials as f64);
                // 3σ of the Monte Carlo estimate of a 95 % coverage is 0.015.
                assert!(cp >= 0.95 - 0.015, "Clopper–Pearson p {p} n {n}: {cp}");
                wilson_mean += wi / (2 * ps.len()) as f64;
            }
        }
        assert!(
            (wilson_mean - 0.95).abs() < 0.02,
            "Wilson mean coverage {wilson_mean}"
        );
        // Known value: k = 0 of n = 10 at 95 %: upper 1 − 0.025^{1/10} = 0.3085.
        let (lo, hi) = binomial_interval(0, 10, 0.95, Interval::ClopperPearson).unwrap();
        assert_eq!(lo, 0.0);
        assert!((hi - (1.0 - 0.025f64.powf(0.1))).abs() < 1e-9);
    }

    #[test]
    fn maximum_likelihood_recovers_known_distributions() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let truth = Weibull {
            shape: 1.7,
            scale: 3.0,
        };
        let s: Vec<f64> = (0..5000)
            .map(|_| truth.quantile(rng.random::<f64>()))
            .collect();
        let f = fit_weibull(&s).unwrap();
        // Standard errors at n = 5000: shape ≈ 0.78 k/√n = 0.019, scale ≈ 1.05 λ/(k√n) = 0.026.
        assert!((f.shape - 1.7).abs() < 0.06, "{f:?}");
        assert!((f.scale - 3.0).abs() < 0.08, "{f:?}");
        let sigma = 0.2;
        let r = Weibull::rayleigh(sigma);
        let s: Vec<f64> = (0..5000).map(|_| r.quantile(rng.random::<f64>())).collect();
        let f = fit_rayleigh(&s).unwrap();
        assert!((f.rayleigh_sigma() / sigma - 1.0).abs() < 0.03);
        let w = fit_weibull(&s).unwrap();
        assert!((w.shape - 2.0).abs() < 0.08, "{w:?}");
        assert!(fit_weibull(&[1.0]).is_err());
        assert!(fit_weibull(&[1.0, -1.0]).is_err());
    }

    #[test]
    fn most_probable_largest_is_the_mode_of_the_maximum() {
        // Exponential: exactly λ ln N.
        let e = Weibull {
            shape: 1.0,
            scale: 2.0,
        };
        for n in [10.0, 1000.0, 1e6] {
            assert!((e.most_probable_largest(n) - 2.0 * f64::ln(n)).abs() < 1e-9);
        }
        // Rayleigh: σ √(2 ln N) asymptotically (within 1 % at N = 1e4).
        let r = Weibull::rayleigh(1.0);
        let n = 1e4;
        assert!((r.most_probable_largest(n) / (2.0 * f64::ln(n)).sqrt() - 1.0).abs() < 0.01);
        // Against simulation: the histogram of the maximum of 100 Rayleigh samples peaks
        // at the computed mode.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mode = r.most_probable_largest(100.0);
        let maxima: Vec<f64> = (0..20000)
            .map(|_| {
                (0..100)
                    .map(|_| r.quantile(rng.random::<f64>()))
                    .fold(0.0, f64::max)
            })
            .collect();
        let (edges, counts) = Empirical::new(&maxima).unwrap().histogram(40);
        let i = counts
            .iter()
            .enumerate()
            .max_by_key(|c| c.1)
            .map(|c| c.0)
            .unwrap();
        let peak = 0.5 * (edges[i] + edges[i + 1]);
        assert!(
            (peak - mode).abs() < 2.0 * (edges[1] - edges[0]),
            "{peak} vs {mode}"
        );
    }

    #[test]
    fn crossings_maxima_and_exceedance_of_a_known_record() {
        let t: Vec<f64> = (0..10000).map(|i| i as f64 * 0.01).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|t| 2.0 * (2.0 * PI * t / 8.0).sin() + 0.5)
            .collect();
        let (n, period) = zero_upcrossings(&t, &x, 0.5);
        // Up-crossings at 8, 16, … 96 s (the start at t = 0 is on the mean, not across it).
        assert_eq!(n, 12);
        assert!((period - 8.0).abs() < 1e-6);
        let m = cycle_maxima(&x, 0.5);
        assert_eq!(m.len(), 11);
        assert!(m.iter().all(|v| (v - 2.0).abs() < 1e-3));
        let e = exceedance(&[1.0, 2.0, 3.0, 4.0], 2.5, 0.95, Interval::ClopperPearson).unwrap();
        assert_eq!((e.exceed, e.n), (2, 4));
        assert!(e.lower < 0.5 && e.upper > 0.5);
        let c = convergence(&[1.0; 100], 0.5, 0.95, Interval::Wilson).unwrap();
        assert_eq!(c.last().unwrap().n, 100);
        assert!(c.windows(2).all(|w| w[1].n > w[0].n));
        let emp = Empirical::new(&[3.0, 1.0, 2.0]).unwrap();
        assert_eq!(emp.cdf(2.0), 2.0 / 3.0);
        let curve = emp.exceedance_curve();
        assert_eq!(curve[0], (1.0, 0.75));
        assert_eq!(curve[2], (3.0, 0.25));
    }

    #[test]
    fn welch_of_white_noise_is_flat_at_the_variance_density() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let dt = 0.5;
        let x: Vec<f64> = (0..200_000).map(|_| rng.random::<f64>() - 0.5).collect();
        let (w, s) = welch(&x, dt, 256).unwrap();
        // Variance 1/12 spread over 0 … π/dt.
        let level = (1.0 / 12.0) / (PI / dt);
        let mid: Vec<f64> = s[10..118].to_vec();
        let mean = mid.iter().sum::<f64>() / mid.len() as f64;
        assert!((mean / level - 1.0).abs() < 0.02, "{mean} vs {level}");
        assert!((w[1] - 2.0 * PI / (256.0 * dt)).abs() < 1e-12);
    }
}
