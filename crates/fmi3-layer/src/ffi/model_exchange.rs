//! Model Exchange, the C function only FMI 3.0 has (the others are
//! `fmi_layer_core::ffi`'s): fmi3UpdateDiscreteStates (common to both
//! interfaces).

use super::*;
use crate::instance::DiscreteUpdate;

#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn update_discrete_states<M: FmiModel>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        with::<M>(c, Call::UpdateDiscreteStates, format_args!(""), |i| {
            let need = out_ref(discrete_states_need_update, "discreteStatesNeedUpdate")?;
            let term = out_ref(terminate_simulation, "terminateSimulation")?;
            let nominals = out_ref(
                nominals_of_continuous_states_changed,
                "nominalsOfContinuousStatesChanged",
            )?;
            let values = out_ref(
                values_of_continuous_states_changed,
                "valuesOfContinuousStatesChanged",
            )?;
            let defined = out_ref(next_event_time_defined, "nextEventTimeDefined")?;
            let next = out_ref(next_event_time, "nextEventTime")?;
            let mut u = DiscreteUpdate::default();
            let status = i.update_discrete_states(&mut u)?;
            *need = u.discrete_states_need_update.into();
            *term = u.terminate_simulation.into();
            *nominals = u.nominals_of_continuous_states_changed.into();
            *values = u.values_of_continuous_states_changed.into();
            *defined = u.next_event_time.is_some().into();
            *next = u.next_event_time.unwrap_or(0.0);
            Ok(status)
        })
    }
}
