//! A heat map over a table (a scatter diagram's Hs rows × period columns):
//! side-by-side panels sharing one colour scale (viridis, perceptually
//! uniform: van der Walt and Smith, matplotlib, 2015), cells without a
//! value left blank, marked cells outlined.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{FAMILY, Render, TITLE_HEIGHT};

/// One panel: a value per cell, `None` for an empty cell.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatPanel {
    /// The panel's caption.
    pub caption: String,
    /// `values[row][column]`; rows bottom to top.
    pub values: Vec<Vec<Option<f64>>>,
    /// `marked[row][column]`: outlined (e.g. fails a criterion); may be
    /// shorter than `values` (the rest unmarked).
    pub marked: Vec<Vec<bool>>,
}

/// A heat map: panels side by side over the same rows and columns, one
/// colour scale with its legend.
///
/// ```
/// use gyrostab_cli::plot::{HeatMap, HeatPanel};
///
/// let panel = |caption: &str, scale: f64| HeatPanel {
///     caption: caption.into(),
///     values: vec![vec![Some(1.0 * scale), None], vec![Some(2.0 * scale), Some(5.0 * scale)]],
///     marked: vec![vec![false, false], vec![false, scale > 0.5]],
/// };
/// let map = HeatMap {
///     panels: vec![panel("gyros off", 1.0), panel("gyros on", 0.3)],
///     ..HeatMap::new(
///         "RMS roll over the scatter diagram",
///         vec!["1.0".into(), "3.0".into()],
///         vec!["5.5".into(), "7.5".into()],
///     )
/// };
/// let svg = map.to_svg()?;
/// assert!(svg.contains("gyros on") && svg.contains("7.5"));
/// # Ok::<(), String>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// The title above the panels.
    pub title: String,
    /// The rows' axis label, with its unit.
    pub row_label: String,
    /// The columns' axis label, with its unit.
    pub column_label: String,
    /// Each row's name (e.g. its Hs), bottom to top.
    pub rows: Vec<String>,
    /// Each column's name (e.g. its period), left to right.
    pub columns: Vec<String>,
    /// The panels, left to right.
    pub panels: Vec<HeatPanel>,
    /// The colour scale's label, with its unit.
    pub scale_label: String,
    /// What a marked cell means (written under the panels).
    pub mark_note: String,
    /// The colour scale's range; default: 0 to the largest value.
    pub scale: Option<(f64, f64)>,
    /// Write each cell's value in it.
    pub show_values: bool,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// Room on the right for the colour scale, pixels.
const SCALE_WIDTH: u32 = 120;

/// Room at the bottom for the note on marked cells, pixels.
const NOTE_HEIGHT: u32 = 28;

/// The outline of a marked cell.
const MARK: RGBColor = RGBColor(230, 30, 30);

impl HeatMap {
    /// An empty map over `rows` × `columns`, 1100 × 560 pixels, values
    /// written in the cells.
    pub fn new(title: impl Into<String>, rows: Vec<String>, columns: Vec<String>) -> Self {
        Self {
            title: title.into(),
            row_label: String::new(),
            column_label: String::new(),
            rows,
            columns,
            panels: Vec::new(),
            scale_label: String::new(),
            mark_note: String::new(),
            scale: None,
            show_values: true,
            width: 1100,
            height: 560,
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

    /// The colour scale's range: the given one, or 0 to the largest finite
    /// value; never empty.
    pub fn scale_range(&self) -> (f64, f64) {
        let (low, high) = self.scale.unwrap_or_else(|| {
            let high = self
                .panels
                .iter()
                .flat_map(|panel| panel.values.iter().flatten())
                .flatten()
                .copied()
                .filter(|value| value.is_finite())
                .fold(0.0, f64::max);
            (0.0, high)
        });
        if low.is_finite() && high.is_finite() && high > low {
            (low, high)
        } else {
            (0.0, 1.0)
        }
    }
}

/// The viridis colour of `value` on the scale `low..high` (clamped to its
/// ends); `None` for a value that is not finite or an empty scale.
pub fn scale_colour(value: f64, low: f64, high: f64) -> Option<RGBColor> {
    if !(value.is_finite() && low.is_finite() && high.is_finite() && high > low) {
        return None;
    }
    Some(ViridisRGB::get_color_normalized(value, low, high))
}

impl Render for HeatMap {
    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let fail = |error: DrawingAreaErrorKind<DB::ErrorType>| error.to_string();
        let rest = super::titled(root, &self.title)?;
        let (body, note_area) =
            rest.split_vertically(self.height.saturating_sub(TITLE_HEIGHT + NOTE_HEIGHT));
        let (panels_area, scale_area) =
            body.split_horizontally(self.width.saturating_sub(SCALE_WIDTH));
        let (low, high) = self.scale_range();
        let columns = self.columns.len().max(1);
        let rows = self.rows.len().max(1);
        let label_font = (FAMILY, 12).into_font().color(&BLACK);
        let areas = panels_area.split_evenly((1, self.panels.len().max(1)));
        for (area, panel) in areas.iter().zip(&self.panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(panel.caption.as_str(), (FAMILY, 14))
                .margin(8)
                .margin_right(16)
                .x_label_area_size(44)
                .y_label_area_size(56)
                .build_cartesian_2d(0.0..columns as f64, 0.0..rows as f64)
                .map_err(fail)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(0)
                .y_labels(0)
                .x_desc(self.column_label.as_str())
                .y_desc(self.row_label.as_str())
                .axis_desc_style((FAMILY, 13))
                .draw()
                .map_err(fail)?;
            for (row, values) in panel.values.iter().enumerate() {
                for (column, value) in values.iter().enumerate() {
                    let Some(value) = *value else { continue };
                    let Some(colour) = scale_colour(value, low, high) else {
                        continue;
                    };
                    let corner = (column as f64, row as f64);
                    let far = (column as f64 + 1.0, row as f64 + 1.0);
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [corner, far],
                            colour.filled(),
                        )))
                        .map_err(fail)?;
                    if self.show_values {
                        // Dark text on the light (yellow-green) end of viridis.
                        let ink = if (value - low) / (high - low) > 0.6 {
                            BLACK
                        } else {
                            WHITE
                        };
                        chart
                            .draw_series(std::iter::once(Text::new(
                                format!("{value:.1}"),
                                (column as f64 + 0.5, row as f64 + 0.5),
                                (FAMILY, 11)
                                    .into_font()
                                    .color(&ink)
                                    .pos(Pos::new(HPos::Center, VPos::Center)),
                            )))
                            .map_err(fail)?;
                    }
                }
            }
            for (row, marks) in panel.marked.iter().enumerate() {
                for (column, &marked) in marks.iter().enumerate() {
                    if !marked {
                        continue;
                    }
                    let inset = 0.04;
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [
                                (column as f64 + inset, row as f64 + inset),
                                (column as f64 + 1.0 - inset, row as f64 + 1.0 - inset),
                            ],
                            MARK.stroke_width(2),
                        )))
                        .map_err(fail)?;
                }
            }
            // The rows' and columns' names at the cells' centres, drawn on
            // the whole figure (outside the plotting area).
            for (column, name) in self.columns.iter().enumerate() {
                let (x, y) = chart.backend_coord(&(column as f64 + 0.5, 0.0));
                root.draw(&Text::new(
                    name.clone(),
                    (x, y + 6),
                    label_font.clone().pos(Pos::new(HPos::Center, VPos::Top)),
                ))
                .map_err(fail)?;
            }
            for (row, name) in self.rows.iter().enumerate() {
                let (x, y) = chart.backend_coord(&(0.0, row as f64 + 0.5));
                root.draw(&Text::new(
                    name.clone(),
                    (x - 6, y),
                    label_font.clone().pos(Pos::new(HPos::Right, VPos::Center)),
                ))
                .map_err(fail)?;
            }
        }
        // The colour scale: a bar of the viridis ramp with its values.
        let mut bar = ChartBuilder::on(&scale_area)
            .margin_top(30)
            .margin_bottom(52)
            .margin_left(8)
            .margin_right(58)
            .y_label_area_size(0)
            .right_y_label_area_size(44)
            .build_cartesian_2d(0.0..1.0, low..high)
            .map_err(fail)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(6)
            .label_style((FAMILY, 12))
            .draw()
            .map_err(fail)?;
        let steps = 100;
        bar.draw_series((0..steps).filter_map(|k| {
            let from = low + (high - low) * k as f64 / steps as f64;
            let to = low + (high - low) * (k + 1) as f64 / steps as f64;
            scale_colour(0.5 * (from + to), low, high)
                .map(|colour| Rectangle::new([(0.0, from), (1.0, to)], colour.filled()))
        }))
        .map_err(fail)?;
        scale_area
            .draw(&Text::new(
                self.scale_label.clone(),
                (8, 8),
                (FAMILY, 13).into_font().color(&BLACK),
            ))
            .map_err(fail)?;
        if !self.mark_note.is_empty() {
            note_area
                .draw(&Rectangle::new([(14, 6), (30, 20)], MARK.stroke_width(2)))
                .map_err(fail)?;
            note_area
                .draw(&Text::new(
                    self.mark_note.clone(),
                    (38, 13),
                    (FAMILY, 13)
                        .into_font()
                        .color(&BLACK)
                        .pos(Pos::new(HPos::Left, VPos::Center)),
                ))
                .map_err(fail)?;
        }
        root.present().map_err(fail)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_through_viridis_and_clamps_at_its_ends() {
        // Viridis' first and last anchors (matplotlib's _viridis_data at 0
        // and 1, as plotters tabulates it with eight anchors).
        assert_eq!(scale_colour(0.0, 0.0, 7.0), Some(RGBColor(68, 1, 84)));
        assert_eq!(scale_colour(7.0, 0.0, 7.0), Some(RGBColor(254, 232, 37)));
        assert_eq!(scale_colour(-3.0, 0.0, 7.0), Some(RGBColor(68, 1, 84)));
        assert_eq!(scale_colour(99.0, 0.0, 7.0), Some(RGBColor(254, 232, 37)));
        // An anchor: the fourth of eight at 3/7 of the range.
        assert_eq!(scale_colour(3.0, 0.0, 7.0), Some(RGBColor(39, 127, 143)));
        // Half-way between the first two anchors: (68+70)/2, (1+50)/2, (84+127)/2.
        assert_eq!(scale_colour(0.5, 0.0, 7.0), Some(RGBColor(69, 26, 106)));
        assert_eq!(scale_colour(f64::NAN, 0.0, 7.0), None);
        assert_eq!(scale_colour(1.0, 2.0, 2.0), None);
    }

    fn map() -> HeatMap {
        let values = vec![
            vec![Some(1.5), None, Some(0.4)],
            vec![None, Some(6.2), Some(9.0)],
        ];
        let marked = vec![vec![false, false, false], vec![false, true, true]];
        HeatMap {
            row_label: "Hs, m".into(),
            column_label: "Tp, s".into(),
            panels: vec![
                HeatPanel {
                    caption: "gyros off".into(),
                    values: values.clone(),
                    marked,
                },
                HeatPanel {
                    caption: "gyros on".into(),
                    values,
                    marked: vec![],
                },
            ],
            scale_label: "RMS roll, deg".into(),
            mark_note: "outlined: above the 4° limit".into(),
            ..HeatMap::new(
                "RMS roll over the scatter diagram",
                vec!["0.9".into(), "1.9".into()],
                vec!["7.5".into(), "8.8".into(), "9.7".into()],
            )
        }
    }

    #[test]
    fn the_scale_defaults_to_zero_to_the_largest_value() {
        assert_eq!(map().scale_range(), (0.0, 9.0));
        let empty = HeatMap::new("t", vec![], vec![]);
        assert_eq!(empty.scale_range(), (0.0, 1.0));
    }

    #[test]
    fn the_heat_map_renders_its_labels_cells_and_marks() {
        let map = map();
        let svg = map.to_svg().unwrap();
        for label in [
            "RMS roll over the scatter diagram",
            "gyros off",
            "gyros on",
            "Hs, m",
            "Tp, s",
            "RMS roll, deg",
            "outlined: above the 4° limit",
            "8.8",
            "1.9",
            "6.2",
        ] {
            assert!(svg.contains(label), "no `{label}` in the SVG");
        }
        // Four filled cells per panel and two marks, plus the ramp's 100
        // steps: no rectangle for the empty cells.
        let rectangles = svg.matches("<rect").count();
        assert!(rectangles >= 2 * 4 + 2 + 100, "{rectangles}");
        let png = map.to_png().unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let info = decoder.read_info().unwrap();
        assert_eq!((info.info().width, info.info().height), (1100, 560));
    }
}
