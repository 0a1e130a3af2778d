//! The part of SUNDIALS 6.4 CVODE this bench calls, opened at run time from Debian's
//! `libsundials_cvode.so` (which also holds the serial N_Vector, the dense SUNMatrix and
//! the dense SUNLinearSolver).
//!
//! Hand-written declarations rather than a crate: the ~25 functions below are all the
//! bench needs, and a `-sys` crate would link (or build) SUNDIALS at compile time, which
//! `cargo test --workspace` must not need. `pin/cvode_pin.c` states the same signatures
//! in C and asserts them against the installed headers (scripts/cvode-bench.sh compiles
//! it), so a field here and a line there are checked one against the other by review and
//! the C side against the headers by the compiler.
#![allow(non_camel_case_types)]

use libloading::Library;
use std::ffi::{c_int, c_long, c_void};

/// `sunrealtype` of a double-precision build (`SUNDIALS_DOUBLE_PRECISION`).
pub type Real = f64;
/// `sunindextype` of Debian's build (`SUNDIALS_INDEX_TYPE int64_t`).
pub type Index = i64;
pub type SUNContext = *mut c_void;
pub type N_Vector = *mut c_void;
pub type SUNMatrix = *mut c_void;
pub type SUNLinearSolver = *mut c_void;
/// `CVRhsFn`: `ydot = f(t, y)`; 0 ok, > 0 recoverable, < 0 fatal.
pub type RhsFn = unsafe extern "C" fn(Real, N_Vector, N_Vector, *mut c_void) -> c_int;
/// `CVLsJacFn`: `Jac = df/dy (t, y)` given `fy = f(t, y)`, three work vectors.
pub type JacFn = unsafe extern "C" fn(
    Real,
    N_Vector,
    N_Vector,
    SUNMatrix,
    *mut c_void,
    N_Vector,
    N_Vector,
    N_Vector,
) -> c_int;

/// `CV_BDF` (cvode.h).
pub const CV_BDF: c_int = 2;
/// `CV_NORMAL`: integrate to `tout` (with a stop time: exactly to it).
pub const CV_NORMAL: c_int = 1;
/// `CV_SUCCESS`, `CV_TSTOP_RETURN`: the two successful returns of `CVode`.
pub const CV_SUCCESS: c_int = 0;
pub const CV_TSTOP_RETURN: c_int = 1;

/// The library and its functions (names as in the headers).
#[allow(non_snake_case)]
pub struct Cvode {
    _lib: Library,
    pub SUNContext_Create: unsafe extern "C" fn(*mut c_void, *mut SUNContext) -> c_int,
    pub SUNContext_Free: unsafe extern "C" fn(*mut SUNContext) -> c_int,
    pub N_VNew_Serial: unsafe extern "C" fn(Index, SUNContext) -> N_Vector,
    pub N_VGetArrayPointer: unsafe extern "C" fn(N_Vector) -> *mut Real,
    pub N_VDestroy: unsafe extern "C" fn(N_Vector),
    pub SUNDenseMatrix: unsafe extern "C" fn(Index, Index, SUNContext) -> SUNMatrix,
    pub SUNDenseMatrix_Data: unsafe extern "C" fn(SUNMatrix) -> *mut Real,
    pub SUNMatDestroy: unsafe extern "C" fn(SUNMatrix),
    pub SUNLinSol_Dense: unsafe extern "C" fn(N_Vector, SUNMatrix, SUNContext) -> SUNLinearSolver,
    pub SUNLinSolFree: unsafe extern "C" fn(SUNLinearSolver) -> c_int,
    pub CVodeCreate: unsafe extern "C" fn(c_int, SUNContext) -> *mut c_void,
    pub CVodeInit: unsafe extern "C" fn(*mut c_void, RhsFn, Real, N_Vector) -> c_int,
    pub CVodeReInit: unsafe extern "C" fn(*mut c_void, Real, N_Vector) -> c_int,
    pub CVodeSVtolerances: unsafe extern "C" fn(*mut c_void, Real, N_Vector) -> c_int,
    pub CVodeSetUserData: unsafe extern "C" fn(*mut c_void, *mut c_void) -> c_int,
    pub CVodeSetMaxNumSteps: unsafe extern "C" fn(*mut c_void, c_long) -> c_int,
    pub CVodeSetMaxOrd: unsafe extern "C" fn(*mut c_void, c_int) -> c_int,
    pub CVodeSetStopTime: unsafe extern "C" fn(*mut c_void, Real) -> c_int,
    pub CVodeSetLinearSolver:
        unsafe extern "C" fn(*mut c_void, SUNLinearSolver, SUNMatrix) -> c_int,
    pub CVodeSetJacFn: unsafe extern "C" fn(*mut c_void, Option<JacFn>) -> c_int,
    pub CVode: unsafe extern "C" fn(*mut c_void, Real, N_Vector, *mut Real, c_int) -> c_int,
    pub CVodeGetNumSteps: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int,
    pub CVodeGetNumRhsEvals: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int,
    pub CVodeGetNumLinRhsEvals: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int,
    pub CVodeGetNumJacEvals: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int,
    pub CVodeGetNumErrTestFails: unsafe extern "C" fn(*mut c_void, *mut c_long) -> c_int,
    pub CVodeFree: unsafe extern "C" fn(*mut *mut c_void),
}

/// Where Debian's libsundials-dev puts the unversioned library name.
pub const LIBRARY: &str = "libsundials_cvode.so";

impl Cvode {
    /// Opens `path` (default [`LIBRARY`], found by the dynamic loader) and every symbol.
    pub fn load(path: Option<&str>) -> Result<Self, String> {
        let path = path.unwrap_or(LIBRARY);
        // SAFETY: a SUNDIALS library runs no code of concern at load; the symbols are
        // given the 6.4 signatures that pin/cvode_pin.c checks.
        unsafe {
            let lib = Library::new(path).map_err(|e| {
                format!("{path}: {e} (apt-get install libsundials-dev, or scripts/cvode-bench.sh)")
            })?;
            macro_rules! sym {
                ($n:ident) => {
                    *lib.get(concat!(stringify!($n), "\0").as_bytes())
                        .map_err(|e| format!("{path}: {}: {e}", stringify!($n)))?
                };
            }
            Ok(Cvode {
                SUNContext_Create: sym!(SUNContext_Create),
                SUNContext_Free: sym!(SUNContext_Free),
                N_VNew_Serial: sym!(N_VNew_Serial),
                N_VGetArrayPointer: sym!(N_VGetArrayPointer),
                N_VDestroy: sym!(N_VDestroy),
                SUNDenseMatrix: sym!(SUNDenseMatrix),
                SUNDenseMatrix_Data: sym!(SUNDenseMatrix_Data),
                SUNMatDestroy: sym!(SUNMatDestroy),
                SUNLinSol_Dense: sym!(SUNLinSol_Dense),
                SUNLinSolFree: sym!(SUNLinSolFree),
                CVodeCreate: sym!(CVodeCreate),
                CVodeInit: sym!(CVodeInit),
                CVodeReInit: sym!(CVodeReInit),
                CVodeSVtolerances: sym!(CVodeSVtolerances),
                CVodeSetUserData: sym!(CVodeSetUserData),
                CVodeSetMaxNumSteps: sym!(CVodeSetMaxNumSteps),
                CVodeSetMaxOrd: sym!(CVodeSetMaxOrd),
                CVodeSetStopTime: sym!(CVodeSetStopTime),
                CVodeSetLinearSolver: sym!(CVodeSetLinearSolver),
                CVodeSetJacFn: sym!(CVodeSetJacFn),
                CVode: sym!(CVode),
                CVodeGetNumSteps: sym!(CVodeGetNumSteps),
                CVodeGetNumRhsEvals: sym!(CVodeGetNumRhsEvals),
                CVodeGetNumLinRhsEvals: sym!(CVodeGetNumLinRhsEvals),
                CVodeGetNumJacEvals: sym!(CVodeGetNumJacEvals),
                CVodeGetNumErrTestFails: sym!(CVodeGetNumErrTestFails),
                CVodeFree: sym!(CVodeFree),
                _lib: lib,
            })
        }
    }
}
