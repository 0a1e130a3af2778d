//! The checks of a Co-Simulation step's arguments (the step itself, and what
//! a failed one leaves, are each standard's).

use super::Core;
use crate::failure::{CallResult, Failure};
use crate::standard::Standard;
use fmi_core::FmiModel;

/// Tolerance of the communication-point check: the host's
/// `currentCommunicationPoint` must equal the FMU's time up to
/// `64 eps |time|` (a few dozen roundings of a time computed differently by
/// host and FMU; at t = 1e6 s that is 1.4e-8 s) plus `1e-9 h` (a mismatch this
/// small changes the step length by a billionth). A mismatch within the
/// tolerance is harmless: the model steps from its own time to the host's
/// `t + h`, so no drift builds up.
#[must_use]
pub fn communication_tolerance(time: f64, h: f64) -> f64 {
    64.0 * f64::EPSILON * time.abs() + 1e-9 * h
}

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// A step from `t` by `h`, against the FMU's time and stop time.
    pub fn check_step(&self, t: f64, h: f64) -> CallResult<S::Status, ()> {
        let time = self.model.time();
        if !t.is_finite() {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t} is not finite"
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h} must be finite and > 0"
            )));
        }
        let tol = communication_tolerance(time, h);
        if (t - time).abs() > tol {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t:e} does not match the FMU's time {time:e} \
                 (difference {:e} > tolerance {tol:e})",
                t - time
            )));
        }
        let end = t + h;
        if end <= t {
            return Err(Failure::error(format!(
                "communicationStepSize = {h:e} is too small to advance time {t:e}"
            )));
        }
        if let Some(stop) = self.stop_time {
            if end > stop + communication_tolerance(stop, h) {
                return Err(Failure::error(format!(
                    "the step to t + h = {end:e} goes past stopTime = {stop:e}"
                )));
            }
        }
        Ok(())
    }
}
