//! `valve`: the two-stage pilot operated relief valve (O. Gad, 2013) as a Rust
//! library, documented in `docs/model.md`. No FMI symbols are exported here:
//! the FMU crates (`pilot_valve` at the workspace root) do that with one line.
//!
//! - [`model`]: the physics, pure functions of (state, inputs, parameters);
//!   knows nothing of FMI or of the integrator. Every variable is in one table,
//!   `model/table.rs`.
//! - [`simulator`]: the model integrated in time by `rodas::solver::Rodas4`,
//!   with inputs held or ramped between communication points.
//! - [`scenario`]: the scenarios S1, S2, S3 and their key figures.
//! - [`datasheet`]: the valve's data sheet computed from the model (p-Q curves,
//!   stability map, transients) and the search for a parameter set meeting its
//!   targets.
//! - [`calibrate`]: the valve fitted to a catalogue p-Q curve (`scenarios calibrate`).
//! - [`fmu`]: the valve behind the generic FMI layers ([`fmu::Valve`]
//!   implements `fmi_core::FmiModel`).

pub mod calibrate;
pub mod datasheet;
pub mod fmu;
pub mod model;
pub mod scenario;
pub mod simulator;
