//! The lean wave path: the pressure integral in a regular wave, arranged for speed
//! ([`wave_loads`]) and equal to the plain path ([`pressure_loads`](super::pressure_loads)
//! with [`WaveAt`](super::WaveAt)) to round-off. This is where the time domain spends its time; the plain path stays as its
//! reference (a test holds the two to 1e-10, and `Model::plain_integral` runs whole cases on
//! the plain one).
//! Depends on: `pressure` (pose, loads, workspace), `pressure::lanes` (the four-lane vertex
//! and edge work), `hull::BodyMesh`, `waves`, `fast_math`, nalgebra, wide.

use super::lanes::{exp_near_zero4, sin_cos_reduced4, LaneExp, LANES};
use super::{Loads, Pose, Workspace};
use crate::fast_math::{
    exp_near_zero, sin_cos_near_zero, sin_cos_reduced, Exp11, Exp15, Exp9, SmallExp,
};
use crate::hull::BodyMesh;
use crate::waves::RegularWave;
use nalgebra::Vector3;
use wide::f64x4;

/// Whether the vertex and edge loops run four lanes at a time (`lanes`): natively (SSE2 on
/// baseline x86-64) and in WebAssembly built with `+simd128`; in WebAssembly without it
/// `wide`'s vectors are plain arrays, and the scalar loops (the same numbers) do all the work.
const USE_LANES: bool = cfg!(any(not(target_arch = "wasm32"), target_feature = "simd128"));

/// A point of a wetted piece with the quantities [`wave_loads`] interpolates exactly:
/// Earth position, cos and sin of half the wave phase, and e^{−kZ/2}.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct WavePoint {
    e: Vector3<f64>,
    ch: f64,
    sh: f64,
    hx: f64,
}

/// The wave quantities of Earth point `e` and its depth below the surface (m), for the wave
/// numbers (kx, ky) (rad/m), phase ωt (rad), k (rad/m) and amplitude (m) of [`wave_loads`].
/// A function marked inline rather than a closure: as a closure it was not inlined, and its
/// result came back through memory, with a store-forwarding stall a tenth of the integral.
#[inline(always)]
fn wave_point(e: Vector3<f64>, kx: f64, ky: f64, wt: f64, k: f64, amp: f64) -> (WavePoint, f64) {
    let half = 0.5 * (kx * e.x + ky * e.y - wt);
    let (sh, ch) = sin_cos_reduced(half);
    let p = WavePoint {
        e,
        ch,
        sh,
        hx: exp_near_zero(-0.5 * k * e.z),
    };
    (p, e.z + amp * (ch * ch - sh * sh))
}

impl WavePoint {
    /// The point a fraction `t` of the way from `a` to `b` (the phase and Z are linear along
    /// the edge): the half-angle is rotated by t·(Δ half-phase), e^{−kZ/2} scaled by
    /// e^{−k t ΔZ/2}.
    #[inline(always)]
    fn between(a: &WavePoint, b: &WavePoint, t: f64, kx: f64, ky: f64, k: f64) -> WavePoint {
        let d = b.e - a.e;
        let (sd, cd) = sin_cos_near_zero(0.5 * t * (kx * d.x + ky * d.y));
        WavePoint {
            e: a.e + d * t,
            ch: a.ch * cd - a.sh * sd,
            sh: a.sh * cd + a.ch * sd,
            hx: a.hx * exp_near_zero(-0.5 * k * t * d.z),
        }
    }

    /// Pressure head at the midpoint of `a` and `b` (m): ζ_m e^{−k(Z_m + ζ_m)} + Z_m with
    /// ζ_m = a cos((φa + φb)/2) = a (c_a c_b − s_a s_b) and e^{−k Z_m} = e^{−kZa/2} e^{−kZb/2}.
    #[inline(always)]
    fn mid_head<E: SmallExp>(a: &WavePoint, b: &WavePoint, amp: f64, k: f64) -> f64 {
        let zeta = amp * (a.ch * b.ch - a.sh * b.sh);
        zeta * a.hx * b.hx * E::exp(-k * zeta) + 0.5 * (a.e.z + b.e.z)
    }
}

/// The pressure integral in a regular wave, arranged for speed and equal to
/// [`pressure_loads`](super::pressure_loads) with [`WaveAt`](super::WaveAt) to round-off (a
/// test holds them to 1e-10): the same clipping and the same edge-midpoint rule, but
/// - the transcendental functions are evaluated once per vertex below the highest crest (cos
///   and sin of half the wave phase, e^{−kZ/2}); a midpoint's elevation follows from the
///   half-angle product cos((φa+φb)/2) = c_a c_b − s_a s_b, since the phase is linear along
///   the edge, and e^{−k Z_m} = e^{−k Z_a/2} e^{−k Z_b/2}; only e^{−kζ_m} is left per
///   midpoint, a small argument, by the shortest Taylor polynomial exact to round-off on
///   the wave's range |kζ| ≤ ka (`fast_math::SmallExp`, chosen once per call);
/// - the fully wet triangles are summed edge by edge
///   ([`EdgeWeights`](crate::hull::EdgeWeights)): each wet edge's midpoint head once, times
///   weights fixed in the body frame, the sum rotated to Earth axes once; no per-triangle
///   cross product or midpoint;
/// - the vertex quantities are a structure of arrays written in place, the depths dense;
/// - the vertices and the edges are done four at a time on `wide` lanes (`lanes`),
///   bit-identical to the scalar functions, and summed in the same order;
/// - dry triangles cost three comparisons; the few cut by the surface are clipped as
///   [`clip_triangle`](crate::hull::clip::clip_triangle) does, their cut points carrying the
///   same half-angle quantities (rotated and scaled along the edge by small-argument
///   polynomials), so their midpoints cost no transcendental function either; a triangle
///   with two wet corners gives back the share of its wet edge that the edge sum counted.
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
    // |kζ| ≤ k a at every midpoint: the shortest exact e^x for this wave (`SmallExp`).
    let bound = wave.k * (wave.amplitude * wave.ramp(t)).abs();
    if bound <= Exp9::RANGE {
        wave_loads_with::<Exp9>(mesh, pose, wave, t, rho_g, ws)
    } else if bound <= Exp11::RANGE {
        wave_loads_with::<Exp11>(mesh, pose, wave, t, rho_g, ws)
    } else {
        wave_loads_with::<Exp15>(mesh, pose, wave, t, rho_g, ws)
    }
}

/// What the wave and the pose give every point of one evaluation: the rotation and G (Earth
/// axes), the ramped amplitude a (m), the wave numbers k, (kx, ky) (rad/m) and the phase ωt
/// (rad).
struct Frame {
    r: nalgebra::Matrix3<f64>,
    g: Vector3<f64>,
    amp: f64,
    k: f64,
    kx: f64,
    ky: f64,
    wt: f64,
}

impl Frame {
    #[inline(always)]
    fn new(pose: &Pose, wave: &RegularWave, t: f64) -> Frame {
        let k = wave.k;
        Frame {
            r: pose.rotation(),
            g: pose.g_earth(),
            amp: wave.amplitude * wave.ramp(t),
            k,
            kx: k * wave.heading.cos(),
            ky: -k * wave.heading.sin(),
            wt: wave.omega * t,
        }
    }

    /// The exact wave quantities and depth (m) of body vertex `v`.
    #[inline(always)]
    fn point(&self, v: &Vector3<f64>) -> (WavePoint, f64) {
        let e = self.g + self.r * v;
        wave_point(e, self.kx, self.ky, self.wt, self.k, self.amp)
    }
}

/// [`wave_loads`] with the midpoint exponential `E`: the vertices, then the fully wet edges,
/// then the triangles the surface cuts.
#[inline(always)]
fn wave_loads_with<E: LaneExp>(
    mesh: &BodyMesh,
    pose: &Pose,
    wave: &RegularWave,
    t: f64,
    rho_g: f64,
    ws: &mut Workspace,
) -> Loads {
    let f = Frame::new(pose, wave, t);
    place_vertices(mesh, &f, ws);
    let (force_body, moment_body) = wet_edges::<E>(mesh, &f, ws);
    let (force, moment) = cut_triangles::<E>(mesh, &f, ws);
    Loads {
        force: (f.r * force_body + force) * (rho_g / 3.0),
        moment: (f.r * moment_body + moment) * (rho_g / 3.0),
    }
}

/// Every vertex in Earth axes with its depth below the surface, as a structure of arrays
/// written in place: the depths (read by every classification) dense, the wave quantities
/// (read only for wet or cut panels) apart. Vertices above the highest crest (Z < −a) are dry
/// whatever the phase: no transcendental work for them (their depth is a dry upper bound, and
/// their exact quantities are computed on demand where a cut triangle needs them).
#[inline(always)]
fn place_vertices(mesh: &BodyMesh, f: &Frame, ws: &mut Workspace) {
    let n = mesh.vertices.len();
    ws.wave_points.resize(n, WavePoint::default());
    ws.depth.resize(n, 0.0);
    ws.exact.resize(n, false);
    let (points, depth, exact) = (&mut ws.wave_points, &mut ws.depth, &mut ws.exact);
    // Four vertices at a time (`lanes`): their Earth positions one by one (as the scalar
    // path), the half-angle sin/cos and e^{−kZ/2} on four lanes, bit-identical to
    // `wave_point`; a chunk wholly above the highest crest skips the lanes.
    let whole = if USE_LANES { n - n % LANES } else { 0 };
    for i in (0..whole).step_by(LANES) {
        let e: [Vector3<f64>; LANES] = std::array::from_fn(|j| f.g + f.r * mesh.vertices[i + j]);
        let dry: [bool; LANES] = std::array::from_fn(|j| e[j].z < -f.amp);
        if dry.iter().all(|&d| d) {
            for j in 0..LANES {
                depth[i + j] = e[j].z + f.amp;
                exact[i + j] = false;
            }
            continue;
        }
        let lane = |c: fn(&Vector3<f64>) -> f64| f64x4::new(std::array::from_fn(|j| c(&e[j])));
        let (ex, ey, ez) = (lane(|v| v.x), lane(|v| v.y), lane(|v| v.z));
        let half = f64x4::splat(0.5)
            * (f64x4::splat(f.kx) * ex + f64x4::splat(f.ky) * ey - f64x4::splat(f.wt));
        let (sh, ch) = sin_cos_reduced4(half);
        let hx = exp_near_zero4(f64x4::splat(-0.5 * f.k) * ez);
        let d = ez + f64x4::splat(f.amp) * (ch * ch - sh * sh);
        let (sh, ch, hx, d) = (sh.to_array(), ch.to_array(), hx.to_array(), d.to_array());
        for j in 0..LANES {
            if dry[j] {
                depth[i + j] = e[j].z + f.amp; // an upper bound, negative: dry
                exact[i + j] = false;
            } else {
                points[i + j] = WavePoint {
                    e: e[j],
                    ch: ch[j],
                    sh: sh[j],
                    hx: hx[j],
                };
                depth[i + j] = d[j];
                exact[i + j] = true;
            }
        }
    }
    for i in whole..n {
        let e = f.g + f.r * mesh.vertices[i];
        if e.z < -f.amp {
            depth[i] = e.z + f.amp; // an upper bound, negative: dry
            exact[i] = false;
        } else {
            (points[i], depth[i]) = wave_point(e, f.kx, f.ky, f.wt, f.k, f.amp);
            exact[i] = true;
        }
    }
}

/// The fully wet part, edge by edge, in body axes (`EdgeWeights`): each wet edge's midpoint
/// head times its triangles' summed weights, (force, moment) without the rule's ρg/3. Partly
/// wet triangles are taken back out by [`cut_triangles`] and integrated piece by piece.
#[inline(always)]
fn wet_edges<E: LaneExp>(
    mesh: &BodyMesh,
    f: &Frame,
    ws: &Workspace,
) -> (Vector3<f64>, Vector3<f64>) {
    let (points, depth) = (&ws.wave_points, &ws.depth);
    let mut force_body = Vector3::zeros();
    let mut moment_body = Vector3::zeros();
    // Four edges at a time: their midpoint heads on four lanes (`WavePoint::mid_head` lane by
    // lane, bit-identical), then summed in the edges' order as the scalar loop does, so the
    // sum is the same to the last bit. A chunk with no wet edge costs its comparisons only.
    let n = mesh.edges.len();
    let whole = if USE_LANES { n - n % LANES } else { 0 };
    let (amp, neg_k) = (f64x4::splat(f.amp), f64x4::splat(-f.k));
    for i in (0..whole).step_by(LANES) {
        let ends: [[usize; 2]; LANES] = std::array::from_fn(|j| {
            let [a, b] = mesh.edges[i + j];
            [a as usize, b as usize]
        });
        let wet: [bool; LANES] =
            std::array::from_fn(|j| depth[ends[j][0]] > 0.0 && depth[ends[j][1]] > 0.0);
        if !wet.iter().any(|&w| w) {
            continue;
        }
        let lane = |end: usize, c: fn(&WavePoint) -> f64| {
            f64x4::new(std::array::from_fn(|j| c(&points[ends[j][end]])))
        };
        let (cha, sha, hxa, za) = (
            lane(0, |p| p.ch),
            lane(0, |p| p.sh),
            lane(0, |p| p.hx),
            lane(0, |p| p.e.z),
        );
        let (chb, shb, hxb, zb) = (
            lane(1, |p| p.ch),
            lane(1, |p| p.sh),
            lane(1, |p| p.hx),
            lane(1, |p| p.e.z),
        );
        let zeta = amp * (cha * chb - sha * shb);
        let p = zeta * hxa * hxb * E::exp4(neg_k * zeta) + f64x4::splat(0.5) * (za + zb);
        let p = p.to_array();
        for j in 0..LANES {
            if wet[j] {
                let w = &mesh.edge_weights[i + j];
                force_body -= w.area_vector * p[j];
                moment_body -= w.moment_vector * p[j];
            }
        }
    }
    for (w, &[a, b]) in mesh.edge_weights[whole..].iter().zip(&mesh.edges[whole..]) {
        let (a, b) = (a as usize, b as usize);
        if depth[a] > 0.0 && depth[b] > 0.0 {
            let p = WavePoint::mid_head::<E>(&points[a], &points[b], f.amp, f.k);
            force_body -= w.area_vector * p;
            moment_body -= w.moment_vector * p;
        }
    }
    (force_body, moment_body)
}

/// Sum of the edge-midpoint rule (without ρg/3) over one wetted piece with corner heads `p`
/// (m): force into `force`, moment about G into `moment`, Earth axes.
#[inline(always)]
fn add_piece(
    tri: [&Vector3<f64>; 3],
    p: [f64; 3],
    g: &Vector3<f64>,
    force: &mut Vector3<f64>,
    moment: &mut Vector3<f64>,
) {
    let s = (tri[1] - tri[0]).cross(&(tri[2] - tri[0])) * 0.5;
    let m0 = (tri[0] + tri[1]) * 0.5 - g;
    let m1 = (tri[1] + tri[2]) * 0.5 - g;
    let m2 = (tri[2] + tri[0]) * 0.5 - g;
    // The rule's 1/3 is applied once at the end.
    let ip = p[0] + p[1] + p[2];
    let ipr = m0 * p[0] + m1 * p[1] + m2 * p[2];
    *force -= s * ip;
    *moment -= ipr.cross(&s);
}

/// The triangles cut by the surface, Earth axes, (force, moment) without ρg/3: their corners'
/// exact quantities, then the pieces of `clip_triangle` (same cut points, same order); a
/// triangle with two wet corners first gives back the share of its one wet edge that
/// [`wet_edges`] counted with this triangle's weight.
#[inline(always)]
fn cut_triangles<E: SmallExp>(
    mesh: &BodyMesh,
    f: &Frame,
    ws: &mut Workspace,
) -> (Vector3<f64>, Vector3<f64>) {
    let (amp, k, g) = (f.amp, f.k, &f.g);
    let (points, depth, exact) = (&mut ws.wave_points, &mut ws.depth, &mut ws.exact);
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for t3 in &mesh.triangles {
        let (a, b, c) = (t3[0] as usize, t3[1] as usize, t3[2] as usize);
        let h = [depth[a], depth[b], depth[c]];
        let n = (h[0] > 0.0) as u8 + (h[1] > 0.0) as u8 + (h[2] > 0.0) as u8;
        if n == 0 || n == 3 {
            continue;
        }
        for vi in [a, b, c] {
            if !exact[vi] {
                (points[vi], depth[vi]) = f.point(&mesh.vertices[vi]);
                exact[vi] = true;
            }
        }
        if n == 2 {
            let dry = h.iter().position(|&d| d <= 0.0).unwrap_or(0);
            let (j, l) = ((dry + 1) % 3, (dry + 2) % 3);
            let (pj, pl) = (&points[t3[j] as usize], &points[t3[l] as usize]);
            let p = WavePoint::mid_head::<E>(pj, pl, amp, k);
            let (ea, eb, ec) = (points[a].e, points[b].e, points[c].e);
            let s = (eb - ea).cross(&(ec - ea)) * 0.5;
            let m = (pj.e + pl.e) * 0.5 - g;
            force += s * p;
            moment += m.cross(&s) * p;
        }
        let q = [points[a], points[b], points[c]];
        let h = [depth[a], depth[b], depth[c]];
        let wet = [h[0] > 0.0, h[1] > 0.0, h[2] > 0.0];
        let cut = |i: usize, j: usize| {
            WavePoint::between(&q[i], &q[j], h[i] / (h[i] - h[j]), f.kx, f.ky, k)
        };
        let mut piece = |p: [&WavePoint; 3]| {
            let heads = [
                WavePoint::mid_head::<E>(p[0], p[1], amp, k),
                WavePoint::mid_head::<E>(p[1], p[2], amp, k),
                WavePoint::mid_head::<E>(p[2], p[0], amp, k),
            ];
            add_piece(
                [&p[0].e, &p[1].e, &p[2].e],
                heads,
                g,
                &mut force,
                &mut moment,
            );
        };
        match wet.iter().filter(|&&w| w).count() {
            0 => {}
            3 => piece([&q[0], &q[1], &q[2]]),
            1 => {
                let i = wet.iter().position(|&w| w).unwrap_or(0);
                let (j, l) = ((i + 1) % 3, (i + 2) % 3);
                let (cij, cil) = (cut(i, j), cut(i, l));
                piece([&q[i], &cij, &cil]);
            }
            _ => {
                let i = wet.iter().position(|&w| !w).unwrap_or(0);
                let (j, l) = ((i + 1) % 3, (i + 2) % 3);
                let (cji, cli) = (cut(j, i), cut(l, i));
                piece([&cji, &q[j], &q[l]]);
                piece([&cji, &q[l], &cli]);
            }
        }
    }
    (force, moment)
}
