//! Charts of an irregular sea (issue 16): the sea's elevation at G with the roll over a
//! whole run (`draw_sea_record`), and the three charts of a `probability` result: the
//! histogram of the dynamic angle with the thresholds marked (`draw_angle_histogram`), the
//! exceedance curve P(angle > x) on a log scale with its confidence band and each
//! threshold's estimate and interval (`draw_exceedance`), and how the estimates converge
//! with the number of samples (`draw_convergence`).
//! Depends on: plotters, `outputs` (the `simulate()` and `probability()` results),
//! `plot::style`, `plot::roll` (the two-axis time chart).

use super::roll::{draw_two_axes, Axis};
use super::style::{fit_caption, tick_format, with_legend, Entry, Frame, Mark, Style};
use super::{err, PlotResult, PALETTE};
use crate::outputs::{ProbabilityOut, SimulationOut};
use plotters::coord::Shift;
use plotters::prelude::*;

const GREY: RGBColor = RGBColor(90, 90, 90);

/// Colour of the threshold `k` of a result (the palette after the curve's colour).
fn threshold_colour(k: usize) -> RGBColor {
    PALETTE[1 + k % (PALETTE.len() - 1)]
}

fn range_of(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let (lo, hi) = if hi - lo < 1e-6 {
        (lo - 1.0, hi + 1.0)
    } else {
        (lo, hi)
    };
    let d = 0.08 * (hi - lo);
    (lo - d, hi + d)
}

/// The sea's elevation at G (m, left axis) and the roll (deg, right axis) over the whole
/// run, the moment's onset marked: what the ship met and how it answered.
pub fn draw_sea_record<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sim: &SimulationOut,
    style: &Style,
) -> PlotResult {
    let t = &sim.series.t_s;
    let pts = |ys: &[f64]| -> Vec<(f64, f64)> {
        t.iter()
            .zip(ys)
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (*a, *b))
            .collect()
    };
    let eta = pts(&sim.series.wave_elevation_at_g_m);
    let roll = pts(&sim.series.roll_deg);
    let t0 = t.first().copied().unwrap_or(0.0);
    let t1 = t.last().copied().filter(|x| *x > t0).unwrap_or(t0 + 1.0);
    let (e0, e1) = range_of(eta.iter().map(|p| p.1));
    let (r0, r1) = range_of(roll.iter().map(|p| p.1));
    let hs = sim.sea_state.as_ref().map(|x| x.hs_m);
    let entries: Vec<Entry> = vec![
        (
            Mark::Line(PALETTE[5], 1.5),
            match hs {
                Some(h) => format!("sea elevation at G (m, up +; Hs {h:.2} m), left axis"),
                None => "wave elevation at G (m, up +), left axis".into(),
            },
        ),
        (
            Mark::Line(PALETTE[0], 2.0),
            "roll φ (deg, starboard down +), right axis".into(),
        ),
        (
            Mark::Dashed(GREY, 1.5),
            format!("moment on at t = {:.1} s", sim.t_moment_s),
        ),
    ];
    let caption = fit_caption(
        area,
        style,
        17.0,
        &[
            "Sea elevation at G and the roll over the whole run".into(),
            "Sea at G and roll".into(),
        ],
    );
    with_legend(area, style, &entries, |top| {
        draw_two_axes(
            top,
            style,
            &caption,
            ((t0, t1), sim.t_moment_s),
            Axis {
                desc: "elevation at G (m)",
                range: (e0, e1),
                points: eta,
                stroke: (PALETTE[5], 1.5),
            },
            Axis {
                desc: "roll φ (deg)",
                range: (r0, r1),
                points: roll,
                stroke: (PALETTE[0], 2.0),
            },
        )
    })
}

/// The thresholds of a result that fall inside [lo, hi] (deg), with their colours.
fn thresholds_in(p: &ProbabilityOut, lo: f64, hi: f64) -> Vec<(usize, f64, String)> {
    p.exceedance
        .iter()
        .enumerate()
        .filter(|(_, e)| e.threshold_deg >= lo && e.threshold_deg <= hi)
        .map(|(k, e)| (k, e.threshold_deg, e.name.clone()))
        .collect()
}

/// Histogram of the dynamic angle of the branches that did not capsize, the thresholds
/// inside its range as dashed lines; the capsizes are counted in the legend.
pub fn draw_angle_histogram<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &ProbabilityOut,
    style: &Style,
) -> PlotResult {
    let edges = &p.histogram_edges_deg;
    let counts = &p.histogram_counts;
    let (x0, x1) = if edges.len() >= 2 {
        let (a, b) = (edges[0], edges[edges.len() - 1]);
        let d = 0.05 * (b - a).max(1.0);
        (a - d, b + d)
    } else {
        (0.0, 1.0)
    };
    let top_count = counts.iter().copied().max().unwrap_or(0).max(1) as f64;
    let n = p.dynamic_angle_deg.len();
    let capsizes = p.capsized.iter().filter(|c| **c).count();
    let marks = thresholds_in(p, x0, x1);
    let mut entries: Vec<Entry> = vec![(
        Mark::Fill(PALETTE[0]),
        format!(
            "onsets by dynamic angle ({} of {n}; {capsizes} capsized)",
            n - capsizes
        ),
    )];
    for (k, a, name) in &marks {
        entries.push((
            Mark::Dashed(threshold_colour(*k), 2.0),
            format!("{name} ({a:.1}°)"),
        ));
    }
    if let Some(e) = p.energy_balance_dynamic_angle_deg {
        if e >= x0 && e <= x1 {
            entries.push((Mark::Dashed(BLACK, 1.5), format!("still water {e:.1}°")));
        }
    }
    let frame = Frame {
        label_room: (46.0, 58.0),
        ..Frame::new(
            fit_caption(
                area,
                style,
                17.0,
                &[
                    "Dynamic angle of the moment switched on at random instants".into(),
                    "Dynamic angle: histogram".into(),
                ],
            ),
            (x0, x1),
            (0.0, top_count * 1.12),
            "dynamic angle towards the moment (deg)",
            "onsets",
        )
    };
    with_legend(area, style, &entries, |top| {
        // The grid first, the bars over it.
        let mut chart = frame.draw(top, style)?;
        chart
            .draw_series(edges.windows(2).zip(counts).map(|(w, c)| {
                Rectangle::new(
                    [(w[0], 0.0), (w[1], *c as f64)],
                    PALETTE[0].mix(0.75).filled(),
                )
            }))
            .map_err(err)?;
        chart
            .draw_series(edges.windows(2).zip(counts).map(|(w, c)| {
                Rectangle::new([(w[0], 0.0), (w[1], *c as f64)], style.stroke(WHITE, 1.0))
            }))
            .map_err(err)?;
        let y1 = top_count * 1.12;
        for (k, a, _) in &marks {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(*a, 0.0), (*a, y1)],
                    style.ipx(7.0),
                    style.ipx(4.0),
                    style.stroke(threshold_colour(*k), 2.0),
                ))
                .map_err(err)?;
        }
        if let Some(e) = p
            .energy_balance_dynamic_angle_deg
            .filter(|e| *e >= x0 && *e <= x1)
        {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(e, 0.0), (e, y1)],
                    style.ipx(4.0),
                    style.ipx(4.0),
                    style.stroke(BLACK, 1.5),
                ))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// Lowest probability of a log axis for n samples: a decade below 1/(n + 1).
fn p_floor(n: usize) -> f64 {
    let p = 1.0 / (n as f64 + 1.0);
    10f64.powf((p.log10() - 0.3).floor())
}

/// Tick labels of a log probability axis: 1, 0.1, 0.01, 1e-3, …
fn p_label(v: &f64) -> String {
    if *v >= 0.01 {
        format!("{}", (v * 1000.0).round() / 1000.0)
    } else {
        format!("{v:.0e}")
    }
}

/// The exceedance curve P(angle > x) (log scale) with its confidence band, each
/// threshold's estimate as a dot with its interval (a whisker), and the thresholds.
pub fn draw_exceedance<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &ProbabilityOut,
    style: &Style,
) -> PlotResult {
    let n = p.dynamic_angle_deg.len().max(1);
    let floor = p_floor(n);
    let clamp = |v: f64| v.max(floor).min(1.0);
    let (mut x0, mut x1) = range_of(
        p.exceedance_curve_deg
            .iter()
            .copied()
            .chain(p.exceedance_band_deg.iter().copied()),
    );
    // The thresholds within reach of the samples are shown; far ones only stretch the axis.
    for e in &p.exceedance {
        if e.threshold_deg < x1 + 0.5 * (x1 - x0) {
            x1 = x1.max(e.threshold_deg + 0.03 * (x1 - x0));
            x0 = x0.min(e.threshold_deg - 0.03 * (x1 - x0));
        }
    }
    let curve: Vec<(f64, f64)> = p
        .exceedance_curve_deg
        .iter()
        .zip(&p.exceedance_curve_probability)
        .map(|(x, y)| (*x, clamp(*y)))
        .collect();
    let upper: Vec<(f64, f64)> = p
        .exceedance_band_deg
        .iter()
        .zip(&p.exceedance_band_upper)
        .map(|(x, y)| (*x, clamp(*y)))
        .collect();
    let lower: Vec<(f64, f64)> = p
        .exceedance_band_deg
        .iter()
        .zip(&p.exceedance_band_lower)
        .map(|(x, y)| (*x, clamp(*y)))
        .collect();
    let confidence = p.exceedance.first().map_or(0.95, |e| e.confidence);
    let marks = thresholds_in(p, x0, x1);
    let mut entries: Vec<Entry> = vec![
        (
            Mark::Line(PALETTE[0], 2.0),
            format!("P(angle > x), {n} samples"),
        ),
        (
            Mark::Fill(RGBColor(200, 220, 240)),
            format!("{:.0} % confidence band", 100.0 * confidence),
        ),
    ];
    for (k, a, name) in &marks {
        let e = &p.exceedance[*k];
        entries.push((
            Mark::Dot(threshold_colour(*k)),
            format!(
                "{name} {a:.1}°: {} [{}, {}]",
                p_label(&e.probability),
                p_label(&e.lower),
                p_label(&e.upper)
            ),
        ));
    }
    let beyond: Vec<String> = p
        .exceedance
        .iter()
        .filter(|e| e.threshold_deg < x0 || e.threshold_deg > x1)
        .map(|e| {
            if e.exceed == 0 {
                format!("{} P ≤ {}", e.name, p_label(&e.upper))
            } else {
                format!(
                    "{} P {} [{}, {}]",
                    e.name,
                    p_label(&e.probability),
                    p_label(&e.lower),
                    p_label(&e.upper)
                )
            }
        })
        .collect();
    // One entry each, so that the legend wraps between them on a narrow screen.
    for (i, b) in beyond.into_iter().enumerate() {
        let text = if i == 0 {
            format!("off the chart: {b}")
        } else {
            b
        };
        entries.push((Mark::Line(WHITE, 1.0), text));
    }
    let caption = fit_caption(
        area,
        style,
        17.0,
        &[
            "Probability that the dynamic angle exceeds x".into(),
            "P(angle > x)".into(),
        ],
    );
    let fx = tick_format(x0, x1);
    with_legend(area, style, &entries, |top| {
        let mut chart = ChartBuilder::on(top)
            .caption(caption, style.font(17.0))
            .margin(style.px(10.0))
            .margin_right(style.px(18.0))
            .x_label_area_size(style.px(42.0))
            .y_label_area_size(style.px(62.0))
            .build_cartesian_2d(x0..x1, (floor..1.0).log_scale())
            .map_err(err)?;
        // The band: the region between the lower and the upper curve, filled.
        if upper.len() >= 2 {
            let mut poly = upper.clone();
            poly.extend(lower.iter().rev().copied());
            chart
                .draw_series(std::iter::once(Polygon::new(
                    poly,
                    RGBColor(200, 220, 240).filled(),
                )))
                .map_err(err)?;
        }
        chart
            .configure_mesh()
            .x_desc("dynamic angle x (deg)")
            .y_desc("P(angle > x)")
            .x_label_formatter(&fx)
            .y_label_formatter(&p_label)
            .label_style(style.font(13.0))
            .axis_desc_style(style.font(14.0))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(210, 210, 210))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(curve, style.stroke(PALETTE[0], 2.0)))
            .map_err(err)?;
        for (k, a, _) in &marks {
            let e = &p.exceedance[*k];
            let c = threshold_colour(*k);
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(*a, floor), (*a, 1.0)],
                    style.ipx(6.0),
                    style.ipx(5.0),
                    style.stroke(c, 1.0),
                ))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(*a, clamp(e.lower)), (*a, clamp(e.upper))],
                    style.stroke(c, 3.0),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Circle::new(
                    (*a, clamp(e.probability)),
                    style.ipx(5.0),
                    c.filled(),
                )))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// How each threshold's estimate converges with the number of samples (log scale), with
/// its interval as a band; for the thresholds no sample reached, the upper end of their
/// interval (dashed).
pub fn draw_convergence<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &ProbabilityOut,
    style: &Style,
) -> PlotResult {
    let n = p.dynamic_angle_deg.len().max(2);
    let shown: Vec<usize> = p
        .exceedance
        .iter()
        .enumerate()
        .filter(|(_, e)| e.exceed > 0)
        .map(|(k, _)| k)
        .collect();
    let mut entries: Vec<Entry> = shown
        .iter()
        .map(|&k| {
            let e = &p.exceedance[k];
            (
                Mark::Line(threshold_colour(k), 2.0),
                format!("P(angle > {}) with its interval", e.name),
            )
        })
        .collect();
    // Thresholds no sample passed share one curve: the upper end of their interval, falling
    // as the samples grow (what can be claimed from zero exceedances).
    let never_k = p.exceedance.iter().position(|e| e.exceed == 0);
    if never_k.is_some() {
        entries.push((
            Mark::Dashed(GREY, 2.0),
            "upper end of the interval, none exceeded".to_string(),
        ));
    }
    let caption = fit_caption(
        area,
        style,
        17.0,
        &[
            "Convergence of the estimates with the number of samples".into(),
            "Convergence with N".into(),
        ],
    );
    let frame = Frame {
        label_room: (42.0, 58.0),
        ..Frame::new(
            caption,
            (1.0, n as f64),
            (0.0, 1.0),
            "samples n",
            "P(angle > threshold)",
        )
    };
    with_legend(area, style, &entries, |top| {
        let mut chart = ChartBuilder::on(top)
            .caption(frame.caption.as_str(), style.font(17.0))
            .margin(style.px(10.0))
            .margin_right(style.px(18.0))
            .x_label_area_size(style.px(42.0))
            .y_label_area_size(style.px(58.0))
            .build_cartesian_2d((1.0..n as f64).log_scale(), 0.0..1.0)
            .map_err(err)?;
        for &k in &shown {
            let Some(c) = p.convergence.get(k) else {
                continue;
            };
            let colour = threshold_colour(k);
            let at = |v: &[f64]| -> Vec<(f64, f64)> {
                c.n.iter().zip(v).map(|(m, y)| (*m as f64, *y)).collect()
            };
            let mut poly = at(&c.upper);
            poly.extend(at(&c.lower).into_iter().rev());
            if poly.len() >= 4 {
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        poly,
                        colour.mix(0.15).filled(),
                    )))
                    .map_err(err)?;
            }
        }
        chart
            .configure_mesh()
            .x_desc(frame.x_desc)
            .y_desc(frame.y_desc)
            .x_label_formatter(&|v: &f64| format!("{v:.0}"))
            .y_label_formatter(&tick_format(0.0, 1.0))
            .label_style(style.font(13.0))
            .axis_desc_style(style.font(14.0))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(210, 210, 210))
            .draw()
            .map_err(err)?;
        if let Some(c) = never_k.and_then(|k| p.convergence.get(k)) {
            let pts: Vec<(f64, f64)> =
                c.n.iter()
                    .zip(&c.upper)
                    .map(|(m, y)| (*m as f64, *y))
                    .collect();
            chart
                .draw_series(DashedLineSeries::new(
                    pts,
                    style.ipx(7.0),
                    style.ipx(4.0),
                    style.stroke(GREY, 2.0),
                ))
                .map_err(err)?;
        }
        for &k in &shown {
            let Some(c) = p.convergence.get(k) else {
                continue;
            };
            let pts: Vec<(f64, f64)> =
                c.n.iter()
                    .zip(&c.probability)
                    .map(|(m, y)| (*m as f64, *y))
                    .collect();
            chart
                .draw_series(LineSeries::new(pts, style.stroke(threshold_colour(k), 2.0)))
                .map_err(err)?;
        }
        Ok(())
    })
}
