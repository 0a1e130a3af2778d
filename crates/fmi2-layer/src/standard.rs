//! FMI 2.0 as the shared instance (`fmi_layer_core`) sees it: [`Fmi2`], the
//! standard's status, states and table, its words, its logging policy.

use crate::fmu_state::MAGIC;
use crate::logging;
use crate::state::{allowed, Call, Interface, ModelState};
use crate::types::{fmi2CallbackLogger, fmi2Status};
use fmi_core::Phase;
use fmi_layer_core::{DebugLogging, FmuKind, Standard, Status};
use std::ffi::{c_void, CStr};

impl Status for fmi2Status {
    const OK: Self = fmi2Status::fmi2OK;
    const WARNING: Self = fmi2Status::fmi2Warning;
    const DISCARD: Self = fmi2Status::fmi2Discard;
    const ERROR: Self = fmi2Status::fmi2Error;
    const FATAL: Self = fmi2Status::fmi2Fatal;
}

/// FMI 2.0.
#[derive(Debug)]
pub struct Fmi2;

impl Standard for Fmi2 {
    type Status = fmi2Status;
    type State = ModelState;
    type Call = Call;
    type LogCallback = fmi2CallbackLogger;

    const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI2inst");
    const STATE_MAGIC: [u8; 8] = MAGIC;
    /// States an FMU state is never saved in: a snapshot claiming one is corrupt.
    const NEVER_SAVED: &'static [ModelState] = &[
        ModelState::StartAndEnd,
        ModelState::StepInProgress,
        ModelState::StepCanceled,
        ModelState::Fatal,
    ];
    const PREFIX: &'static str = "fmi2";
    const FMU_STATE: &'static str = "FMUstate";
    const VRS: &'static str = "vr";
    const VALUES: &'static str = "value";
    const ORDERS: &'static str = "order";
    const PARTIALS: [&'static str; 4] = ["vUnknown_ref", "vKnown_ref", "dvKnown", "dvUnknown"];
    const LEN_NOTE: &'static str = "";
    const NX: &'static str = "nx";
    const NI: &'static str = "ni";
    const TOKEN: &'static str = "fmuGUID";
    const TOKEN_OF: &'static str = "this FMU's GUID";
    const KIND_WORD: &'static str = "FMU type";
    const ME_ON_CS: &'static str =
        "not supported: Model Exchange (this instance is a Co-Simulation instance)";
    /// The logging policy: see `crate::logging`.
    const ALWAYS_LOGGED: &'static [fmi2Status] = &[
        fmi2Status::fmi2Warning,
        fmi2Status::fmi2Error,
        fmi2Status::fmi2Fatal,
    ];
    const DEBUG_LOGGING: DebugLogging = DebugLogging::Replace;
    const DISCARD_ON_SET: bool = true;

    const INSTANTIATED: ModelState = ModelState::Instantiated;
    const INITIALIZATION_MODE: ModelState = ModelState::InitializationMode;
    const EVENT_MODE: ModelState = ModelState::EventMode;
    const CONTINUOUS_TIME_MODE: ModelState = ModelState::ContinuousTimeMode;
    const STEP_MODE: ModelState = ModelState::StepComplete;
    const TERMINATED: ModelState = ModelState::Terminated;
    const FATAL: ModelState = ModelState::Fatal;

    fn string_name(k: usize, vr: u32) -> String {
        format!("value[{k}] (vr {vr})")
    }

    fn call_name(call: Call) -> &'static str {
        call.name()
    }

    #[inline]
    fn interface(call: Call) -> Interface {
        call.interface()
    }

    #[inline]
    fn allowed(call: Call, state: ModelState) -> bool {
        allowed(call, state)
    }

    fn illegal_note(call: Call) -> &'static str {
        if call == Call::CancelStep {
            " (fmi2DoStep is synchronous, no step is ever in progress)"
        } else {
            ""
        }
    }

    fn phase(state: ModelState) -> Phase {
        match state {
            ModelState::Instantiated => Phase::Instantiated,
            ModelState::InitializationMode => Phase::Initialization,
            ModelState::ContinuousTimeMode => Phase::ContinuousTime,
            _ => Phase::Running,
        }
    }

    fn foreign_state(kind: FmuKind, state: ModelState) -> bool {
        match kind {
            FmuKind::CoSimulation => matches!(
                state,
                ModelState::EventMode | ModelState::ContinuousTimeMode
            ),
            FmuKind::ModelExchange => {
                matches!(state, ModelState::StepComplete | ModelState::StepFailed)
            }
        }
    }

    fn text(message: &str) -> String {
        logging::sanitize(message)
    }

    /// With the format "%s" and the text as its one variadic argument, so
    /// that a `%` in a message is never interpreted.
    unsafe fn emit(
        callback: fmi2CallbackLogger,
        environment: *mut c_void,
        instance_name: &CStr,
        status: fmi2Status,
        category: &CStr,
        text: &CStr,
    ) {
        let (name, format) = (instance_name.as_ptr(), c"%s".as_ptr());
        unsafe {
            callback(
                environment,
                name,
                status,
                category.as_ptr(),
                format,
                text.as_ptr(),
            )
        }
    }
}
