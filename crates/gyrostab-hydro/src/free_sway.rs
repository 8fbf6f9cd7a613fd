//! The roll of a hull free to sway: the linear sway equation eliminated
//! frequency by frequency, leaving roll with an effective added inertia,
//! radiation damping and wave moment.
//!
//! A boundary-element database couples sway (2) and roll (4): rolling the
//! hull radiates a sway force (A24, B24) and swaying it a roll moment (A42,
//! B42), and a beam wave pushes it sideways (X2) as well as rolling it
//! (X4). Taking the roll–roll entries alone treats the hull as held in
//! sway, which a floating boat is not. With the reference point at the
//! centre of gravity (the rigid-body mass matrix diag(m, I44), no
//! rigid-body coupling) and no sway restoring, the linear equations at a
//! frequency ω in the e^{iωt} convention are
//!
//! ```text
//! Z22 η2 + Z24 η4 = X2,    Z42 η2 + (Z44 + C44) η4 = X4 + M_gyro,
//! Zij = −ω² (Mij + Aij(ω)) + iω Bij(ω),
//! ```
//!
//! and the first gives η2 = (X2 − Z24 η4) / Z22. Put into the second, roll
//! alone obeys the same equation with
//!
//! ```text
//! Z44,eff = Z44 − Z42 Z24 / Z22,     X4,eff = X4 − Z42 X2 / Z22,
//! ```
//!
//! that is ΔA44 = −Re(ΔZ)/ω² and ΔB44 = Im(ΔZ)/ω for ΔZ = −Z42 Z24 / Z22
//! (the elimination of a linear degree of freedom from the coupled linear
//! equations of motion, whose sway–roll–yaw block Faltinsen sets out in
//! *Sea Loads on Ships and Offshore Structures*, 1990, ch. 3). The sway
//! is linear (radiation and inertia only; its viscous drag is left out), so
//! the elimination holds in the time domain too with roll's nonlinear GZ
//! and the gyros: the effective coefficients are then those the roll
//! radiation memory is fitted to. At
//! zero and infinite frequency ΔA44 = −A42 A24 / (m + A22).

use nalgebra::{Complex, Matrix2, Vector2};

use crate::database::{
    ExcitationCoefficients, HydrodynamicDatabase, ROLL, RadiationCoefficients, SWAY,
};
use crate::error::{HydroError, Result};

impl HydrodynamicDatabase {
    /// The database of the hull free to sway, its mass `mass` (kg) at the
    /// reference point of the database, which must be the centre of
    /// gravity: the roll–roll added mass and damping (and their zero- and
    /// infinite-frequency limits) become the effective ones of the module
    /// documentation, the roll excitation at every heading X4,eff; the
    /// sway–roll entries become zero (their effect is now in the roll
    /// entries) and the sway–sway entries and sway excitation stay as they
    /// were. A database without sway (A22 = B22 = 0 everywhere) comes back
    /// unchanged apart from the zeroed coupling.
    ///
    /// ```
    /// use gyrostab_hydro::{HydrodynamicDatabase, RadiationCoefficients, ROLL, SWAY};
    /// use nalgebra::Matrix2;
    ///
    /// // One frequency's coupling: rolling radiates a sway force.
    /// let a = Matrix2::new(500.0, 120.0, 120.0, 900.0);
    /// let b = Matrix2::new(300.0, 60.0, 60.0, 200.0);
    /// let radiation = RadiationCoefficients::new(vec![2.0, 3.0], vec![a, a], vec![b, b])?;
    /// let held = HydrodynamicDatabase {
    ///     radiation,
    ///     excitation: None,
    ///     roll_stiffness: None,
    ///     density: 1025.0,
    ///     gravity: 9.81,
    /// };
    /// let free = held.free_to_sway(3000.0)?;
    /// // Free to sway, the hull rolls with less added inertia.
    /// assert!(free.radiation.added_mass()[0][(ROLL, ROLL)] < 900.0);
    /// assert_eq!(free.radiation.added_mass()[0][(ROLL, SWAY)], 0.0);
    /// # Ok::<(), gyrostab_hydro::HydroError>(())
    /// ```
    ///
    /// # Errors
    /// [`HydroError::OutOfRange`] for a mass that is not positive and
    /// finite; [`HydroError::Database`] where the sway impedance vanishes
    /// (m + A22 = 0 and B22 = 0) or an excitation frequency lies outside
    /// the radiation's computed band.
    pub fn free_to_sway(&self, mass: f64) -> Result<Self> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(HydroError::OutOfRange {
                field: "mass",
                value: mass,
                expected: "positive and finite, kg",
            });
        }
        let radiation = &self.radiation;
        let mut added_mass = Vec::with_capacity(radiation.frequencies().len());
        let mut damping = Vec::with_capacity(radiation.frequencies().len());
        for ((&omega, a), b) in radiation
            .frequencies()
            .iter()
            .zip(radiation.added_mass())
            .zip(radiation.damping())
        {
            let coupling = SwayCoupling::at(omega, mass, a, b)?;
            let change = coupling.roll_impedance_change();
            let (mut a, mut b) = (uncoupled(a), uncoupled(b));
            a[(ROLL, ROLL)] -= change.re / (omega * omega);
            b[(ROLL, ROLL)] += change.im / omega;
            added_mass.push(a);
            damping.push(b);
        }
        let mut free =
            RadiationCoefficients::new(radiation.frequencies().to_vec(), added_mass, damping)?;
        for (limit, with) in [
            (
                radiation.added_mass_zero(),
                RadiationCoefficients::with_added_mass_zero
                    as fn(RadiationCoefficients, Matrix2<f64>) -> Result<RadiationCoefficients>,
            ),
            (
                radiation.added_mass_infinite(),
                RadiationCoefficients::with_added_mass_infinite,
            ),
        ] {
            if let Some(a) = limit {
                free = with(free, limit_added_mass(mass, &a)?)?;
            }
        }
        let excitation = match &self.excitation {
            None => None,
            Some(excitation) => Some(free_excitation(radiation, excitation, mass)?),
        };
        Ok(Self {
            radiation: free,
            excitation,
            roll_stiffness: self.roll_stiffness,
            density: self.density,
            gravity: self.gravity,
        })
    }
}

/// The sway–roll impedances of one frequency.
struct SwayCoupling {
    /// Z22, the sway impedance, N/m.
    sway: Complex<f64>,
    /// Z42, the roll moment per metre of sway, N.
    roll_by_sway: Complex<f64>,
    /// Z24, the sway force per radian of roll, N/rad.
    sway_by_roll: Complex<f64>,
}

impl SwayCoupling {
    fn at(omega: f64, mass: f64, a: &Matrix2<f64>, b: &Matrix2<f64>) -> Result<Self> {
        let impedance = |i: usize, j: usize, rigid: f64| {
            Complex::new(-omega * omega * (rigid + a[(i, j)]), omega * b[(i, j)])
        };
        let sway = impedance(SWAY, SWAY, mass);
        let size = sway.norm();
        if size.is_nan() || size <= 0.0 || size.is_infinite() {
            return Err(HydroError::Database {
                message: format!(
                    "the sway impedance vanishes at {omega} rad/s (m + A22 = {}, B22 = {}): the sway cannot be eliminated",
                    mass + a[(SWAY, SWAY)],
                    b[(SWAY, SWAY)]
                ),
            });
        }
        Ok(Self {
            sway,
            roll_by_sway: impedance(ROLL, SWAY, 0.0),
            sway_by_roll: impedance(SWAY, ROLL, 0.0),
        })
    }

    /// ΔZ44 = −Z42 Z24 / Z22.
    fn roll_impedance_change(&self) -> Complex<f64> {
        -self.roll_by_sway * self.sway_by_roll / self.sway
    }

    /// X4,eff = X4 − Z42 X2 / Z22.
    fn roll_excitation(&self, force: &Vector2<Complex<f64>>) -> Complex<f64> {
        force[ROLL] - self.roll_by_sway * force[SWAY] / self.sway
    }
}

/// The matrix with its sway–roll entries zeroed.
fn uncoupled(matrix: &Matrix2<f64>) -> Matrix2<f64> {
    let mut matrix = *matrix;
    matrix[(ROLL, SWAY)] = 0.0;
    matrix[(SWAY, ROLL)] = 0.0;
    matrix
}

/// A zero- or infinite-frequency added mass free to sway: there ΔZ/(−ω²)
/// tends to A42 A24 / (m + A22) (the damping's terms vanish against the
/// inertia's at both ends).
fn limit_added_mass(mass: f64, a: &Matrix2<f64>) -> Result<Matrix2<f64>> {
    let sway = mass + a[(SWAY, SWAY)];
    if sway.is_nan() || sway <= 0.0 {
        return Err(HydroError::Database {
            message: format!(
                "m + A22 = {sway} kg at a frequency limit: the sway cannot be eliminated"
            ),
        });
    }
    let mut free = uncoupled(a);
    free[(ROLL, ROLL)] -= a[(ROLL, SWAY)] * a[(SWAY, ROLL)] / sway;
    Ok(free)
}

/// The excitation free to sway, at the excitation's own frequencies (the
/// radiation interpolated there).
fn free_excitation(
    radiation: &RadiationCoefficients,
    excitation: &ExcitationCoefficients,
    mass: f64,
) -> Result<ExcitationCoefficients> {
    let couplings = excitation
        .frequencies()
        .iter()
        .map(|&omega| {
            let in_band = |error: HydroError| HydroError::Database {
                message: format!(
                    "the excitation's frequency {omega} rad/s is outside the radiation's band ({error}): the sway cannot be eliminated there"
                ),
            };
            let a = radiation.added_mass_at(omega).map_err(in_band)?;
            let b = radiation.damping_at(omega).map_err(in_band)?;
            SwayCoupling::at(omega, mass, &a, &b)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut force = Vec::with_capacity(excitation.headings().len() * couplings.len());
    for heading in 0..excitation.headings().len() {
        for (frequency, coupling) in couplings.iter().enumerate() {
            let value = excitation.value(heading, frequency);
            force.push(Vector2::new(value[SWAY], coupling.roll_excitation(&value)));
        }
    }
    ExcitationCoefficients::new(
        excitation.frequencies().to_vec(),
        excitation.headings().to_vec(),
        force,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    /// The built-in boat's displacement, kg.
    fn boat_mass() -> f64 {
        presets::jh750_bem_stand_in().displacement_mass()
    }

    #[test]
    fn the_eliminated_roll_meets_the_coupled_two_by_two_solution() {
        // Independent path: the coupled sway–roll RAO solved as a 2 × 2
        // complex system, against the free-to-sway database's roll alone.
        let held = presets::jh750_hydrodynamics().database().clone();
        let mass = boat_mass();
        let inertia = presets::jh750_bem_stand_in().roll_inertia();
        let stiffness = held.roll_stiffness.unwrap();
        let free = held.free_to_sway(mass).unwrap();
        let excitation = held.excitation.as_ref().unwrap();
        let beam = std::f64::consts::FRAC_PI_2;
        let mut worst: f64 = 0.0;
        for &omega in excitation.frequencies().iter().step_by(3) {
            let a = held.radiation.added_mass_at(omega).unwrap();
            let b = held.radiation.damping_at(omega).unwrap();
            let rigid = Matrix2::new(mass, 0.0, 0.0, inertia);
            let restoring = Matrix2::new(0.0, 0.0, 0.0, stiffness);
            let system = (rigid + a).map(|m| Complex::new(-omega * omega * m, 0.0))
                + b.map(|d| Complex::new(0.0, omega * d))
                + restoring.map(Complex::from);
            let coupled = system
                .lu()
                .solve(&excitation.at(omega, beam).unwrap())
                .unwrap()[ROLL];
            let a44 = free.radiation.added_mass_at(omega).unwrap()[(ROLL, ROLL)];
            let b44 = free.radiation.damping_at(omega).unwrap()[(ROLL, ROLL)];
            let x4 = free
                .excitation
                .as_ref()
                .unwrap()
                .roll_at(omega, beam)
                .unwrap();
            let alone = x4 / Complex::new(stiffness - omega * omega * (inertia + a44), omega * b44);
            worst = worst.max((alone - coupled).norm() / coupled.norm());
        }
        assert!(worst < 1e-10, "worst relative difference {worst}");
    }

    #[test]
    fn the_hull_free_to_sway_radiates_no_energy_from_nothing() {
        // The eliminated sway is a passive subsystem: the effective roll
        // damping stays non-negative. Its added inertia at infinite
        // frequency drops by A24² / (m + A22).
        let held = presets::jh750_hydrodynamics().database().clone();
        let mass = boat_mass();
        let free = held.free_to_sway(mass).unwrap();
        for (omega, b) in free
            .radiation
            .frequencies()
            .iter()
            .zip(free.radiation.damping())
        {
            assert!(
                b[(ROLL, ROLL)] >= 0.0,
                "B44,eff({omega}) = {}",
                b[(ROLL, ROLL)]
            );
        }
        let a = held.radiation.added_mass_infinite().unwrap();
        let expected =
            a[(ROLL, ROLL)] - a[(ROLL, SWAY)] * a[(SWAY, ROLL)] / (mass + a[(SWAY, SWAY)]);
        let got = free.radiation.added_mass_infinite().unwrap()[(ROLL, ROLL)];
        assert!((got - expected).abs() <= 1e-9 * expected.abs());
        assert!(got < a[(ROLL, ROLL)]);
    }

    #[test]
    fn the_built_in_boat_free_to_sway_keeps_a_positive_roll_damping() {
        // The memory fitted to the free hull's coefficients (order 4,
        // within 1 %) is not passive: its K̂(ω) dips to about −2.5 N m s/rad
        // near 0.7 rad/s, where the data are near zero, 0.2 % of its peak.
        // With the vessel's viscous damping the roll damping stays positive
        // at every frequency, so the hull takes no energy from nothing.
        let vessel = presets::jh750_bem_free_sway_stand_in();
        let hydrodynamics = vessel.hydrodynamics().unwrap();
        let fit = hydrodynamics.fit().unwrap();
        assert!(fit.error < 0.02, "fit error {}", fit.error);
        let memory = hydrodynamics.memory().unwrap();
        let peak = (1..=600)
            .map(|k| memory.damping(0.01 * f64::from(k)))
            .fold(0.0, f64::max);
        let viscous = vessel.damping().linear();
        for k in 0..1000 {
            let omega =
                (1e-3_f64.ln() + (1e3_f64.ln() - 1e-3_f64.ln()) * f64::from(k) / 999.0).exp();
            let radiation = memory.damping(omega);
            assert!(
                radiation > -0.01 * peak,
                "K̂({omega}) = {radiation}, peak {peak}"
            );
            assert!(
                radiation + viscous > 0.0,
                "ω = {omega}: {radiation} + {viscous}"
            );
        }
    }

    #[test]
    fn without_coupling_nothing_changes() {
        let mut held = presets::jh750_hydrodynamics().database().clone();
        let zero = |m: &Matrix2<f64>| uncoupled(m);
        held.radiation = RadiationCoefficients::new(
            held.radiation.frequencies().to_vec(),
            held.radiation.added_mass().iter().map(zero).collect(),
            held.radiation.damping().iter().map(zero).collect(),
        )
        .unwrap();
        // With A42 = B42 = 0, only the sway excitation could still reach
        // roll, through Z42: it cannot.
        let free = held.free_to_sway(boat_mass()).unwrap();
        assert_eq!(free.radiation.added_mass(), held.radiation.added_mass());
        assert_eq!(free.radiation.damping(), held.radiation.damping());
        assert_eq!(free.excitation, held.excitation);
    }

    #[test]
    fn a_bad_mass_is_refused_by_name() {
        let held = presets::jh750_hydrodynamics().database().clone();
        for mass in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let error = held.free_to_sway(mass).unwrap_err();
            assert!(error.to_string().contains("mass"), "{error}");
        }
    }
}
