//! The roll moment of a hull's excitation transfer function in a random
//! sea: the frequency domain's counterpart of the time domain's
//! `WaveExcitationModel::Transfer`.

use gyrostab_hydro::{ExcitationCoefficients, Vessel};
use gyrostab_sea::{FrequencyRange, Spectrum};
use nalgebra::Complex;

use crate::error::{Result, SimError};

/// How far (relative) a cut-off may pass a hydrodynamic database's highest
/// frequency: the rounding of a period written to seven digits.
pub const CUTOFF_SLACK: f64 = 1e-6;

/// The roll moment per metre of wave amplitude (N m/m, e^{iωt}) at wave
/// frequency `omega` and WAMIT heading `heading` (rad): the database's,
/// interpolated, and below its lowest frequency ω₀ that frequency's value
/// times (ω/ω₀)², the long-wave (Froude–Krylov) law X ∝ k = ω²/g. Up to
/// the slack of a rounded period above the highest frequency, the highest
/// frequency's value.
///
/// # Errors
/// [`SimError::Hydro`] outside the database's headings or above its
/// highest frequency.
pub fn roll_excitation(
    excitation: &ExcitationCoefficients,
    omega: f64,
    heading: f64,
) -> Result<Complex<f64>> {
    let frequencies = excitation.frequencies();
    let (lowest, highest) = (frequencies[0], frequencies[frequencies.len() - 1]);
    Ok(if omega < lowest {
        excitation.roll_at(lowest, heading)? * (omega / lowest).powi(2)
    } else if omega > highest && omega <= highest * (1.0 + CUTOFF_SLACK) {
        excitation.roll_at(highest, heading)?
    } else {
        excitation.roll_at(omega, heading)?
    })
}

/// The spectrum of the wave roll moment of a hull, S_M(ω) = |X₄₄(ω, β)|²
/// S_ζ(ω) below a cut-off, (N m)² s/rad: the input of
/// [`FrequencyResponse::in_moment_spectrum`](crate::frequency::FrequencyResponse::in_moment_spectrum)
/// (and [`Excitation::Moment`](crate::frequency::Excitation::Moment)) for a
/// vessel whose wave moment comes from a BEM database instead of the slope
/// model Δ·GM·r·α. Long-crested waves from one heading β (WAMIT's: 0 from
/// astern, 90° from starboard); no spreading.
///
/// # Example
/// The built-in boat's Capytaine database in a beam sea: the moment
/// spectrum is |X₄₄|² times the elevation spectrum.
/// ```
/// use gyrostab_hydro::presets::jh750_bem_stand_in;
/// use gyrostab_sea::{Jonswap, Spectrum};
/// use gyrostab_sim::frequency::HullMomentSpectrum;
///
/// let vessel = jh750_bem_stand_in();
/// let excitation = vessel.hydrodynamics().and_then(|h| h.excitation()).unwrap();
/// let sea = Jonswap::new(0.5, 3.0, 3.3)?;
/// let beam = std::f64::consts::FRAC_PI_2;
/// let moment = HullMomentSpectrum::new(&sea, excitation, beam, 6.0)?;
/// let omega = 2.1;
/// let x44 = excitation.roll_at(omega, beam)?;
/// assert!((moment.density(omega) / (x44.norm_sqr() * sea.density(omega)) - 1.0).abs() < 1e-12);
/// assert_eq!(moment.density(6.5), 0.0); // above the cut-off
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct HullMomentSpectrum<'a, S: Spectrum + ?Sized> {
    elevation: &'a S,
    excitation: &'a ExcitationCoefficients,
    heading: f64,
    cutoff: f64,
}

impl<'a, S: Spectrum + ?Sized> HullMomentSpectrum<'a, S> {
    /// The moment spectrum of `excitation` (a hull's database) in the sea
    /// `elevation`, waves from WAMIT heading `heading` (rad), below
    /// `cutoff` (rad/s).
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] naming `cutoff` (not positive and finite,
    /// or above the database's highest frequency: the excitation is not
    /// known there) or `heading` (not finite, or outside the database's
    /// headings).
    pub fn new(
        elevation: &'a S,
        excitation: &'a ExcitationCoefficients,
        heading: f64,
        cutoff: f64,
    ) -> Result<Self> {
        let frequencies = excitation.frequencies();
        let highest = frequencies[frequencies.len() - 1];
        if !(cutoff.is_finite() && cutoff > 0.0) {
            return Err(SimError::InvalidSetting {
                name: "cutoff",
                value: cutoff,
                expected: "a positive, finite frequency in rad/s",
            });
        }
        if cutoff > highest * (1.0 + CUTOFF_SLACK) {
            return Err(SimError::InvalidSetting {
                name: "cutoff",
                value: cutoff,
                expected: "at most the hydrodynamic database's highest frequency \
                           (the excitation is not known above it)",
            });
        }
        let headings = excitation.headings();
        let inside = heading >= headings[0] && heading <= headings[headings.len() - 1];
        if !(heading.is_finite() && inside) {
            return Err(SimError::InvalidSetting {
                name: "heading",
                value: heading,
                expected: "a wave heading (rad) within the database's computed headings",
            });
        }
        Ok(Self {
            elevation,
            excitation,
            heading,
            cutoff,
        })
    }

    /// |X₄₄(ω, β)|², (N m/m)².
    fn gain(&self, omega: f64) -> f64 {
        // The checks of `new` keep every ω in (0, cutoff] and the heading
        // inside the database; a failure here would be a bug, and NaN makes
        // the quadrature fail loudly instead of integrating a zero.
        roll_excitation(self.excitation, omega, self.heading)
            .map_or(f64::NAN, |moment| moment.norm_sqr())
    }
}

impl<S: Spectrum + ?Sized> Spectrum for HullMomentSpectrum<'_, S> {
    fn density(&self, omega: f64) -> f64 {
        if omega > 0.0 && omega <= self.cutoff {
            let sea = self.elevation.density(omega);
            if sea == 0.0 {
                0.0
            } else {
                self.gain(omega) * sea
            }
        } else {
            0.0
        }
    }

    fn support(&self) -> FrequencyRange {
        FrequencyRange::up_to(self.cutoff)
            .ok()
            .and_then(|band| band.intersect(&self.elevation.support()))
            .unwrap_or(FrequencyRange::all())
    }

    fn breakpoints(&self) -> Vec<f64> {
        // The sea's peak, and where the interpolated gain changes law.
        let mut points = self.elevation.breakpoints();
        points.push(self.excitation.frequencies()[0]);
        points
    }
}

/// Whether a vessel's waves act through its database's excitation: the
/// frequency-domain rule of `WaveExcitationModel` (the time domain's), at
/// heading `heading`. `None` means the slope model.
///
/// # Errors
/// [`SimError::Missing`] for `Transfer` on a vessel without an excitation
/// database.
pub fn excitation_of(
    vessel: &Vessel,
    model: crate::WaveExcitationModel,
) -> Result<Option<&ExcitationCoefficients>> {
    let database = vessel.hydrodynamics().and_then(|h| h.excitation());
    match model {
        crate::WaveExcitationModel::Slope => Ok(None),
        crate::WaveExcitationModel::Automatic => Ok(database),
        crate::WaveExcitationModel::Transfer => database
            .map(Some)
            .ok_or(SimError::Missing("excitation database")),
    }
}

/// Roll of a vessel with `units` in the sea `elevation` below `cutoff`
/// (rad/s), gyros off and on, in beam seas as the time domain has them: the
/// wave moment from the vessel's excitation database when `model` says so
/// (`Automatic` on a vessel with one, or `Transfer`), from the slope model
/// otherwise. The radiation memory, when the vessel has one, is in the
/// linearised system either way.
///
/// # Errors
/// As [`excitation_of`], [`HullMomentSpectrum::new`] and
/// [`FrequencyResponse::in_sea`](crate::frequency::FrequencyResponse::in_sea).
pub fn predict_vessel_in_sea<C: gyrostab_gyro::PrecessionController, S: Spectrum + ?Sized>(
    vessel: &Vessel,
    units: &[gyrostab_gyro::GyroUnit<C>],
    elevation: &S,
    cutoff: f64,
    model: crate::WaveExcitationModel,
) -> Result<crate::frequency::RollPrediction> {
    let response = crate::frequency::FrequencyResponse::new(&vessel.roll_model(), units)?;
    match excitation_of(vessel, model)? {
        None => response.compare_in_sea(elevation, cutoff),
        Some(excitation) => {
            let moment = HullMomentSpectrum::new(
                elevation,
                excitation,
                std::f64::consts::FRAC_PI_2,
                cutoff,
            )?;
            Ok(crate::frequency::RollPrediction {
                off: response.gyros_off().in_moment_spectrum(&moment)?,
                on: response.in_moment_spectrum(&moment)?,
            })
        }
    }
}
