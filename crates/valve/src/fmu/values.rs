//! Get and set by value reference: every variable is found in the generated
//! table ([`md::variable`]) and dispatched on what it is in the model's tables
//! ([`md::binding`]); every value is validated before it is stored, so a
//! rejected call changes nothing.

use super::md;
use super::valve::{Run, Valve, NO_SLOPE};
use crate::model::{self, Inputs, Outputs, Params, State, N_STATES, PARAM_SPECS};
use fmi_core::{ModelError, Phase, ValueReference};
use fmi_md::vars::{Bound, Causality, VarType, Variability, VariableInfo};

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The variable with value reference `vr`, which must be of type `ty`, and
/// what it is in the model's tables.
pub(super) fn lookup(
    vr: ValueReference,
    ty: VarType,
) -> Result<(&'static VariableInfo, Bound), ModelError> {
    match (md::variable(vr), md::binding(vr)) {
        (Some(v), Some(b)) if v.ty == ty => Ok((v, b)),
        (Some(v), _) => Err(ModelError::error(format!(
            "value reference {vr} is `{}`, a {}, not a {} variable",
            v.name,
            type_name(v.ty),
            type_name(ty)
        ))),
        _ => Err(ModelError::error(format!(
            "no {} variable has value reference {vr}",
            type_name(ty)
        ))),
    }
}

/// Output `i` of the model's output list (the states, then the flows) at
/// state `x` with flows `q`.
pub(super) fn output_value(i: usize, x: &State, q: &Outputs) -> f64 {
    if i < N_STATES {
        x[i]
    } else {
        q.to_array()[i - N_STATES]
    }
}

/// `u` with input `i` (of the input table) replaced by `value`.
fn with_input(u: Inputs, i: usize, value: f64) -> Inputs {
    let mut a = u.to_array();
    a[i] = value;
    Inputs::from_array(a)
}

impl Valve {
    /// fmi2GetReal.
    pub(super) fn real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let (v, bound) = lookup(vr, VarType::Real)?;
        match bound {
            Bound::Output(i) => {
                let (x, q) = self.state_and_flows()?;
                Ok(output_value(i, &x, &q))
            }
            Bound::Input(i) => Ok(self.current_inputs().to_array()[i]),
            Bound::Param(i) => Ok(self.params.to_array()[i]),
            // der(state): dx/dt at the current state and inputs.
            Bound::Derivative(i) => {
                let (p, x, u) = self.current()?;
                Ok(model::derivatives(&p, &x, &u)[i])
            }
            Bound::Flag(_) => Err(ModelError::error(format!("`{}` cannot be read", v.name))),
        }
    }

    /// fmi2SetReal: inputs and parameters (a non-finite value is refused).
    pub(super) fn set_real_value(
        &mut self,
        vr: ValueReference,
        value: f64,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let (v, bound) = lookup(vr, VarType::Real)?;
        if !value.is_finite() {
            return Err(ModelError::error(format!(
                "`{}` = {value}: must be finite",
                v.name
            )));
        }
        match bound {
            Bound::Input(i) => self.set_input(i, value),
            Bound::Param(i) => self.set_parameter(v, i, value, phase),
            _ => Err(ModelError::error(format!(
                "`{}` is an output of the FMU (computed, not settable)",
                v.name
            ))),
        }
    }

    /// [`fmi_core::FmiModel::precheck_reals`] for a set of inputs only: each value in turn on
    /// a copy of the inputs, with the checks of [`Self::set_input`] (the only way it
    /// fails). Anything else (a parameter, an output, a non-finite value) is left to
    /// the layer's copy of the model.
    pub(super) fn precheck_inputs(
        &self,
        vr: &[ValueReference],
        values: &[f64],
    ) -> Option<Result<(), (usize, ModelError)>> {
        let mut u = self.current_inputs();
        for (k, (&r, &value)) in vr.iter().zip(values).enumerate() {
            let Ok((_, Bound::Input(i))) = lookup(r, VarType::Real) else {
                return None;
            };
            if !value.is_finite() {
                return None;
            }
            u = with_input(u, i, value);
            if let Err(e) = u.validate() {
                return Some(Err((k, ModelError::error(e.to_string()))));
            }
        }
        Some(Ok(()))
    }

    /// fmi2GetBoolean.
    pub(super) fn boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match lookup(vr, VarType::Boolean)? {
            (_, Bound::Flag(0)) => Ok(self.steady_init),
            (v, _) => Err(ModelError::error(format!("`{}` cannot be read", v.name))),
        }
    }

    /// fmi2SetBoolean: `steady_init`, before initialisation only.
    pub(super) fn set_boolean_value(
        &mut self,
        vr: ValueReference,
        value: bool,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let (v, bound) = lookup(vr, VarType::Boolean)?;
        if phase == Phase::Running || self.initialised() {
            return Err(ModelError::error(format!(
                "`{}` is a fixed parameter: it can be set only before fmi2ExitInitializationMode",
                v.name
            )));
        }
        match bound {
            Bound::Flag(0) => {
                self.steady_init = value;
                Ok(())
            }
            _ => Err(ModelError::error(format!("`{}` cannot be set", v.name))),
        }
    }

    /// Input `i` of the input table.
    fn set_input(&mut self, i: usize, value: f64) -> Result<(), ModelError> {
        let u = with_input(self.current_inputs(), i, value);
        u.validate().map_err(|e| ModelError::error(e.to_string()))?;
        // A new value starts a new polynomial: its own slope is zero until
        // fmi2SetRealInputDerivatives gives one; the other inputs keep theirs.
        match &mut self.run {
            // Model Exchange: the importer sets the inputs at each time (no slopes).
            Run::ModelExchange(m) => m.inputs = u,
            Run::Setup(_) => {
                self.inputs = u;
                self.slopes = with_input(self.slopes, i, 0.0);
            }
            Run::CoSimulation(sim) => {
                let du = with_input(sim.input_slopes(), i, 0.0);
                // Inside an FMI 3.0 step (intermediate update) a change is continuous.
                if self.in_step {
                    sim.set_inputs_continuous(u);
                } else {
                    sim.set_inputs(u);
                }
                if du != NO_SLOPE {
                    sim.set_input_slopes(du);
                }
            }
        }
        Ok(())
    }

    /// Parameter `i` of the parameter table (variable `v`).
    fn set_parameter(
        &mut self,
        v: &VariableInfo,
        i: usize,
        value: f64,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let name = v.name;
        if phase == Phase::ContinuousTime {
            return Err(ModelError::error(format!(
                "`{name}` is a parameter: in continuous-time mode only inputs may be set (set it in event mode, FMI 2.0 ME)"
            )));
        }
        let running = phase == Phase::Running || self.initialised();
        if running && v.variability != Variability::Tunable {
            return Err(ModelError::error(format!(
                "`{name}` is a fixed parameter: it can be set only before fmi2ExitInitializationMode"
            )));
        }
        let mut candidate = self.params;
        *candidate
            .get_mut(PARAM_SPECS[i].name)
            .expect("the binding is a row of the table") = value;
        match Params::new(candidate) {
            Ok(p) => {
                match &mut self.run {
                    Run::CoSimulation(sim) => sim.set_params(p),
                    Run::ModelExchange(m) => m.params = p,
                    Run::Setup(_) => {}
                }
                self.params = candidate;
                Ok(())
            }
            // A rule of this parameter (its range, or a rule between
            // parameters named after it): rejected, the stored value unchanged.
            Err(e) if e.name == name || running => Err(ModelError::error(e.to_string())),
            // A rule named after another parameter (e.g. `V1 > As xmax` after a
            // larger `Ds`): accepted, so that related parameters can be set in
            // any order; fmi2ExitInitializationMode fails if it still holds.
            Err(_) => {
                self.params = candidate;
                Ok(())
            }
        }
    }

    /// fmi2SetRealInputDerivatives, `order` 1: from now on the input follows
    /// `u(t) = u(now) + value (t - now)` (`av` clamped at 0).
    pub(super) fn set_input_slope(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        let (v, bound) = lookup(vr, VarType::Real)?;
        let Bound::Input(i) = bound else {
            return Err(ModelError::error(format!(
                "`{}` is not an input: it has no input derivative",
                v.name
            )));
        };
        debug_assert_eq!(v.causality, Causality::Input);
        if order != 1 {
            return Err(ModelError::error(format!(
                "`{}`: derivative order {order} is not supported (only 1: the inputs are interpolated linearly)",
                v.name
            )));
        }
        if !value.is_finite() {
            return Err(ModelError::error(format!(
                "derivative of `{}` = {value}: must be finite",
                v.name
            )));
        }
        match &mut self.run {
            Run::CoSimulation(sim) => {
                let du = with_input(sim.input_slopes(), i, value);
                sim.set_input_slopes(du);
            }
            _ => self.slopes = with_input(self.slopes, i, value),
        }
        Ok(())
    }
}
