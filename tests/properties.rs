//! Property tests (proptest) of physics invariants under random input: rigid motion leaves
//! volume and centroid unchanged, buoyancy equals weight at equilibrium, GZ(0) = 0 and GZ is
//! odd in heel for a symmetric hull, energy is conserved with damping and waves off, and the
//! clipped pressure integral is continuous in the pose. Native only (proptest).
#![cfg(not(target_arch = "wasm32"))]

use heelwave::api;
use heelwave::hull::{builtin_hull, MeshDensity};
use heelwave::hydrostatics::{balance_at_heel, equilibrium};
use heelwave::pressure::{immersed, pressure_loads, wave_loads, Pose, StillWater, Workspace};
use heelwave::scenario::Scenario;
use heelwave::ship::Ship;
use heelwave::waves::RegularWave;
use nalgebra::{Rotation3, Vector3};
use proptest::prelude::*;
use std::sync::OnceLock;

fn dtmb() -> &'static Ship {
    static S: OnceLock<Ship> = OnceLock::new();
    S.get_or_init(|| {
        Ship::new(
            builtin_hull("dtmb5415", MeshDensity::Coarse).unwrap(),
            8635e3,
            7.555,
            70.137,
            6.932,
            36.802,
            1025.0,
            9.81,
        )
    })
}

fn barge(t: f64, kg: f64) -> Ship {
    Ship::new(
        builtin_hull("box_barge", MeshDensity::Coarse).unwrap(),
        100.0 * 20.0 * t * 1025.0,
        kg,
        50.0,
        8.0,
        25.0,
        1025.0,
        9.81,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn volume_and_centroid_are_invariant_under_rigid_motion(
        ax in -3.0f64..3.0, ay in -3.0f64..3.0, az in -3.0f64..3.0,
        dx in -100.0f64..100.0, dy in -100.0f64..100.0, dz in -100.0f64..100.0,
    ) {
        let mesh = &dtmb().hull.mesh;
        let (v0, c0) = mesh.volume_and_centroid();
        let rot = Rotation3::from_euler_angles(ax, ay, az);
        let d = Vector3::new(dx, dy, dz);
        let mut moved = mesh.clone();
        for v in &mut moved.vertices {
            *v = rot * *v + d;
        }
        let (v1, c1) = moved.volume_and_centroid();
        prop_assert!((v1 - v0).abs() < 1e-9 * v0);
        prop_assert!((c1 - (rot * c0 + d)).norm() < 1e-8 * (1.0 + d.norm()));
    }

    #[test]
    fn buoyancy_equals_weight_at_equilibrium(t in 1.0f64..8.0, kg_frac in 0.2f64..0.6) {
        // Box barge at draft t with KG low enough to be stable (GM > 0 for these).
        let ship = barge(t, kg_frac * t + 0.1 * t);
        let pose = equilibrium(&ship, 0.0).unwrap();
        let loads = pressure_loads(&ship.body, &pose, &StillWater, ship.rho * ship.g, &mut Workspace::default());
        prop_assert!((-loads.force.z - ship.weight()).abs() < 1e-9 * ship.weight());
        prop_assert!((pose.z_g - (t - (kg_frac * t + 0.1 * t))).abs() < 1e-8);
    }

    #[test]
    fn gz_is_zero_upright_and_odd_in_heel(phi in 0.5f64..60.0) {
        let ship = dtmb();
        let mut ws = Workspace::default();
        let (_, gz0) = balance_at_heel(ship, 0.0, None, &mut ws).unwrap();
        prop_assert!(gz0.abs() < 1e-9);
        let (_, gp) = balance_at_heel(ship, phi.to_radians(), None, &mut ws).unwrap();
        let (_, gn) = balance_at_heel(ship, -phi.to_radians(), None, &mut ws).unwrap();
        prop_assert!((gp + gn).abs() < 1e-7 * (1.0 + gp.abs()), "GZ({phi}) = {gp}, GZ(-{phi}) = {gn}");
    }

    #[test]
    fn clipped_pressure_integral_is_continuous_in_the_pose(
        z in -3.0f64..1.0, heel in -1.0f64..1.0, trim in -0.05f64..0.05, x in 0.0f64..150.0, t in 0.0f64..30.0,
    ) {
        // A small change of pose gives a proportionally small change of force: no panel is
        // switched on or off whole (a jump would be ~ρ g Z · panel area, far above this).
        let ship = dtmb();
        let wave = RegularWave::new(3.0, 0.6283, std::f64::consts::PI, 9.81);
        let mut ws = Workspace::default();
        let p0 = Pose { x_g: x, z_g: z, heel, trim };
        let f0 = wave_loads(&ship.body, &p0, &wave, t, ship.rho * ship.g, &mut ws).force;
        let h = 1e-7;
        let p1 = Pose { z_g: z + h, heel: heel + h, trim: trim + h, x_g: x + h };
        let f1 = wave_loads(&ship.body, &p1, &wave, t, ship.rho * ship.g, &mut ws).force;
        // Lipschitz bound: ρ g (waterplane area ≲ 2 500 m² + moment arms ≲ 80 m × 20 m) · h.
        let bound = ship.rho * ship.g * (2500.0 + 80.0 * 2500.0) * h * 4.0;
        prop_assert!((f1 - f0).norm() < bound, "ΔF = {} for h = {h}", (f1 - f0).norm());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, .. ProptestConfig::default() })]

    #[test]
    fn energy_is_conserved_with_damping_and_waves_off(heel in 5.0f64..35.0) {
        // With no damping, no radiation, no wave and no moment the model is Lagrangian:
        // T = ½ m (Ẋ² + Ż²) + ½ I'x φ̇² + ½ Iy θ̇², U = ρ g ∫ Z dV (immersed) − m g Z_G.
        let s = Scenario::from_json(&format!(
            r#"{{"hydrodynamics":"none","heeling":{{"lever_m":0}},"initial_heel_deg":{heel},"duration_s":40,
                "damping":{{"alpha_per_s":0,"beta_per_rad":0}},"solver":{{"rtol":1e-9,"atol":1e-11}}}}"#
        )).unwrap();
        let case = api::case(&s, None).unwrap();
        let out = api::simulate(&s, None).unwrap();
        let ship = &case.ship;
        let (m, ixx, iyy) = (ship.mass, ship.mass * ship.kxx.powi(2), ship.mass * ship.kyy.powi(2));
        let mut ws = Workspace::default();
        let se = &out.series;
        let mut energy = |i: usize| {
            let z = case.z_g0 - se.heave_m[i];
            let pose = Pose { x_g: 0.0, z_g: z, heel: se.roll_deg[i].to_radians(), trim: se.pitch_deg[i].to_radians() };
            let im = immersed(&ship.body, &pose, &mut ws);
            let u = ship.rho * ship.g * im.volume * im.centre.z - m * ship.g * z;
            let t = 0.5 * m * (se.surge_rate_m_s[i].powi(2) + se.heave_rate_m_s[i].powi(2))
                + 0.5 * ixx * se.roll_rate_deg_s[i].to_radians().powi(2)
                + 0.5 * iyy * se.pitch_rate_deg_s[i].to_radians().powi(2);
            t + u
        };
        let e0 = energy(0);
        // The energy the roll holds: m g GZ-work ≈ m g · e(φ0).
        let scale = m * ship.g * 0.5 * case.stability.gm * heel.to_radians().powi(2);
        for i in (0..se.t_s.len()).step_by(25) {
            let drift = energy(i) - e0;
            prop_assert!(drift.abs() < 1e-4 * scale, "t = {}: drift {drift:.3e} of {scale:.3e}", se.t_s[i]);
        }
    }
}
