//! Strip theory for every hull heelwave can build or read (issue 26): the parametric form,
//! the full-bodied cargo form, a scaled DTMB 5415, the reference STL and a GDF written from
//! it, over block coefficient, midship coefficient and draught, through `coefficients` and
//! `simulate`. Each case is bounded (two frequencies, a short still-water run) and checked
//! against what it must be: the low-frequency heave added mass of the order of the mass,
//! positive heave damping, and with no roll damping the still-water dynamic angle of the
//! step lever on its energy-balance value (the lever is sized for 30°).
//! The cargo form failed at every CB before: the cut of its flat-bottomed sections left
//! slivers shorter than the chaining tolerance, taken for closed loops.
//! Depends on: `heelwave::api`, `heelwave::scenario`, `heelwave::hull::{stl, gdf}`.

use heelwave::api;
use heelwave::requests::OmegaRange;
use heelwave::scenario::Scenario;
use serde_json::{json, Value};

fn scenario(v: &Value) -> Scenario {
    Scenario::from_json(&v.to_string()).unwrap()
}

/// Still water, no roll damping (so the run's first peak is the energy balance's), 40 s.
fn base(hull: Value) -> Value {
    let mut v = json!({
        "damping": {"alpha_per_s": 0, "beta_per_rad": 0},
        "wave": null,
        "duration_s": 40,
        "heeling": {"target_dynamic_angle_deg": 30}
    });
    for (k, x) in hull.as_object().unwrap() {
        v[k] = x.clone();
    }
    v
}

/// Run both commands on one case and check them; `what` names it in messages.
fn check(what: &str, v: &Value, read: heelwave::api::HullReader) {
    let s = scenario(v);
    let range = OmegaRange {
        from: 0.4,
        to: 1.2,
        step: 0.8,
    };
    let c = api::coefficients(&s, &range, read).unwrap_or_else(|e| panic!("{what}: {e}"));
    let h = api::hydrostatics(&s, read).unwrap_or_else(|e| panic!("{what}: {e}"));
    let mass = h.table.volume_m3 * 1025.0;
    // Heave added mass at 0.4 rad/s: of the order of the displaced mass for a ship (strip
    // theory gives 0.8–1.6 of it on these forms); damping positive.
    let a33 = c.a33[0] / mass;
    assert!((0.3..3.0).contains(&a33), "{what}: a33/m = {a33}");
    assert!(c.b33.iter().all(|b| *b > 0.0), "{what}: b33 {:?}", c.b33);
    let sim = api::simulate(&s, read).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(!sim.capsized, "{what}: capsized");
    let d = sim.dynamic_angle_deg.expect("a first peak");
    let e = sim.energy_balance_dynamic_angle_deg.unwrap();
    assert!((e - 30.0).abs() < 1e-6, "{what}: lever sized for {e}°");
    // The first peak in still water with no damping: the energy balance, which takes heave
    // and pitch to follow the roll quasi-statically; in the run they lag and radiate, and
    // the peak falls short by up to 1.8° (the scaled frigate at 80 % draught). 3° is the
    // bound: a section solved wrongly moves the added masses by far more.
    assert!(
        (d - e).abs() < 3.0,
        "{what}: dynamic angle {d}° vs energy balance {e}°"
    );
}

#[test]
fn parametric_and_cargo_forms_over_cb_cm_and_draught() {
    for (form, cbs, cms) in [
        ("parametric", vec![0.6, 0.85], vec![Some(0.9), Some(0.98)]),
        ("cargo", vec![0.6, 0.7, 0.85], vec![None]),
        ("dtmb5415", vec![0.5, 0.6], vec![None]),
    ] {
        for &cb in &cbs {
            for cm in &cms {
                for draught in [None, Some(5.6)] {
                    let mut spec = json!({
                        "lpp_m": 120, "beam_m": 20, "draft_m": 7, "depth_m": 10,
                        "block_coefficient": cb, "form": form
                    });
                    if let Some(cm) = cm {
                        spec["midship_coefficient"] = json!(cm);
                    }
                    let mut v = base(json!({"hull": "dimensions", "hull_spec": spec}));
                    v["loading"] = json!({"kg_m": 6.0});
                    if let Some(t) = draught {
                        v["loading"]["draft_m"] = json!(t);
                    }
                    let what = format!("{form} CB {cb} CM {cm:?} draught {draught:?}");
                    check(&what, &v, None);
                }
            }
        }
    }
}

// Reads the reference STL from disk: native only.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn stl_and_gdf_meshes_as_they_are_and_re_sectioned() {
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl"
    ))
    .unwrap();
    let mesh = heelwave::hull::stl::read_stl("ship.stl", &bytes).unwrap();
    let gdf =
        heelwave::hull::gdf::write_gdf(&mesh, "DTMB 5415 from the reference STL").into_bytes();
    let read = |name: &str| -> heelwave::Result<Vec<u8>> {
        Ok(if name.ends_with(".gdf") {
            gdf.clone()
        } else {
            bytes.clone()
        })
    };
    for (name, stations) in [
        ("ship.stl", None),
        ("ship.stl", Some(41)),
        ("ship.gdf", None),
        ("ship.gdf", Some(21)),
    ] {
        for displacement in [8635.0, 7000.0] {
            let mut v = base(json!({"hull": name}));
            v["loading"] = json!({"displacement_t": displacement, "kg_m": 7.555});
            if let Some(n) = stations {
                v["mesh_stations"] = json!(n);
            }
            let what = format!("{name} stations {stations:?} {displacement} t");
            check(&what, &v, Some(&read));
        }
    }
}
