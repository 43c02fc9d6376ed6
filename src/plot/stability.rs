//! The still-water GZ curve as `draw_gz` draws it (GZ, the dynamic lever, the heeling lever
//! and its work, the static and dynamic angles), sized by a [`Style`] and with its legend in
//! a strip below the plot: the page's version, readable on a phone and on a 2× screen. The
//! heeling lever is drawn as it varies with heel when its curve is given (a weight moved
//! across: l cos φ), and a moment to port is drawn mirrored (the hull is symmetric, so
//! GZ(−φ) = −GZ(φ): the picture is exact), with the angles as magnitudes.
//! Depends on: plotters, `hydrostatics` (result types), `outputs` (the lever curve),
//! `plot::style`.

use super::style::{with_legend, Chart2d, Entry, Frame, Mark, Style};
use super::{err, PlotResult, PALETTE};
use crate::hydrostatics::{GzCurve, Heeling};
use crate::outputs::LeverCurveOut;
use plotters::coord::Shift;
use plotters::prelude::*;

/// GZ curve with the dynamic lever and, when given, the heeling lever (constant at its
/// upright value) and its angles.
pub fn draw_gz_styled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    gz: &GzCurve,
    heeling: Option<&Heeling>,
    style: &Style,
) -> PlotResult {
    draw_gz_with_lever(area, gz, heeling, None, style)
}

/// The heeling lever as the chart draws it: on the side the moment heels to, l(φ) at heel
/// φ ≥ 0 (deg) (mirrored for a moment to port), and its work W(φ) = ∫₀^φ l dψ (m·rad).
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnLever {
    /// −1 for a moment to port (drawn mirrored), else 1.
    pub side: f64,
    /// (φ deg, l m) on the chart's heels.
    pub lever: Vec<(f64, f64)>,
    /// (φ deg, W m·rad) on the same heels.
    pub work: Vec<(f64, f64)>,
    /// Whether the lever varies with heel (more than 0.1 mm over the chart).
    pub varies: bool,
}

/// [`DrawnLever`] of `heeling` with its lever curve `curve` (constant at the upright lever
/// without one) over 0 … `xmax` deg, by 0.5° (the work by the trapezoid rule on that grid).
pub fn drawn_lever(heeling: &Heeling, curve: Option<&LeverCurveOut>, xmax: f64) -> DrawnLever {
    let side = if heeling.lever_m < 0.0 { -1.0 } else { 1.0 };
    let l_at = |deg: f64| {
        side * curve
            .and_then(|c| c.at(side * deg))
            .unwrap_or(heeling.lever_m)
    };
    let n = (xmax / 0.5).ceil().max(1.0) as usize;
    let lever: Vec<(f64, f64)> = (0..=n)
        .map(|i| {
            let d = (i as f64 * 0.5).min(xmax);
            (d, l_at(d))
        })
        .collect();
    let mut work = vec![(0.0, 0.0)];
    for w in lever.windows(2) {
        let ((d0, l0), (d1, l1)) = (w[0], w[1]);
        let prev = work.last().unwrap().1;
        work.push((d1, prev + 0.5 * (l0 + l1) * (d1 - d0).to_radians()));
    }
    let (lo, hi) = lever
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    DrawnLever {
        side,
        lever,
        work,
        varies: hi - lo > 1e-4,
    }
}

/// [`draw_gz_styled`] with the heeling lever's curve (`heeling`'s `lever_curve`), drawn as
/// it varies with heel, its work as the integral.
pub fn draw_gz_with_lever<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    gz: &GzCurve,
    heeling: Option<&Heeling>,
    curve: Option<&LeverCurveOut>,
    style: &Style,
) -> PlotResult {
    let xmax = gz.heel_deg.last().copied().unwrap_or(90.0).max(1.0);
    let finite = |v: &[f64], f: fn(f64, f64) -> f64| {
        v.iter().copied().filter(|x| x.is_finite()).fold(0.0f64, f)
    };
    let drawn = heeling.map(|h| (h, drawn_lever(h, curve, xmax)));
    let lever_max = drawn
        .as_ref()
        .map(|(_, d)| d.lever.iter().map(|p| p.1).fold(0.0, f64::max))
        .unwrap_or(0.0);
    let ymax = finite(&gz.gz_m, f64::max)
        .max(finite(&gz.dynamic_lever_m_rad, f64::max))
        .max(lever_max)
        * 1.1
        + 0.05;
    let ymin = finite(&gz.gz_m, f64::min) * 1.1 - 0.02;
    let frame = Frame::new(
        format!("Still-water righting lever (GM = {:.3} m)", gz.gm_m),
        (0.0, xmax),
        (ymin, ymax),
        "heel φ (deg)",
        "GZ (m), e (m·rad)",
    );
    with_legend(area, style, &legend(gz, drawn.as_ref()), |top| {
        let mut chart = frame.draw(top, style)?;
        draw_curves(&mut chart, gz, style)?;
        if let Some((h, d)) = &drawn {
            draw_heeling(&mut chart, h, d, &frame, style)?;
        }
        if let Some(v) = gz.vanishing_angle_deg.filter(|v| *v <= xmax) {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (v, 0.0),
                    style.ipx(4.5),
                    BLACK.filled(),
                )))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// The legend: GZ, the dynamic lever, the heeling lever and its work and angles, the
/// vanishing angle.
fn legend(gz: &GzCurve, heeling: Option<&(&Heeling, DrawnLever)>) -> Vec<Entry> {
    let mut entries: Vec<Entry> = vec![
        (Mark::Line(PALETTE[0], 2.5), "GZ(φ) (m)".into()),
        (
            Mark::Line(PALETTE[2], 2.0),
            "dynamic lever e(φ) = ∫GZ dφ (m·rad)".into(),
        ),
    ];
    if let Some((h, d)) = heeling {
        let port = if d.side < 0.0 {
            " (to port, drawn mirrored)"
        } else {
            ""
        };
        entries.push((
            Mark::Line(PALETTE[1], 2.0),
            if d.varies {
                format!("heeling lever l(φ), {:.3} m upright{port}", h.lever_m)
            } else {
                format!("heeling lever = {:.3} m{port}", h.lever_m)
            },
        ));
        entries.push((
            Mark::Dashed(PALETTE[1], 1.5),
            if d.varies {
                "work of the heeling moment, ∫l dφ".into()
            } else {
                "work of the heeling moment, lever × φ".into()
            },
        ));
        if let Some(a) = h.static_angle_deg {
            entries.push((
                Mark::Dashed(PALETTE[3], 2.0),
                format!("static angle {a:.1}°"),
            ));
        }
        if let Some(a) = h.dynamic_angle_deg {
            entries.push((
                Mark::Dashed(PALETTE[4], 2.0),
                format!("dynamic angle {a:.1}° (energy balance)"),
            ));
        }
    }
    if let Some(v) = gz.vanishing_angle_deg {
        entries.push((Mark::Dot(BLACK), format!("vanishing angle {v:.1}°")));
    }
    entries
}

/// The zero line, the dynamic lever and GZ.
fn draw_curves<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    gz: &GzCurve,
    style: &Style,
) -> PlotResult {
    let xmax = gz.heel_deg.last().copied().unwrap_or(90.0).max(1.0);
    let pts = |ys: &[f64]| -> Vec<(f64, f64)> {
        gz.heel_deg
            .iter()
            .zip(ys)
            .filter(|(_, y)| y.is_finite())
            .map(|(x, y)| (*x, *y))
            .collect()
    };
    for (points, colour, width) in [
        (vec![(0.0, 0.0), (xmax, 0.0)], RGBColor(150, 150, 150), 1.0),
        (pts(&gz.dynamic_lever_m_rad), PALETTE[2], 2.0),
        (pts(&gz.gz_m), PALETTE[0], 2.5),
    ] {
        chart
            .draw_series(LineSeries::new(points, style.stroke(colour, width)))
            .map_err(err)?;
    }
    Ok(())
}

/// The heeling lever, its work (dashed, up to the top of the chart) and its static and
/// dynamic angles (dashed verticals, at their magnitudes on the side drawn).
fn draw_heeling<DB: DrawingBackend>(
    chart: &mut Chart2d<'_, DB>,
    h: &Heeling,
    d: &DrawnLever,
    frame: &Frame,
    style: &Style,
) -> PlotResult {
    let s = |v: f64| style.ipx(v);
    let (ymin, ymax) = frame.y;
    chart
        .draw_series(LineSeries::new(
            d.lever.clone(),
            style.stroke(PALETTE[1], 2.0),
        ))
        .map_err(err)?;
    // The work to where it leaves the top of the chart.
    let end = d.work.iter().position(|p| p.1 > ymax || p.1 < ymin);
    let work: Vec<(f64, f64)> = match end {
        Some(i) => d.work[..=i.max(1)].to_vec(),
        None => d.work.clone(),
    };
    chart
        .draw_series(DashedLineSeries::new(
            work,
            s(7.0),
            s(4.0),
            style.stroke(PALETTE[1], 1.5),
        ))
        .map_err(err)?;
    for (angle, colour) in [
        (h.static_angle_deg, PALETTE[3]),
        (h.dynamic_angle_deg, PALETTE[4]),
    ] {
        if let Some(a) = angle {
            let a = a * d.side;
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(a, ymin), (a, ymax)],
                    s(6.0),
                    s(4.0),
                    style.stroke(colour, 2.0),
                ))
                .map_err(err)?;
        }
    }
    Ok(())
}
