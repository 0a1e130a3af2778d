//! FMI 3.0 intermediate update of the valve: fmi3DoStep with the importer's
//! callback at every internal integrator step.
//!
//! - The intermediate variables (`intermediateUpdate="true"` in the FMI 3.0
//!   description): the inputs `av`, `Qp`, `Pt` (get and set) and the outputs
//!   (get).
//! - The step is the integrator's own sequence of steps
//!   ([`ValveSim::step_towards_landing`]), one at a time: after each the model
//!   hands itself to the hook, at the time of that step, and at `t + h` last.
//!   Unlike a plain `do_step`, no step goes past `t + h`: inputs the master sets
//!   inside the next communication step must act from its start, so the
//!   integration never runs ahead of a communication point. When nothing is set
//!   the steps are those of [`ValveSim::advance_to_with`] to `t + h` (landing on
//!   it), bit for bit. Inputs set by the hook are continuous changes (no
//!   integrator restart) held from that time on.
//! - Early return: at the step the request came at when its time is not
//!   later, else the valve is put exactly at the requested time.

use super::md;
use super::valve::{Run, Valve};
use crate::simulator::ValveSim;
use fmi_core::{IntermediateAccess, ModelError, StepControl, ValueReference};
use fmi_md::vars::Bound;

/// How `vr` may be accessed in Intermediate Update Mode.
#[must_use]
pub fn access(vr: ValueReference) -> Option<IntermediateAccess> {
    match md::binding(vr)? {
        Bound::Input(_) => Some(IntermediateAccess::GetAndSet),
        Bound::Output(_) => Some(IntermediateAccess::Get),
        _ => None,
    }
}

/// Accepted plus rejected steps so far.
fn attempts(sim: &ValveSim) -> u64 {
    let s = sim.stats();
    s.steps + s.rejected
}

impl Valve {
    /// The running simulation (an error before initialisation or in Model Exchange).
    pub(super) fn sim_mut(&mut self) -> Result<&mut ValveSim, ModelError> {
        match &mut self.run {
            Run::CoSimulation(sim) => Ok(sim),
            _ => Err(ModelError::error("fmi3DoStep before initialisation")),
        }
    }

    /// [`fmi_core::FmiModel::do_step_with`]: to exactly `t + h` (or earlier on
    /// request), `hook` after every accepted step. A solver failure is a
    /// discard and leaves the valve at the last accepted step, as in `do_step`;
    /// the steps of the whole call are bounded by the integrator's step limit.
    pub(super) fn step_with_updates(
        &mut self,
        t: f64,
        h: f64,
        hook: &mut dyn FnMut(&mut Self) -> StepControl,
    ) -> Result<(), ModelError> {
        let t_end = t + h;
        let mut target = t_end;
        let sim = self.sim_mut()?;
        let (first, budget) = (attempts(sim), sim.max_steps());
        loop {
            let sim = self.sim_mut()?;
            let reached = sim.step_towards_landing(target).map_err(|e| {
                ModelError::discard(format!("integration failed at t = {} s: {e}", sim.t()))
            })?;
            if attempts(sim) - first > budget {
                return Err(ModelError::discard(format!(
                    "more than {budget} integrator steps in one communication step, stopped at t = {} s",
                    sim.t()
                )));
            }
            self.in_step = true;
            let control = hook(self);
            self.in_step = false;
            if reached {
                let sim = self.sim_mut()?;
                let (t, x, u) = (sim.t(), *sim.state(), sim.inputs());
                self.check_validity(t, &x, &u);
                return Ok(());
            }
            if let StepControl::ReturnAt(at) = control {
                // Not later than this step (or NaN): return now.
                let now = self.sim_mut()?.t();
                if at.is_nan() || at <= now {
                    return Ok(());
                }
                target = target.min(at);
            }
        }
    }
}
