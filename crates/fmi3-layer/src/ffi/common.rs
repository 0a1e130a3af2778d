//! fmi3GetVersion, instantiation and freeing, fmi3EnterInitializationMode
//! (the lifecycle calls both standards share are `fmi_layer_core::ffi`'s).

use super::*;
use crate::instance::CoSimulationArgs;

#[must_use]
pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// `NULL` instead of a panic, a bad argument or a refused instantiation.
fn boxed<M: FmiModel>(made: std::thread::Result<Option<Box<Instance<M>>>>) -> fmi3Instance {
    match made {
        Ok(Some(b)) => Box::into_raw(b).cast(),
        _ => std::ptr::null_mut(),
    }
}

pub unsafe extern "C" fn instantiate_model_exchange<M: FmiModel>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    boxed(catch_unwind(AssertUnwindSafe(|| unsafe {
        Instance::<M>::instantiate(
            c_str(instance_name),
            c_str(instantiation_token),
            c_str(resource_path),
            logging_on.is_true(),
            instance_environment,
            log_message,
            None,
        )
    })))
}

#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn instantiate_co_simulation<M: FmiModel>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    boxed(catch_unwind(AssertUnwindSafe(|| unsafe {
        let required = match input(
            required_intermediate_variables,
            n_required_intermediate_variables,
            "requiredIntermediateVariables",
        ) {
            Ok(r) => r,
            Err(f) => {
                let name =
                    c_str(instance_name).map_or_else(|| c"(NULL)".to_owned(), CStr::to_owned);
                crate::logging::Logger::new(log_message, instance_environment, name, true)
                    .report_always(&format!("fmi3InstantiateCoSimulation: {}", f.message));
                return None;
            }
        };
        Instance::<M>::instantiate(
            c_str(instance_name),
            c_str(instantiation_token),
            c_str(resource_path),
            logging_on.is_true(),
            instance_environment,
            log_message,
            Some(CoSimulationArgs {
                event_mode_used: event_mode_used.is_true(),
                early_return_allowed: early_return_allowed.is_true(),
                required_intermediate_variables: required,
                intermediate_update,
            }),
        )
    })))
}

/// Scheduled Execution is not implemented: NULL, with the reason logged.
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn instantiate_scheduled_execution<M: FmiModel>(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _clock_update: Option<fmi3ClockUpdateCallback>,
    _lock_preemption: Option<fmi3LockPreemptionCallback>,
    _unlock_preemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name =
            unsafe { c_str(instance_name) }.map_or_else(|| c"(NULL)".to_owned(), CStr::to_owned);
        crate::logging::Logger::new(log_message, instance_environment, name, true).report_always(
            "fmi3InstantiateScheduledExecution: not supported: Scheduled Execution (this FMU \
                 implements Model Exchange and Co-Simulation)",
        );
    }));
    std::ptr::null_mut()
}
