//! One FMI 3.0 instance: `fmi_layer_core::Core` (the model, its
//! calling-sequence state, its logger, its FMU states; lifecycle, values,
//! FMU states and Model Exchange written once for both standards), the
//! Co-Simulation settings, and the calls only FMI 3.0 has, one file per
//! concern (intermediate update among them). Every FMI call is one method
//! taking Rust slices (the C pointer handling is in `ffi`), run through
//! [`fmi_layer_core::run`], which checks the state-machine table, traces the call,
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
//! - A call that succeeds but leaves a warning of the model
//!   (`FmiModel::take_warning`): fmi3Warning, the warning logged; in
//!   Intermediate Update Mode it waits until the step returns.
//! - A panic anywhere below an entry point: fmi3Fatal, state Fatal; nothing is
//!   legal any more except fmi3FreeInstance (honoured, to free memory).

mod cosim;
mod derivatives;
mod intermediate;
mod lifecycle;
mod model_exchange;
mod unsupported;
mod values;

pub use cosim::StepOutputs;
pub use model_exchange::DiscreteUpdate;

use crate::logging::{LogCategory, Logger};
use crate::standard::Fmi3;
use crate::state::{Call, ModelState};
use crate::types::*;
use fmi_core::{FmiModel, ModelError, Phase, Severity, ValueReference};
use fmi_layer_core::instance::{check_name, name_or_null};
use fmi_layer_core::Core;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmi_layer_core::{communication_tolerance, FmuKind};

/// A failed call: its status (Discard, Error or Fatal) and the cause. The
/// function name is prefixed by [`fmi_layer_core::run`].
pub type Failure = fmi_layer_core::Failure<fmi3Status>;

/// The result of one call: `Ok(fmi3OK | fmi3Warning)` or a failure.
pub type CallResult<T = fmi3Status> = fmi_layer_core::CallResult<fmi3Status, T>;

fn need_len(what: &str, got: usize, want: usize) -> CallResult<()> {
    fmi_layer_core::need_len::<Fmi3>(what, got, want)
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

/// One FMU instance (`fmi3Instance` points to a boxed `Instance`).
#[repr(C)]
pub struct Instance<M: FmiModel> {
    /// First field (see `fmi_layer_core::Layer`). In Intermediate Update Mode
    /// its model is a placeholder: the stepped model is behind `core.stepped`.
    core: Core<Fmi3, M>,
    cs: CoSimulation,
}

fmi_layer_core::layer_instance!(Instance, Fmi3);

/// The host's arguments of fmi3InstantiateCoSimulation that concern
/// Co-Simulation (read from C by `ffi`).
pub struct CoSimulationArgs<'a> {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required_intermediate_variables: &'a [ValueReference],
    pub intermediate_update: Option<fmi3IntermediateUpdateCallback>,
}

impl CoSimulation {
    /// The settings of `a`, or why this FMU cannot honour them.
    fn of<M: FmiModel>(a: CoSimulationArgs<'_>) -> Result<Self, String> {
        if a.event_mode_used {
            return Err(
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
            return Err(format!(
                "requiredIntermediateVariables: value reference {vr} is not a variable with \
                 intermediateUpdate=\"true\""
            ));
        }
        required.sort_unstable();
        required.dedup();
        let required_inputs = required
            .iter()
            .any(|&vr| M::intermediate_access(vr) == Some(fmi_core::IntermediateAccess::GetAndSet));
        Ok(Self {
            intermediate_update: a.intermediate_update,
            early_return_allowed: a.early_return_allowed,
            required,
            required_inputs,
        })
    }
}

impl<M: FmiModel> Instance<M> {
    /// The value of the first field of a live instance.
    pub const MAGIC: u64 = <Fmi3 as fmi_layer_core::Standard>::INSTANCE_MAGIC;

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
        let log = Logger::new(
            log_message,
            environment,
            name_or_null(instance_name),
            logging_on,
        );
        let fail = |log: &Logger, msg: String| {
            log.report_always(&format!("{}: {msg}", call.name()));
            None
        };
        if let Err(msg) =
            check_name(instance_name).and_then(|()| Core::<Fmi3, M>::check_token(token))
        {
            return fail(&log, msg);
        }
        let (kind, cosim) = match cs {
            None => (FmuKind::ModelExchange, CoSimulation::default()),
            Some(a) => match CoSimulation::of::<M>(a) {
                Ok(c) => (FmuKind::CoSimulation, c),
                Err(msg) => return fail(&log, msg),
            },
        };
        let model = match Core::<Fmi3, M>::fresh_model(kind) {
            Ok(m) => m,
            Err(e) => return fail(&log, e.message),
        };
        let inst = Box::new(Self {
            core: Core::new(kind, log, model, resource_path),
            cs: cosim,
        });
        inst.log.debug(
            LogCategory::All,
            format_args!(
                "{}: instance of {} (resourcePath {:?})",
                call.name(),
                M::MODEL_IDENTIFIER,
                inst.resources
            ),
        );
        Some(inst)
    }

    /// The resource path given to fmi3Instantiate*.
    #[must_use]
    pub fn resource_path(&self) -> Option<&CStr> {
        self.core.resources()
    }
}
