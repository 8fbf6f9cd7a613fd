//! The frequency domain: the ship and its gyros linearised about upright,
//! their transfer functions, RAO, response spectra and standard deviations
//! in a random sea, with nonlinear damping replaced by its equivalent
//! linear value.
//!
//! # Model
//! DESIGN.md's roll and precession equations linearised about upright
//! (cos β = 1, sin β = β, GZ ≈ g1 φ, no k3/k5, no end stops), with each
//! active controller replaced by its gains at upright:
//!
//! ```text
//! I φ'' + B φ' + C44 φ = Δ·GM·r·α − Σ_i h0_i β_i'
//! J_i β_i'' + C_i β_i' + K_i β_i = (h0_i + g_i) φ'       (K_i: spring + pendulum H_c)
//! ```
//!
//! In the Laplace domain β_i = (h0_i + g_i) s φ / D_i(s),
//! D_i = J_i s² + C_i s + K_i, so the roll per unit moment is
//!
//! ```text
//! H(s) = 1 / [ I s² + B s + C44 + Σ_i h0_i (h0_i + g_i) s² / D_i(s) ]
//! ```
//!
//! which for n identical passive units with K = 0 is DESIGN.md's
//! H_on(s) = (Js + C) / [(I s² + B s + C44)(Js + C) + n h0² s], and with the
//! units off 1/(I s² + B s + C44). The roll per unit wave slope is
//! H_α = Δ·GM·r·H, its modulus over frequency the RAO.
//!
//! In a sea of slope spectrum S_α(ω) (deep water: ω⁴/g² S_ζ(ω) below an
//! explicit cut-off, `gyrostab_sea::SlopeSpectrum`), the roll spectrum is
//! S_φ = |H_α|² S_α, σ_φ² = ∫ S_φ dω and σ_φ'² = ∫ ω² S_φ dω, integrated by
//! `gyrostab-sea`'s adaptive Gauss–Kronrod quadrature split at the system's
//! resonances; likewise for each unit's precession, β_i/α = H_α β_i/φ.
//!
//! # What it tells
//! - A gyro cannot hold a steady heel: H_on(0) = 1/C44 as soon as C > 0.
//! - C → ∞ locks the gimbal: the gyro-off response.
//! - C → 0 with K = 0 is no notch: the units add a pure stiffness
//!   Σ h0²/J, moving the roll resonance up to √((C44 + Σ h0²/J)/I); with a
//!   spring K > 0 and C → 0 the roll has a notch (H = 0) at the precession
//!   frequency √(K/J), where the gyro is a tuned absorber.
//! - In the linear model the roll reduction does not depend on the wave
//!   height; with nonlinear damping it does, through the equivalent
//!   damping.
//!
//! # Types
//! - [`LinearGyro`]: one unit linearised; [`LinearisedSystem`]: the roll
//!   with its units, transfer functions, [`LinearisedSystem::rao`], state
//!   matrix and poles, [`LinearisedSystem::response_to_slope`];
//! - [`ResponseSpectrum`]: S_φ or S_β as a `gyrostab_sea::Spectrum`;
//!   [`ResponseStatistics`]: the standard deviations;
//! - [`FrequencyResponse`]: the nonlinear damping laws and their
//!   equivalent linearisation, [`FrequencyResponse::in_sea`] and
//!   [`FrequencyResponse::compare_in_sea`] → [`RollPrediction`];
//!   [`predict_in_sea`] in one call;
//! - [`DamperOptimum`]: the best damping at one frequency.
//!
//! # Example
//! The 7.5 m stand-in with its double gyro, in sea state 3 of the open
//! ocean and in a short fetch-limited sea near its roll period, checked
//! against DESIGN.md's closed form H_on(s) = (Js + C) / [(I s² + B s +
//! C44)(Js + C) + n h0² s] (with β/φ = h0/(Js + C) and H_off = 1/(I s² +
//! B s + C44)) integrated here by Simpson's rule:
//! ```
//! use gyrostab_gyro::presets;
//! use gyrostab_hydro::presets as vessels;
//! use gyrostab_sea::{GRAVITY, Jonswap, Spectrum, WmoSeaState};
//! use gyrostab_sim::frequency::{Complex, predict_in_sea};
//!
//! let roll = vessels::jh750_stand_in().roll_model();
//! let pair = presets::jh750_stand_in_pair();
//! let cutoff = 8.0; // rad/s: the same as the time domain's wave synthesis
//!
//! let open_ocean = WmoSeaState::from_code(3)?.spectrum()?; // Hs 0.82 m, Tp 8.8 s
//! let short = Jonswap::new(0.25, 2.2, 3.3)?;
//! let far = predict_in_sea(&roll, pair.units(), &open_ocean, cutoff)?;
//! let near = predict_in_sea(&roll, pair.units(), &short, cutoff)?;
//!
//! // σ of the roll off and on, and of the first unit's precession and its
//! // rate, from the closed form: S_α = (ω²/g)² S_ζ below the cut-off, the
//! // moment Δ·GM·r per unit slope.
//! let unit = &pair.units()[0];
//! let (i, b, c44) = (roll.total_inertia(), roll.damping().linear(), roll.upright_stiffness());
//! let (j, c, h0) = (unit.gimbal_inertia(), unit.damping(), unit.angular_momentum());
//! let closed_form = |sea: &dyn Spectrum| {
//!     let (intervals, low) = (40_000, 0.05);
//!     let step = (cutoff - low) / intervals as f64;
//!     let mut variances = [0.0; 4];
//!     for k in 0..=intervals {
//!         let omega = low + step * k as f64;
//!         let simpson = match k { 0 => 1.0, _ if k == intervals => 1.0, _ if k % 2 == 1 => 4.0, _ => 2.0 };
//!         let s = Complex::new(0.0, omega);
//!         let (ship, gimbal) = (s * s * i + s * b + c44, s * j + c);
//!         let on = gimbal / (ship * gimbal + s * (2.0 * h0 * h0));
//!         let beta = on * h0 / gimbal;
//!         let moment = roll.wave_moment(omega * omega / GRAVITY);
//!         let input = moment * moment * sea.density(omega);
//!         let gains = [ship.inv(), on, beta, beta * s];
//!         for (variance, gain) in variances.iter_mut().zip(gains) {
//!             *variance += simpson * gain.norm_sqr() * input;
//!         }
//!     }
//!     variances.map(|v| (v * step / 3.0).sqrt())
//! };
//! for (prediction, sea) in [(&far, &open_ocean as &dyn Spectrum), (&near, &short)] {
//!     let [off, on, beta, beta_rate] = closed_form(sea);
//!     assert!((prediction.off.roll_std / off - 1.0).abs() < 1e-9);
//!     assert!((prediction.on.roll_std / on - 1.0).abs() < 1e-9);
//!     assert!((prediction.on.precession_std[0] / beta - 1.0).abs() < 1e-9);
//!     assert!((prediction.on.precession_rate_std[0] / beta_rate - 1.0).abs() < 1e-9);
//! }
//! // σ_φ off → on: about 7.5° → 2.2° (−70 %) in the open ocean and
//! // 17.2° → 2.8° (−83 %) in the short sea, which rolls the boat far more.
//! assert!(near.off.roll_std > 2.0 * far.off.roll_std && near.reduction() > far.reduction());
//! // A linear model's reduction does not depend on the wave height.
//! let higher = predict_in_sea(&roll, pair.units(), &Jonswap::new(0.5, 2.2, 3.3)?, cutoff)?;
//! assert!((higher.off.roll_std / near.off.roll_std - 2.0).abs() < 1e-9);
//! assert!((higher.reduction() - near.reduction()).abs() < 1e-9);
//! // σ_β ≈ 26°: the ±70° stops are 2.7 σ away, yet reached about every
//! // 34 s (Rice's rate of crossings): the time domain's stops will matter.
//! let stops = 70f64.to_radians();
//! let [_, _, sigma, sigma_rate] = closed_form(&short);
//! let rice = sigma_rate / (std::f64::consts::PI * sigma) * (-0.5 * (stops / sigma).powi(2)).exp();
//! assert!((near.on.stop_crossing_rate(0, stops)? / rice - 1.0).abs() < 1e-8);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod equivalent;
mod excitation;
mod linear;
mod spectral;
mod tuning;

pub use equivalent::{FrequencyResponse, RollPrediction, predict_in_sea};
pub use excitation::{
    CUTOFF_SLACK, HullMomentSpectrum, excitation_of, predict_vessel_in_sea, roll_excitation,
};
pub use linear::{LinearGyro, LinearisedSystem};
pub use nalgebra::Complex;
pub use spectral::{Excitation, Response, ResponseSpectrum, ResponseStatistics};
pub use tuning::DamperOptimum;

/// Spectra shared by the module's tests.
#[cfg(test)]
pub(crate) mod test_support {
    use gyrostab_sea::{FrequencyRange, Spectrum};

    /// A one-sided white spectrum of level `level` up to `cutoff`.
    pub(crate) struct Band {
        pub(crate) level: f64,
        pub(crate) cutoff: f64,
    }

    impl Spectrum for Band {
        fn density(&self, omega: f64) -> f64 {
            if omega > 0.0 && omega <= self.cutoff {
                self.level
            } else {
                0.0
            }
        }
        fn support(&self) -> FrequencyRange {
            FrequencyRange::up_to(self.cutoff).unwrap()
        }
    }
}
