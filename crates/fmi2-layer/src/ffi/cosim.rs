//! Co-Simulation: fmi2DoStep (the derivatives and the status queries are
//! `fmi_layer_core::ffi`'s).

use super::*;

/// `noSetFMUStatePriorToCurrentPoint` is ignored (states are always kept).
pub unsafe extern "C" fn do_step<M: FmiModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    let (t, h) = (current_communication_point, communication_step_size);
    unsafe {
        with::<M>(
            c,
            Call::DoStep,
            format_args!("currentCommunicationPoint={t}, communicationStepSize={h}"),
            |i| i.do_step(t, h),
        )
    }
}
