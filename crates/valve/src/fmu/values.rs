//! Get and set by value reference: every variable is found in the generated
//! table ([`md::variable`]) and dispatched on what it is in the model's tables
//! ([`md::binding`]); every value is validated before it is stored, so a
//! rejected call changes nothing.

use super::md;
use super::valve::{solve_yo, Run, Valve, NO_SLOPE};
use crate::datasheet::set_pressure;
use crate::model::{
    self, Inputs, Outputs, ParamValues, Params, State, N_INPUTS, N_OUTPUT_STATES, PARAM_SPECS,
};
use fmi_core::{ModelError, MultiSet, Phase, ValueReference};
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

/// Output `i` of the model's output list (the states that are outputs, then the
/// flows) at state `x` with flows `q`.
pub(super) fn output_value(i: usize, x: &State, q: &Outputs) -> f64 {
    if i < N_OUTPUT_STATES {
        x[i]
    } else {
        q.to_array()[i - N_OUTPUT_STATES]
    }
}

/// The inputs `u` after each value of a multi-value set in turn, each checked as
/// [`Valve::set_input`] checks it, and how many values the set gives each input.
/// `None`: a value that is not an input or not finite (left to the
/// value-by-value set); `Some(Err((k, e)))`: value `k` refused with `e`.
fn inputs_after(mut u: Inputs, vr: &[ValueReference], values: &[f64]) -> Option<InputsAfter> {
    let mut times = [0; N_INPUTS];
    for (k, (&r, &value)) in vr.iter().zip(values).enumerate() {
        let Ok((_, Bound::Input(i))) = lookup(r, VarType::Real) else {
            return None;
        };
        if !value.is_finite() {
            return None;
        }
        times[i] += 1;
        u = with_input(u, i, value);
        if let Err(e) = u.validate() {
            return Some(Err((k, ModelError::error(e.to_string()))));
        }
    }
    Some(Ok((u, times)))
}

/// What [`inputs_after`] finds of a set it checks.
type InputsAfter = Result<(Inputs, [usize; N_INPUTS]), (usize, ModelError)>;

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
            // A state that is an output (P, ..., vy): no flows needed.
            Bound::Output(i) if i < N_OUTPUT_STATES => Ok(self.current_state()?[i]),
            Bound::Output(i) => {
                let (x, q) = self.state_and_flows()?;
                Ok(output_value(i, &x, &q))
            }
            // A state that is a local variable (z).
            Bound::State(i) => Ok(self.current_state()?[i]),
            Bound::Input(i) => Ok(self.current_inputs().to_array()[i]),
            // `yo` before initialisation: solved for the parameters set so far.
            Bound::Param(i) if v.causality == Causality::CalculatedParameter => {
                debug_assert_eq!(PARAM_SPECS[i].name, "yo");
                self.resolved_yo()
            }
            Bound::Param(i) => Ok(self.params.to_array()[i]),
            // der(state): dx/dt at the current state and inputs.
            Bound::Derivative(i) => {
                let (p, x, u) = self.current()?;
                Ok(model::derivatives(&p, &x, &u)[i])
            }
            Bound::EventIndicator(i) => {
                let (p, x, _) = self.current()?;
                Ok(model::event_indicators(&p, &x)[i])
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
                "`{}` is computed by the FMU (an output or a state), not settable by fmi2SetReal",
                v.name
            ))),
        }
    }

    /// [`fmi_core::FmiModel::precheck_reals`] for a set of inputs only: each value in turn on
    /// a copy of the inputs, with the checks of [`Self::set_input`] (the only way it
    /// fails). Anything else (a parameter, an output, a non-finite value) is left to
    /// the layer's copy of the model.
    pub(super) fn precheck_inputs(&self, vr: &[ValueReference], values: &[f64]) -> MultiSet {
        if let Some(refused) = self.precheck_setting(vr, values) {
            return Some(Err(refused));
        }
        Some(inputs_after(self.current_inputs(), vr, values)?.map(|_| ()))
    }

    /// [`fmi_core::FmiModel::set_reals_at_once`] for a set of distinct inputs
    /// during a Co-Simulation run, outside a step: the inputs after each value
    /// checked in turn as [`Self::set_input`] checks them, then given to the
    /// integrator once (one jump test, one rewind) instead of once per value.
    /// Anything else is left to the value-by-value set.
    pub(super) fn set_inputs_at_once(&mut self, vr: &[ValueReference], values: &[f64]) -> MultiSet {
        if self.in_step {
            return None;
        }
        let Run::CoSimulation(sim) = &mut self.run else {
            return None;
        };
        let (u, times) = match inputs_after(sim.inputs(), vr, values)? {
            Ok(after) => after,
            Err(refused) => return Some(Err(refused)),
        };
        if times.iter().any(|&n| n > 1) {
            return None;
        }
        // A set value is held: its slope ends; the others keep theirs.
        let du = (0..N_INPUTS)
            .filter(|&i| times[i] > 0)
            .fold(sim.input_slopes(), |du, i| with_input(du, i, 0.0));
        sim.set_inputs(u);
        if du != NO_SLOPE {
            sim.set_input_slopes(du);
        }
        Some(Ok(()))
    }

    /// A multi-value set during a run that changes `p_set` or `Q_set` (by the
    /// set-pressure route): the pair the call leaves is solved here, as a
    /// pair. Refused: the index of its last `p_set`/`Q_set` value and the
    /// error. Reachable: `None`, and the solved pair is vouched for, so that
    /// the values are then set one at a time without checking the pairs in
    /// between.
    fn precheck_setting(
        &self,
        vr: &[ValueReference],
        values: &[f64],
    ) -> Option<(usize, ModelError)> {
        if !self.initialised() || self.set_by_screw {
            return None;
        }
        let (mut p_set, mut q_set) = (self.params.p_set, self.params.Q_set);
        let mut last = None;
        for (k, (&r, &value)) in vr.iter().zip(values).enumerate() {
            if r == md::VR_p_set {
                p_set = value;
            } else if r == md::VR_Q_set {
                q_set = value;
            } else {
                continue;
            }
            last = Some(k);
        }
        let k = last?;
        let mut v = self.params;
        v.p_set = p_set;
        v.Q_set = q_set;
        // A value outside its own range is left to the set itself (its message names it).
        Params::new(v).ok()?;
        match solve_yo(&v, false) {
            Ok(yo) => {
                self.vouched.set(Some((p_set, q_set, yo)));
                None
            }
            Err(e) => Some((k, e)),
        }
    }

    /// fmi2GetBoolean.
    pub(super) fn boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match lookup(vr, VarType::Boolean)? {
            (_, Bound::Flag(0)) => Ok(self.steady_init),
            (_, Bound::Flag(1)) => Ok(self.set_by_screw),
            (_, Bound::Flag(2)) => Ok(self.realtime),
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
            Bound::Flag(1) => {
                self.set_by_screw = value;
                Ok(())
            }
            Bound::Flag(2) => {
                self.realtime = value;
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
        if v.causality == Causality::CalculatedParameter {
            return Err(ModelError::error(format!(
                "`{name}` is calculated from the set pressure p_set and its flow Q_set: set those, or set_by_screw = true and yo_screw"
            )));
        }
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
        let checked = Params::new(candidate).map_err(|e| (e.name == name, e.to_string()));
        let checked = match checked {
            Ok(_) if running => match self.running_yo(name, &candidate) {
                Ok(Some(yo)) => {
                    candidate.yo = yo;
                    Params::new(candidate).map_err(|e| (true, e.to_string()))
                }
                // Within a vouched multi-value set: the pair is solved at its last value.
                Ok(None) => {
                    self.params = candidate;
                    return Ok(());
                }
                Err(e) => return Err(e),
            },
            other => other,
        };
        if name == "p_set" && !self.set_by_screw {
            self.warning = set_pressure::rating_warning(value);
        }
        match checked {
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
            Err((own, e)) if own || running => {
                self.warning = None;
                Err(ModelError::error(e))
            }
            // A rule named after another parameter (e.g. `V1 > As xmax` after a
            // larger `Ds`): accepted, so that related parameters can be set in
            // any order; fmi2ExitInitializationMode fails if it still holds.
            Err(_) => {
                self.params = candidate;
                Ok(())
            }
        }
    }

    /// The precompression [m] after the tunable parameter `name` takes its
    /// value in `candidate` during a run: solved now from the set-pressure pair
    /// (an unreachable pair is the error), `yo_screw` by the screw route, the
    /// present one where the route ignores the parameter; `None` inside a
    /// vouched multi-value set before its pair is complete.
    fn running_yo(&self, name: &str, candidate: &ParamValues) -> Result<Option<f64>, ModelError> {
        let pair = name == "p_set" || name == "Q_set";
        if self.set_by_screw {
            return Ok(Some(if name == "yo_screw" {
                candidate.yo_screw
            } else {
                self.params.yo
            }));
        }
        if !pair {
            return Ok(Some(self.params.yo));
        }
        match self.vouched.get() {
            Some((ps, qs, yo)) if (ps, qs) == (candidate.p_set, candidate.Q_set) => {
                self.vouched.set(None);
                Ok(Some(yo))
            }
            Some(_) => Ok(None),
            None => solve_yo(candidate, false).map(Some),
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
