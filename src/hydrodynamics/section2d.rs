//! Two-dimensional heave radiation of a ship section at the free surface by Frank's
//! close-fit source method (Frank 1967): constant-strength pulsating sources on the straight
//! segments of the starboard half-contour and on their mirror images (the heave problem is
//! symmetric), collocation at the segment midpoints, the deep-water free-surface Green
//! function with its wave part integrated over each segment in closed form through the
//! complex exponential integral, and the Rankine parts (ln r, ln r₁) integrated analytically.
//!
//! Frame: y to starboard, z UP, z = 0 the still water line, fluid at z < 0. Time factor
//! e^{−iσt}; the radiation potential ψ per unit heave velocity (upward) satisfies
//! ∂ψ/∂n = n_z on the contour (n into the fluid), Kψ = ψ_z on z = 0 (K = σ²/g) and radiates.
//!
//! Green function (∇²G = 2πδ; w = Y + i|X|, Y = z + ζ, X = y − η; F(u) = e^u E1(u)):
//!   G = ln r − ln r₁ − 2 Re F(K w) − 2πi e^{K w},
//! the standard principal-value form (Wehausen & Laitone 1960, §13) with the outgoing-wave
//! term; far away G → −2πi e^{Kz} e^{iK|y|}. Over a straight piece of segment on which X keeps
//! its sign, w is linear in arc length (dw/ds = c, |c| = 1), so ∫F(Kw) ds = [H(Kw)]/(Kc) with
//! H = F + ln, and ∫e^{Kw} ds = [e^{Kw}]/(Kc): no quadrature error in the wave term.
//!
//! Irregular frequencies: a source distribution on the hull alone fails where the interior
//! of the section has a sloshing mode (for DTMB 5415's midship section near σ ≈ 1.5 rad/s,
//! within the encounter frequencies of head seas at speed). Remedy (the extended boundary
//! condition of Ohmatsu 1975 / Zhu 1994, written for sources): sources also on the interior
//! waterline (the "lid", z = 0 inside the section) and the condition ∂φ/∂z = 0 just below it.
//! That makes the interior problem a mixed Dirichlet–Neumann one with no eigenvalues, so the
//! system is regular at every frequency; at regular frequencies the exterior solution is the
//! same. On z = 0, G_z = K G except at the source itself, so the lid row reads
//! K φ(q_m) − 2π τ_m = 0.
//!
//! Limits: K = ∞ (φ = 0 on z = 0, G = ln r − ln r₁) gives the infinite-frequency added mass
//! and no damping; the zero-frequency heave added mass of a 2D section is infinite
//! (logarithmically), so K = 0 is refused.
//! Depends on: `special` (E1), `work_count` (the solves and their E1 terms), nalgebra
//! (complex LU).

use super::special::f_and_h;
use crate::{Error, Result};
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::PI;

type C = Complex<f64>;

/// A straight segment from `a` to `b`, points (y, z) in metres (z up, z ≤ 0). On the hull it
/// is oriented so that (t_z, −t_y), t the unit tangent a → b, points into the fluid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start (y, z).
    pub a: [f64; 2],
    /// End (y, z).
    pub b: [f64; 2],
}

impl Segment {
    /// Length (m).
    pub fn length(&self) -> f64 {
        ((self.b[0] - self.a[0]).powi(2) + (self.b[1] - self.a[1]).powi(2)).sqrt()
    }
    /// Midpoint (y, z).
    pub fn mid(&self) -> [f64; 2] {
        [0.5 * (self.a[0] + self.b[0]), 0.5 * (self.a[1] + self.b[1])]
    }
    /// Unit tangent a → b.
    pub fn tangent(&self) -> [f64; 2] {
        let l = self.length();
        [(self.b[0] - self.a[0]) / l, (self.b[1] - self.a[1]) / l]
    }
    /// Unit normal (t_z, −t_y): into the fluid for a hull segment.
    pub fn normal(&self) -> [f64; 2] {
        let t = self.tangent();
        [t[1], -t[0]]
    }
    fn mirrored(&self) -> Segment {
        Segment {
            a: [-self.b[0], self.b[1]],
            b: [-self.a[0], self.a[1]],
        }
    }
    fn reflected(&self) -> Segment {
        Segment {
            a: [self.a[0], -self.a[1]],
            b: [self.b[0], -self.b[1]],
        }
    }
}

/// The discretised half-section: hull segments (starboard, y ≥ 0) and lid segments on the
/// interior waterline (empty for a fully submerged section).
#[derive(Clone, Debug, PartialEq)]
pub struct Section2d {
    /// Hull segments, oriented with the fluid on the (t_z, −t_y) side.
    pub hull: Vec<Segment>,
    /// Interior waterline segments (z = 0).
    pub lid: Vec<Segment>,
}

/// Result of one heave radiation solve.
#[derive(Clone, Debug, PartialEq)]
pub struct HeaveSolution {
    /// K = σ²/g (1/m); infinite for the infinite-frequency limit.
    pub k: f64,
    /// I = ∫ψ n_z dl over the whole section (both sides), m²: a33 = −ρ Re I, b33 = −ρ σ Im I.
    pub force_integral: C,
    /// ψ at the hull segment midpoints (m, per unit heave velocity, m/s).
    pub potential: Vec<C>,
    /// Source strengths: hull segments, then lid segments.
    pub sources: Vec<C>,
}

impl HeaveSolution {
    /// Sectional added mass a33 (kg/m) for density `rho`.
    pub fn added_mass(&self, rho: f64) -> f64 {
        -rho * self.force_integral.re
    }
    /// Sectional damping b33 (N·s/m²) for density `rho` and gravity `g`.
    pub fn damping(&self, rho: f64, g: f64) -> f64 {
        if self.k.is_infinite() {
            return 0.0;
        }
        -rho * (self.k * g).sqrt() * self.force_integral.im
    }
}

impl Section2d {
    /// A surface-piercing half-section from a polyline of (y, z) points, keel (y = 0) first,
    /// waterline (z = 0) last, z up and ≤ 0, split into about `segments` segments by arc
    /// length (every polyline vertex is kept, so corners stay corners), with a lid of about
    /// half that density. Either order of the points is accepted.
    pub fn from_half_contour(points: &[[f64; 2]], segments: usize) -> Result<Section2d> {
        let bad = |reason: String| Error::HullGeometry {
            name: "2D section".into(),
            reason,
        };
        if points.len() < 2 {
            return Err(bad("a section needs at least two contour points".into()));
        }
        let mut pts: Vec<[f64; 2]> = points.to_vec();
        // Keel→waterline order encloses the section counter-clockwise in (y, z) when closed
        // along the waterline and the centreline.
        let mut area = 0.0;
        let mut closed = pts.clone();
        closed.push([0.0, 0.0]);
        for w in 0..closed.len() {
            let (p, q) = (closed[w], closed[(w + 1) % closed.len()]);
            area += p[0] * q[1] - q[0] * p[1];
        }
        if area < 0.0 {
            pts.reverse();
        }
        let hull = subdivide(&pts, segments);
        let b = pts.last().map(|p| p[0]).unwrap_or(0.0);
        let mean = hull.iter().map(|s| s.length()).sum::<f64>() / hull.len().max(1) as f64;
        let lid = lid_segments(0.0, b, mean);
        Section2d::new(hull, lid)
    }

    /// A section from its segments, checked: finite, non-degenerate, below the water.
    pub fn new(hull: Vec<Segment>, lid: Vec<Segment>) -> Result<Section2d> {
        let bad = |reason: String| Error::HullGeometry {
            name: "2D section".into(),
            reason,
        };
        if hull.is_empty() {
            return Err(bad("no immersed contour".into()));
        }
        let scale = hull.iter().map(|s| s.length()).sum::<f64>();
        for s in hull.iter().chain(lid.iter()) {
            let ok = s.a.iter().chain(s.b.iter()).all(|v| v.is_finite());
            if !ok || s.length() <= 1e-9 * scale {
                return Err(bad(format!(
                    "degenerate contour segment ({:.4}, {:.4})–({:.4}, {:.4})",
                    s.a[0], s.a[1], s.b[0], s.b[1]
                )));
            }
            if s.a[1] > 1e-9 * scale || s.b[1] > 1e-9 * scale {
                return Err(bad(format!(
                    "contour point above the waterline at z = {:.4} m",
                    s.a[1].max(s.b[1])
                )));
            }
            if s.a[0] < -1e-9 * scale || s.b[0] < -1e-9 * scale {
                return Err(bad("contour crosses to the port side (y < 0)".into()));
            }
        }
        Ok(Section2d { hull, lid })
    }

    /// Immersed area of the whole section (both sides), m², by the divergence theorem.
    pub fn area(&self) -> f64 {
        // ∮ y dz over the closed half contour (hull + waterline + centreline), doubled.
        let mut a = 0.0;
        for s in &self.hull {
            // ∫ −z dy... use ½∮(y dz − z dy); the centreline (y = 0) and waterline (z = 0)
            // contribute nothing.
            a += 0.5 * (s.a[0] * s.b[1] - s.b[0] * s.a[1]);
        }
        2.0 * a.abs()
    }

    /// Waterline half-breadth (m): the largest y of a hull point at z = 0.
    pub fn half_beam(&self) -> f64 {
        self.lid
            .iter()
            .map(|s| s.a[0].max(s.b[0]))
            .fold(0.0, f64::max)
    }

    /// Solve the heave radiation problem at K = σ²/g (1/m, > 0; `f64::INFINITY` for the
    /// infinite-frequency limit).
    pub fn solve_heave(&self, k: f64) -> Result<HeaveSolution> {
        if k.is_nan() || k <= 0.0 {
            return Err(Error::NoConvergence(format!(
                "2D heave radiation: K = {k} 1/m: the zero-frequency heave added mass of a section is infinite; K must be > 0"
            )));
        }
        let terms_before = super::special::terms_on_this_thread();
        let infinite = k.is_infinite();
        let n = self.hull.len();
        let lid: &[Segment] = if infinite { &[] } else { &self.lid };
        let m = lid.len();
        let sources: Vec<(Segment, bool)> = self
            .hull
            .iter()
            .map(|s| (*s, false))
            .chain(lid.iter().map(|s| (*s, true)))
            .collect();
        let mut a = DMatrix::<C>::zeros(n + m, n + m);
        let mut rhs = DVector::<C>::zeros(n + m);
        let mut pot = DMatrix::<C>::zeros(n, n + m);
        for (i, si) in self.hull.iter().enumerate() {
            let p = si.mid();
            let nv = si.normal();
            let mut cache = EndCache::default();
            for (j, (sj, is_lid)) in sources.iter().enumerate() {
                let (phi, grad) = influence(p, sj, *is_lid, k, i == j, &mut cache);
                a[(i, j)] = grad[0] * nv[0] + grad[1] * nv[1];
                pot[(i, j)] = phi;
            }
            rhs[i] = C::new(nv[1], 0.0);
        }
        for (l, sl) in lid.iter().enumerate() {
            let q = sl.mid();
            let mut cache = EndCache::default();
            for (j, (sj, is_lid)) in sources.iter().enumerate() {
                let (phi, _) = influence(q, sj, *is_lid, k, false, &mut cache);
                a[(n + l, j)] = phi * k;
            }
            a[(n + l, n + l)] -= C::new(2.0 * PI, 0.0);
        }
        crate::work_count::add_section_solve(super::special::terms_on_this_thread() - terms_before);
        let sigma = a.lu().solve(&rhs).ok_or_else(|| {
            Error::NoConvergence(format!(
                "2D heave radiation: singular source system at K = {k} 1/m"
            ))
        })?;
        if sigma.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
            return Err(Error::NoConvergence(format!(
                "2D heave radiation: non-finite source strengths at K = {k} 1/m"
            )));
        }
        let potential: Vec<C> = (0..n)
            .map(|i| (0..n + m).map(|j| pot[(i, j)] * sigma[j]).sum())
            .collect();
        let force_integral = self
            .hull
            .iter()
            .zip(&potential)
            .map(|(s, psi)| psi * (2.0 * s.normal()[1] * s.length()))
            .sum();
        Ok(HeaveSolution {
            k,
            force_integral,
            potential,
            sources: sigma.iter().copied().collect(),
        })
    }

    /// Amplitude ratio Ā = (radiated wave amplitude)/(heave amplitude) from the far field of
    /// the sources, G → −2πi e^{K(z+ζ)} e^{iK(y−η)}: an energy check on the damping,
    /// b33 = ρ g² Ā²/σ³ (Ursell 1949; Newman 1977 §6.18).
    pub fn amplitude_ratio(&self, sol: &HeaveSolution) -> f64 {
        let k = sol.k;
        if !k.is_finite() {
            return 0.0;
        }
        let lid: &[Segment] = &self.lid;
        let mut s = C::new(0.0, 0.0);
        for (seg, sig) in self.hull.iter().chain(lid.iter()).zip(&sol.sources) {
            for q in [*seg, seg.mirrored()] {
                let t = q.tangent();
                let c = C::new(t[1], -t[0]);
                let w = |p: [f64; 2]| C::new(k * p[1], -k * p[0]).exp();
                s += sig * (w(q.b) - w(q.a)) / (c * k);
            }
        }
        2.0 * PI * k * s.norm()
    }

    /// ∫ψ e^{κz} n_z dl over the whole section (m²) for a solved potential: the diffraction
    /// integral of Salvesen, Tuck & Faltinsen with the incident wave number κ (1/m).
    pub fn diffraction_integral(&self, sol: &HeaveSolution, kappa: f64) -> C {
        self.hull
            .iter()
            .zip(&sol.potential)
            .map(|(s, psi)| psi * (2.0 * s.normal()[1] * s.length() * (kappa * s.mid()[1]).exp()))
            .sum()
    }

    /// [`Self::diffraction_integral`] in an oblique sea, the section's incident wave carrying
    /// the transverse phase e^{−iκ y sin μ} (Salvesen–Tuck–Faltinsen's sectional diffraction
    /// for heave): the normal velocity of the incident wave over κ, (n_z − i sin μ n_y)
    /// e^{κz} e^{−iκ y sin μ}, summed over both halves of the symmetric section, is
    /// 2 e^{κz} (n_z cos(κ y s) − s n_y sin(κ y s)) with s = `sin_mu`; at s = 0 it is the
    /// head-sea integrand (the head-sea path keeps [`Self::diffraction_integral`]).
    pub fn diffraction_integral_oblique(&self, sol: &HeaveSolution, kappa: f64, sin_mu: f64) -> C {
        self.hull
            .iter()
            .zip(&sol.potential)
            .map(|(s, psi)| {
                let (n, m) = (s.normal(), s.mid());
                let (sn, cs) = (kappa * m[0] * sin_mu).sin_cos();
                psi * (2.0 * (n[1] * cs - sin_mu * n[0] * sn) * s.length() * (kappa * m[1]).exp())
            })
            .sum()
    }
}

/// Split a polyline into about `segments` pieces by arc length, keeping every vertex.
fn subdivide(pts: &[[f64; 2]], segments: usize) -> Vec<Segment> {
    let total: f64 = pts
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum();
    let h = total / segments.max(1) as f64;
    let mut out = Vec::new();
    for w in pts.windows(2) {
        let len = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        if len <= 1e-12 * total.max(1e-300) {
            continue;
        }
        let k = ((len / h).round() as usize).max(1);
        for q in 0..k {
            let t0 = q as f64 / k as f64;
            let t1 = (q + 1) as f64 / k as f64;
            let lerp = |t: f64| {
                [
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    w[0][1] + t * (w[1][1] - w[0][1]),
                ]
            };
            out.push(Segment {
                a: lerp(t0),
                b: lerp(t1),
            });
        }
    }
    out
}

/// Lid segments on z = 0 from y0 to y1, about 2 hull segments long each (at least 2).
pub(crate) fn lid_segments(y0: f64, y1: f64, hull_segment: f64) -> Vec<Segment> {
    let width = y1 - y0;
    if width <= 0.0 {
        return Vec::new();
    }
    let k = ((width / (2.0 * hull_segment)).ceil() as usize).max(2);
    (0..k)
        .map(|q| Segment {
            a: [y0 + width * q as f64 / k as f64, 0.0],
            b: [y0 + width * (q + 1) as f64 / k as f64, 0.0],
        })
        .collect()
}

/// ∫ ln|p − q| dl_q over a segment and its gradient with respect to p. `on_self`: p is the
/// segment's own midpoint, approached from the side of its normal (t_z, −t_y).
fn log_integral(p: [f64; 2], s: &Segment, on_self: bool) -> (f64, [f64; 2]) {
    let l = s.length();
    let t = s.tangent();
    let nrm = [t[1], -t[0]];
    let d = [p[0] - s.a[0], p[1] - s.a[1]];
    let sx = d[0] * t[0] + d[1] * t[1];
    let h = if on_self {
        0.0
    } else {
        d[0] * nrm[0] + d[1] * nrm[1]
    };
    let prim = |x: f64| {
        let r2 = x * x + h * h;
        let lg = if r2 > 0.0 { 0.5 * x * r2.ln() } else { 0.0 };
        let at = if h != 0.0 { h * (x / h).atan() } else { 0.0 };
        lg - x + at
    };
    let val = prim(sx) - prim(sx - l);
    let ds = 0.5 * ((sx * sx + h * h) / ((sx - l) * (sx - l) + h * h)).ln();
    let dh = if on_self {
        PI
    } else {
        (l * h).atan2(h * h + sx * (sx - l))
    };
    (val, [t[0] * ds + nrm[0] * dh, t[1] * ds + nrm[1] * dh])
}

/// F, H and e^z at the pieces' ends, remembered for the segment ends shared between
/// neighbours (each contour vertex is the end of two segments).
#[derive(Default)]
struct EndCache {
    entries: Vec<([f64; 2], C, C, C)>,
}

impl EndCache {
    fn get(&mut self, key: [f64; 2], z: C) -> (C, C, C) {
        if let Some(e) = self.entries.iter().find(|e| e.0 == key) {
            return (e.1, e.2, e.3);
        }
        let (f, h) = f_and_h(z);
        let e = z.exp();
        if self.entries.len() >= 8 {
            self.entries.remove(0);
        }
        self.entries.push((key, f, h, e));
        (f, h, e)
    }
}

/// Wave part of the Green function integrated over one segment (no mirror), with gradient:
/// ∫ [−2 Re F(Kw) − 2πi e^{Kw}] dl_q.
fn wave_integral(p: [f64; 2], s: &Segment, k: f64, cache: &mut EndCache) -> (C, [C; 2]) {
    let l = s.length();
    let t = s.tangent();
    let x_at = |u: f64| p[0] - (s.a[0] + u * t[0]);
    let y_at = |u: f64| p[1] + s.a[1] + u * t[1];
    let mut cuts = [0.0, l, l];
    let mut ncut = 2;
    if t[0] != 0.0 {
        let us = (p[0] - s.a[0]) / t[0];
        if us > 1e-12 * l && us < l * (1.0 - 1e-12) {
            cuts = [0.0, us, l];
            ncut = 3;
        }
    }
    let mut val = C::new(0.0, 0.0);
    let mut gz = C::new(0.0, 0.0);
    let mut gy = C::new(0.0, 0.0);
    let two_pi_i = C::new(0.0, 2.0 * PI);
    let point = |u: f64| C::new(k * y_at(u).min(0.0), k * x_at(u).abs());
    let at = |u: f64, cache: &mut EndCache| {
        let z = point(u);
        if u == 0.0 {
            cache.get(s.a, z)
        } else if u == l {
            cache.get(s.b, z)
        } else {
            let (f, h) = f_and_h(z);
            (f, h, z.exp())
        }
    };
    let mut lo = at(cuts[0], cache);
    for w in 1..ncut {
        let (u0, u1) = (cuts[w - 1], cuts[w]);
        let hi = at(u1, cache);
        let sx = if x_at(0.5 * (u0 + u1)) >= 0.0 {
            1.0
        } else {
            -1.0
        };
        let c = C::new(t[1], -sx * t[0]);
        let (f0, h0, e0) = lo;
        let (f1, h1, e1) = hi;
        val += -2.0 * ((h1 - h0) / (c * k)).re - two_pi_i * (e1 - e0) / (c * k);
        let df = (f1 - f0) / c;
        let de = (e1 - e0) / c;
        gz += -2.0 * df.re - two_pi_i * de;
        let isx = C::new(0.0, sx);
        gy += -2.0 * (isx * df).re - two_pi_i * isx * de;
        lo = hi;
    }
    (val, [gy, gz])
}

/// Potential and gradient at p of a unit source density on segment `s` and its mirror image
/// (y → −y). `lid`: a source on z = 0, whose Rankine parts ln r − ln r₁ vanish identically.
fn influence(
    p: [f64; 2],
    s: &Segment,
    lid: bool,
    k: f64,
    on_self: bool,
    cache: &mut EndCache,
) -> (C, [C; 2]) {
    let mut val = C::new(0.0, 0.0);
    let mut grad = [C::new(0.0, 0.0); 2];
    let mir = s.mirrored();
    for (seg, selfish) in [(s, on_self), (&mir, false)] {
        if !lid {
            let (v1, g1) = log_integral(p, seg, selfish);
            let (v2, g2) = log_integral(p, &seg.reflected(), false);
            val += v1 - v2;
            grad[0] += g1[0] - g2[0];
            grad[1] += g1[1] - g2[1];
        }
        if k.is_finite() {
            let (v, g) = wave_integral(p, seg, k, cache);
            val += v;
            grad[0] += g[0];
            grad[1] += g[1];
        }
    }
    (val, grad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn semicircle(r: f64, n: usize) -> Section2d {
        let pts: Vec<[f64; 2]> = (0..=n)
            .map(|q| {
                let a = -PI / 2.0 + PI / 2.0 * q as f64 / n as f64;
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let mut pts = pts;
        pts[0][0] = 0.0;
        pts[n][1] = 0.0;
        Section2d::from_half_contour(&pts, n).unwrap()
    }

    #[test]
    fn semicircle_infinite_frequency_is_half_the_circle() {
        let s = semicircle(1.0, 40);
        let sol = s.solve_heave(f64::INFINITY).unwrap();
        let c = sol.added_mass(1.0) / (PI / 2.0);
        assert!((c - 1.0).abs() < 0.01, "C33(∞) = {c}");
    }

    #[test]
    fn green_function_satisfies_the_free_surface_condition() {
        // φ of a segment source, evaluated on z = 0 away from it: K φ = φ_z.
        let s = Segment {
            a: [0.3, -0.8],
            b: [0.9, -0.4],
        };
        for k in [0.2, 1.0, 3.0] {
            for y in [0.0, 0.5, 1.7, 4.0] {
                let mut cache = EndCache::default();
                let (phi, g) = influence([y, -1e-9], &s, false, k, false, &mut cache);
                assert!(
                    (phi * k - g[1]).norm() < 1e-6 * phi.norm().max(1.0),
                    "K {k} y {y}"
                );
            }
        }
    }
}
