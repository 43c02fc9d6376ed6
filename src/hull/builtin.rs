//! The built-in hulls shipped in `hulls/` (embedded in the binary and the wasm module), the
//! generators that make their files reproducibly, and the loader that turns a scenario's
//! `hull` string (built-in name, file path contents) into a [`Hull`]. A built-in hull is
//! built once per process and density, then copied.
//! Depends on: `hull::sections`, `hull::stl`, `hull::gdf`, `hull::check`.

use super::{
    check_mesh, gdf, stl, Hull, HullFile, MeshDensity, Particulars, Section, HULL_FORMAT_TAG,
};
use crate::error::round_trip;
use crate::input::SizeCap;
use crate::{Error, Result};
use std::sync::{Arc, Mutex};

const DTMB5415_JSON: &str = include_str!("../../hulls/dtmb5415.hull.json");
const BOX_BARGE_JSON: &str = include_str!("../../hulls/box_barge.hull.json");
const WIGLEY_JSON: &str = include_str!("../../hulls/wigley.hull.json");

/// Names of the built-in hulls.
pub fn builtin_names() -> &'static [&'static str] {
    &["dtmb5415", "box_barge", "wigley"]
}

/// The hull file of a built-in hull, if `name` is one.
pub fn builtin_file(name: &str) -> Option<HullFile> {
    let text = match name {
        "dtmb5415" => DTMB5415_JSON,
        "box_barge" => BOX_BARGE_JSON,
        "wigley" => WIGLEY_JSON,
        _ => return None,
    };
    Some(HullFile::from_json(name, text).expect("built-in hull files are valid (tested)"))
}

/// The built-in hulls built so far, by name and density (at most 3 × 3: the names and
/// densities there are). A built-in hull is the same every time (embedded text, a fixed
/// panelling), and building one parses its JSON, panels the sections and checks the mesh
/// (self-intersection included): in the page's workers that was most of the first call and
/// about 0.1 s of every call after it, for each of the four calls of a form change.
static BUILT: Mutex<Vec<(&'static str, MeshDensity, Arc<Hull>)>> = Mutex::new(Vec::new());

/// A built-in hull at the given panel density (built once per process, then a copy).
pub fn builtin_hull(name: &str, density: MeshDensity) -> Result<Hull> {
    let Some(&known) = builtin_names().iter().find(|n| **n == name) else {
        return Err(Error::UnknownHull(
            name.to_string(),
            builtin_names().join(", "),
        ));
    };
    let kept = |built: &[(&str, MeshDensity, Arc<Hull>)]| {
        built
            .iter()
            .find(|(n, d, _)| *n == known && *d == density)
            .map(|(_, _, h)| Arc::clone(h))
    };
    // A poisoned lock only means another thread panicked while holding it: the list itself
    // is always whole (entries are pushed complete).
    if let Some(h) = kept(&BUILT.lock().unwrap_or_else(|e| e.into_inner())) {
        return Ok(Hull::clone(&h));
    }
    let file = builtin_file(known).expect("a built-in name has its file");
    let hull = Arc::new(file.to_hull(density)?);
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    if kept(&built).is_none() {
        built.push((known, density, Arc::clone(&hull)));
    }
    Ok(Hull::clone(&hull))
}

/// The hull file formats, told by extension or, without a known one, by the contents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Json,
    Stl,
    Gdf,
}

/// The format of a hull file: `.json`, `.stl`, `.gdf` by extension; otherwise JSON when the
/// text starts with `{`, STL when it starts with `solid` or is not UTF-8 text (binary STL),
/// GDF for any other text. `head` may be the first bytes only.
fn format_of(name: &str, head: &[u8]) -> Format {
    let lower = name.to_ascii_lowercase();
    let head = head.strip_prefix(b"\xef\xbb\xbf").unwrap_or(head);
    let start = head
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .map(|k| &head[k..])
        .unwrap_or(&[]);
    // UTF-8 up to a character cut at the end of `head`.
    let text = match std::str::from_utf8(head) {
        Ok(_) => true,
        Err(e) => e.error_len().is_none() && e.valid_up_to() + 4 > head.len(),
    };
    if lower.ends_with(".json") || text && start.starts_with(b"{") {
        Format::Json
    } else if lower.ends_with(".stl")
        || start.len() >= 5 && start[..5].eq_ignore_ascii_case(b"solid")
        || !text
    {
        Format::Stl
    } else {
        Format::Gdf
    }
}

/// The size cap of a hull file (the format's: [`sections::JSON_CAP`], [`stl::ASCII_CAP`],
/// [`gdf::CAP`]), told by its name and first bytes as [`load_hull`] tells the format.
pub fn hull_file_cap(name: &str, head: &[u8]) -> SizeCap {
    match format_of(name, head) {
        Format::Json => super::sections::JSON_CAP,
        Format::Stl => stl::ASCII_CAP,
        Format::Gdf => gdf::CAP,
    }
}

/// Read a hull file from disk (the command line's hull reader) with the size cap of its
/// format: the first 512 bytes tell the format, then at most the cap + 1 bytes are read,
/// so `/dev/zero` or a runaway file is refused at once, naming the file and the cap.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_hull_file(path: &str) -> Result<Vec<u8>> {
    use std::io::Read;
    let io = |e: std::io::Error| {
        Error::Io(format!(
            "cannot read {}: {e}",
            crate::error::user_text(path)
        ))
    };
    let mut file = std::fs::File::open(path).map_err(io)?;
    let mut head = Vec::with_capacity(512);
    (&mut file).take(512).read_to_end(&mut head).map_err(io)?;
    let cap = hull_file_cap(path, &head);
    file.take(cap.bytes.saturating_sub(head.len() as u64) + 1)
        .read_to_end(&mut head)
        .map_err(io)?;
    if head.len() as u64 > cap.bytes {
        return Err(cap.too_large(path));
    }
    Ok(head)
}

/// Load a hull from a scenario's `hull` value: a built-in name, or the contents of a hull
/// file (`name` is its file name, used for messages and to tell the format by extension:
/// `.stl`, `.gdf`, `.json`; without a known extension the contents decide). The contents
/// are checked against the format's size cap first ([`hull_file_cap`]: the page passes
/// contents, the command line reads them with [`read_hull_file`]).
pub fn load_hull(name: &str, contents: &[u8], density: MeshDensity) -> Result<Hull> {
    load_hull_with(name, contents, density, None)
}

/// [`load_hull`], a mesh (STL, GDF) cut into `stations` sections and panelled at `density`
/// when given (the scenario's `mesh_stations`, [`super::resection`]); a sections file is
/// panelled at `density` as always, and a note says the stations were not used.
pub fn load_hull_with(
    name: &str,
    contents: &[u8],
    density: MeshDensity,
    stations: Option<u32>,
) -> Result<Hull> {
    let format = format_of(name, contents);
    hull_file_cap(name, contents).check(name, contents.len())?;
    if format == Format::Json {
        let t = crate::input::text(name, contents)?;
        let mut hull = HullFile::from_json(name, t)?.to_hull(density)?;
        if stations.is_some() {
            hull.notes.push(format!(
                "{}: mesh_stations not used: a sections file is panelled at its mesh density",
                crate::error::user_text(name)
            ));
        }
        return Ok(hull);
    }
    let (mut mesh, kind) = if format == Format::Stl {
        (stl::read_stl(name, contents)?, "STL")
    } else {
        (
            gdf::read_gdf(name, crate::input::text(name, contents)?)?,
            "GDF",
        )
    };
    let report = check_mesh(name, &mut mesh)?;
    let mut notes = vec![format!(
        "{}: {kind} mesh, {} panels, {:.1} m³ enclosed",
        crate::error::user_text(name),
        report.panels,
        report.volume_m3
    )];
    notes.extend(report.repairs);
    notes.extend(report.notes);
    let hull = Hull::from_mesh(name, mesh, notes);
    match stations {
        Some(n) => super::resection::resection(&hull, n as usize, density),
        None => Ok(hull),
    }
}

/// The DTMB 5415 loading of the paper (Table 1): Δ 8635 t, KG 7.555 m, LCG 70.137 m from AP,
/// kxx 6.932 m in water, kyy 36.802 m in air, α 0.0085 1/s, β 0.1237 1/rad, ρ 1025 kg/m³.
pub fn dtmb5415_particulars() -> Particulars {
    Particulars {
        displacement_t: Some(8635.0),
        kg_m: Some(7.555),
        lcg_m: Some(70.137),
        kxx_m: Some(6.932),
        kyy_m: Some(36.802),
        alpha_per_s: Some(0.0085),
        beta_per_rad: Some(0.1237),
        density_kg_m3: Some(1025.0),
    }
}

/// Make `hulls/dtmb5415.hull.json` from the sections CSV of `hulls/source/dtmb5415`
/// (LPP 142.0 m: the length at which the surface's volume matches the paper's, see that
/// folder's README).
pub fn dtmb5415_file(sections_csv: &str) -> Result<HullFile> {
    let mut f = HullFile::from_sections_csv("DTMB 5415", sections_csv, 142.0)?;
    f.source = "hulls/source/dtmb5415/dtmb5415_sections_L142.0.csv (sampled from mathLab/WaveBEMapp-DTMB-5415 goteborg_original.iges, MIT), full scale LPP 142.0 m; the split section at the AP joined keel to deck; closed by a flat deck and flat end caps when panelled; loading of Acanfora & Cirillo 2017, Table 1".into();
    f.particulars = dtmb5415_particulars();
    Ok(f)
}

/// The loading of the analytic hulls: displacement (t) and KG (m) as given, G amidships, the
/// usual radii of gyration 0.4 B and 0.25 L, the paper's roll damping, sea water.
fn analytic_particulars(displacement_t: f64, kg: f64, l: f64, b: f64) -> Particulars {
    Particulars {
        displacement_t: Some(displacement_t),
        kg_m: Some(kg),
        lcg_m: Some(l / 2.0),
        kxx_m: Some(0.4 * b),
        kyy_m: Some(0.25 * l),
        alpha_per_s: Some(0.0085),
        beta_per_rad: Some(0.1237),
        density_kg_m3: Some(1025.0),
    }
}

/// An analytic box barge: length `l`, beam `b`, depth `d` (m), two sections with sharp
/// bilge corners, loaded to draft `t` (m) with KG `kg` (m) in water of 1025 kg/m³.
pub fn box_barge_file(l: f64, b: f64, d: f64, t: f64, kg: f64) -> HullFile {
    let pts = vec![[0.0, 0.0], [b / 2.0, 0.0], [b / 2.0, d]];
    HullFile {
        format: HULL_FORMAT_TAG.to_string(),
        name: "box barge".into(),
        source: format!(
            "analytic box, L {} m, B {} m, D {} m",
            round_trip(l),
            round_trip(b),
            round_trip(d)
        ),
        lpp_m: l,
        particulars: analytic_particulars(l * b * t * 1.025, kg, l, b),
        sections: vec![
            Section {
                x_m: 0.0,
                points: pts.clone(),
            },
            Section {
                x_m: l,
                points: pts,
            },
        ],
    }
}

/// The Wigley hull y = (B/2)(1 − (2ξ/L)²)(1 − (ζ/T)²) below the waterline (ξ from
/// midships, ζ depth below the design waterline), wall-sided above it up to depth `d`;
/// `nx` sections, `nz` points below the waterline per section (cosine-spaced).
pub fn wigley_file(l: f64, b: f64, t: f64, d: f64, nx: usize, nz: usize) -> HullFile {
    let mut sections = Vec::with_capacity(nx);
    for i in 0..nx {
        let x = l * i as f64 / (nx - 1) as f64;
        let xi = 2.0 * (x - l / 2.0) / l;
        let hx = (b / 2.0) * (1.0 - xi * xi).max(0.0);
        let mut points = Vec::new();
        for k in 0..nz {
            // z from the keel (0) up to the waterline (t), cosine-clustered at both ends.
            let s = 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / (nz - 1) as f64).cos());
            let z = t * s;
            let zeta = (t - z) / t;
            points.push([hx * (1.0 - zeta * zeta), z]);
        }
        for k in 1..=4 {
            points.push([hx, t + (d - t) * k as f64 / 4.0]);
        }
        sections.push(Section { x_m: x, points });
    }
    let volume = 4.0 / 9.0 * l * b * t;
    HullFile {
        format: HULL_FORMAT_TAG.to_string(),
        name: "Wigley".into(),
        source: format!(
            "analytic Wigley hull, L {} m, B {} m, T {} m, D {} m: V = 4/9·LBT, KB = 5T/8, I_T = 4/105·LB³",
            round_trip(l),
            round_trip(b),
            round_trip(t),
            round_trip(d)
        ),
        lpp_m: l,
        // GMt = KB + BMt − KG = 5T/8 + 3B²/(35T)... − KG: 1.78 m for the default hull.
        particulars: analytic_particulars(volume * 1.025, 0.56 * t, l, b),
        sections,
    }
}

/// The box barge shipped as `hulls/box_barge.hull.json`: 100 × 20 × 10 m, draft 4 m, KG 5 m.
pub fn box_barge_default() -> HullFile {
    box_barge_file(100.0, 20.0, 10.0, 4.0, 5.0)
}

/// The Wigley hull shipped as `hulls/wigley.hull.json`: L 100 m, B 10 m, T 6.25 m, D 10 m.
pub fn wigley_default() -> HullFile {
    wigley_file(100.0, 10.0, 6.25, 10.0, 81, 33)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kept hull is the hull built afresh: the same mesh, deck edge, dimensions and notes.
    #[test]
    fn a_kept_builtin_hull_equals_a_fresh_build() {
        for name in builtin_names() {
            for density in [MeshDensity::Coarse, MeshDensity::Medium] {
                let fresh = builtin_file(name).unwrap().to_hull(density).unwrap();
                for _ in 0..2 {
                    let kept = builtin_hull(name, density).unwrap();
                    assert_eq!(kept.mesh, fresh.mesh, "{name} {density:?}");
                    assert_eq!(kept.deck_edge, fresh.deck_edge);
                    assert_eq!(kept.notes, fresh.notes);
                    assert_eq!(
                        (kept.lpp_m, kept.depth_m, kept.ap_x_m),
                        (fresh.lpp_m, fresh.depth_m, fresh.ap_x_m)
                    );
                }
            }
        }
        assert!(matches!(
            builtin_hull("no_such_hull", MeshDensity::Coarse),
            Err(Error::UnknownHull(..))
        ));
    }
}
