//! The C side of every `fmi2*` function, generic over the model: reads the C
//! arguments (NULL and alignment checks, slices), finds the instance, and calls
//! the matching [`Instance`] method through [`fmi_layer_core::run`]. The exported
//! `#[no_mangle]` symbols (macro `export_fmi2!`) are one-line shims onto these
//! and onto the C functions both standards share (`fmi_layer_core::ffi`),
//! one file per concern as in the FMI 3.0 layer.
//!
//! Rules, for every function:
//! - No panic crosses `extern "C"`: everything runs under `catch_unwind`
//!   (a panic is fmi2Fatal and marks the instance Fatal).
//! - A NULL (or otherwise unrecognised) `fmi2Component` is fmi2Error without
//!   touching anything (there is no logger to tell).
//! - A NULL array with its length 0 is fine and never dereferenced; a NULL
//!   array with a length > 0 is fmi2Error with a message naming the argument.
//! - Arrays must not overlap (FMI's contract); a call on one instance must not
//!   run concurrently with another call on the same instance (the standard's
//!   rule); different instances are fully independent.
//!
//! # Safety
//! Every function here is `unsafe`: it trusts the host for what cannot be
//! checked (a non-NULL pointer points to as many elements as its length says,
//! strings are NUL-terminated, the component is one we returned and did not
//! free yet).

#![allow(clippy::missing_safety_doc)] // the module's "# Safety" section covers every function

use crate::instance::Instance;
use crate::state::Call;
use crate::types::*;
use fmi_core::FmiModel;

mod common;
mod cosim;

pub use common::*;
pub use cosim::*;

fmi_layer_core::layer_ffi!(Instance, fmi2Status);
