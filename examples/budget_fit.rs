//! The measurements behind the work budget's strip-theory prices (`src/budget.rs`,
//! `BENCHMARKS.md`): for the built-in hulls at their default loading, the Green function's
//! E1 terms per 2D section solve against x = K (B/2 + T), and the time of a section solve
//! and of a Froude–Krylov quadrature point (least of a few rounds).
//! `cargo run --release --example budget_fit -- [terms|times]`

use heelwave::api;
use heelwave::hydrodynamics::{froude_krylov, StripModel};
use heelwave::scenario::Scenario;
use heelwave::work_count::snapshot;
use std::time::Instant;

fn ship(json: &str) -> heelwave::ship::Ship {
    api::resolve(&Scenario::from_json(json).unwrap(), None)
        .unwrap()
        .0
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_else(|| "terms".into());
    let hulls = [
        r#"{}"#,
        r#"{"hull":"box_barge"}"#,
        r#"{"hull":"wigley"}"#,
        r#"{"mesh":"fine"}"#,
    ];
    for json in hulls {
        let ship = ship(json);
        let (pose, table) = heelwave::hydrostatics::hydrostatics(&ship).unwrap();
        let size = 0.5 * table.bwl_m + table.draft_m;
        let model = StripModel::new(&ship).unwrap();
        for sigma in [0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0] {
            let k = sigma * sigma / ship.g;
            let before = snapshot();
            let t = Instant::now();
            model.sectional(sigma).unwrap();
            let dt = t.elapsed().as_secs_f64();
            let c = snapshot().since(&before);
            let fk = if what == "times" {
                let before = snapshot();
                let t = Instant::now();
                froude_krylov(&ship.body, &pose, ship.rho, ship.g, k, -1.0);
                let dt = t.elapsed().as_secs_f64();
                let p = snapshot().since(&before).fk_points as f64;
                format!(" fk_points {p:.0} fk_s {dt:.4e} per_point {:.3e}", dt / p)
            } else {
                String::new()
            };
            println!(
                "{json} sigma {sigma} x {:.4} pairs {:.0} terms_per_pair {:.3} seconds_per_pair {:.3e} solves {} terms_per_solve {:.0} seconds_per_solve {:.3e}{fk}",
                k * size,
                model.influence_pairs(),
                c.green_terms as f64 / model.influence_pairs(),
                dt / model.influence_pairs(),
                c.section_solves,
                c.green_terms as f64 / c.section_solves as f64,
                dt / c.section_solves as f64,
            );
        }
    }
}
