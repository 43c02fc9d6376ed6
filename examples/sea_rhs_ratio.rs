//! Issue 16, first speed target, measured as a ratio robust to a shared machine: the
//! pressure integral in a 200-component sea (`sea::loads::irregular_loads`) against the
//! regular-wave lean integral (`pressure::wave_loads`) on the coarse DTMB 5415 mesh, at the
//! pose and sea of `benches/sea.rs`. The two are timed in alternating batches of 20 calls
//! in one process, 300 rounds; the least time per call of each (the round least disturbed
//! by other processes) and the median of the per-round ratios are printed. The plain
//! integral with the Horner sum (`pressure_loads` with `IrregularAt`) is timed the same way
//! for scale (fewer rounds).
//!
//! Run: `cargo run --release --example sea_rhs_ratio`.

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
