//! `pump_circuit`: a fixed-displacement pump on a motor, feeding the pilot relief
//! valve through a hose (docs/PUMP.md).
//!
//! - [`params`], [`model`]: the pump + hose physics, pure functions (equations (P0)-(P3)).
//! - [`pump_sim`]: the pump integrated on its own (`Rodas4<2>`), what the FMU will wrap.
//! - [`monolithic`]: valve + pump in one `Rodas4<9>`: the reference (issue 6 (c)).
//! - [`cosim`]: the same circuit as a Jacobi co-simulation of `ValveSim` and
//!   [`pump_sim::PumpSim`] (the algorithm of the fmpy and OSP masters, without FMI).
//! - [`fmu`]: [`fmu::Pump`] behind the FMI 2.0 layer, the C API of `pump_circuit.fmu`.
//! - [`scenario`]: the circuit scenario C1 and its key figures.

pub mod cosim;
pub mod fmu;
pub mod model;
pub mod monolithic;
pub mod params;
pub mod pump_sim;
pub mod scenario;

pub use model::{PumpInputs, PumpOutputs, PumpState, N_1500_RPM};
pub use params::{PumpParamError, PumpParamValues, PumpParams, PUMP_PARAM_SPECS};
