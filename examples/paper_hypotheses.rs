//! What could close the gap between heelwave and the paper's following-sea peaks (Figs. 15
//! and 16 of Acanfora & Cirillo 2017: "almost 34°" and "up to 40°"), tested one hypothesis
//! at a time: the same sweeps (following sea, 7.8 m/s, crest positions 0…1 by 0.05, first
//! swing) with one thing changed in the model or the run. The physics of each variant is in
//! docs/model.md, "Why the following-sea peaks stay under the paper's".
//!
//! - (a) the wave at full height from t = 0 (no ramp-in) and the moment within the first
//!   encounter period, as a simulation started in the wave has it; (a2), (a3) the same with
//!   the moment in the second or third encounter period, (a≤6) the largest of the first six;
//! - (b) the radiation damping on the body-axes velocities of the paper's Eq. 5, with its
//!   forces along the body axes; (b+) the added mass on the body-axes accelerations too
//!   (`dynamics::RadiationFrame`);
//! - (c) the onset from the nominal crest passage (Eq. 4 solved for t with G at V t and no
//!   pitch) instead of the ship's actual pose; (a)+(c) both; and all of (a), (b+) and (c).
//!
//! Prints Markdown tables (the one in docs/model.md) for `strip` and `none`.
//! Run: `cargo run --release --example paper_hypotheses`.

// The frequencies are the paper's Table 2 values as printed (0.7854 is not π/4 by intent).
#![allow(clippy::approx_constant)]

use heelwave::api;
use heelwave::dynamics::{RadiationFrame, THETA, Z};
use heelwave::scenario::Scenario;
use heelwave::simulation::{onset_time, respond, settle, Case, Settled};
use heelwave::Result;
// Native only for speed (rayon); scripts/test-wasm.sh also compiles the examples for wasm32,
// where the positions run one after another.
#[cfg(not(target_arch = "wasm32"))]
use rayon::prelude::*;
use std::f64::consts::PI;

/// A sweep case of Figs. 15–16: wave frequency (rad/s) and steepness H/λ.
const CASES: [(&str, f64, f64); 4] = [
    ("Fig. 15, ω 0.6981, H = λ/50", 0.6981, 0.02),
    ("Fig. 15, ω 0.7854, H = λ/50", 0.7854, 0.02),
    ("Fig. 15, ω 0.8976, H = λ/50", 0.8976, 0.02),
    ("Fig. 16, ω 0.6283, H = λ/40", 0.6283, 0.025),
];

/// When the moment starts.
#[derive(Clone, Copy, PartialEq)]
enum Timing {
    /// heelwave's: crest at the position on the ship's actual pose.
    Actual,
    /// Crest at the position with G at X = V t and no pitch (the paper's Eq. 4 solved for t).
    Nominal,
}

/// How the run starts.
#[derive(Clone, Copy, PartialEq)]
enum Start {
    /// heelwave's: wave ramped in over 3 encounter periods, 3 more to settle.
    Settled,
    /// Full wave from t = 0, onset in encounter period n + 1.
    NoRamp(u32),
    /// Full wave from t = 0, the largest peak of onsets in encounter periods 1 … n.
    NoRampLargestOver(u32),
}

/// One variant of the model or the run.
struct Variant {
    name: &'static str,
    start: Start,
    frame: RadiationFrame,
    timing: Timing,
}

const fn variant(
    name: &'static str,
    start: Start,
    frame: RadiationFrame,
    timing: Timing,
) -> Variant {
    Variant {
        name,
        start,
        frame,
        timing,
    }
}

const VARIANTS: [Variant; 10] = [
    variant(
        "heelwave (ramp 3 Te, settle 3 Te, advancing-frame radiation)",
        Start::Settled,
        RadiationFrame::Advancing,
        Timing::Actual,
    ),
    variant(
        "(a) no ramp, moment in the 1st encounter period",
        Start::NoRamp(0),
        RadiationFrame::Advancing,
        Timing::Actual,
    ),
    variant(
        "(a2) no ramp, moment in the 2nd encounter period",
        Start::NoRamp(1),
        RadiationFrame::Advancing,
        Timing::Actual,
    ),
    variant(
        "(a3) no ramp, moment in the 3rd encounter period",
        Start::NoRamp(2),
        RadiationFrame::Advancing,
        Timing::Actual,
    ),
    variant(
        "(a≤6) no ramp, largest over the moment in encounter periods 1–6",
        Start::NoRampLargestOver(6),
        RadiationFrame::Advancing,
        Timing::Actual,
    ),
    variant(
        "(b) damping on body-axes velocities (Eq. 5)",
        Start::Settled,
        RadiationFrame::BodyVelocities,
        Timing::Actual,
    ),
    variant(
        "(b+) damping and added mass on body axes (Eq. 5)",
        Start::Settled,
        RadiationFrame::BodyVelocitiesAndAccelerations,
        Timing::Actual,
    ),
    variant(
        "(c) onset from the nominal crest passage",
        Start::Settled,
        RadiationFrame::Advancing,
        Timing::Nominal,
    ),
    variant(
        "(a) + (c)",
        Start::NoRamp(0),
        RadiationFrame::Advancing,
        Timing::Nominal,
    ),
    variant(
        "(a) + (b+) + (c)",
        Start::NoRamp(0),
        RadiationFrame::BodyVelocitiesAndAccelerations,
        Timing::Nominal,
    ),
];

/// The crest positions of the validation sweeps.
fn positions() -> Vec<f64> {
    (0..=20).map(|i| i as f64 * 0.05).collect()
}

/// Onset (s) at crest position c from the nominal crest passage: the first time at or after
/// `t_settle` at which the wave phase at hull x, with G at X = V t and no pitch, is a multiple
/// of 2π (the phase is linear in t there, falling for these following-sea cases).
fn nominal_onset(case: &Case, c: f64) -> f64 {
    let w = case.wave.expect("a wave case");
    let dx = case.crest_x(c) - case.ship.lcg;
    let psi = |t: f64| w.phase(case.speed * t + dx, 0.0, t);
    let (t0, rate) = (case.t_settle, psi(case.t_settle + 1.0) - psi(case.t_settle));
    assert!(rate < 0.0, "the phase falls in these cases");
    let target = 2.0 * PI * (psi(t0) / (2.0 * PI)).floor();
    t0 + (target - psi(t0)) / rate
}

/// The largest first-swing dynamic angle (deg) over the crest positions and where (x/Lpp),
/// and the number of capsizes.
fn peak(case: &Case, settled: &Settled, timing: Timing) -> Result<(f64, f64, usize)> {
    let all = positions();
    #[cfg(not(target_arch = "wasm32"))]
    let each = all.par_iter();
    #[cfg(target_arch = "wasm32")]
    let each = all.iter();
    let runs: Vec<Result<(f64, Option<f64>, bool)>> = each
        .map(|&c| {
            let t_on = match timing {
                Timing::Actual => onset_time(case, settled, c)?,
                Timing::Nominal => nominal_onset(case, c),
            };
            let r = respond(case, t_on, settled.state_at(t_on)?, &[], false, true)?;
            Ok((
                c,
                r.dynamic_angle.map(|d| d.0.to_degrees()),
                r.capsize.is_some(),
            ))
        })
        .collect();
    let mut best = (f64::NEG_INFINITY, f64::NAN, 0);
    for r in runs {
        let (c, d, capsized) = r?;
        best.2 += usize::from(capsized);
        if let Some(d) = d {
            if d > best.0 {
                best = (d, c, best.2);
            }
        }
    }
    Ok(best)
}

/// The case of one sweep with radiation in `frame`; `no_ramp_period` Some(n): the wave at
/// full height from t = 0 and the onset in encounter period n + 1.
fn case(
    hydro: &str,
    (omega, steepness): (f64, f64),
    frame: RadiationFrame,
    no_ramp_period: Option<u32>,
) -> Result<Case> {
    let s = Scenario::from_json(&format!(
        r#"{{"hydrodynamics":"{hydro}","speed_m_s":7.8,"wave":{{"omega_rad_s":{omega},"steepness":{steepness},"heading_deg":0}}}}"#
    ))?;
    let mut case = api::case(&s, None)?;
    case.radiation_frame = frame;
    if let Some(n) = no_ramp_period {
        case.wave = case.wave.map(|w| w.with_ramp(0.0, 0.0));
        case.t_settle = f64::from(n) * 2.0 * PI / case.omega_e;
    }
    Ok(case)
}

/// The peak of one variant at one case: (deg, x/Lpp, capsizes).
fn variant_peak(hydro: &str, wave: (f64, f64), v: &Variant) -> Result<(f64, f64, usize)> {
    let periods: Vec<Option<u32>> = match v.start {
        Start::Settled => vec![None],
        Start::NoRamp(n) => vec![Some(n)],
        Start::NoRampLargestOver(n) => (0..n).map(Some).collect(),
    };
    let mut best = (f64::NEG_INFINITY, f64::NAN, 0);
    for p in periods {
        let c = case(hydro, wave, v.frame, p)?;
        let (d, at, capsizes) = peak(&c, &settle(&c)?, v.timing)?;
        best.2 += capsizes;
        if d > best.0 {
            best = (d, at, best.2);
        }
    }
    Ok(best)
}

fn main() -> Result<()> {
    println!(
        "Peak first-swing dynamic angle (°) over crest positions 0…1 (x/Lpp of the peak), \
         following sea, 7.8 m/s; `cargo run --release --example paper_hypotheses`.\n"
    );
    for hydro in ["strip", "none"] {
        println!("hydrodynamics `{hydro}`:\n");
        print!("| variant |");
        for (name, _, _) in CASES {
            print!(" {name} |");
        }
        println!();
        println!("|---|{}", "---|".repeat(CASES.len()));
        println!("| paper | ≈ 34 (highest wave) | > 30 | > 30 | up to 40 |");
        for v in &VARIANTS {
            if hydro == "none" && v.frame != RadiationFrame::Advancing {
                // No radiation coefficients: the frame they act in changes nothing.
                continue;
            }
            print!("| {} |", v.name);
            for (_, omega, steepness) in CASES {
                let (d, at, capsizes) = variant_peak(hydro, (omega, steepness), v)?;
                let capsized = if capsizes > 0 {
                    format!(", {capsizes} capsize(s)")
                } else {
                    String::new()
                };
                print!(" {d:.2} ({at:.2}{capsized}) |");
            }
            println!();
        }
        println!();
    }
    // The start-up transient the moment meets in (a): the no-ramp run against heelwave's
    // settled one at the same wave phase at the ship (six encounter periods later, when the
    // ramp and settling are over), over the first encounter period.
    println!(
        "Start-up transient in (a): the no-ramp run minus the settled run six encounter \
         periods later, largest over the first encounter period and at its end:\n"
    );
    println!("| hydrodynamics | case | heave m | pitch ° | heave at T_e m | pitch at T_e ° |");
    println!("|---|---|---|---|---|---|");
    for hydro in ["strip", "none"] {
        for (name, omega, steepness) in [CASES[0], CASES[3]] {
            let free = case(
                hydro,
                (omega, steepness),
                RadiationFrame::Advancing,
                Some(0),
            )?;
            let settled = case(hydro, (omega, steepness), RadiationFrame::Advancing, None)?;
            let (a, b) = (settle(&free)?, settle(&settled)?);
            let te = 2.0 * PI / free.omega_e;
            let (mut dz, mut dth) = (0.0_f64, 0.0_f64);
            for i in 0..=200 {
                let t = te * f64::from(i) / 200.0;
                let (ya, yb) = (a.state_at(t)?, b.state_at(t + 6.0 * te)?);
                dz = dz.max((ya[Z] - yb[Z]).abs());
                dth = dth.max((ya[THETA] - yb[THETA]).abs());
            }
            let (ya, yb) = (a.state_at(te)?, b.state_at(7.0 * te)?);
            println!(
                "| `{hydro}` | {name} | {dz:.3} | {:.3} | {:.3} | {:.3} |",
                dth.to_degrees(),
                (ya[Z] - yb[Z]).abs(),
                (ya[THETA] - yb[THETA]).abs().to_degrees()
            );
        }
    }
    Ok(())
}
