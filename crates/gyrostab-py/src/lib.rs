//! Python bindings of gyrostab: the compiled core `gyrostab._gyrostab` of
//! the `gyrostab` Python package (see its `python/gyrostab/__init__.py` and
//! the type stubs beside it).
//!
//! Every class wraps the Rust type of the same name and every function
//! calls the Rust function of the same name, with the Rust defaults, so
//! that the same inputs give the same numbers bit for bit. Rust work runs
//! with the interpreter released; sweeps run on the Rust thread pool.

use pyo3::prelude::*;

mod arg;
mod bfo;
mod design;
mod error;
mod gyro;
mod sea;
mod simulation;
mod vessel;

/// The compiled core of the `gyrostab` Python package.
#[pymodule]
fn _gyrostab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("GyrostabError", m.py().get_type::<error::GyrostabError>())?;
    sea::register(m)?;
    vessel::register(m)?;
    gyro::register(m)?;
    simulation::register(m)?;
    bfo::register(m)?;
    design::register(m)?;
    Ok(())
}
