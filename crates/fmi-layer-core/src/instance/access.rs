//! The model the values belong to now (the stepped one while a step's
//! callback runs), and changes to it that are atomic: "either every value is
//! taken or none".

use super::Core;
use crate::failure::CallResult;
use crate::standard::Standard;
use fmi_core::FmiModel;

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// The model the values belong to now.
    #[must_use]
    pub fn current_model(&self) -> &M {
        match &self.stepped {
            // SAFETY: `stepped` is set only while the model's hook runs the
            // host's callback; the pointer comes from the hook's `&mut M`,
            // which is not used until the callback returns.
            Some(v) => unsafe { &*v.model },
            None => &self.model,
        }
    }

    /// Apply `f` to [`Self::current_model`]; `several` on a copy kept only on
    /// success. A single model call is atomic by the [`FmiModel`] contract (a
    /// failed `set_*` leaves the model unchanged), so the clone is spared
    /// then (one input per call, fmiXSetTime, fmiXSetContinuousStates).
    pub fn change_model(
        &mut self,
        several: bool,
        f: impl FnOnce(&mut M) -> CallResult<S::Status, ()>,
    ) -> CallResult<S::Status, ()> {
        let target: &mut M = match &mut self.stepped {
            // SAFETY: as in `current_model`.
            Some(v) => unsafe { &mut *v.model },
            None => &mut self.model,
        };
        if several {
            let mut m = target.clone();
            f(&mut m)?;
            *target = m;
            Ok(())
        } else {
            f(target)
        }
    }

    /// Apply `f` to a copy of the model and keep it only on success.
    pub fn atomically(
        &mut self,
        f: impl FnOnce(&mut M) -> CallResult<S::Status, ()>,
    ) -> CallResult<S::Status, ()> {
        self.change_model(true, f)
    }
}
