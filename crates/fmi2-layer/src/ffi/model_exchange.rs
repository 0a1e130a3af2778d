//! Model Exchange, the C functions only FMI 2.0 has (the others are
//! `fmi_layer_core::ffi`'s): fmi2NewDiscreteStates, fmi2CompletedIntegratorStep.

use super::*;

pub unsafe extern "C" fn new_discrete_states<M: FmiModel>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::NewDiscreteStates, format_args!(""), |i| {
            let info = out_ref(event_info, "eventInfo")?;
            i.new_discrete_states(info)
        })
    }
}

/// `noSetFMUStatePriorToCurrentPoint` is ignored (states are always kept).
pub unsafe extern "C" fn completed_integrator_step<M: FmiModel>(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::CompletedIntegratorStep, format_args!(""), |i| {
            let ev = out_ref(enter_event_mode, "enterEventMode")?;
            let term = out_ref(terminate_simulation, "terminateSimulation")?;
            i.completed_integrator_step(ev, term)
        })
    }
}
