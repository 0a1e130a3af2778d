//! [`run`]: one call on an instance: interface and calling-sequence check, a
//! `logAll` trace of the call, the call, logging of a failure (prefixed with
//! the function's name), a warning the model left, a panic made Fatal. The
//! only place that catches a panic of the model for an existing instance.

use super::{Core, Layer};
use crate::failure::{CallResult, Failure};
use crate::standard::{FmuKind, Interface, Standard, Status};
use fmi_core::log::LogCategory;
use fmi_core::FmiModel;
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

type StatusOf<I> = <<I as Layer>::Std as Standard>::Status;

/// Run `f` as the call `call` (traced with `args`) on `this`.
pub fn run<I: Layer>(
    this: &mut I,
    call: <I::Std as Standard>::Call,
    args: fmt::Arguments<'_>,
    f: impl FnOnce(&mut I) -> CallResult<StatusOf<I>>,
) -> StatusOf<I> {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let core = this.core();
        // The trace only when it reaches the host: not even the call's name is
        // looked up otherwise (an importer's integrator makes millions of calls).
        if core.log.enabled(LogCategory::All) {
            core.log.debug(
                LogCategory::All,
                format_args!("{}({args})", I::Std::call_name(call)),
            );
        }
        core.check_allowed(call)?;
        f(this)
    }));
    let core = this.core_mut();
    match outcome {
        Ok(Ok(status)) => core.warn_if_asked(call, status),
        Ok(Err(fail)) => core.report(call, &fail),
        Err(payload) => core.fatal(call, &*payload),
    }
}

/// The text of a caught panic.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// After a call that succeeded: a warning the model left (see
    /// [`FmiModel::take_warning`]) is logged with `logStatusWarning` and makes
    /// the status Warning. While a step's callback runs, the model here is
    /// the stepped one's placeholder: its warnings wait until the step returns.
    #[inline]
    pub fn warn_if_asked(&mut self, call: S::Call, status: S::Status) -> S::Status {
        if self.stepped.is_some() {
            return status;
        }
        match self.model.take_warning() {
            Some(w) => self.report_warning(call, status, &w),
            None => status,
        }
    }

    /// The model's warning `w` logged, `status` made at least Warning (out of
    /// line: the calls of an importer's integrator rarely have one).
    #[cold]
    #[inline(never)]
    fn report_warning(&self, call: S::Call, status: S::Status, w: &str) -> S::Status {
        self.log
            .report(S::Status::WARNING, &format!("{}: {w}", S::call_name(call)));
        status.max(S::Status::WARNING)
    }

    /// Log a failure of `call` and return its status.
    pub fn report(&self, call: S::Call, fail: &Failure<S::Status>) -> S::Status {
        self.log.report(
            fail.status,
            &format!("{}: {}", S::call_name(call), fail.message),
        );
        fail.status
    }

    /// A caught panic: the instance becomes Fatal.
    pub fn fatal(&mut self, call: S::Call, payload: &(dyn std::any::Any + Send)) -> S::Status {
        self.state = S::FATAL;
        self.stepped = None;
        self.log.report(
            S::Status::FATAL,
            &format!(
                "{}: internal error (panic: {}); the instance is unusable, only {}FreeInstance is possible",
                S::call_name(call),
                panic_text(payload),
                S::PREFIX
            ),
        );
        S::Status::FATAL
    }

    #[inline]
    fn check_allowed(&self, call: S::Call) -> CallResult<S::Status, ()> {
        match (S::interface(call), self.kind) {
            (Interface::Unsupported(why), _) => return Err(Failure::error(why)),
            (Interface::ModelExchange, FmuKind::CoSimulation) => {
                return Err(Failure::error(S::ME_ON_CS))
            }
            (Interface::CoSimulation, FmuKind::ModelExchange) => {
                return Err(Failure::error(
                    "a Co-Simulation function called on a Model Exchange instance",
                ))
            }
            _ => {}
        }
        if S::allowed(call, self.state) {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "illegal call sequence: {} in state {}{}",
                S::call_name(call),
                self.state,
                S::illegal_note(call)
            )))
        }
    }

    /// Enter `to`, logged under `logEvents`.
    pub fn transition(&mut self, to: S::State) {
        if self.state != to {
            self.log.debug(
                LogCategory::Events,
                format_args!("state {} -> {to}", self.state),
            );
            self.state = to;
        }
    }
}
