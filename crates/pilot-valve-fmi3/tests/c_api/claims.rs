//! The FMI 2.0 edition's guarantees on the FMI 3.0 binary, where docs/GUARANTEES.md
//! says they hold for both:
//! - the integrator's step limit (500,000 attempts per call) reached for real
//!   (a chattering pilot, cy = 5 N s/m set by the screw, DCV shut, one 30 s step): fmi3Discard
//!   with a message naming the limit, and the FMI 3.0 rule that a discarded
//!   step leaves the FMU where the step started (lastSuccessfulTime = t, every
//!   variable bit for bit as before the call), after which a normal step runs;
//! - a rejected fmi3SetFloat64 leaves the value that was set (and every other
//!   Float64) exactly as it was, for inputs, the tunable `p_set`, the calculated `yo` and a fixed
//!   parameter, in Initialization Mode and Step Mode (Co-Simulation) and in
//!   Initialization, Event and Continuous-Time Mode (Model Exchange);
//! - no global mutable state in the binary (`tests/common/global_state.rs`).

use crate::support::*;

#[path = "../../../../tests/common/global_state.rs"]
mod global_state;

/// No global mutable state in the FMI 3.0 binary either (docs/GUARANTEES.md, instances independent).
#[test]
#[cfg_attr(
    windows,
    ignore = "runs binutils' objdump on an ELF; the Windows DLL is built from the same code"
)]
fn the_cdylib_has_no_writable_static_of_ours() {
    let found = global_state::writable_symbols_of_ours(&cdylib());
    assert!(found.is_empty(), "mutable statics: {found:#?}");
}

fn bits(c: fmi3Instance) -> Vec<u64> {
    get_all(c, &reals()).iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_step_limit_discards_and_rolls_back_to_the_step_start() {
    let host = Host::new();
    let c = instantiate_cs(&host, "limit", None);
    assert!(!c.is_null(), "{:?}", host.take());
    enter_init(c, 1e-6, None);
    assert_eq!(set(c, md::VR_cy, 5.0), OK);
    // the set pressure's solve refuses the unstable steady state: the screw sets yo
    let on = fmi3True;
    assert_eq!(
        unsafe { (api().fmi3SetBoolean)(c, &md::VR_set_by_screw, 1, &on, 1) },
        OK
    );
    assert_eq!(set_all(c, &INPUTS, &[0.0, 5e-4, 0.0]), OK);
    exit_init(c);
    assert_eq!(step(c, 0.0, 1e-3).0, OK);
    let before = bits(c);
    host.take();
    let (s, early, last) = step(c, 1e-3, 30.0);
    let log = host.take();
    let msg = log
        .iter()
        .map(|r| r.message.clone())
        .collect::<Vec<_>>()
        .join(" | ");
    println!("{msg}");
    assert_eq!((s, early), (DISCARD, false), "{msg}");
    assert!(msg.contains("more than 500000 steps in one call"), "{msg}");
    assert_eq!(last, 1e-3, "lastSuccessfulTime");
    assert_eq!(bits(c), before, "the discarded step changed the FMU");
    assert_eq!(step(c, 1e-3, 1e-3).0, OK, "{:?}", host.take());
    unsafe { (api().fmi3FreeInstance)(c) };
}

/// `vr = ok` accepted and read back, then each `bad` refused with a message,
/// everything read back bit for bit.
fn holds(host: &Host, c: fmi3Instance, mode: &str, vr: u32, ok: f64, bad: &[f64]) {
    let name = md::variable(vr).unwrap().name;
    assert_eq!(
        set(c, vr, ok),
        OK,
        "{mode}: {name} = {ok}: {:?}",
        host.take()
    );
    assert_eq!(get(c, vr).to_bits(), ok.to_bits(), "{mode}: {name}");
    host.take();
    let before = bits(c);
    for &x in bad {
        assert_eq!(set(c, vr, x), ERROR, "{mode}: {name} = {x} accepted");
        assert!(
            host.logged(ERROR, "fmi3SetFloat64"),
            "{mode}: {name} = {x}: no message"
        );
        assert_eq!(
            get(c, vr).to_bits(),
            ok.to_bits(),
            "{mode}: {name} = {x} stored"
        );
        assert_eq!(bits(c), before, "{mode}: {name} = {x} changed a value");
    }
}

/// Which kinds a mode lets the master set.
#[derive(Clone, Copy, PartialEq)]
enum Settable {
    /// Inputs and every parameter (Initialization Mode).
    All,
    /// Inputs and the tunable `p_set` (CS Step Mode, ME Event Mode).
    Tunable,
    /// Inputs only (ME Continuous-Time Mode).
    Inputs,
}

/// Every value of `vr` refused with a message; nothing changes.
fn refused(host: &Host, c: fmi3Instance, mode: &str, vr: u32, tries: &[f64]) {
    host.take();
    let before = bits(c);
    for &x in tries {
        assert_eq!(set(c, vr, x), ERROR, "{mode}: vr {vr} = {x} accepted");
        assert!(host.logged(ERROR, "fmi3SetFloat64"), "{mode}: no message");
    }
    assert_eq!(bits(c), before, "{mode}: a refused set changed a value");
}

fn check_mode(host: &Host, c: fmi3Instance, mode: &str, settable: Settable) {
    let h = |vr: u32, ok: f64, bad: &[f64]| holds(host, c, mode, vr, ok, bad);
    h(md::VR_av, 1.5e-5, &[-1e-9, f64::NAN, f64::INFINITY]);
    h(md::VR_Qp, 4e-4, &[f64::NAN, f64::NEG_INFINITY]);
    h(md::VR_Pt, 2e4, &[f64::NAN, f64::INFINITY]);
    // yo is calculated from the set pressure: never set.
    refused(host, c, mode, md::VR_yo, &[get(c, md::VR_yo), 2.9e-3]);
    if settable == Settable::Inputs {
        refused(host, c, mode, md::VR_p_set, &[get(c, md::VR_p_set), 120e5]);
    } else {
        h(md::VR_p_set, 120e5, &[-1e5, 700e5, f64::NAN]);
    }
    if settable == Settable::All {
        h(md::VR_rho, 880.0, &[0.0, -1.0, f64::NAN]);
        h(md::VR_Cds, 0.7, &[1.01, 0.0]);
    } else {
        refused(host, c, mode, md::VR_rho, &[get(c, md::VR_rho), 880.0]);
    }
    refused(host, c, mode, md::VR_P, &[1e6]);
    host.take();
    let before = bits(c);
    let (vr, v) = ([md::VR_Pt, md::VR_av, md::VR_Qp], [3e3, 1e-5, f64::NAN]);
    assert_eq!(
        set_all(c, &vr, &v),
        ERROR,
        "{mode}: multi-value set accepted"
    );
    assert_eq!(
        bits(c),
        before,
        "{mode}: a multi-value set was partly applied"
    );
}

#[test]
fn a_rejected_set_leaves_the_value_that_was_set() {
    let host = Host::new();
    let c = instantiate_cs(&host, "set", None);
    assert!(!c.is_null(), "{:?}", host.take());
    enter_init(c, 1e-6, None);
    check_mode(&host, c, "CS initialization mode", Settable::All);
    exit_init(c);
    assert_eq!(step(c, 0.0, 1e-3).0, OK);
    check_mode(&host, c, "CS step mode", Settable::Tunable);
    assert_eq!(step(c, 1e-3, 1e-3).0, OK);
    unsafe { (api().fmi3FreeInstance)(c) };
}

#[test]
fn a_rejected_set_leaves_the_value_that_was_set_in_model_exchange() {
    let host = Host::new();
    let c = instantiate_me(&host, "set-me");
    assert!(!c.is_null(), "{:?}", host.take());
    enter_init(c, 1e-6, None);
    check_mode(&host, c, "ME initialization mode", Settable::All);
    exit_init(c);
    check_mode(&host, c, "ME event mode", Settable::Tunable);
    let mut b = [fmi3True; 5];
    let mut t = f64::NAN;
    unsafe {
        let s = (api().fmi3UpdateDiscreteStates)(
            c, &mut b[0], &mut b[1], &mut b[2], &mut b[3], &mut b[4], &mut t,
        );
        assert_eq!(s, OK);
        assert_eq!((api().fmi3EnterContinuousTimeMode)(c), OK);
    }
    check_mode(&host, c, "ME continuous-time mode", Settable::Inputs);
    refused(&host, c, "ME continuous-time mode", DERS[0], &[1.0]);
    unsafe { (api().fmi3FreeInstance)(c) };
}
