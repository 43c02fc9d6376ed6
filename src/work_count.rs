//! Counters of the core's own units of work, process-wide: what the work budget (`budget`)
//! prices, counted where the work is done, so that a test can hold each estimate to the
//! work a command really did, independently of the machine's speed and load:
//! - panel visits of the pressure integrals over a mesh (`pressure::for_each_wetted` and the
//!   regular-wave integral `pressure::wave_loads`): the mesh's triangles looked at;
//! - quadrature points of the Froude–Krylov integrals (`hydrodynamics::froude_krylov`: seven
//!   a piece, the pieces subdivided until the wave is resolved);
//! - terms of the exponential integral E1 of the wave Green function
//!   (`hydrodynamics::special`: series terms, continued-fraction steps, asymptotic terms);
//! - 2D section solves of strip theory.
//!
//! Relaxed atomic adds, once per integral or per section solve (never per term), so the
//! counting costs nothing measurable; the counts are totals over every thread of the
//! process (a test that reads them runs its cases one at a time).
//! Depends on: std only.

use std::sync::atomic::{AtomicU64, Ordering};

static PANEL_VISITS: AtomicU64 = AtomicU64::new(0);
static FK_POINTS: AtomicU64 = AtomicU64::new(0);
static GREEN_TERMS: AtomicU64 = AtomicU64::new(0);
static SECTION_SOLVES: AtomicU64 = AtomicU64::new(0);

/// The work counted so far in this process.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Mesh triangles looked at by the pressure integrals.
    pub panel_visits: u64,
    /// Quadrature points of the Froude–Krylov integrals.
    pub fk_points: u64,
    /// Terms of E1 evaluated by the wave Green function of the 2D sections.
    pub green_terms: u64,
    /// 2D section solves of strip theory.
    pub section_solves: u64,
}

impl Counts {
    /// The work done since `earlier` (a snapshot taken before).
    pub fn since(&self, earlier: &Counts) -> Counts {
        Counts {
            panel_visits: self.panel_visits - earlier.panel_visits,
            fk_points: self.fk_points - earlier.fk_points,
            green_terms: self.green_terms - earlier.green_terms,
            section_solves: self.section_solves - earlier.section_solves,
        }
    }
}

/// The counts now.
pub fn snapshot() -> Counts {
    Counts {
        panel_visits: PANEL_VISITS.load(Ordering::Relaxed),
        fk_points: FK_POINTS.load(Ordering::Relaxed),
        green_terms: GREEN_TERMS.load(Ordering::Relaxed),
        section_solves: SECTION_SOLVES.load(Ordering::Relaxed),
    }
}

/// Count `n` panel visits of a pressure integral.
pub(crate) fn add_panel_visits(n: usize) {
    PANEL_VISITS.fetch_add(n as u64, Ordering::Relaxed);
}

/// Count `n` Froude–Krylov quadrature points.
pub(crate) fn add_fk_points(n: u64) {
    FK_POINTS.fetch_add(n, Ordering::Relaxed);
}

/// Count one 2D section solve and the `terms` of E1 it evaluated.
pub(crate) fn add_section_solve(terms: u64) {
    SECTION_SOLVES.fetch_add(1, Ordering::Relaxed);
    GREEN_TERMS.fetch_add(terms, Ordering::Relaxed);
}
