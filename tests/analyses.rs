//! The analyses of issue 6 against exact answers: the roll-decay fit on records made by the
//! 1-DoF model itself (clean, offset, noisy) and by the full 4-DoF model, the decay CSV
//! reader, amplitude spectra of sinusoids and of the transient roll in head sea (paper
//! Fig. 11), and the Ince–Strutt chart against the classical expansions of the Mathieu
//! transition curves (paper Fig. 18). Runs natively and in `scripts/test-wasm.sh node`.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use heelwave::analysis::mathieu::{
    is_unstable, monodromy_trace, operating_point, stability_chart, tongue_boundaries,
    transition_curves,
};
use heelwave::analysis::roll_decay::{fit_decay, parse_decay_csv};
use heelwave::analysis::spectrum::{
    amplitude_spectrum, amplitude_spectrum_padded, peaks, Padding, Window,
};
use heelwave::api;
use heelwave::integrate::{integrate, Control, Options};
use heelwave::scenario::Scenario;
use std::f64::consts::PI;

/// Deterministic Gaussian noise: xorshift64* and Box–Muller.
struct Gauss(u64);

impl Gauss {
    fn uniform(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        ((x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    }
}

/// The 1-DoF decay φ̈ + 2αφ̇ + β|φ̇|φ̇ + ω²φ = 0 from φ0 (rad) at rest, sampled every `dt`
/// from 0 to `duration` (s), plus `offset` (rad).
fn one_dof_record(
    (alpha, beta, omega): (f64, f64, f64),
    phi0: f64,
    offset: f64,
    dt: f64,
    duration: f64,
) -> (Vec<f64>, Vec<f64>) {
    let n = (duration / dt).round() as usize + 1;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut rhs = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
        dy[0] = y[1];
        dy[1] = -2.0 * alpha * y[1] - beta * y[1].abs() * y[1] - omega * omega * y[0];
    };
    let options = Options {
        rtol: 1e-11,
        atol: 1e-13,
        ..Options::default()
    };
    let mut roll = Vec::with_capacity(n);
    let mut k = 0;
    integrate(&mut rhs, 0.0, [phi0, 0.0], t[n - 1], &[], &options, |s| {
        while k < n && t[k] <= s.t1 {
            roll.push(offset + s.interpolate(t[k])[0]);
            k += 1;
        }
        Control::Continue
    })
    .unwrap();
    (t, roll)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

const PAPER: (f64, f64, f64) = (0.0085, 0.1237, 0.629);

#[test]
fn decay_fit_recovers_the_one_dof_model() {
    // From 10° with an inclinometer offset of 0.3°, 120 s sampled at 5 Hz.
    let (t, roll) = one_dof_record(PAPER, 10f64.to_radians(), 0.3f64.to_radians(), 0.2, 120.0);
    let fit = fit_decay(&t, &roll).unwrap();
    println!(
        "1-DoF: alpha {:.6} beta {:.6} omega {:.6} offset {:.4} deg rms {:.2e} deg; extinction alpha {:.5} beta {:.5}; {}",
        fit.alpha_per_s,
        fit.beta_per_rad,
        fit.omega_rad_s,
        fit.offset_rad.to_degrees(),
        fit.rms_residual_deg,
        fit.extinction.alpha_per_s,
        fit.extinction.beta_per_rad,
        fit.method
    );
    assert!(
        rel(fit.alpha_per_s, PAPER.0) < 0.01,
        "alpha {}",
        fit.alpha_per_s
    );
    assert!(
        rel(fit.beta_per_rad, PAPER.1) < 0.01,
        "beta {}",
        fit.beta_per_rad
    );
    assert!(
        rel(fit.omega_rad_s, PAPER.2) < 0.01,
        "omega {}",
        fit.omega_rad_s
    );
    assert!((fit.offset_rad.to_degrees() - 0.3).abs() < 1e-3);
    assert!((fit.period_s - 2.0 * PI / fit.omega_rad_s).abs() < 1e-12);
    assert!(fit.rms_residual_deg < 1e-4);
    // The extrema alternate and shrink; the first one is the trough after the release.
    assert!(fit.peaks.len() >= 20);
    assert!(fit.peaks[0].1 < 0.0 && fit.peaks[1].1 > 0.0);
    // The start values alone are already close (the extinction curve is a good method too).
    assert!(rel(fit.extinction.alpha_per_s, PAPER.0) < 0.2);
    assert!(rel(fit.extinction.beta_per_rad, PAPER.1) < 0.2);
}

#[test]
fn decay_fit_recovers_the_four_dof_damping() {
    let s = Scenario::from_json(
        r#"{"hydrodynamics":"none","heeling":{"lever_m":0},"initial_heel_deg":10,"duration_s":120,"damping":{"alpha_per_s":0.0085,"beta_per_rad":0.1237}}"#,
    )
    .unwrap();
    let out = api::simulate(&s, None).unwrap();
    // The record is the 4-DoF model: nonlinear GZ (this hull softens slightly, c ≈ −0.45),
    // free heave and pitch. A constant-ω 1-DoF fit trades damping for the drifting period
    // (α +0.9 %, β −2.9 %); with the cubic stiffness α is within 0.2 % and β within 1 %. What
    // is left grows as the amplitude squared, like the heave and pitch the roll excites
    // (undamped with hydrodynamics none): β −0.4 % from 5°, −1.7 % from 15°, −2.4 % from 20°.
    let t = &out.series.t_s;
    let roll: Vec<f64> = out.series.roll_deg.iter().map(|r| r.to_radians()).collect();
    let fit = fit_decay(t, &roll).unwrap();
    let (ea, eb) = (rel(fit.alpha_per_s, 0.0085), rel(fit.beta_per_rad, 0.1237));
    println!(
        "4-DoF: alpha {:.6} ({:.2} %) beta {:.6} ({:.2} %) omega {:.5} (2π/T_n {:.5}) cubic {:.4} ({}) rms {:.4} deg; extinction alpha {:.5} beta {:.5}; {}",
        fit.alpha_per_s,
        100.0 * ea,
        fit.beta_per_rad,
        100.0 * eb,
        fit.omega_rad_s,
        2.0 * PI / out.natural_roll_period_s,
        fit.cubic_per_rad2,
        fit.cubic_fitted,
        fit.rms_residual_deg,
        fit.extinction.alpha_per_s,
        fit.extinction.beta_per_rad,
        fit.method
    );
    assert!(ea < 0.02, "alpha {}", fit.alpha_per_s);
    assert!(eb < 0.02, "beta {}", fit.beta_per_rad);
    assert!(rel(fit.omega_rad_s, 2.0 * PI / out.natural_roll_period_s) < 0.01);
}

#[test]
fn decay_fit_with_noise() {
    let (t, mut roll) = one_dof_record(PAPER, 10f64.to_radians(), -0.2f64.to_radians(), 0.2, 120.0);
    let mut g = Gauss(0x9e37_79b9_7f4a_7c15);
    for r in &mut roll {
        *r += 0.05f64.to_radians() * g.normal();
    }
    let fit = fit_decay(&t, &roll).unwrap();
    // Over 20 seeds the errors average +0.1 % (α) and −0.1 % (β) with standard deviations
    // 1.2 % and 3.1 %; this seed is one of the worse ones for β (about −1.8σ).
    let (ea, eb) = (
        rel(fit.alpha_per_s, PAPER.0),
        rel(fit.beta_per_rad, PAPER.1),
    );
    println!(
        "noisy: alpha {:.6} ({:.2} %, std {:.2} %) beta {:.6} ({:.2} %, std {:.2} %) omega {:.5} rms {:.4} deg cubic {}",
        fit.alpha_per_s,
        100.0 * ea,
        100.0 * fit.alpha_std_per_s / PAPER.0,
        fit.beta_per_rad,
        100.0 * eb,
        100.0 * fit.beta_std_per_rad / PAPER.1,
        fit.omega_rad_s,
        fit.rms_residual_deg,
        fit.cubic_fitted
    );
    assert!(ea < 0.1 && eb < 0.1);
    // The standard errors the fit reports match that spread.
    assert!((0.008..0.018).contains(&(fit.alpha_std_per_s / PAPER.0)));
    assert!((0.02..0.045).contains(&(fit.beta_std_per_rad / PAPER.1)));
    // The residual is the noise.
    assert!((fit.rms_residual_deg - 0.05).abs() < 0.01);
}

fn csv_of(t: &[f64], roll_rad: &[f64], sep: &str) -> String {
    t.iter()
        .zip(roll_rad)
        .map(|(t, r)| format!("{t}{sep}{}\n", r.to_degrees()))
        .collect()
}

#[test]
fn decay_csv_reads_the_usual_layouts() {
    let (t, roll) = one_dof_record(PAPER, 10f64.to_radians(), 0.0, 0.2, 60.0);
    for (header, sep) in [
        ("t_s,roll_deg\n", ","),
        ("", " ; "),
        ("time\troll\n", "\t"),
        ("", "  "),
    ] {
        let text = format!(
            "# free decay, model 1:51\n{header}{}",
            csv_of(&t, &roll, sep)
        );
        let (t2, r2) = parse_decay_csv(&text).unwrap();
        assert_eq!(t2.len(), t.len());
        assert!(t2.iter().zip(&t).all(|(a, b)| (a - b).abs() < 1e-12));
        assert!(r2.iter().zip(&roll).all(|(a, b)| (a - b).abs() < 1e-12));
    }
    // Semicolons with decimal commas, a byte-order mark, blank lines and CRLF.
    let text: String = std::iter::once("\u{feff}t;roll\r\n".to_string())
        .chain((0..25).map(|i| format!("{},{};{},5\r\n\r\n", i / 5, 2 * (i % 5), i)))
        .collect();
    let (t3, r3) = parse_decay_csv(&text).unwrap();
    assert_eq!(t3.len(), 25);
    assert!((t3[1] - 0.2).abs() < 1e-12 && (r3[3] - 3.5f64.to_radians()).abs() < 1e-12);
    // The parsed record fits like the original.
    let (t4, r4) = parse_decay_csv(&csv_of(&t, &roll, ",")).unwrap();
    let fit = fit_decay(&t4, &r4).unwrap();
    assert!(rel(fit.beta_per_rad, PAPER.1) < 0.01);
}

#[test]
fn decay_csv_refuses_bad_records_with_the_line() {
    let good: String = (0..30)
        .map(|i| format!("{}, {}\n", 0.1 * i as f64, i))
        .collect();
    let cases = [
        (
            good.replacen("0.5, 5", "0.5, five", 1),
            "line 6",
            "not a number",
        ),
        (
            good.replacen("0.5, 5", "0.5, 5, 7", 1),
            "line 6",
            "3 columns",
        ),
        (good.replacen("0.5, 5", "0.5", 1), "line 6", "1 columns"),
        (
            good.replacen("0.5, 5", "0.3, 5", 1),
            "line 6",
            "increase strictly",
        ),
        (
            good.replacen("0.5, 5", "0.5, NaN", 1),
            "line 6",
            "not finite",
        ),
        (
            good.replacen("0.5, 5", "t, roll", 1),
            "line 6",
            "not a number",
        ),
        (
            "t,roll\n0,1\n0.1,2\n".to_string(),
            "2 samples",
            "at least 20",
        ),
        (String::new(), "0 samples", "at least 20"),
    ];
    for (text, place, reason) in cases {
        let e = parse_decay_csv(&text).unwrap_err().to_string();
        assert!(e.contains(place) && e.contains(reason), "{e}");
    }
    // Too little swing to fit: a constant record (refused by its roll range, issue 18).
    let t: Vec<f64> = (0..50).map(|i| i as f64 * 0.2).collect();
    let flat = vec![0.01; 50];
    let e = fit_decay(&t, &flat).unwrap_err().to_string();
    assert!(e.contains("roll range 0 deg"), "{e}");
    let e = fit_decay(&t[..10], &flat[..10]).unwrap_err().to_string();
    assert!(e.contains("at least 20"), "{e}");
}

#[test]
fn spectrum_of_a_sinusoid() {
    let dt = 0.2;
    let t: Vec<f64> = (0..1000).map(|i| 3.0 + i as f64 * dt).collect();
    let d_omega = 2.0 * PI / (1000.0 * dt);
    // On a bin: the bin reads the amplitude exactly (Hann, coherent gain corrected).
    let x: Vec<f64> = t
        .iter()
        .map(|t| 1.5 + 2.5 * (40.0 * d_omega * t).cos())
        .collect();
    let s = amplitude_spectrum(&t, &x, Window::default()).unwrap();
    assert!((s.amplitude[40] - 2.5).abs() < 1e-9, "{}", s.amplitude[40]);
    assert!(s.amplitude[0] < 1e-9, "mean removed: {}", s.amplitude[0]);
    assert!(
        (s.peak_omega - 40.0 * d_omega).abs() < 1e-6 * d_omega,
        "{}",
        (s.peak_omega - 40.0 * d_omega) / d_omega
    );
    // Between bins, for both windows, with and without padding.
    for (window, padding) in [
        (Window::Hann, Padding::None),
        (Window::Hann, Padding::NextPowerOfTwo),
        (Window::Hann, Padding::AtLeast(8192)),
        (Window::Rectangular, Padding::None),
    ] {
        for frac in [0.1, 0.25, 0.5, 0.77] {
            let w = (37.0 + frac) * d_omega;
            let x: Vec<f64> = t.iter().map(|t| 2.5 * (w * t + 0.3).sin()).collect();
            let s = amplitude_spectrum_padded(&t, &x, window, padding).unwrap();
            let p = peaks(&s, 1)[0];
            let ew = (p.0 - w).abs() / d_omega;
            println!(
                "{window:?} {padding:?} frac {frac}: omega error {ew:.4} bin, amplitude {:.5}",
                p.1
            );
            assert!(
                ew < 0.02,
                "{window:?} {padding:?}: frequency off by {ew} bins"
            );
            assert!(
                rel(p.1, 2.5) < 0.01,
                "{window:?} {padding:?}: amplitude {}",
                p.1
            );
            assert!((s.peak_omega - p.0).abs() < 1e-12);
        }
    }
}

#[test]
fn spectrum_of_two_tones_and_bad_sampling() {
    let dt = 0.1;
    let t: Vec<f64> = (0..3000).map(|i| i as f64 * dt).collect();
    let x: Vec<f64> = t
        .iter()
        .map(|t| (0.5123 * t).cos() + 0.4 * (1.3071 * t + 1.0).cos())
        .collect();
    let s = amplitude_spectrum(&t, &x, Window::Hann).unwrap();
    let p = peaks(&s, 2);
    assert!(
        (p[0].0 - 0.5123).abs() < 0.1 * s.d_omega && rel(p[0].1, 1.0) < 0.01,
        "{p:?}"
    );
    assert!(
        (p[1].0 - 1.3071).abs() < 0.1 * s.d_omega && rel(p[1].1, 0.4) < 0.01,
        "{p:?}"
    );
    assert!((s.omega_rad_s.last().unwrap() - PI / dt).abs() < 1e-9);
    // Uneven sampling, too short, mismatched lengths.
    let mut t2 = t.clone();
    t2[100] += 0.01;
    let e = amplitude_spectrum(&t2, &x, Window::Hann)
        .unwrap_err()
        .to_string();
    assert!(e.contains("evenly"), "{e}");
    assert!(amplitude_spectrum(&t[..5], &x[..5], Window::Hann).is_err());
    assert!(amplitude_spectrum(&t, &x[..10], Window::Hann).is_err());
}

#[test]
fn spectrum_of_the_transient_roll_in_head_sea() {
    // Paper Fig. 10–11: head sea at zero speed, ω = 0.5236 rad/s (T = 12 s), the step
    // applied with the trough at G; the roll after the onset has a peak at the natural
    // roll frequency and one at the encounter frequency (GM varying in the wave).
    let s = Scenario::from_json(
        r#"{"hydrodynamics":"none","wave":{"omega_rad_s":0.5236,"steepness":0.02,"heading_deg":180},"heeling":{"phase_at_g_deg":180},"duration_s":150}"#,
    )
    .unwrap();
    let out = api::simulate(&s, None).unwrap();
    let (t, roll): (Vec<f64>, Vec<f64>) = out
        .series
        .t_s
        .iter()
        .zip(&out.series.roll_deg)
        .filter(|(t, _)| **t >= out.t_moment_s - 1e-9)
        .map(|(t, r)| (*t, *r))
        .unzip();
    let spec = amplitude_spectrum_padded(&t, &roll, Window::Hann, Padding::AtLeast(4096)).unwrap();
    let p = peaks(&spec, 2);
    let omega_n = 2.0 * PI / out.natural_roll_period_s;
    let omega_e = out.encounter_frequency_rad_s;
    println!(
        "head sea: peaks {p:?}, omega_n {omega_n:.4}, omega_e {omega_e:.4}, bin {:.4}",
        2.0 * PI / (t.last().unwrap() - t[0])
    );
    let near = |w: f64| p.iter().any(|q| rel(q.0, w) < 0.05);
    assert!(
        near(omega_n),
        "no peak near the natural roll frequency {omega_n}: {p:?}"
    );
    assert!(
        near(omega_e),
        "no peak near the encounter frequency {omega_e}: {p:?}"
    );
}

#[test]
fn first_tongue_to_first_order() {
    for eps in [0.05, 0.1] {
        let (lo, hi) = tongue_boundaries(1, eps, 0.0).unwrap().unwrap();
        println!("tongue 1, eps {eps}: {lo:.8} {hi:.8}");
        assert!((lo - (0.25 - eps / 2.0)).abs() < eps * eps, "lower {lo}");
        assert!((hi - (0.25 + eps / 2.0)).abs() < eps * eps, "upper {hi}");
        // Second order: δ = 1/4 ± ε/2 − ε²/8.
        assert!((lo - (0.25 - eps / 2.0 - eps * eps / 8.0)).abs() < eps.powi(3));
        assert!((hi - (0.25 + eps / 2.0 - eps * eps / 8.0)).abs() < eps.powi(3));
        // Just inside and just outside.
        assert!(is_unstable(lo + 1e-6, eps, 0.0).unwrap());
        assert!(!is_unstable(lo - 1e-6, eps, 0.0).unwrap());
        assert!(is_unstable(hi - 1e-6, eps, 0.0).unwrap());
        assert!(!is_unstable(hi + 1e-6, eps, 0.0).unwrap());
    }
}

#[test]
fn second_and_third_tongues_to_second_order() {
    for eps in [0.1, 0.2] {
        let (lo, hi) = tongue_boundaries(2, eps, 0.0).unwrap().unwrap();
        // δ = 1 − ε²/12 (period-2π odd solution) and 1 + 5ε²/12 (even), error O(ε⁴).
        println!("tongue 2, eps {eps}: {lo:.8} {hi:.8}");
        assert!(
            (lo - (1.0 - eps * eps / 12.0)).abs() < eps.powi(4),
            "lower {lo}"
        );
        assert!(
            (hi - (1.0 + 5.0 * eps * eps / 12.0)).abs() < eps.powi(4),
            "upper {hi}"
        );
        // Tongue 3: δ = 9/4 + ε²/16 ∓ ε³/32, error O(ε⁴).
        let (lo, hi) = tongue_boundaries(3, eps, 0.0).unwrap().unwrap();
        println!("tongue 3, eps {eps}: {lo:.8} {hi:.8}");
        let mid = 2.25 + eps * eps / 16.0;
        assert!(
            (lo - (mid - eps.powi(3) / 32.0)).abs() < eps.powi(4),
            "lower {lo}"
        );
        assert!(
            (hi - (mid + eps.powi(3) / 32.0)).abs() < eps.powi(4),
            "upper {hi}"
        );
    }
    let curves = transition_curves(&[0.0, 0.1, 0.3], 0.0).unwrap();
    assert_eq!(curves.len(), 3);
    assert_eq!(curves[1].delta_lower[0], Some(1.0));
    for c in &curves {
        for (l, u) in c.delta_lower.iter().zip(&c.delta_upper) {
            let (l, u) = (l.unwrap(), u.unwrap());
            assert!(l <= c.delta_at_zero + 0.01 && u >= c.delta_at_zero - 0.01 && l <= u);
        }
    }
}

#[test]
fn chart_points_known_stable_and_unstable() {
    // Inside tongue 1, between tongues 1 and 2, inside tongue 2, negative stiffness,
    // between tongues 2 and 3.
    for (d, e, unstable) in [
        (0.25, 0.2, true),
        (0.6, 0.3, false),
        (1.0, 0.5, true),
        (-0.1, 0.0, true),
        (0.1, 0.1, false),
        (1.6, 0.2, false),
        (2.2556, 0.3, true),
        (2.26, 0.3, false),
    ] {
        assert_eq!(is_unstable(d, e, 0.0).unwrap(), unstable, "δ {d} ε {e}");
    }
    // Without damping and ε = 0, the trace is 2 cos(2π√δ).
    for d in [0.1, 0.7, 1.9] {
        let tr = monodromy_trace(d, 0.0, 0.0).unwrap();
        assert!((tr - 2.0 * (2.0 * PI * f64::sqrt(d)).cos()).abs() < 1e-9);
    }
    let chart = stability_chart((-0.25, 1.5, 36), (0.0, 1.0, 11), 0.0).unwrap();
    assert_eq!(chart.unstable.len(), 11);
    assert_eq!(chart.unstable[0].len(), 36);
    assert!((chart.trace_limit - 2.0).abs() < 1e-15);
    // Row ε = 0.5, column δ = 0.25 (index 10): inside tongue 1.
    assert!((chart.delta[10] - 0.25).abs() < 1e-12 && chart.unstable[5][10]);
    assert!(stability_chart((1.0, 0.0, 3), (0.0, 1.0, 3), 0.0).is_err());
    assert!(stability_chart((0.0, 1.0, 0), (0.0, 1.0, 3), 0.0).is_err());
    assert!(stability_chart((0.0, 1.0, 3), (0.0, 1.0, 3), -0.1).is_err());
}

#[test]
fn damping_shrinks_the_tongues() {
    // x = e^(−μτ) y maps the damped equation onto the undamped one at δ − μ².
    let mu = 0.04;
    for (d, e) in [(0.3, 0.2), (1.1, 0.4), (0.6, 0.1)] {
        let damped = monodromy_trace(d, e, mu).unwrap();
        let undamped = monodromy_trace(d - mu * mu, e, 0.0).unwrap();
        assert!((damped - (-2.0 * PI * mu).exp() * undamped).abs() < 1e-8);
    }
    // Tongue 1 needs ε > 2μ at its tip (growth ε/2 against decay μ): none at ε = 0.05
    // with μ = 0.04, a narrower one at ε = 0.2.
    assert!(tongue_boundaries(1, 0.05, mu).unwrap().is_none());
    assert!(tongue_boundaries(1, 0.05, 0.0).unwrap().is_some());
    let (l0, u0) = tongue_boundaries(1, 0.2, 0.0).unwrap().unwrap();
    let (l1, u1) = tongue_boundaries(1, 0.2, mu).unwrap().unwrap();
    println!("tongue 1 at eps 0.2: undamped {l0:.5}..{u0:.5}, mu {mu}: {l1:.5}..{u1:.5}");
    assert!(l1 > l0 && u1 < u0);
    // The whole unstable area of a chart shrinks.
    let count = |mu: f64| {
        let c = stability_chart((0.0, 1.5, 31), (0.0, 0.6, 7), mu).unwrap();
        c.unstable.iter().flatten().filter(|u| **u).count()
    };
    let (c0, c1) = (count(0.0), count(0.05));
    assert!(c1 < c0, "{c1} vs {c0}");
}

#[test]
fn ship_operating_point() {
    // DTMB 5415: GM 1.938 m, kxx 6.932 m, ω_n = √(g GM)/kxx = 0.6296 rad/s.
    let (gm, kxx, g): (f64, f64, f64) = (1.938, 6.932, 9.81);
    let omega_n = (g * gm).sqrt() / kxx;
    // Head sea of Fig. 10, ω_e = 2π/12 s = 0.5236 rad/s, GM varying by ±0.25 m:
    // δ = (ω_n/ω_e)² = 1.446, between tongues 2 and 3.
    let we = 2.0 * PI / 12.0;
    let p = operating_point(gm, 0.25, we, kxx, g, 0.0085).unwrap();
    assert!(rel(p.delta, (omega_n / we).powi(2)) < 1e-12);
    assert!(rel(p.epsilon, g * 0.25 / (kxx * kxx * we * we)) < 1e-12);
    assert!(rel(p.damping, 0.0085 / we) < 1e-12);
    assert!(p.stable, "{}", p.verdict);
    assert!(p.verdict.starts_with("stable"));
    // At ω_e = 2 ω_n (principal parametric resonance) the same GM swing is unstable,
    // with and without the paper's linear damping (ε/2 ≈ 0.016 > μ ≈ 0.007).
    for alpha in [0.0, 0.0085] {
        let p = operating_point(gm, 0.25, 2.0 * omega_n, kxx, g, alpha).unwrap();
        assert!((p.delta - 0.25).abs() < 1e-12);
        assert!(!p.stable && p.nearest_tongue == 1, "{}", p.verdict);
        assert!(p.verdict.contains("unstable"), "{}", p.verdict);
    }
    // Heavy damping stabilises it.
    assert!(
        operating_point(gm, 0.25, 2.0 * omega_n, kxx, g, 0.05)
            .unwrap()
            .stable
    );
    assert!(operating_point(gm, 0.25, 0.0, kxx, g, 0.0).is_err());
    assert!(operating_point(gm, 0.25, 0.5, -1.0, g, 0.0).is_err());
}

#[test]
fn mathieu_says_which_pressure_its_gm_has() {
    // Issue 18 item 11: the chart's GM in the wave is gm-wave's, hydrostatic below the local
    // surface unless asked otherwise, and the output says which.
    use heelwave::analysis::gm_wave::WavePressure;
    let s = Scenario::from_json(
        r#"{"hydrodynamics": "none", "wave": {"omega_rad_s": 0.6283, "steepness": 0.025, "heading_deg": 180}}"#,
    )
    .unwrap();
    let gm_mean = |p: WavePressure| {
        let g = api::gm_wave_with(&s, &api::GmWaveRequest::default(), p, None).unwrap();
        (
            0.5 * (g.gm_max_m + g.gm_min_m),
            0.5 * (g.gm_max_m - g.gm_min_m),
        )
    };
    for p in [WavePressure::Hydrostatic, WavePressure::Stretched] {
        let m = api::mathieu_with(&s, p, None).unwrap();
        assert_eq!(m.pressure, p);
        assert_eq!(m.pressure_model, p.describe());
        let (mean, amp) = gm_mean(p);
        assert!(rel(m.gm_mean_m, mean) < 1e-12 && rel(m.gm_amplitude_m, amp) < 1e-12);
    }
    let plain = api::mathieu(&s, None).unwrap();
    assert_eq!(plain.pressure, WavePressure::Hydrostatic);
    let json = serde_json::to_value(&plain).unwrap();
    assert_eq!(json["pressure"], "hydrostatic");
    // The option is not ignored: the stretched pressure (the Smith effect) moves the GM swing
    // by a few per cent on this wave (1/40 steep, λ = 156 m on the 142 m hull).
    let stretched = api::mathieu_with(&s, WavePressure::Stretched, None).unwrap();
    let change = rel(stretched.gm_amplitude_m, plain.gm_amplitude_m);
    assert!(
        change > 0.01,
        "{} vs {}",
        stretched.gm_amplitude_m,
        plain.gm_amplitude_m
    );
}
