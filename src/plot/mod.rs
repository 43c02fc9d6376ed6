//! Charts, generic over the plotters backend: the same function draws into a `<canvas>` in
//! the page (plotters-canvas) and into SVG in tests and reports (plotters' SVG backend).
//! Each takes the serde results of `api` and a drawing area; labels carry units.
//! Depends on: plotters, `hydrostatics` (result types).

pub mod analysis_charts;
pub mod data;
pub mod figures;
pub mod profile;
pub mod roll;
pub mod stability;
pub mod style;
pub mod sweep;

pub use data::{FloatingView, ProfileView, SeriesView, SimulationView, SweepRun};
pub use profile::{draw_wave_profile, hull_outline, HullOutline};
pub use roll::{draw_motions, draw_roll};
pub use stability::draw_gz_styled;
pub use style::Style;
pub use sweep::draw_sweep;

use crate::hydrostatics::{GzCurve, Heeling};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A chart error as text (the backends' error types differ).
pub type PlotResult = Result<(), String>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// Colours shared by the charts (colour-blind-safe Okabe–Ito palette).
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// The still-water GZ curve with the dynamic lever e(φ) and, when given, the heeling lever
/// with its static angle (GZ = l_h) and dynamic angle (e = l_h φ): the construction of the
/// paper's Figs. 2 and 7.
pub fn draw_gz<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    gz: &GzCurve,
    heeling: Option<&Heeling>,
) -> PlotResult {
    area.fill(&WHITE).map_err(err)?;
    let xmax = gz.heel_deg.last().copied().unwrap_or(90.0);
    let finite = |v: &[f64]| {
        v.iter()
            .copied()
            .filter(|x| x.is_finite())
            .fold(0.0f64, f64::max)
    };
    let ymax = finite(&gz.gz_m)
        .max(finite(&gz.dynamic_lever_m_rad))
        .max(heeling.map(|h| h.lever_m).unwrap_or(0.0))
        * 1.15
        + 0.05;
    let ymin = gz
        .gz_m
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(0.0f64, f64::min)
        .min(0.0)
        * 1.1
        - 0.02;
    let mut chart = ChartBuilder::on(area)
        .caption("Still-water righting lever", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..xmax, ymin..ymax)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("heel φ (deg)")
        .y_desc("GZ (m), e (m·rad)")
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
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
        .draw_series(LineSeries::new(pts(&gz.gz_m), PALETTE[0].stroke_width(2)))
        .map_err(err)?
        .label("GZ(φ)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], PALETTE[0].stroke_width(2)));
    chart
        .draw_series(LineSeries::new(
            pts(&gz.dynamic_lever_m_rad),
            PALETTE[2].stroke_width(2),
        ))
        .map_err(err)?
        .label("dynamic lever e(φ) = ∫GZ dφ")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], PALETTE[2].stroke_width(2)));
    if let Some(h) = heeling {
        let l = h.lever_m;
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, l), (xmax, l)],
                PALETTE[1].stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("heeling lever l_h = {l:.3} m"))
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], PALETTE[1].stroke_width(2))
            });
        // Work of the heeling moment l_h·φ: a straight line through the origin (rad → deg).
        let rad = std::f64::consts::PI / 180.0;
        let xe = xmax.min((ymax / l.max(1e-9)) / rad);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, 0.0), (xe, l * xe * rad)],
                6,
                4,
                PALETTE[1].stroke_width(1),
            ))
            .map_err(err)?
            .label("work l_h·φ")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], PALETTE[1].stroke_width(1))
            });
        for (angle, name, colour) in [
            (h.static_angle_deg, "static", PALETTE[3]),
            (h.dynamic_angle_deg, "dynamic", PALETTE[4]),
        ] {
            if let Some(a) = angle {
                chart
                    .draw_series(LineSeries::new(
                        vec![(a, ymin), (a, ymax)],
                        colour.stroke_width(1),
                    ))
                    .map_err(err)?
                    .label(format!("{name} angle {a:.1}°"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(1))
                    });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(err)?;
    area.present().map_err(err)?;
    Ok(())
}
