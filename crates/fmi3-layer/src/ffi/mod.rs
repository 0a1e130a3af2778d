//! The C side of every `fmi3*` function, generic over the model: reads the C
//! arguments (NULL and alignment checks, slices), finds the instance, and calls
//! the matching [`Instance`] method through [`fmi_layer_core::run`]. The exported
//! `#[no_mangle]` symbols (macro `export_fmi3!`) are one-line shims onto these.
//!
//! Rules, for every function:
//! - No panic crosses `extern "C"`: everything runs under `catch_unwind`
//!   (a panic is fmi3Fatal and marks the instance Fatal).
//! - A NULL (or otherwise unrecognised) `fmi3Instance` is fmi3Error without
//!   touching anything (there is no logger to tell).
//! - A NULL array with its length 0 is fine and never dereferenced; a NULL
//!   array with a length > 0, or a NULL output pointer, is fmi3Error with a
//!   message naming the argument.
//! - Arrays must not overlap (FMI's contract); calls on one instance must not
//!   run concurrently (the standard's rule), except the re-entrant calls of the
//!   intermediate-update callback, which run inside fmi3DoStep on the same
//!   thread (see `instance::intermediate`); different instances are independent.
//!
//! # Safety
//! Every function here is `unsafe`: it trusts the host for what cannot be
//! checked (a non-NULL pointer points to as many elements as its length says,
//! strings are NUL-terminated, the instance is one we returned and did not
//! free yet).

#![allow(clippy::missing_safety_doc)] // the module's "# Safety" section covers every function

mod common;
mod cosim;
mod model_exchange;
mod unsupported;
mod values;

pub use common::*;
pub use cosim::*;
pub use model_exchange::*;
pub use unsupported::*;
pub use values::*;

use super::instance::{Failure, Instance};
use super::state::Call;
use super::types::*;
use fmi_core::FmiModel;
use fmi_layer_core::ffi::instance_ptr;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

fmi_layer_core::layer_ffi!(Instance, fmi3Status);
