//! [`Pump`]: the pump + hose of docs/PUMP.md behind the generic FMI 2.0 layer
//! ([`fmi2_layer::Fmi2Model`]), Co-Simulation only; `export_fmi2!(Pump)` makes
//! the cdylib `pump_circuit.so` of `pump_circuit.fmu`.
//!
//! Variables are addressed by the value references of
//! `pump_circuit/modelDescription.xml`, the hand-kept table [`VARIABLES`]
//! (checked against the XML by a unit test). Validation policy as the valve's:
//! a non-finite value is an error naming the variable, parameters are fixed
//! (settable only before fmi2ExitInitializationMode), `n >= 0`, a failed step
//! is fmi2Discard with the pump at its last accepted step.
#![allow(non_snake_case, non_upper_case_globals)]

use crate::model::{pump_outputs, pump_rest_state, PumpInputs, PumpOutputs, PumpState};
use crate::params::{PumpParamValues, PumpParams};
use crate::pump_sim::PumpSim;
use fmi2_layer::{Fmi2Model, ModelError, Phase, ValueReference};
use serde::{Deserialize, Serialize};

/// The `guid` of modelDescription.xml.
pub const GUID: &str = "{acd31b56-b4d1-433f-9ef6-e3b74cb56856}";
/// The `modelIdentifier` (the binary is `pump_circuit.so`).
pub const MODEL_IDENTIFIER: &str = "pump_circuit";
/// DefaultExperiment tolerance (the integrator's rtol unless fmi2SetupExperiment gives one).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

pub const VR_Q: ValueReference = 0;
pub const VR_Ph: ValueReference = 1;
pub const VR_Qpump: ValueReference = 2;
pub const VR_n_eff: ValueReference = 3;
pub const VR_n: ValueReference = 100;
pub const VR_P: ValueReference = 101;
pub const VR_Pt: ValueReference = 102;
/// Parameters: `VR_PARAM0 + i` is `PUMP_PARAM_SPECS[i]`.
pub const VR_PARAM0: ValueReference = 200;

/// What a variable is (all are Reals).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Output,
    Input,
    /// `variability="fixed"`.
    Parameter,
}

/// One ScalarVariable of modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    pub name: &'static str,
    pub vr: ValueReference,
    pub kind: Kind,
    /// Start value (`None`: `initial="calculated"`).
    pub start: Option<f64>,
}

const fn var(name: &'static str, vr: ValueReference, kind: Kind, start: Option<f64>) -> Var {
    Var {
        name,
        vr,
        kind,
        start,
    }
}

/// The variables in ModelVariables order (index = position + 1).
pub const VARIABLES: [Var; 14] = [
    var("Q", VR_Q, Kind::Output, None),
    var("Ph", VR_Ph, Kind::Output, None),
    var("Qpump", VR_Qpump, Kind::Output, None),
    var("n_eff", VR_n_eff, Kind::Output, None),
    var("n", VR_n, Kind::Input, Some(crate::model::N_1500_RPM)),
    var("P", VR_P, Kind::Input, Some(0.0)),
    var("Pt", VR_Pt, Kind::Input, Some(0.0)),
    var("Dp", 200, Kind::Parameter, Some(3.183e-6)),
    var("kleak", 201, Kind::Parameter, Some(1e-12)),
    var("Vh", 202, Kind::Parameter, Some(5e-4)),
    var("Bh", 203, Kind::Parameter, Some(1e9)),
    var("Lh", 204, Kind::Parameter, Some(1.5385e7)),
    var("Rh", 205, Kind::Parameter, Some(1.094e8)),
    var("t_ramp", 206, Kind::Parameter, Some(0.05)),
];

/// The variable with value reference `vr`.
#[must_use]
pub fn variable(vr: ValueReference) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

fn lookup(vr: ValueReference) -> Result<&'static Var, ModelError> {
    variable(vr)
        .ok_or_else(|| ModelError::error(format!("no Real variable has value reference {vr}")))
}

fn no_var(kind: &str, vr: ValueReference) -> ModelError {
    ModelError::error(format!(
        "no {kind} variable has value reference {vr} (this FMU has only Real variables)"
    ))
}

fn input_mut<'a>(u: &'a mut PumpInputs, name: &str) -> Option<&'a mut f64> {
    match name {
        "n" => Some(&mut u.n),
        "P" => Some(&mut u.P),
        "Pt" => Some(&mut u.Pt),
        _ => None,
    }
}

/// The pump as an FMI 2.0 co-simulation slave. Before initialisation it holds
/// what the importer set; fmi2ExitInitializationMode creates the [`PumpSim`]
/// (rest state `Ph = Pt`, `Q = 0`). `Clone` copies plain data (FMU states).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Pump {
    /// Parameter values as set (each accepted by [`PumpParams::new`]).
    params: PumpParamValues,
    /// Inputs as set before initialisation.
    inputs: PumpInputs,
    /// Integrator relative tolerance (fmi2SetupExperiment, default 1e-6).
    rtol: f64,
    /// fmi2SetupExperiment start time [s].
    start_time: f64,
    /// The running simulation, after initialisation.
    sim: Option<PumpSim>,
}

impl Pump {
    fn checked_params(&self) -> Result<PumpParams, ModelError> {
        PumpParams::new(self.params).map_err(|e| ModelError::error(e.to_string()))
    }

    fn current_inputs(&self) -> PumpInputs {
        self.sim.as_ref().map_or(self.inputs, PumpSim::inputs)
    }

    /// The outputs now (before initialisation: at the rest state and start time).
    fn outputs(&self) -> Result<PumpOutputs, ModelError> {
        match &self.sim {
            Some(sim) => Ok(sim.outputs()),
            None => {
                let p = self.checked_params()?;
                let x: PumpState = pump_rest_state(&self.inputs);
                Ok(pump_outputs(&p, self.start_time, &x, &self.inputs))
            }
        }
    }

    /// The running simulation, if initialised.
    #[must_use]
    pub fn sim(&self) -> Option<&PumpSim> {
        self.sim.as_ref()
    }
}

impl Fmi2Model for Pump {
    const GUID: &'static str = GUID;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;

    fn new() -> Self {
        Self {
            params: PumpParamValues::default(),
            inputs: PumpInputs::default(),
            rtol: DEFAULT_TOLERANCE,
            start_time: 0.0,
            sim: None,
        }
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        if self.sim.is_some() {
            return Err(ModelError::error(
                "fmi2SetupExperiment after initialisation",
            ));
        }
        fmi2_layer::check_experiment(tolerance, start_time, stop_time)?;
        self.rtol = tolerance.unwrap_or(DEFAULT_TOLERANCE);
        self.start_time = start_time;
        Ok(())
    }

    fn enter_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.sim.is_some() {
            return Err(ModelError::error("already initialised"));
        }
        let p = self.checked_params()?;
        self.inputs
            .validate()
            .map_err(|e| ModelError::error(e.to_string()))?;
        let sim = PumpSim::new(p, self.inputs, self.start_time, self.rtol)
            .map_err(|e| ModelError::error(format!("cannot start the integrator: {e}")))?;
        self.sim = Some(sim);
        Ok(())
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let v = lookup(vr)?;
        match v.kind {
            Kind::Output => {
                let y = self.outputs()?;
                Ok(match vr {
                    VR_Q => y.Q,
                    VR_Ph => y.Ph,
                    VR_Qpump => y.Qpump,
                    _ => y.n_eff,
                })
            }
            Kind::Input => {
                let mut u = self.current_inputs();
                Ok(*input_mut(&mut u, v.name).expect("the table's inputs are PumpInputs fields"))
            }
            Kind::Parameter => self
                .params
                .get(v.name)
                .ok_or_else(|| ModelError::error(format!("`{}` is not a parameter", v.name))),
        }
    }

    fn set_real(&mut self, vr: ValueReference, value: f64, phase: Phase) -> Result<(), ModelError> {
        let v = lookup(vr)?;
        if !value.is_finite() {
            return Err(ModelError::error(format!(
                "`{}` = {value}: must be finite",
                v.name
            )));
        }
        match v.kind {
            Kind::Output => Err(ModelError::error(format!(
                "`{}` is an output of the FMU (computed, not settable)",
                v.name
            ))),
            Kind::Input => {
                let mut u = self.current_inputs();
                *input_mut(&mut u, v.name).expect("the table's inputs are PumpInputs fields") =
                    value;
                u.validate().map_err(|e| ModelError::error(e.to_string()))?;
                match &mut self.sim {
                    Some(sim) => sim.set_inputs(u),
                    None => self.inputs = u,
                }
                Ok(())
            }
            Kind::Parameter => {
                if phase == Phase::Running || self.sim.is_some() {
                    return Err(ModelError::error(format!(
                        "`{}` is a fixed parameter: it can be set only before fmi2ExitInitializationMode",
                        v.name
                    )));
                }
                let mut candidate = self.params;
                candidate
                    .set(v.name, value)
                    .map_err(|e| ModelError::error(e.to_string()))?;
                PumpParams::new(candidate).map_err(|e| ModelError::error(e.to_string()))?;
                self.params = candidate;
                Ok(())
            }
        }
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        Err(no_var("Integer", vr))
    }
    fn set_integer(&mut self, vr: ValueReference, _: i32, _: Phase) -> Result<(), ModelError> {
        Err(no_var("Integer", vr))
    }
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        Err(no_var("Boolean", vr))
    }
    fn set_boolean(&mut self, vr: ValueReference, _: bool, _: Phase) -> Result<(), ModelError> {
        Err(no_var("Boolean", vr))
    }
    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        Err(no_var("String", vr))
    }
    fn set_string(&mut self, vr: ValueReference, _: &str, _: Phase) -> Result<(), ModelError> {
        Err(no_var("String", vr))
    }

    /// canInterpolateInputs="false": the inputs are held over a step.
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        _value: f64,
    ) -> Result<(), ModelError> {
        let v = lookup(vr)?;
        Err(ModelError::error(format!(
            "`{}`: input derivatives (order {order}) are not supported (canInterpolateInputs = false)",
            v.name
        )))
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let v = lookup(vr)?;
        Err(ModelError::error(format!(
            "`{}`: output derivatives are not provided (maxOutputDerivativeOrder = 0, asked for order {order})",
            v.name
        )))
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, PumpSim::t)
    }

    /// Integrates to exactly `t + h`; a solver failure is fmi2Discard, the pump
    /// stays at its last accepted step.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("fmi2DoStep before initialisation"))?;
        sim.advance_to(t + h).map_err(|e| {
            ModelError::discard(format!("integration failed at t = {} s: {e}", sim.t()))
        })
    }

    /// A model from fmi2DeSerializeFMUstate: numbers finite, parameters valid
    /// (those of the simulation were re-validated by their `Deserialize`).
    fn validate_restored(&self) -> Result<(), ModelError> {
        let bad = |what: &str| Err(ModelError::error(format!("restored FMU state: {what}")));
        if self.checked_params().is_err() {
            return bad("invalid parameters");
        }
        if self.inputs.validate().is_err() {
            return bad("invalid inputs");
        }
        if !(self.rtol.is_finite() && self.rtol > 0.0 && self.rtol < 1.0) {
            return bad("tolerance not in (0, 1)");
        }
        if !self.start_time.is_finite() {
            return bad("start time not finite");
        }
        if let Some(sim) = &self.sim {
            if !sim.t().is_finite() || sim.state().iter().any(|x| !x.is_finite()) {
                return bad("time or state not finite");
            }
            if sim.inputs().validate().is_err() {
                return bad("invalid inputs of the simulation");
            }
            if *sim.params().values() != self.params {
                return bad("the parameters differ from those of the simulation");
            }
        }
        Ok(())
    }
}

// The 44 `fmi2*` C functions of the cdylib, for `Pump`.
fmi2_layer::export_fmi2!(Pump);

#[cfg(test)]
mod tests;
