//! The C side of every `fmi2*` function, generic over the model: reads the C
//! arguments (NULL and alignment checks, slices), finds the instance, and calls
//! the matching [`Instance`] method through [`Instance::run`]. The exported
//! `#[no_mangle]` symbols (macro `export_fmi2!`) are one-line shims onto these.
//!
//! Rules, for every function:
//! - No panic crosses `extern "C"`: everything runs under `catch_unwind`
//!   (a panic is fmi2Fatal and marks the instance Fatal).
//! - A NULL (or otherwise unrecognised) `fmi2Component` is fmi2Error without
//!   touching anything (there is no logger to tell).
//! - A NULL array with its length 0 is fine and never dereferenced; a NULL
//!   array with a length > 0 is fmi2Error with a message naming the argument.
//! - Arrays must not overlap (FMI's contract); a call on one instance must not
//!   run concurrently with another call on the same instance (the standard's
//!   rule); different instances are fully independent.
//!
//! # Safety
//! Every function here is `unsafe`: it trusts the host for what cannot be
//! checked (a non-NULL pointer points to as many elements as its length says,
//! strings are NUL-terminated, the component is one we returned and did not
//! free yet).

#![allow(clippy::missing_safety_doc)] // the module's "# Safety" section covers every function

use super::instance::Instance;
use super::state::Call;
use super::types::*;
use fmi_core::FmiModel;
use fmi_layer_core::ffi::{instance, utf8};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

fmi_layer_core::layer_ffi!(Instance, fmi2Status);

// ------------------------------------------------------------------- common

#[must_use]
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

#[must_use]
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

pub unsafe extern "C" fn set_debug_logging<M: FmiModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::SetDebugLogging,
            format_args!("loggingOn={logging_on}, nCategories={n_categories}"),
            |i| {
                let names = c_strings(categories, n_categories, "categories")?;
                i.set_debug_logging(logging_on != fmi2False, &names)
            },
        )
    }
}

pub unsafe extern "C" fn instantiate<M: FmiModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // FMI 2.0: the callbacks must not be NULL; without them there is no
        // logger to report to.
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        let callbacks = unsafe { *functions };
        let inst = unsafe {
            Instance::<M>::instantiate(
                c_str(instance_name),
                fmu_type,
                c_str(fmu_guid),
                c_str(fmu_resource_location),
                &callbacks,
                logging_on != fmi2False,
            )
        };
        inst.map_or(std::ptr::null_mut(), |b| Box::into_raw(b).cast())
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// Frees the instance and every FMU state it still owns, in any state
/// (also Fatal). NULL or unrecognised pointers are ignored.
pub unsafe extern "C" fn free_instance<M: FmiModel>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = unsafe { instance::<Instance<M>>(c) } {
            inst.logger().debug(
                super::logging::LogCategory::All,
                format_args!("fmi2FreeInstance()"),
            );
            drop(unsafe { Box::from_raw(inst as *mut Instance<M>) });
        }
    }));
}

pub unsafe extern "C" fn setup_experiment<M: FmiModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let tol = (tolerance_defined != fmi2False).then_some(tolerance);
    let stop = (stop_time_defined != fmi2False).then_some(stop_time);
    unsafe {
        with::<M>(
            c,
            Call::SetupExperiment,
            format_args!(
                "tolerance={}, startTime={start_time}, stopTime={}",
                Defined(tol),
                Defined(stop)
            ),
            |i| i.setup_experiment(tol, start_time, stop, false),
        )
    }
}

pub unsafe extern "C" fn enter_initialization_mode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::EnterInitializationMode, format_args!(""), |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe extern "C" fn exit_initialization_mode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::ExitInitializationMode, format_args!(""), |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe extern "C" fn terminate<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, Call::Terminate, format_args!(""), |i| i.terminate()) }
}

pub unsafe extern "C" fn reset<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, Call::Reset, format_args!(""), |i| i.reset()) }
}

// ---------------------------------------------------------------- get / set

macro_rules! getter {
    ($name:ident, $call:ident, $method:ident, $t:ty) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                with::<M>(c, Call::$call, format_args!("nvr={nvr}"), |i| {
                    let vr = input(vr, nvr, "vr")?;
                    let value = output(value, nvr, "value")?;
                    i.$method(vr, value)
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $call:ident, $method:ident, $t:ty) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            unsafe {
                with::<M>(c, Call::$call, format_args!("nvr={nvr}"), |i| {
                    let vr = input(vr, nvr, "vr")?;
                    let value = input(value, nvr, "value")?;
                    i.$method(vr, value)
                })
            }
        }
    };
}

getter!(get_real, GetReal, get_real, fmi2Real);
getter!(get_integer, GetInteger, get_integer, fmi2Integer);
getter!(get_boolean, GetBoolean, get_boolean, fmi2Boolean);
getter!(get_string, GetString, get_string, fmi2String);
setter!(set_real, SetReal, set_real, fmi2Real);
setter!(set_integer, SetInteger, set_integer, fmi2Integer);
setter!(set_boolean, SetBoolean, set_boolean, fmi2Boolean);

pub unsafe extern "C" fn set_string<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::SetString, format_args!("nvr={nvr}"), |i| {
            let vr = input(vr, nvr, "vr")?;
            let strings = c_strings(value, nvr, "value")?;
            let texts: Vec<&str> = utf8(&strings, |k| format!("value[{k}] (vr {})", vr[k]))?;
            i.set_string(vr, &texts)
        })
    }
}

// ---------------------------------------------------------------- FMU state

pub unsafe extern "C" fn get_fmu_state<M: FmiModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::GetFMUstate, format_args!(""), |i| {
            let slot = out_ref(state, "FMUstate")?;
            i.get_fmu_state(slot)
        })
    }
}

pub unsafe extern "C" fn set_fmu_state<M: FmiModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::SetFMUstate,
            format_args!("FMUstate={state:p}"),
            |i| i.set_fmu_state(state),
        )
    }
}

pub unsafe extern "C" fn free_fmu_state<M: FmiModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::FreeFMUstate, format_args!(""), |i| {
            // A NULL `FMUstate*` frees nothing, like a NULL `*FMUstate`.
            if state.is_null() {
                return Ok(fmi2Status::fmi2OK);
            }
            let slot = out_ref(state, "FMUstate")?;
            i.free_fmu_state(slot)
        })
    }
}

pub unsafe extern "C" fn serialized_fmu_state_size<M: FmiModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::SerializedFMUstateSize,
            format_args!("FMUstate={state:p}"),
            |i| {
                let size = out_ref(size, "size")?;
                i.serialized_fmu_state_size(state, size)
            },
        )
    }
}

pub unsafe extern "C" fn serialize_fmu_state<M: FmiModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::SerializeFMUstate,
            format_args!("FMUstate={state:p}, size={size}"),
            |i| {
                let out = output(serialized.cast::<u8>(), size, "serializedState")?;
                i.serialize_fmu_state(state, out)
            },
        )
    }
}

pub unsafe extern "C" fn deserialize_fmu_state<M: FmiModel>(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::DeSerializeFMUstate,
            format_args!("size={size}"),
            |i| {
                let bytes = input(serialized.cast::<u8>(), size, "serializedState")?;
                let slot = out_ref(state, "FMUstate")?;
                i.deserialize_fmu_state(bytes, slot)
            },
        )
    }
}

pub unsafe extern "C" fn get_directional_derivative<M: FmiModel>(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::GetDirectionalDerivative,
            format_args!("nUnknown={n_unknown}, nKnown={n_known}"),
            |i| {
                let unknowns = input(v_unknown_ref, n_unknown, "vUnknown_ref")?;
                let knowns = input(v_known_ref, n_known, "vKnown_ref")?;
                let dv_known = input(dv_known, n_known, "dvKnown")?;
                let dv_unknown = output(dv_unknown, n_unknown, "dvUnknown")?;
                i.get_directional_derivative(unknowns, knowns, dv_known, dv_unknown)
            },
        )
    }
}

// ------------------------------------------------------------ co-simulation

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

pub unsafe extern "C" fn get_real_output_derivatives<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::GetRealOutputDerivatives,
            format_args!("nvr={nvr}"),
            |i| {
                let vr = input(vr, nvr, "vr")?;
                let order = input(order, nvr, "order")?;
                let value = output(value, nvr, "value")?;
                i.get_real_output_derivatives(vr, order, value)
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

pub unsafe extern "C" fn cancel_step<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, Call::CancelStep, format_args!(""), |i| i.cancel_step()) }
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

// ----------------------------------------------------------- model exchange

pub unsafe extern "C" fn enter_event_mode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::EnterEventMode, format_args!(""), |i| {
            i.enter_event_mode()
        })
    }
}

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

pub unsafe extern "C" fn enter_continuous_time_mode<M: FmiModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::EnterContinuousTimeMode, format_args!(""), |i| {
            i.enter_continuous_time_mode()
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

pub unsafe extern "C" fn set_time<M: FmiModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::SetTime, format_args!("time={time}"), |i| {
            i.set_time(time)
        })
    }
}

pub unsafe extern "C" fn set_continuous_states<M: FmiModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::SetContinuousStates, format_args!("nx={nx}"), |i| {
            let x = input(x, nx, "x")?;
            i.set_continuous_states(x)
        })
    }
}

pub unsafe extern "C" fn get_derivatives<M: FmiModel>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::GetDerivatives, format_args!("nx={nx}"), |i| {
            let dx = output(derivatives, nx, "derivatives")?;
            i.get_derivatives(dx)
        })
    }
}

pub unsafe extern "C" fn get_event_indicators<M: FmiModel>(
    c: fmi2Component,
    event_indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::GetEventIndicators, format_args!("ni={ni}"), |i| {
            let ind = output(event_indicators, ni, "eventIndicators")?;
            i.get_event_indicators(ind)
        })
    }
}

pub unsafe extern "C" fn get_continuous_states<M: FmiModel>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::GetContinuousStates, format_args!("nx={nx}"), |i| {
            let x = output(x, nx, "x")?;
            i.get_continuous_states(x)
        })
    }
}

pub unsafe extern "C" fn get_nominals_of_continuous_states<M: FmiModel>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::GetNominalsOfContinuousStates,
            format_args!("nx={nx}"),
            |i| {
                let n = output(x_nominal, nx, "x_nominal")?;
                i.get_nominals_of_continuous_states(n)
            },
        )
    }
}
