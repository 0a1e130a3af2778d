//! FMI 3.0 as the shared instance (`fmi_layer_core`) sees it: [`Fmi3`], the
//! standard's status, states and table, its words, its logging policy.

use crate::fmu_state::MAGIC;
use crate::logging;
use crate::state::{allowed, Call, Interface, ModelState};
use crate::types::{fmi3LogMessageCallback, fmi3Status};
use fmi_core::Phase;
use fmi_layer_core::{DebugLogging, FmuKind, Standard, Status};
use std::ffi::{c_void, CStr};

impl Status for fmi3Status {
    const OK: Self = fmi3Status::fmi3OK;
    const WARNING: Self = fmi3Status::fmi3Warning;
    const DISCARD: Self = fmi3Status::fmi3Discard;
    const ERROR: Self = fmi3Status::fmi3Error;
    const FATAL: Self = fmi3Status::fmi3Fatal;
}

/// FMI 3.0 (Model Exchange and Co-Simulation).
#[derive(Debug)]
pub struct Fmi3;

impl Standard for Fmi3 {
    type Status = fmi3Status;
    type State = ModelState;
    type Call = Call;
    type LogCallback = fmi3LogMessageCallback;

    const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI3inst");
    const STATE_MAGIC: [u8; 8] = MAGIC;
    /// States an FMU state is never saved in (outside the standard's super state
    /// "FMU State Settable", or never left alive): a snapshot claiming one is corrupt.
    const NEVER_SAVED: &'static [ModelState] = &[
        ModelState::StartAndEnd,
        ModelState::ConfigurationMode,
        ModelState::ReconfigurationMode,
        ModelState::IntermediateUpdateMode,
        ModelState::Fatal,
    ];
    const PREFIX: &'static str = "fmi3";
    const FMU_STATE: &'static str = "FMUState";
    const VRS: &'static str = "valueReferences";
    const VALUES: &'static str = "values";
    const ORDERS: &'static str = "orders";
    const PARTIALS: [&'static str; 4] = ["unknowns", "knowns", "seed", "sensitivity"];
    const LEN_NOTE: &'static str = " (every variable of this FMU is a scalar)";
    const NX: &'static str = "nContinuousStates";
    const NI: &'static str = "nEventIndicators";
    const TOKEN: &'static str = "instantiationToken";
    const TOKEN_OF: &'static str = "this FMU's";
    const KIND_WORD: &'static str = "interface";
    const ME_ON_CS: &'static str = "a Model Exchange function called on a Co-Simulation instance";
    /// The logging policy: see `crate::logging`.
    const ALWAYS_LOGGED: &'static [fmi3Status] = &[fmi3Status::fmi3Error, fmi3Status::fmi3Fatal];
    const DEBUG_LOGGING: DebugLogging = DebugLogging::Switch;
    const DISCARD_ON_SET: bool = false;

    const INSTANTIATED: ModelState = ModelState::Instantiated;
    const INITIALIZATION_MODE: ModelState = ModelState::InitializationMode;
    const EVENT_MODE: ModelState = ModelState::EventMode;
    const CONTINUOUS_TIME_MODE: ModelState = ModelState::ContinuousTimeMode;
    const STEP_MODE: ModelState = ModelState::StepMode;
    const TERMINATED: ModelState = ModelState::Terminated;
    const FATAL: ModelState = ModelState::Fatal;

    fn string_name(k: usize, vr: u32) -> String {
        let _ = vr;
        format!("values[{k}]")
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

    fn phase(state: ModelState) -> Phase {
        match state {
            ModelState::Instantiated | ModelState::ConfigurationMode => Phase::Instantiated,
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
            FmuKind::ModelExchange => state == ModelState::StepMode,
        }
    }

    fn text(message: &str) -> String {
        logging::escape(message)
    }

    /// The callback names no instance: the environment tells the host which.
    unsafe fn emit(
        callback: fmi3LogMessageCallback,
        environment: *mut c_void,
        _instance_name: &CStr,
        status: fmi3Status,
        category: &CStr,
        text: &CStr,
    ) {
        unsafe { callback(environment, status, category.as_ptr(), text.as_ptr()) }
    }
}
