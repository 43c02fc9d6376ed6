//! Hulls: the panel mesh, the file formats it is read from (STL, WAMIT GDF, the project's own
//! `.hull.json` sections file), the checks every mesh passes on load, the exact clipping of
//! panels against a surface, the built-in hulls shipped in `hulls/`, the mesh moved to
//! body axes at G for the pressure integral (`body_mesh`), and an imported mesh cut into a
//! sections hull of a chosen density (`resection`).
//! Depends on: nalgebra, serde (hull file), `error`.

pub mod body_mesh;
pub mod check;
pub mod clip;
pub mod gdf;
pub mod mesh;
pub mod overlap;
pub mod parametric;
pub mod resection;
pub mod sections;
pub mod stl;

mod builtin;

pub use body_mesh::{BodyMesh, EdgeWeights};
#[cfg(not(target_arch = "wasm32"))]
pub use builtin::read_hull_file;
pub use builtin::{
    box_barge_default, box_barge_file, builtin_file, builtin_hull, builtin_names, dtmb5415_file,
    dtmb5415_particulars, hull_file_cap, load_hull, load_hull_with, wigley_default, wigley_file,
};
pub use check::{check_mesh, MeshReport};
pub use mesh::{Mesh, Panel};
pub use sections::{HullFile, MeshDensity, Section, HULL_FORMAT as HULL_FORMAT_TAG};

use crate::error::{shown_number, user_text};
use nalgebra::Vector3;

/// A hull ready for computation: its closed panel mesh in the hull frame (x forward from the
/// aft perpendicular, y to starboard, z up from the baseline; m), its principal dimensions,
/// the deck-edge points used for the deck-immersion angle, and the design loading it carries.
#[derive(Clone, Debug)]
pub struct Hull {
    /// Name shown to the user.
    pub name: String,
    /// The closed panel mesh.
    pub mesh: Mesh,
    /// Length between perpendiculars (m).
    pub lpp_m: f64,
    /// x of the aft perpendicular in the hull frame (m): 0 for hull files; for a bare mesh
    /// the aft end of its waterline at 40 % of its height.
    pub ap_x_m: f64,
    /// Moulded depth at midships, baseline to deck edge (m).
    pub depth_m: f64,
    /// Starboard deck-edge points (m, hull frame), aft to forward.
    pub deck_edge: Vec<Vector3<f64>>,
    /// Design loading and damping from the hull file, if it has them.
    pub particulars: Particulars,
    /// What was checked, assumed or repaired when the hull was loaded.
    pub notes: Vec<String>,
    /// Whether it came from a bare mesh (STL, GDF), which carries no perpendiculars.
    pub from_mesh: bool,
}

/// Loading and roll damping a hull file may carry as its defaults (all optional).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particulars {
    /// Displacement (t).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub displacement_t: Option<f64>,
    /// Vertical centre of gravity above the baseline (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kg_m: Option<f64>,
    /// Longitudinal centre of gravity from the aft perpendicular (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lcg_m: Option<f64>,
    /// Roll radius of gyration in water, added inertia included (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kxx_m: Option<f64>,
    /// Pitch radius of gyration in air (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kyy_m: Option<f64>,
    /// Linear roll damping α (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_per_s: Option<f64>,
    /// Quadratic roll damping β (1/rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_per_rad: Option<f64>,
    /// Water density the loading refers to (kg/m³).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_m3: Option<f64>,
}

impl Particulars {
    /// Check every particular a hull file gives against the range the same scenario field
    /// has (`Scenario::validate`): displacement (0, 10⁷] t, KG [−100, 200] m, LCG
    /// [−1000, 2000] m, kxx (0, 200] m, kyy (0, 1000] m, α [0, 10] 1/s, β [0, 100] 1/rad,
    /// density [500, 2000] kg/m³; the checks against the hull itself (KG above the keel and
    /// below the deck, LCG along the hull, the displacement it can float) are made when the
    /// ship is put in water, on whichever value is used. Refusals name the file and the field.
    pub fn validate(&self, file: &str) -> crate::Result<()> {
        // (field, value, low, high, low excluded, unit)
        type Range<'a> = (&'a str, Option<f64>, f64, f64, bool, &'a str);
        let fields: [Range; 8] = [
            ("displacement_t", self.displacement_t, 0.0, 1e7, true, "t"),
            ("kg_m", self.kg_m, -100.0, 200.0, false, "m"),
            ("lcg_m", self.lcg_m, -1000.0, 2000.0, false, "m"),
            ("kxx_m", self.kxx_m, 0.0, 200.0, true, "m"),
            ("kyy_m", self.kyy_m, 0.0, 1000.0, true, "m"),
            ("alpha_per_s", self.alpha_per_s, 0.0, 10.0, false, "1/s"),
            (
                "beta_per_rad",
                self.beta_per_rad,
                0.0,
                100.0,
                false,
                "1/rad",
            ),
            (
                "density_kg_m3",
                self.density_kg_m3,
                500.0,
                2000.0,
                false,
                "kg/m³",
            ),
        ];
        for (field, value, lo, hi, open_below, unit) in fields {
            let Some(v) = value else { continue };
            let ok = v.is_finite() && v <= hi && if open_below { v > lo } else { v >= lo };
            if !ok {
                let range = if open_below {
                    format!("must be positive and at most {} {unit}", shown_number(hi))
                } else {
                    format!(
                        "must be between {} and {} {unit}",
                        shown_number(lo),
                        shown_number(hi)
                    )
                };
                return Err(crate::Error::HullFormat {
                    name: user_text(file),
                    reason: format!("particulars.{field} = {}: {range}", shown_number(v)),
                });
            }
        }
        Ok(())
    }
}

impl Hull {
    /// Build a hull from a bare mesh (STL, GDF), whose coordinates are taken as the hull
    /// frame (x forward, y starboard, z up) except for the height: a mesh carries no
    /// baseline, and KG and the drafts are measured from the baseline, the line through the
    /// keel at midships, so the mesh is moved up or down to put its lowest point at
    /// midships on z = 0 (a WAMIT GDF has z = 0 at the waterline, a CAD export any origin;
    /// the shift is said in the notes; an appendage such as a sonar dome away from midships
    /// may stay below z = 0). A mesh carries no perpendiculars either: the Lpp is taken as
    /// the length of its waterline at 40 % of its height, from its aft end (said in the
    /// notes); the deck edge is taken from its upper outer vertices.
    pub fn from_mesh(name: &str, mesh: Mesh, notes: Vec<String>) -> Hull {
        let mut mesh = mesh;
        let (lo, hi) = mesh.bounds();
        let depth = hi.z - lo.z;
        let zc = lo.z + 0.4 * depth;
        let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
        for (a, b) in mesh_edges(&mesh) {
            if (a.z - zc) * (b.z - zc) <= 0.0 && a.z != b.z {
                let t = (zc - a.z) / (b.z - a.z);
                let x = a.x + t * (b.x - a.x);
                xmin = xmin.min(x);
                xmax = xmax.max(x);
            }
        }
        if !xmin.is_finite() {
            xmin = lo.x;
            xmax = hi.x;
        }
        let lpp = xmax - xmin;
        let mut notes = notes;
        // The keel at midships: the lowest point of the mesh's cut at x = AP + Lpp/2.
        let mid = xmin + 0.5 * lpp;
        let mut keel = f64::INFINITY;
        for (a, b) in mesh_edges(&mesh) {
            if (a.x - mid) * (b.x - mid) <= 0.0 {
                let z = if a.x == b.x {
                    a.z.min(b.z)
                } else {
                    a.z + (mid - a.x) / (b.x - a.x) * (b.z - a.z)
                };
                keel = keel.min(z);
            }
        }
        if !keel.is_finite() {
            keel = lo.z;
        }
        if keel.abs() > KEEL_SHIFT_SHARE * (hi - lo).norm() {
            mesh.translate(Vector3::new(0.0, 0.0, -keel));
            notes.push(format!(
                "{}: mesh moved {} by {:.3} m to put its keel at midships (x = {mid:.3} m) on the baseline z = 0, from which KG and drafts are measured",
                user_text(name),
                if keel > 0.0 { "down" } else { "up" },
                keel.abs()
            ));
        }
        let deck_edge = mesh_deck_edge(&mesh, 40);
        notes.push(format!(
            "{}: a mesh carries no perpendiculars: Lpp taken as its length at 40 % of its height, {lpp:.3} m, aft perpendicular at x = {xmin:.3} m; coordinates taken as x forward, y starboard, z up",
            user_text(name)
        ));
        Hull {
            name: user_text(name),
            mesh,
            lpp_m: lpp,
            ap_x_m: xmin,
            depth_m: depth,
            deck_edge,
            particulars: Particulars::default(),
            notes,
            from_mesh: true,
        }
    }

    /// Put the perpendiculars of a bare mesh where its user says: Lpp `lpp_m` (m) and the
    /// aft perpendicular at mesh x `ap_x_m` (m), each where given (the other stays as
    /// [`Hull::from_mesh`] took it); the note on the perpendiculars is rewritten to say which
    /// were given and which taken from the waterline. The baseline stays where `from_mesh`
    /// put it.
    pub fn set_perpendiculars(&mut self, lpp_m: Option<f64>, ap_x_m: Option<f64>) {
        if lpp_m.is_none() && ap_x_m.is_none() {
            return;
        }
        let guessed = "a mesh carries no perpendiculars";
        self.notes.retain(|n| !n.contains(guessed));
        let said = |given: bool| {
            if given {
                "as given"
            } else {
                "from its waterline at 40 % of its height"
            }
        };
        if let Some(l) = lpp_m {
            self.lpp_m = l;
        }
        if let Some(x) = ap_x_m {
            self.ap_x_m = x;
        }
        self.notes.push(format!(
            "{}: Lpp {:.3} m ({}), aft perpendicular at x = {:.3} m ({})",
            self.name,
            self.lpp_m,
            said(lpp_m.is_some()),
            self.ap_x_m,
            said(ap_x_m.is_some())
        ));
    }

    /// Height of the mesh above the baseline (m): the highest vertex.
    pub fn height_m(&self) -> f64 {
        self.mesh.bounds().1.z
    }
}

/// Share of the mesh diagonal below which a keel off z = 0 is left as it is (rounding of
/// the file's coordinates, 1.7 cm on a 170 m diagonal).
pub const KEEL_SHIFT_SHARE: f64 = 1e-4;

/// The edges of every triangle of the mesh as corner pairs (shared edges twice).
fn mesh_edges(mesh: &Mesh) -> impl Iterator<Item = (Vector3<f64>, Vector3<f64>)> + '_ {
    (0..mesh.triangles.len()).flat_map(move |i| {
        let c = mesh.corners(i);
        (0..3).map(move |k| (c[k], c[(k + 1) % 3]))
    })
}

/// Deck edge of a bare mesh: in each of `bins` length slices, the vertex with the largest
/// y + z on the starboard side (the upper outer corner of the section).
fn mesh_deck_edge(mesh: &Mesh, bins: usize) -> Vec<Vector3<f64>> {
    let (lo, hi) = mesh.bounds();
    let len = (hi.x - lo.x).max(1e-9);
    let mut best: Vec<Option<Vector3<f64>>> = vec![None; bins];
    for v in &mesh.vertices {
        if v.y < 0.0 {
            continue;
        }
        let b = (((v.x - lo.x) / len) * bins as f64)
            .floor()
            .clamp(0.0, (bins - 1) as f64) as usize;
        let score = v.y + v.z;
        if best[b].is_none_or(|p| p.y + p.z < score) {
            best[b] = Some(*v);
        }
    }
    best.into_iter().flatten().collect()
}
