//! What a simulation returns: the time series on the output grid and the
//! metrics computed from them.

use crate::metrics::{SignalStatistics, lane_sum, max_abs};

/// Torque about the three ship axes (x forward, y to port, z up), N m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxisTorque {
    /// About x (roll).
    pub roll: f64,
    /// About y (pitch).
    pub pitch: f64,
    /// About z (yaw).
    pub yaw: f64,
}

/// The time series of one gyro unit.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct UnitSeries {
    /// Precession angle β, rad.
    pub precession: Vec<f64>,
    /// Precession rate β', rad/s.
    pub precession_rate: Vec<f64>,
    /// The unit's torque on the hull, N m.
    pub torque: Vec<AxisTorque>,
    /// Power taken out by the unit's passive damper, W.
    pub damper_power: Vec<f64>,
}

/// Everything recorded on the output grid.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TimeSeries {
    /// Output times, s.
    pub time: Vec<f64>,
    /// Wave slope α, rad.
    pub wave_slope: Vec<f64>,
    /// Wave excitation moment Δ·GM·r·α, N m.
    pub wave_moment: Vec<f64>,
    /// Roll angle φ, rad.
    pub roll: Vec<f64>,
    /// Roll rate φ', rad/s.
    pub roll_rate: Vec<f64>,
    /// One entry per gyro unit, in the order they were added.
    pub units: Vec<UnitSeries>,
    /// Sum of the units' hull torques, N m.
    pub total_torque: Vec<AxisTorque>,
}

impl TimeSeries {
    /// Number of output points.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }
}

/// Precession use of one unit.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PrecessionUse {
    /// Largest |β| reached, rad.
    pub max_precession: f64,
    /// Time spent at or beyond the end stops, s (0 for a unit without
    /// stops).
    pub time_on_stops: f64,
    /// Mean power dissipated by the passive damper, W.
    pub mean_damper_power: f64,
}

/// A capsize: the roll angle reached the angle of vanishing stability (or
/// the capsize angle set on the builder).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Capsize {
    /// Time of the capsize, s.
    pub time: f64,
    /// The angle that counts as capsize, rad.
    pub angle: f64,
}

/// The metrics of one run.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RunMetrics {
    /// Roll angle statistics, rad.
    pub roll: SignalStatistics,
    /// Wave slope statistics, rad.
    pub wave_slope: SignalStatistics,
    /// Per unit.
    pub precession: Vec<PrecessionUse>,
    /// Largest |β| over all units, rad (0 without units).
    pub max_precession: f64,
    /// Largest |total roll torque| of the units, N m.
    pub max_total_roll_torque: f64,
    /// Largest |total pitch torque| of the units, N m.
    pub max_total_pitch_torque: f64,
    /// Largest |total yaw torque| of the units, N m. For a counter-rotating
    /// pair in symmetric motion it stays at round-off.
    pub max_total_yaw_torque: f64,
    /// Largest |yaw torque| of any single unit, N m: what the pair's
    /// cancellation is measured against.
    pub max_unit_yaw_torque: f64,
    /// Set when the run ended in a capsize.
    pub capsize: Option<Capsize>,
}

impl RunMetrics {
    /// The name of the first figure that is not finite, if any: a run
    /// whose figures are not all finite is an error, never a result.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        let statistics = |prefix: [&'static str; 5], s: &SignalStatistics| {
            [
                (prefix[0], s.mean),
                (prefix[1], s.standard_deviation),
                (prefix[2], s.rms),
                (prefix[3], s.max_abs),
                (prefix[4], s.significant_amplitude),
            ]
        };
        let mut figures = Vec::with_capacity(16 + 3 * self.precession.len());
        figures.extend(statistics(
            [
                "roll mean",
                "roll standard deviation",
                "roll RMS",
                "roll maximum",
                "roll significant amplitude",
            ],
            &self.roll,
        ));
        figures.extend(statistics(
            [
                "wave slope mean",
                "wave slope standard deviation",
                "wave slope RMS",
                "wave slope maximum",
                "wave slope significant amplitude",
            ],
            &self.wave_slope,
        ));
        figures.extend([
            ("largest precession", self.max_precession),
            ("largest total roll torque", self.max_total_roll_torque),
            ("largest total pitch torque", self.max_total_pitch_torque),
            ("largest total yaw torque", self.max_total_yaw_torque),
            ("largest unit yaw torque", self.max_unit_yaw_torque),
        ]);
        for unit in &self.precession {
            figures.extend([
                ("a unit's largest precession", unit.max_precession),
                ("a unit's time on the stops", unit.time_on_stops),
                ("a unit's mean damper power", unit.mean_damper_power),
            ]);
        }
        figures
            .into_iter()
            .find(|(_, value)| !value.is_finite())
            .map(|(name, _)| name)
    }
}

/// One finished run: its series and metrics.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RunResult {
    /// The recorded time series.
    pub series: TimeSeries,
    /// Metrics computed from the series.
    pub metrics: RunMetrics,
}

impl RunResult {
    /// Computes the metrics of `series`. `stops` holds each unit's β_max
    /// (if it has stops), `interval` the output spacing.
    pub(crate) fn from_series(
        series: TimeSeries,
        stops: &[Option<f64>],
        interval: f64,
        capsize: Option<Capsize>,
    ) -> Self {
        let metrics = RunMetrics::of(&series, stops, interval, capsize);
        Self { series, metrics }
    }
}

impl RunMetrics {
    /// The metrics of no run (every figure zero), a placeholder until a
    /// run computes them.
    pub(crate) fn none() -> Self {
        let zero = SignalStatistics {
            mean: 0.0,
            standard_deviation: 0.0,
            rms: 0.0,
            max_abs: 0.0,
            significant_amplitude: 0.0,
        };
        Self {
            roll: zero,
            wave_slope: zero,
            precession: Vec::new(),
            max_precession: 0.0,
            max_total_roll_torque: 0.0,
            max_total_pitch_torque: 0.0,
            max_total_yaw_torque: 0.0,
            max_unit_yaw_torque: 0.0,
            capsize: None,
        }
    }

    /// The metrics of `series`. `stops` holds each unit's β_max (if it has
    /// stops), `interval` the output spacing.
    pub(crate) fn of(
        series: &TimeSeries,
        stops: &[Option<f64>],
        interval: f64,
        capsize: Option<Capsize>,
    ) -> Self {
        let statistics = |values: &[f64]| {
            SignalStatistics::of(values).unwrap_or(SignalStatistics {
                mean: 0.0,
                standard_deviation: 0.0,
                rms: 0.0,
                max_abs: values.first().map_or(0.0, |v| v.abs()),
                significant_amplitude: 0.0,
            })
        };
        let precession: Vec<PrecessionUse> = series
            .units
            .iter()
            .zip(stops)
            .map(|(unit, stop)| {
                let limit = stop.unwrap_or(f64::INFINITY);
                let samples_on_stops = unit
                    .precession
                    .iter()
                    .filter(|beta| beta.abs() >= limit)
                    .count();
                let count = unit.damper_power.len().max(1) as f64;
                PrecessionUse {
                    max_precession: max_abs(&unit.precession),
                    time_on_stops: samples_on_stops as f64 * interval,
                    mean_damper_power: lane_sum(&unit.damper_power, |power| power) / count,
                }
            })
            .collect();
        let (mut max_roll, mut max_pitch, mut max_yaw) = (0.0_f64, 0.0_f64, 0.0_f64);
        for torque in &series.total_torque {
            max_roll = max_roll.max(torque.roll.abs());
            max_pitch = max_pitch.max(torque.pitch.abs());
            max_yaw = max_yaw.max(torque.yaw.abs());
        }
        let max_unit_yaw_torque = series.units.iter().fold(0.0_f64, |largest, unit| {
            unit.torque
                .iter()
                .fold(largest, |largest, torque| largest.max(torque.yaw.abs()))
        });
        RunMetrics {
            roll: statistics(&series.roll),
            wave_slope: statistics(&series.wave_slope),
            max_precession: precession.iter().fold(0.0, |m, p| m.max(p.max_precession)),
            precession,
            max_total_roll_torque: max_roll,
            max_total_pitch_torque: max_pitch,
            max_total_yaw_torque: max_yaw,
            max_unit_yaw_torque,
            capsize,
        }
    }
}

#[cfg(test)]
mod finiteness_tests {
    use super::*;

    fn finite_metrics() -> RunMetrics {
        let statistics = SignalStatistics {
            mean: 0.0,
            standard_deviation: 0.1,
            rms: 0.1,
            max_abs: 0.3,
            significant_amplitude: 0.2,
        };
        RunMetrics {
            roll: statistics,
            wave_slope: statistics,
            precession: vec![PrecessionUse {
                max_precession: 0.5,
                time_on_stops: 0.0,
                mean_damper_power: 10.0,
            }],
            max_precession: 0.5,
            max_total_roll_torque: 100.0,
            max_total_pitch_torque: 0.0,
            max_total_yaw_torque: 0.0,
            max_unit_yaw_torque: 5.0,
            capsize: None,
        }
    }

    #[test]
    fn the_first_non_finite_figure_is_named() {
        assert_eq!(finite_metrics().first_non_finite(), None);
        let mut metrics = finite_metrics();
        metrics.roll.standard_deviation = f64::INFINITY;
        assert_eq!(metrics.first_non_finite(), Some("roll standard deviation"));
        let mut metrics = finite_metrics();
        metrics.precession[0].mean_damper_power = f64::NAN;
        assert_eq!(
            metrics.first_non_finite(),
            Some("a unit's mean damper power")
        );
    }
}
