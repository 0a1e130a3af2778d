//! What the C-API tests share: the valve's 44 C functions, generated here by
//! `export_fmi2!(@unexported valve::fmu::Valve)` (the same shims the cdylib
//! exports, callable without dlopen), driven as an importer does with the
//! capturing C logger of `fmi2_test_host`.

pub use fmi2_layer::types::*;
pub use fmi2_test_host::Host;
pub use valve::fmu::md;

fmi2_layer::export_fmi2!(@unexported valve::fmu::Valve);

pub const OK: fmi2Status = fmi2Status::fmi2OK;
pub const ERROR: fmi2Status = fmi2Status::fmi2Error;
pub const NX: usize = valve::model::N_STATES;

/// The library's value references: states `P` ... `vy`, their derivatives
/// `der(P)` ... `der(vy)`, inputs `[av, Qp, Pt]`, flows (`model::Outputs` order).
pub use valve::fmu::me::{
    DERIVATIVE_VRS as DERS, FLOW_VRS as FLOWS, INPUT_VRS as INPUTS, STATE_VRS as STATES,
};

pub fn instantiate(host: &Host, ty: fmi2Type) -> fmi2Component {
    host.instantiate_with(fmi2Instantiate, ty, md::GUID, "me-test", false)
}

pub fn logged(host: &Host, status: i32, needle: &str) -> bool {
    host.take()
        .iter()
        .any(|r| r.status == status && r.message.contains(needle))
}

pub fn set(c: fmi2Component, vr: u32, v: f64) -> fmi2Status {
    unsafe { fmi2SetReal(c, &vr, 1, &v) }
}

pub fn get(c: fmi2Component, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut v) }, OK, "get vr {vr}");
    v
}

/// The bits of every Real variable (fmi2GetReal one by one, in the
/// description's order).
pub fn all_reals(c: fmi2Component) -> Vec<u64> {
    md::VARIABLES
        .iter()
        .filter(|v| v.ty == fmi_md::vars::VarType::Real)
        .map(|v| get(c, v.vr).to_bits())
        .collect()
}

pub fn derivatives(c: fmi2Component) -> [f64; NX] {
    let mut d = [f64::NAN; NX];
    assert_eq!(unsafe { fmi2GetDerivatives(c, d.as_mut_ptr(), NX) }, OK);
    d
}

pub fn states(c: fmi2Component) -> [f64; NX] {
    let mut x = [f64::NAN; NX];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(c, x.as_mut_ptr(), NX) },
        OK
    );
    x
}

pub fn set_states(c: fmi2Component, x: &[f64; NX]) -> fmi2Status {
    unsafe { fmi2SetContinuousStates(c, x.as_ptr(), NX) }
}

pub fn nominals(c: fmi2Component) -> [f64; NX] {
    let mut n = [f64::NAN; NX];
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(c, n.as_mut_ptr(), NX) },
        OK
    );
    n
}

/// `dv_unknown` for `unknowns` along `dv_known` of `knowns`.
pub fn dd(c: fmi2Component, unknowns: &[u32], knowns: &[u32], dv: &[f64]) -> Vec<f64> {
    let mut out = vec![f64::NAN; unknowns.len()];
    let st = unsafe {
        fmi2GetDirectionalDerivative(
            c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            dv.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(st, OK, "fmi2GetDirectionalDerivative");
    out
}

/// A Model Exchange instance with `reals` set before initialisation, through
/// initialisation and the (empty) event iteration into ContinuousTimeMode.
pub fn me_running(host: &Host, reals: &[(u32, f64)], steady_init: bool) -> fmi2Component {
    let c = instantiate(host, fmi2Type::fmi2ModelExchange);
    assert!(!c.is_null(), "{:?}", host.take());
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0),
            OK
        );
        for &(vr, v) in reals {
            assert_eq!(set(c, vr, v), OK);
        }
        let b = i32::from(steady_init);
        assert_eq!(fmi2SetBoolean(c, &md::VR_steady_init, 1, &b), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        let mut ev = fmi2EventInfo::default();
        assert_eq!(fmi2NewDiscreteStates(c, &mut ev), OK);
        assert_eq!(ev.newDiscreteStatesNeeded, fmi2False);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
    }
    c
}

/// The open, steady valve of the linearisation: DCV closed, relieving the
/// default pump flow at its equilibrium (steady_init).
pub fn open_steady(host: &Host) -> fmi2Component {
    me_running(host, &[], true)
}
