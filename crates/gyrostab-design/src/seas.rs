//! The seas a design is judged in: each a spectrum with a fixed seed and an
//! occurrence weight.

use std::sync::Arc;

use gyrostab_sea::Spectrum;
use gyrostab_sim::SharedSpectrum;

use crate::error::{DesignError, Result, positive};

/// One design sea: an elevation spectrum realised with a fixed seed (so
/// that every design meets the same waves), and how often it occurs.
///
/// ```
/// use gyrostab_design::DesignSea;
/// use gyrostab_sea::PiersonMoskowitz;
///
/// // Table 1's first North Atlantic sea: Hs 2.5 m, mean period 7 s.
/// let sea = DesignSea::new("north_atlantic_7s", PiersonMoskowitz::from_hs_t1(2.5, 7.0)?)
///     .weight(0.5)?
///     .seed(11);
/// assert_eq!(sea.name(), "north_atlantic_7s");
/// assert!(DesignSea::new("x", PiersonMoskowitz::from_hs_t1(2.5, 7.0)?).weight(-1.0).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone)]
pub struct DesignSea {
    name: String,
    spectrum: SharedSpectrum,
    weight: f64,
    seed: u64,
    components: usize,
    cutoff: f64,
}

impl std::fmt::Debug for DesignSea {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DesignSea")
            .field("name", &self.name)
            .field("weight", &self.weight)
            .field("seed", &self.seed)
            .field("components", &self.components)
            .field("cutoff", &self.cutoff)
            .finish_non_exhaustive()
    }
}

/// Wave components of a design sea's record unless set.
pub const DEFAULT_COMPONENTS: usize = 256;

/// Highest wave component frequency (and slope-spectrum cut-off) unless
/// set, rad/s.
pub const DEFAULT_CUTOFF: f64 = 8.0;

impl DesignSea {
    /// A sea of `spectrum`, weight 1, seed 1, [`DEFAULT_COMPONENTS`]
    /// components cut off at [`DEFAULT_CUTOFF`].
    pub fn new(name: impl Into<String>, spectrum: impl Spectrum + Send + Sync + 'static) -> Self {
        Self::shared(name, Arc::new(spectrum))
    }

    /// As [`DesignSea::new`], from a shared spectrum.
    pub fn shared(name: impl Into<String>, spectrum: SharedSpectrum) -> Self {
        Self {
            name: name.into(),
            spectrum,
            weight: 1.0,
            seed: 1,
            components: DEFAULT_COMPONENTS,
            cutoff: DEFAULT_CUTOFF,
        }
    }

    /// The occurrence weight (finite, positive; the weights of a problem's
    /// seas are normalised to sum to 1).
    ///
    /// # Errors
    /// [`DesignError::InvalidSetting`] naming `weight`.
    pub fn weight(mut self, weight: f64) -> Result<Self> {
        self.weight = positive("weight", weight)?;
        Ok(self)
    }

    /// The seed of the random phases.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Wave components and cut-off frequency (rad/s) of the record and of
    /// the slope spectrum.
    ///
    /// # Errors
    /// [`DesignError::InvalidSetting`] naming `components` or `cutoff`.
    pub fn resolution(mut self, components: usize, cutoff: f64) -> Result<Self> {
        if components == 0 {
            return Err(DesignError::InvalidSetting {
                field: "components",
                value: 0.0,
                expected: "at least 1",
            });
        }
        self.components = components;
        self.cutoff = positive("cutoff", cutoff)?;
        Ok(self)
    }

    /// The sea's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The elevation spectrum.
    pub fn spectrum(&self) -> &SharedSpectrum {
        &self.spectrum
    }

    /// The occurrence weight as given.
    pub fn occurrence_weight(&self) -> f64 {
        self.weight
    }

    /// The seed of the random phases.
    pub fn phase_seed(&self) -> u64 {
        self.seed
    }

    /// Wave components.
    pub fn components(&self) -> usize {
        self.components
    }

    /// Cut-off frequency, rad/s.
    pub fn cutoff(&self) -> f64 {
        self.cutoff
    }
}
