//! Statics of the ship in still water: the free-floating equilibrium in sinkage, trim and heel
//! (Newton on the pressure integral, started from a bisection on draft so that a bad start
//! cannot lose it), the hydrostatic table, the GZ curve at constant displacement with free
//! sinkage and trim, the dynamic lever, the vanishing and deck-edge-immersion angles, and the
//! heeling lever whose energy balance gives a target dynamic angle.
//! Depends on: `ship`, `pressure`, `hull` (the mesh, cut directly for section areas), `error`,
//! nalgebra.

use crate::pressure::{immersed, pressure_loads, Pose, StillWater, Workspace};
use crate::ship::Ship;
use crate::{Error, Result};
use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Residuals of the balance at a pose: [(weight − buoyancy)/weight, pitch moment /(W·L),
/// roll moment (plus the heeling moment) /(W·B)], dimensionless.
fn residuals(ship: &Ship, pose: &Pose, heeling_moment: f64, ws: &mut Workspace) -> Vector3<f64> {
    let w = ship.weight();
    let l = ship.hull.lpp_m;
    let loads = pressure_loads(&ship.body, pose, &StillWater, ship.rho * ship.g, ws);
    let k = pose.roll_moment(&loads.moment);
    Vector3::new(
        (loads.force.z + w) / w,
        loads.moment.y / (w * l),
        (k + heeling_moment) / (w * l),
    )
}

/// Depth of G (m) at which the ship, held at the pose's heel and trim, displaces its weight:
/// bisection on the (monotonic) displaced volume, between G at the keel clear of the water
/// and the whole hull immersed.
fn balance_draft(ship: &Ship, heel: f64, trim: f64, ws: &mut Workspace) -> Result<f64> {
    let need = ship.volume_needed();
    // Bounds on G's depth: the body-frame z extent of the rotated mesh.
    let r = Pose {
        x_g: 0.0,
        z_g: 0.0,
        heel,
        trim,
    }
    .rotation();
    let (mut zmin, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in &ship.body.vertices {
        let z = (r * v).z;
        zmin = zmin.min(z);
        zmax = zmax.max(z);
    }
    // z_g = −zmax: lowest point at the surface (dry); z_g = −zmin: highest point at the surface.
    let (mut lo, mut hi) = (-zmax, -zmin);
    let vol = |zg: f64, ws: &mut Workspace| {
        immersed(
            &ship.body,
            &Pose {
                x_g: 0.0,
                z_g: zg,
                heel,
                trim,
            },
            ws,
        )
        .volume
    };
    let full = vol(hi, ws);
    if need >= full {
        return Err(Error::Loading(format!(
            "displacement {:.1} t needs {:.1} m³ of displaced volume but the hull displaces at most {:.1} m³ immersed to the deck ({:.1} t)",
            ship.mass / 1000.0,
            need,
            full,
            full * ship.rho / 1000.0
        )));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if vol(mid, ws) < need {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-12 * (1.0 + ship.hull.depth_m) {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Finite-difference steps for the Jacobian: depth (m), angles (rad).
const DZ: f64 = 1e-5;
const DA: f64 = 1e-6;

/// Free-floating equilibrium under a constant heeling moment (N·m, positive heels to
/// starboard): sinkage, trim and heel all free. Starts from a bisection on draft at even
/// keel, then Newton with a finite-difference Jacobian and a backtracking line search.
pub fn equilibrium(ship: &Ship, heeling_moment: f64) -> Result<Pose> {
    let mut ws = Workspace::default();
    let z0 = balance_draft(ship, 0.0, 0.0, &mut ws)?;
    let mut x = Vector3::new(z0, 0.0, 0.0); // z_g, trim, heel
    let pose = |x: &Vector3<f64>| Pose {
        x_g: 0.0,
        z_g: x[0],
        trim: x[1],
        heel: x[2],
    };
    let mut r = residuals(ship, &pose(&x), heeling_moment, &mut ws);
    for _ in 0..60 {
        if r.norm() < 1e-11 {
            return Ok(pose(&x));
        }
        let mut jac = Matrix3::zeros();
        for (j, d) in [DZ, DA, DA].iter().enumerate() {
            let mut xp = x;
            xp[j] += d;
            let rp = residuals(ship, &pose(&xp), heeling_moment, &mut ws);
            jac.set_column(j, &((rp - r) / *d));
        }
        let Some(step) = jac.lu().solve(&(-r)) else {
            return Err(Error::NoConvergence(
                "equilibrium: singular Jacobian (the hull has no stiffness in heel or trim at this loading)".into(),
            ));
        };
        let mut step = step;
        // Limit the step: 1 m in depth, 5° in angles.
        let lim = (step[0].abs() / 1.0)
            .max(step[1].abs() / 5f64.to_radians())
            .max(step[2].abs() / 5f64.to_radians());
        if lim > 1.0 {
            step /= lim;
        }
        let mut t = 1.0;
        loop {
            let xn = x + step * t;
            let rn = residuals(ship, &pose(&xn), heeling_moment, &mut ws);
            if rn.norm() < r.norm() || t < 1e-3 {
                x = xn;
                r = rn;
                break;
            }
            t *= 0.5;
        }
    }
    if r.norm() < 1e-8 {
        return Ok(pose(&x));
    }
    Err(Error::NoConvergence(format!(
        "no equilibrium found (residual {:.2e}, heel {:.1}°): {}",
        r.norm(),
        x[2].to_degrees(),
        why_no_equilibrium(ship, z0)
    )))
}

/// The likely reason the equilibrium was not found, in words naming the field to change:
/// a ship so light that it floats on a film of water, a ship nearly sunk (little freeboard
/// left at even keel), or else G too high to float upright.
fn why_no_equilibrium(ship: &Ship, z0: f64) -> String {
    let fraction = ship.volume_needed() / ship.hull.mesh.volume_and_centroid().0;
    let draft = z0 + ship.kg;
    let freeboard = ship.hull.height_m() - draft;
    let pct = crate::error::shown_number(100.0 * fraction);
    if fraction < 10.0 * LIGHTEST_FRACTION {
        format!(
            "the displacement ({} t) is only {pct} % of the hull's volume (draft {} m): too light to float on this mesh: give a larger loading.displacement_t (t) or loading.draft_m (m)",
            crate::error::shown_number(ship.mass / 1000.0),
            crate::error::shown_number(draft)
        )
    } else if fraction > 0.9 {
        format!(
            "the ship is nearly sunk: its displacement is {pct} % of the hull's volume, {} m of freeboard left at even keel; lighten loading.displacement_t",
            crate::error::shown_number(freeboard)
        )
    } else {
        format!(
            "is the ship stable upright with KG {} m? (lower loading.kg_m)",
            crate::error::shown_number(ship.kg)
        )
    }
}

/// The smallest displacement accepted, as a fraction of the hull's volume (`resolve` refuses
/// less): at a thousandth of its volume a box floats at a thousandth of its depth, where the
/// panel mesh no longer resolves the waterline.
pub const LIGHTEST_FRACTION: f64 = 1e-3;

/// Balance in sinkage and trim at a fixed heel (rad): returns the pose and the righting
/// lever GZ (m) = −K/(m g), K the roll moment of the pressure about the body x axis.
/// `start` is the (z_g, trim) to start from (the previous angle of a curve).
pub fn balance_at_heel(
    ship: &Ship,
    heel: f64,
    start: Option<(f64, f64)>,
    ws: &mut Workspace,
) -> Result<(Pose, f64)> {
    balance_at_heel_on(ship, heel, start, &StillWater, ws)
}

/// [`balance_at_heel`] on any free surface (a frozen wave for the quasi-static GM in waves).
/// The pose's x_g is 0: place the surface relative to the ship.
pub fn balance_at_heel_on<S: crate::pressure::FreeSurface>(
    ship: &Ship,
    heel: f64,
    start: Option<(f64, f64)>,
    surface: &S,
    ws: &mut Workspace,
) -> Result<(Pose, f64)> {
    let w = ship.weight();
    let l = ship.hull.lpp_m;
    let eval = |x: &Vector2<f64>, ws: &mut Workspace| {
        let p = Pose {
            x_g: 0.0,
            z_g: x[0],
            trim: x[1],
            heel,
        };
        let loads = pressure_loads(&ship.body, &p, surface, ship.rho * ship.g, ws);
        (
            Vector2::new((loads.force.z + w) / w, loads.moment.y / (w * l)),
            p.roll_moment(&loads.moment),
        )
    };
    let mut x = match start {
        Some((z, t)) => Vector2::new(z, t),
        None => Vector2::new(balance_draft(ship, heel, 0.0, ws)?, 0.0),
    };
    let (mut r, mut k) = eval(&x, ws);
    for _ in 0..60 {
        if r.norm() < 1e-12 {
            break;
        }
        let mut jac = Matrix2::zeros();
        for (j, d) in [DZ, DA].iter().enumerate() {
            let mut xp = x;
            xp[j] += d;
            let (rp, _) = eval(&xp, ws);
            jac.set_column(j, &((rp - r) / *d));
        }
        let Some(mut step) = jac.lu().solve(&(-r)) else {
            break;
        };
        let lim = (step[0].abs() / 1.0).max(step[1].abs() / 5f64.to_radians());
        if lim > 1.0 {
            step /= lim;
        }
        let mut t = 1.0;
        loop {
            let xn = x + step * t;
            let (rn, kn) = eval(&xn, ws);
            if rn.norm() < r.norm() || t < 1e-3 {
                x = xn;
                r = rn;
                k = kn;
                break;
            }
            t *= 0.5;
        }
    }
    if r.norm() > 1e-8 {
        // A bad continuation start: restart from a fresh bisection once.
        if start.is_some() {
            return balance_at_heel_on(ship, heel, None, surface, ws);
        }
        return Err(Error::NoConvergence(format!(
            "no balance in sinkage and trim at heel {:.1}° (residual {:.1e})",
            heel.to_degrees(),
            r.norm()
        )));
    }
    Ok((
        Pose {
            x_g: 0.0,
            z_g: x[0],
            trim: x[1],
            heel,
        },
        -k / w,
    ))
}

/// The hydrostatic table of interface.md at the free-floating equilibrium.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
#[serde(default)]
pub struct HydrostaticTable {
    /// Draft at midships (Lpp/2), baseline below the water (m).
    pub draft_m: f64,
    /// Draft at the aft perpendicular (m).
    pub draft_aft_m: f64,
    /// Draft at the forward perpendicular (m).
    pub draft_fwd_m: f64,
    /// Trim angle (deg), positive bow up (by the stern).
    pub trim_deg: f64,
    /// Heel angle (deg), positive starboard down.
    pub heel_deg: f64,
    /// Displaced volume (m³).
    pub volume_m3: f64,
    /// Displacement ρ∇ (t).
    pub displacement_t: f64,
    /// Longitudinal centre of buoyancy from the AP (m).
    pub lcb_m: f64,
    /// Vertical centre of buoyancy above the baseline (m).
    pub kb_m: f64,
    /// Transverse metacentric radius I_T/∇ (m).
    pub bmt_m: f64,
    /// Longitudinal metacentric radius I_L/∇ (m).
    pub bml_m: f64,
    /// Transverse metacentre above the baseline, KB + BMt (m).
    pub kmt_m: f64,
    /// Transverse metacentric height KMt − KG (m).
    pub gmt_m: f64,
    /// Longitudinal metacentric height KB + BML − KG (m).
    pub gml_m: f64,
    /// Waterplane area (m²).
    pub waterplane_area_m2: f64,
    /// Longitudinal centre of flotation from the AP (m).
    pub lcf_m: f64,
    /// Wetted surface area (m²).
    pub wetted_area_m2: f64,
    /// Waterline length (m).
    pub lwl_m: f64,
    /// Waterline beam (m).
    pub bwl_m: f64,
    /// Immersed midship section area (m²).
    pub midship_area_m2: f64,
    /// Block coefficient ∇/(Lpp·Bwl·T).
    pub cb: f64,
    /// Prismatic coefficient ∇/(A_M·Lpp).
    pub cp: f64,
    /// Midship section coefficient A_M/(Bwl·T).
    pub cm: f64,
    /// Depth of G below the still water level (m, negative when G is above it).
    pub z_g_m: f64,
}

/// Hydrostatic table of the ship at pose `pose` in still water.
pub fn table_at(ship: &Ship, pose: &Pose) -> HydrostaticTable {
    let mut ws = Workspace::default();
    let im = immersed(&ship.body, pose, &mut ws);
    let r = pose.rotation();
    let g = pose.g_earth();
    let to_hull = |e: Vector3<f64>| ship.body_to_hull(&(r.transpose() * (e - g)));
    let b = to_hull(Vector3::new(g.x + im.centre.x, im.centre.y, im.centre.z));
    let f = to_hull(Vector3::new(g.x + im.flotation[0], im.flotation[1], 0.0));
    let awp = im.waterplane_area;
    let it = im.waterplane_moments[0] - awp * im.flotation[1].powi(2);
    let il = im.waterplane_moments[1] - awp * im.flotation[0].powi(2);
    let ap = ship.hull.ap_x_m;
    // Drafts are depths of the baseline (hull z = 0) below the water.
    let depth_at = |x: f64| (g + r * ship.hull_to_body(&Vector3::new(ap + x, 0.0, 0.0))).z;
    let lpp = ship.hull.lpp_m;
    let draft = depth_at(lpp / 2.0);
    let (lwl, bwl) = waterline_extent(ship, pose);
    let am = section_area(ship, pose, ap + lpp / 2.0);
    let bmt = it / im.volume;
    let bml = il / im.volume;
    HydrostaticTable {
        draft_m: draft,
        draft_aft_m: depth_at(0.0),
        draft_fwd_m: depth_at(lpp),
        trim_deg: pose.trim.to_degrees(),
        heel_deg: pose.heel.to_degrees(),
        volume_m3: im.volume,
        displacement_t: im.volume * ship.rho / 1000.0,
        lcb_m: b.x,
        kb_m: b.z,
        bmt_m: bmt,
        bml_m: bml,
        kmt_m: b.z + bmt,
        gmt_m: b.z + bmt - ship.kg,
        gml_m: b.z + bml - ship.kg,
        waterplane_area_m2: awp,
        lcf_m: f.x,
        wetted_area_m2: im.wetted_area,
        lwl_m: lwl,
        bwl_m: bwl,
        midship_area_m2: am,
        cb: im.volume / (lpp * bwl * draft),
        cp: im.volume / (am * lpp),
        cm: am / (bwl * draft),
        z_g_m: pose.z_g,
    }
}

/// Length and breadth (m) of the waterline at a pose: the extent of the points where mesh
/// edges cross the still water plane.
fn waterline_extent(ship: &Ship, pose: &Pose) -> (f64, f64) {
    let r = pose.rotation();
    let g = pose.g_earth();
    let e: Vec<Vector3<f64>> = ship.body.vertices.iter().map(|v| g + r * v).collect();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for t in &ship.body.triangles {
        for k in 0..3 {
            let (a, b) = (e[t[k] as usize], e[t[(k + 1) % 3] as usize]);
            if (a.z > 0.0) != (b.z > 0.0) {
                let s = a.z / (a.z - b.z);
                let p = a + (b - a) * s;
                x0 = x0.min(p.x);
                x1 = x1.max(p.x);
                y0 = y0.min(p.y);
                y1 = y1.max(p.y);
            }
        }
    }
    if !x0.is_finite() {
        return (0.0, 0.0);
    }
    (x1 - x0, y1 - y0)
}

/// Immersed area (m²) of the transverse section at hull x = `x_hull` (m) at a pose: a direct
/// cut of the hull mesh by the plane x = `x_hull` of the hull frame (square to the baseline),
/// below the water at that pose (trimmed and heeled).
///
/// Each triangle the plane crosses gives one segment of the section's contour, oriented by
/// the triangle's outward normal (the body on its left), and clipped to the wet side of the
/// waterline. In coordinates (u, w) of the section plane with w the distance below the
/// waterline, the area is −∮ u dw (the coordinates are a reflection of (y, z)): the chords
/// the waterline closes the contour with have dw = 0 and add nothing, so the segments are
/// summed as they come, without chaining them. A vertex on the plane counts as forward of
/// it, which is the cut of a plane moved aft by an infinitesimal amount: the contour stays
/// closed.
///
/// (Before, the area came from the divergence theorem on the wetted hull aft of the plane,
/// which left out the waterplane's share when the ship trims: CM 0.967 for 0.814 on the
/// DTMB 5415 mesh at 0.83° of trim.)
pub fn section_area(ship: &Ship, pose: &Pose, x_hull: f64) -> f64 {
    let r = pose.rotation();
    let g = pose.g_earth();
    let mesh = &ship.hull.mesh;
    // Depth below the water (m) of a hull-frame point: linear, depth = c + a y + b z on the
    // section plane.
    let depth = |p: &Vector3<f64>| (g + r * ship.hull_to_body(p)).z;
    let c = depth(&Vector3::new(x_hull, 0.0, 0.0));
    let a = depth(&Vector3::new(x_hull, 1.0, 0.0)) - c;
    let b = depth(&Vector3::new(x_hull, 0.0, 1.0)) - c;
    let n = a.hypot(b);
    if n == 0.0 {
        return 0.0;
    }
    // (u, w): w the distance below the waterline, u along it.
    let uw = |q: [f64; 2]| [(-b * q[0] + a * q[1]) / n, (c + a * q[0] + b * q[1]) / n];
    let mut sum = 0.0;
    for i in 0..mesh.triangles.len() {
        let v = mesh.corners(i);
        let d = [v[0].x - x_hull, v[1].x - x_hull, v[2].x - x_hull];
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(2);
        for k in 0..3 {
            let (p, q) = (k, (k + 1) % 3);
            if (d[p] < 0.0) != (d[q] < 0.0) {
                let t = d[p] / (d[p] - d[q]);
                let e = v[p] + (v[q] - v[p]) * t;
                pts.push([e.y, e.z]);
            }
        }
        if pts.len() != 2 {
            continue;
        }
        // Orient a → b with the outward normal on its right, (t_z, −t_y) along (n_y, n_z).
        let nrm = (v[1] - v[0]).cross(&(v[2] - v[0]));
        let (mut p0, mut p1) = (pts[0], pts[1]);
        let t = [p1[0] - p0[0], p1[1] - p0[1]];
        if t[1] * nrm.y - t[0] * nrm.z < 0.0 {
            std::mem::swap(&mut p0, &mut p1);
        }
        let (mut q0, mut q1) = (uw(p0), uw(p1));
        // Clip to w ≥ 0 (wet).
        match (q0[1] >= 0.0, q1[1] >= 0.0) {
            (false, false) => continue,
            (true, true) => {}
            (w0, _) => {
                let s = q0[1] / (q0[1] - q1[1]);
                let cut = [q0[0] + s * (q1[0] - q0[0]), 0.0];
                if w0 {
                    q1 = cut;
                } else {
                    q0 = cut;
                }
            }
        }
        sum += 0.5 * (q0[0] + q1[0]) * (q1[1] - q0[1]);
    }
    (-sum).max(0.0)
}

/// Hydrostatics at the free-floating equilibrium without heeling moment.
pub fn hydrostatics(ship: &Ship) -> Result<(Pose, HydrostaticTable)> {
    let pose = equilibrium(ship, 0.0)?;
    Ok((pose, table_at(ship, &pose)))
}

/// The still-water GZ curve at constant displacement, sinkage and trim free.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GzCurve {
    /// Heel angles (deg).
    pub heel_deg: Vec<f64>,
    /// Righting lever GZ (m).
    pub gz_m: Vec<f64>,
    /// Dynamic lever e(φ) = ∫₀^φ GZ dφ (m·rad).
    pub dynamic_lever_m_rad: Vec<f64>,
    /// Sinkage of G relative to the upright equilibrium (m, positive deeper).
    pub sinkage_m: Vec<f64>,
    /// Trim (deg, positive bow up).
    pub trim_deg: Vec<f64>,
    /// Angle of vanishing stability (deg), if within 180°.
    pub vanishing_angle_deg: Option<f64>,
    /// Heel at which the deck edge first immerses (deg), if within 90°.
    pub deck_edge_immersion_deg: Option<f64>,
    /// Upright GMt (m), the initial slope of the curve.
    pub gm_m: f64,
    /// Angle of loll (deg) when GM < 0: where GZ turns positive; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle_of_loll_deg: Option<f64>,
    /// What the reader must know about the angles (the angle of loll, a GZ that dips below
    /// zero and rises again); absent when there is nothing to say.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// A GZ curve sampled on an even grid, with a natural cubic spline through it so that GZ and
/// the dynamic lever can be read between the points.
#[derive(Clone, Debug)]
pub struct GzSpline {
    /// Heel (rad), evenly spaced from 0.
    pub heel: Vec<f64>,
    /// GZ (m).
    pub gz: Vec<f64>,
    /// Second derivatives of the spline (m/rad²).
    m2: Vec<f64>,
    /// Dynamic lever at the grid points (m·rad).
    pub e: Vec<f64>,
}

impl GzSpline {
    /// Spline through (heel, gz), evenly spaced from heel = 0.
    pub fn new(heel: Vec<f64>, gz: Vec<f64>) -> Self {
        let n = heel.len();
        let h = if n > 1 { heel[1] - heel[0] } else { 1.0 };
        // Natural spline, even spacing: M[i-1] + 4 M[i] + M[i+1] = 6/h² (y[i-1] − 2y[i] + y[i+1]).
        let mut m2 = vec![0.0; n];
        if n > 2 {
            let k = n - 2;
            let mut c = vec![0.0; k];
            let mut d = vec![0.0; k];
            for i in 0..k {
                let rhs = 6.0 / (h * h) * (gz[i] - 2.0 * gz[i + 1] + gz[i + 2]);
                let denom = 4.0 - if i > 0 { c[i - 1] } else { 0.0 };
                c[i] = 1.0 / denom;
                d[i] = (rhs - if i > 0 { d[i - 1] } else { 0.0 }) / denom;
            }
            for i in (0..k).rev() {
                m2[i + 1] = d[i] - c[i] * if i + 1 < k { m2[i + 2] } else { 0.0 };
            }
        }
        let mut e = vec![0.0; n];
        for i in 1..n {
            e[i] =
                e[i - 1] + h * (gz[i - 1] + gz[i]) / 2.0 - h.powi(3) * (m2[i - 1] + m2[i]) / 24.0;
        }
        GzSpline { heel, gz, m2, e }
    }

    fn locate(&self, phi: f64) -> (usize, f64, f64) {
        let n = self.heel.len();
        let h = self.heel[1] - self.heel[0];
        let i = ((phi / h).floor() as isize).clamp(0, n as isize - 2) as usize;
        (i, h, phi - self.heel[i])
    }

    /// GZ (m) at heel `phi` (rad).
    pub fn gz_at(&self, phi: f64) -> f64 {
        let (i, h, s) = self.locate(phi);
        let (y0, y1, m0, m1) = (self.gz[i], self.gz[i + 1], self.m2[i], self.m2[i + 1]);
        let a = (h - s) / h;
        let b = s / h;
        a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0
    }

    /// Dynamic lever e(φ) (m·rad) at heel `phi` (rad): the exact integral of the spline.
    pub fn e_at(&self, phi: f64) -> f64 {
        let (i, h, s) = self.locate(phi);
        let (y0, y1, m0, m1) = (self.gz[i], self.gz[i + 1], self.m2[i], self.m2[i + 1]);
        // ∫₀^s of the cubic piece.
        let int_a = s - s * s / (2.0 * h); // ∫ a
        let int_b = s * s / (2.0 * h); // ∫ b
        let int_a3 = (h.powi(4) - (h - s).powi(4)) / (4.0 * h.powi(3)); // ∫ a³
        let int_b3 = s.powi(4) / (4.0 * h.powi(3));
        self.e[i]
            + y0 * int_a
            + y1 * int_b
            + (m0 * (int_a3 - int_a) + m1 * (int_b3 - int_b)) * h * h / 6.0
    }

    /// Largest heel covered (rad).
    pub fn max_heel(&self) -> f64 {
        *self.heel.last().unwrap()
    }

    /// First root of f on (lo, max] found by scanning the grid then bisection.
    fn first_root(&self, lo: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
        let n = 400;
        let hi = self.max_heel();
        let mut a = lo;
        let mut fa = f(a);
        for q in 1..=n {
            let b = lo + (hi - lo) * q as f64 / n as f64;
            let fb = f(b);
            if fa <= 0.0 && fb > 0.0 || fa >= 0.0 && fb < 0.0 {
                let (mut x0, mut x1) = (a, b);
                for _ in 0..100 {
                    let xm = 0.5 * (x0 + x1);
                    if (f(xm) > 0.0) == (fa > 0.0) {
                        x0 = xm;
                    } else {
                        x1 = xm;
                    }
                }
                return Some(0.5 * (x0 + x1));
            }
            a = b;
            fa = fb;
        }
        None
    }

    /// Static angle (rad): the first heel where GZ reaches the heeling lever `lever` (m).
    pub fn static_angle(&self, lever: f64) -> Option<f64> {
        self.first_root(0.0, |p| self.gz_at(p) - lever)
    }

    /// Dynamic angle (rad): the first heel beyond 0 where the righting energy e(φ) equals the
    /// work of the constant heeling lever, e(φ) = lever·φ.
    /// Searched as the root of e(φ)/φ − lever from φ → 0 (where e(φ)/φ → 0), so that a small
    /// lever, whose angle ≈ 2·lever/GM lies below any fixed start, is found too (a lever of
    /// 1 µm gave none).
    pub fn dynamic_angle(&self, lever: f64) -> Option<f64> {
        let start = self.heel[1] * 1e-12;
        self.first_root(start, |p| self.e_at(p) / p - lever)
    }
}

/// Options of a GZ computation.
#[derive(Clone, Copy, Debug)]
pub struct GzOptions {
    /// Largest heel of the output (deg).
    pub heel_max_deg: f64,
    /// Step of the output (deg).
    pub heel_step_deg: f64,
}

impl Default for GzOptions {
    fn default() -> Self {
        GzOptions {
            heel_max_deg: 90.0,
            heel_step_deg: 2.0,
        }
    }
}

/// Compute GZ on an even grid of heels 0..=max (rad), continuing each balance from the
/// previous one. Returns poses and GZ values.
pub fn gz_grid(ship: &Ship, upright: &Pose, step: f64, max: f64) -> Result<(Vec<Pose>, Vec<f64>)> {
    let n = (max / step).round() as usize;
    let mut ws = Workspace::default();
    let mut poses = Vec::with_capacity(n + 1);
    let mut gz = Vec::with_capacity(n + 1);
    let mut start = Some((upright.z_g, upright.trim));
    for i in 0..=n {
        let phi = step * i as f64;
        let (p, g) = balance_at_heel(ship, phi, start, &mut ws)?;
        start = Some((p.z_g, p.trim));
        poses.push(p);
        gz.push(if i == 0 { 0.0 } else { g });
    }
    Ok((poses, gz))
}

/// Still-water stability of a ship: the spline of GZ on a 1° grid up to 180° or the
/// vanishing angle, plus the upright equilibrium.
#[derive(Clone, Debug)]
pub struct Stability {
    /// Upright free-floating equilibrium.
    pub upright: Pose,
    /// GZ spline (1° grid from 0).
    pub spline: GzSpline,
    /// Poses along the grid.
    pub poses: Vec<Pose>,
    /// Angle of vanishing stability (rad): the end of the positive range of GZ that holds
    /// the still-water equilibrium (upright, or the angle of loll when GM < 0).
    pub vanishing: Option<f64>,
    /// Angle of loll (rad): the heel where GZ, negative from upright (GM < 0), turns
    /// positive; None for a ship stable upright.
    pub loll: Option<f64>,
    /// Where GZ is positive again beyond the vanishing angle (rad): its start and its end
    /// (None when it is still positive at the end of the computed curve).
    pub regained: Option<(f64, Option<f64>)>,
    /// Deck-edge immersion angle (rad).
    pub deck_edge: Option<f64>,
    /// Upright GMt (m).
    pub gm: f64,
}

impl Stability {
    /// End of the positive range of GZ that holds heel `phi` (rad, ≥ 0): the first heel
    /// beyond it where GZ turns negative; None if GZ stays positive to the end of the curve.
    pub fn range_end(&self, phi: f64) -> Option<f64> {
        let sp = &self.spline;
        if phi >= sp.max_heel() {
            return None;
        }
        let from = phi.max(sp.heel[1] * 1e-3);
        sp.first_root(from, |p| sp.gz_at(p))
    }

    /// The capsize angle (rad) of a ship under a constant heeling lever whose still-water
    /// static angle is `static_angle` (rad, in the lever's direction): the end of the
    /// positive range of GZ that holds that equilibrium (where the ship would settle), or
    /// without one the vanishing angle. One definition for `simulate`, `heeling` and the
    /// criteria: a GZ that dips below zero and rises again before the static angle is
    /// rolled through, not capsized at. None when GZ never turns negative in the curve.
    pub fn capsize_range_end(&self, static_angle: Option<f64>) -> Option<f64> {
        match static_angle.map(f64::abs) {
            Some(s) if self.vanishing.is_some_and(|v| s > v) => self.range_end(s),
            _ => self.vanishing,
        }
    }

    /// What the reader must know about the angles: the angle of loll, and a GZ that dips
    /// below zero and rises again (a second positive range), in words.
    pub fn angle_notes(&self) -> Vec<String> {
        let mut notes = Vec::new();
        if let Some(l) = self.loll {
            notes.push(format!(
                "GZ is negative from upright (GM = {:.3} m): the ship lolls to {:.1}° either side (the angle of loll, where GZ turns positive); the angle of vanishing stability {} is the end of the positive range from the angle of loll",
                self.gm,
                l.to_degrees(),
                self.vanishing
                    .map_or("(beyond the computed curve)".to_string(), |v| format!(
                        "{:.1}°",
                        v.to_degrees()
                    ))
            ));
        } else if self.spline.gz.len() > 1 && self.spline.gz[1] < 0.0 {
            notes.push(format!(
                "GM = {:.3} m and GZ is negative at every heel to 90°: the ship does not float upright (no angle of loll, no static angle)",
                self.gm
            ));
        }
        if let (Some(v), Some((a, b))) = (self.vanishing, self.regained) {
            notes.push(format!(
                "GZ dips below zero at the angle of vanishing stability {:.1}° and is positive again from {:.1}°{}: a heeling moment whose static angle lies in that second range is rolled through the dip (the capsize angle is then the end of that range)",
                v.to_degrees(),
                a.to_degrees(),
                b.map_or(" to the end of the computed curve".to_string(), |b| format!(
                    " to {:.1}°",
                    b.to_degrees()
                ))
            ));
        }
        notes
    }
}

/// Compute the still-water stability of `ship`: GZ on a 1° grid from 0 up to just past the
/// vanishing angle (at most 180°).
pub fn stability(ship: &Ship) -> Result<Stability> {
    let (upright, table) = hydrostatics(ship)?;
    let step = 1f64.to_radians();
    let mut ws = Workspace::default();
    let mut poses = vec![Pose {
        heel: 0.0,
        ..upright
    }];
    let mut gz = vec![0.0];
    let mut start = Some((upright.z_g, upright.trim));
    let mut vanishing = None;
    for i in 1..=180 {
        let phi = step * i as f64;
        let (p, g) = balance_at_heel(ship, phi, start, &mut ws)?;
        start = Some((p.z_g, p.trim));
        poses.push(p);
        gz.push(g);
        if vanishing.is_none() && g < 0.0 && gz[i - 1] >= 0.0 && i > 1 {
            vanishing = Some(i);
        }
        // Go a few degrees past the vanishing angle so the spline covers it well, and on
        // while GZ is positive again (a second positive range, followed to its end).
        if let Some(v) = vanishing {
            if i >= v + 3 && i >= 30 && g < 0.0 {
                break;
            }
        }
    }
    let spline = GzSpline::new((0..gz.len()).map(|i| step * i as f64).collect(), gz);
    let vanishing = vanishing.and_then(|v| {
        let lo = step * (v - 1) as f64;
        spline.first_root(lo, |p| spline.gz_at(p))
    });
    // GZ negative from upright (GM < 0, or a waterline at a knuckle): the angle of loll,
    // where GZ first turns positive, if within 90° (beyond, the ship floats on its side or
    // upside down: it does not float upright, and has no angle of loll).
    let loll = (spline.gz.len() > 1 && spline.gz[1] < 0.0)
        .then(|| spline.first_root(spline.heel[1] * 1e-3, |p| spline.gz_at(p)))
        .flatten()
        .filter(|l| *l <= std::f64::consts::FRAC_PI_2);
    // A second positive range beyond the vanishing angle, within the computed curve.
    let regained = vanishing.and_then(|v| {
        let a = spline.first_root(v + 1e-6, |p| spline.gz_at(p))?;
        let b = spline.first_root(a + 1e-6, |p| spline.gz_at(p));
        Some((a, b))
    });
    let deck_edge = deck_edge_immersion(ship, &spline, &poses, &mut ws);
    Ok(Stability {
        upright,
        spline,
        poses,
        vanishing,
        loll,
        regained,
        deck_edge,
        gm: table.gmt_m,
    })
}

/// Heel (rad) at which the first starboard deck-edge point reaches the water, with sinkage
/// and trim free, by bisection between the grid angles; None below 90° if it never does.
fn deck_edge_immersion(
    ship: &Ship,
    spline: &GzSpline,
    poses: &[Pose],
    ws: &mut Workspace,
) -> Option<f64> {
    if ship.hull.deck_edge.is_empty() {
        return None;
    }
    let pts: Vec<Vector3<f64>> = ship
        .hull
        .deck_edge
        .iter()
        .map(|p| ship.hull_to_body(p))
        .collect();
    let depth = |pose: &Pose| {
        let r = pose.rotation();
        let g = pose.g_earth();
        pts.iter()
            .map(|p| (g + r * p).z)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let n = poses.len().min(91);
    for i in 1..n {
        if depth(&poses[i]) > 0.0 {
            let (mut a, mut b) = (spline.heel[i - 1], spline.heel[i]);
            let mut st = (poses[i - 1].z_g, poses[i - 1].trim);
            for _ in 0..40 {
                let m = 0.5 * (a + b);
                let Ok((p, _)) = balance_at_heel(ship, m, Some(st), ws) else {
                    return Some(m);
                };
                if depth(&p) > 0.0 {
                    b = m;
                } else {
                    a = m;
                    st = (p.z_g, p.trim);
                }
            }
            return Some(0.5 * (a + b));
        }
    }
    None
}

/// The GZ curve of interface.md on the requested grid, with the angles from the 1° spline.
pub fn gz_curve(ship: &Ship, options: &GzOptions) -> Result<GzCurve> {
    let st = stability(ship)?;
    let step = options.heel_step_deg.to_radians();
    let max = options.heel_max_deg.to_radians();
    let (poses, gz) = gz_grid(ship, &st.upright, step, max)?;
    let heel: Vec<f64> = poses.iter().map(|p| p.heel).collect();
    // Dynamic lever from the exact integral of the 1° spline up to where it ends (a few
    // degrees past the vanishing angle), continued beyond it by the exact integral of a
    // spline through the output points themselves: a number at every heel, never NaN.
    let out_spline = (gz.len() > 1).then(|| GzSpline::new(heel.clone(), gz.clone()));
    let end = st.spline.max_heel();
    let e: Vec<f64> = heel
        .iter()
        .map(|&p| match &out_spline {
            Some(o) if p > end => st.spline.e_at(end) + o.e_at(p) - o.e_at(end),
            _ => st.spline.e_at(p.min(end)),
        })
        .collect();
    Ok(GzCurve {
        heel_deg: heel.iter().map(|p| p.to_degrees()).collect(),
        gz_m: gz,
        dynamic_lever_m_rad: e,
        sinkage_m: poses.iter().map(|p| p.z_g - st.upright.z_g).collect(),
        trim_deg: poses.iter().map(|p| p.trim.to_degrees()).collect(),
        vanishing_angle_deg: st.vanishing.map(f64::to_degrees),
        deck_edge_immersion_deg: st.deck_edge.map(f64::to_degrees),
        gm_m: st.gm,
        angle_of_loll_deg: st.loll.map(f64::to_degrees),
        notes: st.angle_notes(),
    })
}

/// The heeling lever and its angles.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Heeling {
    /// Heeling lever l_h (m); the moment is Δ g l_h.
    pub lever_m: f64,
    /// Heeling moment Δ g l_h (kN·m).
    pub moment_kn_m: f64,
    /// Static angle where GZ = l_h (deg), if any; signed as the roll (negative to port for a
    /// negative lever).
    pub static_angle_deg: Option<f64>,
    /// Dynamic angle where e(φ) = l_h φ (deg), if any (none: the ship capsizes); signed as
    /// the roll.
    pub dynamic_angle_deg: Option<f64>,
}

/// How the heeling lever is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LeverSpec {
    /// A lever (m).
    Lever(f64),
    /// The lever whose energy balance gives this dynamic angle (rad).
    TargetDynamicAngle(f64),
}

/// Size the heeling lever and find its static and dynamic angles on the still-water curve.
pub fn heeling(ship: &Ship, st: &Stability, spec: LeverSpec) -> Result<Heeling> {
    let lever = match spec {
        LeverSpec::Lever(l) => l,
        LeverSpec::TargetDynamicAngle(phi) => {
            if let Some(v) = st.vanishing {
                if phi >= v {
                    return Err(Error::field(
                        "heeling.target_dynamic_angle_deg",
                        format!("{:.2}", phi.to_degrees()),
                        format!("must be below the vanishing angle {:.1}°", v.to_degrees()),
                    ));
                }
            }
            if phi > st.spline.max_heel() {
                return Err(Error::field(
                    "heeling.target_dynamic_angle_deg",
                    phi.to_degrees(),
                    "beyond the computed GZ range",
                ));
            }
            let l = st.spline.e_at(phi) / phi;
            if l <= 0.0 {
                return Err(Error::field(
                    "heeling.target_dynamic_angle_deg",
                    format!("{:.2}", phi.to_degrees()),
                    format!(
                        "cannot be reached: GZ is negative from upright (GM {:.3} m{}), so no heeling lever brings the energy balance to this angle; give heeling.lever_m",
                        st.gm,
                        st.loll.map_or(String::new(), |l| format!(
                            ", angle of loll {:.1}°",
                            l.to_degrees()
                        ))
                    ),
                ));
            }
            // The first crossing must be the target itself, not an earlier one.
            if let Some(d) = st.spline.dynamic_angle(l) {
                if d < phi - 1e-6 {
                    return Err(Error::field(
                        "heeling.target_dynamic_angle_deg",
                        format!("{:.2}", phi.to_degrees()),
                        format!(
                            "cannot be reached: the energy balance is already met at {:.1}°",
                            d.to_degrees()
                        ),
                    ));
                }
            }
            l
        }
    };
    // A moment to port (negative lever) heels the ship to port: on a hull symmetric about its
    // centreplane GZ(−φ) = −GZ(φ), so its angles are those of |lever| with the lever's sign
    // (the sign of the roll, starboard down positive). A zero lever has zero angles.
    let side = if lever < 0.0 { -1.0 } else { 1.0 };
    let signed = |a: Option<f64>| a.map(|a| side * a.to_degrees());
    // An angle beyond 90° is no equilibrium of a ship that floats (the curve runs on to
    // 180° when GZ never turns negative, and GZ meets a lever again near 180°): none.
    let within = |a: Option<f64>| a.filter(|a| *a <= std::f64::consts::FRAC_PI_2);
    let (static_angle, dynamic_angle) = if lever == 0.0 {
        // No moment: the ship rests upright, or at its angle of loll when GM < 0.
        (Some(st.loll.unwrap_or(0.0)), Some(0.0))
    } else if st.gm > 0.0 && lever.abs() / st.gm < 1e-12 * st.spline.heel[1] {
        // A lever so small that its angles lie below the root search's first point and
        // resolution (a lever of 1e-320 m gave a static angle of 8e-32° by bisection, and
        // no dynamic angle: e(φ)/φ − l is 0/0 there). GZ = GM φ to O(φ³) near upright,
        // so GM φ = l and GM φ²/2 = l φ: φ_s = l/GM and φ_d = 2 l/GM, exact to a relative
        // 1e-24 at these angles.
        let s = lever.abs() / st.gm;
        (Some(s), Some(2.0 * s))
    } else {
        (
            within(st.spline.static_angle(lever.abs())),
            within(st.spline.dynamic_angle(lever.abs())),
        )
    };
    Ok(Heeling {
        lever_m: lever,
        moment_kn_m: ship.weight() * lever / 1000.0,
        static_angle_deg: signed(static_angle),
        dynamic_angle_deg: signed(dynamic_angle),
    })
}
