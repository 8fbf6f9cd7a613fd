//! Statistics of a roll record: the measures naval architects compare, and
//! roll reduction by each of them.

/// Summary statistics of one signal sampled on a uniform grid (a roll angle
/// in rad, say).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SignalStatistics {
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation with the `k − 1` divisor (the seed paper's
    /// eq. 29 and 35).
    pub standard_deviation: f64,
    /// Root mean square about zero.
    pub rms: f64,
    /// Largest absolute value (the seed paper's Table 1 measure).
    pub max_abs: f64,
    /// Significant amplitude: the mean of the highest third of the
    /// half-cycle amplitudes (see [`half_cycle_amplitudes`]), the "1/3
    /// highest" value of seakeeping practice.
    pub significant_amplitude: f64,
}

impl SignalStatistics {
    /// The statistics of `samples`; `None` for fewer than two samples or any
    /// non-finite sample.
    ///
    /// ```
    /// use gyrostab_sim::SignalStatistics;
    /// // A pure sine of amplitude 2 over whole periods.
    /// let samples: Vec<f64> = (0..10_000)
    ///     .map(|k| 2.0 * (std::f64::consts::TAU * k as f64 / 1000.0).sin())
    ///     .collect();
    /// let statistics = SignalStatistics::of(&samples).unwrap();
    /// assert!((statistics.standard_deviation - 2.0 / 2f64.sqrt()).abs() < 1e-3);
    /// assert!((statistics.max_abs - 2.0).abs() < 1e-9);
    /// assert!((statistics.significant_amplitude - 2.0).abs() < 1e-4);
    /// ```
    pub fn of(samples: &[f64]) -> Option<Self> {
        if samples.len() < 2 || samples.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let count = samples.len() as f64;
        let mean = lane_sum(samples, |v| v) / count;
        let variance = lane_sum(samples, |v| (v - mean) * (v - mean)) / (count - 1.0);
        let rms = (lane_sum(samples, |v| v * v) / count).sqrt();
        Some(Self {
            mean,
            standard_deviation: variance.sqrt(),
            rms,
            max_abs: max_abs(samples),
            significant_amplitude: significant_amplitude(samples),
        })
    }
}

/// Number of running sums [`lane_sum`] keeps side by side.
const LANES: usize = 4;

/// The sum of `term(x)` over `samples` in four interleaved running sums
/// (sample `k` into sum `k mod 4`), combined as `(s0 + s1) + (s2 + s3)`.
/// One running sum costs an addition's latency per sample; four
/// independent ones cost a quarter of it, and their rounding error is no
/// larger (each adds a quarter of the terms). The order is fixed, so the
/// result is the same on every run.
#[inline]
pub(crate) fn lane_sum(samples: &[f64], term: impl Fn(f64) -> f64) -> f64 {
    let mut lanes = [0.0; LANES];
    let mut chunks = samples.chunks_exact(LANES);
    for chunk in &mut chunks {
        for (lane, &value) in lanes.iter_mut().zip(chunk) {
            *lane += term(value);
        }
    }
    for (lane, &value) in lanes.iter_mut().zip(chunks.remainder()) {
        *lane += term(value);
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
}

/// The largest |x| of `samples` (0 for none). A maximum is exact in any
/// order, so it is taken in four interleaved lanes, off the latency of one
/// running maximum.
pub(crate) fn max_abs(samples: &[f64]) -> f64 {
    let mut lanes = [0.0_f64; LANES];
    let mut chunks = samples.chunks_exact(LANES);
    for chunk in &mut chunks {
        for (lane, value) in lanes.iter_mut().zip(chunk) {
            *lane = lane.max(value.abs());
        }
    }
    for value in chunks.remainder() {
        lanes[0] = lanes[0].max(value.abs());
    }
    lanes[0].max(lanes[1]).max(lanes[2].max(lanes[3]))
}

/// The amplitudes of the half cycles of `samples`: the largest |x| between
/// successive sign changes (a half cycle cut off by the record's ends counts
/// too, since short records have few cycles). Zero samples do not start a
/// new half cycle.
pub fn half_cycle_amplitudes(samples: &[f64]) -> Vec<f64> {
    // Two passes: the sign changes (a sign flips every few dozen samples
    // of a roll record, so the branch is well predicted), then each half
    // cycle's largest |x| in lanes ([`max_abs`]; zeros inside it do not
    // change a maximum of absolute values).
    let mut amplitudes = Vec::new();
    let Some(first) = samples.iter().position(|&v| v != 0.0) else {
        return amplitudes;
    };
    let mut positive = samples[first] > 0.0;
    let mut start = first;
    for (index, &value) in samples.iter().enumerate().skip(first + 1) {
        if value != 0.0 && (value > 0.0) != positive {
            amplitudes.push(max_abs(&samples[start..index]));
            positive = !positive;
            start = index;
        }
    }
    amplitudes.push(max_abs(&samples[start..]));
    amplitudes
}

/// Mean of the highest third of the half-cycle amplitudes (at least one).
/// Zero for a record that never leaves zero.
pub fn significant_amplitude(samples: &[f64]) -> f64 {
    let mut amplitudes = half_cycle_amplitudes(samples);
    if amplitudes.is_empty() {
        return 0.0;
    }
    amplitudes.sort_by(|a, b| b.total_cmp(a));
    let count = amplitudes.len().div_ceil(3);
    amplitudes[..count].iter().sum::<f64>() / count as f64
}

/// Roll reduction by one measure, `(off − on) / off` (the seed paper's
/// eq. 36 for the standard deviation): 1 removes all roll, 0 none, negative
/// values mean the gyros made it worse. `None` when the gyro-off value is
/// zero.
pub fn reduction(off: f64, on: f64) -> Option<f64> {
    (off > 0.0).then(|| (off - on) / off)
}

/// Roll reduction by the three measures a report gives.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RollReduction {
    /// By standard deviation (eq. 36).
    pub by_standard_deviation: f64,
    /// By maximum amplitude (the measure of the seed paper's Table 1).
    pub by_maximum: f64,
    /// By significant amplitude.
    pub by_significant_amplitude: f64,
}

impl RollReduction {
    /// Reduction from the gyro-off statistics `off` to the gyro-on `on`;
    /// `None` if the gyro-off roll is identically zero.
    pub fn between(off: &SignalStatistics, on: &SignalStatistics) -> Option<Self> {
        Some(Self {
            by_standard_deviation: reduction(off.standard_deviation, on.standard_deviation)?,
            by_maximum: reduction(off.max_abs, on.max_abs)?,
            by_significant_amplitude: reduction(
                off.significant_amplitude,
                on.significant_amplitude,
            )?,
        })
    }
}

/// Mean and a 95 % interval of a Monte Carlo sample.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Spread {
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (k − 1).
    pub standard_deviation: f64,
    /// 2.5 % empirical quantile (linear interpolation between order
    /// statistics, Hyndman & Fan type 7, as numpy's default).
    pub lower_95: f64,
    /// 97.5 % empirical quantile.
    pub upper_95: f64,
    /// Number of values.
    pub count: usize,
}

impl Spread {
    /// The spread of `values`; `None` if empty or any value is not finite.
    ///
    /// ```
    /// use gyrostab_sim::Spread;
    /// let spread = Spread::of(&[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
    /// assert_eq!(spread.mean, 3.0);
    /// assert!((spread.lower_95 - 1.1).abs() < 1e-12);
    /// assert!((spread.upper_95 - 4.9).abs() < 1e-12);
    /// ```
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let count = values.len();
        let mean = values.iter().sum::<f64>() / count as f64;
        let standard_deviation = if count > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (count - 1) as f64).sqrt()
        } else {
            0.0
        };
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        Some(Self {
            mean,
            standard_deviation,
            lower_95: quantile(&sorted, 0.025),
            upper_95: quantile(&sorted, 0.975),
            count,
        })
    }
}

/// Type-7 quantile of sorted values.
fn quantile(sorted: &[f64], probability: f64) -> f64 {
    let position = probability * (sorted.len() - 1) as f64;
    let below = position.floor() as usize;
    let above = (below + 1).min(sorted.len() - 1);
    let fraction = position - below as f64;
    sorted[below] + fraction * (sorted[above] - sorted[below])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact equality for values that are sums of a few exact binary
    /// fractions, stated as a tolerance for the float lint.
    fn same(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-15 * b.abs().max(1.0)
    }

    #[test]
    fn half_cycles_of_a_hand_made_record() {
        let record = [0.0, 1.0, 3.0, 2.0, -1.0, -4.0, 0.0, -2.0, 5.0, 1.0];
        assert_eq!(half_cycle_amplitudes(&record), vec![3.0, 4.0, 5.0]);
        // Highest third of three amplitudes: the single largest.
        assert!(same(significant_amplitude(&record), 5.0));
        let six = [1.0, -2.0, 3.0, -4.0, 5.0, -6.0];
        assert!(same(significant_amplitude(&six), 5.5));
        assert!(same(significant_amplitude(&[0.0, 0.0]), 0.0));
    }

    #[test]
    fn statistics_by_hand() {
        let statistics = SignalStatistics::of(&[1.0, -1.0, 3.0, -3.0]).unwrap();
        assert!(same(statistics.mean, 0.0));
        // Σ(x − 0)² = 20, divided by k − 1 = 3.
        assert!((statistics.standard_deviation - (20.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert!((statistics.rms - 5f64.sqrt()).abs() < 1e-15);
        assert!(same(statistics.max_abs, 3.0));
        assert!(SignalStatistics::of(&[1.0]).is_none());
        assert!(SignalStatistics::of(&[1.0, f64::NAN]).is_none());
    }

    #[test]
    fn lane_sums_and_maxima_agree_with_plain_ones() {
        // Exact binary fractions: every order of summation gives the same.
        assert_eq!(lane_sum(&[], |v| v).to_bits(), 0.0_f64.to_bits());
        for length in 1..23 {
            let values: Vec<f64> = (0..length).map(|k| (k as f64 - 7.0) * 0.25).collect();
            let plain: f64 = values.iter().sum();
            assert_eq!(
                lane_sum(&values, |v| v).to_bits(),
                plain.to_bits(),
                "length {length}"
            );
            let largest = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            assert_eq!(
                max_abs(&values).to_bits(),
                largest.to_bits(),
                "length {length}"
            );
        }
        // A half cycle's amplitude whatever lane its peak falls in.
        for peak in 0..9 {
            let mut record = vec![0.5; 9];
            record[peak] = 2.0;
            record.extend([-1.0, -3.0]);
            assert_eq!(
                half_cycle_amplitudes(&record),
                vec![2.0, 3.0],
                "peak {peak}"
            );
        }
        assert!(half_cycle_amplitudes(&[0.0, 0.0]).is_empty());
    }

    #[test]
    fn reduction_by_each_measure() {
        assert_eq!(reduction(2.0, 0.5), Some(0.75));
        assert_eq!(reduction(0.0, 0.5), None);
        assert_eq!(reduction(1.0, 2.0), Some(-1.0));
    }

    #[test]
    fn spread_quantiles_match_numpy() {
        // numpy.quantile([3, 1, 4, 1, 5, 9, 2, 6], [0.025, 0.975]) = [1.0, 8.475]
        let spread = Spread::of(&[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0]).unwrap();
        assert!((spread.lower_95 - 1.0).abs() < 1e-12);
        assert!((spread.upper_95 - 8.475).abs() < 1e-12);
        assert_eq!(spread.count, 8);
    }
}
