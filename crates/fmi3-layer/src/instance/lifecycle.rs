//! The calls of the lifecycle that FMI 3.0 has beyond the shared ones of
//! `fmi_layer_core`: fmi3EnterInitializationMode carries the experiment
//! (tolerance, start and stop time), fmi3EnterEventMode is refused on a
//! Co-Simulation instance, fmi3EnterStepMode.

use super::*;

impl<M: FmiModel> Instance<M> {
    /// The experiment goes to the model first (`setup_experiment`), then the
    /// model enters initialization: atomic together.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        self.core
            .setup_experiment(tolerance, start_time, stop_time, true)
    }

    /// Model Exchange: from Continuous-Time Mode. Co-Simulation: never (the
    /// instance was created with `eventModeUsed = fmi3False`).
    pub fn enter_event_mode(&mut self) -> CallResult {
        if self.kind == FmuKind::CoSimulation {
            return Err(Failure::error(
                "this Co-Simulation instance does not use Event Mode (hasEventMode=\"false\", eventModeUsed = fmi3False)",
            ));
        }
        self.core.enter_event_mode()
    }

    /// Legal in Event Mode only, which a Co-Simulation instance never enters.
    pub fn enter_step_mode(&mut self) -> CallResult {
        self.transition(ModelState::StepMode);
        Ok(fmi3Status::fmi3OK)
    }
}
