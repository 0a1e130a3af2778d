//! The generic FMI 2.0 layer: C types, calling-sequence state machine, logging,
//! the exported C functions (through a macro, per model), FMU-state serialization.
//! A model implements [`fmi_core::FmiModel`]; `export_fmi2!(Model)` in a leaf
//! `cdylib` crate makes it an FMI 2.0 binary.
//!
//! - [`standard`]: [`standard::Fmi2`], FMI 2.0 as `fmi_layer_core` sees it.
//! - [`types`]: `repr(C)` mirrors of the FMI 2.0 headers.
//! - [`state`]: the calling-sequence states and the table of legal calls.
//! - [`logging`]: the host logger ("%s" format), categories, debug-logging policy.
//! - [`instance`]: one instance: `fmi_layer_core::Core` (the calls both
//!   standards share) and the calls only FMI 2.0 has; the status policy.
//! - [`fmu_state`]: the FMI 2.0 magic of the FMU-state byte format.
//! - [`ffi`]: the generic `extern "C"` functions (pointer checks, catch_unwind).
//! - [`exports`]: `export_fmi2!(Model)`, the `#[no_mangle]` symbols.
#[doc(hidden)]
pub use fmi_layer_core as __core;

pub mod exports;
pub mod ffi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod standard;
pub mod state;
pub mod types;
pub use fmi_core::{check_experiment, FmiModel, ModelError, Phase, Severity, ValueReference};
pub use logging::LOG_CATEGORIES;
