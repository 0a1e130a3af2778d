//! `export_fmi2!(Model)`: the 44 exported C functions of `fmi2Functions.h`
//! for one model type, each a one-line shim onto the generic function of
//! [`crate::ffi`]. Invoke it once per cdylib, at crate level or in any module:
//!
//! ```ignore
//! fmi2_layer::export_fmi2!(valve::fmu::Valve);
//! ```
//!
//! The expansion also checks, at compile time, that every generated function
//! has exactly the type of the header's `fmi2XxxTYPE` typedef. The form
//! `export_fmi2!(@unexported Model)` generates the same functions without
//! `#[no_mangle]` (for tests that call the shims in a binary that already
//! links the exported ones).

/// Export the FMI 2.0 C API for a type implementing `fmi_core::FmiModel`
/// (see the module documentation of [`crate::exports`]).
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__fmi2_functions!([#[unsafe(no_mangle)]] $model);
    };
    (@unexported $model:ty) => {
        $crate::__fmi2_functions!([] $model);
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ([$(#[$attr:meta])*] $model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use $crate::ffi;
            use $crate::state::Call;
            use $crate::types::*;
            use ::std::ffi::c_char;

            type M = $model;
            type I = $crate::instance::Instance<M>;
            use $crate::__core::ffi as shared;
            use $crate::__core::Core;

            $(#[$attr])* pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                ffi::get_types_platform()
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                ffi::get_version()
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { shared::set_debug_logging::<I>(c, Call::SetDebugLogging, (loggingOn, loggingOn != fmi2False), nCategories, categories) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean, loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    ffi::instantiate::<M>(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn)
                }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { shared::free_instance::<I>(c, Call::FreeInstance) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean, stopTime: fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::experiment::<I>(c, Call::SetupExperiment, (toleranceDefined != fmi2False).then_some(tolerance), startTime, (stopTimeDefined != fmi2False).then_some(stopTime), |i, tol, start, stop| i.setup_experiment(tol, start, stop, false)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::EnterInitializationMode, |i| i.enter_initialization_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::ExitInitializationMode, |i| i.exit_initialization_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::Terminate, |i| i.terminate()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::Reset, |i| i.reset()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::get_values::<I, _>(c, Call::GetReal, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.get_real(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { shared::get_values::<I, _>(c, Call::GetInteger, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.get_integer(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { shared::get_values::<I, _>(c, Call::GetBoolean, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.get_boolean(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { shared::get_values::<I, _>(c, Call::GetString, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.get_string(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::set_values::<I, _>(c, Call::SetReal, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.set_real(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { shared::set_values::<I, _>(c, Call::SetInteger, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.set_integer(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { shared::set_values::<I, _>(c, Call::SetBoolean, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.set_boolean(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { shared::set_strings::<I>(c, Call::SetString, format_args!("nvr={nvr}"), (vr, nvr), (value, nvr), |i, vr, v| i.set_string(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { shared::get_fmu_state::<I>(c, Call::GetFMUstate, FMUstate) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
                unsafe { shared::set_fmu_state::<I>(c, Call::SetFMUstate, FMUstate) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { shared::free_fmu_state::<I>(c, Call::FreeFMUstate, FMUstate) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize,
            ) -> fmi2Status {
                unsafe { shared::serialized_fmu_state_size::<I>(c, Call::SerializedFMUstateSize, FMUstate, size) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize,
            ) -> fmi2Status {
                unsafe { shared::serialize_fmu_state::<I>(c, Call::SerializeFMUstate, FMUstate, serializedState.cast(), size) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { shared::deserialize_fmu_state::<I>(c, Call::DeSerializeFMUstate, serializedState.cast(), size, FMUstate) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize,
                vKnown_ref: *const fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    shared::partial_derivative::<I>(c, Call::GetDirectionalDerivative, format_args!("nUnknown={nUnknown}, nKnown={nKnown}"), (vUnknown_ref, nUnknown), (vKnown_ref, nKnown), (dvKnown, nKnown), (dvUnknown, nUnknown), |i, u, k, s, o| i.get_directional_derivative(u, k, s, o))
                }
            }

            // Model Exchange
            $(#[$attr])* pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::EnterEventMode, |i| i.enter_event_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component, eventInfo: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::NewDiscreteStates, format_args!(""), eventInfo, "eventInfo", |i, info| i.new_discrete_states(info)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::EnterContinuousTimeMode, |i| i.enter_continuous_time_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component, noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean, terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    shared::completed_integrator_step::<I, _>(c, Call::CompletedIntegratorStep, enterEventMode, terminateSimulation)
                }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { shared::set_time::<I>(c, Call::SetTime, time) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component, x: *const fmi2Real, nx: usize,
            ) -> fmi2Status {
                unsafe { shared::set_continuous_states::<I>(c, Call::SetContinuousStates, x, nx, "x") }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component, derivatives: *mut fmi2Real, nx: usize,
            ) -> fmi2Status {
                unsafe { shared::state_vector::<I>(c, Call::GetDerivatives, derivatives, nx, ("nx", "derivatives"), Core::get_derivatives) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize,
            ) -> fmi2Status {
                unsafe { shared::state_vector::<I>(c, Call::GetEventIndicators, eventIndicators, ni, ("ni", "eventIndicators"), Core::get_event_indicators) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component, x: *mut fmi2Real, nx: usize,
            ) -> fmi2Status {
                unsafe { shared::state_vector::<I>(c, Call::GetContinuousStates, x, nx, ("nx", "x"), Core::get_continuous_states) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize,
            ) -> fmi2Status {
                unsafe { shared::state_vector::<I>(c, Call::GetNominalsOfContinuousStates, x_nominal, nx, ("nx", "x_nominal"), Core::get_nominals_of_continuous_states) }
            }

            // Co-Simulation
            $(#[$attr])* pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                order: *const fmi2Integer, value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::input_derivatives::<I>(c, Call::SetRealInputDerivatives, format_args!("nvr={nvr}"), (vr, nvr), order, value, |i, vr, k, v| i.set_real_input_derivatives(vr, k, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                order: *const fmi2Integer, value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::output_derivatives::<I>(c, Call::GetRealOutputDerivatives, format_args!("nvr={nvr}"), (vr, nvr), order, (value, nvr), |i, vr, k, v| i.get_real_output_derivatives(vr, k, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    ffi::do_step::<M>(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint)
                }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { shared::simple::<I>(c, Call::CancelStep, |i| i.cancel_step()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::GetStatus, format_args!("s={}", s.0), value, "value", |i, v| i.get_status(s, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::GetRealStatus, format_args!("s={}", s.0), value, "value", |i, v| i.get_real_status(s, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::GetIntegerStatus, format_args!("s={}", s.0), value, "value", |i, v| i.get_integer_status(s, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::GetBooleanStatus, format_args!("s={}", s.0), value, "value", |i, v| i.get_boolean_status(s, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { shared::out_value::<I, _>(c, Call::GetStringStatus, format_args!("s={}", s.0), value, "value", |i, v| i.get_string_status(s, v)) }
            }

            /// Compile-time pin: each function has its header typedef's type.
            const _: () = {
                let _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
                let _: fmi2GetVersionTYPE = fmi2GetVersion;
                let _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
                let _: fmi2InstantiateTYPE = fmi2Instantiate;
                let _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
                let _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
                let _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
                let _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
                let _: fmi2TerminateTYPE = fmi2Terminate;
                let _: fmi2ResetTYPE = fmi2Reset;
                let _: fmi2GetRealTYPE = fmi2GetReal;
                let _: fmi2GetIntegerTYPE = fmi2GetInteger;
                let _: fmi2GetBooleanTYPE = fmi2GetBoolean;
                let _: fmi2GetStringTYPE = fmi2GetString;
                let _: fmi2SetRealTYPE = fmi2SetReal;
                let _: fmi2SetIntegerTYPE = fmi2SetInteger;
                let _: fmi2SetBooleanTYPE = fmi2SetBoolean;
                let _: fmi2SetStringTYPE = fmi2SetString;
                let _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
                let _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
                let _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
                let _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
                let _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
                let _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
                let _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
                let _: fmi2EnterEventModeTYPE = fmi2EnterEventMode;
                let _: fmi2NewDiscreteStatesTYPE = fmi2NewDiscreteStates;
                let _: fmi2EnterContinuousTimeModeTYPE = fmi2EnterContinuousTimeMode;
                let _: fmi2CompletedIntegratorStepTYPE = fmi2CompletedIntegratorStep;
                let _: fmi2SetTimeTYPE = fmi2SetTime;
                let _: fmi2SetContinuousStatesTYPE = fmi2SetContinuousStates;
                let _: fmi2GetDerivativesTYPE = fmi2GetDerivatives;
                let _: fmi2GetEventIndicatorsTYPE = fmi2GetEventIndicators;
                let _: fmi2GetContinuousStatesTYPE = fmi2GetContinuousStates;
                let _: fmi2GetNominalsOfContinuousStatesTYPE = fmi2GetNominalsOfContinuousStates;
                let _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
                let _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
                let _: fmi2DoStepTYPE = fmi2DoStep;
                let _: fmi2CancelStepTYPE = fmi2CancelStep;
                let _: fmi2GetStatusTYPE = fmi2GetStatus;
                let _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
                let _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
                let _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
                let _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
            };
        }
        pub use __fmi2_exports::*;
    };
}
