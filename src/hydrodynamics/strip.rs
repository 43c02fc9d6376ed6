//! Strip theory of Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea loads", Trans.
//! SNAME 78) for heave and pitch with the forward-speed terms, on sections cut from the hull
//! mesh at its still-water equilibrium and solved by Frank's close-fit method
//! (`section2d`), with the 2D solutions cached per encounter frequency.
//!
//! Radiation (STF Table 1; x from G, forward; ω = encounter frequency; A⁰, B⁰ the zero-speed
//! integrals ∫a33 dx, ∫b33 dx; optional transom terms with the aftmost section a33ᴬ, b33ᴬ at
//! x_A):
//!   A33 = ∫a33 − U/ω² b33ᴬ                B33 = ∫b33 + U a33ᴬ
//!   A35 = −∫x a33 − U/ω² B⁰ + U/ω² x_A b33ᴬ − U²/ω² a33ᴬ
//!   B35 = −∫x b33 + U A⁰ − U x_A a33ᴬ − U²/ω² b33ᴬ
//!   A53 = −∫x a33 + U/ω² B⁰ + U/ω² x_A b33ᴬ
//!   B53 = −∫x b33 − U A⁰ − U x_A a33ᴬ
//!   A55 = ∫x² a33 + U²/ω² A⁰ − U/ω² x_A² b33ᴬ + U²/ω² x_A a33ᴬ
//!   B55 = ∫x² b33 + U²/ω² B⁰ + U x_A² a33ᴬ + U²/ω² x_A b33ᴬ
//! (STF's axes: heave up, pitch bow down; ours flip both, which leaves every coefficient as it
//! is.) The transom terms are off by default: they are known to overstate the speed effect
//! for a transom that runs dry, as DTMB 5415's does at speed.
//!
//! Diffraction (STF's h₃ with the 2D heave potential ψ₃ at the encounter frequency): per
//! unit wave amplitude and length, d₃(x) = ρ g k e^{ikx cos μ} ∫_C ψ₃ e^{kz} n_z dl (heave up,
//! time factor e^{−iω_e t}); F₃ = ∫d₃ dx; pitch (bow down) F₅ = −∫x d₃ dx + U/(iω_e) ∫d₃ dx.
//! Froude–Krylov: the linear incident-wave pressure integrated exactly over the wetted mesh
//! (surge, heave and the full pitch moment about G). Surge: A11 from Lamb's k₁ of the prolate
//! spheroid with the ship's length and twice its displaced volume (the double body); B11 from
//! the Haskind–Newman relation with a cos θ directional pattern of the surge exciting force,
//! B11 = k ω |X₁|²/(4 ρ g²); surge diffraction by the long-wave (G. I. Taylor) estimate
//! f₁ᴰ = (A11/ρ∇) f₁ᶠᴷ. All three are estimates, small beside the inertia and the
//! Froude–Krylov force, and are said so in `method`.
//! Depends on: `cut`, `section2d`, `hydrostatics`, `pressure`, `hull` (clipping), `ship`.

use super::cut::{cut_section, CutSection};
use super::section2d::{HeaveSolution, Section2d};
use super::{froude_krylov, froude_krylov_oblique, Coefficients};
use crate::hydrostatics::hydrostatics;
use crate::pressure::{BodyMesh, Pose};
use crate::ship::Ship;
use crate::{Error, Result};
use nalgebra::Complex;
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

type C = Complex<f64>;

/// Discretisation and options of the strip model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripOptions {
    /// Number of strips along the wetted length (sections at their midpoints).
    pub stations: usize,
    /// Segments per half-section (about; polyline vertices are kept).
    pub segments: usize,
    /// Add STF's transom terms.
    pub transom_terms: bool,
    /// Lowest encounter frequency (rad/s) the 2D problems are solved at; below it the
    /// coefficients of this frequency are used (the 2D heave added mass diverges as ω_e → 0).
    pub min_encounter_frequency: f64,
}

impl Default for StripOptions {
    fn default() -> Self {
        StripOptions {
            stations: 25,
            segments: 20,
            transom_terms: false,
            min_encounter_frequency: 0.05,
        }
    }
}

/// One strip: its section and where it is.
#[derive(Clone, Debug)]
pub struct Station {
    /// Hull-frame x of the section (m).
    pub x_hull: f64,
    /// x from G, forward (m).
    pub x: f64,
    /// Strip width (m).
    pub dx: f64,
    /// Immersed section area (m²).
    pub area: f64,
    /// Waterline beam (m).
    pub beam: f64,
    /// Local draft (m).
    pub draft: f64,
    /// The discretised section (None: nothing immersed).
    pub section: Option<Section2d>,
}

/// How much work the model has done.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripCost {
    /// Number of 2D section solves so far.
    pub solves_2d: usize,
    /// Number of encounter frequencies in the cache.
    pub cached_frequencies: usize,
    /// Time spent in the 2D solves (s); None where there is no clock (wasm).
    pub solve_seconds: Option<f64>,
}

/// Strip-theory model of one ship at one loading: the sections are extracted once, the
/// sectional 2D solutions are cached per encounter frequency (item 5 of issue 4).
pub struct StripModel {
    name: String,
    options: StripOptions,
    rho: f64,
    g: f64,
    volume: f64,
    length: f64,
    stations: Vec<Station>,
    transom: Option<Station>,
    body: BodyMesh,
    pose: Pose,
    k1: f64,
    cache: Mutex<HashMap<u64, Arc<Vec<Option<HeaveSolution>>>>>,
    solves: AtomicUsize,
    nanos: AtomicUsize,
}

impl std::fmt::Debug for StripModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StripModel")
            .field("name", &self.name)
            .field("options", &self.options)
            .field("stations", &self.stations.len())
            .finish()
    }
}

/// A section strip theory cannot solve, with what the user can choose instead.
fn what_to_choose(e: Error) -> Error {
    match e {
        Error::HullGeometry { name, reason } => Error::HullGeometry {
            name,
            reason: format!(
                "{reason}; strip theory cannot use this section: choose hydrodynamics \"none\" (no radiation or diffraction), a panel code's results (a WAMIT path), or for an STL or GDF mesh mesh_stations to re-section it"
            ),
        },
        other => other,
    }
}

impl StripModel {
    /// Build with the default options.
    pub fn new(ship: &Ship) -> Result<StripModel> {
        StripModel::with_options(ship, StripOptions::default())
    }

    /// Build: find the equilibrium, cut the sections, discretise them.
    pub fn with_options(ship: &Ship, options: StripOptions) -> Result<StripModel> {
        let name = ship.hull.name.clone();
        if options.stations < 3 || options.segments < 4 {
            return Err(Error::HullGeometry {
                name,
                reason: format!(
                    "strip theory needs at least 3 stations and 4 segments per section (asked {} and {})",
                    options.stations, options.segments
                ),
            });
        }
        let (pose, table) = hydrostatics(ship)?;
        let z_wl = |x: f64| {
            let (st, ct) = pose.trim.sin_cos();
            ship.kg + (pose.z_g - st * (x - ship.lcg)) / ct
        };
        let (x0, x1) = wetted_extent(ship, &z_wl);
        if x1 <= x0 {
            return Err(Error::HullGeometry {
                name,
                reason: "no wetted length at the equilibrium".into(),
            });
        }
        let dx = (x1 - x0) / options.stations as f64;
        let make = |x: f64, width: f64| -> Result<Station> {
            let cut: CutSection =
                cut_section(&ship.hull.mesh, x, z_wl(x), &name).map_err(what_to_choose)?;
            let section = if cut.is_empty() || cut.area() <= 1e-6 * table.midship_area_m2 {
                None
            } else {
                Some(
                    cut.to_section2d(&name, options.segments)
                        .map_err(what_to_choose)?,
                )
            };
            Ok(Station {
                x_hull: x,
                x: x - ship.lcg,
                dx: width,
                area: cut.area(),
                beam: 2.0 * cut.half_beam(),
                draft: cut.draft(),
                section,
            })
        };
        let mut stations = Vec::with_capacity(options.stations);
        for i in 0..options.stations {
            stations.push(make(x0 + (i as f64 + 0.5) * dx, dx)?);
        }
        // The transom section: just forward of the aft end of the wetted length.
        let transom = make(x0 + 1e-3 * dx, 0.0)?;
        let transom = transom.section.as_ref().map(|_| transom.clone());
        let length = x1 - x0;
        let k1 = lamb_k1(length, 2.0 * table.volume_m3);
        Ok(StripModel {
            name,
            options,
            rho: ship.rho,
            g: ship.g,
            volume: table.volume_m3,
            length,
            stations,
            transom,
            body: ship.body.clone(),
            pose,
            k1,
            cache: Mutex::new(HashMap::new()),
            solves: AtomicUsize::new(0),
            nanos: AtomicUsize::new(0),
        })
    }

    /// The strips.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// Σ (n + m)² over the sections solved at each frequency (n hull and m lid segments):
    /// the influence pairs of their source systems, what a frequency's 2D work scales with
    /// (`budget`).
    pub fn influence_pairs(&self) -> f64 {
        self.stations
            .iter()
            .chain(self.transom.iter())
            .filter_map(|st| st.section.as_ref())
            .map(|s| ((s.hull.len() + s.lid.len()) as f64).powi(2))
            .sum()
    }

    /// The equilibrium pose the sections were cut at.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Work done so far.
    pub fn cost(&self) -> StripCost {
        let n = self.solves.load(Ordering::Relaxed);
        StripCost {
            solves_2d: n,
            cached_frequencies: self.cache.lock().map(|c| c.len()).unwrap_or(0),
            solve_seconds: if cfg!(target_arch = "wasm32") {
                None
            } else {
                Some(self.nanos.load(Ordering::Relaxed) as f64 * 1e-9)
            },
        }
    }

    /// Solve (or fetch) every section at encounter frequency `sigma` (rad/s).
    pub fn sectional(&self, sigma: f64) -> Result<Arc<Vec<Option<HeaveSolution>>>> {
        let key = sigma.to_bits();
        if let Some(v) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(v);
        }
        let kk = sigma * sigma / self.g;
        let clock = Clock::start();
        let mut out = Vec::with_capacity(self.stations.len() + 1);
        for st in self.stations.iter().chain(self.transom.iter()) {
            out.push(match &st.section {
                Some(s) => Some(s.solve_heave(kk).map_err(|e| match e {
                    Error::NoConvergence(m) => Error::NoConvergence(format!(
                        "{}: section at x = {:.3} m: {m}",
                        self.name, st.x_hull
                    )),
                    other => other,
                })?),
                None => None,
            });
        }
        let n = out.iter().filter(|s| s.is_some()).count();
        self.solves.fetch_add(n, Ordering::Relaxed);
        self.nanos.fetch_add(clock.nanos(), Ordering::Relaxed);
        let arc = Arc::new(out);
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, arc.clone());
        }
        Ok(arc)
    }

    /// Coefficients at wave frequency `omega` (rad/s), ship speed `speed` (m/s) and heading
    /// `heading` (rad; π head sea, 0 following sea), in the conventions of the module docs.
    pub fn coefficients(&self, omega: f64, speed: f64, heading: f64) -> Result<Coefficients> {
        let p = self.excitation_parts(omega, speed, heading)?;
        let (a11, b11) = self.surge_radiation(p.sigma);
        let r = p.radiation;
        let mut notes = p.notes;
        if p.sigma_true < self.options.min_encounter_frequency {
            notes.push(format!(
                "encounter frequency {:.4} rad/s below {:.3}: coefficients of {:.3} rad/s used",
                p.sigma_true,
                self.options.min_encounter_frequency,
                self.options.min_encounter_frequency
            ));
        }
        Ok(Coefficients {
            omega,
            omega_e: p.sigma_true,
            a11,
            a33: r.a33,
            a35: r.a35,
            a53: r.a53,
            a55: r.a55,
            b11,
            b33: r.b33,
            b35: r.b35,
            b53: r.b53,
            b55: r.b55,
            f1_fk: p.fk[0],
            f3_fk: p.fk[1],
            f5_fk: p.fk[2],
            f1_diff: p.diffraction[0],
            f3_diff: p.diffraction[1],
            f5_diff: p.diffraction[2],
            method: self.method(&notes),
        })
    }

    /// The diffraction force per metre of wave amplitude at wave frequency `omega` (rad/s),
    /// speed `speed` (m/s) and heading `heading` (rad): [surge (N/m), heave (N/m), pitch
    /// (N·m/m)], those of [`StripModel::coefficients`] bit for bit, without the surge damping's
    /// Haskind integral (a second Froude–Krylov integral over the hull mesh, at the encounter
    /// wave number, the dearest part of a frequency there). What an irregular sea's
    /// components need (`sea::excitation`), at 40 frequencies.
    pub fn diffraction(&self, omega: f64, speed: f64, heading: f64) -> Result<[C; 3]> {
        Ok(self.excitation_parts(omega, speed, heading)?.diffraction)
    }

    /// Everything of [`StripModel::coefficients`] but the surge radiation pair.
    fn excitation_parts(&self, omega: f64, speed: f64, heading: f64) -> Result<ExcitationParts> {
        if !(omega.is_finite() && omega > 0.0) {
            return Err(Error::field(
                "omega",
                omega,
                "wave frequency must be > 0 rad/s",
            ));
        }
        if !speed.is_finite() {
            return Err(Error::field("speed", speed, "must be finite"));
        }
        let (rho, g, u) = (self.rho, self.g, speed);
        let k = omega * omega / g;
        let cmu = heading.cos();
        let we = omega - k * u * cmu;
        let sigma_true = we.abs();
        let sigma = sigma_true.max(self.options.min_encounter_frequency);
        // Spatial factor of the incident wave in the e^{−iσt} problem; conjugate at the end
        // when the waves overtake the ship faster than it meets them (ω_e < 0).
        let dir = if we >= 0.0 { cmu } else { -cmu };
        // sin μ of the sections' transverse phase: exactly 0 in head and following seas.
        let smu = crate::waves::transverse_sin(heading);
        let sols = self.sectional(sigma)?;
        let m = self.strip_sums(&sols, k, dir, smu);
        let uw2 = u / (sigma * sigma); // U/ω²
        let uu2 = (u / sigma).powi(2); // U²/ω²
        let mut r = HeavePitch {
            a33: m.a0,
            b33: m.b0,
            a35: -m.ax - uw2 * m.b0,
            b35: -m.bx + u * m.a0,
            a53: -m.ax + uw2 * m.b0,
            b53: -m.bx - u * m.a0,
            a55: m.axx + uu2 * m.a0,
            b55: m.bxx + uu2 * m.b0,
        };
        let i = C::new(0.0, 1.0);
        let speed_term = C::new(u, 0.0) / (i * sigma);
        let mut f3_up = m.d3;
        let mut f5_down = -m.d3x + speed_term * m.d3;
        let mut notes = Vec::new();
        if self.options.transom_terms && u != 0.0 {
            if let (Some(tr), Some(Some(sol))) = (&self.transom, sols.last()) {
                let (aa, ba, xa) = (sol.added_mass(rho), sol.damping(rho, g), tr.x);
                r.add_transom(aa, ba, xa, u, uw2, uu2);
                if let Some(sec) = &tr.section {
                    let hs = if smu == 0.0 {
                        sec.diffraction_integral(sol, k)
                    } else {
                        sec.diffraction_integral_oblique(sol, k, smu)
                    };
                    let ha = C::from_polar(rho * g * k, k * dir * xa) * hs;
                    // STF's transom term ρα (U/iω) h^A, written for e^{−iωt}.
                    f3_up += -speed_term * ha;
                    f5_down += speed_term * ha * xa;
                }
                notes.push("with STF transom terms".to_string());
            }
        }
        let (mut f3_diff, mut f5_diff) = (-f3_up, -f5_down);
        if we < 0.0 {
            f3_diff = f3_diff.conj();
            f5_diff = f5_diff.conj();
        }
        let fk = if smu == 0.0 {
            froude_krylov(&self.body, &self.pose, rho, g, k, cmu)
        } else {
            let f = froude_krylov_oblique(&self.body, &self.pose, rho, g, k, heading);
            [f[0], f[1], f[3]]
        };
        Ok(ExcitationParts {
            sigma,
            sigma_true,
            radiation: r,
            fk,
            diffraction: [fk[0] * self.surge_added_mass_ratio(), f3_diff, f5_diff],
            notes,
        })
    }

    /// The zero-speed heave–pitch added mass and damping at wave frequency `omega` (rad/s),
    /// without the excitation: what the radiation-memory fit's table needs. They are those of
    /// [`StripModel::coefficients`] at zero speed (any heading), bit for bit, without its
    /// Froude–Krylov integral over the hull mesh (the dearest part of a frequency there).
    /// Row-major `[A33, A35, A53, A55]` (kg, kg m, kg m, kg m²) and the same for B (per s).
    pub fn zero_speed_radiation(&self, omega: f64) -> Result<([f64; 4], [f64; 4])> {
        if !(omega.is_finite() && omega > 0.0) {
            return Err(Error::field(
                "omega",
                omega,
                "wave frequency must be > 0 rad/s",
            ));
        }
        let sigma = omega.max(self.options.min_encounter_frequency);
        let sols = self.sectional(sigma)?;
        let m = self.strip_sums(&sols, omega * omega / self.g, 1.0, 0.0);
        Ok(([m.a0, -m.ax, -m.ax, m.axx], [m.b0, -m.bx, -m.bx, m.bxx]))
    }

    /// The strip integrals over the sections of the sectional solutions `sols` at wave
    /// number `k` (rad/m) and direction factor `dir` (cos μ, or −cos μ for overtaking waves).
    fn strip_sums(&self, sols: &[Option<HeaveSolution>], k: f64, dir: f64, smu: f64) -> StripSums {
        let (rho, g) = (self.rho, self.g);
        let mut m = StripSums::default();
        for (st, sol) in self.stations.iter().zip(sols.iter()) {
            let (Some(sec), Some(sol)) = (&st.section, sol) else {
                continue;
            };
            let a = sol.added_mass(rho);
            let b = sol.damping(rho, g);
            let w = st.dx;
            m.a0 += a * w;
            m.b0 += b * w;
            m.ax += st.x * a * w;
            m.bx += st.x * b * w;
            m.axx += st.x * st.x * a * w;
            m.bxx += st.x * st.x * b * w;
            let hs = if smu == 0.0 {
                sec.diffraction_integral(sol, k)
            } else {
                sec.diffraction_integral_oblique(sol, k, smu)
            };
            let h = C::from_polar(rho * g * k, k * dir * st.x) * hs;
            m.d3 += h * w;
            m.d3x += h * (st.x * w);
        }
        m
    }

    /// Surge radiation: A11 from Lamb's k1, B11 by Haskind–Newman at the encounter frequency
    /// `sigma` (rad/s, head-sea excitation at K = σ²/g): (A11 kg, B11 N·s/m). The surge
    /// diffraction force (in `excitation_parts`) is the Froude–Krylov one in the long-wave
    /// estimate (A11/ρ∇)·FK.
    fn surge_radiation(&self, sigma: f64) -> (f64, f64) {
        let (rho, g) = (self.rho, self.g);
        let a11 = self.k1 * (rho * self.volume);
        let kk = sigma * sigma / g;
        let x1 = froude_krylov(&self.body, &self.pose, rho, g, kk, -1.0)[0]
            * (1.0 + self.surge_added_mass_ratio());
        let b11 = kk * sigma * x1.norm_sqr() / (4.0 * rho * g * g);
        (a11, b11)
    }

    /// A11/ρ∇ from Lamb's k1, computed as A11 divided by ρ∇ (k1 ρ∇/ρ∇, which is not always k1
    /// to the last bit: kept so, the surge terms are those of every earlier result).
    fn surge_added_mass_ratio(&self) -> f64 {
        let rho_v = self.rho * self.volume;
        self.k1 * rho_v / rho_v
    }

    /// How the coefficients were obtained, with the `notes` of this frequency.
    fn method(&self, notes: &[String]) -> String {
        let nsec = self.stations.iter().filter(|s| s.section.is_some()).count();
        let segs = self
            .stations
            .iter()
            .filter_map(|s| s.section.as_ref())
            .map(|s| s.hull.len())
            .sum::<usize>() as f64
            / nsec.max(1) as f64;
        // No work counts or timings here: the text is part of results, which must be the same
        // bytes for the same case whatever ran before it (`batch`) and however fast; the
        // counts are in `cost()`.
        format!(
            "strip theory (Salvesen–Tuck–Faltinsen 1970{}), Frank close-fit 2D heave with the free-surface Green function and an interior-waterline lid (no irregular frequencies): {nsec} sections × {segs:.0} segments over {:.2} m; Froude–Krylov by pressure integration on the wetted mesh; A11 = {:.4} ρ∇ (Lamb's k1, prolate spheroid of the double body), B11 Haskind–Newman estimate, surge diffraction long-wave estimate (A11/ρ∇)·FK{}",
            if self.options.transom_terms { ", transom terms" } else { ", no transom terms" },
            self.length,
            self.k1,
            if notes.is_empty() { String::new() } else { format!("; {}", notes.join("; ")) },
        )
    }
}

/// The sums over the strips: ∫a, ∫b, ∫x a, ∫x b, ∫x² a, ∫x² b (sectional added mass a and
/// damping b, x from G) and the heave and pitch diffraction integrals ∫h, ∫x h.
#[derive(Clone, Copy, Debug, Default)]
struct StripSums {
    a0: f64,
    b0: f64,
    ax: f64,
    bx: f64,
    axx: f64,
    bxx: f64,
    d3: C,
    d3x: C,
}

/// What [`StripModel::excitation_parts`] returns: the encounter frequency used (rad/s) and the
/// true one, the heave–pitch radiation, the Froude–Krylov and diffraction forces per metre of
/// amplitude (surge, heave, pitch), and the notes of the frequency.
struct ExcitationParts {
    sigma: f64,
    sigma_true: f64,
    radiation: HeavePitch,
    fk: [C; 3],
    diffraction: [C; 3],
    notes: Vec<String>,
}

/// The heave–pitch added masses and damping of STF.
#[derive(Clone, Copy, Debug)]
struct HeavePitch {
    a33: f64,
    b33: f64,
    a35: f64,
    b35: f64,
    a53: f64,
    b53: f64,
    a55: f64,
    b55: f64,
}

impl HeavePitch {
    /// STF's transom terms: the aftmost section's added mass `aa` and damping `ba` at `xa`
    /// (m from G), speed `u` (m/s), U/ω² `uw2` and U²/ω² `uu2`.
    fn add_transom(&mut self, aa: f64, ba: f64, xa: f64, u: f64, uw2: f64, uu2: f64) {
        self.a33 += -uw2 * ba;
        self.b33 += u * aa;
        self.a35 += uw2 * xa * ba - uu2 * aa;
        self.b35 += -u * xa * aa - uu2 * ba;
        self.a53 += uw2 * xa * ba;
        self.b53 += -u * xa * aa;
        self.a55 += -uw2 * xa * xa * ba + uu2 * xa * aa;
        self.b55 += u * xa * xa * aa + uu2 * xa * ba;
    }
}

/// Wetted extent in hull x (m): the x range of the mesh below the local waterline.
fn wetted_extent(ship: &Ship, z_wl: &dyn Fn(f64) -> f64) -> (f64, f64) {
    let mesh = &ship.hull.mesh;
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..mesh.triangles.len() {
        let c = mesh.corners(i);
        let h = [
            z_wl(c[0].x) - c[0].z,
            z_wl(c[1].x) - c[1].z,
            z_wl(c[2].x) - c[2].z,
        ];
        if h.iter().all(|v| *v <= 0.0) {
            continue;
        }
        crate::hull::clip::clip_triangle(&c, h, |t| {
            for p in t {
                x0 = x0.min(p.x);
                x1 = x1.max(p.x);
            }
        });
    }
    (x0, x1)
}

/// Lamb's longitudinal added-mass coefficient k₁ of a prolate spheroid of length `l` and
/// volume `v` (Lamb 1932, §373): e the eccentricity, α₀ = 2(1 − e²)/e³ (½ ln((1+e)/(1−e)) − e),
/// k₁ = α₀/(2 − α₀).
pub fn lamb_k1(l: f64, v: f64) -> f64 {
    let a = 0.5 * l;
    let b = (3.0 * v / (4.0 * std::f64::consts::PI * a)).sqrt();
    if b >= a {
        return 0.5; // sphere or oblate: the sphere's value
    }
    let e = (1.0 - (b / a).powi(2)).sqrt();
    let alpha0 = 2.0 * (1.0 - e * e) / e.powi(3) * (0.5 * ((1.0 + e) / (1.0 - e)).ln() - e);
    alpha0 / (2.0 - alpha0)
}

/// A monotonic clock where there is one.
struct Clock {
    #[cfg(not(target_arch = "wasm32"))]
    start: std::time::Instant,
}

impl Clock {
    fn start() -> Clock {
        Clock {
            #[cfg(not(target_arch = "wasm32"))]
            start: std::time::Instant::now(),
        }
    }
    fn nanos(&self) -> usize {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.start.elapsed().as_nanos() as usize
        }
        #[cfg(target_arch = "wasm32")]
        {
            0
        }
    }
}
