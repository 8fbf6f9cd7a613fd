//! The frequency-domain kernel: spectral moments of the roll and of the
//! precession of a linearised vessel with its gyros, in a sea met at a
//! speed and heading, integrated over wave frequency.
//!
//! # Model
//! The same as the time domain's synthesis (`gyrostab_sea::IrregularWave`
//! with a speed, heading and spreading): each wave of frequency ω has the
//! deep-water slope k a = (ω²/g) a across the ship scaled by √share, with
//! share = sin²μ long-crested or the cos-2s spreading's
//! [`gyrostab_sea::CosineSpreading::beam_sea_share`], and meets the ship at
//! the encounter frequency ω_e = ω − (ω²/g) U cos μ of the mean direction.
//! The roll spectrum's moments are then, without folding or the Jacobian's
//! singularity in following seas (the integral is over wave frequency),
//!
//! ```text
//! m_n = ∫ |ω_e(ω)|ⁿ |H_α(|ω_e(ω)|)|² share (ω²/g)² S(ω) dω      n = 0, 2, 4
//! ```
//!
//! with H_α the roll per unit slope of `gyrostab_sim`'s
//! [`LinearisedSystem`] (|H(−iω)| = |H(iω)| for a real system), and the
//! same for each unit's precession. The integral runs from
//! [`LOWEST_FREQUENCY`] to the slope cut-off by composite 4-point
//! Gauss–Legendre quadrature on equal panels; the transfer functions are
//! tabulated once per heading and speed, and every sea is then a dot
//! product with its spectrum on the same nodes.
//!
//! A vessel with a hydrodynamic database takes its wave moment from the
//! database's excitation X₄₄(ω, β) instead of the slope model: the factor
//! share (ω²/g)² becomes E(ω, μ)/(Δ·GM·r)², with E = |X₄₄(ω, μ)|²
//! long-crested and ∫ D(θ) |X₄₄(ω, μ + θ)|² dθ short-crested (the
//! directions folded onto 0–π by the hull's port–starboard symmetry). For
//! X₄₄ = Δ·GM·k sin β, the long-wave Froude–Krylov moment, that is the
//! slope model exactly. The time-domain checks take the same E: the
//! spread record's equivalent slope has modulus √E/(Δ·GM·r), as the
//! synthesis gives a spread slope the spreading's share of its variance
//! along the mean direction. The database is a zero-speed one: X₄₄ is taken at
//! the wave frequency, the response at the encounter frequency, which is
//! the usual approximation at low Froude numbers.
//!
//! The database is interpolated linearly in frequency along each of its
//! headings, then linearly between headings. The first step does not
//! depend on the direction, so [`NodeExcitation`] does it once per
//! analysis, at every node and database heading; each direction of each
//! heading then only blends two tabulated columns. That is the same
//! bilinear interpolation, reordered (equal to round-off), and takes the
//! database case from some 3 million interpolations to a few thousand.

use gyrostab_hydro::ExcitationCoefficients;
use gyrostab_sea::{
    CosineSpreading, GRAVITY, Spectrum, encounter_frequency, long_crested_beam_sea_share,
};
use gyrostab_sim::frequency::{Complex, LinearisedSystem, roll_excitation};

use crate::error::{OperabilityError, Result, positive};

/// Lowest wave frequency integrated, rad/s (a 126 s wave): the
/// Bretschneider density of a 20 s peak period is below 10⁻¹⁰ of its peak
/// there.
pub const LOWEST_FREQUENCY: f64 = 0.05;

/// Default number of quadrature panels between [`LOWEST_FREQUENCY`] and the
/// cut-off: 800 panels of 4 nodes, about 0.01 rad/s a panel at an 8 rad/s
/// cut-off, some ten panels across the narrowest roll resonance met (the
/// stand-in's, ζ = 0.05, compressed 2.6-fold in head seas at 5 m/s).
pub const DEFAULT_PANELS: usize = 800;

/// Gauss–Legendre nodes and weights of order 4 on [−1, 1].
const GAUSS_4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// Quadrature nodes over wave frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveGrid {
    nodes: Vec<f64>,
    weights: Vec<f64>,
    cutoff: f64,
}

impl WaveGrid {
    /// Composite 4-point Gauss–Legendre on `panels` equal panels from
    /// [`LOWEST_FREQUENCY`] to `cutoff` (rad/s).
    ///
    /// # Errors
    /// [`OperabilityError::InvalidSetting`] for a cut-off at or below
    /// [`LOWEST_FREQUENCY`] or not finite, or no panels.
    pub fn new(cutoff: f64, panels: usize) -> Result<Self> {
        let cutoff = positive("cutoff", cutoff)?;
        if cutoff <= 2.0 * LOWEST_FREQUENCY {
            return Err(OperabilityError::InvalidSetting {
                name: "cutoff".into(),
                value: cutoff,
                expected: "above 0.1 rad/s",
            });
        }
        if panels == 0 || panels > 1_000_000 {
            return Err(OperabilityError::InvalidSetting {
                name: "panels".into(),
                value: panels as f64,
                expected: "between 1 and 1,000,000",
            });
        }
        let width = (cutoff - LOWEST_FREQUENCY) / panels as f64;
        let mut nodes = Vec::with_capacity(4 * panels);
        let mut weights = Vec::with_capacity(4 * panels);
        for panel in 0..panels {
            let centre = LOWEST_FREQUENCY + (panel as f64 + 0.5) * width;
            for (x, w) in GAUSS_4 {
                nodes.push(centre + 0.5 * width * x);
                weights.push(0.5 * width * w);
            }
        }
        Ok(Self {
            nodes,
            weights,
            cutoff,
        })
    }

    /// The nodes, rad/s.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The slope cut-off, rad/s.
    pub fn cutoff(&self) -> f64 {
        self.cutoff
    }

    /// A spectrum's density at the nodes.
    pub fn sample<S: Spectrum + ?Sized>(&self, spectrum: &S) -> Vec<f64> {
        self.nodes.iter().map(|&w| spectrum.density(w)).collect()
    }

    /// The wave input at each node for a ship on `heading` (rad), in
    /// equivalent slope² per unit elevation density times the quadrature
    /// weight: share (ω²/g)² by the slope model, E(ω, μ)/(Δ·GM·r)² from
    /// `excitation`, with E = |X₄₄(ω, μ)|² long-crested and
    /// ∫ D(θ) |X₄₄(ω, μ + θ)|² dθ short-crested (directions folded onto 0–π
    /// by the hull's port–starboard symmetry; X₄₄ at the wave frequency, a
    /// zero-speed database's usual low-Froude-number use);
    /// `moment_per_slope` is Δ·GM·r.
    ///
    /// This interpolates the database at every node and direction; for
    /// several headings, [`WaveGrid::excitation_at_nodes`] and
    /// [`WaveGrid::inputs_from_nodes`] give the same input (to round-off)
    /// with the frequency interpolation done once.
    ///
    /// # Errors
    /// [`OperabilityError::Sim`] if the database cannot be interpolated at
    /// a node or direction (a heading outside its headings).
    pub fn inputs(
        &self,
        heading: f64,
        crests: Crests,
        excitation: Option<&ExcitationCoefficients>,
        moment_per_slope: f64,
    ) -> Result<Vec<f64>> {
        let Some(excitation) = excitation else {
            return Ok(self.slope_inputs(heading, crests));
        };
        let directions = Directions::new(heading, crests);
        let scale = 1.0 / (moment_per_slope * moment_per_slope);
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&omega, &weight)| Ok(weight * directions.energy(excitation, omega)? * scale))
            .collect()
    }

    /// The database's roll excitation at every node along each of its
    /// headings, for [`WaveGrid::inputs_from_nodes`].
    ///
    /// # Errors
    /// [`OperabilityError::Sim`] if the database cannot be interpolated at
    /// a node (a node above its highest frequency).
    pub fn excitation_at_nodes(
        &self,
        excitation: &ExcitationCoefficients,
    ) -> Result<NodeExcitation> {
        let headings = excitation.headings().to_vec();
        let mut roll = Vec::with_capacity(headings.len() * self.nodes.len());
        for &beta in &headings {
            for &omega in &self.nodes {
                roll.push(roll_excitation(excitation, omega, beta)?);
            }
        }
        Ok(NodeExcitation {
            headings,
            nodes: self.nodes.len(),
            roll,
        })
    }

    /// [`WaveGrid::inputs`] from the excitation tabulated at the nodes
    /// (`None`: the slope model): each direction blends the two database
    /// headings about it, the frequency interpolation already done.
    ///
    /// # Errors
    /// [`OperabilityError::InvalidSetting`] for a table of another grid, or
    /// a direction outside the database's headings.
    pub fn inputs_from_nodes(
        &self,
        heading: f64,
        crests: Crests,
        excitation: Option<&NodeExcitation>,
        moment_per_slope: f64,
    ) -> Result<Vec<f64>> {
        let Some(excitation) = excitation else {
            return Ok(self.slope_inputs(heading, crests));
        };
        if excitation.nodes != self.nodes.len() {
            return Err(OperabilityError::InvalidSetting {
                name: "excitation at nodes".into(),
                value: excitation.nodes as f64,
                expected: "a table of this grid's nodes (the value is its node count)",
            });
        }
        let directions = Directions::new(heading, crests);
        let mut energy = vec![0.0; self.nodes.len()];
        for &(beta, share) in &directions.directions {
            let (low, high, weight) = excitation.bracket(beta)?;
            let count = excitation.nodes;
            let first = &excitation.roll[low * count..(low + 1) * count];
            let second = &excitation.roll[high * count..(high + 1) * count];
            let (a, b) = (Complex::from(1.0 - weight), Complex::from(weight));
            for ((e, x), y) in energy.iter_mut().zip(first).zip(second) {
                *e += share * (x * a + y * b).norm_sqr();
            }
        }
        let scale = 1.0 / (moment_per_slope * moment_per_slope);
        Ok(energy
            .iter()
            .zip(&self.weights)
            .map(|(&e, &weight)| weight * e * scale)
            .collect())
    }

    /// The slope model's input: share (ω²/g)² times the weight.
    fn slope_inputs(&self, heading: f64, crests: Crests) -> Vec<f64> {
        let share = crests.beam_sea_share(heading);
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&omega, &weight)| {
                let slope = omega * omega / GRAVITY;
                weight * share * slope * slope
            })
            .collect()
    }
}

/// A hull database's roll excitation X₄₄ interpolated in frequency at a
/// [`WaveGrid`]'s nodes, along each of the database's headings (with the
/// simulation layer's extension below its lowest frequency,
/// [`roll_excitation`]): what does not depend on the direction, computed
/// once per analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeExcitation {
    /// The database's headings, rad, increasing.
    headings: Vec<f64>,
    /// Nodes per heading.
    nodes: usize,
    /// X₄₄ per metre of wave amplitude, N m/m, heading by heading.
    roll: Vec<Complex<f64>>,
}

impl NodeExcitation {
    /// The database headings about `beta` (rad) and the weight of the
    /// upper one, as the database's own interpolation takes them.
    fn bracket(&self, beta: f64) -> Result<(usize, usize, f64)> {
        let headings = &self.headings;
        let (first, last) = (headings[0], headings[headings.len() - 1]);
        if !(beta >= first && beta <= last) {
            return Err(OperabilityError::InvalidSetting {
                name: "direction".into(),
                value: beta.to_degrees(),
                expected: "a wave direction (deg) within the hydrodynamic database's headings",
            });
        }
        if headings.len() == 1 {
            return Ok((0, 0, 0.0));
        }
        let upper = headings
            .partition_point(|&value| value < beta)
            .clamp(1, headings.len() - 1);
        let (low, high) = (headings[upper - 1], headings[upper]);
        Ok((upper - 1, upper, (beta - low) / (high - low)))
    }
}

/// The directions from which a sea meets a ship on one heading, with their
/// shares of the sea's energy: one long-crested, the cos-2s spreading's
/// quadrature short-crested.
#[derive(Debug, Clone)]
pub(crate) struct Directions {
    /// `(β folded onto 0–π, share)`, the shares summing to one.
    directions: Vec<(f64, f64)>,
}

impl Directions {
    /// The directions of `crests` about `heading` (rad).
    pub(crate) fn new(heading: f64, crests: Crests) -> Self {
        Self {
            directions: match crests {
                Crests::Long => vec![(folded_heading(heading), 1.0)],
                Crests::Short(spreading) => spreading_directions(&spreading, heading),
            },
        }
    }

    /// E(ω, μ) = Σ share |X₄₄(ω, β)|², (N m/m)²: the roll moment's variance
    /// per unit wave amplitude² over the directions.
    pub(crate) fn energy(&self, excitation: &ExcitationCoefficients, omega: f64) -> Result<f64> {
        let mut energy = 0.0;
        for &(beta, share) in &self.directions {
            energy += share * roll_excitation(excitation, omega, beta)?.norm_sqr();
        }
        Ok(energy)
    }
}

/// Directions of a short-crested sea's quadrature: points on θ ∈ [−π, π).
const SPREADING_DIRECTIONS: usize = 144;

/// A heading folded onto [0, π]: a hull symmetric port to starboard meets
/// waves from β and −β with moments of the same modulus.
fn folded_heading(beta: f64) -> f64 {
    let wrapped = beta.rem_euclid(std::f64::consts::TAU);
    if wrapped > std::f64::consts::PI {
        std::f64::consts::TAU - wrapped
    } else {
        wrapped
    }
}

/// The directions μ + θ (folded) and their shares D(θ) Δθ of a cos-2s
/// spreading about `heading`, by the periodic trapezoidal rule (spectrally
/// accurate for a smooth periodic integrand), the shares normalised to sum
/// to one so that the sea's energy is kept exactly.
fn spreading_directions(spreading: &CosineSpreading, heading: f64) -> Vec<(f64, f64)> {
    let step = std::f64::consts::TAU / SPREADING_DIRECTIONS as f64;
    let mut directions: Vec<(f64, f64)> = (0..SPREADING_DIRECTIONS)
        .map(|q| {
            let theta = -std::f64::consts::PI + (q as f64 + 0.5) * step;
            (
                folded_heading(heading + theta),
                spreading.density(theta) * step,
            )
        })
        .filter(|&(_, share)| share > 0.0)
        .collect();
    let total: f64 = directions.iter().map(|&(_, share)| share).sum();
    for direction in &mut directions {
        direction.1 /= total;
    }
    directions
}

/// How the waves spread about their mean direction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Crests {
    /// Long-crested: every wave along the mean direction.
    #[default]
    Long,
    /// Short-crested, cos-2s spreading.
    Short(#[cfg_attr(feature = "serde", serde(skip))] CosineSpreading),
}

impl Crests {
    /// The share of the slope variance across a ship at `heading` (rad).
    pub fn beam_sea_share(&self, heading: f64) -> f64 {
        match self {
            Crests::Long => long_crested_beam_sea_share(heading),
            Crests::Short(spreading) => spreading.beam_sea_share(heading),
        }
    }
}

/// Spectral moments of a response: roll m0, m2, m4 and each unit's
/// precession m0, m2.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Moments {
    /// Roll m0 (rad²), m2 (rad²/s²), m4 (rad²/s⁴).
    pub roll: [f64; 3],
    /// Precession m0 (rad²) and m2 (rad²/s²) of each unit.
    pub precession: Vec<[f64; 2]>,
}

impl Moments {
    /// σ_φ, rad.
    pub fn roll_std(&self) -> f64 {
        self.roll[0].sqrt()
    }

    /// σ_φ', rad/s.
    pub fn roll_rate_std(&self) -> f64 {
        self.roll[1].sqrt()
    }

    /// σ_φ'', rad/s².
    pub fn roll_acceleration_std(&self) -> f64 {
        self.roll[2].sqrt()
    }

    /// The moments of a sea `factor` times higher (every moment times
    /// factor²: the system is linear).
    pub fn scaled(&self, factor: f64) -> Self {
        let f2 = factor * factor;
        Self {
            roll: self.roll.map(|m| m * f2),
            precession: self.precession.iter().map(|m| m.map(|v| v * f2)).collect(),
        }
    }
}

/// The transfer functions of one system at one heading and speed,
/// tabulated on a [`WaveGrid`] with the quadrature weights, the slope and
/// the heading's share folded in.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseTable {
    roll: [Vec<f64>; 3],
    precession: Vec<[Vec<f64>; 2]>,
}

impl ResponseTable {
    /// Tabulates `system` met at `speed` (m/s) on `heading` (rad), with the
    /// wave input `inputs` of [`WaveGrid::inputs`] at that heading.
    pub fn new(
        system: &LinearisedSystem,
        grid: &WaveGrid,
        speed: f64,
        heading: f64,
        inputs: &[f64],
    ) -> Self {
        let units = system.gyros().len();
        let count = grid.nodes.len();
        let mut roll = [
            Vec::with_capacity(count),
            Vec::with_capacity(count),
            Vec::with_capacity(count),
        ];
        let mut precession: Vec<[Vec<f64>; 2]> = (0..units)
            .map(|_| [Vec::with_capacity(count), Vec::with_capacity(count)])
            .collect();
        let gain = system.wave_moment_per_slope();
        for (&omega, &input) in grid.nodes.iter().zip(inputs) {
            let encounter = encounter_frequency(omega, speed, heading).abs();
            let e2 = encounter * encounter;
            let r = system.roll_per_slope(encounter).norm_sqr() * input;
            roll[0].push(r);
            roll[1].push(r * e2);
            roll[2].push(r * e2 * e2);
            for (unit, table) in precession.iter_mut().enumerate() {
                let beta = system
                    .precession_per_moment(unit, encounter)
                    .map_or(0.0, |h| (h * gain).norm_sqr())
                    * input;
                table[0].push(beta);
                table[1].push(beta * e2);
            }
        }
        Self { roll, precession }
    }

    /// The moments in a sea of density `sea` at the grid's nodes
    /// ([`WaveGrid::sample`]).
    pub fn moments(&self, sea: &[f64]) -> Moments {
        let dot = |table: &[f64]| table.iter().zip(sea).map(|(a, b)| a * b).sum::<f64>();
        Moments {
            roll: [dot(&self.roll[0]), dot(&self.roll[1]), dot(&self.roll[2])],
            precession: self
                .precession
                .iter()
                .map(|t| [dot(&t[0]), dot(&t[1])])
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gyrostab_gyro::presets as gyros;
    use gyrostab_hydro::presets as vessels;
    use gyrostab_sea::{Jonswap, PiersonMoskowitz, SlopeSpectrum};

    /// At zero speed in long-crested beam seas the kernel must agree with
    /// the simulation layer's own adaptive quadrature of the response
    /// spectrum, an independent integration.
    #[test]
    fn beam_seas_at_rest_match_the_adaptive_response() {
        let roll = vessels::jh750_linear_stand_in().roll_model();
        let pair = gyros::jh750_stand_in_pair();
        let grid = WaveGrid::new(8.0, DEFAULT_PANELS).unwrap();
        for system in [
            LinearisedSystem::without_gyros(&roll).unwrap(),
            LinearisedSystem::new(&roll, pair.units()).unwrap(),
        ] {
            let beam = std::f64::consts::FRAC_PI_2;
            let inputs = grid.inputs(beam, Crests::Long, None, 1.0).unwrap();
            let table = ResponseTable::new(&system, &grid, 0.0, beam, &inputs);
            for sea in [
                Box::new(PiersonMoskowitz::from_hs_tp(1.0, 8.8).unwrap()) as Box<dyn Spectrum>,
                Box::new(Jonswap::new(0.5, 2.5, 3.3).unwrap()),
            ] {
                let moments = table.moments(&grid.sample(sea.as_ref()));
                let slope = SlopeSpectrum::new(sea, 8.0).unwrap();
                let reference = system.response_to_slope(&slope).unwrap();
                assert!((moments.roll_std() / reference.roll_std - 1.0).abs() < 1e-6);
                assert!((moments.roll_rate_std() / reference.roll_rate_std - 1.0).abs() < 1e-6);
                for (unit, m) in moments.precession.iter().enumerate() {
                    assert!((m[0].sqrt() / reference.precession_std[unit] - 1.0).abs() < 1e-6);
                }
            }
        }
    }

    /// The grid integrates the slope variance below the cut-off as the
    /// sea layer's own quadrature does (the kernel's input, before any
    /// transfer function).
    #[test]
    fn grid_integrates_the_slope_variance() {
        let grid = WaveGrid::new(6.0, 400).unwrap();
        let sea = PiersonMoskowitz::from_hs_tp(2.0, 9.0).unwrap();
        let values = grid.sample(&sea);
        let slope: f64 = grid
            .nodes
            .iter()
            .zip(&grid.weights)
            .zip(&values)
            .map(|((&w, &q), &s)| q * (w * w / GRAVITY).powi(2) * s)
            .sum();
        let reference = SlopeSpectrum::new(sea, 6.0).unwrap().rms_slope().unwrap();
        assert!((slope.sqrt() / reference - 1.0).abs() < 1e-6);
    }

    /// A database whose excitation is the long-wave Froude–Krylov moment
    /// X = −i Δ·GM·k sin β, at headings every 2.5° from 0 to 180°: its wave
    /// input is the slope model's, long- and short-crested, at any heading,
    /// up to the linear interpolation of sin β between headings.
    #[test]
    fn a_froude_krylov_database_is_the_slope_model_at_every_heading() {
        use nalgebra::{Complex, Vector2};
        let moment_per_slope = 2.0e5;
        let frequencies: Vec<f64> = (1..=160).map(|k| 0.05 * f64::from(k)).collect();
        let headings: Vec<f64> = (0..=72)
            .map(|k| (2.5 * f64::from(k)).to_radians())
            .collect();
        let mut force = Vec::new();
        for &beta in &headings {
            for &omega in &frequencies {
                let k = omega * omega / GRAVITY;
                force.push(Vector2::new(
                    Complex::new(0.0, 0.0),
                    Complex::new(0.0, -moment_per_slope * k * beta.sin()),
                ));
            }
        }
        let excitation = ExcitationCoefficients::new(frequencies, headings, force).unwrap();
        let grid = WaveGrid::new(8.0, 200).unwrap();
        let sea = grid.sample(&Jonswap::new(1.0, 4.0, 3.3).unwrap());
        for crests in [
            Crests::Long,
            Crests::Short(CosineSpreading::new(2.0).unwrap()),
        ] {
            for heading_deg in [10.0_f64, 45.0, 90.0, 135.0, 170.0] {
                let heading = heading_deg.to_radians();
                let total =
                    |inputs: Vec<f64>| inputs.iter().zip(&sea).map(|(a, b)| a * b).sum::<f64>();
                let slope = total(
                    grid.inputs(heading, crests, None, moment_per_slope)
                        .unwrap(),
                );
                let hull = total(
                    grid.inputs(heading, crests, Some(&excitation), moment_per_slope)
                        .unwrap(),
                );
                assert!(
                    (hull / slope - 1.0).abs() < 2e-3,
                    "{crests:?} at {heading_deg}°: {hull} vs {slope}"
                );
            }
        }
    }
}
