//! The integrator's step limit (500,000 step attempts per fmi2DoStep, the
//! default of `rodas::solver::SolverOptions`) reached for real through the
//! cdylib: a chattering pilot (cy = 5 N s/m, the precompression set by the
//! screw at its default, DCV shut: about 54,000 step attempts per second of
//! simulated time; at cy = 10 N s/m the valve with the presliding friction is
//! stable) asked for one 30 s communication step. The step must end with fmi2Discard, a
//! message naming the limit, fmi2LastSuccessfulTime where the integrator
//! stopped, and the instance at that last accepted step: the library run of
//! the same valve stops at the same time in the same state, bit for bit,
//! after exactly 500,000 attempts (counted, not timed).
use crate::support::*;
use fmi2_layer::types::*;
use valve::fmu::md;
use valve::model::{Inputs, Params, N_OUTPUT_STATES};
use valve::simulator::ValveSim;

const CY: f64 = 5.0;
const H: f64 = 30.0;
const LIMIT: u64 = 500_000;

/// "stopped at t = <number> s" in `msg`.
fn stopped_at(msg: &str) -> f64 {
    let key = "more than 500000 steps in one call, stopped at t = ";
    let at = msg
        .find(key)
        .unwrap_or_else(|| panic!("no limit in {msg:?}"))
        + key.len();
    let rest = &msg[at..];
    let end = rest.find(' ').unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|e| panic!("{e}: {rest:?}"))
}

#[test]
fn the_step_limit_ends_a_step_with_discard_at_the_last_accepted_step() {
    let api = api();
    let host = Host::new();
    let c = host.instantiate(&api, "limit", false);
    assert!(!c.is_null());
    let cat = c"logStatusDiscard".as_ptr();
    let (vr_u, u) = ([md::VR_av, md::VR_Qp, md::VR_Pt], [0.0, 5e-4, 0.0]);
    let mut good: fmi2FMUstate = std::ptr::null_mut();
    let (mut status, mut last) = (OK, f64::NAN);
    let (before, after);
    unsafe {
        assert_eq!((api.fmi2SetDebugLogging)(c, fmi2True, 1, &cat), OK);
        assert_eq!((api.fmi2SetupExperiment)(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        // The chattering pilot has no stable set point: set by the screw.
        assert_eq!(
            (api.fmi2SetBoolean)(c, &md::VR_set_by_screw, 1, &fmi2True),
            OK
        );
        assert_eq!((api.fmi2SetReal)(c, &md::VR_cy, 1, &CY), OK);
        // the set pressure's solve refuses the unstable steady state: the screw sets yo
        assert_eq!(
            (api.fmi2SetBoolean)(c, &md::VR_set_by_screw, 1, &fmi2True),
            OK
        );
        assert_eq!((api.fmi2SetReal)(c, vr_u.as_ptr(), 3, u.as_ptr()), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(c), OK);
        assert_eq!((api.fmi2GetFMUstate)(c, &mut good), OK);
        before = outputs(&api, c).unwrap();
        assert_eq!((api.fmi2DoStep)(c, 0.0, H, fmi2True), DISCARD);
        assert_eq!(
            (api.fmi2GetStatus)(c, fmi2StatusKind::fmi2DoStepStatus, &mut status),
            OK
        );
        assert_eq!(status, DISCARD);
        assert_eq!(
            (api.fmi2GetRealStatus)(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut last),
            OK
        );
        after = outputs(&api, c).unwrap();
    }
    let log = host.take();
    let msg = log
        .iter()
        .find(|r| r.status == DISCARD as i32)
        .map(|r| r.message.clone())
        .unwrap_or_else(|| panic!("no fmi2Discard logged: {log:?}"));
    println!("{msg}");
    assert!(msg.contains("fmi2DoStep") && msg.contains("integration failed"));
    assert!(msg.contains("fmi2LastSuccessfulTime"), "{msg}");
    let t_stop = stopped_at(&msg);
    assert!(last > 0.0 && last < H, "fmi2LastSuccessfulTime {last}");
    // The message prints the time with Rust's shortest round-trip format.
    assert_eq!(t_stop.to_bits(), last.to_bits(), "{msg}");
    assert!(after.iter().all(|x| x.is_finite()), "{after:?}");
    assert_ne!(before, after, "the failed step made no progress");

    // The library, the same valve and inputs, one advance_to(30 s).
    let p = Params::from_named(&[("cy", CY)]).unwrap();
    let inputs = Inputs {
        av: 0.0,
        Qp: 5e-4,
        Pt: 0.0,
    };
    let mut sim = ValveSim::new(p, inputs, 0.0, 1e-6).unwrap();
    let err = sim.advance_to(H).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("more than 500000 steps in one call"),
        "{err}"
    );
    let st = sim.stats();
    assert_eq!(st.steps + st.rejected, LIMIT, "{st:?}");
    assert_eq!(sim.t().to_bits(), last.to_bits());
    let lib: Vec<f64> = sim
        .state()
        .iter()
        .take(N_OUTPUT_STATES)
        .copied()
        .chain(sim.outputs().to_array())
        .collect();
    assert_eq!(lib.len(), after.len());
    for (i, (a, b)) in after.iter().zip(&lib).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "output {i}: FMU {a}, library {b}");
    }

    // What the standard allows next: restore the saved state and step normally.
    unsafe {
        assert_eq!((api.fmi2SetFMUstate)(c, good), OK);
        assert_eq!(outputs(&api, c).unwrap(), before);
        assert_eq!((api.fmi2DoStep)(c, 0.0, 1e-3, fmi2True), OK);
        assert_eq!((api.fmi2FreeFMUstate)(c, &mut good), OK);
        (api.fmi2FreeInstance)(c);
    }
}
