//! `heelwave reproduce`: every figure of the paper (Acanfora & Cirillo 2017) the tool can
//! make, as SVG files, and `VALIDATION.md`, the paper's stated numbers beside heelwave's.
//! The time-domain runs use the scenario default `"hydrodynamics": "strip"`, the panel-code
//! section the Capytaine files, and the section on the statements of Figs. 13–16 repeats
//! their sweeps with `"none"`.
//! [`validation_markdown`] computes the table alone (no figures); [`reproduce`] writes both;
//! [`check`] recomputes the table and compares it with the committed one.
//! Depends on: `api`, `scenario`, `analysis`, `plot`, `waves` (λ = Lpp), plotters, std::fs.

// The frequencies are the paper's Table 2 values as printed (0.7854 is not π/4 by intent).
#![allow(clippy::approx_constant)]

use crate::analysis::roll_decay::DecayFit;
use crate::api::{self, GzRequest, HeelingOut, HydrostaticsOut, SimulationOut, SweepOut};
use crate::plot::analysis_charts::{draw_ince_strutt, ChartPoint, DecayFitView};
use crate::plot::figures::{self, colour, Curve, CurveChart, LegendAt, LineKind};
use crate::plot::{self, Style, SweepRun};
use crate::scenario::Scenario;
use crate::{Error, Result};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

/// Progress messages (one line each).
pub type Progress<'a> = &'a mut dyn FnMut(&str);

/// The paper's Table 2 wave frequencies (rad/s).
pub const TABLE2_OMEGAS: [f64; 8] = [
    0.8976, 0.7854, 0.6981, 0.6283, 0.5712, 0.5236, 0.4833, 0.4488,
];

/// The wave frequency of Figs. 12–17 (rad/s).
pub const OMEGA: f64 = 0.6283;

const SIZE: (u32, u32) = (960, 560);

fn scenario(json: &str) -> Result<Scenario> {
    Scenario::from_json(json)
}

/// One dynamic-angle sweep of Figs. 12–16.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepCase {
    /// Heading (deg): 180 head, 0 following.
    pub heading_deg: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// H/λ.
    pub steepness: f64,
}

impl SweepCase {
    fn name(&self) -> String {
        format!(
            "{} sea, {:.1} m/s, H = λ/{:.0}",
            if self.heading_deg > 90.0 {
                "head"
            } else {
                "following"
            },
            self.speed_m_s,
            1.0 / self.steepness
        )
    }
}

/// The eight sweeps: head/following × 0/7.8 m/s × H = λ/50, λ/40.
pub fn sweep_cases() -> Vec<SweepCase> {
    let mut v = Vec::new();
    for steepness in [0.02, 0.025] {
        for heading_deg in [180.0, 0.0] {
            for speed_m_s in [0.0, 7.8] {
                v.push(SweepCase {
                    heading_deg,
                    speed_m_s,
                    steepness,
                });
            }
        }
    }
    v
}

/// Fig. 14's (head sea) and Fig. 15's (following sea) wave frequencies at 7.8 m/s (rad/s):
/// the paper's Table 2 values with the shortest waves.
pub const LOW_TE_OMEGAS: [f64; 3] = [0.6981, 0.7854, 0.8976];

/// A dynamic-angle sweep behind one of the paper's statements about Figs. 13–16 (the
/// ω = 0.6283 rad/s strip-theory ones are the [`SweepCase`]s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FigureCase {
    /// Heading (deg): 180 head, 0 following.
    pub heading_deg: f64,
    /// Speed (m/s).
    pub speed_m_s: f64,
    /// Wave frequency (rad/s).
    pub omega_rad_s: f64,
    /// H/λ.
    pub steepness: f64,
    /// `"hydrodynamics": "none"` instead of strip theory.
    pub none: bool,
}

impl FigureCase {
    const fn new(heading_deg: f64, speed_m_s: f64, omega_rad_s: f64, steepness: f64) -> Self {
        FigureCase {
            heading_deg,
            speed_m_s,
            omega_rad_s,
            steepness,
            none: false,
        }
    }

    fn without_radiation(self) -> Self {
        FigureCase { none: true, ..self }
    }

    fn name(&self) -> String {
        format!(
            "{} sea, {:.1} m/s, ω = {} rad/s, H = λ/{:.0}{}",
            if self.heading_deg > 90.0 {
                "head"
            } else {
                "following"
            },
            self.speed_m_s,
            self.omega_rad_s,
            1.0 / self.steepness,
            if self.none {
                ", hydrodynamics none"
            } else {
                ""
            }
        )
    }

    fn scenario(&self) -> Result<Scenario> {
        scenario(&format!(
            r#"{{"hydrodynamics":"{}","speed_m_s":{},"wave":{{"omega_rad_s":{},"steepness":{},"heading_deg":{}}}}}"#,
            if self.none { "none" } else { "strip" },
            self.speed_m_s,
            self.omega_rad_s,
            self.steepness,
            self.heading_deg
        ))
    }
}

/// How the paper states a value: about, above or below it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Claim {
    About,
    Above,
    Below,
}

/// One statement of the paper's text about Figs. 13–16, in heelwave's words: the figure, the
/// case (strip theory; [`statements_section`] adds `none`), the claim and its value (°).
struct Statement {
    figure: &'static str,
    says: &'static str,
    case: FigureCase,
    claim: Claim,
    value: f64,
}

/// The statements, in the order of the table. The ω = 0.6283 rad/s ones use the sweeps of
/// [`sweep_cases`].
fn statements() -> Vec<Statement> {
    let mut v = vec![
        Statement {
            figure: "Fig. 13",
            says: "following seas peak above the still-water 30°",
            case: FigureCase::new(0.0, 0.0, OMEGA, 0.02),
            claim: Claim::Above,
            value: 30.0,
        },
        Statement {
            figure: "Fig. 13",
            says: "following seas peak above the still-water 30°",
            case: FigureCase::new(0.0, 7.8, OMEGA, 0.02),
            claim: Claim::Above,
            value: 30.0,
        },
        Statement {
            figure: "Fig. 13",
            says: "head seas peak lower, under 30° at speed",
            case: FigureCase::new(180.0, 7.8, OMEGA, 0.02),
            claim: Claim::Below,
            value: 30.0,
        },
    ];
    for w in LOW_TE_OMEGAS {
        v.push(Statement {
            figure: "Fig. 14",
            says: "head sea at 7.8 m/s stays at or under 30°",
            case: FigureCase::new(180.0, 7.8, w, 0.02),
            claim: Claim::Below,
            value: 30.0,
        });
    }
    for w in LOW_TE_OMEGAS {
        let highest = w == LOW_TE_OMEGAS[0];
        v.push(Statement {
            figure: "Fig. 15",
            says: if highest {
                "peaks near 34°, the largest at the highest wave"
            } else {
                "well above 30°"
            },
            case: FigureCase::new(0.0, 7.8, w, 0.02),
            claim: if highest { Claim::About } else { Claim::Above },
            value: if highest { 34.0 } else { 30.0 },
        });
    }
    v.push(Statement {
        figure: "Fig. 16",
        says: "peaks rise to about 40° at the longest encounter period",
        case: FigureCase::new(0.0, 7.8, OMEGA, 0.025),
        claim: Claim::About,
        value: 40.0,
    });
    v
}

/// The sweeps [`statements`] need beyond [`sweep_cases`]: strip theory at Fig. 14's and
/// Fig. 15's frequencies, and every statement's case again with `"hydrodynamics": "none"`.
fn figure_cases() -> Vec<FigureCase> {
    let all = statements();
    let strip = all
        .iter()
        .map(|s| s.case)
        .filter(|c| c.omega_rad_s != OMEGA);
    let none = all.iter().map(|s| s.case.without_radiation());
    strip.chain(none).collect()
}

/// The runs behind the validation table.
pub struct Core {
    /// Hydrostatics at the paper's loading.
    pub hydrostatics: HydrostaticsOut,
    /// Heeling lever for the 30° dynamic angle.
    pub heeling: HeelingOut,
    /// Roll decay from 10° (paper α, β).
    pub decay: SimulationOut,
    /// Its fit.
    pub fit: DecayFit,
    /// Still-water step response, actual damping.
    pub still: SimulationOut,
    /// Still-water step response, zero roll damping.
    pub still_undamped: SimulationOut,
    /// Quasi-static GM in the λ = Lpp, H = λ/50 wave.
    pub gm: crate::analysis::gm_wave::GmInWave,
    /// The sweeps of [`sweep_cases`].
    pub sweeps: Vec<(SweepCase, SweepOut)>,
    /// The sweeps of [`figure_cases`]: the paper's statements about Figs. 13–16 beyond
    /// [`sweep_cases`], and all of them with `"hydrodynamics": "none"`.
    pub figure_runs: Vec<(FigureCase, SweepOut)>,
    /// The sweeps again with the Capytaine coefficients of [`PANEL_CODE`] instead of strip
    /// theory (an error message where the files cannot be read).
    pub panel_code: Vec<(SweepCase, std::result::Result<SweepOut, String>)>,
    /// The rules' verdicts at the paper's loading (`heelwave criteria` on `{}`), for the
    /// Level 1 checks of the second generation criteria.
    pub criteria: crate::outputs::CriteriaOut,
    /// Ikeda's roll damping from the hull form at the paper's loading, at rest and without
    /// bilge keels (`roll_damping::estimate`), beside the paper's decay-test α and β.
    pub ikeda: crate::roll_damping::Estimate,
}

/// The Capytaine 3.0 results for DTMB 5415 in WAMIT format (zero speed, head and following seas;
/// `tests/data/capytaine/README.md`), by the checkout's path so that `reproduce` finds them
/// from any directory.
pub const PANEL_CODE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/capytaine/dtmb5415");

/// The smallest and largest dynamic angle (deg) of a sweep, over the positions that have one.
fn angle_range(o: &SweepOut) -> (f64, f64) {
    o.dynamic_angle_deg
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &d| {
            (lo.min(d), hi.max(d))
        })
}

/// The crest position (x/Lpp) of the largest dynamic angle of a sweep (NaN when none).
fn sweep_argmax(s: &SweepOut) -> f64 {
    s.crest_position
        .iter()
        .zip(&s.dynamic_angle_deg)
        .filter_map(|(c, d)| d.map(|d| (*c, d)))
        .fold(None, |best: Option<(f64, f64)>, (c, d)| match best {
            Some((_, bd)) if bd >= d => best,
            _ => Some((c, d)),
        })
        .map_or(f64::NAN, |(c, _)| c)
}

/// The crest sweep of the validation runs: x/Lpp 0 … 1 by 0.05, first swing only.
fn first_swing_sweep(s: &Scenario) -> Result<SweepOut> {
    api::sweep(
        s,
        &api::SweepRequest {
            from: 0.0,
            to: 1.0,
            step: 0.05,
            full: false,
        },
        None,
        &mut |_, _| {},
    )
}

/// Run what the validation table needs.
pub fn core(progress: Progress) -> Result<Core> {
    progress("hydrostatics, heeling lever");
    let base = Scenario::default();
    let hydrostatics = api::hydrostatics(&base, None)?;
    let heeling = api::heeling(&base, None)?;
    progress("roll decay from 10° and its fit");
    let decay = api::simulate(
        &scenario(r#"{"initial_heel_deg":10,"heeling":{"lever_m":0},"duration_s":80}"#)?,
        None,
    )?;
    // Released from 10° at t = 0 (no moment): the whole record is the decay.
    let t = decay.series.t_s.clone();
    let roll: Vec<f64> = decay
        .series
        .roll_deg
        .iter()
        .map(|r| r.to_radians())
        .collect();
    let fit = crate::analysis::roll_decay::fit_decay(&t, &roll)?;
    progress("still-water step response, actual and zero roll damping");
    let still = api::simulate(&base, None)?;
    let still_undamped = api::simulate(
        &scenario(r#"{"damping":{"alpha_per_s":0,"beta_per_rad":0}}"#)?,
        None,
    )?;
    progress("GM in the wave λ = Lpp, H = λ/50");
    progress("the rules' verdicts at the paper's loading");
    let criteria = api::criteria(&base, false, None)?;
    let lpp = crate::api::resolve(&base, None)?.0.hull.lpp_m;
    let w_lpp = crate::waves::omega_of_wavelength(lpp, base.water.gravity_m_s2);
    let gm = api::gm_wave(
        &scenario(&format!(
            r#"{{"wave":{{"omega_rad_s":{w_lpp},"steepness":0.02,"heading_deg":180}}}}"#
        ))?,
        &api::GmWaveRequest {
            from: 0.0,
            to: 1.0,
            step: 0.05,
            full: true,
        },
        None,
    )?;
    let mut sweeps = Vec::new();
    for case in sweep_cases() {
        progress(&format!("sweep: {}", case.name()));
        let s = scenario(&format!(
            r#"{{"speed_m_s":{},"wave":{{"omega_rad_s":{OMEGA},"steepness":{},"heading_deg":{}}}}}"#,
            case.speed_m_s, case.steepness, case.heading_deg
        ))?;
        let out = first_swing_sweep(&s)?;
        sweeps.push((case, out));
    }
    let mut figure_runs = Vec::new();
    for case in figure_cases() {
        progress(&format!(
            "sweep for the statements of Figs. 13–16: {}",
            case.name()
        ));
        figure_runs.push((case, first_swing_sweep(&case.scenario()?)?));
    }
    let mut panel_code = Vec::new();
    for case in sweep_cases() {
        progress(&format!(
            "sweep with the Capytaine coefficients: {}",
            case.name()
        ));
        let s = scenario(&format!(
            r#"{{"hydrodynamics":{},"speed_m_s":{},"wave":{{"omega_rad_s":{OMEGA},"steepness":{},"heading_deg":{}}}}}"#,
            serde_json::Value::from(PANEL_CODE),
            case.speed_m_s,
            case.steepness,
            case.heading_deg
        ))?;
        // The message names the files relative to the checkout, the same on every machine.
        let relative = |e: Error| {
            e.to_string()
                .replace(concat!(env!("CARGO_MANIFEST_DIR"), "/"), "")
        };
        panel_code.push((case, first_swing_sweep(&s).map_err(relative)));
    }
    progress("roll damping from the hull form (Ikeda)");
    let ikeda = {
        let inputs = crate::resolve::resolve(&base, None)?;
        crate::roll_damping::estimate(&inputs.ship, None, 0.0)?
    };
    Ok(Core {
        panel_code,
        figure_runs,
        hydrostatics,
        heeling,
        decay,
        fit,
        still,
        still_undamped,
        gm,
        sweeps,
        criteria,
        ikeda,
    })
}

impl Core {
    fn sweep(&self, heading: f64, speed: f64, steepness: f64) -> Option<&SweepOut> {
        self.sweeps
            .iter()
            .find(|(c, _)| {
                c.heading_deg == heading && c.speed_m_s == speed && c.steepness == steepness
            })
            .map(|(_, s)| s)
    }

    /// The sweep of a statement's case: from [`sweep_cases`] for strip theory at ω = 0.6283
    /// rad/s, else from [`figure_cases`].
    fn figure_sweep(&self, case: &FigureCase) -> Option<&SweepOut> {
        if !case.none && case.omega_rad_s == OMEGA {
            return self.sweep(case.heading_deg, case.speed_m_s, case.steepness);
        }
        self.figure_runs
            .iter()
            .find(|(c, _)| c == case)
            .map(|(_, s)| s)
    }

    /// Largest dynamic angle (deg) of a statement's sweep, and the crest position (x/Lpp) of it.
    fn figure_peak(&self, case: &FigureCase) -> (f64, f64) {
        self.figure_sweep(case).map_or((f64::NAN, f64::NAN), |s| {
            (angle_range(s).1, sweep_argmax(s))
        })
    }
}

/// One row of the table: quantity, paper text, paper value, heelwave value, unit, decimals,
/// tolerance (absolute, in the unit), the note when the difference exceeds it.
struct Row {
    quantity: String,
    paper_text: String,
    paper: f64,
    ours: f64,
    unit: &'static str,
    decimals: usize,
    tolerance: f64,
    note: String,
}

/// Tolerance of hydrostatic quantities: 0.5 % of the paper's value.
fn hydro_tol(v: f64) -> f64 {
    0.005 * v.abs()
}

const ANGLE_TOL: f64 = 0.2;

fn rows(core: &Core) -> Vec<Row> {
    let t = &core.hydrostatics.table;
    let g = Scenario::default().water.gravity_m_s2;
    let mut rows = Vec::new();
    let mut hydro = |q: &str, paper: f64, ours: f64, unit: &'static str, d: usize| {
        rows.push(Row {
            quantity: q.into(),
            paper_text: format!("{paper:.*}", d),
            paper,
            ours,
            unit,
            decimals: d,
            tolerance: hydro_tol(paper),
            note: "the coarse time-domain mesh of the 107 offsets sections; the paper's figure is \
                   for its own CAD model (Table 1), and the form coefficients depend on how the \
                   waterline length, beam and midship area are measured"
                .into(),
        });
    };
    hydro("∇ volume", 8424.4, t.volume_m3, "m³", 1);
    hydro("Δ displacement", 8635.0, t.displacement_t, "t", 1);
    hydro("CB", 0.505, t.cb, "–", 3);
    hydro("CP", 0.616, t.cp, "–", 3);
    hydro("CM", 0.815, t.cm, "–", 3);
    hydro("KM", 9.493, t.kmt_m, "m", 3);
    hydro("GM", 1.938, t.gmt_m, "m", 3);
    hydro("BWL", 19.082, t.bwl_m, "m", 3);
    let kxx = 6.932;
    let k = OMEGA * OMEGA / g;
    let head_te = 2.0 * std::f64::consts::PI / (OMEGA + k * 7.8);
    let formula = 2.0 * std::f64::consts::PI * kxx / (g * t.gmt_m).sqrt();
    rows.push(Row {
        quantity: "natural roll period, 2π kxx/√(g GM)".into(),
        paper_text: "9.769 (model test)".into(),
        paper: 9.769,
        ours: formula,
        unit: "s",
        decimals: 3,
        tolerance: hydro_tol(9.769),
        note: format!(
            "the paper's period is measured (1.368 s at model scale 1:51, times √51); the \
             formula with the paper's own kxx = 6.932 m (in water, added inertia included) and \
             GM gives {} s, so the paper's kxx and its measured period disagree by 2 %: 9.769 s \
             would need kxx = {} m at this GM, or GM = {} m at this kxx; heelwave keeps the \
             paper's kxx",
            fixed(formula, 3),
            fixed(
                9.769 * (g * t.gmt_m).sqrt() / (2.0 * std::f64::consts::PI),
                3
            ),
            fixed((2.0 * std::f64::consts::PI * kxx / 9.769).powi(2) / g, 3)
        ),
    });
    rows.push(Row {
        quantity: "natural roll period, decay fit (10°)".into(),
        paper_text: "9.769 (model test)".into(),
        paper: 9.769,
        ours: core.fit.period_s,
        unit: "s",
        decimals: 3,
        tolerance: hydro_tol(9.769),
        note: "the simulated decay has the period of the formula (same kxx and GM, the fit \
               gives the undamped small-angle period); the experimental period is shorter"
            .into(),
    });
    rows.push(Row {
        quantity: "heeling lever for 30° dynamic angle".into(),
        paper_text: "0.50".into(),
        paper: 0.50,
        ours: core.heeling.heeling.lever_m,
        unit: "m",
        decimals: 3,
        tolerance: hydro_tol(0.50),
        note: "the GZ curve of the coarse mesh".into(),
    });
    rows.push(Row {
        quantity: "static angle of that lever".into(),
        paper_text: "15".into(),
        paper: 15.0,
        ours: core.heeling.heeling.static_angle_deg.unwrap_or(f64::NAN),
        unit: "°",
        decimals: 2,
        tolerance: ANGLE_TOL,
        note: "the GZ curve of the coarse mesh".into(),
    });
    let overshoot_note = format!(
        "the paper says slightly under 30°: roll damping takes {}° off the first swing (row 14 \
         has none; the energy balance assumes none), and the free heave and pitch of the 4-DoF \
         model, with the strip-theory heave/pitch radiation damping, take the remaining {}° \
         of the undamped run",
        fixed(
            core.still_undamped.dynamic_angle_deg.unwrap_or(f64::NAN)
                - core.still.dynamic_angle_deg.unwrap_or(f64::NAN),
            2
        ),
        fixed(
            30.0 - core.still_undamped.dynamic_angle_deg.unwrap_or(f64::NAN),
            2
        )
    );
    rows.push(Row {
        quantity: "still-water overshoot, actual damping".into(),
        paper_text: "< 30".into(),
        paper: 30.0,
        ours: core.still.dynamic_angle_deg.unwrap_or(f64::NAN),
        unit: "°",
        decimals: 2,
        tolerance: ANGLE_TOL,
        note: overshoot_note,
    });
    rows.push(Row {
        quantity: "still-water overshoot, zero roll damping".into(),
        paper_text: "< 30".into(),
        paper: 30.0,
        ours: core.still_undamped.dynamic_angle_deg.unwrap_or(f64::NAN),
        unit: "°",
        decimals: 2,
        tolerance: ANGLE_TOL,
        note: "without roll damping the overshoot comes close to the energy-balance 30°; the \
               remainder goes into heave and pitch (coupled through the hull shape) and their \
               radiation damping"
            .into(),
    });
    rows.push(Row {
        quantity: "GM range in waves, λ = Lpp, H = λ/50".into(),
        paper_text: "≈ 0.5".into(),
        paper: 0.5,
        ours: core.gm.gm_max_m - core.gm.gm_min_m,
        unit: "m",
        decimals: 3,
        tolerance: 0.05,
        note: "the paper reads its range off a chart (≈ 0.5 m)".into(),
    });
    for st in statements() {
        let (ours, _) = core.figure_peak(&st.case);
        rows.push(Row {
            quantity: format!("{}: {}, peak over crest", st.figure, st.case.name()),
            paper_text: claim_text(st.claim, st.value),
            paper: st.value,
            ours,
            unit: "°",
            decimals: 2,
            tolerance: ANGLE_TOL,
            note: statement_note(core, &st, head_te),
        });
    }
    // Ikeda's estimate from the form beside the paper's decay-test values: a report of the
    // difference (the tolerance is the periods' 0.5 %, which a component method is not
    // expected to meet; the note says what the estimate leaves out).
    let e = &core.ikeda;
    let c = &e.components;
    let ikeda_note = format!(
        "Ikeda's component method (ITTC 7.5-02-07-04.5) from the hull form at the natural \
         roll frequency {} rad/s, at rest, without bilge keels (the hull file gives none; \
         the paper's α and β are fitted to a measured decay), fitted over roll amplitudes \
         5–25°; the components at 10° (N·m·s/rad): friction {}, wave {}, eddy {}{}",
        fixed(e.omega_rad_s, 4),
        fixed(c.friction, 0),
        fixed(c.wave, 0),
        fixed(c.eddy, 0),
        if e.notes.is_empty() {
            String::new()
        } else {
            format!("; {}", e.notes.join("; "))
        }
    );
    rows.push(Row {
        quantity: "roll damping α, Ikeda's estimate from the form".into(),
        paper_text: "0.0085 (decay test)".into(),
        paper: 0.0085,
        ours: e.alpha_per_s,
        unit: "1/s",
        decimals: 4,
        tolerance: hydro_tol(0.0085),
        note: ikeda_note.clone(),
    });
    rows.push(Row {
        quantity: "roll damping β, Ikeda's estimate from the form".into(),
        paper_text: "0.1237 (decay test)".into(),
        paper: 0.1237,
        ours: e.beta_per_rad,
        unit: "1/rad",
        decimals: 4,
        tolerance: hydro_tol(0.1237),
        note: ikeda_note,
    });
    rows
}

/// The table's paper column for a claim: "≈ 34", "> 30", "< 30".
fn claim_text(claim: Claim, value: f64) -> String {
    let sign = match claim {
        Claim::About => "≈",
        Claim::Above => ">",
        Claim::Below => "<",
    };
    format!("{sign} {value:.0}")
}

/// The note of a statement's row: why heelwave's peak differs from the paper's (empty where
/// a bound is met and nothing needs saying).
fn statement_note(core: &Core, st: &Statement, head_te: f64) -> String {
    let case = st.case;
    let (ours, at) = core.figure_peak(&case);
    let (none, none_at) = core.figure_peak(&case.without_radiation());
    let g = Scenario::default().water.gravity_m_s2;
    let w = case.omega_rad_s;
    if st.claim == Claim::Below {
        if meets(st.claim, st.value, ours) {
            return String::new();
        }
        let low = core
            .figure_sweep(&case)
            .map_or(f64::NAN, |o| angle_range(o).0);
        let te = if w == OMEGA {
            head_te
        } else {
            2.0 * std::f64::consts::PI / (w + w * w / g * case.speed_m_s)
        };
        return format!(
            "the paper gives only a bound (its Figs. 13–14 stay under 30°); heelwave's \
             largest first swing over the crest positions is {}° (crest at x/Lpp = {}), and the \
             sweep spans {}–{}° around the still-water overshoot of row 13 ({}°) at this \
             encounter period of {} s; the excess over the bound is small against that \
             spread, and the same differences in the heave/pitch radiation as in the \
             following-sea rows move the head-sea peak too (without radiation it is {}°)",
            fixed(ours, 2),
            fixed(at, 2),
            fixed(low, 2),
            fixed(ours, 2),
            fixed(core.still.dynamic_angle_deg.unwrap_or(f64::NAN), 2),
            fixed(te, 2),
            fixed(none, 2)
        );
    }
    if st.claim != Claim::About {
        return String::new();
    }
    let w_e = w - w * w / g * case.speed_m_s;
    let panel = core
        .panel_code
        .iter()
        .find(|(c, _)| {
            case.omega_rad_s == OMEGA
                && c.heading_deg == case.heading_deg
                && c.speed_m_s == case.speed_m_s
                && c.steepness == case.steepness
        })
        .and_then(|(_, o)| o.as_ref().ok())
        .map(|o| {
            format!(
                ", the Capytaine coefficients {}° (last section)",
                fixed(angle_range(o).1, 2)
            )
        })
        .unwrap_or_default();
    format!(
        "heelwave's largest first swing is at crest x/Lpp = {}; the strip-theory heave/pitch \
         radiation damping takes energy out of the motions that feed roll through the wetted \
         surface: at this low encounter frequency (ω_e = {} rad/s, where strip theory's B33 is \
         about 2× and its B55 about 20× a 3D panel code's, tests/capytaine.rs) leaving \
         radiation and diffraction out (`hydrodynamics: none`) gives {}° (crest at {}){}; the \
         rest is not explained by the paper's likeliest departures from heelwave's run (a \
         start in the full wave with the moment in the first encounter period, radiation on \
         body-axes velocities as its Eq. 5 prints it, the onset from the nominal crest \
         passage): docs/model.md, \"Why the following-sea peaks stay under the paper's\", \
         tests each (`cargo run --release --example paper_hypotheses`)",
        fixed(at, 2),
        fixed(w_e, 3),
        fixed(none, 2),
        fixed(none_at, 2),
        panel
    )
}

/// Format a value with `d` decimals, `-` for non-finite, and no negative zero.
fn fixed(v: f64, d: usize) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let s = format!("{v:.*}", d);
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        format!("{:.*}", d, 0.0)
    } else {
        s
    }
}

/// The text of VALIDATION.md from the runs.
pub fn markdown(core: &Core) -> String {
    let rows = rows(core);
    let mut s = String::new();
    let _ = writeln!(s, "# heelwave against the paper\n");
    let _ = writeln!(
        s,
        "Acanfora & Cirillo 2017, DTMB 5415 at the paper's loading (Table 1), hydrodynamics \
         `strip` (the default), coarse mesh. Regenerate with `cargo run --release -- reproduce \
         --out validation`; `reproduce --check` fails when these numbers drift. The figures are \
         in `figures/`.\n"
    );
    let _ = writeln!(
        s,
        "Tolerance: the tool's own convergence error, 0.5 % for hydrostatics and periods, \
         0.2° for angles (0.05 m for the GM range read off the paper's chart). A paper value \
         given as a bound (< 30°) is compared with the bound.\n"
    );
    let _ = writeln!(
        s,
        "| # | quantity | paper | heelwave | difference | unit | within tolerance |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    let mut notes = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let diff = r.ours - r.paper;
        let below = r.paper_text.starts_with('<');
        let above = r.paper_text.starts_with('>');
        let bound = below || above;
        let ok = if below {
            r.ours < r.paper + r.tolerance
        } else if above {
            r.ours > r.paper - r.tolerance
        } else {
            diff.abs() <= r.tolerance
        };
        let pct = if r.unit == "°" || r.paper == 0.0 {
            String::new()
        } else {
            format!(" ({} %)", fixed(100.0 * diff / r.paper, 2))
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {}{} | {} | {} |",
            i + 1,
            r.quantity,
            r.paper_text,
            fixed(r.ours, r.decimals),
            fixed(diff, r.decimals),
            pct,
            r.unit,
            match (ok, bound) {
                (true, true) => "yes (bound)",
                (true, false) => "yes",
                (false, _) => "no",
            }
        );
        if !ok || (diff.abs() > r.tolerance && !r.note.is_empty()) {
            notes.push((i + 1, r));
        }
    }
    let _ = writeln!(s, "\n## Differences larger than the tolerance, and why\n");
    if notes.is_empty() {
        let _ = writeln!(s, "None.");
    }
    for (i, r) in notes {
        let _ = writeln!(
            s,
            "- **{i}. {}** ({}{u} against the paper's {}{u}): {}.",
            r.quantity,
            fixed(r.ours, r.decimals),
            r.paper_text,
            r.note,
            u = if r.unit == "°" {
                "°".to_string()
            } else {
                format!(" {}", r.unit)
            }
        );
    }
    let _ = writeln!(s, "\n## Other numbers of the runs\n");
    let _ = writeln!(
        s,
        "- Decay fit of the simulated decay from 10° (paper α = 0.0085 1/s, β = 0.1237 in the \
         model): α = {} 1/s, β = {}, RMS residual {}° (the 1-DoF fit also absorbs what the \
         4-DoF run loses per swing to heave and pitch).",
        fixed(core.fit.alpha_per_s, 4),
        fixed(core.fit.beta_per_rad, 4),
        fixed(core.fit.rms_residual_deg, 3)
    );
    let _ = writeln!(
        s,
        "- GM in the wave λ = Lpp, H = λ/50: {}–{} m (still water {} m).",
        fixed(core.gm.gm_min_m, 3),
        fixed(core.gm.gm_max_m, 3),
        fixed(core.gm.gm_still_water_m, 3)
    );
    let _ = writeln!(
        s,
        "- Energy-balance dynamic angle of the lever: {}°.",
        fixed(
            core.heeling.heeling.dynamic_angle_deg.unwrap_or(f64::NAN),
            2
        )
    );
    let _ = writeln!(
        s,
        "\n| sweep (ω = {OMEGA} rad/s, first swing) | min ° | max ° | capsizes |"
    );
    let _ = writeln!(s, "|---|---|---|---|");
    for (c, o) in &core.sweeps {
        let (lo, hi) = angle_range(o);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            c.name(),
            fixed(lo, 2),
            fixed(hi, 2),
            o.capsized.iter().filter(|c| **c).count()
        );
    }
    // The statements' rows follow the GM range row (the rows after them are appended).
    let first_statement = rows
        .iter()
        .position(|r| r.quantity.starts_with("GM range in waves"))
        .map_or(rows.len() - statements().len(), |i| i + 1);
    statements_section(core, first_statement, &mut s);
    panel_code_section(core, &mut s);
    level1_section(core, &mut s);
    s
}

/// The paper's statement that DTMB 5415 at its Table 1 loading is vulnerable neither to pure
/// loss of stability nor to parametric rolling, against the Level 1 checks of `criteria`.
fn level1_section(core: &Core, s: &mut String) {
    let Some(l1) = &core.criteria.report.second_generation else {
        return;
    };
    let verdict = |ok: bool| if ok { "not vulnerable" } else { "vulnerable" };
    let opt = |v: Option<f64>, d: usize| v.map_or("—".to_string(), |v| fixed(v, d));
    let _ = writeln!(
        s,
        "\n## Second generation criteria, Level 1 (DTMB 5415, Table 1 loading)\n\n\
         The paper states that DTMB 5415 at its Table 1 loading is vulnerable neither to pure \
         loss of stability nor to parametric rolling. `heelwave criteria` on the default \
         scenario (no bilge keels given, so R_PR takes its value without them; no service \
         speed given, so the applicability of pure loss is not judged) finds, with L = Lpp = \
         {} m and calm-water GM {} m:\n",
        fixed(l1.length_m, 3),
        fixed(l1.gm_m, 3)
    );
    let _ = writeln!(s, "| check | way | value | standard | verdict of the way |");
    let _ = writeln!(s, "|---|---|---|---|---|");
    let w = &l1.pure_loss_wave;
    let _ = writeln!(
        s,
        "| pure loss of stability | least GM on the wave λ = L, H = {} m | {} m | > {} m | {} |",
        fixed(w.wave_height_m, 3),
        fixed(w.gm_min_m, 3),
        crate::criteria::sgisc::R_PL1,
        verdict(w.gm_min_m > crate::criteria::sgisc::R_PL1)
    );
    let sim = &l1.simplified;
    let _ = writeln!(
        s,
        "| pure loss of stability | simplified GM_min = KB + I_L/V − KG at d_L = {} m | {} m | > {} m | {}{} |",
        fixed(sim.pure_loss_draught_low_m, 3),
        fixed(sim.pure_loss_gm_min_m, 3),
        crate::criteria::sgisc::R_PL1,
        verdict(sim.pure_loss_gm_min_m > crate::criteria::sgisc::R_PL1),
        if sim.applicable { "" } else { " (formula not applicable)" }
    );
    let p = &l1.parametric_wave;
    let _ = writeln!(
        s,
        "| parametric rolling | δGM1/GM on the wave λ = L, H = {} m (GM {}–{} m) | {} | ≤ R_PR = {} | {} |",
        fixed(p.wave_height_m, 3),
        fixed(p.gm_min_m, 3),
        fixed(p.gm_max_m, 3),
        opt(l1.parametric_ratio_wave, 4),
        fixed(l1.r_pr, 3),
        verdict(l1.parametric_ratio_wave.is_some_and(|r| r <= l1.r_pr))
    );
    let _ = writeln!(
        s,
        "| parametric rolling | simplified δGM1/GM = (I_H − I_L)/(2 V GM) | {} | ≤ R_PR = {} | {}{} |",
        opt(l1.parametric_ratio_simplified, 4),
        fixed(l1.r_pr, 3),
        verdict(l1.parametric_ratio_simplified.is_some_and(|r| r <= l1.r_pr)),
        if sim.applicable { "" } else { " (formula not applicable)" }
    );
    let _ = writeln!(
        s,
        "\nVerdicts (either way suffices): pure loss of stability **{}**, parametric rolling \
         **{}**; the paper: not vulnerable to either. {}. The simplified formulas are allowed \
         when (V_D − V)/(A_W (D − d)) ≥ 1: here {}. The standards are those of MSC.1/Circ.1627 \
         as [criteria.md](../docs/criteria.md) gives them, with its caveat.",
        verdict(l1.pure_loss_not_vulnerable),
        verdict(l1.parametric_not_vulnerable),
        if l1.pure_loss_not_vulnerable && l1.parametric_not_vulnerable {
            "heelwave agrees"
        } else {
            "heelwave does not agree"
        },
        fixed(sim.applicability_ratio, 3)
    );
}

/// Whether a peak (deg) meets a statement, with the angle tolerance.
fn meets(claim: Claim, value: f64, ours: f64) -> bool {
    match claim {
        Claim::About => (ours - value).abs() <= ANGLE_TOL,
        Claim::Above => ours > value - ANGLE_TOL,
        Claim::Below => ours < value + ANGLE_TOL,
    }
}

/// The paper's statements about Figs. 13–16 one by one, with strip theory and without
/// radiation; `first` is the number of table rows before the statements' rows.
fn statements_section(core: &Core, first: usize, s: &mut String) {
    let _ = writeln!(
        s,
        "\n## The paper's statements about Figs. 13–16\n\n\
         The paper gives its dynamic angles in waves as figures with a few words of text; each \
         statement of the text is a row of the table above (strip theory) and of this one, \
         which adds the same sweeps without radiation and diffraction \
         (`\"hydrodynamics\": \"none\"`). Peak: the largest first swing over the crest \
         positions 0…1 by 0.05, with the crest position x/Lpp where it occurs.\n"
    );
    let _ = writeln!(
        s,
        "| row | figure | the paper's text, in short | case | paper ° | strip ° (x/Lpp) | meets | none ° (x/Lpp) | meets |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    let yes = |b: bool| if b { "yes" } else { "no" };
    for (i, st) in statements().iter().enumerate() {
        let (strip, strip_at) = core.figure_peak(&st.case);
        let (none, none_at) = core.figure_peak(&st.case.without_radiation());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} ({}) | {} | {} ({}) | {} |",
            first + i + 1,
            st.figure,
            st.says,
            st.case.name(),
            claim_text(st.claim, st.value),
            fixed(strip, 2),
            fixed(strip_at, 2),
            yes(meets(st.claim, st.value, strip)),
            fixed(none, 2),
            fixed(none_at, 2),
            yes(meets(st.claim, st.value, none))
        );
    }
    // Fig. 15: at which of the three frequencies the largest peak is.
    let largest = |none: bool| {
        LOW_TE_OMEGAS
            .iter()
            .map(|&w| {
                let c = FigureCase::new(0.0, 7.8, w, 0.02);
                let c = if none { c.without_radiation() } else { c };
                (w, core.figure_peak(&c).0)
            })
            .fold(
                (f64::NAN, f64::NEG_INFINITY),
                |b, x| if x.1 > b.1 { x } else { b },
            )
    };
    let (ws, ps) = largest(false);
    let (wn, pn) = largest(true);
    let g = Scenario::default().water.gravity_m_s2;
    let height = |w: f64| 0.02 * crate::waves::wavelength(w, g);
    let _ = writeln!(
        s,
        "\nFig. 15's larger peak is at its highest wave, ω = {} rad/s (H = {} m against {} m \
         and {} m at the other two); heelwave's is at ω = {} rad/s ({}°) with strip theory and \
         at ω = {} rad/s ({}°) without radiation.",
        LOW_TE_OMEGAS[0],
        fixed(height(LOW_TE_OMEGAS[0]), 2),
        fixed(height(LOW_TE_OMEGAS[1]), 2),
        fixed(height(LOW_TE_OMEGAS[2]), 2),
        ws,
        fixed(ps, 2),
        wn,
        fixed(pn, 2)
    );
    // Fig. 13: following seas vary more over the crest position than head seas.
    let spread = |heading: f64, speed: f64| {
        core.sweep(heading, speed, 0.02).map_or(f64::NAN, |o| {
            let (lo, hi) = angle_range(o);
            hi - lo
        })
    };
    let peak = |heading: f64, speed: f64| {
        core.sweep(heading, speed, 0.02)
            .map_or(f64::NAN, |o| angle_range(o).1)
    };
    let agree = |speed: f64, measure: &dyn Fn(f64, f64) -> f64| {
        if measure(0.0, speed) > measure(180.0, speed) {
            "as the paper says"
        } else {
            "unlike the paper"
        }
    };
    let _ = writeln!(
        s,
        "\nFig. 13's text also says that the longer encounter periods of following seas vary the \
         dynamic angle more along the wave than head seas do, and that head seas peak lower. \
         heelwave's spread over the crest positions (strip, H = λ/50) is {}° following against \
         {}° head at 0 m/s ({}) and {}° against {}° at 7.8 m/s ({}); its peaks are {}° against \
         {}° at 0 m/s ({}) and {}° against {}° at 7.8 m/s ({}).",
        fixed(spread(0.0, 0.0), 2),
        fixed(spread(180.0, 0.0), 2),
        agree(0.0, &spread),
        fixed(spread(0.0, 7.8), 2),
        fixed(spread(180.0, 7.8), 2),
        agree(7.8, &spread),
        fixed(peak(0.0, 0.0), 2),
        fixed(peak(180.0, 0.0), 2),
        agree(0.0, &peak),
        fixed(peak(0.0, 7.8), 2),
        fixed(peak(180.0, 7.8), 2),
        agree(7.8, &peak)
    );
}

/// The sweeps with strip theory and with the Capytaine coefficients, side by side.
fn panel_code_section(core: &Core, s: &mut String) {
    let _ = writeln!(
        s,
        "\n## Strip theory against a 3D panel code (Capytaine)\n\n\
         The sweeps again with `\"hydrodynamics\": \"tests/data/capytaine/dtmb5415\"` \
         (Capytaine 3.0, 6 590 panels, zero speed, head and following seas; \
         `tests/data/capytaine/README.md`). At 7.8 m/s the zero-speed coefficients are taken at \
         the encounter frequency with the strip-theory speed corrections, as strip theory \
         itself does.\n"
    );
    let _ = writeln!(
        s,
        "| sweep (ω = {OMEGA} rad/s, first swing) | strip min–max ° | Capytaine min–max ° | \
         largest difference at one crest position ° | peak difference ° |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|");
    // Largest difference at one crest position, at zero speed and at 7.8 m/s.
    let mut worst_by_speed = [0.0_f64; 2];
    for (case, panel) in &core.panel_code {
        let Some((_, strip)) = core.sweeps.iter().find(|(c, _)| c == case) else {
            continue;
        };
        let (slo, shi) = angle_range(strip);
        match panel {
            Ok(p) => {
                let (plo, phi) = angle_range(p);
                let worst = strip
                    .dynamic_angle_deg
                    .iter()
                    .zip(&p.dynamic_angle_deg)
                    .filter_map(|(a, b)| Some((b.as_ref()? - a.as_ref()?).abs()))
                    .fold(0.0, f64::max);
                let k = usize::from(case.speed_m_s > 0.0);
                worst_by_speed[k] = worst_by_speed[k].max(worst);
                let _ = writeln!(
                    s,
                    "| {} | {}–{} | {}–{} | {} | {} |",
                    case.name(),
                    fixed(slo, 2),
                    fixed(shi, 2),
                    fixed(plo, 2),
                    fixed(phi, 2),
                    fixed(worst, 2),
                    fixed(phi - shi, 2)
                );
            }
            Err(e) => {
                let _ = writeln!(
                    s,
                    "| {} | {}–{} | not run: {e} | – | – |",
                    case.name(),
                    fixed(slo, 2),
                    fixed(shi, 2)
                );
            }
        }
    }
    let _ = writeln!(
        s,
        "\nAt zero speed, where the panel code's coefficients and forces hold as they are, the \
         two agree within {}° at every crest position: there the choice between strip theory \
         and a 3D panel code moves the dynamic angle less than the crest position does. At 7.8 m/s the differences grow to {}°: \
         the panel-code excitation is the zero-speed one, where strip theory's diffraction \
         carries its forward-speed terms, and the speed corrections act on different \
         zero-speed coefficients.",
        fixed(worst_by_speed[0], 2),
        fixed(worst_by_speed[1], 2)
    );
}

/// VALIDATION.md alone (no figures).
pub fn validation_markdown(progress: Progress) -> Result<String> {
    Ok(markdown(&core(progress)?))
}

fn io<E: std::fmt::Display>(what: &str) -> impl FnOnce(E) -> Error + '_ {
    move |e| Error::Io(format!("{what}: {e}"))
}

/// Draw one SVG into `dir/name.svg`.
fn svg(
    dir: &Path,
    name: &str,
    draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> plot::PlotResult,
) -> Result<()> {
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw(&area).map_err(|e| Error::Io(format!("{name}: {e}")))?;
        area.present()
            .map_err(|e| Error::Io(format!("{name}: drawing failed: {e:?}")))?;
    }
    let path = dir.join(format!("{name}.svg"));
    std::fs::write(&path, text).map_err(io(&path.display().to_string()))
}

/// Roll after the onset: (t − t_on, roll) for t − t_on ≤ `span`.
fn after_onset(sim: &SimulationOut, span: f64) -> Vec<(f64, f64)> {
    sim.series
        .t_s
        .iter()
        .zip(&sim.series.roll_deg)
        .map(|(t, r)| (t - sim.t_moment_s, *r))
        .filter(|(t, _)| *t >= 0.0 && *t <= span)
        .collect()
}

fn head_wave(omega: f64, steepness: f64, extra: &str) -> Result<Scenario> {
    scenario(&format!(
        r#"{{"wave":{{"omega_rad_s":{omega},"steepness":{steepness},"heading_deg":180}}{extra}}}"#
    ))
}

/// Regenerate every figure into `dir/figures/` and `dir/VALIDATION.md`.
pub fn reproduce(dir: &Path, progress: Progress) -> Result<()> {
    let figs = dir.join("figures");
    std::fs::create_dir_all(&figs).map_err(io(&figs.display().to_string()))?;
    let core = core(progress)?;
    for figure in [
        fig_gz,
        fig_raos,
        fig_decay,
        fig_still_water_step,
        fig_gm_wave,
        fig_table2,
        fig_sweeps,
        fig_time_history,
        fig_ince_strutt,
        fig_pulse,
    ] {
        figure(&figs, &core, progress)?;
    }
    let md = markdown(&core);
    let path = dir.join("VALIDATION.md");
    std::fs::write(&path, md).map_err(io(&path.display().to_string()))?;
    progress(&format!("wrote {} and 17 figures", path.display()));
    Ok(())
}

/// Figs. 2 and 7: the GZ curve with and without the heeling-lever construction.
fn fig_gz(figs: &Path, core: &Core, progress: Progress) -> Result<()> {
    progress("Figs. 2, 7: GZ curve");
    let gz = api::gz(&Scenario::default(), &GzRequest::default(), None)?;
    let h = &core.heeling.heeling;
    svg(figs, "fig02_dynamic_lever", |a| {
        let rest = figures::title_strip(
            a,
            "Fig. 2 — dynamic lever e(φ) and dynamic angle of the 30° heeling lever (DTMB 5415)",
        )?;
        plot::draw_gz(&rest, &gz, Some(h))
    })?;
    svg(figs, "fig07_gz", |a| {
        let rest = figures::title_strip(a, "Fig. 7 — GZ curve of DTMB 5415 at equilibrium")?;
        plot::draw_gz(&rest, &gz, None)
    })?;
    Ok(())
}

/// Figs. 4–5: heave and pitch RAOs, head sea, zero speed, linear and from the time domain.
fn fig_raos(figs: &Path, _core: &Core, progress: Progress) -> Result<()> {
    progress("Figs. 4, 5: heave and pitch RAOs (linear and time domain, H = λ/50)");
    let rao = api::rao(
        &head_wave(OMEGA, 0.02, "")?,
        &api::OmegaRange {
            from: 0.3,
            to: 1.3,
            step: 0.05,
        },
        true,
        None,
    )?;
    let td = rao.time_domain.clone().unwrap_or_default();
    for (name, title, y_desc, lin, tdv) in [
        (
            "fig04_heave_rao",
            "Fig. 4 — heave RAO, head sea, zero speed",
            "heave amplitude / wave amplitude (m/m)",
            &rao.heave_per_a,
            &td.heave_per_a,
        ),
        (
            "fig05_pitch_rao",
            "Fig. 5 — pitch RAO, head sea, zero speed",
            "pitch amplitude / wave slope k·a (rad/rad)",
            &rao.pitch_per_ka,
            &td.pitch_per_ka,
        ),
    ] {
        let chart = CurveChart {
            title: title.into(),
            x_desc: "wave frequency ω (rad/s)".into(),
            y_desc: y_desc.into(),
            curves: vec![
                Curve::new(
                    "linear (strip theory)",
                    &rao.omega_rad_s,
                    lin,
                    colour(0),
                    LineKind::Solid,
                ),
                Curve::new(
                    "time domain, H = λ/50",
                    &rao.omega_rad_s,
                    tdv,
                    colour(1),
                    LineKind::Markers,
                ),
            ],
            x_range: Some((0.3, 1.3)),
            y_range: None,
            legend: LegendAt::UpperRight,
        };
        svg(figs, name, |a| figures::draw_curves(a, &chart))?;
    }
    Ok(())
}

/// Fig. 6: the roll decay from 10° with its fit.
fn fig_decay(figs: &Path, core: &Core, progress: Progress) -> Result<()> {
    progress("Fig. 6: roll decay");
    let d = &core.decay;
    let t = d.series.t_s.clone();
    // The fitted model's decay, as the page's decay chart draws it.
    let fitted = DecayFitView::from(&core.fit)
        .curve_deg(&t)
        .unwrap_or_default();
    let chart = CurveChart {
        title: "Fig. 6 — roll decay in still water from 10° (full scale)".into(),
        x_desc: "time t (s, full scale)".into(),
        y_desc: "roll φ (deg)".into(),
        curves: vec![
            Curve::new(
                "simulation, paper's α = 0.0085 1/s, β = 0.1237",
                &t,
                &d.series.roll_deg,
                colour(0),
                LineKind::Solid,
            ),
            Curve::new(
                &format!(
                    "decay fit: α = {:.4} 1/s, β = {:.4}, T = {:.3} s",
                    core.fit.alpha_per_s, core.fit.beta_per_rad, core.fit.period_s
                ),
                &t,
                &fitted,
                colour(1),
                LineKind::Dashed,
            ),
        ],
        x_range: None,
        y_range: Some((-11.0, 14.0)),
        legend: LegendAt::UpperRight,
    };
    svg(figs, "fig06_roll_decay", |a| {
        figures::draw_curves(a, &chart)
    })?;
    Ok(())
}

/// Fig. 8: the still-water step response with actual and zero roll damping.
fn fig_still_water_step(figs: &Path, core: &Core, progress: Progress) -> Result<()> {
    let h = &core.heeling.heeling;
    progress("Fig. 8: still-water step response");
    let chart = CurveChart {
        title: "Fig. 8 — transient roll in still water, heeling lever for 30°".into(),
        x_desc: "time after the moment's onset t − t₀ (s)".into(),
        y_desc: "roll φ (deg)".into(),
        curves: vec![
            Curve {
                name: format!(
                    "actual damping (α, β): peak {:.2}°",
                    core.still.dynamic_angle_deg.unwrap_or(f64::NAN)
                ),
                points: after_onset(&core.still, 120.0),
                colour: colour(0),
                kind: LineKind::Solid,
            },
            Curve {
                name: format!(
                    "zero roll damping: peak {:.2}°",
                    core.still_undamped.dynamic_angle_deg.unwrap_or(f64::NAN)
                ),
                points: after_onset(&core.still_undamped, 120.0),
                colour: colour(1),
                kind: LineKind::Dashed,
            },
            Curve {
                name: format!(
                    "static angle {:.2}°",
                    h.static_angle_deg.unwrap_or(f64::NAN)
                ),
                points: vec![
                    (0.0, h.static_angle_deg.unwrap_or(f64::NAN)),
                    (120.0, h.static_angle_deg.unwrap_or(f64::NAN)),
                ],
                colour: colour(7),
                kind: LineKind::Dashed,
            },
        ],
        x_range: Some((0.0, 120.0)),
        y_range: Some((-2.0, 38.0)),
        legend: LegendAt::UpperRight,
    };
    svg(figs, "fig08_still_water_step", |a| {
        figures::draw_curves(a, &chart)
    })?;
    Ok(())
}

/// Fig. 9: quasi-static GM against the crest position.
fn fig_gm_wave(figs: &Path, core: &Core, progress: Progress) -> Result<()> {
    progress("Fig. 9: GM in the wave");
    let g = &core.gm;
    let chart = CurveChart {
        title: "Fig. 9 — quasi-static GM in the wave λ = Lpp, H = λ/50".into(),
        x_desc: "crest position x/Lpp from the AP (–)".into(),
        y_desc: "GM (m)".into(),
        curves: vec![
            Curve::new(
                "GM on the wave",
                &g.crest_position,
                &g.gm_m,
                colour(0),
                LineKind::LineMarkers,
            ),
            Curve {
                name: format!("still water GM {:.3} m", g.gm_still_water_m),
                points: vec![(0.0, g.gm_still_water_m), (1.0, g.gm_still_water_m)],
                colour: colour(6),
                kind: LineKind::Dashed,
            },
        ],
        x_range: Some((0.0, 1.0)),
        y_range: None,
        legend: LegendAt::LowerRight,
    };
    svg(figs, "fig09_gm_wave", |a| figures::draw_curves(a, &chart))?;
    Ok(())
}

/// Figs. 10–11: the transient roll at the Table 2 frequencies and its spectra.
fn fig_table2(figs: &Path, _core: &Core, progress: Progress) -> Result<()> {
    let mut transients = Vec::new();
    let mut spectra = Vec::new();
    for (i, &w) in TABLE2_OMEGAS.iter().enumerate() {
        progress(&format!(
            "Figs. 10, 11: Table 2 run {}/8, ω = {w} rad/s",
            i + 1
        ));
        let s = head_wave(w, 0.02, r#","heeling":{"phase_at_g_deg":180}"#)?;
        let sim = api::simulate(&s, None)?;
        let spec = api::spectrum(&s, None)?;
        let name = format!(
            "ω = {w:.4} rad/s (T = {:.0} s)",
            2.0 * std::f64::consts::PI / w
        );
        transients.push(Curve {
            name: name.clone(),
            points: after_onset(&sim, 60.0),
            colour: colour(i),
            kind: LineKind::Solid,
        });
        spectra.push(Curve::new(
            &name,
            &spec.spectrum.omega_rad_s,
            &spec.spectrum.amplitude,
            colour(i),
            LineKind::Solid,
        ));
    }
    let chart = CurveChart {
        title: "Fig. 10 — transient roll, head sea, V = 0, H = λ/50, onset with the trough at G"
            .into(),
        x_desc: "time after the moment's onset t − t₀ (s)".into(),
        y_desc: "roll φ (deg)".into(),
        curves: transients,
        x_range: Some((0.0, 60.0)),
        y_range: Some((-2.0, 45.0)),
        legend: LegendAt::UpperRight,
    };
    svg(figs, "fig10_transients", |a| {
        figures::draw_curves(a, &chart)
    })?;
    let chart = CurveChart {
        title: "Fig. 11 — amplitude spectra of the transient roll (Hann window)".into(),
        x_desc: "frequency ω (rad/s)".into(),
        y_desc: "roll amplitude (deg)".into(),
        curves: spectra,
        x_range: Some((0.0, 1.5)),
        y_range: None,
        legend: LegendAt::UpperRight,
    };
    svg(figs, "fig11_spectra", |a| figures::draw_curves(a, &chart))?;
    Ok(())
}

/// Figs. 12–16: the dynamic angle against the crest position, the cases of each of the
/// paper's figures (strip theory).
fn fig_sweeps(figs: &Path, core: &Core, progress: Progress) -> Result<()> {
    progress("Figs. 12–16: dynamic angle against crest position");
    let at_omega = |heading: f64, speed: f64, steepness: f64| {
        FigureCase::new(heading, speed, OMEGA, steepness)
    };
    let low_te = |heading: f64| -> Vec<FigureCase> {
        LOW_TE_OMEGAS
            .iter()
            .map(|&w| FigureCase::new(heading, 7.8, w, 0.02))
            .collect()
    };
    let both_speeds = |steepness: f64| -> Vec<FigureCase> {
        [(180.0, 0.0), (180.0, 7.8), (0.0, 0.0), (0.0, 7.8)]
            .into_iter()
            .map(|(hd, v)| at_omega(hd, v, steepness))
            .collect()
    };
    let figures_12_16: [(&str, &str, Vec<FigureCase>); 5] = [
        (
            "fig12_head_sea_zero_speed",
            "Fig. 12 — dynamic angle, head sea, V = 0, ω = 0.6283 rad/s, H = λ/50",
            vec![at_omega(180.0, 0.0, 0.02)],
        ),
        (
            "fig13_head_following_speeds",
            "Fig. 13 — dynamic angle, head and following seas, 0 and 7.8 m/s, ω = 0.6283 rad/s, H = λ/50",
            both_speeds(0.02),
        ),
        (
            "fig14_head_sea_low_te",
            "Fig. 14 — low encounter periods: head sea 7.8 m/s, H = λ/50, three frequencies",
            low_te(180.0),
        ),
        (
            "fig15_following_sea",
            "Fig. 15 — large encounter periods: following sea 7.8 m/s, H = λ/50, Fig. 14's frequencies",
            low_te(0.0),
        ),
        (
            "fig16_larger_waves",
            "Fig. 16 — Fig. 13's cases with larger waves, H = λ/40, ω = 0.6283 rad/s",
            both_speeds(0.025),
        ),
    ];
    for (name, title, cases) in figures_12_16 {
        let runs: Vec<SweepRun> = cases
            .iter()
            .filter_map(|c| Some(SweepRun::new(&c.name(), core.figure_sweep(c)?)))
            .collect();
        svg(figs, name, |a| {
            let rest = figures::title_strip(a, title)?;
            plot::draw_sweep(&rest, &runs, &Style::default())
        })?;
    }
    Ok(())
}

/// Fig. 17: time history, following sea, 7.8 m/s, crest at 0.7 Lpp.
fn fig_time_history(figs: &Path, _core: &Core, progress: Progress) -> Result<()> {
    progress("Fig. 17: time history, following sea 7.8 m/s, crest at 0.7 Lpp");
    let sim17 = api::simulate(
        &scenario(&format!(
            r#"{{"speed_m_s":7.8,"wave":{{"omega_rad_s":{OMEGA},"steepness":0.02,"heading_deg":0}},"heeling":{{"crest_position":0.7}}}}"#
        ))?,
        None,
    )?;
    svg(figs, "fig17_time_history", |a| {
        let rest = figures::title_strip(
            a,
            &format!(
                "Fig. 17 — transient roll, following sea 7.8 m/s, Te = {:.1} s, H = λ/50, crest at 0.7 Lpp",
                2.0 * std::f64::consts::PI / sim17.encounter_frequency_rad_s
            ),
        )?;
        plot::draw_roll(&rest, &sim17, &Style::default())
    })?;
    Ok(())
}

/// Fig. 18: the Ince–Strutt chart with the ship's points.
fn fig_ince_strutt(figs: &Path, _core: &Core, progress: Progress) -> Result<()> {
    progress("Fig. 18: Ince–Strutt chart");
    let base = Scenario::default();
    let lpp = crate::api::resolve(&base, None)?.0.hull.lpp_m;
    let w_lpp = crate::waves::omega_of_wavelength(lpp, base.water.gravity_m_s2);
    let m = api::mathieu(&head_wave(w_lpp, 0.02, "")?, None)?;
    let point = |label: String, p: &crate::analysis::mathieu::OperatingPoint| ChartPoint {
        label: format!(
            "{label}: δ = {:.3}, ε = {:.3}, {}",
            p.delta,
            p.epsilon,
            if p.stable { "stable" } else { "unstable" }
        ),
        delta: p.delta,
        epsilon: p.epsilon,
        stable: p.stable,
    };
    let mut points = vec![point(
        format!("λ = Lpp (ω = {w_lpp:.4} rad/s)"),
        &m.operating_point,
    )];
    for w in [0.5712, 0.6283] {
        let p = api::mathieu(&head_wave(w, 0.02, "")?, None)?.operating_point;
        points.push(point(format!("ω = {w} rad/s"), &p));
    }
    svg(figs, "fig18_ince_strutt", |a| {
        let rest = figures::title_strip(
            a,
            "Fig. 18 — Ince–Strutt chart, head sea, V = 0, H = λ/50, with the ship's points",
        )?;
        draw_ince_strutt(
            &rest,
            "damped Mathieu equation, ε against δ",
            &m.chart,
            &points,
            &Style::default(),
        )
    })?;
    Ok(())
}

/// Fig. 19: a pulse moment of two roll periods, head sea, zero speed.
fn fig_pulse(figs: &Path, _core: &Core, progress: Progress) -> Result<()> {
    progress("Fig. 19: pulse heeling moment");
    let mut roll = Vec::new();
    let mut lever = Vec::new();
    for (i, w) in [0.5712, 0.6283].into_iter().enumerate() {
        let sim = api::simulate(
            &head_wave(
                w,
                0.02,
                r#","duration_s":100,"heeling":{"shape":"pulse","pulse_roll_periods":2}"#,
            )?,
            None,
        )?;
        let name = format!("ω = {w} rad/s");
        roll.push(Curve {
            name: format!("roll, {name}"),
            points: after_onset(&sim, 100.0),
            colour: colour(i),
            kind: LineKind::Solid,
        });
        if i == 0 {
            let pts: Vec<(f64, f64)> = sim
                .series
                .t_s
                .iter()
                .zip(&sim.series.heeling_lever_m)
                .map(|(t, l)| (t - sim.t_moment_s, *l))
                .filter(|(t, _)| *t >= 0.0 && *t <= 100.0)
                .collect();
            lever.push(Curve {
                name: "heeling lever (both runs)".into(),
                points: pts,
                colour: colour(6),
                kind: LineKind::Solid,
            });
        }
    }
    let top = CurveChart {
        title: "Fig. 19 — response to a pulse heeling moment (2 roll periods), head sea, V = 0, H = λ/50".into(),
        x_desc: "time after the moment's onset t − t₀ (s)".into(),
        y_desc: "roll φ (deg)".into(),
        curves: roll,
        x_range: Some((0.0, 100.0)),
        y_range: None,
        legend: LegendAt::UpperRight,
    };
    let bottom = CurveChart {
        title: "heeling lever".into(),
        x_desc: "time after the moment's onset t − t₀ (s)".into(),
        y_desc: "lever l_h (m)".into(),
        curves: lever,
        x_range: Some((0.0, 100.0)),
        y_range: Some((-0.05, 0.65)),
        legend: LegendAt::UpperRight,
    };
    svg(figs, "fig19_pulse", |a| {
        let (t, b) = a.split_vertically(380);
        figures::draw_curves(&t, &top)?;
        figures::draw_curves(&b, &bottom)
    })?;
    Ok(())
}
/// Recompute the numbers of VALIDATION.md (the runs behind the table, without drawing the
/// figures, in memory: `dir` is not touched) and compare with `dir/VALIDATION.md`: `Ok(None)`
/// when equal, `Ok(Some(message))` naming the first differing line.
pub fn check(dir: &Path, progress: Progress) -> Result<Option<String>> {
    let new = validation_markdown(progress)?;
    let path = dir.join("VALIDATION.md");
    let old = std::fs::read_to_string(&path).map_err(io(&path.display().to_string()))?;
    Ok(compare(&old, &new, &path.display().to_string()))
}

/// `None` when the texts are equal, else a one-line message naming the first differing line.
pub fn compare(old: &str, new: &str, name: &str) -> Option<String> {
    if old == new {
        return None;
    }
    let (o, n): (Vec<&str>, Vec<&str>) = (old.lines().collect(), new.lines().collect());
    let i = (0..o.len().max(n.len()))
        .find(|&i| o.get(i) != n.get(i))
        .unwrap_or(0);
    let line = |l: Option<&&str>| l.map_or("(past the end)".to_string(), |l| format!("{l:?}"));
    Some(format!(
        "{name} differs from the regenerated numbers at line {}: regenerated {}, committed {}",
        i + 1,
        line(n.get(i)),
        line(o.get(i))
    ))
}
