//! `export_fmi3!(Model)`: the 75 exported C functions of `fmi3Functions.h`
//! for one model type, each a one-line shim onto the generic function of
//! [`crate::ffi`]. Invoke it once per cdylib, at crate level or in any module:
//!
//! ```ignore
//! fmi3_layer::export_fmi3!(valve::fmu::Valve);
//! ```
//!
//! The expansion also checks, at compile time, that every generated function
//! has exactly the type of the header's `fmi3XxxTYPE` typedef (which the test
//! `tests/header` pins to `headers/fmi3FunctionTypes.h`). The form
//! `export_fmi3!(@unexported Model)` generates the same functions without
//! `#[no_mangle]` (for tests that call the shims directly).

/// Export the FMI 3.0 C API for a type implementing `fmi_core::FmiModel`
/// (see the module documentation of [`crate::exports`]).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__fmi3_functions!([#[unsafe(no_mangle)]] $model);
    };
    (@unexported $model:ty) => {
        $crate::__fmi3_functions!([] $model);
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ([$(#[$attr:meta])*] $model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        mod __fmi3_exports {
            use super::*;
            use $crate::ffi;
            use $crate::types::*;
            use ::std::ffi::c_char;

            type M = $model;
            type I = $crate::instance::Instance<M>;
            use $crate::__core::ffi as shared;
            use $crate::__core::Core;
            use $crate::state::Call;

            $(#[$attr])* pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                ffi::get_version()
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3Boolean, nCategories: usize, categories: *const fmi3String) -> fmi3Status {
                unsafe { shared::set_debug_logging::<I>(instance, Call::SetDebugLogging, (loggingOn.0, loggingOn.is_true()), nCategories, categories) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>) -> fmi3Instance {
                unsafe { ffi::instantiate_model_exchange::<M>(instanceName, instantiationToken, resourcePath, visible, loggingOn, instanceEnvironment, logMessage) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean, requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>, intermediateUpdate: Option<fmi3IntermediateUpdateCallback>) -> fmi3Instance {
                unsafe { ffi::instantiate_co_simulation::<M>(instanceName, instantiationToken, resourcePath, visible, loggingOn, eventModeUsed, earlyReturnAllowed, requiredIntermediateVariables, nRequiredIntermediateVariables, instanceEnvironment, logMessage, intermediateUpdate) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: Option<fmi3LogMessageCallback>, clockUpdate: Option<fmi3ClockUpdateCallback>, lockPreemption: Option<fmi3LockPreemptionCallback>, unlockPreemption: Option<fmi3UnlockPreemptionCallback>) -> fmi3Instance {
                unsafe { ffi::instantiate_scheduled_execution::<M>(instanceName, instantiationToken, resourcePath, visible, loggingOn, instanceEnvironment, logMessage, clockUpdate, lockPreemption, unlockPreemption) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { shared::free_instance::<I>(instance, Call::FreeInstance) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterInitializationMode(instance: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status {
                unsafe { shared::experiment::<I>(instance, Call::EnterInitializationMode, toleranceDefined.is_true().then_some(tolerance), startTime, stopTimeDefined.is_true().then_some(stopTime), |i, tol, start, stop| i.enter_initialization_mode(tol, start, stop)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::ExitInitializationMode, |i| i.exit_initialization_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::EnterEventMode, |i| i.enter_event_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::Terminate, |i| i.terminate()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::Reset, |i| i.reset()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float32, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetFloat32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("Float32", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float64, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetFloat64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_float64(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int8, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetInt8, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("Int8", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt8, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetUInt8, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("UInt8", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int16, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetInt16, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("Int16", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt16, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetUInt16, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("UInt16", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int32, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetInt32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_int32(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt32, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetUInt32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("UInt32", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int64, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetInt64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("Int64", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt64, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetUInt64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_none("UInt64", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Boolean, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetBoolean, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_boolean(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3String, nValues: usize) -> fmi3Status {
                unsafe { shared::get_values::<I, _>(instance, Call::GetString, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.get_string(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) -> fmi3Status {
                unsafe { ffi::get_binary::<M>(instance, valueReferences, nValueReferences, valueSizes, values, nValues) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetClock(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Clock) -> fmi3Status {
                unsafe { ffi::get_clock::<M>(instance, valueReferences, nValueReferences, values) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float32, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetFloat32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("Float32", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float64, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetFloat64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_float64(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int8, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetInt8, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("Int8", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt8, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetUInt8, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("UInt8", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int16, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetInt16, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("Int16", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt16, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetUInt16, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("UInt16", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int32, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetInt32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_int32(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt32, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetUInt32, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("UInt32", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int64, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetInt64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("Int64", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt64, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetUInt64, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_none("UInt64", vr, v.len())) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Boolean, nValues: usize) -> fmi3Status {
                unsafe { shared::set_values::<I, _>(instance, Call::SetBoolean, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_boolean(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3String, nValues: usize) -> fmi3Status {
                unsafe { shared::set_strings::<I>(instance, Call::SetString, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), (values, nValues), |i, vr, v| i.set_string(vr, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, valueSizes: *const usize, values: *const fmi3Binary, nValues: usize) -> fmi3Status {
                unsafe { ffi::set_binary::<M>(instance, valueReferences, nValueReferences, valueSizes, values, nValues) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetClock(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Clock) -> fmi3Status {
                unsafe { ffi::set_clock::<M>(instance, valueReferences, nValueReferences, values) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(instance: fmi3Instance, valueReference: fmi3ValueReference, nDependencies: *mut usize) -> fmi3Status {
                unsafe { ffi::get_number_of_variable_dependencies::<M>(instance, valueReference, nDependencies) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetVariableDependencies(instance: fmi3Instance, dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize, independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut usize, dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize) -> fmi3Status {
                unsafe { ffi::get_variable_dependencies::<M>(instance, dependent, elementIndicesOfDependent, independents, elementIndicesOfIndependents, dependencyKinds, nDependencies) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::get_fmu_state::<I>(instance, Call::GetFMUState, FMUState) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
                unsafe { shared::set_fmu_state::<I>(instance, Call::SetFMUState, FMUState) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::free_fmu_state::<I>(instance, Call::FreeFMUState, FMUState) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status {
                unsafe { shared::serialized_fmu_state_size::<I>(instance, Call::SerializedFMUStateSize, FMUState, size) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status {
                unsafe { shared::serialize_fmu_state::<I>(instance, Call::SerializeFMUState, FMUState, serializedState, size) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::deserialize_fmu_state::<I>(instance, Call::DeserializeFMUState, serializedState, size, FMUState) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetDirectionalDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status {
                unsafe { shared::partial_derivative::<I>(instance, Call::GetDirectionalDerivative, format_args!("nUnknowns={nUnknowns}, nKnowns={nKnowns}, nSeed={nSeed}, nSensitivity={nSensitivity}"), (unknowns, nUnknowns), (knowns, nKnowns), (seed, nSeed), (sensitivity, nSensitivity), |i, u, k, s, o| i.get_directional_derivative(u, k, s, o)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetAdjointDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status {
                unsafe { shared::partial_derivative::<I>(instance, Call::GetAdjointDerivative, format_args!("nUnknowns={nUnknowns}, nKnowns={nKnowns}, nSeed={nSeed}, nSensitivity={nSensitivity}"), (unknowns, nUnknowns), (knowns, nKnowns), (seed, nSeed), (sensitivity, nSensitivity), |i, u, k, s, o| i.get_adjoint_derivative(u, k, s, o)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::EnterConfigurationMode, |i| i.enter_configuration_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::ExitConfigurationMode, |i| i.exit_configuration_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetIntervalDecimal(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status {
                unsafe { ffi::get_interval_decimal::<M>(instance, valueReferences, nValueReferences, intervals, qualifiers) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetIntervalFraction(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status {
                unsafe { ffi::get_interval_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions, qualifiers) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetShiftDecimal(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *mut fmi3Float64) -> fmi3Status {
                unsafe { ffi::get_shift_decimal::<M>(instance, valueReferences, nValueReferences, shifts) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetShiftFraction(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status {
                unsafe { ffi::get_shift_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetIntervalDecimal(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals: *const fmi3Float64) -> fmi3Status {
                unsafe { ffi::set_interval_decimal::<M>(instance, valueReferences, nValueReferences, intervals) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetIntervalFraction(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status {
                unsafe { ffi::set_interval_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetShiftDecimal(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *const fmi3Float64) -> fmi3Status {
                unsafe { ffi::set_shift_decimal::<M>(instance, valueReferences, nValueReferences, shifts) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetShiftFraction(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status {
                unsafe { ffi::set_shift_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::EvaluateDiscreteStates, |i| i.evaluate_discrete_states()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3UpdateDiscreteStates(instance: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status {
                unsafe { ffi::update_discrete_states::<M>(instance, discreteStatesNeedUpdate, terminateSimulation, nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged, nextEventTimeDefined, nextEventTime) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::EnterContinuousTimeMode, |i| i.enter_continuous_time_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3CompletedIntegratorStep(instance: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> fmi3Status {
                unsafe { shared::completed_integrator_step::<I, _>(instance, Call::CompletedIntegratorStep, enterEventMode, terminateSimulation) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                unsafe { shared::set_time::<I>(instance, Call::SetTime, time) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetContinuousStates(instance: fmi3Instance, continuousStates: *const fmi3Float64, nContinuousStates: usize) -> fmi3Status {
                unsafe { shared::set_continuous_states::<I>(instance, Call::SetContinuousStates, continuousStates, nContinuousStates, "continuousStates") }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(instance: fmi3Instance, derivatives: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status {
                unsafe { shared::state_vector::<I>(instance, Call::GetContinuousStateDerivatives, derivatives, nContinuousStates, ("n", "derivatives"), Core::get_derivatives) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetEventIndicators(instance: fmi3Instance, eventIndicators: *mut fmi3Float64, nEventIndicators: usize) -> fmi3Status {
                unsafe { shared::state_vector::<I>(instance, Call::GetEventIndicators, eventIndicators, nEventIndicators, ("n", "eventIndicators"), Core::get_event_indicators) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetContinuousStates(instance: fmi3Instance, continuousStates: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status {
                unsafe { shared::state_vector::<I>(instance, Call::GetContinuousStates, continuousStates, nContinuousStates, ("n", "continuousStates"), Core::get_continuous_states) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, nominals: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status {
                unsafe { shared::state_vector::<I>(instance, Call::GetNominalsOfContinuousStates, nominals, nContinuousStates, ("n", "nominals"), Core::get_nominals_of_continuous_states) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize) -> fmi3Status {
                unsafe { shared::out_value::<I, _>(instance, Call::GetNumberOfEventIndicators, format_args!(""), nEventIndicators, "nEventIndicators", |i, n| i.get_number_of_event_indicators(n)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize) -> fmi3Status {
                unsafe { shared::out_value::<I, _>(instance, Call::GetNumberOfContinuousStates, format_args!(""), nContinuousStates, "nContinuousStates", |i, n| i.get_number_of_continuous_states(n)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { shared::simple::<I>(instance, Call::EnterStepMode, |i| i.enter_step_mode()) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetOutputDerivatives(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize) -> fmi3Status {
                unsafe { shared::output_derivatives::<I>(instance, Call::GetOutputDerivatives, format_args!("nValueReferences={nValueReferences}, nValues={nValues}"), (valueReferences, nValueReferences), orders, (values, nValues), |i, vr, k, v| i.get_output_derivatives(vr, k, v)) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status {
                unsafe { ffi::do_step::<M>(instance, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint, eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime) }
            }
            $(#[$attr])* pub unsafe extern "C" fn fmi3ActivateModelPartition(instance: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status {
                unsafe { ffi::activate_model_partition::<M>(instance, clockReference, activationTime) }
            }

            /// Compile-time pin: each function has its header typedef's type.
            const _: () = {
                let _: fmi3GetVersionTYPE = fmi3GetVersion;
                let _: fmi3SetDebugLoggingTYPE = fmi3SetDebugLogging;
                let _: fmi3InstantiateModelExchangeTYPE = fmi3InstantiateModelExchange;
                let _: fmi3InstantiateCoSimulationTYPE = fmi3InstantiateCoSimulation;
                let _: fmi3InstantiateScheduledExecutionTYPE = fmi3InstantiateScheduledExecution;
                let _: fmi3FreeInstanceTYPE = fmi3FreeInstance;
                let _: fmi3EnterInitializationModeTYPE = fmi3EnterInitializationMode;
                let _: fmi3ExitInitializationModeTYPE = fmi3ExitInitializationMode;
                let _: fmi3EnterEventModeTYPE = fmi3EnterEventMode;
                let _: fmi3TerminateTYPE = fmi3Terminate;
                let _: fmi3ResetTYPE = fmi3Reset;
                let _: fmi3GetFloat32TYPE = fmi3GetFloat32;
                let _: fmi3GetFloat64TYPE = fmi3GetFloat64;
                let _: fmi3GetInt8TYPE = fmi3GetInt8;
                let _: fmi3GetUInt8TYPE = fmi3GetUInt8;
                let _: fmi3GetInt16TYPE = fmi3GetInt16;
                let _: fmi3GetUInt16TYPE = fmi3GetUInt16;
                let _: fmi3GetInt32TYPE = fmi3GetInt32;
                let _: fmi3GetUInt32TYPE = fmi3GetUInt32;
                let _: fmi3GetInt64TYPE = fmi3GetInt64;
                let _: fmi3GetUInt64TYPE = fmi3GetUInt64;
                let _: fmi3GetBooleanTYPE = fmi3GetBoolean;
                let _: fmi3GetStringTYPE = fmi3GetString;
                let _: fmi3GetBinaryTYPE = fmi3GetBinary;
                let _: fmi3GetClockTYPE = fmi3GetClock;
                let _: fmi3SetFloat32TYPE = fmi3SetFloat32;
                let _: fmi3SetFloat64TYPE = fmi3SetFloat64;
                let _: fmi3SetInt8TYPE = fmi3SetInt8;
                let _: fmi3SetUInt8TYPE = fmi3SetUInt8;
                let _: fmi3SetInt16TYPE = fmi3SetInt16;
                let _: fmi3SetUInt16TYPE = fmi3SetUInt16;
                let _: fmi3SetInt32TYPE = fmi3SetInt32;
                let _: fmi3SetUInt32TYPE = fmi3SetUInt32;
                let _: fmi3SetInt64TYPE = fmi3SetInt64;
                let _: fmi3SetUInt64TYPE = fmi3SetUInt64;
                let _: fmi3SetBooleanTYPE = fmi3SetBoolean;
                let _: fmi3SetStringTYPE = fmi3SetString;
                let _: fmi3SetBinaryTYPE = fmi3SetBinary;
                let _: fmi3SetClockTYPE = fmi3SetClock;
                let _: fmi3GetNumberOfVariableDependenciesTYPE = fmi3GetNumberOfVariableDependencies;
                let _: fmi3GetVariableDependenciesTYPE = fmi3GetVariableDependencies;
                let _: fmi3GetFMUStateTYPE = fmi3GetFMUState;
                let _: fmi3SetFMUStateTYPE = fmi3SetFMUState;
                let _: fmi3FreeFMUStateTYPE = fmi3FreeFMUState;
                let _: fmi3SerializedFMUStateSizeTYPE = fmi3SerializedFMUStateSize;
                let _: fmi3SerializeFMUStateTYPE = fmi3SerializeFMUState;
                let _: fmi3DeserializeFMUStateTYPE = fmi3DeserializeFMUState;
                let _: fmi3GetDirectionalDerivativeTYPE = fmi3GetDirectionalDerivative;
                let _: fmi3GetAdjointDerivativeTYPE = fmi3GetAdjointDerivative;
                let _: fmi3EnterConfigurationModeTYPE = fmi3EnterConfigurationMode;
                let _: fmi3ExitConfigurationModeTYPE = fmi3ExitConfigurationMode;
                let _: fmi3GetIntervalDecimalTYPE = fmi3GetIntervalDecimal;
                let _: fmi3GetIntervalFractionTYPE = fmi3GetIntervalFraction;
                let _: fmi3GetShiftDecimalTYPE = fmi3GetShiftDecimal;
                let _: fmi3GetShiftFractionTYPE = fmi3GetShiftFraction;
                let _: fmi3SetIntervalDecimalTYPE = fmi3SetIntervalDecimal;
                let _: fmi3SetIntervalFractionTYPE = fmi3SetIntervalFraction;
                let _: fmi3SetShiftDecimalTYPE = fmi3SetShiftDecimal;
                let _: fmi3SetShiftFractionTYPE = fmi3SetShiftFraction;
                let _: fmi3EvaluateDiscreteStatesTYPE = fmi3EvaluateDiscreteStates;
                let _: fmi3UpdateDiscreteStatesTYPE = fmi3UpdateDiscreteStates;
                let _: fmi3EnterContinuousTimeModeTYPE = fmi3EnterContinuousTimeMode;
                let _: fmi3CompletedIntegratorStepTYPE = fmi3CompletedIntegratorStep;
                let _: fmi3SetTimeTYPE = fmi3SetTime;
                let _: fmi3SetContinuousStatesTYPE = fmi3SetContinuousStates;
                let _: fmi3GetContinuousStateDerivativesTYPE = fmi3GetContinuousStateDerivatives;
                let _: fmi3GetEventIndicatorsTYPE = fmi3GetEventIndicators;
                let _: fmi3GetContinuousStatesTYPE = fmi3GetContinuousStates;
                let _: fmi3GetNominalsOfContinuousStatesTYPE = fmi3GetNominalsOfContinuousStates;
                let _: fmi3GetNumberOfEventIndicatorsTYPE = fmi3GetNumberOfEventIndicators;
                let _: fmi3GetNumberOfContinuousStatesTYPE = fmi3GetNumberOfContinuousStates;
                let _: fmi3EnterStepModeTYPE = fmi3EnterStepMode;
                let _: fmi3GetOutputDerivativesTYPE = fmi3GetOutputDerivatives;
                let _: fmi3DoStepTYPE = fmi3DoStep;
                let _: fmi3ActivateModelPartitionTYPE = fmi3ActivateModelPartition;
            };
        }
        pub use __fmi3_exports::*;
    };
}
