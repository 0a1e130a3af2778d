//! A multi-value fmi2SetReal of inputs during a Co-Simulation run (which the
//! valve takes at once) is the same as setting the values one at a time: the
//! same run bit for bit, with input slopes in force on the inputs not set, and
//! the same refusal (the value named, nothing changed) for a bad value.

use crate::support::*;

/// Each Real's bits after every step of S1 to 0.4 s at 1 ms steps, the inputs
/// set by `set_inputs(c, [av, Qp, Pt], k)`; from step 100 `Pt` rises at 1 bar/s
/// (fmi2SetRealInputDerivatives) and only `av` and `Qp` are set from then on,
/// every 50th step after a slope given to `av`.
fn run(set_inputs: impl Fn(fmi2Component, &[u32], &[f64])) -> Vec<Vec<u64>> {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2CoSimulation);
    assert!(!c.is_null());
    let h = 1e-3;
    let mut out = Vec::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        for k in 0..400 {
            let u = valve::scenario::s1_inputs(k as f64 * h);
            if k < 100 {
                set_inputs(c, &INPUTS, &[u.av, u.Qp, u.Pt]);
            } else {
                if k == 100 {
                    let order = 1;
                    assert_eq!(
                        fmi2SetRealInputDerivatives(c, &md::VR_Pt, 1, &order, &1e5),
                        OK
                    );
                }
                if k % 50 == 0 {
                    // A slope on `av` that the set below ends (a set value is held).
                    let order = 1;
                    assert_eq!(
                        fmi2SetRealInputDerivatives(c, &md::VR_av, 1, &order, &1e-3),
                        OK
                    );
                }
                // Reversed, to set in another order than the table's.
                set_inputs(c, &[md::VR_Qp, md::VR_av], &[u.Qp, u.av]);
            }
            assert_eq!(fmi2DoStep(c, k as f64 * h, h, fmi2True), OK, "step {k}");
            out.push(all_reals(c));
        }
        fmi2FreeInstance(c);
    }
    out
}

#[test]
fn a_multi_value_set_of_inputs_is_the_same_run_as_one_value_at_a_time() {
    let at_once = run(|c, vr, v| {
        assert_eq!(
            unsafe { fmi2SetReal(c, vr.as_ptr(), vr.len(), v.as_ptr()) },
            OK
        );
    });
    let one_by_one = run(|c, vr, v| {
        for (&r, &x) in vr.iter().zip(v) {
            assert_eq!(set(c, r, x), OK);
        }
    });
    for (k, (a, b)) in at_once.iter().zip(&one_by_one).enumerate() {
        assert_eq!(a, b, "after step {k}");
    }
    // The run moved: the DCV closed and the tank pressure rose.
    let p = |bits: &Vec<u64>, vr: u32| {
        let i = md::VARIABLES
            .iter()
            .filter(|v| v.ty == fmi_md::vars::VarType::Real)
            .position(|v| v.vr == vr)
            .unwrap();
        f64::from_bits(bits[i])
    };
    assert!(p(&at_once[399], md::VR_P) > 50e5);
    assert!((p(&at_once[399], md::VR_Pt) - 0.3e5).abs() < 1.0);
}

#[test]
fn a_refused_value_in_a_multi_value_set_of_inputs_is_named_and_changes_nothing() {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2CoSimulation);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK);
    }
    host.take();
    let before = all_reals(c);
    let vr = [md::VR_Qp, md::VR_Pt, md::VR_av];
    let v = [4e-4, 2e4, -1e-6];
    assert_eq!(unsafe { fmi2SetReal(c, vr.as_ptr(), 3, v.as_ptr()) }, ERROR);
    let log = host.take();
    assert!(
        log.iter().any(|r| r.status == ERROR as i32
            && r.message.contains("fmi2SetReal")
            && r.message.contains(&format!("vr[2] = {}", md::VR_av))
            && r.message.contains("av")),
        "{log:?}"
    );
    assert_eq!(all_reals(c), before, "a refused set was partly applied");
    // The instance goes on (an input error does not end the run).
    unsafe {
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 2, v.as_ptr()), OK);
        assert_eq!(fmi2DoStep(c, 1e-3, 1e-3, fmi2True), OK);
        fmi2FreeInstance(c);
    }
}
