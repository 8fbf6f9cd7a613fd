//! A record tabulated on a time grid, by inverse FFT where the components
//! lie on a uniform frequency grid, and exact everywhere else.

use crate::error::{Result, SeaError, positive};
use crate::excitation::WaveExcitation;
use crate::synthesis::IrregularWave;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::collections::HashMap;
use std::sync::{Arc, LazyLock, Mutex};

/// Most samples a table may hold.
pub const MAX_SAMPLES: usize = 20_000_000;
/// Most sine terms a table summed directly may take (components × samples;
/// about ten seconds of work): past it the record is refused, naming how
/// many components it may have, instead of running for hours.
pub const MAX_SUMMATION_TERMS: f64 = 2e9;

/// Largest FFT the sampler will plan (2²⁴ points, 256 MiB of complex
/// numbers); above it the table is summed directly.
const MAX_FFT: usize = 1 << 24;

/// `t` within this many grid steps of a grid point is served from the
/// table. It covers the rounding of `t0 + n h` and `t + h/2` in an
/// integrator; the table value is then the record at the grid point, which
/// differs from the record at `t` by at most `|α'| · 10⁻⁹ Δt`.
pub const GRID_SNAP: f64 = 1e-9;

/// Plans are expensive (about as long as the transform itself) and the
/// same length recurs for every seed of a sea state: they are cached for
/// the life of the process, one per length. Each is made by a planner of
/// its own: a shared planner reuses the sub-transforms of lengths planned
/// before, so a length's plan (and the record's last bits) would depend on
/// what the process had synthesised earlier. A fresh planner picks its
/// algorithm from the length and the CPU's features alone, so a seed gives
/// the same record whatever came before it, run to run on one machine.
static PLANS: LazyLock<Mutex<PlanCache>> = LazyLock::new(|| Mutex::new(HashMap::new()));

/// The inverse plans by length.
type PlanCache = HashMap<usize, Arc<dyn Fft<f64>>>;

fn inverse_plan(size: usize) -> Arc<dyn Fft<f64>> {
    let mut plans = PLANS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    Arc::clone(
        plans
            .entry(size)
            .or_insert_with(|| FftPlanner::new().plan_fft_inverse(size)),
    )
}

/// The smallest integer `>= x` with no prime factor above 7 (an FFT of that
/// length runs on rustfft's fast butterflies), or `None` past 2²⁴.
pub(crate) fn next_smooth(x: f64) -> Option<usize> {
    if !(x.is_finite() && x >= 1.0) || x > MAX_FFT as f64 {
        return None;
    }
    let mut n = x.ceil() as usize;
    while n <= MAX_FFT {
        if is_smooth(n) {
            return Some(n);
        }
        n += 1;
    }
    None
}

/// The largest integer `<= x` with no prime factor above 7, or `None`
/// below 1 or past 2²⁴.
pub(crate) fn previous_smooth(x: f64) -> Option<usize> {
    if !(x.is_finite() && x >= 1.0) || x > MAX_FFT as f64 {
        return None;
    }
    let mut n = x.floor() as usize;
    while n >= 1 {
        if is_smooth(n) {
            return Some(n);
        }
        n -= 1;
    }
    None
}

fn is_smooth(n: usize) -> bool {
    let mut m = n;
    for p in [2, 3, 5, 7] {
        while m % p == 0 {
            m /= p;
        }
    }
    m == 1
}

/// How a [`SampledWave`]'s table was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SamplingMethod {
    /// One complex inverse FFT of this length over a full repetition
    /// period, elevation in the real and slope in the imaginary part.
    Fft {
        /// The transform length `M = 2π/(Δω Δt)`.
        size: usize,
    },
    /// Exact summation of every component at every sample.
    Summation,
}

/// An [`IrregularWave`] with its elevation and slope tabulated at
/// `t_n = n Δt`, `n = 0 … ⌊duration/Δt⌋`.
///
/// As a [`WaveExcitation`] it returns the table at grid points (within
/// [`GRID_SNAP`] of a step) and sums the components exactly anywhere else,
/// so it is exact at any `t`; an RK4 integration with step `h = 2Δt` only
/// ever reads the table.
///
/// The table is one inverse FFT when the components sit on `n Δω` with
/// `2π/(Δω Δt)` an integer `M`: with `c_n = a_n e^(iε_n)`,
/// `X[n] = c_n (1 + s_n/a_n)/2` and `X[M − n] = c̄_n (1 − s_n/a_n)/2` give
/// `Σ X e^(2πi n m/M) = ζ(t_m) + i α(t_m)` exactly (to rounding).
///
/// ```
/// use gyrostab_sea::{IrregularWave, Jonswap, SamplingMethod, WaveExcitation};
///
/// let sea = Jonswap::new(2.5, 9.0, 3.3)?;
/// let table = IrregularWave::builder(&sea)
///     .seed(1)
///     .duration(150.0)
///     .components(256)
///     .cutoff(4.0)
///     .build_sampled(0.005)?;
/// assert_eq!(table.len(), 30_001);
/// assert!(matches!(table.method(), SamplingMethod::Fft { .. }));
/// // The FFT table agrees with the exact sum; off the grid it is the exact sum.
/// let exact = table.wave();
/// let scale = exact.slope_variance().sqrt();
/// assert!((table.slope(12.345) - exact.slope(12.345)).abs() < 1e-12 * scale);
/// assert!((table.slope_samples()[2469] - exact.slope(2469.0 * 0.005)).abs() < 1e-11 * scale);
/// # Ok::<(), gyrostab_sea::SeaError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SampledWave {
    wave: IrregularWave,
    time_step: f64,
    /// `1/Δt`, so that finding a grid index is a multiplication.
    inverse_time_step: f64,
    elevation: Vec<f64>,
    slope: Vec<f64>,
    method: SamplingMethod,
}

impl SampledWave {
    /// Tabulate `wave` every `time_step` (s) over its duration.
    ///
    /// # Errors
    /// [`SeaError::NotPositive`] / [`SeaError::NotFinite`] naming
    /// `time_step`; [`SeaError::AboveMaximum`] naming `samples` for more
    /// than [`MAX_SAMPLES`].
    pub fn new(wave: IrregularWave, time_step: f64) -> Result<Self> {
        let dt = positive("time_step", time_step)?;
        let count = sample_count(&wave, dt)?;
        let (mut elevation, mut slope) = (Vec::new(), Vec::new());
        let method = tabulate(&wave, dt, count, &mut elevation, &mut slope)?;
        Ok(Self {
            wave,
            time_step: dt,
            inverse_time_step: 1.0 / dt,
            elevation,
            slope,
            method,
        })
    }

    /// The same table for seed `seed`, computed in this table's memory:
    /// the record is the one [`IrregularWaveBuilder::build_sampled`] makes
    /// with that seed and otherwise the same settings, bit for bit, without
    /// fresh memory and without integrating the spectrum's cells again
    /// (their energies do not depend on the seed). Repeated runs over seeds
    /// (a Monte Carlo) use it.
    ///
    /// Returns `false`, leaving the table as it was, when more than the
    /// phases depends on the seed (a [`FrequencyGrid::Perturbed`] grid or
    /// [`Amplitudes::Rayleigh`] amplitudes): such a record needs its
    /// spectrum and is built afresh.
    ///
    /// ```
    /// use gyrostab_sea::{IrregularWave, Jonswap};
    ///
    /// let sea = Jonswap::new(1.0, 4.0, 3.3)?;
    /// let table = |seed| {
    ///     IrregularWave::builder(&sea)
    ///         .seed(seed)
    ///         .duration(60.0)
    ///         .components(128)
    ///         .cutoff(8.0)
    ///         .build_sampled(0.005)
    /// };
    /// let mut reused = table(1)?;
    /// assert!(reused.reseed(2)?);
    /// let fresh = table(2)?;
    /// assert_eq!(reused.wave().seed(), 2);
    /// assert!(reused.slope_samples().iter().zip(fresh.slope_samples()).all(|(a, b)| a.to_bits() == b.to_bits()));
    /// # Ok::<(), gyrostab_sea::SeaError>(())
    /// ```
    ///
    /// [`IrregularWaveBuilder::build_sampled`]: crate::IrregularWaveBuilder::build_sampled
    /// [`FrequencyGrid::Perturbed`]: crate::FrequencyGrid::Perturbed
    /// [`Amplitudes::Rayleigh`]: crate::Amplitudes::Rayleigh
    ///
    /// # Errors
    /// As [`SampledWave::new`] (never for a table that was built).
    pub fn reseed(&mut self, seed: u64) -> Result<bool> {
        if !self.wave.redraw_phases(seed) {
            return Ok(false);
        }
        let count = self.elevation.len();
        self.method = tabulate(
            &self.wave,
            self.time_step,
            count,
            &mut self.elevation,
            &mut self.slope,
        )?;
        Ok(true)
    }

    /// The exact record behind the table.
    pub fn wave(&self) -> &IrregularWave {
        &self.wave
    }

    /// The grid step `Δt`, s.
    pub fn time_step(&self) -> f64 {
        self.time_step
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.elevation.len()
    }

    /// Whether the table is empty (never: it holds at least `t = 0`).
    pub fn is_empty(&self) -> bool {
        self.elevation.is_empty()
    }

    /// `ζ(n Δt)`, m.
    pub fn elevation_samples(&self) -> &[f64] {
        &self.elevation
    }

    /// `α(n Δt)`, rad.
    pub fn slope_samples(&self) -> &[f64] {
        &self.slope
    }

    /// How the table was computed.
    pub fn method(&self) -> SamplingMethod {
        self.method
    }

    /// The table index of `t`, if `t` is a grid point.
    #[inline]
    fn index(&self, t: f64) -> Option<usize> {
        // A multiplication by 1/Δt instead of a division: the two differ by
        // an ulp of x, far inside the snap.
        let x = t * self.inverse_time_step;
        // Nearest grid index by truncating x + ½ (a single conversion, where
        // `f64::round` is a library call on baseline x86-64); it differs from
        // rounding only at exact halves, which are never within the snap.
        if !(x >= -0.5 && x < self.elevation.len() as f64) {
            return None;
        }
        let n = (x + 0.5) as usize;
        ((x - n as f64).abs() <= GRID_SNAP && n < self.elevation.len()).then_some(n)
    }
}

// Inlined: a simulation reads the table at every integrator stage.
impl WaveExcitation for SampledWave {
    #[inline]
    fn elevation(&self, t: f64) -> f64 {
        match self.index(t) {
            Some(n) => self.elevation[n],
            None => self.wave.elevation(t),
        }
    }

    #[inline]
    fn slope(&self, t: f64) -> f64 {
        match self.index(t) {
            Some(n) => self.slope[n],
            None => self.wave.slope(t),
        }
    }

    #[inline]
    fn elevation_and_slope(&self, t: f64) -> (f64, f64) {
        match self.index(t) {
            Some(n) => (self.elevation[n], self.slope[n]),
            None => self.wave.elevation_and_slope(t),
        }
    }
}

/// Number of samples of `wave` on a grid of `dt`: `⌊duration/Δt⌋ + 1`.
fn sample_count(wave: &IrregularWave, dt: f64) -> Result<usize> {
    let steps = (wave.duration() / dt * (1.0 + 1e-12)).floor();
    if steps.is_nan() || steps >= MAX_SAMPLES as f64 {
        return Err(SeaError::AboveMaximum {
            name: "samples",
            value: steps + 1.0,
            maximum: MAX_SAMPLES as f64,
        });
    }
    Ok(steps as usize + 1)
}

/// Fills `elevation` and `slope` (cleared first, their memory kept) with
/// the first `count` samples of `wave` on a grid of `dt`: by one inverse
/// FFT where the frequencies allow it, by summation otherwise.
fn tabulate(
    wave: &IrregularWave,
    dt: f64,
    count: usize,
    elevation: &mut Vec<f64>,
    slope: &mut Vec<f64>,
) -> Result<SamplingMethod> {
    elevation.clear();
    slope.clear();
    if let Some(size) = fft_table(wave, dt, count, elevation, slope) {
        return Ok(SamplingMethod::Fft { size });
    }
    let components = wave.components().len();
    if components as f64 * count as f64 > MAX_SUMMATION_TERMS {
        return Err(SeaError::AboveMaximum {
            name: "components",
            value: components as f64,
            maximum: (MAX_SUMMATION_TERMS / count as f64).floor(),
        });
    }
    elevation.reserve(count);
    slope.reserve(count);
    for n in 0..count {
        let (z, a) = wave.elevation_and_slope(n as f64 * dt);
        elevation.push(z);
        slope.push(a);
    }
    Ok(SamplingMethod::Summation)
}

/// The table by one inverse FFT into `elevation` and `slope` (empty on
/// entry), when the record's time frequencies are `n Δω` with
/// `M = 2π/(Δω Δt)` an integer and every `n < M/2`; returns `M`.
fn fft_table(
    wave: &IrregularWave,
    dt: f64,
    count: usize,
    elevation: &mut Vec<f64>,
    slope: &mut Vec<f64>,
) -> Option<usize> {
    let index = wave.uniform_index()?;
    let exact = std::f64::consts::TAU / (index.spacing * dt);
    let size = exact.round();
    if !((exact - size).abs() <= 1e-9 * size && size >= 2.0 && size <= MAX_FFT as f64) {
        return None;
    }
    let size = size as usize;
    let components = wave.components();
    let last = index.first as usize + components.len() - 1;
    if 2 * last >= size {
        return None;
    }
    let plan = inverse_plan(size);
    FFT_BUFFERS.with_borrow_mut(|buffers| {
        let (spectrum, scratch) = buffers.take(size, plan.get_inplace_scratch_len());
        // ζ + iα with α = s sin θ + q cos θ: e^{iθ}(a + s + iq)/2 +
        // e^{−iθ}(a − s + iq)/2 (q = 0 without a slope response).
        let quadrature = wave.slope_quadrature();
        for (j, c) in components.iter().enumerate() {
            let n = index.first as usize + j;
            let rotation = Complex::from_polar(1.0, c.phase);
            match quadrature {
                None => {
                    spectrum[n] += rotation * (0.5 * (c.amplitude + c.slope_amplitude));
                    spectrum[size - n] +=
                        rotation.conj() * (0.5 * (c.amplitude - c.slope_amplitude));
                }
                Some(quadrature) => {
                    let q = 0.5 * quadrature[j];
                    spectrum[n] +=
                        rotation * Complex::new(0.5 * (c.amplitude + c.slope_amplitude), q);
                    spectrum[size - n] +=
                        rotation.conj() * Complex::new(0.5 * (c.amplitude - c.slope_amplitude), q);
                }
            }
        }
        plan.process_with_scratch(spectrum, scratch);
        periodic_parts(spectrum, count, elevation, slope);
        buffers.release();
        Some(size)
    })
}

/// The first `count` samples of the periodic record whose one period is
/// `period`: the real parts (elevation) and the imaginary parts (slope). A
/// table longer than one period wraps around. Plain loops over slices, not
/// an `unzip` of a cycling iterator: that copy took a third as long as the
/// transform.
fn periodic_parts(
    period: &[Complex<f64>],
    count: usize,
    real: &mut Vec<f64>,
    imaginary: &mut Vec<f64>,
) {
    real.reserve(count.saturating_sub(real.len()));
    imaginary.reserve(count.saturating_sub(imaginary.len()));
    while real.len() < count && !period.is_empty() {
        let part = &period[..(count - real.len()).min(period.len())];
        real.extend(part.iter().map(|z| z.re));
        imaginary.extend(part.iter().map(|z| z.im));
    }
}

/// Largest transform whose buffers a thread keeps between tables (2²⁰
/// points, 32 MiB with the scratch): up to it the buffers are reused, which
/// spares the allocator the fresh pages of every table (they cost about as
/// much as the transform), above it they are freed after each table.
const MAX_KEPT_FFT: usize = 1 << 20;

/// The buffers of one thread's last transform, reused by the next.
#[derive(Default)]
struct FftBuffers {
    spectrum: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl FftBuffers {
    /// A zeroed spectrum of `size` points and a scratch of `scratch` points.
    fn take(&mut self, size: usize, scratch: usize) -> (&mut [Complex<f64>], &mut [Complex<f64>]) {
        self.spectrum.clear();
        self.spectrum.resize(size, Complex::new(0.0, 0.0));
        // The transform writes its scratch before it reads it.
        if self.scratch.len() < scratch {
            self.scratch.resize(scratch, Complex::new(0.0, 0.0));
        }
        (&mut self.spectrum, &mut self.scratch[..scratch])
    }

    /// Frees the buffers of a transform too large to keep.
    fn release(&mut self) {
        if self.spectrum.len().max(self.scratch.len()) > MAX_KEPT_FFT {
            *self = Self::default();
        }
    }
}

thread_local! {
    static FFT_BUFFERS: std::cell::RefCell<FftBuffers> = std::cell::RefCell::default();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_does_not_depend_on_the_lengths_planned_before_it() {
        // A table, then transforms of many other lengths, then the same
        // table again: the same bits (a shared planner's sub-plan reuse
        // changed them at round-off).
        let sea = crate::Jonswap::new(1.0, 6.0, 3.3).unwrap();
        let table = |duration: f64| {
            IrregularWave::builder(&sea)
                .seed(5)
                .duration(duration)
                .components(64)
                .cutoff(3.0)
                .build_sampled(0.005)
                .unwrap()
        };
        let first = table(10.0);
        for duration in [37.0, 61.0, 150.0, 600.0, 1200.0] {
            let _ = table(duration);
        }
        let again = table(10.0);
        let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(first.slope_samples()), bits(again.slope_samples()));
        assert_eq!(
            bits(first.elevation_samples()),
            bits(again.elevation_samples())
        );
    }
    use crate::jonswap::Jonswap;
    use crate::synthesis::{Amplitudes, FrequencyGrid};

    #[test]
    fn periodic_parts_wrap_around() {
        let period: Vec<Complex<f64>> = (0..3)
            .map(|k| Complex::new(k as f64, -(k as f64)))
            .collect();
        let parts = |period: &[Complex<f64>], count| {
            let (mut real, mut imaginary) = (Vec::new(), Vec::new());
            periodic_parts(period, count, &mut real, &mut imaginary);
            (real, imaginary)
        };
        let (real, imaginary) = parts(&period, 7);
        assert_eq!(real, [0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0]);
        assert_eq!(imaginary, [0.0, -1.0, -2.0, 0.0, -1.0, -2.0, 0.0]);
        let (real, _) = parts(&period, 2);
        assert_eq!(real, [0.0, 1.0]);
        assert!(parts(&[], 4).0.is_empty());
    }

    #[test]
    fn smooth_numbers() {
        assert_eq!(next_smooth(1.0), Some(1));
        assert_eq!(next_smooth(11.0), Some(12));
        assert_eq!(next_smooth(30000.0), Some(30000));
        assert_eq!(next_smooth(30001.0), Some(30240));
        assert_eq!(next_smooth(f64::NAN), None);
        assert_eq!(next_smooth(1e9), None);
        assert_eq!(previous_smooth(30239.0), Some(30000));
        assert_eq!(previous_smooth(13.0), Some(12));
        assert_eq!(previous_smooth(0.5), None);
    }

    #[test]
    fn reused_buffers_leave_no_trace_of_the_previous_table() {
        let sea = Jonswap::new(1.0, 4.0, 3.3).unwrap();
        let table = move |seed: u64, components: usize| {
            crate::IrregularWave::builder(&sea)
                .seed(seed)
                .duration(40.0)
                .components(components)
                .cutoff(7.0)
                .build_sampled(0.005)
                .unwrap()
        };
        // A table with a long period, then one with a shorter period (a
        // smaller transform in the same buffers), against the second built
        // on a fresh thread.
        let long = table(1, 400);
        let short = table(2, 100);
        let fresh = std::thread::spawn(move || table(2, 100)).join().unwrap();
        assert!(matches!(short.method(), SamplingMethod::Fft { .. }));
        assert_ne!(long.method(), short.method());
        let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(short.slope_samples()), bits(fresh.slope_samples()));
        assert_eq!(
            bits(short.elevation_samples()),
            bits(fresh.elevation_samples())
        );
        assert_eq!(
            bits(table(1, 400).slope_samples()),
            bits(long.slope_samples())
        );
    }

    #[test]
    fn a_reseeded_table_is_the_table_built_with_that_seed() {
        let sea = Jonswap::new(1.0, 4.0, 3.3).unwrap();
        let builder = |seed: u64| {
            crate::IrregularWave::builder(&sea)
                .seed(seed)
                .duration(30.0)
                .components(96)
                .cutoff(7.0)
        };
        let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        let same = |a: &SampledWave, b: &SampledWave| {
            assert_eq!(bits(a.slope_samples()), bits(b.slope_samples()));
            assert_eq!(bits(a.elevation_samples()), bits(b.elevation_samples()));
            assert_eq!(a.method(), b.method());
            assert_eq!(a.wave(), b.wave());
        };
        // By FFT, with and without a slope response, and by summation on
        // an equal-energy grid.
        let response = |c: &crate::WaveComponent| Complex::new(0.3 * c.wavenumber, -c.wavenumber);
        let mut table = builder(1).build_sampled(0.005).unwrap();
        let mut responded = builder(1)
            .build_sampled_with_slope_response(0.005, response)
            .unwrap();
        let mut summed = SampledWave::new(
            builder(1).grid(FrequencyGrid::EqualEnergy).build().unwrap(),
            0.01,
        )
        .unwrap();
        assert_eq!(summed.method(), SamplingMethod::Summation);
        for seed in [2, 1, 77] {
            assert!(table.reseed(seed).unwrap());
            same(&table, &builder(seed).build_sampled(0.005).unwrap());
            assert!(responded.reseed(seed).unwrap());
            same(
                &responded,
                &builder(seed)
                    .build_sampled_with_slope_response(0.005, response)
                    .unwrap(),
            );
            assert!(summed.reseed(seed).unwrap());
            same(
                &summed,
                &SampledWave::new(
                    builder(seed)
                        .grid(FrequencyGrid::EqualEnergy)
                        .build()
                        .unwrap(),
                    0.01,
                )
                .unwrap(),
            );
        }
        // Frequencies or amplitudes of the seed's own: left as they were.
        for mut other in [
            builder(1)
                .grid(FrequencyGrid::Perturbed)
                .build_sampled(0.01),
            builder(1)
                .amplitudes(Amplitudes::Rayleigh)
                .build_sampled(0.01),
        ]
        .map(Result::unwrap)
        {
            let before = other.clone();
            assert!(!other.reseed(2).unwrap());
            same(&other, &before);
        }
    }

    #[test]
    fn a_summed_table_past_the_work_limit_is_refused_naming_the_components() {
        // 400,000 components over 1000 s: their spacing needs an FFT of
        // more than 2^24 points at 5 ms, so the table would be summed,
        // 8e10 terms.
        let sea = Jonswap::new(2.5, 9.0, 3.3).unwrap();
        let result = SampledWave::new(
            crate::IrregularWave::builder(&sea)
                .seed(1)
                .duration(1000.0)
                .components(400_000)
                .cutoff(8.0)
                .build()
                .unwrap(),
            0.005,
        );
        match result {
            Err(SeaError::AboveMaximum {
                name: "components",
                value,
                maximum,
            }) => {
                assert!((value - 400_000.0).abs() < 0.5);
                assert!((maximum - (MAX_SUMMATION_TERMS / 200_001.0).floor()).abs() < 0.5);
            }
            other => panic!(
                "expected a refusal, got {:?}",
                other.map(|table| table.method())
            ),
        }
    }

    #[test]
    fn fft_table_equals_the_exact_sum_at_every_grid_point() {
        let sea = Jonswap::new(2.5, 9.0, 3.3).unwrap();
        let table = crate::IrregularWave::builder(&sea)
            .seed(9)
            .duration(60.0)
            .components(128)
            .cutoff(5.0)
            .amplitudes(Amplitudes::Rayleigh)
            .build_sampled(0.01)
            .unwrap();
        assert!(matches!(table.method(), SamplingMethod::Fft { .. }));
        let wave = table.wave();
        let (zs, ss) = (wave.variance().sqrt(), wave.slope_variance().sqrt());
        let mut worst: f64 = 0.0;
        for n in 0..table.len() {
            let t = n as f64 * 0.01;
            let (z, s) = wave.elevation_and_slope(t);
            worst = worst
                .max((table.elevation_samples()[n] - z).abs() / zs)
                .max((table.slope_samples()[n] - s).abs() / ss);
        }
        assert!(worst < 1e-11, "{worst}");
        // Summation gives the same table.
        let direct = SampledWave::new(
            crate::IrregularWave::builder(&sea)
                .seed(9)
                .duration(60.0)
                .components(128)
                .cutoff(5.0)
                .grid(FrequencyGrid::Perturbed)
                .build()
                .unwrap(),
            0.01,
        )
        .unwrap();
        assert_eq!(direct.method(), SamplingMethod::Summation);
        assert_eq!(direct.len(), 6001);
    }

    #[test]
    fn grid_points_come_from_the_table_and_others_from_the_sum() {
        let sea = Jonswap::new(1.0, 5.0, 3.3).unwrap();
        let table = crate::IrregularWave::builder(&sea)
            .seed(2)
            .duration(20.0)
            .components(64)
            .cutoff(6.0)
            .build_sampled(0.02)
            .unwrap();
        let h = 0.04;
        // t0 + n h and t + h/2 as an RK4 integrator forms them.
        for n in [0_u32, 1, 17, 499] {
            let t = f64::from(n) * h;
            let half = t + 0.5 * h;
            let index = (half / 0.02).round() as usize;
            if index < table.len() {
                assert_eq!(
                    table.slope(half).to_bits(),
                    table.slope_samples()[index].to_bits()
                );
            }
        }
        let off = 3.00123;
        assert_eq!(
            table.slope(off).to_bits(),
            table.wave().slope(off).to_bits()
        );
        assert_eq!(
            table.elevation(-1.0).to_bits(),
            table.wave().elevation(-1.0).to_bits()
        );
        assert!(SampledWave::new(table.wave().clone(), 0.0).is_err());
        assert!(matches!(
            SampledWave::new(table.wave().clone(), 1e-12),
            Err(SeaError::AboveMaximum {
                name: "samples",
                ..
            })
        ));
    }
}
