//! `fmi_layer_core`: the part of an FMI layer that is the same in FMI 2.0 and
//! FMI 3.0, written once over [`Standard`], the trait that says what differs
//! (status type, calling-sequence states and their table, logging policy and
//! callback, message wording, what a discarded step leaves is the layer's own).
//! It knows `fmi_core` and nothing of any model or of either standard's
//! headers; `fmi2_layer` and `fmi3_layer` each implement [`Standard`] and keep
//! only the calls that are theirs alone.
//!
//! - [`standard`]: the traits [`Standard`] and [`Status`], [`Interface`], [`FmuKind`].
//! - [`failure`]: a failed call ([`Failure`]) and the length check of arrays.
//! - [`logger`]: the host's logging callback behind one instance's settings.
//! - [`instance`]: [`Core`], the state of one instance every call of both
//!   standards works on, and [`Layer`], the layer's instance type built on it;
//!   every shared call as a safe method, one file per concern.
//! - [`ffi`]: finding the instance behind a C pointer, running a call on it
//!   (no panic crosses into C), and the host's arrays and strings as slices.

pub mod failure;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod standard;
mod states;

pub use failure::{need_len, CallResult, Failure};
pub use instance::{communication_tolerance, run, Core, Layer, Stepped};
pub use logger::{DebugLogging, Logger};
pub use standard::{FmuKind, Interface, Standard, Status};
