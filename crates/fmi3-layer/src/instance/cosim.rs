//! Co-Simulation: fmi3DoStep without intermediate updates (with them:
//! `intermediate`), what a failed step leaves, and fmi3GetOutputDerivatives
//! (the checks of a step's arguments are `fmi_layer_core`'s).

use super::*;

/// What fmi3DoStep returns besides its status (`eventHandlingNeeded` and
/// `terminateSimulation` are always false: no events, no reason to stop).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutputs {
    /// The step ended before `t + h` (only on the importer's request).
    pub early_return: bool,
    /// The FMU's time after the call.
    pub last_successful_time: f64,
}

impl<M: FmiModel> Instance<M> {
    /// What the importer reads after a call that did not complete a step.
    pub(super) fn outputs_now(&self) -> StepOutputs {
        StepOutputs {
            early_return: false,
            last_successful_time: self.model.time(),
        }
    }

    /// The step without intermediate updates.
    pub(super) fn step_plain(&mut self, t: f64, h: f64) -> CallResult<StepOutputs> {
        let before = self.model.clone();
        let result = self.model.do_step(t, h);
        self.finish_step(result, before, t, h)
    }

    /// After the model's step: the outputs, or on failure the model back at
    /// `before` (see the module documentation of `instance` for the statuses).
    pub(super) fn finish_step(
        &mut self,
        result: Result<(), ModelError>,
        before: M,
        t: f64,
        h: f64,
    ) -> CallResult<StepOutputs> {
        match result {
            Ok(()) => {
                let time = self.model.time();
                Ok(StepOutputs {
                    early_return: time < t + h,
                    last_successful_time: time,
                })
            }
            Err(e) => {
                let reached = self.model.time();
                self.model = before;
                let severity = e.severity;
                let f = Failure::model(
                    e,
                    true,
                    format_args!(
                        "step from {t:e} by {h:e} stopped at t = {reached:e}, the FMU is back at {t:e}: "
                    ),
                );
                if severity == Severity::Error {
                    self.transition(ModelState::Terminated);
                }
                Err(f)
            }
        }
    }

    /// Of the outputs accessible now, orders from 1.
    pub fn get_output_derivatives(
        &self,
        vr: &[ValueReference],
        order: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        let allowed = |r, k| {
            self.intermediate_get(r).map_err(|f| f.message)?;
            if k < 1 {
                return Err(format!("order {k} (orders start at 1)"));
            }
            Ok(())
        };
        self.core
            .output_derivatives(vr, order, out, allowed, M::output_derivative)
    }
}
