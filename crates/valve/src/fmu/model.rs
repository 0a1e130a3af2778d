//! [`FmiModel`] for [`Valve`]: the experiment, initialisation, get/set
//! (delegated to `values`), stepping, Model Exchange and the directional
//! derivatives (delegated to `me`), and what FMI 3.0 adds: adjoint
//! derivatives (`adjoint`), output derivatives (`output_derivatives`), steps
//! with intermediate updates (`intermediate`).

use super::md;
use super::me::{self, MeRun};
use super::values::lookup;
use super::valve::{InitialCache, Interface, Run, Valve, NO_SLOPE};
use super::{adjoint, intermediate};
use crate::model::{self, Inputs, ParamValues};
use crate::simulator::ValveSim;
use fmi_core::{
    FmiModel, IntermediateAccess, ModelError, MultiSet, Phase, StepControl, ValueReference,
};
use fmi_md::vars::VarType;

impl Valve {
    /// The Model Exchange run (an error before initialisation or in Co-Simulation).
    fn me_run_mut(&mut self) -> Result<&mut MeRun, ModelError> {
        match &mut self.run {
            Run::ModelExchange(m) => Ok(m),
            _ => Err(ModelError::error("Model Exchange: not initialised")),
        }
    }
}

impl FmiModel for Valve {
    const GUID: &'static str = md::GUID;
    const MODEL_IDENTIFIER: &'static str = md::MODEL_IDENTIFIER;

    /// The start values of modelDescription.xml (the defaults of the model's
    /// table, which the build checks against the XML), rest start, Co-Simulation.
    fn new() -> Self {
        Self {
            params: ParamValues::default(),
            inputs: Inputs::default(),
            slopes: NO_SLOPE,
            steady_init: false,
            set_by_screw: false,
            realtime: false,
            rtol: md::DEFAULT_TOLERANCE,
            start_time: md::DEFAULT_START_TIME,
            stop_time: None,
            run: Run::Setup(Interface::CoSimulation),
            initial_cache: std::cell::RefCell::new(None::<InitialCache>),
            in_step: false,
            cavitation_warned: false,
            setting_cache: std::cell::RefCell::new(None),
            vouched: std::cell::Cell::new(None),
            warning: None,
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
        fmi_core::check_experiment(tolerance, start_time, stop_time)?;
        self.rtol = tolerance.unwrap_or(md::DEFAULT_TOLERANCE);
        self.start_time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    fn enter_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Validates the parameters (an error names the parameter) and the
    /// inputs, computes the initial state (the rest state, or with
    /// `steady_init` the equilibrium), and starts the run: our integrator at
    /// the start time with the input slopes (Co-Simulation), or the states the
    /// importer's integrator takes over (Model Exchange).
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let Run::Setup(interface) = self.run else {
            return Err(ModelError::error("already initialised"));
        };
        // The parameters with `yo` solved from `p_set` and `Q_set` (or the screw's):
        // an unreachable pair is an error here, naming the reachable range.
        let p = self.checked_params()?;
        self.inputs
            .validate()
            .map_err(|e| ModelError::error(e.to_string()))?;
        // The rest state or the equilibrium (cached if fmi2GetReal already asked for it).
        let x0 = self.initial_state(&p)?;
        *self.initial_cache.get_mut() = None;
        *self.setting_cache.get_mut() = None;
        self.params = *p.values();
        self.run = match interface {
            Interface::ModelExchange => Run::ModelExchange(MeRun {
                t: self.start_time,
                x: x0,
                inputs: self.inputs,
                params: p,
            }),
            Interface::CoSimulation => {
                let mut sim = ValveSim::with_state(p, self.inputs, self.start_time, x0, self.rtol)
                    .map_err(|e| ModelError::error(format!("cannot start the integrator: {e}")))?;
                if self.realtime {
                    sim.set_realtime(true);
                }
                if self.slopes != NO_SLOPE {
                    sim.set_input_slopes(self.slopes);
                }
                Run::CoSimulation(sim)
            }
        };
        Ok(())
    }

    #[inline]
    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        self.real(vr)
    }

    fn set_real(&mut self, vr: ValueReference, value: f64, phase: Phase) -> Result<(), ModelError> {
        self.set_real_value(vr, value, phase)
    }

    fn precheck_reals(&self, vr: &[ValueReference], values: &[f64], _phase: Phase) -> MultiSet {
        self.precheck_inputs(vr, values)
    }

    fn set_reals_at_once(
        &mut self,
        vr: &[ValueReference],
        values: &[f64],
        _phase: Phase,
    ) -> MultiSet {
        self.set_inputs_at_once(vr, values)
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
        self.boolean(vr)
    }

    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        phase: Phase,
    ) -> Result<(), ModelError> {
        self.set_boolean_value(vr, value, phase)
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

    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        self.set_input_slope(vr, order, value)
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let (v, _) = lookup(vr, VarType::Real)?;
        Err(ModelError::error(format!(
            "`{}`: output derivatives are not provided (maxOutputDerivativeOrder = 0, asked for order {order})",
            v.name
        )))
    }

    fn time(&self) -> f64 {
        match &self.run {
            Run::ModelExchange(m) => m.t,
            Run::CoSimulation(sim) => sim.t(),
            Run::Setup(_) => self.start_time,
        }
    }

    fn validate_restored(&self) -> Result<(), ModelError> {
        self.check_restored()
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
            self.interface() == Interface::ModelExchange,
            unknowns,
            knowns,
            dv_known,
            dv_unknown,
        )
    }

    fn enter_model_exchange(&mut self) -> Result<(), ModelError> {
        self.run = Run::Setup(Interface::ModelExchange);
        Ok(())
    }

    fn is_model_exchange(&self) -> Option<bool> {
        Some(self.interface() == Interface::ModelExchange)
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
    /// error; the states stay unchanged). Not checked against the model's
    /// validity: this may be a trial iterate the integrator rejects (see
    /// [`Self::accept_states`]).
    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        // One pass without an early exit (the common case: all finite), then
        // the first bad element for the message.
        if !x.iter().fold(true, |all, v| all & v.is_finite()) {
            let i = x.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(ModelError::error(format!(
                "x[{i}] (`{}`) = {}: must be finite",
                model::STATE_NAMES[i],
                x[i]
            )));
        }
        self.me_run_mut()?.x.as_mut_slice().copy_from_slice(x);
        Ok(())
    }

    /// Model Exchange: the accepted states checked against the model's
    /// validity ([`Valve::check_validity`], the cavitation warning).
    fn accept_states(&mut self) -> Result<(), ModelError> {
        if let Run::ModelExchange(m) = &self.run {
            let (t, x, u) = (m.t, m.x, m.inputs);
            self.check_validity(t, &x, &u);
        }
        Ok(())
    }

    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        self.me_run_mut()?.t = t;
        Ok(())
    }

    /// In a Model Exchange run straight from the run's parameters, states and
    /// inputs (no copy of the parameters: this is the importer's right-hand side,
    /// called once per evaluation); otherwise at [`Valve::current`].
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        if let Run::ModelExchange(m) = &self.run {
            // The equations inlined here (`derivatives_generic` is what
            // `model::derivatives` runs: the same operations, the same bits),
            // written straight into the importer's array.
            let x: [f64; model::N_STATES] = std::array::from_fn(|i| m.x[i]);
            let d = model::derivatives_generic(&m.params, &x, &m.inputs.to_array());
            dx.copy_from_slice(&d);
            return Ok(());
        }
        let (p, x, u) = self.current()?;
        dx.copy_from_slice(model::derivatives(&p, &x, &u).as_slice());
        Ok(())
    }

    fn n_event_indicators(&self) -> usize {
        model::N_EVENT_INDICATORS
    }

    /// [`model::event_indicators`] at the current state (any mode, like the
    /// outputs: before initialisation those of the initial state).
    fn event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        let e = match &self.run {
            Run::ModelExchange(m) => model::event_indicators(&m.params, &m.x),
            _ => {
                let (p, x, _) = self.current()?;
                model::event_indicators(&p, &x)
            }
        };
        z.copy_from_slice(&e);
        Ok(())
    }

    /// The `nominal` attributes of modelDescription.xml (1e7 Pa, 1e-4 m, 1e-2 m/s).
    fn nominals(&self, nominal: &mut [f64]) -> Result<(), ModelError> {
        nominal.copy_from_slice(&me::nominals());
        Ok(())
    }

    // ------------------------------------------------------------ FMI 3.0

    /// `time`, the independent variable of the FMI 3.0 description.
    const INDEPENDENT_VR: Option<ValueReference> = Some(fmi_md::vars::TIME_VR);

    /// Exact: `J^T seed` from the Jacobians of the directional derivatives
    /// ([`adjoint`]). Before initialisation: at the initial state.
    fn adjoint_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), ModelError> {
        let (p, x, u) = self.current()?;
        adjoint::adjoint_derivative(
            &p,
            &x,
            &u,
            self.interface() == Interface::ModelExchange,
            unknowns,
            knowns,
            seed,
            sensitivity,
        )
    }

    /// Order 1 (`output_derivatives`).
    fn output_derivative(&self, vr: ValueReference, order: i32) -> Result<f64, ModelError> {
        self.output_derivative_value(vr, order)
    }

    /// Inputs get and set, outputs get (`intermediate`).
    fn intermediate_access(vr: ValueReference) -> Option<IntermediateAccess> {
        intermediate::access(vr)
    }

    /// Every internal step reported to `hook` (`intermediate`).
    fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        hook: &mut dyn FnMut(&mut Self) -> StepControl,
    ) -> Result<(), ModelError> {
        self.step_with_updates(t, h, hook)
    }

    /// Integrates to exactly `t + h` [s]. A solver failure is fmi2Discard and
    /// leaves the valve at the last accepted step (`time()`).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let Run::CoSimulation(sim) = &mut self.run else {
            return Err(ModelError::error("fmi2DoStep before initialisation"));
        };
        let t_end = t + h;
        sim.advance_to(t_end).map_err(|e| {
            ModelError::discard(format!("integration failed at t = {} s: {e}", sim.t()))
        })?;
        let (x, u) = (*sim.state(), sim.inputs());
        self.check_validity(t_end, &x, &u);
        Ok(())
    }
}
