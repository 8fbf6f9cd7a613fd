//! The operability analysis: for every cell of the climate, heading and
//! speed of the profile, the roll statistics gyros off and on, whether
//! each criterion holds, and the weighted share of time all hold.

use gyrostab_gyro::{DoubleGyro, GyroUnit};
use gyrostab_hydro::{ExcitationCoefficients, RollModel, Vessel};
use gyrostab_sea::{CosineSpreading, GRAVITY};
use gyrostab_sim::frequency::CUTOFF_SLACK;
use gyrostab_sim::frequency::LinearisedSystem;

use crate::climate::{Cell, ScatterDiagram, SpectrumFamily};
use crate::criteria::{Criterion, Quantity};
use crate::error::{OperabilityError, Result};
use crate::profile::OperationalProfile;
use crate::response::{Crests, DEFAULT_PANELS, Moments, ResponseTable, WaveGrid};

/// Default slope cut-off, rad/s: the same as the project's time-domain
/// wave synthesis elsewhere (the wave-slope variance grows as ln ω_c, so it
/// is always explicit).
pub const DEFAULT_CUTOFF: f64 = 8.0;

/// The moments at unit Hs of one period column, gyros off and on,
/// `[heading][speed]`.
type UnitMoments = Vec<Vec<(Moments, Moments)>>;

/// The significant height at which each period column's response is
/// computed once, m: low enough that no spectrum refuses it as too steep.
const REFERENCE_HS: f64 = 0.01;

/// Unchecked settings of an [`Operability`] analysis.
#[derive(Debug, Clone, Default)]
pub struct OperabilityBuilder {
    roll: Option<RollModel>,
    excitation: Option<ExcitationCoefficients>,
    units: Vec<GyroUnit>,
    climate: Option<ScatterDiagram>,
    profile: Option<OperationalProfile>,
    criteria: Vec<Criterion>,
    family: Option<SpectrumFamily>,
    crests: Crests,
    cutoff: Option<f64>,
    panels: Option<usize>,
}

impl OperabilityBuilder {
    /// The vessel: its roll model, and its excitation database when it has
    /// one (the wave moment then comes from X₄₄(ω, β), see
    /// [`WaveGrid::inputs`](crate::WaveGrid::inputs); [`OperabilityBuilder::slope_model`] keeps the
    /// slope model).
    pub fn vessel(mut self, vessel: &Vessel) -> Self {
        self.roll = Some(vessel.roll_model());
        self.excitation = vessel
            .hydrodynamics()
            .and_then(|hydrodynamics| hydrodynamics.excitation())
            .cloned();
        self
    }

    /// The roll model alone (the slope model's wave moment).
    pub fn roll_model(mut self, roll: RollModel) -> Self {
        self.roll = Some(roll);
        self.excitation = None;
        self
    }

    /// The wave moment by the slope model Δ·GM·r·α even for a vessel with
    /// an excitation database (whose excitation is used otherwise).
    pub fn slope_model(mut self) -> Self {
        self.excitation = None;
        self
    }

    /// Adds a gyro unit.
    pub fn unit(mut self, unit: GyroUnit) -> Self {
        self.units.push(unit);
        self
    }

    /// Adds both units of a counter-rotating pair.
    pub fn double_gyro(self, pair: DoubleGyro) -> Self {
        let [first, second] = pair.into_units();
        self.unit(first).unit(second)
    }

    /// The gyro units (replacing any given).
    pub fn units(mut self, units: Vec<GyroUnit>) -> Self {
        self.units = units;
        self
    }

    /// The wave climate.
    pub fn climate(mut self, climate: ScatterDiagram) -> Self {
        self.climate = Some(climate);
        self
    }

    /// The operational profile.
    pub fn profile(mut self, profile: OperationalProfile) -> Self {
        self.profile = Some(profile);
        self
    }

    /// Adds a criterion.
    pub fn criterion(mut self, criterion: Criterion) -> Self {
        self.criteria.push(criterion);
        self
    }

    /// The criteria (replacing any given).
    pub fn criteria(mut self, criteria: Vec<Criterion>) -> Self {
        self.criteria = criteria;
        self
    }

    /// The spectrum of each cell (default Bretschneider).
    pub fn spectrum(mut self, family: SpectrumFamily) -> Self {
        self.family = Some(family);
        self
    }

    /// Short-crested seas of this spreading (default long-crested).
    pub fn spreading(mut self, spreading: CosineSpreading) -> Self {
        self.crests = Crests::Short(spreading);
        self
    }

    /// Long- or short-crested.
    pub fn crests(mut self, crests: Crests) -> Self {
        self.crests = crests;
        self
    }

    /// The wave-slope cut-off, rad/s (default [`DEFAULT_CUTOFF`]).
    pub fn cutoff(mut self, cutoff: f64) -> Self {
        self.cutoff = Some(cutoff);
        self
    }

    /// Quadrature panels (default [`DEFAULT_PANELS`]).
    pub fn panels(mut self, panels: usize) -> Self {
        self.panels = Some(panels);
        self
    }

    /// Checks the settings and linearises the vessel with and without its
    /// units.
    ///
    /// # Errors
    /// [`OperabilityError::Missing`] for no vessel, climate or profile;
    /// [`OperabilityError::Empty`] for no criteria;
    /// [`OperabilityError::NonlinearDamping`] for quadratic or cubic roll
    /// damping or a quadratic precession damper (each cell's response is
    /// scaled from one solve per period, which needs a linear system);
    /// [`OperabilityError::Sim`] if the linearised system is refused or a
    /// mode does not decay; [`OperabilityError::InvalidSetting`] for the
    /// cut-off, panels or a JONSWAP γ out of range.
    pub fn build(self) -> Result<Operability> {
        let roll = self.roll.ok_or(OperabilityError::Missing("vessel"))?;
        let climate = self.climate.ok_or(OperabilityError::Missing("climate"))?;
        let profile = self.profile.ok_or(OperabilityError::Missing("profile"))?;
        if self.criteria.is_empty() {
            return Err(OperabilityError::Empty("criteria"));
        }
        let damping = roll.damping();
        if damping.quadratic() != 0.0 {
            return Err(OperabilityError::NonlinearDamping(
                "the vessel's quadratic roll damping",
            ));
        }
        if damping.cubic() != 0.0 {
            return Err(OperabilityError::NonlinearDamping(
                "the vessel's cubic roll damping",
            ));
        }
        if self.units.iter().any(|u| u.quadratic_damping() != 0.0) {
            return Err(OperabilityError::NonlinearDamping(
                "a unit's quadratic precession damper",
            ));
        }
        let family = self.family.unwrap_or(SpectrumFamily::Bretschneider);
        if let SpectrumFamily::Jonswap { gamma } = family {
            crate::error::within(
                "gamma",
                gamma,
                1.0,
                20.0,
                "a JONSWAP peak enhancement in [1, 20]",
            )?;
        }
        let cutoff = match (&self.excitation, self.cutoff) {
            (Some(excitation), cutoff) => {
                check_database(excitation, cutoff, &profile, self.crests)?
            }
            (None, cutoff) => cutoff.unwrap_or(DEFAULT_CUTOFF),
        };
        let grid = WaveGrid::new(cutoff, self.panels.unwrap_or(DEFAULT_PANELS))?;
        let off = LinearisedSystem::without_gyros(&roll)?;
        let on = LinearisedSystem::new(&roll, &self.units)?;
        off.check_stationary()?;
        on.check_stationary()?;
        Ok(Operability {
            roll,
            excitation: self.excitation,
            units: self.units,
            climate,
            profile,
            criteria: self.criteria,
            family,
            crests: self.crests,
            grid,
            off,
            on,
        })
    }
}

/// The cut-off for a vessel with an excitation database: the one given, at
/// most the database's highest frequency, or by default the lower of that
/// and [`DEFAULT_CUTOFF`]; and the database's headings must cover the
/// profile's (all of 0–π for a short-crested sea).
fn check_database(
    excitation: &ExcitationCoefficients,
    cutoff: Option<f64>,
    profile: &OperationalProfile,
    crests: Crests,
) -> Result<f64> {
    let frequencies = excitation.frequencies();
    let highest = frequencies[frequencies.len() - 1];
    let cutoff = cutoff.unwrap_or(DEFAULT_CUTOFF.min(highest));
    if cutoff > highest * (1.0 + CUTOFF_SLACK) {
        return Err(OperabilityError::InvalidSetting {
            name: "cutoff".into(),
            value: cutoff,
            expected: "at most the vessel's hydrodynamic database's highest frequency \
                       (its excitation is not known above it)",
        });
    }
    let headings = excitation.headings();
    let (first, last) = (headings[0], headings[headings.len() - 1]);
    let slack = 1e-9;
    let covered = |beta: f64| beta >= first - slack && beta <= last + slack;
    match crests {
        Crests::Short(_) if !(covered(0.0) && covered(std::f64::consts::PI)) => {
            return Err(OperabilityError::InvalidSetting {
                name: "spreading".into(),
                value: last.to_degrees(),
                expected: "a database with headings from 0 to 180 deg for a short-crested \
                           sea (the value is its last heading, deg)",
            });
        }
        _ => {}
    }
    for (index, heading) in profile.headings().iter().enumerate() {
        if !covered(heading.angle) {
            return Err(OperabilityError::InvalidSetting {
                name: format!("headings[{index}]"),
                value: heading.angle.to_degrees(),
                expected: "a heading (deg) within the vessel's hydrodynamic database's headings",
            });
        }
    }
    Ok(cutoff)
}

/// The operability of a vessel with and without its gyros over a wave
/// climate and an operational profile.
///
/// ```
/// use gyrostab_operability::{Operability, OperationalProfile, PeriodKind, ScatterDiagram, criteria};
///
/// // The 7.5 m stand-in in beam seas, one sea of Hs 0.5 m and Tz 2.5 s,
/// // limited to 4 deg RMS roll (NORDFORSK 1987, fast small craft).
/// let analysis = Operability::builder()
///     .vessel(&gyrostab_hydro::presets::jh750_linear_stand_in())
///     .double_gyro(gyrostab_gyro::presets::jh750_stand_in_pair())
///     .climate(ScatterDiagram::single_cell(0.5, 2.5, PeriodKind::ZeroCrossing)?)
///     .profile(OperationalProfile::from_degrees(&[(90.0, 1.0)], &[(0.0, 1.0)])?)
///     .criterion(criteria::nordforsk_fast_small_craft_roll())
///     .build()?;
/// let result = analysis.frequency_domain()?;
/// let case = &result.cases[0];
/// // Gyros off the boat rolls past the limit in this short sea; on, within it.
/// assert!(case.off.roll_std > 4f64.to_radians() && case.on.roll_std < 4f64.to_radians());
/// assert_eq!((result.overall.off, result.overall.on), (0.0, 1.0));
/// # Ok::<(), gyrostab_operability::OperabilityError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Operability {
    roll: RollModel,
    excitation: Option<ExcitationCoefficients>,
    units: Vec<GyroUnit>,
    climate: ScatterDiagram,
    profile: OperationalProfile,
    criteria: Vec<Criterion>,
    family: SpectrumFamily,
    crests: Crests,
    grid: WaveGrid,
    off: LinearisedSystem,
    on: LinearisedSystem,
}

/// Statistics and verdicts of one case, gyros off or on.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CaseValues {
    /// σ_φ, rad.
    pub roll_std: f64,
    /// σ_φ', rad/s.
    pub roll_rate_std: f64,
    /// σ_φ'', rad/s².
    pub roll_acceleration_std: f64,
    /// The largest σ_β over the units, rad (0 gyros off).
    pub precession_std: f64,
    /// Each criterion's value, SI, in the order of the criteria.
    pub values: Vec<f64>,
    /// Whether each criterion holds.
    pub holds: Vec<bool>,
    /// Whether every criterion holds.
    pub operable: bool,
}

/// One cell of the climate at one heading and speed.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Case {
    /// The cell.
    pub cell: Cell,
    /// Heading index in the profile.
    pub heading: usize,
    /// Speed index in the profile.
    pub speed: usize,
    /// Share of the time of this case (cell probability × profile share).
    pub share: f64,
    /// Gyros off.
    pub off: CaseValues,
    /// Gyros on.
    pub on: CaseValues,
}

/// A pair of shares, gyros off and on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct OffOn {
    /// Gyros off.
    pub off: f64,
    /// Gyros on.
    pub on: f64,
}

/// The limiting significant wave height of one heading, speed and period:
/// the highest Hs at which every criterion holds (the response is linear
/// in Hs, so each criterion gives its own limit in closed form).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct LimitingHeight {
    /// Heading index.
    pub heading: usize,
    /// Speed index.
    pub speed: usize,
    /// Period (the climate's kind), s.
    pub period: f64,
    /// Limiting Hs gyros off and on, m (∞ where nothing limits).
    pub hs: OffOn,
    /// Index of the criterion that sets the limit, off and on.
    pub limiting_criterion: (usize, usize),
}

/// The frequency-domain analysis of the whole table.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct OperabilityResult {
    /// The weighted share of time every criterion holds.
    pub overall: OffOn,
    /// Operability at each heading and speed, `[heading][speed]`, over the
    /// climate.
    pub by_heading_speed: Vec<Vec<OffOn>>,
    /// Operability at each heading, over the climate and the speeds.
    pub by_heading: Vec<OffOn>,
    /// Limiting Hs per heading, speed and period.
    pub limiting: Vec<LimitingHeight>,
    /// Every case.
    pub cases: Vec<Case>,
}

impl Operability {
    /// Settings with their defaults.
    pub fn builder() -> OperabilityBuilder {
        OperabilityBuilder::default()
    }

    /// The climate.
    pub fn climate(&self) -> &ScatterDiagram {
        &self.climate
    }

    /// The profile.
    pub fn profile(&self) -> &OperationalProfile {
        &self.profile
    }

    /// The criteria.
    pub fn criteria(&self) -> &[Criterion] {
        &self.criteria
    }

    /// The gyro units.
    pub fn units(&self) -> &[GyroUnit] {
        &self.units
    }

    /// The roll model.
    pub fn roll_model(&self) -> &RollModel {
        &self.roll
    }

    /// The vessel's excitation database, when the wave moment comes from
    /// it.
    pub fn excitation(&self) -> Option<&ExcitationCoefficients> {
        self.excitation.as_ref()
    }

    /// The spectrum family.
    pub fn spectrum_family(&self) -> SpectrumFamily {
        self.family
    }

    /// Long- or short-crested.
    pub fn crests(&self) -> Crests {
        self.crests
    }

    /// The slope cut-off, rad/s.
    pub fn cutoff(&self) -> f64 {
        self.grid.cutoff()
    }

    /// The same analysis with other gyro units.
    ///
    /// # Errors
    /// As [`OperabilityBuilder::build`].
    pub fn with_units(&self, units: Vec<GyroUnit>) -> Result<Self> {
        if units.iter().any(|u| u.quadratic_damping() != 0.0) {
            return Err(OperabilityError::NonlinearDamping(
                "a unit's quadratic precession damper",
            ));
        }
        let on = LinearisedSystem::new(&self.roll, &units)?;
        on.check_stationary()?;
        Ok(Self {
            units,
            on,
            ..self.clone()
        })
    }

    /// The moments of a case at unit significant wave height, gyros off and
    /// on, for each period column of the climate: `[column][heading][speed]`.
    /// A database's excitation is interpolated in frequency once for all
    /// headings ([`WaveGrid::excitation_at_nodes`]).
    fn unit_moments(&self) -> Result<Vec<UnitMoments>> {
        let at_nodes = self
            .excitation
            .as_ref()
            .map(|excitation| self.grid.excitation_at_nodes(excitation))
            .transpose()?;
        let moment_per_slope = self.off.wave_moment_per_slope();
        self.unit_moments_from(|heading| {
            self.grid
                .inputs_from_nodes(heading, self.crests, at_nodes.as_ref(), moment_per_slope)
        })
    }

    /// [`Self::unit_moments`] with the wave input of each heading (rad)
    /// from `inputs`.
    fn unit_moments_from(
        &self,
        inputs: impl Fn(f64) -> Result<Vec<f64>>,
    ) -> Result<Vec<UnitMoments>> {
        let headings = self.profile.headings();
        let speeds = self.profile.speeds();
        let mut tables = Vec::with_capacity(headings.len() * speeds.len());
        for heading in headings {
            let inputs = inputs(heading.angle)?;
            for speed in speeds {
                tables.push((
                    ResponseTable::new(&self.off, &self.grid, speed.speed, heading.angle, &inputs),
                    ResponseTable::new(&self.on, &self.grid, speed.speed, heading.angle, &inputs),
                ));
            }
        }
        let kind = self.climate.period_kind();
        self.climate
            .periods()
            .iter()
            .map(|&period| {
                // At a height low enough never to be refused as too steep
                // (every moment then scales with (Hs / REFERENCE_HS)²).
                let spectrum = self.family.spectrum(REFERENCE_HS, period, kind)?;
                let sea = self.grid.sample(spectrum.as_ref());
                Ok((0..headings.len())
                    .map(|h| {
                        (0..speeds.len())
                            .map(|s| {
                                let (off, on) = &tables[h * speeds.len() + s];
                                let scale = 1.0 / REFERENCE_HS;
                                (
                                    off.moments(&sea).scaled(scale),
                                    on.moments(&sea).scaled(scale),
                                )
                            })
                            .collect()
                    })
                    .collect())
            })
            .collect()
    }

    /// The value of `criterion` for moments `moments` of a system with
    /// `units` (none gyros off).
    fn value(&self, criterion: &Criterion, moments: &Moments, units: &[GyroUnit]) -> f64 {
        let [m0, m2, m4] = moments.roll;
        match criterion.quantity {
            Quantity::RollRms => m0.sqrt(),
            Quantity::RollSignificantAmplitude => 2.0 * m0.sqrt(),
            Quantity::RollAccelerationRms => m4.sqrt(),
            Quantity::LateralAccelerationRms { height } => {
                (GRAVITY * GRAVITY * m0 + 2.0 * GRAVITY * height * m2 + height * height * m4)
                    .max(0.0)
                    .sqrt()
            }
            Quantity::VerticalAccelerationRms { offset } => offset.abs() * m4.sqrt(),
            Quantity::PrecessionOnStops => units
                .iter()
                .zip(&moments.precession)
                .map(|(unit, m)| match unit.end_stops() {
                    Some(stops) if m[0] > 0.0 => {
                        libm::erfc(stops.max_angle() / (std::f64::consts::SQRT_2 * m[0].sqrt()))
                    }
                    _ => 0.0,
                })
                .fold(0.0, f64::max),
        }
    }

    fn case_values(&self, moments: &Moments, units: &[GyroUnit]) -> CaseValues {
        let values: Vec<f64> = self
            .criteria
            .iter()
            .map(|c| self.value(c, moments, units))
            .collect();
        let holds: Vec<bool> = values
            .iter()
            .zip(&self.criteria)
            .map(|(&v, c)| v <= c.limit)
            .collect();
        CaseValues {
            roll_std: moments.roll_std(),
            roll_rate_std: moments.roll_rate_std(),
            roll_acceleration_std: moments.roll_acceleration_std(),
            precession_std: moments
                .precession
                .iter()
                .map(|m| m[0].sqrt())
                .fold(0.0, f64::max),
            operable: holds.iter().all(|&h| h),
            values,
            holds,
        }
    }

    /// The highest Hs at which `criterion` holds, from its value at unit
    /// Hs: linear criteria scale with Hs; the share on the stops is
    /// erfc(β_max / (√2 Hs σ₁)), solved for Hs.
    fn limiting_height(&self, criterion: &Criterion, unit: &Moments, units: &[GyroUnit]) -> f64 {
        match criterion.quantity {
            Quantity::PrecessionOnStops => {
                // σ_β allowed: β_max / (√2 erfc⁻¹(share)).
                let root = inverse_erfc(criterion.limit);
                units
                    .iter()
                    .zip(&unit.precession)
                    .filter_map(|(u, m)| {
                        let stops = u.end_stops()?;
                        (m[0] > 0.0).then(|| {
                            stops.max_angle() / (std::f64::consts::SQRT_2 * root * m[0].sqrt())
                        })
                    })
                    .fold(f64::INFINITY, f64::min)
            }
            _ => {
                let value = self.value(criterion, unit, units);
                if value > 0.0 {
                    criterion.limit / value
                } else {
                    f64::INFINITY
                }
            }
        }
    }

    /// The frequency-domain analysis of every cell, heading and speed.
    ///
    /// # Errors
    /// [`OperabilityError::InvalidSetting`] naming the cell if its spectrum
    /// is refused (a sea too steep to exist, say).
    pub fn frequency_domain(&self) -> Result<OperabilityResult> {
        let kind = self.climate.period_kind();
        for cell in self.climate.cells() {
            if let Err(error) = self.family.spectrum(cell.hs, cell.period, kind) {
                return Err(OperabilityError::Cell {
                    hs: cell.hs,
                    period: cell.period,
                    kind: kind.symbol(),
                    reason: error.to_string(),
                });
            }
        }
        let unit = self.unit_moments()?;
        Ok(self.result_from(&unit))
    }

    /// The cases, operability and limiting heights from the moments at
    /// unit Hs.
    fn result_from(&self, unit: &[UnitMoments]) -> OperabilityResult {
        let headings = self.profile.headings().len();
        let speeds = self.profile.speeds().len();
        let mut cases = Vec::new();
        let mut by_heading_speed = vec![vec![OffOn { off: 0.0, on: 0.0 }; speeds]; headings];
        for cell in self.climate.cells() {
            for (h, row) in by_heading_speed.iter_mut().enumerate() {
                for (s, share) in row.iter_mut().enumerate() {
                    let (off_unit, on_unit) = &unit[cell.column][h][s];
                    let off = self.case_values(&off_unit.scaled(cell.hs), &[]);
                    let on = self.case_values(&on_unit.scaled(cell.hs), &self.units);
                    if off.operable {
                        share.off += cell.probability;
                    }
                    if on.operable {
                        share.on += cell.probability;
                    }
                    cases.push(Case {
                        cell,
                        heading: h,
                        speed: s,
                        share: cell.probability * self.profile.share(h, s),
                        off,
                        on,
                    });
                }
            }
        }
        let mut overall = OffOn { off: 0.0, on: 0.0 };
        let mut by_heading = vec![OffOn { off: 0.0, on: 0.0 }; headings];
        let speed_total: f64 = self.profile.speeds().iter().map(|s| s.weight).sum();
        for (h, row) in by_heading_speed.iter().enumerate() {
            for (s, value) in row.iter().enumerate() {
                let share = self.profile.share(h, s);
                overall.off += share * value.off;
                overall.on += share * value.on;
                let within = self.profile.speeds()[s].weight / speed_total;
                by_heading[h].off += within * value.off;
                by_heading[h].on += within * value.on;
            }
        }
        let mut limiting = Vec::new();
        for (column, &period) in self.climate.periods().iter().enumerate() {
            for (h, row) in unit[column].iter().enumerate() {
                for (s, (off_unit, on_unit)) in row.iter().enumerate() {
                    let least = |moments: &Moments, units: &[GyroUnit]| {
                        self.criteria
                            .iter()
                            .enumerate()
                            .map(|(i, c)| (self.limiting_height(c, moments, units), i))
                            .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
                    };
                    let (off_hs, off_index) = least(off_unit, &[]);
                    let (on_hs, on_index) = least(on_unit, &self.units);
                    limiting.push(LimitingHeight {
                        heading: h,
                        speed: s,
                        period,
                        hs: OffOn {
                            off: off_hs,
                            on: on_hs,
                        },
                        limiting_criterion: (off_index, on_index),
                    });
                }
            }
        }
        OperabilityResult {
            overall,
            by_heading_speed,
            by_heading,
            limiting,
            cases,
        }
    }
}

/// erfc⁻¹(y) for y in (0, 1], by bisection on erfc (decreasing): 200
/// halvings of [0, 27] reach the last bit.
fn inverse_erfc(y: f64) -> f64 {
    let (mut low, mut high) = (0.0_f64, 27.0_f64);
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if libm::erfc(middle) > y {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::climate::PeriodKind;
    use crate::criteria::{self, nordforsk_fast_small_craft_roll};
    use gyrostab_gyro::presets as gyros;
    use gyrostab_hydro::presets as vessels;

    fn analysis(climate: ScatterDiagram, criteria: Vec<Criterion>) -> Operability {
        Operability::builder()
            .vessel(&vessels::jh750_linear_stand_in())
            .double_gyro(gyros::jh750_stand_in_pair())
            .climate(climate)
            .profile(OperationalProfile::all_headings(&[0.0, 2.5, 5.0]).unwrap())
            .criteria(criteria)
            .spreading(CosineSpreading::new(10.0).unwrap())
            .build()
            .unwrap()
    }

    #[test]
    fn a_cell_too_steep_to_exist_is_refused_by_name() {
        let climate = ScatterDiagram::single_cell(6.0, 1.5, PeriodKind::ZeroCrossing).unwrap();
        let error = analysis(climate, vec![nordforsk_fast_small_craft_roll()])
            .frequency_domain()
            .unwrap_err()
            .to_string();
        assert!(error.contains("Hs 6 m, tz 1.5 s"), "{error}");
    }

    #[test]
    fn inverse_erfc_inverts() {
        for y in [1e-9, 0.001, 0.02, 0.5, 1.0] {
            assert!((libm::erfc(inverse_erfc(y)) / y - 1.0).abs() < 1e-9);
        }
    }

    /// Operability of a one-cell climate is that cell's verdict at every
    /// heading and speed, whichever way the verdicts fall.
    #[test]
    fn single_cell_operability_is_the_cells_verdict() {
        for (hs, tz) in [(0.3, 2.5), (1.0, 3.5), (2.5, 6.5), (0.5, 9.5)] {
            let climate = ScatterDiagram::single_cell(hs, tz, PeriodKind::ZeroCrossing).unwrap();
            let analysis = analysis(
                climate,
                vec![
                    nordforsk_fast_small_craft_roll(),
                    criteria::precession_on_stops(0.02).unwrap(),
                ],
            );
            let result = analysis.frequency_domain().unwrap();
            assert_eq!(result.cases.len(), 21);
            for case in &result.cases {
                let cell = &result.by_heading_speed[case.heading][case.speed];
                let verdict = |operable: bool| if operable { 1.0 } else { 0.0 };
                assert!((cell.off - verdict(case.off.operable)).abs() < 1e-12);
                assert!((cell.on - verdict(case.on.operable)).abs() < 1e-12);
            }
            let weighted = |pick: fn(&Case) -> bool| {
                result
                    .cases
                    .iter()
                    .filter(|c| pick(c))
                    .map(|c| c.share)
                    .sum::<f64>()
            };
            assert!((result.overall.off - weighted(|c| c.off.operable)).abs() < 1e-12);
            assert!((result.overall.on - weighted(|c| c.on.operable)).abs() < 1e-12);
        }
    }

    /// A criterion looser than any response met: 100 % operability, off
    /// and on, and every limiting Hs above the highest cell.
    #[test]
    fn loose_criterion_gives_full_operability() {
        let climate = ScatterDiagram::north_atlantic_bales_1983();
        let loose = Criterion::new("loose", Quantity::RollRms, 3.0, "test").unwrap();
        let result = analysis(climate, vec![loose]).frequency_domain().unwrap();
        assert!((result.overall.off - 1.0).abs() < 1e-12);
        assert!((result.overall.on - 1.0).abs() < 1e-12);
        assert!(
            result
                .limiting
                .iter()
                .all(|l| l.hs.off > 11.5 && l.hs.on > 11.5)
        );
    }

    /// With the hull database, the analysis (its excitation interpolated
    /// in frequency once, then blended between headings per direction)
    /// equals the same analysis on the direct bilinear interpolation at
    /// every node and direction, gyros off and on, long- and
    /// short-crested: the reordering changes nothing but round-off.
    #[test]
    fn tabulated_excitation_equals_the_direct_interpolation() {
        let text = "hs_m/tz_s,2.5,4.5,7.5\n0.5,1,1,0\n1.5,0,1,1\n";
        for crests in [
            Crests::Long,
            Crests::Short(CosineSpreading::new(4.0).unwrap()),
        ] {
            let analysis = Operability::builder()
                .vessel(&vessels::jh750_bem_stand_in())
                .double_gyro(gyros::jh750_stand_in_pair())
                .climate(ScatterDiagram::from_csv(text, "test.csv").unwrap())
                .profile(
                    OperationalProfile::from_degrees(
                        &[(0.0, 1.0), (75.0, 1.0), (140.0, 1.0)],
                        &[(0.0, 1.0), (4.0, 1.0)],
                    )
                    .unwrap(),
                )
                .criterion(nordforsk_fast_small_craft_roll())
                .criterion(criteria::precession_on_stops(0.02).unwrap())
                .crests(crests)
                .panels(150)
                .build()
                .unwrap();
            let excitation = analysis.excitation().unwrap();
            let moment_per_slope = analysis.off.wave_moment_per_slope();
            let direct = analysis
                .unit_moments_from(|heading| {
                    analysis
                        .grid
                        .inputs(heading, crests, Some(excitation), moment_per_slope)
                })
                .unwrap();
            let reference = analysis.result_from(&direct);
            let result = analysis.frequency_domain().unwrap();
            let close = |a: f64, b: f64| {
                (a.is_infinite() && b.is_infinite()) || (a - b).abs() <= 1e-12 * b.abs()
            };
            assert_eq!(result.cases.len(), reference.cases.len());
            let mut compared = 0;
            for (case, expected) in result.cases.iter().zip(&reference.cases) {
                for (values, expected) in [(&case.off, &expected.off), (&case.on, &expected.on)] {
                    assert!(values.roll_std > 0.0);
                    for (a, b) in [
                        (values.roll_std, expected.roll_std),
                        (values.roll_rate_std, expected.roll_rate_std),
                        (values.roll_acceleration_std, expected.roll_acceleration_std),
                        (values.precession_std, expected.precession_std),
                    ]
                    .into_iter()
                    .chain(
                        values
                            .values
                            .iter()
                            .copied()
                            .zip(expected.values.iter().copied()),
                    ) {
                        assert!(close(a, b), "{crests:?}: {a} vs {b}");
                        compared += 1;
                    }
                }
            }
            assert!(compared > 100);
            assert!(result.cases.iter().any(|c| c.on.precession_std > 0.0));
            for (l, e) in result.limiting.iter().zip(&reference.limiting) {
                assert!(close(l.hs.off, e.hs.off) && close(l.hs.on, e.hs.on));
            }
        }
    }

    /// The limiting Hs agrees with the cell verdicts: a cell passes exactly
    /// when its Hs is at most the limit of its column, heading and speed.
    #[test]
    fn limiting_height_agrees_with_verdicts() {
        let text = "hs_m/tz_s,2.5,3.5,5.5\n0.25,1,1,1\n0.75,1,1,1\n1.5,1,1,1\n3.0,0,1,1\n";
        let climate = ScatterDiagram::from_csv(text, "test.csv").unwrap();
        let result = analysis(
            climate,
            vec![
                nordforsk_fast_small_craft_roll(),
                criteria::precession_on_stops(0.02).unwrap(),
            ],
        )
        .frequency_domain()
        .unwrap();
        for case in &result.cases {
            let limit = result
                .limiting
                .iter()
                .find(|l| {
                    l.heading == case.heading
                        && l.speed == case.speed
                        && (l.period - case.cell.period).abs() < 1e-12
                })
                .unwrap();
            assert_eq!(
                case.off.operable,
                case.cell.hs <= limit.hs.off * (1.0 + 1e-12)
            );
            assert_eq!(
                case.on.operable,
                case.cell.hs <= limit.hs.on * (1.0 + 1e-12)
            );
        }
    }
}
