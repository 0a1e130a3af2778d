//! [`Valve`]: the valve model of MODEL.md behind the generic FMI 2.0 layer
//! ([`crate::fmi2::Fmi2Model`]). Variables are addressed by the value
//! references of modelDescription.xml (the generated [`super::md`] table);
//! all quantities SI (pressures Pa gauge, flows m3/s, lifts m, areas m2).
#![allow(non_snake_case)]

use super::md;
use super::me::{self, MeRun};
use super::variables::{Causality, VarType, Variability, VariableInfo};
use crate::fmi2::{Fmi2Model, ModelError, Phase, ValueReference};
use crate::model::{
    self, idx, rest_state, Inputs, Outputs, ParamValues, Params, State, PARAM_SPECS,
};
use crate::simulator::ValveSim;
use serde::{Deserialize, Serialize};

/// The valve as an FMI 2.0 co-simulation slave or model-exchange model.
///
/// Before `fmi2ExitInitializationMode` it holds what the importer set
/// (parameters, inputs, input slopes, `steady_init`); initialisation creates
/// the integrator ([`ValveSim`], Co-Simulation) or the [`MeRun`] whose states
/// the importer's integrator sets (Model Exchange). `Clone` copies plain data
/// (no heap): FMU states are clones.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Valve {
    /// Parameter values as set (MODEL.md 8). Each value was accepted by
    /// [`Params::new`] unless the only rule it broke is one between parameters
    /// named after another parameter (checked again at initialisation).
    params: ParamValues,
    /// Inputs `[av, Qp, Pt]` as set before initialisation [m2, m3/s, Pa].
    inputs: Inputs,
    /// Input slopes (fmi2SetRealInputDerivatives) set before initialisation [unit/s].
    slopes: Inputs,
    /// MODEL.md 8: start at the equilibrium instead of the rest state.
    steady_init: bool,
    /// Relative tolerance of the integrator (fmi2SetupExperiment; default: the XML's 1e-6).
    rtol: f64,
    /// fmi2SetupExperiment start time [s].
    start_time: f64,
    /// fmi2SetupExperiment stop time [s], if defined.
    stop_time: Option<f64>,
    /// The running simulation, after initialisation (Co-Simulation).
    sim: Option<ValveSim>,
    /// A Model Exchange instance (set by fmi2Instantiate, kept by fmi2Reset).
    model_exchange: bool,
    /// The Model Exchange run, after initialisation.
    me_run: Option<MeRun>,
    /// The last `steady_init` state computed before initialisation, with the parameters and
    /// inputs it was computed for: fmi2GetReal in initialization mode with
    /// `steady_init` would otherwise solve the equilibrium on every call.
    #[serde(skip)]
    initial_cache: std::cell::RefCell<Option<InitialCache>>,
}

/// An initial state (or the error finding it), and what it was computed from.
#[derive(Clone, Debug)]
struct InitialCache {
    params: ParamValues,
    inputs: Inputs,
    state: Result<State, ModelError>,
}

/// The input field of `u` named `name` (MODEL.md 2).
fn input_mut<'a>(u: &'a mut Inputs, name: &str) -> Option<&'a mut f64> {
    match name {
        "av" => Some(&mut u.av),
        "Qp" => Some(&mut u.Qp),
        "Pt" => Some(&mut u.Pt),
        _ => None,
    }
}

fn input_get(u: &Inputs, name: &str) -> Option<f64> {
    let mut u = *u;
    input_mut(&mut u, name).map(|v| *v)
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The variable with value reference `vr`, which must be of type `ty`.
fn lookup(vr: ValueReference, ty: VarType) -> Result<&'static VariableInfo, ModelError> {
    match md::variable(vr) {
        Some(v) if v.ty == ty => Ok(v),
        Some(v) => Err(ModelError::error(format!(
            "value reference {vr} is `{}`, a {}, not a {} variable",
            v.name,
            type_name(v.ty),
            type_name(ty)
        ))),
        None => Err(ModelError::error(format!(
            "no {} variable has value reference {vr}",
            type_name(ty)
        ))),
    }
}

/// The value of the output with value reference `vr` at state `x` with flows `q`.
fn output_value(vr: ValueReference, x: &State, q: &Outputs) -> Option<f64> {
    Some(match vr {
        md::VR_P => x[idx::P],
        md::VR_P1 => x[idx::P1],
        md::VR_P2 => x[idx::P2],
        md::VR_x => x[idx::X],
        md::VR_vx => x[idx::VX],
        md::VR_y => x[idx::Y],
        md::VR_vy => x[idx::VY],
        md::VR_Q1 => q.Q1,
        md::VR_Q2 => q.Q2,
        md::VR_Qv => q.Qv,
        md::VR_Qts => q.Qts,
        md::VR_Qtp => q.Qtp,
        md::VR_Ql => q.Ql,
        md::VR_Qrv => q.Qrv,
        _ => return None,
    })
}

impl Valve {
    /// Initialised (fmi2ExitInitializationMode done), in either interface.
    fn initialised(&self) -> bool {
        self.sim.is_some() || self.me_run.is_some()
    }

    /// The inputs now: of the run, or as set before initialisation.
    fn current_inputs(&self) -> Inputs {
        match (&self.me_run, &self.sim) {
            (Some(m), _) => m.inputs,
            (None, Some(sim)) => sim.inputs(),
            (None, None) => self.inputs,
        }
    }

    /// Parameters, state and inputs now (before initialisation: the initial
    /// state for the parameters and inputs set so far).
    fn current(&self) -> Result<(Params, State, Inputs), ModelError> {
        match (&self.me_run, &self.sim) {
            (Some(m), _) => Ok((m.params, m.x, m.inputs)),
            (None, Some(sim)) => Ok((*sim.params(), *sim.state(), sim.inputs())),
            (None, None) => {
                let p = self.checked_params()?;
                let x = self.initial_state(&p)?;
                Ok((p, x, self.inputs))
            }
        }
    }

    /// The Model Exchange run (an error before initialisation).
    fn me_run_mut(&mut self) -> Result<&mut MeRun, ModelError> {
        self.me_run
            .as_mut()
            .ok_or_else(|| ModelError::error("Model Exchange: not initialised"))
    }

    /// The running simulation, if initialised.
    #[must_use]
    pub fn sim(&self) -> Option<&ValveSim> {
        self.sim.as_ref()
    }

    /// The parameter values as set.
    #[must_use]
    pub fn param_values(&self) -> &ParamValues {
        &self.params
    }

    /// The stop time of fmi2SetupExperiment [s], if one was given.
    #[must_use]
    pub fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }

    /// The validated parameters (an error names the offending parameter).
    fn checked_params(&self) -> Result<Params, ModelError> {
        Params::new(self.params).map_err(|e| ModelError::error(e.to_string()))
    }

    /// The initial state for the current parameters and inputs: the rest state,
    /// or with `steady_init` the equilibrium found from it (MODEL.md 8).
    fn initial_state(&self, p: &Params) -> Result<State, ModelError> {
        let rest = rest_state(&self.inputs);
        if !self.steady_init {
            return Ok(rest);
        }
        let mut cache = self.initial_cache.borrow_mut();
        if let Some(c) = cache.as_ref() {
            if c.params == *p.values() && c.inputs == self.inputs {
                return c.state.clone();
            }
        }
        let state = model::steady_init(p, &self.inputs, &rest)
            .map_err(|e| ModelError::error(format!("steady_init: {e}")));
        *cache = Some(InitialCache {
            params: *p.values(),
            inputs: self.inputs,
            state: state.clone(),
        });
        state
    }

    /// The state and flows now: of the simulation, or before initialisation
    /// those of the initial state (the FMI initial unknowns).
    fn state_and_flows(&self) -> Result<(State, Outputs), ModelError> {
        if let Some(m) = &self.me_run {
            return Ok((m.x, model::outputs(&m.params, &m.x, &m.inputs)));
        }
        match &self.sim {
            Some(sim) => Ok((*sim.state(), sim.outputs())),
            None => {
                let p = self.checked_params()?;
                let x = self.initial_state(&p)?;
                Ok((x, model::outputs(&p, &x, &self.inputs)))
            }
        }
    }

    fn set_input(&mut self, v: &VariableInfo, value: f64) -> Result<(), ModelError> {
        let name = v.name;
        let mut u = self.current_inputs();
        *input_mut(&mut u, name)
            .ok_or_else(|| ModelError::error(format!("`{name}` is not an input")))? = value;
        u.validate().map_err(|e| ModelError::error(e.to_string()))?;
        // Model Exchange: the importer sets the inputs at each time (no slopes).
        if let Some(m) = &mut self.me_run {
            m.inputs = u;
            return Ok(());
        }
        // A new value starts a new polynomial: its own slope is zero until
        // fmi2SetRealInputDerivatives gives one; the other inputs keep theirs.
        match &mut self.sim {
            None => {
                self.inputs = u;
                if let Some(s) = input_mut(&mut self.slopes, name) {
                    *s = 0.0;
                }
            }
            Some(sim) => {
                let mut du = sim.input_slopes();
                sim.set_inputs(u);
                if let Some(s) = input_mut(&mut du, name) {
                    *s = 0.0;
                }
                if du
                    != (Inputs {
                        av: 0.0,
                        Qp: 0.0,
                        Pt: 0.0,
                    })
                {
                    sim.set_input_slopes(du);
                }
            }
        }
        Ok(())
    }

    fn set_parameter(
        &mut self,
        v: &VariableInfo,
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
        candidate
            .set(name, value)
            .map_err(|e| ModelError::error(e.to_string()))?;
        match Params::new(candidate) {
            Ok(p) => {
                if let Some(sim) = &mut self.sim {
                    sim.set_params(p);
                }
                if let Some(m) = &mut self.me_run {
                    m.params = p;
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
}

impl Fmi2Model for Valve {
    const GUID: &'static str = md::GUID;
    const MODEL_IDENTIFIER: &'static str = md::MODEL_IDENTIFIER;

    /// The start values of modelDescription.xml (equal to the code's defaults,
    /// see the tests): MODEL.md 8 parameters, `Inputs::default()`, rest start.
    fn new() -> Self {
        let zero = Inputs {
            av: 0.0,
            Qp: 0.0,
            Pt: 0.0,
        };
        Self {
            params: ParamValues::default(),
            inputs: Inputs::default(),
            slopes: zero,
            steady_init: false,
            rtol: md::DEFAULT_TOLERANCE,
            start_time: md::DEFAULT_START_TIME,
            stop_time: None,
            sim: None,
            model_exchange: false,
            me_run: None,
            initial_cache: std::cell::RefCell::new(None),
        }
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        if self.initialised() {
            return Err(ModelError::error(
                "fmi2SetupExperiment after initialisation",
            ));
        }
        fmi2_layer::check_experiment(tolerance, start_time, stop_time)?;
        self.rtol = tolerance.unwrap_or(md::DEFAULT_TOLERANCE);
        self.start_time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    fn enter_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Validates the parameters (an error names the parameter), starts the
    /// integrator at the start time at the rest state, applies the input
    /// slopes, and with `steady_init` moves to the equilibrium (MODEL.md 8).
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.initialised() {
            return Err(ModelError::error("already initialised"));
        }
        let p = self.checked_params()?;
        self.inputs
            .validate()
            .map_err(|e| ModelError::error(e.to_string()))?;
        // The rest state or the equilibrium (cached if fmi2GetReal already asked for it).
        let x0 = self.initial_state(&p)?;
        *self.initial_cache.get_mut() = None;
        if self.model_exchange {
            self.me_run = Some(MeRun {
                t: self.start_time,
                x: x0,
                inputs: self.inputs,
                params: p,
            });
            return Ok(());
        }
        let mut sim = ValveSim::with_state(p, self.inputs, self.start_time, x0, self.rtol)
            .map_err(|e| ModelError::error(format!("cannot start the integrator: {e}")))?;
        if self.slopes
            != (Inputs {
                av: 0.0,
                Qp: 0.0,
                Pt: 0.0,
            })
        {
            sim.set_input_slopes(self.slopes);
        }
        self.sim = Some(sim);
        Ok(())
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let v = lookup(vr, VarType::Real)?;
        match v.causality {
            Causality::Output => {
                let (x, q) = self.state_and_flows()?;
                output_value(vr, &x, &q).ok_or_else(|| {
                    ModelError::error(format!("output `{}` is not computed by this FMU", v.name))
                })
            }
            Causality::Input => {
                let u = self.current_inputs();
                input_get(&u, v.name)
                    .ok_or_else(|| ModelError::error(format!("`{}` is not an input", v.name)))
            }
            Causality::Parameter => self.params.get(v.name).ok_or_else(|| {
                ModelError::error(format!("`{}` is not a parameter of the model", v.name))
            }),
            // der(state): dx/dt at the current state and inputs.
            Causality::Local if v.derivative_of.is_some() => {
                let i = me::DERIVATIVE_VRS
                    .iter()
                    .position(|&r| r == vr)
                    .ok_or_else(|| ModelError::error(format!("`{}` cannot be read", v.name)))?;
                let (p, x, u) = self.current()?;
                Ok(model::derivatives(&p, &x, &u)[i])
            }
            _ => Err(ModelError::error(format!("`{}` cannot be read", v.name))),
        }
    }

    fn set_real(&mut self, vr: ValueReference, value: f64, phase: Phase) -> Result<(), ModelError> {
        let v = lookup(vr, VarType::Real)?;
        if !value.is_finite() {
            return Err(ModelError::error(format!(
                "`{}` = {value}: must be finite",
                v.name
            )));
        }
        match v.causality {
            Causality::Input => self.set_input(v, value),
            Causality::Parameter => self.set_parameter(v, value, phase),
            _ => Err(ModelError::error(format!(
                "`{}` is an output of the FMU (computed, not settable)",
                v.name
            ))),
        }
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        lookup(vr, VarType::Integer).map(|_| 0)
    }

    fn set_integer(
        &mut self,
        vr: ValueReference,
        _value: i32,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        lookup(vr, VarType::Integer).map(|_| ())
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        let v = lookup(vr, VarType::Boolean)?;
        match vr {
            md::VR_steady_init => Ok(self.steady_init),
            _ => Err(ModelError::error(format!("`{}` cannot be read", v.name))),
        }
    }

    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        phase: Phase,
    ) -> Result<(), ModelError> {
        let v = lookup(vr, VarType::Boolean)?;
        if phase == Phase::Running || self.initialised() {
            return Err(ModelError::error(format!(
                "`{}` is a fixed parameter: it can be set only before fmi2ExitInitializationMode",
                v.name
            )));
        }
        match vr {
            md::VR_steady_init => {
                self.steady_init = value;
                Ok(())
            }
            _ => Err(ModelError::error(format!("`{}` cannot be set", v.name))),
        }
    }

    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        lookup(vr, VarType::String).map(|_| "")
    }

    fn set_string(
        &mut self,
        vr: ValueReference,
        _value: &str,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        lookup(vr, VarType::String).map(|_| ())
    }

    /// `order` 1: from now on the input follows `u(t) = u(now) + value (t - now)`
    /// (`av` clamped at 0), MODEL.md 9.
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        let v = lookup(vr, VarType::Real)?;
        if v.causality != Causality::Input {
            return Err(ModelError::error(format!(
                "`{}` is not an input: it has no input derivative",
                v.name
            )));
        }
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
        let mut du = self
            .sim
            .as_ref()
            .map_or(self.slopes, ValveSim::input_slopes);
        *input_mut(&mut du, v.name)
            .ok_or_else(|| ModelError::error(format!("`{}` is not an input", v.name)))? = value;
        match &mut self.sim {
            None => self.slopes = du,
            Some(sim) => sim.set_input_slopes(du),
        }
        Ok(())
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let v = lookup(vr, VarType::Real)?;
        Err(ModelError::error(format!(
            "`{}`: output derivatives are not provided (maxOutputDerivativeOrder = 0, asked for order {order})",
            v.name
        )))
    }

    fn time(&self) -> f64 {
        match (&self.me_run, &self.sim) {
            (Some(m), _) => m.t,
            (None, Some(sim)) => sim.t(),
            (None, None) => self.start_time,
        }
    }

    /// A model from fmi2DeSerializeFMUstate: every stored number finite, the
    /// inputs valid, the tolerance in (0, 1); once initialised, the state
    /// finite and the parameters those in force (the `Params` of the
    /// simulation were re-validated by their `Deserialize`).
    fn validate_restored(&self) -> Result<(), ModelError> {
        let bad = |what: &str| Err(ModelError::error(format!("restored FMU state: {what}")));
        let finite = |u: &Inputs| u.to_array().iter().all(|x| x.is_finite());
        if PARAM_SPECS
            .iter()
            .any(|p| !self.params.get(p.name).is_some_and(f64::is_finite))
        {
            return bad("a parameter is not finite");
        }
        if self.inputs.validate().is_err() || !finite(&self.slopes) {
            return bad("invalid inputs or input slopes");
        }
        if !(self.rtol.is_finite() && self.rtol > 0.0 && self.rtol < 1.0) {
            return bad("tolerance not in (0, 1)");
        }
        if !self.start_time.is_finite() || self.stop_time.is_some_and(|s| !s.is_finite()) {
            return bad("start or stop time not finite");
        }
        if let Some(sim) = &self.sim {
            if !sim.t().is_finite() || sim.state().iter().any(|x| !x.is_finite()) {
                return bad("time or state not finite");
            }
            if sim.inputs().validate().is_err() || !finite(&sim.input_slopes()) {
                return bad("invalid inputs of the simulation");
            }
            if *sim.params().values() != self.params {
                return bad("the parameters differ from those of the simulation");
            }
        }
        if let Some(m) = &self.me_run {
            if !self.model_exchange || self.sim.is_some() {
                return bad("a Model Exchange run in a Co-Simulation model");
            }
            if !m.t.is_finite() || m.x.iter().any(|x| !x.is_finite()) {
                return bad("time or state not finite");
            }
            if m.inputs.validate().is_err() {
                return bad("invalid inputs of the Model Exchange run");
            }
            if *m.params.values() != self.params {
                return bad("the parameters differ from those of the Model Exchange run");
            }
        }
        if self.model_exchange && self.sim.is_some() {
            return bad("a co-simulation in a Model Exchange model");
        }
        Ok(())
    }

    /// Exact, from the model's Jacobians (see [`me`] for the semantics per
    /// interface). Before initialisation: at the initial state.
    fn directional_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), ModelError> {
        let (p, x, u) = self.current()?;
        me::directional_derivative(
            &p,
            &x,
            &u,
            self.model_exchange,
            unknowns,
            knowns,
            dv_known,
            dv_unknown,
        )
    }

    fn enter_model_exchange(&mut self) -> Result<(), ModelError> {
        self.model_exchange = true;
        Ok(())
    }

    fn is_model_exchange(&self) -> Option<bool> {
        Some(self.model_exchange)
    }

    fn n_states(&self) -> usize {
        model::N_STATES
    }

    /// In initialization mode: the initial state (rest or `steady_init`).
    fn get_states(&self, x: &mut [f64]) -> Result<(), ModelError> {
        let (_, s, _) = self.current()?;
        x.copy_from_slice(s.as_slice());
        Ok(())
    }

    /// Every state must be finite (a NaN from the importer's integrator is an
    /// error; the states stay unchanged).
    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::error(format!(
                "x[{i}] (`{}`) = {}: must be finite",
                model::STATE_NAMES[i],
                x[i]
            )));
        }
        self.me_run_mut()?.x = State::from_column_slice(x);
        Ok(())
    }

    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        self.me_run_mut()?.t = t;
        Ok(())
    }

    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        let (p, x, u) = self.current()?;
        dx.copy_from_slice(model::derivatives(&p, &x, &u).as_slice());
        Ok(())
    }

    /// The `nominal` attributes of modelDescription.xml (1e7 Pa, 1e-4 m, 1e-2 m/s).
    fn nominals(&self, nominal: &mut [f64]) -> Result<(), ModelError> {
        nominal.copy_from_slice(&me::nominals());
        Ok(())
    }

    /// Integrates to exactly `t + h` [s]. A solver failure is fmi2Discard and
    /// leaves the valve at the last accepted step (`time()`).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("fmi2DoStep before initialisation"))?;
        let t_end = t + h;
        sim.advance_to(t_end).map_err(|e| {
            ModelError::discard(format!("integration failed at t = {} s: {e}", sim.t()))
        })
    }
}
