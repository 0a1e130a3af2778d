//! fmi3GetAdjointDerivative (both interfaces; the model gives exact values;
//! the directional derivative is `fmi_layer_core`'s). Every variable is a
//! scalar, so `nSeed` and `nSensitivity` must equal the numbers of unknowns
//! and knowns.

use super::*;

impl<M: FmiModel> Instance<M> {
    /// `sensitivity = J^T seed` (`seed` per unknown, `sensitivity` per known).
    pub fn get_adjoint_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        need_len("seed", seed.len(), unknowns.len())?;
        need_len("sensitivity", sensitivity.len(), knowns.len())?;
        self.model
            .adjoint_derivative(unknowns, knowns, seed, sensitivity)
            .map_err(|e| Failure::model(e, false, format_args!("")))?;
        Ok(fmi3Status::fmi3OK)
    }
}
