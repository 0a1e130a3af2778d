//! fmi3Get/Set{VariableType}: the shared value calls of `fmi_layer_core`
//! (every value checked by the model, multi-value sets atomic,
//! `nValues == nValueReferences`: every variable is a scalar) with FMI 3.0's
//! rules on top. The model's FMI 2.0-named accessors carry the FMI 3.0 types:
//! Float64 = `get_real`, Int32 = `get_integer`, Boolean, String; the other
//! types have no variables. The independent variable
//! ([`FmiModel::INDEPENDENT_VR`]) reads as the model's time. In Intermediate
//! Update Mode only the intermediate variables the importer named at
//! instantiation are accessible, and only as the FMU's callback allowed (get /
//! set requested).

use super::*;
use fmi_core::{IntermediateAccess, MultiSet};

/// The error for a value reference of a type this layer's models do not have.
fn no_variables(ty: &str, vr: ValueReference) -> ModelError {
    ModelError::error(format!(
        "no {ty} variable has value reference {vr} (this FMU has no {ty} variables)"
    ))
}

/// What may be accessed now: in Intermediate Update Mode (`mode`: get
/// allowed, set requested) only the required intermediate variables.
struct Access<'a> {
    mode: Option<(bool, bool)>,
    required: &'a [ValueReference],
}

impl Access<'_> {
    /// May `vr` be read?
    fn get<M: FmiModel>(&self, vr: ValueReference) -> CallResult<()> {
        let Some((get_allowed, _)) = self.mode else {
            return Ok(());
        };
        if !get_allowed {
            return Err(Failure::error(
                "intermediateVariableGetAllowed = fmi3False at this intermediate update",
            ));
        }
        if M::intermediate_access(vr).is_none() || self.required.binary_search(&vr).is_err() {
            return Err(Failure::error(format!(
                "value reference {vr} is not one of the requiredIntermediateVariables of \
                 fmi3InstantiateCoSimulation (only those may be accessed in Intermediate Update Mode)"
            )));
        }
        Ok(())
    }

    /// May `vr` be set?
    fn set<M: FmiModel>(&self, vr: ValueReference) -> CallResult<()> {
        let Some((_, set_requested)) = self.mode else {
            return Ok(());
        };
        if !set_requested {
            return Err(Failure::error(
                "intermediateVariableSetRequested = fmi3False at this intermediate update",
            ));
        }
        self.get::<M>(vr)?;
        if M::intermediate_access(vr) != Some(IntermediateAccess::GetAndSet) {
            return Err(Failure::error(format!(
                "value reference {vr} is an intermediate output: only inputs may be set in Intermediate Update Mode"
            )));
        }
        Ok(())
    }
}

impl<M: FmiModel> Instance<M> {
    fn access(&self) -> Access<'_> {
        Access {
            mode: self
                .core
                .stepped
                .as_ref()
                .map(|v| (v.get_allowed, v.set_requested)),
            required: &self.cs.required,
        }
    }

    /// In Intermediate Update Mode: may `vr` be read?
    pub(super) fn intermediate_get(&self, vr: ValueReference) -> CallResult<()> {
        self.access().get::<M>(vr)
    }

    fn get_each<T>(
        &self,
        vr: &[ValueReference],
        out: &mut [T],
        get: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> CallResult {
        let access = self.access();
        self.core.get_each(vr, out, |r| access.get::<M>(r), get)
    }

    /// The checks of FMI 3.0 on a set (Intermediate Update Mode, the
    /// independent variable), then the shared set.
    fn set_each<T: Copy>(
        &mut self,
        vr: &[ValueReference],
        values: &[T],
        set: impl Fn(&mut M, ValueReference, T, Phase) -> Result<(), ModelError>,
        precheck: impl Fn(&M, &[ValueReference], &[T], Phase) -> MultiSet,
        at_once: impl Fn(&mut M, &[ValueReference], &[T], Phase) -> MultiSet,
    ) -> CallResult {
        need_len("values", values.len(), vr.len())?;
        let access = self.access();
        for (i, &r) in vr.iter().enumerate() {
            access
                .set::<M>(r)
                .map_err(|f| Failure::error(format!("vr[{i}] = {r}: {}", f.message)))?;
            if Some(r) == M::INDEPENDENT_VR {
                return Err(Failure::error(format!(
                    "vr[{i}] = {r} is the independent variable (time): it starts at \
                     fmi3EnterInitializationMode's startTime and is advanced by fmi3DoStep / fmi3SetTime"
                )));
            }
        }
        self.core.set_each(vr, values, set, precheck, at_once)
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
        self.set_each(
            vr,
            values,
            M::set_real,
            M::precheck_reals,
            M::set_reals_at_once,
        )
    }

    pub fn get_int32(&self, vr: &[ValueReference], out: &mut [i32]) -> CallResult {
        self.get_each(vr, out, M::get_integer)
    }

    pub fn set_int32(&mut self, vr: &[ValueReference], values: &[i32]) -> CallResult {
        self.set_each(
            vr,
            values,
            M::set_integer,
            fmi_core::no_precheck,
            fmi_core::not_at_once,
        )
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
            fmi_core::not_at_once,
        )
    }

    /// Pointers to copies owned by the instance, valid until the next
    /// fmi3GetString (or fmi3Reset / fmi3FreeInstance).
    pub fn get_string(&mut self, vr: &[ValueReference], out: &mut [fmi3String]) -> CallResult {
        let access = Access {
            mode: self
                .core
                .stepped
                .as_ref()
                .map(|v| (v.get_allowed, v.set_requested)),
            required: &self.cs.required,
        };
        self.core.get_string(vr, out, |r| access.get::<M>(r))
    }

    pub fn set_string(&mut self, vr: &[ValueReference], values: &[&str]) -> CallResult {
        self.set_each(
            vr,
            values,
            M::set_string,
            fmi_core::no_precheck,
            fmi_core::not_at_once,
        )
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
