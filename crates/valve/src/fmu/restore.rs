//! The checks of a [`Valve`] restored by fmi2DeSerializeFMUstate: the bytes
//! passed the layer's checksum but may come from a crafted file, so every
//! stored number must be finite and every value one the setters would take.
//! (The run state is one enum: a run of the wrong interface cannot be encoded.)

use super::valve::{Run, Valve};
use crate::model::{idx, Inputs, Params, State, PARAM_SPECS};
use fmi_core::ModelError;

fn finite(u: &Inputs) -> bool {
    u.to_array().iter().all(|x| x.is_finite())
}

/// How far past `delta` a stored presliding displacement `z` may lie [1]: the
/// law keeps `|z| <= delta` and pulls a state outside back, but an integrator
/// step (ours or a Model Exchange importer's) may end a little outside it; twice
/// `delta` is far beyond that and still a state the law pulls back.
pub const Z_RESTORE_LIMIT: f64 = 2.0;

/// Every state finite and `|z| <= Z_RESTORE_LIMIT delta`.
fn state_ok(x: &State, p: &Params) -> bool {
    x.iter().all(|v| v.is_finite()) && x[idx::Z].abs() <= Z_RESTORE_LIMIT * p.values().delta
}

impl Valve {
    /// Every stored number finite, the inputs valid, the tolerance in (0, 1);
    /// once initialised, the state finite with `|z| <= 2 delta` and the parameters those in force
    /// (the run's `Params` were re-validated by their `Deserialize`).
    pub(super) fn check_restored(&self) -> Result<(), ModelError> {
        let bad = |what: &str| Err(ModelError::error(format!("restored FMU state: {what}")));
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
        match &self.run {
            Run::Setup(_) => {}
            Run::CoSimulation(sim) => {
                if !sim.t().is_finite() || !state_ok(sim.state(), sim.params()) {
                    return bad("time or state not finite, or |z| > 2 delta");
                }
                if !sim.is_consistent() {
                    return bad("the integrator is not at the communication point");
                }
                if sim.inputs().validate().is_err() || !finite(&sim.input_slopes()) {
                    return bad("invalid inputs of the simulation");
                }
                if *sim.params().values() != self.params {
                    return bad("the parameters differ from those of the simulation");
                }
            }
            Run::ModelExchange(m) => {
                if !m.t.is_finite() || !state_ok(&m.x, &m.params) {
                    return bad("time or state not finite, or |z| > 2 delta");
                }
                if m.inputs.validate().is_err() {
                    return bad("invalid inputs of the Model Exchange run");
                }
                if *m.params.values() != self.params {
                    return bad("the parameters differ from those of the Model Exchange run");
                }
            }
        }
        Ok(())
    }
}
