//! The sea a simulation runs in: what the user describes, and the record the
//! integrator reads.

use crate::frequency::CUTOFF_SLACK;
use std::sync::Arc;

use gyrostab_hydro::Hydrodynamics;
use gyrostab_sea::{Calm, IrregularWave, RegularWave, SampledWave, Spectrum, WaveExcitation};
use nalgebra::Complex;

use crate::error::{Result, SimError};

/// A spectrum that can be shared between the threads of a Monte Carlo run.
pub type SharedSpectrum = Arc<dyn Spectrum + Send + Sync>;

/// The record a simulation's integrator reads: a table it can read
/// directly, or any excitation behind a dynamic call.
#[derive(Clone)]
pub(crate) enum Record {
    /// An irregular record tabulated at half the RK4 step.
    Table(Arc<SampledWave>),
    /// Anything else.
    Other(Arc<dyn WaveExcitation>),
}

impl Record {
    /// The record as a plain excitation.
    pub(crate) fn excitation(&self) -> &dyn WaveExcitation {
        match self {
            Record::Table(table) => table.as_ref(),
            Record::Other(record) => record.as_ref(),
        }
    }
}

/// An irregular sea: a spectrum and how to synthesise records of it.
#[derive(Clone)]
pub struct IrregularSea {
    /// The wave elevation spectrum.
    pub spectrum: SharedSpectrum,
    /// Seed of the random phases.
    pub seed: u64,
    /// Number of wave components.
    pub components: usize,
    /// Highest component frequency, rad/s. The wave-slope variance depends
    /// on it (it grows as ln ω_c for PM and JONSWAP), so it is always
    /// explicit.
    pub cutoff: f64,
}

impl std::fmt::Debug for IrregularSea {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IrregularSea")
            .field("seed", &self.seed)
            .field("components", &self.components)
            .field("cutoff", &self.cutoff)
            .finish_non_exhaustive()
    }
}

/// The excitation of a simulation.
#[derive(Clone, Default)]
pub enum Sea {
    /// Calm water (a free decay from an initial heel).
    #[default]
    Calm,
    /// A regular wave.
    Regular(RegularWave),
    /// An irregular sea synthesised from a spectrum with a seed.
    Irregular(IrregularSea),
    /// A record supplied by the user: any wave slope α(t) the user can
    /// evaluate at every time the integrator asks for.
    Record(Arc<dyn WaveExcitation>),
}

impl std::fmt::Debug for Sea {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Sea::Calm => f.write_str("Calm"),
            Sea::Regular(wave) => f.debug_tuple("Regular").field(wave).finish(),
            Sea::Irregular(sea) => f.debug_tuple("Irregular").field(sea).finish(),
            Sea::Record(_) => f.write_str("Record(..)"),
        }
    }
}

impl Sea {
    /// An irregular sea of `spectrum`.
    pub fn irregular(
        spectrum: impl Spectrum + Send + Sync + 'static,
        seed: u64,
        components: usize,
        cutoff: f64,
    ) -> Self {
        Sea::Irregular(IrregularSea {
            spectrum: Arc::new(spectrum),
            seed,
            components,
            cutoff,
        })
    }

    /// The same sea with another seed (an irregular sea only).
    pub fn with_seed(&self, seed: u64) -> Result<Self> {
        match self {
            Sea::Irregular(sea) => Ok(Sea::Irregular(IrregularSea {
                seed,
                ..sea.clone()
            })),
            _ => Err(SimError::NotIrregular),
        }
    }

    /// Synthesises the record the integrator reads over `duration`. With a
    /// fixed step `h`, an irregular record is tabulated every `h/2` (by one
    /// inverse FFT), so every RK4 stage reads the table; elsewhere it is
    /// summed exactly.
    pub(crate) fn realise(
        &self,
        duration: f64,
        fixed_step: Option<f64>,
        transfer: Option<&TransferExcitation>,
    ) -> Result<Record> {
        Ok(match self {
            Sea::Calm => Record::Other(Arc::new(Calm)),
            Sea::Regular(wave) => match transfer {
                None => Record::Other(Arc::new(*wave)),
                Some(transfer) => Record::Other(Arc::new(RespondedRegularWave {
                    wave: *wave,
                    response: transfer.response(wave.frequency())?,
                })),
            },
            Sea::Irregular(sea) => {
                let builder = IrregularWave::builder(sea.spectrum.as_ref())
                    .seed(sea.seed)
                    .duration(duration)
                    .components(sea.components)
                    .cutoff(sea.cutoff);
                if let Some(transfer) = transfer {
                    transfer.check_cutoff(sea.cutoff)?;
                    // Every component is inside the database's band or
                    // below it (checked above), so the response cannot fail.
                    let response = |c: &gyrostab_sea::WaveComponent| {
                        transfer
                            .response(c.frequency)
                            .unwrap_or(Complex::new(f64::NAN, f64::NAN))
                    };
                    return Ok(match fixed_step {
                        Some(step) => Record::Table(Arc::new(
                            builder.build_sampled_with_slope_response(0.5 * step, response)?,
                        )),
                        None => {
                            check_summation(sea, duration)?;
                            Record::Other(Arc::new(builder.build()?.with_slope_response(response)?))
                        }
                    });
                }
                match fixed_step {
                    Some(step) => Record::Table(Arc::new(builder.build_sampled(0.5 * step)?)),
                    None => {
                        check_summation(sea, duration)?;
                        Record::Other(Arc::new(builder.build()?))
                    }
                }
            }
            Sea::Record(record) => Record::Other(Arc::clone(record)),
        })
    }
}

/// The adaptive method sums every component at every stage: bound that
/// work as a table's would be, at the default output spacing.
fn check_summation(sea: &IrregularSea, duration: f64) -> Result<()> {
    let evaluations = duration / crate::DEFAULT_STEP;
    let limit = gyrostab_sea::MAX_SUMMATION_TERMS;
    if sea.components as f64 * evaluations > limit {
        return Err(SimError::Sea(gyrostab_sea::SeaError::AboveMaximum {
            name: "components",
            value: sea.components as f64,
            maximum: (limit / evaluations).floor(),
        }));
    }
    Ok(())
}

/// The wave excitation moment from a hull's transfer function, carried by
/// the record as an equivalent slope: M_exc/(Δ·GM·r), so that the roll
/// equation's Δ·GM·r·α is the moment itself.
#[derive(Debug, Clone)]
pub(crate) struct TransferExcitation {
    pub(crate) hydrodynamics: Arc<Hydrodynamics>,
    /// WAMIT heading β of the waves, rad.
    pub(crate) heading: f64,
    /// Δ·GM·r, N m per rad of slope.
    pub(crate) moment_per_slope: f64,
}

impl TransferExcitation {
    /// The equivalent slope per metre of amplitude at wave frequency
    /// `omega`: X(ω, β)/(Δ·GM·r), in e^{iωt}. Below the
    /// database's lowest frequency ω₀ it is that frequency's value scaled
    /// by (ω/ω₀)², the long-wave (Froude–Krylov) law X ∝ k.
    pub(crate) fn response(&self, omega: f64) -> Result<Complex<f64>> {
        let excitation = self
            .hydrodynamics
            .excitation()
            .ok_or(SimError::Missing("excitation database"))?;
        Ok(
            crate::frequency::roll_excitation(excitation, omega, self.heading)?
                / self.moment_per_slope,
        )
    }

    /// Refuses a cut-off above the database's highest frequency.
    pub(crate) fn check_cutoff(&self, cutoff: f64) -> Result<()> {
        let highest = self.hydrodynamics.excitation().map_or(0.0, |excitation| {
            excitation.frequencies()[excitation.frequencies().len() - 1]
        });
        if cutoff > highest * (1.0 + CUTOFF_SLACK) {
            return Err(SimError::InvalidSetting {
                name: "cutoff",
                value: cutoff,
                expected: "at most the hydrodynamic database's highest frequency \
                           (the excitation is not known above it)",
            });
        }
        Ok(())
    }
}

/// A regular wave whose slope is an equivalent slope of a transfer
/// function: Re{R a e^{i(ω_e t + ε)}}.
#[derive(Debug, Clone, Copy)]
struct RespondedRegularWave {
    wave: RegularWave,
    response: Complex<f64>,
}

impl WaveExcitation for RespondedRegularWave {
    fn elevation(&self, t: f64) -> f64 {
        self.wave.elevation(t)
    }

    fn slope(&self, t: f64) -> f64 {
        let phase = self.wave.encounter_frequency() * t + self.wave.phase();
        self.wave.amplitude() * (self.response * Complex::from_polar(1.0, phase)).re
    }
}
