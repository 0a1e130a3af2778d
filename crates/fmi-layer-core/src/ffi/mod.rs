//! The C side both layers share: the instance behind a C pointer, a call run
//! on it with no panic crossing into C, the host's arrays, out-pointers and
//! strings checked into Rust values (`fmi_core::ffi` with the layer's error).
//!
//! # Safety
//! Every function here is `unsafe`: it trusts the host for what cannot be
//! checked (a non-NULL pointer points to as many elements as its length says,
//! strings are NUL-terminated, the instance is one the layer returned and
//! did not free yet).

#![allow(clippy::missing_safety_doc)] // the module's "# Safety" section covers every function

mod calls;
mod values;
pub use calls::*;
pub use values::*;

use crate::failure::{CallResult, Failure};
use crate::instance::{run, Layer};
use crate::standard::{Standard, Status};
use std::ffi::{c_char, c_void, CStr};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

type StatusOf<I> = <<I as Layer>::Std as Standard>::Status;

/// The instance behind `c`, if it looks like a live one (non-NULL, aligned,
/// magic field set), as the raw pointer.
pub unsafe fn instance_ptr<I: Layer>(c: *mut c_void) -> Option<*mut I> {
    let p = c.cast::<I>();
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // A `Layer` is `repr(C)` with its `Core`, and so the magic `u64`, first:
    // read it before making a reference.
    if unsafe { p.cast::<u64>().read() } != I::Std::INSTANCE_MAGIC {
        return None;
    }
    Some(p)
}

/// The instance behind `c` as a reference, if live.
pub unsafe fn instance<'a, I: Layer>(c: *mut c_void) -> Option<&'a mut I> {
    let p = unsafe { instance_ptr::<I>(c) }?;
    let inst = unsafe { &mut *p };
    inst.core().is_live().then_some(inst)
}

/// Run `f` as `call` on the instance behind `c`: Error for a pointer that is
/// no live instance (there is no logger to tell), Fatal for a panic.
pub unsafe fn with<I: Layer>(
    c: *mut c_void,
    call: <I::Std as Standard>::Call,
    args: fmt::Arguments<'_>,
    f: impl FnOnce(&mut I) -> CallResult<StatusOf<I>>,
) -> StatusOf<I> {
    let outcome = catch_unwind(AssertUnwindSafe(|| match unsafe { instance::<I>(c) } {
        Some(inst) => run(inst, call, args, f),
        None => StatusOf::<I>::ERROR,
    }));
    outcome.unwrap_or(StatusOf::<I>::FATAL)
}

/// [`fmi_core::ffi::input`] with the layer's error.
#[inline]
pub unsafe fn input<'a, T, St: Status>(
    p: *const T,
    n: usize,
    what: &str,
) -> CallResult<St, &'a [T]> {
    unsafe { fmi_core::ffi::input(p, n, what) }.map_err(Failure::error)
}

/// [`fmi_core::ffi::output`] with the layer's error.
#[inline]
pub unsafe fn output<'a, T, St: Status>(
    p: *mut T,
    n: usize,
    what: &str,
) -> CallResult<St, &'a mut [T]> {
    unsafe { fmi_core::ffi::output(p, n, what) }.map_err(Failure::error)
}

/// [`fmi_core::ffi::out_ref`] with the layer's error.
pub unsafe fn out_ref<'a, T, St: Status>(p: *mut T, what: &str) -> CallResult<St, &'a mut T> {
    unsafe { fmi_core::ffi::out_ref(p, what) }.map_err(Failure::error)
}

/// `Some(x)` as `x`, `None` as `undefined` (for call traces).
pub struct Defined(pub Option<f64>);

impl fmt::Display for Defined {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(x) => write!(f, "{x}"),
            None => f.write_str("undefined"),
        }
    }
}

/// A host string (`None` for NULL).
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a CStr> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) })
}

/// The strings of a host array of strings (each non-NULL).
pub unsafe fn c_strings<'a, St: Status>(
    p: *const *const c_char,
    n: usize,
    what: &str,
) -> CallResult<St, Vec<&'a CStr>> {
    let ptrs = unsafe { input::<_, St>(p, n, what)? };
    ptrs.iter()
        .enumerate()
        .map(|(i, &s)| {
            unsafe { c_str(s) }.ok_or_else(|| Failure::error(format!("`{what}[{i}]` is NULL")))
        })
        .collect()
}

/// The UTF-8 texts of host strings; `name(k)` names string `k` in the error.
pub fn utf8<'a, St: Status>(
    strings: &[&'a CStr],
    name: impl Fn(usize) -> String,
) -> CallResult<St, Vec<&'a str>> {
    strings
        .iter()
        .enumerate()
        .map(|(k, s)| {
            s.to_str()
                .map_err(|_| Failure::error(format!("{} is not UTF-8", name(k))))
        })
        .collect()
}

/// The helpers above bound to one layer's instance type and status, as the
/// private functions of its `ffi` module: `with::<M>(c, call, args, f)`,
/// `input`, `output`, `out_ref`, `c_strings`, and `c_str`, `Defined`.
#[macro_export]
macro_rules! layer_ffi {
    ($instance:ident, $status:ty) => {
        #[allow(unused_imports)]
        use $crate::ffi::{c_str, Defined};

        /// Run `f` as `call` on the instance behind `c` (see the module rules).
        unsafe fn with<M: ::fmi_core::FmiModel>(
            c: *mut ::std::ffi::c_void,
            call: <<$instance<M> as $crate::Layer>::Std as $crate::Standard>::Call,
            args: ::std::fmt::Arguments<'_>,
            f: impl FnOnce(&mut $instance<M>) -> $crate::CallResult<$status>,
        ) -> $status {
            unsafe { $crate::ffi::with::<$instance<M>>(c, call, args, f) }
        }

        #[allow(dead_code)]
        unsafe fn input<'a, T>(
            p: *const T,
            n: usize,
            what: &str,
        ) -> $crate::CallResult<$status, &'a [T]> {
            unsafe { $crate::ffi::input(p, n, what) }
        }

        #[allow(dead_code)]
        unsafe fn output<'a, T>(
            p: *mut T,
            n: usize,
            what: &str,
        ) -> $crate::CallResult<$status, &'a mut [T]> {
            unsafe { $crate::ffi::output(p, n, what) }
        }

        #[allow(dead_code)]
        unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> $crate::CallResult<$status, &'a mut T> {
            unsafe { $crate::ffi::out_ref(p, what) }
        }

        #[allow(dead_code)]
        unsafe fn c_strings<'a>(
            p: *const *const ::std::ffi::c_char,
            n: usize,
            what: &str,
        ) -> $crate::CallResult<$status, Vec<&'a ::std::ffi::CStr>> {
            unsafe { $crate::ffi::c_strings(p, n, what) }
        }
    };
}
