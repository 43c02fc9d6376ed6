//! One set of angles across every command (issue 26) over a family of odd GZ curves: a
//! ship with GZ negative from upright that lolls, one with GM 0.005 m whose GZ dips below
//! zero and is positive again (a second range), one with GM −0.88 m that does not float
//! upright, and one whose deck edge immerses before 10°. `gz`, `heeling`, `criteria` and
//! `simulate` must give the same vanishing angle, the same angle of loll, a static angle
//! of at most 90° (or none), and `simulate` must capsize exactly when the energy balance of
//! `heeling` says so, at the end of the positive range that holds the static angle.
//! Depends on: `heelwave::api`, `heelwave::scenario`.

use heelwave::api;
use heelwave::requests::GzRequest;
use heelwave::scenario::Scenario;
use serde_json::{json, Value};

/// A prismatic 60 m hull of one section (y, z half-breadths) as a sections file: a wall
/// side to 4.3 m, tumblehome to 4.2 m half-breadth at 5.2 m, flare out to 6 m from 6 m up.
/// At the 4 m draught GZ first rises, falls below zero as the tumblehome immerses, and
/// rises again as the flare does.
fn odd_hull() -> String {
    let pts = json!([
        [0, 0],
        [5, 0],
        [5, 4.3],
        [4.2, 5.2],
        [4.2, 6],
        [6, 7],
        [6, 9]
    ]);
    json!({
        "format": "heelwave-hull/1", "name": "tumblehome and flare", "source": "tests/odd_gz.rs",
        "lpp_m": 60,
        "particulars": {"kg_m": 4.0, "lcg_m": 30, "kxx_m": 4, "kyy_m": 15, "density_kg_m3": 1025.0},
        "sections": [{"x_m": 0, "points": pts}, {"x_m": 60, "points": pts}]
    })
    .to_string()
}

fn scenario(v: Value) -> Scenario {
    Scenario::from_json(&v.to_string()).unwrap()
}

struct Angles {
    gz_vanishing: Option<f64>,
    loll: Option<f64>,
    notes: Vec<String>,
}

/// The angles `gz`, `heeling` and `criteria` report, checked to agree.
fn angles(what: &str, s: &Scenario) -> Angles {
    let gz = api::gz(s, &GzRequest::default(), None).unwrap();
    let c = api::criteria(s, false, None).unwrap();
    assert_eq!(
        gz.vanishing_angle_deg, c.report.vanishing_angle_deg,
        "{what}: gz and criteria"
    );
    if let Ok(h) = api::heeling(s, None) {
        assert_eq!(
            gz.vanishing_angle_deg, h.vanishing_angle_deg,
            "{what}: heeling"
        );
        for a in [h.heeling.static_angle_deg, h.heeling.dynamic_angle_deg]
            .into_iter()
            .flatten()
        {
            assert!(
                a.abs() <= 90.0,
                "{what}: an angle of {a}° for a ship that floats"
            );
        }
    }
    // GZ is positive just inside the vanishing angle and negative just beyond, on the
    // curve `gz` shows.
    let at = |deg: f64| {
        let i = gz.heel_deg.iter().position(|h| *h >= deg).unwrap();
        let (h0, h1) = (gz.heel_deg[i - 1], gz.heel_deg[i]);
        gz.gz_m[i - 1] + (gz.gz_m[i] - gz.gz_m[i - 1]) * (deg - h0) / (h1 - h0)
    };
    if let Some(v) = gz.vanishing_angle_deg.filter(|v| *v < 86.0) {
        assert!(
            at(v - 2.0) > 0.0 && at(v + 2.0) < 0.0,
            "{what}: vanishing {v}°"
        );
    }
    if let Some(l) = gz.angle_of_loll_deg {
        assert!(at(l - 2.0) < 0.0 && at(l + 2.0) > 0.0, "{what}: loll {l}°");
    }
    for n in &gz.notes {
        assert!(
            c.report.notes.contains(n),
            "{what}: criteria lacks the note {n}"
        );
    }
    Angles {
        gz_vanishing: gz.vanishing_angle_deg,
        loll: gz.angle_of_loll_deg,
        notes: gz.notes,
    }
}

#[test]
fn gz_negative_from_upright_lolls_and_says_so() {
    // KM 4.083 m: KG 4.5 m gives GM −0.417 m, the angle of loll near 32.7°.
    let base = json!({"hull": odd_hull(), "loading": {"draft_m": 4.0, "kg_m": 4.5},
                      "heeling": {"lever_m": 0.05}});
    let s = scenario(base.clone());
    let a = angles("loll", &s);
    let loll = a.loll.expect("an angle of loll");
    assert!((25.0..40.0).contains(&loll), "loll {loll}°");
    assert!(a.gz_vanishing.unwrap() > loll);
    assert!(a.notes.iter().any(|n| n.contains("lolls")), "{:?}", a.notes);
    // A lever beyond the loll: its static angle lies in the range from the loll.
    let h = api::heeling(&s, None).unwrap();
    let st = h.heeling.static_angle_deg.unwrap();
    assert!(st > loll && st < a.gz_vanishing.unwrap(), "static {st}°");
    // Sizing a lever for a dynamic angle from upright is refused in words.
    let mut t = base.clone();
    t["heeling"] = json!({"target_dynamic_angle_deg": 20});
    let e = api::heeling(&scenario(t), None).unwrap_err().to_string();
    assert!(e.contains("heeling.lever_m") && e.contains("loll"), "{e}");
    // The time domain refuses an unstable upright ship, in words.
    let e = api::simulate(&s, None).unwrap_err().to_string();
    assert!(e.contains("unstable upright"), "{e}");
}

#[test]
fn a_dip_below_zero_is_rolled_through_not_capsized_at() {
    // KG 4.078 m: GM 0.005 m; GZ positive to about 5°, negative to about 27°, then positive.
    let v = json!({"hull": odd_hull(), "loading": {"draft_m": 4.0, "kg_m": 4.078},
                   "heeling": {"lever_m": 0.1}, "wave": null, "duration_s": 60,
                   "hydrodynamics": "none",
                   "damping": {"alpha_per_s": 0, "beta_per_rad": 0}});
    let s = scenario(v.clone());
    let a = angles("dip", &s);
    let van = a.gz_vanishing.unwrap();
    assert!(van < 10.0, "the first positive range ends at {van}°");
    assert!(
        a.notes.iter().any(|n| n.contains("positive again")),
        "{:?}",
        a.notes
    );
    let h = api::heeling(&s, None).unwrap();
    let st = h.heeling.static_angle_deg.unwrap();
    let dynamic = h.heeling.dynamic_angle_deg.unwrap();
    assert!(
        st > van && dynamic > st && dynamic < 90.0,
        "{st}° {dynamic}°"
    );
    assert!(
        h.notes.iter().any(|n| n.contains("beyond the dip")),
        "{:?}",
        h.notes
    );
    // The run rolls through the dip to the energy balance's angle and does not capsize
    // (before, it capsized at the first vanishing angle).
    let sim = api::simulate(&s, None).unwrap();
    assert!(!sim.capsized, "capsized at {}°", sim.capsize_angle_deg);
    assert!(sim.capsize_angle_deg > dynamic);
    let d = sim.dynamic_angle_deg.unwrap();
    assert!(
        (d - dynamic).abs() < 1.0,
        "run {d}° vs energy balance {dynamic}°"
    );
    assert!(
        !sim.angle_limits
            .summary
            .contains("passes the angle of vanishing"),
        "{}",
        sim.angle_limits.summary
    );
    // A lever with no equilibrium capsizes the ship, and the sentence says so.
    let mut big = v;
    big["heeling"]["lever_m"] = json!(2.0);
    let sim = api::simulate(&scenario(big), None).unwrap();
    assert!(sim.capsized);
    assert!(
        sim.angle_limits.summary.starts_with("the ship capsized")
            && !sim.angle_limits.summary.contains("stays below"),
        "{}",
        sim.angle_limits.summary
    );
}

#[test]
fn a_ship_that_does_not_float_upright_shows_no_static_angle() {
    // Issue 26: GM −0.88 m showed "static angle 178.87°".
    let v = json!({"hull": "dimensions",
                   "hull_spec": {"lpp_m": 120, "beam_m": 20, "draft_m": 7, "depth_m": 10,
                                 "block_coefficient": 0.7, "midship_coefficient": 0.98},
                   "loading": {"kg_m": 8.02}, "heeling": {"lever_m": 0.1}});
    let s = scenario(v);
    let a = angles("GM -0.88", &s);
    assert_eq!(a.loll, None);
    assert!(
        a.notes.iter().any(|n| n.contains("does not float upright")),
        "{:?}",
        a.notes
    );
    let h = api::heeling(&s, None).unwrap();
    assert_eq!(h.heeling.static_angle_deg, None);
}

#[test]
fn deck_edge_immersing_before_ten_degrees() {
    // 0.6 m of freeboard on 10 m of half-breadth: the deck edge immerses near 3.4°.
    let v = json!({"hull": "dimensions",
                   "hull_spec": {"lpp_m": 120, "beam_m": 20, "draft_m": 7, "depth_m": 7.6,
                                 "block_coefficient": 0.7, "midship_coefficient": 0.98},
                   "loading": {"kg_m": 6.0}, "heeling": {"lever_m": 0.05},
                   "damping": {"alpha_per_s": 0, "beta_per_rad": 0}, "duration_s": 40});
    let s = scenario(v);
    let a = angles("low freeboard", &s);
    let gz = api::gz(&s, &GzRequest::default(), None).unwrap();
    assert!(gz.deck_edge_immersion_deg.unwrap() < 10.0);
    let sim = api::simulate(&s, None).unwrap();
    assert_eq!(
        sim.angle_limits.vanishing_angle_deg, a.gz_vanishing,
        "one vanishing angle in simulate"
    );
    assert!(!sim.capsized);
    assert!(sim.angle_limits.reached.contains(&"deck_edge".to_string()));
}
