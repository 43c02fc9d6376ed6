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
//! Y starboard, Z down from the still water level. Depends on: `hull`, `waves`, nalgebra.

use crate::hull::clip::clip_triangle;
use crate::hull::Mesh;
use crate::waves::{stretched_pressure_head, RegularWave};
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
}

/// The hull mesh in body coordinates (relative to G: x forward, y starboard, z down), ready
/// for repeated integration.
#[derive(Clone, Debug)]
pub struct BodyMesh {
    /// Vertex positions relative to G, body axes (m).
    pub vertices: Vec<Vector3<f64>>,
    /// Triangles, counter-clockwise from outside (outward normals).
    pub triangles: Vec<[u32; 3]>,
    /// Unique edges (vertex pairs), for the shared edge-midpoint pressures of [`wave_loads`].
    pub edges: Vec<[u32; 2]>,
    /// For each triangle, the edges (a,b), (b,c), (c,a) as indices into `edges`.
    pub triangle_edges: Vec<[u32; 3]>,
}

impl BodyMesh {
    /// Move a hull-frame mesh to body axes at G = (lcg, 0, kg) in the hull frame (m).
    /// The mesh's winding is outward by the right-hand rule in the hull-frame coordinates.
    pub fn new(mesh: &Mesh, lcg: f64, kg: f64) -> Self {
        BodyMesh {
            vertices: mesh
                .vertices
                .iter()
                .map(|v| Vector3::new(v.x - lcg, v.y, kg - v.z))
                .collect(),
            // The hull frame (x forward, y starboard, z up) is left-handed and the body frame
            // right-handed: mirroring z reverses the winding, so swap two corners to keep
            // the normals outward.
            triangles: mesh.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect(),
            edges: Vec::new(),
            triangle_edges: Vec::new(),
        }
        .with_edges()
    }

    /// Build the edge tables.
    fn with_edges(mut self) -> Self {
        let mut index = std::collections::HashMap::with_capacity(self.triangles.len() * 3 / 2);
        let mut edges = Vec::new();
        let mut te = Vec::with_capacity(self.triangles.len());
        for t in &self.triangles {
            let mut e3 = [0u32; 3];
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let key = (a.min(b), a.max(b));
                e3[k] = *index.entry(key).or_insert_with(|| {
                    edges.push([key.0, key.1]);
                    (edges.len() - 1) as u32
                });
            }
            te.push(e3);
        }
        self.edges = edges;
        self.triangle_edges = te;
        self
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
    /// Per vertex: cos and sin of half the wave phase, and e^{−k Z/2}.
    half_cos: Vec<f64>,
    half_sin: Vec<f64>,
    half_exp: Vec<f64>,
    /// Per edge: pressure head at the midpoint (valid where both ends are wet).
    edge_head: Vec<f64>,
    /// Per vertex: whether `depth` is exact (false: a dry upper bound, see [`wave_loads`]).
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
    /// Wetted area (m²).
    pub wetted_area: f64,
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
    let mut area = 0.0;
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
        area += s.norm();
    });
    Loads {
        force: force * rho_g,
        moment: moment * rho_g,
        wetted_area: area,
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

/// The pressure integral in a regular wave, arranged for speed and equal to
/// [`pressure_loads`] with [`WaveAt`] to round-off (a test holds them to 1e-10): the same
/// clipping and the same edge-midpoint rule, but
/// - the transcendental functions are evaluated once per vertex (cos and sin of half the
///   wave phase, e^{−kZ/2}) and once per wet edge (e^{−kζ} at its midpoint); the midpoint's
///   elevation follows from the half-angle product cos((φa+φb)/2) = c_a c_b − s_a s_b, since
///   the phase is linear along the edge, and e^{−k Z_m} = e^{−k Z_a/2} e^{−k Z_b/2};
/// - each edge's midpoint pressure is computed once and shared by its two triangles;
/// - dry triangles cost three comparisons; only the few cut by the surface are clipped and
///   integrated with the general rule.
///
/// No allocation once the workspace has grown to the mesh.
pub fn wave_loads(
    mesh: &BodyMesh,
    pose: &Pose,
    wave: &RegularWave,
    t: f64,
    rho_g: f64,
    ws: &mut Workspace,
) -> Loads {
    let r = pose.rotation();
    let g = pose.g_earth();
    let nv = mesh.vertices.len();
    let amp = wave.amplitude * wave.ramp(t);
    let k = wave.k;
    let (kx, ky) = (k * wave.heading.cos(), -k * wave.heading.sin());
    let wt = wave.omega * t;
    ws.earth.resize(nv, Vector3::zeros());
    ws.depth.resize(nv, 0.0);
    ws.half_cos.resize(nv, 0.0);
    ws.half_sin.resize(nv, 0.0);
    ws.half_exp.resize(nv, 0.0);
    // Vertices above the highest crest (Z < −a) are dry whatever the phase: no
    // transcendental work for them; their exact depth is only needed where they belong to a
    // triangle cut by the surface, and is computed there on demand.
    ws.exact.resize(nv, false);
    for (i, v) in mesh.vertices.iter().enumerate() {
        let e = g + r * v;
        ws.earth[i] = e;
        if e.z < -amp {
            ws.depth[i] = e.z + amp; // an upper bound, negative: dry
            ws.exact[i] = false;
            continue;
        }
        let half = 0.5 * (kx * e.x + ky * e.y - wt);
        let (sh, ch) = half.sin_cos();
        let zeta = amp * (ch * ch - sh * sh);
        ws.depth[i] = e.z + zeta;
        ws.half_cos[i] = ch;
        ws.half_sin[i] = sh;
        ws.half_exp[i] = (-0.5 * k * e.z).exp();
        ws.exact[i] = true;
    }
    ws.edge_head.resize(mesh.edges.len(), 0.0);
    for (j, &[a, b]) in mesh.edges.iter().enumerate() {
        let (a, b) = (a as usize, b as usize);
        if ws.depth[a] > 0.0 && ws.depth[b] > 0.0 {
            let zeta = amp * (ws.half_cos[a] * ws.half_cos[b] - ws.half_sin[a] * ws.half_sin[b]);
            let zm = 0.5 * (ws.earth[a].z + ws.earth[b].z);
            ws.edge_head[j] = zeta * ws.half_exp[a] * ws.half_exp[b] * (-k * zeta).exp() + zm;
        }
    }
    let surface = WaveAt { wave, t };
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    let mut area = 0.0;
    let add = |tri: &[Vector3<f64>; 3],
               p: [f64; 3],
               force: &mut Vector3<f64>,
               moment: &mut Vector3<f64>,
               area: &mut f64| {
        let s = (tri[1] - tri[0]).cross(&(tri[2] - tri[0])) * 0.5;
        let m0 = (tri[0] + tri[1]) * 0.5 - g;
        let m1 = (tri[1] + tri[2]) * 0.5 - g;
        let m2 = (tri[2] + tri[0]) * 0.5 - g;
        let ip = (p[0] + p[1] + p[2]) / 3.0;
        let ipr = (m0 * p[0] + m1 * p[1] + m2 * p[2]) / 3.0;
        *force -= s * ip;
        *moment -= ipr.cross(&s);
        *area += s.norm();
    };
    for (t3, e3) in mesh.triangles.iter().zip(&mesh.triangle_edges) {
        let (a, b, c) = (t3[0] as usize, t3[1] as usize, t3[2] as usize);
        let h = [ws.depth[a], ws.depth[b], ws.depth[c]];
        let wet = (h[0] > 0.0) as u8 + (h[1] > 0.0) as u8 + (h[2] > 0.0) as u8;
        if wet == 0 {
            continue;
        }
        let tri = [ws.earth[a], ws.earth[b], ws.earth[c]];
        let mut h = h;
        if wet < 3 {
            for (slot, &vi) in [a, b, c].iter().enumerate() {
                if !ws.exact[vi] {
                    let e = ws.earth[vi];
                    ws.depth[vi] = e.z + amp * (kx * e.x + ky * e.y - wt).cos();
                    ws.exact[vi] = true;
                }
                h[slot] = ws.depth[vi];
            }
        }
        if wet == 3 {
            let p = [
                ws.edge_head[e3[0] as usize],
                ws.edge_head[e3[1] as usize],
                ws.edge_head[e3[2] as usize],
            ];
            add(&tri, p, &mut force, &mut moment, &mut area);
        } else {
            clip_triangle(&tri, h, |q| {
                let m = [
                    (q[0] + q[1]) * 0.5,
                    (q[1] + q[2]) * 0.5,
                    (q[2] + q[0]) * 0.5,
                ];
                let p = [
                    surface.head(&m[0]),
                    surface.head(&m[1]),
                    surface.head(&m[2]),
                ];
                add(q, p, &mut force, &mut moment, &mut area);
            });
        }
    }
    Loads {
        force: force * rho_g,
        moment: moment * rho_g,
        wetted_area: area,
    }
}
