//! fmi3GetOutputDerivatives of the valve (Co-Simulation, order 1): the time
//! derivative of an output at the current communication point, from the
//! model's derivatives and output Jacobian: a state output's is its `dx/dt`,
//! a flow's `dh/dt = dh/dx f(x, u) + dh/du du/dt` (`du/dt`: the input slopes in
//! force, zero for inputs held, as FMI 3.0 holds them). Order 2 would need
//! second derivatives of the flows, which the model does not provide
//! (maxOutputDerivativeOrder = 1).

use super::values::lookup;
use super::valve::{Run, Valve};
use crate::model::{self, N_OUTPUT_STATES, N_STATES};
use fmi_core::{ModelError, ValueReference};
use fmi_md::vars::{Bound, VarType};

impl Valve {
    /// The `order`-th derivative of output `vr`; only `order` 1.
    pub(super) fn output_derivative_value(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let (v, bound) = lookup(vr, VarType::Real)?;
        let Bound::Output(i) = bound else {
            return Err(ModelError::error(format!(
                "`{}` is not an output: it has no output derivative",
                v.name
            )));
        };
        if order != 1 {
            return Err(ModelError::error(format!(
                "`{}`: derivative order {order} is not provided (maxOutputDerivativeOrder = 1)",
                v.name
            )));
        }
        let Run::CoSimulation(sim) = &self.run else {
            return Err(ModelError::error(
                "output derivatives exist in a running Co-Simulation only",
            ));
        };
        let (p, x, u, du) = (sim.params(), sim.state(), sim.inputs(), sim.input_rates());
        let f = model::derivatives(p, x, &u);
        if i < N_OUTPUT_STATES {
            return Ok(f[i]);
        }
        let (_, hx, hu) = model::output_jacobian(p, x, &u);
        let k = i - N_OUTPUT_STATES;
        let du = du.to_array();
        let along_x: f64 = (0..N_STATES).map(|j| hx[(k, j)] * f[j]).sum();
        let along_u: f64 = (0..du.len()).map(|m| hu[(k, m)] * du[m]).sum();
        Ok(along_x + along_u)
    }
}
