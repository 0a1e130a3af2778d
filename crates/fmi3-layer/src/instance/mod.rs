//! One FMI 3.0 instance: the model, its calling-sequence state, its logger,
//! its FMU states, the Co-Simulation settings. Every FMI call is one method
//! taking Rust slices (the C pointer handling is in `ffi`), run through
//! [`Instance::run`], which checks the state-machine table, traces the call,
//! turns failures into logged statuses and a panic into fmi3Fatal.
//!
//! Status and state policy (the FMI 2.0 layer's, which the README's
//! "guarantees" rely on):
//! - Argument and sequence errors (illegal call sequence, NULL array, wrong
//!   `nValues`, unknown value reference, a value the model rejects, a
//!   communication point that does not match, h <= 0, a step past stopTime,
//!   an unknown log category, a foreign or freed FMU state, corrupt serialized
//!   bytes, a function of a capability this FMU does not have): fmi3Error, and
//!   *nothing changes*, neither the model (multi-value sets are atomic) nor the
//!   calling-sequence state. The standard lets the FMU enter Terminated after
//!   fmi3Error; every call it then allows (fmi3Get*, fmi3SetFMUState,
//!   fmi3Reset, fmi3FreeInstance) is also legal in the state kept, and a host
//!   that continues gets consistent results.
//! - fmi3DoStep, model reports Discard (the integrator could not reach
//!   t + h): fmi3Discard, and the FMU is back at the communication point where
//!   the step started ("the FMU is in the same state as before the call",
//!   FMI 3.0 section 4.2.1), so the importer may retry with a smaller step.
//! - fmi3DoStep, model reports Error: fmi3Error, the model back at the
//!   communication point, state Terminated (the simulation cannot continue;
//!   fmi3SetFMUState or fmi3Reset restart it).
//! - A panic anywhere below an entry point: fmi3Fatal, state Fatal; nothing is
//!   legal any more except fmi3FreeInstance (honoured, to free memory).

mod cosim;
mod derivatives;
mod fmu_state;
mod intermediate;
mod lifecycle;
mod model_exchange;
mod unsupported;
mod values;

pub use cosim::StepOutputs;
pub use model_exchange::DiscreteUpdate;

use crate::logging::{sanitize, LogCategory, Logger};
use crate::state::{allowed, Call, Interface, ModelState};
use crate::types::*;
use fmi_core::snapshot::Registry;
use fmi_core::{FmiModel, ModelError, Phase, Severity, ValueReference};
use std::ffi::{CStr, CString};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A failed call: its status (Discard, Error or Fatal) and the cause. The
/// function name is prefixed by [`Instance::run`].
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub status: fmi3Status,
    pub message: String,
}

impl Failure {
    #[must_use]
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: fmi3Status::fmi3Error,
            message: message.into(),
        }
    }
    /// A model error; `Discard` is kept only where the standard allows it for
    /// the function (`discard_ok`), else it becomes an error.
    fn model(e: ModelError, discard_ok: bool, context: fmt::Arguments<'_>) -> Self {
        let status = match e.severity {
            Severity::Discard if discard_ok => fmi3Status::fmi3Discard,
            _ => fmi3Status::fmi3Error,
        };
        Self {
            status,
            message: format!("{context}{}", e.message),
        }
    }
}

/// The result of one call: `Ok(fmi3OK | fmi3Warning)` or a failure.
pub type CallResult<T = fmi3Status> = Result<T, Failure>;

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// Tolerance of fmi3DoStep's communication-point check (as in the FMI 2.0
/// layer): `64 eps |time| + 1e-9 h`. Within it the model steps from its own
/// time to the host's `t + h`, so no drift builds up.
#[must_use]
pub fn communication_tolerance(time: f64, h: f64) -> f64 {
    64.0 * f64::EPSILON * time.abs() + 1e-9 * h
}

/// What fmi3InstantiateCoSimulation set up.
#[derive(Debug, Default)]
struct CoSimulation {
    /// The importer's intermediate-update callback (NULL: none).
    intermediate_update: Option<fmi3IntermediateUpdateCallback>,
    /// `earlyReturnAllowed` (the FMU may then return early on request).
    early_return_allowed: bool,
    /// `requiredIntermediateVariables`, sorted, without duplicates.
    required: Vec<ValueReference>,
    /// Some of them may be set in Intermediate Update Mode (inputs).
    required_inputs: bool,
}

/// The model being stepped while the importer's intermediate-update callback
/// runs. The model lives in the frame of fmi3DoStep (moved out of the
/// instance, see `intermediate`); `model` is derived from the `&mut M` the
/// model handed to the hook and is used only until the callback returns.
struct View<M> {
    model: *mut M,
    get_allowed: bool,
    set_requested: bool,
}

/// One FMU instance (`fmi3Instance` points to a boxed `Instance`).
#[repr(C)]
pub struct Instance<M: FmiModel> {
    /// First field: checked on every call to reject pointers that are not live
    /// instances of this layer (cleared on drop).
    magic: u64,
    state: ModelState,
    kind: FmuKind,
    log: Logger,
    /// The model; in Intermediate Update Mode a placeholder (`M::new()`): the
    /// stepped model is behind `view`.
    model: M,
    stop_time: Option<f64>,
    fmu_states: Registry<ModelState, M>,
    /// Strings returned by fmi3GetString: valid until the next fmi3GetString.
    strings: Vec<CString>,
    resource_path: Option<CString>,
    cs: CoSimulation,
    /// Some exactly in Intermediate Update Mode.
    view: Option<View<M>>,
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
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

/// Where a `set_*` happens, for the model.
fn phase(state: ModelState) -> Phase {
    match state {
        ModelState::Instantiated | ModelState::ConfigurationMode => Phase::Instantiated,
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
            "`{what}` has {got} elements, expected {want} (every variable of this FMU is a scalar)"
        )))
    }
}

/// The text of a caught panic.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The host's arguments of fmi3InstantiateCoSimulation that concern
/// Co-Simulation (read from C by `ffi`).
pub struct CoSimulationArgs<'a> {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required_intermediate_variables: &'a [ValueReference],
    pub intermediate_update: Option<fmi3IntermediateUpdateCallback>,
}

impl<M: FmiModel> Instance<M> {
    /// The value of the first field of a live instance.
    pub const MAGIC: u64 = u64::from_le_bytes(*b"FMI3inst");

    /// fmi3InstantiateModelExchange / fmi3InstantiateCoSimulation after the C
    /// strings were read (`cs`: `None` for Model Exchange): `None` (with a
    /// logged reason) for an empty name, a wrong instantiation token or an
    /// argument this FMU cannot honour.
    #[must_use]
    pub fn instantiate(
        instance_name: Option<&CStr>,
        token: Option<&CStr>,
        resource_path: Option<&CStr>,
        logging_on: bool,
        environment: fmi3InstanceEnvironment,
        log_message: Option<fmi3LogMessageCallback>,
        cs: Option<CoSimulationArgs<'_>>,
    ) -> Option<Box<Self>> {
        let call = if cs.is_some() {
            Call::InstantiateCoSimulation
        } else {
            Call::InstantiateModelExchange
        };
        let name = instance_name.map_or_else(|| c"(NULL)".to_owned(), CStr::to_owned);
        let log = Logger::new(log_message, environment, name, logging_on);
        let fail = |msg: String| {
            log.report_instantiation_failure(&format!("{}: {msg}", call.name()));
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
        match token {
            None => return fail("instantiationToken is NULL".into()),
            Some(g) if g.to_bytes() != M::GUID.as_bytes() => {
                return fail(format!(
                    "instantiationToken \"{}\" does not match this FMU's \"{}\" (modelDescription.xml and binary differ)",
                    sanitize(&g.to_string_lossy()),
                    M::GUID
                ))
            }
            Some(_) => {}
        }
        let mut cosim = CoSimulation::default();
        let kind = match cs {
            None => FmuKind::ModelExchange,
            Some(a) => {
                if a.event_mode_used {
                    return fail(
                        "eventModeUsed = fmi3True, but this FMU has no Event Mode in Co-Simulation \
                         (hasEventMode=\"false\"): instantiate with eventModeUsed = fmi3False"
                            .into(),
                    );
                }
                let mut required = a.required_intermediate_variables.to_vec();
                if let Some(&vr) = required
                    .iter()
                    .find(|&&vr| M::intermediate_access(vr).is_none())
                {
                    return fail(format!(
                        "requiredIntermediateVariables: value reference {vr} is not a variable with \
                         intermediateUpdate=\"true\""
                    ));
                }
                required.sort_unstable();
                required.dedup();
                cosim.required_inputs = required.iter().any(|&vr| {
                    M::intermediate_access(vr) == Some(fmi_core::IntermediateAccess::GetAndSet)
                });
                cosim.required = required;
                cosim.intermediate_update = a.intermediate_update;
                cosim.early_return_allowed = a.early_return_allowed;
                FmuKind::CoSimulation
            }
        };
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
            resource_path: resource_path.map(CStr::to_owned),
            cs: cosim,
            view: None,
        });
        inst.log.debug(
            LogCategory::All,
            format_args!(
                "{}: instance of {} (resourcePath {:?})",
                call.name(),
                M::MODEL_IDENTIFIER,
                inst.resource_path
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

    /// The interface of this instance.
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

    /// The model (outside Intermediate Update Mode).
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

    /// The resource path given to fmi3Instantiate*.
    #[must_use]
    pub fn resource_path(&self) -> Option<&CStr> {
        self.resource_path.as_deref()
    }

    /// Run one call: interface and state-machine check, a `logAll` trace of
    /// the call (`args`), `f`, logging of a failure (prefixed with the function
    /// name), panic -> fmi3Fatal.
    pub fn run(
        &mut self,
        call: Call,
        args: fmt::Arguments<'_>,
        f: impl FnOnce(&mut Self) -> CallResult,
    ) -> fmi3Status {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            self.log
                .debug(LogCategory::All, format_args!("{}({args})", call.name()));
            self.check_allowed(call)?;
            f(self)
        }));
        match outcome {
            Ok(Ok(status)) => self.warn_if_asked(call, status),
            Ok(Err(fail)) => self.report(call, &fail),
            Err(payload) => self.fatal(call, &*payload),
        }
    }

    /// After a call that succeeded: a warning the model left (see
    /// [`FmiModel::take_warning`]) is logged and makes the status fmi3Warning.
    /// In Intermediate Update Mode the model is the stepped one's placeholder:
    /// its warnings wait until the step returns.
    fn warn_if_asked(&mut self, call: Call, status: fmi3Status) -> fmi3Status {
        if self.view.is_some() {
            return status;
        }
        match self.model.take_warning() {
            Some(w) => {
                self.log
                    .report(fmi3Status::fmi3Warning, &format!("{}: {w}", call.name()));
                status.max(fmi3Status::fmi3Warning)
            }
            None => status,
        }
    }

    /// Log a failure of `call` and return its status.
    fn report(&self, call: Call, fail: &Failure) -> fmi3Status {
        self.log
            .report(fail.status, &format!("{}: {}", call.name(), fail.message));
        fail.status
    }

    /// A caught panic: the instance becomes Fatal.
    fn fatal(&mut self, call: Call, payload: &(dyn std::any::Any + Send)) -> fmi3Status {
        self.state = ModelState::Fatal;
        self.view = None;
        self.log.report(
            fmi3Status::fmi3Fatal,
            &format!(
                "{}: internal error (panic: {}); the instance is unusable, only fmi3FreeInstance is possible",
                call.name(),
                panic_text(payload)
            ),
        );
        fmi3Status::fmi3Fatal
    }

    fn check_allowed(&self, call: Call) -> CallResult<()> {
        match (call.interface(), self.kind) {
            (Interface::ScheduledExecution, _) => {
                return Err(Failure::error(
                    "not supported: Scheduled Execution (this FMU implements Model Exchange and Co-Simulation)",
                ))
            }
            (Interface::ModelExchange, FmuKind::CoSimulation) => {
                return Err(Failure::error(
                    "a Model Exchange function called on a Co-Simulation instance",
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

    /// The model the values belong to now: in Intermediate Update Mode the
    /// one being stepped.
    fn current_model(&self) -> &M {
        match &self.view {
            // SAFETY: `view` is Some only while the model's hook runs the
            // importer's callback; the pointer comes from the hook's `&mut M`,
            // which is not used until the callback returns (see `intermediate`).
            Some(v) => unsafe { &*v.model },
            None => &self.model,
        }
    }

    /// [`Self::current_model`], mutable; a multi-value change on a copy kept
    /// only on success ("either every value is taken or none"). A single
    /// model call is atomic by the [`FmiModel`] contract (a failed `set_*`
    /// leaves the model unchanged), so the clone is spared then.
    fn change_model(
        &mut self,
        several: bool,
        f: impl FnOnce(&mut M) -> CallResult<()>,
    ) -> CallResult<()> {
        let target: &mut M = match &mut self.view {
            // SAFETY: as in `current_model`.
            Some(v) => unsafe { &mut *v.model },
            None => &mut self.model,
        };
        if several {
            let mut m = target.clone();
            f(&mut m)?;
            *target = m;
            Ok(())
        } else {
            f(target)
        }
    }

    /// Apply `f` to a copy of the model and keep it only on success.
    fn atomically(&mut self, f: impl FnOnce(&mut M) -> CallResult<()>) -> CallResult<()> {
        self.change_model(true, f)
    }
}
