//! The dynamic angle against the crest position at the moment's onset (the paper's
//! Figs. 12–16): every position branches from the one shared start-up of a case, natively on
//! all cores (rayon), in WebAssembly in order (the page spreads positions over Web Workers).
//! Depends on: `simulation` (case, start-up, onset, response), `integrate` (statistics),
//! rayon (native), `error`.

use crate::integrate::Stats;
use crate::simulation::{onset_time, respond, Case, Response, Settled};
use crate::{Error, Result};

/// A progress callback `(done, total)`; natively it must be `Send` (the branches run on
/// all cores), in WebAssembly it may hold a JS function.
#[cfg(not(target_arch = "wasm32"))]
pub trait ProgressFn: FnMut(usize, usize) + Send {}
#[cfg(not(target_arch = "wasm32"))]
impl<T: FnMut(usize, usize) + Send> ProgressFn for T {}
/// A progress callback `(done, total)`.
#[cfg(target_arch = "wasm32")]
pub trait ProgressFn: FnMut(usize, usize) {}
#[cfg(target_arch = "wasm32")]
impl<T: FnMut(usize, usize)> ProgressFn for T {}

/// Check one crest position (x/Lpp from the AP): finite and in [0, 1]. `field` names it in
/// the message.
pub fn check_position(field: &str, c: f64) -> Result<()> {
    if c.is_finite() && (0.0..=1.0).contains(&c) {
        Ok(())
    } else {
        Err(Error::field(field, c, "must be in [0, 1] (x/Lpp)"))
    }
}

/// One branch: the onset time (s) at its crest position and what its response measured.
#[derive(Clone, Debug)]
pub struct Branch {
    /// Crest position (x/Lpp).
    pub crest_position: f64,
    /// Onset of the moment (s).
    pub t_on: f64,
    /// The response (no samples).
    pub response: Response,
}

/// Run the branches at `positions` (x/Lpp) from the shared start-up `settled` of `case`;
/// `full` runs each for the case's duration, otherwise each stops after its first swing.
/// `progress(done, total)` is called after each position. Returns the branches in the order
/// of `positions` and the statistics of the start-up and all branches.
pub fn branches(
    case: &Case,
    settled: &Settled,
    positions: &[f64],
    full: bool,
    progress: &mut dyn ProgressFn,
) -> Result<(Vec<Branch>, Stats)> {
    let run = |c: f64| -> Result<Branch> {
        let t_on = onset_time(case, settled, c)?;
        Ok(Branch {
            crest_position: c,
            t_on,
            response: respond(
                case,
                t_on,
                case.onset_state(settled.state_at(t_on)?)?,
                &settled.memory_at(t_on)?,
                false,
                !full,
            )?,
        })
    };
    // Natively the branches run on all cores (rayon); in WebAssembly the page spreads them
    // over Web Workers instead, and each worker runs its share in order.
    #[cfg(not(target_arch = "wasm32"))]
    let results: Vec<Result<Branch>> = {
        use rayon::prelude::*;
        let done = std::sync::atomic::AtomicUsize::new(0);
        let progress = std::sync::Mutex::new(progress);
        positions
            .par_iter()
            .map(|&c| {
                let r = run(c);
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if let Ok(mut p) = progress.lock() {
                    (*p)(n, positions.len());
                }
                r
            })
            .collect()
    };
    #[cfg(target_arch = "wasm32")]
    let results: Vec<Result<Branch>> = positions
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let r = run(c);
            progress(i + 1, positions.len());
            r
        })
        .collect();
    let mut stats = settled.stats;
    let mut out = Vec::with_capacity(results.len());
    for r in results {
        let b = r?;
        stats += b.response.stats;
        out.push(b);
    }
    Ok((out, stats))
}
