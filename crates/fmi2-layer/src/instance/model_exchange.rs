//! Model Exchange, the calls only FMI 2.0 has (the rest is
//! `fmi_layer_core`'s): fmi2NewDiscreteStates.
//!
//! The calling sequence of FMI 2.0.4 section 3.2.3 (the legal states are in
//! `state::Call::legal_states`): fmi2ExitInitializationMode -> EventMode;
//! fmi2NewDiscreteStates stays in EventMode; fmi2EnterContinuousTimeMode ->
//! ContinuousTimeMode; fmi2EnterEventMode -> EventMode;
//! fmi2CompletedIntegratorStep stays in ContinuousTimeMode. The models behind
//! this layer have no events (no event indicators, no time events): the event
//! iteration ends at once and the integrator is never stopped.

use super::*;

impl<M: FmiModel> Instance<M> {
    /// No discrete states, no events: the event iteration is complete.
    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult {
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2False,
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: fmi2False,
            nextEventTimeDefined: fmi2False,
            nextEventTime: 0.0,
        };
        Ok(fmi2Status::fmi2OK)
    }
}
