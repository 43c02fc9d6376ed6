//! The pressure integral in an irregular sea, arranged for speed: the same clipping and
//! edge-midpoint rule as `pressure::pressure_loads` with
//! [`IrregularAt`](super::irregular::IrregularAt), equal to it to
//! round-off (a test holds them to 1e-10), with the sea evaluated in batches.
//!
//! - the sea: piecewise Chebyshev series over the hull's strip of Earth X (`sea::strip`,
//!   built once per call from the instant's coefficients; the Horner sum of
//!   `sea::irregular` where the series would be too long);
//! - vertices: Earth positions, then the elevation of every vertex that can be wet (below
//!   the crest bound Σ r a_j), hence the depths;
//! - fully wet triangles edge by edge (`pressure::EdgeWeights`): the midpoints of the wet
//!   edges are gathered, their heads times weights fixed in the body frame, the sum
//!   rotated to Earth axes once;
//! - triangles cut by the surface: clipped as `hull::clip::clip_triangle` does, their
//!   pieces' midpoints gathered once each (a triangle with two wet corners reuses its wet
//!   edge's midpoint, its two pieces share one, and the midpoint between a wet corner and
//!   a cut point is shared with the neighbour across that mesh edge); such a triangle gives
//!   back the share of its wet edge that the edge sum counted;
//! - all midpoints in one batch: elevation, then the head at the stretched depth.
//!
//! Unlike the regular wave's `pressure::wave_loads`, a midpoint's head cannot come from its
//! edge's end points (each component would need its own half-angle factors): every wet
//! midpoint costs an evaluation of the summed field (its elevation, then its head at the
//! stretched depth); the series make that some twenty to forty terms instead of one per
//! component. This module is the irregular-sea counterpart the model calls until the lean
//! wave path of the pressure refactor takes it in.
//!
//! Depends on: `pressure` (mesh, pose, loads), `sea::irregular`, `sea::strip`,
//! nalgebra.

use super::irregular::SeaInstant;
use super::strip::StripExpansion;
use crate::pressure::{BodyMesh, Loads, Pose};
use nalgebra::Vector3;

/// Reusable scratch space for [`irregular_loads`] (no allocation once grown to the mesh).
#[derive(Clone, Debug, Default)]
pub struct IrregularWorkspace {
    earth: Vec<Vector3<f64>>,
    xs: Vec<f64>,
    idx: Vec<usize>,
    zeta: Vec<f64>,
    depth: Vec<f64>,
    exact: Vec<bool>,
    mx: Vec<f64>,
    mz: Vec<f64>,
    mh: Vec<f64>,
    mzeta: Vec<f64>,
    edges: Vec<usize>,
    edge_slot: Vec<u32>,
    cut_slot: Vec<u32>,
    cut_edges: Vec<u32>,
    pieces: Vec<[Vector3<f64>; 3]>,
    piece_heads: Vec<[u32; 3]>,
    give_back: Vec<(Vector3<f64>, Vector3<f64>, u32)>,
    /// The sea as piecewise Chebyshev series over the hull's strip of X.
    strip: StripExpansion,
    used_strip: bool,
    /// Per triangle, the mesh edge of each side (corner i to i + 1), and which mesh it was
    /// built for (triangle and edge counts, first triangle).
    triangle_edges: Vec<[u32; 3]>,
    /// Vertices, edges and triangles in order of body-frame x (of the vertex, the edge's
    /// midpoint, the triangle's centroid), so that consecutive points of a batch lie in the
    /// same panel of the series.
    vertex_order: Vec<u32>,
    edge_order: Vec<u32>,
    triangle_order: Vec<u32>,
    built_for: (usize, usize, [u32; 3]),
}

impl IrregularWorkspace {
    /// What the last [`irregular_loads`] evaluated: (vertex elevations, wet-edge midpoints,
    /// clipped-piece midpoints); each midpoint costs an elevation and a head.
    pub fn last_counts(&self) -> (usize, usize, usize) {
        (
            self.xs.len(),
            self.edges.len(),
            self.mx.len() - self.edges.len(),
        )
    }

    /// Whether the last [`irregular_loads`] used the Chebyshev series (`sea::strip`; false:
    /// the Horner sum), and their shape (panels, elevation order, head order).
    pub fn last_evaluation(&self) -> (bool, (usize, usize, usize)) {
        (self.used_strip, self.strip.shape())
    }

    /// Build the triangle-to-edge table once per mesh.
    fn ensure_triangle_edges(&mut self, mesh: &BodyMesh) {
        let key = (
            mesh.triangles.len(),
            mesh.edges.len(),
            mesh.triangles.first().copied().unwrap_or_default(),
        );
        if self.built_for == key && self.triangle_edges.len() == mesh.triangles.len() {
            return;
        }
        let index: std::collections::HashMap<(u32, u32), u32> = mesh
            .edges
            .iter()
            .enumerate()
            .map(|(e, &[a, b])| ((a.min(b), a.max(b)), e as u32))
            .collect();
        self.triangle_edges = mesh
            .triangles
            .iter()
            .map(|t| {
                [0, 1, 2].map(|k| {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    index
                        .get(&(a.min(b), a.max(b)))
                        .copied()
                        .unwrap_or(u32::MAX)
                })
            })
            .collect();
        let v = &mesh.vertices;
        let by_x = |n: usize, x: &dyn Fn(usize) -> f64| {
            let mut o: Vec<u32> = (0..n as u32).collect();
            o.sort_by(|&a, &b| x(a as usize).total_cmp(&x(b as usize)));
            o
        };
        self.vertex_order = by_x(v.len(), &|i| v[i].x);
        self.edge_order = by_x(mesh.edges.len(), &|e| {
            let [a, b] = mesh.edges[e];
            v[a as usize].x + v[b as usize].x
        });
        self.triangle_order = by_x(mesh.triangles.len(), &|t| {
            let [a, b, c] = mesh.triangles[t];
            v[a as usize].x + v[b as usize].x + v[c as usize].x
        });
        self.built_for = key;
    }
}

/// The point on edge a→b where the linearly interpolated depth is zero: the expression of
/// `hull::clip::clip_triangle` (private there), so the cut points are the same bits.
#[inline(always)]
fn cut(a: &Vector3<f64>, b: &Vector3<f64>, ha: f64, hb: f64) -> Vector3<f64> {
    let t = ha / (ha - hb);
    a + (b - a) * t
}

/// Force and moment (Earth axes, about G) of the pressure on the wetted hull in the
/// irregular sea `sea` (frozen at its instant), ρg = `rho_g` (N/m³).
pub fn irregular_loads(
    mesh: &BodyMesh,
    pose: &Pose,
    sea: &SeaInstant,
    rho_g: f64,
    ws: &mut IrregularWorkspace,
) -> Loads {
    let r = pose.rotation();
    let g = pose.g_earth();
    let n = mesh.vertices.len();
    ws.earth.clear();
    ws.earth.extend(mesh.vertices.iter().map(|v| g + r * v));
    // Elevations where a vertex can be wet (Z ≥ −bound); above, the depth Z + bound is a
    // negative upper bound and the vertex is dry whatever the phase.
    ws.ensure_triangle_edges(mesh);
    ws.xs.clear();
    ws.idx.clear();
    ws.depth.clear();
    ws.depth.resize(n, 0.0);
    ws.exact.clear();
    ws.exact.resize(n, false);
    let (mut x_min, mut x_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for &i in &ws.vertex_order {
        let i = i as usize;
        let e = &ws.earth[i];
        if e.z >= -sea.bound {
            ws.xs.push(e.x);
            ws.idx.push(i);
            ws.exact[i] = true;
        }
        x_min = x_min.min(e.x);
        x_max = x_max.max(e.x);
        ws.depth[i] = e.z + sea.bound;
    }
    // Every point of the integral lies on the hull, inside [x_min, x_max].
    ws.used_strip = ws.strip.prepare(sea, x_min, x_max);
    ws.zeta.resize(ws.xs.len(), 0.0);
    if ws.used_strip {
        ws.strip.elevations(sea, &ws.xs, &mut ws.zeta);
    } else {
        sea.elevations(&ws.xs, &mut ws.zeta);
    }
    for (&i, z) in ws.idx.iter().zip(&ws.zeta) {
        ws.depth[i] = ws.earth[i].z + z;
    }
    debug_assert_eq!(ws.depth.len(), n);
    // Wet edges: gather the midpoints.
    ws.mx.clear();
    ws.mz.clear();
    ws.edges.clear();
    ws.edge_slot.clear();
    ws.edge_slot.resize(mesh.edges.len(), u32::MAX);
    for &e in &ws.edge_order {
        let e = e as usize;
        let [a, b] = mesh.edges[e];
        let (a, b) = (a as usize, b as usize);
        if ws.depth[a] > 0.0 && ws.depth[b] > 0.0 {
            let m = (ws.earth[a] + ws.earth[b]) * 0.5;
            ws.edge_slot[e] = ws.edges.len() as u32;
            ws.mx.push(m.x);
            ws.mz.push(m.z);
            ws.edges.push(e);
        }
    }
    // Cut triangles: exact depths at their corners, then the pieces of `clip_triangle`
    // (same cut points, same order) with their midpoints gathered once each: a triangle
    // with two wet corners reuses its wet edge's midpoint from the edge list (for the
    // give-back of the share the edge sum counted, and for its first piece) and shares the
    // midpoint its two pieces have in common; the midpoint between a wet corner and the cut
    // point of a mesh edge is shared with the neighbouring cut triangle (the cut runs from
    // the wet end in both, so its bits are the same).
    ws.pieces.clear();
    ws.piece_heads.clear();
    ws.give_back.clear();
    for &e in &ws.cut_edges {
        ws.cut_slot[e as usize] = u32::MAX;
    }
    ws.cut_edges.clear();
    ws.cut_slot.resize(mesh.edges.len(), u32::MAX);
    let push = |m: Vector3<f64>, mx: &mut Vec<f64>, mz: &mut Vec<f64>| {
        mx.push(m.x);
        mz.push(m.z);
        (mx.len() - 1) as u32
    };
    // The midpoint of wet corner `w` and its cut point `c` on mesh edge `e`, once per edge.
    let shared = |e: u32,
                  w: &Vector3<f64>,
                  c: &Vector3<f64>,
                  mx: &mut Vec<f64>,
                  mz: &mut Vec<f64>,
                  slot: &mut Vec<u32>,
                  list: &mut Vec<u32>| {
        let e = e as usize;
        if e < slot.len() && slot[e] != u32::MAX {
            return slot[e];
        }
        let i = push((w + c) * 0.5, mx, mz);
        if e < slot.len() {
            slot[e] = i;
            list.push(e as u32);
        }
        i
    };
    for &ti in &ws.triangle_order {
        let ti = ti as usize;
        let t3 = &mesh.triangles[ti];
        let c = [t3[0] as usize, t3[1] as usize, t3[2] as usize];
        let wet = c.iter().filter(|&&i| ws.depth[i] > 0.0).count();
        if wet == 0 || wet == 3 {
            continue;
        }
        for &i in &c {
            if !ws.exact[i] {
                let x = ws.earth[i].x;
                let zeta = if ws.used_strip {
                    ws.strip.elevation(sea, x)
                } else {
                    sea.elevation(x)
                };
                ws.depth[i] = ws.earth[i].z + zeta;
                ws.exact[i] = true;
            }
        }
        let h = [ws.depth[c[0]], ws.depth[c[1]], ws.depth[c[2]]];
        let p = [ws.earth[c[0]], ws.earth[c[1]], ws.earth[c[2]]];
        let wet = [h[0] > 0.0, h[1] > 0.0, h[2] > 0.0];
        let te = ws.triangle_edges[ti];
        match wet.iter().filter(|&&w| w).count() {
            1 => {
                let i = wet.iter().position(|&w| w).unwrap_or(0);
                let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                let piece = [
                    p[i],
                    cut(&p[i], &p[j], h[i], h[j]),
                    cut(&p[i], &p[k], h[i], h[k]),
                ];
                let (mx, mz) = (&mut ws.mx, &mut ws.mz);
                let (slot, list) = (&mut ws.cut_slot, &mut ws.cut_edges);
                let idx = [
                    shared(te[i], &piece[0], &piece[1], mx, mz, slot, list),
                    push((piece[1] + piece[2]) * 0.5, mx, mz),
                    shared(te[k], &piece[0], &piece[2], mx, mz, slot, list),
                ];
                ws.pieces.push(piece);
                ws.piece_heads.push(idx);
            }
            2 => {
                let i = wet.iter().position(|&w| !w).unwrap_or(0);
                let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                // The wet edge j–k is edge j of the triangle; its midpoint is in the list.
                let jk = ws.edge_slot[te[j] as usize];
                debug_assert!(jk != u32::MAX);
                // Give back the share of the wet edge the edge sum counted.
                let m = (p[j] + p[k]) * 0.5;
                let s = (p[1] - p[0]).cross(&(p[2] - p[0])) * 0.5;
                ws.give_back.push((s, (m - g).cross(&s), jk));
                let cij = cut(&p[j], &p[i], h[j], h[i]);
                let cki = cut(&p[k], &p[i], h[k], h[i]);
                let (mx, mz) = (&mut ws.mx, &mut ws.mz);
                let (slot, list) = (&mut ws.cut_slot, &mut ws.cut_edges);
                let a = shared(te[i], &p[j], &cij, mx, mz, slot, list);
                let inner = push((p[k] + cij) * 0.5, mx, mz);
                let b = shared(te[k], &p[k], &cki, mx, mz, slot, list);
                let d = push((cki + cij) * 0.5, mx, mz);
                ws.pieces.push([cij, p[j], p[k]]);
                ws.piece_heads.push([a, jk, inner]);
                ws.pieces.push([cij, p[k], cki]);
                ws.piece_heads.push([inner, b, d]);
            }
            _ => {}
        }
    }
    // All midpoints in one batch: elevations, then heads at the stretched depths.
    let nm = ws.mx.len();
    ws.mh.resize(nm, 0.0);
    ws.mzeta.resize(nm, 0.0);
    if ws.used_strip {
        ws.strip.elevations(sea, &ws.mx, &mut ws.mzeta);
        ws.strip.heads(sea, &ws.mx, &ws.mz, &ws.mzeta, &mut ws.mh);
    } else {
        sea.heads(&ws.mx, &ws.mz, &mut ws.mh, &mut ws.mzeta);
    }
    let mut force_body = Vector3::zeros();
    let mut moment_body = Vector3::zeros();
    for (&e, &p) in ws.edges.iter().zip(&ws.mh) {
        let w = &mesh.edge_weights[e];
        force_body -= w.area_vector * p;
        moment_body -= w.moment_vector * p;
    }
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for &(s, ms, jk) in &ws.give_back {
        let head = ws.mh[jk as usize];
        force += s * head;
        moment += ms * head;
    }
    for (piece, idx) in ws.pieces.iter().zip(&ws.piece_heads) {
        let heads = [
            ws.mh[idx[0] as usize],
            ws.mh[idx[1] as usize],
            ws.mh[idx[2] as usize],
        ];
        let s = (piece[1] - piece[0]).cross(&(piece[2] - piece[0])) * 0.5;
        let m = [
            (piece[0] + piece[1]) * 0.5 - g,
            (piece[1] + piece[2]) * 0.5 - g,
            (piece[2] + piece[0]) * 0.5 - g,
        ];
        // The rule's 1/3 is applied once at the end.
        let ip = heads[0] + heads[1] + heads[2];
        let ipr = m[0] * heads[0] + m[1] * heads[1] + m[2] * heads[2];
        force -= s * ip;
        moment -= ipr.cross(&s);
    }
    Loads {
        force: (r * force_body + force) * (rho_g / 3.0),
        moment: (r * moment_body + moment) * (rho_g / 3.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::{builtin_hull, MeshDensity};
    use crate::pressure::{pressure_loads, wave_loads, Workspace};
    use crate::sea::irregular::IrregularAt;
    use crate::sea::spectrum::{Discretisation, Spectrum, WaveComponents};
    use crate::sea::IrregularSea;
    use crate::ship::Ship;
    use crate::waves::RegularWave;
    use std::f64::consts::PI;

    fn dtmb() -> Ship {
        let hull = builtin_hull("dtmb5415", MeshDensity::Coarse).unwrap();
        Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81)
    }

    const POSES: [(f64, f64, f64, f64, f64); 3] = [
        (3.0, 12.0, -1.39, 0.3, 0.01),
        (37.0, 290.0, -1.0, -0.2, -0.02),
        (61.0, 480.0, -1.6, 0.05, 0.0),
    ];

    #[test]
    fn batched_integral_equals_the_plain_one_in_a_jonswap_sea() {
        let ship = dtmb();
        let rho_g = ship.rho * ship.g;
        let s = Spectrum::jonswap(5.0, 10.0, 3.3).unwrap();
        let c = WaveComponents::from_spectrum(&s, &Discretisation::default(), 9, 9.81).unwrap();
        let (mut ws, mut iw) = (Workspace::default(), IrregularWorkspace::default());
        for heading in [0.0, PI] {
            let sea = IrregularSea::new(c.clone(), heading)
                .unwrap()
                .with_ramp(0.0, 10.0);
            for (t, x_g, z_g, heel, trim) in POSES {
                let pose = Pose {
                    x_g,
                    z_g,
                    heel,
                    trim,
                };
                let inst = sea.at(t, x_g);
                let a = pressure_loads(
                    &ship.body,
                    &pose,
                    &IrregularAt { sea: &inst },
                    rho_g,
                    &mut ws,
                );
                let b = irregular_loads(&ship.body, &pose, &inst, rho_g, &mut iw);
                eprintln!(
                    "evaluated (vertices, wet edges, piece midpoints): {:?}, series (used, (panels, orders)): {:?}, relative force difference {:.1e}",
                    iw.last_counts(),
                    iw.last_evaluation(),
                    (a.force - b.force).norm() / a.force.norm()
                );
                // The series, not the Horner fallback, carry this case.
                assert!(iw.last_evaluation().0);
                assert!(
                    (a.force - b.force).norm() < 1e-10 * a.force.norm(),
                    "t {t}: {:?} {:?}",
                    a.force,
                    b.force
                );
                assert!(
                    (a.moment - b.moment).norm() < 1e-10 * a.moment.norm(),
                    "t {t}"
                );
            }
        }
    }

    #[test]
    fn one_component_equals_the_lean_regular_wave_integral() {
        let ship = dtmb();
        let rho_g = ship.rho * ship.g;
        let (h, w) = (0.025 * 156.1, 0.6283);
        let (mut ws, mut iw) = (Workspace::default(), IrregularWorkspace::default());
        for heading in [0.0, PI] {
            let reg = RegularWave::new(h, w, heading, 9.81).with_ramp(0.0, 20.0);
            let c = WaveComponents::explicit(&[(0.5 * h, w, 0.0)], 9.81).unwrap();
            let sea = IrregularSea::new(c, heading).unwrap().with_ramp(0.0, 20.0);
            for (t, x_g, z_g, heel, trim) in POSES {
                let pose = Pose {
                    x_g,
                    z_g,
                    heel,
                    trim,
                };
                let a = wave_loads(&ship.body, &pose, &reg, t, rho_g, &mut ws);
                let b = irregular_loads(&ship.body, &pose, &sea.at(t, x_g), rho_g, &mut iw);
                assert!((a.force - b.force).norm() < 1e-10 * a.force.norm());
                assert!((a.moment - b.moment).norm() < 1e-10 * a.moment.norm());
            }
        }
    }
}
