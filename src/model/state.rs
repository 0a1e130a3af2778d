//! States, inputs and outputs (MODEL.md section 2). SI units.
#![allow(non_snake_case)]

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Number of states.
pub const N_STATES: usize = 7;
/// Number of inputs.
pub const N_INPUTS: usize = 3;
/// The state vector `[P, P1, P2, x, vx, y, vy]` in [Pa, Pa, Pa, m, m/s, m, m/s].
pub type State = SVector<f64, N_STATES>;
/// State names, in state order, exactly as in MODEL.md.
pub const STATE_NAMES: [&str; N_STATES] = ["P", "P1", "P2", "x", "vx", "y", "vy"];

/// Indices into [`State`].
pub mod idx {
    pub const P: usize = 0;
    pub const P1: usize = 1;
    pub const P2: usize = 2;
    pub const X: usize = 3;
    pub const VX: usize = 4;
    pub const Y: usize = 5;
    pub const VY: usize = 6;
}

/// The three inputs; order in Jacobians: `[av, Qp, Pt]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// DCV opening area [m^2], >= 0 (start 0: closed).
    pub av: f64,
    /// Pump flow into the inlet cavity [m^3/s] (start 5e-4 = 30 L/min).
    pub Qp: f64,
    /// Tank pressure [Pa] (start 0).
    pub Pt: f64,
}

/// An input that is not finite, or a negative `av`.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    pub name: &'static str,
    pub value: f64,
    pub reason: &'static str,
}

/// All flows [m^3/s] (MODEL.md section 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// (2) damping orifice 1, P -> P1.
    pub Q1: f64,
    /// (16) damping orifice 2, P1 -> P2.
    pub Q2: f64,
    /// (3) DCV, P -> tank.
    pub Qv: f64,
    /// (4) main stage, P -> tank.
    pub Qts: f64,
    /// (18) pilot stage, P2 -> tank.
    pub Qtp: f64,
    /// (5) leakage, P -> tank.
    pub Ql: f64,
    /// `Qts + Qtp + Ql`, all the relief valve passes to tank.
    pub Qrv: f64,
}

/// The rest state of MODEL.md section 8: `P = P1 = P2 = Pt`, `x = y = vx = vy = 0`.
#[must_use]
pub fn rest_state(u: &Inputs) -> State {
    State::from([u.Pt, u.Pt, u.Pt, 0.0, 0.0, 0.0, 0.0])
}

impl Default for Inputs {
    /// `av = 0` (DCV closed), `Qp = 5e-4` m^3/s, `Pt = 0` Pa: the FMU's start values.
    fn default() -> Self {
        Self {
            av: 0.0,
            Qp: 5e-4,
            Pt: 0.0,
        }
    }
}

impl Inputs {
    /// `[av, Qp, Pt]`.
    #[must_use]
    pub fn to_array(&self) -> [f64; N_INPUTS] {
        [self.av, self.Qp, self.Pt]
    }

    /// From `[av, Qp, Pt]`.
    #[must_use]
    pub fn from_array(a: [f64; N_INPUTS]) -> Self {
        Self {
            av: a[0],
            Qp: a[1],
            Pt: a[2],
        }
    }

    /// All inputs finite, `av >= 0`.
    pub fn validate(&self) -> Result<(), InputError> {
        for (name, value) in [("av", self.av), ("Qp", self.Qp), ("Pt", self.Pt)] {
            if !value.is_finite() {
                return Err(InputError {
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        if self.av < 0.0 {
            return Err(InputError {
                name: "av",
                value: self.av,
                reason: "must be >= 0 [m2]",
            });
        }
        Ok(())
    }
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "invalid input {} = {}: {}",
            self.name, self.value, self.reason
        )
    }
}

impl std::error::Error for InputError {}
