//! Every chart of the page drawn natively with plotters' SVG backend from real results
//! (`api::simulate`, `api::sweep`, `api::gz`, `api::heeling`, `api::hydrostatics`), checked
//! for its axis labels with units and its legend text. The SVGs are also written to
//! `target/tmp/plots/` to look at.
#![cfg(not(target_arch = "wasm32"))]

use heelwave::api::SimulationOut;
use heelwave::api::{self, GzRequest, SweepRequest};
use heelwave::plot::{self, Style, SweepRun};
use heelwave::scenario::Scenario;
use plotters::prelude::*;
use std::sync::OnceLock;

const SIZE: (u32, u32) = (900, 520);

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

/// A short run in a following sea (the wave profile has a crest to mark).
fn wave_run() -> &'static (Scenario, api::SimulationOut) {
    static RUN: OnceLock<(Scenario, api::SimulationOut)> = OnceLock::new();
    RUN.get_or_init(|| {
        let s = scenario(
            r#"{"hydrodynamics":"none","duration_s":20,"speed_m_s":7.8,
                "wave":{"omega_rad_s":0.6283,"steepness":0.025,"heading_deg":0}}"#,
        );
        let out = api::simulate(&s, None).unwrap();
        (s, out)
    })
}

fn svg(name: &str, draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>)) -> String {
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw(&area);
    }
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("plots");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(format!("{name}.svg")), &text).unwrap();
    text
}

fn assert_has(svg: &str, texts: &[&str]) {
    assert!(
        svg.contains("<text"),
        "no <text> elements: text is not rendered natively"
    );
    for t in texts {
        assert!(svg.contains(t), "the SVG has no text {t:?}");
    }
}

#[test]
fn text_renders_natively_in_svg() {
    let s = svg("text", |a| {
        a.fill(&WHITE).unwrap();
        a.draw(&Text::new("roll φ (deg)", (10, 10), ("sans-serif", 14)))
            .unwrap();
    });
    assert_has(&s, &["roll φ (deg)"]);
}

#[test]
fn roll_time_history_svg() {
    let (_, out) = wave_run();
    let s = svg("roll", |a| {
        plot::draw_roll(a, out, &Style::default()).unwrap()
    });
    let dyn_a = out.dynamic_angle_deg.unwrap();
    assert_has(
        &s,
        &[
            "time t (s)",
            "roll φ (deg, starboard down +)",
            "roll φ(t)",
            &format!("moment on at t = {:.1} s", out.t_moment_s),
            &format!(
                "static angle {:.1}° (still water)",
                out.static_angle_deg.unwrap()
            ),
            &format!(
                "dynamic angle {dyn_a:.1}° at t = {:.1} s",
                out.t_peak_s.unwrap()
            ),
            "energy-balance angle 30.0° (still water)",
        ],
    );
}

#[test]
fn heave_and_pitch_svg() {
    let (_, out) = wave_run();
    let s = svg("motions", |a| {
        plot::draw_motions(a, out, &Style::new(1.5)).unwrap()
    });
    assert_has(
        &s,
        &[
            "time t (s)",
            "heave (m)",
            "pitch θ (deg)",
            "heave of G (m, up +), left axis",
            "pitch θ (deg, bow up +), right axis",
        ],
    );
}

#[test]
fn roll_in_still_water_svg() {
    let s0 = scenario(r#"{"hydrodynamics":"none","duration_s":20}"#);
    let out = api::simulate(&s0, None).unwrap();
    let s = svg("roll_still", |a| {
        plot::draw_roll(a, &out, &Style::default()).unwrap()
    });
    assert_has(&s, &["time t (s)", "roll φ(t)", "static angle"]);
    // Read back from JSON as the page passes it: the whole result, every field, and a part
    // with an extra field (ignored) and the rest absent (defaulted).
    let json = serde_json::to_value(&out).unwrap();
    let back: SimulationOut = serde_json::from_str(&json.to_string()).unwrap();
    same_within_round_off(&serde_json::to_value(&back).unwrap(), &json, "simulate");
    let part: SimulationOut =
        serde_json::from_str(r#"{"t_moment_s": 5, "page_only": true, "series": {"t_s": [0, 1]}}"#)
            .unwrap();
    assert_eq!((part.t_moment_s, part.series.t_s.len()), (5.0, 2));
    assert!(part.dynamic_angle_deg.is_none() && part.series.roll_deg.is_empty());
}

#[test]
fn sweep_with_two_named_runs_svg() {
    let (sc, _) = wave_run();
    let req = SweepRequest {
        from: 0.0,
        to: 1.0,
        step: 0.25,
        full: false,
    };
    let a = api::sweep(sc, &req, None, &mut |_, _| {}).unwrap();
    let mut head = sc.clone();
    head.wave.as_mut().unwrap().heading_deg = 180.0;
    head.speed_m_s = 0.0;
    let b = api::sweep(&head, &req, None, &mut |_, _| {}).unwrap();
    let runs = vec![
        SweepRun::new("following 7.8 m/s H=λ/40", &a),
        SweepRun::new("head 0 m/s H=λ/40", &b),
    ];
    let s = svg("sweep", |ar| {
        plot::draw_sweep(ar, &runs, &Style::default()).unwrap()
    });
    assert_has(
        &s,
        &[
            "crest position x/Lpp (0 = AP, 1 = FP)",
            "dynamic angle (deg)",
            "following 7.8 m/s H=λ/40",
            "head 0 m/s H=λ/40",
            "still-water energy-balance angle 30.0°",
        ],
    );
    // A run with capsizes (no peak before the capsize): crosses and a legend entry.
    let capsizing: SweepRun = serde_json::from_str(
        r#"{"name": "synthetic", "crest_position": [0, 0.5, 1],
            "dynamic_angle_deg": [40, null, 45], "capsized": [false, true, false],
            "energy_balance_dynamic_angle_deg": 30}"#,
    )
    .unwrap();
    assert_eq!(
        capsizing.dynamic_angle_deg,
        vec![Some(40.0), None, Some(45.0)]
    );
    let c = svg("sweep_capsize", |ar| {
        plot::draw_sweep(ar, &[capsizing], &Style::default()).unwrap()
    });
    assert_has(
        &c,
        &[
            "synthetic",
            "capsized",
            "still-water energy-balance angle 30.0°",
        ],
    );
    // No runs yet: still a chart with its axes.
    let e = svg("sweep_empty", |ar| {
        plot::draw_sweep(ar, &[], &Style::default()).unwrap()
    });
    assert_has(&e, &["dynamic angle (deg)", "no sweep yet"]);
}

#[test]
fn gz_curve_svg() {
    let sc = scenario("{}");
    let gz = api::gz(
        &sc,
        &GzRequest {
            heel_max_deg: 90.0,
            heel_step_deg: 2.0,
        },
        None,
    )
    .unwrap();
    let h = api::heeling(&sc, None).unwrap();
    let s = svg("gz", |a| {
        plot::draw_gz_styled(a, &gz, Some(&h.heeling), &Style::default()).unwrap()
    });
    assert_has(
        &s,
        &[
            "heel φ (deg)",
            "GZ (m), e (m·rad)",
            "GZ(φ) (m)",
            "dynamic lever e(φ) = ∫GZ dφ (m·rad)",
            &format!("heeling lever = {:.3} m", h.heeling.lever_m),
            "work of the heeling moment, lever × φ",
            "static angle 15.0°",
            "dynamic angle 30.0° (energy balance)",
        ],
    );
    // The original chart too.
    let s = svg("gz_plain", |a| {
        plot::draw_gz(a, &gz, Some(&h.heeling)).unwrap()
    });
    assert_has(&s, &["heel φ (deg)", "GZ(φ)"]);
}

#[test]
fn wave_profile_svg() {
    let (sc, out) = wave_run();
    let hs = api::hydrostatics(sc, None).unwrap();
    let hull = sc.load_hull(None).unwrap();
    let outline = plot::hull_outline(&hull, 80);
    assert!(outline.x_m.len() >= 70);
    assert!((outline.depth_m - hull.depth_m).abs() < 1e-12);
    // The keel is at the baseline amidships and the deck above the waterline.
    let mid = outline.x_m.len() / 2;
    assert!(
        outline.keel_z_m[mid].abs() < 0.05,
        "keel {}",
        outline.keel_z_m[mid]
    );
    assert!(outline.deck_z_m[mid] > hs.table.draft_m + 3.0);
    let s = svg("profile", |a| {
        plot::draw_wave_profile(a, out, &hs, &outline, &Style::default()).unwrap()
    });
    assert_has(
        &s,
        &[
            "x from the aft perpendicular (m)",
            "z above still water (m, exaggerated)",
            "wave elevation ζ(x)",
            "still-water level",
            &format!("crest at x/Lpp = {:.3}", out.crest_position),
            "AP",
            "FP",
            "λ = 156.1 m",
        ],
    );
}

/// The same JSON document, numbers equal to a few ulp (serde_json's default float parser is
/// not exact to the last bit).
fn same_within_round_off(a: &serde_json::Value, b: &serde_json::Value, at: &str) {
    use serde_json::Value as V;
    match (a, b) {
        (V::Number(x), V::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 4.0 * f64::EPSILON * x.abs().max(y.abs()),
                "{at}: {x} vs {y}"
            );
        }
        (V::Array(x), V::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: lengths");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                same_within_round_off(p, q, &format!("{at}[{i}]"));
            }
        }
        (V::Object(x), V::Object(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: fields");
            for (k, p) in x {
                same_within_round_off(p, &y[k], &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

/// Roll statistics made up for the chart: 200 maxima at the quantiles of a Rayleigh of
/// σ = 3°, fits near it (not equal, so that the curves differ), 600 maxima in an hour.
fn roll_stats_out() -> heelwave::outputs::RollStatsOut {
    let n = 200;
    let sigma = 3.0_f64;
    let maxima_deg = (0..n)
        .rev()
        .map(|i| sigma * (-2.0 * (1.0 - (i as f64 + 0.5) / n as f64).ln()).sqrt())
        .collect();
    let fit = |shape, scale_deg, largest_in_an_hour_deg| heelwave::outputs::MaximaFitOut {
        shape,
        scale_deg,
        largest_in_an_hour_deg,
    };
    heelwave::outputs::RollStatsOut {
        maxima_deg,
        rayleigh: fit(2.0, 4.3, 10.9),
        weibull: fit(1.8, 4.1, 12.2),
        maxima_per_hour: 600.0,
        ..Default::default()
    }
}

/// The points of every `<polyline>` of the stroke colour `colour` (`#RRGGBB`) and 2 px wide
/// (the curves; the markers' lines are thinner or thicker).
fn polylines(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| {
            p[..p.find("/>").unwrap_or(p.len())]
                .contains(&format!("stroke=\"{colour}\" stroke-width=\"2\""))
        })
        .map(|p| {
            let pts = p
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            pts.split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// The roll-maxima chart draws the fits' own formulas: Rayleigh exp(−x²/(2σ²)) with
/// σ = λ/√2 and Weibull exp(−(x/λ)^k), computed here, at the curves' points and at every
/// pixel of the drawn lines; the observed maxima at i/(n + 1); the largest roll in an hour of
/// each fit on its curve.
#[test]
fn roll_maxima_chart_draws_the_fitted_rayleigh_and_weibull_exceedance() {
    use heelwave::plot::sea_charts::{draw_roll_maxima_mapped, roll_maxima_curves};
    let r = roll_stats_out();
    let sigma = r.rayleigh.scale_deg / 2f64.sqrt();
    let rayleigh = |x: f64| (-x * x / (2.0 * sigma * sigma)).exp();
    let (k, lambda) = (r.weibull.shape, r.weibull.scale_deg);
    let weibull = |x: f64| (-(x / lambda).powf(k)).exp();

    let c = roll_maxima_curves(&r);
    // The axis: to 1.1 × the largest of the maxima and the hour's largest; the floor a decade
    // below 1/600 (the hour's level, lower than 1/201).
    assert!((c.x_range.1 - 1.1 * 12.2).abs() < 1e-12, "{:?}", c.x_range);
    assert_eq!(c.floor, 1e-4);
    let mut sorted = r.maxima_deg.clone();
    sorted.sort_by(f64::total_cmp);
    assert_eq!(c.observed.len(), 200);
    for (i, (&(x, p), m)) in c.observed.iter().zip(&sorted).enumerate() {
        assert_eq!(x, *m);
        assert!((p - (1.0 - (i + 1) as f64 / 201.0)).abs() < 1e-15);
    }
    for (curve, f, name) in [
        (&c.rayleigh, &rayleigh as &dyn Fn(f64) -> f64, "Rayleigh"),
        (&c.weibull, &weibull, "Weibull"),
    ] {
        assert!(curve.len() > 100, "{name}: {} points", curve.len());
        assert_eq!(curve[0], (0.0, 1.0), "{name}");
        for &(x, p) in curve {
            assert!(
                (p - f(x)).abs() <= 1e-12 * p.max(1e-300),
                "{name} at {x}: {p} vs {}",
                f(x)
            );
            assert!(
                p >= c.floor * (1.0 - 1e-9),
                "{name}: below the floor at {x}"
            );
        }
    }
    // Weibull at 12.2° is exp(−(12.2/4.1)^1.8) ≈ 2.5e-4, above the floor: that curve runs to
    // the axis end; the Rayleigh meets the floor at σ√(2 ln 10⁴) = 13.05°, beyond it.
    assert!((c.weibull.last().unwrap().0 - c.x_range.1).abs() < 1e-9);
    let (xh, ph) = c.hour_weibull.unwrap();
    assert_eq!(xh, 12.2);
    assert!((ph - weibull(12.2)).abs() < 1e-15);
    let (xr, pr) = c.hour_rayleigh.unwrap();
    assert!(xr == 10.9 && (pr - rayleigh(10.9)).abs() < 1e-15);
    assert_eq!(c.one_in_an_hour, Some(1.0 / 600.0));

    // The pixels drawn: every vertex of the Weibull line and of the Rayleigh dashes lies on
    // its formula within a pixel and a half (the SVG's coordinates are whole pixels).
    let mut axes = None;
    let s = svg("roll_maxima", |a| {
        axes = Some(draw_roll_maxima_mapped(a, &r, &Style::default()).unwrap());
    });
    let axes = axes.unwrap();
    assert_has(
        &s,
        &[
            "Roll maxima: probability of exceeding an amplitude",
            "roll amplitude x (deg)",
            "P(maximum &gt; x)",
            "observed maxima (200, both sides)",
            "Weibull fit: k 1.80, λ 4.10°",
            "Rayleigh fit: σ 3.04°",
            "largest roll in an hour (Weibull): 12.2°",
            "largest roll in an hour (Rayleigh): 10.9°",
            "N = 600 maxima in an hour",
        ],
    );
    let on_curve = |f: &dyn Fn(f64) -> f64, (px, py): (f64, f64)| {
        // The curve falls to the right: between its pixels 1.5 px either side, ±1.5 px.
        let (a, b) = (
            axes.py_of(f(axes.x_at(px - 1.5))),
            axes.py_of(f(axes.x_at(px + 1.5))),
        );
        py >= a.min(b) - 1.5 && py <= a.max(b) + 1.5
    };
    let weibull_px: Vec<_> = polylines(&s, "#009E73").concat();
    let rayleigh_px: Vec<_> = polylines(&s, "#D55E00").concat();
    assert!(
        weibull_px.len() > 100 && rayleigh_px.len() > 40,
        "{} {}",
        weibull_px.len(),
        rayleigh_px.len()
    );
    let legend_y = axes.corner0.1 .1 as f64 + 2.0; // the legend's samples are below the axis
    for (pts, f, name) in [
        (&weibull_px, &weibull as &dyn Fn(f64) -> f64, "Weibull"),
        (&rayleigh_px, &rayleigh, "Rayleigh"),
    ] {
        let inside: Vec<_> = pts.iter().filter(|p| p.1 <= legend_y).collect();
        assert!(inside.len() > 40, "{name}");
        for &&p in &inside {
            assert!(
                on_curve(f, p),
                "{name}: pixel {p:?} is off exp(…) (x = {:.3}°)",
                axes.x_at(p.0)
            );
        }
        // …and not on the other fit's curve everywhere (the two differ by pixels here).
        let g: &dyn Fn(f64) -> f64 = if name == "Weibull" {
            &rayleigh
        } else {
            &weibull
        };
        assert!(
            inside.iter().any(|&&p| !on_curve(g, p)),
            "{name} is also the other fit"
        );
    }
}

/// A weight moved across heels with the lever w d cos φ/Δ: `heeling` exports that curve
/// (checked against the formula, Δ the resolved ship's mass), the GZ chart draws it and its
/// work ∫l dφ = (w d/Δ) sin φ, computed here, and a shift to port is drawn mirrored with the
/// same picture; a lever as given stays the flat line and the work l φ.
#[test]
fn gz_chart_draws_a_weight_shifts_lever_as_it_varies_with_heel() {
    let (w, d) = (150.0, 8.0);
    let json = |d: f64| {
        format!(
            r#"{{"heeling":{{"cause":{{"kind":"weight_shift","weight_t":{w},"transverse_m":{d}}}}}}}"#
        )
    };
    let sc = scenario(&json(d));
    let mass = heelwave::resolve::resolve(&sc, None).unwrap().ship.mass;
    let l0 = w * 1000.0 * d / mass;
    let h = api::heeling(&sc, None).unwrap();
    assert!((h.heeling.lever_m - l0).abs() < 1e-12 * l0);
    let c = &h.lever_curve;
    assert_eq!(c.heel_deg.len(), 361);
    for (deg, l) in c.heel_deg.iter().zip(&c.lever_m) {
        let expect = l0 * deg.to_radians().cos();
        assert!((l - expect).abs() < 1e-12 * l0, "{deg}°: {l} vs {expect}");
    }
    let xmax = 80.0;
    let drawn = plot::drawn_lever(&h.heeling, Some(c), xmax);
    assert!(drawn.varies && drawn.side == 1.0);
    for (&(deg, l), &(deg_w, work)) in drawn.lever.iter().zip(&drawn.work) {
        assert_eq!(deg, deg_w);
        let r = deg.to_radians();
        // Linear between the curve's 1° points: within l0 (1°)²/8 of the cosine.
        assert!(
            (l - l0 * r.cos()).abs() < l0 * 0.0175f64.powi(2) / 8.0 + 1e-12,
            "{deg}°"
        );
        // The trapezoid rule on 0.5° of a chord-interpolated cosine: within 1e-4 of l0.
        assert!(
            (work - l0 * r.sin()).abs() < 1e-4 * l0,
            "{deg}°: {work} vs {}",
            l0 * r.sin()
        );
    }
    // To port: the mirror image, angles as magnitudes.
    let port = api::heeling(&scenario(&json(-d)), None).unwrap();
    let mirrored = plot::drawn_lever(&port.heeling, Some(&port.lever_curve), xmax);
    assert_eq!(mirrored.side, -1.0);
    for (a, b) in mirrored.lever.iter().zip(&drawn.lever) {
        assert!((a.1 - b.1).abs() < 1e-12 * l0 && a.0 == b.0);
    }
    let gz = api::gz(
        &sc,
        &GzRequest {
            heel_max_deg: xmax,
            heel_step_deg: 2.0,
        },
        None,
    )
    .unwrap();
    let svg_of = |h: &api::HeelingOut, name: &str| {
        svg(name, |a| {
            plot::draw_gz_with_lever(
                a,
                &gz,
                Some(&h.heeling),
                Some(&h.lever_curve),
                &Style::default(),
            )
            .unwrap()
        })
    };
    assert_has(
        &svg_of(&h, "gz_weight_shift"),
        &[
            &format!("heeling lever l(φ), {l0:.3} m upright"),
            "work of the heeling moment, ∫l dφ",
        ],
    );
    assert_has(
        &svg_of(&port, "gz_weight_shift_port"),
        &[&format!(
            "heeling lever l(φ), {:.3} m upright (to port, drawn mirrored)",
            -l0
        )],
    );
    // A lever as given: flat, the work l φ, the old words.
    let flat = api::heeling(&scenario(r#"{"heeling":{"lever_m":0.3}}"#), None).unwrap();
    let f = plot::drawn_lever(&flat.heeling, Some(&flat.lever_curve), xmax);
    assert!(!f.varies);
    assert!(f
        .work
        .iter()
        .all(|&(deg, w)| (w - 0.3 * deg.to_radians()).abs() < 1e-12));
    assert_has(
        &svg_of(&flat, "gz_flat"),
        &[
            "heeling lever = 0.300 m",
            "work of the heeling moment, lever × φ",
        ],
    );
}

/// The texts of a chart's `<text>` elements, in order.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// The log probability axis of the sea charts labels every decade down to its floor, the
/// lowest tick included (the exceedance chart of 99 samples: floor 1e-3; the roll-maxima
/// chart of the made-up statistics: floor 1e-4).
#[test]
fn the_log_probability_axis_labels_its_lowest_decade() {
    use heelwave::plot::sea_charts::{draw_exceedance, draw_roll_maxima_mapped};
    let r = roll_stats_out();
    let s = svg("roll_maxima_axis", |a| {
        draw_roll_maxima_mapped(a, &r, &Style::default()).unwrap();
    });
    let t = texts(&s);
    for label in ["1", "0.1", "0.01", "1e-3", "1e-4"] {
        assert!(
            t.iter().any(|x| x == label),
            "roll maxima: no label {label:?} in {t:?}"
        );
    }
    let p = heelwave::outputs::ProbabilityOut {
        dynamic_angle_deg: (0..99).map(|i| 20.0 + 0.1 * i as f64).collect(),
        exceedance_curve_deg: (0..99).map(|i| 20.0 + 0.1 * i as f64).collect(),
        exceedance_curve_probability: (0..99).map(|i| 1.0 - (i + 1) as f64 / 100.0).collect(),
        ..Default::default()
    };
    let s = svg("exceedance_axis", |a| {
        draw_exceedance(a, &p, &Style::default()).unwrap()
    });
    let t = texts(&s);
    for label in ["1", "0.1", "0.01", "1e-3"] {
        assert!(
            t.iter().any(|x| x == label),
            "exceedance: no label {label:?} in {t:?}"
        );
    }
}
