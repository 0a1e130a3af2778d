//! The test model of both FMI layers' tests: [`Decay`], a tiny model
//! (dx/dt = -k x + u, one state, stepped with the exact solution; four
//! internal steps per communication step when intermediate updates are asked
//! for), written once against `fmi_core::FmiModel`. Each layer's tests
//! generate their layer's C functions for it (`export_fmi2!(@unexported ..)`,
//! `export_fmi3!(@unexported ..)`) and call them as an importer does.
//!
//! `Decay` (= `Decay<true>`) provides Model Exchange and the partial
//! derivatives; `Decay<false>` is the Co-Simulation-only flavour whose
//! refusals the FMI 2.0 tests check.

mod model;

pub use model::Decay;

pub const GUID: &str = "{decay-0000-test}";

pub const VR_X: u32 = 0; // output x
pub const VR_K: u32 = 1; // fixed parameter k > 0 [1/s]
pub const VR_U: u32 = 2; // continuous input u
pub const VR_DX: u32 = 3; // local: dx/dt
pub const VR_TOL: u32 = 6; // local: the experiment's tolerance
pub const VR_STEPS: u32 = 10; // integer output: (internal) steps taken
pub const VR_MODE: u32 = 11; // integer parameter: 0 normal, 1 discard half way, 2 error, 3 panic
pub const VR_FROZEN: u32 = 20; // boolean input: x held
pub const VR_LABEL: u32 = 30; // string parameter
pub const VR_PANIC: u32 = 40; // boolean: setting it to true panics
pub const VR_TIME: u32 = 50; // the independent variable (FMI 3.0)

/// Internal steps per communication step with intermediate updates.
pub const SUBSTEPS: usize = 4;

/// The rated range of `u`: a value above it is taken, with a warning
/// (`FmiModel::take_warning`).
pub const U_RATED: f64 = 100.0;
