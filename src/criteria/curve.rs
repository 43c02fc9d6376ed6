//! The righting-lever curve the rules are read from: heelwave's still-water GZ (constant
//! displacement, sinkage and trim free) on a 1° grid from upright to at least 90° (further
//! when the range of stability is larger), with a natural cubic spline through it, read on
//! both sides of upright (the weather criterion rolls the ship to windward), integrated
//! exactly, searched for crossings and for its maximum.
//!
//! Hulls are taken as symmetric about the centreplane (every hull heelwave builds from
//! sections is): GZ(−φ) = −GZ(φ), so the dynamic lever is even, e(−φ) = e(φ).
//! Depends on: `hydrostatics` (stability, balance at heel, GzSpline), `ship`, `error`.

use crate::hydrostatics::{balance_at_heel, stability, GzSpline};
use crate::pressure::{Pose, Workspace};
use crate::ship::Ship;
use crate::Result;

/// Largest heel the curve always reaches (rad): 90°.
const MIN_RANGE: f64 = std::f64::consts::FRAC_PI_2;

/// Points per degree when scanning for crossings and maxima before refining.
const SCAN_PER_RAD: f64 = 4.0 * 57.295_779_513_082_32;

/// A righting-lever curve with the angles the rules need.
#[derive(Clone, Debug)]
pub struct RightingCurve {
    spline: GzSpline,
    /// Upright free-floating equilibrium the curve starts from.
    pub upright: Pose,
    /// Upright metacentric height GM (m), from the hydrostatic table.
    pub gm_m: f64,
    /// Angle of vanishing stability (rad), if within the computed range.
    pub vanishing: Option<f64>,
    /// Heel at which the deck edge first immerses (rad), if within 90°.
    pub deck_edge: Option<f64>,
    /// What the reader must know about the angles (`Stability::angle_notes`: the angle of
    /// loll, a GZ that dips below zero and rises again).
    pub notes: Vec<String>,
}

impl RightingCurve {
    /// The still-water curve of `ship` (its KG as given: raise it by FSM/Δ before for the
    /// free-surface correction), from 0 to the larger of 90° and just past the vanishing
    /// angle, on a 1° grid.
    pub fn of(ship: &Ship) -> Result<RightingCurve> {
        let st = stability(ship)?;
        let step = st.spline.heel[1] - st.spline.heel[0];
        let mut heel = st.spline.heel.clone();
        let mut gz = st.spline.gz.clone();
        let mut ws = Workspace::default();
        let mut last = *st.poses.last().expect("a stability curve has points");
        while *heel.last().unwrap() < MIN_RANGE - 1e-9 {
            let phi = step * heel.len() as f64;
            let (p, g) = balance_at_heel(ship, phi, Some((last.z_g, last.trim)), &mut ws)?;
            last = p;
            heel.push(phi);
            gz.push(g);
        }
        Ok(RightingCurve {
            spline: GzSpline::new(heel, gz),
            upright: st.upright,
            gm_m: st.gm,
            vanishing: st.vanishing,
            deck_edge: st.deck_edge,
            notes: st.angle_notes(),
        })
    }

    /// A curve from GZ values (m) on an even grid of heels from 0 (rad), with its GM (m),
    /// vanishing and deck-edge angles (rad): for curves from elsewhere and for tests.
    pub fn from_samples(
        heel: Vec<f64>,
        gz: Vec<f64>,
        gm_m: f64,
        vanishing: Option<f64>,
        deck_edge: Option<f64>,
    ) -> RightingCurve {
        RightingCurve {
            spline: GzSpline::new(heel, gz),
            upright: Pose::default(),
            gm_m,
            vanishing,
            deck_edge,
            notes: Vec::new(),
        }
    }

    /// Largest heel covered (rad).
    pub fn max_heel(&self) -> f64 {
        self.spline.max_heel()
    }

    /// Heel grid (rad) and GZ (m) at its points, for charts.
    pub fn samples(&self) -> (&[f64], &[f64]) {
        (&self.spline.heel, &self.spline.gz)
    }

    /// The spline (heels ≥ 0), for the energy balance of `heeling_causes`.
    pub fn spline(&self) -> &GzSpline {
        &self.spline
    }

    /// GZ (m) at heel `phi` (rad), either side of upright.
    pub fn gz(&self, phi: f64) -> f64 {
        phi.signum() * self.spline.gz_at(phi.abs())
    }

    /// Dynamic lever e(φ) = ∫₀^φ GZ dφ (m·rad), either side of upright (even in φ).
    pub fn dynamic_lever(&self, phi: f64) -> f64 {
        self.spline.e_at(phi.abs())
    }

    /// Area under GZ from `a` to `b` (m·rad), the exact integral of the spline.
    pub fn area(&self, a: f64, b: f64) -> f64 {
        self.dynamic_lever(b) - self.dynamic_lever(a)
    }

    /// First heel in (`lo`, `hi`] where `f` changes sign (rad): a scan at 0.25° then
    /// bisection to round-off. None if `f` keeps its sign. (`GzSpline`'s own root finder is
    /// private and always scans to the end of the curve; the rules need a bounded range and
    /// both sides of upright.)
    pub fn first_crossing(&self, lo: f64, hi: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
        if hi <= lo {
            return None;
        }
        let n = (((hi - lo) * SCAN_PER_RAD).ceil() as usize).max(1);
        let mut a = lo;
        let mut fa = f(a);
        for q in 1..=n {
            let b = lo + (hi - lo) * q as f64 / n as f64;
            let fb = f(b);
            if (fa <= 0.0 && fb > 0.0) || (fa >= 0.0 && fb < 0.0) {
                let (mut x0, mut x1) = (a, b);
                for _ in 0..200 {
                    let xm = 0.5 * (x0 + x1);
                    if xm <= x0 || xm >= x1 {
                        break;
                    }
                    if (f(xm) > 0.0) == (fa > 0.0) {
                        x0 = xm;
                    } else {
                        x1 = xm;
                    }
                }
                return Some(0.5 * (x0 + x1));
            }
            a = b;
            fa = fb;
        }
        None
    }

    /// Heel (rad) and value (m) of the largest GZ on [`lo`, `hi`]: a scan at 0.25°, then a
    /// golden-section search around the best point.
    pub fn maximum(&self, lo: f64, hi: f64) -> (f64, f64) {
        let hi = hi.min(self.max_heel());
        let n = (((hi - lo) * SCAN_PER_RAD).ceil() as usize).max(1);
        let h = (hi - lo) / n as f64;
        let (mut best, mut value) = (lo, self.gz(lo));
        for q in 1..=n {
            let x = lo + h * q as f64;
            let v = self.gz(x);
            if v > value {
                best = x;
                value = v;
            }
        }
        let (mut a, mut b) = ((best - h).max(lo), (best + h).min(hi));
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..100 {
            let c = b - r * (b - a);
            let d = a + r * (b - a);
            if self.gz(c) > self.gz(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let m = 0.5 * (a + b);
        if self.gz(m) > value {
            (m, self.gz(m))
        } else {
            (best, value)
        }
    }
}
