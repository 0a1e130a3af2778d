//! What a generic FMI layer needs of a model. Each layer (state machine,
//! logging, C ABI, FMU-state serialization) is written once against this
//! trait; a model implements it once and any layer exports it. The function
//! names in the documentation are FMI 2.0's; the FMI 3.0 layer maps its own
//! calls onto the same methods, plus the few of the marked "FMI 3.0" block
//! (all with defaults, so that an FMI 2.0 model compiles unchanged).

use serde::{de::DeserializeOwned, Serialize};

/// Where in the FMI calling sequence a `set_*` happens; the model decides from
/// causality/variability what may be set where (e.g. a tunable parameter, the
/// other parameters fixed, inputs continuous).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate / fmi2Reset, before fmi2EnterInitializationMode.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    Initialization,
    /// After fmi2ExitInitializationMode: Co-Simulation stepping, or Model
    /// Exchange event mode (tunable parameters may change).
    Running,
    /// Model Exchange continuous-time mode: FMI 2.0 allows only continuous inputs
    /// here; a tunable parameter waits for fmi2EnterEventMode.
    ContinuousTime,
}

/// How bad a model error is (maps to fmi2Discard / fmi2Error / fmi2Fatal).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The step could not be completed; the instance is still usable (fmi2Discard).
    Discard,
    /// The call failed; the instance keeps its last good state (fmi2Error).
    Error,
}

/// A failed model call: the message reaches the host's logger.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub severity: Severity,
    pub message: String,
}

impl ModelError {
    /// An fmi2Error with a message.
    #[must_use]
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            message: message.into(),
        }
    }
    /// An fmi2Discard with a message.
    #[must_use]
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Discard,
            message: message.into(),
        }
    }
}

/// The arguments of fmi2SetupExperiment that no model can use: a start time that
/// is not finite, a tolerance that is not in (0, 1), a stop time before the start.
/// The layer checks them before the model sees them; models that are also driven
/// directly (tests, tools) call it too.
pub fn check_experiment(
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Result<(), ModelError> {
    if !start_time.is_finite() {
        return Err(ModelError::error(format!(
            "startTime = {start_time} is not finite"
        )));
    }
    if let Some(tol) = tolerance {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(ModelError::error(format!(
                "tolerance = {tol} must be finite and > 0"
            )));
        }
        if tol >= 1.0 {
            return Err(ModelError::error(format!(
                "tolerance = {tol} must be < 1 (a relative tolerance)"
            )));
        }
    }
    if let Some(stop) = stop_time {
        if !(stop.is_finite() && stop >= start_time) {
            return Err(ModelError::error(format!(
                "stopTime = {stop} must be finite and >= startTime = {start_time}"
            )));
        }
    }
    Ok(())
}

/// What the importer asked for at an internal step of an FMI 3.0 step with
/// intermediate updates ([`FmiModel::do_step_with`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepControl {
    /// Go on to `t + h`.
    Continue,
    /// Return early at this time (FMI 3.0 `earlyReturnTime`): now if it is not
    /// after the step just taken, else when the integration reaches it.
    ReturnAt(f64),
}

/// How an intermediate variable (`intermediateUpdate="true"`) may be accessed
/// in FMI 3.0 Intermediate Update Mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntermediateAccess {
    /// An output (or other computed value): fmi3Get*, fmi3GetOutputDerivatives.
    Get,
    /// A continuous input: also fmi3Set* (when the FMU requests it).
    GetAndSet,
}

/// Value reference, as in modelDescription.xml.
pub type ValueReference = u32;

/// A model behind an FMI layer. Every method that changes the model must
/// leave it unchanged when it returns an error (validate, then store): single
/// calls are then atomic without a copy. The layer clones the model only to make
/// a multi-value `set_*` call atomic (either every value is taken or none), and
/// not even then where [`FmiModel::precheck_reals`] vouches for the values; so
/// `Clone` should not allocate. Serde for fmi2SerializeFMUstate.
pub trait FmiModel: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// The `guid` of modelDescription.xml, checked by fmi2Instantiate.
    const GUID: &'static str;
    /// The `modelIdentifier`.
    const MODEL_IDENTIFIER: &'static str;

    /// A model at the start values of modelDescription.xml (fmi2Instantiate, fmi2Reset).
    fn new() -> Self;
    /// fmi2SetupExperiment (tolerance, start time, stop time).
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ModelError>;
    /// fmi2EnterInitializationMode.
    fn enter_initialization(&mut self) -> Result<(), ModelError>;
    /// fmi2ExitInitializationMode: validate parameters, compute the initial state
    /// (e.g. `steady_init`).
    fn exit_initialization(&mut self) -> Result<(), ModelError>;

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: ValueReference, value: f64, phase: Phase) -> Result<(), ModelError>;
    /// A multi-value set of Reals checked without changing the model, so that the
    /// layer can spare the copy that makes the call atomic: `Some(Ok(()))` when
    /// `set_real` of each value in turn is certain to succeed, `Some(Err((i, e)))`
    /// with the error `set_real` of value `i` would return after the ones before it,
    /// `None` when the model cannot tell without setting them (the layer then sets
    /// them on a copy).
    fn precheck_reals(&self, _vr: &[ValueReference], _values: &[f64], _phase: Phase) -> MultiSet {
        None
    }
    /// A multi-value set of Reals applied as a whole, where the model can do
    /// that with fewer steps than value by value: the same checks in the same
    /// order, the same error for the same value (`Err((i, e))`: value `i`
    /// refused, the model unchanged), the same model after it. `None`: the
    /// model does not take this set at once; the layer sets the values one at
    /// a time.
    fn set_reals_at_once(
        &mut self,
        _vr: &[ValueReference],
        _values: &[f64],
        _phase: Phase,
    ) -> MultiSet {
        None
    }
    /// A warning that the last successful call left for the host (e.g. a value
    /// accepted outside its rated range, the model leaving its validity): the
    /// layer takes it after every call that succeeded, logs it with category
    /// `logStatusWarning` and returns the standard's Warning status. The
    /// model's state is what the call made of it either way.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError>;
    fn set_integer(
        &mut self,
        vr: ValueReference,
        value: i32,
        phase: Phase,
    ) -> Result<(), ModelError>;
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError>;
    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        phase: Phase,
    ) -> Result<(), ModelError>;
    /// String variables (a model without any answers every vr with an error).
    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError>;
    fn set_string(
        &mut self,
        vr: ValueReference,
        value: &str,
        phase: Phase,
    ) -> Result<(), ModelError>;

    /// fmi2SetRealInputDerivatives: `order` 1 supported (canInterpolateInputs).
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError>;
    /// fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder, 0 if unsupported → error).
    fn get_real_output_derivative(&self, vr: ValueReference, order: i32)
        -> Result<f64, ModelError>;

    /// Current model time [s].
    fn time(&self) -> f64;
    /// Advance from `time()` to `t + h` exactly (the layer has checked the
    /// communication point against `time()` and `h > 0`). On error the model
    /// stays at its last good state; `time()` then tells where it stopped
    /// (fmi2LastSuccessfulTime).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError>;

    /// fmi2GetDirectionalDerivative: `dv_unknown[i] = sum_j d unknowns[i] /
    /// d knowns[j] * dv_known[j]` (the layer has checked the lengths). Default:
    /// not supported (providesDirectionalDerivative="false").
    fn directional_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), ModelError> {
        let _ = (unknowns, knowns, dv_known, dv_unknown);
        Err(ModelError::error(
            "not supported by this model (providesDirectionalDerivative=\"false\")",
        ))
    }

    // ------------------------------------------------------ Model Exchange
    // Defaults: not supported (a Co-Simulation-only model compiles unchanged;
    // fmi2Instantiate of a Model Exchange instance then fails).

    /// fmi2Instantiate with fmuType fmi2ModelExchange: switch the new model
    /// (fresh from [`FmiModel::new`], also after fmi2Reset) to Model Exchange.
    fn enter_model_exchange(&mut self) -> Result<(), ModelError> {
        Err(ModelError::error(
            "not supported: Model Exchange (this FMU implements Co-Simulation only)",
        ))
    }
    /// Number of continuous states (the `nx` of the ME functions).
    fn n_states(&self) -> usize {
        0
    }
    /// fmi2GetContinuousStates (`x.len() == n_states()`, checked by the layer).
    fn get_states(&self, x: &mut [f64]) -> Result<(), ModelError> {
        let _ = x;
        Err(ModelError::error("not supported: Model Exchange"))
    }
    /// fmi2SetContinuousStates (`x.len() == n_states()`). On error nothing changes.
    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let _ = x;
        Err(ModelError::error("not supported: Model Exchange"))
    }
    /// The importer's integrator accepted the current time and states: the
    /// layer calls this at fmiXCompletedIntegratorStep, at fmiXEnterEventMode
    /// (an event is handled at the states the integrator stopped at) and after
    /// fmiXExitInitializationMode (the initial states). States set by
    /// fmiXSetContinuousStates alone may be trial iterates the integrator
    /// rejects; a check of the model's validity belongs here, its finding left
    /// for [`FmiModel::take_warning`]. Default: nothing to check.
    fn accept_states(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    /// fmi2SetTime (the layer has checked that `t` is finite).
    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        let _ = t;
        Err(ModelError::error("not supported: Model Exchange"))
    }
    /// fmi2GetDerivatives: `dx/dt` at the current time, states and inputs.
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        let _ = dx;
        Err(ModelError::error("not supported: Model Exchange"))
    }
    /// fmi2GetNominalsOfContinuousStates.
    fn nominals(&self, nominal: &mut [f64]) -> Result<(), ModelError> {
        let _ = nominal;
        Err(ModelError::error("not supported: Model Exchange"))
    }
    /// Number of event indicators (numberOfEventIndicators in FMI 2.0, the
    /// `<EventIndicator>` elements in FMI 3.0). Default 0: no kinks the
    /// importer's integrator has to stop at.
    fn n_event_indicators(&self) -> usize {
        0
    }
    /// fmi2GetEventIndicators: continuous functions of the state whose zeros are
    /// where the right-hand side has a kink or a jump (`z.len() ==
    /// n_event_indicators()`, checked by the layer).
    fn event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        let _ = z;
        Err(ModelError::error("not supported: event indicators"))
    }

    /// Whether this model was switched to Model Exchange by
    /// [`FmiModel::enter_model_exchange`] (`None`: the model does not say).
    /// fmi2DeSerializeFMUstate refuses a state of the other FMU type.
    fn is_model_exchange(&self) -> Option<bool> {
        None
    }

    // ================================================================ FMI 3.0
    // What only the FMI 3.0 layer asks for. Every method has a default (not
    // supported), so a model written for FMI 2.0 compiles unchanged; the FMI 2.0
    // layer never calls these.

    /// The value reference of the independent variable `time` in the model's
    /// FMI 3.0 description (FMI 3.0 requires exactly one; FMI 2.0 descriptions
    /// have none). The FMI 3.0 layer answers fmi3GetFloat64 for it with
    /// [`FmiModel::time`] and refuses to set it. `None`: no such variable.
    const INDEPENDENT_VR: Option<ValueReference> = None;

    /// fmi3GetAdjointDerivative: `sensitivity[j] = sum_i seed[i] * d unknowns[i]
    /// / d knowns[j]`, i.e. `J^T seed` for the Jacobian `J` of
    /// [`FmiModel::directional_derivative`] (the layer has checked the lengths:
    /// `seed.len() == unknowns.len()`, `sensitivity.len() == knowns.len()`).
    /// Default: not supported (providesAdjointDerivatives="false").
    fn adjoint_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), ModelError> {
        let _ = (unknowns, knowns, seed, sensitivity);
        Err(ModelError::error(
            "not supported by this model (providesAdjointDerivatives=\"false\")",
        ))
    }

    /// fmi3GetOutputDerivatives: the `order`-th time derivative of the output
    /// `vr` at the current time (Co-Simulation, `order >= 1`). Default: not
    /// supported (maxOutputDerivativeOrder="0"). FMI 2.0's
    /// [`FmiModel::get_real_output_derivative`] is a separate method so that
    /// each interface answers what its own description declares.
    fn output_derivative(&self, vr: ValueReference, order: i32) -> Result<f64, ModelError> {
        let _ = (vr, order);
        Err(ModelError::error(
            "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
        ))
    }

    /// Whether `vr` is an intermediate variable (`intermediateUpdate="true"`)
    /// and how the importer may access it in Intermediate Update Mode. Default:
    /// none (providesIntermediateUpdate="false").
    fn intermediate_access(vr: ValueReference) -> Option<IntermediateAccess> {
        let _ = vr;
        None
    }

    /// fmi3DoStep with an intermediate-update callback: like
    /// [`FmiModel::do_step`] (same contract, same result when `hook` changes
    /// nothing), but after every accepted internal step (the last one at
    /// `t + h`) the model calls `hook(self)` with its values at that step:
    /// [`FmiModel::time`] is the step's time, every `get_*` answers for it. The
    /// hook may set inputs (`set_real`, phase [`Phase::Running`]); they hold from
    /// that time on and are continuous changes (FMI 3.0 section 4.1.1: the
    /// integrator need not restart). [`StepControl::ReturnAt`] asks to stop
    /// early: the model returns at `max(time(), at)` (never past `t + h`), so
    /// `time()` then tells where it stopped. The hook never runs inside a
    /// borrow of the model's internals (it gets `&mut Self`). Default:
    /// `do_step`, no internal steps reported (providesIntermediateUpdate="false").
    fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        hook: &mut dyn FnMut(&mut Self) -> StepControl,
    ) -> Result<(), ModelError> {
        let _ = hook;
        self.do_step(t, h)
    }
    // ============================================================ end FMI 3.0

    /// Check a model restored by fmi2DeSerializeFMUstate (the bytes passed the
    /// layer's checksum, but may come from a crafted file): state values
    /// finite, parameters in range, ... Default: accept.
    fn validate_restored(&self) -> Result<(), ModelError> {
        Ok(())
    }
}

/// What a model's precheck of a multi-value set says (see
/// [`FmiModel::precheck_reals`]): `Ok(true)` when the set must go through a copy
/// of the model to be atomic, `Ok(false)` when it may be done in place (one value,
/// or the precheck vouches), `Err((i, e))` when value `i` is refused.
pub fn needs_copy(
    n: usize,
    precheck: impl FnOnce() -> MultiSet,
) -> Result<bool, (usize, ModelError)> {
    if n <= 1 {
        return Ok(false);
    }
    match precheck() {
        Some(Ok(())) => Ok(false),
        Some(Err(refused)) => Err(refused),
        None => Ok(true),
    }
}

/// What a model says of a multi-value set that it checks
/// ([`FmiModel::precheck_reals`]) or takes at once ([`FmiModel::set_reals_at_once`]):
/// `None`, it leaves the set to the layer; `Some(Ok(()))`, vouched for or done;
/// `Some(Err((i, e)))`, value `i` refused with `e`.
pub type MultiSet = Option<Result<(), (usize, ModelError)>>;

/// The set at once of the value types that are always set value by value.
pub fn not_at_once<M, T>(_: &mut M, _: &[ValueReference], _: &[T], _: Phase) -> MultiSet {
    None
}

/// The precheck of the value types whose multi-value sets always go through a copy.
pub fn no_precheck<M, T>(_: &M, _: &[ValueReference], _: &[T], _: Phase) -> MultiSet {
    None
}
