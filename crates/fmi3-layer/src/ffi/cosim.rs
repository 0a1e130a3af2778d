//! Co-Simulation: fmi3DoStep (see `instance::intermediate` for the
//! re-entrant intermediate updates), fmi3GetOutputDerivatives.

use super::*;

/// `noSetFMUStatePriorToCurrentPoint` is ignored (states are always kept).
/// Every output pointer must be valid; they are written whatever the status
/// (after a failure: no early return, the FMU's time).
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn do_step<M: FmiModel>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let (t, h) = (current_communication_point, communication_step_size);
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let Some(p) = (unsafe { instance_ptr::<Instance<M>>(c) }) else {
            return fmi3Status::fmi3Error;
        };
        let outputs = unsafe {
            (
                out_ref(event_handling_needed, "eventHandlingNeeded"),
                out_ref(terminate_simulation, "terminateSimulation"),
                out_ref(early_return, "earlyReturn"),
                out_ref(last_successful_time, "lastSuccessfulTime"),
            )
        };
        let checked = match &outputs {
            (Ok(_), Ok(_), Ok(_), Ok(_)) => Ok(()),
            (Err(f), ..) | (_, Err(f), ..) | (_, _, Err(f), _) | (.., Err(f)) => Err(f.clone()),
        };
        // SAFETY: `p` is a live instance and nothing here references it.
        let (status, end) = unsafe { Instance::<M>::do_step_raw(p, t, h, checked) };
        if let (Ok(ev), Ok(term), Ok(early), Ok(last)) = outputs {
            *ev = fmi3False;
            *term = fmi3False;
            *early = end.early_return.into();
            *last = end.last_successful_time;
        }
        status
    }));
    outcome.unwrap_or(fmi3Status::fmi3Fatal)
}
