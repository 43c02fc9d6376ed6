//! A hull without a mesh: from principal dimensions (Lpp, B, T, D) and form coefficients
//! (CB, CM, parallel middle body), either
//!
//! - by a parametric form, Wigley's hull (Wigley 1934, Proc. R. Soc. A 144, parabolic
//!   waterlines and sections) generalised to powers and a parallel middle body: the
//!   half-breadth below the waterline is y = (B/2) X(ξ) Z(ζ) with
//!   X = 1 in the parallel middle body |ξ| ≤ p and X = 1 − ((|ξ| − p)/(1 − p))^a beyond
//!   (ξ = 2x/L − 1), Z = 1 − (1 − ζ)^b (ζ = z/T from the keel), wall-sided from the
//!   waterline to the deck. Then CM = b/(b + 1), CWP = CP = p + (1 − p) a/(a + 1) and
//!   CB = CM CP exactly for the smooth form; the exponents a and b are iterated until the
//!   panelled hull has the asked CM and displacement (the sections are polygons);
//! - or by scaling a parent hull (DTMB 5415, the box barge, or the full-bodied cargo form,
//!   which is the parametric form at CB 0.80, CM 0.99 and a 30 % parallel middle body):
//!   x by L/L0, y by B/B0, z by T/T0 below the waterline and by (D − T)/(D0 − T0) above
//!   it, which keeps the parent's CB and CM; a different CB is reached by moving the
//!   parent's sections along the hull, x' − L/2 = (L/2) sgn(u) |u|^γ with u = 2x/L − 1, a
//!   smooth form of Lackenby's (1950) shift of sections that keeps each section's shape
//!   and area, hence CM, and changes CP and CB. A different CM cannot be reached from a
//!   parent: the parametric form is the way then.
//!
//! The result is a [`Hull`] closed and checked like any other (`HullFile::to_hull`), with
//! its particulars (displacement, LCG at the LCB so it floats level).
//! Depends on: `hull::sections`, `hull::builtin`, `hydrostatics` (table at a pose), `ship`.

use super::{builtin_file, Hull, HullFile, MeshDensity, Particulars, Section, HULL_FORMAT_TAG};
use crate::error::round_trip;
use crate::hydrostatics::{table_at, HydrostaticTable};
use crate::pressure::Pose;
use crate::ship::Ship;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// How close the panelled hull must come to the asked displacement and CM (relative).
pub const TOLERANCE: f64 = 1e-4;
/// Largest number of iterations on the form parameters.
const MAX_ITERATIONS: usize = 40;
/// Stations of the parametric form's sections file (the mesh chooses among them).
const STATIONS: usize = 161;
/// Points per section below the waterline.
const SECTION_POINTS: usize = 49;
/// Points per section on the wall-sided topside.
const TOPSIDE_POINTS: usize = 4;

/// Where the form comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HullForm {
    /// The generalised Wigley form.
    #[default]
    Parametric,
    /// DTMB 5415 scaled (a frigate).
    Dtmb5415,
    /// The box barge scaled (CB = CM = 1).
    BoxBarge,
    /// The full-bodied cargo form scaled.
    Cargo,
}

/// A hull asked for by its dimensions and coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullSpec {
    /// Length between perpendiculars (m).
    pub lpp_m: f64,
    /// Waterline breadth at the design draught (m).
    pub beam_m: f64,
    /// Design draught (m).
    pub draft_m: f64,
    /// Moulded depth (m).
    pub depth_m: f64,
    /// Block coefficient at the design draught, V/(L B T); or give the displacement.
    #[serde(default)]
    pub block_coefficient: Option<f64>,
    /// Displacement at the design draught (t); instead of the block coefficient.
    #[serde(default)]
    pub displacement_t: Option<f64>,
    /// Midship section coefficient; a parent's own when None.
    #[serde(default)]
    pub midship_coefficient: Option<f64>,
    /// Length of the parallel middle body over Lpp (parametric form only).
    #[serde(default)]
    pub parallel_middle_body: f64,
    /// Parametric form or a parent to scale.
    #[serde(default)]
    pub form: HullForm,
    /// Water density (kg/m³).
    #[serde(default = "default_density")]
    pub density_kg_m3: f64,
}

fn default_density() -> f64 {
    1025.0
}

/// What the panelled hull measures at its design draught, even keel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Achieved {
    /// Displaced volume (m³).
    pub volume_m3: f64,
    /// Displacement (t).
    pub displacement_t: f64,
    /// Block coefficient V/(Lpp Bwl T).
    pub cb: f64,
    /// Midship section coefficient A_M/(Bwl T).
    pub cm: f64,
    /// Prismatic coefficient.
    pub cp: f64,
    /// Waterplane area (m²).
    pub waterplane_area_m2: f64,
    /// Waterline breadth (m).
    pub bwl_m: f64,
    /// Longitudinal centre of buoyancy from the AP (m).
    pub lcb_m: f64,
    /// Vertical centre of buoyancy (m).
    pub kb_m: f64,
    /// Transverse metacentric radius (m).
    pub bmt_m: f64,
}

/// The parameters the form ended with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FormParameters {
    /// Waterline exponent a (parametric form).
    pub waterline_exponent: Option<f64>,
    /// Section exponent b (parametric form).
    pub section_exponent: Option<f64>,
    /// Waterplane coefficient of the smooth form (parametric form).
    pub smooth_waterplane_coefficient: Option<f64>,
    /// Exponent γ of the shift of sections (scaled parent).
    pub section_shift_exponent: Option<f64>,
    /// Iterations taken.
    pub iterations: usize,
}

/// A hull built from a [`HullSpec`].
#[derive(Clone, Debug)]
pub struct BuiltHull {
    /// The hull, ready for computation.
    pub hull: Hull,
    /// Its sections file (what `hulls/*.hull.json` would hold).
    pub file: HullFile,
    /// What it measures at the design draught.
    pub achieved: Achieved,
    /// The form's final parameters.
    pub form: FormParameters,
}

fn bad(field: &str, v: impl std::fmt::Display, why: impl Into<String>) -> Error {
    Error::field(&format!("hull_spec.{field}"), v, why)
}

impl HullSpec {
    /// Check the dimensions and coefficients, with an error naming the field.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("lpp_m", self.lpp_m),
            ("beam_m", self.beam_m),
            ("draft_m", self.draft_m),
            ("depth_m", self.depth_m),
            ("density_kg_m3", self.density_kg_m3),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(name, v, "must be a positive finite number"));
            }
        }
        if self.depth_m <= self.draft_m {
            return Err(bad(
                "depth_m",
                self.depth_m,
                format!("must exceed the draught {} m", self.draft_m),
            ));
        }
        if self.beam_m >= self.lpp_m || self.draft_m >= self.lpp_m {
            return Err(bad(
                "beam_m",
                self.beam_m,
                "breadth and draught must be less than the length",
            ));
        }
        match (self.block_coefficient, self.displacement_t) {
            (Some(_), Some(_)) => {
                return Err(bad(
                    "displacement_t",
                    self.displacement_t.unwrap(),
                    "give the block coefficient or the displacement, not both",
                ))
            }
            (Some(cb), None) if !(cb.is_finite() && cb > 0.0 && cb <= 1.0) => {
                return Err(bad("block_coefficient", cb, "must be in (0, 1]"))
            }
            (None, Some(d)) if !(d.is_finite() && d > 0.0) => {
                return Err(bad("displacement_t", d, "must be positive"))
            }
            (None, Some(d)) => {
                // Said of the displacement the user gave, not of the block coefficient it
                // implies (CB = Δ/(ρ L B T) of 952.7 named a field the user never wrote).
                let full = self.density_kg_m3 * self.lpp_m * self.beam_m * self.draft_m / 1000.0;
                if d > full {
                    return Err(bad(
                        "displacement_t",
                        d,
                        format!(
                            "is more than the box L × B × T = {} × {} × {} m holds in water of {} kg/m³ ({} t): the block coefficient Δ/(ρ L B T) would be {}, and it is at most 1",
                            round_trip(self.lpp_m),
                            round_trip(self.beam_m),
                            round_trip(self.draft_m),
                            round_trip(self.density_kg_m3),
                            crate::error::shown_number(full),
                            crate::error::shown_number(d / full)
                        ),
                    ));
                }
            }
            _ => {}
        }
        if let Some(cm) = self.midship_coefficient {
            if !(cm.is_finite() && cm > 0.0 && cm <= 1.0) {
                return Err(bad("midship_coefficient", cm, "must be in (0, 1]"));
            }
        }
        let p = self.parallel_middle_body;
        if !(p.is_finite() && (0.0..0.9).contains(&p)) {
            return Err(bad(
                "parallel_middle_body",
                p,
                "must be a fraction of Lpp from 0 to 0.9",
            ));
        }
        if p > 0.0 && self.form != HullForm::Parametric {
            return Err(bad(
                "parallel_middle_body",
                p,
                "applies to the parametric form only: a parent keeps its own",
            ));
        }
        Ok(())
    }

    /// The field that sets the block coefficient, as the user gave it (for messages): the
    /// block coefficient, or the displacement with the coefficient it implies.
    fn cb_given(&self, cb: f64) -> (&'static str, String, String) {
        match (self.block_coefficient, self.displacement_t) {
            (None, Some(d)) => (
                "displacement_t",
                round_trip(d),
                format!(
                    "the displacement gives CB = Δ/(ρ L B T) = {}: ",
                    crate::error::shown_number(cb)
                ),
            ),
            _ => ("block_coefficient", round_trip(cb), String::new()),
        }
    }

    /// The asked block coefficient: given, or from the displacement.
    pub fn block_coefficient(&self) -> Option<f64> {
        self.block_coefficient.or(self
            .displacement_t
            .map(|d| d * 1000.0 / (self.density_kg_m3 * self.lpp_m * self.beam_m * self.draft_m)))
    }
}

/// Build the hull `spec` asks for, panelled at `density`.
pub fn build(spec: &HullSpec, density: MeshDensity) -> Result<BuiltHull> {
    spec.validate()?;
    match spec.form {
        HullForm::Parametric => parametric(spec, density),
        HullForm::Dtmb5415 => {
            let f = builtin_file("dtmb5415").expect("built-in");
            scaled_parent(spec, &f, DTMB5415_DRAFT_M, density)
        }
        HullForm::BoxBarge => {
            let f = builtin_file("box_barge").expect("built-in");
            scaled_parent(spec, &f, BOX_BARGE_DRAFT_M, density)
        }
        HullForm::Cargo => scaled_parent(spec, &cargo_parent(), CARGO.draft_m, density),
    }
}

/// Design draught of the DTMB 5415 parent (m): Acanfora & Cirillo 2017, Table 1.
pub const DTMB5415_DRAFT_M: f64 = 6.15;
/// Design draught of the box-barge parent (m): `hulls/box_barge.hull.json`.
pub const BOX_BARGE_DRAFT_M: f64 = 4.0;

/// The full-bodied cargo parent: the parametric form at these values.
pub const CARGO: CargoParent = CargoParent {
    lpp_m: 100.0,
    beam_m: 16.0,
    draft_m: 6.4,
    depth_m: 9.0,
    cb: 0.80,
    cm: 0.99,
    parallel_middle_body: 0.30,
};

/// Dimensions and coefficients of the cargo parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CargoParent {
    /// Lpp (m).
    pub lpp_m: f64,
    /// Waterline breadth (m).
    pub beam_m: f64,
    /// Draught (m).
    pub draft_m: f64,
    /// Depth (m).
    pub depth_m: f64,
    /// Block coefficient of the smooth form.
    pub cb: f64,
    /// Midship coefficient of the smooth form.
    pub cm: f64,
    /// Parallel middle body over Lpp.
    pub parallel_middle_body: f64,
}

/// Sections file of the cargo parent (the smooth form's exponents, not iterated).
pub fn cargo_parent() -> HullFile {
    let c = CARGO;
    let b = c.cm / (1.0 - c.cm);
    let cp = c.cb / c.cm;
    let m = (cp - c.parallel_middle_body) / (1.0 - c.parallel_middle_body);
    let a = m / (1.0 - m);
    let mut f = power_wigley_file(
        c.lpp_m,
        c.beam_m,
        c.draft_m,
        c.depth_m,
        c.parallel_middle_body,
        a,
        b,
    );
    f.name = "full-bodied cargo form".into();
    f.source = format!(
        "generalised Wigley form (heelwave hull::parametric): L {} m, B {} m, T {} m, D {} m, CB {}, CM {}, parallel middle body {} L",
        c.lpp_m, c.beam_m, c.draft_m, c.depth_m, c.cb, c.cm, c.parallel_middle_body
    );
    f
}

/// Waterline shape X(ξ) of the form, ξ ∈ [−1, 1].
fn waterline(xi: f64, p: f64, a: f64) -> f64 {
    let u = xi.abs();
    if u <= p {
        1.0
    } else {
        (1.0 - ((u - p) / (1.0 - p)).min(1.0).powf(a)).max(0.0)
    }
}

/// The generalised Wigley form's sections file: `STATIONS` stations clustered towards the
/// shoulders and ends, `SECTION_POINTS` points below the waterline clustered at the bilge.
pub fn power_wigley_file(l: f64, b: f64, t: f64, d: f64, p: f64, a: f64, bexp: f64) -> HullFile {
    let mut xs: Vec<f64> = Vec::with_capacity(STATIONS);
    // Half the stations in each body, cosine-spaced between the shoulder and the end so the
    // curved parts get them; the parallel middle body needs only its ends.
    let half = STATIONS / 2;
    for i in 0..=half {
        let s = 0.5 * (1.0 - (std::f64::consts::PI * i as f64 / half as f64).cos());
        let u = p + (1.0 - p) * s; // |ξ| from shoulder to end
        xs.push(0.5 * l * (1.0 - u)); // aft body, AP at x = 0
        xs.push(0.5 * l * (1.0 + u)); // fore body
    }
    if p > 0.0 {
        xs.push(0.5 * l);
    }
    xs.sort_by(|x, y| x.partial_cmp(y).unwrap());
    xs.dedup_by(|x, y| (*x - *y).abs() < 1e-9 * l);
    let sections = xs
        .iter()
        .map(|&x| {
            let hx = 0.5 * b * waterline(2.0 * x / l - 1.0, p, a);
            let mut points = Vec::with_capacity(SECTION_POINTS + TOPSIDE_POINTS);
            for k in 0..SECTION_POINTS {
                // ζ clustered towards the keel, where Z changes fastest.
                let zeta = (k as f64 / (SECTION_POINTS - 1) as f64).powi(2);
                points.push([hx * (1.0 - (1.0 - zeta).powf(bexp)), t * zeta]);
            }
            for j in 1..=TOPSIDE_POINTS {
                points.push([hx, t + (d - t) * j as f64 / TOPSIDE_POINTS as f64]);
            }
            Section { x_m: x, points }
        })
        .collect();
    HullFile {
        format: HULL_FORMAT_TAG.to_string(),
        name: "parametric hull".into(),
        source: format!(
            "generalised Wigley form: y = (B/2) X(ξ) (1 − (1 − z/T)^b), X = 1 − ((|ξ| − p)/(1 − p))^a beyond the parallel middle body; L {l} m, B {b} m, T {t} m, D {d} m, p {p}, a {a:.6}, b {bexp:.6}"
        ),
        lpp_m: l,
        particulars: Particulars::default(),
        sections,
    }
}

/// Measure a hull upright at even keel with its baseline at depth `draft` (m).
fn measure(hull: &Hull, draft: f64, rho: f64) -> Result<HydrostaticTable> {
    // Any loading will do for the geometry: G on the waterline amidships.
    let ship = Ship::new(
        hull.clone(),
        1.0,
        draft,
        0.5 * hull.lpp_m,
        1.0,
        1.0,
        rho,
        9.81,
    );
    let pose = Pose {
        x_g: 0.0,
        z_g: 0.0,
        heel: 0.0,
        trim: 0.0,
    };
    let t = table_at(&ship, &pose);
    if !(t.volume_m3 > 0.0 && t.bwl_m > 0.0) {
        return Err(Error::HullGeometry {
            name: hull.name.clone(),
            reason: format!("no waterplane at the draught {draft} m"),
        });
    }
    Ok(t)
}

fn achieved(t: &HydrostaticTable, rho: f64) -> Achieved {
    Achieved {
        volume_m3: t.volume_m3,
        displacement_t: t.volume_m3 * rho / 1000.0,
        cb: t.cb,
        cm: t.cm,
        cp: t.cp,
        waterplane_area_m2: t.waterplane_area_m2,
        bwl_m: t.bwl_m,
        lcb_m: t.lcb_m,
        kb_m: t.kb_m,
        bmt_m: t.bmt_m,
    }
}

/// Particulars of a built hull: its displacement at the design draught, LCG at its LCB.
fn particulars(a: &Achieved, rho: f64) -> Particulars {
    Particulars {
        displacement_t: Some(a.displacement_t),
        lcg_m: Some(a.lcb_m),
        density_kg_m3: Some(rho),
        ..Particulars::default()
    }
}

fn parametric(spec: &HullSpec, density: MeshDensity) -> Result<BuiltHull> {
    let cb = spec.block_coefficient().ok_or_else(|| {
        bad(
            "block_coefficient",
            "none",
            "give the block coefficient or the displacement",
        )
    })?;
    let cm = spec.midship_coefficient.ok_or_else(|| {
        bad(
            "midship_coefficient",
            "none",
            "the parametric form needs CM",
        )
    })?;
    let p = spec.parallel_middle_body;
    if !(0.5..1.0).contains(&cm) {
        return Err(bad(
            "midship_coefficient",
            cm,
            "the parametric form's sections reach CM from 0.5 to just below 1",
        ));
    }
    let cp = cb / cm;
    let (cb_field, cb_value, cb_why) = spec.cb_given(cb);
    if !(cp > p && cp < 1.0) {
        return Err(bad(
            cb_field,
            cb_value,
            format!(
                "{cb_why}CP = CB/CM = {cp:.4} must lie between the parallel middle body fraction {p} and 1"
            ),
        ));
    }
    let (l, bm, t, d, rho) = (
        spec.lpp_m,
        spec.beam_m,
        spec.draft_m,
        spec.depth_m,
        spec.density_kg_m3,
    );
    let v_target = cb * l * bm * t;
    // Smooth-form coefficients, corrected each pass by the panelled hull's shortfall.
    let (mut cm_s, mut cb_s) = (cm, cb);
    for it in 1..=MAX_ITERATIONS {
        let cp_s = cb_s / cm_s;
        if !(cm_s > 0.5 && cm_s < 1.0 && cp_s > p && cp_s < 1.0) {
            return Err(bad(
                cb_field,
                cb_value,
                format!(
                    "{cb_why}the parametric form cannot reach CB {} with CM {cm} and p {p} once panelled",
                    crate::error::shown_number(cb)
                ),
            ));
        }
        let bexp = cm_s / (1.0 - cm_s);
        let m = (cp_s - p) / (1.0 - p);
        let a = m / (1.0 - m);
        let mut file = power_wigley_file(l, bm, t, d, p, a, bexp);
        let hull = file.to_hull(density)?;
        let tab = measure(&hull, t, rho)?;
        let cm_meas = tab.midship_area_m2 / (bm * t);
        let (ev, em) = (tab.volume_m3 / v_target, cm_meas / cm);
        if (ev - 1.0).abs() < TOLERANCE && (em - 1.0).abs() < TOLERANCE {
            let ach = achieved(&tab, rho);
            file.particulars = particulars(&ach, rho);
            file.name = format!(
                "parametric hull {} × {} × {} m",
                round_trip(l),
                round_trip(bm),
                round_trip(t)
            );
            let mut hull = file.to_hull(density)?;
            hull.notes.push(format!(
                "{}: generalised Wigley form, CB {:.4}, CM {:.4}, CP {:.4}, Awp {:.1} m², {:.1} t at T {t} m ({it} iterations on a = {a:.4}, b = {bexp:.4})",
                hull.name, ach.cb, ach.cm, ach.cp, ach.waterplane_area_m2, ach.displacement_t
            ));
            return Ok(BuiltHull {
                hull,
                file,
                achieved: ach,
                form: FormParameters {
                    waterline_exponent: Some(a),
                    section_exponent: Some(bexp),
                    smooth_waterplane_coefficient: Some(p + (1.0 - p) * m),
                    section_shift_exponent: None,
                    iterations: it,
                },
            });
        }
        cm_s /= em;
        cb_s /= ev;
    }
    Err(Error::NoConvergence(format!(
        "parametric hull: CB {cb} and CM {cm} not reached within {MAX_ITERATIONS} iterations"
    )))
}

/// A parent's sections mapped to new dimensions: x scaled by `sx` (from the AP), y by
/// `sy`, z by `t/t0` below the parent's waterline `t0` and by `(d − t)/(d0 − t0)` above it.
pub fn scale_sections(
    parent: &HullFile,
    sx: f64,
    sy: f64,
    (t0, d0): (f64, f64),
    (t, d): (f64, f64),
) -> HullFile {
    let zmap = |z: f64| {
        if z <= t0 {
            z * t / t0
        } else {
            t + (z - t0) * (d - t) / (d0 - t0)
        }
    };
    let mut f = parent.clone();
    f.lpp_m = parent.lpp_m * sx;
    for s in &mut f.sections {
        s.x_m *= sx;
        for p in &mut s.points {
            *p = [p[0] * sy, zmap(p[1])];
        }
    }
    let pp = &parent.particulars;
    f.particulars = Particulars {
        displacement_t: None,
        kg_m: pp.kg_m.map(zmap),
        lcg_m: None,
        kxx_m: pp.kxx_m.map(|k| k * sy),
        kyy_m: pp.kyy_m.map(|k| k * sx),
        // Froude scaling: a rate scales as 1/√λ, β is dimensionless.
        alpha_per_s: pp.alpha_per_s.map(|a| a / sx.sqrt()),
        beta_per_rad: pp.beta_per_rad,
        density_kg_m3: pp.density_kg_m3,
    };
    f
}

/// Move the sections along the hull: x' − L/2 = (L/2) sgn(u) |u|^γ, u = 2x/L − 1.
pub fn shift_sections(file: &HullFile, gamma: f64) -> HullFile {
    let h = 0.5 * file.lpp_m;
    let mut f = file.clone();
    for s in &mut f.sections {
        let u = (s.x_m - h) / h;
        s.x_m = h + h * u.signum() * u.abs().powf(gamma);
    }
    f
}

fn scaled_parent(
    spec: &HullSpec,
    parent: &HullFile,
    t0: f64,
    density: MeshDensity,
) -> Result<BuiltHull> {
    let rho = spec.density_kg_m3;
    let parent_hull = parent.to_hull(density)?;
    let d0 = parent_hull.depth_m;
    let pt = measure(&parent_hull, t0, rho)?;
    let (l, bm, t, d) = (spec.lpp_m, spec.beam_m, spec.draft_m, spec.depth_m);
    if let Some(cm) = spec.midship_coefficient {
        if (cm / pt.cm - 1.0).abs() > 0.005 {
            return Err(bad(
                "midship_coefficient",
                cm,
                format!(
                    "{} has CM {:.4}, which scaling keeps: use the parametric form for another CM",
                    parent.name, pt.cm
                ),
            ));
        }
    }
    let scaled = scale_sections(parent, l / parent.lpp_m, bm / pt.bwl_m, (t0, d0), (t, d));
    let cb_target = spec.block_coefficient();
    let name = format!(
        "{} scaled to {} × {} × {} m",
        parent.name,
        round_trip(l),
        round_trip(bm),
        round_trip(t)
    );
    let finish = |mut file: HullFile, gamma: Option<f64>, it: usize| -> Result<BuiltHull> {
        let hull = file.to_hull(density)?;
        let tab = measure(&hull, t, rho)?;
        let ach = achieved(&tab, rho);
        // The parent's loading scaled with it (scale_sections), at this hull's displacement
        // and with G over its LCB.
        file.particulars.displacement_t = Some(ach.displacement_t);
        file.particulars.lcg_m = Some(ach.lcb_m);
        file.particulars.density_kg_m3 = Some(rho);
        file.name = name.clone();
        file.source = format!(
            "{}; scaled by heelwave hull::parametric from L {} m, Bwl {:.3} m, T {t0} m, D {d0:.3} m{}",
            parent.source,
            parent.lpp_m,
            pt.bwl_m,
            gamma.map_or(String::new(), |g| format!(", sections shifted with γ = {g:.5}"))
        );
        let mut hull = file.to_hull(density)?;
        hull.notes.push(format!(
            "{name}: CB {:.4}, CM {:.4}, {:.1} t at T {} m (parent CB {:.4}, CM {:.4})",
            ach.cb,
            ach.cm,
            ach.displacement_t,
            round_trip(t),
            pt.cb,
            pt.cm
        ));
        Ok(BuiltHull {
            hull,
            file,
            achieved: ach,
            form: FormParameters {
                waterline_exponent: None,
                section_exponent: None,
                smooth_waterplane_coefficient: None,
                section_shift_exponent: gamma,
                iterations: it,
            },
        })
    };
    let Some(cb) = cb_target else {
        return finish(scaled, None, 0);
    };
    if (cb / pt.cb - 1.0).abs() < TOLERANCE {
        return finish(scaled, None, 0);
    }
    let (cb_field, cb_value, cb_why) = spec.cb_given(cb);
    if parent.sections.len() < 3 {
        return Err(bad(
            cb_field,
            cb_value,
            format!(
                "{cb_why}{} has CB {:.4} and no sections to move: scaling keeps its CB",
                parent.name, pt.cb
            ),
        ));
    }
    // Secant on ln γ for the CB of the panelled hull.
    let cb_of = |gamma: f64| -> Result<f64> {
        let hull = shift_sections(&scaled, gamma).to_hull(density)?;
        Ok(measure(&hull, t, rho)?.cb)
    };
    let (mut g0, mut c0) = (1.0f64, cb_of(1.0)?);
    let mut g1 = if cb > c0 { 0.9 } else { 1.1 };
    let mut c1 = cb_of(g1)?;
    for it in 1..=MAX_ITERATIONS {
        if (c1 / cb - 1.0).abs() < TOLERANCE {
            return finish(shift_sections(&scaled, g1), Some(g1), it);
        }
        let (l0, l1) = (g0.ln(), g1.ln());
        let slope = (c1 - c0) / (l1 - l0);
        if !slope.is_finite() || slope == 0.0 {
            break;
        }
        let next = (l1 + (cb - c1) / slope).clamp(l1 - 0.7, l1 + 0.7).exp();
        (g0, c0) = (g1, c1);
        g1 = next;
        c1 = cb_of(g1)?;
    }
    Err(bad(
        cb_field,
        cb_value,
        format!(
            "{cb_why}{} (CB {:.4}) cannot be brought to this CB by moving its sections",
            parent.name, pt.cb
        ),
    ))
}
