//! The long-crested irregular sea of head or following waves: elevation and stretched
//! pressure at points of the Earth frame, summed over the components of
//! [`WaveComponents`], fast.
//!
//! # Field (Earth frame of `docs/conventions.md`: X along the course, Z down)
//! ζ(X, t) = r(t) Σ_j a_j cos(k_j X cos μ − ω_j t + ε_j), with cos μ = 1 (following sea,
//! μ = 0) or −1 (head sea, μ = π): the regular wave of `waves::RegularWave` summed. X
//! includes the ship's advance (a hull point's X is X_G + its offset), so each component
//! is met at its own encounter frequency ω_j − k_j V cos μ, as today. r(t) is the same C¹
//! smoothstep ramp as the regular wave's.
//!
//! # Stretching
//! The regular wave's rule p/(ρg) = ζ e^{−k(Z+ζ)} + Z (Wheeler-type: the linear dynamic
//! pressure evaluated at the stretched depth Z' = Z + ζ, so that it is exactly zero on the
//! instantaneous surface Z = −ζ and hydrostatic plus linear below) generalises to
//!
//!   p/(ρg) = r(t) Σ_j a_j cos ψ_j e^{−k_j (Z + ζ)} + Z,   ζ the summed elevation:
//!
//! Wheeler stretching of every component with the one total elevation. It is zero on the
//! surface (Σ_j a_j cos ψ_j = ζ there), reduces to the regular rule for one component,
//! and tends to the hydrostatic head below the troughs of the short components.
//!
//! # Fast sum
//! With ξ = −Z' + i x cos μ and c_j = r a_j e^{i(ε_j − ω_j t + k_j X_ref cos μ)} (x = X − X_ref,
//! computed once per instant by [`IrregularSea::at`]), the elevation is Re Σ c_j e^{i k_j x cos μ}
//! and the dynamic head Re Σ c_j e^{k_j ξ}. On a run of wave numbers k_j = k0 + j Δk
//! (`spectrum::Run`), Σ_j c_j e^{k_j ξ} = e^{k0 ξ} Σ_j c_j u^j with u = e^{Δk ξ}: a polynomial
//! evaluated by Horner's scheme, one complex multiply-add per component and one complex
//! exponential pair per run (per point, not per component). The octave layout's runs
//! double k0 and Δk from one to the next, so their e^{k0 ξ} and u are squares of the
//! previous run's: one exponential pair per point in all. Points go through the
//! polynomial four at a time, so the independent multiply-adds fill the pipeline (a single
//! Horner chain waits on each multiply). The naive sum ([`IrregularSea::elevation_naive`],
//! [`IrregularSea::head_naive`]: one cos and one exp per component) is kept as the
//! reference the tests hold the fast one to (1e-10 relative).
//!
//! Depends on: `sea::spectrum` (components and runs), `pressure` (the [`FreeSurface`]
//! trait), `waves` (conventions, the start-up ramp), nalgebra (vectors).

use super::spectrum::{Run, WaveComponents};
use crate::pressure::FreeSurface;
use crate::{Error, Result};
use nalgebra::Vector3;

/// Points evaluated together by the batched Horner loop.
const LANES: usize = 4;

/// A long-crested irregular sea: components, direction and start-up ramp.
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularSea {
    /// The components and their runs.
    pub components: WaveComponents,
    /// Heading μ (rad): 0 following sea, π head sea.
    pub heading: f64,
    /// cos μ: 1 or −1.
    pub cos_mu: f64,
    /// The ramp rises from 0 at `ramp_start` (s) …
    pub ramp_start: f64,
    /// … to 1 over `ramp_duration` (s); 0: no ramp.
    pub ramp_duration: f64,
}

impl IrregularSea {
    /// A sea from `components` travelling towards heading `heading` (rad): 0 (following)
    /// or π (head sea), within 1e-9 rad; no ramp.
    pub fn new(components: WaveComponents, heading: f64) -> Result<IrregularSea> {
        let c = heading.cos();
        if !(heading.is_finite() && (c.abs() - 1.0).abs() < 1e-12) {
            return Err(Error::field(
                "heading_deg",
                heading.to_degrees(),
                "long-crested irregular seas are head (180°) or following (0°) seas",
            ));
        }
        Ok(IrregularSea {
            components,
            heading,
            cos_mu: c.signum(),
            ramp_start: 0.0,
            ramp_duration: 0.0,
        })
    }

    /// Set the start-up ramp: from `start` (s) over `duration` (s).
    pub fn with_ramp(mut self, start: f64, duration: f64) -> Self {
        self.ramp_start = start;
        self.ramp_duration = duration.max(0.0);
        self
    }

    /// Ramp factor r(t) ∈ [0, 1]: the regular wave's smoothstep (`waves::ramp`).
    #[inline]
    pub fn ramp(&self, t: f64) -> f64 {
        crate::waves::ramp(t, self.ramp_start, self.ramp_duration)
    }

    /// The sea frozen at time `t` (s), phases referred to Earth X = `x_ref` (m; the ship's
    /// G, so that hull points have small offsets and the excitation at G is a plain sum).
    pub fn at(&self, t: f64, x_ref: f64) -> SeaInstant {
        let mut s = SeaInstant::default();
        self.at_into(t, x_ref, &mut s);
        s
    }

    /// [`IrregularSea::at`] into an existing instant (no allocation once sized).
    pub fn at_into(&self, t: f64, x_ref: f64, s: &mut SeaInstant) {
        let r = self.ramp(t);
        let n = self.components.components.len();
        s.re.clear();
        s.im.clear();
        s.re.reserve(n);
        s.im.reserve(n);
        let mut bound = 0.0;
        for c in &self.components.components {
            let psi = c.phase - c.omega * t + c.k * x_ref * self.cos_mu;
            let (sn, cs) = psi.sin_cos();
            let a = r * c.amplitude;
            s.re.push(a * cs);
            s.im.push(a * sn);
            bound += a;
        }
        s.runs.clear();
        s.runs.extend_from_slice(&self.components.runs);
        s.t = t;
        s.x_ref = x_ref;
        s.cos_mu = self.cos_mu;
        s.bound = bound;
    }

    /// Reference: the elevation ζ (m) at Earth X (m) and time t (s) summed component by
    /// component (one cos each).
    pub fn elevation_naive(&self, x: f64, t: f64) -> f64 {
        let r = self.ramp(t);
        self.components
            .components
            .iter()
            .map(|c| c.amplitude * (c.k * x * self.cos_mu - c.omega * t + c.phase).cos())
            .sum::<f64>()
            * r
    }

    /// Reference: the stretched pressure head p/(ρg) (m) at Earth (X, Z) (m) and time t,
    /// component by component (one cos and one exp each). Meaningful where wet (Z + ζ > 0).
    pub fn head_naive(&self, x: f64, z: f64, t: f64) -> f64 {
        let zeta = self.elevation_naive(x, t);
        let r = self.ramp(t);
        self.components
            .components
            .iter()
            .map(|c| {
                c.amplitude
                    * (c.k * x * self.cos_mu - c.omega * t + c.phase).cos()
                    * (-c.k * (z + zeta)).exp()
            })
            .sum::<f64>()
            * r
            + z
    }
}

/// The sea at one instant: the complex amplitudes c_j and the runs, ready for fast
/// evaluation at many points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SeaInstant {
    re: Vec<f64>,
    im: Vec<f64>,
    runs: Vec<Run>,
    /// Time (s).
    pub t: f64,
    /// Earth X the phases are referred to (m).
    pub x_ref: f64,
    /// cos μ (±1).
    pub cos_mu: f64,
    /// Σ_j r a_j (m): no elevation exceeds it.
    pub bound: f64,
}

impl SeaInstant {
    /// The real and imaginary parts of the c_j (m) and the runs (for `sea::strip`).
    pub(crate) fn parts(&self) -> (&[f64], &[f64], &[Run]) {
        (&self.re, &self.im, &self.runs)
    }

    /// The complex amplitude c_j (m) of component `j`: the elevation at X_ref is Re Σ c_j.
    pub fn coefficient(&self, j: usize) -> (f64, f64) {
        (self.re[j], self.im[j])
    }

    /// Re Σ_j c_j (f_j.0 + i f_j.1): a linear response summed over the components at X_ref
    /// (for example the diffraction force at G with f_j the force per metre of amplitude of
    /// component j, referred to the wave phase at G). `transfer` has one entry per component.
    pub fn linear_response(&self, transfer: &[(f64, f64)]) -> f64 {
        self.re
            .iter()
            .zip(&self.im)
            .zip(transfer)
            .map(|((cr, ci), f)| cr * f.0 - ci * f.1)
            .sum()
    }

    /// Re Σ_j c_j e^{k_j ξ} at up to [`LANES`] points: ξ = −zp + i x cos μ, x relative to X_ref.
    #[inline]
    fn sum_lanes(&self, x: &[f64; LANES], zp: &[f64; LANES]) -> [f64; LANES] {
        let s = self.cos_mu;
        let mut total = [0.0; LANES];
        // Bases of the previous run (for the doubling runs).
        let mut p_re = [0.0; LANES];
        let mut p_im = [0.0; LANES];
        let mut u_re = [0.0; LANES];
        let mut u_im = [0.0; LANES];
        for run in &self.runs {
            if run.doubles_previous {
                for l in 0..LANES {
                    (p_re[l], p_im[l]) = square(p_re[l], p_im[l]);
                    (u_re[l], u_im[l]) = square(u_re[l], u_im[l]);
                }
            } else {
                for l in 0..LANES {
                    let m = (-run.k0 * zp[l]).exp();
                    let (sn, cs) = (run.k0 * s * x[l]).sin_cos();
                    p_re[l] = m * cs;
                    p_im[l] = m * sn;
                    if run.dk != 0.0 {
                        let m = (-run.dk * zp[l]).exp();
                        let (sn, cs) = (run.dk * s * x[l]).sin_cos();
                        u_re[l] = m * cs;
                        u_im[l] = m * sn;
                    }
                }
            }
            let re = &self.re[run.start..run.start + run.len];
            let im = &self.im[run.start..run.start + run.len];
            let last = run.len - 1;
            let mut a_re = [re[last]; LANES];
            let mut a_im = [im[last]; LANES];
            for j in (0..last).rev() {
                let (cr, ci) = (re[j], im[j]);
                for l in 0..LANES {
                    let r = a_re[l] * u_re[l] - a_im[l] * u_im[l] + cr;
                    let i = a_re[l] * u_im[l] + a_im[l] * u_re[l] + ci;
                    a_re[l] = r;
                    a_im[l] = i;
                }
            }
            for l in 0..LANES {
                total[l] += a_re[l] * p_re[l] - a_im[l] * p_im[l];
            }
        }
        total
    }

    /// Elevation ζ (m, positive up) at Earth X (m).
    pub fn elevation(&self, x: f64) -> f64 {
        self.sum_lanes(&[x - self.x_ref; LANES], &[0.0; LANES])[0]
    }

    /// Stretched pressure head p/(ρg) (m) and elevation ζ (m) at Earth (X, Z) (m): see the
    /// module docs. Meaningful where wet (Z + ζ > 0).
    pub fn head(&self, x: f64, z: f64) -> (f64, f64) {
        let zeta = self.elevation(x);
        let d = self.sum_lanes(&[x - self.x_ref; LANES], &[z + zeta; LANES])[0];
        (d + z, zeta)
    }

    /// Elevations (m) at Earth X values `xs` (m) into `out` (same length).
    pub fn elevations(&self, xs: &[f64], out: &mut [f64]) {
        assert_eq!(xs.len(), out.len());
        let zero = [0.0; LANES];
        let mut xc = xs.chunks_exact(LANES);
        let mut oc = out.chunks_exact_mut(LANES);
        for (x, o) in (&mut xc).zip(&mut oc) {
            let x = [
                x[0] - self.x_ref,
                x[1] - self.x_ref,
                x[2] - self.x_ref,
                x[3] - self.x_ref,
            ];
            o.copy_from_slice(&self.sum_lanes(&x, &zero));
        }
        let (xr, or) = (xc.remainder(), oc.into_remainder());
        if !xr.is_empty() {
            let mut x = [0.0; LANES];
            for (a, b) in x.iter_mut().zip(xr) {
                *a = b - self.x_ref;
            }
            let v = self.sum_lanes(&x, &zero);
            or.copy_from_slice(&v[..xr.len()]);
        }
    }

    /// Stretched pressure heads (m) and elevations (m) at Earth points (`xs`, `zs`) (m),
    /// equal bit for bit to [`SeaInstant::head`] point by point. Points above the surface
    /// get the (meaningless, growing) formula too; callers use wet ones.
    pub fn heads(&self, xs: &[f64], zs: &[f64], heads: &mut [f64], zetas: &mut [f64]) {
        assert!(xs.len() == zs.len() && xs.len() == heads.len() && xs.len() == zetas.len());
        self.elevations(xs, zetas);
        let n = xs.len();
        let mut i = 0;
        while i < n {
            let m = (n - i).min(LANES);
            let mut x = [0.0; LANES];
            let mut zp = [0.0; LANES];
            for l in 0..m {
                x[l] = xs[i + l] - self.x_ref;
                zp[l] = zs[i + l] + zetas[i + l];
            }
            let d = self.sum_lanes(&x, &zp);
            for l in 0..m {
                heads[i + l] = d[l] + zs[i + l];
            }
            i += m;
        }
    }
}

#[inline(always)]
fn square(re: f64, im: f64) -> (f64, f64) {
    (re * re - im * im, 2.0 * re * im)
}

/// The irregular sea frozen at one instant as the free surface of the pressure integral
/// (`pressure::pressure_loads`): depth Z + ζ(X) and the stretched head.
#[derive(Clone, Copy, Debug)]
pub struct IrregularAt<'a> {
    /// The sea at the instant.
    pub sea: &'a SeaInstant,
}

impl FreeSurface for IrregularAt<'_> {
    #[inline]
    fn depth(&self, p: &Vector3<f64>) -> f64 {
        p.z + self.sea.elevation(p.x)
    }
    #[inline]
    fn head(&self, p: &Vector3<f64>) -> f64 {
        self.sea.head(p.x, p.z).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sea::spectrum::{Discretisation, Layout, Spectrum};
    use crate::waves::{stretched_pressure_head, RegularWave};
    use std::f64::consts::PI;

    fn jonswap_sea(layout: Layout, seed: u64) -> IrregularSea {
        let s = Spectrum::jonswap(4.0, 10.0, 3.3).unwrap();
        let d = Discretisation {
            layout,
            ..Discretisation::default()
        };
        IrregularSea::new(
            WaveComponents::from_spectrum(&s, &d, seed, 9.81).unwrap(),
            PI,
        )
        .unwrap()
        .with_ramp(0.0, 20.0)
    }

    #[test]
    fn horner_equals_the_naive_sum() {
        for layout in [Layout::Octaves, Layout::EvenWavenumber] {
            let sea = jonswap_sea(layout, 11);
            let scale = sea.components.hs();
            let mut worst: f64 = 0.0;
            for (i, t) in [3.0, 250.0, 1799.5].into_iter().enumerate() {
                let x_ref = 7.7 * t;
                let inst = sea.at(t, x_ref);
                let xs: Vec<f64> = (0..37)
                    .map(|j| x_ref - 80.0 + 4.4 * j as f64 + i as f64)
                    .collect();
                let mut fast = vec![0.0; xs.len()];
                inst.elevations(&xs, &mut fast);
                for (x, f) in xs.iter().zip(&fast) {
                    let n = sea.elevation_naive(*x, t);
                    worst = worst.max((f - n).abs() / scale);
                    assert_eq!(*f, inst.elevation(*x));
                    for z in [-0.5, 0.0, 1.0, 4.0, 9.0] {
                        if z + n <= 0.0 {
                            continue;
                        }
                        let (h, _) = inst.head(*x, z);
                        let hn = sea.head_naive(*x, z, t);
                        worst = worst.max((h - hn).abs() / scale);
                    }
                }
                // Batched heads equal the one-point ones.
                let zs: Vec<f64> = xs.iter().map(|x| 2.0 + 0.01 * x.sin()).collect();
                let mut h = vec![0.0; xs.len()];
                let mut e = vec![0.0; xs.len()];
                inst.heads(&xs, &zs, &mut h, &mut e);
                for j in 0..xs.len() {
                    assert_eq!(h[j], inst.head(xs[j], zs[j]).0);
                }
            }
            assert!(worst < 1e-10, "{layout:?}: relative {worst:e}");
        }
    }

    #[test]
    fn one_component_is_todays_regular_wave() {
        let (g, h, w) = (9.81, 3.9, 0.6283);
        for heading in [0.0, PI] {
            let reg = RegularWave::new(h, w, heading, g).with_ramp(5.0, 30.0);
            let c = WaveComponents::explicit(&[(0.5 * h, w, 0.0)], g).unwrap();
            let sea = IrregularSea::new(c, heading).unwrap().with_ramp(5.0, 30.0);
            for t in [0.0, 12.3, 40.0, 700.0] {
                let x_ref = 7.8 * t;
                let inst = sea.at(t, x_ref);
                for dx in [-75.0, -3.3, 0.0, 20.0, 71.0] {
                    let x = x_ref + dx;
                    let zr = reg.elevation(x, 0.0, t);
                    assert!((inst.elevation(x) - zr).abs() < 1e-12, "ζ at t {t} x {x}");
                    assert!((sea.elevation_naive(x, t) - zr).abs() < 1e-12);
                    for z in [-1.0, 0.5, 3.0, 8.0] {
                        if z + zr <= 0.0 {
                            continue;
                        }
                        let pr = stretched_pressure_head(z, zr, reg.k);
                        assert!((inst.head(x, z).0 - pr).abs() < 1e-12, "p at {x} {z} {t}");
                    }
                }
                assert_eq!(sea.ramp(t), reg.ramp(t));
            }
        }
    }

    #[test]
    fn linear_response_at_the_reference_is_the_component_sum() {
        let sea = jonswap_sea(Layout::Octaves, 5);
        let inst = sea.at(100.0, 770.0);
        let ones = vec![(1.0, 0.0); sea.components.components.len()];
        assert!((inst.linear_response(&ones) - sea.elevation_naive(770.0, 100.0)).abs() < 1e-12);
        assert!(inst.bound >= inst.elevation(770.0).abs());
    }

    #[test]
    fn heading_other_than_head_or_following_is_refused() {
        let c = WaveComponents::explicit(&[(1.0, 0.5, 0.0)], 9.81).unwrap();
        let e = IrregularSea::new(c, 1.0).unwrap_err().to_string();
        assert!(e.contains("heading_deg"), "{e}");
    }
}
