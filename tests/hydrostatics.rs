//! Hydrostatics, GZ and the heeling lever against exact answers (box barge, Wigley hull,
//! wall-sided formula, Archimedes) and against the paper's DTMB 5415 numbers. The same tests
//! run natively (`cargo test`) and compiled to WebAssembly in Node (`scripts/test-wasm.sh node`).

use heelwave::hull::{builtin_file, builtin_hull, MeshDensity};
use heelwave::hydrostatics::{
    balance_at_heel, equilibrium, heeling, hydrostatics, stability, LeverSpec,
};
use heelwave::pressure::{immersed, pressure_loads, Pose, StillWater, Workspace};
use heelwave::scenario::Scenario;
use heelwave::ship::Ship;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn box_ship() -> Ship {
    // Box 100 × 20 × 10 m at draft 4 m, KG 5 m (hulls/box_barge.hull.json).
    let hull = builtin_hull("box_barge", MeshDensity::Coarse).unwrap();
    Ship::new(
        hull,
        100.0 * 20.0 * 4.0 * 1025.0,
        5.0,
        50.0,
        8.0,
        25.0,
        1025.0,
        9.81,
    )
}

fn dtmb(density: MeshDensity) -> Ship {
    let hull = builtin_hull("dtmb5415", density).unwrap();
    Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn box_barge_hydrostatics_are_exact() {
    let (_, t) = hydrostatics(&box_ship()).unwrap();
    let (b, d) = (20.0, 4.0);
    let bmt = b * b / (12.0 * d);
    for (name, got, want) in [
        ("volume", t.volume_m3, 8000.0),
        ("draft", t.draft_m, d),
        ("KB", t.kb_m, d / 2.0),
        ("BMt", t.bmt_m, bmt),
        ("KMt", t.kmt_m, d / 2.0 + bmt),
        ("GMt", t.gmt_m, d / 2.0 + bmt - 5.0),
        ("BML", t.bml_m, 100.0f64.powi(2) / (12.0 * d)),
        ("Awp", t.waterplane_area_m2, 2000.0),
        ("LCB", t.lcb_m, 50.0),
        ("LCF", t.lcf_m, 50.0),
        (
            "wetted area",
            t.wetted_area_m2,
            100.0 * 20.0 + 2.0 * 100.0 * 4.0 + 2.0 * 20.0 * 4.0,
        ),
        ("midship area", t.midship_area_m2, 80.0),
        ("CB", t.cb, 1.0),
    ] {
        assert!(rel(got, want) < 1e-9, "{name}: {got} vs {want}");
    }
    assert!(t.trim_deg.abs() < 1e-9 && t.heel_deg.abs() < 1e-9);
}

#[test]
fn box_barge_gz_is_the_wall_sided_formula_until_the_bilge_emerges() {
    // Wall-sided: GZ = sin φ (GM + ½ BM tan² φ), exact for a box while the deck edge stays
    // dry (tan φ < (D − T)/(B/2) = 0.6) and the bilge wet (tan φ < T/(B/2) = 0.4: 21.8°).
    let ship = box_ship();
    let st = stability(&ship).unwrap();
    let (gm, bm) = (2.0 + 400.0 / 48.0 - 5.0, 400.0 / 48.0);
    let mut ws = Workspace::default();
    for deg in [1.0, 5.0, 10.0, 15.0, 20.0, 21.5] {
        let spline_ok = deg <= 20.0; // the 1° spline smooths the kink at 21.8° (bilge out)
        let phi = f64::to_radians(deg);
        let (_, gz) = balance_at_heel(&ship, phi, None, &mut ws).unwrap();
        let want = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
        assert!(
            (gz - want).abs() < 1e-9 * want.max(1.0),
            "{deg}°: {gz} vs {want}"
        );
        // The 1° spline reads the same curve between its points to a fraction of a millimetre.
        if spline_ok {
            assert!((st.spline.gz_at(phi) - want).abs() < 2e-4, "{deg}° spline");
        }
    }
    // Past the bilge emergence the formula overestimates: the ship is no longer wall-sided.
    let phi = 30f64.to_radians();
    let (_, gz) = balance_at_heel(&ship, phi, None, &mut ws).unwrap();
    assert!(gz < phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2)) - 0.05);
}

#[test]
fn archimedes_holds_at_any_pose() {
    // The pressure integral and the divergence-theorem volume must agree: the force is the
    // weight of the displaced water, vertical, acting through the centre of buoyancy.
    for ship in [box_ship(), dtmb(MeshDensity::Coarse)] {
        let mut ws = Workspace::default();
        let rho_g = ship.rho * ship.g;
        for (k, &(z, th, ph)) in [
            (-1.0, 0.02, 0.1),
            (0.5, -0.05, 0.7),
            (-2.0, 0.1, -1.2),
            (1.0, 0.0, 2.5),
            (3.0, -0.2, 0.3),
        ]
        .iter()
        .enumerate()
        {
            let pose = Pose {
                x_g: 3.0 * k as f64,
                z_g: z,
                trim: th,
                heel: ph,
            };
            let loads = pressure_loads(&ship.body, &pose, &StillWater, rho_g, &mut ws);
            let im = immersed(&ship.body, &pose, &mut ws);
            assert!(im.volume > 0.0);
            let b = rho_g * im.volume;
            assert!(
                rel(-loads.force.z, b) < 1e-10,
                "{k}: buoyancy {} vs ρg∇ {}",
                -loads.force.z,
                b
            );
            assert!(
                loads.force.x.abs() < 1e-10 * b && loads.force.y.abs() < 1e-10 * b,
                "{k}: horizontal force"
            );
            // Moment of a vertical force −b through B about G: r_B × (0, 0, −b).
            let r = nalgebra::Vector3::new(im.centre.x, im.centre.y, im.centre.z - pose.z_g);
            let m = r.cross(&nalgebra::Vector3::new(0.0, 0.0, -b));
            assert!(
                (loads.moment - m).norm() < 1e-9 * b * 10.0,
                "{k}: moment {:?} vs {:?}",
                loads.moment,
                m
            );
        }
    }
}

#[test]
fn wigley_hull_converges_to_its_analytic_hydrostatics() {
    let (l, b, t) = (100.0, 10.0, 6.25);
    let mut errs = Vec::new();
    for d in [MeshDensity::Coarse, MeshDensity::Fine] {
        let hull = builtin_hull("wigley", d).unwrap();
        // Float it at the analytic volume; the draft then tells the volume error.
        let ship = Ship::new(
            hull,
            4.0 / 9.0 * l * b * t * 1025.0,
            3.5,
            50.0,
            4.0,
            25.0,
            1025.0,
            9.81,
        );
        let (_, tab) = hydrostatics(&ship).unwrap();
        let e = [
            rel(tab.draft_m, t),
            rel(tab.kb_m, 5.0 * t / 8.0),
            rel(
                tab.bmt_m,
                (4.0 / 105.0 * l * b.powi(3)) / (4.0 / 9.0 * l * b * t),
            ),
            rel(tab.waterplane_area_m2, 2.0 / 3.0 * l * b),
        ];
        errs.push(e);
    }
    for k in 0..4 {
        assert!(errs[1][k] < 2e-3, "fine mesh error {k}: {:?}", errs[1]);
        assert!(
            errs[1][k] < errs[0][k] + 1e-6,
            "refining did not help {k}: {errs:?}"
        );
    }
}

#[test]
fn dtmb5415_at_the_papers_loading() {
    let ship = dtmb(MeshDensity::Coarse);
    let (pose, t) = hydrostatics(&ship).unwrap();
    assert!(
        rel(t.volume_m3, 8635.0 / 1.025) < 1e-3,
        "volume {}",
        t.volume_m3
    );
    assert!(rel(t.kmt_m, 9.493) < 0.01, "KMt {}", t.kmt_m);
    assert!((1.93..=1.95).contains(&t.gmt_m), "GMt {}", t.gmt_m);
    assert!((t.draft_m - 6.15).abs() < 0.05, "draft {}", t.draft_m);
    assert!((t.bwl_m - 19.08).abs() < 0.05, "Bwl {}", t.bwl_m);
    assert!(
        (t.cb - 0.505).abs() < 0.005
            && (t.cp - 0.616).abs() < 0.005
            && (t.cm - 0.815).abs() < 0.005
    );
    // Floats level: LCB over LCG, a small trim only.
    assert!((t.lcb_m - 70.137).abs() < 0.01 && pose.trim.to_degrees().abs() < 0.1);
}

#[test]
fn dtmb5415_heeling_lever_for_30_degrees() {
    let ship = dtmb(MeshDensity::Coarse);
    let st = stability(&ship).unwrap();
    let h = heeling(
        &ship,
        &st,
        LeverSpec::TargetDynamicAngle(30f64.to_radians()),
    )
    .unwrap();
    assert!(rel(h.lever_m, 0.50) < 0.05, "lever {}", h.lever_m);
    let s = h.static_angle_deg.unwrap();
    assert!((s - 15.0).abs() <= 1.0, "static angle {s}");
    assert!((h.dynamic_angle_deg.unwrap() - 30.0).abs() < 1e-6);
    // Moment Δ g l_h ≈ 42.35 MN·m for the paper's 0.50 m.
    assert!(rel(h.moment_kn_m, 8635.0 * 9.81 * h.lever_m) < 1e-12);
    // The given-lever path agrees with the sizing path.
    let h2 = heeling(&ship, &st, LeverSpec::Lever(0.50)).unwrap();
    assert!((h2.dynamic_angle_deg.unwrap() - 30.0).abs() < 0.5);
    assert!(st.vanishing.unwrap().to_degrees() > 60.0);
}

#[test]
fn dtmb5415_converges_with_panel_density() {
    // Coarse (time domain) against fine sections: hydrostatics within 0.5 %, lever within 1 %.
    let (c, f) = (dtmb(MeshDensity::Coarse), dtmb(MeshDensity::Fine));
    let (_, tc) = hydrostatics(&c).unwrap();
    let (_, tf) = hydrostatics(&f).unwrap();
    for (name, a, b) in [
        ("draft", tc.draft_m, tf.draft_m),
        ("KB", tc.kb_m, tf.kb_m),
        ("BMt", tc.bmt_m, tf.bmt_m),
        ("KMt", tc.kmt_m, tf.kmt_m),
        ("GMt", tc.gmt_m, tf.gmt_m),
        ("Awp", tc.waterplane_area_m2, tf.waterplane_area_m2),
        ("wetted", tc.wetted_area_m2, tf.wetted_area_m2),
        ("LCB", tc.lcb_m, tf.lcb_m),
    ] {
        assert!(rel(a, b) < 5e-3, "{name}: coarse {a} fine {b}");
    }
    let lc = heeling(
        &c,
        &stability(&c).unwrap(),
        LeverSpec::TargetDynamicAngle(30f64.to_radians()),
    )
    .unwrap();
    let lf = heeling(
        &f,
        &stability(&f).unwrap(),
        LeverSpec::TargetDynamicAngle(30f64.to_radians()),
    )
    .unwrap();
    assert!(
        rel(lc.lever_m, lf.lever_m) < 0.01,
        "lever coarse {} fine {}",
        lc.lever_m,
        lf.lever_m
    );
}

#[test]
fn equilibrium_is_found_from_a_heeling_moment_and_matches_the_static_angle() {
    let ship = dtmb(MeshDensity::Coarse);
    let st = stability(&ship).unwrap();
    let lever = 0.3;
    let pose = equilibrium(&ship, ship.weight() * lever).unwrap();
    let phi = st.spline.static_angle(lever).unwrap();
    assert!(
        (pose.heel - phi).abs() < 0.05f64.to_radians(),
        "{} vs {}",
        pose.heel.to_degrees(),
        phi.to_degrees()
    );
}

#[test]
fn scenario_bad_loadings_are_refused_with_clear_messages() {
    let cases = [
        (
            r#"{"loading":{"displacement_t":-5}}"#,
            "loading.displacement_t",
        ),
        (
            r#"{"loading":{"displacement_t":50000}}"#,
            "more than DTMB 5415 can float",
        ),
        (r#"{"loading":{"kg_m":40}}"#, "above the deck"),
        (r#"{"loading":{"kxx_m":0}}"#, "loading.kxx_m"),
        (r#"{"water":{"density_kg_m3":0}}"#, "water.density_kg_m3"),
        (r#"{"hull":"queen_mary"}"#, "hull file"),
        (r#"{"speed":3}"#, "unknown field `speed`"),
        (
            r#"{"heeling":{"crest_position":1.5}}"#,
            "heeling.crest_position",
        ),
        (r#"{"wave":{"omega_rad_s":-1}}"#, "wave.omega_rad_s"),
        (
            r#"{"wave":{"omega_rad_s":0.8,"steepness":0.2}}"#,
            "breaking limit",
        ),
        (r#"{"duration_s":0}"#, "duration_s"),
    ];
    for (json, needle) in cases {
        let err = match Scenario::from_json(json) {
            Err(e) => e,
            Ok(s) => match heelwave::api::hydrostatics(&s, None) {
                Err(e) => e,
                Ok(_) => panic!("{json} was accepted"),
            },
        };
        let msg = err.to_string();
        assert!(msg.contains(needle), "{json}: `{msg}` lacks `{needle}`");
        assert!(
            !msg.contains('\n'),
            "{json}: message is not one line: {msg}"
        );
    }
}

#[test]
fn shipped_hull_files_are_valid() {
    for name in heelwave::hull::builtin_names() {
        let f = builtin_file(name).unwrap();
        for d in [MeshDensity::Coarse, MeshDensity::Fine] {
            let h = f.to_hull(d).unwrap();
            let (v, _) = h.mesh.volume_and_centroid();
            assert!(v > 0.0);
            assert!(
                h.notes.len() == 1,
                "{name}: repairs were needed: {:?}",
                h.notes
            );
        }
    }
}

/// The coarse time-domain mesh against the fine reference mesh (native only: the STL is read
/// from `hulls/source/dtmb5415`).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn dtmb5415_coarse_mesh_against_the_reference_stl() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl"
    );
    let bytes = std::fs::read(path).expect("the reference mesh in hulls/source/dtmb5415");
    let hull = heelwave::hull::load_hull("reference.stl", &bytes, MeshDensity::Fine).unwrap();
    let reference = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
    let (_, r) = hydrostatics(&reference).unwrap();
    let (_, c) = hydrostatics(&dtmb(MeshDensity::Coarse)).unwrap();
    for (name, a, b) in [
        ("draft", c.draft_m, r.draft_m),
        ("KB", c.kb_m, r.kb_m),
        ("BMt", c.bmt_m, r.bmt_m),
        ("KMt", c.kmt_m, r.kmt_m),
        ("GMt", c.gmt_m, r.gmt_m),
        ("Awp", c.waterplane_area_m2, r.waterplane_area_m2),
        ("LCB", c.lcb_m, r.lcb_m),
        ("LCF", c.lcf_m, r.lcf_m),
        ("Bwl", c.bwl_m, r.bwl_m),
    ] {
        assert!(rel(a, b) < 5e-3, "{name}: coarse {a} reference {b}");
    }
    // Wetted area: the sections-built meshes converge to 0.6 % above the STL's (3008 against
    // 2990 m² on the fine sections mesh): the two close the stern differently below the
    // waterline. The coarse mesh is within 1.2 % of it.
    assert!(
        rel(c.wetted_area_m2, r.wetted_area_m2) < 0.012,
        "wetted {} vs {}",
        c.wetted_area_m2,
        r.wetted_area_m2
    );
}

#[test]
fn lean_wave_integral_equals_the_plain_one() {
    use heelwave::pressure::{wave_loads, WaveAt};
    use heelwave::waves::RegularWave;
    let ship = dtmb(MeshDensity::Coarse);
    let mut ws = Workspace::default();
    for (i, (h, omega, mu)) in [
        (3.9, 0.6283, 0.0),
        (1.5, 0.8976, std::f64::consts::PI),
        (6.0, 0.4488, 0.0),
        // The first three take the degree-9 midpoint exponential (ka ≤ 0.1). Short waves
        // (λ 9.9 and 19 m, ka 0.16 and 0.20, degree 11): half-phase steps along an edge
        // beyond the small-argument polynomials, so their std fallbacks are exercised too.
        (0.5, 2.5, 0.0),
        (1.2, 1.8, std::f64::consts::PI),
        // A steep wave (H/λ = 0.13, ka = 0.41): the degree-15 midpoint exponential.
        (10.0, 0.8976, 0.0),
    ]
    .into_iter()
    .enumerate()
    {
        let wave = RegularWave::new(h, omega, mu, 9.81).with_ramp(0.0, 20.0);
        for (j, t) in [3.0, 11.0, 40.0].into_iter().enumerate() {
            let pose = Pose {
                x_g: 7.0 * (i + j) as f64,
                z_g: -1.39 + 0.3 * j as f64,
                heel: 0.1 * i as f64,
                trim: 0.01,
            };
            let plain = pressure_loads(
                &ship.body,
                &pose,
                &WaveAt { wave: &wave, t },
                1025.0 * 9.81,
                &mut ws,
            );
            let lean = wave_loads(&ship.body, &pose, &wave, t, 1025.0 * 9.81, &mut ws);
            let scale_f = plain.force.norm();
            let scale_m = plain.moment.norm().max(scale_f * 10.0);
            assert!(
                (plain.force - lean.force).norm() <= 1e-10 * scale_f,
                "force {i} {j}"
            );
            assert!(
                (plain.moment - lean.moment).norm() <= 1e-10 * scale_m,
                "moment {i} {j}"
            );
        }
    }
}

/// Area (m²) of the part of the closed polygon `poly` ((y, z) points) where `f` ≥ 0, `f`
/// linear: Sutherland–Hodgman against one half-plane, then the shoelace formula.
fn clipped_area(poly: &[[f64; 2]], f: impl Fn([f64; 2]) -> f64) -> f64 {
    let mut out: Vec<[f64; 2]> = Vec::new();
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        let (fp, fq) = (f(p), f(q));
        if fp >= 0.0 {
            out.push(p);
        }
        if (fp >= 0.0) != (fq >= 0.0) {
            let t = fp / (fp - fq);
            out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
    let mut a2 = 0.0;
    for k in 0..out.len() {
        let (p, q) = (out[k], out[(k + 1) % out.len()]);
        a2 += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a2.abs()
}

/// Issue 26: the midship area, CM and CP from a cut of the hull by the midship plane below
/// the trimmed and heeled waterline. Checked against an independent direct cut: the
/// sections file's own midship section (x = 71 m, both sides closed across the deck)
/// clipped by the waterline in that plane, depth = T + cos θ sin φ y − cos θ cos φ z at
/// heel φ, trim θ and midship draught T (the rotation R_y(θ) R_x(φ) of the body axes). The
/// old area (the divergence theorem on the wetted hull aft of the plane) left out the
/// waterplane's share under trim: about +19 % of CM at 1° on DTMB 5415.
#[test]
fn midship_section_at_trim_and_heel_against_a_direct_cut() {
    let file = builtin_file("dtmb5415").unwrap();
    let mid = file
        .sections
        .iter()
        .find(|s| (s.x_m - 71.0).abs() < 1e-9)
        .expect("a station at midships");
    // Closed polygon: starboard keel to deck edge, port deck edge back to the keel.
    let mut poly: Vec<[f64; 2]> = mid.points.clone();
    poly.extend(mid.points.iter().rev().map(|p| [-p[0], p[1]]));
    let ship = dtmb(MeshDensity::Coarse);
    for (lcg, heel_deg, trim_sign) in [
        (65.06, 0.0f64, 1.0),
        (70.137, 0.0, 0.0),
        (75.2, 0.0, -1.0),
        (65.06, 5.0, 1.0),
        (75.2, 10.0, -1.0),
    ] {
        let s = Ship::new(
            ship.hull.clone(),
            8635e3,
            7.555,
            lcg,
            6.932,
            36.802,
            1025.0,
            9.81,
        );
        let (pose, _) = hydrostatics(&s).unwrap();
        let pose = Pose {
            heel: heel_deg.to_radians(),
            ..pose
        };
        let t = heelwave::hydrostatics::table_at(&s, &pose);
        assert!(
            (t.trim_deg - trim_sign).abs() < 0.15,
            "LCG {lcg}: trim {}°",
            t.trim_deg
        );
        let ct = pose.trim.cos();
        let (sp, cp) = pose.heel.sin_cos();
        let a = clipped_area(&poly, |q| t.draft_m + ct * sp * q[0] - ct * cp * q[1]);
        assert!(
            rel(t.midship_area_m2, a) < 5e-3,
            "LCG {lcg}, heel {heel_deg}°, trim {:.3}°: A_M {} against the direct cut {a}",
            t.trim_deg,
            t.midship_area_m2
        );
        let cm = a / (t.bwl_m * t.draft_m);
        assert!(rel(t.cm, cm) < 5e-3, "CM {} against {cm}", t.cm);
        let cp_direct = t.volume_m3 / (a * ship.hull.lpp_m);
        assert!(
            rel(t.cp, cp_direct) < 5e-3,
            "CP {} against {cp_direct}",
            t.cp
        );
    }
}
