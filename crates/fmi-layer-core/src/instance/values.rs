//! fmiXGet/Set of values: every value checked by the model, multi-value sets
//! atomic (on a copy of the model unless the model's precheck vouches for the
//! values). What a standard adds (FMI 3.0's access rules during a step's
//! callback, its independent variable) its layer checks first.

use super::Core;
use crate::failure::{need_len, CallResult, Failure};
use crate::standard::{Standard, Status};
use fmi_core::{FmiModel, ModelError, MultiSet, Phase, ValueReference};
use std::ffi::CString;

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// `out[i] = get(vr[i])`, after `access(vr[i])` allowed it.
    pub fn get_each<T>(
        &self,
        vr: &[ValueReference],
        out: &mut [T],
        access: impl Fn(ValueReference) -> CallResult<S::Status, ()>,
        get: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> CallResult<S::Status> {
        need_len::<S>(S::VALUES, out.len(), vr.len())?;
        let m = self.current_model();
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            access(r).map_err(|f| Failure::error(format!("vr[{i}] = {r}: {}", f.message)))?;
            *o =
                get(m, r).map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
        }
        Ok(S::Status::OK)
    }

    /// Set each value in turn; several at once atomically: by the model as a
    /// whole if `at_once` (see [`FmiModel::set_reals_at_once`]) takes them,
    /// else on a copy of the model, unless `precheck` (see
    /// [`FmiModel::precheck_reals`]) vouches for them.
    pub fn set_each<T: Copy>(
        &mut self,
        vr: &[ValueReference],
        values: &[T],
        set: impl Fn(&mut M, ValueReference, T, Phase) -> Result<(), ModelError>,
        precheck: impl Fn(&M, &[ValueReference], &[T], Phase) -> MultiSet,
        at_once: impl Fn(&mut M, &[ValueReference], &[T], Phase) -> MultiSet,
    ) -> CallResult<S::Status> {
        need_len::<S>(S::VALUES, values.len(), vr.len())?;
        let ph = S::phase(self.state);
        let discard_ok = S::DISCARD_ON_SET;
        if vr.len() > 1 {
            let mut taken = false;
            self.change_model(false, |m| {
                let Some(done) = at_once(m, vr, values, ph) else {
                    return Ok(());
                };
                taken = true;
                done.map_err(|(i, e)| {
                    let r = vr[i];
                    Failure::model(e, discard_ok, format_args!("vr[{i}] = {r}: "))
                })
            })?;
            if taken {
                return Ok(S::Status::OK);
            }
        }
        let several =
            fmi_core::needs_copy(vr.len(), || precheck(self.current_model(), vr, values, ph))
                .map_err(|(i, e)| {
                    let r = vr[i];
                    Failure::model(e, discard_ok, format_args!("vr[{i}] = {r}: "))
                })?;
        self.change_model(several, |m| {
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                set(m, r, v, ph)
                    .map_err(|e| Failure::model(e, discard_ok, format_args!("vr[{i}] = {r}: ")))?;
            }
            Ok(())
        })?;
        Ok(S::Status::OK)
    }

    /// Points `out` to NUL-terminated copies of the String values (after
    /// `access` allowed each), owned by the instance and valid until the next
    /// fmiXGetString (or fmiXReset / fmiXFreeInstance).
    pub fn get_string(
        &mut self,
        vr: &[ValueReference],
        out: &mut [*const std::ffi::c_char],
        access: impl Fn(ValueReference) -> CallResult<S::Status, ()>,
    ) -> CallResult<S::Status> {
        need_len::<S>(S::VALUES, out.len(), vr.len())?;
        let mut strings = Vec::with_capacity(vr.len());
        for (i, &r) in vr.iter().enumerate() {
            access(r)?;
            let s = self
                .current_model()
                .get_string(r)
                .map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
            let c = CString::new(s).map_err(|_| {
                Failure::error(format!(
                    "vr[{i}] = {r}: the string value contains a NUL byte"
                ))
            })?;
            strings.push(c);
        }
        for (o, s) in out.iter_mut().zip(&strings) {
            *o = s.as_ptr();
        }
        self.strings = strings;
        Ok(S::Status::OK)
    }
}
