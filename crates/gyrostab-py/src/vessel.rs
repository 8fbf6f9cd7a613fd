//! Vessels (`gyrostab::hydro::Vessel`): particulars, presets, and a vessel
//! from a hull mesh and its loading (`gyrostab::hull`).

use gyrostab::hull::{BoxHull, Fluid, Hull as RustHull, Mesh, Point3, WigleyHull};
use gyrostab::hydro::{
    self, LoadedHull, LoadingCondition, RestoringLaw, Vessel as RustVessel, VesselBuilder,
};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::arg;
use crate::error::{at_most_one, bad_argument, to_py};

/// A float array handed to Python.
type Array<'py> = Bound<'py, PyArray1<f64>>;

/// The particulars a caller may set on a vessel builder, each optional (the
/// Rust default where not given).
#[derive(Default)]
struct Particulars {
    displacement_mass: Option<f64>,
    metacentric_height: Option<f64>,
    beam: Option<f64>,
    draft: Option<f64>,
    waterline_length: Option<f64>,
    roll_radius_of_gyration: Option<f64>,
    roll_inertia: Option<f64>,
    natural_roll_period: Option<f64>,
    added_inertia_fraction: Option<f64>,
    added_inertia: Option<f64>,
    damping_ratio: Option<f64>,
    linear_damping: Option<f64>,
    quadratic_damping: Option<f64>,
    cubic_damping: Option<f64>,
    metacentric_radius: Option<f64>,
    gz_polynomial: Option<(f64, f64)>,
    wave_slope_coefficient: Option<f64>,
    water_density: Option<f64>,
    gravity: Option<f64>,
    allow_unstable: Option<bool>,
}

impl Particulars {
    fn apply(&self, mut b: VesselBuilder) -> PyResult<VesselBuilder> {
        at_most_one(
            &[
                "roll_radius_of_gyration",
                "roll_inertia",
                "natural_roll_period",
            ],
            &[
                self.roll_radius_of_gyration.is_some(),
                self.roll_inertia.is_some(),
                self.natural_roll_period.is_some(),
            ],
        )?;
        at_most_one(
            &["added_inertia_fraction", "added_inertia"],
            &[
                self.added_inertia_fraction.is_some(),
                self.added_inertia.is_some(),
            ],
        )?;
        at_most_one(
            &["damping_ratio", "linear_damping"],
            &[self.damping_ratio.is_some(), self.linear_damping.is_some()],
        )?;
        at_most_one(
            &["metacentric_radius", "gz_polynomial"],
            &[
                self.metacentric_radius.is_some(),
                self.gz_polynomial.is_some(),
            ],
        )?;
        macro_rules! set {
            ($($field:ident),*) => {
                $(if let Some(value) = self.$field { b = b.$field(value); })*
            };
        }
        set!(
            displacement_mass,
            metacentric_height,
            beam,
            draft,
            waterline_length,
            roll_radius_of_gyration,
            roll_inertia,
            natural_roll_period,
            added_inertia_fraction,
            added_inertia,
            damping_ratio,
            linear_damping,
            quadratic_damping,
            cubic_damping,
            wave_slope_coefficient,
            water_density,
            gravity,
            allow_unstable
        );
        if let Some(bm) = self.metacentric_radius {
            b = b.restoring(RestoringLaw::WallSided {
                metacentric_radius: bm,
            });
        }
        if let Some((g3, g5)) = self.gz_polynomial {
            b = b.gz_polynomial(g3, g5);
        }
        Ok(b)
    }
}

/// A vessel's roll particulars (SI units): displacement, GM, main
/// dimensions, roll inertia, added inertia, damping, restoring law and the
/// wave slope coefficient.
///
/// Required: ``displacement_mass`` (kg), ``metacentric_height`` (m),
/// ``beam``, ``draft``, ``waterline_length`` (m) and one of
/// ``roll_radius_of_gyration`` (m), ``roll_inertia`` (kg m²) or
/// ``natural_roll_period`` (s). Optional, with the Rust defaults: added
/// inertia (``added_inertia_fraction`` of I44 or ``added_inertia`` kg m²;
/// default none), linear damping (``damping_ratio`` ζ or
/// ``linear_damping`` N m s/rad; default none), ``quadratic_damping``
/// B2 of B2|φ'|φ' (N m s²/rad², 0), ``cubic_damping`` B3 of B3 φ'³
/// (N m s³/rad³, 0), restoring (linear GZ = GM φ by default;
/// ``metacentric_radius`` BM for the wall-sided formula, or
/// ``gz_polynomial=(g3, g5)`` for GM φ + g3 φ³ + g5 φ⁵),
/// ``wave_slope_coefficient`` r (1), ``water_density`` (1025 kg/m³),
/// ``gravity`` (9.80665 m/s²), ``allow_unstable`` (False: GM ≤ 0 refused).
///
/// >>> import gyrostab as gs
/// >>> boat = gs.Vessel(displacement_mass=3000.0, metacentric_height=1.0, beam=2.5,
/// ...     draft=0.45, waterline_length=7.5, roll_radius_of_gyration=1.0,
/// ...     added_inertia_fraction=0.2, damping_ratio=0.05)
/// >>> round(boat.natural_period(), 2)
/// 2.2
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct Vessel {
    pub(crate) inner: RustVessel,
    name: Option<String>,
}

/// Names of the built-in vessels, with their constructors.
/// A built-in vessel by name.
type Preset = (&'static str, fn() -> RustVessel);

const VESSEL_PRESETS: [Preset; 6] = [
    ("jh750_stand_in", hydro::presets::jh750_stand_in),
    (
        "jh750_linear_stand_in",
        hydro::presets::jh750_linear_stand_in,
    ),
    ("jh750_bem_stand_in", hydro::presets::jh750_bem_stand_in),
    (
        "jh750_bem_free_sway_stand_in",
        hydro::presets::jh750_bem_free_sway_stand_in,
    ),
    ("townsend_shenoi_4m", hydro::presets::townsend_shenoi_4m),
    ("seebar", hydro::presets::seebar),
];

#[pymethods]
impl Vessel {
    #[new]
    #[pyo3(signature = (
        *, displacement_mass, metacentric_height, beam, draft, waterline_length,
        roll_radius_of_gyration = None, roll_inertia = None, natural_roll_period = None,
        added_inertia_fraction = None, added_inertia = None,
        damping_ratio = None, linear_damping = None,
        quadratic_damping = None, cubic_damping = None,
        metacentric_radius = None, gz_polynomial = None,
        wave_slope_coefficient = None, water_density = None, gravity = None,
        allow_unstable = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        py: Python<'_>,
        #[pyo3(from_py_with = arg::displacement_mass)] displacement_mass: f64,
        #[pyo3(from_py_with = arg::metacentric_height)] metacentric_height: f64,
        #[pyo3(from_py_with = arg::beam)] beam: f64,
        #[pyo3(from_py_with = arg::draft)] draft: f64,
        #[pyo3(from_py_with = arg::waterline_length)] waterline_length: f64,
        #[pyo3(from_py_with = arg::roll_radius_of_gyration)] roll_radius_of_gyration: Option<f64>,
        #[pyo3(from_py_with = arg::roll_inertia)] roll_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::natural_roll_period)] natural_roll_period: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia_fraction)] added_inertia_fraction: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia)] added_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::damping_ratio)] damping_ratio: Option<f64>,
        #[pyo3(from_py_with = arg::linear_damping)] linear_damping: Option<f64>,
        #[pyo3(from_py_with = arg::quadratic_damping)] quadratic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::cubic_damping)] cubic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::metacentric_radius)] metacentric_radius: Option<f64>,
        #[pyo3(from_py_with = arg::gz_polynomial)] gz_polynomial: Option<(f64, f64)>,
        #[pyo3(from_py_with = arg::wave_slope_coefficient)] wave_slope_coefficient: Option<f64>,
        #[pyo3(from_py_with = arg::water_density)] water_density: Option<f64>,
        #[pyo3(from_py_with = arg::gravity)] gravity: Option<f64>,
        #[pyo3(from_py_with = arg::allow_unstable)] allow_unstable: Option<bool>,
    ) -> PyResult<Self> {
        let particulars = Particulars {
            displacement_mass: Some(displacement_mass),
            metacentric_height: Some(metacentric_height),
            beam: Some(beam),
            draft: Some(draft),
            waterline_length: Some(waterline_length),
            roll_radius_of_gyration,
            roll_inertia,
            natural_roll_period,
            added_inertia_fraction,
            added_inertia,
            damping_ratio,
            linear_damping,
            quadratic_damping,
            cubic_damping,
            metacentric_radius,
            gz_polynomial,
            wave_slope_coefficient,
            water_density,
            gravity,
            allow_unstable,
        };
        let builder = particulars.apply(RustVessel::builder())?;
        Ok(Self {
            inner: py.detach(move || builder.build()).map_err(to_py)?,
            name: None,
        })
    }

    /// A built-in vessel by name: ``"jh750_stand_in"`` (the 7.5 m boat with
    /// its hull's GZ curve), ``"jh750_linear_stand_in"`` (the same with
    /// linear restoring), ``"jh750_bem_stand_in"`` (the hull's
    /// boundary-element database: radiation memory and wave excitation;
    /// seas cut off at most at its 6 rad/s), ``"jh750_bem_free_sway_stand_in"``
    /// (the same free to sway), ``"townsend_shenoi_4m"``, ``"seebar"``.
    /// Every number and its source: docs/vessels.md.
    ///
    /// >>> import gyrostab as gs
    /// >>> gs.Vessel.preset("jh750_stand_in").displacement_mass
    /// 3000.0
    #[staticmethod]
    fn preset(#[pyo3(from_py_with = arg::name)] name: String) -> PyResult<Self> {
        let (name, make) = VESSEL_PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| {
                bad_argument(
                    "name",
                    format!(
                        "no vessel preset '{name}' (the presets: {})",
                        preset_names()
                    ),
                )
            })?;
        Ok(Self {
            inner: make(),
            name: Some((*name).to_owned()),
        })
    }

    /// The names ``Vessel.preset`` takes.
    #[staticmethod]
    fn presets() -> Vec<&'static str> {
        VESSEL_PRESETS.iter().map(|(n, _)| *n).collect()
    }

    /// A vessel from a hull at a loading condition, floating in sea water:
    /// displacement ``mass`` (kg), ``longitudinal_centre_of_gravity`` LCG
    /// and ``vertical_centre_of_gravity`` KG (m, the hull's axes). The hull
    /// gives GM, beam, draught, waterline length and the GZ curve (its
    /// angle of vanishing stability becomes the capsize angle); the roll
    /// inertia (one of ``roll_radius_of_gyration``, ``roll_inertia``,
    /// ``natural_roll_period``) and the rest are set as for ``Vessel``.
    #[staticmethod]
    #[pyo3(signature = (
        hull, *, mass, longitudinal_centre_of_gravity, vertical_centre_of_gravity,
        roll_radius_of_gyration = None, roll_inertia = None, natural_roll_period = None,
        added_inertia_fraction = None, added_inertia = None,
        damping_ratio = None, linear_damping = None,
        quadratic_damping = None, cubic_damping = None,
        wave_slope_coefficient = None, allow_unstable = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn from_hull(
        py: Python<'_>,
        #[pyo3(from_py_with = arg::hull)] hull: PyRef<'_, Hull>,
        #[pyo3(from_py_with = arg::mass)] mass: f64,
        #[pyo3(from_py_with = arg::longitudinal_centre_of_gravity)] longitudinal_centre_of_gravity: f64,
        #[pyo3(from_py_with = arg::vertical_centre_of_gravity)] vertical_centre_of_gravity: f64,
        #[pyo3(from_py_with = arg::roll_radius_of_gyration)] roll_radius_of_gyration: Option<f64>,
        #[pyo3(from_py_with = arg::roll_inertia)] roll_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::natural_roll_period)] natural_roll_period: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia_fraction)] added_inertia_fraction: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia)] added_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::damping_ratio)] damping_ratio: Option<f64>,
        #[pyo3(from_py_with = arg::linear_damping)] linear_damping: Option<f64>,
        #[pyo3(from_py_with = arg::quadratic_damping)] quadratic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::cubic_damping)] cubic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::wave_slope_coefficient)] wave_slope_coefficient: Option<f64>,
        #[pyo3(from_py_with = arg::allow_unstable)] allow_unstable: Option<bool>,
    ) -> PyResult<Self> {
        let particulars = Particulars {
            roll_radius_of_gyration,
            roll_inertia,
            natural_roll_period,
            added_inertia_fraction,
            added_inertia,
            damping_ratio,
            linear_damping,
            quadratic_damping,
            cubic_damping,
            wave_slope_coefficient,
            allow_unstable,
            ..Particulars::default()
        };
        let loading = LoadingCondition {
            mass,
            longitudinal_centre_of_gravity,
            vertical_centre_of_gravity,
        };
        let hull = hull.inner.clone();
        let builder = py
            .detach(move || RustVessel::from_hull(&hull, loading))
            .map_err(to_py)?;
        let builder = particulars.apply(builder)?;
        Ok(Self {
            inner: builder.build().map_err(to_py)?,
            name: None,
        })
    }

    /// A copy with some particulars changed (the same keywords as
    /// ``Vessel``; GM, displacement and water density are refused on a
    /// vessel from a hull, whose GZ curve holds for its loading only).
    ///
    /// >>> import gyrostab as gs
    /// >>> heavier = gs.Vessel.preset("jh750_linear_stand_in").replace(damping_ratio=0.08)
    /// >>> round(heavier.damping_ratio(), 3)
    /// 0.08
    #[pyo3(signature = (
        *, displacement_mass = None, metacentric_height = None, beam = None, draft = None,
        waterline_length = None,
        roll_radius_of_gyration = None, roll_inertia = None, natural_roll_period = None,
        added_inertia_fraction = None, added_inertia = None,
        damping_ratio = None, linear_damping = None,
        quadratic_damping = None, cubic_damping = None,
        metacentric_radius = None, gz_polynomial = None,
        wave_slope_coefficient = None, water_density = None, gravity = None,
        allow_unstable = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn replace(
        &self,
        #[pyo3(from_py_with = arg::displacement_mass)] displacement_mass: Option<f64>,
        #[pyo3(from_py_with = arg::metacentric_height)] metacentric_height: Option<f64>,
        #[pyo3(from_py_with = arg::beam)] beam: Option<f64>,
        #[pyo3(from_py_with = arg::draft)] draft: Option<f64>,
        #[pyo3(from_py_with = arg::waterline_length)] waterline_length: Option<f64>,
        #[pyo3(from_py_with = arg::roll_radius_of_gyration)] roll_radius_of_gyration: Option<f64>,
        #[pyo3(from_py_with = arg::roll_inertia)] roll_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::natural_roll_period)] natural_roll_period: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia_fraction)] added_inertia_fraction: Option<f64>,
        #[pyo3(from_py_with = arg::added_inertia)] added_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::damping_ratio)] damping_ratio: Option<f64>,
        #[pyo3(from_py_with = arg::linear_damping)] linear_damping: Option<f64>,
        #[pyo3(from_py_with = arg::quadratic_damping)] quadratic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::cubic_damping)] cubic_damping: Option<f64>,
        #[pyo3(from_py_with = arg::metacentric_radius)] metacentric_radius: Option<f64>,
        #[pyo3(from_py_with = arg::gz_polynomial)] gz_polynomial: Option<(f64, f64)>,
        #[pyo3(from_py_with = arg::wave_slope_coefficient)] wave_slope_coefficient: Option<f64>,
        #[pyo3(from_py_with = arg::water_density)] water_density: Option<f64>,
        #[pyo3(from_py_with = arg::gravity)] gravity: Option<f64>,
        #[pyo3(from_py_with = arg::allow_unstable)] allow_unstable: Option<bool>,
    ) -> PyResult<Self> {
        let particulars = Particulars {
            displacement_mass,
            metacentric_height,
            beam,
            draft,
            waterline_length,
            roll_radius_of_gyration,
            roll_inertia,
            natural_roll_period,
            added_inertia_fraction,
            added_inertia,
            damping_ratio,
            linear_damping,
            quadratic_damping,
            cubic_damping,
            metacentric_radius,
            gz_polynomial,
            wave_slope_coefficient,
            water_density,
            gravity,
            allow_unstable,
        };
        Ok(Self {
            inner: particulars
                .apply(self.inner.to_builder())?
                .build()
                .map_err(to_py)?,
            name: None,
        })
    }

    /// Displacement mass, kg.
    #[getter]
    fn displacement_mass(&self) -> f64 {
        self.inner.displacement_mass()
    }
    /// Displacement weight Δ = m g, N.
    #[getter]
    fn displacement_weight(&self) -> f64 {
        self.inner.displacement_weight()
    }
    /// Metacentric height GM, m.
    #[getter]
    fn metacentric_height(&self) -> f64 {
        self.inner.metacentric_height()
    }
    /// Waterline beam, m.
    #[getter]
    fn beam(&self) -> f64 {
        self.inner.beam()
    }
    /// Draught, m.
    #[getter]
    fn draft(&self) -> f64 {
        self.inner.draft()
    }
    /// Waterline length, m.
    #[getter]
    fn waterline_length(&self) -> f64 {
        self.inner.waterline_length()
    }
    /// Dry roll inertia I44, kg m².
    #[getter]
    fn roll_inertia(&self) -> f64 {
        self.inner.roll_inertia()
    }
    /// Added roll inertia A44, kg m².
    #[getter]
    fn added_inertia(&self) -> f64 {
        self.inner.added_inertia()
    }
    /// I44 + A44, kg m².
    #[getter]
    fn total_roll_inertia(&self) -> f64 {
        self.inner.total_roll_inertia()
    }
    /// Wave slope coefficient r.
    #[getter]
    fn wave_slope_coefficient(&self) -> f64 {
        self.inner.wave_slope_coefficient()
    }
    /// The angle of vanishing stability of the restoring law (rad), None
    /// for a law without one (linear restoring).
    #[getter]
    fn angle_of_vanishing_stability(&self) -> Option<f64> {
        self.inner.restoring().angle_of_vanishing_stability()
    }
    /// Undamped natural roll period 2π √((I44 + A44)/(Δ GM)), s.
    fn natural_period(&self) -> PyResult<f64> {
        self.inner.natural_period().map_err(to_py)
    }
    /// Linear damping ratio ζ.
    fn damping_ratio(&self) -> PyResult<f64> {
        self.inner.damping_ratio().map_err(to_py)
    }
    /// The IMO roll period estimate 2 C B/√GM, s.
    fn imo_roll_period(&self) -> PyResult<f64> {
        self.inner.imo_roll_period().map_err(to_py)
    }
    /// The righting lever GZ (m) of the restoring law at heel angles
    /// (rad; a float or an array).
    fn righting_lever<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = arg::heel)] heel: crate::sea::FloatOrArray<'py>,
    ) -> PyResult<Py<PyAny>> {
        let restoring = self.inner.restoring();
        Ok(match heel {
            crate::sea::FloatOrArray::Float(phi) => {
                restoring.gz(phi).into_pyobject(py)?.into_any().unbind()
            }
            crate::sea::FloatOrArray::Array(phi) => {
                let phi = phi
                    .as_slice()
                    .map_err(|_| bad_argument("heel", "must be a contiguous float64 array"))?;
                let gz: Vec<f64> = phi.iter().map(|&p| restoring.gz(p)).collect();
                gz.into_pyarray(py).into_any().unbind()
            }
        })
    }

    fn __repr__(&self) -> String {
        match &self.name {
            Some(name) => format!("Vessel.preset({name:?})"),
            None => format!(
                "Vessel(displacement_mass={}, metacentric_height={}, beam={}, ...)",
                self.inner.displacement_mass(),
                self.inner.metacentric_height(),
                self.inner.beam()
            ),
        }
    }
}

fn preset_names() -> String {
    VESSEL_PRESETS
        .iter()
        .map(|(n, _)| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A closed hull mesh (``gyrostab.hull``): read from STL, WAMIT ``.gdf``
/// or Nemoh ``.mar``, generated, or from vertex and triangle arrays (a
/// Capytaine mesh's ``vertices`` and triangulated ``faces``, say). Axes: x
/// forward, y to port, z up from the baseline, m.
///
/// >>> import gyrostab as gs
/// >>> barge = gs.Hull.box(length=20.0, beam=6.0, depth=3.0)
/// >>> round(barge.enclosed_volume, 6)
/// 360.0
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct Hull {
    pub(crate) inner: RustHull,
}

fn hull_of(mesh: Result<Mesh, gyrostab::hull::HullError>) -> PyResult<Hull> {
    Ok(Hull {
        inner: RustHull::new(mesh.map_err(to_py)?).map_err(to_py)?,
    })
}

#[pymethods]
impl Hull {
    /// Reads a mesh file (``.stl``, ``.gdf``, ``.mar``; by extension).
    #[staticmethod]
    fn from_file(
        py: Python<'_>,
        #[pyo3(from_py_with = arg::path)] path: std::path::PathBuf,
    ) -> PyResult<Self> {
        py.detach(move || hull_of(gyrostab::hull::io::read_mesh_file(&path)))
    }

    /// A mesh from ``vertices`` (n × 3 floats, m) and ``faces`` (k × 3
    /// vertex indices, counter-clockwise seen from outside).
    #[staticmethod]
    fn from_arrays(
        #[pyo3(from_py_with = arg::vertices)] vertices: PyReadonlyArray2<'_, f64>,
        #[pyo3(from_py_with = arg::faces)] faces: PyReadonlyArray2<'_, i64>,
    ) -> PyResult<Self> {
        let v = vertices.as_array();
        if v.ncols() != 3 {
            return Err(bad_argument(
                "vertices",
                format!("must have 3 columns, has {}", v.ncols()),
            ));
        }
        let f = faces.as_array();
        if f.ncols() != 3 {
            return Err(bad_argument(
                "faces",
                format!("must have 3 columns, has {}", f.ncols()),
            ));
        }
        let points: Vec<Point3<f64>> = v
            .rows()
            .into_iter()
            .map(|r| Point3::new(r[0], r[1], r[2]))
            .collect();
        if let Some(i) = points
            .iter()
            .position(|p| !p.coords.iter().all(|c| c.is_finite()))
        {
            return Err(bad_argument("vertices", format!("row {i} is not finite")));
        }
        let mut triangles = Vec::with_capacity(f.nrows());
        for (i, r) in f.rows().into_iter().enumerate() {
            let mut t = [0usize; 3];
            for k in 0..3 {
                t[k] = usize::try_from(r[k]).map_err(|_| {
                    bad_argument("faces", format!("row {i} has a negative index {}", r[k]))
                })?;
            }
            triangles.push(t);
        }
        hull_of(Mesh::new(points, triangles))
    }

    /// A closed box: ``length`` × ``beam`` × ``depth`` m, meshed with the
    /// given number of cells along each side.
    #[staticmethod]
    #[pyo3(signature = (*, length, beam, depth, along_length = 20, across_beam = 6, up_depth = 4))]
    fn r#box(
        #[pyo3(from_py_with = arg::length)] length: f64,
        #[pyo3(from_py_with = arg::beam)] beam: f64,
        #[pyo3(from_py_with = arg::depth)] depth: f64,
        #[pyo3(from_py_with = arg::along_length)] along_length: usize,
        #[pyo3(from_py_with = arg::across_beam)] across_beam: usize,
        #[pyo3(from_py_with = arg::up_depth)] up_depth: usize,
    ) -> PyResult<Self> {
        let generator = BoxHull::new(length, beam, depth).map_err(to_py)?;
        hull_of(generator.mesh(along_length, across_beam, up_depth))
    }

    /// The Wigley hull y = (B/2)(1 − (2x/L)²)(1 − (z/T)²), closed by a
    /// deck at ``depth``.
    #[staticmethod]
    #[pyo3(signature = (*, length, beam, draught, depth, stations = 40, waterlines = 16))]
    fn wigley(
        #[pyo3(from_py_with = arg::length)] length: f64,
        #[pyo3(from_py_with = arg::beam)] beam: f64,
        #[pyo3(from_py_with = arg::draught)] draught: f64,
        #[pyo3(from_py_with = arg::depth)] depth: f64,
        #[pyo3(from_py_with = arg::stations)] stations: usize,
        #[pyo3(from_py_with = arg::waterlines)] waterlines: usize,
    ) -> PyResult<Self> {
        let generator = WigleyHull::new(length, beam, draught, depth).map_err(to_py)?;
        hull_of(generator.mesh(stations, waterlines))
    }

    /// The enclosed volume, m³.
    #[getter]
    fn enclosed_volume(&self) -> f64 {
        self.inner.enclosed_volume()
    }

    /// Number of triangles.
    #[getter]
    fn triangles(&self) -> usize {
        self.inner.mesh().faces().len()
    }

    /// GM (m) and the GZ curve — heel (rad) and righting lever (m) from 0°
    /// to 180° every degree, free trim — at a loading condition in sea
    /// water, as the roll model takes them.
    #[pyo3(signature = (*, mass, longitudinal_centre_of_gravity, vertical_centre_of_gravity))]
    fn gz_curve<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = arg::mass)] mass: f64,
        #[pyo3(from_py_with = arg::longitudinal_centre_of_gravity)] longitudinal_centre_of_gravity: f64,
        #[pyo3(from_py_with = arg::vertical_centre_of_gravity)] vertical_centre_of_gravity: f64,
    ) -> PyResult<(f64, Array<'py>, Array<'py>)> {
        let loading = LoadingCondition {
            mass,
            longitudinal_centre_of_gravity,
            vertical_centre_of_gravity,
        };
        let hull = self.inner.clone();
        let loaded = py
            .detach(move || LoadedHull::compute(&hull, loading, Fluid::SEA_WATER))
            .map_err(to_py)?;
        let curve = loaded.gz_curve();
        let heel: Vec<f64> = curve.points.iter().map(|p| p.heel).collect();
        let lever: Vec<f64> = curve.points.iter().map(|p| p.righting_lever).collect();
        Ok((
            loaded.metacentric_height(),
            heel.into_pyarray(py),
            lever.into_pyarray(py),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "Hull(<{} triangles>, enclosed_volume={})",
            self.inner.mesh().faces().len(),
            self.inner.enclosed_volume()
        )
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Vessel>()?;
    m.add_class::<Hull>()?;
    Ok(())
}
