//! An imported mesh (STL, GDF) turned into a sections hull: the mesh is cut by `n` evenly
//! spaced transverse planes (the cut of `hydrodynamics::cut`, the whole starboard half up to
//! the deck), each cut kept from the keel to the deck edge, and the sections are panelled at
//! a chosen density like any `.hull.json` file. A 200 000-facet scan then runs in the time
//! domain on a mesh of a few thousand panels. What that changes (volume, draft, GM, GZ at
//! 30°) is measured against the full mesh by `api::mesh_figures`, and the page shows it.
//!
//! The error is that of the sections: the hull between two stations is ruled (straight lines
//! between the stations), and the two end stations sit a small inset inside the mesh's ends
//! ([`END_INSET`]), so a bulb, a transom edge or a stem is rounded off by at most one station
//! spacing. Cuts of several pieces (a twin hull, a bulb apart from the hull at that station)
//! keep the longest; the notes say so.
//! Depends on: `hull` (the hull, its sections file), `hydrodynamics::cut` (the mesh cut),
//! `error`.

use super::{Hull, HullFile, MeshDensity, Section, HULL_FORMAT_TAG};
use crate::error::user_text;
use crate::{Error, Result};

/// Inset of the end stations from the mesh's ends, as a share of its length: a plane through
/// the very end of the mesh cuts nothing.
pub const END_INSET: f64 = 1e-3;

/// The sections hull of `n` stations cut from a mesh hull, panelled at `density`, in the
/// mesh hull's own frame (its AP, Lpp, keel and loading), with notes on what was done.
pub fn resection(hull: &Hull, n: usize, density: MeshDensity) -> Result<Hull> {
    let (lo, hi) = hull.mesh.bounds();
    let length = hi.x - lo.x;
    let n = n.max(2);
    let bad = |reason: String| Error::HullGeometry {
        name: user_text(&hull.name),
        reason,
    };
    let top = hi.z + 0.01 * (hi.z - lo.z).max(1e-6);
    let mut sections = Vec::with_capacity(n);
    let mut split = 0;
    for i in 0..n {
        let t = END_INSET + (1.0 - 2.0 * END_INSET) * i as f64 / (n - 1) as f64;
        let x = lo.x + t * length;
        let cut = crate::hydrodynamics::cut::cut_section(&hull.mesh, x, top, &hull.name)?;
        if cut.pieces.len() > 1 {
            split += 1;
        }
        let Some(piece) = cut
            .pieces
            .iter()
            .max_by(|a, b| piece_length(a).total_cmp(&piece_length(b)))
        else {
            continue;
        };
        // Back to heights above the baseline, keel first.
        let mut pts: Vec<[f64; 2]> = piece.iter().map(|q| [q[0].max(0.0), q[1] + top]).collect();
        if pts[0][1] > pts[pts.len() - 1][1] {
            pts.reverse();
        }
        // Keep it to the deck edge: the outermost upper point (largest y + z), as the deck
        // edge of a bare mesh is taken; the deck beyond it is closed flat by the panelling.
        let edge = pts
            .iter()
            .enumerate()
            .max_by(|a, b| (a.1[0] + a.1[1]).total_cmp(&(b.1[0] + b.1[1])))
            .map_or(pts.len() - 1, |(k, _)| k);
        pts.truncate(edge + 1);
        pts[0][0] = 0.0;
        if pts.len() < 2 || pts.iter().all(|q| q[0] < 1e-9) {
            continue;
        }
        sections.push(Section {
            x_m: cut.x,
            points: pts,
        });
    }
    if sections.len() < 2 {
        return Err(bad(format!(
            "cutting it into {n} sections left {} with any breadth: not a ship-like hull along x",
            sections.len()
        )));
    }
    let file = HullFile {
        format: HULL_FORMAT_TAG.to_string(),
        name: hull.name.clone(),
        source: format!("{} cut into {n} sections", hull.name),
        lpp_m: hull.lpp_m,
        particulars: hull.particulars.clone(),
        sections,
    };
    file.validate(&hull.name)?;
    let mut out = file.to_hull(density)?;
    // The mesh hull's frame and particulars: the same AP, Lpp and loading as the full mesh.
    out.lpp_m = hull.lpp_m;
    out.ap_x_m = hull.ap_x_m;
    out.depth_m = hull.depth_m;
    // Still a mesh hull: its perpendiculars and LCG are read as the full mesh's are.
    out.from_mesh = true;
    let mut notes = hull.notes.clone();
    notes.push(format!(
        "{}: cut into {} sections ({n} stations, {:.3} m apart) and panelled {:?}: {} panels instead of the file's {}",
        user_text(&hull.name),
        file.sections.len(),
        length * (1.0 - 2.0 * END_INSET) / (n - 1) as f64,
        density,
        out.mesh.panel_count(),
        hull.mesh.panel_count()
    ));
    if split > 0 {
        notes.push(format!(
            "{}: {split} of the cuts had more than one piece (twin hulls, or an appendage apart from the hull): the longest piece was kept",
            user_text(&hull.name)
        ));
    }
    out.notes = notes;
    Ok(out)
}

fn piece_length(p: &[[f64; 2]]) -> f64 {
    p.windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum()
}
