//! Hydrodynamic coefficients of the hull for the time-domain model and the frequency domain:
//! sectional 2D added mass and damping by Frank's close-fit source method (`section2d`),
//! strip theory of Salvesen, Tuck & Faltinsen with the forward-speed terms (`strip`), panel-
//! code results in WAMIT format (`wamit`), and the linear surge/heave/pitch RAOs (`rao`).
//!
//! # Conventions (what every [`Coefficients`] holds)
//! - Degrees of freedom in the Earth-fixed seakeeping frame that advances with the ship at
//!   its mean speed: surge x forward; heave Z positive DOWN; pitch θ positive BOW UP (right-
//!   handed x forward, y starboard, z down). Moments about the centre of gravity G; x is
//!   measured forward from G. Against the usual seakeeping axes (heave up, pitch bow down)
//!   both heave and pitch change sign, so A35, A53, B35, B53 keep their usual sign and the
//!   heave and pitch exciting forces change theirs.
//! - Added mass A11, A33 in kg, A35 and A53 in kg·m, A55 in kg·m²; damping B11, B33 in N·s/m,
//!   B35, B53 in N·s, B55 in N·m·s; all at the encounter frequency ω_e = |ω − k U cos μ|.
//!   A35 is the heave force per unit pitch acceleration, A53 the pitch moment per unit heave
//!   acceleration.
//! - Excitation: complex amplitudes per metre of wave amplitude, referred to the wave phase at
//!   G. With the incident wave ζ(X, t) = a cos(k X cos μ − ω t) (μ = π head sea, μ = 0
//!   following sea, X the Earth coordinate along the course, k = ω²/g) and
//!   ψ_G(t) = k X_G(t) cos μ − ω t the wave phase at G, a force component is
//!   F_j(t) = a · Re(f_j e^{iψ_G(t)}): surge f1 (N/m), heave f3 (N/m, positive down), pitch f5
//!   (N·m/m, positive bow up). So a real positive f3 pushes the ship down when the crest is at
//!   G. The Froude–Krylov part (`f*_fk`, the linear incident-wave pressure on the mean wetted
//!   hull) and the diffraction part (`f*_diff`) are given separately; the time domain computes
//!   the nonlinear Froude–Krylov force itself and adds only `f*_diff`. This holds at any speed
//!   and for ω_e of either sign (waves overtaking a ship in following seas).
//!
//! # What is where
//! - [`special`]: E1 of complex argument; [`section2d`]: the 2D heave problem of a section
//!   (with the zero- and infinite-frequency limits); [`cut`]: sections cut from the mesh;
//!   [`strip`]: the strip model and its cache; [`wamit`]: reading, writing and converting
//!   WAMIT .1/.3 files; [`rao`]: the linear frequency-domain RAOs.
//! - Lewis forms are not used: the close-fit method handles any section shape a mesh cut
//!   gives, including bulbs, submerged pieces and demi-hulls; what it cannot handle (open
//!   meshes, separate submerged loops) is refused with the station named.
//!
//! Depends on: `hull`, `hydrostatics`, `pressure`, `ship`, `work_count` (the quadrature
//! points), nalgebra.

pub mod cut;
pub mod rao;
pub mod section2d;
pub mod special;
pub mod strip;
pub mod wamit;

pub use rao::{rao, roll_rao, stiffness, Rao, RollRao, Stiffness};
pub use strip::{StripCost, StripModel, StripOptions};

use crate::fast_math::sin_cos_reduced;
use crate::pressure::{for_each_wetted, BodyMesh, Pose, StillWater, Workspace};
use crate::ship::Ship;
use crate::Result;
use nalgebra::{Complex, Vector3};
use serde::Serialize;

/// Coefficients of the surge/heave/pitch equations at one wave frequency, speed and heading,
/// in the conventions of the module docs.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Coefficients {
    /// Wave frequency ω (rad/s).
    pub omega: f64,
    /// Encounter frequency |ω − k U cos μ| (rad/s) at which A and B are evaluated.
    pub omega_e: f64,
    /// Surge added mass (kg).
    pub a11: f64,
    /// Heave added mass (kg).
    pub a33: f64,
    /// Heave force per pitch acceleration (kg·m).
    pub a35: f64,
    /// Pitch moment per heave acceleration (kg·m).
    pub a53: f64,
    /// Added pitch inertia (kg·m²).
    pub a55: f64,
    /// Surge damping (N·s/m).
    pub b11: f64,
    /// Heave damping (N·s/m).
    pub b33: f64,
    /// Heave force per pitch rate (N·s).
    pub b35: f64,
    /// Pitch moment per heave velocity (N·s).
    pub b53: f64,
    /// Pitch damping (N·m·s).
    pub b55: f64,
    /// Froude–Krylov surge force per metre of wave amplitude (N/m).
    #[serde(serialize_with = "ser_complex")]
    pub f1_fk: Complex<f64>,
    /// Froude–Krylov heave force (N/m, positive down).
    #[serde(serialize_with = "ser_complex")]
    pub f3_fk: Complex<f64>,
    /// Froude–Krylov pitch moment about G (N·m/m, positive bow up).
    #[serde(serialize_with = "ser_complex")]
    pub f5_fk: Complex<f64>,
    /// Diffraction surge force (N/m).
    #[serde(serialize_with = "ser_complex")]
    pub f1_diff: Complex<f64>,
    /// Diffraction heave force (N/m, positive down).
    #[serde(serialize_with = "ser_complex")]
    pub f3_diff: Complex<f64>,
    /// Diffraction pitch moment about G (N·m/m, positive bow up).
    #[serde(serialize_with = "ser_complex")]
    pub f5_diff: Complex<f64>,
    /// How they were obtained (method, discretisation, cost, estimates used).
    pub method: String,
}

fn ser_complex<S: serde::Serializer>(
    c: &Complex<f64>,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    [c.re, c.im].serialize(s)
}

impl Coefficients {
    /// Total exciting force (Froude–Krylov + diffraction): [surge, heave, pitch].
    pub fn excitation(&self) -> [Complex<f64>; 3] {
        [
            self.f1_fk + self.f1_diff,
            self.f3_fk + self.f3_diff,
            self.f5_fk + self.f5_diff,
        ]
    }
}

/// Linear Froude–Krylov force and moment per metre of wave amplitude: the incident-wave
/// pressure ρ g e^{−kZ} e^{ik(X − X_G) cos μ} (Z depth) integrated over the wetted mesh at
/// `pose`, in our conventions: [surge (N/m), heave down (N/m), pitch bow up about G (N·m/m)].
/// Quadrature: a 7-point degree-5 rule on every wetted piece, split until k·size ≤ 0.5.
pub fn froude_krylov(
    body: &BodyMesh,
    pose: &Pose,
    rho: f64,
    g: f64,
    k: f64,
    cos_mu: f64,
) -> [Complex<f64>; 3] {
    let mut ws = Workspace::default();
    let gp = pose.g_earth();
    let mut f = [Complex::new(0.0, 0.0); 3];
    let mut points = 0u64;
    for_each_wetted(body, pose, &StillWater, &mut ws, |t| {
        points += fk_triangle(
            &[t[0] - gp, t[1] - gp, t[2] - gp],
            gp.z,
            k,
            cos_mu,
            0,
            &mut f,
        );
    });
    crate::work_count::add_fk_points(points);
    let s = rho * g;
    [f[0] * s, f[1] * s, f[2] * s]
}

/// Dunavant's 7-point rule: (barycentric a, b, weight).
const DUNAVANT7: [(f64, f64, f64); 3] = [
    (1.0 / 3.0, 1.0 / 3.0, 0.225),
    (
        0.059_715_871_789_770,
        0.470_142_064_105_115,
        0.132_394_152_788_506,
    ),
    (
        0.797_426_985_353_087,
        0.101_286_507_323_456,
        0.125_939_180_544_827,
    ),
];

/// Split the piece `r` into four by its edges' midpoints while k·size > 0.5 (up to
/// [`FK_MAX_DEPTH`] levels below `depth`), and call `leaf` on each undivided piece, in the
/// same order at every call: the subdivision both Froude–Krylov integrands share. Gives the
/// quadrature points used ([`FK_POINTS_PER_PIECE`] a piece).
fn fk_pieces(
    r: &[Vector3<f64>; 3],
    k: f64,
    depth: u32,
    leaf: &mut impl FnMut(&[Vector3<f64>; 3]),
) -> u64 {
    let size = fk_piece_size(r);
    if k * size > 0.5 && depth < FK_MAX_DEPTH {
        let m = [
            (r[0] + r[1]) * 0.5,
            (r[1] + r[2]) * 0.5,
            (r[2] + r[0]) * 0.5,
        ];
        let mut points = 0;
        for t in [
            [r[0], m[0], m[2]],
            [m[0], r[1], m[1]],
            [m[2], m[1], r[2]],
            [m[0], m[1], m[2]],
        ] {
            points += fk_pieces(&t, k, depth + 1, leaf);
        }
        return points;
    }
    leaf(r);
    FK_POINTS_PER_PIECE
}

/// Dunavant's 7-point rule on the piece `r`: `point(p, w)` at each quadrature point `p` with
/// its weight `w` (of unit total), in the rule's order.
#[inline]
fn dunavant7(r: &[Vector3<f64>; 3], mut point: impl FnMut(Vector3<f64>, f64)) {
    let mut at = |l: [f64; 3], w: f64| point(r[0] * l[0] + r[1] * l[1] + r[2] * l[2], w);
    for (q, &(a, b, w)) in DUNAVANT7.iter().enumerate() {
        if q == 0 {
            at([a, a, a], w);
        } else {
            at([a, b, b], w);
            at([b, a, b], w);
            at([b, b, a], w);
        }
    }
}

/// One piece of [`froude_krylov`] (head and following seas): accumulates −∫ p n dS (x, z)
/// and the pitch moment −∫ p (r × n)_y dS into `out` (per unit ρ g), r from G; subdivided by
/// [`fk_pieces`].
fn fk_triangle(
    r: &[Vector3<f64>; 3],
    zg: f64,
    k: f64,
    cos_mu: f64,
    depth: u32,
    out: &mut [Complex<f64>; 3],
) -> u64 {
    fk_pieces(r, k, depth, &mut |r| {
        let s = (r[1] - r[0]).cross(&(r[2] - r[0])) * 0.5; // area × outward normal
        let mut acc = Complex::new(0.0, 0.0);
        let mut acc_r = [Complex::new(0.0, 0.0); 3];
        dunavant7(r, |p, w| {
            let depth_z = p.z + zg;
            // The phase by the reduced polynomial sin/cos (within 2 ulp of std's): std's
            // `sin_cos` was the largest part of a sea command's set-up (perf), which evaluates
            // this integral at every frequency of the diffraction grid.
            let (sin, cos) = sin_cos_reduced(k * p.x * cos_mu);
            let mag = w * (-k * depth_z).exp();
            let v = Complex::new(mag * cos, mag * sin);
            acc += v;
            acc_r[0] += v * p.x;
            acc_r[1] += v * p.y;
            acc_r[2] += v * p.z;
        });
        // F = −∫ p n dS ; M = −∫ p (r × n) dS, y component: z n_x − x n_z.
        out[0] -= acc * s.x;
        out[1] -= acc * s.z;
        out[2] -= acc_r[2] * s.x - acc_r[0] * s.z;
    })
}

/// [`froude_krylov`] at any heading, with the roll moment: the incident-wave pressure
/// ρ g e^{−kZ} e^{ik((X − X_G) cos μ − Y sin μ)} (Z depth, Y to starboard from G) integrated
/// over the wetted mesh at `pose`: [surge (N/m), heave down (N/m), roll about the body x axis
/// through G (N·m/m, positive starboard down), pitch bow up about G (N·m/m)], per metre of
/// wave amplitude and referred to the wave phase at G. The same quadrature as
/// [`froude_krylov`] (a 7-point rule, pieces split until k·size ≤ 0.5) with the phase by std's
/// `sin_cos`: for oblique headings only (head and following seas keep [`froude_krylov`]).
pub fn froude_krylov_oblique(
    body: &BodyMesh,
    pose: &Pose,
    rho: f64,
    g: f64,
    k: f64,
    heading: f64,
) -> [Complex<f64>; 4] {
    let mut ws = Workspace::default();
    let gp = pose.g_earth();
    let (kx, ky) = (k * heading.cos(), -k * heading.sin());
    let mut f = [Complex::new(0.0, 0.0); 6];
    let mut points = 0u64;
    for_each_wetted(body, pose, &StillWater, &mut ws, |t| {
        points += fk_triangle_oblique(
            &[t[0] - gp, t[1] - gp, t[2] - gp],
            gp.z,
            k,
            (kx, ky),
            0,
            &mut f,
        );
    });
    crate::work_count::add_fk_points(points);
    let s = rho * g;
    // Roll about the body x axis: the Earth moment's x and z parts at the pose's trim.
    let (st, ct) = pose.trim.sin_cos();
    [f[0] * s, f[2] * s, (f[3] * ct - f[5] * st) * s, f[4] * s]
}

/// One piece of [`froude_krylov_oblique`]: accumulates −∫ p n dS (x, y, z) and −∫ p (r × n) dS
/// (x, y, z) into `out` (per unit ρ g), r from G; subdivided by [`fk_pieces`].
fn fk_triangle_oblique(
    r: &[Vector3<f64>; 3],
    zg: f64,
    k: f64,
    (kx, ky): (f64, f64),
    depth: u32,
    out: &mut [Complex<f64>; 6],
) -> u64 {
    fk_pieces(r, k, depth, &mut |r| {
        let s = (r[1] - r[0]).cross(&(r[2] - r[0])) * 0.5; // area × outward normal
        let mut acc = Complex::new(0.0, 0.0);
        let mut acc_r = [Complex::new(0.0, 0.0); 3];
        dunavant7(r, |p, w| {
            let (sin, cos) = (kx * p.x + ky * p.y).sin_cos();
            let mag = w * (-k * (p.z + zg)).exp();
            let v = Complex::new(mag * cos, mag * sin);
            acc += v;
            acc_r[0] += v * p.x;
            acc_r[1] += v * p.y;
            acc_r[2] += v * p.z;
        });
        // F = −∫ p n dS ; M = −∫ p (r × n) dS with r × n = (y n_z − z n_y, z n_x − x n_z,
        // x n_y − y n_x).
        out[0] -= acc * s.x;
        out[1] -= acc * s.y;
        out[2] -= acc * s.z;
        out[3] -= acc_r[1] * s.z - acc_r[2] * s.y;
        out[4] -= acc_r[2] * s.x - acc_r[0] * s.z;
        out[5] -= acc_r[0] * s.y - acc_r[1] * s.x;
    })
}

/// Deepest subdivision of a Froude–Krylov piece (each level halves its edges).
pub const FK_MAX_DEPTH: u32 = 6;
/// Quadrature points of one undivided Froude–Krylov piece (Dunavant's 7-point rule).
pub const FK_POINTS_PER_PIECE: u64 = 7;

/// The size of a Froude–Krylov piece: its longest edge (m).
fn fk_piece_size(r: &[Vector3<f64>; 3]) -> f64 {
    (r[1] - r[0])
        .norm()
        .max((r[2] - r[1]).norm())
        .max((r[0] - r[2]).norm())
}

/// The sizes (longest edges, m) of the wetted pieces of `body` at `pose` in still water,
/// sorted: what [`fk_points_at`] counts the Froude–Krylov quadrature from, without
/// evaluating it (one pass over the mesh, a pressure integral's work).
pub fn fk_piece_sizes(body: &BodyMesh, pose: &Pose) -> Vec<f64> {
    let mut ws = Workspace::default();
    let mut sizes = Vec::new();
    for_each_wetted(body, pose, &StillWater, &mut ws, |t| {
        sizes.push(fk_piece_size(t));
    });
    sizes.sort_by(f64::total_cmp);
    sizes
}

/// Quadrature points [`froude_krylov`] evaluates at wave number `k` (rad/m) on wetted
/// pieces of the (sorted) `sizes`: a piece is halved until k·size ≤ 0.5, at most
/// [`FK_MAX_DEPTH`] times, so one of size s takes 7·4^d points, d = ⌈log₂(2ks)⌉ clamped to
/// [0, 6]. Exact (not a fit): the same rule the integral follows, counted by binary search.
pub fn fk_points_at(sizes: &[f64], k: f64) -> f64 {
    let mut points = 0.0;
    let mut below = 0; // pieces counted so far (all of size ≤ the last bound)
    for d in 0..=FK_MAX_DEPTH {
        // Pieces that stop at depth d: k·s/2^d ≤ 0.5 (every piece at the deepest level).
        let upto = if d == FK_MAX_DEPTH {
            sizes.len()
        } else {
            let halving = f64::from(1u32 << d);
            sizes.partition_point(|&s| k * (s / halving) <= 0.5)
        };
        let n = upto.saturating_sub(below);
        points += n as f64 * (FK_POINTS_PER_PIECE as f64) * 4f64.powi(d as i32);
        below = below.max(upto);
    }
    points
}

/// The ship at its equilibrium as strip theory and the RAOs see it.
pub(crate) fn equilibrium(ship: &Ship) -> Result<Pose> {
    Ok(crate::hydrostatics::hydrostatics(ship)?.0)
}
