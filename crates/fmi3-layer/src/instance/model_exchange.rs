//! Model Exchange, the calls only FMI 3.0 has (the rest is
//! `fmi_layer_core`'s): fmi3UpdateDiscreteStates (also the Co-Simulation one,
//! never reached there: no Event Mode), fmi3EvaluateDiscreteStates,
//! the numbers of states and event indicators.
//!
//! The calling sequence of FMI 3.0.2 section 3.2 (the legal states are in
//! `state::Call::legal_states`): fmi3ExitInitializationMode -> EventMode;
//! fmi3UpdateDiscreteStates stays in EventMode; fmi3EnterContinuousTimeMode ->
//! ContinuousTimeMode; fmi3EnterEventMode -> EventMode;
//! fmi3CompletedIntegratorStep stays in ContinuousTimeMode. The models behind
//! this layer have no events (no event indicators, no time events, no
//! discrete states): the event iteration ends at once and the integrator is
//! never stopped.

use super::*;

/// What fmi3UpdateDiscreteStates returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteUpdate {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    /// The time of the next time event, if any.
    pub next_event_time: Option<f64>,
}

impl<M: FmiModel> Instance<M> {
    /// No discrete states, no events: the event iteration is complete.
    pub fn update_discrete_states(&mut self, out: &mut DiscreteUpdate) -> CallResult {
        *out = DiscreteUpdate::default();
        Ok(fmi3Status::fmi3OK)
    }

    /// providesEvaluateDiscreteStates="false": ignored, as the standard says.
    pub fn evaluate_discrete_states(&mut self) -> CallResult {
        Ok(fmi3Status::fmi3OK)
    }

    pub fn get_number_of_event_indicators(&self, n: &mut usize) -> CallResult {
        *n = self.model.n_event_indicators();
        Ok(fmi3Status::fmi3OK)
    }

    pub fn get_number_of_continuous_states(&self, n: &mut usize) -> CallResult {
        *n = self.model.n_states();
        Ok(fmi3Status::fmi3OK)
    }
}
