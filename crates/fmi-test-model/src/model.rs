//! [`Decay`]: the model and its `FmiModel` implementation.

use crate::*;
use fmi_core::{FmiModel, IntermediateAccess, ModelError, Phase, StepControl, ValueReference};
use serde::{Deserialize, Serialize};

/// dx/dt = -k x + u, stepped with the exact solution for u held.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Decay<const FULL: bool = true> {
    pub t: f64,
    pub x: f64,
    pub k: f64,
    pub u: f64,
    /// du/dt set by fmi2SetRealInputDerivatives.
    pub du: f64,
    pub tol: f64,
    pub steps: i32,
    pub mode: i32,
    pub frozen: bool,
    pub label: String,
    pub me: bool,
    /// The warning the last call left (see [`U_RATED`]).
    #[serde(skip)]
    pub warning: Option<String>,
}

fn unknown(vr: ValueReference) -> ModelError {
    ModelError::error(format!("unknown value reference {vr}"))
}

impl<const FULL: bool> Decay<FULL> {
    /// The exact solution over `dt` with `u` held.
    fn advance(&mut self, dt: f64) {
        if !self.frozen {
            let xs = self.u / self.k;
            self.x = xs + (self.x - xs) * (-self.k * dt).exp();
        }
        self.steps += 1;
    }

    /// The failure modes of a step (`mode`), before anything is done but half a step.
    fn failure(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        match self.mode {
            1 => {
                self.advance(0.5 * h);
                self.t = t + 0.5 * h;
                Err(ModelError::discard("integrator gave up half way"))
            }
            2 => Err(ModelError::error("integrator broke")),
            3 => panic!("test panic in do_step"),
            _ => Ok(()),
        }
    }

    /// Row of `[d/dx | d/du]` of an unknown.
    fn row(&self, vr: ValueReference) -> Result<[f64; 2], ModelError> {
        match vr {
            VR_X => Ok([1.0, 0.0]),
            VR_DX if self.me => Ok([-self.k, 1.0]),
            _ => Err(ModelError::error(format!("vr {vr} is not an unknown"))),
        }
    }

    fn column(&self, vr: ValueReference) -> Result<usize, ModelError> {
        match vr {
            VR_X if self.me => Ok(0),
            VR_U => Ok(1),
            _ => Err(ModelError::error(format!("vr {vr} is not a known"))),
        }
    }
}

impl<const FULL: bool> FmiModel for Decay<FULL> {
    const GUID: &'static str = GUID;
    const MODEL_IDENTIFIER: &'static str = "decay";
    const INDEPENDENT_VR: Option<ValueReference> = Some(VR_TIME);

    fn new() -> Self {
        Self {
            t: 0.0,
            x: 1.0,
            k: 1.0,
            u: 0.0,
            du: 0.0,
            tol: 1e-6,
            steps: 0,
            mode: 0,
            frozen: false,
            label: "start".into(),
            me: false,
            warning: None,
        }
    }
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop: Option<f64>,
    ) -> Result<(), ModelError> {
        if let Some(t) = tolerance {
            if t > 0.1 {
                return Err(ModelError::error(format!(
                    "tolerance {t} is too loose for this model"
                )));
            }
            self.tol = t;
        }
        self.t = start_time;
        Ok(())
    }
    fn enter_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.k > 1e6 {
            // Half-done work before failing: the layer must not keep it.
            self.x = f64::NAN;
            return Err(ModelError::error(format!(
                "no initial state for k = {}",
                self.k
            )));
        }
        Ok(())
    }
    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        match vr {
            VR_X => Ok(self.x),
            VR_K => Ok(self.k),
            VR_U => Ok(self.u),
            VR_DX => Ok(-self.k * self.x + self.u),
            VR_TOL => Ok(self.tol),
            _ => Err(unknown(vr)),
        }
    }
    fn set_real(&mut self, vr: ValueReference, value: f64, phase: Phase) -> Result<(), ModelError> {
        if !value.is_finite() {
            let name = match vr {
                VR_K => "k",
                VR_U => "u",
                _ => return Err(unknown(vr)),
            };
            return Err(ModelError::error(format!(
                "invalid value {value} for `{name}`"
            )));
        }
        match vr {
            VR_K if phase == Phase::Running => Err(ModelError::error("`k` is a fixed parameter")),
            VR_K if value <= 0.0 => Err(ModelError::error(format!("`k` = {value} must be > 0"))),
            VR_K => {
                self.k = value;
                Ok(())
            }
            VR_U => {
                if value > U_RATED {
                    self.warning = Some(format!("`u` = {value} is above its rated {U_RATED}"));
                }
                self.u = value;
                Ok(())
            }
            _ => Err(unknown(vr)),
        }
    }
    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }
    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match vr {
            VR_STEPS => Ok(self.steps),
            VR_MODE => Ok(self.mode),
            _ => Err(unknown(vr)),
        }
    }
    fn set_integer(
        &mut self,
        vr: ValueReference,
        value: i32,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        match vr {
            VR_MODE if (0..=3).contains(&value) => {
                self.mode = value;
                Ok(())
            }
            VR_MODE => Err(ModelError::error(format!("`mode` = {value} not in 0..=3"))),
            _ => Err(unknown(vr)),
        }
    }
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match vr {
            VR_FROZEN => Ok(self.frozen),
            _ => Err(unknown(vr)),
        }
    }
    fn set_boolean(
        &mut self,
        vr: ValueReference,
        value: bool,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        match vr {
            VR_FROZEN => {
                self.frozen = value;
                Ok(())
            }
            VR_PANIC if value => panic!("test panic in set_boolean"),
            VR_PANIC => Ok(()),
            _ => Err(unknown(vr)),
        }
    }
    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        match vr {
            VR_LABEL => Ok(&self.label),
            _ => Err(unknown(vr)),
        }
    }
    fn set_string(
        &mut self,
        vr: ValueReference,
        value: &str,
        _phase: Phase,
    ) -> Result<(), ModelError> {
        match vr {
            VR_LABEL => {
                self.label = value.to_owned();
                Ok(())
            }
            _ => Err(unknown(vr)),
        }
    }
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        match (vr, order) {
            (VR_U, 1) if value.is_finite() => {
                self.du = value;
                Ok(())
            }
            (VR_U, 1) => Err(ModelError::error(format!(
                "invalid derivative {value} for `u`"
            ))),
            (VR_U, _) => Err(ModelError::error(format!(
                "derivative order {order} not supported"
            ))),
            _ => Err(unknown(vr)),
        }
    }
    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        match (vr, order) {
            (VR_X, 1) => Ok(-self.k * self.x + self.u),
            (VR_X, _) => Err(ModelError::error(format!(
                "derivative order {order} not supported"
            ))),
            _ => Err(unknown(vr)),
        }
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.failure(t, h)?;
        self.advance(h);
        self.t = t + h;
        Ok(())
    }
    fn validate_restored(&self) -> Result<(), ModelError> {
        if self.x.is_finite() && self.k.is_finite() && self.k > 0.0 && self.t.is_finite() {
            Ok(())
        } else {
            Err(ModelError::error("non-finite or out-of-range values"))
        }
    }
    fn directional_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        if !FULL {
            return Err(ModelError::error(
                "not supported by this model (providesDirectionalDerivative=\"false\")",
            ));
        }
        let mut s = [0.0; 2];
        for (&vr, &v) in knowns.iter().zip(seed) {
            s[self.column(vr)?] += v;
        }
        for (o, &vr) in out.iter_mut().zip(unknowns) {
            let r = self.row(vr)?;
            *o = r[0] * s[0] + r[1] * s[1];
        }
        Ok(())
    }

    // FMI 3.0
    fn adjoint_derivative(
        &self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let mut w = [0.0; 2];
        for (&vr, &v) in unknowns.iter().zip(seed) {
            let r = self.row(vr)?;
            w[0] += v * r[0];
            w[1] += v * r[1];
        }
        for (o, &vr) in out.iter_mut().zip(knowns) {
            *o = w[self.column(vr)?];
        }
        Ok(())
    }
    fn output_derivative(&self, vr: ValueReference, order: i32) -> Result<f64, ModelError> {
        match (vr, order) {
            (VR_X, 1) => Ok(-self.k * self.x + self.u),
            (VR_X, _) => Err(ModelError::error(format!("order {order} not provided"))),
            _ => Err(unknown(vr)),
        }
    }
    fn intermediate_access(vr: ValueReference) -> Option<IntermediateAccess> {
        match vr {
            VR_U => Some(IntermediateAccess::GetAndSet),
            VR_X => Some(IntermediateAccess::Get),
            _ => None,
        }
    }
    /// [`SUBSTEPS`] equal internal steps, `hook` after each; an early
    /// return lands exactly on the requested time.
    fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        hook: &mut dyn FnMut(&mut Self) -> StepControl,
    ) -> Result<(), ModelError> {
        self.failure(t, h)?;
        let end = t + h;
        let mut target = end;
        let mut j = 1;
        loop {
            let grid = if j >= SUBSTEPS {
                end
            } else {
                t + h * j as f64 / SUBSTEPS as f64
            };
            let next = grid.min(target);
            self.advance(next - self.t);
            self.t = next;
            let control = hook(self);
            if next == target {
                return Ok(());
            }
            if next == grid {
                j += 1;
            }
            if let StepControl::ReturnAt(at) = control {
                if at.is_nan() || at <= self.t {
                    return Ok(());
                }
                target = target.min(at);
            }
        }
    }

    // Model Exchange
    fn enter_model_exchange(&mut self) -> Result<(), ModelError> {
        if !FULL {
            return Err(ModelError::error(
                "not supported: Model Exchange (this FMU implements Co-Simulation only)",
            ));
        }
        self.me = true;
        Ok(())
    }
    fn is_model_exchange(&self) -> Option<bool> {
        Some(self.me)
    }
    fn n_states(&self) -> usize {
        1
    }
    fn get_states(&self, x: &mut [f64]) -> Result<(), ModelError> {
        x[0] = self.x;
        Ok(())
    }
    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        if !x[0].is_finite() {
            return Err(ModelError::error("x must be finite"));
        }
        self.x = x[0];
        Ok(())
    }
    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        self.t = t;
        Ok(())
    }
    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        dx[0] = -self.k * self.x + self.u;
        Ok(())
    }
    fn nominals(&self, n: &mut [f64]) -> Result<(), ModelError> {
        n[0] = 1.0;
        Ok(())
    }
}
