//! What differs between FMI 2.0 and FMI 3.0, as far as the shared instance is
//! concerned: a layer implements [`Standard`] once (a unit type) and the
//! whole of [`crate::Core`] follows.

use crate::logger::DebugLogging;
use fmi_core::Phase;
use serde::{de::DeserializeOwned, Serialize};
use std::ffi::{c_void, CStr};
use std::fmt::{Debug, Display};

/// A standard's status enumeration (`fmi2Status`, `fmi3Status`), ordered by
/// severity (`OK < WARNING < DISCARD < ERROR < FATAL`).
pub trait Status: Copy + Ord + Debug + Send + 'static {
    const OK: Self;
    const WARNING: Self;
    const DISCARD: Self;
    const ERROR: Self;
    const FATAL: Self;
}

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// Which interface a function belongs to, for the check that an instance of
/// one interface is not called with a function of the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// Both interfaces.
    Common,
    ModelExchange,
    CoSimulation,
    /// An interface the layer does not implement: every call is refused
    /// with this message.
    Unsupported(&'static str),
}

/// One FMI standard as the shared instance sees it: its types, its
/// calling-sequence table, its logging policy and callback, and the words
/// its messages use.
pub trait Standard: Sized + 'static {
    type Status: Status;
    /// The calling-sequence states (saved in FMU states).
    type State: Copy + Eq + Debug + Display + Serialize + DeserializeOwned + Send + 'static;
    /// One value per C function.
    type Call: Copy + Eq + Debug;
    /// The host's logging function.
    type LogCallback: Copy;

    /// The first field of a live instance.
    const INSTANCE_MAGIC: u64;
    /// The magic bytes of a serialized FMU state.
    const STATE_MAGIC: [u8; 8];
    /// The function prefix, `fmi2` or `fmi3`.
    const PREFIX: &'static str;
    /// How the standard spells an FMU state in its names (`FMUstate`, `FMUState`).
    const FMU_STATE: &'static str;
    /// The name of the value-reference array of fmiXGet/Set* in messages.
    const VRS: &'static str;
    /// The name of the value array of fmiXGet/Set* in messages.
    const VALUES: &'static str;
    /// The name of the array of derivative orders in messages.
    const ORDERS: &'static str;
    /// The names of the arrays of fmiXGetDirectionalDerivative in messages:
    /// unknowns, knowns, seed, sensitivity.
    const PARTIALS: [&'static str; 4];
    /// The name of string `k` (value reference `vr`) of fmiXSetString in messages.
    fn string_name(k: usize, vr: u32) -> String;
    /// Said after a length mismatch of arrays.
    const LEN_NOTE: &'static str;
    /// The name of the number of continuous states in messages.
    const NX: &'static str;
    /// The name of the number of event indicators in messages.
    const NI: &'static str;
    /// The name of the instantiation's GUID / token argument.
    const TOKEN: &'static str;
    /// What the token is compared with, in messages.
    const TOKEN_OF: &'static str;
    /// What an instance was created as, in messages ("FMU type", "interface").
    const KIND_WORD: &'static str;
    /// The refusal of a Model Exchange function on a Co-Simulation instance.
    const ME_ON_CS: &'static str;
    /// May a refused value of fmiXSet* be a Discard (else it is an Error)?
    const DISCARD_ON_SET: bool;

    const INSTANTIATED: Self::State;
    const INITIALIZATION_MODE: Self::State;
    const EVENT_MODE: Self::State;
    const CONTINUOUS_TIME_MODE: Self::State;
    /// Where a Co-Simulation instance is after initialisation.
    const STEP_MODE: Self::State;
    const TERMINATED: Self::State;
    const FATAL: Self::State;

    /// The C function's name, e.g. `fmi2DoStep`.
    fn call_name(call: Self::Call) -> &'static str;
    fn interface(call: Self::Call) -> Interface;
    /// The calling-sequence table: is `call` legal in `state`?
    fn allowed(call: Self::Call, state: Self::State) -> bool;
    /// Said after "illegal call sequence: ..." for `call` (with a leading space).
    fn illegal_note(call: Self::Call) -> &'static str {
        let _ = call;
        ""
    }
    /// Where a `set_*` in `state` happens, for the model.
    fn phase(state: Self::State) -> Phase;
    /// The states an FMU state is never saved in.
    const NEVER_SAVED: &'static [Self::State];
    /// A saved state no FMU state can be in ([`Standard::NEVER_SAVED`]) is corrupt.
    fn check_saved_state(state: &Self::State) -> Result<(), String> {
        if Self::NEVER_SAVED.contains(state) {
            Err(format!(
                "serialized state has impossible calling-sequence state {state}"
            ))
        } else {
            Ok(())
        }
    }
    /// A saved state impossible for an instance of `kind`.
    fn foreign_state(kind: FmuKind, state: Self::State) -> bool;

    /// The statuses whose messages are sent whatever the categories switched on.
    const ALWAYS_LOGGED: &'static [Self::Status];
    /// How fmiXSetDebugLogging changes the categories switched on.
    const DEBUG_LOGGING: DebugLogging;
    /// A message as the host receives it (NUL-free and bounded, see
    /// `fmi_core::text::sanitize`, plus the standard's escapes).
    fn text(message: &str) -> String;
    /// Pass one message (made by [`Standard::text`]) to the host.
    ///
    /// # Safety
    /// `callback` and `environment` are the host's, given for this instance.
    unsafe fn emit(
        callback: Self::LogCallback,
        environment: *mut c_void,
        instance_name: &CStr,
        status: Self::Status,
        category: &CStr,
        text: &CStr,
    );
}
