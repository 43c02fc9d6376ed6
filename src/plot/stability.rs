//! The still-water GZ curve as `draw_gz` draws it (GZ, the dynamic lever, the heeling lever
//! and its work, the static and dynamic angles), sized by a [`Style`] and with its legend in
//! a strip below the plot: the page's version, readable on a phone and on a 2× screen.
//! (`draw_gz` could become `draw_gz_styled(area, gz, heeling, &Style::default())`.)
//! Depends on: plotters, `hydrostatics` (result types), `plot::style`.

use super::style::{draw_legend, split_for_legend, tick_format, Entry, Mark, Style};
use super::{err, PlotResult, PALETTE};
use crate::hydrostatics::{GzCurve, Heeling};
use plotters::coord::Shift;
use plotters::prelude::*;

/// GZ curve with the dynamic lever and, when given, the heeling lever and its angles.
pub fn draw_gz_styled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    gz: &GzCurve,
    heeling: Option<&Heeling>,
    style: &Style,
) -> PlotResult {
    area.fill(&WHITE).map_err(err)?;
    let s = |v: f64| style.ipx(v);
    let xmax = gz.heel_deg.last().copied().unwrap_or(90.0).max(1.0);
    let finite_max = |v: &[f64]| {
        v.iter()
            .copied()
            .filter(|x| x.is_finite())
            .fold(0.0f64, f64::max)
    };
    let ymax = finite_max(&gz.gz_m)
        .max(finite_max(&gz.dynamic_lever_m_rad))
        .max(heeling.map(|h| h.lever_m).unwrap_or(0.0))
        * 1.1
        + 0.05;
    let ymin = gz
        .gz_m
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(0.0f64, f64::min)
        * 1.1
        - 0.02;
    let mut entries: Vec<Entry> = vec![
        (Mark::Line(PALETTE[0], 2.5), "GZ(φ) (m)".into()),
        (
            Mark::Line(PALETTE[2], 2.0),
            "dynamic lever e(φ) = ∫GZ dφ (m·rad)".into(),
        ),
    ];
    if let Some(h) = heeling {
        entries.push((
            Mark::Line(PALETTE[1], 2.0),
            format!("heeling lever = {:.3} m", h.lever_m),
        ));
        entries.push((
            Mark::Dashed(PALETTE[1], 1.5),
            "work of the heeling moment, lever × φ".into(),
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
    let (top, bottom) = split_for_legend(area, style, &entries);
    let mut chart = ChartBuilder::on(&top)
        .caption(
            format!("Still-water righting lever (GM = {:.3} m)", gz.gm_m),
            style.font(17.0),
        )
        .margin(style.px(10.0))
        .margin_right(style.px(18.0))
        .x_label_area_size(style.px(42.0))
        .y_label_area_size(style.px(58.0))
        .build_cartesian_2d(0.0..xmax, ymin..ymax)
        .map_err(err)?;
    let (fx, fy) = (tick_format(0.0, xmax), tick_format(ymin, ymax));
    chart
        .configure_mesh()
        .x_desc("heel φ (deg)")
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .y_desc("GZ (m), e (m·rad)")
        .label_style(style.font(13.0))
        .axis_desc_style(style.font(14.0))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(err)?;
    let pts = |ys: &[f64]| -> Vec<(f64, f64)> {
        gz.heel_deg
            .iter()
            .zip(ys)
            .filter(|(_, y)| y.is_finite())
            .map(|(x, y)| (*x, *y))
            .collect()
    };
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, 0.0), (xmax, 0.0)],
            style.stroke(RGBColor(150, 150, 150), 1.0),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            pts(&gz.dynamic_lever_m_rad),
            style.stroke(PALETTE[2], 2.0),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            pts(&gz.gz_m),
            style.stroke(PALETTE[0], 2.5),
        ))
        .map_err(err)?;
    if let Some(h) = heeling {
        let l = h.lever_m;
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, l), (xmax, l)],
                style.stroke(PALETTE[1], 2.0),
            ))
            .map_err(err)?;
        let rad = std::f64::consts::PI / 180.0;
        let xe = xmax.min((ymax / l.abs().max(1e-9)) / rad);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, 0.0), (xe, l * xe * rad)],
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
    }
    if let Some(v) = gz.vanishing_angle_deg.filter(|v| *v <= xmax) {
        chart
            .draw_series(std::iter::once(Circle::new(
                (v, 0.0),
                s(4.5),
                BLACK.filled(),
            )))
            .map_err(err)?;
    }
    draw_legend(&bottom, style, &entries)?;
    area.present().map_err(err)?;
    Ok(())
}
