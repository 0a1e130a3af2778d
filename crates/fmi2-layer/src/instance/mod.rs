//! One FMI 2.0 instance: `fmi_layer_core::Core` (the model, its
//! calling-sequence state, its logger, its FMU states; lifecycle, values,
//! FMU states and Model Exchange written once for both standards) and the
//! calls only FMI 2.0 has, one file per concern. Every FMI call is one method
//! taking Rust slices (the C pointer handling is in `ffi`), run through
//! [`fmi_layer_core::run`], which checks the state-machine table, traces the call,
//! turns failures into logged statuses and a panic into fmi2Fatal.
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
//! - A call that succeeds but leaves a warning of the model
//!   (`FmiModel::take_warning`): fmi2Warning, the warning logged.
//! - A panic anywhere below an entry point: fmi2Fatal, state Fatal; nothing is
//!   legal any more except fmi2FreeInstance (always honoured, to free memory).

mod cosim;
mod model_exchange;
mod values;

use crate::logging::{logger, LogCategory};
use crate::standard::Fmi2;
use crate::state::{Call, ModelState};
use crate::types::*;
use fmi_core::{FmiModel, Severity, ValueReference};
use fmi_layer_core::instance::{check_name, name_or_null};
use fmi_layer_core::Core;
use std::ffi::CStr;

pub use fmi_layer_core::{communication_tolerance, FmuKind};

/// A failed call: its status (Discard, Error or Fatal) and the cause. The
/// function name is prefixed by [`fmi_layer_core::run`].
pub type Failure = fmi_layer_core::Failure<fmi2Status>;

/// The result of one call: `Ok(fmi2OK | fmi2Warning)` or a failure.
pub type CallResult<T = fmi2Status> = fmi_layer_core::CallResult<fmi2Status, T>;

fn need_len(what: &str, got: usize, want: usize) -> CallResult<()> {
    fmi_layer_core::need_len::<Fmi2>(what, got, want)
}

/// One FMU instance (`fmi2Component` points to a boxed `Instance`).
#[repr(C)]
pub struct Instance<M: FmiModel> {
    core: Core<Fmi2, M>,
}

fmi_layer_core::layer_instance!(Instance, Fmi2);

impl<M: FmiModel> Instance<M> {
    /// The value of the first field of a live instance.
    pub const MAGIC: u64 = <Fmi2 as fmi_layer_core::Standard>::INSTANCE_MAGIC;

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
        let log = logger(callbacks, name_or_null(instance_name), logging_on);
        let fail = |log: &crate::logging::Logger, msg: String| {
            log.report(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {msg}"));
            None
        };
        if let Err(msg) = check_name(instance_name) {
            return fail(&log, msg);
        }
        let kind = match fmu_type {
            fmi2Type::fmi2CoSimulation => FmuKind::CoSimulation,
            fmi2Type::fmi2ModelExchange => FmuKind::ModelExchange,
            other => {
                return fail(
                    &log,
                    format!(
                        "invalid fmuType {} (0 = ModelExchange, 1 = CoSimulation)",
                        other.0
                    ),
                )
            }
        };
        if let Err(msg) = Core::<Fmi2, M>::check_token(guid) {
            return fail(&log, msg);
        }
        let model = match Core::<Fmi2, M>::fresh_model(kind) {
            Ok(m) => m,
            Err(e) => return fail(&log, e.message),
        };
        let inst = Box::new(Self {
            core: Core::new(kind, log, model, resource_location),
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
                inst.resources
            ),
        );
        Some(inst)
    }

    /// The resource location given to fmi2Instantiate.
    #[must_use]
    pub fn resource_location(&self) -> Option<&CStr> {
        self.core.resources()
    }
}
