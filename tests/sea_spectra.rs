//! Small waves, roll free (issue 16's check): the heave and pitch of a long irregular run of
//! DTMB 5415 at zero speed in a head JONSWAP sea of Hs 1 m, upright and with no moment (so
//! roll stays zero by symmetry, to round-off), against |RAO(ω)|²·S(ω) (ω_e = ω at zero speed).
//!
//! The RAO is the frequency-domain linear model of the equations the time domain integrates:
//! the ship's hydrostatic stiffness C and inertia, strip theory's Froude–Krylov and
//! diffraction excitation at each frequency, and the radiation coefficients A and B the
//! time-domain model holds constant (strip theory at the sea's peak frequency, the
//! representative wave of `simulation`); with `radiation: memory` (the Cummins form, a
//! second test) strip theory's A(ω), B(ω) at each frequency, held to the same bounds.
//!
//! What is held, each with its own tolerance (measured in brackets, seed 31):
//! - the Welch estimate of the response spectrum against |RAO|² times the Welch estimate of
//!   the same run's elevation at G (same windows, same realisation, so the realisation's
//!   randomness cancels), over the bins holding 10 % of the elevation's peak density or
//!   more: their **sum within 4 %** (heave −1.8 %, pitch +1.2 %), what is left being the
//!   nonlinearity of the pressure integral at H/λ ≈ 0.01 (`tests/rao.rs` measures 2.4 % in
//!   regular waves) and the window's smearing; **groups of three bins within 20 %** (heave
//!   +11.6 %, pitch +14.1 %): single bins are off by more where |RAO|² changes fast over
//!   the Hann window's main lobe (±2 bins, ±0.061 rad/s on 1024 samples of 0.2 s), up to
//!   +115 % for one bin at pitch's dip near 0.86 rad/s, where the leakage of the
//!   neighbouring bins fills the dip;
//! - the record's variance against ∫|RAO|²S dω of the target spectrum over the sea's band
//!   within 12 % (heave +4.6 %, pitch +6.8 %): here the realisation counts (80 components with exact amplitudes and
//!   random phases; what fluctuates are the cross terms of components closer than the
//!   record's resolution).
//!
//! With radiation memory, against the RAO of strip theory's coefficients at each frequency:
//! sums heave −1.0 %, pitch +1.9 %; worst groups +14.7 %, +15.6 %; variances +5.5 %, +7.6 %.
//!
//! Band energies against the target spectrum are printed, not held: over 25 minutes they
//! spread by up to 26 % (the elevation's own bands hold 12 % over three hours,
//! `tests/sea.rs`), and holding them would take hours of record.
//!
//! Each bound can fail: a RAO off by a factor 1.1 (|RAO|² by 1.21) fails the sums and the
//! variances.

use heelwave::api;
use heelwave::hydrodynamics::{rao, StripModel};
use heelwave::scenario::Scenario;
use heelwave::sea::spectrum::Spectrum;
use heelwave::sea::statistics::welch;
use std::f64::consts::PI;

/// Bound on a group of three Welch bins against |RAO|² × the run's elevation spectrum.
const GROUP_BOUND: f64 = 0.2;
/// Bound on their sum.
const SUM_BOUND: f64 = 0.04;
/// Bound on the record's variance against ∫|RAO|²S dω of the target spectrum.
const VARIANCE_BOUND: f64 = 0.12;

#[test]
fn small_wave_heave_and_pitch_spectra_follow_the_linear_raos() {
    spectra_follow_the_linear_raos("constant");
}

/// With radiation memory the time domain's radiation is strip theory's A(ω), B(ω) at every
/// frequency (within the fit's errors, `tests/radiation_memory.rs`), so the RAO it is held
/// to is the one with the coefficients of each frequency, to the same bounds.
#[test]
fn with_radiation_memory_the_spectra_follow_the_raos_of_every_frequency() {
    spectra_follow_the_linear_raos("memory");
}

/// The run with `radiation` (`constant` or `memory`) against the linear RAO of the same
/// radiation model.
fn spectra_follow_the_linear_raos(radiation: &str) {
    let (hs, tp, gamma) = (1.0, 10.0, 3.3);
    let scenario = Scenario::from_json(&format!(
        r#"{{"sea_state":{{"spectrum":"jonswap","hs_m":{hs},"tp_s":{tp},"gamma":{gamma},"component_count":80,"seed":31,"heading_deg":180}},
            "speed_m_s":0,"duration_s":1560,"heeling":{{"lever_m":0}},"radiation":"{radiation}"}}"#
    ))
    .unwrap();
    let inputs = heelwave::resolve::resolve(&scenario, None).unwrap();
    let run = api::simulate(&scenario, None).unwrap();
    let s = &run.series;
    let roll_max = s.roll_deg.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    // Roll free: by symmetry only round-off of the mesh excites it (measured 1.3e-4°).
    assert!(roll_max < 0.01, "roll-free: |roll| up to {roll_max}°");

    // The record after the start-up (ramp and settling) and 60 s more.
    let dt = s.t_s[1] - s.t_s[0];
    let first = s.t_s.partition_point(|&t| t < run.settle_time_s + 60.0);
    let cut = |v: &[f64]| v[first..].to_vec();
    let eta = cut(&s.wave_elevation_at_g_m);
    let heave = cut(&s.heave_m);
    let pitch_rad: Vec<f64> = cut(&s.pitch_deg).iter().map(|p| p.to_radians()).collect();
    let seg = 1024;
    assert!(eta.len() > 13 * seg / 2, "{} samples", eta.len());
    let (w, s_eta) = welch(&eta, dt, seg).unwrap();
    let (_, s_heave) = welch(&heave, dt, seg).unwrap();
    let (_, s_pitch) = welch(&pitch_rad, dt, seg).unwrap();
    let dw = w[1] - w[0];

    // The linear model: A, B at the peak, excitation at each ω; |RAO|² on a grid over the
    // sea's band, linearly interpolated to the Welch bins (the RAO is smooth on 0.02 rad/s).
    let model = StripModel::new(&inputs.ship).unwrap();
    let spectrum = Spectrum::jonswap(hs, tp, gamma).unwrap();
    let wp = spectrum.peak_frequency();
    let peak = model.coefficients(wp, 0.0, PI).unwrap();
    let grid: Vec<f64> = (0..=40).map(|i| 0.35 + 0.02 * i as f64).collect();
    let constant = |om: f64| {
        let mut c = model.coefficients(om, 0.0, PI)?;
        (c.a33, c.a35, c.a53, c.a55) = (peak.a33, peak.a35, peak.a53, peak.a55);
        (c.b33, c.b35, c.b53, c.b55) = (peak.b33, peak.b35, peak.b53, peak.b55);
        (c.a11, c.b11) = (peak.a11, peak.b11);
        Ok(c)
    };
    let held_constant = rao(&inputs.ship, constant, &grid, 0.0, PI).unwrap();
    let by_frequency = rao(
        &inputs.ship,
        |om| model.coefficients(om, 0.0, PI),
        &grid,
        0.0,
        PI,
    )
    .unwrap();
    // The RAO of the radiation model the run integrates.
    let linear = if radiation == "memory" {
        by_frequency.clone()
    } else {
        held_constant
    };
    // |response / a|²: heave (m/m)², pitch (rad/m)² = (pitch_per_ka · k)².
    let h2 = |r: &[heelwave::hydrodynamics::Rao], om: f64, pitch: bool| {
        let v = |i: usize| {
            let x = if pitch {
                r[i].pitch_per_ka * r[i].k
            } else {
                r[i].heave_per_a
            };
            x * x
        };
        let u = ((om - grid[0]) / 0.02).clamp(0.0, (grid.len() - 1) as f64 - 1e-9);
        let i = u as usize;
        v(i) + (u - i as f64) * (v(i + 1) - v(i))
    };

    let eta_peak = s_eta.iter().cloned().fold(0.0, f64::max);
    let mut failures = Vec::new();
    for (name, s_resp, record, pitch) in [
        ("heave", &s_heave, &heave, false),
        ("pitch", &s_pitch, &pitch_rad, true),
    ] {
        // Against |RAO|² × the run's own elevation spectrum, in groups of three bins.
        let (mut sum_est, mut sum_lin, mut bins) = (0.0, 0.0, 0);
        let (mut group, mut groups, mut worst) = ((0.0, 0.0, 0), 0, 0.0f64);
        let mut per_bin = Vec::new();
        for i in 0..w.len() {
            if s_eta[i] < 0.1 * eta_peak || w[i] < grid[0] || w[i] > *grid.last().unwrap() {
                continue;
            }
            let lin = h2(&linear, w[i], pitch) * s_eta[i];
            per_bin.push(format!(
                "{:.3}:{:+.1}",
                w[i],
                100.0 * (s_resp[i] / lin - 1.0)
            ));
            sum_est += s_resp[i];
            sum_lin += lin;
            bins += 1;
            group = (group.0 + s_resp[i], group.1 + lin, group.2 + 1);
            if group.2 == 3 {
                let e = group.0 / group.1 - 1.0;
                if e.abs() > worst.abs() {
                    worst = e;
                }
                groups += 1;
                group = (0.0, 0.0, 0);
            }
        }
        let sum_err = sum_est / sum_lin - 1.0;
        eprintln!(
            "{radiation}, {name}: {bins} bins (ω: error %) {}; worst of {groups} groups of 3 bins {:+.2} %, sum {:+.2} % against |RAO|²·S_ηη(run)",
            per_bin.join(" "),
            100.0 * worst,
            100.0 * sum_err
        );
        if bins < 6 {
            failures.push(format!("{name}: {bins} bins"));
        }
        if worst.abs() > GROUP_BOUND {
            failures.push(format!("{name}: a group off by {:+.1} %", 100.0 * worst));
        }
        if sum_err.abs() > SUM_BOUND {
            failures.push(format!("{name}: the sum off by {:+.1} %", 100.0 * sum_err));
        }

        // In bands against the target spectrum.
        let total: f64 = grid
            .iter()
            .map(|&o| h2(&linear, o, pitch) * spectrum.density(o))
            .sum::<f64>()
            * 0.02;
        let edges = [0.6, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5, 1.8];
        let mut checked = 0;
        for e in edges.windows(2) {
            let (a, b) = (e[0] * wp, e[1] * wp);
            // ∫ |RAO|² S dω over the band, trapezoids of 0.002 rad/s.
            let n = ((b - a) / 0.002).ceil() as usize;
            let step = (b - a) / n as f64;
            let f = |o: f64| h2(&linear, o, pitch) * spectrum.density(o);
            let exact: f64 = (0..n)
                .map(|j| 0.5 * step * (f(a + j as f64 * step) + f(a + (j + 1) as f64 * step)))
                .sum();
            let f_freq = |o: f64| h2(&by_frequency, o, pitch) * spectrum.density(o);
            let with_ab_of_omega: f64 = (0..n)
                .map(|j| {
                    0.5 * step * (f_freq(a + j as f64 * step) + f_freq(a + (j + 1) as f64 * step))
                })
                .sum();
            let est: f64 = w
                .iter()
                .zip(s_resp.iter())
                .filter(|(o, _)| **o >= a && **o < b)
                .map(|(_, v)| v * dw)
                .sum();
            if exact > 0.05 * total {
                eprintln!(
                    "{name} band {:.2}–{:.2} ωp: Welch {est:.4e}, ∫|RAO|²S {exact:.4e} ({:+.1} %), with A(ω), B(ω) {with_ab_of_omega:.4e}",
                    e[0],
                    e[1],
                    100.0 * (est / exact - 1.0)
                );
                checked += 1;
            }
        }
        assert!(checked >= 3, "{name}: {checked} bands");
        // The record's variance against the target spectrum's, over the grid's band.
        let mean = record.iter().sum::<f64>() / record.len() as f64;
        let var = record.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / record.len() as f64;
        let e = var / total - 1.0;
        eprintln!(
            "{name}: record variance {var:.4e}, ∫|RAO|²S dω {total:.4e} ({:+.1} %)",
            100.0 * e
        );
        if e.abs() > VARIANCE_BOUND {
            failures.push(format!(
                "{name}: the record's variance off by {:+.1} %",
                100.0 * e
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
