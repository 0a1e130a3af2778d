//! The generic FMI 2.0 layer: C types, calling-sequence state machine, logging,
//! the exported C functions (through a macro, per model), FMU-state serialization.
//!
//! - [`types`]: `repr(C)` mirrors of the FMI 2.0 headers.
//! - [`state`]: the calling-sequence states and the table of legal calls.
//! - [`logging`]: the host logger ("%s" format), categories, debug-logging policy.
//! - [`instance`]: one instance; every FMI call as a safe method; status policy.
//! - [`fmu_state`]: FMU-state snapshots, their registry, the byte format.
//! - [`ffi`]: the generic `extern "C"` functions (pointer checks, catch_unwind).
//! - [`exports`]: `export_fmi2!(Model)`, the `#[no_mangle]` symbols.
//! - [`model`]: the trait a model implements.
pub mod exports;
pub mod ffi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state;
pub mod types;
pub use logging::LOG_CATEGORIES;
pub use model::{check_experiment, Fmi2Model, ModelError, Phase, Severity, ValueReference};
