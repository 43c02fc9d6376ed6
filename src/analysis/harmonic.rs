//! The amplitude (and the complex coefficient) of one harmonic of a sampled signal: how the
//! time-domain RAOs are read off simulated heave, pitch and roll.
//! Depends on: nothing but std.

/// Amplitude of the component at `omega` (rad/s) of a series over its last `periods` whole
/// periods: |2/T ∫ x e^{iωt} dt| by the trapezoid rule (spectrally accurate for a smooth
/// periodic signal over whole periods: this is one DFT bin, exactly at the frequency).
pub fn harmonic_amplitude(t: &[f64], x: &[f64], omega: f64, periods: f64) -> f64 {
    let (scale, re, im) = trapezoid_bin(t, x, omega, periods);
    scale * (re * re + im * im).sqrt()
}

/// The complex coefficient c of the component at `omega` (rad/s) of a series over its last
/// `periods` whole periods, x ≈ Re(c e^{−iωt}): c = 2/T ∫ x e^{iωt} dt by the trapezoid rule,
/// as [`harmonic_amplitude`] (whose value is |c|), returned as [re, im]; its argument is the
/// phase of the e^{−iωt} convention of the frequency domain (`hydrodynamics::rao`).
pub fn harmonic_coefficient(t: &[f64], x: &[f64], omega: f64, periods: f64) -> [f64; 2] {
    let (scale, re, im) = trapezoid_bin(t, x, omega, periods);
    [scale * re, scale * im]
}

/// The two functions' shared sum: (2/T, ∫ x cos ωt dt, ∫ x sin ωt dt) over the last
/// `periods` periods by the trapezoid rule.
fn trapezoid_bin(t: &[f64], x: &[f64], omega: f64, periods: f64) -> (f64, f64, f64) {
    let span = periods * 2.0 * std::f64::consts::PI / omega;
    let t_end = *t.last().unwrap_or(&0.0);
    let t0 = t_end - span;
    let (mut re, mut im) = (0.0, 0.0);
    for i in 1..t.len() {
        if t[i - 1] < t0 {
            continue;
        }
        let dt = t[i] - t[i - 1];
        let f = |j: usize| (x[j] * (omega * t[j]).cos(), x[j] * (omega * t[j]).sin());
        let (a, b) = (f(i - 1), f(i));
        re += 0.5 * (a.0 + b.0) * dt;
        im += 0.5 * (a.1 + b.1) * dt;
    }
    let scale = 2.0 / (t_end - t.iter().copied().find(|&ti| ti >= t0).unwrap_or(t0));
    (scale, re, im)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amplitude_of_a_pure_tone_over_whole_periods() {
        let w = 0.7;
        let t: Vec<f64> = (0..=2000).map(|i| i as f64 * 0.05).collect();
        let x: Vec<f64> = t.iter().map(|&t| 1.5 * (w * t + 0.3).cos() + 0.2).collect();
        let a = harmonic_amplitude(&t, &x, w, 6.0);
        assert!((a - 1.5).abs() < 0.02, "{a}");
        // x = Re(c e^{−iωt}) with c = 1.5 e^{−0.3i}.
        let [re, im] = harmonic_coefficient(&t, &x, w, 6.0);
        assert!((re.hypot(im) - a).abs() < 1e-12, "{re} {im}");
        assert!((im.atan2(re) + 0.3).abs() < 0.01, "{re} {im}");
    }
}
