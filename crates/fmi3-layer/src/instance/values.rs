//! fmi3Get/Set{VariableType}: every value checked by the model, multi-value
//! sets atomic, `nValues == nValueReferences` (every variable is a scalar).
//! The model's FMI 2.0-named accessors carry the FMI 3.0 types: Float64 =
//! `get_real`, Int32 = `get_integer`, Boolean, String; the other types have no
//! variables. The independent variable ([`FmiModel::INDEPENDENT_VR`]) reads as
//! the model's time. In Intermediate Update Mode only the intermediate
//! variables the importer named at instantiation are accessible, and only as
//! the FMU's callback allowed (get / set requested).

use super::*;
use fmi_core::IntermediateAccess;

/// The error for a value reference of a type this layer's models do not have.
fn no_variables(ty: &str, vr: ValueReference) -> ModelError {
    ModelError::error(format!(
        "no {ty} variable has value reference {vr} (this FMU has no {ty} variables)"
    ))
}

impl<M: FmiModel> Instance<M> {
    /// In Intermediate Update Mode: may `vr` be read?
    pub(super) fn intermediate_get(&self, vr: ValueReference) -> CallResult<()> {
        let Some(v) = &self.view else { return Ok(()) };
        if !v.get_allowed {
            return Err(Failure::error(
                "intermediateVariableGetAllowed = fmi3False at this intermediate update",
            ));
        }
        if M::intermediate_access(vr).is_none() || self.cs.required.binary_search(&vr).is_err() {
            return Err(Failure::error(format!(
                "value reference {vr} is not one of the requiredIntermediateVariables of \
                 fmi3InstantiateCoSimulation (only those may be accessed in Intermediate Update Mode)"
            )));
        }
        Ok(())
    }

    /// In Intermediate Update Mode: may `vr` be set?
    fn intermediate_set(&self, vr: ValueReference) -> CallResult<()> {
        let Some(v) = &self.view else { return Ok(()) };
        if !v.set_requested {
            return Err(Failure::error(
                "intermediateVariableSetRequested = fmi3False at this intermediate update",
            ));
        }
        self.intermediate_get(vr)?;
        if M::intermediate_access(vr) != Some(IntermediateAccess::GetAndSet) {
            return Err(Failure::error(format!(
                "value reference {vr} is an intermediate output: only inputs may be set in Intermediate Update Mode"
            )));
        }
        Ok(())
    }

    fn get_each<T>(
        &self,
        vr: &[ValueReference],
        out: &mut [T],
        get: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> CallResult {
        need_len("values", out.len(), vr.len())?;
        let m = self.current_model();
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            self.intermediate_get(r)
                .map_err(|f| Failure::error(format!("vr[{i}] = {r}: {}", f.message)))?;
            *o =
                get(m, r).map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
        }
        Ok(fmi3Status::fmi3OK)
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
        need_len("values", values.len(), vr.len())?;
        for (i, &r) in vr.iter().enumerate() {
            self.intermediate_set(r)
                .map_err(|f| Failure::error(format!("vr[{i}] = {r}: {}", f.message)))?;
            if Some(r) == M::INDEPENDENT_VR {
                return Err(Failure::error(format!(
                    "vr[{i}] = {r} is the independent variable (time): it starts at \
                     fmi3EnterInitializationMode's startTime and is advanced by fmi3DoStep / fmi3SetTime"
                )));
            }
        }
        let ph = phase(self.state);
        let several =
            fmi_core::needs_copy(vr.len(), || precheck(self.current_model(), vr, values, ph))
                .map_err(|(i, e)| {
                    let r = vr[i];
                    Failure::model(e, false, format_args!("vr[{i}] = {r}: "))
                })?;
        self.change_model(several, |m| {
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                set(m, r, v, ph)
                    .map_err(|e| Failure::model(e, false, format_args!("vr[{i}] = {r}: ")))?;
            }
            Ok(())
        })?;
        Ok(fmi3Status::fmi3OK)
    }

    /// Float64: the model's Reals, and the independent variable.
    pub fn get_float64(&self, vr: &[ValueReference], out: &mut [f64]) -> CallResult {
        self.get_each(vr, out, |m, r| {
            if Some(r) == M::INDEPENDENT_VR {
                Ok(m.time())
            } else {
                m.get_real(r)
            }
        })
    }

    pub fn set_float64(&mut self, vr: &[ValueReference], values: &[f64]) -> CallResult {
        self.set_each(vr, values, M::set_real, M::precheck_reals)
    }

    pub fn get_int32(&self, vr: &[ValueReference], out: &mut [i32]) -> CallResult {
        self.get_each(vr, out, M::get_integer)
    }

    pub fn set_int32(&mut self, vr: &[ValueReference], values: &[i32]) -> CallResult {
        self.set_each(vr, values, M::set_integer, fmi_core::no_precheck)
    }

    pub fn get_boolean(&self, vr: &[ValueReference], out: &mut [fmi3Boolean]) -> CallResult {
        self.get_each(vr, out, |m, r| m.get_boolean(r).map(fmi3Boolean::from))
    }

    /// Any non-zero byte is true.
    pub fn set_boolean(&mut self, vr: &[ValueReference], values: &[fmi3Boolean]) -> CallResult {
        self.set_each(
            vr,
            values,
            |m, r, v, ph| m.set_boolean(r, v.is_true(), ph),
            fmi_core::no_precheck,
        )
    }

    /// Writes pointers to NUL-terminated copies owned by the instance, valid
    /// until the next fmi3GetString (or fmi3Reset / fmi3FreeInstance).
    pub fn get_string(&mut self, vr: &[ValueReference], out: &mut [fmi3String]) -> CallResult {
        need_len("values", out.len(), vr.len())?;
        let mut strings = Vec::with_capacity(vr.len());
        for (i, &r) in vr.iter().enumerate() {
            self.intermediate_get(r)?;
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
        Ok(fmi3Status::fmi3OK)
    }

    pub fn set_string(&mut self, vr: &[ValueReference], values: &[&str]) -> CallResult {
        self.set_each(vr, values, M::set_string, fmi_core::no_precheck)
    }

    /// A type without variables (Float32, the other integer types, Binary):
    /// any value reference is an error, none is fine.
    pub fn get_none(&self, ty: &str, vr: &[ValueReference], n_values: usize) -> CallResult {
        need_len("values", n_values, vr.len())?;
        match vr.first() {
            None => Ok(fmi3Status::fmi3OK),
            Some(&r) => Err(Failure::model(
                no_variables(ty, r),
                false,
                format_args!("vr[0] = {r}: "),
            )),
        }
    }

    /// See [`Self::get_none`].
    pub fn set_none(&mut self, ty: &str, vr: &[ValueReference], n_values: usize) -> CallResult {
        self.get_none(ty, vr, n_values)
    }
}
