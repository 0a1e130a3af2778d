//! The checks of modelDescription.xml: the FMI 2.0 rules that a variable list
//! and a ModelStructure must satisfy (FMI 2.0.x sections 2.2.7-2.2.8, the
//! rules `fmpy validate` applies) and the workspace's value-reference layout.
//! Agreement with the model's code is [`super::bind`]. Every problem found is
//! collected, so that one build lists them all.

use super::bind::{self, Bound};
use super::declared::Declared;
use super::schema::{ModelDescription, ScalarVariable, Unknowns};
use std::collections::{BTreeMap, BTreeSet};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// A variable after the checks, with FMI defaults filled in.
#[derive(Debug, Clone)]
pub struct Var {
    /// 1-based ScalarVariable index.
    pub index: usize,
    pub name: String,
    pub description: String,
    pub vr: u32,
    pub ty: Type,
    pub causality: String,
    pub variability: String,
    /// The effective `initial` (the FMI default where the attribute is absent).
    pub initial: Option<String>,
    pub start: Option<Start>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// 1-based index of the state this variable is the derivative of.
    pub derivative: Option<usize>,
    /// The Real SimpleType of TypeDefinitions it refers to, if any.
    pub declared_type: Option<String>,
}

/// A `<Unit>` of UnitDefinitions, numbers as written (checked).
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDef {
    pub name: String,
    /// The BaseUnit attributes given (`kg`, `m`, ..., `factor`, `offset`), in
    /// the standard's order.
    pub base_unit: Vec<(String, String)>,
    pub display_units: Vec<DisplayUnitDef>,
}

/// A `<DisplayUnit>` of a unit, numbers as written (checked).
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnitDef {
    pub name: String,
    pub factor: Option<String>,
    pub offset: Option<String>,
}

/// A Real `<SimpleType>` of TypeDefinitions.
#[derive(Debug, Clone, PartialEq)]
pub struct TypeDef {
    pub name: String,
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
}

/// An entry of Outputs / Derivatives / InitialUnknowns: 1-based indices.
#[derive(Debug, Clone)]
pub struct Unknown {
    pub index: usize,
    /// `None`: the attribute is absent (depends on all knowns).
    pub dependencies: Option<Vec<(usize, String)>>,
}

#[derive(Debug)]
pub struct Checked {
    pub fmi_version: String,
    pub guid: String,
    pub model_name: String,
    /// The model's `description` and `version` attributes.
    pub description: String,
    pub version: String,
    /// The optional `author`, `copyright`, `license`, `generationTool` attributes.
    pub author: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    /// `canInterpolateInputs` of the `CoSimulation` element.
    pub can_interpolate_inputs: bool,
    pub model_identifier: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
    pub log_categories: Vec<(String, String)>,
    /// UnitDefinitions and the Real SimpleTypes of TypeDefinitions, in XML order.
    pub units: Vec<UnitDef>,
    pub types: Vec<TypeDef>,
    pub vars: Vec<Var>,
    /// What each variable (same position as `vars`) is in the model's tables
    /// (empty when checked without the model's declarations).
    pub bindings: Vec<Bound>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// The 1-based indices of the event indicators, in their order.
    pub event_indicators: Vec<usize>,
}

fn num(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

fn is_guid(g: &str) -> bool {
    let Some(inner) = g.strip_prefix('{').and_then(|g| g.strip_suffix('}')) else {
        return false;
    };
    let groups: Vec<&str> = inner.split('-').collect();
    groups.len() == 5
        && groups
            .iter()
            .zip([8, 4, 4, 4, 12])
            .all(|(g, n)| g.len() == n && g.chars().all(|c| c.is_ascii_hexdigit()))
}

/// FMI 2.0 table of section 2.2.7: the default `initial` and the allowed ones
/// for a causality/variability pair; `None` if the pair is illegal.
fn initial_rule(
    causality: &str,
    variability: &str,
) -> Option<(Option<&'static str>, &'static [&'static str])> {
    const EXACT: &[&str] = &["exact"];
    const CALC_APPROX: &[&str] = &["calculated", "approx"];
    const ALL: &[&str] = &["calculated", "exact", "approx"];
    Some(match (causality, variability) {
        ("parameter", "fixed" | "tunable") => (Some("exact"), EXACT),
        ("calculatedParameter", "fixed" | "tunable") => (Some("calculated"), CALC_APPROX),
        ("input", "discrete" | "continuous") => (None, &[]),
        ("output" | "local", "constant") => (Some("exact"), EXACT),
        ("output", "discrete" | "continuous") => (Some("calculated"), ALL),
        ("local", "fixed" | "tunable") => (Some("calculated"), CALC_APPROX),
        ("local", "discrete" | "continuous") => (Some("calculated"), ALL),
        ("independent", "continuous") => (None, &[]),
        _ => return None,
    })
}

/// A Real local that is not a state derivative, in the event indicators' value
/// references 350-399.
pub(crate) fn is_event_indicator(v: &Var) -> bool {
    v.ty == Type::Real && v.causality == "local" && v.derivative.is_none() && v.vr >= 350
}

/// The project's value-reference layout (see the comment in the XML).
fn vr_range(ty: Type, causality: &str, derivative: bool) -> Option<(u32, u32, &'static str)> {
    match (ty, causality) {
        (Type::Real, "local") if !derivative => Some((
            300,
            399,
            "Real locals (300-349 local states, 350-399 event indicators)",
        )),
        (Type::Real, "output") => Some((0, 99, "Real outputs")),
        (Type::Real, "input") => Some((100, 199, "Real inputs")),
        (Type::Real, "parameter" | "calculatedParameter") => Some((200, 299, "Real parameters")),
        (Type::Real, "local") => Some((300, 349, "Real locals (state derivatives)")),
        (Type::Boolean, _) => Some((400, 499, "Booleans")),
        _ => None,
    }
}

pub(crate) struct Ctx {
    problems: Vec<String>,
}

impl Ctx {
    pub(crate) fn bad(&mut self, msg: String) {
        self.problems.push(msg);
    }
}

fn variable(
    ctx: &mut Ctx,
    index: usize,
    sv: &ScalarVariable,
    units: &BTreeMap<String, Vec<String>>,
    types: &BTreeMap<String, (Option<String>, Option<String>)>,
) -> Var {
    let name = sv.name.clone();
    let at = format!("variable `{name}` (index {index})");
    let vr = sv
        .value_reference
        .trim()
        .parse::<u32>()
        .unwrap_or_else(|_| {
            ctx.bad(format!(
                "{at}: valueReference `{}` is not an unsigned integer",
                sv.value_reference
            ));
            u32::MAX
        });
    let description = match &sv.description {
        Some(d) if !d.trim().is_empty() => d.clone(),
        _ => {
            ctx.bad(format!("{at}: no description"));
            String::new()
        }
    };
    let causality = sv.causality.clone().unwrap_or_else(|| "local".into());
    let variability = sv
        .variability
        .clone()
        .unwrap_or_else(|| "continuous".into());
    let kinds = [
        (sv.real.is_some(), Type::Real),
        (sv.integer.is_some(), Type::Integer),
        (sv.boolean.is_some(), Type::Boolean),
        (sv.string.is_some(), Type::String),
        (sv.enumeration.is_some(), Type::Enumeration),
    ];
    let present: Vec<Type> = kinds.iter().filter(|k| k.0).map(|k| k.1).collect();
    let ty = if present.len() == 1 {
        present[0]
    } else {
        ctx.bad(format!(
            "{at}: must have exactly one of Real/Integer/Boolean/String/Enumeration"
        ));
        Type::Real
    };
    if ty != Type::Real && variability == "continuous" {
        ctx.bad(format!("{at}: a {ty:?} cannot be continuous"));
    }
    let initial = match initial_rule(&causality, &variability) {
        None => {
            ctx.bad(format!(
                "{at}: causality=\"{causality}\" with variability=\"{variability}\" is not allowed"
            ));
            sv.initial.clone()
        }
        Some((default, allowed)) => match &sv.initial {
            Some(i) if !allowed.contains(&i.as_str()) => {
                ctx.bad(format!(
                    "{at}: initial=\"{i}\" is not allowed for causality=\"{causality}\", variability=\"{variability}\" (allowed: {allowed:?})"
                ));
                Some(i.clone())
            }
            Some(i) => Some(i.clone()),
            None => default.map(str::to_string),
        },
    };
    let raw_start = match ty {
        Type::Real => sv.real.as_ref().and_then(|r| r.start.clone()),
        Type::Integer => sv.integer.as_ref().and_then(|r| r.start.clone()),
        Type::Boolean => sv.boolean.as_ref().and_then(|r| r.start.clone()),
        Type::String => sv.string.as_ref().and_then(|r| r.start.clone()),
        Type::Enumeration => sv.enumeration.as_ref().and_then(|r| r.start.clone()),
    };
    let needs_start =
        matches!(initial.as_deref(), Some("exact" | "approx")) || causality == "input";
    let forbids_start = initial.as_deref() == Some("calculated") || causality == "independent";
    if needs_start && raw_start.is_none() {
        ctx.bad(format!(
            "{at}: needs a start value (initial {initial:?}, causality {causality})"
        ));
    }
    if forbids_start && raw_start.is_some() {
        ctx.bad(format!(
            "{at}: must not have a start value (initial {initial:?}, causality {causality})"
        ));
    }
    let start = raw_start.and_then(|s| {
        let parsed = match ty {
            Type::Real => num(&s).map(Start::Real),
            Type::Integer | Type::Enumeration => s.trim().parse::<i32>().ok().map(Start::Integer),
            Type::Boolean => match s.trim() {
                "true" | "1" => Some(Start::Boolean(true)),
                "false" | "0" => Some(Start::Boolean(false)),
                _ => None,
            },
            Type::String => Some(Start::String(s.clone())),
        };
        if parsed.is_none() {
            ctx.bad(format!("{at}: start `{s}` is not a finite {ty:?}"));
        }
        parsed
    });
    let (mut unit, mut display_unit, mut min, mut max, mut nominal, mut derivative) =
        (None, None, None, None, None, None);
    let declared_type = sv.real.as_ref().and_then(|r| r.declared_type.clone());
    if let Some(r) = &sv.real {
        let declared = r.declared_type.as_ref().map(|t| {
            types.get(t).cloned().unwrap_or_else(|| {
                ctx.bad(format!(
                    "{at}: declaredType `{t}` is not a Real SimpleType of TypeDefinitions"
                ));
                (None, None)
            })
        });
        let (dt_unit, dt_display) = declared.clone().unwrap_or((None, None));
        if let (Some(u), Some(du)) = (&r.unit, &dt_unit) {
            if u != du {
                ctx.bad(format!(
                    "{at}: unit `{u}` differs from the unit `{du}` of its declaredType"
                ));
            }
        }
        unit = r.unit.clone().or(dt_unit);
        display_unit = r.display_unit.clone().or(dt_display);
        match &unit {
            None => ctx.bad(format!(
                "{at}: a Real without a unit (give unit=\"1\" for a dimensionless one)"
            )),
            Some(u) => match units.get(u) {
                None => ctx.bad(format!("{at}: unit `{u}` is not in UnitDefinitions")),
                Some(displays) => {
                    if let Some(d) = &display_unit {
                        if !displays.contains(d) {
                            ctx.bad(format!(
                                "{at}: displayUnit `{d}` is not a DisplayUnit of `{u}`"
                            ));
                        }
                    }
                }
            },
        }
        let mut opt = |s: &Option<String>, what: &str| {
            s.as_ref().and_then(|s| {
                let v = num(s);
                if v.is_none() {
                    ctx.bad(format!("{at}: {what} `{s}` is not a finite number"));
                }
                v
            })
        };
        min = opt(&r.min, "min");
        max = opt(&r.max, "max");
        nominal = opt(&r.nominal, "nominal");
        if let Some(n) = nominal {
            if n <= 0.0 {
                ctx.bad(format!("{at}: nominal {n} must be > 0"));
            }
        }
        if let (Some(lo), Some(hi)) = (min, max) {
            if lo > hi {
                ctx.bad(format!("{at}: min {lo} > max {hi}"));
            }
        }
        if let Some(Start::Real(s)) = start {
            if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
                ctx.bad(format!(
                    "{at}: start {s} is outside [min, max] = [{min:?}, {max:?}]"
                ));
            }
        }
        derivative = r.derivative.as_ref().and_then(|d| {
            let v = d.trim().parse::<usize>().ok();
            if v.is_none() {
                ctx.bad(format!("{at}: derivative `{d}` is not an index"));
            }
            v
        });
    }
    if let Some((lo, hi, what)) = vr_range(ty, &causality, derivative.is_some()) {
        if vr != u32::MAX && !(lo..=hi).contains(&vr) {
            ctx.bad(format!(
                "{at}: valueReference {vr} is outside {lo}-{hi}, the range of the {what}"
            ));
        }
    } else {
        ctx.bad(format!(
            "{at}: a {ty:?} {causality} has no value-reference range in the layout"
        ));
    }
    Var {
        index,
        name,
        description,
        vr,
        ty,
        causality,
        variability,
        initial,
        start,
        unit,
        display_unit,
        min,
        max,
        nominal,
        derivative,
        declared_type,
    }
}

/// Reads a list of ScalarVariable indices, e.g. `"15 17"`.
fn indices(ctx: &mut Ctx, s: &str, at: &str, n: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for t in s.split_whitespace() {
        match t.parse::<usize>() {
            Ok(i) if (1..=n).contains(&i) => out.push(i),
            _ => ctx.bad(format!(
                "{at}: `{t}` is not a ScalarVariable index in 1..={n}"
            )),
        }
    }
    if out.windows(2).any(|w| w[0] >= w[1]) {
        ctx.bad(format!("{at}: indices must be strictly ascending"));
    }
    out
}

/// Reads one list of ModelStructure, checking indices, ordering and kinds;
/// `is_known(var)` tells whether a dependency on `var` is allowed.
fn unknowns(
    ctx: &mut Ctx,
    list: Option<&Unknowns>,
    what: &str,
    vars: &[Var],
    kinds: &[&str],
    is_known: &dyn Fn(&Var) -> bool,
) -> Vec<Unknown> {
    let n = vars.len();
    let mut out = Vec::new();
    for u in list.map(|l| l.unknowns.as_slice()).unwrap_or(&[]) {
        let at = format!("ModelStructure/{what}/Unknown index=\"{}\"", u.index);
        let index = match u.index.trim().parse::<usize>() {
            Ok(i) if (1..=n).contains(&i) => i,
            _ => {
                ctx.bad(format!("{at}: not a ScalarVariable index in 1..={n}"));
                continue;
            }
        };
        let at = format!("ModelStructure/{what}/Unknown `{}`", vars[index - 1].name);
        let dependencies = u.dependencies.as_ref().map(|d| {
            let deps = indices(ctx, d, &at, n);
            for &i in &deps {
                if !is_known(&vars[i - 1]) {
                    ctx.bad(format!(
                        "{at}: may not depend on `{}` (not a known of {what})",
                        vars[i - 1].name
                    ));
                }
            }
            let ks: Vec<String> = match &u.dependencies_kind {
                None => vec!["dependent".to_string(); deps.len()],
                Some(k) => k.split_whitespace().map(str::to_string).collect(),
            };
            if ks.len() != deps.len() {
                ctx.bad(format!(
                    "{at}: {} dependencies but {} dependenciesKind",
                    deps.len(),
                    ks.len()
                ));
            }
            for k in &ks {
                if !kinds.contains(&k.as_str()) {
                    ctx.bad(format!(
                        "{at}: dependenciesKind `{k}` not allowed here (allowed: {kinds:?})"
                    ));
                }
            }
            deps.into_iter().zip(ks).collect::<Vec<_>>()
        });
        if u.dependencies.is_none() && u.dependencies_kind.is_some() {
            ctx.bad(format!("{at}: dependenciesKind without dependencies"));
        }
        out.push(Unknown {
            index,
            dependencies,
        });
    }
    if out.windows(2).any(|w| w[0].index >= w[1].index) {
        ctx.bad(format!(
            "ModelStructure/{what}: the Unknowns must be in strictly ascending index order"
        ));
    }
    out
}

fn same_set(ctx: &mut Ctx, what: &str, got: &[Unknown], expected: &BTreeSet<usize>, vars: &[Var]) {
    let got: BTreeSet<usize> = got.iter().map(|u| u.index).collect();
    let name = |i: &usize| vars[i - 1].name.clone();
    let missing: Vec<String> = expected.difference(&got).map(name).collect();
    let extra: Vec<String> = got.difference(expected).map(name).collect();
    if !missing.is_empty() || !extra.is_empty() {
        ctx.bad(format!(
            "ModelStructure/{what}: missing {missing:?}, not allowed {extra:?}"
        ));
    }
}

/// All the checks; `Err` lists every problem.
pub fn check(
    md: &ModelDescription,
    declared: Option<&Declared>,
    library_name: Option<&str>,
) -> Result<Checked, Vec<String>> {
    let mut ctx = Ctx {
        problems: Vec::new(),
    };
    let c = &mut ctx;

    // The header.
    if md.fmi_version != "2.0" {
        c.bad(format!("fmiVersion is `{}`, not `2.0`", md.fmi_version));
    }
    if !is_guid(&md.guid) {
        c.bad(format!(
            "guid `{}` is not of the form {{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}}",
            md.guid
        ));
    }
    if md
        .description
        .as_deref()
        .is_none_or(|d| d.trim().is_empty())
    {
        c.bad("fmiModelDescription has no description".into());
    }
    if md.version.is_none() {
        c.bad("fmiModelDescription has no version".into());
    }
    if md.variable_naming_convention.as_deref() != Some("flat") {
        c.bad("variableNamingConvention must be \"flat\"".into());
    }
    let number_of_event_indicators = match md
        .number_of_event_indicators
        .as_deref()
        .map(str::trim)
        .map(str::parse::<usize>)
    {
        None => 0,
        Some(Ok(n)) => n,
        Some(Err(_)) => {
            c.bad("numberOfEventIndicators is not a non-negative integer".into());
            0
        }
    };
    let model_identifier = match &md.co_simulation {
        None => {
            c.bad("no <CoSimulation> element".into());
            String::new()
        }
        Some(cs) => cs.model_identifier.clone(),
    };
    if let Some(library_name) =
        library_name.filter(|n| model_identifier != *n || md.model_name != *n)
    {
        c.bad(format!(
            "modelName `{}` and CoSimulation modelIdentifier `{model_identifier}` must both be the library name `{library_name}` (the binary is {library_name}.so / .dll)",
            md.model_name
        ));
    }
    if let Some(me) = &md.model_exchange {
        if me.model_identifier != model_identifier {
            c.bad(
                "ModelExchange and CoSimulation must share the modelIdentifier (one binary)".into(),
            );
        }
    }

    // DefaultExperiment.
    let (mut start_time, mut stop_time, mut tolerance, mut step_size) =
        (f64::NAN, f64::NAN, f64::NAN, f64::NAN);
    match &md.default_experiment {
        None => c.bad("no <DefaultExperiment>".into()),
        Some(de) => {
            let mut get = |s: &Option<String>, what: &str| match s.as_deref().and_then(num) {
                Some(v) => v,
                None => {
                    c.bad(format!(
                        "DefaultExperiment: {what} missing or not a finite number"
                    ));
                    f64::NAN
                }
            };
            start_time = get(&de.start_time, "startTime");
            stop_time = get(&de.stop_time, "stopTime");
            tolerance = get(&de.tolerance, "tolerance");
            step_size = get(&de.step_size, "stepSize");
            let ok =
                start_time < stop_time && tolerance > 0.0 && tolerance < 1.0 && step_size > 0.0;
            if !ok {
                c.bad(format!(
                    "DefaultExperiment: need startTime < stopTime, 0 < tolerance < 1, stepSize > 0 (got {start_time}, {stop_time}, {tolerance}, {step_size})"
                ));
            }
        }
    }

    // LogCategories.
    let mut log_categories = Vec::new();
    for cat in md
        .log_categories
        .as_ref()
        .map(|l| l.categories.as_slice())
        .unwrap_or(&[])
    {
        if log_categories
            .iter()
            .any(|(n, _): &(String, String)| *n == cat.name)
        {
            c.bad(format!("LogCategories: `{}` twice", cat.name));
        }
        log_categories.push((
            cat.name.clone(),
            cat.description.clone().unwrap_or_default(),
        ));
    }
    if log_categories.is_empty() {
        c.bad("no LogCategories".into());
    }

    // UnitDefinitions and TypeDefinitions.
    let mut units: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut unit_defs = Vec::new();
    let mut type_defs = Vec::new();
    for u in md
        .unit_definitions
        .as_ref()
        .map(|u| u.units.as_slice())
        .unwrap_or(&[])
    {
        if units.contains_key(&u.name) {
            c.bad(format!("UnitDefinitions: unit `{}` twice", u.name));
        }
        match &u.base_unit {
            None => c.bad(format!(
                "UnitDefinitions: unit `{}` has no BaseUnit",
                u.name
            )),
            Some(b) => {
                for (what, e) in [
                    ("kg", &b.kg),
                    ("m", &b.m),
                    ("s", &b.s),
                    ("A", &b.a),
                    ("K", &b.k),
                    ("mol", &b.mol),
                    ("cd", &b.cd),
                    ("rad", &b.rad),
                ] {
                    if let Some(e) = e {
                        if e.trim().parse::<i32>().is_err() {
                            c.bad(format!("UnitDefinitions: unit `{}`: exponent {what}=`{e}` is not an integer", u.name));
                        }
                    }
                }
                for (what, v) in [("factor", &b.factor), ("offset", &b.offset)] {
                    if v.as_deref().is_some_and(|v| num(v).is_none()) {
                        c.bad(format!(
                            "UnitDefinitions: unit `{}`: BaseUnit {what} is not a number",
                            u.name
                        ));
                    }
                }
            }
        }
        for d in &u.display_units {
            let factor = d.factor.as_deref().map_or(Some(1.0), num);
            if !factor.is_some_and(|f| f != 0.0)
                || d.offset.as_deref().is_some_and(|o| num(o).is_none())
            {
                c.bad(format!(
                    "UnitDefinitions: display unit `{}` of `{}`: bad factor or offset",
                    d.name, u.name
                ));
            }
        }
        units.insert(
            u.name.clone(),
            u.display_units.iter().map(|d| d.name.clone()).collect(),
        );
        let base_unit = u.base_unit.as_ref().map_or_else(Vec::new, |b| {
            [
                ("kg", &b.kg),
                ("m", &b.m),
                ("s", &b.s),
                ("A", &b.a),
                ("K", &b.k),
                ("mol", &b.mol),
                ("cd", &b.cd),
                ("rad", &b.rad),
                ("factor", &b.factor),
                ("offset", &b.offset),
            ]
            .into_iter()
            .filter_map(|(k, v)| v.as_ref().map(|v| (k.to_string(), v.trim().to_string())))
            .collect()
        });
        unit_defs.push(UnitDef {
            name: u.name.clone(),
            base_unit,
            display_units: u
                .display_units
                .iter()
                .map(|d| DisplayUnitDef {
                    name: d.name.clone(),
                    factor: d.factor.clone(),
                    offset: d.offset.clone(),
                })
                .collect(),
        });
    }
    let mut types: BTreeMap<String, (Option<String>, Option<String>)> = BTreeMap::new();
    for t in md
        .type_definitions
        .as_ref()
        .map(|t| t.simple_types.as_slice())
        .unwrap_or(&[])
    {
        if let Some(r) = &t.real {
            if let Some(u) = &r.unit {
                match units.get(u) {
                    None => c.bad(format!(
                        "TypeDefinitions: `{}`: unit `{u}` is not in UnitDefinitions",
                        t.name
                    )),
                    Some(ds) => {
                        if let Some(d) = &r.display_unit {
                            if !ds.contains(d) {
                                c.bad(format!("TypeDefinitions: `{}`: displayUnit `{d}` is not a DisplayUnit of `{u}`", t.name));
                            }
                        }
                    }
                }
            }
            types.insert(t.name.clone(), (r.unit.clone(), r.display_unit.clone()));
            type_defs.push(TypeDef {
                name: t.name.clone(),
                quantity: r.quantity.clone(),
                unit: r.unit.clone(),
                display_unit: r.display_unit.clone(),
            });
        }
    }

    // The variables, one by one.
    let vars: Vec<Var> = md
        .model_variables
        .variables
        .iter()
        .enumerate()
        .map(|(i, sv)| variable(c, i + 1, sv, &units, &types))
        .collect();

    // Names and value references unique.
    let mut by_name: BTreeMap<&str, &Var> = BTreeMap::new();
    let mut by_vr: BTreeMap<u32, &Var> = BTreeMap::new();
    for v in &vars {
        if let Some(p) = by_name.insert(&v.name, v) {
            c.bad(format!(
                "variable name `{}` used twice (indices {} and {})",
                v.name, p.index, v.index
            ));
        }
        if let Some(p) = by_vr.insert(v.vr, v) {
            c.bad(format!(
                "duplicate value reference {}: `{}` and `{}` (value references are unique across all types here)",
                v.vr, p.name, v.name
            ));
        }
    }

    // Derivatives (ME): the `derivative` attributes.
    let mut states: BTreeSet<usize> = BTreeSet::new();
    for v in &vars {
        if let Some(s) = v.derivative {
            if s == 0
                || s > vars.len()
                || vars[s - 1].ty != Type::Real
                || vars[s - 1].variability != "continuous"
            {
                c.bad(format!(
                    "`{}`: derivative=\"{s}\" is not the index of a continuous Real",
                    v.name
                ));
            } else {
                states.insert(s);
                let state = &vars[s - 1];
                let expected = format!("der({})", state.name);
                if v.name != expected {
                    c.bad(format!(
                        "`{}` is the derivative of `{}`: name it `{expected}`",
                        v.name, state.name
                    ));
                }
                // The reserved layout: der(state) at 300 + the state's value reference.
                if state.vr < 100 && v.vr != 300 + state.vr {
                    c.bad(format!(
                        "`{}`: valueReference {} should be {} (300 + that of `{}`, the layout)",
                        v.name,
                        v.vr,
                        300 + state.vr,
                        state.name
                    ));
                }
                // Unit: the state's per second.
                let per_second = state.unit.as_deref().map(|u| match u {
                    "m/s" => "m/s2".to_owned(),
                    u => format!("{u}/s"),
                });
                if v.unit != per_second {
                    c.bad(format!(
                        "`{}`: unit {:?} should be {per_second:?} (the unit of `{}` per second)",
                        v.name, v.unit, state.name
                    ));
                }
                // Model Exchange integrators scale their error control by it.
                if state.nominal.is_none() {
                    c.bad(format!(
                        "state `{}` has no nominal (fmi2GetNominalsOfContinuousStates returns it)",
                        state.name
                    ));
                }
            }
        }
    }

    if states.is_empty() != md.model_exchange.is_none() {
        c.bad(
            "a <ModelExchange> element needs the state derivatives (derivative=\"...\"), and they need it"
                .into(),
        );
    }
    // Event indicators: the local Reals that are not state derivatives, in the
    // indicators' value-reference range 350-399 (a local state has one below), in XML
    // order (the order of fmi2GetEventIndicators and of FMI 3.0's <EventIndicator>
    // list); continuous, computed by the FMU.
    let event_indicators: Vec<usize> = vars
        .iter()
        .filter(|v| is_event_indicator(v))
        .map(|v| v.index)
        .collect();
    for &i in &event_indicators {
        let v = &vars[i - 1];
        if v.variability != "continuous" || v.initial.as_deref() != Some("calculated") {
            c.bad(format!(
                "event indicator `{}` must be continuous with initial=\"calculated\" (computed by the FMU)",
                v.name
            ));
        }
    }
    if event_indicators.len() != number_of_event_indicators {
        c.bad(format!(
            "numberOfEventIndicators=\"{number_of_event_indicators}\", but the XML has {} event indicators (local Reals that are not derivatives, value references 350-399)",
            event_indicators.len()
        ));
    }
    let bindings = match declared {
        Some(d) => bind::bind(c, &vars, &states, md.model_exchange.is_some(), d),
        None => Vec::new(),
    };

    // ModelStructure.
    let ms = &md.model_structure;
    let output_kinds = ["dependent", "constant", "fixed", "tunable", "discrete"];
    let is_state = |v: &Var| states.contains(&v.index);
    // Outputs and Derivatives: knowns are the inputs and the continuous states (FMI 2.0 2.2.8).
    let dyn_known = |v: &Var| v.causality == "input" || v.causality == "independent" || is_state(v);
    let outputs = unknowns(
        c,
        ms.outputs.as_ref(),
        "Outputs",
        &vars,
        &output_kinds,
        &dyn_known,
    );
    let expected: BTreeSet<usize> = vars
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    same_set(c, "Outputs", &outputs, &expected, &vars);
    let derivatives = unknowns(
        c,
        ms.derivatives.as_ref(),
        "Derivatives",
        &vars,
        &output_kinds,
        &dyn_known,
    );
    let expected: BTreeSet<usize> = vars
        .iter()
        .filter(|v| v.derivative.is_some())
        .map(|v| v.index)
        .collect();
    same_set(c, "Derivatives", &derivatives, &expected, &vars);
    // InitialUnknowns: knowns are inputs, parameters, states with initial exact.
    let init_known = |v: &Var| {
        matches!(v.causality.as_str(), "input" | "parameter" | "independent")
            || (is_state(v) && v.initial.as_deref() == Some("exact"))
    };
    let initial_unknowns = unknowns(
        c,
        ms.initial_unknowns.as_ref(),
        "InitialUnknowns",
        &vars,
        &["dependent", "constant"],
        &init_known,
    );
    let approx_calc = |v: &Var| matches!(v.initial.as_deref(), Some("approx" | "calculated"));
    let mut expected: BTreeSet<usize> = vars
        .iter()
        .filter(|v| {
            (v.causality == "output" && approx_calc(v)) || v.causality == "calculatedParameter"
        })
        .map(|v| v.index)
        .collect();
    for v in vars.iter().filter(|v| v.derivative.is_some()) {
        let s = &vars[v.derivative.unwrap_or(1) - 1];
        for w in [s, v] {
            if approx_calc(w) {
                expected.insert(w.index);
            }
        }
    }
    same_set(c, "InitialUnknowns", &initial_unknowns, &expected, &vars);

    if ctx.problems.is_empty() {
        Ok(Checked {
            fmi_version: md.fmi_version.clone(),
            guid: md.guid.clone(),
            model_name: md.model_name.clone(),
            description: md.description.clone().unwrap_or_default(),
            version: md.version.clone().unwrap_or_default(),
            author: md.author.clone(),
            copyright: md.copyright.clone(),
            license: md.license.clone(),
            generation_tool: md.generation_tool.clone(),
            can_interpolate_inputs: md
                .co_simulation
                .as_ref()
                .and_then(|c| c.can_interpolate_inputs.as_deref())
                == Some("true"),
            model_identifier,
            start_time,
            stop_time,
            tolerance,
            step_size,
            log_categories,
            units: unit_defs,
            types: type_defs,
            vars,
            bindings,
            outputs,
            derivatives,
            initial_unknowns,
            event_indicators,
        })
    } else {
        Err(ctx.problems)
    }
}
