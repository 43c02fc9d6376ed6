//! The irregular sea as the time-domain model meets it: the sea with its start-up ramp and
//! the linear diffraction force of every component at its own frequency (the Froude–Krylov
//! part comes from the pressure integral on the instantaneous wetted surface,
//! `sea::loads`).
//!
//! Diffraction: the force per metre of amplitude of component j, f_j (surge, heave, pitch;
//! complex, referred to the wave phase at G), is the coefficient source's at the component's
//! wave frequency ω_j, speed and heading, so at the component's own encounter frequency
//! ω_j − k_j V cos μ. The force at time t is Re Σ_j c_j f_j with c_j = r(t) a_j e^{iψ_j(G)}
//! ([`SeaInstant::linear_response`]), the regular wave's harmonic term summed. With few
//! components (at most [`EXACT_COMPONENTS`]) each gets the source's value itself, so one
//! explicit component gives exactly today's regular-wave term; with more, the source is
//! evaluated at [`GRID_FREQUENCIES`] frequencies evenly spread over the band and
//! interpolated linearly (real and imaginary parts), because a strip-theory evaluation costs
//! about 0.1 s (26 section solves) and 200 of them would dominate a run's set-up.
//! Depends on: `sea::irregular`, `error`, nalgebra (complex numbers).

use super::irregular::{IrregularSea, SeaInstant};
use crate::Result;
use nalgebra::Complex;

/// Up to this many components each get the coefficient source's own diffraction force.
pub const EXACT_COMPONENTS: usize = 40;
/// Frequencies the diffraction force is evaluated at, and interpolated between, for more
/// components.
pub const GRID_FREQUENCIES: usize = 40;

/// The sea and the diffraction transfer of each component.
#[derive(Clone, Debug, PartialEq)]
pub struct SeaExcitation {
    /// The sea, ramp included.
    pub sea: IrregularSea,
    /// Diffraction force per metre of amplitude of each component, referred to the wave
    /// phase at G: surge (N/m), heave (N/m), pitch (N·m/m); (re, im).
    pub diffraction: [Vec<(f64, f64)>; 3],
}

impl SeaExcitation {
    /// The sea `sea` (ramp included) with the diffraction forces from `at(ω)` (the source's
    /// diffraction force per metre of amplitude at wave frequency ω rad/s, the case's speed
    /// and heading: surge N/m, heave N/m, pitch N·m/m, `hydro_source::Source::diffraction`;
    /// `None`: no diffraction, `hydrodynamics: none`). Returns the excitation and how many
    /// frequencies the source was evaluated at.
    pub fn new(
        sea: IrregularSea,
        at: Option<&dyn Fn(f64) -> Result<[Complex<f64>; 3]>>,
    ) -> Result<(SeaExcitation, usize)> {
        let n = sea.components.components.len();
        let omegas: Vec<f64> = sea.components.components.iter().map(|c| c.omega).collect();
        let mut diffraction = [
            vec![(0.0, 0.0); n],
            vec![(0.0, 0.0); n],
            vec![(0.0, 0.0); n],
        ];
        let mut evaluated = 0;
        if let Some(at) = at {
            let put = |d: &mut [Vec<(f64, f64)>; 3], j: usize, f: [Complex<f64>; 3]| {
                for (k, f) in f.iter().enumerate() {
                    d[k][j] = (f.re, f.im);
                }
            };
            if n <= EXACT_COMPONENTS {
                for (j, &w) in omegas.iter().enumerate() {
                    put(&mut diffraction, j, at(w)?);
                }
                evaluated = n;
            } else {
                let lo = omegas.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = omegas.iter().copied().fold(0.0, f64::max);
                let m = GRID_FREQUENCIES;
                let grid: Vec<f64> = (0..m)
                    .map(|i| lo + (hi - lo) * i as f64 / (m - 1) as f64)
                    .collect();
                let values = grid.iter().map(|&w| at(w)).collect::<Result<Vec<_>>>()?;
                evaluated = m;
                for (j, &w) in omegas.iter().enumerate() {
                    let s = ((w - lo) / (hi - lo) * (m - 1) as f64).clamp(0.0, (m - 1) as f64);
                    let i = (s.floor() as usize).min(m - 2);
                    let t = s - i as f64;
                    let f = [0, 1, 2].map(|k| values[i][k] * (1.0 - t) + values[i + 1][k] * t);
                    put(&mut diffraction, j, f);
                }
            }
        }
        Ok((SeaExcitation { sea, diffraction }, evaluated))
    }

    /// The diffraction force (surge N, heave N, pitch N·m) of the sea frozen at `inst`
    /// (phases referred to G).
    pub fn diffraction_at(&self, inst: &SeaInstant) -> [f64; 3] {
        [0, 1, 2].map(|k| inst.linear_response(&self.diffraction[k]))
    }
}
