//! A rejected fmi2SetReal leaves the value that was to be set exactly as it
//! was (read back with fmi2GetReal, bit for bit), and every other Real too:
//! for a fixed parameter, the tunable `p_set`, the calculated `yo` and each input, in every mode
//! where it can be set (Co-Simulation: instantiated, initialization, step
//! complete; Model Exchange: instantiated, initialization, event, continuous
//! time), for NaN, infinities and values outside the variable's range; a
//! fixed parameter after initialisation even with a valid value; outputs and
//! derivatives never; and multi-value sets atomically.

use crate::support::*;

const BAD_ANY: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

/// Where fmi2GetReal is legal (not in the instantiated state, FMI 2.0
/// table 4.2.4), reads every Real; else nothing.
fn snapshot(c: fmi2Component, readable: bool) -> Vec<u64> {
    if readable {
        all_reals(c)
    } else {
        Vec::new()
    }
}

/// What a mode's checks expect to read back later: (vr, value).
type Expect = Vec<(u32, f64)>;

/// Sets `vr = ok` (must succeed, read back exactly), then every `bad` value
/// (must be fmi2Error with a message): the value read back stays `ok`, and
/// every other Real stays as it was. Unreadable modes: checked later, from
/// `expect`.
#[allow(clippy::too_many_arguments)]
fn holds(
    host: &Host,
    c: fmi2Component,
    mode: &str,
    readable: bool,
    expect: &mut Expect,
    vr: u32,
    ok: f64,
    bad: &[f64],
) {
    let name = md::variable(vr).unwrap().name;
    assert_eq!(
        set(c, vr, ok),
        OK,
        "{mode}: {name} = {ok}: {:?}",
        host.take()
    );
    if readable {
        assert_eq!(
            get(c, vr).to_bits(),
            ok.to_bits(),
            "{mode}: {name} read back"
        );
    }
    host.take();
    let before = snapshot(c, readable);
    for &x in bad {
        assert_eq!(set(c, vr, x), ERROR, "{mode}: {name} = {x} accepted");
        assert!(
            logged(host, ERROR as i32, "fmi2SetReal"),
            "{mode}: {name} = {x}: no message"
        );
        if readable {
            assert_eq!(
                get(c, vr).to_bits(),
                ok.to_bits(),
                "{mode}: {name} = {x} changed the stored value to {}",
                get(c, vr)
            );
        }
        assert_eq!(
            snapshot(c, readable),
            before,
            "{mode}: {name} = {x} changed another value"
        );
    }
    expect.retain(|e| e.0 != vr);
    expect.push((vr, ok));
}

/// The values a mode's checks left, read back exactly.
fn read_back(c: fmi2Component, mode: &str, expect: &Expect) {
    for &(vr, v) in expect {
        let name = md::variable(vr).unwrap().name;
        assert_eq!(
            get(c, vr).to_bits(),
            v.to_bits(),
            "after {mode}: {name} = {}",
            get(c, vr)
        );
    }
}

/// `vr` cannot be set in this mode at all: any value is an error, nothing changes.
fn refused(host: &Host, c: fmi2Component, mode: &str, readable: bool, vr: u32, tries: &[f64]) {
    let name = md::variable(vr).unwrap().name;
    host.take();
    let before = snapshot(c, readable);
    for &x in tries {
        assert_eq!(set(c, vr, x), ERROR, "{mode}: {name} = {x} accepted");
        assert!(
            logged(host, ERROR as i32, "fmi2SetReal"),
            "{mode}: {name}: no message"
        );
        assert_eq!(
            snapshot(c, readable),
            before,
            "{mode}: {name} = {x} changed a value"
        );
    }
}

/// A set of several values with one bad one: all or nothing.
fn atomic(host: &Host, c: fmi2Component, mode: &str, readable: bool, with_yo: bool) {
    host.take();
    let before = snapshot(c, readable);
    let (vr, v) = if with_yo {
        (
            &[md::VR_p_set, md::VR_av, md::VR_Pt, md::VR_Qp][..],
            &[120e5, 1e-5, 1e4, f64::NAN][..],
        )
    } else {
        (
            &[md::VR_av, md::VR_Pt, md::VR_Qp][..],
            &[1e-5, 1e4, f64::NAN][..],
        )
    };
    let st = unsafe { fmi2SetReal(c, vr.as_ptr(), vr.len(), v.as_ptr()) };
    assert_eq!(st, ERROR, "{mode}: multi-value set with a NaN accepted");
    assert!(logged(host, ERROR as i32, "fmi2SetReal"), "{mode}");
    assert_eq!(
        snapshot(c, readable),
        before,
        "{mode}: a multi-value set was partly applied"
    );
}

/// Which kinds a mode lets the master set.
#[derive(Clone, Copy, PartialEq)]
enum Settable {
    /// Inputs and every parameter (before initialisation ends).
    All,
    /// Inputs and the tunable `p_set` (CS step mode, ME event mode).
    Tunable,
    /// Inputs only (ME continuous-time mode).
    Inputs,
}

/// The checks of one mode.
fn check_mode(
    host: &Host,
    c: fmi2Component,
    mode: &str,
    readable: bool,
    settable: Settable,
) -> Expect {
    let mut e = Expect::new();
    let mut h = |vr: u32, ok: f64, bad: &[f64]| holds(host, c, mode, readable, &mut e, vr, ok, bad);
    // Inputs: av >= 0, the others finite.
    h(md::VR_av, 1.5e-5, &[-1e-9, -1.0, f64::NAN, f64::INFINITY]);
    h(md::VR_Qp, 4e-4, &BAD_ANY);
    h(md::VR_Pt, 2e4, &BAD_ANY);
    // The tunable set pressure: in (0, 630 bar]; yo is calculated from it, never set.
    let yo = if readable { get(c, md::VR_yo) } else { 2.5e-3 };
    refused(host, c, mode, readable, md::VR_yo, &[yo, 2.9e-3]);
    if settable == Settable::Inputs {
        let p_set = get(c, md::VR_p_set);
        refused(host, c, mode, readable, md::VR_p_set, &[p_set, 120e5]);
    } else {
        h(
            md::VR_p_set,
            120e5,
            &[-1e5, 0.0, 700e5, f64::NAN, f64::INFINITY],
        );
    }
    // Fixed parameters: each with its own range rule.
    if settable == Settable::All {
        h(md::VR_rho, 880.0, &[0.0, -870.0, f64::NAN]);
        h(md::VR_Cds, 0.7, &[0.0, 1.01, f64::NAN]);
        h(md::VR_xoo, 1e-2, &[-1e-9, f64::INFINITY]);
        h(
            md::VR_alpha,
            0.8,
            &[0.0, std::f64::consts::FRAC_PI_2, f64::NAN],
        );
    } else {
        let rho = get(c, md::VR_rho);
        refused(host, c, mode, readable, md::VR_rho, &[rho, 880.0, f64::NAN]);
    }
    // Outputs and derivatives are never set.
    refused(host, c, mode, readable, md::VR_P, &[1e6]);
    refused(host, c, mode, readable, md::VR_Qrv, &[1e-4]);
    atomic(host, c, mode, readable, settable != Settable::Inputs);
    e
}

#[test]
fn co_simulation_every_mode() {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2CoSimulation);
    assert!(!c.is_null());
    let e = check_mode(&host, c, "CS instantiated", false, Settable::All);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
    }
    read_back(c, "CS instantiated", &e);
    check_mode(&host, c, "CS initialization mode", true, Settable::All);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK);
    }
    check_mode(&host, c, "CS step complete", true, Settable::Tunable);
    // Still running, from the values that were accepted.
    assert_eq!(unsafe { fmi2DoStep(c, 1e-3, 1e-3, fmi2True) }, OK);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn model_exchange_every_mode() {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2ModelExchange);
    assert!(!c.is_null());
    let e = check_mode(&host, c, "ME instantiated", false, Settable::All);
    let mut ev = fmi2EventInfo::default();
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        read_back(c, "ME instantiated", &e);
        check_mode(&host, c, "ME initialization mode", true, Settable::All);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        check_mode(&host, c, "ME event mode", true, Settable::Tunable);
        assert_eq!(fmi2NewDiscreteStates(c, &mut ev), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
    }
    check_mode(&host, c, "ME continuous time mode", true, Settable::Inputs);
    refused(&host, c, "ME continuous time mode", true, DERS[0], &[1.0]);
    unsafe { fmi2FreeInstance(c) };
}
