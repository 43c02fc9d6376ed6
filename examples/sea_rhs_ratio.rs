//! Issue 16, first speed target, measured as a ratio robust to a shared machine: the
//! pressure integral in a 200-component sea (`sea::loads::irregular_loads`) against the
//! regular-wave lean integral (`pressure::wave_loads`) on the coarse DTMB 5415 mesh, at the
//! pose and sea of `benches/sea.rs`. The two are timed in alternating batches of 20 calls
//! in one process, 300 rounds; the least time per call of each (the round least disturbed
//! by other processes) and the median of the per-round ratios are printed. The plain
//! integral with the Horner sum (`pressure_loads` with `IrregularAt`) is timed the same way
//! for scale (fewer rounds).
//!
//! With `scan`, the ratio (with the instant, the sea work of one right-hand side) is timed
//! instead for 1 to 800 components and Tp 6, 10 and 14 s (60 rounds each), and a straight
//! line ratio = a + b·N is fitted by least squares: the cost model of `budget`'s
//! irregular-sea factor.
//!
//! Run: `cargo run --release --example sea_rhs_ratio [-- scan]`.

use heelwave::hull::{builtin_hull, MeshDensity};
use heelwave::pressure::{pressure_loads, wave_loads, Pose, Workspace};
use heelwave::sea::irregular::IrregularAt;
use heelwave::sea::loads::{irregular_loads, IrregularWorkspace};
use heelwave::sea::spectrum::{Discretisation, Spectrum, WaveComponents};
use heelwave::sea::IrregularSea;
use heelwave::ship::Ship;
use heelwave::waves::RegularWave;
use std::hint::black_box;
use std::time::Instant;

fn per_call(batch: usize, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    for _ in 0..batch {
        f();
    }
    t.elapsed().as_secs_f64() / batch as f64
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let hull = builtin_hull("dtmb5415", MeshDensity::Coarse)?;
    let ship = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
    let pose = Pose {
        x_g: 12.0,
        z_g: -1.39,
        heel: 0.3,
        trim: 0.01,
    };
    let rho_g = 1025.0 * 9.81;
    let t = 3.0;
    let spectrum = Spectrum::jonswap(4.0, 10.0, 3.3)?;
    let sea = IrregularSea::new(
        WaveComponents::from_spectrum(&spectrum, &Discretisation::default(), 1, 9.81)?,
        std::f64::consts::PI,
    )?;
    let wave = RegularWave::new(0.025 * 156.1, 0.6283, 0.0, 9.81);
    let (mut ws, mut iw, mut pw) = (
        Workspace::default(),
        IrregularWorkspace::default(),
        Workspace::default(),
    );
    if std::env::args().any(|a| a == "scan") {
        return scan(&ship, &pose, rho_g, t, &wave);
    }
    let inst = sea.at(t, pose.x_g);
    let (mut reg, mut irr, mut ratios) = (f64::INFINITY, f64::INFINITY, Vec::new());
    let (mut irr_setup, mut plain) = (f64::INFINITY, f64::INFINITY);
    for round in 0..300 {
        let a = per_call(20, || {
            black_box(wave_loads(&ship.body, &pose, &wave, t, rho_g, &mut ws));
        });
        let b = per_call(20, || {
            black_box(irregular_loads(&ship.body, &pose, &inst, rho_g, &mut iw));
        });
        // The whole irregular right-hand side's sea work: the instant and the integral.
        let c = per_call(20, || {
            let inst = sea.at(black_box(t), pose.x_g);
            black_box(irregular_loads(&ship.body, &pose, &inst, rho_g, &mut iw));
        });
        if round % 30 == 0 {
            plain = plain.min(per_call(2, || {
                black_box(pressure_loads(
                    &ship.body,
                    &pose,
                    &IrregularAt { sea: &inst },
                    rho_g,
                    &mut pw,
                ));
            }));
        }
        reg = reg.min(a);
        irr = irr.min(b);
        irr_setup = irr_setup.min(c);
        ratios.push(b / a);
    }
    ratios.sort_by(f64::total_cmp);
    let (used, shape) = iw.last_evaluation();
    println!(
        "coarse DTMB 5415, 200 components (octaves), series used {used}, (panels, elevation order, head order) {shape:?}, counts (vertices, wet edges, piece midpoints) {:?}",
        iw.last_counts()
    );
    println!(
        "regular-wave lean integral: {:.1} µs (least of 300 batches of 20)",
        1e6 * reg
    );
    println!(
        "irregular batched integral: {:.1} µs, with the instant (200 sin_cos): {:.1} µs",
        1e6 * irr,
        1e6 * irr_setup
    );
    println!(
        "plain integral, Horner sum, for scale: {:.1} µs",
        1e6 * plain
    );
    println!(
        "ratio irregular / regular: {:.2} (least times), {:.2} with the instant; per-round ratios median {:.2}, quartiles {:.2}–{:.2}",
        irr / reg,
        irr_setup / reg,
        ratios[ratios.len() / 2],
        ratios[ratios.len() / 4],
        ratios[3 * ratios.len() / 4]
    );
    Ok(())
}

/// The ratio of the irregular sea's work per right-hand side (the instant and the batched
/// integral) to the regular-wave integral, against the number of components, and the
/// least-squares line through it.
fn scan(
    ship: &Ship,
    pose: &Pose,
    rho_g: f64,
    t: f64,
    wave: &RegularWave,
) -> Result<(), Box<dyn std::error::Error>> {
    let counts = [1usize, 25, 50, 100, 200, 400, 800];
    let mut points = Vec::new();
    for tp in [6.0, 10.0, 14.0] {
        let spectrum = Spectrum::jonswap(4.0, tp, 3.3)?;
        for &n in &counts {
            let d = Discretisation {
                components: n,
                ..Discretisation::default()
            };
            let sea = IrregularSea::new(
                WaveComponents::from_spectrum(&spectrum, &d, 1, 9.81)?,
                std::f64::consts::PI,
            )?;
            let (mut ws, mut iw) = (Workspace::default(), IrregularWorkspace::default());
            let (mut reg, mut irr, mut ratios) = (f64::INFINITY, f64::INFINITY, Vec::new());
            for _ in 0..60 {
                let a = per_call(10, || {
                    black_box(wave_loads(&ship.body, pose, wave, t, rho_g, &mut ws));
                });
                let b = per_call(10, || {
                    let inst = sea.at(black_box(t), pose.x_g);
                    black_box(irregular_loads(&ship.body, pose, &inst, rho_g, &mut iw));
                });
                reg = reg.min(a);
                irr = irr.min(b);
                ratios.push(b / a);
            }
            ratios.sort_by(f64::total_cmp);
            let (used, shape) = iw.last_evaluation();
            println!(
                "Tp {tp:>4} s, {n:>4} components: regular {:.1} µs, irregular {:.1} µs, ratio {:.2} (least times), median {:.2}; series used {used}, shape {shape:?}",
                1e6 * reg,
                1e6 * irr,
                irr / reg,
                ratios[ratios.len() / 2]
            );
            points.push((tp, n as f64, irr / reg));
        }
    }
    for tp in [None, Some(6.0), Some(10.0), Some(14.0)] {
        let p: Vec<(f64, f64)> = points
            .iter()
            .filter(|q| tp.is_none_or(|tp| q.0 == tp))
            .map(|q| (q.1, q.2))
            .collect();
        let m = p.len() as f64;
        let (sx, sy) = p.iter().fold((0.0, 0.0), |s, q| (s.0 + q.0, s.1 + q.1));
        let (mx, my) = (sx / m, sy / m);
        let sxx: f64 = p.iter().map(|q| (q.0 - mx).powi(2)).sum();
        let sxy: f64 = p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
        let b = sxy / sxx;
        let a = my - b * mx;
        let worst = p
            .iter()
            .map(|q| (a + b * q.0) / q.1 - 1.0)
            .fold(0.0f64, |w, e| if e.abs() > w.abs() { e } else { w });
        println!(
            "fit {}: ratio = {a:.3} + {b:.5} N (worst relative misfit {:+.1} %)",
            tp.map_or("all Tp".to_string(), |t| format!("Tp {t} s")),
            100.0 * worst
        );
    }
    Ok(())
}
