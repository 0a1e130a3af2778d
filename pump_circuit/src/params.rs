//! Pump and hose parameters (docs/PUMP.md section 3): raw named values and the
//! validated [`PumpParams`].
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};
use std::fmt;

/// The description of one parameter (for a model description and messages).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PumpParamSpec {
    /// Name, exactly as in docs/PUMP.md.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Default (start) value.
    pub default: f64,
    /// Meaning and the docs/PUMP.md equation number.
    pub description: &'static str,
    /// `true`: must be > 0; `false`: must be >= 0.
    pub positive: bool,
}

macro_rules! pump_params {
    ($( $name:ident = $default:expr, $unit:literal, $positive:expr, $desc:literal; )*) => {
        /// Raw parameter values by name (SI), not validated: see [`PumpParams::new`].
        #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(default)]
        pub struct PumpParamValues {
            $( #[doc = concat!($desc, " [", $unit, "]")] pub $name: f64, )*
        }

        impl Default for PumpParamValues {
            /// docs/PUMP.md defaults.
            fn default() -> Self {
                Self { $( $name: $default, )* }
            }
        }

        /// All parameters in docs/PUMP.md table order.
        pub const PUMP_PARAM_SPECS: &[PumpParamSpec] = &[
            $( PumpParamSpec {
                name: stringify!($name), unit: $unit, default: $default,
                description: $desc, positive: $positive,
            }, )*
        ];

        impl PumpParamValues {
            /// The value of parameter `name`, `None` if there is none.
            #[must_use]
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( stringify!($name) => Some(self.$name), )*
                    _ => None,
                }
            }

            /// Set parameter `name` (no range check: see [`PumpParams::new`]).
            pub fn set(&mut self, name: &str, v: f64) -> Result<(), PumpParamError> {
                match name {
                    $( stringify!($name) => { self.$name = v; Ok(()) } )*
                    _ => Err(PumpParamError { name: name.to_string(), value: v, reason: "no such parameter" }),
                }
            }
        }
    };
}

pump_params! {
    Dp = 3.183e-6, "m3/rad", true, "pump displacement per radian (30 L/min at 1500 rpm), (P1)";
    kleak = 1e-12, "m3/(s.Pa)", false, "pump internal leakage coefficient, (P1)";
    Vh = 5e-4, "m3", true, "hose (pump-end) volume, (P2)";
    Bh = 1e9, "Pa", true, "hose effective bulk modulus (wall compliance included), (P2)";
    Lh = 1.5385e7, "kg/m4", true, "hose fluid inertance rho l / A (2 m, 12 mm bore, rho 870), (P3)";
    Rh = 1.094e8, "Pa.s/m3", false, "hose laminar resistance 128 mu l / (pi d^4) (mu = 870 * 32e-6), (P3)";
    t_ramp = 0.05, "s", false, "motor start-up ramp time (0: no ramp), (P0)";
}

/// A rejected parameter value or an unknown name.
#[derive(Clone, Debug, PartialEq)]
pub struct PumpParamError {
    pub name: String,
    pub value: f64,
    pub reason: &'static str,
}

impl fmt::Display for PumpParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter {} = {}: {}",
            self.name, self.value, self.reason
        )
    }
}

impl std::error::Error for PumpParamError {}

/// Validated parameters and the derived constants of the right-hand side.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PumpParamValues", into = "PumpParamValues")]
pub struct PumpParams {
    values: PumpParamValues,
    /// `Bh / Vh` [Pa/m3].
    pub(crate) cap: f64,
    /// `1 / Lh` [m4/kg].
    pub(crate) inv_L: f64,
}

impl PumpParams {
    /// Validate: every value finite; `Dp, Vh, Bh, Lh > 0`; `kleak, Rh, t_ramp >= 0`.
    pub fn new(values: PumpParamValues) -> Result<Self, PumpParamError> {
        for s in PUMP_PARAM_SPECS {
            let v = values.get(s.name).expect("every spec names a field");
            let ok = v.is_finite() && if s.positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                let reason = if s.positive {
                    "must be finite and > 0"
                } else {
                    "must be finite and >= 0"
                };
                return Err(PumpParamError {
                    name: s.name.to_string(),
                    value: v,
                    reason,
                });
            }
        }
        Ok(Self {
            values,
            cap: values.Bh / values.Vh,
            inv_L: 1.0 / values.Lh,
        })
    }

    /// Defaults with the named overrides, validated.
    pub fn from_named(named: &[(&str, f64)]) -> Result<Self, PumpParamError> {
        let mut v = PumpParamValues::default();
        for &(n, x) in named {
            v.set(n, x)?;
        }
        Self::new(v)
    }

    /// The raw values.
    #[must_use]
    pub fn values(&self) -> &PumpParamValues {
        &self.values
    }
}

impl Default for PumpParams {
    fn default() -> Self {
        Self::new(PumpParamValues::default()).expect("defaults are valid")
    }
}

impl TryFrom<PumpParamValues> for PumpParams {
    type Error = PumpParamError;
    fn try_from(v: PumpParamValues) -> Result<Self, Self::Error> {
        Self::new(v)
    }
}

impl From<PumpParams> for PumpParamValues {
    fn from(p: PumpParams) -> Self {
        p.values
    }
}
