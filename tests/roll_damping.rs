//! Roll damping from the hull form (Ikeda's component method, `roll_damping`):
//! - component by component against an independent implementation of the same method, the
//!   PyPI package `rolldecay-estimators` 0.6.0, on the hull forms committed in
//!   `tests/data/ikeda/` (written by `dump_forms` below, computed by
//!   `scripts/ikeda_rolldecay.py`; the main test reads the committed results, no Python);
//! - a box with bilge keels against the ITTC procedure's bilge-keel formulas worked by hand;
//! - the default: a hull from dimensions gets a nonzero, cited damping in `simulate`; given
//!   values and the hull file's keep their precedence; zero by choice warns.

use heelwave::roll_damping::{self, BilgeKeels, HullForm, HullSection, Water};
use heelwave::scenario::Scenario;
use serde_json::{json, Value};
use std::f64::consts::PI;

const DATA: &str = "tests/data/ikeda/rolldecay_estimators.json";
const FORMS: &str = "tests/data/ikeda/forms.json";

/// The three hulls of the comparison: DTMB 5415 as built in, the parametric form (CM 0.98)
/// and the cargo form from dimensions (120 × 20 × 7 m, CB 0.7, KG 5 m: issue 26's ship).
fn scenarios() -> Vec<(&'static str, Scenario)> {
    let dims = |form: &str, cm: &str| {
        Scenario::from_json(&format!(
            r#"{{"hull":"dimensions","hull_spec":{{"lpp_m":120,"beam_m":20,"draft_m":7,"depth_m":12,
                "block_coefficient":0.7{cm},"form":"{form}"}},
                "loading":{{"kg_m":5}}}}"#
        ))
        .unwrap()
    };
    vec![
        ("dtmb5415", Scenario::default()),
        (
            "parametric",
            dims("parametric", r#","midship_coefficient":0.98"#),
        ),
        // The cargo parent keeps its own CM (0.99).
        ("cargo", dims("cargo", "")),
    ]
}

fn form_json(f: &HullForm, kg: f64) -> Value {
    json!({
        "lpp_m": f.lpp, "beam_m": f.beam, "draft_m": f.draft, "cb": f.cb, "cm": f.cm,
        "volume_m3": f.volume, "wetted_area_m2": f.wetted_area, "og_m": f.og, "kg_m": kg,
        "sections": f.sections.iter().map(|s| json!([s.dx, s.beam, s.draft, s.area])).collect::<Vec<_>>(),
    })
}

fn form_of(v: &Value) -> HullForm {
    let n = |k: &str| v[k].as_f64().unwrap();
    HullForm {
        lpp: n("lpp_m"),
        beam: n("beam_m"),
        draft: n("draft_m"),
        cb: n("cb"),
        cm: n("cm"),
        volume: n("volume_m3"),
        wetted_area: n("wetted_area_m2"),
        og: n("og_m"),
        sections: v["sections"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                let s = s.as_array().unwrap();
                let g = |i: usize| s[i].as_f64().unwrap();
                HullSection {
                    dx: g(0),
                    beam: g(1),
                    draft: g(2),
                    area: g(3),
                }
            })
            .collect(),
    }
}

/// Writes `tests/data/ikeda/forms.json`, the forms the Python script reads (run by hand:
/// `cargo test --profile ci --test roll_damping -- --ignored dump_forms`).
#[test]
#[ignore]
fn dump_forms() {
    let mut out = serde_json::Map::new();
    for (name, s) in scenarios() {
        let inputs = heelwave::resolve::resolve(&s, None).unwrap();
        let form = roll_damping::hull_form(&inputs.ship).unwrap();
        out.insert(name.into(), form_json(&form, inputs.ship.kg));
    }
    std::fs::create_dir_all("tests/data/ikeda").unwrap();
    std::fs::write(FORMS, serde_json::to_string_pretty(&out).unwrap()).unwrap();
}

/// Each component against `rolldecay-estimators` at three frequencies and two speeds, within
/// 10 % where both implement the same formula; where 0.6.0 departs from the procedure the
/// reason is stated and the check is on the formula the two share.
#[test]
fn components_match_rolldecay_estimators() {
    let text = std::fs::read_to_string(DATA).unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 3 * 3 * 2, "three hulls × three ω × two U");
    let mut worst: std::collections::BTreeMap<&str, f64> = Default::default();
    for c in cases {
        let form = form_of(&data["forms"][c["hull"].as_str().unwrap()]);
        let (w, phi, u) = (
            c["omega_rad_s"].as_f64().unwrap(),
            c["phi_a_rad"].as_f64().unwrap(),
            c["speed_m_s"].as_f64().unwrap(),
        );
        let water = Water {
            rho: data["rho"].as_f64().unwrap(),
            g: data["g"].as_f64().unwrap(),
            nu: data["nu"].as_f64().unwrap(),
        };
        let k = &c["keels"];
        let keels = BilgeKeels {
            length_m: k["length_m"].as_f64().unwrap(),
            breadth_m: k["breadth_m"].as_f64().unwrap(),
            distance_from_roll_axis_m: None,
        };
        let ours = roll_damping::components(&form, Some(&keels), &water, w, phi, u);
        let r = &c["rolldecay"];
        let get = |key: &str| r[key].as_f64().unwrap();
        let mut check = |name: &'static str, a: f64, b: f64, tol: f64| {
            let rel = (a - b).abs() / b.abs().max(1e-300);
            let e = worst.entry(name).or_insert(0.0);
            *e = e.max(rel);
            assert!(
                rel <= tol,
                "{name} {} ω {w} U {u}: heelwave {a:.6e}, rolldecay-estimators {b:.6e} ({:.1} %)",
                c["hull"],
                100.0 * rel
            );
        };
        // Friction: the same formula (Kato with Ikeda's turbulent factor, Tamiya's speed
        // factor) on the same wetted surface.
        check("friction", ours.friction, get("B_F"), 0.10);
        // Wave: the same B̂_W0 regression and the same speed factor.
        check("wave", ours.wave, get("B_W"), 0.10);
        // Eddy: rolldecay-estimators 0.6.0's sectional eddy differs from the procedure in
        // three places (ψ2 = ½ arccos(a1(1+a3))/(4a3) instead of ½ arccos(a1(1+a3)/(4a3));
        // r_max with sin ψ, cos ψ where the Lewis map has sin 3ψ, cos 3ψ; √(A²B²) for √(A²+B²)),
        // so the comparison is on the speed reduction both apply to their own B_E0:
        let ours_factor = roll_damping::eddy_speed_factor(w, u, form.lpp);
        check(
            "eddy speed factor",
            ours_factor,
            get("B_E") / get("B_E0"),
            1e-9,
        );
        // Lift: 0.6.0 takes κ from Journée's fit 106(CM − 0.91)² − 700(CM − 0.91)³ where the
        // procedure has Ikeda's steps (0, 0.1, 0.3); with the same κ the formula is the same.
        if u > 0.0 {
            let kappa = |cm: f64| 106.0 * (cm - 0.91f64).powi(2) - 700.0 * (cm - 0.91f64).powi(3);
            let kn_ours = 2.0 * PI * form.draft / form.lpp
                + roll_damping::lift_kappa(form.cm) * (4.1 * form.beam / form.lpp - 0.045);
            let kn_theirs = 2.0 * PI * form.draft / form.lpp
                + kappa(form.cm) * (4.1 * form.beam / form.lpp - 0.045);
            check("lift", ours.lift * kn_theirs / kn_ours, get("B_L"), 0.10);
        } else {
            assert_eq!(ours.lift, 0.0);
        }
        // Bilge keels' normal force: 0.6.0 has f where the procedure's velocity squared
        // gives f² (f = 1 + 0.3 e^(−160(1−σ)): 1.000 to 1.01 on these forms' midships).
        let f = roll_damping::keel_velocity_factor(form.cm);
        check(
            "bilge keel normal",
            ours.bilge_keel_normal / f,
            get("B_BKN"),
            0.10,
        );
        // Reported, not bounded (the reasons above for the eddy; for the keels' hull
        // pressure 0.6.0 writes A with m7³ for m7², B with m2²/(3(H0 − 0.215/m1)) for
        // m4³/(3(H0 − 0.215 m1)), and leaves out f²).
        eprintln!(
            "{} ω {w} U {u}: eddy heelwave/rolldecay {:.3}, keels' hull pressure {:.3}",
            c["hull"],
            ours.eddy / get("B_E"),
            ours.bilge_keel_hull_pressure / get("B_BKH")
        );
    }
    eprintln!("largest relative differences: {worst:?}");
}

/// The procedure's bilge-keel formulas worked by hand on a box section: B = 20 m, d = 7 m,
/// square bilge (σ = 1, R = 0), G at the waterline (OG = 0), keels 40 m × 0.4 m at r_b
/// given as 12 m, ω = 0.5 rad/s, φa = 0.2 rad.
#[test]
fn box_with_bilge_keels_by_hand() {
    let form = HullForm {
        lpp: 100.0,
        beam: 20.0,
        draft: 7.0,
        cb: 1.0,
        cm: 1.0,
        volume: 14_000.0,
        wetted_area: 100.0 * (20.0 + 14.0),
        og: 0.0,
        sections: vec![],
    };
    let keels = BilgeKeels {
        length_m: 40.0,
        breadth_m: 0.4,
        distance_from_roll_axis_m: Some(12.0),
    };
    let water = Water {
        rho: 1025.0,
        g: 9.81,
        nu: 1.1883e-6,
    };
    let (w, phi) = (0.5, 0.2);
    // f = 1 + 0.3 e^0 = 1.3 (σ = 1), f² = 1.69.
    assert_eq!(roll_damping::keel_velocity_factor(1.0), 1.3);
    // C_D = 22.5 × 0.4/(π × 12 × 0.2 × 1.3) + 2.4 = 9/9.80177 + 2.4 = 3.31820.
    let cd = 22.5 * 0.4 / (PI * 12.0 * 0.2 * 1.3) + 2.4;
    assert!((cd - 3.318_20).abs() < 1e-5);
    // B_BKN = (8/3π) ρ r³ ω φa b f² C_D L = 0.848826 × 1025 × 1728 × 0.1 × 0.4 × 1.69 × 3.31819 × 40.
    let bkn = 8.0 / (3.0 * PI) * 1025.0 * 1728.0 * 0.5 * 0.2 * 0.4 * 1.69 * cd * 40.0;
    let got = roll_damping::bilge_keel_normal(&form, &keels, &water, w, phi);
    assert!((got / bkn - 1.0).abs() < 1e-12, "{got} against {bkn}");
    assert!((bkn / 1.348_95e7 - 1.0).abs() < 1e-5, "{bkn}");
    // Hull pressure, R = 0: m1 = 0, m2 = 0, m3 = 1, m4 = H0 = 10/7; S0 = 0.3π × 1.3 × 12 × 0.2
    // + 1.95 × 0.4 = 2.94053 + 0.78 = 3.72053 > 0.25π R = 0, so m7 = S0/d = 0.531504,
    // m8 = m7; A = (m3 + m4) m8 − m7² = 2.428571 × 0.531504 − 0.282497 = 1.008299;
    // B = m4³/(3 H0) + (1)(2)/(6) = H0²/3 + 1/3 = 0.680272 + 0.333333 = 1.013605.
    let p = roll_damping::keel_pressure(&form, &keels, phi);
    let s0 = 0.3 * PI * 1.3 * 12.0 * 0.2 + 1.95 * 0.4;
    assert!((p.s0 - s0).abs() < 1e-12 && (s0 - 3.720_53).abs() < 1e-5);
    let m7 = s0 / 7.0;
    let a = (1.0 + 10.0 / 7.0) * m7 - m7 * m7;
    assert!(
        (p.a - a).abs() < 1e-12 && (a - 1.008_299).abs() < 1e-5,
        "{}",
        p.a
    );
    let b = (10.0f64 / 7.0).powi(2) / 3.0 + 1.0 / 3.0;
    assert!(
        (p.b - b).abs() < 1e-12 && (b - 1.013_605).abs() < 1e-5,
        "{}",
        p.b
    );
    // C_p⁻ = −22.5 × 0.4/(π × 1.3 × 12 × 0.2) − 1.2 = −2.11820; C_p⁺ = 1.2;
    // I = −A C_p⁻ + B C_p⁺ = 2.135782 + 1.216327 = 3.352108.
    let cpm = -22.5 * 0.4 / (PI * 1.3 * 12.0 * 0.2) - 1.2;
    assert!((p.cp_minus - cpm).abs() < 1e-12 && (cpm + 2.118_20).abs() < 1e-5);
    let i = -a * cpm + b * 1.2;
    assert!((i - 3.352_108).abs() < 1e-5);
    // B_BKH = (4/3π) ρ r² ω φa d² f² I L.
    let bkh = 4.0 / (3.0 * PI) * 1025.0 * 144.0 * 0.5 * 0.2 * 49.0 * 1.69 * i * 40.0;
    assert!((bkh / 6.955_62e7 - 1.0).abs() < 1e-5, "{bkh}");
    let got = roll_damping::bilge_keel_hull_pressure(&form, &keels, &water, w, phi);
    assert!((got / bkh - 1.0).abs() < 1e-12, "{got} against {bkh}");
    // The keels' position by the procedure when not given: R = 0 (square bilge), so r_b =
    // d √(H0² + (1 − OG/d)²) = √(10² + 7²) = 12.2066 m, the bilge corner.
    let corner = BilgeKeels {
        distance_from_roll_axis_m: None,
        ..keels
    };
    let r = (100.0f64 + 49.0).sqrt();
    let by_hand = 8.0 / (3.0 * PI)
        * 1025.0
        * r.powi(3)
        * 0.5
        * 0.2
        * 0.4
        * 1.69
        * (22.5 * 0.4 / (PI * r * 0.2 * 1.3) + 2.4)
        * 40.0;
    let got = roll_damping::bilge_keel_normal(&form, &corner, &water, w, phi);
    assert!((got / by_hand - 1.0).abs() < 1e-12);
}

fn run(json: &str) -> heelwave::outputs::SimulationOut {
    let s = Scenario::from_json(json).unwrap();
    heelwave::api::simulate(&s, None).unwrap()
}

/// Issue 26's ship from dimensions now rolls damped: the output's `damping` says Ikeda, with
/// its components, and a note says so; the roll at the end is smaller than at the start.
#[test]
fn a_hull_from_dimensions_gets_ikeda_damping() {
    let base = r#"{"hull":"dimensions","hull_spec":{"lpp_m":120,"beam_m":20,"draft_m":7,"depth_m":12,
        "block_coefficient":0.7,"midship_coefficient":0.98,"form":"parametric"},
        "loading":{"kg_m":5},"hydrodynamics":"none","heeling":{"lever_m":0.1},"duration_s":200"#;
    let out = run(&format!("{base}}}"));
    let d = out.damping.as_ref().expect("damping in the output");
    assert_eq!(d.source, roll_damping::Source::Ikeda);
    assert!(d.alpha_per_s > 0.0 && d.beta_per_rad > 0.0, "{d:?}");
    let e = d.ikeda.as_ref().unwrap();
    assert!(e.components.eddy > 0.0 && e.components.friction > 0.0 && e.components.wave > 0.0);
    assert!(out.notes.iter().any(|n| n.contains("ITTC 7.5-02-07-04.5")));
    // Damped: the roll decays towards the static angle instead of swinging 0 → 2× static.
    assert!(out.mean_roll_deg > 0.0);
    let roll = &out.series.roll_deg;
    let tail = &roll[roll.len() * 3 / 4..];
    let swing = tail.iter().cloned().fold(f64::MIN, f64::max)
        - tail.iter().cloned().fold(f64::MAX, f64::min);
    assert!(
        swing < 0.5 * out.max_roll_deg,
        "swing {swing}° of {}°",
        out.max_roll_deg
    );

    // Given values win, each for itself.
    let given = run(&format!(r#"{base},"damping":{{"alpha_per_s":0.02}}}}"#));
    let g = given.damping.unwrap();
    assert_eq!(g.alpha_per_s, 0.02);
    assert_eq!(g.beta_per_rad, d.beta_per_rad);
    assert_eq!(g.source, roll_damping::Source::Mixed);
    // Bilge keels add damping.
    let keeled = run(&format!(
        r#"{base},"bilge_keels":{{"length_m":36,"breadth_m":0.4}}}}"#
    ));
    let k = keeled.damping.unwrap();
    assert!(k.beta_per_rad > d.beta_per_rad, "{k:?}");
    assert!(k.ikeda.unwrap().components.bilge_keel_normal > 0.0);
}

/// The built-in DTMB 5415 keeps its hull file's α and β, and its outputs carry no `damping`.
#[test]
fn the_hull_file_keeps_its_damping() {
    let s = Scenario::default();
    let inputs = heelwave::resolve::resolve(&s, None).unwrap();
    let d = inputs.damping();
    assert_eq!(d.source, roll_damping::Source::HullFile);
    assert_eq!((d.alpha_per_s, d.beta_per_rad), (0.0085, 0.1237));
    assert!(d.ikeda.is_none());
}

/// The criteria's bilge-keel area comes from `bilge_keels` (2 × length × breadth); the old
/// field alone still works; the two contradicting is refused.
#[test]
fn bilge_keel_area_has_one_source() {
    let with =
        |extra: &str| Scenario::from_json(&format!(r#"{{"hull":"dtmb5415"{extra}}}"#)).unwrap();
    let i = heelwave::resolve::resolve(
        &with(r#","bilge_keels":{"length_m":40,"breadth_m":0.5}"#),
        None,
    )
    .unwrap();
    assert_eq!(i.officer.bilge_keel_area_m2, 40.0);
    let i = heelwave::resolve::resolve(&with(r#","criteria":{"bilge_keel_area_m2":30}"#), None)
        .unwrap();
    assert_eq!(i.officer.bilge_keel_area_m2, 30.0);
    let e = heelwave::resolve::resolve(
        &with(r#","bilge_keels":{"length_m":40,"breadth_m":0.5},"criteria":{"bilge_keel_area_m2":30}"#),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("bilge_keels"), "{e}");
}
