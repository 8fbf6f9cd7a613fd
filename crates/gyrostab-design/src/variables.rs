//! The decision variables: the rotor's six dimensions (the paper's eq. 41),
//! its spin rate and the precession damping, and which of them the
//! optimiser may move.

use gyrostab_bfo::Bounds;
use gyrostab_gyro::{RotorDimensions, rad_per_s_to_rpm};

use crate::error::{DesignError, Result};

/// One decision variable. Dimensions in m, rotor speed in rad/s, damping in
/// N m s/rad.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variable {
    /// D1, rim outer diameter.
    D1,
    /// D2, rim inner diameter.
    D2,
    /// D3, shaft diameter.
    D3,
    /// H1, rim axial length.
    H1,
    /// H2, shaft length.
    H2,
    /// H3, end-plate thickness.
    H3,
    /// Ω, rotor spin rate.
    RotorSpeed,
    /// C, linear precession damping of each unit.
    Damping,
}

impl Variable {
    /// Every variable, in the order of a design vector.
    pub const ALL: [Variable; 8] = [
        Variable::D1,
        Variable::D2,
        Variable::D3,
        Variable::H1,
        Variable::H2,
        Variable::H3,
        Variable::RotorSpeed,
        Variable::Damping,
    ];

    /// The variable's name in configuration files and reports.
    pub fn name(self) -> &'static str {
        match self {
            Variable::D1 => "d1",
            Variable::D2 => "d2",
            Variable::D3 => "d3",
            Variable::H1 => "h1",
            Variable::H2 => "h2",
            Variable::H3 => "h3",
            Variable::RotorSpeed => "rotor_speed",
            Variable::Damping => "damping",
        }
    }

    /// The SI unit it is held in.
    pub fn unit(self) -> &'static str {
        match self {
            Variable::RotorSpeed => "rad/s",
            Variable::Damping => "N m s/rad",
            _ => "m",
        }
    }

    fn index(self) -> usize {
        Variable::ALL
            .iter()
            .position(|&v| v == self)
            .expect("every variable is in ALL")
    }
}

/// The smallest gap kept between nested diameters (D3 < D2 < D1), as a
/// fraction of the outer one: the repair leaves it, the ordering
/// constraints ask for it.
pub(crate) const NESTING_GAP: f64 = 1e-3;

/// One stabiliser design: the geometry of each rotor, its spin rate and
/// each unit's precession damping. Everything else (mass, inertias, h0, J)
/// follows from these through [`crate::StabiliserProblem`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// The rotor's dimensions, m.
    pub dimensions: RotorDimensions,
    /// Rotor spin rate Ω, rad/s.
    pub spin_rate: f64,
    /// Linear precession damping C of each unit, N m s/rad.
    pub damping: f64,
}

impl Design {
    /// The value of one variable.
    pub fn value(&self, variable: Variable) -> f64 {
        let d = &self.dimensions;
        match variable {
            Variable::D1 => d.d1,
            Variable::D2 => d.d2,
            Variable::D3 => d.d3,
            Variable::H1 => d.h1,
            Variable::H2 => d.h2,
            Variable::H3 => d.h3,
            Variable::RotorSpeed => self.spin_rate,
            Variable::Damping => self.damping,
        }
    }

    /// Sets one variable.
    pub fn set(&mut self, variable: Variable, value: f64) {
        let d = &mut self.dimensions;
        match variable {
            Variable::D1 => d.d1 = value,
            Variable::D2 => d.d2 = value,
            Variable::D3 => d.d3 = value,
            Variable::H1 => d.h1 = value,
            Variable::H2 => d.h2 = value,
            Variable::H3 => d.h3 = value,
            Variable::RotorSpeed => self.spin_rate = value,
            Variable::Damping => self.damping = value,
        }
    }

    /// The rotor speed in rpm, for display.
    pub fn rotor_rpm(&self) -> f64 {
        rad_per_s_to_rpm(self.spin_rate)
    }

    /// The nearest design whose dimensions make a rotor (d3 < d2 < d1 with
    /// a 0.1 % gap, 2·h3 ≤ h1 ≤ h2): d2 and d3 pulled inside the diameters
    /// around them, the plates thinned to fit the rim, the shaft lengthened
    /// to the rim. A real rotor is returned unchanged.
    pub fn repaired(&self) -> Design {
        let mut d = self.dimensions;
        d.d2 = d.d2.min(d.d1 * (1.0 - NESTING_GAP));
        d.d3 = d.d3.min(d.d2 * (1.0 - NESTING_GAP));
        d.h3 = d.h3.min(0.5 * d.h1);
        d.h2 = d.h2.max(d.h1);
        Design {
            dimensions: d,
            ..*self
        }
    }
}

/// What the optimiser may do with one variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VariableRange {
    /// Held at this value.
    Fixed(f64),
    /// Free within `[lower, upper]`.
    Free {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
}

/// The search space: which variables are free, within which bounds, and
/// the values of the fixed ones. A design vector `x` holds only the free
/// variables, in the order of [`Variable::ALL`].
///
/// ```
/// use gyrostab_design::{Design, DesignSpace, Variable};
/// use gyrostab_gyro::RotorDimensions;
///
/// let reference = Design {
///     dimensions: RotorDimensions { d1: 0.4, d2: 0.3, d3: 0.05, h1: 0.1, h2: 0.15, h3: 0.02 },
///     spin_rate: 628.3,
///     damping: 60.0,
/// };
/// let space = DesignSpace::fixed_at(reference)
///     .free(Variable::Damping, 5.0, 80.0)
///     .free(Variable::RotorSpeed, 300.0, 700.0)
///     .build()?;
/// assert_eq!(space.dimension(), 2);
/// let design = space.decode(&[400.0, 20.0]); // rotor speed, then damping
/// assert!((design.damping - 20.0).abs() < 1e-15);
/// assert_eq!(design.dimensions, reference.dimensions);
/// assert_eq!(space.encode(&design), vec![400.0, 20.0]);
/// # Ok::<(), gyrostab_design::DesignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpace {
    ranges: [VariableRange; 8],
    free: Vec<Variable>,
    bounds: Bounds,
    template: Design,
}

/// Builds a [`DesignSpace`]; checked by [`DesignSpaceBuilder::build`].
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpaceBuilder {
    ranges: [VariableRange; 8],
}

impl DesignSpace {
    /// Every variable fixed at `design`'s value; free some with
    /// [`DesignSpaceBuilder::free`].
    pub fn fixed_at(design: Design) -> DesignSpaceBuilder {
        DesignSpaceBuilder {
            ranges: Variable::ALL.map(|v| VariableRange::Fixed(design.value(v))),
        }
    }

    /// The range of one variable.
    pub fn range(&self, variable: Variable) -> VariableRange {
        self.ranges[variable.index()]
    }

    /// The free variables, in design-vector order.
    pub fn free_variables(&self) -> &[Variable] {
        &self.free
    }

    /// The number of free variables.
    pub fn dimension(&self) -> usize {
        self.free.len()
    }

    /// The box of the free variables, for the optimiser.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The design of the free values `x` (in design-vector order) and the
    /// fixed values.
    ///
    /// # Panics
    /// If `x` does not hold one value per free variable (the optimiser
    /// always passes the right length).
    pub fn decode(&self, x: &[f64]) -> Design {
        assert_eq!(x.len(), self.free.len(), "one value per free variable");
        let mut design = self.template;
        for (&variable, &value) in self.free.iter().zip(x) {
            design.set(variable, value);
        }
        design
    }

    /// The free values of `design`, in design-vector order.
    pub fn encode(&self, design: &Design) -> Vec<f64> {
        self.free.iter().map(|&v| design.value(v)).collect()
    }

    /// `design` with each free value clamped into its bounds.
    pub fn clamp(&self, design: &Design) -> Design {
        let mut clamped = *design;
        for (k, &variable) in self.free.iter().enumerate() {
            let (lower, upper) = (self.bounds.lower()[k], self.bounds.upper()[k]);
            clamped.set(variable, design.value(variable).clamp(lower, upper));
        }
        clamped
    }

    /// Whether `design`'s free values lie in their bounds and its fixed
    /// values equal the fixed ones.
    pub fn contains(&self, design: &Design) -> bool {
        Variable::ALL.iter().all(|&v| match self.ranges[v.index()] {
            // A fixed value is copied, never computed: equal to the bit.
            VariableRange::Fixed(value) => design.value(v).to_bits() == value.to_bits(),
            VariableRange::Free { lower, upper } => (lower..=upper).contains(&design.value(v)),
        })
    }
}

impl DesignSpaceBuilder {
    /// Frees `variable` within `[lower, upper]` (SI units: m, rad/s,
    /// N m s/rad).
    pub fn free(mut self, variable: Variable, lower: f64, upper: f64) -> Self {
        self.ranges[variable.index()] = VariableRange::Free { lower, upper };
        self
    }

    /// Holds `variable` at `value`.
    pub fn fix(mut self, variable: Variable, value: f64) -> Self {
        self.ranges[variable.index()] = VariableRange::Fixed(value);
        self
    }

    /// Checks the ranges.
    ///
    /// # Errors
    /// [`DesignError::InvalidRange`] naming a variable whose range is not
    /// finite, not positive or not ordered, [`DesignError::InvalidSetting`]
    /// for a fixed value that is not finite and positive,
    /// [`DesignError::NothingFree`] if no variable is free.
    pub fn build(self) -> Result<DesignSpace> {
        let mut template = Design {
            dimensions: RotorDimensions {
                d1: 0.0,
                d2: 0.0,
                d3: 0.0,
                h1: 0.0,
                h2: 0.0,
                h3: 0.0,
            },
            spin_rate: 0.0,
            damping: 0.0,
        };
        let mut free = Vec::new();
        let (mut lower_corner, mut upper_corner) = (Vec::new(), Vec::new());
        for variable in Variable::ALL {
            match self.ranges[variable.index()] {
                VariableRange::Fixed(value) => {
                    if !(value.is_finite() && value > 0.0) {
                        return Err(DesignError::InvalidSetting {
                            field: variable.name(),
                            value,
                            expected: "finite and positive",
                        });
                    }
                    template.set(variable, value);
                }
                VariableRange::Free { lower, upper } => {
                    if !(lower.is_finite() && upper.is_finite() && lower > 0.0 && lower < upper) {
                        return Err(DesignError::InvalidRange {
                            variable: variable.name(),
                            lower,
                            upper,
                        });
                    }
                    // A free variable's template value is never read.
                    template.set(variable, lower);
                    free.push(variable);
                    lower_corner.push(lower);
                    upper_corner.push(upper);
                }
            }
        }
        if free.is_empty() {
            return Err(DesignError::NothingFree);
        }
        let bounds = Bounds::new(lower_corner, upper_corner)?;
        Ok(DesignSpace {
            ranges: self.ranges,
            free,
            bounds,
            template,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Design {
        Design {
            dimensions: RotorDimensions {
                d1: 0.4,
                d2: 0.3,
                d3: 0.05,
                h1: 0.1,
                h2: 0.15,
                h3: 0.02,
            },
            spin_rate: 600.0,
            damping: 50.0,
        }
    }

    #[test]
    fn decode_and_encode_are_inverse() {
        let space = DesignSpace::fixed_at(reference())
            .free(Variable::D1, 0.2, 0.6)
            .free(Variable::H3, 0.005, 0.04)
            .free(Variable::Damping, 1.0, 100.0)
            .build()
            .unwrap();
        assert_eq!(
            space.free_variables(),
            [Variable::D1, Variable::H3, Variable::Damping]
        );
        let x = [0.5, 0.03, 12.0];
        let design = space.decode(&x);
        assert_eq!(space.encode(&design), x);
        assert_eq!(design.dimensions.d2.to_bits(), 0.3f64.to_bits());
        assert!(space.contains(&design));
        assert!(space.contains(&reference()));
        let mut moved = reference();
        moved.dimensions.d2 = 0.31; // a fixed variable
        assert!(!space.contains(&moved));
        moved = reference();
        moved.damping = 101.0; // out of its range
        assert!(!space.contains(&moved));
    }

    #[test]
    fn bad_ranges_are_named() {
        let error = DesignSpace::fixed_at(reference())
            .free(Variable::Damping, 10.0, 5.0)
            .build()
            .unwrap_err();
        assert!(error.to_string().contains("damping"), "{error}");
        let error = DesignSpace::fixed_at(reference())
            .free(Variable::D1, f64::NAN, 1.0)
            .build()
            .unwrap_err();
        assert!(error.to_string().starts_with("d1"), "{error}");
        assert!(matches!(
            DesignSpace::fixed_at(reference()).build(),
            Err(DesignError::NothingFree)
        ));
        let error = DesignSpace::fixed_at(reference())
            .fix(Variable::H2, -1.0)
            .free(Variable::Damping, 1.0, 2.0)
            .build()
            .unwrap_err();
        assert!(error.to_string().starts_with("h2 = -1"), "{error}");
    }

    #[test]
    fn clamp_holds_free_values_in_their_bounds_and_leaves_fixed_ones() {
        let space = DesignSpace::fixed_at(reference())
            .free(Variable::D1, 0.2, 0.6)
            .free(Variable::Damping, 1.0, 100.0)
            .build()
            .unwrap();
        let mut design = reference();
        design.dimensions.d1 = 0.9;
        design.damping = -3.0;
        let clamped = space.clamp(&design);
        assert!(space.contains(&clamped));
        assert!((clamped.dimensions.d1 - 0.6).abs() < 1e-15);
        assert!((clamped.damping - 1.0).abs() < 1e-15);
        assert_eq!(
            clamped.dimensions.h2.to_bits(),
            design.dimensions.h2.to_bits()
        );
    }

    #[test]
    fn repair_leaves_a_rotor_alone_and_fixes_the_order() {
        let good = reference();
        assert_eq!(good.repaired(), good);
        let mut bad = reference();
        bad.dimensions.d2 = 0.5; // above d1
        bad.dimensions.h3 = 0.08; // plates thicker than the rim
        let fixed = bad.repaired();
        assert!(fixed.dimensions.d2 < fixed.dimensions.d1);
        assert!(2.0 * fixed.dimensions.h3 <= fixed.dimensions.h1);
        assert!(gyrostab_gyro::Rotor::new(fixed.dimensions, 7850.0).is_ok());
    }
}
