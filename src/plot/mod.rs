//! Charts, generic over the plotters backend: the same function draws into a `<canvas>` in
//! the page (plotters-canvas) and into SVG in tests and reports (plotters' SVG backend).
//! Each takes the serde results of the commands (`outputs`, as `api` returns them) and a
//! drawing area; labels carry units.
//! Depends on: plotters, serde, `outputs`, `hydrostatics`, `analysis` and `hull` (the result
//! and outline types).

pub mod analysis_charts;
pub mod data;
pub mod figures;
pub mod profile;
pub mod roll;
pub mod sea_charts;
pub mod stability;
pub mod style;
pub mod sweep;

pub use data::SweepRun;
pub use profile::{draw_wave_profile, hull_outline, HullOutline};
pub use roll::{draw_motions, draw_roll};
pub use stability::{draw_gz_styled, draw_gz_with_lever, drawn_lever, DrawnLever};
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
/// paper's Figs. 2 and 7, at the default style ([`stability::draw_gz_styled`] draws it).
pub fn draw_gz<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    gz: &GzCurve,
    heeling: Option<&Heeling>,
) -> PlotResult {
    stability::draw_gz_styled(area, gz, heeling, &style::Style::default())
}
