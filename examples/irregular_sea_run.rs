//! Issue 16, second speed target: 30 minutes of irregular sea with radiation memory on the
//! coarse mesh, one thread, natively under 10 s. Times the integration of a 4-DoF run of
//! DTMB 5415 (the paper's loading) in a JONSWAP head sea (Hs 4 m, Tp 10 s, γ 3.3, 200
//! components in the octave layout, seed 1) at 7.8 m/s, after a 60 s ramp, and prints the
//! wall time, the right-hand-side count and the roll statistics.
//!
//! Until the sea-state lane wires `IrregularSea` into `dynamics::Model`, the equations here
//! are the model's with the pieces `sea` provides: the pressure integral
//! `sea::loads::irregular_loads` on the instantaneous wetted surface; heave and pitch
//! radiation as the Cummins form (A∞ and the fitted state-space memory of
//! `sea::radiation_memory`, fitted to zero-speed strip theory); linear diffraction of each
//! component at its own encounter frequency (strip theory on 24 frequencies over the band,
//! interpolated linearly per component); surge with strip theory's constant A11 and B11 at
//! the peak and the model's speed controller; roll with the default linear and quadratic
//! damping (α 0.01 /s, β 0.1 /rad). The forward-speed restoring terms of the model are left
//! out (they change the work per second little). Default tolerances (rtol 1e-4, atol 1e-6).
//!
//! Run: `cargo run --release --example irregular_sea_run [-- DURATION_S [horner]]`; the
//! optional `horner` evaluates the sea by the Horner sum instead of the series (for the
//! comparison in BENCHMARKS.md).

use heelwave::dynamics::{SURGE_CONTROL_PERIOD_S, SURGE_CONTROL_TIME_S};
use heelwave::hull::{builtin_hull, MeshDensity};
use heelwave::hydrodynamics::StripModel;
use heelwave::hydrostatics::equilibrium;
use heelwave::integrate::{integrate, Control, Options};
use heelwave::pressure::Pose;
use heelwave::sea::irregular::IrregularAt;
use heelwave::sea::loads::{irregular_loads, IrregularWorkspace};
use heelwave::sea::radiation_memory::{FitOptions, FrequencyData, MemoryFit};
use heelwave::sea::spectrum::{Discretisation, Spectrum, WaveComponents};
use heelwave::sea::{IrregularSea, SeaInstant};
use heelwave::ship::Ship;
use nalgebra::{DMatrix, Matrix2, Vector2};
use std::f64::consts::PI;
use std::time::Instant;

/// Rigid-body states (X, Z, φ, θ and their rates) plus up to 8 memory sections of 2 states.
const NS: usize = 8 + 16;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let duration: f64 = args
        .get(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1800.0);
    let horner = args.iter().any(|a| a == "horner");
    let t_setup = Instant::now();
    let hull = builtin_hull("dtmb5415", MeshDensity::Coarse)?;
    let ship = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
    let (speed, heading, ramp) = (7.8, PI, 60.0);
    let eq = equilibrium(&ship, 0.0)?;
    let strip = StripModel::new(&ship)?;
    // Zero-speed tables for the memory fit, 0.25 … 3 rad/s.
    let omega: Vec<f64> = (0..=44).map(|i| 0.25 + 0.0625 * i as f64).collect();
    let zero: Vec<_> = omega
        .iter()
        .map(|&w| strip.coefficients(w, 0.0, heading))
        .collect::<Result<_, _>>()?;
    let hp = FrequencyData {
        omega: omega.clone(),
        added_mass: zero
            .iter()
            .map(|c| DMatrix::from_row_slice(2, 2, &[c.a33, c.a35, c.a53, c.a55]))
            .collect(),
        damping: zero
            .iter()
            .map(|c| DMatrix::from_row_slice(2, 2, &[c.b33, c.b35, c.b53, c.b55]))
            .collect(),
    };
    let fit = MemoryFit::fit(&hp, &FitOptions::default())?;
    let memory = fit.model;
    let spectrum = Spectrum::jonswap(4.0, 10.0, 3.3)?;
    let components = WaveComponents::from_spectrum(&spectrum, &Discretisation::default(), 1, 9.81)?;
    // Diffraction at the components' frequencies (with speed: at their encounter
    // frequencies), interpolated from 24 strip-theory frequencies over the band.
    let (w_lo, w_hi) = components.band;
    let grid: Vec<f64> = (0..24)
        .map(|i| w_lo + (w_hi - w_lo) * i as f64 / 23.0)
        .collect();
    let at_grid: Vec<_> = grid
        .iter()
        .map(|&w| strip.coefficients(w, speed, heading))
        .collect::<Result<_, _>>()?;
    let peak = strip.coefficients(spectrum.peak_frequency(), speed, heading)?;
    let interp = |w: f64, f: &dyn Fn(&heelwave::hydrodynamics::Coefficients) -> (f64, f64)| {
        let u = ((w - w_lo) / (w_hi - w_lo) * 23.0).clamp(0.0, 23.0);
        let i = (u as usize).min(22);
        let s = u - i as f64;
        let (a, b) = (f(&at_grid[i]), f(&at_grid[i + 1]));
        (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1))
    };
    let transfer =
        |f: &dyn Fn(&heelwave::hydrodynamics::Coefficients) -> (f64, f64)| -> Vec<(f64, f64)> {
            components
                .components
                .iter()
                .map(|c| interp(c.omega, f))
                .collect()
        };
    let diff = [
        transfer(&|c| (c.f1_diff.re, c.f1_diff.im)),
        transfer(&|c| (c.f3_diff.re, c.f3_diff.im)),
        transfer(&|c| (c.f5_diff.re, c.f5_diff.im)),
    ];
    let sea = IrregularSea::new(components, heading)?.with_ramp(0.0, ramp);
    let setup_s = t_setup.elapsed().as_secs_f64();

    let m = ship.mass;
    let iy = m * ship.kyy * ship.kyy;
    let ixx = m * ship.kxx * ship.kxx;
    let a = &memory.a_inf;
    let hp_inverse = Matrix2::new(m + a[(0, 0)], a[(0, 1)], a[(1, 0)], iy + a[(1, 1)])
        .try_inverse()
        .ok_or("singular heave–pitch mass matrix")?;
    let surge_mass = m + peak.a11;
    let (alpha, beta) = (0.01, 0.1);
    let rho_g = ship.rho * ship.g;
    let ms = memory.states();
    let mut ws = IrregularWorkspace::default();
    let mut inst = SeaInstant::default();
    let mut pressure_s = 0.0;
    let mut pws = heelwave::pressure::Workspace::default();
    let mut rhs = |t: f64, y: &[f64; NS], dy: &mut [f64; NS]| {
        let pose = Pose {
            x_g: y[0],
            z_g: y[1],
            heel: y[2],
            trim: y[3],
        };
        sea.at_into(t, y[0], &mut inst);
        let t0 = Instant::now();
        let l = if horner {
            heelwave::pressure::pressure_loads(
                &ship.body,
                &pose,
                &IrregularAt { sea: &inst },
                rho_g,
                &mut pws,
            )
        } else {
            irregular_loads(&ship.body, &pose, &inst, rho_g, &mut ws)
        };
        pressure_s += t0.elapsed().as_secs_f64();
        let f = [
            inst.linear_response(&diff[0]),
            inst.linear_response(&diff[1]),
            inst.linear_response(&diff[2]),
        ];
        let mut mu = [0.0; 2];
        let (xr, dxr) = (&y[8..8 + ms], &mut dy[8..8 + ms]);
        memory.derivative(xr, &[y[5], y[7]], dxr, &mut mu);
        let du = y[4] - speed;
        let wx = 2.0 * PI / SURGE_CONTROL_PERIOD_S;
        let control = -surge_mass * (du / SURGE_CONTROL_TIME_S + wx * wx * (y[0] - speed * t));
        dy[0] = y[4];
        dy[1] = y[5];
        dy[2] = y[6];
        dy[3] = y[7];
        dy[4] = (l.force.x + f[0] - peak.b11 * du + control) / surge_mass;
        let acc = hp_inverse
            * Vector2::new(
                m * ship.g + l.force.z + f[1] + mu[0],
                l.moment.y + f[2] + mu[1],
            );
        dy[5] = acc[0];
        dy[7] = acc[1];
        let p = y[6];
        dy[6] = (pose.roll_moment(&l.moment) - ixx * (2.0 * alpha * p + beta * p.abs() * p)) / ixx;
    };
    let mut y0 = [0.0; NS];
    y0[1] = eq.z_g;
    y0[3] = eq.trim;
    y0[4] = speed;
    // A small initial heel so that roll is excited at once as well as parametrically.
    y0[2] = 0.01;
    let options = Options {
        rtol: 1e-4,
        atol: 1e-6,
        ..Options::default()
    };
    let (mut roll_max, mut roll_sq, mut n_out) = (0.0f64, 0.0, 0usize);
    let t_run = Instant::now();
    let out = integrate(&mut rhs, 0.0, y0, ramp + duration, &[], &options, |step| {
        if step.t1 > ramp {
            let y = step.y1;
            roll_max = roll_max.max(y[2].abs());
            roll_sq += y[2] * y[2];
            n_out += 1;
        }
        Control::Continue
    })?;
    let run_s = t_run.elapsed().as_secs_f64();
    let n = out.stats.rhs_evaluations;
    println!(
        "sea: {} ({} components, {} runs), heave–pitch memory {} sections (K error {:.3}), 1 thread",
        if horner { "Horner (plain integral)" } else { "series (batched integral)" },
        sea.components.components.len(),
        sea.components.runs.len(),
        memory.sections.len(),
        fit.relative_error
    );
    println!("set-up (statics, strip theory, memory fit, diffraction): {setup_s:.2} s");
    println!(
        "integration of {ramp:.0} s ramp + {duration:.0} s: {run_s:.2} s wall, {n} right-hand sides ({} accepted, {} rejected steps), {:.1} µs per right-hand side, of which pressure integral {:.1} µs",
        out.stats.accepted_steps,
        out.stats.rejected_steps,
        1e6 * run_s / n as f64,
        1e6 * pressure_s / n as f64
    );
    println!(
        "per 30 minutes of sea: {:.2} s; roll after the ramp: max {:.2}°, rms {:.2}° (at the steps)",
        run_s * 1800.0 / (ramp + duration),
        roll_max.to_degrees(),
        (roll_sq / n_out.max(1) as f64).sqrt().to_degrees()
    );
    Ok(())
}
