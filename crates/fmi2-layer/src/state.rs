//! The FMI 2.0 calling-sequence state machine: the states of an instance
//! (FMI 2.0.4, Co-Simulation section 4.2.4 and Model Exchange section 3.2.3)
//! and, for every `fmi2*` function, the set of states in which calling it is
//! legal. The table follows the standard's tables (as also encoded by the
//! Modelica Association's Reference FMUs, `fmi2Functions.c`); the
//! transitions of Model Exchange are made by `instance`; the legal
//! sets of both interfaces are here.

fmi_layer_core::calling_states! {
    /// Where an instance is in the FMI 2.0 calling sequence.
    pub enum ModelState {
        /// Before fmi2Instantiate / after fmi2FreeInstance (no instance exists;
        /// only fmi2Instantiate is legal here).
        StartAndEnd,
        Instantiated,
        InitializationMode,
        /// Model Exchange only.
        EventMode,
        /// Model Exchange only.
        ContinuousTimeMode,
        /// Co-Simulation: ready for fmi2DoStep.
        StepComplete,
        /// Co-Simulation: an asynchronous fmi2DoStep returned fmi2Pending. Never
        /// entered: our steps are synchronous.
        StepInProgress,
        /// Co-Simulation: fmi2DoStep returned fmi2Discard.
        StepFailed,
        /// Co-Simulation: fmi2CancelStep was called. Never entered (see above).
        StepCanceled,
        Terminated,
        /// A call returned fmi2Error and the instance cannot continue (only the
        /// functions of the standard's "error" column are legal).
        Error,
        /// A call returned fmi2Fatal (here: a panic was caught). Nothing is legal
        /// but fmi2FreeInstance, which the layer always honours.
        Fatal,
    }
}

/// Which interface a function belongs to.
pub use fmi_layer_core::Interface;

/// One variant per function of `fmi2Functions.h`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Call {
    // Common
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    // Model Exchange
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    // Co-Simulation
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use ModelState::{
    ContinuousTimeMode as Ct, Error as Er, EventMode as Ev, InitializationMode as Init,
    Instantiated as Inst, StartAndEnd as Se, StepCanceled as Canc, StepComplete as Done,
    StepFailed as Fail, StepInProgress as Prog, Terminated as Term,
};

/// Every state with an instance except Fatal: GetTypesPlatform, GetVersion.
const ANY: StateSet = StateSet::of(&[Se, Inst, Init, Ev, Ct, Done, Prog, Fail, Canc, Term, Er]);
/// fmi2FreeInstance, fmi2Reset and the six FMU-state functions.
const ALIVE: StateSet = StateSet::of(&[Inst, Init, Ev, Ct, Done, Fail, Canc, Term, Er]);
/// fmi2GetReal/Integer/Boolean/String and fmi2GetDirectionalDerivative.
const GETTABLE: StateSet = StateSet::of(&[Init, Ev, Ct, Done, Fail, Canc, Term, Er]);
/// fmi2GetStatus and friends.
const STATUS: StateSet = StateSet::of(&[Done, Prog, Fail, Term]);

impl Call {
    /// Every call, in the header's order.
    pub const ALL: [Call; 44] = [
        Call::GetTypesPlatform,
        Call::GetVersion,
        Call::SetDebugLogging,
        Call::Instantiate,
        Call::FreeInstance,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFMUstate,
        Call::SetFMUstate,
        Call::FreeFMUstate,
        Call::SerializedFMUstateSize,
        Call::SerializeFMUstate,
        Call::DeSerializeFMUstate,
        Call::GetDirectionalDerivative,
        Call::EnterEventMode,
        Call::NewDiscreteStates,
        Call::EnterContinuousTimeMode,
        Call::CompletedIntegratorStep,
        Call::SetTime,
        Call::SetContinuousStates,
        Call::GetDerivatives,
        Call::GetEventIndicators,
        Call::GetContinuousStates,
        Call::GetNominalsOfContinuousStates,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];

    /// The C function's name, e.g. `"fmi2DoStep"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Call::GetTypesPlatform => "fmi2GetTypesPlatform",
            Call::GetVersion => "fmi2GetVersion",
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::Instantiate => "fmi2Instantiate",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The interface the function belongs to.
    #[must_use]
    #[inline]
    pub const fn interface(self) -> Interface {
        match self {
            Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates => Interface::ModelExchange,
            Call::SetRealInputDerivatives
            | Call::GetRealOutputDerivatives
            | Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => Interface::CoSimulation,
            _ => Interface::Common,
        }
    }

    /// The states in which the standard allows this call (the row of the
    /// standard's table). Fatal is in no row.
    #[must_use]
    #[inline]
    pub const fn legal_states(self) -> StateSet {
        match self {
            Call::GetTypesPlatform | Call::GetVersion => ANY,
            Call::SetDebugLogging => {
                StateSet::of(&[Inst, Init, Ev, Ct, Done, Prog, Fail, Canc, Term, Er])
            }
            Call::Instantiate => StateSet::of(&[Se]),
            Call::FreeInstance | Call::Reset => ALIVE,
            Call::SetupExperiment | Call::EnterInitializationMode => StateSet::of(&[Inst]),
            Call::ExitInitializationMode => StateSet::of(&[Init]),
            Call::Terminate => StateSet::of(&[Ev, Ct, Done, Fail]),
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => GETTABLE,
            // Continuous-time inputs may also be set in ContinuousTimeMode (ME);
            // discrete ones only at events.
            Call::SetReal => StateSet::of(&[Inst, Init, Ev, Ct, Done]),
            Call::SetInteger | Call::SetBoolean | Call::SetString => {
                StateSet::of(&[Inst, Init, Ev, Done])
            }
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => ALIVE,
            Call::GetDirectionalDerivative => GETTABLE,
            // Model Exchange
            Call::EnterEventMode => StateSet::of(&[Ev, Ct]),
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => StateSet::of(&[Ev]),
            Call::CompletedIntegratorStep | Call::SetContinuousStates => StateSet::of(&[Ct]),
            Call::SetTime => StateSet::of(&[Ev, Ct]),
            Call::GetEventIndicators | Call::GetContinuousStates => {
                StateSet::of(&[Init, Ev, Ct, Term, Er])
            }
            Call::GetDerivatives => StateSet::of(&[Ev, Ct, Term, Er]),
            Call::GetNominalsOfContinuousStates => StateSet::of(&[Inst, Ev, Ct, Term, Er]),
            // Co-Simulation
            Call::SetRealInputDerivatives => StateSet::of(&[Inst, Init, Done]),
            Call::GetRealOutputDerivatives => StateSet::of(&[Done, Fail, Canc, Term, Er]),
            Call::DoStep => StateSet::of(&[Done]),
            Call::CancelStep => StateSet::of(&[Prog]),
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STATUS,
        }
    }
}

/// Is `call` legal in `state` (the standard's table)?
#[must_use]
#[inline]
pub const fn allowed(call: Call, state: ModelState) -> bool {
    call.legal_states().contains(state)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::FMI2_FUNCTION_NAMES;

    /// The Co-Simulation table of FMI 2.0.4 section 4.2.4 (as the Reference
    /// FMUs also encode it), transcribed row by row ('x' legal, '.' illegal): a
    /// second, independent encoding to check the match arms above. Columns: start/end, instantiated,
    /// initialization mode, stepComplete, stepInProgress, stepFailed,
    /// stepCanceled, terminated, error, fatal.
    const CS_TABLE: &[(&str, &str)] = &[
        ("fmi2GetTypesPlatform", "xxxxxxxxx."),
        ("fmi2GetVersion", "xxxxxxxxx."),
        ("fmi2SetDebugLogging", ".xxxxxxxx."),
        ("fmi2Instantiate", "x........."),
        ("fmi2FreeInstance", ".xxx.xxxx."),
        ("fmi2SetupExperiment", ".x........"),
        ("fmi2EnterInitializationMode", ".x........"),
        ("fmi2ExitInitializationMode", "..x......."),
        ("fmi2Terminate", "...x.x...."),
        ("fmi2Reset", ".xxx.xxxx."),
        ("fmi2GetReal", "..xx.xxxx."),
        ("fmi2GetInteger", "..xx.xxxx."),
        ("fmi2GetBoolean", "..xx.xxxx."),
        ("fmi2GetString", "..xx.xxxx."),
        ("fmi2SetReal", ".xxx......"),
        ("fmi2SetInteger", ".xxx......"),
        ("fmi2SetBoolean", ".xxx......"),
        ("fmi2SetString", ".xxx......"),
        ("fmi2GetFMUstate", ".xxx.xxxx."),
        ("fmi2SetFMUstate", ".xxx.xxxx."),
        ("fmi2FreeFMUstate", ".xxx.xxxx."),
        ("fmi2SerializedFMUstateSize", ".xxx.xxxx."),
        ("fmi2SerializeFMUstate", ".xxx.xxxx."),
        ("fmi2DeSerializeFMUstate", ".xxx.xxxx."),
        ("fmi2GetDirectionalDerivative", "..xx.xxxx."),
        ("fmi2SetRealInputDerivatives", ".xxx......"),
        ("fmi2GetRealOutputDerivatives", "...x.xxxx."),
        ("fmi2DoStep", "...x......"),
        ("fmi2CancelStep", "....x....."),
        ("fmi2GetStatus", "...xxx.x.."),
        ("fmi2GetRealStatus", "...xxx.x.."),
        ("fmi2GetIntegerStatus", "...xxx.x.."),
        ("fmi2GetBooleanStatus", "...xxx.x.."),
        ("fmi2GetStringStatus", "...xxx.x.."),
    ];
    const CS_COLUMNS: [ModelState; 10] = [
        Se,
        Inst,
        Init,
        Done,
        Prog,
        Fail,
        Canc,
        Term,
        Er,
        ModelState::Fatal,
    ];

    fn call_named(name: &str) -> Call {
        *Call::ALL
            .iter()
            .find(|c| c.name() == name)
            .unwrap_or_else(|| panic!("no call {name}"))
    }

    #[test]
    fn co_simulation_rows_equal_the_standards_table() {
        assert_eq!(CS_TABLE.len(), 34, "25 common + 9 co-simulation functions");
        for (name, row) in CS_TABLE {
            let call = call_named(name);
            assert_ne!(call.interface(), Interface::ModelExchange);
            for (state, mark) in CS_COLUMNS.iter().zip(row.chars()) {
                assert_eq!(allowed(call, *state), mark == 'x', "{name} in {state}");
            }
        }
    }

    #[test]
    fn call_names_are_the_header_function_list() {
        let names: Vec<&str> = Call::ALL.iter().map(|c| c.name()).collect();
        assert_eq!(names, FMI2_FUNCTION_NAMES);
    }

    #[test]
    fn nothing_is_legal_in_fatal_and_every_call_is_legal_somewhere() {
        for call in Call::ALL {
            assert!(
                !allowed(call, ModelState::Fatal),
                "{} in Fatal",
                call.name()
            );
            assert!(
                ModelState::ALL.iter().any(|s| allowed(call, *s)),
                "{}",
                call.name()
            );
        }
    }

    /// The Model Exchange table of FMI 2.0.4 section 3.2.3 (as the Reference
    /// FMUs' `MASK_fmi2*` also encode it), row by row ('x' legal). Columns:
    /// start/end, instantiated, initialization mode, event mode,
    /// continuous-time mode, terminated, error, fatal. SetReal in
    /// continuous-time mode: continuous inputs only (the model's check).
    const ME_TABLE: &[(&str, &str)] = &[
        ("fmi2GetTypesPlatform", "xxxxxxx."),
        ("fmi2GetVersion", "xxxxxxx."),
        ("fmi2SetDebugLogging", ".xxxxxx."),
        ("fmi2Instantiate", "x......."),
        ("fmi2FreeInstance", ".xxxxxx."),
        ("fmi2SetupExperiment", ".x......"),
        ("fmi2EnterInitializationMode", ".x......"),
        ("fmi2ExitInitializationMode", "..x....."),
        ("fmi2Terminate", "...xx..."),
        ("fmi2Reset", ".xxxxxx."),
        ("fmi2GetReal", "..xxxxx."),
        ("fmi2GetInteger", "..xxxxx."),
        ("fmi2GetBoolean", "..xxxxx."),
        ("fmi2GetString", "..xxxxx."),
        ("fmi2SetReal", ".xxxx..."),
        ("fmi2SetInteger", ".xxx...."),
        ("fmi2SetBoolean", ".xxx...."),
        ("fmi2SetString", ".xxx...."),
        ("fmi2GetFMUstate", ".xxxxxx."),
        ("fmi2SetFMUstate", ".xxxxxx."),
        ("fmi2FreeFMUstate", ".xxxxxx."),
        ("fmi2SerializedFMUstateSize", ".xxxxxx."),
        ("fmi2SerializeFMUstate", ".xxxxxx."),
        ("fmi2DeSerializeFMUstate", ".xxxxxx."),
        ("fmi2GetDirectionalDerivative", "..xxxxx."),
        ("fmi2EnterEventMode", "...xx..."),
        ("fmi2NewDiscreteStates", "...x...."),
        ("fmi2EnterContinuousTimeMode", "...x...."),
        ("fmi2CompletedIntegratorStep", "....x..."),
        ("fmi2SetTime", "...xx..."),
        ("fmi2SetContinuousStates", "....x..."),
        ("fmi2GetEventIndicators", "..xxxxx."),
        ("fmi2GetContinuousStates", "..xxxxx."),
        ("fmi2GetDerivatives", "...xxxx."),
        ("fmi2GetNominalsOfContinuousStates", ".x.xxxx."),
    ];
    const ME_COLUMNS: [ModelState; 8] = [Se, Inst, Init, Ev, Ct, Term, Er, ModelState::Fatal];

    #[test]
    fn model_exchange_rows_equal_the_standards_table() {
        assert_eq!(
            ME_TABLE.len(),
            35,
            "25 common + 10 model-exchange functions"
        );
        for (name, row) in ME_TABLE {
            let call = call_named(name);
            assert_ne!(call.interface(), Interface::CoSimulation);
            for (state, mark) in ME_COLUMNS.iter().zip(row.chars()) {
                assert_eq!(allowed(call, *state), mark == 'x', "{name} in {state}");
            }
        }
    }

    #[test]
    fn model_exchange_rows_known_from_the_standard() {
        assert!(allowed(Call::SetReal, Ct));
        assert!(!allowed(Call::SetInteger, Ct));
        assert!(allowed(Call::Terminate, Ev) && allowed(Call::Terminate, Ct));
        assert!(
            allowed(Call::CompletedIntegratorStep, Ct)
                && !allowed(Call::CompletedIntegratorStep, Ev)
        );
        assert!(allowed(Call::NewDiscreteStates, Ev) && !allowed(Call::NewDiscreteStates, Ct));
        assert!(allowed(Call::GetNominalsOfContinuousStates, Inst));
        assert!(!allowed(Call::GetDerivatives, Init));
        // Co-simulation functions are never legal in ME states and vice versa.
        for call in Call::ALL {
            for s in [Ev, Ct] {
                if call.interface() == Interface::CoSimulation {
                    assert!(!allowed(call, s), "{} in {s}", call.name());
                }
            }
            for s in [Done, Prog, Fail, Canc] {
                if call.interface() == Interface::ModelExchange {
                    assert!(!allowed(call, s), "{} in {s}", call.name());
                }
            }
        }
    }

    #[test]
    fn a_few_combinations_spelled_out() {
        assert!(allowed(Call::DoStep, Done));
        assert!(
            !allowed(Call::DoStep, Fail),
            "after fmi2Discard: no further step"
        );
        assert!(!allowed(Call::DoStep, Term));
        assert!(
            !allowed(Call::GetReal, Inst),
            "outputs only from initialization mode on"
        );
        assert!(
            allowed(Call::GetReal, Er),
            "values for debugging after an error"
        );
        assert!(
            allowed(Call::SetFMUstate, Er),
            "restart from a stored state after an error"
        );
        assert!(!allowed(Call::Terminate, Er));
        assert!(!allowed(Call::GetRealStatus, Er));
        assert!(
            allowed(Call::GetRealStatus, Fail),
            "fmi2LastSuccessfulTime after fmi2Discard"
        );
        assert!(!allowed(Call::SetReal, Term));
        assert!(
            !allowed(Call::CancelStep, Done),
            "synchronous steps: never cancellable"
        );
        assert!(!allowed(Call::Instantiate, Inst));
    }
}
