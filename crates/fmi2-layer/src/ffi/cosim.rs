//! Co-Simulation: input and output derivatives, fmi2DoStep, the status queries.

use super::*;

pub unsafe extern "C" fn set_real_input_derivatives<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::SetRealInputDerivatives,
            format_args!("nvr={nvr}"),
            |i| {
                let vr = input(vr, nvr, "vr")?;
                let order = input(order, nvr, "order")?;
                let value = input(value, nvr, "value")?;
                i.set_real_input_derivatives(vr, order, value)
            },
        )
    }
}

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

macro_rules! status_getter {
    ($name:ident, $call:ident, $method:ident, $t:ty) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi2Component,
            s: fmi2StatusKind,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                with::<M>(c, Call::$call, format_args!("s={}", s.0), |i| {
                    let value = out_ref(value, "value")?;
                    i.$method(s, value)
                })
            }
        }
    };
}

status_getter!(get_status, GetStatus, get_status, fmi2Status);
status_getter!(get_real_status, GetRealStatus, get_real_status, fmi2Real);
status_getter!(
    get_integer_status,
    GetIntegerStatus,
    get_integer_status,
    fmi2Integer
);
status_getter!(
    get_boolean_status,
    GetBooleanStatus,
    get_boolean_status,
    fmi2Boolean
);
status_getter!(
    get_string_status,
    GetStringStatus,
    get_string_status,
    fmi2String
);
