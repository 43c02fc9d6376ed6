//! Time histories of a run: the roll with the moment's onset, the still-water static angle
//! and the dynamic-angle peak marked (`draw_roll`), and heave and pitch on two axes
//! (`draw_motions`, drawn by `draw_two_axes`, which the sea chart shares). The window starts a little before the onset: the start-up before it
//! (ramping the wave in and settling) is in the data but says nothing about the response.
//! Depends on: plotters, `outputs` (the `simulate()` result), `plot::style`.

use super::style::{fit_caption, tick_format, with_legend, Chart2d, Entry, Frame, Mark, Style};
use super::{err, PlotResult, PALETTE};
use crate::outputs::SimulationOut;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Seconds of the start-up shown before the onset.
pub const BEFORE_ONSET_S: f64 = 25.0;

const GREY: RGBColor = RGBColor(90, 90, 90);
/// Red of warnings (capsize).
pub const RED: RGBColor = RGBColor(192, 30, 30);

/// Time window of the charts: from shortly before the onset to the end of the series.
fn window(sim: &SimulationOut) -> (f64, f64) {
    let t = &sim.series.t_s;
    let first = t.first().copied().unwrap_or(0.0);
    let last = t.last().copied().unwrap_or(first + 1.0);
    let t0 = (sim.t_moment_s - BEFORE_ONSET_S).max(first);
    let t1 = if last > t0 { last } else { t0 + 1.0 };
    (t0, t1)
}

/// Points (t, y) of a column inside the window.
fn points(sim: &SimulationOut, ys: &[f64], (t0, t1): (f64, f64)) -> Vec<(f64, f64)> {
    sim.series
        .t_s
        .iter()
        .zip(ys)
        .filter(|(t, y)| **t >= t0 && **t <= t1 && y.is_finite())
        .map(|(t, y)| (*t, *y))
        .collect()
}

/// Time the moment is switched off again (a pulse), if it is within the series.
fn moment_off(sim: &SimulationOut) -> Option<f64> {
    let s = &sim.series;
    let lever = sim.lever_m.abs();
    if lever <= 0.0 {
        return None;
    }
    s.t_s
        .iter()
        .zip(&s.heeling_lever_m)
        .skip_while(|(t, _)| **t <= sim.t_moment_s + 1e-6)
        .find(|(_, l)| l.abs() < 0.01 * lever)
        .map(|(t, _)| *t)
}

fn nice_range(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
    let (lo, hi) = if hi - lo < 1e-6 {
        (lo - 1.0, hi + 1.0)
    } else {
        (lo, hi)
    };
    let d = (hi - lo) * pad;
    (lo - d, hi + d)
}

/// Roll time history with the onset, the static angle, the energy-balance angle and the
/// dynamic-angle peak marked; a capsize is written across the chart.
pub fn draw_roll<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sim: &SimulationOut,
    style: &Style,
) -> PlotResult {
    let win = window(sim);
    let roll = points(sim, &sim.series.roll_deg, win);
    let mut lo = roll.iter().map(|p| p.1).fold(0.0f64, f64::min);
    let mut hi = roll.iter().map(|p| p.1).fold(0.0f64, f64::max);
    for a in [
        sim.static_angle_deg,
        sim.energy_balance_dynamic_angle_deg,
        sim.dynamic_angle_deg,
    ]
    .into_iter()
    .flatten()
    {
        lo = lo.min(a);
        hi = hi.max(a);
    }
    let frame = Frame::new(
        roll_caption(area, sim, style),
        win,
        nice_range(lo, hi, 0.08),
        "time t (s)",
        "roll φ (deg, starboard down +)",
    );
    let off = moment_off(sim);
    with_legend(area, style, &roll_legend(sim, off), |top| {
        let mut chart = frame.draw(top, style)?;
        draw_roll_marks(&mut chart, sim, off, &frame, style)?;
        chart
            .draw_series(LineSeries::new(roll, style.stroke(PALETTE[0], 2.0)))
            .map_err(err)?;
        draw_peak(&mut chart, sim, style)?;
        if sim.capsized {
            let t = sim.capsize_time_s.unwrap_or(win.1);
            let text = format!(
                "CAPSIZED at t = {t:.1} s (roll passed {:.0}°)",
                sim.capsize_angle_deg
            );
            let s = |v: f64| style.ipx(v);
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((win.0, frame.y.1))
                        + Text::new(text, (s(12.0), s(10.0)), style.bold(18.0).color(&RED)),
                ))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// The roll chart's caption: the largest and mean roll, or the capsize.
fn roll_caption<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sim: &SimulationOut,
    style: &Style,
) -> String {
    let captions: [String; 2] = if sim.capsized {
        [
            "Roll after the heeling moment — CAPSIZED".into(),
            "Roll — CAPSIZED".into(),
        ]
    } else {
        let (m, r) = (sim.max_roll_deg, sim.mean_roll_deg);
        [
            format!("Roll after the heeling moment: largest {m:.1}°, mean {r:.1}°"),
            format!("Roll: largest {m:.1}°, mean {r:.1}°"),
        ]
    };
    fit_caption(area, style, 17.0, &captions)
}

/// The roll chart's legend; `off` is the end of a pulse moment.
fn roll_legend(sim: &SimulationOut, off: Option<f64>) -> Vec<Entry> {
    let mut entries: Vec<Entry> = vec![
        (Mark::Line(PALETTE[0], 2.0), "roll φ(t)".into()),
        (
            Mark::Dashed(GREY, 1.5),
            format!("moment on at t = {:.1} s", sim.t_moment_s),
        ),
    ];
    if let Some(t) = off {
        entries.push((
            Mark::Dashed(PALETTE[2], 1.5),
            format!("moment off at t = {t:.1} s"),
        ));
    }
    if let Some(a) = sim.static_angle_deg {
        entries.push((
            Mark::Dashed(PALETTE[3], 2.0),
            format!("static angle {a:.1}° (still water)"),
        ));
    }
    if let Some(a) = sim.energy_balance_dynamic_angle_deg {
        entries.push((
            Mark::Dashed(PALETTE[4], 1.5),
            format!("energy-balance angle {a:.1}° (still water)"),
        ));
    }
    match (sim.dynamic_angle_deg, sim.t_peak_s) {
        (Some(a), Some(t)) => entries.push((
            Mark::Dot(PALETTE[1]),
            format!("dynamic angle {a:.1}° at t = {t:.1} s"),
        )),
        _ => entries.push((Mark::Dot(PALETTE[1]), "no dynamic-angle peak".into())),
    }
    entries
}

/// The zero line, the onset (and end of a pulse) and the still-water angles, dashed.
fn draw_roll_marks<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    sim: &SimulationOut,
    off: Option<f64>,
    frame: &Frame,
    style: &Style,
) -> PlotResult {
    let s = |v: f64| style.ipx(v);
    let ((t0, t1), (ylo, yhi)) = (frame.x, frame.y);
    let hline = |y: f64, c: RGBColor, w: f64| {
        DashedLineSeries::new(vec![(t0, y), (t1, y)], s(7.0), s(4.0), style.stroke(c, w))
    };
    let vline = |x: f64, c: RGBColor| {
        DashedLineSeries::new(
            vec![(x, ylo), (x, yhi)],
            s(6.0),
            s(4.0),
            style.stroke(c, 1.5),
        )
    };
    chart
        .draw_series(hline(0.0, RGBColor(170, 170, 170), 1.0))
        .map_err(err)?;
    chart
        .draw_series(vline(sim.t_moment_s, GREY))
        .map_err(err)?;
    if let Some(t) = off {
        chart.draw_series(vline(t, PALETTE[2])).map_err(err)?;
    }
    if let Some(a) = sim.static_angle_deg {
        chart.draw_series(hline(a, PALETTE[3], 2.0)).map_err(err)?;
    }
    if let Some(a) = sim.energy_balance_dynamic_angle_deg {
        chart.draw_series(hline(a, PALETTE[4], 1.5)).map_err(err)?;
    }
    Ok(())
}

/// The dynamic-angle peak: a dot, and its value above and to the right of it on a white box
/// over the curves.
fn draw_peak<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    sim: &SimulationOut,
    style: &Style,
) -> PlotResult {
    let (Some(a), Some(t)) = (sim.dynamic_angle_deg, sim.t_peak_s) else {
        return Ok(());
    };
    let s = |v: f64| style.ipx(v);
    chart
        .draw_series(std::iter::once(Circle::new(
            (t, a),
            s(5.5),
            PALETTE[1].filled(),
        )))
        .map_err(err)?;
    let label = format!("{a:.1}°");
    let w = s(9.0 * label.chars().count() as f64);
    chart
        .draw_series(std::iter::once(
            EmptyElement::at((t, a))
                + Rectangle::new(
                    [(s(6.0), -s(24.0)), (s(12.0) + w, -s(5.0))],
                    WHITE.mix(0.9).filled(),
                )
                + Text::new(
                    label,
                    (s(9.0), -s(22.0)),
                    style.bold(14.0).color(&PALETTE[1]),
                ),
        ))
        .map_err(err)?;
    Ok(())
}

/// Heave (m, left axis) and pitch (deg, right axis) over the same window, onset marked.
pub fn draw_motions<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sim: &SimulationOut,
    style: &Style,
) -> PlotResult {
    let win = window(sim);
    let heave = points(sim, &sim.series.heave_m, win);
    let pitch = points(sim, &sim.series.pitch_deg, win);
    let range = |p: &[(f64, f64)]| {
        let lo = p.iter().map(|q| q.1).fold(f64::INFINITY, f64::min);
        let hi = p.iter().map(|q| q.1).fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() {
            nice_range(lo, hi, 0.1)
        } else {
            (-1.0, 1.0)
        }
    };
    let (h0, h1) = range(&heave);
    let (p0, p1) = range(&pitch);
    let entries: Vec<Entry> = vec![
        (
            Mark::Line(PALETTE[5], 2.0),
            "heave of G (m, up +), left axis".into(),
        ),
        (
            Mark::Line(PALETTE[1], 2.0),
            "pitch θ (deg, bow up +), right axis".into(),
        ),
        (
            Mark::Dashed(GREY, 1.5),
            format!("moment on at t = {:.1} s", sim.t_moment_s),
        ),
    ];
    with_legend(area, style, &entries, |top| {
        draw_two_axes(
            top,
            style,
            "Heave and pitch",
            (win, sim.t_moment_s),
            Axis {
                desc: "heave (m)",
                range: (h0, h1),
                points: heave,
                stroke: (PALETTE[5], 2.0),
            },
            Axis {
                desc: "pitch θ (deg)",
                range: (p0, p1),
                points: pitch,
                stroke: (PALETTE[1], 2.0),
            },
        )
    })
}

/// One y axis of [`draw_two_axes`]: its description, range, line and the line's colour and
/// width (px at scale 1).
pub(super) struct Axis<'a> {
    pub desc: &'a str,
    pub range: (f64, f64),
    pub points: Vec<(f64, f64)>,
    pub stroke: (RGBColor, f64),
}

/// A time chart with a left and a right y axis, one line each, and the moment's onset
/// `t_moment` (s) dashed over the time window `t` (s): the heave-and-pitch chart and the sea
/// chart. The frame's builder (`Frame`) has no right label area, so this one is built here.
pub(super) fn draw_two_axes<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    style: &Style,
    caption: &str,
    (t, t_moment): ((f64, f64), f64),
    left: Axis<'_>,
    right: Axis<'_>,
) -> PlotResult {
    let ((y0, y1), (z0, z1)) = (left.range, right.range);
    let mut chart = ChartBuilder::on(top)
        .caption(caption, style.font(17.0))
        .margin(style.px(10.0))
        .x_label_area_size(style.px(42.0))
        .y_label_area_size(style.px(58.0))
        .right_y_label_area_size(style.px(58.0))
        .build_cartesian_2d(t.0..t.1, y0..y1)
        .map_err(err)?
        .set_secondary_coord(t.0..t.1, z0..z1);
    let (fx, fy, fz) = (
        tick_format(t.0, t.1),
        tick_format(y0, y1),
        tick_format(z0, z1),
    );
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc(left.desc)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(style.font(13.0))
        .axis_desc_style(style.font(14.0))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(err)?;
    chart
        .configure_secondary_axes()
        .y_desc(right.desc)
        .y_label_formatter(&fz)
        .label_style(style.font(13.0))
        .axis_desc_style(style.font(14.0))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(DashedLineSeries::new(
            vec![(t_moment, y0), (t_moment, y1)],
            style.ipx(6.0),
            style.ipx(4.0),
            style.stroke(GREY, 1.5),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            left.points,
            style.stroke(left.stroke.0, left.stroke.1),
        ))
        .map_err(err)?;
    chart
        .draw_secondary_series(LineSeries::new(
            right.points,
            style.stroke(right.stroke.0, right.stroke.1),
        ))
        .map_err(err)?;
    Ok(())
}
