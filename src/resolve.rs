//! The one resolve step: a scenario (validated, defaults applied) turned into the plain core
//! [`Inputs`]: the hull loaded (a built-in name, a file the CLI reads, or file contents the
//! page passes), the loading completed from the hull file or assumed (said in the notes) and
//! checked against the hull, the `hydrodynamics` text parsed once, the roll damping, the
//! wave built once ([`regular_wave`]), the speed, the heeling moment (the weights it moves,
//! lifts or crowds checked against the displacement and the hull), the solver options.
//! What needs no hull (the `hydrodynamics` text, the sea state against breaking, the
//! officer's inputs) is checked before the hull is read and meshed; a ship too light for any
//! equilibrium is refused here, naming the field that set its displacement.
//! Every command resolves its scenario here and nowhere else. A hull file already loaded
//! (the page's registry) is lent to the resolves with [`with_loaded_hull`] instead of being
//! read and parsed again.
//!
//! The resolving methods of [`Scenario`] ([`Scenario::load_hull`], [`Scenario::ship`],
//! [`Scenario::damping_of`]) are written here too, so the schema module itself loads nothing.
//! Depends on: `scenario` (reads it), `inputs` (what it gives), `hull` (with
//! `hull::parametric` for a hull from dimensions), `heeling_causes` (a moment from its
//! cause), `criteria` (the officer's inputs), `ship`, `pressure` (displacement at a draft), `waves`, `hydro_source`, `hydrostatics`, `integrate`, `roll_damping` (the damping's sources, Ikeda's estimate), `error`.

use crate::heeling_causes::HeelingMoment;
use crate::hull::{builtin_hull, builtin_names, load_hull_with, Hull};
use crate::hydro_source::Hydrodynamics;
use crate::hydrostatics::LeverSpec;
use crate::inputs::{Inputs, Moment};
use crate::integrate::Options;
use crate::scenario::{CauseKind, HeelingCause, Scenario, Wave};
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::{Error, Result};
use std::cell::RefCell;
use std::sync::Arc;

/// Reads the bytes of a hull file named in a scenario (the CLI reads paths; the page passes
/// file contents in the scenario itself and gives no reader).
pub type HullReader<'a> = Option<&'a dyn Fn(&str) -> Result<Vec<u8>>>;

/// A hull file already read, parsed and checked, for the scenarios that name it: what the
/// page's registry of hull files (`registerHullFile` in the WebAssembly door) keeps, so a
/// 200 000-facet STL is parsed once, not on every change of the form.
#[derive(Clone, Debug)]
pub struct LoadedHull {
    /// The scenario `hull` it answers (the file name).
    pub name: String,
    /// What it was loaded with ([`Scenario::hull_load_key`]): a scenario asking for another
    /// panel density loads the file afresh.
    pub key: String,
    /// The hull.
    pub hull: Arc<Hull>,
}

thread_local! {
    /// The hull [`with_loaded_hull`] lends to the resolves it runs (one thread's: the page's
    /// workers each have their own module and registry).
    static LOADED: RefCell<Option<LoadedHull>> = const { RefCell::new(None) };
}

/// Run `f` with `loaded` lent to every resolve inside it: a scenario whose `hull` and load
/// key match takes a copy of that hull instead of reading and parsing the file (the door
/// that keeps loaded hulls calls the commands inside this; the commands' signatures stay).
pub fn with_loaded_hull<T>(loaded: LoadedHull, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<LoadedHull>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let previous = self.0.take();
            LOADED.with(|l| *l.borrow_mut() = previous);
        }
    }
    let _restore = Restore(LOADED.with(|l| l.borrow_mut().replace(loaded)));
    f()
}

/// The lent hull for this scenario, if [`with_loaded_hull`] lent one that matches.
fn lent_hull(scenario: &Scenario) -> Option<Arc<Hull>> {
    LOADED.with(|l| {
        l.borrow()
            .as_ref()
            .filter(|h| h.name == scenario.hull && h.key == scenario.hull_load_key())
            .map(|h| Arc::clone(&h.hull))
    })
}

/// Resolve a scenario into the core inputs: validate it, load its hull, complete and check
/// the loading, and translate every other field into SI core types.
pub fn resolve(scenario: &Scenario, read: HullReader) -> Result<Inputs> {
    scenario.validate()?;
    // What needs no hull is checked before the hull is read and meshed: a sea past breaking
    // or a bad `hydrodynamics` is refused at once, whatever the mesh costs.
    let hydrodynamics = Hydrodynamics::parse(&scenario.hydrodynamics)?;
    let sea = scenario
        .sea_state
        .as_ref()
        .map(|s| s.resolve(scenario.water.gravity_m_s2))
        .transpose()?;
    let officer = officer_inputs(scenario)?;
    let hull = scenario.load_hull(read)?;
    let (ship, mut notes) = scenario.ship(hull)?;
    check_weights(scenario, &ship)?;
    if let Some(sea) = &scenario.sea_state {
        let unused = sea.unused_fields();
        if !unused.is_empty() {
            notes.push(format!(
                "{} not used: explicit sea_state.components give the sea by themselves",
                unused.join(", ")
            ));
        }
    }
    let g = ship.g;
    let h = &scenario.heeling;
    let cause = match &h.cause {
        Some(c) => Some(heeling_cause(scenario, c, &ship)?),
        None => None,
    };
    let lever = match (h.lever_m, h.target_dynamic_angle_deg) {
        (Some(l), _) => Some(LeverSpec::Lever(l)),
        (None, Some(a)) => Some(LeverSpec::TargetDynamicAngle(a.to_radians())),
        (None, None) => None,
    };
    Ok(Inputs {
        hydrodynamics,
        radiation: scenario.radiation,
        roll_damping: scenario.damping_of(&ship.hull),
        wave: scenario.wave.as_ref().map(|w| regular_wave(w, g)),
        sea,
        speed: scenario.speed_m_s,
        moment: Moment {
            lever,
            shape: h.shape,
            pulse_roll_periods: h.pulse_roll_periods,
            crest_position: h.crest_position,
            phase_at_g: h.phase_at_g_deg.map(f64::to_radians),
            cause,
        },
        officer,
        free_surface_rise_m: scenario.loading.free_surface_moment_t_m * 1000.0 / ship.mass,
        duration: scenario.duration_s,
        initial_heel: scenario.initial_heel_deg.to_radians(),
        solver: Options {
            rtol: scenario.solver.rtol,
            atol: scenario.solver.atol,
            ..Options::default()
        },
        ship,
        notes,
    })
}

/// The officer's inputs of a scenario, the bilge-keel area from `bilge_keels` when they are
/// given (2 × length × breadth; `criteria.bilge_keel_area_m2` alone still works, and both
/// must then agree).
fn officer_inputs(scenario: &Scenario) -> Result<crate::criteria::OfficerInputs> {
    let mut officer = scenario
        .criteria
        .officer_inputs(scenario.loading.free_surface_moment_t_m);
    if let Some(k) = &scenario.bilge_keels {
        let area = k.to_core().total_area_m2();
        let given = scenario.criteria.bilge_keel_area_m2;
        if given > 0.0 && (given - area).abs() > 1e-6 * area.max(1.0) {
            return Err(Error::field(
                "criteria.bilge_keel_area_m2",
                given,
                format!(
                    "contradicts bilge_keels ({area:.2} m² = 2 × {} m × {} m): give the keels once, in bilge_keels",
                    k.length_m, k.breadth_m
                ),
            ));
        }
        officer.bilge_keel_area_m2 = area;
    }
    Ok(officer)
}

/// The heeling moment of a scenario's `heeling.cause` on `ship` (as loaded, its
/// displacement and KG; the wind's underwater lateral centre at half the mean draught unless
/// `criteria.underwater_lateral_centre_depth_m` gives it). Its time shape is a step at 0;
/// the scenario's `heeling.shape` applies in the time domain.
pub fn heeling_cause(
    scenario: &Scenario,
    cause: &HeelingCause,
    ship: &Ship,
) -> Result<HeelingMoment> {
    let delta_t = ship.mass / 1000.0;
    let need = |v: Option<f64>, name: &str| {
        v.ok_or_else(|| Error::field(&format!("heeling.cause.{name}"), "null", "must be given"))
    };
    let c = &scenario.criteria;
    let mut m = match cause.kind {
        CauseKind::Moment => HeelingMoment::constant_moment(
            need(cause.moment_kn_m, "moment_kn_m")?,
            delta_t,
            ship.g,
        )?,
        CauseKind::Wind => {
            let area = c.windage_area_m2.ok_or_else(|| {
                Error::field(
                    "criteria.windage_area_m2",
                    "null",
                    "the wind cause needs it",
                )
            })?;
            let height = c.windage_height_m.ok_or_else(|| {
                Error::field(
                    "criteria.windage_height_m",
                    "null",
                    "the wind cause needs it",
                )
            })?;
            let depth = match c.underwater_lateral_centre_depth_m {
                Some(d) => d,
                None => {
                    let (_, t) = crate::hydrostatics::hydrostatics(ship)?;
                    0.25 * (t.draft_aft_m + t.draft_fwd_m)
                }
            };
            HeelingMoment::weather_wind(area, height, depth, ship.weight(), 0.0)?
        }
        CauseKind::WeightShift => HeelingMoment::weight_shift(
            need(cause.weight_t, "weight_t")?,
            need(cause.transverse_m, "transverse_m")?,
            delta_t,
        )?,
        CauseKind::CraneLift => HeelingMoment::crane_lift(
            need(cause.weight_t, "weight_t")?,
            need(cause.load_kg_m, "load_kg_m")?,
            need(cause.load_y_m, "load_y_m")?,
            need(cause.boom_head_height_m, "boom_head_height_m")?,
            need(cause.outreach_m, "outreach_m")?,
            delta_t,
        )?,
        CauseKind::Crowding => {
            let crowd = c.crowding().ok_or_else(|| {
                Error::field(
                    "criteria.crowding_persons",
                    "null",
                    "the crowding cause needs criteria.crowding_persons and criteria.crowding_shift_m",
                )
            })?;
            HeelingMoment::passenger_crowding(
                crowd.persons,
                crowd.mass_per_person_kg,
                crowd.transverse_shift_m,
                delta_t,
            )?
        }
    };
    if ship.kg + m.kg_rise_m >= ship.hull.height_m() {
        return Err(Error::field(
            "heeling.cause.boom_head_height_m",
            cause
                .boom_head_height_m
                .map_or("null".to_string(), crate::error::shown_number),
            format!(
                "the lift raises G by {:.3} m to {:.3} m, above the deck",
                m.kg_rise_m,
                ship.kg + m.kg_rise_m
            ),
        ));
    }
    m.shape = crate::heeling_causes::TimeShape::Step { onset_s: 0.0 };
    Ok(m)
}

/// The weights a scenario moves, lifts or crowds against the ship they are aboard: none may
/// outweigh the displacement (it is part of it), a weight moved across moves within the
/// hull's breadth, a lifted load sits aboard (above the keel, within the breadth) and the
/// boom head above the keel. Messages name the user's field, in tonnes and metres.
fn check_weights(scenario: &Scenario, ship: &Ship) -> Result<()> {
    use crate::error::shown_number as n;
    let delta_t = ship.mass / 1000.0;
    let (lo, hi) = ship.hull.mesh.bounds();
    let breadth = hi.y - lo.y;
    let heavier = |field: &str, value: f64, what: String| -> Result<()> {
        Err(Error::field(
            field,
            n(value),
            format!(
                "{what} is not less than the displacement of {} t it is part of",
                n(delta_t)
            ),
        ))
    };
    let crowd = &scenario.criteria;
    let crowding_used = scenario.criteria.passenger_ship
        || scenario.heeling.cause.as_ref().map(|c| c.kind) == Some(CauseKind::Crowding);
    if let (true, Some(c)) = (crowding_used, crowd.crowding()) {
        let t = c.persons * c.mass_per_person_kg / 1000.0;
        if t.is_finite() && t >= delta_t {
            heavier(
                "criteria.crowding_persons",
                c.persons,
                format!(
                    "{} persons of {} kg ({} t)",
                    n(c.persons),
                    n(c.mass_per_person_kg),
                    n(t)
                ),
            )?;
        }
        if c.transverse_shift_m.abs() > breadth {
            return Err(Error::field(
                "criteria.crowding_shift_m",
                n(c.transverse_shift_m),
                format!(
                    "moves the passengers farther than the hull's breadth of {} m",
                    n(breadth)
                ),
            ));
        }
    }
    let Some(cause) = &scenario.heeling.cause else {
        return Ok(());
    };
    let field = |name: &str| format!("heeling.cause.{name}");
    match cause.kind {
        CauseKind::WeightShift | CauseKind::CraneLift => {
            if let Some(w) = cause.weight_t.filter(|w| w.is_finite() && *w >= delta_t) {
                heavier(&field("weight_t"), w, format!("a weight of {} t", n(w)))?;
            }
        }
        _ => return Ok(()),
    }
    if cause.kind == CauseKind::WeightShift {
        if let Some(d) = cause.transverse_m.filter(|d| d.abs() > breadth) {
            return Err(Error::field(
                &field("transverse_m"),
                n(d),
                format!(
                    "moves the weight farther than the hull's breadth of {} m",
                    n(breadth)
                ),
            ));
        }
        return Ok(());
    }
    for (name, v, what) in [
        (
            "boom_head_height_m",
            cause.boom_head_height_m,
            "the boom head",
        ),
        ("load_kg_m", cause.load_kg_m, "the load's centre"),
    ] {
        if let Some(z) = v.filter(|z| *z < lo.z) {
            return Err(Error::field(
                &field(name),
                n(z),
                format!(
                    "puts {what} {} m below the keel (heights are above the baseline, the keel at {} m)",
                    n(lo.z - z),
                    n(lo.z)
                ),
            ));
        }
    }
    if let Some(y) = cause.load_y_m.filter(|y| *y < lo.y || *y > hi.y) {
        return Err(Error::field(
            &field("load_y_m"),
            n(y),
            format!(
                "puts the load outside the hull (its breadth spans y = {} to {} m): the load is lifted from aboard",
                n(lo.y),
                n(hi.y)
            ),
        ));
    }
    Ok(())
}

/// The regular wave of a scenario's `wave` under gravity `g` (m/s²): its height (given, or
/// steepness × λ), frequency and heading (deg → rad); no ramp.
pub fn regular_wave(w: &Wave, g: f64) -> RegularWave {
    RegularWave::new(w.height(g), w.omega_rad_s, w.heading_deg.to_radians(), g)
}

impl Scenario {
    /// Load the scenario's hull: a built-in name, or (when `read` is given, the CLI) a path
    /// whose bytes `read` returns, or otherwise the hull file contents themselves (the page).
    /// A mesh's perpendiculars (`hull_lpp_m`, `hull_ap_x_m`) are applied here; they are
    /// refused for a hull that has its own (a sections file, a built-in, `dimensions`).
    pub fn load_hull(&self, read: HullReader) -> Result<Hull> {
        let mut hull = self.load_hull_as_given(read)?;
        let given = [
            ("hull_lpp_m", self.hull_lpp_m),
            ("hull_ap_x_m", self.hull_ap_x_m),
        ];
        if !hull.from_mesh {
            if let Some((field, Some(v))) = given.iter().find(|(_, v)| v.is_some()) {
                return Err(Error::field(
                    field,
                    v,
                    format!(
                        "applies to STL and GDF meshes only: {} has its own perpendiculars",
                        hull.name
                    ),
                ));
            }
            return Ok(hull);
        }
        let (lo, hi) = hull.mesh.bounds();
        if let Some(ap) = self.hull_ap_x_m {
            if ap < lo.x || ap > hi.x {
                return Err(Error::field(
                    "hull_ap_x_m",
                    ap,
                    format!(
                        "must lie along the mesh, between x = {:.3} and {:.3} m",
                        lo.x, hi.x
                    ),
                ));
            }
        }
        if let Some(l) = self.hull_lpp_m {
            let ap = self.hull_ap_x_m.unwrap_or(hull.ap_x_m);
            if ap + l > hi.x + 0.01 * (hi.x - lo.x) {
                return Err(Error::field(
                    "hull_lpp_m",
                    l,
                    format!(
                        "puts the forward perpendicular at x = {:.3} m, beyond the bow of the mesh (x = {:.3} m)",
                        ap + l,
                        hi.x
                    ),
                ));
            }
        }
        hull.set_perpendiculars(self.hull_lpp_m, self.hull_ap_x_m);
        Ok(hull)
    }

    /// The hull named by `hull`, perpendiculars as its file gives or guesses them.
    fn load_hull_as_given(&self, read: HullReader) -> Result<Hull> {
        if self.hull == crate::scenario::HULL_FROM_DIMENSIONS {
            let spec = self.hull_spec.as_ref().ok_or_else(|| {
                Error::field(
                    "hull_spec",
                    "null",
                    "must be given with hull \"dimensions\"",
                )
            })?;
            return Ok(crate::hull::parametric::build(spec, self.mesh)?.hull);
        }
        if builtin_names().contains(&self.hull.as_str()) {
            return builtin_hull(&self.hull, self.mesh);
        }
        if let Some(hull) = lent_hull(self) {
            // A copy of the parsed, checked mesh: a memory copy, against the parse and the
            // checks (self-intersection included) of the whole file.
            return Ok(Hull::clone(&hull));
        }
        if self.hull.trim().is_empty() {
            return Err(Error::field(
                "hull",
                "\"\"",
                format!(
                    "give a built-in hull ({}) or a hull file",
                    builtin_names().join(", ")
                ),
            ));
        }
        match read {
            Some(read) => {
                let looks_like_a_name = !self.hull.contains(['/', '\\', '.']);
                let bytes = match read(&self.hull) {
                    Err(Error::Io(_)) if looks_like_a_name => {
                        return Err(Error::UnknownHull(
                            crate::error::user_text(&self.hull),
                            builtin_names().join(", "),
                        ))
                    }
                    other => other?,
                };
                load_hull_with(&self.hull, &bytes, self.mesh, self.mesh_stations)
            }
            None => load_hull_with(
                "hull file",
                self.hull.as_bytes(),
                self.mesh,
                self.mesh_stations,
            ),
        }
    }

    /// What the hull loaded from a file depends on besides the file itself: the panel
    /// density and the stations an imported mesh is cut into. Two scenarios with the same `hull` and key load the same
    /// hull.
    pub fn hull_load_key(&self) -> String {
        format!(
            "{} {:?}",
            serde_json::to_string(&self.mesh).unwrap_or_default(),
            self.mesh_stations
        )
    }

    /// Resolve the scenario into a ship in water: the hull with its loading, every absent
    /// field taken from the hull file, or assumed (and said in the returned notes) for a bare
    /// mesh. Checks the loading against the hull: KG below the deck, displacement within
    /// what the hull can float.
    pub fn ship(&self, hull: Hull) -> Result<(Ship, Vec<String>)> {
        self.validate()?;
        let mut notes = hull.notes.clone();
        let kg = self.kg_of(&hull, &mut notes)?;
        let lcg = self.lcg_of(&hull, &mut notes)?;
        let mass = self.mass_of(&hull, &mut notes)?;
        let (lo, hi) = hull.mesh.bounds();
        let p = &hull.particulars;
        let kxx = self.loading.kxx_m.or(p.kxx_m).unwrap_or_else(|| {
            let v = 0.4 * (hi.y - lo.y);
            notes.push(format!(
                "assumed kxx = {v:.3} m (0.4 B): give loading.kxx_m"
            ));
            v
        });
        let kyy = self.loading.kyy_m.or(p.kyy_m).unwrap_or_else(|| {
            let v = 0.25 * hull.lpp_m;
            notes.push(format!(
                "assumed kyy = {v:.3} m (0.25 Lpp): give loading.kyy_m"
            ));
            v
        });
        let (rho, g) = (self.water.density_kg_m3, self.water.gravity_m_s2);
        let kg = self.kg_with_free_surface(&hull, kg, mass, &mut notes)?;
        let ship = Ship::new(hull, mass, kg, lcg, kxx, kyy, rho, g);
        self.floats_at_all(&ship)?;
        Ok((ship, notes))
    }

    /// A ship so light that it floats on a film of water (under a hundredth of its hull's
    /// volume) may have no equilibrium the mesh resolves: found here, at once (a few
    /// milliseconds, only for such a ship), and said of the field the user gave (a draught
    /// is named as the draught, not as the displacement derived from it), before any
    /// command's work.
    fn floats_at_all(&self, ship: &Ship) -> Result<()> {
        let fraction = ship.volume_needed() / ship.hull.mesh.volume_and_centroid().0;
        if fraction >= 10.0 * crate::hydrostatics::LIGHTEST_FRACTION {
            return Ok(());
        }
        match crate::hydrostatics::equilibrium(ship, 0.0) {
            Err(Error::NoConvergence(_)) => {
                let (field, given) = self.mass_field(&ship.hull);
                let derived = if field == "loading.displacement_t" {
                    String::new()
                } else {
                    format!(
                        "gives a displacement of {} t, which ",
                        crate::error::shown_number(ship.mass / 1000.0)
                    )
                };
                Err(Error::field(
                    field,
                    given,
                    format!(
                        "{derived}is too light for {} to float on its mesh: {} % of its volume, a film of water in which no equilibrium is found; give a larger displacement (t) or draught (m)",
                        crate::error::user_text(&ship.hull.name),
                        crate::error::shown_number(100.0 * fraction)
                    ),
                ))
            }
            _ => Ok(()),
        }
    }

    /// The field that set the displacement, as the user gave it (or the hull file's, or the
    /// assumed draught), with its value in its own units, for the messages.
    fn mass_field(&self, hull: &Hull) -> (&'static str, String) {
        match (self.loading.displacement_t, self.loading.draft_m) {
            (Some(d), _) => ("loading.displacement_t", format!("{d}")),
            (None, Some(t)) => ("loading.draft_m", format!("{t}")),
            (None, None) => match hull.particulars.displacement_t {
                Some(d) => ("the hull file's particulars.displacement_t", format!("{d}")),
                None => (
                    "the assumed draught (40 % of the hull's height)",
                    format!("{:.3}", 0.4 * hull.height_m()),
                ),
            },
        }
    }

    /// KG (m) raised by the free-surface moment FSM/Δ (`loading.free_surface_moment_t_m`),
    /// with a note when it moves; still below the deck.
    fn kg_with_free_surface(
        &self,
        hull: &Hull,
        kg: f64,
        mass: f64,
        notes: &mut Vec<String>,
    ) -> Result<f64> {
        let fsm = self.loading.free_surface_moment_t_m;
        if fsm == 0.0 {
            return Ok(kg);
        }
        let rise = fsm * 1000.0 / mass;
        let fluid = kg + rise;
        let top = hull.height_m();
        if fluid >= top {
            return Err(Error::field(
                "loading.free_surface_moment_t_m",
                fsm,
                format!(
                    "raises KG by {rise:.3} m to {fluid:.3} m, above the deck of {} ({top:.3} m)",
                    hull.name
                ),
            ));
        }
        notes.push(format!(
            "free-surface moment {fsm} t·m: KG {kg:.3} m raised by FSM/Δ = {rise:.3} m to {fluid:.3} m (the fluid KG every result uses)"
        ));
        Ok(fluid)
    }

    /// KG (m above the baseline): the scenario's, the hull file's, or half the hull's height;
    /// below the deck and above the keel.
    fn kg_of(&self, hull: &Hull, notes: &mut Vec<String>) -> Result<f64> {
        let height = hull.height_m();
        let kg = match self.loading.kg_m.or(hull.particulars.kg_m) {
            Some(v) => v,
            None => {
                let v = 0.5 * height;
                notes.push(format!(
                    "assumed KG = {v:.3} m (half the hull's height): give loading.kg_m"
                ));
                v
            }
        };
        if kg >= height {
            return Err(Error::field(
                "loading.kg_m",
                kg,
                format!(
                    "is above the deck of {} (highest point {height:.3} m above the baseline)",
                    hull.name
                ),
            ));
        }
        if kg <= 0.0 {
            return Err(Error::field(
                "loading.kg_m",
                kg,
                "must be above the keel (positive)",
            ));
        }
        Ok(kg)
    }

    /// LCG in the hull frame (m): `loading.lcg_m` (from the AP) or the hull file's, put at
    /// the AP + LCG; or the hull's volume centroid; along the hull. For a bare mesh whose AP
    /// the scenario does not give (`hull_ap_x_m`), `loading.lcg_m` is still read as the
    /// mesh's own x, as before, with a deprecation note: results of such scenarios are
    /// unchanged.
    fn lcg_of(&self, hull: &Hull, notes: &mut Vec<String>) -> Result<f64> {
        let from_ap = self.loading.lcg_m.or(hull.particulars.lcg_m);
        let legacy = hull.from_mesh && self.hull_ap_x_m.is_none();
        let lcg = match from_ap {
            Some(v) if legacy => {
                notes.push(format!(
                    "deprecated: loading.lcg_m = {v} read as the mesh's own x, as before, because the scenario does not give hull_ap_x_m; give hull_ap_x_m and loading.lcg_m is measured from the aft perpendicular, as for every other hull (from the AP guessed here, x = {:.3} m, this LCG would be {:.3} m)",
                    hull.ap_x_m,
                    v - hull.ap_x_m
                ));
                v
            }
            Some(v) => hull.ap_x_m + v,
            None => {
                let (_, c) = hull.mesh.volume_and_centroid();
                notes.push(format!(
                    "assumed LCG = {:.3} m (the hull's volume centroid): give loading.lcg_m",
                    c.x
                ));
                c.x
            }
        };
        let (lo, hi) = hull.mesh.bounds();
        if lcg < lo.x || lcg > hi.x {
            let datum = if legacy { 0.0 } else { hull.ap_x_m };
            let datum_text = if datum == 0.0 {
                String::new()
            } else {
                " from the aft perpendicular".to_string()
            };
            return Err(Error::field(
                "loading.lcg_m",
                lcg - datum,
                format!(
                    "must lie along the hull, between {:.3} and {:.3} m{datum_text}",
                    lo.x - datum,
                    hi.x - datum
                ),
            ));
        }
        Ok(lcg)
    }

    /// Mass (kg): the scenario's displacement, or the displacement at its draft, or the hull
    /// file's, or the displacement at 40 % of the hull's height; less than the hull can float.
    fn mass_of(&self, hull: &Hull, notes: &mut Vec<String>) -> Result<f64> {
        let rho = self.water.density_kg_m3;
        // The field the user gave (or the hull file's) and its value in its own units, for
        // the messages: a displacement derived from a draught is said of the draught.
        let (mass, field, given) = match (self.loading.displacement_t, self.loading.draft_m) {
            (Some(d), _) => (d * 1000.0, "loading.displacement_t", format!("{d}")),
            (None, Some(t)) => (
                displacement_at_draft(hull, t, rho)?,
                "loading.draft_m",
                format!("{t}"),
            ),
            (None, None) => match hull.particulars.displacement_t {
                Some(d) => (
                    d * 1000.0,
                    "the hull file's particulars.displacement_t",
                    format!("{d}"),
                ),
                None => {
                    let t = 0.4 * hull.height_m();
                    notes.push(format!(
                        "assumed an even-keel draft of {t:.3} m (40 % of the hull's height): give loading.displacement_t or loading.draft_m"
                    ));
                    (
                        displacement_at_draft(hull, t, rho)?,
                        "the assumed draught (40 % of the hull's height)",
                        format!("{t:.3}"),
                    )
                }
            },
        };
        let derived = if field == "loading.displacement_t" {
            String::new()
        } else {
            format!(
                "gives a displacement of {} t, which ",
                crate::error::shown_number(mass / 1000.0)
            )
        };
        let (vol_total, _) = hull.mesh.volume_and_centroid();
        let lightest = crate::hydrostatics::LIGHTEST_FRACTION * vol_total * rho;
        if mass < lightest {
            return Err(Error::field(
                field,
                given,
                format!(
                    "{derived}is too light for {} to float on its mesh: at least {} t (a thousandth of what it displaces immersed to the deck); the displacement is in tonnes",
                    crate::error::user_text(&hull.name),
                    crate::error::shown_number(lightest / 1000.0)
                ),
            ));
        }
        if mass / rho >= vol_total {
            return Err(Error::field(
                field,
                given,
                format!(
                    "{derived}is more than {} can float: {:.1} t with the whole hull immersed in water of {rho} kg/m³",
                    crate::error::user_text(&hull.name),
                    vol_total * rho / 1000.0
                ),
            ));
        }
        Ok(mass)
    }

    /// Roll damping (α 1/s, β 1/rad), each the scenario's, else the hull file's, else
    /// Ikeda's estimate from the hull form with the scenario's bilge keels (computed when a
    /// command first needs it: [`Inputs::damping`]).
    pub fn damping_of(&self, hull: &Hull) -> crate::roll_damping::RollDamping {
        use crate::roll_damping::Source;
        let pick = |given: Option<f64>, file: Option<f64>| match (given, file) {
            (Some(v), _) => Some((v, Source::Given)),
            (None, Some(v)) => Some((v, Source::HullFile)),
            (None, None) => None,
        };
        crate::roll_damping::RollDamping::new(
            pick(self.damping.alpha_per_s, hull.particulars.alpha_per_s),
            pick(self.damping.beta_per_rad, hull.particulars.beta_per_rad),
            self.bilge_keels.as_ref().map(|k| k.to_core()),
        )
    }
}

/// Mass (kg) of the water displaced at an even-keel draft `t` (m) above the baseline.
fn displacement_at_draft(hull: &Hull, t: f64, rho: f64) -> Result<f64> {
    use crate::pressure::{immersed, BodyMesh, Pose, Workspace};
    let height = hull.height_m();
    if t >= height {
        return Err(Error::field(
            "loading.draft_m",
            t,
            format!("is above the deck ({height:.3} m)"),
        ));
    }
    let body = BodyMesh::new(&hull.mesh, 0.0, 0.0);
    // Body z = −hull z (G at the origin of the hull frame); depth of G below water = t.
    let im = immersed(
        &body,
        &Pose {
            x_g: 0.0,
            z_g: t,
            heel: 0.0,
            trim: 0.0,
        },
        &mut Workspace::default(),
    );
    Ok(im.volume * rho)
}
