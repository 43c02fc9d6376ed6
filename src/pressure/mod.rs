//! The one pressure integral: place the hull's panels in the Earth frame at a pose, clip each
//! against the free surface (still water or a wave), and integrate the pressure over the wetted
//! pieces. It gives the hydrostatic and nonlinear Froude–Krylov force and the moment about G
//! (full r × F), and, in still water, the hydrostatic properties (volume, centre of buoyancy,
//! waterplane) by the divergence theorem over the same pieces.
//!
//! Quadrature: edge midpoints of each (clipped) triangle, exact for quadratic integrands, so
//! the hydrostatic force (linear pressure) and moment (pressure × lever arm) are exact on the
//! flat panels, and whole and clipped panels use the same rule (the force stays continuous
//! while a panel is being cut).
//!
//! Frames (`docs/conventions.md`): hull frame x forward from AP, y starboard, z up from the
//! baseline; body frame at G, x forward, y starboard, z down; Earth frame X along the course,
//! Y starboard, Z down from the still water level.
//!
//! Layout: this module holds the pose, the free surfaces, the plain integral
//! ([`pressure_loads`], [`for_each_wetted`]) and the still-water properties ([`immersed`]);
//! [`lean_wave`] holds the fast path in a regular wave ([`wave_loads`]), `lanes` its four-lane
//! arithmetic. The mesh they read,
//! [`BodyMesh`], is built in `hull::body_mesh`.
//! Depends on: `hull` (body mesh, clipping), `waves`, `fast_math` (through `lean_wave` and
//! `lanes`), nalgebra, wide (through `lanes`).

mod lanes;
pub mod lean_wave;

pub use crate::fast_math::{exp_near_zero, sin_cos_near_zero, sin_cos_reduced};
pub use crate::hull::{BodyMesh, EdgeWeights};
pub use lean_wave::wave_loads;

use crate::hull::clip::clip_triangle;
use crate::waves::{stretched_pressure_head, RegularWave};
use lean_wave::WavePoint;
use nalgebra::{Matrix3, Vector3};

/// Position and attitude of the ship: where G is and how it is heeled and trimmed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// Earth X of G (m): the ship's advance plus surge.
    pub x_g: f64,
    /// Earth Z of G (m): depth of G below the still water level (negative when G is above it).
    pub z_g: f64,
    /// Heel φ (rad), positive starboard down.
    pub heel: f64,
    /// Trim θ (rad), positive bow up (the pitch angle).
    pub trim: f64,
}

impl Pose {
    /// Rotation from body to Earth axes, R = R_y(θ) R_x(φ) (z down).
    pub fn rotation(&self) -> Matrix3<f64> {
        let (sp, cp) = self.heel.sin_cos();
        let (st, ct) = self.trim.sin_cos();
        // R_y(θ) · R_x(φ)
        Matrix3::new(ct, st * sp, st * cp, 0.0, cp, -sp, -st, ct * sp, ct * cp)
    }

    /// Earth position of G (m).
    pub fn g_earth(&self) -> Vector3<f64> {
        Vector3::new(self.x_g, 0.0, self.z_g)
    }

    /// Roll moment (N·m) about the body x axis (the roll axis) of a moment in Earth axes
    /// (N·m) acting on the ship at this pose.
    pub fn roll_moment(&self, moment: &Vector3<f64>) -> f64 {
        let (st, ct) = self.trim.sin_cos();
        moment.x * ct - moment.z * st
    }
}

/// The free surface the panels are clipped against.
pub trait FreeSurface {
    /// Depth (m) of Earth point `p` below the instantaneous surface: positive is wet.
    fn depth(&self, p: &Vector3<f64>) -> f64;
    /// Pressure head p/(ρg) (m) at a wetted Earth point `p`.
    fn head(&self, p: &Vector3<f64>) -> f64;
}

/// Calm water: the surface is Z = 0, the pressure hydrostatic.
#[derive(Clone, Copy, Debug, Default)]
pub struct StillWater;

impl FreeSurface for StillWater {
    #[inline(always)]
    fn depth(&self, p: &Vector3<f64>) -> f64 {
        p.z
    }
    #[inline(always)]
    fn head(&self, p: &Vector3<f64>) -> f64 {
        p.z
    }
}

/// A regular wave frozen at time `t` (s).
#[derive(Clone, Copy, Debug)]
pub struct WaveAt<'a> {
    /// The wave.
    pub wave: &'a RegularWave,
    /// Time (s).
    pub t: f64,
}

impl FreeSurface for WaveAt<'_> {
    #[inline(always)]
    fn depth(&self, p: &Vector3<f64>) -> f64 {
        p.z + self.wave.elevation(p.x, p.y, self.t)
    }
    #[inline(always)]
    fn head(&self, p: &Vector3<f64>) -> f64 {
        let zeta = self.wave.elevation(p.x, p.y, self.t);
        stretched_pressure_head(p.z, zeta, self.wave.k)
    }
}

/// A regular wave frozen at time `t` (s) with the pressure hydrostatic below its surface,
/// p = ρ g (Z + ζ): the quasi-static "ship balanced on a wave" of GM-in-waves calculations
/// (no Smith effect), as the paper's Fig. 9 (computed with a hydrostatic code).
#[derive(Clone, Copy, Debug)]
pub struct FrozenWave<'a> {
    /// The wave.
    pub wave: &'a RegularWave,
    /// Time (s).
    pub t: f64,
}

impl FreeSurface for FrozenWave<'_> {
    #[inline(always)]
    fn depth(&self, p: &Vector3<f64>) -> f64 {
        p.z + self.wave.elevation(p.x, p.y, self.t)
    }
    #[inline(always)]
    fn head(&self, p: &Vector3<f64>) -> f64 {
        self.depth(p)
    }
}

/// Reusable scratch space (no allocation per evaluation once sized).
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    earth: Vec<Vector3<f64>>,
    depth: Vec<f64>,
    /// Per vertex, for [`wave_loads`]: the point's wave quantities, and whether they and the
    /// depth are exact (false: above the highest crest, the depth a dry upper bound and the
    /// wave quantities not computed).
    wave_points: Vec<WavePoint>,
    exact: Vec<bool>,
}

/// Place every vertex in the Earth frame and compute its depth below the surface, then call
/// `f` with each wetted (clipped) triangle's Earth corners.
pub fn for_each_wetted<S: FreeSurface>(
    mesh: &BodyMesh,
    pose: &Pose,
    surface: &S,
    ws: &mut Workspace,
    mut f: impl FnMut(&[Vector3<f64>; 3]),
) {
    let r = pose.rotation();
    let g = pose.g_earth();
    ws.earth.clear();
    ws.depth.clear();
    for v in &mesh.vertices {
        let e = g + r * v;
        ws.depth.push(surface.depth(&e));
        ws.earth.push(e);
    }
    for t in &mesh.triangles {
        let (a, b, c) = (t[0] as usize, t[1] as usize, t[2] as usize);
        let h = [ws.depth[a], ws.depth[b], ws.depth[c]];
        if h[0] <= 0.0 && h[1] <= 0.0 && h[2] <= 0.0 {
            continue;
        }
        clip_triangle(&[ws.earth[a], ws.earth[b], ws.earth[c]], h, &mut f);
    }
}

/// Force and moment of the fluid pressure on the wetted hull.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Force (N), Earth axes (Z down: buoyancy is negative Z).
    pub force: Vector3<f64>,
    /// Moment about G (N·m), Earth axes.
    pub moment: Vector3<f64>,
}

/// Integrate the pressure ρ g · head over the wetted surface: F = −∫ p n dS,
/// M_G = −∫ p (r − r_G) × n dS, with the edge-midpoint rule on every wetted piece.
pub fn pressure_loads<S: FreeSurface>(
    mesh: &BodyMesh,
    pose: &Pose,
    surface: &S,
    rho_g: f64,
    ws: &mut Workspace,
) -> Loads {
    let g = pose.g_earth();
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for_each_wetted(mesh, pose, surface, ws, |t| {
        let s = (t[1] - t[0]).cross(&(t[2] - t[0])) * 0.5; // area · n
        let m = [
            (t[0] + t[1]) * 0.5,
            (t[1] + t[2]) * 0.5,
            (t[2] + t[0]) * 0.5,
        ];
        let p = [
            surface.head(&m[0]),
            surface.head(&m[1]),
            surface.head(&m[2]),
        ];
        // ∫ p dS ≈ A/3 Σ p_i ;  ∫ p (r − G) dS ≈ A/3 Σ p_i (m_i − G)
        let ip = (p[0] + p[1] + p[2]) / 3.0;
        let ipr = ((m[0] - g) * p[0] + (m[1] - g) * p[1] + (m[2] - g) * p[2]) / 3.0;
        force -= s * ip;
        moment -= ipr.cross(&s);
    });
    Loads {
        force: force * rho_g,
        moment: moment * rho_g,
    }
}

/// Hydrostatic properties of the part of the hull below the still water plane Z = 0, from
/// the divergence theorem over the wetted pieces (the waterplane lid has Z = 0 and n = −Z, so
/// it drops out of, or is recovered from, each integral). Lengths in Earth axes relative to G
/// unless said.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Immersed {
    /// Displaced volume (m³): ∫ Z n_Z dS.
    pub volume: f64,
    /// Centre of buoyancy (m), Earth axes relative to G horizontally, Earth Z (depth) vertically.
    pub centre: Vector3<f64>,
    /// Waterplane area (m²): ∫ n_Z dS.
    pub waterplane_area: f64,
    /// Centre of flotation (X, Y) relative to G (m).
    pub flotation: [f64; 2],
    /// Second moments of the waterplane about axes through G: [∫Y², ∫X², ∫XY] (m⁴).
    pub waterplane_moments: [f64; 3],
    /// Wetted area (m²).
    pub wetted_area: f64,
}

/// Integrate the hydrostatic properties of the immersed hull in still water at `pose`.
pub fn immersed(mesh: &BodyMesh, pose: &Pose, ws: &mut Workspace) -> Immersed {
    let g = pose.g_earth();
    let mut vol = 0.0;
    let mut first = Vector3::zeros();
    let mut awp = 0.0;
    let mut fx = 0.0;
    let mut fy = 0.0;
    let mut iyy = 0.0;
    let mut ixx = 0.0;
    let mut ixy = 0.0;
    let mut area = 0.0;
    for_each_wetted(mesh, pose, &StillWater, ws, |t| {
        let s = (t[1] - t[0]).cross(&(t[2] - t[0])) * 0.5;
        area += s.norm();
        let m = [
            (t[0] + t[1]) * 0.5 - g,
            (t[1] + t[2]) * 0.5 - g,
            (t[2] + t[0]) * 0.5 - g,
        ];
        let third = |f: &dyn Fn(&Vector3<f64>) -> f64| (f(&m[0]) + f(&m[1]) + f(&m[2])) / 3.0;
        // Z is the absolute Earth depth (the lid is at Z = 0): Z = r_z + z_g.
        let zg = g.z;
        vol += s.z * third(&|r| r.z + zg); // ∫ Z n_Z dS
        first.x += s.x * third(&|r| 0.5 * r.x * r.x); // ∫ ½X² n_X dS
        first.y += s.y * third(&|r| 0.5 * r.y * r.y); // ∫ ½Y² n_Y dS
        first.z += s.z * third(&|r| 0.5 * (r.z + zg) * (r.z + zg)); // ∫ ½Z² n_Z dS
        awp += s.z; // ∫ n_Z dS
        fx += s.z * third(&|r| r.x); // ∫ X n_Z dS
        fy += s.z * third(&|r| r.y);
        ixx += s.z * third(&|r| r.y * r.y); // ∫ Y² n_Z dS
        iyy += s.z * third(&|r| r.x * r.x);
        ixy += s.z * third(&|r| r.x * r.y);
    });
    let centre = if vol > 0.0 {
        first / vol
    } else {
        Vector3::zeros()
    };
    let flotation = if awp > 0.0 {
        [fx / awp, fy / awp]
    } else {
        [0.0, 0.0]
    };
    Immersed {
        volume: vol,
        centre,
        waterplane_area: awp,
        flotation,
        waterplane_moments: [ixx, iyy, ixy],
        wetted_area: area,
    }
}
