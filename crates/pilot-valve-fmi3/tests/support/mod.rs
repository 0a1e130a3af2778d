//! What the tests of the valve's FMI 3.0 binary share: the cdylib (as cargo
//! built it beside the test, `target/<profile>/deps/libpilot_valve_fmi3.so`)
//! loaded with dlopen as an importer loads it, every `fmi3*` function resolved
//! from it by name with its header type, the recording host of
//! `fmi3_test_host`, and the drivers an importer would write (instantiate,
//! initialise, step, S1 with held inputs).
#![allow(dead_code, non_snake_case)]

pub use fmi3_layer::types::*;
pub use fmi3_test_host::{Answer, Host};
pub use valve::fmu::md;
#[allow(unused_imports)] // not every test binary uses every table
pub use valve::fmu::me::{
    DERIVATIVE_VRS as DERS, FLOW_VRS as FLOWS, INPUT_VRS as INPUTS, STATE_VRS as STATES,
};

use std::ffi::CString;
use std::ptr::null;
use std::sync::OnceLock;

pub const OK: fmi3Status = fmi3Status::fmi3OK;
pub const DISCARD: fmi3Status = fmi3Status::fmi3Discard;
pub const ERROR: fmi3Status = fmi3Status::fmi3Error;
pub const FATAL: fmi3Status = fmi3Status::fmi3Fatal;
pub const NX: usize = valve::model::N_STATES;
/// The independent variable of the FMI 3.0 description.
pub const VR_TIME: u32 = fmi_md::vars::TIME_VR;

/// Every function of `fmi3Functions.h`, resolved from the cdylib (the
/// library stays loaded for the life of the process).
#[derive(Clone, Copy)]
pub struct Api {
    pub fmi3GetVersion: fmi3GetVersionTYPE,
    pub fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    pub fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    pub fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    pub fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    pub fmi3FreeInstance: fmi3FreeInstanceTYPE,
    pub fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    pub fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    pub fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    pub fmi3Terminate: fmi3TerminateTYPE,
    pub fmi3Reset: fmi3ResetTYPE,
    pub fmi3GetFloat32: fmi3GetFloat32TYPE,
    pub fmi3GetFloat64: fmi3GetFloat64TYPE,
    pub fmi3GetInt8: fmi3GetInt8TYPE,
    pub fmi3GetUInt8: fmi3GetUInt8TYPE,
    pub fmi3GetInt16: fmi3GetInt16TYPE,
    pub fmi3GetUInt16: fmi3GetUInt16TYPE,
    pub fmi3GetInt32: fmi3GetInt32TYPE,
    pub fmi3GetUInt32: fmi3GetUInt32TYPE,
    pub fmi3GetInt64: fmi3GetInt64TYPE,
    pub fmi3GetUInt64: fmi3GetUInt64TYPE,
    pub fmi3GetBoolean: fmi3GetBooleanTYPE,
    pub fmi3GetString: fmi3GetStringTYPE,
    pub fmi3GetBinary: fmi3GetBinaryTYPE,
    pub fmi3GetClock: fmi3GetClockTYPE,
    pub fmi3SetFloat32: fmi3SetFloat32TYPE,
    pub fmi3SetFloat64: fmi3SetFloat64TYPE,
    pub fmi3SetInt8: fmi3SetInt8TYPE,
    pub fmi3SetUInt8: fmi3SetUInt8TYPE,
    pub fmi3SetInt16: fmi3SetInt16TYPE,
    pub fmi3SetUInt16: fmi3SetUInt16TYPE,
    pub fmi3SetInt32: fmi3SetInt32TYPE,
    pub fmi3SetUInt32: fmi3SetUInt32TYPE,
    pub fmi3SetInt64: fmi3SetInt64TYPE,
    pub fmi3SetUInt64: fmi3SetUInt64TYPE,
    pub fmi3SetBoolean: fmi3SetBooleanTYPE,
    pub fmi3SetString: fmi3SetStringTYPE,
    pub fmi3SetBinary: fmi3SetBinaryTYPE,
    pub fmi3SetClock: fmi3SetClockTYPE,
    pub fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    pub fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    pub fmi3GetFMUState: fmi3GetFMUStateTYPE,
    pub fmi3SetFMUState: fmi3SetFMUStateTYPE,
    pub fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    pub fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    pub fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    pub fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    pub fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    pub fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    pub fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    pub fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    pub fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    pub fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    pub fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    pub fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    pub fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    pub fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    pub fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    pub fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    pub fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    pub fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    pub fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    pub fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    pub fmi3SetTime: fmi3SetTimeTYPE,
    pub fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    pub fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    pub fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    pub fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    pub fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    pub fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    pub fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    pub fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    pub fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    pub fmi3DoStep: fmi3DoStepTYPE,
    pub fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
}

/// The library cargo built with this test.
#[must_use]
pub fn cdylib() -> std::path::PathBuf {
    fmi2_test_host::cdylib("pilot_valve_fmi3")
}

/// The API of the cdylib, loaded once.
pub fn api() -> &'static Api {
    // Both statics: the library stays loaded, and reachable (no leak for valgrind).
    static LIB: OnceLock<libloading::Library> = OnceLock::new();
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| {
        let lib = LIB.get_or_init(|| unsafe { libloading::Library::new(cdylib()).unwrap() });
        unsafe {
            Api {
                fmi3GetVersion: *lib
                    .get::<fmi3GetVersionTYPE>(b"fmi3GetVersion\0")
                    .unwrap_or_else(|e| panic!("fmi3GetVersion: {e}")),
                fmi3SetDebugLogging: *lib
                    .get::<fmi3SetDebugLoggingTYPE>(b"fmi3SetDebugLogging\0")
                    .unwrap_or_else(|e| panic!("fmi3SetDebugLogging: {e}")),
                fmi3InstantiateModelExchange: *lib
                    .get::<fmi3InstantiateModelExchangeTYPE>(b"fmi3InstantiateModelExchange\0")
                    .unwrap_or_else(|e| panic!("fmi3InstantiateModelExchange: {e}")),
                fmi3InstantiateCoSimulation: *lib
                    .get::<fmi3InstantiateCoSimulationTYPE>(b"fmi3InstantiateCoSimulation\0")
                    .unwrap_or_else(|e| panic!("fmi3InstantiateCoSimulation: {e}")),
                fmi3InstantiateScheduledExecution: *lib
                    .get::<fmi3InstantiateScheduledExecutionTYPE>(
                        b"fmi3InstantiateScheduledExecution\0",
                    )
                    .unwrap_or_else(|e| panic!("fmi3InstantiateScheduledExecution: {e}")),
                fmi3FreeInstance: *lib
                    .get::<fmi3FreeInstanceTYPE>(b"fmi3FreeInstance\0")
                    .unwrap_or_else(|e| panic!("fmi3FreeInstance: {e}")),
                fmi3EnterInitializationMode: *lib
                    .get::<fmi3EnterInitializationModeTYPE>(b"fmi3EnterInitializationMode\0")
                    .unwrap_or_else(|e| panic!("fmi3EnterInitializationMode: {e}")),
                fmi3ExitInitializationMode: *lib
                    .get::<fmi3ExitInitializationModeTYPE>(b"fmi3ExitInitializationMode\0")
                    .unwrap_or_else(|e| panic!("fmi3ExitInitializationMode: {e}")),
                fmi3EnterEventMode: *lib
                    .get::<fmi3EnterEventModeTYPE>(b"fmi3EnterEventMode\0")
                    .unwrap_or_else(|e| panic!("fmi3EnterEventMode: {e}")),
                fmi3Terminate: *lib
                    .get::<fmi3TerminateTYPE>(b"fmi3Terminate\0")
                    .unwrap_or_else(|e| panic!("fmi3Terminate: {e}")),
                fmi3Reset: *lib
                    .get::<fmi3ResetTYPE>(b"fmi3Reset\0")
                    .unwrap_or_else(|e| panic!("fmi3Reset: {e}")),
                fmi3GetFloat32: *lib
                    .get::<fmi3GetFloat32TYPE>(b"fmi3GetFloat32\0")
                    .unwrap_or_else(|e| panic!("fmi3GetFloat32: {e}")),
                fmi3GetFloat64: *lib
                    .get::<fmi3GetFloat64TYPE>(b"fmi3GetFloat64\0")
                    .unwrap_or_else(|e| panic!("fmi3GetFloat64: {e}")),
                fmi3GetInt8: *lib
                    .get::<fmi3GetInt8TYPE>(b"fmi3GetInt8\0")
                    .unwrap_or_else(|e| panic!("fmi3GetInt8: {e}")),
                fmi3GetUInt8: *lib
                    .get::<fmi3GetUInt8TYPE>(b"fmi3GetUInt8\0")
                    .unwrap_or_else(|e| panic!("fmi3GetUInt8: {e}")),
                fmi3GetInt16: *lib
                    .get::<fmi3GetInt16TYPE>(b"fmi3GetInt16\0")
                    .unwrap_or_else(|e| panic!("fmi3GetInt16: {e}")),
                fmi3GetUInt16: *lib
                    .get::<fmi3GetUInt16TYPE>(b"fmi3GetUInt16\0")
                    .unwrap_or_else(|e| panic!("fmi3GetUInt16: {e}")),
                fmi3GetInt32: *lib
                    .get::<fmi3GetInt32TYPE>(b"fmi3GetInt32\0")
                    .unwrap_or_else(|e| panic!("fmi3GetInt32: {e}")),
                fmi3GetUInt32: *lib
                    .get::<fmi3GetUInt32TYPE>(b"fmi3GetUInt32\0")
                    .unwrap_or_else(|e| panic!("fmi3GetUInt32: {e}")),
                fmi3GetInt64: *lib
                    .get::<fmi3GetInt64TYPE>(b"fmi3GetInt64\0")
                    .unwrap_or_else(|e| panic!("fmi3GetInt64: {e}")),
                fmi3GetUInt64: *lib
                    .get::<fmi3GetUInt64TYPE>(b"fmi3GetUInt64\0")
                    .unwrap_or_else(|e| panic!("fmi3GetUInt64: {e}")),
                fmi3GetBoolean: *lib
                    .get::<fmi3GetBooleanTYPE>(b"fmi3GetBoolean\0")
                    .unwrap_or_else(|e| panic!("fmi3GetBoolean: {e}")),
                fmi3GetString: *lib
                    .get::<fmi3GetStringTYPE>(b"fmi3GetString\0")
                    .unwrap_or_else(|e| panic!("fmi3GetString: {e}")),
                fmi3GetBinary: *lib
                    .get::<fmi3GetBinaryTYPE>(b"fmi3GetBinary\0")
                    .unwrap_or_else(|e| panic!("fmi3GetBinary: {e}")),
                fmi3GetClock: *lib
                    .get::<fmi3GetClockTYPE>(b"fmi3GetClock\0")
                    .unwrap_or_else(|e| panic!("fmi3GetClock: {e}")),
                fmi3SetFloat32: *lib
                    .get::<fmi3SetFloat32TYPE>(b"fmi3SetFloat32\0")
                    .unwrap_or_else(|e| panic!("fmi3SetFloat32: {e}")),
                fmi3SetFloat64: *lib
                    .get::<fmi3SetFloat64TYPE>(b"fmi3SetFloat64\0")
                    .unwrap_or_else(|e| panic!("fmi3SetFloat64: {e}")),
                fmi3SetInt8: *lib
                    .get::<fmi3SetInt8TYPE>(b"fmi3SetInt8\0")
                    .unwrap_or_else(|e| panic!("fmi3SetInt8: {e}")),
                fmi3SetUInt8: *lib
                    .get::<fmi3SetUInt8TYPE>(b"fmi3SetUInt8\0")
                    .unwrap_or_else(|e| panic!("fmi3SetUInt8: {e}")),
                fmi3SetInt16: *lib
                    .get::<fmi3SetInt16TYPE>(b"fmi3SetInt16\0")
                    .unwrap_or_else(|e| panic!("fmi3SetInt16: {e}")),
                fmi3SetUInt16: *lib
                    .get::<fmi3SetUInt16TYPE>(b"fmi3SetUInt16\0")
                    .unwrap_or_else(|e| panic!("fmi3SetUInt16: {e}")),
                fmi3SetInt32: *lib
                    .get::<fmi3SetInt32TYPE>(b"fmi3SetInt32\0")
                    .unwrap_or_else(|e| panic!("fmi3SetInt32: {e}")),
                fmi3SetUInt32: *lib
                    .get::<fmi3SetUInt32TYPE>(b"fmi3SetUInt32\0")
                    .unwrap_or_else(|e| panic!("fmi3SetUInt32: {e}")),
                fmi3SetInt64: *lib
                    .get::<fmi3SetInt64TYPE>(b"fmi3SetInt64\0")
                    .unwrap_or_else(|e| panic!("fmi3SetInt64: {e}")),
                fmi3SetUInt64: *lib
                    .get::<fmi3SetUInt64TYPE>(b"fmi3SetUInt64\0")
                    .unwrap_or_else(|e| panic!("fmi3SetUInt64: {e}")),
                fmi3SetBoolean: *lib
                    .get::<fmi3SetBooleanTYPE>(b"fmi3SetBoolean\0")
                    .unwrap_or_else(|e| panic!("fmi3SetBoolean: {e}")),
                fmi3SetString: *lib
                    .get::<fmi3SetStringTYPE>(b"fmi3SetString\0")
                    .unwrap_or_else(|e| panic!("fmi3SetString: {e}")),
                fmi3SetBinary: *lib
                    .get::<fmi3SetBinaryTYPE>(b"fmi3SetBinary\0")
                    .unwrap_or_else(|e| panic!("fmi3SetBinary: {e}")),
                fmi3SetClock: *lib
                    .get::<fmi3SetClockTYPE>(b"fmi3SetClock\0")
                    .unwrap_or_else(|e| panic!("fmi3SetClock: {e}")),
                fmi3GetNumberOfVariableDependencies: *lib
                    .get::<fmi3GetNumberOfVariableDependenciesTYPE>(
                        b"fmi3GetNumberOfVariableDependencies\0",
                    )
                    .unwrap_or_else(|e| panic!("fmi3GetNumberOfVariableDependencies: {e}")),
                fmi3GetVariableDependencies: *lib
                    .get::<fmi3GetVariableDependenciesTYPE>(b"fmi3GetVariableDependencies\0")
                    .unwrap_or_else(|e| panic!("fmi3GetVariableDependencies: {e}")),
                fmi3GetFMUState: *lib
                    .get::<fmi3GetFMUStateTYPE>(b"fmi3GetFMUState\0")
                    .unwrap_or_else(|e| panic!("fmi3GetFMUState: {e}")),
                fmi3SetFMUState: *lib
                    .get::<fmi3SetFMUStateTYPE>(b"fmi3SetFMUState\0")
                    .unwrap_or_else(|e| panic!("fmi3SetFMUState: {e}")),
                fmi3FreeFMUState: *lib
                    .get::<fmi3FreeFMUStateTYPE>(b"fmi3FreeFMUState\0")
                    .unwrap_or_else(|e| panic!("fmi3FreeFMUState: {e}")),
                fmi3SerializedFMUStateSize: *lib
                    .get::<fmi3SerializedFMUStateSizeTYPE>(b"fmi3SerializedFMUStateSize\0")
                    .unwrap_or_else(|e| panic!("fmi3SerializedFMUStateSize: {e}")),
                fmi3SerializeFMUState: *lib
                    .get::<fmi3SerializeFMUStateTYPE>(b"fmi3SerializeFMUState\0")
                    .unwrap_or_else(|e| panic!("fmi3SerializeFMUState: {e}")),
                fmi3DeserializeFMUState: *lib
                    .get::<fmi3DeserializeFMUStateTYPE>(b"fmi3DeserializeFMUState\0")
                    .unwrap_or_else(|e| panic!("fmi3DeserializeFMUState: {e}")),
                fmi3GetDirectionalDerivative: *lib
                    .get::<fmi3GetDirectionalDerivativeTYPE>(b"fmi3GetDirectionalDerivative\0")
                    .unwrap_or_else(|e| panic!("fmi3GetDirectionalDerivative: {e}")),
                fmi3GetAdjointDerivative: *lib
                    .get::<fmi3GetAdjointDerivativeTYPE>(b"fmi3GetAdjointDerivative\0")
                    .unwrap_or_else(|e| panic!("fmi3GetAdjointDerivative: {e}")),
                fmi3EnterConfigurationMode: *lib
                    .get::<fmi3EnterConfigurationModeTYPE>(b"fmi3EnterConfigurationMode\0")
                    .unwrap_or_else(|e| panic!("fmi3EnterConfigurationMode: {e}")),
                fmi3ExitConfigurationMode: *lib
                    .get::<fmi3ExitConfigurationModeTYPE>(b"fmi3ExitConfigurationMode\0")
                    .unwrap_or_else(|e| panic!("fmi3ExitConfigurationMode: {e}")),
                fmi3GetIntervalDecimal: *lib
                    .get::<fmi3GetIntervalDecimalTYPE>(b"fmi3GetIntervalDecimal\0")
                    .unwrap_or_else(|e| panic!("fmi3GetIntervalDecimal: {e}")),
                fmi3GetIntervalFraction: *lib
                    .get::<fmi3GetIntervalFractionTYPE>(b"fmi3GetIntervalFraction\0")
                    .unwrap_or_else(|e| panic!("fmi3GetIntervalFraction: {e}")),
                fmi3GetShiftDecimal: *lib
                    .get::<fmi3GetShiftDecimalTYPE>(b"fmi3GetShiftDecimal\0")
                    .unwrap_or_else(|e| panic!("fmi3GetShiftDecimal: {e}")),
                fmi3GetShiftFraction: *lib
                    .get::<fmi3GetShiftFractionTYPE>(b"fmi3GetShiftFraction\0")
                    .unwrap_or_else(|e| panic!("fmi3GetShiftFraction: {e}")),
                fmi3SetIntervalDecimal: *lib
                    .get::<fmi3SetIntervalDecimalTYPE>(b"fmi3SetIntervalDecimal\0")
                    .unwrap_or_else(|e| panic!("fmi3SetIntervalDecimal: {e}")),
                fmi3SetIntervalFraction: *lib
                    .get::<fmi3SetIntervalFractionTYPE>(b"fmi3SetIntervalFraction\0")
                    .unwrap_or_else(|e| panic!("fmi3SetIntervalFraction: {e}")),
                fmi3SetShiftDecimal: *lib
                    .get::<fmi3SetShiftDecimalTYPE>(b"fmi3SetShiftDecimal\0")
                    .unwrap_or_else(|e| panic!("fmi3SetShiftDecimal: {e}")),
                fmi3SetShiftFraction: *lib
                    .get::<fmi3SetShiftFractionTYPE>(b"fmi3SetShiftFraction\0")
                    .unwrap_or_else(|e| panic!("fmi3SetShiftFraction: {e}")),
                fmi3EvaluateDiscreteStates: *lib
                    .get::<fmi3EvaluateDiscreteStatesTYPE>(b"fmi3EvaluateDiscreteStates\0")
                    .unwrap_or_else(|e| panic!("fmi3EvaluateDiscreteStates: {e}")),
                fmi3UpdateDiscreteStates: *lib
                    .get::<fmi3UpdateDiscreteStatesTYPE>(b"fmi3UpdateDiscreteStates\0")
                    .unwrap_or_else(|e| panic!("fmi3UpdateDiscreteStates: {e}")),
                fmi3EnterContinuousTimeMode: *lib
                    .get::<fmi3EnterContinuousTimeModeTYPE>(b"fmi3EnterContinuousTimeMode\0")
                    .unwrap_or_else(|e| panic!("fmi3EnterContinuousTimeMode: {e}")),
                fmi3CompletedIntegratorStep: *lib
                    .get::<fmi3CompletedIntegratorStepTYPE>(b"fmi3CompletedIntegratorStep\0")
                    .unwrap_or_else(|e| panic!("fmi3CompletedIntegratorStep: {e}")),
                fmi3SetTime: *lib
                    .get::<fmi3SetTimeTYPE>(b"fmi3SetTime\0")
                    .unwrap_or_else(|e| panic!("fmi3SetTime: {e}")),
                fmi3SetContinuousStates: *lib
                    .get::<fmi3SetContinuousStatesTYPE>(b"fmi3SetContinuousStates\0")
                    .unwrap_or_else(|e| panic!("fmi3SetContinuousStates: {e}")),
                fmi3GetContinuousStateDerivatives: *lib
                    .get::<fmi3GetContinuousStateDerivativesTYPE>(
                        b"fmi3GetContinuousStateDerivatives\0",
                    )
                    .unwrap_or_else(|e| panic!("fmi3GetContinuousStateDerivatives: {e}")),
                fmi3GetEventIndicators: *lib
                    .get::<fmi3GetEventIndicatorsTYPE>(b"fmi3GetEventIndicators\0")
                    .unwrap_or_else(|e| panic!("fmi3GetEventIndicators: {e}")),
                fmi3GetContinuousStates: *lib
                    .get::<fmi3GetContinuousStatesTYPE>(b"fmi3GetContinuousStates\0")
                    .unwrap_or_else(|e| panic!("fmi3GetContinuousStates: {e}")),
                fmi3GetNominalsOfContinuousStates: *lib
                    .get::<fmi3GetNominalsOfContinuousStatesTYPE>(
                        b"fmi3GetNominalsOfContinuousStates\0",
                    )
                    .unwrap_or_else(|e| panic!("fmi3GetNominalsOfContinuousStates: {e}")),
                fmi3GetNumberOfEventIndicators: *lib
                    .get::<fmi3GetNumberOfEventIndicatorsTYPE>(b"fmi3GetNumberOfEventIndicators\0")
                    .unwrap_or_else(|e| panic!("fmi3GetNumberOfEventIndicators: {e}")),
                fmi3GetNumberOfContinuousStates: *lib
                    .get::<fmi3GetNumberOfContinuousStatesTYPE>(
                        b"fmi3GetNumberOfContinuousStates\0",
                    )
                    .unwrap_or_else(|e| panic!("fmi3GetNumberOfContinuousStates: {e}")),
                fmi3EnterStepMode: *lib
                    .get::<fmi3EnterStepModeTYPE>(b"fmi3EnterStepMode\0")
                    .unwrap_or_else(|e| panic!("fmi3EnterStepMode: {e}")),
                fmi3GetOutputDerivatives: *lib
                    .get::<fmi3GetOutputDerivativesTYPE>(b"fmi3GetOutputDerivatives\0")
                    .unwrap_or_else(|e| panic!("fmi3GetOutputDerivatives: {e}")),
                fmi3DoStep: *lib
                    .get::<fmi3DoStepTYPE>(b"fmi3DoStep\0")
                    .unwrap_or_else(|e| panic!("fmi3DoStep: {e}")),
                fmi3ActivateModelPartition: *lib
                    .get::<fmi3ActivateModelPartitionTYPE>(b"fmi3ActivateModelPartition\0")
                    .unwrap_or_else(|e| panic!("fmi3ActivateModelPartition: {e}")),
            }
        }
    })
}

/// A Co-Simulation instance (logging on), with the host's intermediate-update
/// callback when `required` is `Some` (and early return allowed then).
pub fn instantiate_cs(host: &Host, name: &str, required: Option<&[u32]>) -> fmi3Instance {
    let name = CString::new(name).unwrap();
    let token = CString::new(md::GUID).unwrap();
    let req = required.unwrap_or(&[]);
    unsafe {
        (api().fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            fmi3False,
            fmi3True,
            fmi3False,
            required.is_some().into(),
            if req.is_empty() { null() } else { req.as_ptr() },
            req.len(),
            host.env(),
            Some(Host::LOG),
            required.map(|_| Host::UPDATE),
        )
    }
}

/// A Model Exchange instance (logging on).
pub fn instantiate_me(host: &Host, name: &str) -> fmi3Instance {
    let name = CString::new(name).unwrap();
    let token = CString::new(md::GUID).unwrap();
    unsafe {
        (api().fmi3InstantiateModelExchange)(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            fmi3False,
            fmi3True,
            host.env(),
            Some(Host::LOG),
        )
    }
}

pub fn enter_init(c: fmi3Instance, tolerance: f64, stop: Option<f64>) {
    let s = unsafe {
        (api().fmi3EnterInitializationMode)(
            c,
            fmi3True,
            tolerance,
            0.0,
            stop.is_some().into(),
            stop.unwrap_or(0.0),
        )
    };
    assert_eq!(s, OK);
}

pub fn exit_init(c: fmi3Instance) {
    assert_eq!(unsafe { (api().fmi3ExitInitializationMode)(c) }, OK);
}

/// Every Float64 variable's value reference (the FMI 2.0 Reals; `time` aside).
pub fn reals() -> Vec<u32> {
    md::VARIABLES
        .iter()
        .filter(|v| v.ty == fmi_md::vars::VarType::Real)
        .map(|v| v.vr)
        .collect()
}

pub fn get(c: fmi3Instance, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(
        unsafe { (api().fmi3GetFloat64)(c, &vr, 1, &mut v, 1) },
        OK,
        "get vr {vr}"
    );
    v
}

pub fn get_all(c: fmi3Instance, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![f64::NAN; vrs.len()];
    let s = unsafe { (api().fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
    assert_eq!(s, OK);
    v
}

pub fn set(c: fmi3Instance, vr: u32, v: f64) -> fmi3Status {
    unsafe { (api().fmi3SetFloat64)(c, &vr, 1, &v, 1) }
}

pub fn set_all(c: fmi3Instance, vrs: &[u32], v: &[f64]) -> fmi3Status {
    unsafe { (api().fmi3SetFloat64)(c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
}

/// fmi3DoStep: (status, earlyReturn, lastSuccessfulTime).
pub fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, bool, f64) {
    let (mut ev, mut term, mut early, mut last) = (fmi3True, fmi3True, fmi3True, f64::NAN);
    let s =
        unsafe { (api().fmi3DoStep)(c, t, h, fmi3True, &mut ev, &mut term, &mut early, &mut last) };
    assert_eq!(
        (ev, term),
        (fmi3False, fmi3False),
        "no events, no termination"
    );
    (s, early.is_true(), last)
}

/// A raw instance pointer the host's closure may hold.
#[derive(Clone, Copy)]
pub struct Ptr(pub fmi3Instance);
unsafe impl Send for Ptr {}

/// S1 through the FMI 3.0 binary with the inputs held over each step of `h`
/// (set at the step's start from `valve::scenario::s1_inputs`), to `t_end`:
/// the states after every step.
pub fn run_s1_held(host: &Host, h: f64, t_end: f64) -> Vec<[f64; NX]> {
    use valve::scenario::s1_inputs;
    let c = instantiate_cs(host, "s1", None);
    assert!(!c.is_null(), "{:?}", host.take());
    enter_init(c, 1e-6, Some(t_end));
    let n = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    let inputs = |t: f64| {
        let u = s1_inputs(t);
        [u.av, u.Qp, u.Pt]
    };
    assert_eq!(set_all(c, &INPUTS, &inputs(0.0)), OK);
    exit_init(c);
    for k in 0..n {
        let t = k as f64 * h;
        if k > 0 {
            assert_eq!(set_all(c, &INPUTS, &inputs(t)), OK);
        }
        let (s, early, _) = step(c, t, h);
        assert_eq!((s, early), (OK, false), "{:?}", host.take());
        let x = get_all(c, &STATES);
        out.push(std::array::from_fn(|i| x[i]));
    }
    unsafe { (api().fmi3FreeInstance)(c) };
    out
}
