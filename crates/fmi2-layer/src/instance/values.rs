//! fmi2Get/Set Real, Integer, Boolean, String: every value checked by the model,
//! multi-value sets atomic.

use super::*;

impl<M: FmiModel> Instance<M> {
    fn get_each<T>(
        &self,
        vr: &[ValueReference],
        out: &mut [T],
        get: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> CallResult {
        need_len("value", out.len(), vr.len())?;
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            *o = get(&self.model, r)
                .map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Set each value in turn; several at once atomically: on a copy of the model,
    /// unless `precheck` (see [`FmiModel::precheck_reals`]) vouches for them.
    fn set_each<T: Copy>(
        &mut self,
        vr: &[ValueReference],
        values: &[T],
        set: impl Fn(&mut M, ValueReference, T, Phase) -> Result<(), ModelError>,
        precheck: impl Fn(&M, &[ValueReference], &[T], Phase) -> Option<Result<(), (usize, ModelError)>>,
    ) -> CallResult {
        need_len("value", values.len(), vr.len())?;
        let ph = phase(self.state);
        let several = fmi_core::needs_copy(vr.len(), || precheck(&self.model, vr, values, ph))
            .map_err(|(i, e)| {
                let r = vr[i];
                Failure::model(e, true, format_args!("vr[{i}] = {r}: "))
            })?;
        self.atomically_if(several, |m| {
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                set(m, r, v, ph)
                    .map_err(|e| Failure::model(e, true, format_args!("vr[{i}] = {r}: ")))?;
            }
            Ok(())
        })?;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn get_real(&self, vr: &[ValueReference], out: &mut [f64]) -> CallResult {
        self.get_each(vr, out, M::get_real)
    }

    pub fn get_integer(&self, vr: &[ValueReference], out: &mut [i32]) -> CallResult {
        self.get_each(vr, out, M::get_integer)
    }

    /// Booleans as fmi2True / fmi2False.
    pub fn get_boolean(&self, vr: &[ValueReference], out: &mut [fmi2Boolean]) -> CallResult {
        self.get_each(vr, out, |m, r| {
            m.get_boolean(r)
                .map(|b| if b { fmi2True } else { fmi2False })
        })
    }

    /// Writes pointers to NUL-terminated copies owned by the instance, valid
    /// until the next fmi2GetString (or fmi2Reset / fmi2FreeInstance).
    pub fn get_string(&mut self, vr: &[ValueReference], out: &mut [fmi2String]) -> CallResult {
        need_len("value", out.len(), vr.len())?;
        let mut strings = Vec::with_capacity(vr.len());
        for (i, &r) in vr.iter().enumerate() {
            let s = self
                .model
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
        Ok(fmi2Status::fmi2OK)
    }

    pub fn set_real(&mut self, vr: &[ValueReference], values: &[f64]) -> CallResult {
        self.set_each(vr, values, M::set_real, M::precheck_reals)
    }

    pub fn set_integer(&mut self, vr: &[ValueReference], values: &[i32]) -> CallResult {
        self.set_each(vr, values, M::set_integer, fmi_core::no_precheck)
    }

    /// Any non-zero fmi2Boolean is true.
    pub fn set_boolean(&mut self, vr: &[ValueReference], values: &[fmi2Boolean]) -> CallResult {
        self.set_each(
            vr,
            values,
            |m, r, v, ph| m.set_boolean(r, v != fmi2False, ph),
            fmi_core::no_precheck,
        )
    }

    pub fn set_string(&mut self, vr: &[ValueReference], values: &[&str]) -> CallResult {
        self.set_each(vr, values, M::set_string, fmi_core::no_precheck)
    }
}
