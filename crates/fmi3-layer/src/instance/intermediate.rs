//! fmi3DoStep as a whole, and Intermediate Update Mode.
//!
//! With an intermediate-update callback the importer calls back into this
//! very instance (fmi3GetFloat64, fmi3SetFloat64, fmi3GetOutputDerivatives)
//! while the step runs. To keep that free of aliasing:
//! - No reference to the instance is held while the callback runs: fmi3DoStep
//!   works on the instance pointer ([`Instance::do_step_raw`]) and makes a
//!   short-lived `&mut` for each phase (checks; entering and leaving
//!   Intermediate Update Mode; the end of the step). A re-entrant call makes
//!   its own `&mut` from the host's pointer, as every call does.
//! - The model is moved out of the instance into this frame for the step (a
//!   placeholder `M::new()` stays behind), so the model the step mutates is
//!   not inside the instance the re-entrant calls reference.
//! - At each internal step the model hands itself to the hook as `&mut M`;
//!   the hook stores a raw pointer derived from it in the instance (`fmi_layer_core::Stepped`),
//!   switches to Intermediate Update Mode and calls the importer. Re-entrant
//!   gets and sets go through that pointer (the state table admits nothing
//!   else in that mode); the hook's `&mut M` is not used until the callback
//!   has returned, when the pointer is dropped. Inputs set this way reach the
//!   model at the time of that internal step.
//! - fmi3FreeInstance from inside the callback is refused (`ffi`): the step's
//!   frame still needs the instance.

use super::*;
use crate::logging::LogCategory;
use fmi_core::StepControl;
use fmi_layer_core::Stepped;

impl<M: FmiModel> Instance<M> {
    /// fmi3DoStep; `outputs_ok` is `ffi`'s check of the output pointers.
    /// Returns the status and what to write to the output arguments.
    ///
    /// # Safety
    /// `this` points to a live instance of this layer and no reference to it
    /// exists (the `ffi` entry point's contract).
    pub unsafe fn do_step_raw(
        this: *mut Self,
        t: f64,
        h: f64,
        outputs_ok: CallResult<()>,
    ) -> (fmi3Status, StepOutputs) {
        // Phase 1: checks, and the whole step when there is no callback.
        let mut end = None;
        let mut with_updates = false;
        let status = fmi_layer_core::run(
            unsafe { &mut *this },
            Call::DoStep,
            format_args!("currentCommunicationPoint={t}, communicationStepSize={h}"),
            |i| {
                outputs_ok?;
                i.check_step(t, h)?;
                if i.cs.intermediate_update.is_some() {
                    with_updates = true;
                } else {
                    end = Some(i.step_plain(t, h)?);
                }
                Ok(fmi3Status::fmi3OK)
            },
        );
        if !with_updates {
            let inst = unsafe { &*this };
            return (status, end.unwrap_or_else(|| inst.outputs_now()));
        }

        // Phase 2: the step with the model in this frame.
        let (callback, environment, can_return_early, set_requested, mut model) = {
            let inst = unsafe { &mut *this };
            let callback = inst.cs.intermediate_update.expect("checked in phase 1");
            let model = std::mem::replace(&mut inst.core.model, M::new());
            (
                callback,
                inst.log.environment(),
                inst.cs.early_return_allowed,
                inst.cs.required_inputs,
                model,
            )
        };
        let before = model.clone();
        let mut hook = |m: &mut M| unsafe {
            Self::intermediate_update(
                this,
                m,
                callback,
                environment,
                can_return_early,
                set_requested,
            )
        };
        let stepped = catch_unwind(AssertUnwindSafe(|| model.do_step_with(t, h, &mut hook)));

        // Phase 3: the model back in the instance, the outcome.
        let inst = unsafe { &mut *this };
        inst.core.stepped = None;
        match stepped {
            Err(payload) => {
                let status = inst.fatal(Call::DoStep, &*payload);
                (status, inst.outputs_now())
            }
            Ok(_) if inst.state == ModelState::Fatal => {
                // A re-entrant call panicked: the instance is unusable.
                inst.model = model;
                (fmi3Status::fmi3Fatal, inst.outputs_now())
            }
            Ok(result) => {
                inst.model = model;
                inst.transition(ModelState::StepMode);
                match inst.finish_step(result, before, t, h) {
                    // A warning left by a set inside the callback waited for this.
                    Ok(end) => (inst.warn_if_asked(Call::DoStep, fmi3Status::fmi3OK), end),
                    Err(f) => (inst.report(Call::DoStep, &f), inst.outputs_now()),
                }
            }
        }
    }

    /// One intermediate update: Intermediate Update Mode around the
    /// importer's callback, at the time of the model's internal step.
    ///
    /// # Safety
    /// As [`Self::do_step_raw`]; `m` is the model being stepped.
    unsafe fn intermediate_update(
        this: *mut Self,
        m: &mut M,
        callback: fmi3IntermediateUpdateCallback,
        environment: fmi3InstanceEnvironment,
        can_return_early: bool,
        set_requested: bool,
    ) -> StepControl {
        let time = m.time();
        let model: *mut M = m;
        {
            let inst = unsafe { &mut *this };
            inst.core.stepped = Some(Stepped {
                model,
                get_allowed: true,
                set_requested,
            });
            inst.transition(ModelState::IntermediateUpdateMode);
        }
        let mut requested = fmi3False;
        let mut at = time;
        // SAFETY: the host's callback with its own environment; the two output
        // pointers are locals of this frame.
        unsafe {
            callback(
                environment,
                time,
                set_requested.into(),
                fmi3True,
                fmi3True,
                can_return_early.into(),
                &mut requested,
                &mut at,
            );
        }
        let inst = unsafe { &mut *this };
        inst.core.stepped = None;
        if inst.state == ModelState::Fatal {
            return StepControl::ReturnAt(time);
        }
        inst.transition(ModelState::StepMode);
        if requested.is_true() && can_return_early {
            inst.log.debug(
                LogCategory::Events,
                format_args!("early return requested at t = {time}, earlyReturnTime = {at}"),
            );
            StepControl::ReturnAt(at)
        } else {
            StepControl::Continue
        }
    }
}
