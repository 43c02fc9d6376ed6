//! Waves from any heading (issue 27, first slice: 4 DoF, sway and yaw restrained).
//!
//! - Head and following seas keep the 2-heading paths bit for bit: every spelling of 0° and
//!   180° takes them (`waves::is_oblique`), and `tests/reproduce.rs` holds the paper's
//!   numbers; the oblique Froude–Krylov integral agrees with the head-sea one there anyway.
//! - A box barge's Froude–Krylov roll moment (`froude_krylov_oblique`) against the moment of
//!   the incident-wave pressure integrated in closed form over its sides and bottom.
//! - The time domain's roll at small steepness against the linear roll RAO of its own roll
//!   equation (`roll_rao`) at five frequencies around and away from the roll resonance and
//!   headings 90°, 135° and 45°.
//! - Mirror symmetry: μ and −μ give opposite roll and equal heave and pitch.
//! - With hydrodynamics none a beam sea rolls the ship, a head sea does not.
#![cfg(not(target_arch = "wasm32"))]

use heelwave::analysis::harmonic::{harmonic_amplitude, harmonic_coefficient};
use heelwave::hull::{box_barge_file, MeshDensity};
use heelwave::hydrodynamics::{froude_krylov, froude_krylov_oblique, roll_rao};
use heelwave::inputs::Inputs;
use heelwave::pressure::Pose;
use heelwave::resolve::resolve;
use heelwave::scenario::Scenario;
use heelwave::ship::Ship;
use heelwave::simulation::{run, series_row, Case};
use heelwave::waves::{heading_words, is_oblique, transverse_sin};
use nalgebra::Complex;
use std::f64::consts::PI;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

type C = Complex<f64>;

#[test]
fn head_and_following_seas_keep_their_paths() {
    for deg in [0.0_f64, 180.0, -180.0, 360.0, -360.0] {
        let mu = deg.to_radians();
        assert!(!is_oblique(mu), "{deg}° must take the head/following path");
        assert_eq!(transverse_sin(mu), 0.0, "{deg}°");
    }
    for deg in [90.0_f64, -90.0, 45.0, 135.0, 270.0, 179.0, 1.0] {
        assert!(is_oblique(deg.to_radians()), "{deg}°");
    }
    assert_eq!(heading_words(PI), "head sea");
    assert_eq!(heading_words(0.0), "following sea");
    assert_eq!(
        heading_words(90f64.to_radians()),
        "beam sea from starboard (heading 90°)"
    );
    assert_eq!(
        heading_words(270f64.to_radians()),
        "beam sea from port (heading -90°)"
    );
    assert_eq!(
        heading_words(135f64.to_radians()),
        "bow quartering sea from starboard (heading 135°)"
    );
    // The oblique integral is the head-sea one at 0° and 180° (different sin/cos routines:
    // equal to round-off, not bit for bit, which is why those headings keep the old one).
    let ship = dtmb();
    let pose = heelwave::hydrostatics::hydrostatics(&ship).unwrap().0;
    for (mu, cos_mu) in [(PI, -1.0), (0.0, 1.0)] {
        for omega in [0.4, 0.8, 1.2] {
            let k = omega * omega / G;
            let old = froude_krylov(&ship.body, &pose, RHO, G, k, cos_mu);
            let new = froude_krylov_oblique(&ship.body, &pose, RHO, G, k, mu);
            for (o, n) in [(old[0], new[0]), (old[1], new[1]), (old[2], new[3])] {
                assert!(
                    (o - n).norm() <= 1e-10 * o.norm(),
                    "{o} vs {n} at ω {omega}"
                );
            }
            // A port–starboard symmetric hull: no roll moment in a head or following sea.
            assert!(new[2].norm() <= 1e-9 * new[3].norm(), "roll {}", new[2]);
        }
    }
}

fn dtmb() -> Ship {
    let hull = heelwave::hull::builtin_hull("dtmb5415", MeshDensity::Coarse).unwrap();
    Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, RHO, G)
}

/// The Froude–Krylov roll moment on a box barge, L × B at draft T with G at depth z_G below
/// the still water level (negative above it) at mid-length, in a long-crested wave of
/// heading μ, against the closed form.
///
/// Derivation. The incident pressure per metre of wave amplitude is
/// p = ρ g e^{−kZ} e^{i(κ X − q Y)}, κ = k cos μ, q = k sin μ (Z depth, Y to starboard, X
/// forward from G). The roll moment about G's x axis is K = −∫ p (y n_z − z n_y) dS with
/// z = Z − z_G. Every face's integrand factorises into ∫ e^{iκX} dX = L s(κL/2),
/// s(u) = sin u / u, times a transverse–vertical integral:
/// - the ends (n = ±x) have y n_z − z n_y = 0: no roll moment;
/// - starboard side Y = b = B/2, n = +y: y n_z − z n_y = −z, so K_s = +L s e^{−iqb} J with
///   J = ∫₀^T e^{−kZ} (Z − z_G) dZ = [1 − (1 + kT) e^{−kT}]/k² − z_G (1 − e^{−kT})/k;
/// - port side Y = −b, n = −y: y n_z − z n_y = +z, so K_p = −L s e^{+iqb} J; together
///   K_s + K_p = −2i L s sin(qb) J;
/// - bottom Z = T, n = +z (down, outward): y n_z − z n_y = y, so
///   K_b = −L s e^{−kT} ∫_{−b}^{b} Y e^{−iqY} dY = −L s e^{−kT} (−2i) ∫₀^b Y sin(qY) dY
///   = 2i L s e^{−kT} (sin(qb) − qb cos(qb))/q².
///
/// K = ρ g (K_s + K_p + K_b). Check: as k → 0 in a beam sea, K → 2i ρ g L k (b³/3 − b T²/2 +
/// b T z_G) = i k C44 with C44 = ρ g (I_T + ∇ (KB − KG)) = 2 ρ g L (b³/3 + b T z_G − b T²/2):
/// at ωt = −π/2 (elevation k Y, rising to starboard) the moment Re(K e^{iπ/2}) = −C44 k a
/// heels the ship to port, parallel to the surface, as it should.
fn box_roll_moment(l: f64, b: f64, t: f64, z_g: f64, k: f64, mu: f64) -> C {
    let (kappa, q) = (k * mu.cos(), k * mu.sin());
    let u = kappa * l / 2.0;
    let along = if u.abs() < 1e-12 { l } else { l * u.sin() / u };
    let e = (-k * t).exp();
    let j = (1.0 - (1.0 + k * t) * e) / (k * k) - z_g * (1.0 - e) / k;
    let qb = q * b;
    let sides = C::new(0.0, -2.0 * qb.sin() * j);
    let bottom = C::new(0.0, 2.0 * e * (qb.sin() - qb * qb.cos()) / (q * q));
    (sides + bottom) * (RHO * G * along)
}

#[test]
fn box_barge_froude_krylov_roll_moment_matches_the_closed_form() {
    let (l, bb, d, t, kg) = (100.0, 20.0, 10.0, 4.0, 5.0);
    let hull = box_barge_file(l, bb, d, t, kg)
        .to_hull(MeshDensity::Coarse)
        .unwrap();
    let ship = Ship::new(
        hull,
        l * bb * t * RHO,
        kg,
        l / 2.0,
        0.4 * bb,
        0.25 * l,
        RHO,
        G,
    );
    let z_g = t - kg;
    let pose = Pose {
        x_g: 0.0,
        z_g,
        heel: 0.0,
        trim: 0.0,
    };
    let mut worst: f64 = 0.0;
    for mu_deg in [90.0_f64, -90.0, 135.0, 45.0, 60.0] {
        let mu = mu_deg.to_radians();
        for omega in [0.3, 0.5, 0.7, 0.9, 1.2] {
            let k = omega * omega / G;
            let got = froude_krylov_oblique(&ship.body, &pose, RHO, G, k, mu)[2];
            let want = box_roll_moment(l, bb / 2.0, t, z_g, k, mu);
            let e = (got - want).norm() / want.norm();
            worst = worst.max(e);
            assert!(
                e < 1e-3,
                "μ {mu_deg}°, ω {omega}: {got} vs closed form {want} ({e:.2e})"
            );
        }
    }
    eprintln!("box barge FK roll moment: largest relative error {worst:.2e}");
    // The long-wave limit of the derivation: K → i k C44 (beam sea, per metre of amplitude).
    let k = 1e-4;
    let c44 = 2.0 * RHO * G * l * (10f64.powi(3) / 3.0 + 10.0 * t * z_g - 10.0 * t * t / 2.0);
    let want = box_roll_moment(l, bb / 2.0, t, z_g, k, PI / 2.0);
    assert!(
        (want - C::new(0.0, k * c44)).norm() < 1e-3 * k * c44,
        "{want} vs i {}",
        k * c44
    );
}

/// A DTMB 5415 scenario: zero speed, a regular wave of frequency `omega` (rad/s), steepness
/// `steepness` and heading `heading_deg`, no heeling moment, `extra` JSON fields.
fn inputs(omega: f64, steepness: f64, heading_deg: f64, extra: &str) -> Inputs {
    let json = format!(
        r#"{{"speed_m_s":0,"wave":{{"omega_rad_s":{omega},"steepness":{steepness},"heading_deg":{heading_deg}}},"heeling":{{"lever_m":0}}{extra}}}"#
    );
    resolve(&Scenario::from_json(&json).unwrap(), None).unwrap()
}

/// Time series (t, heave m, roll rad, pitch rad) of a run of `inputs` lasting `duration` (s)
/// after the onset, and the run's notes.
fn series(mut inputs: Inputs, duration: f64) -> ([Vec<f64>; 4], Vec<String>) {
    inputs.duration = duration;
    let case = Case::new(&inputs).unwrap();
    let rows: Vec<[f64; 10]> = run(&case)
        .unwrap()
        .samples
        .iter()
        .map(|s| series_row(&case, s))
        .collect();
    let col = |i: usize, f: f64| rows.iter().map(|r| r[i] * f).collect::<Vec<f64>>();
    let d = PI / 180.0;
    (
        [col(0, 1.0), col(2, 1.0), col(3, d), col(4, d)],
        case.notes.clone(),
    )
}

#[test]
fn small_steepness_roll_matches_the_linear_roll_rao() {
    // The hull file's damping (α = 0.0085 1/s, β = 0.1237 1/rad): the free roll started by
    // the ramp decays like e^{−αt}, so each run lasts 700 s after the onset (e^{−6}, 0.25 %
    // of it left) and the amplitude is read over the last 10 encounter periods. Steepness
    // 1/2000: the resonant roll stays near 1.5°, where the GZ curve is linear to 0.1 %.
    let steepness = 0.0005;
    let probe = inputs(0.6, steepness, 90.0, "");
    let d = probe.damping();
    let (alpha, beta) = (d.alpha_per_s, d.beta_per_rad);
    assert!((alpha - 0.0085).abs() < 1e-12 && (beta - 0.1237).abs() < 1e-12);
    let r0 = roll_rao(&probe.ship, &[0.6], 0.0, PI / 2.0, |_| 1.0, (alpha, beta)).unwrap();
    let omega_n = (r0[0].c44 / r0[0].inertia).sqrt();
    let mut report = Vec::new();
    let mut worst: f64 = 0.0;
    for heading_deg in [90.0, 135.0, 45.0] {
        let mu = f64::to_radians(heading_deg);
        for ratio in [0.6, 0.9, 1.0, 1.1, 1.5] {
            let omega = ratio * omega_n;
            let inp = inputs(omega, steepness, heading_deg, "");
            let a = inp.wave.unwrap().amplitude;
            let fd =
                roll_rao(&inp.ship, &[omega], 0.0, mu, |_| a, (alpha, beta)).unwrap()[0].clone();
            let ([t, _, roll, _], notes) = series(inp, 700.0);
            assert!(
                notes.iter().any(|n| n.contains("sway and yaw restrained")),
                "the oblique note: {notes:?}"
            );
            let periods = 10.0;
            let amp = harmonic_amplitude(&t, &roll, omega, periods);
            let [re, im] = harmonic_coefficient(&t, &roll, omega, periods);
            let e = (amp - fd.roll_amplitude) / fd.roll_amplitude;
            let phase_td = im.atan2(re).to_degrees();
            let dphase = (phase_td - fd.roll_phase_deg + 540.0).rem_euclid(360.0) - 180.0;
            worst = worst.max(e.abs());
            report.push(format!(
                "μ {heading_deg}° ω {omega:.4} ({ratio} ω_n): TD {:.4}° FD {:.4}° ({:+.2} %), phase TD {phase_td:.1}° FD {:.1}°",
                amp.to_degrees(),
                fd.roll_amplitude.to_degrees(),
                100.0 * e,
                fd.roll_phase_deg
            ));
            assert!(
                e.abs() < 0.03 && dphase.abs() < 3.0,
                "{}",
                report.last().unwrap()
            );
        }
    }
    eprintln!(
        "roll TD vs FD (ω_n {omega_n:.4} rad/s), largest {:.2} %:\n{}",
        100.0 * worst,
        report.join("\n")
    );
}

#[test]
fn mirrored_headings_give_mirrored_roll() {
    let omega = 0.6;
    for heading_deg in [90.0, 135.0, 45.0] {
        // The two runs may place their onset and samples differently (root finding on the
        // wave phase): compare the harmonics at ω over the last 5 periods, not the samples.
        let fit = |deg: f64| {
            let ([t, h, r, p], _) = series(inputs(omega, 0.01, deg, ""), 60.0);
            [h, r, p].map(|x| {
                let [re, im] = harmonic_coefficient(&t, &x, omega, 5.0);
                C::new(re, im)
            })
        };
        let ([h1, r1, p1], [h2, r2, p2]) = (fit(heading_deg), fit(-heading_deg));
        assert!(
            r1.norm() > 1e-3,
            "{heading_deg}°: the wave rolls the ship ({r1} rad)"
        );
        let (er, eh, ep) = (
            (r1 + r2).norm() / r1.norm(),
            (h1 - h2).norm() / h1.norm(),
            (p1 - p2).norm() / p1.norm(),
        );
        eprintln!("mirror {heading_deg}°: roll {er:.1e}, heave {eh:.1e}, pitch {ep:.1e}");
        // Equal up to the mesh's own asymmetry in the nonlinear pressure integral (86 of the
        // 2 274 triangles split their quadrilateral along the other diagonal from their mirror
        // image, see the beam/head test): measured at most 4e-6; 1e-4 still fails on a sign
        // error or a missing transverse phase (both give order-one differences).
        assert!(er < 1e-4, "roll {heading_deg}°: {r1} vs {r2}");
        assert!(eh < 1e-4, "heave {heading_deg}°: {h1} vs {h2}");
        assert!(ep < 1e-4, "pitch {heading_deg}°: {p1} vs {p2}");
        // The linear roll RAO is odd in μ (on the mean hull: measured 1e-11).
        let ship = dtmb();
        let mu = f64::to_radians(heading_deg);
        let f = roll_rao(&ship, &[omega], 0.0, mu, |_| 1.0, (0.0085, 0.1237)).unwrap();
        let g = roll_rao(&ship, &[omega], 0.0, -mu, |_| 1.0, (0.0085, 0.1237)).unwrap();
        let (x, y) = (
            C::new(f[0].roll[0], f[0].roll[1]),
            C::new(g[0].roll[0], g[0].roll[1]),
        );
        assert!((x + y).norm() < 1e-9 * x.norm(), "{x} vs {y}");
    }
}

#[test]
fn beam_sea_rolls_a_symmetric_hull_a_head_sea_does_not() {
    let none = r#","hydrodynamics":"none""#;
    let ([_, _, beam, _], notes) = series(inputs(0.6, 0.01, 90.0, none), 60.0);
    let ([_, _, head, _], head_notes) = series(inputs(0.6, 0.01, 180.0, none), 60.0);
    let max = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    // The coarse DTMB 5415 mesh mirrors its vertices exactly, but 86 of its 2 274 triangles
    // split their quadrilateral along the other diagonal from their mirror image: the hull is
    // symmetric to those bent quads' sag. Measured: head-sea roll 1.4e-6 rad against 0.34 rad
    // in the beam sea (4e-6 of it); 1e-4 leaves room and still fails on any real heel moment.
    assert!(
        max(&beam) > 0.5f64.to_radians(),
        "beam sea roll {}",
        max(&beam)
    );
    assert!(
        max(&head) < 1e-4 * max(&beam),
        "head sea roll {} on a symmetric hull",
        max(&head)
    );
    assert!(notes
        .iter()
        .any(|n| n.contains("beam sea from starboard") && n.contains("sway and yaw restrained")));
    assert!(
        !head_notes.iter().any(|n| n.contains("restrained")),
        "{head_notes:?}"
    );
}

#[test]
fn the_rao_command_gives_roll_at_oblique_headings_only() {
    use heelwave::api::{rao, OmegaRange};
    let range = OmegaRange {
        from: 0.4,
        to: 0.8,
        step: 0.2,
    };
    let scenario = |deg: f64| {
        Scenario::from_json(&format!(
            r#"{{"wave":{{"omega_rad_s":0.6,"steepness":0.01,"heading_deg":{deg}}}}}"#
        ))
        .unwrap()
    };
    let head = rao(&scenario(180.0), &range, false, None).unwrap();
    assert!(head.roll_per_ka.is_none() && head.roll_phase_deg.is_none());
    let beam = rao(&scenario(90.0), &range, false, None).unwrap();
    let (per_ka, phase) = (beam.roll_per_ka.unwrap(), beam.roll_phase_deg.unwrap());
    assert_eq!(per_ka.len(), 3);
    // The same numbers as roll_rao at the scenario's steepness and the hull file's damping.
    let inp = resolve(&scenario(90.0), None).unwrap();
    for (i, &w) in beam.omega_rad_s.iter().enumerate() {
        let a = 0.5 * 0.01 * heelwave::waves::wavelength(w, G);
        let r = roll_rao(&inp.ship, &[w], 0.0, PI / 2.0, |_| a, (0.0085, 0.1237)).unwrap();
        assert!(
            (per_ka[i] - r[0].roll_per_ka).abs() <= 1e-12 * r[0].roll_per_ka,
            "{w}"
        );
        assert!((phase[i] - r[0].roll_phase_deg).abs() <= 1e-9, "{w}");
    }
    // Near the roll resonance (ω_n ≈ 0.63 rad/s) the roll per slope is largest.
    assert!(per_ka[1] > per_ka[0] && per_ka[1] > per_ka[2], "{per_ka:?}");
}
