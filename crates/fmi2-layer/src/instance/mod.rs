//! One FMU instance: the model, its calling-sequence state, its logger, its
//! FMU states. Every FMI call is one method taking Rust slices (the C pointer
//! handling is in `ffi`), run through [`Instance::run`], which checks the
//! state-machine table, traces the call, turns failures into logged statuses
//! and a panic into fmi2Fatal.
//!
//! Status and state policy (what the README's "guarantees" rely on):
//! - Argument and sequence errors (illegal call sequence, NULL array, unknown
//!   value reference, a value the model rejects, a communication point that
//!   does not match, h <= 0, a step past stopTime, an unknown log category, a
//!   foreign or freed FMU state pointer, corrupt serialized bytes): fmi2Error,
//!   and *nothing changes*: neither the model (multi-value sets are atomic)
//!   nor the calling-sequence state. The standard would allow the FMU to
//!   refuse further calls; we keep the instance usable from its last good
//!   state, so a host that continues gets consistent results.
//! - A failed setup/initialization call (e.g. parameters that admit no steady
//!   state): fmi2Error, model and state unchanged (the host may correct the
//!   parameters and call again, or fmi2Reset).
//! - fmi2DoStep, model reports Discard (the integrator could not reach t + h):
//!   fmi2Discard, state StepFailed; the model stays where it stopped and
//!   fmi2GetRealStatus(fmi2LastSuccessfulTime) returns that time. Legal next:
//!   Get*, GetStatus*, Terminate, Reset, Get/SetFMUstate, FreeInstance.
//! - fmi2DoStep, model reports Error: fmi2Error, state Error (standard: the
//!   simulation cannot continue); Get* return the last good values; legal next:
//!   Reset, SetFMUstate (restores the saved calling-sequence state too),
//!   FreeInstance. Models should report integration failures as Discard.
//! - A panic anywhere below an entry point: fmi2Fatal, state Fatal; nothing is
//!   legal any more except fmi2FreeInstance (always honoured, to free memory).

mod cosim;
mod derivatives;
mod fmu_state;
mod lifecycle;
mod model_exchange;
mod values;

use crate::logging::{sanitize, LogCategory, Logger};
use crate::state::{allowed, Call, Interface, ModelState};
use crate::types::*;
use fmi_core::snapshot::Registry;
use fmi_core::{check_experiment, FmiModel, ModelError, Phase, Severity, ValueReference};
use std::ffi::{CStr, CString};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A failed call: its status (Discard, Error or Fatal) and the cause. The
/// function name is prefixed by [`Instance::run`].
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub status: fmi2Status,
    pub message: String,
}

impl Failure {
    #[must_use]
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }
    #[must_use]
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Discard,
            message: message.into(),
        }
    }
    /// A model error; `Discard` is kept only where the standard allows it for
    /// the function (`discard_ok`), else it becomes an error.
    fn model(e: ModelError, discard_ok: bool, context: fmt::Arguments<'_>) -> Self {
        let status = match e.severity {
            Severity::Discard if discard_ok => fmi2Status::fmi2Discard,
            _ => fmi2Status::fmi2Error,
        };
        Self {
            status,
            message: format!("{context}{}", e.message),
        }
    }
}

/// The result of one call: `Ok(fmi2OK | fmi2Warning)` or a failure.
pub type CallResult<T = fmi2Status> = Result<T, Failure>;

/// The FMU type an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// Tolerance of fmi2DoStep's communication-point check: the host's
/// `currentCommunicationPoint` must equal the FMU's time up to
/// `64 eps |time|` (a few dozen roundings of a time computed differently by
/// host and FMU; at t = 1e6 s that is 1.4e-8 s) plus `1e-9 h` (a mismatch this
/// small changes the step length by a billionth). A mismatch within the
/// tolerance is harmless: the model steps from its own time to the host's
/// `t + h`, so no drift builds up.
#[must_use]
pub fn communication_tolerance(time: f64, h: f64) -> f64 {
    64.0 * f64::EPSILON * time.abs() + 1e-9 * h
}

/// One FMU instance (`fmi2Component` points to a boxed `Instance`).
#[repr(C)]
pub struct Instance<M: FmiModel> {
    /// First field: checked on every call to reject pointers that are not live
    /// instances of this layer (cleared on drop).
    magic: u64,
    state: ModelState,
    kind: FmuKind,
    log: Logger,
    model: M,
    stop_time: Option<f64>,
    fmu_states: Registry<ModelState, M>,
    /// Strings returned by fmi2GetString: valid until the next fmi2GetString.
    strings: Vec<CString>,
    resource_location: Option<CString>,
}

impl<M: FmiModel> Drop for Instance<M> {
    fn drop(&mut self) {
        // Volatile: a plain store to memory about to be freed may be elided.
        // SAFETY: `self.magic` is a valid, aligned u64.
        unsafe { std::ptr::write_volatile(&mut self.magic, 0) };
    }
}

impl<M: FmiModel> fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.log.instance_name())
            .field("state", &self.state)
            .field("time", &self.model.time())
            .finish_non_exhaustive()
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

fn need_len(what: &str, got: usize, want: usize) -> CallResult<()> {
    if got == want {
        Ok(())
    } else {
        Err(Failure::error(format!(
            "`{what}` has {got} elements, expected {want}"
        )))
    }
}

impl<M: FmiModel> Instance<M> {
    /// The value of the first field of a live instance.
    pub const MAGIC: u64 = u64::from_le_bytes(*b"FMI2inst");

    /// fmi2Instantiate after the C strings were read: `None` (with a logged
    /// reason) for an empty name, a wrong fmuType or GUID.
    #[must_use]
    pub fn instantiate(
        instance_name: Option<&CStr>,
        fmu_type: fmi2Type,
        guid: Option<&CStr>,
        resource_location: Option<&CStr>,
        callbacks: &fmi2CallbackFunctions,
        logging_on: bool,
    ) -> Option<Box<Self>> {
        let name = instance_name.map_or_else(|| c"(NULL)".to_owned(), CStr::to_owned);
        let log = Logger::new(callbacks, name, logging_on);
        let fail = |msg: String| {
            log.report(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {msg}"));
            None
        };
        match instance_name {
            None => return fail("instanceName is NULL".into()),
            Some(n) if n.to_bytes().iter().all(u8::is_ascii_whitespace) => {
                return fail(
                    "instanceName is empty (the standard asks for a non-blank name)".into(),
                )
            }
            Some(_) => {}
        }
        let kind = match fmu_type {
            fmi2Type::fmi2CoSimulation => FmuKind::CoSimulation,
            fmi2Type::fmi2ModelExchange => FmuKind::ModelExchange,
            other => {
                return fail(format!(
                    "invalid fmuType {} (0 = ModelExchange, 1 = CoSimulation)",
                    other.0
                ))
            }
        };
        match guid {
            None => return fail("fmuGUID is NULL".into()),
            Some(g) if g.to_bytes() != M::GUID.as_bytes() => {
                return fail(format!(
                    "fmuGUID \"{}\" does not match this FMU's GUID \"{}\" (modelDescription.xml and binary differ)",
                    sanitize(&g.to_string_lossy()),
                    M::GUID
                ))
            }
            Some(_) => {}
        }
        let model = match Self::fresh_model(kind) {
            Ok(m) => m,
            Err(e) => return fail(e.message),
        };
        let inst = Box::new(Self {
            magic: Self::MAGIC,
            state: ModelState::Instantiated,
            kind,
            log,
            model,
            stop_time: None,
            fmu_states: Registry::default(),
            strings: Vec::new(),
            resource_location: resource_location.map(CStr::to_owned),
        });
        inst.log.debug(
            LogCategory::All,
            format_args!(
                "fmi2Instantiate: {} instance of {} (resourceLocation {:?})",
                if kind == FmuKind::CoSimulation {
                    "co-simulation"
                } else {
                    "model-exchange"
                },
                M::MODEL_IDENTIFIER,
                inst.resource_location
            ),
        );
        Some(inst)
    }

    /// A model at its start values for an instance of type `kind`.
    fn fresh_model(kind: FmuKind) -> Result<M, ModelError> {
        let mut m = M::new();
        if kind == FmuKind::ModelExchange {
            m.enter_model_exchange()?;
        }
        Ok(m)
    }

    /// The FMU type of this instance.
    #[must_use]
    pub fn kind(&self) -> FmuKind {
        self.kind
    }

    /// Is this a live instance of this layer? (`magic` of a pointer from C.)
    #[must_use]
    pub fn is_live(&self) -> bool {
        self.magic == Self::MAGIC
    }

    #[must_use]
    pub fn state(&self) -> ModelState {
        self.state
    }

    #[must_use]
    pub fn model(&self) -> &M {
        &self.model
    }

    #[must_use]
    pub fn logger(&self) -> &Logger {
        &self.log
    }

    /// Number of FMU states not yet freed.
    #[must_use]
    pub fn live_fmu_states(&self) -> usize {
        self.fmu_states.len()
    }

    /// The resource location given to fmi2Instantiate.
    #[must_use]
    pub fn resource_location(&self) -> Option<&CStr> {
        self.resource_location.as_deref()
    }

    /// Run one call: interface and state-machine check, a `logAll` trace of
    /// the call (`args`), `f`, logging of a failure (prefixed with the function
    /// name), panic → fmi2Fatal. The only place that catches panics of the
    /// model for an existing instance.
    pub fn run(
        &mut self,
        call: Call,
        args: fmt::Arguments<'_>,
        f: impl FnOnce(&mut Self) -> CallResult,
    ) -> fmi2Status {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            self.log
                .debug(LogCategory::All, format_args!("{}({args})", call.name()));
            self.check_allowed(call)?;
            f(self)
        }));
        match outcome {
            Ok(Ok(status)) => match self.model.take_warning() {
                Some(w) => {
                    self.log
                        .report(fmi2Status::fmi2Warning, &format!("{}: {w}", call.name()));
                    status.max(fmi2Status::fmi2Warning)
                }
                None => status,
            },
            Ok(Err(fail)) => {
                self.log
                    .report(fail.status, &format!("{}: {}", call.name(), fail.message));
                fail.status
            }
            Err(payload) => {
                let what = payload
                    .downcast_ref::<&str>()
                    .map(|s| (*s).to_owned())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic".into());
                self.state = ModelState::Fatal;
                self.log.report(
                    fmi2Status::fmi2Fatal,
                    &format!(
                        "{}: internal error (panic: {what}); the instance is unusable, only fmi2FreeInstance is possible",
                        call.name()
                    ),
                );
                fmi2Status::fmi2Fatal
            }
        }
    }

    fn check_allowed(&self, call: Call) -> CallResult<()> {
        match (call.interface(), self.kind) {
            (Interface::ModelExchange, FmuKind::CoSimulation) => {
                return Err(Failure::error(
                    "not supported: Model Exchange (this instance is a Co-Simulation instance)",
                ))
            }
            (Interface::CoSimulation, FmuKind::ModelExchange) => {
                return Err(Failure::error(
                    "a Co-Simulation function called on a Model Exchange instance",
                ))
            }
            _ => {}
        }
        if allowed(call, self.state) {
            Ok(())
        } else if call == Call::CancelStep {
            Err(Failure::error(format!(
                "illegal call sequence: {} in state {} (fmi2DoStep is synchronous, no step is ever in progress)",
                call.name(),
                self.state
            )))
        } else {
            Err(Failure::error(format!(
                "illegal call sequence: {} in state {}",
                call.name(),
                self.state
            )))
        }
    }

    fn transition(&mut self, to: ModelState) {
        if self.state != to {
            self.log.debug(
                LogCategory::Events,
                format_args!("state {} -> {to}", self.state),
            );
            self.state = to;
        }
    }

    /// Apply `f` to a copy of the model and keep the copy only on success:
    /// "either every value is taken or none".
    fn atomically(&mut self, f: impl FnOnce(&mut M) -> CallResult<()>) -> CallResult<()> {
        let mut m = self.model.clone();
        f(&mut m)?;
        self.model = m;
        Ok(())
    }

    /// [`Self::atomically`] for calls that change more than one value; a single
    /// model call is atomic by the [`FmiModel`] contract (a failed `set_*` leaves
    /// the model unchanged), so the clone is spared on the hot path (one input
    /// per call, fmi2SetTime and fmi2SetContinuousStates in Model Exchange).
    fn atomically_if(
        &mut self,
        several: bool,
        f: impl FnOnce(&mut M) -> CallResult<()>,
    ) -> CallResult<()> {
        if several {
            self.atomically(f)
        } else {
            f(&mut self.model)
        }
    }
}
