//! Issue 16, second speed target through the scenario: 30 minutes of irregular sea with
//! radiation memory (`radiation: memory`), coarse mesh, the default ship (DTMB 5415 at its
//! file's loading), one thread, natively under 10 s; and the same run with constant
//! coefficients for the ratio. JONSWAP Hs 4 m, Tp 10 s (γ 3.3), 200 components, seed 1,
//! head sea, 7.8 m/s, no heeling moment; default tolerances. The whole record from t = 0
//! (the 3 encounter periods of ramp included) to 1800 s is integrated by
//! `simulation::settle_until`, the start-up every sea command runs.
//!
//! Run: `cargo run --release --example memory_sea_run [-- DURATION_S]`. Prints, for each
//! radiation model, the set-up time (statics, coefficients, the diffraction of the
//! components, the memory fit), the integration's wall and thread CPU time, and the
//! integrator's counts.

use heelwave::radiation::Radiation;
use heelwave::resolve::resolve;
use heelwave::scenario::Scenario;
use heelwave::simulation::{settle_until, Case};
use std::time::Instant;

fn cpu_seconds() -> f64 {
    // The process's CPU time (user + system) from /proc (Linux); NaN elsewhere.
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            let f: Vec<&str> = s.rsplit(')').next()?.split_whitespace().collect();
            let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
            Some(ticks / 100.0)
        })
        .unwrap_or(f64::NAN)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let duration: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1800.0);
    let scenario = Scenario::from_json(
        r#"{"sea_state":{"spectrum":"jonswap","hs_m":4,"tp_s":10,"component_count":200,"seed":1,"heading_deg":180},"speed_m_s":7.8,"heeling":{"lever_m":0}}"#,
    )?;
    for radiation in [Radiation::Memory, Radiation::Constant] {
        let t = Instant::now();
        let mut inputs = resolve(&scenario, None)?;
        inputs.radiation = radiation;
        let case = Case::new(&inputs)?;
        let setup = t.elapsed().as_secs_f64();
        let (t, c) = (Instant::now(), cpu_seconds());
        let settled = settle_until(&case, duration)?;
        let (wall, cpu) = (t.elapsed().as_secs_f64(), cpu_seconds() - c);
        let s = settled.stats;
        println!(
            "{radiation:?}: {duration} s of sea; set-up {setup:.2} s; integration {wall:.2} s wall, {cpu:.2} s CPU; {} right-hand sides, {} accepted and {} rejected steps; {} memory states{}",
            s.rhs_evaluations,
            s.accepted_steps,
            s.rejected_steps,
            settled.memory_states,
            case.memory
                .as_ref()
                .map_or(String::new(), |m| format!(" ({})", m.summary()))
        );
    }
    Ok(())
}
