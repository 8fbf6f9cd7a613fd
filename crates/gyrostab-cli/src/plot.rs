//! Figures as PNG and SVG (plotters): stacked panels sharing one x axis,
//! like the seed paper's Figs. 1–5 (wave slope; roll with the rotors at
//! 0 rpm; roll at 6000 rpm); the seakeeping polar plot ([`polar`]) and the
//! heat map over a scatter diagram ([`heat_map`]). Every kind is drawn
//! through [`Render`], which makes its PNG and SVG.
//!
//! Text is set in an embedded subset of DejaVu Sans (`assets/`, with its
//! licence) through plotters' `ab_glyph` backend, so the plots build and
//! render on a machine without system font libraries.

use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

pub mod heat_map;
pub mod polar;

pub use heat_map::{HeatMap, HeatPanel};
pub use polar::{PolarCurve, PolarFigure};

/// The embedded font (a subset of DejaVu Sans 2.37, see
/// `assets/LICENSE-DejaVu.txt`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans-subset.ttf");

/// The font family every text in a figure uses.
const FAMILY: &str = "sans-serif";

/// Most points drawn per line: a 150 s record at 0.01 s has 15 001; every
/// k-th is plenty for a figure a few inches wide, and keeps the SVG small.
pub const MAX_POINTS_PER_LINE: usize = 3000;

/// Colours of the lines, in order: ten, so that the seven headings of an
/// operability profile (following to head seas every 30°) each get their
/// own.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One line of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Its legend entry (no legend if every line of the panel has none).
    pub label: Option<String>,
    /// The points, x increasing.
    pub points: Vec<(f64, f64)>,
    /// Its colour.
    pub color: RGBColor,
    /// Draw the points as dots, unjoined (a scatter), instead of a line.
    pub markers: bool,
}

/// One panel: lines against the figure's shared x axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The y axis label, with its unit.
    pub y_label: String,
    /// The lines.
    pub lines: Vec<Line>,
    /// Horizontal dashed guides (e.g. the end stops) at these y values.
    pub guides: Vec<f64>,
    /// A fixed y range; default: the lines' range with a margin.
    pub y_range: Option<(f64, f64)>,
}

/// A figure: a title and stacked panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title above the panels.
    pub title: String,
    /// The x axis label, with its unit.
    pub x_label: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Width in pixels.
    pub width: u32,
    /// Height of each panel in pixels.
    pub panel_height: u32,
}

const TITLE_HEIGHT: u32 = 40;

/// Clears `root` to white, writes `title` across its top [`TITLE_HEIGHT`]
/// pixels, and returns the area below: every figure's frame.
pub(crate) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, String> {
    let fail = |error: DrawingAreaErrorKind<DB::ErrorType>| error.to_string();
    root.fill(&WHITE).map_err(fail)?;
    let (title_area, body) = root.split_vertically(TITLE_HEIGHT);
    title_area
        .draw(&Text::new(
            title.to_owned(),
            (12, 10),
            (FAMILY, 16).into_font().color(&BLACK),
        ))
        .map_err(fail)?;
    Ok(body)
}

impl Figure {
    /// Total height in pixels.
    pub fn height(&self) -> u32 {
        TITLE_HEIGHT + self.panel_height * self.panels.len().max(1) as u32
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

    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let fail = |error: DrawingAreaErrorKind<DB::ErrorType>| error.to_string();
        let body = titled(root, &self.title)?;
        let x_range = self.x_range();
        let areas = body.split_evenly((self.panels.len().max(1), 1));
        for (area, panel) in areas.iter().zip(&self.panels) {
            let (y_min, y_max) = panel.y_range.unwrap_or_else(|| panel.data_y_range());
            let mut chart = ChartBuilder::on(area)
                .margin(8)
                .margin_right(20)
                .x_label_area_size(36)
                .y_label_area_size(64)
                .build_cartesian_2d(x_range.0..x_range.1, y_min..y_max)
                .map_err(fail)?;
            chart
                .configure_mesh()
                .x_desc(self.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .label_style((FAMILY, 13))
                .axis_desc_style((FAMILY, 14))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(fail)?;
            for &guide in &panel.guides {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x_range.0, guide), (x_range.1, guide)],
                        6,
                        4,
                        BLACK.mix(0.5).stroke_width(1),
                    ))
                    .map_err(fail)?;
            }
            for line in &panel.lines {
                let color = line.color;
                let points = decimate(&line.points, MAX_POINTS_PER_LINE);
                if line.markers {
                    let series = chart
                        .draw_series(
                            points
                                .into_iter()
                                .map(|point| Circle::new(point, 4, color.filled())),
                        )
                        .map_err(fail)?;
                    if let Some(label) = &line.label {
                        series
                            .label(label.as_str())
                            .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
                    }
                } else {
                    let series = chart
                        .draw_series(LineSeries::new(points, color.stroke_width(1)))
                        .map_err(fail)?;
                    if let Some(label) = &line.label {
                        series.label(label.as_str()).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                        });
                    }
                }
            }
            if panel.lines.iter().any(|line| line.label.is_some()) {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .label_font((FAMILY, 13))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK.mix(0.4))
                    .draw()
                    .map_err(fail)?;
            }
        }
        root.present().map_err(fail)
    }

    /// The x range of every line of every panel.
    fn x_range(&self) -> (f64, f64) {
        let (low, high) = self
            .panels
            .iter()
            .flat_map(|panel| &panel.lines)
            .flat_map(|line| &line.points)
            .fold(
                (f64::INFINITY, f64::NEG_INFINITY),
                |(low, high), &(x, _)| (low.min(x), high.max(x)),
            );
        widen(low, high, 0.0)
    }
}

impl Render for Figure {
    fn size(&self) -> (u32, u32) {
        (self.width, self.height())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        self.draw_on(root)
    }
}

/// A figure that draws itself on any plotters backend, and so becomes a
/// PNG or an SVG with the embedded font.
pub trait Render {
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);

    /// Draws the whole figure on `root` (white background included).
    ///
    /// # Errors
    /// A message if drawing fails.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;

    /// The figure as a PNG image.
    ///
    /// # Errors
    /// A message if drawing or encoding fails.
    fn to_png(&self) -> Result<Vec<u8>, String> {
        register_font()?;
        let (width, height) = self.size();
        let mut pixels = vec![0u8; width as usize * height as usize * 3];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
            self.draw(&root)?;
        }
        let mut png_bytes = Vec::new();
        let mut encoder = png::Encoder::new(&mut png_bytes, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer
            .write_image_data(&pixels)
            .map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
        Ok(png_bytes)
    }

    /// The figure as an SVG document.
    ///
    /// # Errors
    /// A message if drawing fails.
    fn to_svg(&self) -> Result<String, String> {
        register_font()?;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size()).into_drawing_area();
            self.draw(&root)?;
        }
        Ok(svg)
    }
}

impl Panel {
    /// The lines' y range (guides included) with a 5 % margin.
    fn data_y_range(&self) -> (f64, f64) {
        let (low, high) = self
            .lines
            .iter()
            .flat_map(|line| line.points.iter().map(|&(_, y)| y))
            .chain(self.guides.iter().copied())
            .filter(|y| y.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), y| {
                (low.min(y), high.max(y))
            });
        widen(low, high, 0.05)
    }
}

/// `(low, high)` widened by `margin` of its width; an empty or zero-width
/// range becomes one around its value.
fn widen(low: f64, high: f64, margin: f64) -> (f64, f64) {
    if !(low.is_finite() && high.is_finite()) {
        return (0.0, 1.0);
    }
    let width = high - low;
    if width <= 0.0 {
        let half = if low.abs() > 0.0 {
            0.1 * low.abs()
        } else {
            1.0
        };
        return (low - half, high + half);
    }
    (low - margin * width, high + margin * width)
}

/// Every k-th point of `points` (and the last), at most about `max` of
/// them.
pub fn decimate(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max || max < 2 {
        return points.to_vec();
    }
    let stride = points.len().div_ceil(max - 1);
    let mut kept: Vec<(f64, f64)> = points.iter().step_by(stride).copied().collect();
    if let Some(&last) = points.last() {
        if kept.last() != Some(&last) {
            kept.push(last);
        }
    }
    kept
}

/// Registers the embedded font once for the whole process.
fn register_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
                .map_err(|_| "the embedded plot font is not a valid font file".to_owned())
        })
        .clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figure() -> Figure {
        let sine: Vec<(f64, f64)> = (0..5000)
            .map(|k| {
                let t = k as f64 * 0.01;
                (t, t.sin())
            })
            .collect();
        Figure {
            title: "A test figure: φ, β in °".to_owned(),
            x_label: "time t [s]".to_owned(),
            panels: vec![
                Panel {
                    y_label: "slope α [°]".to_owned(),
                    lines: vec![Line {
                        label: None,
                        points: sine.clone(),
                        color: PALETTE[0],
                        markers: false,
                    }],
                    guides: vec![],
                    y_range: None,
                },
                Panel {
                    y_label: "β [°]".to_owned(),
                    lines: vec![Line {
                        label: Some("unit 1".to_owned()),
                        points: sine,
                        color: PALETTE[1],
                        markers: false,
                    }],
                    guides: vec![-0.9, 0.9],
                    y_range: Some((-1.5, 1.5)),
                },
            ],
            width: 640,
            panel_height: 200,
        }
    }

    #[test]
    fn a_png_is_a_png_of_the_figures_size() {
        let figure = figure();
        let bytes = figure.to_png().unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let reader = decoder.read_info().unwrap();
        let info = reader.info();
        assert_eq!((info.width, info.height), (640, 440));
    }

    #[test]
    fn an_svg_holds_the_texts_and_the_lines() {
        let svg = figure().to_svg().unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
        assert!(svg.contains("A test figure"));
        assert!(svg.contains("unit 1"));
        assert!(svg.matches("<polyline").count() >= 2);
    }

    #[test]
    fn decimation_keeps_the_ends_and_bounds_the_count() {
        let points: Vec<(f64, f64)> = (0..15_001).map(|k| (k as f64, 0.0)).collect();
        let kept = decimate(&points, 3000);
        assert!(kept.len() <= 3001, "{}", kept.len());
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
        assert_eq!(decimate(&points[..10], 3000).len(), 10);
    }

    #[test]
    fn ranges_are_never_empty() {
        assert_eq!(widen(1.0, 1.0, 0.05), (0.9, 1.1));
        assert_eq!(widen(0.0, 0.0, 0.05), (-1.0, 1.0));
        assert_eq!(widen(f64::INFINITY, f64::NEG_INFINITY, 0.0), (0.0, 1.0));
    }
}
