//! The hand-kept table against modelDescription.xml, and the validation policy.
use super::*;
use crate::params::PUMP_PARAM_SPECS;

const XML: &str = include_str!("../../modelDescription.xml");

/// `name="value"` of attribute `attr` in `tag` (the text of one element's start tag).
fn attr<'a>(tag: &'a str, attr: &str) -> Option<&'a str> {
    let key = format!(" {attr}=\"");
    let i = tag.find(&key)? + key.len();
    Some(&tag[i..i + tag[i..].find('"')?])
}

/// (ScalarVariable start tag, its Real element start tag), in document order.
fn scalar_variables() -> Vec<(&'static str, &'static str)> {
    let body = &XML[XML.find("<ModelVariables>").unwrap()..XML.find("</ModelVariables>").unwrap()];
    body.split("<ScalarVariable")
        .skip(1)
        .map(|s| {
            let sv = &s[..s.find('>').unwrap()];
            let r = &s[s.find("<Real").unwrap()..];
            (sv, &r[..r.find("/>").unwrap()])
        })
        .collect()
}

#[test]
fn table_matches_model_description() {
    assert_eq!(attr(XML, "guid"), Some(GUID));
    assert_eq!(attr(XML, "modelIdentifier"), Some(MODEL_IDENTIFIER));
    assert_eq!(attr(XML, "tolerance"), Some("1e-6"));
    let svs = scalar_variables();
    assert_eq!(svs.len(), VARIABLES.len());
    for ((sv, real), v) in svs.iter().zip(VARIABLES.iter()) {
        assert_eq!(attr(sv, "name"), Some(v.name));
        assert_eq!(
            attr(sv, "valueReference"),
            Some(v.vr.to_string().as_str()),
            "{}",
            v.name
        );
        let (causality, variability) = match v.kind {
            Kind::Output => ("output", "continuous"),
            Kind::Input => ("input", "continuous"),
            Kind::Parameter => ("parameter", "fixed"),
        };
        assert_eq!(attr(sv, "causality"), Some(causality), "{}", v.name);
        assert_eq!(attr(sv, "variability"), Some(variability), "{}", v.name);
        let start = attr(real, "start").map(|s| s.parse::<f64>().unwrap());
        assert_eq!(start, v.start, "{}", v.name);
    }
    // The parameters: docs/PUMP.md order, defaults, units and descriptions of PUMP_PARAM_SPECS.
    let params: Vec<_> = svs
        .iter()
        .filter(|(sv, _)| attr(sv, "causality") == Some("parameter"))
        .collect();
    assert_eq!(params.len(), PUMP_PARAM_SPECS.len());
    for (i, ((sv, real), s)) in params.iter().zip(PUMP_PARAM_SPECS).enumerate() {
        assert_eq!(attr(sv, "name"), Some(s.name));
        assert_eq!(
            attr(sv, "valueReference"),
            Some((VR_PARAM0 + i as u32).to_string().as_str())
        );
        assert_eq!(attr(sv, "description"), Some(s.description), "{}", s.name);
        assert_eq!(attr(real, "unit"), Some(s.unit), "{}", s.name);
        assert_eq!(
            attr(real, "start").unwrap().parse::<f64>().unwrap(),
            s.default
        );
    }
    // Inputs: the start values are PumpInputs::default().
    let u = PumpInputs::default();
    assert_eq!(variable(VR_n).unwrap().start, Some(u.n));
    assert_eq!(variable(VR_P).unwrap().start, Some(u.P));
    assert_eq!(variable(VR_Pt).unwrap().start, Some(u.Pt));
}

fn initialised() -> Pump {
    let mut m = Pump::new();
    m.setup_experiment(None, 0.0, Some(1.5)).unwrap();
    m.enter_initialization().unwrap();
    m.exit_initialization().unwrap();
    m
}

#[test]
fn non_finite_values_are_errors_naming_the_variable() {
    let mut m = Pump::new();
    for (vr, name) in [(VR_n, "`n`"), (VR_P, "`P`"), (200, "`Dp`")] {
        let e = m.set_real(vr, f64::NAN, Phase::Instantiated).unwrap_err();
        assert_eq!(e.severity, fmi2_layer::Severity::Error);
        assert!(e.message.contains(name), "{}", e.message);
    }
    let e = m.set_real(VR_n, -1.0, Phase::Instantiated).unwrap_err();
    assert!(e.message.contains("n"), "{}", e.message);
    let e = m.set_real(202, 0.0, Phase::Instantiated).unwrap_err();
    assert!(e.message.contains("Vh"), "{}", e.message);
    assert_eq!(m.get_real(202).unwrap(), 5e-4, "rejected value not stored");
    assert!(m.set_real(VR_Q, 1.0, Phase::Instantiated).is_err());
    assert!(m.get_real(999).is_err());
    assert!(m.get_integer(0).is_err());
}

#[test]
fn parameters_are_fixed_after_initialisation() {
    let mut m = Pump::new();
    m.set_real(206, 0.1, Phase::Instantiated).unwrap();
    m.set_real(205, 2e8, Phase::Initialization).unwrap();
    m.exit_initialization().unwrap();
    let e = m.set_real(206, 0.2, Phase::Running).unwrap_err();
    assert!(
        e.message.contains("t_ramp") && e.message.contains("fixed"),
        "{}",
        e.message
    );
    assert_eq!(m.get_real(206).unwrap(), 0.1);
    assert_eq!(m.sim().unwrap().params().values().Rh, 2e8);
    // inputs stay settable
    m.set_real(VR_P, 1e6, Phase::Running).unwrap();
    assert_eq!(m.get_real(VR_P).unwrap(), 1e6);
}

#[test]
fn rest_start_and_steady_delivery() {
    let mut m = Pump::new();
    m.set_real(VR_Pt, 2e5, Phase::Instantiated).unwrap();
    assert_eq!(m.get_real(VR_Ph).unwrap(), 2e5, "rest Ph = Pt before init");
    let mut m = initialised();
    assert_eq!(m.get_real(VR_Q).unwrap(), 0.0);
    assert_eq!(m.get_real(VR_n_eff).unwrap(), 0.0, "ramp starts at 0");
    // Against a fixed pressure of 100 bar, after the ramp and the hose transient (slowest
    // decay rate of the hose mode (Rh/Lh + kleak Bh/Vh)/2 = 4.6 /s, e^-27 at 6 s): Q = Qpump =
    // Dp n - kleak (Ph - Pt), Ph = P + Rh Q.
    m.set_real(VR_P, 1e7, Phase::Running).unwrap();
    let h = 1e-3;
    for k in 0..6000 {
        m.do_step(k as f64 * h, h).unwrap();
    }
    assert!((m.time() - 6.0).abs() < 1e-12);
    let p = PumpParams::default();
    let v = p.values();
    let n = crate::model::N_1500_RPM;
    // Q = Dp n - kleak (P + Rh Q)  =>  Q = (Dp n - kleak P) / (1 + kleak Rh)
    let q = (v.Dp * n - v.kleak * 1e7) / (1.0 + v.kleak * v.Rh);
    let (Q, Ph) = (m.get_real(VR_Q).unwrap(), m.get_real(VR_Ph).unwrap());
    assert!((Q - q).abs() < 1e-6 * q, "Q {Q} vs {q}");
    assert!((Ph - (1e7 + v.Rh * q)).abs() < 1e-4 * 1e7, "Ph {Ph}");
    assert!((m.get_real(VR_Qpump).unwrap() - q).abs() < 1e-6 * q);
    assert_eq!(m.get_real(VR_n_eff).unwrap(), n);
}

#[test]
fn fmu_state_round_trip_through_the_layer_format() {
    use fmi2_layer::fmu_state::{decode, encode, Snapshot};
    use fmi2_layer::state::ModelState;
    let mut m = initialised();
    for k in 0..100 {
        m.do_step(k as f64 * 1e-4, 1e-4).unwrap();
    }
    let snap = Snapshot {
        state: ModelState::StepComplete,
        stop_time: Some(1.5),
        model: m.clone(),
    };
    let bytes = encode(&snap).unwrap();
    for k in 100..200 {
        m.do_step(k as f64 * 1e-4, 1e-4).unwrap();
    }
    let mut r = decode::<Pump>(&bytes).unwrap().model;
    assert_eq!(r.time(), 100.0 * 1e-4);
    for k in 100..200 {
        r.do_step(k as f64 * 1e-4, 1e-4).unwrap();
    }
    assert_eq!(r.get_real(VR_Q).unwrap(), m.get_real(VR_Q).unwrap());
    assert_eq!(r.get_real(VR_Ph).unwrap(), m.get_real(VR_Ph).unwrap());
    // a corrupted byte is rejected by the layer (checksum)
    let mut bad = bytes.clone();
    let n = bad.len();
    bad[n / 2] ^= 1;
    assert!(decode::<Pump>(&bad).is_err());
}
