//! The FMI 3.0 calling-sequence state machine for Model Exchange and
//! Co-Simulation: the states of an instance (FMI 3.0.2 sections 2.3, 3.2 and
//! 4.2) and, for every `fmi3*` function, the set of states in which calling it
//! is legal (the standard's per-state "Allowed Function Calls", read per
//! function). The transitions are made by `instance`.
//!
//! Where the standard's super states matter: "FMU State Settable" (the
//! FMU-state functions, fmi3SetDebugLogging, fmi3Reset, fmi3FreeInstance)
//! contains Instantiated, Initialization Mode, Event Mode, Continuous-Time
//! Mode, Step Mode and Terminated, but not Configuration, Reconfiguration
//! or Intermediate Update Mode (the figures of sections 3.2 and 4.2);
//! "Initialized" (fmi3Terminate) contains Event, Continuous-Time and Step Mode.
//! Scheduled Execution is not implemented: its states are not here, and
//! fmi3ActivateModelPartition is legal in none of them.

fmi_layer_core::calling_states! {
    /// Where an instance is in the FMI 3.0 calling sequence.
    pub enum ModelState {
        /// Before fmi3Instantiate* / after fmi3FreeInstance.
        StartAndEnd,
        Instantiated,
        /// Setting structural parameters before initialisation. Never entered by
        /// this layer's models (no structural parameters).
        ConfigurationMode,
        InitializationMode,
        /// Model Exchange after initialisation and at events. (Co-Simulation Event
        /// Mode is not implemented by this layer: `eventModeUsed` is refused.)
        EventMode,
        /// Model Exchange only.
        ContinuousTimeMode,
        /// Co-Simulation: ready for fmi3DoStep.
        StepMode,
        /// Co-Simulation: inside fmi3DoStep, while the importer's
        /// intermediate-update callback runs.
        IntermediateUpdateMode,
        /// Tunable structural parameters during a run. Never entered (see above).
        ReconfigurationMode,
        Terminated,
        /// A call returned fmi3Fatal (here: a panic was caught). Nothing is legal
        /// but fmi3FreeInstance, which the layer honours.
        Fatal,
    }
}

/// Which interface a function belongs to (Common: both of ours; Scheduled
/// Execution is not implemented: its functions are refused, see [`SCHEDULED`]).
pub use fmi_layer_core::Interface;

/// The refusal of every Scheduled Execution function.
pub const SCHEDULED: Interface = Interface::Unsupported(
    "not supported: Scheduled Execution (this FMU implements Model Exchange and Co-Simulation)",
);

macro_rules! calls {
    ($($v:ident),* $(,)?) => {
        /// One variant per function of `fmi3Functions.h`, in the header's order.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Call { $($v),* }

        impl Call {
            /// Every call, in the header's order.
            pub const ALL: [Call; 75] = [$(Call::$v),*];

            /// The C function's name, e.g. `"fmi3DoStep"`.
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self { $(Call::$v => concat!("fmi3", stringify!($v))),* }
            }
        }
    };
}

calls!(
    GetVersion,
    SetDebugLogging,
    InstantiateModelExchange,
    InstantiateCoSimulation,
    InstantiateScheduledExecution,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat32,
    GetFloat64,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetInt32,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBoolean,
    GetString,
    GetBinary,
    GetClock,
    SetFloat32,
    SetFloat64,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetInt32,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBoolean,
    SetString,
    SetBinary,
    SetClock,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    ActivateModelPartition,
);

use ModelState::{
    ConfigurationMode as Conf, ContinuousTimeMode as Ct, EventMode as Ev,
    InitializationMode as Init, Instantiated as Inst, IntermediateUpdateMode as Iu,
    ReconfigurationMode as Reconf, StartAndEnd as Se, StepMode as Step, Terminated as Term,
};

/// Super state "FMU State Settable".
const SETTABLE: StateSet = StateSet::of(&[Inst, Init, Ev, Ct, Step, Term]);
/// fmi3Get{VariableType} (Intermediate Update Mode: intermediate variables only).
const GETTABLE: StateSet = StateSet::of(&[Inst, Init, Ev, Ct, Step, Iu, Term]);
/// fmi3SetFloat32/64: also continuous inputs in Continuous-Time and
/// Intermediate Update Mode (the model and the layer check which variable).
const SET_FLOAT: StateSet = StateSet::of(&[Inst, Conf, Init, Ev, Ct, Step, Iu, Reconf]);
/// fmi3Set of the types that cannot be continuous.
const SET_DISCRETE: StateSet = StateSet::of(&[Inst, Conf, Init, Ev, Step, Reconf]);
/// Partial derivatives.
const DERIVATIVES: StateSet = StateSet::of(&[Init, Ev, Ct, Step, Term]);
/// Model Exchange's evaluations of the equations.
const ME_EVALUATION: StateSet = StateSet::of(&[Init, Ev, Ct, Term]);

impl Call {
    /// The interface the function belongs to.
    #[must_use]
    #[inline]
    pub const fn interface(self) -> Interface {
        match self {
            Call::InstantiateModelExchange
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetContinuousStateDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates
            | Call::GetNumberOfEventIndicators
            | Call::GetNumberOfContinuousStates => Interface::ModelExchange,
            Call::InstantiateCoSimulation
            | Call::EnterStepMode
            | Call::GetOutputDerivatives
            | Call::DoStep => Interface::CoSimulation,
            Call::InstantiateScheduledExecution | Call::ActivateModelPartition => SCHEDULED,
            _ => Interface::Common,
        }
    }

    /// The states in which the standard allows this call. Fatal is in no set.
    #[must_use]
    #[inline]
    pub const fn legal_states(self) -> StateSet {
        use Call::*;
        match self {
            GetVersion => StateSet::of(&[Se, Inst, Conf, Init, Ev, Ct, Step, Iu, Reconf, Term]),
            SetDebugLogging | FreeInstance | Reset => SETTABLE,
            InstantiateModelExchange | InstantiateCoSimulation | InstantiateScheduledExecution => {
                StateSet::of(&[Se])
            }
            EnterInitializationMode => StateSet::of(&[Inst]),
            ExitInitializationMode => StateSet::of(&[Init]),
            EnterEventMode => StateSet::of(&[Ct, Step]),
            Terminate => StateSet::of(&[Ev, Ct, Step]),
            GetFloat32 | GetFloat64 | GetInt8 | GetUInt8 | GetInt16 | GetUInt16 | GetInt32
            | GetUInt32 | GetInt64 | GetUInt64 | GetBoolean | GetString | GetBinary => GETTABLE,
            GetClock | SetClock => StateSet::of(&[Ev]),
            SetFloat32 | SetFloat64 => SET_FLOAT,
            SetInt8 | SetUInt8 | SetInt16 | SetUInt16 | SetInt32 | SetUInt32 | SetInt64
            | SetUInt64 | SetBoolean | SetString | SetBinary => SET_DISCRETE,
            GetNumberOfVariableDependencies | GetVariableDependencies => SETTABLE,
            GetFMUState
            | SetFMUState
            | FreeFMUState
            | SerializedFMUStateSize
            | SerializeFMUState
            | DeserializeFMUState => SETTABLE,
            GetDirectionalDerivative | GetAdjointDerivative => DERIVATIVES,
            EnterConfigurationMode => StateSet::of(&[Inst, Ev, Step]),
            ExitConfigurationMode => StateSet::of(&[Conf, Reconf]),
            GetIntervalDecimal | GetIntervalFraction => StateSet::of(&[Init, Ev]),
            GetShiftDecimal | GetShiftFraction | SetIntervalDecimal | SetIntervalFraction
            | SetShiftDecimal | SetShiftFraction => StateSet::of(&[Init]),
            EvaluateDiscreteStates | UpdateDiscreteStates => StateSet::of(&[Ev]),
            EnterContinuousTimeMode => StateSet::of(&[Ev]),
            CompletedIntegratorStep | SetTime | SetContinuousStates => StateSet::of(&[Ct]),
            GetContinuousStateDerivatives
            | GetEventIndicators
            | GetContinuousStates
            | GetNominalsOfContinuousStates => ME_EVALUATION,
            GetNumberOfEventIndicators | GetNumberOfContinuousStates => StateSet::of(&[Inst, Ev]),
            EnterStepMode => StateSet::of(&[Ev]),
            GetOutputDerivatives => StateSet::of(&[Step, Iu, Term]),
            DoStep => StateSet::of(&[Step]),
            // Clock Activation Mode of Scheduled Execution only.
            ActivateModelPartition => StateSet::EMPTY,
        }
    }
}

/// Is `call` legal in `state`?
#[must_use]
#[inline]
pub const fn allowed(call: Call, state: ModelState) -> bool {
    call.legal_states().contains(state)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::FMI3_FUNCTION_NAMES;

    /// The "Allowed Function Calls" of each state of FMI 3.0.2, transcribed
    /// state by state from the standard's text (sections 2.3.2-2.3.8, 3.2.1,
    /// 4.2.1-4.2.2), with the functions of the super states a state is in
    /// ("FMU State Settable": the six FMU-state functions, fmi3SetDebugLogging,
    /// fmi3Reset, fmi3FreeInstance, and the dependency functions, valid before
    /// and after initialisation; "Initialized": fmi3Terminate and
    /// fmi3GetNominalsOfContinuousStates). A second, independent encoding (by
    /// state, not by function) to check `legal_states`. fmi3Get* in
    /// Instantiated: the state's table of equations ("Get variable start
    /// values"); fmi3GetVersion: "allowed always".
    const SETTABLE_CALLS: &[&str] = &[
        "fmi3SetDebugLogging",
        "fmi3Reset",
        "fmi3FreeInstance",
        "fmi3GetFMUState",
        "fmi3SetFMUState",
        "fmi3FreeFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SerializeFMUState",
        "fmi3DeserializeFMUState",
        "fmi3GetNumberOfVariableDependencies",
        "fmi3GetVariableDependencies",
    ];
    const GETTERS: &[&str] = &[
        "fmi3GetFloat32",
        "fmi3GetFloat64",
        "fmi3GetInt8",
        "fmi3GetUInt8",
        "fmi3GetInt16",
        "fmi3GetUInt16",
        "fmi3GetInt32",
        "fmi3GetUInt32",
        "fmi3GetInt64",
        "fmi3GetUInt64",
        "fmi3GetBoolean",
        "fmi3GetString",
        "fmi3GetBinary",
    ];
    const FLOAT_SETTERS: &[&str] = &["fmi3SetFloat32", "fmi3SetFloat64"];
    const OTHER_SETTERS: &[&str] = &[
        "fmi3SetInt8",
        "fmi3SetUInt8",
        "fmi3SetInt16",
        "fmi3SetUInt16",
        "fmi3SetInt32",
        "fmi3SetUInt32",
        "fmi3SetInt64",
        "fmi3SetUInt64",
        "fmi3SetBoolean",
        "fmi3SetString",
        "fmi3SetBinary",
    ];

    fn allowed_in(state: ModelState) -> Vec<&'static str> {
        let mut v: Vec<&str> = vec!["fmi3GetVersion"];
        let settable = !matches!(state, Se | Conf | Reconf | Iu);
        if settable {
            v.extend(SETTABLE_CALLS);
        }
        let own: &[&[&str]] = match state {
            Se => &[&[
                "fmi3InstantiateModelExchange",
                "fmi3InstantiateCoSimulation",
                "fmi3InstantiateScheduledExecution",
            ]],
            Inst => &[
                GETTERS,
                FLOAT_SETTERS,
                OTHER_SETTERS,
                &[
                    "fmi3EnterConfigurationMode",
                    "fmi3GetNumberOfContinuousStates",
                    "fmi3GetNumberOfEventIndicators",
                    "fmi3EnterInitializationMode",
                ],
            ],
            Conf => &[FLOAT_SETTERS, OTHER_SETTERS, &["fmi3ExitConfigurationMode"]],
            Init => &[
                GETTERS,
                FLOAT_SETTERS,
                OTHER_SETTERS,
                &[
                    "fmi3GetContinuousStateDerivatives",
                    "fmi3GetContinuousStates",
                    "fmi3GetNominalsOfContinuousStates",
                    "fmi3GetDirectionalDerivative",
                    "fmi3GetAdjointDerivative",
                    "fmi3GetEventIndicators",
                    "fmi3GetShiftDecimal",
                    "fmi3GetShiftFraction",
                    "fmi3GetIntervalDecimal",
                    "fmi3GetIntervalFraction",
                    "fmi3SetShiftDecimal",
                    "fmi3SetShiftFraction",
                    "fmi3SetIntervalDecimal",
                    "fmi3SetIntervalFraction",
                    "fmi3ExitInitializationMode",
                ],
            ],
            Ev => &[
                GETTERS,
                FLOAT_SETTERS,
                OTHER_SETTERS,
                &[
                    "fmi3SetClock",
                    "fmi3GetClock",
                    "fmi3GetIntervalDecimal",
                    "fmi3GetIntervalFraction",
                    "fmi3GetDirectionalDerivative",
                    "fmi3GetAdjointDerivative",
                    "fmi3GetContinuousStates",
                    "fmi3GetContinuousStateDerivatives",
                    "fmi3GetEventIndicators",
                    "fmi3GetNumberOfContinuousStates",
                    "fmi3GetNumberOfEventIndicators",
                    "fmi3EvaluateDiscreteStates",
                    "fmi3UpdateDiscreteStates",
                    "fmi3EnterConfigurationMode",
                    "fmi3EnterContinuousTimeMode",
                    "fmi3EnterStepMode",
                    "fmi3Terminate",
                    "fmi3GetNominalsOfContinuousStates",
                ],
            ],
            Ct => &[
                GETTERS,
                FLOAT_SETTERS,
                &[
                    "fmi3SetTime",
                    "fmi3SetContinuousStates",
                    "fmi3GetContinuousStates",
                    "fmi3GetContinuousStateDerivatives",
                    "fmi3GetEventIndicators",
                    "fmi3CompletedIntegratorStep",
                    "fmi3EnterEventMode",
                    "fmi3GetDirectionalDerivative",
                    "fmi3GetAdjointDerivative",
                    "fmi3Terminate",
                    "fmi3GetNominalsOfContinuousStates",
                ],
            ],
            Step => &[
                GETTERS,
                FLOAT_SETTERS,
                OTHER_SETTERS,
                &[
                    "fmi3GetOutputDerivatives",
                    "fmi3GetDirectionalDerivative",
                    "fmi3GetAdjointDerivative",
                    "fmi3DoStep",
                    "fmi3EnterEventMode",
                    "fmi3EnterConfigurationMode",
                    "fmi3Terminate",
                ],
            ],
            Iu => &[GETTERS, FLOAT_SETTERS, &["fmi3GetOutputDerivatives"]],
            Reconf => &[FLOAT_SETTERS, OTHER_SETTERS, &["fmi3ExitConfigurationMode"]],
            Term => &[
                GETTERS,
                &[
                    "fmi3GetContinuousStateDerivatives",
                    "fmi3GetContinuousStates",
                    "fmi3GetNominalsOfContinuousStates",
                    "fmi3GetEventIndicators",
                    "fmi3GetDirectionalDerivative",
                    "fmi3GetAdjointDerivative",
                    "fmi3GetOutputDerivatives",
                ],
            ],
            ModelState::Fatal => return Vec::new(),
        };
        for list in own {
            v.extend(*list);
        }
        v
    }

    #[test]
    fn every_state_allows_exactly_the_standards_list() {
        for state in ModelState::ALL {
            let want = allowed_in(state);
            for call in Call::ALL {
                assert_eq!(
                    allowed(call, state),
                    want.contains(&call.name()),
                    "{} in {state}",
                    call.name()
                );
            }
            for name in &want {
                assert!(
                    Call::ALL.iter().any(|c| c.name() == *name),
                    "{name} is no function"
                );
            }
        }
    }

    #[test]
    fn call_names_are_the_header_function_list() {
        let names: Vec<&str> = Call::ALL.iter().map(|c| c.name()).collect();
        assert_eq!(names, FMI3_FUNCTION_NAMES);
    }

    #[test]
    fn nothing_is_legal_in_fatal_and_only_scheduled_execution_is_never_legal() {
        for call in Call::ALL {
            assert!(!allowed(call, ModelState::Fatal), "{}", call.name());
            let somewhere = ModelState::ALL.iter().any(|s| allowed(call, *s));
            assert_eq!(
                somewhere,
                call != Call::ActivateModelPartition,
                "{}",
                call.name()
            );
        }
    }

    #[test]
    fn interfaces_and_a_few_combinations_spelled_out() {
        assert_eq!(Call::DoStep.interface(), Interface::CoSimulation);
        assert_eq!(Call::SetTime.interface(), Interface::ModelExchange);
        assert_eq!(Call::EnterEventMode.interface(), Interface::Common);
        assert!(allowed(Call::DoStep, Step));
        assert!(
            !allowed(Call::DoStep, Iu),
            "no nested step from the callback"
        );
        assert!(!allowed(Call::FreeInstance, Iu), "not from inside the step");
        assert!(!allowed(Call::GetFMUState, Iu));
        assert!(allowed(Call::SetFloat64, Iu) && !allowed(Call::SetBoolean, Iu));
        assert!(allowed(Call::GetFloat64, Inst), "start values");
        assert!(!allowed(Call::GetDirectionalDerivative, Inst));
        assert!(allowed(Call::SetTime, Ct) && !allowed(Call::SetTime, Ev));
        assert!(!allowed(Call::Terminate, Term) && !allowed(Call::Terminate, Inst));
        assert!(allowed(Call::SetFMUState, Term), "restore after an error");
        assert!(!allowed(Call::SetFloat64, Term));
    }
}
