//! [`Valve`]: what one FMU instance of the valve holds, and its run state
//! ([`Run`]): being set up, co-simulating or under an importer's integrator.
//! All quantities SI (pressures Pa gauge, flows m3/s, lifts m, areas m2).

use super::me::MeRun;
use crate::datasheet::set_pressure;
use crate::model::{self, rest_state, Inputs, Outputs, ParamValues, Params, State};
use crate::simulator::ValveSim;
use fmi_core::ModelError;
use serde::{Deserialize, Serialize};

/// The interface an instance was created for (fmi2Instantiate's fmuType).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// Where an instance is: before initialisation (holding what the importer
/// sets, for the interface it will run), or running in one interface.
// The run is stored inline, not boxed: FMU states are clones, which must not allocate.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Run {
    /// Before fmi2ExitInitializationMode (also after fmi2Reset).
    Setup(Interface),
    /// Co-Simulation: our integrator runs the valve.
    CoSimulation(ValveSim),
    /// Model Exchange: the importer's integrator sets time, states and inputs.
    ModelExchange(MeRun),
}

/// The valve as an FMI co-simulation slave or model-exchange model.
///
/// Before initialisation it holds what the importer set (parameters, inputs,
/// input slopes, `steady_init`, the experiment); initialisation starts the
/// [`Run`]. `Clone` copies plain data (no heap): FMU states are clones.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Valve {
    /// Parameter values as set. Each value was accepted by [`Params::new`]
    /// unless the only rule it broke is one between parameters named after
    /// another parameter (checked again at initialisation).
    pub(super) params: ParamValues,
    /// Inputs `[av, Qp, Pt]` as set before initialisation [m2, m3/s, Pa].
    pub(super) inputs: Inputs,
    /// Input slopes (fmi2SetRealInputDerivatives) set before initialisation [unit/s].
    pub(super) slopes: Inputs,
    /// Start at the equilibrium instead of the rest state.
    pub(super) steady_init: bool,
    /// The pilot precompression is `yo_screw`, not solved from `p_set` and `Q_set`.
    pub(super) set_by_screw: bool,
    /// Co-Simulation by fixed internal steps (bounded work per step).
    #[serde(default)]
    pub(super) realtime: bool,
    /// Relative tolerance of the integrator (fmi2SetupExperiment; default: the XML's).
    pub(super) rtol: f64,
    /// fmi2SetupExperiment start time [s].
    pub(super) start_time: f64,
    /// fmi2SetupExperiment stop time [s], if defined.
    pub(super) stop_time: Option<f64>,
    pub(super) run: Run,
    /// The last `steady_init` state computed before initialisation, with the
    /// parameters and inputs it was computed for: fmi2GetReal in
    /// initialization mode with `steady_init` would otherwise solve the
    /// equilibrium on every call.
    #[serde(skip)]
    pub(super) initial_cache: std::cell::RefCell<Option<InitialCache>>,
    /// Inside an FMI 3.0 step with intermediate updates (between two internal
    /// steps): an input set now is a continuous change, not a jump.
    #[serde(skip)]
    pub(super) in_step: bool,
    /// The precompression solved before initialisation, with the parameters
    /// (`yo` left out) and the route it was solved for: fmi2GetReal of `yo` or
    /// of the initial unknowns would otherwise solve again on every call.
    #[serde(skip)]
    pub(super) setting_cache: std::cell::RefCell<Option<SettingCache>>,
    /// A `p_set`, `Q_set` pair a multi-value set during a run was checked for
    /// as a whole (its solved `yo`): the values of the call are then set one at
    /// a time without checking the pairs in between.
    #[serde(skip)]
    pub(super) vouched: std::cell::Cell<Option<(f64, f64, f64)>>,
    /// A warning for the host's log, taken by the layer after the call.
    #[serde(skip)]
    pub(super) warning: Option<String>,
    /// The run has left the model's validity (a pressure below [`P_VALID_MIN`]) and
    /// the warning was given: it is given once per instance.
    #[serde(skip)]
    pub(super) cavitation_warned: bool,
}

/// Lowest pressure the model describes [Pa, gauge]: -1 bar, vacuum. Below it the oil
/// would cavitate, which the model leaves out.
pub const P_VALID_MIN: f64 = -1e5;

/// A solved precompression (or the error), and what it was solved from.
#[derive(Clone, Debug)]
pub(super) struct SettingCache {
    params: ParamValues,
    by_screw: bool,
    yo: Result<f64, ModelError>,
}

/// `v` without its calculated `yo` (the key of what `yo` is solved from).
fn without_yo(v: &ParamValues) -> ParamValues {
    let mut w = *v;
    w.yo = 0.0;
    w
}

/// The precompression [m] for the parameters `v`: `yo_screw` by the screw
/// route, else solved from `p_set` and `Q_set` by the static equations (an
/// error names the range the valve reaches).
pub(super) fn solve_yo(v: &ParamValues, by_screw: bool) -> Result<f64, ModelError> {
    if by_screw {
        return Ok(v.yo_screw);
    }
    set_pressure::solve(v)
        .map(|s| s.yo)
        .map_err(|e| ModelError::error(e.to_string()))
}

/// An initial state (or the error finding it), and what it was computed from.
#[derive(Clone, Debug)]
pub(super) struct InitialCache {
    params: ParamValues,
    inputs: Inputs,
    state: Result<State, ModelError>,
}

/// All inputs zero: no slope.
pub(super) const NO_SLOPE: Inputs = Inputs {
    av: 0.0,
    Qp: 0.0,
    Pt: 0.0,
};

impl Valve {
    /// The interface of this instance.
    #[must_use]
    pub fn interface(&self) -> Interface {
        match &self.run {
            Run::Setup(i) => *i,
            Run::CoSimulation(_) => Interface::CoSimulation,
            Run::ModelExchange(_) => Interface::ModelExchange,
        }
    }

    /// Initialised (fmi2ExitInitializationMode done), in either interface.
    pub(super) fn initialised(&self) -> bool {
        !matches!(self.run, Run::Setup(_))
    }

    /// The running simulation, if initialised in Co-Simulation.
    #[must_use]
    pub fn sim(&self) -> Option<&ValveSim> {
        match &self.run {
            Run::CoSimulation(sim) => Some(sim),
            _ => None,
        }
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

    /// The inputs now: of the run, or as set before initialisation.
    pub(super) fn current_inputs(&self) -> Inputs {
        match &self.run {
            Run::ModelExchange(m) => m.inputs,
            Run::CoSimulation(sim) => sim.inputs(),
            Run::Setup(_) => self.inputs,
        }
    }

    /// Parameters, state and inputs now (before initialisation: the initial
    /// state for the parameters and inputs set so far).
    pub(super) fn current(&self) -> Result<(Params, State, Inputs), ModelError> {
        match &self.run {
            Run::ModelExchange(m) => Ok((m.params, m.x, m.inputs)),
            Run::CoSimulation(sim) => Ok((*sim.params(), *sim.state(), sim.inputs())),
            Run::Setup(_) => {
                let p = self.checked_params()?;
                let x = self.initial_state(&p)?;
                Ok((p, x, self.inputs))
            }
        }
    }

    /// The state now: of the run, or before initialisation the initial state
    /// (what [`Self::state_and_flows`] gives, without computing the flows).
    pub(super) fn current_state(&self) -> Result<State, ModelError> {
        match &self.run {
            Run::ModelExchange(m) => Ok(m.x),
            Run::CoSimulation(sim) => Ok(*sim.state()),
            Run::Setup(_) => self.initial_state(&self.checked_params()?),
        }
    }

    /// The state and flows now: of the run, or before initialisation those of
    /// the initial state (the FMI initial unknowns).
    pub(super) fn state_and_flows(&self) -> Result<(State, Outputs), ModelError> {
        match &self.run {
            Run::ModelExchange(m) => Ok((m.x, model::outputs(&m.params, &m.x, &m.inputs))),
            Run::CoSimulation(sim) => Ok((*sim.state(), sim.outputs())),
            Run::Setup(_) => {
                let p = self.checked_params()?;
                let x = self.initial_state(&p)?;
                Ok((x, model::outputs(&p, &x, &self.inputs)))
            }
        }
    }

    /// On accepted states (after a Co-Simulation step, in Model Exchange when
    /// the importer's integrator accepts them): the first time a pressure is
    /// below [`P_VALID_MIN`], a warning naming it and the likely cause.
    #[inline]
    pub(super) fn check_validity(&mut self, t: f64, x: &State, u: &Inputs) {
        if self.cavitation_warned
            || !(x[0] < P_VALID_MIN || x[1] < P_VALID_MIN || x[2] < P_VALID_MIN)
        {
            return;
        }
        self.warn_cavitation(t, x, u);
    }

    /// The once-per-instance warning of [`Self::check_validity`] (a pressure
    /// below vacuum, the warning not given yet).
    #[cold]
    #[inline(never)]
    fn warn_cavitation(&mut self, t: f64, x: &State, u: &Inputs) {
        let names = ["P", "P1", "P2"];
        let Some(i) = (0..3).find(|&i| x[i] < P_VALID_MIN) else {
            return;
        };
        let cause = if u.Qp < 0.0 {
            format!(
                "the pump flow Qp = {:.4e} m3/s is negative: the pump draws oil out of the valve",
                u.Qp
            )
        } else if u.Pt < P_VALID_MIN {
            format!(
                "the tank pressure Pt = {:.2} bar is below vacuum",
                u.Pt / 1e5
            )
        } else {
            "the valve opened to tank faster than the pump refills it".to_string()
        };
        self.cavitation_warned = true;
        self.warning = Some(format!(
            "at t = {t} s {} = {:.2} bar (gauge) is below -1 bar: the oil would cavitate, which the model does not describe, so the results are outside its validity from here on; likely cause: {cause} (said once per instance)",
            names[i],
            x[i] / 1e5
        ));
    }

    /// The validated parameters (an error names the offending parameter), with
    /// `yo` solved from `p_set` and `Q_set` (or `yo_screw`) before
    /// initialisation; in a run the stored `yo` is the solved one.
    pub(super) fn checked_params(&self) -> Result<Params, ModelError> {
        let p = Params::new(self.params).map_err(|e| ModelError::error(e.to_string()))?;
        if self.initialised() {
            return Ok(p);
        }
        p.with_yo(self.resolved_yo()?)
            .map_err(|e| ModelError::error(e.to_string()))
    }

    /// The precompression [m] for the parameters as set: in a run the stored
    /// one; before initialisation solved (and cached) for what is set now.
    pub(super) fn resolved_yo(&self) -> Result<f64, ModelError> {
        if self.initialised() {
            return Ok(self.params.yo);
        }
        let key = without_yo(&self.params);
        let mut cache = self.setting_cache.borrow_mut();
        if let Some(c) = cache.as_ref() {
            if c.params == key && c.by_screw == self.set_by_screw {
                return c.yo.clone();
            }
        }
        let yo = solve_yo(&self.params, self.set_by_screw);
        *cache = Some(SettingCache {
            params: key,
            by_screw: self.set_by_screw,
            yo: yo.clone(),
        });
        yo
    }

    /// The initial state for the current parameters and inputs: the rest
    /// state, or with `steady_init` the equilibrium found from it.
    pub(super) fn initial_state(&self, p: &Params) -> Result<State, ModelError> {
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
}
