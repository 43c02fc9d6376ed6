//! The project's own hull file (`.hull.json`): transverse sections (starboard half-breadths,
//! keel to deck edge) plus particulars and design loading; the importer from the sections CSV
//! of `hulls/source/dtmb5415`; and the mesh builder that turns sections into a closed panel
//! mesh (sides, flat deck, flat end caps) at a chosen panel density.
//!
//! Everything read is checked before it is used, each refusal naming the file and the field
//! or line: the file's size ([`JSON_CAP`], [`CSV_CAP`]) and point count ([`MAX_POINTS`]),
//! objects only where the format has objects (a positional array is refused), finite
//! numbers, sections aft to forward that do not cross themselves, the keel at the baseline,
//! and the particulars in their physical ranges ([`Particulars::validate`]).
//! Depends on: serde, `hull::mesh`, `input` (caps, objects only, byte-order mark), `error`.

use super::{Hull, Mesh, Particulars};
use crate::error::{shown_number, user_text};
use crate::input::SizeCap;
use crate::{Error, Result};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Format tag written in every hull file.
pub const HULL_FORMAT: &str = "heelwave-hull/1";

/// Most section points a hull file may hold, all sections together. The mesh is built at a
/// fixed resolution (at most 161 stations × 49 points, [`MeshDensity::Fine`]), so more
/// points only cost reading time; a measured offsets table has a few thousand points and the
/// shipped DTMB 5415 file 6 588. Half a million is two orders of magnitude of headroom.
pub const MAX_POINTS: usize = 500_000;

/// Most bytes of a `.hull.json` file: [`MAX_POINTS`] × 64 bytes (a point written with full
/// f64 digits, `[-12.345678901234567,-1.2345678901234567]`, is 43 characters; the rest is
/// indentation, the section headers and the particulars).
pub const JSON_CAP: SizeCap = SizeCap {
    bytes: (64 * MAX_POINTS) as u64,
    why: "500 000 section points × 64 bytes",
};

/// Most bytes of a sections CSV (`station,x_fromAP,part,k,y,z`): [`MAX_POINTS`] rows of at
/// most 128 bytes (six fields in full f64 precision are about 110 characters).
pub const CSV_CAP: SizeCap = SizeCap {
    bytes: (128 * MAX_POINTS) as u64,
    why: "500 000 rows × 128 bytes",
};

/// How far (as a share of the depth) the keel at midships may lie from z = 0 in a hull file.
/// Heights are measured from the baseline, the line through the keel at midships, from which
/// KG and the drafts are measured too; appendages such as a sonar dome may reach below it
/// (DTMB 5415's dome reaches 3.02 m below, 19 % of its depth, but it is at the bow).
pub const KEEL_OFFSET_SHARE: f64 = 0.1;

/// One transverse section: the starboard half (y ≥ 0) from the keel to the deck edge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// Longitudinal position from the aft perpendicular (m).
    pub x_m: f64,
    /// Points `[y, z]` (m): half-breadth and height above the baseline, keel first, deck edge last.
    pub points: Vec<[f64; 2]>,
}

/// A hull file: what `hulls/*.hull.json` holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullFile {
    /// Always [`HULL_FORMAT`].
    pub format: String,
    /// Name shown to the user.
    pub name: String,
    /// Where the geometry comes from and how it was made.
    #[serde(default)]
    pub source: String,
    /// Length between perpendiculars (m).
    pub lpp_m: f64,
    /// Design loading and damping.
    #[serde(default, deserialize_with = "particulars_object")]
    pub particulars: Particulars,
    /// Sections, aft to forward (x increasing).
    #[serde(deserialize_with = "section_objects")]
    pub sections: Vec<Section>,
}

fn particulars_object<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<Particulars, D::Error> {
    crate::input::object(d, "`particulars`")
}

fn section_objects<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<Vec<Section>, D::Error> {
    crate::input::objects(
        d,
        "`sections`: each section, `{\"x_m\": …, \"points\": […]}`,",
    )
}

/// How finely the sections are panelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshDensity {
    /// For the time domain (about 2 500 panels on DTMB 5415).
    Coarse,
    /// Between the two.
    Medium,
    /// For convergence checks (about 25 000 panels on DTMB 5415).
    Fine,
}

impl MeshDensity {
    /// (stations along the hull, points per half-section).
    pub fn resolution(self) -> (usize, usize) {
        match self {
            MeshDensity::Coarse => (41, 15),
            MeshDensity::Medium => (81, 25),
            MeshDensity::Fine => (161, 49),
        }
    }
}

impl HullFile {
    /// Parse a hull file from JSON text (a leading byte-order mark is skipped). The document
    /// and its `particulars` and sections must be JSON objects; then [`HullFile::validate`].
    pub fn from_json(name: &str, text: &str) -> Result<HullFile> {
        JSON_CAP.check(name, text.len())?;
        let text = crate::input::strip_bom(text);
        let bad = |e: serde_json::Error| Error::HullFormat {
            name: user_text(name),
            reason: e.to_string(),
        };
        let mut de = serde_json::Deserializer::from_str(text);
        let f: HullFile = crate::input::object(&mut de, "the hull file").map_err(bad)?;
        de.end().map_err(bad)?;
        f.validate(name)?;
        Ok(f)
    }

    /// Check the file: the format tag, a positive finite Lpp, at least two sections with x
    /// finite and strictly increasing, each with at least two finite points, y ≥ 0, positive
    /// length and no crossing of itself, at most [`MAX_POINTS`] points in all, an Lpp between
    /// half and all of the sections' length, the keel at
    /// midships within [`KEEL_OFFSET_SHARE`] of the depth from z = 0, and the particulars
    /// ([`Particulars::validate`]). Each refusal names the file and the section or field.
    pub fn validate(&self, name: &str) -> Result<()> {
        let bad = |reason: String| Error::HullFormat {
            name: user_text(name),
            reason,
        };
        let n = shown_number;
        if self.format != HULL_FORMAT {
            return Err(bad(format!(
                "format is `{}`, expected `{HULL_FORMAT}`",
                user_text(&self.format)
            )));
        }
        if !(self.lpp_m.is_finite() && self.lpp_m > 0.0) {
            return Err(bad(format!("lpp_m = {} must be positive", n(self.lpp_m))));
        }
        if self.sections.len() < 2 {
            return Err(bad(format!(
                "{} section(s): at least two are needed",
                self.sections.len()
            )));
        }
        let points: usize = self.sections.iter().map(|s| s.points.len()).sum();
        if points > MAX_POINTS {
            return Err(bad(format!(
                "{points} section points, more than the limit of {MAX_POINTS}: the mesh is built at most 161 × 49, so thin the offsets"
            )));
        }
        for (i, s) in self.sections.iter().enumerate() {
            if !s.x_m.is_finite() {
                return Err(bad(format!("section {i}: x_m is not a finite number")));
            }
            if i > 0 && s.x_m <= self.sections[i - 1].x_m {
                return Err(bad(format!(
                    "section {i}: x_m = {} is not aft-to-forward (previous {})",
                    n(s.x_m),
                    n(self.sections[i - 1].x_m)
                )));
            }
            if s.points.len() < 2 {
                return Err(bad(format!(
                    "section {i} at x = {} m has fewer than two points",
                    n(s.x_m)
                )));
            }
            for (k, p) in s.points.iter().enumerate() {
                if !(p[0].is_finite() && p[1].is_finite()) {
                    return Err(bad(format!(
                        "section {i} at x = {} m: point {k} is not finite",
                        n(s.x_m)
                    )));
                }
                if p[0] < -1e-9 {
                    return Err(bad(format!(
                        "section {i} at x = {} m has y = {} < 0: give the starboard half only",
                        n(s.x_m),
                        n(p[0])
                    )));
                }
            }
            if polyline_length(&s.points) <= 0.0 {
                return Err(bad(format!(
                    "section {i} at x = {} m has zero length",
                    n(s.x_m)
                )));
            }
            match polyline_crossing(&s.points) {
                None => {}
                Some((usize::MAX, _)) => {
                    return Err(bad(format!(
                        "section {i} at x = {} m folds over itself so often that its outline cannot be checked: points must run keel to deck along the outline",
                        n(s.x_m)
                    )))
                }
                Some((a, b)) => {
                    let p = |k: usize| format!("({}, {})", n(s.points[k][0]), n(s.points[k][1]));
                    return Err(bad(format!(
                        "section {i} at x = {} m crosses itself: its segment {a} from {} to {} meets segment {b} from {} to {} (points must run keel to deck along the outline)",
                        n(s.x_m),
                        p(a),
                        p(a + 1),
                        p(b),
                        p(b + 1)
                    )));
                }
            }
        }
        // The perpendiculars lie within the hull: Lpp at most its length over the sections
        // (a little more for rounding), and not under half of it (overhangs are shorter).
        let span = self.sections[self.sections.len() - 1].x_m - self.sections[0].x_m;
        if self.lpp_m > 1.01 * span || self.lpp_m < 0.5 * span {
            return Err(bad(format!(
                "lpp_m = {} m does not fit the sections, which run over {} m (x {} to {} m): the length between perpendiculars lies within the hull, at least half its length",
                n(self.lpp_m),
                n(span),
                n(self.sections[0].x_m),
                n(self.sections[self.sections.len() - 1].x_m)
            )));
        }
        let (keel, depth) = self.keel_at_midships();
        if keel.abs() > KEEL_OFFSET_SHARE * depth {
            return Err(bad(format!(
                "the keel at midships is at z = {} m, but heights are measured from the baseline, the line through the keel at midships (z = 0), as KG and the drafts are: subtract {} m from every z",
                n(keel),
                n(keel)
            )));
        }
        self.particulars.validate(name)
    }

    /// Lowest z of the hull at midships (x = Lpp/2), interpolated between the two sections
    /// around it (the nearest end section when midships is outside them), and the height of
    /// the hull there above that keel (m).
    fn keel_at_midships(&self) -> (f64, f64) {
        let mid = self.lpp_m / 2.0;
        let low = |s: &Section| s.points.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        let high = |s: &Section| {
            s.points
                .iter()
                .map(|p| p[1])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let secs = &self.sections;
        let k = secs.partition_point(|s| s.x_m <= mid);
        let (a, b) = match k {
            0 => (&secs[0], &secs[0]),
            k if k == secs.len() => (&secs[k - 1], &secs[k - 1]),
            k => (&secs[k - 1], &secs[k]),
        };
        let t = if b.x_m > a.x_m {
            ((mid - a.x_m) / (b.x_m - a.x_m)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let keel = low(a) + t * (low(b) - low(a));
        let top = high(a) + t * (high(b) - high(a));
        (keel, top - keel)
    }

    /// Import the sections CSV format of `hulls/source/dtmb5415`
    /// (`station,x_fromAP,part,k,y,z`, `#` comments). Pieces of a split section (`part > 0`)
    /// are joined keel to deck in part order.
    /// Every field must be a finite number (station, part and k whole numbers ≥ 0), at most
    /// [`MAX_POINTS`] rows and [`CSV_CAP`] bytes; a leading byte-order mark is skipped.
    pub fn from_sections_csv(name: &str, text: &str, lpp_m: f64) -> Result<HullFile> {
        CSV_CAP.check(name, text.len())?;
        let text = crate::input::strip_bom(text);
        let bad = |line: usize, reason: String| Error::HullFormat {
            name: user_text(name),
            reason: format!("line {line}: {reason}"),
        };
        let mut rows: Vec<(f64, usize, usize, f64, f64)> = Vec::new();
        let mut header_seen = false;
        for (ln, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            if !header_seen {
                header_seen = true;
                if line.starts_with("station") {
                    continue;
                }
            }
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            if f.len() < 6 {
                return Err(bad(
                    ln + 1,
                    format!("expected 6 columns, found {}", f.len()),
                ));
            }
            const COLUMNS: [&str; 6] = ["station", "x_fromAP", "part", "k", "y", "z"];
            let num = |c: usize| match f[c].parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(bad(
                    ln + 1,
                    format!(
                        "{} `{}` is not a finite number",
                        COLUMNS[c],
                        user_text(f[c])
                    ),
                )),
                Err(_) => Err(bad(
                    ln + 1,
                    format!("{} `{}` is not a number", COLUMNS[c], user_text(f[c])),
                )),
            };
            let whole = |c: usize| {
                let v = num(c)?;
                if v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f64 {
                    Ok(v as usize)
                } else {
                    Err(bad(
                        ln + 1,
                        format!(
                            "{} `{}` is not a whole number ≥ 0",
                            COLUMNS[c],
                            user_text(f[c])
                        ),
                    ))
                }
            };
            num(0)?;
            rows.push((num(1)?, whole(2)?, whole(3)?, num(4)?, num(5)?));
            if rows.len() > MAX_POINTS {
                return Err(bad(
                    ln + 1,
                    format!("more than {MAX_POINTS} rows (the point limit of a hull file)"),
                ));
            }
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let mut sections: Vec<Section> = Vec::new();
        for (x, _part, _k, y, z) in rows {
            match sections.last_mut() {
                Some(s) if s.x_m == x => s.points.push([y.max(0.0), z]),
                _ => sections.push(Section {
                    x_m: x,
                    points: vec![[y.max(0.0), z]],
                }),
            }
        }
        let f = HullFile {
            format: HULL_FORMAT.to_string(),
            name: name.to_string(),
            source: String::new(),
            lpp_m,
            particulars: Particulars::default(),
            sections,
        };
        f.validate(name)?;
        Ok(f)
    }

    /// Build the closed panel mesh and the hull at the given density.
    pub fn to_hull(&self, density: MeshDensity) -> Result<Hull> {
        let (nx, m) = density.resolution();
        let (mesh, deck_edge) = self.build_mesh(nx, m);
        let mid = self.lpp_m / 2.0;
        let depth = deck_edge
            .iter()
            .min_by(|a, b| (a.x - mid).abs().partial_cmp(&(b.x - mid).abs()).unwrap())
            .map(|p| p.z)
            .unwrap_or(0.0);
        let mut mesh = mesh;
        let report = super::check_mesh(&self.name, &mut mesh)?;
        let mut notes = vec![format!(
            "{}: {} sections panelled as {} panels ({:?})",
            user_text(&self.name),
            self.sections.len(),
            report.panels,
            density
        )];
        notes.extend(report.repairs);
        Ok(Hull {
            name: user_text(&self.name),
            mesh,
            lpp_m: self.lpp_m,
            ap_x_m: 0.0,
            depth_m: depth,
            deck_edge,
            particulars: self.particulars.clone(),
            notes,
            from_mesh: false,
        })
    }

    /// Panel the sections: `nx` stations (given sections subsampled, or new ones interpolated
    /// linearly between them), `m` points per half-section by arc length with corners kept.
    /// Returns the mesh (outward winding by construction) and the starboard deck-edge points.
    pub fn build_mesh(&self, nx: usize, m: usize) -> (Mesh, Vec<Vector3<f64>>) {
        let m = m.max(2);
        let params = common_parameters(&self.sections, m);
        let rings: Vec<(f64, Vec<[f64; 2]>)> = self
            .sections
            .iter()
            .map(|s| (s.x_m, keep_area(&s.points, resample(&s.points, &params))))
            .collect();
        let stations = choose_stations(&rings, nx.max(2));
        let ns = stations.len();
        // Vertex index: station i, side (0 = starboard, 1 = port), point j.
        let mut mesh = Mesh::default();
        let idx = |i: usize, side: usize, j: usize| ((i * 2 + side) * m + j) as u32;
        for (x, ring) in &stations {
            for side in 0..2 {
                let sgn = if side == 0 { 1.0 } else { -1.0 };
                for p in ring {
                    mesh.vertices.push(Vector3::new(*x, sgn * p[0], p[1]));
                }
            }
        }
        let quad = |mesh: &mut Mesh, a: u32, b: u32, c: u32, d: u32| {
            // a→b→c→d counter-clockwise seen from outside.
            mesh.triangles.push([a, b, c]);
            mesh.triangles.push([a, c, d]);
        };
        for i in 0..ns - 1 {
            for j in 0..m - 1 {
                // Starboard side: outward is +y, so go up (j) first then forward (i).
                quad(
                    &mut mesh,
                    idx(i, 0, j),
                    idx(i, 0, j + 1),
                    idx(i + 1, 0, j + 1),
                    idx(i + 1, 0, j),
                );
                // Port side: the mirror image, opposite winding.
                quad(
                    &mut mesh,
                    idx(i, 1, j),
                    idx(i + 1, 1, j),
                    idx(i + 1, 1, j + 1),
                    idx(i, 1, j + 1),
                );
            }
            // Deck strip between the deck edges (outward +z).
            let t = m - 1;
            quad(
                &mut mesh,
                idx(i, 1, t),
                idx(i + 1, 1, t),
                idx(i + 1, 0, t),
                idx(i, 0, t),
            );
            // Bottom strip between the first points when they are off the centreline (-z).
            quad(
                &mut mesh,
                idx(i, 0, 0),
                idx(i + 1, 0, 0),
                idx(i + 1, 1, 0),
                idx(i, 1, 0),
            );
        }
        // End caps: flat fans from the centroid of each end section, using every ring vertex
        // (no T-junctions with the side panels); skipped when the section has no area (a
        // hull ending in a knife edge, whose sides then close by themselves).
        for (i, outward) in [(0usize, -1.0f64), (ns - 1, 1.0)] {
            let mut loop_idx: Vec<u32> = (0..m).map(|j| idx(i, 0, j)).collect();
            loop_idx.extend((0..m).rev().map(|j| idx(i, 1, j)));
            let pts: Vec<Vector3<f64>> = loop_idx
                .iter()
                .map(|&k| mesh.vertices[k as usize])
                .collect();
            // Shoelace in (y, z) and area centroid.
            let (mut a2, mut cy, mut cz) = (0.0, 0.0, 0.0);
            for k in 0..pts.len() {
                let (p, q) = (pts[k], pts[(k + 1) % pts.len()]);
                let c = p.y * q.z - q.y * p.z;
                a2 += c;
                cy += (p.y + q.y) * c;
                cz += (p.z + q.z) * c;
            }
            if a2.abs() < 1e-9 {
                continue;
            }
            let centre = Vector3::new(pts[0].x, cy / (3.0 * a2), cz / (3.0 * a2));
            mesh.vertices.push(centre);
            let c = (mesh.vertices.len() - 1) as u32;
            for k in 0..loop_idx.len() {
                let (p, q) = (loop_idx[k], loop_idx[(k + 1) % loop_idx.len()]);
                // Orient each fan triangle so its normal points along `outward` x.
                let (vp, vq) = (mesh.vertices[p as usize], mesh.vertices[q as usize]);
                let nx = (vp - centre).cross(&(vq - centre)).x;
                if nx * outward >= 0.0 {
                    mesh.triangles.push([c, p, q]);
                } else {
                    mesh.triangles.push([c, q, p]);
                }
            }
        }
        let deck_edge = stations
            .iter()
            .map(|(x, r)| Vector3::new(*x, r[m - 1][0], r[m - 1][1]))
            .collect();
        let (lo, hi) = mesh.bounds();
        mesh.weld(1e-9 * (hi - lo).norm().max(1.0));
        remove_fins(&mut mesh);
        (mesh, deck_edge)
    }
}

/// Remove pairs of triangles on the same three vertices with opposite windings: where a
/// section collapses onto the centreline (a knife-edge end), the starboard and port panels
/// meet as a zero-thickness fin that contributes nothing and would make the mesh non-manifold.
fn remove_fins(mesh: &mut Mesh) {
    use std::collections::HashMap;
    let mut seen: HashMap<[u32; 3], Vec<usize>> = HashMap::new();
    for (i, t) in mesh.triangles.iter().enumerate() {
        let mut k = *t;
        k.sort_unstable();
        seen.entry(k).or_default().push(i);
    }
    let mut drop = vec![false; mesh.triangles.len()];
    for group in seen.values() {
        if group.len() == 2 {
            drop[group[0]] = true;
            drop[group[1]] = true;
        }
    }
    let mut i = 0;
    mesh.triangles.retain(|_| {
        i += 1;
        !drop[i - 1]
    });
}

/// Length of a polyline of `[y, z]` points (m).
fn polyline_length(p: &[[f64; 2]]) -> f64 {
    p.windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum()
}

/// Normalised arc-length positions of the corners (turning angle above 40°) of a section.
fn corners(p: &[[f64; 2]]) -> Vec<f64> {
    let total = polyline_length(p);
    let mut s = 0.0;
    let mut out = Vec::new();
    for k in 1..p.len().saturating_sub(1) {
        let d0 = [p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]];
        let d1 = [p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1]];
        s += (d0[0] * d0[0] + d0[1] * d0[1]).sqrt();
        let n0 = (d0[0] * d0[0] + d0[1] * d0[1]).sqrt();
        let n1 = (d1[0] * d1[0] + d1[1] * d1[1]).sqrt();
        if n0 > 0.0 && n1 > 0.0 {
            let cos = (d0[0] * d1[0] + d0[1] * d1[1]) / (n0 * n1);
            if cos < 40f64.to_radians().cos() {
                out.push(s / total);
            }
        }
    }
    out
}

/// The arc-length parameters (per corner-separated piece) shared by all sections, so that
/// every ring has the same `m` points and corners stay sharp: when every section has the same
/// number of corners, each piece gets a share of the points proportional to its mean length;
/// otherwise the points are spread uniformly.
/// Returns for each of the `m` points (piece index, fraction within the piece).
fn common_parameters(sections: &[Section], m: usize) -> Vec<(usize, f64)> {
    let all: Vec<Vec<f64>> = sections.iter().map(|s| corners(&s.points)).collect();
    let k = all[0].len();
    let same = all.iter().all(|c| c.len() == k) && k + 1 < m;
    if !same || k == 0 {
        return (0..m).map(|j| (0, j as f64 / (m - 1) as f64)).collect();
    }
    // Mean piece fractions.
    let mut frac = vec![0.0; k + 1];
    for c in &all {
        let mut prev = 0.0;
        for (i, &ci) in c.iter().chain(std::iter::once(&1.0)).enumerate() {
            frac[i] += (ci - prev) / all.len() as f64;
            prev = ci;
        }
    }
    // Intervals per piece (at least one each), by largest remainder.
    let total = m - 1;
    let mut n: Vec<usize> = frac
        .iter()
        .map(|f| ((f * total as f64).floor() as usize).max(1))
        .collect();
    while n.iter().sum::<usize>() > total {
        let i = (0..n.len()).max_by_key(|&i| n[i]).unwrap();
        n[i] -= 1;
    }
    while n.iter().sum::<usize>() < total {
        let i = (0..n.len())
            .max_by(|&a, &b| {
                (frac[a] * total as f64 - n[a] as f64)
                    .partial_cmp(&(frac[b] * total as f64 - n[b] as f64))
                    .unwrap()
            })
            .unwrap();
        n[i] += 1;
    }
    let mut out = vec![(0, 0.0)];
    for (piece, &ni) in n.iter().enumerate() {
        for q in 1..=ni {
            out.push((piece, q as f64 / ni as f64));
        }
    }
    out
}

/// Resample a section at the shared parameters.
fn resample(p: &[[f64; 2]], params: &[(usize, f64)]) -> Vec<[f64; 2]> {
    let total = polyline_length(p);
    let mut cum = vec![0.0];
    for w in p.windows(2) {
        let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        cum.push(cum.last().unwrap() + d);
    }
    let c = corners(p);
    let uses_corners = params.iter().any(|&(piece, _)| piece > 0);
    let bounds: Vec<f64> = if uses_corners {
        std::iter::once(0.0)
            .chain(c.iter().copied())
            .chain(std::iter::once(1.0))
            .collect()
    } else {
        vec![0.0, 1.0]
    };
    if !uses_corners {
        // Smooth sections: spread the points evenly in a blend of arc length and turning
        // angle, so that bilges and the sonar dome get more of them than flat sides do
        // (the chordal error of a panel grows with the curvature it spans).
        let mu = blended_measure(p, &cum);
        return params
            .iter()
            .map(|&(_, f)| point_at(p, &cum, invert_measure(&mu, &cum, f)))
            .collect();
    }
    params
        .iter()
        .map(|&(piece, f)| {
            let s = (bounds[piece] + f * (bounds[piece + 1] - bounds[piece])) * total;
            point_at(p, &cum, s)
        })
        .collect()
}

/// Offset the interior points of a resampled section along their normals so that every
/// chord keeps the area between it and the finely sampled section it replaces (the chordal
/// loss of an inscribed polygon, about h³κ/12 per segment, would otherwise lower the volume
/// and raise KB of a coarse mesh). The keel and deck-edge points stay where they are.
fn keep_area(fine: &[[f64; 2]], coarse: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let m = coarse.len();
    if m < 3 {
        return coarse;
    }
    let total = polyline_length(fine);
    let mut cum = vec![0.0];
    for w in fine.windows(2) {
        cum.push(
            cum.last().unwrap()
                + ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt(),
        );
    }
    // Arc-length position of each coarse point on the fine polyline.
    let pos: Vec<f64> = coarse
        .iter()
        .map(|c| {
            let mut best = (f64::INFINITY, 0.0);
            for k in 0..fine.len() - 1 {
                let (a, b) = (fine[k], fine[k + 1]);
                let d = [b[0] - a[0], b[1] - a[1]];
                let l2 = d[0] * d[0] + d[1] * d[1];
                let t = if l2 > 0.0 {
                    (((c[0] - a[0]) * d[0] + (c[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let q = [a[0] + t * d[0], a[1] + t * d[1]];
                let e = (q[0] - c[0]).powi(2) + (q[1] - c[1]).powi(2);
                if e < best.0 {
                    best = (e, cum[k] + t * (cum[k + 1] - cum[k]));
                }
            }
            best.1
        })
        .collect();
    let _ = total;
    // Signed area between each chord and the fine polyline it spans (positive: the fine
    // curve bulges to the right of the chord's direction, i.e. outward for a starboard
    // section running keel to deck).
    let mut lost = vec![0.0; m - 1];
    let mut len = vec![0.0; m - 1];
    for j in 0..m - 1 {
        let (a, b) = (coarse[j], coarse[j + 1]);
        let mut poly = vec![a];
        for k in 0..fine.len() {
            if cum[k] > pos[j] && cum[k] < pos[j + 1] {
                poly.push(fine[k]);
            }
        }
        poly.push(b);
        // Shoelace of the loop a → fine points → b → a (counter-clockwise = bulge to the right).
        let mut a2 = 0.0;
        for k in 0..poly.len() {
            let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
            a2 += p[0] * q[1] - q[0] * p[1];
        }
        lost[j] = 0.5 * a2;
        len[j] = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    }
    let mut out = coarse.clone();
    for j in 1..m - 1 {
        let (hp, hn) = (len[j - 1], len[j]);
        if hp <= 0.0 || hn <= 0.0 {
            continue;
        }
        let d = 0.5 * (lost[j - 1] / hp + lost[j] / hn);
        // Right-hand normal of the direction from the previous to the next point.
        let t = [
            coarse[j + 1][0] - coarse[j - 1][0],
            coarse[j + 1][1] - coarse[j - 1][1],
        ];
        let tl = (t[0] * t[0] + t[1] * t[1]).sqrt();
        if tl <= 0.0 {
            continue;
        }
        let n = [t[1] / tl, -t[0] / tl];
        out[j] = [(coarse[j][0] + d * n[0]).max(0.0), coarse[j][1] + d * n[1]];
    }
    out
}

/// Share of the change of shape in the blended measure of [`choose_stations`].
const STATION_CHANGE_WEIGHT: f64 = 0.5;

/// Share of the turning angle in the blended measure of [`resample`].
const TURNING_WEIGHT: f64 = 0.5;

/// The blended measure μ at each polyline vertex, rising from 0 to 1: (1 − w)·s/L + w·T(s)/T,
/// with T the cumulative turning angle (each vertex's turn split between its two segments).
fn blended_measure(p: &[[f64; 2]], cum: &[f64]) -> Vec<f64> {
    let n = p.len();
    let mut turn = vec![0.0; n];
    for k in 1..n.saturating_sub(1) {
        let a = (p[k][1] - p[k - 1][1]).atan2(p[k][0] - p[k - 1][0]);
        let b = (p[k + 1][1] - p[k][1]).atan2(p[k + 1][0] - p[k][0]);
        let mut d = b - a;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        turn[k] = d.abs();
    }
    // Cumulative turning at the vertices, each turn centred on its vertex.
    let mut t = vec![0.0; n];
    for k in 1..n {
        t[k] = t[k - 1] + 0.5 * (turn[k - 1] + turn[k]);
    }
    let (lt, tt) = (cum[n - 1], t[n - 1]);
    let w = if tt > 1e-9 { TURNING_WEIGHT } else { 0.0 };
    (0..n)
        .map(|k| (1.0 - w) * cum[k] / lt + if w > 0.0 { w * t[k] / tt } else { 0.0 })
        .collect()
}

/// Arc length at which the measure reaches `f` ∈ [0, 1].
fn invert_measure(mu: &[f64], cum: &[f64], f: f64) -> f64 {
    let n = mu.len();
    if f <= 0.0 {
        return 0.0;
    }
    if f >= mu[n - 1] {
        return cum[n - 1];
    }
    let k = mu.partition_point(|&m| m <= f).clamp(1, n - 1);
    let (m0, m1) = (mu[k - 1], mu[k]);
    let t = if m1 > m0 { (f - m0) / (m1 - m0) } else { 0.0 };
    cum[k - 1] + t * (cum[k] - cum[k - 1])
}

/// The point at arc length `s` along the polyline.
fn point_at(p: &[[f64; 2]], cum: &[f64], s: f64) -> [f64; 2] {
    let n = p.len();
    if s <= 0.0 {
        return p[0];
    }
    if s >= cum[n - 1] {
        return p[n - 1];
    }
    let k = cum.partition_point(|&c| c <= s).clamp(1, n - 1);
    let (s0, s1) = (cum[k - 1], cum[k]);
    let t = if s1 > s0 { (s - s0) / (s1 - s0) } else { 0.0 };
    [
        p[k - 1][0] + t * (p[k][0] - p[k - 1][0]),
        p[k - 1][1] + t * (p[k][1] - p[k - 1][1]),
    ]
}

/// Stations for the mesh: all given rings subsampled evenly to `nx` when there are more, or
/// completed with rings interpolated linearly in x when there are fewer.
fn choose_stations(rings: &[(f64, Vec<[f64; 2]>)], nx: usize) -> Vec<(f64, Vec<[f64; 2]>)> {
    let n = rings.len();
    if n >= nx {
        // Keep the sections evenly spread in a blend of length and change of shape, so the
        // ends (the rising stern, the sonar dome, the stem) keep more of them than the
        // parallel middle body does.
        let change: Vec<f64> = rings
            .windows(2)
            .map(|w| {
                w[0].1
                    .iter()
                    .zip(&w[1].1)
                    .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
                    .fold(0.0, f64::max)
            })
            .collect();
        let total_change: f64 = change.iter().sum();
        let length = rings[n - 1].0 - rings[0].0;
        let w = if total_change > 0.0 {
            STATION_CHANGE_WEIGHT
        } else {
            0.0
        };
        let mut mu = vec![0.0; n];
        for i in 1..n {
            mu[i] = mu[i - 1]
                + (1.0 - w) * (rings[i].0 - rings[i - 1].0) / length
                + if w > 0.0 {
                    w * change[i - 1] / total_change
                } else {
                    0.0
                };
        }
        let mut out: Vec<(f64, Vec<[f64; 2]>)> = Vec::with_capacity(nx);
        let mut last = usize::MAX;
        for q in 0..nx {
            let target = q as f64 / (nx - 1) as f64 * mu[n - 1];
            let i = (0..n)
                .min_by(|&a, &b| {
                    (mu[a] - target)
                        .abs()
                        .partial_cmp(&(mu[b] - target).abs())
                        .unwrap()
                })
                .unwrap();
            if i != last {
                out.push(rings[i].clone());
                last = i;
            }
        }
        return out;
    }
    // Fewer sections than stations: split each interval into pieces proportional to its length.
    let (x0, x1) = (rings[0].0, rings[n - 1].0);
    let extra = nx - n;
    let mut out = vec![rings[0].clone()];
    let mut given = 0usize;
    for w in rings.windows(2) {
        let share = (w[1].0 - w[0].0) / (x1 - x0);
        let want = ((share * (extra + n - 1) as f64).round() as usize).max(1);
        given += want - 1;
        for q in 1..want {
            let t = q as f64 / want as f64;
            let ring = w[0]
                .1
                .iter()
                .zip(&w[1].1)
                .map(|(a, b)| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])])
                .collect();
            out.push((w[0].0 + t * (w[1].0 - w[0].0), ring));
        }
        out.push(w[1].clone());
    }
    let _ = given;
    out
}

/// Write a hull file as JSON: one section per line, coordinates rounded to 0.01 mm, so the
/// shipped files are small, stable and diffable.
pub fn to_json(f: &HullFile) -> String {
    let r = |v: f64| (v * 1e5).round() / 1e5;
    let mut s = String::new();
    s.push_str("{\n");
    s.push_str(&format!(
        "  \"format\": {},\n",
        serde_json::to_string(&f.format).unwrap()
    ));
    s.push_str(&format!(
        "  \"name\": {},\n",
        serde_json::to_string(&f.name).unwrap()
    ));
    s.push_str(&format!(
        "  \"source\": {},\n",
        serde_json::to_string(&f.source).unwrap()
    ));
    s.push_str(&format!("  \"lpp_m\": {},\n", f.lpp_m));
    s.push_str(&format!(
        "  \"particulars\": {},\n",
        serde_json::to_string(&f.particulars).unwrap()
    ));
    s.push_str("  \"sections\": [\n");
    for (i, sec) in f.sections.iter().enumerate() {
        let pts: Vec<String> = sec
            .points
            .iter()
            .map(|p| format!("[{},{}]", r(p[0]), r(p[1])))
            .collect();
        s.push_str(&format!(
            "    {{\"x_m\": {}, \"points\": [{}]}}{}\n",
            r(sec.x_m),
            pts.join(","),
            if i + 1 < f.sections.len() { "," } else { "" }
        ));
    }
    s.push_str("  ]\n}\n");
    s
}

/// The first pair of segments (by index: segment k runs from point k to k + 1) of a section
/// outline that meet although they are not neighbours, or neighbours that fold back onto
/// each other; `None` for an outline that does not cross or touch itself. Repeated
/// consecutive points (zero-length segments) are skipped. Exact (`hull::overlap`).
/// `(usize::MAX, usize::MAX)` when the segments overlap so much that the check ran past its
/// budget of pair tests (64 per segment + 10⁶).
pub fn polyline_crossing(points: &[[f64; 2]]) -> Option<(usize, usize)> {
    use super::overlap::{orient2, overlapping_pairs, segments_meet};
    // Segments of non-zero length, as (first point index, second point index).
    let mut segs: Vec<(usize, usize)> = Vec::with_capacity(points.len());
    let mut start = 0;
    for k in 1..points.len() {
        if points[k] != points[start] {
            segs.push((start, k));
            start = k;
        }
    }
    // Neighbours fold back when they are collinear and turn by 180°.
    for w in segs.windows(2) {
        let (a, b, c) = (points[w[0].0], points[w[0].1], points[w[1].1]);
        let back = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0.0;
        if orient2(&a, &b, &c) == 0 && back {
            return Some((w[0].0, w[1].0));
        }
    }
    let boxes: Vec<_> = segs
        .iter()
        .map(|&(i, j)| {
            let (p, q) = (points[i], points[j]);
            (
                [p[0].min(q[0]), p[1].min(q[1])],
                [p[0].max(q[0]), p[1].max(q[1])],
            )
        })
        .collect();
    // Every pair of segments is at most tested once, so the budget only guards the time on
    // a scribble of overlapping segments, which then counts as crossing.
    let budget = 64 * segs.len() as u64 + 1_000_000;
    let (hit, scan) = overlapping_pairs(&boxes, budget, |s, t| {
        if t == s + 1 {
            return false; // neighbours share a point; folds were checked above
        }
        let (a, b) = (segs[s], segs[t]);
        segments_meet(&points[a.0], &points[a.1], &points[b.0], &points[b.1])
    });
    match hit {
        Some((s, t)) => Some((segs[s].0, segs[t].0)),
        // So many segments overlap one another that pairs ran past the budget: an outline
        // that folds over itself this much is refused as crossing.
        None if scan.exhausted => Some((usize::MAX, usize::MAX)),
        None => None,
    }
}
