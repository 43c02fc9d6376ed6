//! Every IS Code criterion on a box barge, by hand: the wall-sided GZ
//! GZ = sin φ (GM + ½ BM tan² φ) with its areas in closed form,
//! A(φ) = ∫₀^φ GZ = GM (1 − cos φ) + ½ BM (sec φ + cos φ − 2), exact for a box while the deck
//! edge is dry and the bilge wet; beyond that (the maximum of GZ, the deck-edge angle) an
//! exact 2-D calculation of the heeled rectangle written here (waterline by bisection on the
//! immersed area, centroid by the shoelace formula). The weather criterion's φ1 is computed
//! from the Code's formula and tables by hand, its areas by Simpson quadrature of the
//! wall-sided GZ and by the closed form. Runs natively and in `scripts/test-wasm.sh node`.

use heelwave::criteria::{evaluate, Comparison, OfficerInputs};
use heelwave::hull::{box_barge_file, MeshDensity};
use heelwave::ship::Ship;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

// Box 60 × 10 × 16 m at draught 7 m: the bilge emerges at atan(7/5) = 54.46°, the deck edge
// immerses later, so the wall-sided formula holds to 54.46° (beyond the 50° of area b).
const L: f64 = 60.0;
const B: f64 = 10.0;
const D: f64 = 16.0;
const T: f64 = 7.0;
const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn ship(kg: f64) -> Ship {
    let hull = box_barge_file(L, B, D, T, kg)
        .to_hull(MeshDensity::Coarse)
        .unwrap();
    Ship::new(
        hull,
        L * B * T * RHO,
        kg,
        L / 2.0,
        0.4 * B,
        0.25 * L,
        RHO,
        G,
    )
}

fn bm() -> f64 {
    B * B / (12.0 * T)
}

fn gm(kg: f64) -> f64 {
    T / 2.0 + bm() - kg
}

fn gz_ws(kg: f64, phi: f64) -> f64 {
    phi.sin() * (gm(kg) + 0.5 * bm() * phi.tan().powi(2))
}

/// ∫₀^φ GZ dφ in closed form (even in φ).
fn area_ws(kg: f64, phi: f64) -> f64 {
    let c = phi.cos();
    gm(kg) * (1.0 - c) + 0.5 * bm() * (1.0 / c + c - 2.0)
}

/// Composite Simpson on n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no root in [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The immersed part of the heeled rectangle section at waterline height c (Earth frame:
/// Y across, Z up; heel φ starboard down): its area and centroid Y.
fn immersed_section(phi: f64, c: f64) -> (f64, f64) {
    let (s, co) = phi.sin_cos();
    let to_earth = |y: f64, z: f64| (y * co + z * s, -y * s + z * co);
    let corners = [
        to_earth(-B / 2.0, 0.0),
        to_earth(B / 2.0, 0.0),
        to_earth(B / 2.0, D),
        to_earth(-B / 2.0, D),
    ];
    // Clip the polygon by Z ≤ c (Sutherland–Hodgman, one plane).
    let mut poly = Vec::new();
    for k in 0..4 {
        let (p, q) = (corners[k], corners[(k + 1) % 4]);
        let (ip, iq) = (p.1 <= c, q.1 <= c);
        if ip {
            poly.push(p);
        }
        if ip != iq {
            let t = (c - p.1) / (q.1 - p.1);
            poly.push((p.0 + t * (q.0 - p.0), c));
        }
    }
    let (mut a2, mut cy) = (0.0, 0.0);
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        let cr = p.0 * q.1 - q.0 * p.1;
        a2 += cr;
        cy += (p.0 + q.0) * cr;
    }
    (0.5 * a2, cy / (3.0 * a2))
}

/// Waterline height at heel φ for the displaced area B T.
fn waterline(phi: f64) -> f64 {
    bisect(|c| immersed_section(phi, c).0 - B * T, -2.0 * D, 2.0 * D)
}

/// Exact GZ of the box at any heel (the prismatic box does not trim).
fn gz_exact(kg: f64, phi: f64) -> f64 {
    let (_, yb) = immersed_section(phi, waterline(phi));
    yb - kg * phi.sin()
}

/// Exact deck-edge immersion angle (rad): the starboard deck edge reaches the waterline.
fn deck_edge_exact() -> f64 {
    bisect(
        |phi| {
            let (s, c) = phi.sin_cos();
            (-(B / 2.0) * s + D * c) - waterline(phi)
        },
        0.1,
        1.5,
    )
}

fn close(name: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{name}: heelwave {got:.8} vs by hand {want:.8} (tolerance {tol:e})"
    );
}

#[test]
fn the_exact_section_is_the_wall_sided_formula_while_it_holds() {
    // The hand model checks itself: the 2-D section and the closed forms agree below 54.46°.
    for deg in [5.0, 20.0, 40.0, 54.0] {
        let phi = f64::to_radians(deg);
        close(
            &format!("GZ {deg}°"),
            gz_exact(4.2, phi),
            gz_ws(4.2, phi),
            1e-9,
        );
    }
    close(
        "area to 40°",
        simpson(|p| gz_ws(4.2, p), 0.0, 40f64.to_radians(), 2000),
        area_ws(4.2, 40f64.to_radians()),
        1e-12,
    );
}

/// The weather-criterion case: 540 m² of side above the waterline (9 m freeboard over 60 m),
/// its centre 4.5 m up; Z to half the draught, 3.5 m.
fn weather_inputs() -> OfficerInputs {
    OfficerInputs {
        windage_area_m2: Some(540.0),
        windage_centroid_above_waterline_m: Some(4.5),
        sharp_bilge: true,
        second_generation: false,
        ..OfficerInputs::default()
    }
}

#[test]
fn general_criteria_of_the_box_barge_by_hand() {
    let kg = 4.2;
    let r = evaluate(&ship(kg), &weather_inputs()).unwrap();
    let d30 = 30f64.to_radians();
    let d40 = 40f64.to_radians();
    let g = &r.general;
    close("area 0-30", g.area_0_30_m_rad, area_ws(kg, d30), 1e-6);
    close("area 0-40", g.area_0_40_m_rad, area_ws(kg, d40), 1e-6);
    close(
        "area 30-40",
        g.area_30_40_m_rad,
        area_ws(kg, d40) - area_ws(kg, d30),
        1e-6,
    );
    close("GM0", g.gm0_m, gm(kg), 1e-9);
    // The maximum of GZ lies beyond the wall-sided range (this deep box stands on to large
    // heels): exact section, fine scan up to capsized.
    let (mut at, mut max) = (0.0, f64::NEG_INFINITY);
    for i in 0..=18000 {
        let phi = f64::to_radians(i as f64 * 0.01);
        let v = gz_exact(kg, phi);
        if v > max {
            (at, max) = (phi, v);
        }
    }
    eprintln!(
        "box barge KG {kg}: GM {:.4} m, areas {:.5} / {:.5} / {:.5} m·rad, GZmax {:.4} m at {:.2}° (hand {:.4} m at {:.2}°)",
        g.gm0_m,
        g.area_0_30_m_rad,
        g.area_0_40_m_rad,
        g.area_30_40_m_rad,
        g.gz_max_m,
        g.angle_of_max_gz_deg,
        max,
        at.to_degrees()
    );
    close("GZ max", g.gz_max_m, max, 2e-3);
    close(
        "angle of GZ max",
        g.angle_of_max_gz_deg,
        at.to_degrees(),
        0.5,
    );
    close("GZ beyond 30°", g.gz_beyond_30_m, max, 2e-3);
    close(
        "deck-edge immersion",
        r.deck_edge_immersion_deg.unwrap(),
        deck_edge_exact().to_degrees(),
        1e-3,
    );
    // Every verdict of 2.2 as the hand values say.
    let want = [
        area_ws(kg, d30) >= 0.055,
        area_ws(kg, d40) >= 0.090,
        area_ws(kg, d40) - area_ws(kg, d30) >= 0.030,
        max >= 0.20,
        at.to_degrees() >= 25.0,
        gm(kg) >= 0.15,
    ];
    for (row, w) in r.rows.iter().take(6).zip(want) {
        assert_eq!(row.pass, w, "{} {}", row.clause, row.quantity);
        assert_eq!(row.comparison, Comparison::AtLeast);
        close(
            &row.quantity,
            row.margin.unwrap(),
            row.value.unwrap() - row.required.unwrap(),
            1e-12,
        );
    }
    assert_eq!(r.rows[0].clause, "2.2.1");
    assert_eq!(r.rows[5].clause, "2.2.4");
}

/// The weather criterion by hand: lw1, φ0, φ1 (formula and tables), φ0 − φ1, the lw2
/// intercept, φ2 and the areas a and b.
struct Hand {
    lw1: f64,
    lw2: f64,
    phi0: f64,
    phi1: f64,
    cross: f64,
    phi2: f64,
    a: f64,
    b: f64,
}

fn weather_by_hand(kg: f64, area: f64, height: f64, phi_f: Option<f64>) -> Hand {
    let weight = L * B * T * RHO * G;
    let z = height + T / 2.0;
    let lw1 = 504.0 * area * z / weight;
    let lw2 = 1.5 * lw1;
    let phi0 = bisect(|p| gz_ws(kg, p) - lw1, 1e-9, 0.9);
    // φ1 = 109 k X1 X2 √(r s): B/d = 1.43 ≤ 2.4 so X1 = 1; CB = 1 ≥ 0.70 so X2 = 1; sharp
    // bilge k = 0.7; r = 0.73 + 0.6 (KG − d)/d; T = 2 C B/√GM with
    // C = 0.373 + 0.023 B/d − 0.043 L/100; s interpolated in the Code's table.
    let r = 0.73 + 0.6 * (kg - T) / T;
    let c = 0.373 + 0.023 * (B / T) - 0.043 * (L / 100.0);
    let period = 2.0 * c * B / gm(kg).sqrt();
    let s_table = [
        (6.0, 0.100),
        (7.0, 0.098),
        (8.0, 0.093),
        (12.0, 0.065),
        (14.0, 0.053),
        (16.0, 0.044),
        (18.0, 0.038),
        (20.0, 0.035),
    ];
    assert!((6.0..20.0).contains(&period), "period {period}");
    let k = s_table.iter().position(|&(t, _)| t > period).unwrap();
    let ((t0, s0), (t1, s1)) = (s_table[k - 1], s_table[k]);
    let s = s0 + (period - t0) / (t1 - t0) * (s1 - s0);
    let phi1 = (109.0 * 0.7 * (r * s).sqrt()).to_radians();
    let cross = bisect(|p| gz_ws(kg, p) - lw2, 1e-9, 0.9);
    let mut phi2 = 50f64.to_radians();
    if let Some(f) = phi_f {
        phi2 = phi2.min(f);
    }
    // GZ stays above lw2 to 50°, so there is no second intercept before φ2.
    assert!(gz_ws(kg, 50f64.to_radians()) > lw2);
    let rb = phi0 - phi1;
    // Own quadrature of lw2 − GZ (odd GZ to windward) and GZ − lw2.
    let a = simpson(|p| lw2 - p.signum() * gz_ws(kg, p.abs()), rb, cross, 4000);
    let b = if phi2 > cross {
        simpson(|p| gz_ws(kg, p) - lw2, cross, phi2, 4000)
    } else {
        0.0
    };
    // And the closed form, as a check on the quadrature.
    let a_closed = lw2 * (cross - rb) - (area_ws(kg, cross) - area_ws(kg, rb));
    let b_closed = area_ws(kg, phi2) - area_ws(kg, cross) - lw2 * (phi2 - cross);
    close("a: Simpson vs closed form", a, a_closed, 1e-10);
    if phi2 > cross {
        close("b: Simpson vs closed form", b, b_closed, 1e-10);
    }
    Hand {
        lw1,
        lw2,
        phi0,
        phi1,
        cross,
        phi2,
        a,
        b,
    }
}

fn check_weather(kg: f64, area: f64, height: f64, phi_f_deg: Option<f64>) -> bool {
    let inputs = OfficerInputs {
        windage_area_m2: Some(area),
        windage_centroid_above_waterline_m: Some(height),
        downflooding_angle_deg: phi_f_deg,
        ..weather_inputs()
    };
    let r = evaluate(&ship(kg), &inputs).unwrap();
    let w = r.weather.as_ref().unwrap();
    let h = weather_by_hand(kg, area, height, phi_f_deg.map(f64::to_radians));
    eprintln!(
        "box KG {kg}, A {area} m² at {height} m: lw1 {:.5} m, φ0 {:.3}°, φ1 {:.3}° (hand {:.3}°), T {:.3} s, a {:.5}, b {:.5} m·rad (hand {:.5}, {:.5})",
        w.lw1_m,
        w.phi0_deg.unwrap(),
        w.phi1_deg.unwrap(),
        h.phi1.to_degrees(),
        w.roll_period_s.unwrap(),
        w.area_a_m_rad.unwrap(),
        w.area_b_m_rad,
        h.a,
        h.b
    );
    close("lw1", w.lw1_m, h.lw1, 1e-12);
    close("lw2", w.lw2_m, h.lw2, 1e-12);
    close("φ0", w.phi0_deg.unwrap(), h.phi0.to_degrees(), 1e-5);
    close("φ1", w.phi1_deg.unwrap(), h.phi1.to_degrees(), 1e-9);
    close(
        "φ0 − φ1",
        w.roll_back_heel_deg.unwrap(),
        (h.phi0 - h.phi1).to_degrees(),
        1e-5,
    );
    close(
        "gust intercept",
        w.gust_intercept_deg.unwrap(),
        h.cross.to_degrees(),
        1e-5,
    );
    close("φ2", w.phi2_deg, h.phi2.to_degrees(), 1e-9);
    close("area a", w.area_a_m_rad.unwrap(), h.a, 1e-6);
    close("area b", w.area_b_m_rad, h.b, 1e-5);
    let heel = r.rows.iter().find(|r| r.clause == "2.3.1.2").unwrap();
    let energy = r.rows.iter().find(|r| r.clause == "2.3.1.4").unwrap();
    let limit = 16f64.min(0.8 * deck_edge_exact().to_degrees());
    assert_eq!(heel.pass, h.phi0.to_degrees() <= limit);
    close("φ0 limit", heel.required.unwrap(), limit, 1e-3);
    assert_eq!(energy.pass, h.b >= h.a);
    energy.pass && heel.pass
}

#[test]
fn weather_criterion_of_the_box_barge_by_hand() {
    // A stiff barge with its side windage passes...
    assert!(check_weather(4.2, 540.0, 4.5, None));
    // ...and with openings at 30° the reserve b shrinks but still holds, while openings at
    // 20° leave too little (b = 0.011 < a = 0.023 m·rad)...
    assert!(check_weather(4.2, 540.0, 4.5, Some(30.0)));
    assert!(!check_weather(4.2, 540.0, 4.5, Some(20.0)));
    // ...a large deck cargo's windage heels it further (within 16°) and, with openings at
    // 25°, leaves too little reserve...
    assert!(!check_weather(4.2, 1000.0, 6.0, Some(25.0)));
    // ...and a tender one with it heels past 16° and has no reserve at all.
    assert!(!check_weather(4.45, 1400.0, 9.0, Some(20.0)));
}

#[test]
fn downflooding_cuts_the_areas_and_its_rows_say_so() {
    let kg = 4.2;
    let inputs = OfficerInputs {
        downflooding_angle_deg: Some(35.0),
        ..weather_inputs()
    };
    let r = evaluate(&ship(kg), &inputs).unwrap();
    let f = 35f64.to_radians();
    close(
        "area to φf",
        r.general.area_0_40_m_rad,
        area_ws(kg, f),
        1e-6,
    );
    close(
        "area 30 to φf",
        r.general.area_30_40_m_rad,
        area_ws(kg, f) - area_ws(kg, 30f64.to_radians()),
        1e-6,
    );
    assert!(
        r.rows[1].quantity.contains("φf = 35.0°"),
        "{}",
        r.rows[1].quantity
    );
    // A free-surface moment raises KG by FSM/Δ: the same as loading KG higher.
    let fsm = 0.3 * L * B * T * RHO / 1000.0; // 0.3 m
    let r2 = evaluate(
        &ship(kg),
        &OfficerInputs {
            free_surface_moment_t_m: fsm,
            ..weather_inputs()
        },
    )
    .unwrap();
    close("KG fluid", r2.kg_fluid_m, kg + 0.3, 1e-12);
    close("GM fluid", r2.gm_fluid_m, gm(kg + 0.3), 1e-9);
    close(
        "area 0-30 with FSM",
        r2.general.area_0_30_m_rad,
        area_ws(kg + 0.3, 30f64.to_radians()),
        1e-6,
    );
}

#[test]
fn passengers_crowding_heel_is_the_weight_shift_intersection() {
    let kg = 4.2;
    let crowd = heelwave::criteria::is_code::Crowding {
        persons: 400.0,
        mass_per_person_kg: 75.0,
        transverse_shift_m: 3.0,
    };
    let r = evaluate(
        &ship(kg),
        &OfficerInputs {
            passenger_crowding: Some(crowd),
            second_generation: false,
            ..OfficerInputs::default()
        },
    )
    .unwrap();
    // tan φ (GM + ½ BM tan² φ) = w d/Δ, the wall-sided equilibrium.
    let wd = 400.0 * 75.0 * 3.0 / (L * B * T * RHO);
    let t = bisect(|t| 0.5 * bm() * t.powi(3) + gm(kg) * t - wd, 0.0, 2.0);
    let row = r.rows.iter().find(|r| r.clause == "3.1").unwrap();
    close(
        "crowding heel",
        row.value.unwrap(),
        t.atan().to_degrees(),
        1e-5,
    );
    assert_eq!(row.pass, t.atan().to_degrees() <= 10.0);
    assert_eq!(row.comparison, Comparison::AtMost);
}

#[test]
fn bad_officer_inputs_are_named_errors() {
    let s = ship(4.2);
    for (inputs, field) in [
        (
            OfficerInputs {
                downflooding_angle_deg: Some(120.0),
                ..OfficerInputs::default()
            },
            "criteria.downflooding_angle_deg",
        ),
        (
            OfficerInputs {
                windage_area_m2: Some(100.0),
                ..OfficerInputs::default()
            },
            "criteria.windage_area_m2",
        ),
        (
            OfficerInputs {
                free_surface_moment_t_m: -1.0,
                ..OfficerInputs::default()
            },
            "criteria.free_surface_moment_t_m",
        ),
        (
            OfficerInputs {
                free_surface_moment_t_m: 1e9,
                ..OfficerInputs::default()
            },
            "criteria.free_surface_moment_t_m",
        ),
    ] {
        let e = evaluate(&s, &inputs).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
}

#[test]
fn a_report_survives_json_and_a_wind_beyond_every_gz_has_no_heel() {
    let r = evaluate(&ship(4.2), &weather_inputs()).unwrap();
    // JSON out and back (serde_json reads floats to within an ulp).
    let text = serde_json::to_string(&r).unwrap();
    let back: heelwave::criteria::CriteriaReport = serde_json::from_str(&text).unwrap();
    assert_eq!(back.rows.len(), r.rows.len());
    assert_eq!(back.all_pass, r.all_pass);
    for (a, b) in back.rows.iter().zip(&r.rows) {
        assert_eq!(
            (&a.clause, &a.quantity, a.pass),
            (&b.clause, &b.quantity, b.pass)
        );
        close(&a.quantity, a.value.unwrap(), b.value.unwrap(), 1e-12);
    }
    // A tender curve (GZ = 0.1 sin φ) against a steady lever of 0.2 m: no heel where GZ meets
    // it, so φ0 and area a do not exist and both weather rows fail, saying why.
    let heel: Vec<f64> = (0..=90).map(|d| f64::to_radians(d as f64)).collect();
    let gz = heel.iter().map(|p| 0.1 * p.sin()).collect();
    let curve = heelwave::criteria::curve::RightingCurve::from_samples(heel, gz, 0.1, None, None);
    let weight = L * B * T * RHO * G;
    let inputs = heelwave::criteria::is_code::WeatherInputs {
        windage_area_m2: 0.2 * weight / (504.0 * 10.0),
        windage_centroid_above_waterline_m: 10.0 - T / 2.0,
        underwater_lateral_centre_depth_m: None,
        bilge_keel_area_m2: 0.0,
        sharp_bilge: true,
        downflooding: None,
        beam_m: B,
        draught_m: T,
        lwl_m: L,
        cb: 1.0,
        kg_m: 4.2,
        weight_n: weight,
    };
    let (w, rows) = heelwave::criteria::is_code::weather_criterion(&curve, &inputs);
    assert!((w.lw1_m - 0.2).abs() < 1e-12);
    assert!(w.phi0_deg.is_none() && w.area_a_m_rad.is_none());
    for row in &rows {
        assert!(!row.pass, "{}", row.clause);
        assert!(row.note.as_deref().unwrap().contains("exceeds every GZ"));
    }
    assert!(rows[0].value.is_none() && rows[1].required.is_none());
    let text = serde_json::to_string(&(&w, &rows)).unwrap();
    let back: (
        heelwave::criteria::is_code::WeatherCriterion,
        Vec<heelwave::criteria::CriterionRow>,
    ) = serde_json::from_str(&text).unwrap();
    assert!(back.0.phi0_deg.is_none() && back.1[0].value.is_none());
    assert_eq!(back.1[1].note, rows[1].note);
}

#[test]
fn a_ship_with_negative_gm_gets_failing_rows_not_a_panic() {
    // KG 5 m: GM = 4.69 − 5 = −0.31 m. No roll period, so no φ1 and no area a; the Level 1
    // ratios have no GM to divide by. Every verdict that needs them fails.
    let r = evaluate(
        &ship(5.0),
        &OfficerInputs {
            second_generation: true,
            ..weather_inputs()
        },
    )
    .unwrap();
    close("GM", r.gm_fluid_m, gm(5.0), 1e-9);
    assert!(!r.all_pass);
    let gm_row = r.rows.iter().find(|r| r.clause == "2.2.4").unwrap();
    assert!(!gm_row.pass);
    let w = r.weather.as_ref().unwrap();
    assert!(w.phi1_deg.is_none() && w.roll_period_s.is_none());
    let energy = r.rows.iter().find(|r| r.clause == "2.3.1.4").unwrap();
    assert!(!energy.pass && energy.required.is_none());
    let l1 = r.second_generation.as_ref().unwrap();
    assert!(l1.parametric_ratio_wave.is_none() && !l1.parametric_not_vulnerable);
}

/// The turning heel of 3.1 by hand: M_R = 0.200 (V0²/L_WL) Δ (KG − d/2) kN·m, its lever
/// M_R/(Δ g) constant over heel, the heel where the wall-sided GZ meets it. KG 4.2 m at
/// 8 m/s: Δ = 60·10·7·1.025 = 4305 t, M_R = 0.2·64/60·4305·0.7 = 642.88 kN·m, lever
/// 642.88/(4305·9.81) = 0.0152226 m, heel 1.78° (passes); KG 4.45 m at 12 m/s:
/// M_R = 0.2·144/60·4305·0.95 = 1963.08 kN·m, lever 0.0464832 m, heel above 10° (fails).
#[test]
fn turning_heel_is_the_code_moment_on_the_wall_sided_curve() {
    for (kg, v0, moment_hand, lever_hand, passes) in [
        (4.2, 8.0, 642.88, 0.0152226, true),
        (4.45, 12.0, 1963.08, 0.0464832, false),
    ] {
        let r = evaluate(
            &ship(kg),
            &OfficerInputs {
                passenger_ship: true,
                service_speed_m_s: Some(v0),
                second_generation: false,
                ..OfficerInputs::default()
            },
        )
        .unwrap();
        let t = r.turning.as_ref().expect("a passenger ship with a speed");
        close("L_WL", t.lwl_m, L, 1e-6);
        close("M_R", t.moment_kn_m, moment_hand, 0.01);
        close("lever", t.lever_m, lever_hand, 1e-6);
        let phi = bisect(|p| gz_ws(kg, p) - lever_hand, 1e-6, 1.0);
        let row = r.rows.iter().find(|r| r.quantity.contains("turn")).unwrap();
        assert_eq!(row.clause, "3.1");
        close("turning heel", row.value.unwrap(), phi.to_degrees(), 2e-3);
        assert_eq!(row.pass, passes, "{row:?}");
        assert!(
            row.note.as_deref().unwrap().contains("secondary sources"),
            "{row:?}"
        );
    }
    // Without the service speed it is not evaluated, and a note says what to give.
    let r = evaluate(
        &ship(4.2),
        &OfficerInputs {
            passenger_ship: true,
            second_generation: false,
            ..OfficerInputs::default()
        },
    )
    .unwrap();
    assert!(r.turning.is_none());
    assert!(
        r.notes.iter().any(|n| n.contains("service_speed_m_s")),
        "{:?}",
        r.notes
    );
}
