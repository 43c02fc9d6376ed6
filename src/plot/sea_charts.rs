//! Charts of an irregular sea (issue 16): the sea's elevation at G with the roll over a
//! whole run (`draw_sea_record`), and the three charts of a `probability` result: the
//! histogram of the dynamic angle with the thresholds marked (`draw_angle_histogram`), the
//! exceedance curve P(angle > x) on a log scale with its confidence band and each
//! threshold's estimate and interval (`draw_exceedance`), and how the estimates converge
//! with the number of samples (`draw_convergence`); and of a `roll-stats` result: the roll
//! maxima's exceedance with the fitted Rayleigh and Weibull curves and the largest roll in
//! an hour (`draw_roll_maxima`, its curves in data coordinates from `roll_maxima_curves`).
//! Depends on: plotters, `outputs` (the `simulate()`, `probability()` and `rollStats()`
//! results), `sea::statistics` (the plotting position and the Weibull exceedance),
//! `plot::style`, `plot::roll` (the two-axis time chart).

use super::roll::{draw_two_axes, Axis};
use super::style::{fit_caption, tick_format, with_legend, Entry, Frame, Mark, Style};
use super::{err, PlotResult, PALETTE};
use crate::outputs::{MaximaFitOut, ProbabilityOut, RollStatsOut, SimulationOut};
use crate::sea::statistics::{Empirical, Weibull};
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
    if *v == 0.0 {
        "0".to_string()
    } else if *v >= 0.01 {
        format!("{}", (v * 1000.0).round() / 1000.0)
    } else {
        format!("{v:.0e}")
    }
}

/// A threshold's estimate in words for a legend: "40°: P = 0.12 (95 % interval 0.05 to
/// 0.22)", or "40°: not exceeded in 120 samples, P at most 0.036" when no sample passed it.
fn exceedance_words(label: &str, e: &crate::outputs::ExceedanceOut) -> String {
    if e.exceed == 0 {
        format!(
            "{label}: not exceeded in {} samples, P at most {}",
            e.n,
            p_label(&e.upper)
        )
    } else {
        format!(
            "{label}: P = {} ({:.0} % interval {} to {})",
            p_label(&e.probability),
            100.0 * e.confidence,
            p_label(&e.lower),
            p_label(&e.upper)
        )
    }
}

/// The axes of a chart of exceedance probabilities: `x` linear, P on a log scale from
/// `floor` to 1, its ticks at the decades (labelled) and their multiples 2 to 9 (grid).
type LogP = Cartesian2d<
    plotters::coord::types::RangedCoordf64,
    plotters::coord::combinators::WithKeyPoints<LogCoord<f64>>,
>;

/// The decades from `floor` (a decade) to 1 and the multiples 2–9 of each below 1. Given
/// explicitly: plotters' own log key points start above the range's lower end when that
/// end is a decade computed in floating point (10^k a few ulps off), so the lowest decade
/// went unlabelled.
fn p_ticks(floor: f64) -> (Vec<f64>, Vec<f64>) {
    let lowest = floor.log10().round() as i32;
    let decades: Vec<f64> = (lowest..=0).map(|k| 10f64.powi(k)).collect();
    let multiples = (lowest..0)
        .flat_map(|k| (2..10).map(move |m| m as f64 * 10f64.powi(k)))
        .collect();
    (decades, multiples)
}

/// A chart with a log probability axis from `floor` to 1 over `x` on `top`, captioned.
fn log_p_chart<'a, DB: DrawingBackend>(
    top: &'a DrawingArea<DB, Shift>,
    style: &Style,
    caption: &str,
    (x0, x1): (f64, f64),
    floor: f64,
) -> Result<ChartContext<'a, DB, LogP>, String> {
    ChartBuilder::on(top)
        .caption(caption, style.font(17.0))
        .margin(style.px(10.0))
        .margin_right(style.px(18.0))
        .x_label_area_size(style.px(42.0))
        .y_label_area_size(style.px(62.0))
        .build_cartesian_2d(x0..x1, {
            let (decades, multiples) = p_ticks(floor);
            // The range starts at the decade itself, so that its tick is inside it.
            (decades[0]..1.0)
                .log_scale()
                .with_key_points(decades)
                .with_light_points(multiples)
        })
        .map_err(err)
}

/// The grid and the axes of a [`log_p_chart`], probabilities labelled 1, 0.1, …, 1e-3.
fn log_p_mesh<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, LogP>,
    style: &Style,
    (x_desc, y_desc): (&str, &str),
    (x0, x1): (f64, f64),
) -> PlotResult {
    let fx = tick_format(x0, x1);
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&fx)
        .y_label_formatter(&p_label)
        .label_style(style.font(13.0))
        .axis_desc_style(style.font(14.0))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(err)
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
        // A threshold named by its angle ("40°") is not followed by the angle again.
        let label = if name.ends_with('°') {
            name.to_string()
        } else {
            format!("{name} {a:.1}°")
        };
        entries.push((Mark::Dot(threshold_colour(*k)), exceedance_words(&label, e)));
    }
    let beyond: Vec<String> = p
        .exceedance
        .iter()
        .filter(|e| e.threshold_deg < x0 || e.threshold_deg > x1)
        .map(|e| exceedance_words(&e.name, e))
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
    with_legend(area, style, &entries, |top| {
        let mut chart = log_p_chart(top, style, &caption, (x0, x1), floor)?;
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
        log_p_mesh(
            &mut chart,
            style,
            ("dynamic angle x (deg)", "P(angle > x)"),
            (x0, x1),
        )?;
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

/// Samples of each fitted curve over the chart's amplitude range.
const FIT_POINTS: usize = 241;

/// The roll-maxima chart in its data coordinates (amplitude deg, probability).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RollMaximaCurves {
    /// The observed maxima at Weibull's plotting position: (x_(i), 1 − i/(n + 1)).
    pub observed: Vec<(f64, f64)>,
    /// The fitted Rayleigh exceedance exp(−x²/(2σ²)), σ = λ/√2, down to the axis floor.
    pub rayleigh: Vec<(f64, f64)>,
    /// The fitted Weibull exceedance exp(−(x/λ)^k), down to the axis floor.
    pub weibull: Vec<(f64, f64)>,
    /// The most probable largest roll in an hour of each fit, on its curve: (x, P(x)),
    /// Rayleigh then Weibull (absent when not finite).
    pub hour_rayleigh: Option<(f64, f64)>,
    /// See `hour_rayleigh`.
    pub hour_weibull: Option<(f64, f64)>,
    /// 1/N, N the maxima in an hour (absent when not finite).
    pub one_in_an_hour: Option<f64>,
    /// The amplitude axis (deg).
    pub x_range: (f64, f64),
    /// The lowest probability of the log axis.
    pub floor: f64,
}

/// The Weibull of a fit as the output gives it (scale in deg, so amplitudes in deg).
fn fit_of(f: &MaximaFitOut) -> Option<Weibull> {
    (f.shape.is_finite() && f.shape > 0.0 && f.scale_deg.is_finite() && f.scale_deg > 0.0)
        .then_some(Weibull {
            shape: f.shape,
            scale: f.scale_deg,
        })
}

/// A decade at or below `p` with a little room: the floor of a log probability axis.
fn decade_below(p: f64) -> f64 {
    10f64.powf((p.log10() - 0.3).floor())
}

/// The curves of [`draw_roll_maxima`]: the observed maxima, each fit's exceedance sampled
/// from 0 to the axis end (stopped where it falls below the floor, its last point on it),
/// and the largest roll in an hour on each fit's curve.
pub fn roll_maxima_curves(r: &RollStatsOut) -> RollMaximaCurves {
    let observed = Empirical::new(&r.maxima_deg)
        .map(|e| e.exceedance_curve())
        .unwrap_or_default();
    let n = observed.len();
    let per_hour = r.maxima_per_hour;
    let one_in_an_hour = (per_hour.is_finite() && per_hour >= 1.0).then(|| 1.0 / per_hour);
    let floor = decade_below((1.0 / (n as f64 + 1.0)).min(one_in_an_hour.unwrap_or(1.0)));
    let (ray, wei) = (fit_of(&r.rayleigh), fit_of(&r.weibull));
    let hour = |f: &MaximaFitOut, w: Option<Weibull>| {
        w.filter(|_| f.largest_in_an_hour_deg.is_finite() && f.largest_in_an_hour_deg > 0.0)
            .map(|w| {
                (
                    f.largest_in_an_hour_deg,
                    w.exceedance(f.largest_in_an_hour_deg),
                )
            })
    };
    let (hour_rayleigh, hour_weibull) = (hour(&r.rayleigh, ray), hour(&r.weibull, wei));
    let top = observed
        .iter()
        .map(|p| p.0)
        .chain(hour_rayleigh.map(|h| h.0))
        .chain(hour_weibull.map(|h| h.0))
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    let x1 = if top > 0.0 { 1.1 * top } else { 1.0 };
    let curve = |w: Option<Weibull>| -> Vec<(f64, f64)> {
        let Some(w) = w else { return Vec::new() };
        let mut pts = Vec::with_capacity(FIT_POINTS);
        for i in 0..FIT_POINTS {
            let x = x1 * i as f64 / (FIT_POINTS - 1) as f64;
            let p = w.exceedance(x);
            if p < floor {
                // The last point where the curve meets the floor.
                pts.push((w.quantile(1.0 - floor), floor));
                break;
            }
            pts.push((x, p));
        }
        pts
    };
    RollMaximaCurves {
        rayleigh: curve(ray),
        weibull: curve(wei),
        observed,
        hour_rayleigh,
        hour_weibull,
        one_in_an_hour,
        x_range: (0.0, x1),
        floor,
    }
}

/// The roll maxima of a `rollStats()` result as the probability of exceeding an amplitude
/// (log scale): the observed maxima at their plotting position, the fitted Rayleigh (dashed)
/// and Weibull curves, the most probable largest roll in an hour of each fit marked on its
/// curve, and the level 1/N of one maximum in an hour's N.
pub fn draw_roll_maxima<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &RollStatsOut,
    style: &Style,
) -> PlotResult {
    draw_roll_maxima_mapped(area, r, style).map(drop)
}

/// The axes of the roll-maxima chart as drawn, from two corners of its plotting area:
/// backend pixels from the amplitude (deg) and from the log probability.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollMaximaAxes {
    /// (x, log10 P) at one corner, and its pixel.
    pub corner0: ((f64, f64), (i32, i32)),
    /// The opposite corner, and its pixel.
    pub corner1: ((f64, f64), (i32, i32)),
}

impl RollMaximaAxes {
    /// The amplitude (deg) at the horizontal pixel `px`.
    pub fn x_at(&self, px: f64) -> f64 {
        let ((x0, _), (p0, _)) = self.corner0;
        let ((x1, _), (p1, _)) = self.corner1;
        x0 + (px - p0 as f64) * (x1 - x0) / (p1 - p0) as f64
    }

    /// The vertical pixel of the probability `p`.
    pub fn py_of(&self, p: f64) -> f64 {
        let ((_, l0), (_, q0)) = self.corner0;
        let ((_, l1), (_, q1)) = self.corner1;
        q0 as f64 + (p.log10() - l0) * (q1 - q0) as f64 / (l1 - l0)
    }
}

/// [`draw_roll_maxima`], returning the chart's axes (to check the pixels drawn against the
/// fits' formulas).
pub fn draw_roll_maxima_mapped<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &RollStatsOut,
    style: &Style,
) -> Result<RollMaximaAxes, String> {
    let c = roll_maxima_curves(r);
    let (ray_c, wei_c, obs_c) = (PALETTE[1], PALETTE[2], PALETTE[0]);
    let n = c.observed.len();
    let mut entries: Vec<Entry> = vec![(
        Mark::Dot(obs_c),
        format!("observed maxima ({n}, both sides), at i/(n + 1)"),
    )];
    if !c.weibull.is_empty() {
        entries.push((
            Mark::Line(wei_c, 2.0),
            format!(
                "Weibull fit: k {:.2}, λ {:.2}°",
                r.weibull.shape, r.weibull.scale_deg
            ),
        ));
    }
    if !c.rayleigh.is_empty() {
        entries.push((
            Mark::Dashed(ray_c, 2.0),
            format!(
                "Rayleigh fit: σ {:.2}°",
                r.rayleigh.scale_deg / std::f64::consts::SQRT_2
            ),
        ));
    }
    for (h, colour, name) in [
        (c.hour_weibull, wei_c, "Weibull"),
        (c.hour_rayleigh, ray_c, "Rayleigh"),
    ] {
        if let Some((x, _)) = h {
            entries.push((
                Mark::Cross(colour),
                format!("largest roll in an hour ({name}): {x:.1}°"),
            ));
        }
    }
    if let Some(q) = c.one_in_an_hour {
        entries.push((
            Mark::Dashed(GREY, 1.0),
            format!("1/N: N = {:.0} maxima in an hour", 1.0 / q),
        ));
    }
    let caption = fit_caption(
        area,
        style,
        17.0,
        &[
            "Roll maxima: probability of exceeding an amplitude".into(),
            "P(roll maximum > x)".into(),
        ],
    );
    let (x0, x1) = c.x_range;
    let floor = c.floor;
    let mut axes = None;
    with_legend(area, style, &entries, |top| {
        let mut chart = log_p_chart(top, style, &caption, (x0, x1), floor)?;
        log_p_mesh(
            &mut chart,
            style,
            ("roll amplitude x (deg)", "P(maximum > x)"),
            (x0, x1),
        )?;
        if let Some(q) = c.one_in_an_hour {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(x0, q), (x1, q)],
                    style.ipx(5.0),
                    style.ipx(4.0),
                    style.stroke(GREY, 1.0),
                ))
                .map_err(err)?;
        }
        chart
            .draw_series(
                c.observed
                    .iter()
                    .map(|&(x, p)| Circle::new((x, p), style.ipx(3.0), obs_c.mix(0.8).filled())),
            )
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                c.weibull.iter().copied(),
                style.stroke(wei_c, 2.0),
            ))
            .map_err(err)?;
        chart
            .draw_series(DashedLineSeries::new(
                c.rayleigh.iter().copied(),
                style.ipx(7.0),
                style.ipx(4.0),
                style.stroke(ray_c, 2.0),
            ))
            .map_err(err)?;
        for (h, colour) in [(c.hour_weibull, wei_c), (c.hour_rayleigh, ray_c)] {
            let Some((x, p)) = h else { continue };
            let p = p.max(floor);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(x, floor), (x, p)],
                    style.stroke(colour, 1.0),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Cross::new(
                    (x, p),
                    style.ipx(6.0),
                    style.stroke(colour, 2.5),
                )))
                .map_err(err)?;
        }
        let corner = |x: f64, p: f64| ((x, p.log10()), chart.backend_coord(&(x, p)));
        axes = Some(RollMaximaAxes {
            corner0: corner(x0, floor),
            corner1: corner(x1, 1.0),
        });
        Ok(())
    })?;
    axes.ok_or_else(|| "the roll-maxima chart was not drawn".to_string())
}
