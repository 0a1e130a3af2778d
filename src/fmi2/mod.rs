//! The generic FMI 2.0 layer: C types, calling-sequence state machine, logging,
//! the exported C functions (through a macro, per model), FMU-state serialization.
pub mod model;
pub use model::{Fmi2Model, ModelError, Phase, Severity, ValueReference};
