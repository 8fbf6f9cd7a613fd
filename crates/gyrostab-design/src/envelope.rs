//! The high-frequency band envelope area of a signal: the paper's Table 2
//! measure that an optimised damper does not make the precession jitter,
//! given a precise definition here.
//!
//! The seed paper reports a "high frequency band envelope area" of the gyro
//! output before and after optimisation without defining it. Ours: take the
//! signal's part above a cut-off frequency ω_c (an ideal high-pass filter,
//! applied on its discrete Fourier transform), form its analytic signal
//! (the same band with the negative frequencies removed, so that its
//! modulus is the Hilbert envelope), and integrate that envelope over the
//! record:
//!
//! ```text
//! A = ∫ |x_hp(t) + i H[x_hp](t)| dt,   x_hp = the part of x above ω_c
//! ```
//!
//! For the total roll torque of the gyros (N m) A is in N m s. A pure tone
//! a·sin(ωt) above the cut-off, over whole periods of the record, has the
//! envelope a and the area a·T; a tone below it has none. Content above
//! the wave spectrum's cut-off can only come from the nonlinear response —
//! the end stops' impacts, chatter of an over-light damper — which is what
//! the measure is meant to catch.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::error::{DesignError, Result, positive};

/// The envelope area A (signal unit × s) of the part of `samples` above
/// `cutoff` (rad/s), the samples `interval` seconds apart: see the module
/// docs. Zero for fewer than two samples. Plans its transforms afresh:
/// for many records of one length, [`EnvelopeAnalyser`] plans them once.
///
/// ```
/// use gyrostab_design::high_frequency_envelope_area;
/// // 100 s of a slow swell (1 rad/s) and a fast ripple of amplitude 2 (20 rad/s).
/// let dt = 0.01;
/// let signal: Vec<f64> = (0..10_000)
///     .map(|k| {
///         let t = k as f64 * dt;
///         50.0 * (1.0 * t).sin() + 2.0 * (20.0 * t).sin()
///     })
///     .collect();
/// let area = high_frequency_envelope_area(&signal, dt, 10.0)?;
/// // The ripple's envelope, 2, over the 100 s record (up to the record's
/// // edges, where neither tone spans whole periods).
/// assert!((area - 200.0).abs() < 5.0, "{area}");
/// # Ok::<(), gyrostab_design::DesignError>(())
/// ```
///
/// # Errors
/// [`crate::DesignError::InvalidSetting`] for an interval or cut-off that is
/// not finite and positive.
pub fn high_frequency_envelope_area(samples: &[f64], interval: f64, cutoff: f64) -> Result<f64> {
    EnvelopeAnalyser::new(samples.len(), interval, cutoff)?.area(samples)
}

/// [`high_frequency_envelope_area`] for records of one length, sample
/// interval and cut-off, with the forward and inverse transforms planned
/// once. For a record of 15,001 samples (150 s at 0.01 s, a length with a
/// large prime factor) planning is about 0.6 ms of the 1.6 ms a call to
/// [`high_frequency_envelope_area`] takes.
///
/// ```
/// use gyrostab_design::{EnvelopeAnalyser, high_frequency_envelope_area};
/// let signal: Vec<f64> = (0..1000).map(|k| (0.3 * k as f64).sin()).collect();
/// let analyser = EnvelopeAnalyser::new(signal.len(), 0.01, 20.0)?;
/// let once = high_frequency_envelope_area(&signal, 0.01, 20.0)?;
/// assert_eq!(analyser.area(&signal)?.to_bits(), once.to_bits());
/// assert!(analyser.area(&signal[1..]).is_err()); // another length
/// # Ok::<(), gyrostab_design::DesignError>(())
/// ```
#[derive(Clone)]
pub struct EnvelopeAnalyser {
    length: usize,
    interval: f64,
    cutoff: f64,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for EnvelopeAnalyser {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EnvelopeAnalyser")
            .field("length", &self.length)
            .field("interval", &self.interval)
            .field("cutoff", &self.cutoff)
            .finish_non_exhaustive()
    }
}

impl EnvelopeAnalyser {
    /// Plans the transforms of records of `length` samples, `interval`
    /// seconds apart, for the band above `cutoff` (rad/s).
    ///
    /// # Errors
    /// [`crate::DesignError::InvalidSetting`] for an interval or cut-off
    /// that is not finite and positive.
    pub fn new(length: usize, interval: f64, cutoff: f64) -> Result<Self> {
        let interval = positive("interval", interval)?;
        let cutoff = positive("cutoff", cutoff)?;
        let mut planner = FftPlanner::new();
        let planned = length.max(1);
        Ok(Self {
            length,
            interval,
            cutoff,
            forward: planner.plan_fft_forward(planned),
            inverse: planner.plan_fft_inverse(planned),
        })
    }

    /// The record length it was planned for.
    pub fn length(&self) -> usize {
        self.length
    }

    /// The envelope area of `samples` (see the module docs).
    ///
    /// # Errors
    /// [`crate::DesignError::InvalidSetting`] naming `samples` for a record
    /// of another length than planned.
    pub fn area(&self, samples: &[f64]) -> Result<f64> {
        let n = samples.len();
        if n != self.length {
            return Err(DesignError::InvalidSetting {
                field: "samples",
                value: n as f64,
                expected: "as many as the analyser was planned for",
            });
        }
        if n < 2 {
            return Ok(0.0);
        }
        let interval = self.interval;
        let mut spectrum: Vec<Complex<f64>> =
            samples.iter().map(|&x| Complex::new(x, 0.0)).collect();
        self.forward.process(&mut spectrum);
        // Bin k holds the frequency 2πk/(nΔt) for k ≤ n/2 and the negative
        // frequency 2π(k − n)/(nΔt) above. The analytic signal of the band
        // above the cut-off keeps each positive-frequency bin there, doubled,
        // and drops the rest. The Nyquist bin (even n) is its own mirror image:
        // kept once, undoubled. The DC bin is never above the cut-off.
        let bin_frequency = std::f64::consts::TAU / (n as f64 * interval);
        for (k, value) in spectrum.iter_mut().enumerate() {
            let positive_half = k > 0 && 2 * k < n;
            let nyquist = 2 * k == n;
            let frequency = k as f64 * bin_frequency;
            *value = if frequency > self.cutoff && positive_half {
                *value * 2.0
            } else if frequency > self.cutoff && nyquist {
                *value
            } else {
                Complex::new(0.0, 0.0)
            };
        }
        self.inverse.process(&mut spectrum);
        // rustfft does not normalise: the inverse carries a factor n.
        let scale = 1.0 / n as f64;
        let envelope: Vec<f64> = spectrum.iter().map(|z| z.norm() * scale).collect();
        // Trapezoidal rule over the record.
        let inner: f64 = envelope[1..n - 1].iter().sum();
        Ok(interval * (inner + 0.5 * (envelope[0] + envelope[n - 1])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `amplitude·sin(ω t)` over whole periods, `periods` of them, sampled
    /// `per_period` times a period.
    fn tone(amplitude: f64, omega: f64, periods: usize, per_period: usize) -> (Vec<f64>, f64) {
        let dt = std::f64::consts::TAU / omega / per_period as f64;
        let samples = (0..periods * per_period)
            .map(|k| amplitude * (omega * k as f64 * dt).sin())
            .collect();
        (samples, dt)
    }

    #[test]
    fn a_tone_above_the_cutoff_has_its_amplitude_as_envelope() {
        let (samples, dt) = tone(3.0, 12.0, 40, 64);
        let record = samples.len() as f64 * dt;
        let area = high_frequency_envelope_area(&samples, dt, 6.0).unwrap();
        // Whole periods: the tone sits on one bin, its envelope is exactly
        // 3 everywhere; the trapezoid covers (n − 1)Δt of the record.
        let expected = 3.0 * (record - dt);
        assert!(
            (area - expected).abs() < 1e-9 * expected,
            "{area} vs {expected}"
        );
    }

    #[test]
    fn a_tone_below_the_cutoff_has_none() {
        let (samples, dt) = tone(3.0, 2.0, 40, 64);
        let area = high_frequency_envelope_area(&samples, dt, 6.0).unwrap();
        assert!(area.abs() < 1e-9, "{area}");
    }

    #[test]
    fn only_the_band_above_the_cutoff_counts() {
        // A slow tone of amplitude 10 and a fast one of amplitude 0.5, both
        // on bins of the record: the area is the fast tone's alone.
        let (slow, dt) = tone(10.0, 1.0, 10, 640);
        let fast: Vec<f64> = (0..slow.len())
            .map(|k| 0.5 * (16.0 * k as f64 * dt).cos())
            .collect();
        let sum: Vec<f64> = slow.iter().zip(&fast).map(|(a, b)| a + b).collect();
        let area = high_frequency_envelope_area(&sum, dt, 5.0).unwrap();
        let expected = 0.5 * (sum.len() - 1) as f64 * dt;
        assert!(
            (area - expected).abs() < 1e-9 * expected,
            "{area} vs {expected}"
        );
        // The area scales with the amplitude and does not depend on the sign.
        let negated: Vec<f64> = sum.iter().map(|x| -2.0 * x).collect();
        let doubled = high_frequency_envelope_area(&negated, dt, 5.0).unwrap();
        assert!((doubled - 2.0 * area).abs() < 1e-9 * area);
    }

    #[test]
    fn bad_settings_are_named() {
        let error = high_frequency_envelope_area(&[1.0, 2.0], 0.0, 1.0).unwrap_err();
        assert!(error.to_string().starts_with("interval = 0"), "{error}");
        let error = high_frequency_envelope_area(&[1.0, 2.0], 0.1, f64::NAN).unwrap_err();
        assert!(error.to_string().starts_with("cutoff = NaN"), "{error}");
        assert!(
            high_frequency_envelope_area(&[5.0], 0.1, 1.0)
                .unwrap()
                .abs()
                < f64::MIN_POSITIVE
        );
    }
}
