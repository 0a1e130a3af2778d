//! Tables of named `f64` values (a model's parameters, its inputs): one row per
//! value with everything about it on one line, in the style of
//!
//! ```text
//! //  name = default, "unit",  rule,     variability, "description";
//!     rho  = 870.0,   "kg/m3", Positive, fixed,       "Oil density; must be > 0";
//! ```
//!
//! [`named_values!`] turns such a table into a struct with one public `f64`
//! field per row, its `Default`, a `SPECS` array of [`Spec`], get/set by name
//! and the validation of every row's [`Rule`]. The same table file is also
//! `include!`d by the FMU's build script with [`declare_values!`](crate::declare_values)
//! (see `crate::xml::declared`) in place of `named_values!`, so that the build
//! compares every row with modelDescription.xml without a second copy.

/// What a value must satisfy (besides being finite, which every value must).
#[derive(Clone, Copy, Debug)]
pub enum Rule<V: 'static> {
    /// Any finite value.
    Finite,
    /// `> 0`.
    Positive,
    /// `>= 0` (zero: the effect is off).
    NonNegative,
    /// In `(0, 1]` (discharge and contraction coefficients).
    Coefficient,
    /// In `(0, pi/2)` (half angles of cones).
    Angle,
    /// `> 0` and below a limit computed from the other values.
    Below(Limit<V>),
    /// `> 0` and above a limit computed from the other values.
    Above(Limit<V>),
    /// In `(0, max]`: a quantity with a largest meaningful value.
    PositiveUpTo(f64),
    /// In `[0, max]`.
    NonNegativeUpTo(f64),
}

/// A bound that depends on other values of the table, e.g. `V1 > As xmax`.
#[derive(Clone, Copy, Debug)]
pub struct Limit<V: 'static> {
    /// The bound for the values `v`.
    pub value: fn(&V) -> f64,
    /// The bound as a formula of other rows, for messages (`"As xmax"`).
    pub formula: &'static str,
    /// Why, for messages (may be empty).
    pub why: &'static str,
}

/// Whether a value may change after initialisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialisation only.
    Fixed,
    /// Settable while running (a set screw).
    Tunable,
    /// Computed by the model from other values (FMI `calculatedParameter`,
    /// tunable): read, never set; its default is the value for the defaults.
    Calculated,
    /// An input (continuous in time).
    Continuous,
}

/// One row of a table.
#[derive(Clone, Copy, Debug)]
pub struct Spec<V: 'static> {
    /// Name, exactly as in the model documentation and modelDescription.xml.
    pub name: &'static str,
    /// SI unit, as in modelDescription.xml (e.g. `"kg/m3"`).
    pub unit: &'static str,
    /// Default (start) value.
    pub default: f64,
    pub rule: Rule<V>,
    pub variability: Variability,
    /// The description of modelDescription.xml.
    pub description: &'static str,
}

/// A value that breaks its rule.
#[derive(Clone, Debug, PartialEq)]
pub struct RuleError {
    /// The row's name.
    pub name: &'static str,
    pub value: f64,
    /// E.g. "must be > 0".
    pub reason: String,
}

impl<V> Spec<V> {
    /// Whether a value of this row's variability may be set while running.
    #[must_use]
    pub fn tunable(&self) -> bool {
        self.variability == Variability::Tunable
    }

    /// The rule of this row for `value`; `all` gives the other values for the
    /// rules between rows (checked only when `all` is given).
    #[inline]
    pub fn check(&self, value: f64, all: Option<&V>) -> Result<(), RuleError> {
        match self.violation(value, all) {
            None => Ok(()),
            Some(v) => Err(self.error(value, v)),
        }
    }

    /// How `value` breaks the rule, if it does: no message is built (a run
    /// checks every input it is given; they rarely fail).
    #[inline]
    fn violation(&self, value: f64, all: Option<&V>) -> Option<Violation> {
        if !value.is_finite() {
            return Some(Violation::Says("must be finite"));
        }
        let says = |bad: bool, what: &'static str| bad.then_some(Violation::Says(what));
        let own = match self.rule {
            Rule::Finite => None,
            Rule::Positive | Rule::Below(_) | Rule::Above(_) => says(value <= 0.0, "must be > 0"),
            Rule::NonNegative => says(value < 0.0, "must be >= 0"),
            Rule::Coefficient => says(value <= 0.0 || value > 1.0, "must be in (0, 1]"),
            Rule::Angle => says(
                value <= 0.0 || value >= std::f64::consts::FRAC_PI_2,
                "must be in (0, pi/2)",
            ),
            Rule::PositiveUpTo(max) => says(value <= 0.0, "must be > 0")
                .or((value > max).then_some(Violation::AboveMax(max))),
            Rule::NonNegativeUpTo(max) => says(value < 0.0, "must be >= 0")
                .or((value > max).then_some(Violation::AboveMax(max))),
        };
        if own.is_some() {
            return own;
        }
        let all = all?;
        match &self.rule {
            Rule::Below(l) => {
                let bound = (l.value)(all);
                (value >= bound).then_some(Violation::Limit("<", l.formula, l.why, bound))
            }
            Rule::Above(l) => {
                let bound = (l.value)(all);
                (value <= bound).then_some(Violation::Limit(">", l.formula, l.why, bound))
            }
            _ => None,
        }
    }

    /// The error of `value`, which breaks the rule as `v` says.
    #[cold]
    #[inline(never)]
    fn error(&self, value: f64, v: Violation) -> RuleError {
        let reason = match v {
            Violation::Says(what) => what.to_owned(),
            Violation::AboveMax(max) => format!("must be <= {max:e}"),
            Violation::Limit(op, formula, why, bound) => {
                let why = if why.is_empty() {
                    String::new()
                } else {
                    format!(" ({why})")
                };
                format!("must be {op} {formula} = {bound:e}{why}")
            }
        };
        RuleError {
            name: self.name,
            value,
            reason,
        }
    }
}

/// How a value breaks its row's rule (what [`Spec::check`]'s message says).
enum Violation {
    /// A fixed reason, e.g. "must be > 0".
    Says(&'static str),
    /// Above the row's largest value.
    AboveMax(f64),
    /// On the wrong side (`<` or `>`) of a limit: the operator, the limit's
    /// formula and why, its value.
    Limit(&'static str, &'static str, &'static str, f64),
}

/// A struct of named `f64` values from a table (see the module documentation).
///
/// ```ignore
/// named_values! {
///     /// Raw parameter values.
///     #[derive(Clone, Copy, Debug, PartialEq)]
///     pub struct ParamValues, specs PARAM_SPECS {
///         rho = 870.0, "kg/m3", Positive, fixed, "Oil density; must be > 0";
///         V1 = 2e-5, "m3", Above(V1_MIN), fixed, "First cavity volume; must be > As xmax";
///     }
/// }
/// ```
///
/// Generates the struct (fields documented with description and unit),
/// `Default` (the defaults), `pub const SPECS: [Spec<Self>; N]`, `get(name)`,
/// `set(name, v)` (no rule check), `check_rules()` (every row's own rule in
/// table order, then the rules between rows in table order: the first failure),
/// `to_array()` and `from_array()` in table order.
#[macro_export]
macro_rules! named_values {
    (
        $(#[$meta:meta])*
        pub struct $name:ident, specs $specs:ident {
            $( $field:ident = $default:expr, $unit:literal, $rule:ident $( ( $rarg:expr ) )?,
               $var:ident, $desc:literal; )*
        }
    ) => {
        $(#[$meta])*
        #[allow(non_snake_case)]
        pub struct $name {
            $(
                #[doc = concat!($desc, " [", $unit, "]")]
                pub $field: f64,
            )*
        }

        impl Default for $name {
            /// The defaults of the table.
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        /// Every row of the table, in table order.
        pub const $specs: [$crate::values::Spec<$name>; [$(stringify!($field)),*].len()] = [
            $( $crate::values::Spec {
                name: stringify!($field),
                unit: $unit,
                default: $default,
                rule: $crate::values::Rule::$rule $( ( $rarg ) )?,
                variability: $crate::__variability!($var),
                description: $desc,
            }, )*
        ];

        #[allow(non_snake_case, dead_code, clippy::wrong_self_convention)]
        impl $name {
            /// The number of rows.
            pub const LEN: usize = $specs.len();

            /// The value named `name`, `None` if there is none.
            #[must_use]
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( stringify!($field) => Some(self.$field), )*
                    _ => None,
                }
            }

            /// The value named `name`, to set (no rule check); `None` if there is none.
            #[must_use]
            pub fn get_mut(&mut self, name: &str) -> Option<&mut f64> {
                match name {
                    $( stringify!($field) => Some(&mut self.$field), )*
                    _ => None,
                }
            }

            /// The values in table order.
            #[must_use]
            pub fn to_array(&self) -> [f64; $specs.len()] {
                [$( self.$field ),*]
            }

            /// From values in table order.
            #[must_use]
            pub fn from_array(a: [f64; $specs.len()]) -> Self {
                let [$( $field ),*] = a;
                Self { $( $field ),* }
            }

            /// Every row's own rule in table order, then the rules between rows
            /// in table order; the first failure.
            pub fn check_rules(&self) -> Result<(), $crate::values::RuleError> {
                let values = self.to_array();
                for (s, &v) in $specs.iter().zip(&values) {
                    s.check(v, None)?;
                }
                for (s, &v) in $specs.iter().zip(&values) {
                    s.check(v, Some(self))?;
                }
                Ok(())
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __variability {
    (fixed) => {
        $crate::values::Variability::Fixed
    };
    (tunable) => {
        $crate::values::Variability::Tunable
    };
    (calculated) => {
        $crate::values::Variability::Calculated
    };
    (continuous) => {
        $crate::values::Variability::Continuous
    };
}

/// The [`crate::xml::declared::RuleKind`] of a row's rule: the arguments that
/// are functions of the model are dropped, the constant bounds kept.
#[doc(hidden)]
#[macro_export]
macro_rules! __rule_kind {
    (PositiveUpTo($max:expr)) => {
        $crate::xml::declared::RuleKind::PositiveUpTo($max)
    };
    (NonNegativeUpTo($max:expr)) => {
        $crate::xml::declared::RuleKind::NonNegativeUpTo($max)
    };
    ($rule:ident $( ( $rarg:expr ) )?) => {
        $crate::xml::declared::RuleKind::$rule
    };
}

/// The build-script twin of [`named_values!`]: the same table syntax, but it
/// generates only `fn $specs() -> Vec<$crate::xml::declared::Row>` (names,
/// units, defaults, the kind of rule, variability, descriptions) for the
/// checks against modelDescription.xml. The rules' arguments (functions of the
/// model) are not compiled here.
#[macro_export]
macro_rules! declare_values {
    (
        $(#[$meta:meta])*
        pub struct $name:ident, specs $specs:ident {
            $( $field:ident = $default:expr, $unit:literal, $rule:ident $( ( $rarg:expr ) )?,
               $var:ident, $desc:literal; )*
        }
    ) => {
        #[allow(non_snake_case)]
        pub fn $specs() -> Vec<$crate::xml::declared::Row> {
            vec![$( $crate::xml::declared::Row {
                name: stringify!($field),
                unit: $unit,
                default: $default,
                rule: $crate::__rule_kind!($rule $( ( $rarg ) )?),
                variability: $crate::__variability!($var),
                description: $desc,
            }, )*]
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v1_min(v: &Demo) -> f64 {
        2.0 * v.a
    }

    crate::named_values! {
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Demo, specs DEMO {
            a = 1.0, "m", Positive, fixed, "A length; must be > 0";
            b = 3.0, "m", Above(Limit { value: v1_min, formula: "2 a", why: "" }), tunable, "B; must be > 2 a";
            c = 0.5, "1", Coefficient, continuous, "C; in (0, 1]";
        }
    }

    #[test]
    fn table_gives_struct_defaults_specs_and_lookup() {
        let mut d = Demo::default();
        assert_eq!(d.to_array(), [1.0, 3.0, 0.5]);
        assert_eq!(DEMO.map(|s| s.name), ["a", "b", "c"]);
        assert!(DEMO[1].tunable() && !DEMO[0].tunable());
        assert_eq!(d.get("b"), Some(3.0));
        *d.get_mut("c").unwrap() = 0.25;
        assert_eq!(Demo::from_array(d.to_array()), d);
        assert_eq!(d.get("zz"), None);
    }

    #[test]
    fn rules_in_table_order_then_between_rows() {
        let ok = Demo::default();
        assert!(ok.check_rules().is_ok());
        let e = Demo { a: -1.0, ..ok }.check_rules().unwrap_err();
        assert_eq!((e.name, e.reason.as_str()), ("a", "must be > 0"));
        // `b` breaks only the rule between rows: reported after every own rule.
        let e = Demo {
            b: 1.5,
            c: 2.0,
            ..ok
        }
        .check_rules()
        .unwrap_err();
        assert_eq!((e.name, e.reason.as_str()), ("c", "must be in (0, 1]"));
        let e = Demo { b: 1.5, ..ok }.check_rules().unwrap_err();
        assert_eq!(e.name, "b");
        assert_eq!(e.reason, "must be > 2 a = 2e0");
        let e = Demo { a: f64::NAN, ..ok }.check_rules().unwrap_err();
        assert_eq!(e.reason, "must be finite");
    }
}
