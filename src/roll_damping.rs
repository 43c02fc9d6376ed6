//! Roll damping of a displacement mono-hull from its form, by the component method of Ikeda,
//! Himeno and Tanaka (1978, "Components of roll damping of ship at forward speed", J. SNAJ
//! 143) as the ITTC Recommended Procedure 7.5-02-07-04.5 "Numerical Estimation of Roll
//! Damping" (2011) sets it out in its §2.2 (displacement type mono-hull) and reduces it in its
//! §3 (equivalent linear, quadratic and decay coefficients).
//!
//! Every component is an equivalent linear damping B (N·m·s/rad) at a roll frequency ω
//! (rad/s), a roll amplitude φa (rad) and a ship speed U (m/s), about the roll axis through G:
//!
//! - friction B_F (§2.2.3): Kato's laminar formula with Ikeda's turbulent factor and
//!   Tamiya's speed factor (1 + 4.1 U/(ωL));
//! - wave making B_W (§2.2.1): the procedure takes the zero-speed B_W0 from a strip method.
//!   heelwave's strip sections solve heave only (`hydrodynamics::section2d`, a symmetric
//!   close-fit problem), so B_W0 here is the regression of Ikeda's strip-method wave damping by
//!   Kawahara, Maekawa and Ikeda (2011, "A simple prediction formula of roll damping of
//!   conventional cargo ships on the basis of Ikeda's method and its limitation", in
//!   *Contemporary Ideas on Ship Stability and Capsizing in Waves*, Springer, pp. 465–486),
//!   a function of B/d, CB, CM, OG/d and ω̂; the procedure's speed factor B_W/B_W0 (Ikeda)
//!   is applied to it. Outside the regression's range (B/d 2.5–4.5, CB 0.5–0.85, CM 0.9–0.99,
//!   OG/d −1.5–0.2, ω̂ ≤ 1) the estimate says so in its notes;
//! - eddy making B_E (§2.2.4): Ikeda's sectional formula on the Lewis form of each section,
//!   integrated along the hull, with the speed reduction (0.04 ωL/U)²/(1 + (0.04 ωL/U)²);
//! - hull lift B_L (§2.2.2): Ikeda's lift at forward speed;
//! - bilge keels (§2.2.5.1): the normal force B_BKN and the hull pressure B_BKH (Ikeda,
//!   Komatsu, Himeno and Tanaka 1976) on the midship section over the keels' length. The
//!   keels' own wave making B_BKW is neglected, as the procedure allows.
//!
//! The sections are cut from the hull's mesh at its still-water equilibrium (beam and draught
//! at the local waterline, area by `hydrostatics::section_area`), so a hull from dimensions,
//! an STL and a GDF are treated alike. [`estimate`] sums the components at the natural roll
//! frequency ω_n = √(g GM)/kxx over [`FIT_AMPLITUDES_DEG`], fits B_e(φa) = B_1 + (8/3π) ω φa
//! B_2 by least squares (§3.2) and turns B_1, B_2 into the model's decay coefficients
//! α = B_1/(2 I'x) (1/s) and β = B_2/I'x (1/rad), I'x = m kxx² (`docs/model.md#roll-damping`).
//! Depends on: `ship`, `hydrostatics` (equilibrium, table, section area), `hull` (the mesh),
//! `error`.

use crate::hydrostatics::{hydrostatics, section_area, HydrostaticTable};
use crate::pressure::Pose;
use crate::ship::Ship;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// Kinematic viscosity of sea water at 15 °C (m²/s): ITTC Recommended Procedure 7.5-02-01-03
/// "Fresh water and seawater properties" (2011), 1.1883 × 10⁻⁶ m²/s at salinity 35 g/kg.
pub const SEA_WATER_NU: f64 = 1.1883e-6;

/// Roll amplitudes (deg) over which the equivalent linear damping is fitted by B_1 + (8/3π) ω
/// φa B_2 (the procedure's §3.2 fits over the amplitudes of interest; these span the roll of
/// a ship in a seaway up to the weather criterion's angles).
pub const FIT_AMPLITUDES_DEG: [f64; 5] = [5.0, 10.0, 15.0, 20.0, 25.0];

/// The amplitude (deg) at which the components are reported.
pub const REFERENCE_AMPLITUDE_DEG: f64 = 10.0;

/// Stations along the wetted length at which the eddy-making damping is integrated.
pub const STATIONS: usize = 40;

/// Bilge keels, one each side (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BilgeKeels {
    /// Length of each keel (m).
    pub length_m: f64,
    /// Breadth (height) of each keel, normal to the hull (m).
    pub breadth_m: f64,
    /// Distance from the roll axis (G) to the keel's root (m); absent: the procedure's
    /// position, the 45° point of the midship bilge circle.
    pub distance_from_roll_axis_m: Option<f64>,
}

impl BilgeKeels {
    /// Total area of both keels (m²): what the IS Code's Ak and the Level 1 R_PR count.
    pub fn total_area_m2(&self) -> f64 {
        2.0 * self.length_m * self.breadth_m
    }
}

/// One section of the hull at the equilibrium (m, m²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullSection {
    /// Strip width (m).
    pub dx: f64,
    /// Waterline breadth (m).
    pub beam: f64,
    /// Draught below the local waterline (m).
    pub draft: f64,
    /// Immersed area (m²).
    pub area: f64,
}

/// What the method reads about the hull at its equilibrium (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct HullForm {
    /// Length between perpendiculars (m).
    pub lpp: f64,
    /// Waterline breadth (m).
    pub beam: f64,
    /// Draught at midships (m).
    pub draft: f64,
    /// Block coefficient.
    pub cb: f64,
    /// Midship section coefficient.
    pub cm: f64,
    /// Displaced volume (m³).
    pub volume: f64,
    /// Wetted surface (m²).
    pub wetted_area: f64,
    /// OG: depth of G below the still water line (m; negative when G is above it).
    pub og: f64,
    /// The sections along the wetted length.
    pub sections: Vec<HullSection>,
}

/// Water the ship rolls in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Water {
    /// Density (kg/m³).
    pub rho: f64,
    /// Gravity (m/s²).
    pub g: f64,
    /// Kinematic viscosity (m²/s).
    pub nu: f64,
}

/// The components at one (ω, φa, U), each an equivalent linear damping (N·m·s/rad).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Components {
    /// Friction B_F.
    pub friction: f64,
    /// Wave making B_W (with its speed factor).
    pub wave: f64,
    /// Eddy making B_E (with its speed reduction).
    pub eddy: f64,
    /// Hull lift B_L.
    pub lift: f64,
    /// Bilge keels' normal force B_BKN.
    pub bilge_keel_normal: f64,
    /// Bilge keels' hull pressure B_BKH.
    pub bilge_keel_hull_pressure: f64,
}

impl Components {
    /// B_e, the sum (N·m·s/rad).
    pub fn total(&self) -> f64 {
        self.friction
            + self.wave
            + self.eddy
            + self.lift
            + self.bilge_keel_normal
            + self.bilge_keel_hull_pressure
    }
}

/// The form of the hull for the method: the equilibrium's hydrostatics and [`STATIONS`]
/// sections cut from the mesh.
pub fn hull_form(ship: &Ship) -> Result<HullForm> {
    let (pose, table) = hydrostatics(ship)?;
    Ok(hull_form_at(ship, &pose, &table))
}

fn hull_form_at(ship: &Ship, pose: &Pose, table: &HydrostaticTable) -> HullForm {
    let (st, ct) = pose.trim.sin_cos();
    let z_wl = |x: f64| ship.kg + (pose.z_g - st * (x - ship.lcg)) / ct;
    let mesh = &ship.hull.mesh;
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in &mesh.vertices {
        if v.z < z_wl(v.x) {
            x0 = x0.min(v.x);
            x1 = x1.max(v.x);
        }
    }
    let mut sections = Vec::with_capacity(STATIONS);
    if x1 > x0 {
        let dx = (x1 - x0) / STATIONS as f64;
        for i in 0..STATIONS {
            let x = x0 + (i as f64 + 0.5) * dx;
            let (beam, draft) = beam_and_draft(ship, x, z_wl(x));
            let area = section_area(ship, pose, x).max(0.0);
            sections.push(HullSection {
                dx,
                beam,
                draft,
                area,
            });
        }
    }
    HullForm {
        lpp: ship.hull.lpp_m,
        beam: table.bwl_m,
        draft: table.draft_m,
        cb: table.cb,
        cm: table.cm,
        volume: table.volume_m3,
        wetted_area: table.wetted_area_m2,
        og: table.draft_m - ship.kg,
        sections,
    }
}

/// Waterline breadth and draught (m) of the hull-frame section at `x` with the water at
/// height `z_wl`: the triangles are cut by the plane and the cut segments' points read
/// directly (no chaining, so any closed mesh is read, a bulb or a separate body included).
fn beam_and_draft(ship: &Ship, x: f64, z_wl: f64) -> (f64, f64) {
    let mesh = &ship.hull.mesh;
    let (mut y0, mut y1, mut zmin) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..mesh.triangles.len() {
        let c = mesh.corners(i);
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(2);
        for k in 0..3 {
            let (a, b) = (c[k], c[(k + 1) % 3]);
            if (a.x - x) * (b.x - x) < 0.0 || (a.x == x && b.x != x) {
                let s = (x - a.x) / (b.x - a.x);
                pts.push([a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)]);
            }
        }
        if pts.len() < 2 {
            continue;
        }
        let (p, q) = (pts[0], pts[1]);
        for r in [p, q] {
            if r[1] < z_wl {
                zmin = zmin.min(r[1]);
            }
        }
        if (p[1] - z_wl) * (q[1] - z_wl) <= 0.0 && p[1] != q[1] {
            let s = (z_wl - p[1]) / (q[1] - p[1]);
            let y = p[0] + s * (q[0] - p[0]);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    let beam = if y1 > y0 { y1 - y0 } else { 0.0 };
    let draft = if zmin.is_finite() { z_wl - zmin } else { 0.0 };
    (beam, draft)
}

/// Lewis form of a section of breadth `beam`, draught `draft` and area coefficient `sigma`
/// (ITTC 7.5-02-07-04.5 §2.2.4, the von Kerczek–Tuck closed form): (a1, a3, M), M = B/(2(1 +
/// a1 + a3)) the scale (m). C1 = (3 + 4σ/π) + (1 − 4σ/π)((H0 − 1)/(H0 + 1))², a3 = (−C1 + 3 +
/// √(9 − 2C1))/C1, a1 = (1 + a3)(H0 − 1)/(H0 + 1). Where 9 − 2C1 < 0 (no Lewis form has that
/// σ, e.g. a section fuller than a box) the root is taken as 0, the nearest Lewis form.
pub fn lewis(beam: f64, draft: f64, sigma: f64) -> (f64, f64, f64) {
    let h0 = beam / (2.0 * draft);
    let r = (h0 - 1.0) / (h0 + 1.0);
    let c1 = (3.0 + 4.0 * sigma / PI) + (1.0 - 4.0 * sigma / PI) * r * r;
    let a3 = (-c1 + 3.0 + (9.0 - 2.0 * c1).max(0.0).sqrt()) / c1;
    let a1 = (1.0 + a3) * r;
    (a1, a3, beam / (2.0 * (1.0 + a1 + a3)))
}

/// Ikeda's bilge radius of a section (ITTC §2.2.4): R = 2d √(H0(σ − 1)/(π − 4)), at most d
/// (H0 ≥ 1) or B/2 (H0 < 1); 0 for σ ≥ 1 (a square bilge).
pub fn bilge_radius(beam: f64, draft: f64, sigma: f64) -> f64 {
    let h0 = beam / (2.0 * draft);
    let r = 2.0 * draft * (h0 * (sigma - 1.0) / (PI - 4.0)).max(0.0).sqrt();
    if h0 >= 1.0 {
        r.min(draft)
    } else {
        r.min(0.5 * beam)
    }
}

/// Friction (ITTC §2.2.3): B_F = 0.787 ρ S_f r_f² √(ων) [1 + 0.00814 (r_f² φa² ω/ν)^0.386]
/// (1 + 4.1 U/(ωL)), r_f = [(0.887 + 0.145 CB) S_f/L − 2 OG]/π the mean radius (Kato 1958).
/// 0.787 is Kato's laminar (4/3π) 1.328 √(2π/3.22); the bracket is Ikeda's turbulent factor.
pub fn friction(form: &HullForm, w: &Water, omega: f64, phi_a: f64, speed: f64) -> f64 {
    let l = form.lpp;
    let sf = form.wetted_area;
    let rf = ((0.887 + 0.145 * form.cb) * sf / l - 2.0 * form.og) / PI;
    let b0 = 0.787
        * w.rho
        * sf
        * rf
        * rf
        * (omega * w.nu).sqrt()
        * (1.0 + 0.00814 * (rf * rf * phi_a * phi_a * omega / w.nu).powf(0.386));
    b0 * (1.0 + 4.1 * speed / (omega * l))
}

/// The procedure's speed factor of the wave damping (ITTC §2.2.1, Ikeda): B_W/B_W0 =
/// ½[(A2 + 1) + (A2 − 1) tanh(20(Ω − 0.3)) + (2A1 − A2 − 1) exp(−150(Ω − 0.25)²)], Ω = Uω/g,
/// ξ_d = ω²d/g, A1 = 1 + ξ_d^−1.2 e^−2ξ_d, A2 = 0.5 + ξ_d^−1 e^−2ξ_d.
pub fn wave_speed_factor(omega: f64, speed: f64, draft: f64, g: f64) -> f64 {
    let big_omega = speed * omega / g;
    let xi = omega * omega * draft / g;
    let a1 = 1.0 + xi.powf(-1.2) * (-2.0 * xi).exp();
    let a2 = 0.5 + (-2.0 * xi).exp() / xi;
    0.5 * ((a2 + 1.0)
        + (a2 - 1.0) * (20.0 * (big_omega - 0.3)).tanh()
        + (2.0 * a1 - a2 - 1.0) * (-150.0 * (big_omega - 0.25).powi(2)).exp())
}

/// B̂_W0, the zero-speed wave damping made dimensionless by ρ∇B² √(2g/B), as Kawahara,
/// Maekawa and Ikeda (2011) fit it to Ikeda's strip-method values: x1 = B/d, x2 = CB, x3 =
/// CM, x4 = 1 − OG/d, x5 = ω̂ = ω √(B/2g); B̂_W0 = (A1/ω̂) exp(−A2 (ln ω̂ − A3)²/1.44). The
/// coefficients are the paper's (as in its authors' Fortran `Roll_Damping.for`, 2009).
pub fn wave_zero_speed_hat(bd: f64, cb: f64, cm: f64, ogd: f64, omega_hat: f64) -> f64 {
    let (x1, x2, x3, x4, x5) = (bd, cb, cm, 1.0 - ogd, omega_hat);
    let a111 = -0.002222 * x1.powi(3) + 0.040871 * x1.powi(2) - 0.286866 * x1 + 0.599424;
    let a112 = 0.010185 * x1.powi(3) - 0.161176 * x1.powi(2) + 0.904989 * x1 - 1.641389;
    let a113 = -0.015422 * x1.powi(3) + 0.220371 * x1.powi(2) - 1.084987 * x1 + 1.834167;
    let a121 = -0.0628667 * x1.powi(4) + 0.4989259 * x1.powi(3) + 0.52735 * x1.powi(2)
        - 10.7918672 * x1
        + 16.616327;
    let a122 = 0.1140667 * x1.powi(4) - 0.8108963 * x1.powi(3) - 2.2186833 * x1.powi(2)
        + 25.1269741 * x1
        - 37.7729778;
    let a123 = -0.0589333 * x1.powi(4) + 0.2639704 * x1.powi(3) + 3.1949667 * x1.powi(2)
        - 21.8126569 * x1
        + 31.4113508;
    let a124 = 0.0107667 * x1.powi(4) + 0.0018704 * x1.powi(3) - 1.2494083 * x1.powi(2)
        + 6.9427931 * x1
        - 10.2018992;
    let a131 = 0.192207 * x1.powi(3) - 2.787462 * x1.powi(2) + 12.507855 * x1 - 14.764856;
    let a132 = -0.350563 * x1.powi(3) + 5.222348 * x1.powi(2) - 23.974852 * x1 + 29.007851;
    let a133 = 0.237096 * x1.powi(3) - 3.535062 * x1.powi(2) + 16.368376 * x1 - 20.539908;
    let a134 = -0.067119 * x1.powi(3) + 0.966362 * x1.powi(2) - 4.407535 * x1 + 5.894703;
    let a11 = a111 * x2.powi(2) + a112 * x2 + a113;
    let a12 = a121 * x2.powi(3) + a122 * x2.powi(2) + a123 * x2 + a124;
    let a13 = a131 * x2.powi(3) + a132 * x2.powi(2) + a133 * x2 + a134;
    let aa111 = 17.945 * x1.powi(3) - 166.294 * x1.powi(2) + 489.799 * x1 - 493.142;
    let aa112 = -25.507 * x1.powi(3) + 236.275 * x1.powi(2) - 698.683 * x1 + 701.494;
    let aa113 = 9.077 * x1.powi(3) - 84.332 * x1.powi(2) + 249.983 * x1 - 250.787;
    let aa121 = -16.872 * x1.powi(3) + 156.399 * x1.powi(2) - 460.689 * x1 + 463.848;
    let aa122 = 24.015 * x1.powi(3) - 222.507 * x1.powi(2) + 658.027 * x1 - 660.665;
    let aa123 = -8.56 * x1.powi(3) + 79.549 * x1.powi(2) - 235.827 * x1 + 236.579;
    let aa11 = aa111 * x2.powi(2) + aa112 * x2 + aa113;
    let aa12 = aa121 * x2.powi(2) + aa122 * x2 + aa123;
    let aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;
    let a1 = (a11 * x4.powi(2) + a12 * x4 + a13) * aa1;
    let a2 = -1.402 * x4.powi(3) + 7.189 * x4.powi(2) - 10.993 * x4 + 9.45;
    let a31 = -7686.0287 * x2.powi(6) + 30131.5678 * x2.powi(5) - 49048.9664 * x2.powi(4)
        + 42480.7709 * x2.powi(3)
        - 20665.147 * x2.powi(2)
        + 5355.2035 * x2
        - 577.8827;
    let a32 = 61639.9103 * x2.powi(6) - 241201.0598 * x2.powi(5) + 392579.5937 * x2.powi(4)
        - 340629.4699 * x2.powi(3)
        + 166348.6917 * x2.powi(2)
        - 43358.7938 * x2
        + 4714.7918;
    let a33 = -130677.4903 * x2.powi(6) + 507996.2604 * x2.powi(5) - 826728.7127 * x2.powi(4)
        + 722677.104 * x2.powi(3)
        - 358360.7392 * x2.powi(2)
        + 95501.4948 * x2
        - 10682.8619;
    let a34 = -110034.6584 * x2.powi(6) + 446051.22 * x2.powi(5) - 724186.4643 * x2.powi(4)
        + 599411.9264 * x2.powi(3)
        - 264294.7189 * x2.powi(2)
        + 58039.7328 * x2
        - 4774.6414;
    let a35 = 709672.0656 * x2.powi(6) - 2803850.2395 * x2.powi(5) + 4553780.5017 * x2.powi(4)
        - 3888378.9905 * x2.powi(3)
        + 1839829.259 * x2.powi(2)
        - 457313.6939 * x2
        + 46600.823;
    let a36 = -822735.9289 * x2.powi(6) + 3238899.7308 * x2.powi(5) - 5256636.5472 * x2.powi(4)
        + 4500543.147 * x2.powi(3)
        - 2143487.3508 * x2.powi(2)
        + 538548.1194 * x2
        - 55751.1528;
    let a37 = 299122.8727 * x2.powi(6) - 1175773.1606 * x2.powi(5) + 1907356.1357 * x2.powi(4)
        - 1634256.8172 * x2.powi(3)
        + 780020.9393 * x2.powi(2)
        - 196679.7143 * x2
        + 20467.0904;
    let aa311 = (-17.102 * x2.powi(3) + 41.495 * x2.powi(2) - 33.234 * x2 + 8.8007) * x4
        + 36.566 * x2.powi(3)
        - 89.203 * x2.powi(2)
        + 71.8 * x2
        - 18.108;
    let aa31 = (-0.3767 * x1.powi(3) + 3.39 * x1.powi(2) - 10.356 * x1 + 11.588) * aa311;
    let aa32 = -0.0727 * x1.powi(2) + 0.7 * x1 - 1.2818;
    let xx4 = x4 - aa32;
    let aa3 = aa31
        * (-1.05584 * xx4.powi(9) + 12.688 * xx4.powi(8) - 63.70534 * xx4.powi(7)
            + 172.84571 * xx4.powi(6)
            - 274.05701 * xx4.powi(5)
            + 257.68705 * xx4.powi(4)
            - 141.40915 * xx4.powi(3)
            + 44.13177 * xx4.powi(2)
            - 7.1654 * xx4
            - 0.0495 * x1.powi(2)
            + 0.4518 * x1
            - 0.61655);
    let a3 = a31 * x4.powi(6)
        + a32 * x4.powi(5)
        + a33 * x4.powi(4)
        + a34 * x4.powi(3)
        + a35 * x4.powi(2)
        + a36 * x4
        + a37
        + aa3;
    a1 / x5 * (-a2 * (x5.ln() - a3).powi(2) / 1.44).exp()
}

/// Wave making B_W (N·m·s/rad): [`wave_zero_speed_hat`] made dimensional (× ρ∇B² √(B/2g))
/// times [`wave_speed_factor`].
pub fn wave(form: &HullForm, w: &Water, omega: f64, speed: f64) -> f64 {
    let b = form.beam;
    let omega_hat = omega * (b / (2.0 * w.g)).sqrt();
    let hat = wave_zero_speed_hat(
        b / form.draft,
        form.cb,
        form.cm,
        form.og / form.draft,
        omega_hat,
    );
    let b_w0 = hat * w.rho * form.volume * b * b / (b / (2.0 * w.g)).sqrt();
    b_w0 * wave_speed_factor(omega, speed, form.draft, w.g)
}

/// Ikeda's eddy-making coefficient C_R of one section (ITTC §2.2.4), the section's
/// B'_E0 = (4/3π) ρ d⁴ ω φa C_R per metre. `og` is the depth of G below the waterline (m).
pub fn eddy_cr(beam: f64, draft: f64, area: f64, og: f64) -> f64 {
    let d = draft;
    let sigma = area / (beam * d);
    let h0 = beam / (2.0 * d);
    let (a1, a3, m) = lewis(beam, d, sigma);
    let r_of = |psi: f64| {
        m * (((1.0 + a1) * psi.sin() - a3 * (3.0 * psi).sin()).powi(2)
            + ((1.0 - a1) * psi.cos() + a3 * (3.0 * psi).cos()).powi(2))
        .sqrt()
    };
    // ψ of the largest radius: 0, or ½ arccos(a1(1 + a3)/(4 a3)) where that exists.
    let mut psi = 0.0;
    let mut r_max = r_of(0.0);
    if a3 != 0.0 {
        let c = a1 * (1.0 + a3) / (4.0 * a3);
        if c.abs() <= 1.0 {
            let psi2 = 0.5 * c.acos();
            if r_of(psi2) > r_max {
                psi = psi2;
                r_max = r_of(psi2);
            }
        }
    }
    let big_a = -2.0 * a3 * (5.0 * psi).cos()
        + a1 * (1.0 - a3) * (3.0 * psi).cos()
        + ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * psi.cos();
    let big_b = -2.0 * a3 * (5.0 * psi).sin()
        + a1 * (1.0 - a3) * (3.0 * psi).sin()
        + ((6.0 + 3.0 * a1) * a3 * a3 + (a1 * a1 + 3.0 * a1) * a3 + a1 * a1) * psi.sin();
    let big_h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * (2.0 * psi).cos()
        - 6.0 * a3 * (4.0 * psi).cos();
    let ogd = og / d;
    let f3 = 1.0 + 4.0 * (-1.65e5 * (1.0 - sigma).powi(2)).exp();
    let h0p = h0 / (1.0 - ogd);
    let sigmap = ((sigma - ogd) / (1.0 - ogd)).max(1e-6);
    let gamma = PI.sqrt() * f3 * (r_max + 2.0 * m / big_h * (big_a * big_a + big_b * big_b).sqrt())
        / (2.0 * d * (1.0 - ogd) * (h0p * sigmap).sqrt());
    let cp = 0.5 * (0.87 * (-gamma).exp() - 4.0 * (-0.187 * gamma).exp() + 3.0);
    let f1 = 0.5 * (1.0 + (20.0 * (sigma - 0.7)).tanh());
    let f2 = 0.5 * (1.0 - (PI * sigma).cos())
        - 1.5 * (1.0 - (-5.0 * (1.0 - sigma)).exp()) * (PI * sigma).sin().powi(2);
    let rd = bilge_radius(beam, d, sigma) / d;
    (r_max / d).powi(2)
        * cp
        * ((1.0 - f1 * rd) * (1.0 - ogd - f1 * rd) + f2 * (h0 - f1 * rd).powi(2))
}

/// Eddy making B_E (N·m·s/rad): Σ (4/3π) ρ d⁴ ω φa C_R dx over the sections (sections of
/// almost no area or breadth are skipped), times the speed reduction (0.04 ωL/U)²/(1 +
/// (0.04 ωL/U)²) (ITTC §2.2.4; 1 at rest).
pub fn eddy(form: &HullForm, w: &Water, omega: f64, phi_a: f64, speed: f64) -> f64 {
    let a_max = form.sections.iter().map(|s| s.area).fold(0.0, f64::max);
    let mut b0 = 0.0;
    for s in &form.sections {
        if s.area <= 1e-3 * a_max || s.beam <= 0.0 || s.draft <= 0.0 {
            continue;
        }
        // The local G depth is OG at midships; under trim the section's own waterline is
        // within the trim's few centimetres of it for a ship-like form.
        let cr = eddy_cr(s.beam, s.draft, s.area, form.og).max(0.0);
        b0 += 4.0 / (3.0 * PI) * w.rho * s.draft.powi(4) * omega * phi_a * cr * s.dx;
    }
    b0 * eddy_speed_factor(omega, speed, form.lpp)
}

/// The eddy-making speed reduction (Ikeda, ITTC §2.2.4): K²/(1 + K²), K = 0.04 ωL/U; 1 at U = 0.
pub fn eddy_speed_factor(omega: f64, speed: f64, lpp: f64) -> f64 {
    if speed <= 0.0 {
        return 1.0;
    }
    let k = 0.04 * omega * lpp / speed;
    k * k / (1.0 + k * k)
}

/// The lift coefficient's κ of Ikeda's hull lift (ITTC §2.2.2): 0 for CM ≤ 0.92, 0.1 up to
/// 0.97, 0.3 above.
pub fn lift_kappa(cm: f64) -> f64 {
    if cm <= 0.92 {
        0.0
    } else if cm <= 0.97 {
        0.1
    } else {
        0.3
    }
}

/// Hull lift B_L (ITTC §2.2.2): ½ ρ S_L U k_N l_o l_R [1 − 1.4 OG/l_R + 0.7 OG²/(l_o l_R)],
/// S_L = L d, k_N = 2π d/L + κ (4.1 B/L − 0.045), l_o = 0.3 d, l_R = 0.5 d.
pub fn lift(form: &HullForm, w: &Water, speed: f64) -> f64 {
    let (l, d, b, og) = (form.lpp, form.draft, form.beam, form.og);
    let kn = 2.0 * PI * d / l + lift_kappa(form.cm) * (4.1 * b / l - 0.045);
    let (lo, lr) = (0.3 * d, 0.5 * d);
    0.5 * w.rho * l * d * speed * kn * lo * lr * (1.0 - 1.4 * og / lr + 0.7 * og * og / (lo * lr))
}

/// The midship section's numbers the bilge-keel formulas read: (H0, σ, R, r_b) with r_b the
/// distance (m) from G to the keel (given, or the procedure's r_b = d √((H0 − 0.293 R/d)² +
/// (1 − OG/d − 0.293 R/d)²), the 45° point of the bilge circle; 0.293 = 1 − 1/√2).
fn keel_geometry(form: &HullForm, keels: &BilgeKeels) -> (f64, f64, f64, f64) {
    let (b, d) = (form.beam, form.draft);
    let h0 = b / (2.0 * d);
    let sigma = form.cm;
    let r = bilge_radius(b, d, sigma);
    let k = 1.0 - FRAC_1_SQRT_2;
    let rb = keels.distance_from_roll_axis_m.unwrap_or_else(|| {
        d * ((h0 - k * r / d).powi(2) + (1.0 - form.og / d - k * r / d).powi(2)).sqrt()
    });
    (h0, sigma, r, rb)
}

/// The bilge keels' velocity factor f = 1 + 0.3 exp(−160(1 − σ)) (ITTC §2.2.5.1).
pub fn keel_velocity_factor(sigma: f64) -> f64 {
    1.0 + 0.3 * (-160.0 * (1.0 - sigma)).exp()
}

/// Bilge keels' normal force B_BKN (N·m·s/rad), both keels: (8/3π) ρ r_b³ ω φa b f² C_D L_BK,
/// C_D = 22.5 b/(π r_b φa f) + 2.4 (ITTC §2.2.5.1).
pub fn bilge_keel_normal(
    form: &HullForm,
    keels: &BilgeKeels,
    w: &Water,
    omega: f64,
    phi_a: f64,
) -> f64 {
    let (_, sigma, _, rb) = keel_geometry(form, keels);
    let f = keel_velocity_factor(sigma);
    let b = keels.breadth_m;
    let cd = 22.5 * b / (PI * rb * phi_a * f) + 2.4;
    8.0 / (3.0 * PI) * w.rho * rb.powi(3) * omega * phi_a * b * f * f * cd * keels.length_m
}

/// The hull-pressure integral I = −A C_p⁻ + B C_p⁺ of the bilge keels (ITTC §2.2.5.1) and the
/// numbers behind it, for the test worked by hand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeelPressure {
    /// Length of the negative-pressure region along the hull, S0 = 0.3π f r_b φa + 1.95 b (m).
    pub s0: f64,
    /// The integral's A (of the negative pressure).
    pub a: f64,
    /// The integral's B (of the positive pressure).
    pub b: f64,
    /// C_p⁻ = −22.5 b/(π f r_b φa) − 1.2.
    pub cp_minus: f64,
    /// C_p⁺ = 1.2.
    pub cp_plus: f64,
}

/// The hull-pressure terms of the bilge keels at amplitude `phi_a` (ITTC §2.2.5.1):
/// m1 = R/d, m2 = OG/d, m3 = 1 − m1 − m2, m4 = H0 − m1,
/// m5 = (0.414 H0 + 0.0651 m1² − (0.382 H0 + 0.0106) m1)/((H0 − 0.215 m1)(1 − 0.215 m1)),
/// m6 = (0.414 H0 + 0.0651 m1² − (0.382 + 0.0106 H0) m1)/((H0 − 0.215 m1)(1 − 0.215 m1)),
/// m7 = S0/d − 0.25π m1 and m8 = m7 + 0.414 m1 when S0 > 0.25π R, else m7 = 0 and
/// m8 = 1.414 m1 (1 − cos(S0/R)); A = (m3 + m4) m8 − m7²,
/// B = m4³/(3(H0 − 0.215 m1)) + (1 − m1)²(2 m3 − m2)/(6(1 − 0.215 m1)) + m1(m3 m5 + m4 m6).
pub fn keel_pressure(form: &HullForm, keels: &BilgeKeels, phi_a: f64) -> KeelPressure {
    let (h0, sigma, r, rb) = keel_geometry(form, keels);
    let d = form.draft;
    let f = keel_velocity_factor(sigma);
    let bk = keels.breadth_m;
    let s0 = 0.3 * PI * f * rb * phi_a + 1.95 * bk;
    let m1 = r / d;
    let m2 = form.og / d;
    let m3 = 1.0 - m1 - m2;
    let m4 = h0 - m1;
    let den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
    let m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
    let m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
    let (m7, m8) = if s0 > 0.25 * PI * r {
        let m7 = s0 / d - 0.25 * PI * m1;
        (m7, m7 + 0.414 * m1)
    } else {
        (0.0, 1.414 * m1 * (1.0 - (s0 / r).cos()))
    };
    let a = (m3 + m4) * m8 - m7 * m7;
    let b = m4.powi(3) / (3.0 * (h0 - 0.215 * m1))
        + (1.0 - m1).powi(2) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
        + m1 * (m3 * m5 + m4 * m6);
    KeelPressure {
        s0,
        a,
        b,
        cp_minus: -22.5 * bk / (PI * f * rb * phi_a) - 1.2,
        cp_plus: 1.2,
    }
}

/// Bilge keels' hull pressure B_BKH (N·m·s/rad), both keels: (4/3π) ρ r_b² ω φa d² f² I L_BK
/// with I = −A C_p⁻ + B C_p⁺ ([`keel_pressure`]; ITTC §2.2.5.1).
pub fn bilge_keel_hull_pressure(
    form: &HullForm,
    keels: &BilgeKeels,
    w: &Water,
    omega: f64,
    phi_a: f64,
) -> f64 {
    let (_, sigma, _, rb) = keel_geometry(form, keels);
    let f = keel_velocity_factor(sigma);
    let p = keel_pressure(form, keels, phi_a);
    let i = -p.a * p.cp_minus + p.b * p.cp_plus;
    4.0 / (3.0 * PI)
        * w.rho
        * rb
        * rb
        * omega
        * phi_a
        * form.draft.powi(2)
        * f
        * f
        * i
        * keels.length_m
}

/// All components at (ω rad/s, φa rad, U m/s).
pub fn components(
    form: &HullForm,
    keels: Option<&BilgeKeels>,
    w: &Water,
    omega: f64,
    phi_a: f64,
    speed: f64,
) -> Components {
    let (bkn, bkh) = match keels {
        Some(k) if k.length_m > 0.0 && k.breadth_m > 0.0 => (
            bilge_keel_normal(form, k, w, omega, phi_a),
            bilge_keel_hull_pressure(form, k, w, omega, phi_a),
        ),
        _ => (0.0, 0.0),
    };
    Components {
        friction: friction(form, w, omega, phi_a, speed),
        wave: wave(form, w, omega, speed),
        eddy: eddy(form, w, omega, phi_a, speed),
        lift: lift(form, w, speed),
        bilge_keel_normal: bkn,
        bilge_keel_hull_pressure: bkh,
    }
}

/// The estimate reduced to the model's coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// α = B_1/(2 I'x) (1/s).
    pub alpha_per_s: f64,
    /// β = B_2/I'x (1/rad).
    pub beta_per_rad: f64,
    /// B_1, the linear coefficient (N·m·s/rad).
    pub b1_n_m_s: f64,
    /// B_2, the quadratic coefficient (N·m·s²/rad²).
    pub b2_n_m_s2: f64,
    /// The reference frequency, the natural roll frequency √(g GM)/kxx (rad/s).
    pub omega_rad_s: f64,
    /// Ship speed (m/s).
    pub speed_m_s: f64,
    /// The amplitudes fitted over (deg).
    pub amplitudes_deg: Vec<f64>,
    /// The amplitude the components are given at (deg).
    pub reference_amplitude_deg: f64,
    /// The components at the reference frequency and amplitude (N·m·s/rad).
    pub components: Components,
    /// What was assumed or lies outside the method's range.
    pub notes: Vec<String>,
}

/// Ikeda's estimate for `ship` at speed `speed` (m/s) with optional bilge keels, reduced to
/// α and β at the natural roll frequency over [`FIT_AMPLITUDES_DEG`] (ITTC §3.2–3.3).
pub fn estimate(ship: &Ship, keels: Option<&BilgeKeels>, speed: f64) -> Result<Estimate> {
    let (pose, table) = hydrostatics(ship)?;
    let form = hull_form_at(ship, &pose, &table);
    let gm = table.gmt_m;
    if gm <= 0.0 || ship.kxx <= 0.0 {
        return Err(Error::field(
            "loading.kg_m",
            format!("{:.3}", ship.kg),
            format!(
                "gives GM {gm:.3} m: the roll damping from the hull form (Ikeda) needs a positive GM for the natural roll frequency; give damping.alpha_per_s and damping.beta_per_rad"
            ),
        ));
    }
    let omega = (ship.g * gm).sqrt() / ship.kxx;
    let water = Water {
        rho: ship.rho,
        g: ship.g,
        nu: SEA_WATER_NU,
    };
    estimate_on(
        &form,
        keels,
        &water,
        omega,
        speed,
        ship.mass * ship.kxx * ship.kxx,
    )
}

/// [`estimate`] on a given form at a given reference frequency `omega` (rad/s) and roll
/// inertia `ixx` = I'x (kg·m², added inertia included).
pub fn estimate_on(
    form: &HullForm,
    keels: Option<&BilgeKeels>,
    water: &Water,
    omega: f64,
    speed: f64,
    ixx: f64,
) -> Result<Estimate> {
    let speed = speed.max(0.0);
    // Least squares of B_e(φa) = B_1 + B_2 x, x = (8/3π) ω φa, over the fit amplitudes.
    let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
    let n = FIT_AMPLITUDES_DEG.len() as f64;
    for a in FIT_AMPLITUDES_DEG {
        let phi = a.to_radians();
        let x = 8.0 / (3.0 * PI) * omega * phi;
        let y = components(form, keels, water, omega, phi, speed).total();
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    let mut b2 = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let mut b1 = (sy - b2 * sx) / n;
    if b2 < 0.0 {
        b2 = 0.0;
        b1 = sy / n;
    }
    if b1 < 0.0 {
        b1 = 0.0;
        b2 = sxy / sxx;
    }
    let comps = components(
        form,
        keels,
        water,
        omega,
        REFERENCE_AMPLITUDE_DEG.to_radians(),
        speed,
    );
    if !(b1.is_finite() && b2.is_finite()) {
        return Err(Error::HullGeometry {
            name: "the hull".into(),
            reason: "the roll damping from the hull form (Ikeda) is not a number for this form: give damping.alpha_per_s and damping.beta_per_rad".into(),
        });
    }
    let mut notes = Vec::new();
    let bd = form.beam / form.draft;
    let ogd = form.og / form.draft;
    let omega_hat = omega * (form.beam / (2.0 * water.g)).sqrt();
    let mut out = Vec::new();
    if !(2.5..=4.5).contains(&bd) {
        out.push(format!("B/d {bd:.2} (2.5–4.5)"));
    }
    if !(0.5..=0.85).contains(&form.cb) {
        out.push(format!("CB {:.3} (0.5–0.85)", form.cb));
    }
    if !(0.9..=0.99).contains(&form.cm) {
        out.push(format!("CM {:.3} (0.9–0.99)", form.cm));
    }
    if !(-1.5..=0.2).contains(&ogd) {
        out.push(format!("OG/d {ogd:.2} (−1.5–0.2)"));
    }
    if omega_hat > 1.0 {
        out.push(format!("ω̂ {omega_hat:.2} (≤ 1)"));
    }
    if !out.is_empty() {
        notes.push(format!(
            "the wave-making part B_W0 (Kawahara, Maekawa and Ikeda 2011) is extrapolated: {} outside its range",
            out.join(", ")
        ));
    }
    Ok(Estimate {
        alpha_per_s: b1 / (2.0 * ixx),
        beta_per_rad: b2 / ixx,
        b1_n_m_s: b1,
        b2_n_m_s2: b2,
        omega_rad_s: omega,
        speed_m_s: speed,
        amplitudes_deg: FIT_AMPLITUDES_DEG.to_vec(),
        reference_amplitude_deg: REFERENCE_AMPLITUDE_DEG,
        components: comps,
        notes,
    })
}

/// Where a damping coefficient comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Source {
    /// The scenario's `damping` (a decay fit's α and β are given this way).
    #[serde(rename = "given")]
    Given,
    /// The hull file's particulars (the built-in DTMB 5415: the paper's).
    #[serde(rename = "hull file")]
    HullFile,
    /// Ikeda's estimate from the hull form ([`estimate`]).
    #[serde(rename = "ikeda")]
    Ikeda,
    /// α and β from different sources (each named in the note).
    #[serde(rename = "mixed")]
    Mixed,
    /// Zero: Ikeda's estimate could not be made (the note says why).
    #[serde(rename = "none")]
    None,
}

impl Source {
    fn words(self) -> &'static str {
        match self {
            Source::Given => "as given",
            Source::HullFile => "from the hull file",
            Source::Ikeda => "from the hull form (Ikeda)",
            Source::Mixed => "mixed",
            Source::None => "none",
        }
    }
}

/// The roll damping a scenario asks for: each coefficient given, from the hull file, or
/// (absent) from Ikeda's estimate, made once when first asked for.
#[derive(Clone, Debug)]
pub struct RollDamping {
    alpha: Option<(f64, Source)>,
    beta: Option<(f64, Source)>,
    keels: Option<BilgeKeels>,
    used: std::sync::Arc<std::sync::OnceLock<DampingUsed>>,
}

/// The roll damping used (what the outputs' `damping` reports).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DampingUsed {
    /// Linear roll damping α (1/s).
    pub alpha_per_s: f64,
    /// Quadratic roll damping β (1/rad).
    pub beta_per_rad: f64,
    /// Where they come from.
    pub source: Source,
    /// Ikeda's estimate when one was made, with its components at the reference frequency
    /// and amplitude.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ikeda: Option<Estimate>,
    /// One line for the output's notes.
    pub note: String,
}

impl RollDamping {
    /// α and β, each with its source when known, and the bilge keels for an estimate.
    pub fn new(
        alpha: Option<(f64, Source)>,
        beta: Option<(f64, Source)>,
        keels: Option<BilgeKeels>,
    ) -> RollDamping {
        RollDamping {
            alpha,
            beta,
            keels,
            used: Default::default(),
        }
    }

    /// Fixed coefficients (a caller that builds its inputs by hand).
    pub fn fixed(alpha: f64, beta: f64) -> RollDamping {
        RollDamping::new(
            Some((alpha, Source::Given)),
            Some((beta, Source::Given)),
            None,
        )
    }

    /// True when both coefficients are given by the user and both are zero.
    pub fn zero_by_choice(&self) -> bool {
        matches!(
            (self.alpha, self.beta),
            (Some((a, Source::Given)), Some((b, Source::Given))) if a == 0.0 && b == 0.0
        )
    }

    /// The damping used for `ship` at speed `speed` (m/s): Ikeda's estimate fills what is
    /// neither given nor in the hull file; when it cannot be made the missing coefficient is
    /// 0 and the note says why.
    pub fn resolve(&self, ship: &Ship, speed: f64) -> DampingUsed {
        self.used.get_or_init(|| self.compute(ship, speed)).clone()
    }

    fn compute(&self, ship: &Ship, speed: f64) -> DampingUsed {
        let (mut ikeda, mut why) = (None, None);
        if self.alpha.is_none() || self.beta.is_none() {
            match estimate(ship, self.keels.as_ref(), speed) {
                Ok(e) => ikeda = Some(e),
                Err(e) => why = Some(e.to_string()),
            }
        }
        let fill = |c: Option<(f64, Source)>, from: fn(&Estimate) -> f64| match c {
            Some(c) => c,
            None => match &ikeda {
                Some(e) => (from(e), Source::Ikeda),
                None => (0.0, Source::None),
            },
        };
        let (alpha, sa) = fill(self.alpha, |e| e.alpha_per_s);
        let (beta, sb) = fill(self.beta, |e| e.beta_per_rad);
        let source = if sa == sb { sa } else { Source::Mixed };
        let mut note = format!(
            "roll damping α = {alpha:.5} 1/s ({}), β = {beta:.4} 1/rad ({})",
            sa.words(),
            sb.words()
        );
        if let Some(e) = &ikeda {
            note.push_str(&format!(
                "; Ikeda's component method (ITTC 7.5-02-07-04.5) at the natural roll frequency {:.4} rad/s and {:.2} m/s, fitted over roll amplitudes {}–{}°; give damping.alpha_per_s and damping.beta_per_rad to override",
                e.omega_rad_s,
                e.speed_m_s,
                FIT_AMPLITUDES_DEG[0],
                FIT_AMPLITUDES_DEG[FIT_AMPLITUDES_DEG.len() - 1]
            ));
            for n in &e.notes {
                note.push_str("; ");
                note.push_str(n);
            }
        }
        if let Some(w) = why {
            note.push_str(&format!("; NO ROLL DAMPING from the hull form: {w}"));
        }
        if self.zero_by_choice() {
            note.push_str("; zero as given: the roll is undamped");
        }
        DampingUsed {
            alpha_per_s: alpha,
            beta_per_rad: beta,
            source,
            ikeda,
            note,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lewis_of_a_circle_and_a_box_section() {
        let (a1, a3, m) = lewis(2.0, 1.0, PI / 4.0);
        assert!(a1.abs() < 1e-12 && a3.abs() < 1e-12 && (m - 1.0).abs() < 1e-12);
        // Lewis reproduces the breadth and draught: B/2 = M(1 + a1 + a3), d = M(1 − a1 + a3).
        let (a1, a3, m) = lewis(20.0, 7.0, 0.98);
        assert!((m * (1.0 + a1 + a3) - 10.0).abs() < 1e-9);
        assert!((m * (1.0 - a1 + a3) - 7.0).abs() < 1e-9);
    }

    #[test]
    fn speed_factors_are_one_at_rest() {
        assert!((wave_speed_factor(0.5, 0.0, 6.0, 9.81) - 1.0).abs() < 1e-3);
        assert_eq!(eddy_speed_factor(0.5, 0.0, 140.0), 1.0);
        assert!(eddy_speed_factor(0.5, 10.0, 140.0) < 0.2);
    }
}
