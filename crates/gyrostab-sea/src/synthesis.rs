//! Seeded random-phase synthesis of an irregular sea from a spectrum.
//!
//! The record is a sum of `N` linear waves,
//!
//! `ζ(t) = Σ a_j cos(ω_e,j t + ε_j)`, `α(t) = Σ s_j sin(ω_e,j t + ε_j)`,
//!
//! with `ε_j` uniform on `[0, 2π)`, amplitudes from the energy of frequency
//! cells `E_j = ∫_cell S dω` (deterministic `a_j = √(2E_j)`, or Rayleigh
//! `a_j = √(2E_j X_j)`, `X_j ~ Exp(1)`), slope amplitudes
//! `s_j = k_j a_j · (transverse share)^½` (the surface slope; the vessel
//! applies its effective-slope coefficient) and encounter frequencies
//! `ω_e,j = ω_j − k_j U cos μ`, signed (an overtaken wave in following seas
//! runs backwards; no folding is needed in the time domain).
//!
//! The frequency cells (see [`FrequencyGrid`]):
//! - uniform: centres on integer multiples `n Δω`, so the record is periodic
//!   with `T = 2π/Δω`; used only when `T` is at least the record duration
//!   (the record "fits"), and then evaluable on a time grid by one inverse
//!   FFT ([`crate::SampledWave`]);
//! - perturbed: equal-width cells, each frequency drawn uniformly inside its
//!   cell, so no two are commensurate and the record never repeats;
//! - equal energy: cell edges at equal quantiles of the band's energy, each
//!   frequency at its cell's energy centroid.
//!
//! Every record is an exact function of time: [`WaveExcitation`] evaluates
//! the sum at any `t`, RK4 half steps included.

use crate::dispersion::{WaterDepth, wavenumber};
use crate::encounter::encounter_frequency_in;
use crate::error::{Result, SeaError, at_least, finite, positive};
use crate::excitation::WaveExcitation;
use crate::quadrature::{Tolerance, integrate};
use crate::range::FrequencyRange;
use crate::sampled::SampledWave;
use crate::spectrum::Spectrum;
use crate::spreading::CosineSpreading;
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, Exp1};
use std::f64::consts::{FRAC_PI_2, TAU};

/// Most components a record may have.
pub const MAX_COMPONENTS: usize = 1 << 20;

/// Seed offsets of the three random streams (phases, amplitudes, frequency
/// perturbations): changing the amplitude model or the grid keeps the
/// phases of the same seed.
const AMPLITUDE_STREAM: u64 = 0x9E37_79B9_7F4A_7C15;
const PERTURBATION_STREAM: u64 = 0xD1B5_4A32_D192_ED03;

/// How the component frequencies are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FrequencyGrid {
    /// Uniform when the uniform grid's repetition period `2π/Δω` is at
    /// least the record duration, perturbed otherwise (the default).
    #[default]
    Auto,
    /// Cells of equal width `Δω` centred on integer multiples of `Δω`: a
    /// record periodic in `2π/Δω`, sampled on a time grid by inverse FFT.
    /// Refused ([`SeaError::RecordRepeats`]) if the period is shorter than
    /// the record.
    Uniform,
    /// Cells of equal width, one frequency drawn uniformly in each.
    Perturbed,
    /// Cells of equal energy, one frequency at each cell's energy centroid.
    EqualEnergy,
}

/// How the component amplitudes are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Amplitudes {
    /// `a_j = √(2 E_j)`: every record has exactly the band's variance
    /// `Σ a_j²/2`; only the phases are random (the default).
    #[default]
    Deterministic,
    /// `a_j = √(2 E_j X_j)`, `X_j ~ Exp(1)` (Rayleigh `a_j`): the complex
    /// amplitudes are Gaussian, so each record's variance scatters as that
    /// of a real sea of the same length does (Tucker, Challenor & Carter
    /// 1984).
    Rayleigh,
}

/// One linear wave of a record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveComponent {
    /// Wave frequency in the earth-fixed frame, rad/s.
    pub frequency: f64,
    /// Encounter frequency at the ship (signed), rad/s.
    pub encounter_frequency: f64,
    /// Wavenumber, rad/m.
    pub wavenumber: f64,
    /// Elevation amplitude `a_j`, m.
    pub amplitude: f64,
    /// Amplitude `s_j` of the slope across the ship, rad.
    pub slope_amplitude: f64,
    /// Phase `ε_j`, rad.
    pub phase: f64,
    /// Lower and upper edge of the component's frequency cell, rad/s.
    pub cell: (f64, f64),
}

/// A uniform grid's spacing and first index, for the FFT path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct UniformIndex {
    pub spacing: f64,
    pub first: u64,
}

/// A synthesised irregular sea: an exact, seeded sum of linear waves,
/// evaluable at any time. Built by [`IrregularWave::builder`] (or
/// [`IrregularWave::new`]); its [`WaveExcitation`] gives `ζ(t)` and `α(t)`.
///
/// ```
/// use gyrostab_sea::{IrregularWave, Jonswap, WaveExcitation};
///
/// let sea = Jonswap::new(2.5, 9.0, 3.3)?;
/// let record = IrregularWave::builder(&sea)
///     .seed(7)
///     .duration(150.0)
///     .components(256)
///     .cutoff(4.0)
///     .build()?;
/// // Deterministic amplitudes: the variance is that of the band below 4 rad/s.
/// assert!((4.0 * record.variance().sqrt() / 2.5 - 1.0).abs() < 0.005);
/// // Same seed, same record, bit for bit; any t, half steps included.
/// let again = IrregularWave::new(&sea, 7, 150.0, 256, 4.0)?;
/// assert_eq!(record.slope(12.345).to_bits(), again.slope(12.345).to_bits());
/// # Ok::<(), gyrostab_sea::SeaError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IrregularWave {
    components: Vec<WaveComponent>,
    omega: Vec<f64>,
    amplitude: Vec<f64>,
    slope_amplitude: Vec<f64>,
    /// The slope's parts in quadrature, q_j in α = Σ s_j sin θ_j + q_j cos θ_j,
    /// after [`IrregularWave::with_slope_response`]; none before.
    slope_quadrature: Option<Vec<f64>>,
    phase: Vec<f64>,
    grid: FrequencyGrid,
    amplitudes: Amplitudes,
    band: FrequencyRange,
    duration: f64,
    seed: u64,
    uniform_spacing: Option<f64>,
    uniform: Option<UniformIndex>,
}

/// Builder of an [`IrregularWave`]. Required: `seed`, `duration`,
/// `components`, `cutoff`. Defaults: lower frequency from the spectrum
/// (below it the density stays under 10⁻⁶ of its peak),
/// [`FrequencyGrid::Auto`], [`Amplitudes::Deterministic`], deep water,
/// zero speed, beam seas (`μ = π/2`), long-crested.
#[derive(Clone, Copy)]
pub struct IrregularWaveBuilder<'a> {
    spectrum: &'a dyn Spectrum,
    seed: Option<u64>,
    duration: Option<f64>,
    components: Option<usize>,
    cutoff: Option<f64>,
    lower: Option<f64>,
    grid: FrequencyGrid,
    amplitudes: Amplitudes,
    water: WaterDepth,
    speed: f64,
    relative_heading: f64,
    spreading: Option<CosineSpreading>,
}

impl std::fmt::Debug for IrregularWaveBuilder<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IrregularWaveBuilder")
            .field("seed", &self.seed)
            .field("duration", &self.duration)
            .field("components", &self.components)
            .field("cutoff", &self.cutoff)
            .field("lower", &self.lower)
            .field("grid", &self.grid)
            .field("amplitudes", &self.amplitudes)
            .finish_non_exhaustive()
    }
}

impl<'a> IrregularWaveBuilder<'a> {
    /// Seed of the random phases (and amplitudes and perturbations).
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = Some(seed);
        self
    }

    /// Record duration, s: the span over which the record must not repeat,
    /// and the span a [`SampledWave`] tabulates.
    pub fn duration(mut self, duration: f64) -> Self {
        self.duration = Some(duration);
        self
    }

    /// Number of components `N` (1 to 2²⁰).
    pub fn components(mut self, components: usize) -> Self {
        self.components = Some(components);
        self
    }

    /// Cut-off frequency, rad/s: no component above it. Required, because
    /// the slope variance depends on it (it grows as `ln ω_c`).
    pub fn cutoff(mut self, cutoff: f64) -> Self {
        self.cutoff = Some(cutoff);
        self
    }

    /// Lower end of the band, rad/s (default: from the spectrum).
    pub fn lower_frequency(mut self, lower: f64) -> Self {
        self.lower = Some(lower);
        self
    }

    /// Frequency discretisation.
    pub fn grid(mut self, grid: FrequencyGrid) -> Self {
        self.grid = grid;
        self
    }

    /// Amplitude model.
    pub fn amplitudes(mut self, amplitudes: Amplitudes) -> Self {
        self.amplitudes = amplitudes;
        self
    }

    /// Water depth for wavenumbers.
    pub fn depth(mut self, water: WaterDepth) -> Self {
        self.water = water;
        self
    }

    /// Ship speed, m/s (`>= 0`).
    pub fn speed(mut self, speed: f64) -> Self {
        self.speed = speed;
        self
    }

    /// Relative heading `μ` between course and mean wave direction, rad
    /// (0 following, π/2 beam, π head seas).
    pub fn relative_heading(mut self, relative_heading: f64) -> Self {
        self.relative_heading = relative_heading;
        self
    }

    /// A short-crested sea: the slope across the ship is scaled by the
    /// square root of [`CosineSpreading::beam_sea_share`] instead of
    /// `sin μ`. (Encounter frequencies use the mean direction.)
    pub fn spreading(mut self, spreading: CosineSpreading) -> Self {
        self.spreading = Some(spreading);
        self
    }

    /// Validate and synthesise.
    ///
    /// # Errors
    /// [`SeaError::Missing`] for an unset `seed`, `duration`, `components`
    /// or `cutoff`; [`SeaError::NotPositive`] / [`SeaError::NotFinite`]
    /// naming `duration`, `cutoff`, `lower_frequency` or `relative_heading`;
    /// [`SeaError::TooFew`] / [`SeaError::AboveMaximum`] naming
    /// `components`; [`SeaError::InvalidRange`] named `band` if
    /// `lower_frequency >= cutoff`; [`SeaError::BelowMinimum`] naming
    /// `speed`; [`SeaError::NoEnergy`] if the spectrum is zero in the band;
    /// [`SeaError::RecordRepeats`] for an explicit uniform grid that does
    /// not fit; [`SeaError::InvalidDensity`] for a bad spectrum.
    pub fn build(self) -> Result<IrregularWave> {
        self.synthesise(None)
    }

    /// Validate, synthesise and tabulate on the time grid `0, Δt, 2Δt, …`
    /// up to the duration. A uniform grid is first aligned to `Δt`: its
    /// spacing is changed (by under 2 % for transforms above 10⁴ points) so
    /// that `2π/(Δω Δt)` is an integer with no prime factor above 7, and the
    /// table comes from one inverse FFT.
    ///
    /// # Errors
    /// As [`IrregularWaveBuilder::build`] and [`IrregularWave::sampled`].
    pub fn build_sampled(self, time_step: f64) -> Result<SampledWave> {
        let time_step = positive("time_step", time_step)?;
        SampledWave::new(self.synthesise(Some(time_step))?, time_step)
    }

    /// As [`build_sampled`](Self::build_sampled), with the slope replaced
    /// by a response of the elevation before tabulating
    /// ([`IrregularWave::with_slope_response`]).
    ///
    /// # Errors
    /// As [`build_sampled`](Self::build_sampled) and
    /// [`IrregularWave::with_slope_response`].
    pub fn build_sampled_with_slope_response(
        self,
        time_step: f64,
        response: impl Fn(&WaveComponent) -> rustfft::num_complex::Complex<f64>,
    ) -> Result<SampledWave> {
        let time_step = positive("time_step", time_step)?;
        let wave = self
            .synthesise(Some(time_step))?
            .with_slope_response(response)?;
        SampledWave::new(wave, time_step)
    }

    fn synthesise(self, align_to: Option<f64>) -> Result<IrregularWave> {
        let seed = self.seed.ok_or(SeaError::Missing { name: "seed" })?;
        let duration = positive(
            "duration",
            self.duration
                .ok_or(SeaError::Missing { name: "duration" })?,
        )?;
        let count = self
            .components
            .ok_or(SeaError::Missing { name: "components" })?;
        if count < 1 {
            return Err(SeaError::TooFew {
                name: "components",
                value: count,
                minimum: 1,
            });
        }
        if count > MAX_COMPONENTS {
            return Err(SeaError::AboveMaximum {
                name: "components",
                value: count as f64,
                maximum: MAX_COMPONENTS as f64,
            });
        }
        let cutoff = positive(
            "cutoff",
            self.cutoff.ok_or(SeaError::Missing { name: "cutoff" })?,
        )?;
        let speed = at_least("speed", self.speed, 0.0)?;
        let heading = finite("relative_heading", self.relative_heading)?;
        let (default_lower, peak, peak_frequency) = scan_density(self.spectrum, cutoff)?;
        if cutoff < 2.0 * peak_frequency {
            return Err(SeaError::CutoffBelowPeak {
                cutoff,
                peak_frequency,
            });
        }
        let lower = match self.lower {
            Some(lower) => at_least("lower_frequency", lower, 0.0)?,
            None => default_lower,
        };
        let band = FrequencyRange::named("band", lower, cutoff)?;
        let nominal_spacing = band.width() / count as f64;
        let fits = TAU / nominal_spacing >= duration * (1.0 - 1e-12);
        let grid = match self.grid {
            FrequencyGrid::Auto if fits => FrequencyGrid::Uniform,
            FrequencyGrid::Auto => FrequencyGrid::Perturbed,
            FrequencyGrid::Uniform if !fits => {
                return Err(SeaError::RecordRepeats {
                    repetition_period: TAU / nominal_spacing,
                    duration,
                });
            }
            other => other,
        };

        let mut perturbation = Xoshiro256PlusPlus::seed_from_u64(seed ^ PERTURBATION_STREAM);
        let (cells, uniform) = match grid {
            // `Auto` was resolved above; it cannot reach here.
            FrequencyGrid::Uniform | FrequencyGrid::Auto => {
                let (cells, index) = uniform_cells(
                    band,
                    count,
                    nominal_spacing,
                    align_to.map(|dt| (dt, duration)),
                );
                (cells, Some(index))
            }
            FrequencyGrid::Perturbed => {
                let cells = (0..count)
                    .map(|j| {
                        let low = lower + j as f64 * nominal_spacing;
                        let high = if j + 1 == count {
                            cutoff
                        } else {
                            low + nominal_spacing
                        };
                        let u: f64 = perturbation.random();
                        (low, high, low + u * (high - low))
                    })
                    .collect();
                (cells, None)
            }
            FrequencyGrid::EqualEnergy => (
                equal_energy_cells(self.spectrum, band, count, peak * band.width())?,
                None,
            ),
        };

        let mut phases = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut amplitude_stream = Xoshiro256PlusPlus::seed_from_u64(seed ^ AMPLITUDE_STREAM);
        let transverse = match self.spreading {
            Some(spreading) => spreading.beam_sea_share(heading).sqrt(),
            None => heading.sin(),
        };
        // The peak density times the band width bounds the band's energy.
        let scale = peak * band.width();
        let breakpoints = self.spectrum.breakpoints();
        let mut components = Vec::with_capacity(cells.len());
        for &(low, high, omega) in &cells {
            let energy = cell_energy(self.spectrum, low, high, &breakpoints, scale)?;
            let phase = TAU * phases.random::<f64>();
            let amplitude = match self.amplitudes {
                Amplitudes::Deterministic => (2.0 * energy).sqrt(),
                Amplitudes::Rayleigh => {
                    let x: f64 = Exp1.sample(&mut amplitude_stream);
                    (2.0 * energy * x).sqrt()
                }
            };
            let k = wavenumber(omega, self.water);
            components.push(WaveComponent {
                frequency: omega,
                encounter_frequency: encounter_frequency_in(omega, speed, heading, self.water),
                wavenumber: k,
                amplitude,
                slope_amplitude: k * amplitude * transverse,
                phase,
                cell: (low, high),
            });
        }
        let total: f64 = components.iter().map(|c| c.amplitude).sum();
        if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(SeaError::NoEnergy {
                low: band.low(),
                high: band.high(),
            });
        }
        // The FFT path needs the time frequencies on the grid: no Doppler
        // shift (cos μ of π/2 is 6e-17, not 0: below 1e-12 it counts as none).
        let doppler_free = speed == 0.0 || heading.cos().abs() < 1e-12;
        let covered = FrequencyRange::named(
            "band",
            cells.first().map_or(lower, |c| c.0),
            cells.last().map_or(cutoff, |c| c.1),
        )?;
        Ok(IrregularWave {
            omega: components.iter().map(|c| c.encounter_frequency).collect(),
            amplitude: components.iter().map(|c| c.amplitude).collect(),
            slope_amplitude: components.iter().map(|c| c.slope_amplitude).collect(),
            slope_quadrature: None,
            phase: components.iter().map(|c| c.phase).collect(),
            components,
            grid,
            amplitudes: self.amplitudes,
            band: covered,
            duration,
            seed,
            uniform_spacing: uniform.map(|u| u.spacing),
            uniform: uniform.filter(|_| doppler_free),
        })
    }
}

/// `N` cells `[(n − ½)Δω, (n + ½)Δω]` on consecutive integers `n`.
///
/// Unaligned, `Δω = band/N` and the top cell edge is the highest at or
/// below the cut-off. Aligned to a time step `Δt`, `Δω = 2π/(M Δt)` with `M`
/// an integer whose prime factors are at most 7 (a fast FFT length):
/// preferably the largest such `M` at or below the nominal `2π/(Δω Δt)`
/// that still keeps the period `M Δt` at least the duration — then `Δω` is
/// a little wider than nominal, the cells anchored at the cut-off reach a
/// little below the lower end, and the band is covered; otherwise the
/// smallest `M` above it, `Δω` a little narrower (under 2 % for `M > 10⁴`),
/// the cells anchored at the lower end, the top cell edge then a little
/// below the cut-off.
fn uniform_cells(
    band: FrequencyRange,
    count: usize,
    nominal_spacing: f64,
    align_to: Option<(f64, f64)>,
) -> (Vec<(f64, f64, f64)>, UniformIndex) {
    let count = count as u64;
    // The largest n with (n + ½)Δω <= ω_c (a hair of tolerance for ω_c on a
    // cell edge), and at least 1.
    let anchored_at_top = |spacing: f64| {
        let top = ((band.high() / spacing - 0.5) * (1.0 + 1e-12))
            .floor()
            .max(1.0) as u64;
        (top.saturating_sub(count - 1).max(1), top)
    };
    let (spacing, first, last) = match align_to {
        None => {
            let (first, last) = anchored_at_top(nominal_spacing);
            (nominal_spacing, first, last)
        }
        Some((dt, duration)) => {
            let nominal_size = TAU / (nominal_spacing * dt);
            let fits = |m: usize| m as f64 * dt >= duration * (1.0 - 1e-12);
            match crate::sampled::previous_smooth(nominal_size.floor()).filter(|&m| fits(m)) {
                Some(m) => {
                    let spacing = TAU / (m as f64 * dt);
                    let (first, last) = anchored_at_top(spacing);
                    (spacing, first, last)
                }
                None => match crate::sampled::next_smooth(nominal_size.ceil()) {
                    Some(m) => {
                        let spacing = TAU / (m as f64 * dt);
                        // The smallest n with (n − ½)Δω >= ω_low, at least 1.
                        let first = ((band.low() / spacing + 0.5) * (1.0 - 1e-12))
                            .ceil()
                            .max(1.0) as u64;
                        (spacing, first, first + count - 1)
                    }
                    None => {
                        let (first, last) = anchored_at_top(nominal_spacing);
                        (nominal_spacing, first, last)
                    }
                },
            }
        }
    };
    let cells = (first..=last)
        .map(|n| {
            let centre = n as f64 * spacing;
            (centre - 0.5 * spacing, centre + 0.5 * spacing, centre)
        })
        .collect();
    (cells, UniformIndex { spacing, first })
}

/// A scan of the density on 512 points of `(0, cutoff]`: the frequency
/// below which it stays under 10⁻⁶ of its peak (one scan step of margin;
/// below it lies less than 10⁻⁶ of the band's energy for PM and JONSWAP
/// shapes), the peak value, and where it lies (the cut-off itself if the
/// density still rises there).
fn scan_density(spectrum: &dyn Spectrum, cutoff: f64) -> Result<(f64, f64, f64)> {
    const SCAN: usize = 512;
    let support = spectrum.support();
    let step = cutoff / SCAN as f64;
    let mut densities = [0.0; SCAN];
    for (i, density) in densities.iter_mut().enumerate() {
        let omega = (i + 1) as f64 * step;
        let s = spectrum.density(omega);
        if !(s.is_finite() && s >= 0.0) {
            return Err(SeaError::InvalidDensity { omega, value: s });
        }
        *density = s;
    }
    // A zero scan leaves the lower end at the support's; a spectrum with no
    // energy at all in the band is refused once its cells are integrated.
    let (peak_index, peak) =
        densities
            .iter()
            .copied()
            .enumerate()
            .fold(
                (0, 0.0),
                |best, (i, s)| if s > best.1 { (i, s) } else { best },
            );
    let peak_frequency = (peak_index + 1) as f64 * step;
    let first = densities
        .iter()
        .position(|&s| s >= 1e-6 * peak)
        .unwrap_or(0);
    let lower = (first as f64 * step).max(support.low()).min(cutoff * 0.999);
    Ok((lower, peak, peak_frequency))
}

/// `∫_low^high S dω` of one cell, to 10⁻¹⁰ of the cell or 10⁻¹⁴ of the band
/// (`band_scale` bounds the band's energy).
fn cell_energy(
    spectrum: &dyn Spectrum,
    low: f64,
    high: f64,
    breakpoints: &[f64],
    band_scale: f64,
) -> Result<f64> {
    let invalid = std::cell::Cell::new(None);
    let density = |omega: f64| {
        let s = spectrum.density(omega);
        if !(s.is_finite() && s >= 0.0) {
            invalid.set(Some((omega, s)));
            0.0
        } else {
            s
        }
    };
    let tolerance = Tolerance {
        relative: 1e-10,
        absolute: 1e-14 * band_scale,
        max_intervals: 200,
    };
    let energy = integrate(&density, low, high, breakpoints, tolerance, "a cell energy");
    if let Some((omega, value)) = invalid.get() {
        return Err(SeaError::InvalidDensity { omega, value });
    }
    energy
}

/// Cells of equal energy over the band, each with its energy centroid.
fn equal_energy_cells(
    spectrum: &dyn Spectrum,
    band: FrequencyRange,
    count: usize,
    scale: f64,
) -> Result<Vec<(f64, f64, f64)>> {
    // Cumulative energy on a fine grid (exact per sub-interval), inverted
    // by linear interpolation: the cells' energies are then computed
    // exactly, so any unevenness only changes the amplitudes, never the
    // variance.
    let fine = (16 * count).clamp(2048, 1 << 22);
    let breakpoints = spectrum.breakpoints();
    let step = band.width() / fine as f64;
    let coarse = Tolerance {
        relative: 1e-8,
        absolute: 1e-12 * scale / fine as f64,
        max_intervals: 8,
    };
    let mut cumulative = Vec::with_capacity(fine + 1);
    cumulative.push(0.0);
    for i in 0..fine {
        let a = band.low() + i as f64 * step;
        let b = if i + 1 == fine { band.high() } else { a + step };
        let e = integrate(
            &|w: f64| spectrum.density(w).max(0.0),
            a,
            b,
            &[],
            coarse,
            "a cumulative energy",
        )?;
        cumulative.push(cumulative[i] + e);
    }
    let total = cumulative[fine];
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(SeaError::NoEnergy {
            low: band.low(),
            high: band.high(),
        });
    }
    let mut edges = Vec::with_capacity(count + 1);
    edges.push(band.low());
    for j in 1..count {
        let target = total * j as f64 / count as f64;
        let i = cumulative.partition_point(|&c| c < target).clamp(1, fine);
        let (c0, c1) = (cumulative[i - 1], cumulative[i]);
        let fraction = if c1 > c0 {
            (target - c0) / (c1 - c0)
        } else {
            0.5
        };
        edges.push(band.low() + (i as f64 - 1.0 + fraction) * step);
    }
    edges.push(band.high());
    let mut cells = Vec::with_capacity(count);
    for pair in edges.windows(2) {
        let (low, high) = (pair[0], pair[1]);
        let energy = cell_energy(spectrum, low, high, &breakpoints, scale)?;
        let first_moment = integrate(
            &|omega: f64| omega * spectrum.density(omega).max(0.0),
            low,
            high,
            &[],
            Tolerance {
                relative: 1e-10,
                absolute: 1e-14 * scale * band.high(),
                max_intervals: 200,
            },
            "a cell centroid",
        )?;
        let centroid = if energy > 0.0 {
            first_moment / energy
        } else {
            0.5 * (low + high)
        };
        cells.push((low, high, centroid.clamp(low, high)));
    }
    Ok(cells)
}

impl IrregularWave {
    /// A builder for a record of `spectrum`.
    pub fn builder(spectrum: &dyn Spectrum) -> IrregularWaveBuilder<'_> {
        IrregularWaveBuilder {
            spectrum,
            seed: None,
            duration: None,
            components: None,
            cutoff: None,
            lower: None,
            grid: FrequencyGrid::Auto,
            amplitudes: Amplitudes::Deterministic,
            water: WaterDepth::Deep,
            speed: 0.0,
            relative_heading: FRAC_PI_2,
            spreading: None,
        }
    }

    /// The record a simulation needs: `components` waves of `spectrum`
    /// below `cutoff` (rad/s), seeded by `seed`, not repeating within
    /// `duration` (s); beam seas at zero speed, deep water, deterministic
    /// amplitudes.
    ///
    /// # Errors
    /// As [`IrregularWaveBuilder::build`].
    pub fn new(
        spectrum: &dyn Spectrum,
        seed: u64,
        duration: f64,
        components: usize,
        cutoff: f64,
    ) -> Result<Self> {
        Self::builder(spectrum)
            .seed(seed)
            .duration(duration)
            .components(components)
            .cutoff(cutoff)
            .build()
    }

    /// The components, in increasing wave frequency.
    pub fn components(&self) -> &[WaveComponent] {
        &self.components
    }

    /// The frequency grid used (never [`FrequencyGrid::Auto`]).
    pub fn grid(&self) -> FrequencyGrid {
        self.grid
    }

    /// The amplitude model used.
    pub fn amplitude_model(&self) -> Amplitudes {
        self.amplitudes
    }

    /// The band the cells cover, rad/s.
    pub fn band(&self) -> FrequencyRange {
        self.band
    }

    /// The record duration, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// `2π/Δω` for a uniform grid (the record is periodic with it), s;
    /// `None` for the other grids, which never repeat.
    pub fn repetition_period(&self) -> Option<f64> {
        self.uniform_spacing.map(|spacing| TAU / spacing)
    }

    /// The variance of `ζ` over an infinite record, `Σ a_j²/2`, m². With
    /// deterministic amplitudes this is the spectrum's `m0` over
    /// [`IrregularWave::band`].
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| 0.5 * a * a).sum()
    }

    /// The variance of `α` over an infinite record, `Σ s_j²/2` (with a slope
    /// response, `Σ (s_j² + q_j²)/2`), rad².
    pub fn slope_variance(&self) -> f64 {
        let in_phase: f64 = self.slope_amplitude.iter().map(|s| 0.5 * s * s).sum();
        in_phase
            + self
                .slope_quadrature
                .iter()
                .flatten()
                .map(|q| 0.5 * q * q)
                .sum::<f64>()
    }

    /// The same record (elevation, frequencies, phases) with its slope
    /// replaced by a linear response of the elevation: `response(c)` is the
    /// complex response per metre of wave amplitude of component `c` in the
    /// e^{iωt} convention, so that the component `a cos θ` (θ = ω_e t + ε)
    /// contributes Re{R a e^{iθ}} = −a Im R sin θ + a Re R cos θ to the
    /// "slope". A simulation uses it for an equivalent slope: a wave
    /// excitation moment from a hull's transfer function divided by the
    /// slope model's Δ·GM·r, so that the roll equation is unchanged. The
    /// components' `slope_amplitude` becomes −a Im R (the part in phase
    /// with the slope); [`IrregularWave::slope_quadrature`] holds a Re R.
    /// The long-wave slope itself is R = −i k sin μ.
    ///
    /// ```
    /// use gyrostab_sea::{IrregularWave, Jonswap, WaveExcitation};
    /// use rustfft::num_complex::Complex;
    ///
    /// let record = IrregularWave::new(&Jonswap::new(1.0, 5.0, 3.3)?, 3, 100.0, 64, 4.0)?;
    /// // R = −i k: the slope itself, bit for bit at a few times.
    /// let same = record.with_slope_response(|c| Complex::new(0.0, -c.wavenumber))?;
    /// for t in [0.0, 1.3, 17.25] {
    ///     assert!((same.slope(t) - record.slope(t)).abs() < 1e-15);
    /// }
    /// // R = k: a quarter period ahead of the slope, same variance.
    /// let ahead = record.with_slope_response(|c| Complex::new(c.wavenumber, 0.0))?;
    /// assert!((ahead.slope_variance() / record.slope_variance() - 1.0).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`SeaError::NotFinite`] naming `slope_response` if a response is
    /// not finite.
    pub fn with_slope_response(
        &self,
        response: impl Fn(&WaveComponent) -> rustfft::num_complex::Complex<f64>,
    ) -> Result<Self> {
        let mut record = self.clone();
        let mut quadrature = Vec::with_capacity(self.components.len());
        for (j, component) in record.components.iter_mut().enumerate() {
            let value = response(component);
            finite("slope_response", value.re)?;
            finite("slope_response", value.im)?;
            let in_phase = -component.amplitude * value.im;
            component.slope_amplitude = in_phase;
            record.slope_amplitude[j] = in_phase;
            quadrature.push(component.amplitude * value.re);
        }
        record.slope_quadrature = Some(quadrature);
        Ok(record)
    }

    /// Draws the phases of seed `seed` in place, keeping everything else,
    /// when nothing but the phases depends on the seed: a grid whose
    /// frequencies are the seed's own ([`FrequencyGrid::Perturbed`]) or
    /// amplitudes that are ([`Amplitudes::Rayleigh`]) need the spectrum
    /// again, and the record is left as it was (returns `false`). The
    /// phases are drawn from the same stream in the same order as
    /// [`IrregularWaveBuilder::build`] draws them, so the record is the one
    /// the builder makes with that seed, bit for bit, without the cells'
    /// energy integrals and the spectrum's scan (a slope response, which
    /// does not depend on the phases, is kept).
    pub(crate) fn redraw_phases(&mut self, seed: u64) -> bool {
        let seed_free = matches!(
            self.grid,
            FrequencyGrid::Uniform | FrequencyGrid::EqualEnergy
        ) && self.amplitudes == Amplitudes::Deterministic;
        if !seed_free {
            return false;
        }
        let mut phases = Xoshiro256PlusPlus::seed_from_u64(seed);
        for (component, phase) in self.components.iter_mut().zip(&mut self.phase) {
            let drawn = TAU * phases.random::<f64>();
            component.phase = drawn;
            *phase = drawn;
        }
        self.seed = seed;
        true
    }

    /// The slope's parts in quadrature q_j (rad) after
    /// [`IrregularWave::with_slope_response`], in component order.
    pub fn slope_quadrature(&self) -> Option<&[f64]> {
        self.slope_quadrature.as_deref()
    }

    /// The uniform grid's spacing and first index, when the time
    /// frequencies lie on it.
    pub(crate) fn uniform_index(&self) -> Option<UniformIndex> {
        self.uniform
    }

    /// Tabulate the record on `0, Δt, …` up to its duration: by one inverse
    /// FFT when the components lie on a uniform grid with `2π/(Δω Δt)` an
    /// integer (as [`IrregularWaveBuilder::build_sampled`] arranges), by
    /// exact summation otherwise.
    ///
    /// # Errors
    /// [`SeaError::NotPositive`] / [`SeaError::NotFinite`] naming
    /// `time_step`; [`SeaError::AboveMaximum`] naming `samples` for more
    /// than [`crate::MAX_SAMPLES`].
    pub fn sampled(&self, time_step: f64) -> Result<SampledWave> {
        SampledWave::new(self.clone(), time_step)
    }
}

impl WaveExcitation for IrregularWave {
    fn elevation(&self, t: f64) -> f64 {
        self.omega
            .iter()
            .zip(&self.amplitude)
            .zip(&self.phase)
            .map(|((w, a), e)| a * (w * t + e).cos())
            .sum()
    }

    fn slope(&self, t: f64) -> f64 {
        match &self.slope_quadrature {
            None => self
                .omega
                .iter()
                .zip(&self.slope_amplitude)
                .zip(&self.phase)
                .map(|((w, s), e)| s * (w * t + e).sin())
                .sum(),
            Some(quadrature) => self
                .omega
                .iter()
                .zip(self.slope_amplitude.iter().zip(quadrature))
                .zip(&self.phase)
                .map(|((w, (s, q)), e)| {
                    let (sin, cos) = (w * t + e).sin_cos();
                    s * sin + q * cos
                })
                .sum(),
        }
    }

    fn elevation_and_slope(&self, t: f64) -> (f64, f64) {
        let mut elevation = 0.0;
        let mut slope = 0.0;
        for j in 0..self.omega.len() {
            let (sin, cos) = (self.omega[j] * t + self.phase[j]).sin_cos();
            elevation += self.amplitude[j] * cos;
            slope += self.slope_amplitude[j] * sin;
            if let Some(quadrature) = &self.slope_quadrature {
                slope += quadrature[j] * cos;
            }
        }
        (elevation, slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jonswap::Jonswap;
    use crate::moments::spectral_moment;
    use crate::pierson_moskowitz::PiersonMoskowitz;
    use crate::tabulated::TabulatedSpectrum;

    fn jonswap() -> Jonswap {
        Jonswap::new(2.5, 9.0, 3.3).unwrap()
    }

    #[test]
    fn a_cutoff_below_twice_the_peak_is_refused() {
        // Tp 9 s peaks at 0.698 rad/s: 1.2 rad/s is too low, 1.5 enough.
        let sea = jonswap();
        let build = |cutoff: f64| {
            IrregularWave::builder(&sea)
                .seed(1)
                .duration(150.0)
                .components(64)
                .cutoff(cutoff)
                .build()
        };
        for cutoff in [0.3, 0.7, 1.2] {
            match build(cutoff) {
                // Below the peak the density still rises at the cut-off,
                // which is then the highest point seen.
                Err(SeaError::CutoffBelowPeak { peak_frequency, .. }) => {
                    let expected = (std::f64::consts::TAU / 9.0).min(cutoff);
                    assert!((peak_frequency - expected).abs() < 0.01, "{peak_frequency}");
                }
                other => panic!("cut-off {cutoff}: expected a refusal, got {other:?}"),
            }
        }
        assert!(build(1.5).is_ok());
    }

    #[test]
    fn deterministic_variance_is_the_band_m0() {
        let sea = jonswap();
        for grid in [
            FrequencyGrid::Uniform,
            FrequencyGrid::Perturbed,
            FrequencyGrid::EqualEnergy,
        ] {
            let record = IrregularWave::builder(&sea)
                .seed(1)
                .duration(150.0)
                .components(200)
                .cutoff(4.0)
                .grid(grid)
                .build()
                .unwrap();
            assert_eq!(record.grid(), grid);
            let m0 = spectral_moment(&sea, 0, record.band()).unwrap();
            assert!((record.variance() / m0 - 1.0).abs() < 1e-9, "{grid:?}");
            assert_eq!(record.components().len(), 200);
            for pair in record.components().windows(2) {
                assert!(pair[0].frequency < pair[1].frequency);
                assert!(pair[0].cell.1 <= pair[1].cell.0 + 1e-12);
            }
            for c in record.components() {
                assert!(c.frequency >= c.cell.0 && c.frequency <= c.cell.1);
                assert!(c.cell.1 <= 4.0 + 1e-12);
            }
        }
    }

    #[test]
    fn equal_energy_cells_hold_equal_energy() {
        let sea = jonswap();
        let record = IrregularWave::builder(&sea)
            .seed(3)
            .duration(600.0)
            .components(64)
            .cutoff(4.0)
            .grid(FrequencyGrid::EqualEnergy)
            .build()
            .unwrap();
        let first = record.components()[0].amplitude;
        for c in record.components() {
            assert!((c.amplitude / first - 1.0).abs() < 1e-3);
        }
    }

    #[test]
    fn auto_picks_uniform_only_when_the_record_fits() {
        let sea = jonswap();
        let base = IrregularWave::builder(&sea)
            .seed(1)
            .components(64)
            .cutoff(4.0)
            .lower_frequency(0.4);
        // Δω = 3.6/64 = 0.05625 rad/s: repeats after 111.7 s.
        let short = base.duration(100.0).build().unwrap();
        assert_eq!(short.grid(), FrequencyGrid::Uniform);
        assert!((short.repetition_period().unwrap() - TAU / 0.05625).abs() < 1e-9);
        let long = base.duration(150.0).build().unwrap();
        assert_eq!(long.grid(), FrequencyGrid::Perturbed);
        assert!(long.repetition_period().is_none());
        assert!(matches!(
            base.duration(150.0).grid(FrequencyGrid::Uniform).build(),
            Err(SeaError::RecordRepeats { .. })
        ));
        // A uniform record is periodic: ζ(t + T) = ζ(t).
        let period = short.repetition_period().unwrap();
        let (a, b) = (short.elevation(3.7), short.elevation(3.7 + period));
        assert!((a - b).abs() < 1e-10, "{a} {b}");
    }

    #[test]
    fn aligned_uniform_grids_cover_the_band() {
        let sea = jonswap();
        let base = IrregularWave::builder(&sea)
            .seed(1)
            .components(256)
            .cutoff(6.0)
            .lower_frequency(0.4);
        // Nominal Δω = 5.6/256 rad/s repeats after 287.2 s: a 150 s record
        // leaves room to widen Δω, and the cells then reach below 0.4 rad/s.
        let roomy = base.duration(150.0).build_sampled(0.005).unwrap();
        let spacing = TAU / roomy.wave().repetition_period().unwrap();
        let band = roomy.wave().band();
        assert!(spacing >= 5.6 / 256.0);
        assert!(band.low() <= 0.4 && band.high() <= 6.0 + 1e-12 && band.high() > 6.0 - spacing);
        // A 287 s record leaves none: Δω narrows, the cells start at 0.4 rad/s.
        let tight = base.duration(287.0).build_sampled(0.01).unwrap();
        let spacing = TAU / tight.wave().repetition_period().unwrap();
        let band = tight.wave().band();
        assert!(spacing < 5.6 / 256.0 && spacing > 0.98 * 5.6 / 256.0);
        assert!(band.low() >= 0.4 - 1e-12 && band.low() < 0.4 + spacing);
        assert!(band.high() <= 6.0 && band.high() > 0.98 * 6.0);
        for table in [&roomy, &tight] {
            assert!(matches!(table.method(), crate::SamplingMethod::Fft { .. }));
            assert_eq!(table.wave().components().len(), 256);
            assert!(table.wave().repetition_period().unwrap() >= table.wave().duration());
        }
    }

    #[test]
    fn same_seed_same_bits_other_seed_other_record() {
        let sea = jonswap();
        let make = |seed, amplitudes| {
            IrregularWave::builder(&sea)
                .seed(seed)
                .duration(300.0)
                .components(128)
                .cutoff(3.5)
                .amplitudes(amplitudes)
                .build()
                .unwrap()
        };
        let a = make(11, Amplitudes::Rayleigh);
        let b = make(11, Amplitudes::Rayleigh);
        assert_eq!(a, b);
        for t in [0.0, 0.005, 1.0 / 3.0, 77.7] {
            assert_eq!(a.elevation(t).to_bits(), b.elevation(t).to_bits());
            assert_eq!(a.slope(t).to_bits(), b.slope(t).to_bits());
        }
        let c = make(12, Amplitudes::Rayleigh);
        assert_ne!(a.slope(10.0).to_bits(), c.slope(10.0).to_bits());
        // The phase stream does not depend on the amplitude model.
        let d = make(11, Amplitudes::Deterministic);
        assert_eq!(
            a.components()[5].phase.to_bits(),
            d.components()[5].phase.to_bits()
        );
        // The one-pass evaluation agrees with the two separate sums.
        let (z, s) = a.elevation_and_slope(12.3);
        assert!((z - a.elevation(12.3)).abs() < 1e-12 && (s - a.slope(12.3)).abs() < 1e-12);
    }

    #[test]
    fn slope_amplitudes_follow_heading_spreading_and_encounter() {
        let sea = PiersonMoskowitz::from_hs_tp(2.0, 8.0).unwrap();
        let base = IrregularWave::builder(&sea)
            .seed(5)
            .duration(200.0)
            .components(50)
            .cutoff(3.0);
        let beam = base.build().unwrap();
        for c in beam.components() {
            assert!((c.slope_amplitude - c.wavenumber * c.amplitude).abs() < 1e-15);
            assert!((c.encounter_frequency - c.frequency).abs() < 1e-15);
        }
        let quartering = base.relative_heading(0.6).speed(6.0).build().unwrap();
        for c in quartering.components() {
            assert!((c.slope_amplitude - 0.6_f64.sin() * c.wavenumber * c.amplitude).abs() < 1e-15);
            let expected = c.frequency - c.wavenumber * 6.0 * 0.6_f64.cos();
            assert!((c.encounter_frequency - expected).abs() < 1e-14);
        }
        // Waves above 1/c = g/(U cos μ) = 1.98 rad/s are overtaken (ω_e < 0).
        assert!(
            quartering
                .components()
                .iter()
                .any(|c| c.encounter_frequency < 0.0)
        );
        let spreading = CosineSpreading::new(4.0).unwrap();
        let short = base.spreading(spreading).build().unwrap();
        let share = spreading.beam_sea_share(FRAC_PI_2);
        assert!((short.slope_variance() / beam.slope_variance() - share).abs() < 1e-12);
    }

    #[test]
    fn bad_input_names_its_parameter() {
        let sea = jonswap();
        let full = IrregularWave::builder(&sea)
            .seed(1)
            .duration(100.0)
            .components(10)
            .cutoff(3.0);
        let cases: Vec<(Result<IrregularWave>, &str)> = vec![
            (
                IrregularWave::builder(&sea)
                    .duration(1.0)
                    .components(1)
                    .cutoff(1.0)
                    .build(),
                "seed",
            ),
            (
                IrregularWave::builder(&sea)
                    .seed(1)
                    .components(1)
                    .cutoff(1.0)
                    .build(),
                "duration",
            ),
            (
                IrregularWave::builder(&sea)
                    .seed(1)
                    .duration(1.0)
                    .cutoff(1.0)
                    .build(),
                "components",
            ),
            (
                IrregularWave::builder(&sea)
                    .seed(1)
                    .duration(1.0)
                    .components(1)
                    .build(),
                "cutoff",
            ),
            (full.duration(-1.0).build(), "duration"),
            (full.duration(f64::NAN).build(), "duration"),
            (full.cutoff(0.0).build(), "cutoff"),
            (full.components(0).build(), "components"),
            (full.components(MAX_COMPONENTS + 1).build(), "components"),
            (full.lower_frequency(f64::NAN).build(), "lower_frequency"),
            (full.lower_frequency(3.0).build(), "band"),
            (full.speed(-2.0).build(), "speed"),
            (
                full.relative_heading(f64::INFINITY).build(),
                "relative_heading",
            ),
        ];
        for (result, expected) in cases {
            let name = match result.unwrap_err() {
                SeaError::Missing { name }
                | SeaError::NotPositive { name, .. }
                | SeaError::NotFinite { name, .. }
                | SeaError::BelowMinimum { name, .. }
                | SeaError::AboveMaximum { name, .. }
                | SeaError::TooFew { name, .. }
                | SeaError::InvalidRange { name, .. } => name,
                other => panic!("unexpected {other}"),
            };
            assert_eq!(name, expected);
        }
        // A band where the spectrum is zero.
        let table = TabulatedSpectrum::new(&[(2.0, 0.0), (2.5, 1.0), (3.0, 0.0)]).unwrap();
        assert!(matches!(
            IrregularWave::builder(&table)
                .seed(1)
                .duration(10.0)
                .components(4)
                .cutoff(1.5)
                .build(),
            Err(SeaError::NoEnergy { .. })
        ));
    }
}
