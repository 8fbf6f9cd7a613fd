//! The seakeeping polar plot: a value (an operability, in %) against the
//! heading relative to the waves, head seas at the top, following seas at
//! the bottom, beam seas to the sides, one closed curve per case.
//!
//! For a ship symmetric port–starboard the headings 0–180° are mirrored to
//! 180–360°, as seakeeping programs draw their operability polars (e.g.
//! Lloyd, *Seakeeping: Ship Behaviour in Rough Weather*, 1989, ch. 15).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{FAMILY, Render, TITLE_HEIGHT};

/// One closed curve of a polar figure.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarCurve {
    /// Its legend entry.
    pub label: String,
    /// `(heading_deg, value)` pairs, in any order.
    pub points: Vec<(f64, f64)>,
    /// Its colour.
    pub color: RGBColor,
    /// Drawn dashed and lighter (e.g. the gyros off) instead of solid.
    pub dashed: bool,
    /// Line width in pixels: a curve drawn wider under a narrower one still
    /// shows where the two coincide.
    pub stroke: u32,
}

/// A polar figure: curves of a value against heading, radius from 0 to
/// `radius_max`, labelled rings and heading spokes, and a legend.
///
/// ```
/// use gyrostab_cli::plot::{PALETTE, PolarCurve, PolarFigure};
///
/// let curve = |dashed: bool, value: f64| PolarCurve {
///     label: if dashed { "0 m/s off".into() } else { "0 m/s on".into() },
///     points: vec![(0.0, value), (90.0, value / 2.0), (180.0, value)],
///     color: PALETTE[0],
///     dashed,
///     stroke: 2,
/// };
/// let figure = PolarFigure {
///     curves: vec![curve(true, 30.0), curve(false, 80.0)],
///     ..PolarFigure::new("Operability per heading", "operability, %")
/// };
/// let svg = figure.to_svg()?;
/// assert!(svg.contains("0 m/s on") && svg.contains("beam"));
/// # Ok::<(), String>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PolarFigure {
    /// The title above the plot.
    pub title: String,
    /// What the radius is, with its unit (shown under the legend).
    pub radius_label: String,
    /// The curves.
    pub curves: Vec<PolarCurve>,
    /// The outer ring's value (values beyond it are drawn on it).
    pub radius_max: f64,
    /// The value between two rings.
    pub ring_step: f64,
    /// The unit written after each ring's value.
    pub ring_unit: String,
    /// Mirror headings 0–180° to 360° − heading (a symmetric ship); only
    /// done when every heading of every curve is within 0–180°.
    pub mirror: bool,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// Room on the right for the legend, pixels.
const LEGEND_WIDTH: u32 = 260;

/// How far outside the outer ring the heading labels sit, as a share of
/// the radius.
const LABEL_RADIUS: f64 = 1.12;

impl PolarFigure {
    /// An empty figure of an operability in %: rings every 25 % to 100 %,
    /// mirrored, 900 × 640 pixels.
    pub fn new(title: impl Into<String>, radius_label: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            radius_label: radius_label.into(),
            curves: Vec::new(),
            radius_max: 100.0,
            ring_step: 25.0,
            ring_unit: "%".into(),
            mirror: true,
            width: 900,
            height: 640,
        }
    }

    /// The figure as a PNG image.
    ///
    /// # Errors
    /// A message if drawing or encoding fails.
    pub fn to_png(&self) -> Result<Vec<u8>, String> {
        Render::to_png(self)
    }

    /// The figure as an SVG document.
    ///
    /// # Errors
    /// A message if drawing fails.
    pub fn to_svg(&self) -> Result<String, String> {
        Render::to_svg(self)
    }

    /// Whether the curves are drawn mirrored.
    fn mirrored(&self) -> bool {
        self.mirror
            && self
                .curves
                .iter()
                .flat_map(|curve| &curve.points)
                .all(|&(heading, _)| (0.0..=180.0).contains(&heading))
    }

    /// The value as a share of the outer ring, 0–1.
    fn radius(&self, value: f64) -> f64 {
        if self.radius_max > 0.0 && value.is_finite() {
            (value / self.radius_max).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

/// The plot position of a heading relative to the waves at radius `r`:
/// 180° (head seas) at the top, 0° (following) at the bottom, 90° to the
/// right, 270° to the left.
pub fn polar_position(heading_deg: f64, r: f64) -> (f64, f64) {
    let angle = heading_deg.to_radians();
    (r * angle.sin(), -r * angle.cos())
}

/// The closed outline of `(heading_deg, value)` points: sorted by heading,
/// mirrored to 360° − heading when `mirror` (0° and 180° are not doubled),
/// and ending on its first point.
pub fn closed_outline(points: &[(f64, f64)], mirror: bool) -> Vec<(f64, f64)> {
    let mut sorted: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(heading, _)| heading.is_finite())
        .collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut outline = sorted.clone();
    if mirror {
        outline.extend(
            sorted
                .iter()
                .rev()
                .filter(|&&(heading, _)| heading > 0.0 && heading < 180.0)
                .map(|&(heading, value)| (360.0 - heading, value)),
        );
    }
    if let Some(&first) = outline.first() {
        outline.push(first);
    }
    outline
}

/// The label of a heading spoke: the heading as the user means it (the
/// mirrored side shows the same relative heading), with its name at head,
/// beam and following seas.
fn spoke_label(heading_deg: f64, mirrored: bool) -> String {
    let shown = if mirrored && heading_deg > 180.0 {
        360.0 - heading_deg
    } else {
        heading_deg
    };
    let name = match shown.round() as i64 {
        0 => " following",
        90 => " beam",
        180 => " head",
        _ => "",
    };
    format!("{shown:.0}°{name}")
}

impl Render for PolarFigure {
    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let fail = |error: DrawingAreaErrorKind<DB::ErrorType>| error.to_string();
        let body = super::titled(root, &self.title)?;
        let (plot_area, legend_area) =
            body.split_horizontally(self.width.saturating_sub(LEGEND_WIDTH));
        let mirrored = self.mirrored();
        let extent = 1.3;
        let mut chart = ChartBuilder::on(&plot_area)
            .margin(10)
            .build_cartesian_2d(-extent..extent, -extent..extent)
            .map_err(fail)?;
        let grid = BLACK.mix(0.25).stroke_width(1);
        let centred = |size: u32| {
            (FAMILY, size)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center))
        };
        // Rings, with their value beside the head-seas spoke.
        let rings = if self.ring_step > 0.0 && self.radius_max > 0.0 {
            (self.radius_max / self.ring_step).round().max(1.0) as usize
        } else {
            1
        };
        for k in 1..=rings {
            let value = self.radius_max * k as f64 / rings as f64;
            let r = self.radius(value);
            let circle: Vec<(f64, f64)> = (0..=180)
                .map(|step| polar_position(2.0 * step as f64, r))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(circle, grid)))
                .map_err(fail)?;
            let (x, y) = polar_position(180.0, r);
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{value:.0} {}", self.ring_unit),
                    (x + 0.02, y - 0.04),
                    (FAMILY, 12)
                        .into_font()
                        .color(&BLACK.mix(0.7))
                        .pos(Pos::new(HPos::Left, VPos::Center)),
                )))
                .map_err(fail)?;
        }
        // Spokes every 30°, over the whole circle when mirrored.
        let last_spoke = if mirrored { 330 } else { 180 };
        for heading in (0..=last_spoke).step_by(30) {
            let heading = f64::from(heading);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(0.0, 0.0), polar_position(heading, 1.0)],
                    grid,
                )))
                .map_err(fail)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    spoke_label(heading, mirrored),
                    polar_position(heading, LABEL_RADIUS),
                    centred(13),
                )))
                .map_err(fail)?;
        }
        for curve in &self.curves {
            let outline: Vec<(f64, f64)> = closed_outline(&curve.points, mirrored)
                .into_iter()
                .map(|(heading, value)| polar_position(heading, self.radius(value)))
                .collect();
            if curve.dashed {
                chart
                    .draw_series(DashedLineSeries::new(
                        outline,
                        7,
                        5,
                        curve.color.mix(0.6).stroke_width(curve.stroke),
                    ))
                    .map_err(fail)?;
            } else {
                chart
                    .draw_series(LineSeries::new(
                        outline,
                        curve.color.stroke_width(curve.stroke),
                    ))
                    .map_err(fail)?;
            }
        }
        // The legend: a sample of each curve's line and its label.
        let font = (FAMILY, 13).into_font().color(&BLACK);
        let top = TITLE_HEIGHT as i32 + 30;
        for (k, curve) in self.curves.iter().enumerate() {
            let y = top + 24 * k as i32;
            if curve.dashed {
                for dash in 0..3 {
                    let x = 10 + 11 * dash;
                    legend_area
                        .draw(&PathElement::new(
                            vec![(x, y), (x + 7, y)],
                            curve.color.mix(0.6).stroke_width(curve.stroke),
                        ))
                        .map_err(fail)?;
                }
            } else {
                legend_area
                    .draw(&PathElement::new(
                        vec![(10, y), (40, y)],
                        curve.color.stroke_width(curve.stroke),
                    ))
                    .map_err(fail)?;
            }
            legend_area
                .draw(&Text::new(
                    curve.label.clone(),
                    (50, y),
                    font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
                ))
                .map_err(fail)?;
        }
        let note_y = top + 24 * self.curves.len() as i32 + 12;
        legend_area
            .draw(&Text::new(
                format!("radius: {}", self.radius_label),
                (10, note_y),
                font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(fail)?;
        if mirrored {
            legend_area
                .draw(&Text::new(
                    "mirrored port–starboard",
                    (10, note_y + 20),
                    font.pos(Pos::new(HPos::Left, VPos::Center)),
                ))
                .map_err(fail)?;
        }
        root.present().map_err(fail)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::PALETTE;

    fn assert_close(actual: f64, expected: f64) {
        assert!(
            (actual - expected).abs() < 1e-12,
            "{actual} is not {expected}"
        );
    }

    #[test]
    fn head_seas_are_up_following_down_beam_to_the_right() {
        let cases = [
            (0.0, (0.0, -1.0)),
            (90.0, (1.0, 0.0)),
            (180.0, (0.0, 1.0)),
            (270.0, (-1.0, 0.0)),
        ];
        for (heading, (x, y)) in cases {
            let (px, py) = polar_position(heading, 1.0);
            assert_close(px, x);
            assert_close(py, y);
        }
        // 150° at half radius: (0.5 sin 150°, −0.5 cos 150°) = (0.25, 0.433).
        let (x, y) = polar_position(150.0, 0.5);
        assert_close(x, 0.25);
        assert_close(y, 0.25 * 3f64.sqrt());
    }

    #[test]
    fn the_outline_mirrors_without_doubling_the_ends_and_closes() {
        let points = [(90.0, 2.0), (0.0, 1.0), (180.0, 3.0), (30.0, 4.0)];
        let outline = closed_outline(&points, true);
        let headings: Vec<f64> = outline.iter().map(|p| p.0).collect();
        assert_eq!(headings, [0.0, 30.0, 90.0, 180.0, 270.0, 330.0, 0.0]);
        let values: Vec<f64> = outline.iter().map(|p| p.1).collect();
        assert_eq!(values, [1.0, 4.0, 2.0, 3.0, 2.0, 4.0, 1.0]);
        let plain = closed_outline(&points, false);
        assert_eq!(plain.len(), 5);
        assert_eq!(plain.first(), plain.last());
    }

    #[test]
    fn spokes_name_the_relative_heading_on_both_sides() {
        assert_eq!(spoke_label(180.0, true), "180° head");
        assert_eq!(spoke_label(270.0, true), "90° beam");
        assert_eq!(spoke_label(330.0, true), "30°");
        assert_eq!(spoke_label(0.0, false), "0° following");
    }

    #[test]
    fn the_polar_figure_renders_its_labels_rings_and_curves() {
        let figure = PolarFigure {
            curves: vec![
                PolarCurve {
                    label: "2.5 m/s off".into(),
                    points: vec![(0.0, 10.0), (90.0, 0.0), (180.0, 7.0)],
                    color: PALETTE[1],
                    dashed: true,
                    stroke: 2,
                },
                PolarCurve {
                    label: "2.5 m/s on".into(),
                    points: vec![(0.0, 99.0), (90.0, 7.0), (180.0, 58.0)],
                    color: PALETTE[1],
                    dashed: false,
                    stroke: 2,
                },
            ],
            ..PolarFigure::new("Operability per heading", "operability, %")
        };
        let svg = figure.to_svg().unwrap();
        for label in [
            "Operability per heading",
            "2.5 m/s off",
            "2.5 m/s on",
            "100 %",
            "25 %",
            "180° head",
            "0° following",
            "mirrored",
        ] {
            assert!(svg.contains(label), "no `{label}` in the SVG");
        }
        let png = figure.to_png().unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let info = decoder.read_info().unwrap();
        assert_eq!((info.info().width, info.info().height), (900, 640));
    }

    #[test]
    fn headings_beyond_180_are_drawn_as_given() {
        let mut figure = PolarFigure::new("t", "r");
        figure.curves.push(PolarCurve {
            label: "x".into(),
            points: vec![(0.0, 1.0), (270.0, 2.0)],
            color: PALETTE[0],
            dashed: false,
            stroke: 2,
        });
        assert!(!figure.mirrored());
        assert_close(figure.radius(150.0), 1.0);
        assert_close(figure.radius(f64::NAN), 0.0);
    }
}
