//! fmi2Get/Set Real, Integer, Boolean, String: the shared value calls of
//! `fmi_layer_core` with FMI 2.0's Boolean type; every value reference may be
//! accessed.

use super::*;

/// FMI 2.0 has no access rule beyond the model's own.
fn any(_: ValueReference) -> CallResult<()> {
    Ok(())
}

impl<M: FmiModel> Instance<M> {
    pub fn get_real(&self, vr: &[ValueReference], out: &mut [f64]) -> CallResult {
        self.core.get_each(vr, out, any, M::get_real)
    }

    pub fn get_integer(&self, vr: &[ValueReference], out: &mut [i32]) -> CallResult {
        self.core.get_each(vr, out, any, M::get_integer)
    }

    /// Booleans as fmi2True / fmi2False.
    pub fn get_boolean(&self, vr: &[ValueReference], out: &mut [fmi2Boolean]) -> CallResult {
        self.core.get_each(vr, out, any, |m, r| {
            m.get_boolean(r)
                .map(|b| if b { fmi2True } else { fmi2False })
        })
    }

    /// Pointers to copies owned by the instance, valid until the next
    /// fmi2GetString (or fmi2Reset / fmi2FreeInstance).
    pub fn get_string(&mut self, vr: &[ValueReference], out: &mut [fmi2String]) -> CallResult {
        self.core.get_string(vr, out, any)
    }

    pub fn set_real(&mut self, vr: &[ValueReference], values: &[f64]) -> CallResult {
        self.core.set_each(
            vr,
            values,
            M::set_real,
            M::precheck_reals,
            M::set_reals_at_once,
        )
    }

    pub fn set_integer(&mut self, vr: &[ValueReference], values: &[i32]) -> CallResult {
        self.core.set_each(
            vr,
            values,
            M::set_integer,
            fmi_core::no_precheck,
            fmi_core::not_at_once,
        )
    }

    /// Any non-zero fmi2Boolean is true.
    pub fn set_boolean(&mut self, vr: &[ValueReference], values: &[fmi2Boolean]) -> CallResult {
        self.core.set_each(
            vr,
            values,
            |m, r, v, ph| m.set_boolean(r, v != fmi2False, ph),
            fmi_core::no_precheck,
            fmi_core::not_at_once,
        )
    }

    pub fn set_string(&mut self, vr: &[ValueReference], values: &[&str]) -> CallResult {
        self.core.set_each(
            vr,
            values,
            M::set_string,
            fmi_core::no_precheck,
            fmi_core::not_at_once,
        )
    }
}
