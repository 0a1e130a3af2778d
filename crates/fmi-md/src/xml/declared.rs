//! What a model's code declares about its variables, as the FMU's build script
//! collects it (the tables `include!`d with [`crate::declare_values!`] and
//! the models' plain name lists): the side of the comparison with
//! modelDescription.xml that is not XML.

use crate::values::Variability;

/// The kind of a row's rule (its arguments, functions of the model, are not
/// needed to check the XML).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RuleKind {
    Finite,
    Positive,
    NonNegative,
    Coefficient,
    Angle,
    Below,
    Above,
    /// In `(0, max]`.
    PositiveUpTo(f64),
    /// In `[0, max]`.
    NonNegativeUpTo(f64),
}

impl RuleKind {
    /// The `min` and `max` attributes a variable with this rule has in the XML:
    /// the necessary range (the FMU also rejects the bound itself where the
    /// rule is strict, and checks the rules between rows).
    #[must_use]
    pub fn xml_bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Self::Finite => (None, None),
            Self::Positive | Self::NonNegative | Self::Below | Self::Above => (Some(0.0), None),
            Self::Coefficient => (Some(0.0), Some(1.0)),
            Self::Angle => (Some(0.0), Some(std::f64::consts::FRAC_PI_2)),
            Self::PositiveUpTo(max) | Self::NonNegativeUpTo(max) => (Some(0.0), Some(max)),
        }
    }
}

/// One row of a value table (a parameter or an input).
#[derive(Clone, Debug)]
pub struct Row {
    pub name: &'static str,
    pub unit: &'static str,
    pub default: f64,
    pub rule: RuleKind,
    pub variability: Variability,
    pub description: &'static str,
}

/// Everything a model declares: each list in the model's own order, which is
/// the order of the indices in [`super::bind::Bound`].
#[derive(Clone, Debug, Default)]
pub struct Declared {
    /// Real parameters (causality "parameter").
    pub params: Vec<Row>,
    /// Real inputs.
    pub inputs: Vec<Row>,
    /// Real outputs, by name (their units and descriptions are the XML's).
    pub outputs: Vec<&'static str>,
    /// The continuous states; `der(<state>)` are the Model Exchange
    /// derivatives. A state that is not among `outputs` is a local variable
    /// (causality local, continuous, the target of its derivative).
    pub states: Vec<&'static str>,
    /// Boolean fixed parameters with their defaults.
    pub flags: Vec<(&'static str, bool)>,
    /// The event indicators, by name, in the order of the model's indicator
    /// vector (local continuous Reals of the XML in the same order; their
    /// number is numberOfEventIndicators).
    pub event_indicators: Vec<&'static str>,
}
