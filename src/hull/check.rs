//! The checks every hull mesh passes on load, whatever file it came from: finite
//! coordinates, a plausible size in metres, no degenerate or duplicate panels, a closed
//! two-manifold surface, a consistent winding (repaired by a flood over the edge graph when
//! it is not) and outward normals (repaired by flipping when they point in). The pressure
//! integration downstream relies on all of these: a hole or an inward normal silently
//! changes buoyancy.
//!
//! Depends on: `hull::mesh` ([`Mesh`]: panels, volume, bounds), `error`
//! ([`Error::HullGeometry`]).

use super::mesh::Mesh;
use crate::error::{Error, Result};
use nalgebra::Vector3;
use std::collections::{HashMap, VecDeque};

/// Largest plausible bounding-box diagonal of a full-scale hull (m): the largest ships are
/// under 500 m long, so a larger mesh is almost surely in millimetres.
const MAX_DIAGONAL_M: f64 = 2000.0;
/// Smallest accepted bounding-box diagonal (m). Tank models of a few metres are legitimate
/// (the simulation is then at model scale); below half a metre the mesh is in the wrong
/// units (km, or a normalised model) rather than a real hull.
const MIN_DIAGONAL_M: f64 = 0.5;
/// Below this diagonal (m) the mesh is accepted with a note that it is model scale.
const MODEL_SCALE_DIAGONAL_M: f64 = 10.0;

/// What [`check_mesh`] found: the size of the mesh and what it repaired or noticed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshReport {
    /// Number of triangular panels.
    pub panels: usize,
    /// Number of vertices.
    pub vertices: usize,
    /// Total surface area (m²).
    pub area_m2: f64,
    /// Enclosed volume (m³), positive (normals outward) after any repair.
    pub volume_m3: f64,
    /// Changes made to the mesh, one line each (re-orientation, flipping).
    pub repairs: Vec<String>,
    /// Observations that are not errors (model scale, several bodies), one line each.
    pub notes: Vec<String>,
}

fn geom_err(name: &str, reason: impl Into<String>) -> Error {
    Error::HullGeometry {
        name: name.to_string(),
        reason: reason.into(),
    }
}

fn pt(v: &Vector3<f64>) -> String {
    format!("({:.6}, {:.6}, {:.6})", v.x, v.y, v.z)
}

fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("{n} {word}")
    } else {
        format!("{n} {word}s")
    }
}

/// Check that `mesh` is a closed, consistently wound, outward-oriented, non-degenerate
/// surface of plausible size in metres, repairing the winding and the overall orientation
/// when needed, and report its panels, vertices, area (m²) and volume (m³).
///
/// Refused with [`Error::HullGeometry`] (one line, naming `name`): no panels or a panel
/// index out of range; a non-finite coordinate; a bounding-box diagonal above 2000 m
/// (millimetres) or below 0.5 m; degenerate panels (area below 10⁻¹² × diagonal²);
/// duplicate panels (same three vertices in any order); boundary edges (open mesh) or edges
/// shared by more than two panels (non-manifold); a non-orientable surface; a part
/// enclosing no volume. Repaired and listed in [`MeshReport::repairs`]: inconsistent
/// winding (breadth-first re-orientation of each connected part, keeping the majority
/// winding) and inward normals (a part with negative volume is flipped). Several separate
/// closed parts are accepted with a note.
pub fn check_mesh(name: &str, mesh: &mut Mesh) -> Result<MeshReport> {
    let nt = mesh.triangles.len();
    let nv = mesh.vertices.len();
    if nt == 0 {
        return Err(geom_err(name, "mesh has no panels"));
    }
    if let Some((i, t)) = mesh
        .triangles
        .iter()
        .enumerate()
        .find(|(_, t)| t.iter().any(|&k| k as usize >= nv))
    {
        return Err(geom_err(
            name,
            format!("panel {i} refers to vertices {t:?} but the mesh has only {nv} vertices"),
        ));
    }
    if let Some((i, v)) = mesh
        .vertices
        .iter()
        .enumerate()
        .find(|(_, v)| !(v.x.is_finite() && v.y.is_finite() && v.z.is_finite()))
    {
        return Err(geom_err(
            name,
            format!(
                "vertex {i} has a non-finite coordinate ({}, {}, {})",
                v.x, v.y, v.z
            ),
        ));
    }

    // Size and units.
    let (lo, hi) = mesh.bounds();
    let ext = hi - lo;
    let diag = ext.norm();
    let longest = ext.x.max(ext.y).max(ext.z);
    let mut notes = Vec::new();
    if diag > MAX_DIAGONAL_M {
        return Err(geom_err(
            name,
            format!(
                "mesh looks like it is in millimetres (size {:.0} × {:.0} × {:.0} m, diagonal {diag:.0} m): scale it to metres",
                ext.x, ext.y, ext.z
            ),
        ));
    }
    if diag < MIN_DIAGONAL_M {
        return Err(geom_err(
            name,
            format!(
                "mesh is {longest:.3} m long (diagonal {diag:.3} m): heelwave needs full-scale metres (or a model of at least {MIN_DIAGONAL_M} m)"
            ),
        ));
    }
    if diag < MODEL_SCALE_DIAGONAL_M {
        notes.push(format!(
            "mesh is only {longest:.3} m long: taken as a model-scale hull of that size, no scaling applied"
        ));
    }

    // Degenerate panels.
    let min_area = 1e-12 * diag * diag;
    let degenerate: Vec<usize> = (0..nt).filter(|&i| mesh.panel(i).area < min_area).collect();
    if let Some(&first) = degenerate.first() {
        let c = mesh.corners(first);
        return Err(geom_err(
            name,
            format!(
                "{} (area below {min_area:.1e} m²), the first is panel {first} with corners {}, {}, {}",
                plural(degenerate.len(), "degenerate panel"),
                pt(&c[0]),
                pt(&c[1]),
                pt(&c[2])
            ),
        ));
    }

    // Duplicate panels: the same three vertices in any order.
    let mut seen: HashMap<[u32; 3], usize> = HashMap::with_capacity(nt);
    let mut duplicates = 0usize;
    let mut first_dup = None;
    for (i, t) in mesh.triangles.iter().enumerate() {
        let mut key = *t;
        key.sort_unstable();
        if let Some(&j) = seen.get(&key) {
            duplicates += 1;
            first_dup.get_or_insert((j, i));
        } else {
            seen.insert(key, i);
        }
    }
    drop(seen);
    if let Some((j, i)) = first_dup {
        let c = mesh.corners(i);
        return Err(geom_err(
            name,
            format!(
                "{}: e.g. panels {j} and {i} both join {}, {}, {}",
                plural(duplicates, "duplicate panel"),
                pt(&c[0]),
                pt(&c[1]),
                pt(&c[2])
            ),
        ));
    }

    // Edges: (low vertex, high vertex, triangle, whether the triangle runs low → high).
    let mut edges: Vec<(u32, u32, u32, bool)> = Vec::with_capacity(3 * nt);
    for (i, t) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.push((a.min(b), a.max(b), i as u32, a < b));
        }
    }
    edges.sort_unstable_by_key(|e| (e.0, e.1));
    let mut boundary = 0usize;
    let mut first_boundary = None;
    let mut nonmanifold = 0usize;
    let mut first_nonmanifold = None;
    // Per triangle, its neighbours across its edges, with whether the pair runs the shared
    // edge in the same direction (then one of the two must be flipped); a non-degenerate
    // triangle has three edges, so at most three neighbours across manifold edges.
    let mut neighbours: Vec<[(u32, bool); 3]> = vec![[(0, false); 3]; nt];
    let mut n_neighbours = vec![0u8; nt];
    let mut link = |t: u32, n: u32, same: bool| {
        let k = &mut n_neighbours[t as usize];
        neighbours[t as usize][*k as usize] = (n, same);
        *k += 1;
    };
    let mut inconsistent = 0usize;
    for group in edges.chunk_by(|a, b| (a.0, a.1) == (b.0, b.1)) {
        match group.len() {
            1 => {
                boundary += 1;
                first_boundary.get_or_insert((group[0].0, group[0].1));
            }
            2 => {
                let (e, f) = (group[0], group[1]);
                let same = e.3 == f.3;
                inconsistent += same as usize;
                link(e.2, f.2, same);
                link(f.2, e.2, same);
            }
            n => {
                nonmanifold += 1;
                first_nonmanifold.get_or_insert((group[0].0, group[0].1, n));
            }
        }
    }
    drop(edges);
    let v = |k: u32| pt(&mesh.vertices[k as usize]);
    if let Some((a, b)) = first_boundary {
        let also = if nonmanifold > 0 {
            format!(
                " (and {} shared by more than two panels)",
                plural(nonmanifold, "edge")
            )
        } else {
            String::new()
        };
        return Err(geom_err(
            name,
            format!(
                "open mesh: {}, e.g. between {} and {}{also} — the hull must be closed up to the deck",
                plural(boundary, "boundary edge"),
                v(a),
                v(b)
            ),
        ));
    }
    if let Some((a, b, n)) = first_nonmanifold {
        return Err(geom_err(
            name,
            format!(
                "non-manifold: {} shared by more than two panels, e.g. the edge between {} and {} is used by {n} panels — each edge must join exactly two",
                plural(nonmanifold, "edge"),
                v(a),
                v(b)
            ),
        ));
    }

    // Connected parts and the winding of each panel relative to its part's first panel, by
    // a breadth-first flood over the edge graph.
    const UNSEEN: u32 = u32::MAX;
    let mut part = vec![UNSEEN; nt];
    let mut flip = vec![false; nt];
    let mut parts: Vec<Vec<u32>> = Vec::new();
    let mut queue = VecDeque::new();
    for seed in 0..nt {
        if part[seed] != UNSEEN {
            continue;
        }
        let id = parts.len() as u32;
        let mut members = vec![seed as u32];
        part[seed] = id;
        queue.push_back(seed as u32);
        while let Some(t) = queue.pop_front() {
            let t_links = &neighbours[t as usize][..n_neighbours[t as usize] as usize];
            for &(n, same) in t_links {
                let want = flip[t as usize] ^ same;
                if part[n as usize] == UNSEEN {
                    part[n as usize] = id;
                    flip[n as usize] = want;
                    members.push(n);
                    queue.push_back(n);
                } else if flip[n as usize] != want {
                    let c = mesh.corners(n as usize);
                    return Err(geom_err(
                        name,
                        format!(
                            "non-orientable surface (like a Möbius strip): no consistent winding exists, e.g. around panel {n} at {}",
                            pt(&((c[0] + c[1] + c[2]) / 3.0))
                        ),
                    ));
                }
            }
        }
        parts.push(members);
    }
    drop(neighbours);
    drop(n_neighbours);

    let mut repairs = Vec::new();
    if inconsistent > 0 {
        // Keep the winding most panels of each part already have.
        let mut reoriented = 0usize;
        for members in &parts {
            let flipped = members.iter().filter(|&&t| flip[t as usize]).count();
            let invert = 2 * flipped > members.len();
            for &t in members {
                if flip[t as usize] != invert {
                    mesh.triangles[t as usize].swap(1, 2);
                    reoriented += 1;
                }
            }
        }
        repairs.push(format!(
            "re-oriented {} to a consistent winding",
            plural(reoriented, "panel")
        ));
    }

    // Outward normals: each closed part must enclose a positive volume.
    let min_volume = 1e-9 * diag * diag * diag;
    let mut inward = Vec::new();
    for (k, members) in parts.iter().enumerate() {
        let mut vol = 0.0;
        for &t in members {
            let [a, b, c] = mesh.corners(t as usize);
            vol += a.dot(&(b - a).cross(&(c - a))) / 6.0;
        }
        if vol.abs() <= min_volume {
            let which = if parts.len() > 1 {
                format!(
                    "part {} of {} ({} panels)",
                    k + 1,
                    parts.len(),
                    members.len()
                )
            } else {
                "the mesh".to_string()
            };
            return Err(geom_err(
                name,
                format!(
                    "{which} encloses no volume (signed volume {vol:.3e} m³): the surface folds back on itself"
                ),
            ));
        }
        if vol < 0.0 {
            inward.push(k);
        }
    }
    if !inward.is_empty() {
        let mut count = 0usize;
        for &k in &inward {
            for &t in &parts[k] {
                mesh.triangles[t as usize].swap(1, 2);
                count += 1;
            }
        }
        if inward.len() == parts.len() {
            repairs.push(format!(
                "normals pointed inward: flipped all {}",
                plural(count, "panel")
            ));
        } else {
            repairs.push(format!(
                "normals of {} of {} parts pointed inward: flipped their {}",
                inward.len(),
                parts.len(),
                plural(count, "panel")
            ));
        }
    }
    if parts.len() > 1 {
        notes.push(format!(
            "mesh has {} separate closed parts (e.g. demihulls); each is taken as a solid body",
            parts.len()
        ));
    }

    let (volume, _) = mesh.volume_and_centroid();
    if volume <= 0.0 {
        return Err(geom_err(
            name,
            format!("mesh encloses no positive volume ({volume:.3e} m³) after repair"),
        ));
    }
    Ok(MeshReport {
        panels: nt,
        vertices: nv,
        area_m2: mesh.area(),
        volume_m3: volume,
        repairs,
        notes,
    })
}
