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

