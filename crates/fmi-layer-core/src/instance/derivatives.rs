//! fmiXGetDirectionalDerivative (both interfaces; the model gives exact
//! values) and the output derivatives of Co-Simulation.

use super::Core;
use crate::failure::{need_len, CallResult, Failure};
use crate::standard::{Standard, Status};
use fmi_core::{FmiModel, ModelError, ValueReference};

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// `sensitivity = J seed` (`seed` per known, `sensitivity` per unknown).
    pub fn get_directional_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult<S::Status> {
        let [.., seed_name, sensitivity_name] = S::PARTIALS;
        need_len::<S>(seed_name, seed.len(), knowns.len())?;
        need_len::<S>(sensitivity_name, sensitivity.len(), unknowns.len())?;
        self.model
            .directional_derivative(unknowns, knowns, seed, sensitivity)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(S::Status::OK)
    }

    /// `out[k]` = the `order[k]`-th derivative of output `vr[k]`, by `get`,
    /// after `check(vr[k], order[k])` allowed it (an error is its message).
    pub fn output_derivatives(
        &self,
        vr: &[ValueReference],
        order: &[i32],
        out: &mut [f64],
        check: impl Fn(ValueReference, i32) -> Result<(), String>,
        get: impl Fn(&M, ValueReference, i32) -> Result<f64, ModelError>,
    ) -> CallResult<S::Status> {
        need_len::<S>(S::ORDERS, order.len(), vr.len())?;
        need_len::<S>(S::VALUES, out.len(), vr.len())?;
        let m = self.current_model();
        for (i, ((&r, &k), o)) in vr.iter().zip(order).zip(out.iter_mut()).enumerate() {
            check(r, k).map_err(|msg| Failure::error(format!("vr[{i}] = {r}: {msg}")))?;
            *o = get(m, r, k).map_err(|e| {
                Failure::model(e, false, format_args!("vr[{i}] = {r}, order {k}: "))
            })?;
        }
        Ok(S::Status::OK)
    }
}
