//! Co-Simulation: input and output derivatives, fmi2DoStep, fmi2CancelStep, the
//! status queries.

use super::*;

impl<M: FmiModel> Instance<M> {
    pub fn set_real_input_derivatives(
        &mut self,
        vr: &[ValueReference],
        order: &[i32],
        value: &[f64],
    ) -> CallResult {
        need_len("order", order.len(), vr.len())?;
        need_len("value", value.len(), vr.len())?;
        self.change_model(vr.len() > 1, |m| {
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(value).enumerate() {
                m.set_real_input_derivative(r, k, v).map_err(|e| {
                    Failure::model(e, false, format_args!("vr[{i}] = {r}, order {k}: "))
                })?;
            }
            Ok(())
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    /// The model checks every value reference and order.
    pub fn get_real_output_derivatives(
        &self,
        vr: &[ValueReference],
        order: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        let any = |_, _| Ok(());
        let get = M::get_real_output_derivative;
        self.core.output_derivatives(vr, order, out, any, get)
    }

    /// See the module documentation for the statuses; the new time is `t + h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.check_step(t, h)?;
        match self.model.do_step(t, h) {
            Ok(()) => Ok(fmi2Status::fmi2OK),
            Err(e) => {
                let reached = self.model.time();
                let status = e.severity;
                let f = Failure::model(
                    e,
                    true,
                    format_args!("step from {t:e} by {h:e} stopped at t = {reached:e} (fmi2LastSuccessfulTime): "),
                );
                self.transition(match status {
                    Severity::Discard => ModelState::StepFailed,
                    Severity::Error => ModelState::Error,
                });
                Err(f)
            }
        }
    }

    /// Never legal (no step is ever in progress); kept for the table's sake.
    pub fn cancel_step(&mut self) -> CallResult {
        Err(Failure::error(
            "fmi2DoStep is synchronous, there is no step to cancel",
        ))
    }

    fn status_kind_error(&self, call: Call, kind: fmi2StatusKind) -> Failure {
        match kind.name() {
            None => Failure::error(format!("invalid fmi2StatusKind {}", kind.0)),
            Some("fmi2PendingStatus") => {
                Failure::error("fmi2PendingStatus: no step is pending (fmi2DoStep is synchronous)")
            }
            Some(n) => Failure::error(format!(
                "status kind {n} is not provided by {}",
                call.name()
            )),
        }
    }

    /// fmi2DoStepStatus: the status of the last step (steps are synchronous:
    /// fmi2Discard in StepFailed, else fmi2OK).
    pub fn get_status(&self, kind: fmi2StatusKind, out: &mut fmi2Status) -> CallResult {
        if kind != fmi2StatusKind::fmi2DoStepStatus {
            return Err(self.status_kind_error(Call::GetStatus, kind));
        }
        *out = if self.state == ModelState::StepFailed {
            fmi2Status::fmi2Discard
        } else {
            fmi2Status::fmi2OK
        };
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2LastSuccessfulTime: the model's time (where the last step ended or,
    /// after fmi2Discard, stopped).
    pub fn get_real_status(&self, kind: fmi2StatusKind, out: &mut f64) -> CallResult {
        if kind != fmi2StatusKind::fmi2LastSuccessfulTime {
            return Err(self.status_kind_error(Call::GetRealStatus, kind));
        }
        *out = self.model.time();
        Ok(fmi2Status::fmi2OK)
    }

    /// No integer status kind exists in FMI 2.0: always an error.
    pub fn get_integer_status(&self, kind: fmi2StatusKind, _out: &mut i32) -> CallResult {
        Err(self.status_kind_error(Call::GetIntegerStatus, kind))
    }

    /// fmi2Terminated: fmi2False (the FMU never asks to stop the simulation).
    pub fn get_boolean_status(&self, kind: fmi2StatusKind, out: &mut fmi2Boolean) -> CallResult {
        if kind != fmi2StatusKind::fmi2Terminated {
            return Err(self.status_kind_error(Call::GetBooleanStatus, kind));
        }
        *out = fmi2False;
        Ok(fmi2Status::fmi2OK)
    }

    /// Only fmi2PendingStatus is defined, and no step is ever pending.
    pub fn get_string_status(&self, kind: fmi2StatusKind, _out: &mut fmi2String) -> CallResult {
        Err(self.status_kind_error(Call::GetStringStatus, kind))
    }
}
