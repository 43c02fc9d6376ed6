//! The irregular sea at one instant along the strip of Earth X a hull occupies, as piecewise
//! Chebyshev series: the fast evaluation the pressure integral (`sea::loads`) uses for its
//! thousands of points, where the Horner sum of `sea::irregular` costs one complex
//! multiply-add per component and point.
//!
//! # Why it is cheaper
//! Over a short panel x ∈ [x_c − a, x_c + a] the sum of 200 components has far fewer degrees
//! of freedom than 200: with κ = k a, the Jacobi–Anger expansion
//! e^{iκτ} = Σ_n ε_n iⁿ J_n(κ) T_n(τ) (ε_0 = 1, ε_n = 2) converges like (κ/2)ⁿ/n!, so a panel
//! a few metres long holds the whole sea in some twenty to forty Chebyshev terms, whatever
//! the number of components. Per panel and instant:
//!
//! - elevation ζ(x) = Σ_n e_n T_n(τ), τ = (x − x_c)/a, with
//!   e_n = ε_n Re[(i s)ⁿ Σ_j g_j J_n(k_j a)], g_j = c_j e^{i s k_j (x_c − X_ref)}, s = cos μ;
//! - dynamic head Re Σ_j c_j e^{k_j ξ}, ξ = −Z' + i s x (Z' the stretched depth): since
//!   e^{kξ} = e^{k ξ_c} e^{i s k a τ} with the complex τ = (x − x_c)/a + i s (Z' − Z_c)/a,
//!   the same expansion holds off the real segment (the identity is one of entire
//!   functions), with h_n = ε_n (i s)ⁿ Σ_j g_j e^{−k_j Z_c} J_n(k_j a), evaluated by
//!   Clenshaw's recurrence in complex arithmetic.
//!
//! The coefficients cost one real (elevation) or complex (head) dot product over the
//! components per order and panel, against a table of J_n(k_j a) built once per sea
//! (Miller's backward recurrence). The points of a batch are grouped by panel so that four
//! of them share each coefficient load.
//!
//! # Error bound (the order is chosen from it, not tuned)
//! |J_n(κ)| ≤ (κ/2)ⁿ/n! for real κ and n ≥ 0, and |T_n(τ)| ≤ ρⁿ inside the Bernstein ellipse
//! E_ρ. A panel's depth range [Z_lo, Z_hi] makes its points a rectangle
//! [−1, 1] × [−b, b] in τ, b = (Z_hi − Z_lo)/(2a), inside E_ρ with cosh ln ρ =
//! (b + √(b² + 4))/2. The truncation error after order N is then at most
//! A · max(1, e^{−k_max Z_c}) · 2 Σ_{n>N} (κ_max ρ/2)ⁿ/n!, A = Σ_j |c_j|; N is the smallest
//! order that holds it below [`RELATIVE_TOLERANCE`] · A (ρ = 1 for the elevation, on the
//! segment). A point with |Im τ| = y ≤ b lies on the smaller ellipse of the rectangle
//! [−1, 1] × [−y, y] and is summed only to that ellipse's order (in eighths of b), so
//! points near the panel's middle depth cost fewer terms. Where the order would pass [`MAX_ORDER`] (a very short sea on a long panel),
//! [`StripExpansion::prepare`] declines and the caller keeps the Horner sum. A test holds the
//! series to the naive per-component sum (`IrregularSea::elevation_naive`, `head_naive`)
//! within 1e-11 · Hs on random points (a proptest).
//!
//! Depends on: `sea::irregular` (the instant's coefficients and runs), `sea::spectrum` (runs).

use super::irregular::SeaInstant;
use super::spectrum::Run;

/// Truncation error of the series held below this fraction of Σ_j |c_j| (the crest bound).
pub const RELATIVE_TOLERANCE: f64 = 1e-14;
/// Highest order of a series; beyond it the Horner sum is the cheaper evaluation anyway.
pub const MAX_ORDER: usize = 60;
/// Target κ_max = k_max a of a panel: the order grows about linearly with it and the number
/// of panels inversely; 3 is near the least total work for the coarse and fine meshes
/// (BENCHMARKS.md, issue 16).
const PANEL_KAPPA: f64 = 3.0;
/// Panels are not made longer than this (m), whatever the wave lengths.
const MAX_HALF_WIDTH: f64 = 20.0;

/// Panel half-width a (m) for a sea whose largest wave number is `k_max` (rad/m):
/// κ_max = k_max a = [`PANEL_KAPPA`], at most [`MAX_HALF_WIDTH`].
pub fn panel_half_width(k_max: f64) -> f64 {
    if k_max > 0.0 {
        (PANEL_KAPPA / k_max).min(MAX_HALF_WIDTH)
    } else {
        MAX_HALF_WIDTH
    }
}

/// Panels the expansion makes over a strip `length` m long for a sea whose largest wave
/// number is `k_max` (rad/m) (the work budget prices the integral by it).
pub fn panel_count(k_max: f64, length: f64) -> usize {
    ((length.max(0.0) / (2.0 * panel_half_width(k_max))).ceil() as usize).max(1)
}

/// Points evaluated together.
const LANES: usize = 4;
/// Bands of |Im τ| with their own (lower) head order.
const DEPTH_BINS: usize = 8;

/// Piecewise Chebyshev series of one sea instant over a range of Earth X: see the module
/// docs. Build with [`StripExpansion::prepare`] for each instant; reusable (no allocation
/// once grown).
#[derive(Clone, Debug, Default)]
pub struct StripExpansion {
    // Per sea: the runs and heading the table was built for, the panel half-width a (m),
    // the wave numbers, e^{2 i s k_j a} (one panel's step), J_n(k_j a) order-major.
    key: Option<(Vec<Run>, f64)>,
    half: f64,
    k: Vec<f64>,
    k_max: f64,
    step_re: Vec<f64>,
    step_im: Vec<f64>,
    bessel: Vec<f64>,
    orders: usize,
    // Per instant.
    s: f64,
    amp: f64,
    x_start: f64,
    panels: usize,
    g_re: Vec<f64>,
    g_im: Vec<f64>,
    elev_order: usize,
    elev: Vec<f64>,
    head_order: usize,
    head_re: Vec<f64>,
    head_im: Vec<f64>,
    z_c: Vec<f64>,
    // Scratch.
    w: Vec<f64>,
    z_lo: Vec<f64>,
    z_hi: Vec<f64>,
    panel_of: Vec<u32>,
}

impl StripExpansion {
    /// Build the elevation series of `sea` over Earth X in [`x_min`, `x_max`] (m). Returns
    /// false (and the expansion must not be used) where the series would be longer than
    /// [`MAX_ORDER`] or the range is not finite.
    pub fn prepare(&mut self, sea: &SeaInstant, x_min: f64, x_max: f64) -> bool {
        let (re, im, runs) = sea.parts();
        if !(x_min.is_finite() && x_max.is_finite() && x_max >= x_min) || re.is_empty() {
            return false;
        }
        self.ensure_table(runs, sea.cos_mu);
        let nc = re.len();
        self.s = sea.cos_mu;
        self.amp = sea.bound;
        let Some(ne) = order_for(0.5 * self.k_max * self.half) else {
            return false;
        };
        self.elev_order = ne;
        let width = 2.0 * self.half;
        // A margin of a millionth of a panel keeps the end points inside.
        let margin = 1e-6 * width;
        self.x_start = x_min - margin;
        self.panels = (((x_max + margin - self.x_start) / width).ceil() as usize).max(1);
        self.ensure_orders(ne + 1);
        // g_j of the first panel, run by run: e^{i s k0 θ} (e^{i s dk θ})^j.
        let theta = self.x_start + self.half - sea.x_ref;
        self.g_re.resize(self.panels * nc, 0.0);
        self.g_im.resize(self.panels * nc, 0.0);
        for run in runs {
            let (s0, c0) = (self.s * run.k0 * theta).sin_cos();
            let (s1, c1) = (self.s * run.dk * theta).sin_cos();
            let (mut er, mut ei) = (c0, s0);
            for j in run.start..run.start + run.len {
                self.g_re[j] = re[j] * er - im[j] * ei;
                self.g_im[j] = re[j] * ei + im[j] * er;
                (er, ei) = (er * c1 - ei * s1, er * s1 + ei * c1);
            }
        }
        for p in 1..self.panels {
            let (prev, next) = self.g_re.split_at_mut(p * nc);
            let (prev_i, next_i) = self.g_im.split_at_mut(p * nc);
            let (pr, pi) = (&prev[(p - 1) * nc..], &prev_i[(p - 1) * nc..]);
            for j in 0..nc {
                let (qr, qi) = (self.step_re[j], self.step_im[j]);
                next[j] = pr[j] * qr - pi[j] * qi;
                next_i[j] = pr[j] * qi + pi[j] * qr;
            }
        }
        let m = ne + 1;
        self.elev.resize(self.panels * m, 0.0);
        for p in 0..self.panels {
            let (gr, gi) = (
                &self.g_re[p * nc..(p + 1) * nc],
                &self.g_im[p * nc..(p + 1) * nc],
            );
            for n in 0..m {
                let jn = &self.bessel[n * nc..(n + 1) * nc];
                let eps = if n == 0 { 1.0 } else { 2.0 };
                // Re[(i s)ⁿ D]: Re D, −s Im D, −Re D, s Im D.
                let v = match n % 4 {
                    0 => dot(gr, jn),
                    1 => -self.s * dot(gi, jn),
                    2 => -dot(gr, jn),
                    _ => self.s * dot(gi, jn),
                };
                self.elev[p * m + n] = eps * v;
            }
        }
        true
    }

    /// (panels, elevation order, head order) of the last preparation.
    pub fn shape(&self) -> (usize, usize, usize) {
        (self.panels, self.elev_order, self.head_order)
    }

    /// Panel half-width a (m) chosen for the current sea.
    pub fn half_width(&self) -> f64 {
        self.half
    }

    #[inline]
    fn panel(&self, x: f64) -> Option<usize> {
        let u = (x - self.x_start) / (2.0 * self.half);
        if u >= 0.0 && u < self.panels as f64 {
            Some(u as usize)
        } else {
            None
        }
    }

    /// Elevation ζ (m) at Earth X (m); outside the prepared range, the Horner sum of `sea`.
    pub fn elevation(&self, sea: &SeaInstant, x: f64) -> f64 {
        match self.panel(x) {
            Some(p) => {
                let m = self.elev_order + 1;
                let t = (x - self.x_start) / self.half - (2 * p + 1) as f64;
                clenshaw_real(&self.elev[p * m..(p + 1) * m], [t; LANES])[0]
            }
            None => sea.elevation(x),
        }
    }

    /// The panel of each point into `panel_of` (`panels` for a point outside them all).
    fn locate(&mut self, xs: &[f64]) {
        let np = self.panels;
        self.panel_of.clear();
        let (x0, inv) = (self.x_start, 0.5 / self.half);
        self.panel_of.extend(xs.iter().map(|&x| {
            let u = (x - x0) * inv;
            if u >= 0.0 && u < np as f64 {
                u as u32
            } else {
                np as u32
            }
        }));
    }

    /// Runs of [`LANES`] consecutive points (hull points in mesh order are neighbours, so
    /// mostly in one panel): `shared(panel, indices)` for a full run in one panel,
    /// `single(panel, index)` point by point for the others.
    fn for_each_run(
        panel_of: &[u32],
        np: usize,
        mut shared: impl FnMut(usize, usize),
        mut single: impl FnMut(usize, usize),
    ) {
        let n = panel_of.len();
        let mut i = 0;
        while i + LANES <= n {
            let p = panel_of[i] as usize;
            if p < np && panel_of[i + 1..i + LANES].iter().all(|&q| q as usize == p) {
                shared(p, i);
            } else {
                for (j, &q) in panel_of.iter().enumerate().skip(i).take(LANES) {
                    single(q as usize, j);
                }
            }
            i += LANES;
        }
        for (j, &q) in panel_of.iter().enumerate().skip(i) {
            single(q as usize, j);
        }
    }

    /// Elevations (m) at Earth X values `xs` (m) into `out` (same length).
    pub fn elevations(&mut self, sea: &SeaInstant, xs: &[f64], out: &mut [f64]) {
        assert_eq!(xs.len(), out.len());
        self.locate(xs);
        let m = self.elev_order + 1;
        let (np, x0, half, elev) = (self.panels, self.x_start, self.half, &self.elev);
        let tau = |x: f64, p: usize| (x - x0) / half - (2 * p + 1) as f64;
        let out = std::cell::RefCell::new(out);
        Self::for_each_run(
            &self.panel_of,
            np,
            |p, i| {
                let c = &elev[p * m..(p + 1) * m];
                let t = [0, 1, 2, 3].map(|l| tau(xs[i + l], p));
                let v = clenshaw_real(c, t);
                out.borrow_mut()[i..i + LANES].copy_from_slice(&v);
            },
            |p, i| {
                out.borrow_mut()[i] = if p < np {
                    clenshaw_real1(&elev[p * m..(p + 1) * m], tau(xs[i], p))
                } else {
                    sea.elevation(xs[i])
                };
            },
        );
    }

    /// Stretched pressure heads p/(ρg) (m) at Earth points (`xs`, `zs`) (m) whose
    /// elevations are `zetas` (m, from [`StripExpansion::elevations`]) into `out`: the head
    /// series are built for these points' depth ranges, panel by panel. Returns false (and
    /// `out` is filled by the Horner sum of `sea`) where a series would be too long.
    pub fn heads(
        &mut self,
        sea: &SeaInstant,
        xs: &[f64],
        zs: &[f64],
        zetas: &[f64],
        out: &mut [f64],
    ) -> bool {
        let n = xs.len();
        assert!(zs.len() == n && zetas.len() == n && out.len() == n);
        self.locate(xs);
        let np = self.panels;
        // Depth range of each panel's points.
        self.z_lo.clear();
        self.z_lo.resize(np, f64::INFINITY);
        self.z_hi.clear();
        self.z_hi.resize(np, f64::NEG_INFINITY);
        for i in 0..n {
            let p = self.panel_of[i] as usize;
            if p < np {
                let zp = zs[i] + zetas[i];
                self.z_lo[p] = self.z_lo[p].min(zp);
                self.z_hi[p] = self.z_hi[p].max(zp);
            }
        }
        // One order for all panels, from the widest depth range and the highest centre.
        let (mut b_max, mut zc_min) = (0.0f64, f64::INFINITY);
        for p in 0..np {
            if self.z_lo[p] <= self.z_hi[p] {
                b_max = b_max.max((self.z_hi[p] - self.z_lo[p]) / (2.0 * self.half));
                zc_min = zc_min.min(0.5 * (self.z_lo[p] + self.z_hi[p]));
            }
        }
        let c = 0.5 * (b_max + (b_max * b_max + 4.0).sqrt());
        let rho = c + (c * c - 1.0).max(0.0).sqrt();
        // Components decay with depth; above the mean surface (Z_c < 0) they may grow.
        let growth = if zc_min.is_finite() {
            (-self.k_max * zc_min).exp().max(1.0)
        } else {
            1.0
        };
        let Some(order) = order_for_scaled(0.5 * self.k_max * self.half * rho, growth) else {
            let mut z = zetas.to_vec();
            sea.heads(xs, zs, out, &mut z);
            return false;
        };
        // A point nearer the panel's middle depth (smaller |Im τ|) lies on a smaller ellipse
        // and needs fewer terms: the order for |Im τ| up to each eighth of b.
        let mut by_depth = [order; DEPTH_BINS];
        for (i, o) in by_depth.iter_mut().enumerate() {
            let b = b_max * (i + 1) as f64 / DEPTH_BINS as f64;
            let c = 0.5 * (b + (b * b + 4.0).sqrt());
            let rho = c + (c * c - 1.0).max(0.0).sqrt();
            *o = order_for_scaled(0.5 * self.k_max * self.half * rho, growth)
                .unwrap_or(order)
                .min(order);
        }
        let bin_scale = if b_max > 0.0 {
            DEPTH_BINS as f64 / b_max
        } else {
            0.0
        };
        let order_at = |ti: f64| {
            let u = (ti.abs() * bin_scale).ceil() as usize;
            by_depth[u.clamp(1, DEPTH_BINS) - 1]
        };
        self.head_order = order;
        self.ensure_orders(order + 1);
        let (re, _, runs) = sea.parts();
        let nc = re.len();
        let m = order + 1;
        self.head_re.resize(np * m, 0.0);
        self.head_im.resize(np * m, 0.0);
        self.z_c.resize(np, 0.0);
        self.w.resize(2 * nc, 0.0);
        for p in 0..np {
            if self.z_lo[p] > self.z_hi[p] {
                continue;
            }
            let zc = 0.5 * (self.z_lo[p] + self.z_hi[p]);
            self.z_c[p] = zc;
            // g_j e^{−k_j Z_c}, the depth factor run by run.
            let (wr, wi) = self.w.split_at_mut(nc);
            for run in runs {
                let f0 = (-run.k0 * zc).exp();
                let f1 = (-run.dk * zc).exp();
                let mut f = f0;
                for j in run.start..run.start + run.len {
                    wr[j] = self.g_re[p * nc + j] * f;
                    wi[j] = self.g_im[p * nc + j] * f;
                    f *= f1;
                }
            }
            for nn in 0..m {
                let jn = &self.bessel[nn * nc..(nn + 1) * nc];
                let eps = if nn == 0 { 1.0 } else { 2.0 };
                let (er, ei) = (eps * dot(wr, jn), eps * dot(wi, jn));
                // (i s)ⁿ E.
                let s = self.s;
                let (hr, hi) = match nn % 4 {
                    0 => (er, ei),
                    1 => (-s * ei, s * er),
                    2 => (-er, -ei),
                    _ => (s * ei, -s * er),
                };
                self.head_re[p * m + nn] = hr;
                self.head_im[p * m + nn] = hi;
            }
        }
        let (x0, half, sg) = (self.x_start, self.half, self.s);
        let (hr, hi, zcs) = (&self.head_re, &self.head_im, &self.z_c);
        let tau = |i: usize, p: usize| {
            (
                (xs[i] - x0) / half - (2 * p + 1) as f64,
                sg * (zs[i] + zetas[i] - zcs[p]) / half,
            )
        };
        let out = std::cell::RefCell::new(out);
        Self::for_each_run(
            &self.panel_of,
            np,
            |p, i| {
                let t = [0, 1, 2, 3].map(|l| tau(i + l, p));
                let ti = t.map(|v| v.1);
                let o = order_at(ti.iter().fold(0.0f64, |a, v| a.max(v.abs()))) + 1;
                let (cr, ci) = (&hr[p * m..p * m + o], &hi[p * m..p * m + o]);
                let v = clenshaw_complex_re(cr, ci, t.map(|v| v.0), ti);
                let mut o = out.borrow_mut();
                for l in 0..LANES {
                    o[i + l] = v[l] + zs[i + l];
                }
            },
            |p, i| {
                out.borrow_mut()[i] = if p < np {
                    let (tr, ti) = tau(i, p);
                    let o = order_at(ti) + 1;
                    let (cr, ci) = (&hr[p * m..p * m + o], &hi[p * m..p * m + o]);
                    clenshaw_complex_re1(cr, ci, tr, ti) + zs[i]
                } else {
                    sea.head(xs[i], zs[i]).0
                };
            },
        );
        true
    }

    /// Build the per-sea table when the sea (its runs and heading) changed.
    fn ensure_table(&mut self, runs: &[Run], cos_mu: f64) {
        if let Some((r, c)) = &self.key {
            if r.as_slice() == runs && *c == cos_mu {
                return;
            }
        }
        self.k.clear();
        for run in runs {
            for j in 0..run.len {
                self.k.push(run.k0 + j as f64 * run.dk);
            }
        }
        self.k_max = self.k.iter().copied().fold(0.0, f64::max);
        self.half = panel_half_width(self.k_max);
        self.step_re.clear();
        self.step_im.clear();
        for &k in &self.k {
            let (sn, cs) = (2.0 * cos_mu * k * self.half).sin_cos();
            self.step_re.push(cs);
            self.step_im.push(sn);
        }
        self.orders = 0;
        self.bessel.clear();
        self.key = Some((runs.to_vec(), cos_mu));
    }

    /// Make the Bessel table hold orders 0 … `m` − 1.
    fn ensure_orders(&mut self, m: usize) {
        if self.orders >= m {
            return;
        }
        let nc = self.k.len();
        let mut col = vec![0.0; m];
        self.bessel.clear();
        self.bessel.resize(m * nc, 0.0);
        for (j, &k) in self.k.iter().enumerate() {
            bessel_j(k * self.half, &mut col);
            for (n, v) in col.iter().enumerate() {
                self.bessel[n * nc + j] = *v;
            }
        }
        self.orders = m;
    }
}

/// Σ a_i b_i with four partial sums (independent additions for the pipeline).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ar, br) = (ac.remainder(), bc.remainder());
    for (x, y) in ac.zip(bc) {
        for l in 0..4 {
            s[l] += x[l] * y[l];
        }
    }
    let mut t = (s[0] + s[1]) + (s[2] + s[3]);
    for (x, y) in ar.iter().zip(br) {
        t += x * y;
    }
    t
}

/// Σ_n c_n T_n(t) at four points by Clenshaw's recurrence.
#[inline]
fn clenshaw_real(c: &[f64], t: [f64; LANES]) -> [f64; LANES] {
    let mut b1 = [0.0; LANES];
    let mut b2 = [0.0; LANES];
    let t2 = t.map(|v| 2.0 * v);
    for &cn in c[1..].iter().rev() {
        for l in 0..LANES {
            let b = t2[l] * b1[l] - b2[l] + cn;
            b2[l] = b1[l];
            b1[l] = b;
        }
    }
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        out[l] = t[l] * b1[l] - b2[l] + c[0];
    }
    out
}

/// Re Σ_n (cr_n + i ci_n) T_n(tr + i ti) at four complex points by Clenshaw's recurrence.
#[inline]
fn clenshaw_complex_re(cr: &[f64], ci: &[f64], tr: [f64; LANES], ti: [f64; LANES]) -> [f64; LANES] {
    let mut b1r = [0.0; LANES];
    let mut b1i = [0.0; LANES];
    let mut b2r = [0.0; LANES];
    let mut b2i = [0.0; LANES];
    let (t2r, t2i) = (tr.map(|v| 2.0 * v), ti.map(|v| 2.0 * v));
    for n in (1..cr.len()).rev() {
        let (ar, ai) = (cr[n], ci[n]);
        for l in 0..LANES {
            let r = t2r[l] * b1r[l] - t2i[l] * b1i[l] - b2r[l] + ar;
            let i = t2r[l] * b1i[l] + t2i[l] * b1r[l] - b2i[l] + ai;
            b2r[l] = b1r[l];
            b2i[l] = b1i[l];
            b1r[l] = r;
            b1i[l] = i;
        }
    }
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        out[l] = tr[l] * b1r[l] - ti[l] * b1i[l] - b2r[l] + cr[0];
    }
    out
}

/// Σ_n c_n T_n(t) at one point.
#[inline]
fn clenshaw_real1(c: &[f64], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &cn in c[1..].iter().rev() {
        (b1, b2) = (2.0 * t * b1 - b2 + cn, b1);
    }
    t * b1 - b2 + c[0]
}

/// Re Σ_n (cr_n + i ci_n) T_n(tr + i ti) at one point.
#[inline]
fn clenshaw_complex_re1(cr: &[f64], ci: &[f64], tr: f64, ti: f64) -> f64 {
    let (mut b1r, mut b1i, mut b2r, mut b2i) = (0.0, 0.0, 0.0, 0.0);
    for n in (1..cr.len()).rev() {
        let r = 2.0 * (tr * b1r - ti * b1i) - b2r + cr[n];
        let i = 2.0 * (tr * b1i + ti * b1r) - b2i + ci[n];
        (b2r, b2i, b1r, b1i) = (b1r, b1i, r, i);
    }
    tr * b1r - ti * b1i - b2r + cr[0]
}

/// The smallest order N with 2 Σ_{n>N} tⁿ/n! ≤ [`RELATIVE_TOLERANCE`] (None above
/// [`MAX_ORDER`]).
fn order_for(t: f64) -> Option<usize> {
    order_for_scaled(t, 1.0)
}

/// As [`order_for`] with the bound multiplied by `scale` ≥ 1.
fn order_for_scaled(t: f64, scale: f64) -> Option<usize> {
    if !(t.is_finite() && scale.is_finite()) {
        return None;
    }
    if t == 0.0 {
        return Some(0);
    }
    // Terms tⁿ/n! for n = 0 … MAX_ORDER + 40, then tails from the top.
    const TOP: usize = MAX_ORDER + 40;
    let top = TOP;
    let mut terms = [1.0; TOP + 1];
    for n in 1..=top {
        terms[n] = terms[n - 1] * t / n as f64;
    }
    // Beyond `top` the terms fall faster than geometrically with ratio t/top.
    let mut tail = terms[top] * (t / top as f64) / (1.0 - (t / top as f64).min(0.5));
    let mut best = None;
    for n in (0..top).rev() {
        // tail = Σ_{m>n} tᵐ/m!.
        tail += terms[n + 1];
        if 2.0 * scale * tail <= RELATIVE_TOLERANCE {
            best = Some(n);
        } else {
            break;
        }
    }
    best.filter(|&n| n <= MAX_ORDER)
}

/// J_0(x) … J_{m−1}(x) (m = `out.len()`) for x ≥ 0 by Miller's backward recurrence
/// J_{n−1} = (2n/x) J_n − J_{n+1}, normalised by J_0 + 2 Σ J_2k = 1 (Abramowitz & Stegun
/// 9.1.27 and 9.1.46). Backward recurrence is stable for every order once it starts well
/// above both m and x; all orders come out of one pass, which is what the table needs
/// (written here: a single short recurrence, no special-function crate in the tree has
/// integer-order J_n).
pub fn bessel_j(x: f64, out: &mut [f64]) {
    let m = out.len();
    if m == 0 {
        return;
    }
    out.fill(0.0);
    if x == 0.0 {
        out[0] = 1.0;
        return;
    }
    let big = (m as f64).max(x);
    let mut start = (big + 20.0 + 6.0 * big.sqrt()) as usize;
    start += start % 2;
    let (mut jp, mut j) = (0.0f64, 1e-300f64);
    let mut sum = 0.0;
    for n in (1..=start).rev() {
        // j = J_n (unnormalised), jp = J_{n+1}.
        let jm = 2.0 * n as f64 / x * j - jp;
        jp = j;
        j = jm;
        // j is now J_{n−1}.
        let k = n - 1;
        if k < m {
            out[k] = j;
        }
        if k % 2 == 0 && k > 0 {
            sum += 2.0 * j;
        }
        if j.abs() > 1e250 {
            j *= 1e-250;
            jp *= 1e-250;
            sum *= 1e-250;
            for v in out.iter_mut() {
                *v *= 1e-250;
            }
        }
    }
    sum += j;
    for v in out.iter_mut() {
        *v /= sum;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sea::spectrum::{Discretisation, Layout, Spectrum, WaveComponents};
    use crate::sea::IrregularSea;
    #[cfg(not(target_arch = "wasm32"))]
    use proptest::prelude::*;
    use std::f64::consts::PI;

    #[test]
    fn bessel_values() {
        // Abramowitz & Stegun tables 9.1 and 9.2.
        let mut j = [0.0; 11];
        bessel_j(1.0, &mut j);
        assert!((j[0] - 0.765_197_686_557_966_6).abs() < 1e-15);
        assert!((j[1] - 0.440_050_585_744_933_5).abs() < 1e-15);
        bessel_j(10.0, &mut j);
        assert!((j[0] + 0.245_935_764_451_348_3).abs() < 1e-14);
        assert!((j[5] + 0.234_061_528_186_793_6).abs() < 1e-14);
        assert!((j[10] - 0.207_486_106_633_358_9).abs() < 1e-14);
        // Small argument: the leading term (x/2)ⁿ/n!.
        bessel_j(1e-3, &mut j);
        assert!((j[3] / (0.5e-3f64.powi(3) / 6.0) - 1.0).abs() < 1e-6);
        // Large argument against the addition theorem Σ J_n² (J_0² + 2 Σ J_n²) = 1.
        let mut j = [0.0; 120];
        bessel_j(40.0, &mut j);
        let s: f64 = j[0] * j[0] + 2.0 * j[1..].iter().map(|v| v * v).sum::<f64>();
        assert!((s - 1.0).abs() < 1e-13, "{s}");
    }

    #[test]
    fn the_order_bound_is_a_bound() {
        // The chosen order leaves a Jacobi–Anger tail below the tolerance.
        for kappa in [0.1, 1.0, 3.0, 8.0] {
            let n = order_for(0.5 * kappa).unwrap();
            let mut j = vec![0.0; n + 60];
            bessel_j(kappa, &mut j);
            let tail: f64 = 2.0 * j[n + 1..].iter().map(|v| v.abs()).sum::<f64>();
            assert!(
                tail <= RELATIVE_TOLERANCE,
                "κ {kappa}: order {n}, tail {tail:e}"
            );
        }
        assert!(order_for(1000.0).is_none());
    }

    fn sea(layout: Layout, heading: f64, seed: u64, tp: f64) -> IrregularSea {
        let s = Spectrum::jonswap(4.0, tp, 3.3).unwrap();
        let d = Discretisation {
            layout,
            ..Discretisation::default()
        };
        IrregularSea::new(
            WaveComponents::from_spectrum(&s, &d, seed, 9.81).unwrap(),
            heading,
        )
        .unwrap()
        .with_ramp(0.0, 20.0)
    }

    // proptest is a native dev-dependency (Cargo.toml): the property runs natively.
    #[cfg(not(target_arch = "wasm32"))]
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        /// The series equal the naive per-component sums within 1e-11 Hs at random points
        /// of a ship-sized strip, for both layouts, both headings and short and long seas.
        #[test]
        fn series_equal_the_naive_sums(
            seed in 0u64..1000,
            t in 5.0f64..1800.0,
            tp in 6.0f64..14.0,
            octaves in any::<bool>(),
            head_sea in any::<bool>(),
            pts in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0), 1..40),
        ) {
            let layout = if octaves { Layout::Octaves } else { Layout::EvenWavenumber };
            let sea = sea(layout, if head_sea { PI } else { 0.0 }, seed, tp);
            let x_ref = 7.7 * t;
            let inst = sea.at(t, x_ref);
            let (lo, hi) = (x_ref - 81.0, x_ref + 77.0);
            let mut ex = StripExpansion::default();
            prop_assert!(ex.prepare(&inst, lo, hi));
            let xs: Vec<f64> = pts.iter().map(|p| lo + (hi - lo) * p.0).collect();
            let mut zeta = vec![0.0; xs.len()];
            ex.elevations(&inst, &xs, &mut zeta);
            // Depths from just above the surface to 12 m below it.
            let zs: Vec<f64> = pts.iter().zip(&zeta).map(|(p, z)| -z - 0.3 + 12.3 * p.1).collect();
            let mut h = vec![0.0; xs.len()];
            prop_assert!(ex.heads(&inst, &xs, &zs, &zeta, &mut h));
            let hs = sea.components.hs();
            for i in 0..xs.len() {
                let zn = sea.elevation_naive(xs[i], t);
                prop_assert!((zeta[i] - zn).abs() < 1e-11 * hs, "ζ {} {}", zeta[i], zn);
                prop_assert!((ex.elevation(&inst, xs[i]) - zeta[i]).abs() < 1e-13 * hs);
                let hn = sea.head_naive(xs[i], zs[i], t);
                prop_assert!((h[i] - hn).abs() < 1e-11 * hs, "head {} {}", h[i], hn);
            }
        }
    }

    #[test]
    fn points_outside_the_strip_fall_back_to_horner() {
        let sea = sea(Layout::Octaves, PI, 3, 10.0);
        let inst = sea.at(50.0, 0.0);
        let mut ex = StripExpansion::default();
        assert!(ex.prepare(&inst, -10.0, 10.0));
        let xs = [-30.0, 0.0, 25.0];
        let mut z = [0.0; 3];
        ex.elevations(&inst, &xs, &mut z);
        assert_eq!(z[0], inst.elevation(-30.0));
        assert_eq!(z[2], inst.elevation(25.0));
        assert!((z[1] - inst.elevation(0.0)).abs() < 1e-12);
    }
}
