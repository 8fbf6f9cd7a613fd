//! The commands' figures: a comparison's time series (the paper's
//! Figs. 1–5 with the precession added), a spectrum, and a sweep's
//! reductions.

use gyrostab::sea::{GRAVITY, Spectrum};
use gyrostab_sim::{Comparison, TimeSeries};

use crate::plot::{Figure, Line, PALETTE, Panel};

fn degrees_against_time(series: &TimeSeries, values: &[f64]) -> Vec<(f64, f64)> {
    series
        .time
        .iter()
        .zip(values)
        .map(|(&t, &value)| (t, value.to_degrees()))
        .collect()
}

/// Wave slope; roll with the gyros off; roll with them on (on the same
/// scale as off, so the reduction shows); each unit's precession with its
/// stops — the paper's Figs. 1–5 (a)–(c) and the precession that explains
/// them. `stops_deg` is the end-stop angle, drawn as dashed lines.
pub fn comparison_figure(title: &str, comparison: &Comparison, stops_deg: Option<f64>) -> Figure {
    let (off, on) = (&comparison.off.series, &comparison.on.series);
    let roll_limit = off
        .roll
        .iter()
        .chain(&on.roll)
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .to_degrees()
        * 1.05;
    let roll_range = (roll_limit > 0.0).then_some((-roll_limit, roll_limit));
    let mut panels = vec![
        Panel {
            y_label: "wave slope α [°]".to_owned(),
            lines: vec![Line {
                label: None,
                points: degrees_against_time(on, &on.wave_slope),
                color: PALETTE[0],
                markers: false,
            }],
            guides: vec![],
            y_range: None,
        },
        Panel {
            y_label: "roll φ, gyros off [°]".to_owned(),
            lines: vec![Line {
                label: None,
                points: degrees_against_time(off, &off.roll),
                color: PALETTE[1],
                markers: false,
            }],
            guides: vec![],
            y_range: roll_range,
        },
        Panel {
            y_label: "roll φ, gyros on [°]".to_owned(),
            lines: vec![Line {
                label: None,
                points: degrees_against_time(on, &on.roll),
                color: PALETTE[2],
                markers: false,
            }],
            guides: vec![],
            y_range: roll_range,
        },
    ];
    if !on.units.is_empty() {
        panels.push(Panel {
            y_label: "precession β [°]".to_owned(),
            lines: on
                .units
                .iter()
                .enumerate()
                .map(|(index, unit)| Line {
                    label: Some(format!("unit {}", index + 1)),
                    points: degrees_against_time(on, &unit.precession),
                    color: PALETTE[(3 + index) % PALETTE.len()],
                    markers: false,
                })
                .collect(),
            guides: stops_deg.map_or_else(Vec::new, |angle| vec![-angle, angle]),
            y_range: None,
        });
    }
    Figure {
        title: title.to_owned(),
        x_label: "time t [s]".to_owned(),
        panels,
        width: 1200,
        panel_height: 230,
    }
}

/// The elevation spectrum and the slope spectrum `ω⁴/g² S(ω)` up to
/// `cutoff` (rad/s).
pub fn spectrum_figure(title: &str, spectrum: &dyn Spectrum, cutoff: f64, upper: f64) -> Figure {
    let points = 800;
    let omegas: Vec<f64> = (1..=points)
        .map(|k| upper * k as f64 / points as f64)
        .collect();
    let elevation: Vec<(f64, f64)> = omegas.iter().map(|&w| (w, spectrum.density(w))).collect();
    let slope: Vec<(f64, f64)> = omegas
        .iter()
        .filter(|&&w| w <= cutoff)
        .map(|&w| (w, w.powi(4) / (GRAVITY * GRAVITY) * spectrum.density(w)))
        .collect();
    Figure {
        title: title.to_owned(),
        x_label: "wave frequency ω [rad/s]".to_owned(),
        panels: vec![
            Panel {
                y_label: "S(ω) [m² s/rad]".to_owned(),
                lines: vec![Line {
                    label: None,
                    points: elevation,
                    color: PALETTE[0],
                    markers: false,
                }],
                guides: vec![],
                y_range: None,
            },
            Panel {
                y_label: "slope S_α(ω) [rad² s/rad]".to_owned(),
                lines: vec![Line {
                    label: Some(format!("ω⁴/g² S(ω), cut off at {cutoff} rad/s")),
                    points: slope,
                    color: PALETTE[1],
                    markers: false,
                }],
                guides: vec![],
                y_range: None,
            },
        ],
        width: 1000,
        panel_height: 300,
    }
}

/// Roll reduction by standard deviation against sea state, one line per
/// gyro setting.
pub fn sweep_figure(title: &str, lines: Vec<(String, Vec<(f64, f64)>)>) -> Figure {
    Figure {
        title: title.to_owned(),
        x_label: "WMO sea state".to_owned(),
        panels: vec![Panel {
            y_label: "roll reduction by std [%]".to_owned(),
            lines: lines
                .into_iter()
                .enumerate()
                .map(|(index, (label, points))| Line {
                    label: Some(label),
                    points,
                    color: PALETTE[index % PALETTE.len()],
                    markers: false,
                })
                .collect(),
            guides: vec![0.0],
            y_range: None,
        }],
        width: 1000,
        panel_height: 500,
    }
}
