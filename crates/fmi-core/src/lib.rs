//! `fmi_core`: what the FMI layers (FMI 2.0, FMI 3.0) share, so that a model is
//! written once against one trait and any layer can export it.
//!
//! - [`model`]: the trait [`FmiModel`] a model implements, [`ModelError`],
//!   [`Phase`], the checks of an experiment's arguments.
//! - [`snapshot`]: FMU-state snapshots, the per-instance registry of live ones
//!   (pointer handles that are looked up, never trusted), and the serialized
//!   byte format.
//! - [`text`]: messages made safe for a C host (no NUL, bounded length).
//! - [`log`]: the log categories both layers declare and switch.
//! - [`ffi`]: the host's arrays and out-pointers checked into slices.

pub mod ffi;
pub mod log;
pub mod model;
pub mod snapshot;
pub mod text;

pub use model::{
    check_experiment, needs_copy, no_precheck, not_at_once, FmiModel, IntermediateAccess,
    ModelError, MultiSet, Phase, Severity, StepControl, ValueReference,
};
