//! Agreement of modelDescription.xml with the model's code: every variable of
//! the XML is one declared by the model ([`Declared`]) with the same kind,
//! start value, unit, variability, description and range, and every declared
//! variable is in the XML. The result binds each variable to its place in the
//! model's tables ([`Bound`]), which the generated code dispatches on.

use super::check::{Ctx, Start, Type, Var};
use super::declared::{Declared, Row};
use crate::values::Variability;
pub use crate::vars::Bound;
use std::collections::BTreeSet;

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable | Variability::Calculated => "tunable",
        Variability::Continuous => "continuous",
    }
}

/// A Real variable against a row of the model's value table.
fn row(c: &mut Ctx, v: &Var, r: &Row, table: &str) {
    let at = format!("`{}`", v.name);
    let calculated = r.variability == Variability::Calculated;
    match &v.start {
        None if calculated => {}
        Some(Start::Real(x)) if *x == r.default && !calculated => {}
        other if calculated => c.bad(format!(
            "{at}: a calculated parameter has no XML start (got {other:?})"
        )),
        other => c.bad(format!(
            "{at}: XML start {other:?} differs from the default {:?} of the model's {table}",
            r.default
        )),
    }
    let want_causality = if calculated {
        "calculatedParameter"
    } else {
        "parameter"
    };
    if r.variability != Variability::Continuous && v.causality != want_causality {
        c.bad(format!(
            "{at}: XML causality \"{}\", the model's {table} says \"{want_causality}\"",
            v.causality
        ));
    }
    if v.unit.as_deref() != Some(r.unit) {
        c.bad(format!(
            "{at}: XML unit {:?} differs from the unit \"{}\" of the model's {table}",
            v.unit, r.unit
        ));
    }
    let want = variability_name(r.variability);
    if v.variability != want {
        c.bad(format!(
            "{at}: XML variability \"{}\", the model's {table} says \"{want}\"",
            v.variability
        ));
    }
    if v.description != r.description {
        c.bad(format!(
            "{at}: XML description differs from the model's {table}:\n      XML:   {:?}\n      table: {:?}",
            v.description, r.description
        ));
    }
    let (min, max) = r.rule.xml_bounds();
    if (v.min, v.max) != (min, max) {
        c.bad(format!(
            "{at}: XML min/max {:?}/{:?}, the rule {:?} of the model's {table} gives {min:?}/{max:?}",
            v.min, v.max, r.rule
        ));
    }
}

fn position(names: impl IntoIterator<Item = &'static str>, name: &str) -> Option<usize> {
    names.into_iter().position(|n| n == name)
}

/// Binds every variable; `states` are the 1-based indices of the continuous
/// states (the targets of `derivative` attributes), `model_exchange` whether
/// the XML has a `<ModelExchange>` element.
pub(crate) fn bind(
    c: &mut Ctx,
    vars: &[Var],
    states: &BTreeSet<usize>,
    model_exchange: bool,
    d: &Declared,
) -> Vec<Bound> {
    let mut bindings = Vec::with_capacity(vars.len());
    let mut seen = BTreeSet::new();
    for v in vars {
        let n = v.name.as_str();
        let real = v.ty == Type::Real;
        let bound = match v.causality.as_str() {
            "parameter" | "calculatedParameter" if real => position(d.params.iter().map(|r| r.name), n).map(|i| {
                row(c, v, &d.params[i], "parameter table");
                Bound::Param(i)
            }),
            "input" if real => position(d.inputs.iter().map(|r| r.name), n).map(|i| {
                row(c, v, &d.inputs[i], "input table");
                Bound::Input(i)
            }),
            "output" if real => position(d.outputs.iter().copied(), n).map(|i| {
                if v.variability != "continuous" || v.initial.as_deref() != Some("calculated") {
                    c.bad(format!(
                        "output `{n}` must be continuous with initial=\"calculated\" (computed by the FMU)"
                    ));
                }
                Bound::Output(i)
            }),
            "parameter" if v.ty == Type::Boolean => {
                position(d.flags.iter().map(|f| f.0), n).map(|i| {
                    let (_, default) = d.flags[i];
                    if v.variability != "fixed" || v.start != Some(Start::Boolean(default)) {
                        c.bad(format!(
                            "`{n}` must be fixed with start=\"{default}\" (the model's default)"
                        ));
                    }
                    Bound::Flag(i)
                })
            }
            "local" if real && v.derivative.is_none() && d.states.contains(&n) && !d.outputs.contains(&n) => {
                position(d.states.iter().copied(), n).map(|i| {
                    if v.variability != "continuous" {
                        c.bad(format!("local state `{n}` must be continuous"));
                    }
                    Bound::State(i)
                })
            }
            "local" if real && v.derivative.is_some() => n
                .strip_prefix("der(")
                .and_then(|s| s.strip_suffix(')'))
                .and_then(|s| position(d.states.iter().copied(), s))
                .map(Bound::Derivative),
            "local" if real => position(d.event_indicators.iter().copied(), n).map(Bound::EventIndicator),
            _ => None,
        };
        match bound {
            Some(b) => {
                seen.insert(n.to_owned());
                bindings.push(b);
            }
            None => {
                c.bad(format!(
                    "variable `{n}` ({:?} {}) is not declared by the model's code: not one of its parameters {:?}, inputs {:?}, outputs {:?}, Boolean flags {:?}, event indicators {:?}, or der(<state>) of its states {:?}",
                    v.ty,
                    v.causality,
                    d.params.iter().map(|r| r.name).collect::<Vec<_>>(),
                    d.inputs.iter().map(|r| r.name).collect::<Vec<_>>(),
                    d.outputs,
                    d.flags.iter().map(|f| f.0).collect::<Vec<_>>(),
                    d.event_indicators,
                    d.states,
                ));
                // A placeholder; the build fails anyway.
                bindings.push(Bound::Output(usize::MAX));
            }
        }
    }
    let declared = d
        .params
        .iter()
        .map(|r| r.name)
        .chain(d.inputs.iter().map(|r| r.name))
        .chain(d.outputs.iter().copied())
        .chain(d.flags.iter().map(|f| f.0))
        .chain(d.event_indicators.iter().copied());
    for n in declared {
        if !seen.contains(n) {
            c.bad(format!(
                "`{n}` (declared by the model's code) has no ScalarVariable in the XML"
            ));
        }
    }
    for s in &d.states {
        if !d.outputs.contains(s) && !seen.contains(*s) {
            c.bad(format!(
                "state `{s}` (declared by the model's code) is neither an output nor a local variable in the XML"
            ));
        }
    }
    // The indicator vector is in the XML's order of the indicators: it must be the model's.
    let order: Vec<&str> = vars
        .iter()
        .filter(|v| super::check::is_event_indicator(v))
        .map(|v| v.name.as_str())
        .collect();
    if order != d.event_indicators {
        c.bad(format!(
            "the XML's event indicators are {order:?}, the model's are {:?} (same names, same order)",
            d.event_indicators
        ));
    }
    if model_exchange {
        // The state vector is in the order of the derivatives in ModelVariables
        // (ModelStructure/Derivatives is ascending): it must be the model's.
        let order: Vec<&str> = vars
            .iter()
            .filter_map(|v| v.derivative)
            .filter_map(|s| s.checked_sub(1).and_then(|i| vars.get(i)))
            .map(|s| s.name.as_str())
            .collect();
        if order != d.states || states.len() != d.states.len() {
            c.bad(format!(
                "Model Exchange: the XML's state derivatives are of {order:?}, the model's states are {:?} (same names, same order)",
                d.states
            ));
        }
    }
    bindings
}
