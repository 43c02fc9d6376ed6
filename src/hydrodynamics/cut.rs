//! Immersed transverse sections cut from the hull MESH, so that strip theory works for any
//! hull, sections file or bare STL/GDF mesh alike: the triangles are cut by the plane
//! x = const (hull frame), the cut segments are oriented by their triangles' outward
//! normals, clipped to the starboard half (y ≥ 0) below the local waterline, and chained into
//! polylines. A usual section gives one polyline from the keel (y = 0) to the waterline; a
//! submerged bulb gives one from centreline to centreline; a demi-hull one from waterline to
//! waterline. The interior waterline intervals (the lids of the 2D solver) follow from the
//! orientation: a polyline arriving at the waterline has the body on its inner side.
//! Depends on: `hull::Mesh`, `section2d`.

use super::section2d::{lid_segments, Section2d, Segment};
use crate::hull::Mesh;
use crate::{Error, Result};

/// A section contour as cut from the mesh: polylines of (y, z) points, z up, measured from
/// the local waterline (z ≤ 0), y ≥ 0, each oriented with the fluid on its (t_z, −t_y) side.
#[derive(Clone, Debug, PartialEq)]
pub struct CutSection {
    /// Station (hull-frame x, m).
    pub x: f64,
    /// The polylines.
    pub pieces: Vec<Vec<[f64; 2]>>,
}

impl CutSection {
    /// True when nothing of the hull is immersed at this station.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    /// Total contour length (m).
    pub fn length(&self) -> f64 {
        self.pieces.iter().map(|p| polyline_length(p)).sum()
    }

    /// Discretise into about `segments` hull segments (vertices kept) and the lids.
    pub fn to_section2d(&self, name: &str, segments: usize) -> Result<Section2d> {
        let total = self.length();
        let h = total / segments.max(1) as f64;
        let mut hull = Vec::new();
        for p in &self.pieces {
            for w in p.windows(2) {
                let len = dist(w[0], w[1]);
                if len <= 1e-9 * total {
                    continue;
                }
                let k = ((len / h).round() as usize).max(1);
                for q in 0..k {
                    let lerp = |t: f64| {
                        [
                            w[0][0] + t * (w[1][0] - w[0][0]),
                            w[0][1] + t * (w[1][1] - w[0][1]),
                        ]
                    };
                    hull.push(Segment {
                        a: lerp(q as f64 / k as f64),
                        b: lerp((q + 1) as f64 / k as f64),
                    });
                }
            }
        }
        let mut lid = Vec::new();
        for (y0, y1) in self.lid_intervals(total)? {
            lid.extend(lid_segments(y0, y1, h));
        }
        Section2d::new(hull, lid).map_err(|e| match e {
            Error::HullGeometry { reason, .. } => Error::HullGeometry {
                name: name.to_string(),
                reason: format!("section at x = {:.3} m: {reason}", self.x),
            },
            other => other,
        })
    }

    /// Interior waterline intervals [y0, y1] from the polyline ends on z = 0.
    fn lid_intervals(&self, scale: f64) -> Result<Vec<(f64, f64)>> {
        let tol = 1e-7 * scale.max(1e-9);
        // (y, arrives): the body lies at y' < y of an arrival, y' > y of a departure.
        let mut events: Vec<(f64, bool)> = Vec::new();
        for p in &self.pieces {
            let (first, last) = (p[0], p[p.len() - 1]);
            if first[1].abs() <= tol && first[0] > tol {
                events.push((first[0], false));
            }
            if last[1].abs() <= tol && last[0] > tol {
                events.push((last[0], true));
            }
        }
        events.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut out = Vec::new();
        let mut open: Option<f64> = None;
        for (k, (y, arrives)) in events.iter().enumerate() {
            match (arrives, open) {
                (true, Some(y0)) => {
                    out.push((y0, *y));
                    open = None;
                }
                (true, None) if k == 0 => out.push((0.0, *y)),
                (false, None) => open = Some(*y),
                _ => {
                    return Err(Error::HullGeometry {
                        name: "section".into(),
                        reason: format!(
                            "at x = {:.3} m the waterline crossings of the section do not pair up (a hull surface with a hole or self-intersection?)",
                            self.x
                        ),
                    })
                }
            }
        }
        if open.is_some() {
            return Err(Error::HullGeometry {
                name: "section".into(),
                reason: format!(
                    "at x = {:.3} m the section leaves the waterline without coming back to it",
                    self.x
                ),
            });
        }
        Ok(out)
    }

    /// Immersed area of the whole section (both sides), m².
    pub fn area(&self) -> f64 {
        let mut a = 0.0;
        for p in &self.pieces {
            for w in p.windows(2) {
                a += 0.5 * (w[0][0] * w[1][1] - w[1][0] * w[0][1]);
            }
        }
        2.0 * a.abs()
    }

    /// Waterline half-breadth (m): the largest y of a contour point on the waterline.
    pub fn half_beam(&self) -> f64 {
        let tol = 1e-7 * self.length().max(1e-9);
        self.pieces
            .iter()
            .flat_map(|p| [p[0], p[p.len() - 1]])
            .filter(|q| q[1].abs() <= tol)
            .map(|q| q[0])
            .fold(0.0, f64::max)
    }

    /// Deepest point below the waterline (m, positive).
    pub fn draft(&self) -> f64 {
        self.pieces
            .iter()
            .flatten()
            .map(|q| -q[1])
            .fold(0.0, f64::max)
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

fn polyline_length(p: &[[f64; 2]]) -> f64 {
    p.windows(2).map(|w| dist(w[0], w[1])).sum()
}

/// Cut `mesh` (hull frame, z up) at x = `x` with the water surface at height `z_wl` (m above
/// the baseline at that station). `name` is used in error messages.
pub fn cut_section(mesh: &Mesh, x: f64, z_wl: f64, name: &str) -> Result<CutSection> {
    let (lo, hi) = mesh.bounds();
    let scale = (hi - lo).norm().max(1e-9);
    // Keep vertices off the cutting plane: nudge the station (by a micrometre-scale amount).
    let mut xs = x;
    for _ in 0..8 {
        if mesh
            .vertices
            .iter()
            .any(|v| (v.x - xs).abs() <= 1e-9 * scale)
        {
            xs += 1e-7 * scale;
        } else {
            break;
        }
    }
    let mut segs: Vec<([f64; 2], [f64; 2])> = Vec::new();
    for i in 0..mesh.triangles.len() {
        let c = mesh.corners(i);
        let d = [c[0].x - xs, c[1].x - xs, c[2].x - xs];
        if (d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0) || (d[0] < 0.0 && d[1] < 0.0 && d[2] < 0.0) {
            continue;
        }
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(2);
        for k in 0..3 {
            let (p, q) = (k, (k + 1) % 3);
            if (d[p] < 0.0) != (d[q] < 0.0) {
                let t = d[p] / (d[p] - d[q]);
                let v = c[p] + (c[q] - c[p]) * t;
                pts.push([v.y, v.z - z_wl]);
            }
        }
        if pts.len() != 2 {
            continue;
        }
        let n = (c[1] - c[0]).cross(&(c[2] - c[0]));
        let (mut a, mut b) = (pts[0], pts[1]);
        let t = [b[0] - a[0], b[1] - a[1]];
        // Fluid normal of a → b is (t_z, −t_y); it must agree with the outward normal.
        if t[1] * n.y - t[0] * n.z < 0.0 {
            std::mem::swap(&mut a, &mut b);
        }
        if let Some(s) = clip(a, b) {
            if dist(s.0, s.1) > 1e-12 * scale {
                segs.push(s);
            }
        }
    }
    let pieces = chain(segs, 1e-9 * scale).map_err(|reason| Error::HullGeometry {
        name: name.to_string(),
        reason: format!("section at x = {x:.3} m: {reason}"),
    })?;
    // Drop the slivers the nudge of the station leaves next to mesh vertices.
    let pieces = pieces
        .into_iter()
        .map(|p| {
            let mut out: Vec<[f64; 2]> = vec![p[0]];
            for q in &p[1..] {
                if dist(*q, out[out.len() - 1]) > 1e-5 * scale {
                    out.push(*q);
                }
            }
            let last = p[p.len() - 1];
            if out.len() == 1 {
                out.push(last);
            } else {
                let n = out.len();
                out[n - 1] = last;
            }
            out
        })
        .collect();
    Ok(CutSection { x: xs, pieces })
}

/// Clip a segment to y ≥ 0, z ≤ 0 (Liang–Barsky).
fn clip(a: [f64; 2], b: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = [b[0] - a[0], b[1] - a[1]];
    // Constraints p·t ≤ q: −y ≤ 0 and z ≤ 0.
    for (p, q) in [(-d[0], a[0]), (d[1], -a[1])] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 >= t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * d[0], (a[1] + t * d[1]).min(0.0)];
    let (mut p, mut q) = (at(t0), at(t1));
    p[0] = p[0].max(0.0);
    q[0] = q[0].max(0.0);
    Some((p, q))
}

/// Chain oriented segments into polylines whose ends lie on y = 0 or z = 0.
fn chain(
    segs: Vec<([f64; 2], [f64; 2])>,
    tol: f64,
) -> std::result::Result<Vec<Vec<[f64; 2]>>, String> {
    // A segment shorter than the joining tolerance cannot be placed in the chain: the
    // segment after it starts within the tolerance of the end of the one before, so the
    // chain steps over it and it was left alone, then taken for a closed loop. Such slivers
    // come from cutting a few micrometres off a station of the mesh (the nudge of the cut
    // plane in `cut_section`), along the flat bottom and sides of a full form's parallel
    // middle body; dropping them leaves gaps within the tolerance, which the chain bridges.
    let segs: Vec<([f64; 2], [f64; 2])> =
        segs.into_iter().filter(|s| dist(s.0, s.1) > tol).collect();
    let n = segs.len();
    let mut used = vec![false; n];
    let near = |p: [f64; 2], q: [f64; 2]| dist(p, q) <= tol;
    let has_pred = |i: usize| (0..n).any(|j| j != i && near(segs[j].1, segs[i].0));
    let on_edge = |p: [f64; 2]| p[0].abs() <= tol || p[1].abs() <= tol;
    let mut out = Vec::new();
    // Start from segments without a predecessor, then mop up closed loops (none expected).
    let starts: Vec<usize> = (0..n).filter(|&i| !has_pred(i)).collect();
    for s in starts.into_iter().chain(0..n) {
        if used[s] {
            continue;
        }
        used[s] = true;
        let mut line = vec![segs[s].0, segs[s].1];
        loop {
            let end = *line.last().unwrap_or(&segs[s].1);
            let next = (0..n).find(|&j| !used[j] && near(segs[j].0, end));
            match next {
                Some(j) => {
                    used[j] = true;
                    line.push(segs[j].1);
                }
                None => break,
            }
        }
        let (first, last) = (line[0], line[line.len() - 1]);
        if near(first, last) {
            return Err("a closed loop entirely under water and off the centreline cannot be handled (a separate submerged body?)".into());
        }
        if !on_edge(first) || !on_edge(last) {
            return Err(format!(
                "the contour stops at ({:.3}, {:.3}) m inside the water: the mesh is open there",
                if on_edge(first) { last[0] } else { first[0] },
                if on_edge(first) { last[1] } else { first[1] }
            ));
        }
        out.push(line);
    }
    Ok(out)
}
