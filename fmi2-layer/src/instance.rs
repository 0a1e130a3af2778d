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

use super::fmu_state::{self, Registry, Snapshot};
use super::logging::{sanitize, LogCategory, Logger};
use super::model::{check_experiment, Fmi2Model, ModelError, Phase, Severity, ValueReference};
use super::state::{allowed, Call, Interface, ModelState};
use super::types::*;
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
pub struct Instance<M: Fmi2Model> {
    /// First field: checked on every call to reject pointers that are not live
    /// instances of this layer (cleared on drop).
    magic: u64,
    state: ModelState,
    kind: FmuKind,
    log: Logger,
    model: M,
    stop_time: Option<f64>,
    fmu_states: Registry<M>,
    /// Strings returned by fmi2GetString: valid until the next fmi2GetString.
    strings: Vec<CString>,
    resource_location: Option<CString>,
}

impl<M: Fmi2Model> Drop for Instance<M> {
    fn drop(&mut self) {
        // Volatile: a plain store to memory about to be freed may be elided.
        // SAFETY: `self.magic` is a valid, aligned u64.
        unsafe { std::ptr::write_volatile(&mut self.magic, 0) };
    }
}

impl<M: Fmi2Model> fmt::Debug for Instance<M> {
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

impl<M: Fmi2Model> Instance<M> {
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
            Ok(Ok(status)) => status,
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
    /// model call is atomic by the [`Fmi2Model`] contract (a failed `set_*` leaves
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

    // ----------------------------------------------------------------- common

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&CStr]) -> CallResult {
        self.log
            .set_debug_logging(logging_on, categories)
            .map_err(Failure::error)?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        check_experiment(tolerance, start_time, stop_time)
            .map_err(|e| Failure::error(e.message))?;
        self.atomically(|m| {
            m.setup_experiment(tolerance, start_time, stop_time)
                .map_err(|e| Failure::model(e, false, format_args!("")))
        })?;
        self.stop_time = stop_time;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.atomically(|m| {
            m.enter_initialization()
                .map_err(|e| Failure::model(e, false, format_args!("")))
        })?;
        self.transition(ModelState::InitializationMode);
        Ok(fmi2Status::fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.atomically(|m| {
            m.exit_initialization()
                .map_err(|e| Failure::model(e, false, format_args!("")))
        })?;
        self.transition(match self.kind {
            FmuKind::CoSimulation => ModelState::StepComplete,
            FmuKind::ModelExchange => ModelState::EventMode,
        });
        Ok(fmi2Status::fmi2OK)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.transition(ModelState::Terminated);
        Ok(fmi2Status::fmi2OK)
    }

    /// Back to the start values (FMU states stay valid and owned).
    pub fn reset(&mut self) -> CallResult {
        self.model =
            Self::fresh_model(self.kind).map_err(|e| Failure::model(e, false, format_args!("")))?;
        self.stop_time = None;
        self.strings.clear();
        self.transition(ModelState::Instantiated);
        Ok(fmi2Status::fmi2OK)
    }

    // ------------------------------------------------------------- get / set

    fn get_each<T>(
        &self,
        vr: &[ValueReference],
        out: &mut [T],
        get: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> CallResult {
        need_len("value", out.len(), vr.len())?;
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            *o = get(&self.model, r)
                .map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    fn set_each<T: Copy>(
        &mut self,
        vr: &[ValueReference],
        values: &[T],
        set: impl Fn(&mut M, ValueReference, T, Phase) -> Result<(), ModelError>,
    ) -> CallResult {
        need_len("value", values.len(), vr.len())?;
        let ph = phase(self.state);
        self.atomically_if(vr.len() > 1, |m| {
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                set(m, r, v, ph)
                    .map_err(|e| Failure::model(e, true, format_args!("vr[{i}] = {r}: ")))?;
            }
            Ok(())
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_real(&self, vr: &[ValueReference], out: &mut [f64]) -> CallResult {
        self.get_each(vr, out, M::get_real)
    }

    pub fn get_integer(&self, vr: &[ValueReference], out: &mut [i32]) -> CallResult {
        self.get_each(vr, out, M::get_integer)
    }

    /// Booleans as fmi2True / fmi2False.
    pub fn get_boolean(&self, vr: &[ValueReference], out: &mut [fmi2Boolean]) -> CallResult {
        self.get_each(vr, out, |m, r| {
            m.get_boolean(r)
                .map(|b| if b { fmi2True } else { fmi2False })
        })
    }

    /// Writes pointers to NUL-terminated copies owned by the instance, valid
    /// until the next fmi2GetString (or fmi2Reset / fmi2FreeInstance).
    pub fn get_string(&mut self, vr: &[ValueReference], out: &mut [fmi2String]) -> CallResult {
        need_len("value", out.len(), vr.len())?;
        let mut strings = Vec::with_capacity(vr.len());
        for (i, &r) in vr.iter().enumerate() {
            let s = self
                .model
                .get_string(r)
                .map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
            let c = CString::new(s).map_err(|_| {
                Failure::error(format!(
                    "vr[{i}] = {r}: the string value contains a NUL byte"
                ))
            })?;
            strings.push(c);
        }
        for (o, s) in out.iter_mut().zip(&strings) {
            *o = s.as_ptr();
        }
        self.strings = strings;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn set_real(&mut self, vr: &[ValueReference], values: &[f64]) -> CallResult {
        self.set_each(vr, values, M::set_real)
    }

    pub fn set_integer(&mut self, vr: &[ValueReference], values: &[i32]) -> CallResult {
        self.set_each(vr, values, M::set_integer)
    }

    /// Any non-zero fmi2Boolean is true.
    pub fn set_boolean(&mut self, vr: &[ValueReference], values: &[fmi2Boolean]) -> CallResult {
        self.set_each(vr, values, |m, r, v, ph| {
            m.set_boolean(r, v != fmi2False, ph)
        })
    }

    pub fn set_string(&mut self, vr: &[ValueReference], values: &[&str]) -> CallResult {
        self.set_each(vr, values, M::set_string)
    }

    // ------------------------------------------------------------- FMU state

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    fn store(&mut self, slot: &mut fmi2FMUstate, s: Snapshot<M>) -> CallResult<()> {
        if slot.is_null() {
            *slot = self.fmu_states.insert(s);
            Ok(())
        } else if self.fmu_states.replace(*slot, s) {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "*FMUstate = {:p} is neither NULL nor a live FMU state of this instance (freed already, \
                 another instance's, or uninitialised)",
                *slot
            )))
        }
    }

    fn unknown_state(p: fmi2FMUstate) -> Failure {
        if p.is_null() {
            Failure::error("FMUstate is NULL")
        } else {
            Failure::error(format!("FMUstate {p:p} is not a live FMU state of this instance (freed already, or another instance's)"))
        }
    }

    /// A new state if `*slot` is NULL, else overwrites the live state `*slot`.
    pub fn get_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> CallResult {
        let s = self.snapshot();
        self.store(slot, s)?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn set_fmu_state(&mut self, p: fmi2FMUstate) -> CallResult {
        let s = self
            .fmu_states
            .get(p)
            .ok_or_else(|| Self::unknown_state(p))?
            .clone();
        self.model = s.model;
        self.stop_time = s.stop_time;
        self.transition(s.state);
        Ok(fmi2Status::fmi2OK)
    }

    /// `*slot == NULL` is a no-op; on success `*slot` becomes NULL.
    pub fn free_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> CallResult {
        if slot.is_null() {
            return Ok(fmi2Status::fmi2OK);
        }
        if !self.fmu_states.remove(*slot) {
            return Err(Self::unknown_state(*slot));
        }
        *slot = std::ptr::null_mut();
        Ok(fmi2Status::fmi2OK)
    }

    fn encoded(&self, p: fmi2FMUstate) -> CallResult<Vec<u8>> {
        let s = self
            .fmu_states
            .get(p)
            .ok_or_else(|| Self::unknown_state(p))?;
        fmu_state::encode(s).map_err(Failure::error)
    }

    pub fn serialized_fmu_state_size(&self, p: fmi2FMUstate, size: &mut usize) -> CallResult {
        *size = self.encoded(p)?.len();
        Ok(fmi2Status::fmi2OK)
    }

    /// `out` must have exactly the size fmi2SerializedFMUstateSize returned.
    pub fn serialize_fmu_state(&self, p: fmi2FMUstate, out: &mut [u8]) -> CallResult {
        let bytes = self.encoded(p)?;
        if out.len() != bytes.len() {
            return Err(Failure::error(format!(
                "size = {} differs from fmi2SerializedFMUstateSize = {}",
                out.len(),
                bytes.len()
            )));
        }
        out.copy_from_slice(&bytes);
        Ok(fmi2Status::fmi2OK)
    }

    /// Validates everything (see `fmu_state`); stores like fmi2GetFMUstate.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut fmi2FMUstate) -> CallResult {
        let s = fmu_state::decode::<M>(bytes).map_err(Failure::error)?;
        let foreign = match self.kind {
            FmuKind::CoSimulation => matches!(
                s.state,
                ModelState::EventMode | ModelState::ContinuousTimeMode
            ),
            FmuKind::ModelExchange => {
                matches!(s.state, ModelState::StepComplete | ModelState::StepFailed)
            }
        };
        let me = self.kind == FmuKind::ModelExchange;
        if s.model.is_model_exchange().is_some_and(|m| m != me) {
            return Err(Failure::error(format!(
                "serialized state is of a {} instance, this instance is {}",
                if me {
                    "Co-Simulation"
                } else {
                    "Model Exchange"
                },
                if me {
                    "Model Exchange"
                } else {
                    "Co-Simulation"
                },
            )));
        }
        if foreign {
            return Err(Failure::error(format!(
                "serialized state is in state {}, impossible for this instance's FMU type",
                s.state
            )));
        }
        self.store(slot, s)?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_directional_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        need_len("dvKnown", dv_known.len(), knowns.len())?;
        need_len("dvUnknown", dv_unknown.len(), unknowns.len())?;
        self.model
            .directional_derivative(unknowns, knowns, dv_known, dv_unknown)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(fmi2Status::fmi2OK)
    }

    // --------------------------------------------------------- co-simulation

    pub fn set_real_input_derivatives(
        &mut self,
        vr: &[ValueReference],
        order: &[i32],
        value: &[f64],
    ) -> CallResult {
        need_len("order", order.len(), vr.len())?;
        need_len("value", value.len(), vr.len())?;
        self.atomically_if(vr.len() > 1, |m| {
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(value).enumerate() {
                m.set_real_input_derivative(r, k, v).map_err(|e| {
                    Failure::model(e, false, format_args!("vr[{i}] = {r}, order {k}: "))
                })?;
            }
            Ok(())
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_real_output_derivatives(
        &self,
        vr: &[ValueReference],
        order: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        need_len("order", order.len(), vr.len())?;
        need_len("value", out.len(), vr.len())?;
        for (i, ((&r, &k), o)) in vr.iter().zip(order).zip(out.iter_mut()).enumerate() {
            *o = self.model.get_real_output_derivative(r, k).map_err(|e| {
                Failure::model(e, false, format_args!("vr[{i}] = {r}, order {k}: "))
            })?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// See the module documentation for the statuses; the new time is `t + h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let time = self.model.time();
        if !t.is_finite() {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t} is not finite"
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h} must be finite and > 0"
            )));
        }
        let tol = communication_tolerance(time, h);
        if (t - time).abs() > tol {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t:e} does not match the FMU's time {time:e} \
                 (difference {:e} > tolerance {tol:e})",
                t - time
            )));
        }
        let end = t + h;
        if end <= t {
            return Err(Failure::error(format!(
                "communicationStepSize = {h:e} is too small to advance time {t:e}"
            )));
        }
        if let Some(stop) = self.stop_time {
            if end > stop + communication_tolerance(stop, h) {
                return Err(Failure::error(format!(
                    "the step to t + h = {end:e} goes past stopTime = {stop:e}"
                )));
            }
        }
        match self.model.do_step(t, h) {
            Ok(()) => Ok(fmi2Status::fmi2OK),
            Err(e) => {
                let reached = self.model.time();
                let status = e.severity;
                let f = Failure::model(
                    e,
                    true,
                    format_args!("step from {t:e} by {h:e} stopped at t = {reached:e} (fmi2LastSuccessfulTime): "),
                );
                self.transition(match status {
                    Severity::Discard => ModelState::StepFailed,
                    Severity::Error => ModelState::Error,
                });
                Err(f)
            }
        }
    }

    /// Never legal (no step is ever in progress); kept for the table's sake.
    pub fn cancel_step(&mut self) -> CallResult {
        Err(Failure::error(
            "fmi2DoStep is synchronous, there is no step to cancel",
        ))
    }

    fn status_kind_error(&self, call: Call, kind: fmi2StatusKind) -> Failure {
        match kind.name() {
            None => Failure::error(format!("invalid fmi2StatusKind {}", kind.0)),
            Some("fmi2PendingStatus") => {
                Failure::error("fmi2PendingStatus: no step is pending (fmi2DoStep is synchronous)")
            }
            Some(n) => Failure::error(format!(
                "status kind {n} is not provided by {}",
                call.name()
            )),
        }
    }

    /// fmi2DoStepStatus: the status of the last step (steps are synchronous:
    /// fmi2Discard in StepFailed, else fmi2OK).
    pub fn get_status(&self, kind: fmi2StatusKind, out: &mut fmi2Status) -> CallResult {
        if kind != fmi2StatusKind::fmi2DoStepStatus {
            return Err(self.status_kind_error(Call::GetStatus, kind));
        }
        *out = if self.state == ModelState::StepFailed {
            fmi2Status::fmi2Discard
        } else {
            fmi2Status::fmi2OK
        };
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2LastSuccessfulTime: the model's time (where the last step ended or,
    /// after fmi2Discard, stopped).
    pub fn get_real_status(&self, kind: fmi2StatusKind, out: &mut f64) -> CallResult {
        if kind != fmi2StatusKind::fmi2LastSuccessfulTime {
            return Err(self.status_kind_error(Call::GetRealStatus, kind));
        }
        *out = self.model.time();
        Ok(fmi2Status::fmi2OK)
    }

    /// No integer status kind exists in FMI 2.0: always an error.
    pub fn get_integer_status(&self, kind: fmi2StatusKind, _out: &mut i32) -> CallResult {
        Err(self.status_kind_error(Call::GetIntegerStatus, kind))
    }

    /// fmi2Terminated: fmi2False (the FMU never asks to stop the simulation).
    pub fn get_boolean_status(&self, kind: fmi2StatusKind, out: &mut fmi2Boolean) -> CallResult {
        if kind != fmi2StatusKind::fmi2Terminated {
            return Err(self.status_kind_error(Call::GetBooleanStatus, kind));
        }
        *out = fmi2False;
        Ok(fmi2Status::fmi2OK)
    }

    /// Only fmi2PendingStatus is defined, and no step is ever pending.
    pub fn get_string_status(&self, kind: fmi2StatusKind, _out: &mut fmi2String) -> CallResult {
        Err(self.status_kind_error(Call::GetStringStatus, kind))
    }

    // -------------------------------------------------------- model exchange
    //
    // The calling sequence of FMI 2.0.4 section 3.2.3 (the legal states are
    // in `state::Call::legal_states`): fmi2ExitInitializationMode -> EventMode;
    // fmi2NewDiscreteStates stays in EventMode; fmi2EnterContinuousTimeMode
    // -> ContinuousTimeMode; fmi2EnterEventMode -> EventMode;
    // fmi2CompletedIntegratorStep stays in ContinuousTimeMode. The models
    // behind this layer have no events (no event indicators, no time events):
    // the event iteration ends at once and the integrator is never stopped.

    fn check_nx(&self, what: &str, nx: usize) -> CallResult<()> {
        let n = self.model.n_states();
        if nx == n {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{what} = {nx}, but the model has {n} continuous states"
            )))
        }
    }

    pub fn enter_event_mode(&mut self) -> CallResult {
        self.transition(ModelState::EventMode);
        Ok(fmi2Status::fmi2OK)
    }

    /// No discrete states, no events: the event iteration is complete.
    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult {
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2False,
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: fmi2False,
            nextEventTimeDefined: fmi2False,
            nextEventTime: 0.0,
        };
        Ok(fmi2Status::fmi2OK)
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.transition(ModelState::ContinuousTimeMode);
        Ok(fmi2Status::fmi2OK)
    }

    /// Never asks for an event or to terminate (no step events).
    pub fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut fmi2Boolean,
        terminate_simulation: &mut fmi2Boolean,
    ) -> CallResult {
        *enter_event_mode = fmi2False;
        *terminate_simulation = fmi2False;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(Failure::error(format!("time = {t} is not finite")));
        }
        self.atomically_if(false, |m| {
            m.set_time(t)
                .map_err(|e| Failure::model(e, false, format_args!("")))
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    /// Atomic: a rejected state vector (e.g. a NaN) leaves the states unchanged.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.check_nx("nx", x.len())?;
        self.atomically_if(false, |m| {
            m.set_states(x)
                .map_err(|e| Failure::model(e, false, format_args!("")))
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_derivatives(&self, dx: &mut [f64]) -> CallResult {
        self.check_nx("nx", dx.len())?;
        self.model
            .derivatives(dx)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(fmi2Status::fmi2OK)
    }

    /// The models behind this layer have no event indicators: `ni` must be 0.
    pub fn get_event_indicators(&self, indicators: &[f64]) -> CallResult {
        if indicators.is_empty() {
            Ok(fmi2Status::fmi2OK)
        } else {
            Err(Failure::error(format!(
                "ni = {}, but the model has 0 event indicators (numberOfEventIndicators=\"0\")",
                indicators.len()
            )))
        }
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> CallResult {
        self.check_nx("nx", x.len())?;
        self.model
            .get_states(x)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_nominals_of_continuous_states(&self, nominal: &mut [f64]) -> CallResult {
        self.check_nx("nx", nominal.len())?;
        self.model
            .nominals(nominal)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(fmi2Status::fmi2OK)
    }
}
