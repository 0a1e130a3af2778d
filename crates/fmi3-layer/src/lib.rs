//! The generic FMI 3.0 layer (Model Exchange and Co-Simulation): C types,
//! calling-sequence state machine, logging, the exported C functions (through
//! a macro, per model), FMU-state serialization, intermediate updates.
//! A model implements [`fmi_core::FmiModel`] (with the methods of its FMI 3.0
//! block); `export_fmi3!(Model)` in a leaf `cdylib` crate makes it an FMI 3.0
//! binary. The FMI 2.0 layer (`fmi2_layer`) is its sibling on the same trait.
//!
//! - [`standard`]: [`standard::Fmi3`], FMI 3.0 as `fmi_layer_core` sees it.
//! - [`types`]: `repr(C)` mirrors of the FMI 3.0 headers (`headers/`).
//! - [`state`]: the calling-sequence states and the table of legal calls.
//! - [`logging`]: `fmi3LogMessageCallback`, categories, the logging policy.
//! - [`instance`]: one instance: `fmi_layer_core::Core` (the calls both
//!   standards share) and the calls only FMI 3.0 has, one file per concern
//!   (lifecycle, values, derivatives, Co-Simulation, intermediate update,
//!   Model Exchange, unsupported capabilities).
//! - [`fmu_state`]: the FMI 3.0 magic of the FMU-state byte format.
//! - [`ffi`]: the generic `extern "C"` functions (pointer checks, catch_unwind).
//! - [`exports`]: `export_fmi3!(Model)`, the `#[no_mangle]` symbols.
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
