//! Linear frequency-domain response of surge, heave and pitch in regular waves, from the
//! coefficients and the hull's own hydrostatic stiffness, in the conventions of the module
//! docs: heave Z down, pitch θ bow up, about G, motions ξ_j(t) = a Re(ξ̂_j e^{iψ_G(t)}).
//!
//! Heave–pitch: [−ω_e²(M + A) − iω_e B + C] ξ̂ = f with ω_e = ω − kU cos μ (signed: the
//! phase ψ_G advances as −ω_e t), M = diag(m, m k_yy²), and the stiffness about G
//!   C33 = ρ g A_wp,  C35 = C53 = −ρ g ∫x dA,  C55 = ρ g (∫x² dA + ∇ (KB − KG)),
//! with x from G (so ∫x² dA is about G, not the centre of flotation: the consistent pair with
//! C35). Surge: [−ω_e²(m + A11) − iω_e B11] ξ̂₁ = f₁ (no stiffness; heave–pitch coupling of
//! surge neglected). Roll ([`roll_rao`], any heading): the linearised roll equation of the time
//! domain with the Froude–Krylov roll moment, I'x = m kxx², C44 = ρ g ∇ GM and the
//! equivalent-linearised quadratic damping. Depends on: `pressure` (waterplane),
//! `hydrostatics`, `ship`, the Froude–Krylov integral of the module.

use super::{equilibrium, Coefficients};
use crate::hydrostatics::table_at;
use crate::pressure::{immersed, Workspace};
use crate::ship::Ship;
use crate::{Error, Result};
use nalgebra::{Complex, Matrix2, Vector2};
use serde::Serialize;
use std::f64::consts::PI;

type C = Complex<f64>;

/// Stiffness of heave (down) and pitch (bow up) about G: the hydrostatic one of [`stiffness`],
/// or the forward-speed radiation terms the time domain applies as restoring
/// (`hydro_source::time_domain`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Stiffness {
    /// ρ g A_wp (N/m).
    pub c33: f64,
    /// −ρ g ∫x dA (N/rad = N·m/m).
    pub c35: f64,
    /// Equal to c35 (N).
    pub c53: f64,
    /// ρ g (∫x² dA + ∇(KB − KG)) (N·m/rad).
    pub c55: f64,
}

/// The stiffness of `ship` at its free-floating equilibrium.
pub fn stiffness(ship: &Ship) -> Result<Stiffness> {
    let pose = equilibrium(ship)?;
    let mut ws = Workspace::default();
    let im = immersed(&ship.body, &pose, &mut ws);
    let table = table_at(ship, &pose);
    let rg = ship.rho * ship.g;
    let sx = im.waterplane_area * im.flotation[0];
    Ok(Stiffness {
        c33: rg * im.waterplane_area,
        c35: -rg * sx,
        c53: -rg * sx,
        c55: rg * (im.waterplane_moments[1] + im.volume * (table.kb_m - ship.kg)),
    })
}

/// The response at one wave frequency.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Rao {
    /// Wave frequency (rad/s).
    pub omega: f64,
    /// Signed encounter frequency ω − kU cos μ (rad/s).
    pub omega_e: f64,
    /// Wave number (1/m).
    pub k: f64,
    /// Heave amplitude per wave amplitude |Ẑ|/a.
    pub heave_per_a: f64,
    /// Heave phase (deg) relative to the wave crest at G (heave down positive).
    pub heave_phase_deg: f64,
    /// Pitch amplitude per wave slope |θ̂|/(k a).
    pub pitch_per_ka: f64,
    /// Pitch phase (deg) relative to the wave crest at G (bow up positive).
    pub pitch_phase_deg: f64,
    /// Surge amplitude per wave amplitude.
    pub surge_per_a: f64,
    /// Surge phase (deg).
    pub surge_phase_deg: f64,
    /// Complex heave per metre of wave amplitude (m/m), [re, im].
    pub heave: [f64; 2],
    /// Complex pitch per metre of wave amplitude (rad/m), [re, im].
    pub pitch: [f64; 2],
    /// Complex surge per metre of wave amplitude (m/m), [re, im].
    pub surge: [f64; 2],
}

/// Linear RAOs of `ship` at the wave frequencies `omegas` (rad/s), at speed `speed` (m/s) and
/// heading `heading` (rad), with the coefficients from `coeffs_at(ω)` (which must be for the
/// same speed and heading) and the ship's own stiffness and inertia.
pub fn rao(
    ship: &Ship,
    coeffs_at: impl Fn(f64) -> Result<Coefficients>,
    omegas: &[f64],
    speed: f64,
    heading: f64,
) -> Result<Vec<Rao>> {
    let c = stiffness(ship)?;
    let m = ship.mass;
    let iy = m * ship.kyy * ship.kyy;
    let mut out = Vec::with_capacity(omegas.len());
    for &omega in omegas {
        let h = coeffs_at(omega)?;
        let k = omega * omega / ship.g;
        let we = omega - k * speed * heading.cos();
        let i = C::new(0.0, 1.0);
        let z = |mass: f64, b: f64, cc: f64| C::new(-we * we * mass + cc, 0.0) - i * (we * b);
        let mat = Matrix2::new(
            z(m + h.a33, h.b33, c.c33),
            z(h.a35, h.b35, c.c35),
            z(h.a53, h.b53, c.c53),
            z(iy + h.a55, h.b55, c.c55),
        );
        let f = h.excitation();
        let x = mat.lu().solve(&Vector2::new(f[1], f[2])).ok_or_else(|| {
            Error::NoConvergence(format!(
                "RAO: singular heave–pitch system at ω = {omega} rad/s"
            ))
        })?;
        let s1 = z(m + h.a11, h.b11, 0.0);
        let surge = if s1.norm() > 0.0 {
            f[0] / s1
        } else {
            C::new(f64::INFINITY, 0.0)
        };
        out.push(Rao {
            omega,
            omega_e: we,
            k,
            heave_per_a: x[0].norm(),
            heave_phase_deg: x[0].arg().to_degrees(),
            pitch_per_ka: x[1].norm() / k,
            pitch_phase_deg: x[1].arg().to_degrees(),
            surge_per_a: surge.norm(),
            surge_phase_deg: surge.arg().to_degrees(),
            heave: [x[0].re, x[0].im],
            pitch: [x[1].re, x[1].im],
            surge: [surge.re, surge.im],
        });
    }
    Ok(out)
}

/// The linear roll response at one wave frequency ([`roll_rao`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RollRao {
    /// Wave frequency (rad/s).
    pub omega: f64,
    /// Signed encounter frequency ω − kU cos μ (rad/s).
    pub omega_e: f64,
    /// Wave number (1/m).
    pub k: f64,
    /// Froude–Krylov roll moment per metre of wave amplitude (N·m/m), [re, im], referred to
    /// the wave phase at G (positive starboard down).
    pub moment: [f64; 2],
    /// Roll stiffness C44 = ρ g (∫Y² dA + ∇ (KB − KG)) = ρ g ∇ GM (N·m/rad).
    pub c44: f64,
    /// Roll inertia I'x = m kxx² (kg·m², kxx in water, as the time domain).
    pub inertia: f64,
    /// Equivalent linear damping per unit I'x at the response amplitude, 2α + 8/(3π) β ω_e φa
    /// (1/s).
    pub damping_per_s: f64,
    /// Roll amplitude per wave slope |φ̂|/(k a).
    pub roll_per_ka: f64,
    /// Roll amplitude (rad) at the wave amplitude asked for.
    pub roll_amplitude: f64,
    /// Roll phase (deg) relative to the wave crest at G.
    pub roll_phase_deg: f64,
    /// Complex roll per metre of wave amplitude (rad/m), [re, im].
    pub roll: [f64; 2],
}

/// The linear roll RAO of the time domain's own roll equation at any heading `heading` (rad)
/// and speed `speed` (m/s), at the wave frequencies `omegas` (rad/s) with wave amplitudes
/// `amplitude(ω)` (m): the linearisation of what `dynamics` integrates with sway and yaw
/// restrained, I'x φ̈ + I'x (2α φ̇ + β |φ̇| φ̇) + C44 φ = K_FK(t), where K_FK is the
/// Froude–Krylov roll moment of the linear incident-wave pressure on the mean wetted hull
/// ([`super::froude_krylov_oblique`]: no roll diffraction or radiation, no sway coupling;
/// heave and pitch do not enter roll at first order on a port–starboard symmetric hull),
/// I'x = m kxx² (kxx in water, no separate A44), C44 = ρ g ∇ GM from the same mesh at the
/// equilibrium, and the quadratic damping β (1/rad) replaced by its equivalent linear term
/// 8/(3π) β ω_e φa at the response amplitude φa (found by bisection, the amplitude being a
/// decreasing function of the damping). α in 1/s.
pub fn roll_rao(
    ship: &Ship,
    omegas: &[f64],
    speed: f64,
    heading: f64,
    amplitude: impl Fn(f64) -> f64,
    (alpha, beta): (f64, f64),
) -> Result<Vec<RollRao>> {
    let pose = equilibrium(ship)?;
    let mut ws = Workspace::default();
    let im = immersed(&ship.body, &pose, &mut ws);
    let table = table_at(ship, &pose);
    let rg = ship.rho * ship.g;
    let c44 = rg * (im.waterplane_moments[0] + im.volume * (table.kb_m - ship.kg));
    let inertia = ship.mass * ship.kxx * ship.kxx;
    let i = C::new(0.0, 1.0);
    let mut out = Vec::with_capacity(omegas.len());
    for &omega in omegas {
        let k = omega * omega / ship.g;
        let we = omega - k * speed * heading.cos();
        let f = super::froude_krylov_oblique(&ship.body, &pose, ship.rho, ship.g, k, heading)[2];
        let a = amplitude(omega);
        let z = |d: f64| C::new(c44 - we * we * inertia, 0.0) - i * (we * inertia * d);
        let lin = |phi_a: f64| 2.0 * alpha + 8.0 / (3.0 * PI) * beta * we.abs() * phi_a;
        let response = |phi_a: f64| (f * a / z(lin(phi_a))).norm();
        // φa − response(φa) rises from −response(0) ≤ 0: bisect for its root.
        let (mut lo, mut hi) = (0.0, response(0.0));
        if !hi.is_finite() {
            return Err(Error::NoConvergence(format!(
                "roll RAO: no damping at the roll resonance ω_e = {we} rad/s"
            )));
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid - response(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let phi_a = 0.5 * (lo + hi);
        let d = lin(phi_a);
        let x = f / z(d);
        out.push(RollRao {
            omega,
            omega_e: we,
            k,
            moment: [f.re, f.im],
            c44,
            inertia,
            damping_per_s: d,
            roll_per_ka: x.norm() / k,
            roll_amplitude: x.norm() * a,
            roll_phase_deg: x.arg().to_degrees(),
            roll: [x.re, x.im],
        });
    }
    Ok(out)
}
