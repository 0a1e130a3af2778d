//! S1 with the inputs held over each 1 ms step through the FMI 3.0 binary is
//! bit for bit S1 through the FMI 2.0 layer (the same model, the same steps),
//! and reaches the scenario's figures.

use crate::support::*;

mod fmi2 {
    // The FMI 2.0 layer's C functions for the valve (the shims of the
    // `pilot_valve` binary), callable here without dlopen.
    fmi2_layer::export_fmi2!(@unexported valve::fmu::Valve);
}

use fmi2_layer::types::{fmi2Status, fmi2Type};

fn run_s1_fmi2(h: f64, t_end: f64) -> Vec<[f64; NX]> {
    use valve::scenario::s1_inputs;
    let host = fmi2_test_host::Host::new();
    let c = host.instantiate_with(
        fmi2::fmi2Instantiate,
        fmi2Type::fmi2CoSimulation,
        md::GUID,
        "s1-fmi2",
        false,
    );
    assert!(!c.is_null());
    let ok = fmi2Status::fmi2OK;
    let n = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    unsafe {
        assert_eq!(fmi2::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, t_end), ok);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), ok);
        let set = |t: f64| {
            let u = s1_inputs(t);
            let v = [u.av, u.Qp, u.Pt];
            assert_eq!(fmi2::fmi2SetReal(c, INPUTS.as_ptr(), 3, v.as_ptr()), ok);
        };
        set(0.0);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c), ok);
        for k in 0..n {
            let t = k as f64 * h;
            if k > 0 {
                set(t);
            }
            assert_eq!(fmi2::fmi2DoStep(c, t, h, 1), ok);
            let mut x = [0.0; NX];
            assert_eq!(
                fmi2::fmi2GetReal(c, STATES.as_ptr(), NX, x.as_mut_ptr()),
                ok
            );
            out.push(x);
        }
        fmi2::fmi2FreeInstance(c);
    }
    out
}

#[test]
fn s1_held_is_the_fmi2_run_bit_for_bit() {
    let end = valve::scenario::S1_END;
    let host = Host::new();
    let three = run_s1_held(&host, 1e-3, end);
    let two = run_s1_fmi2(1e-3, end);
    assert_eq!(three.len(), 1500);
    for (k, (a, b)) in three.iter().zip(&two).enumerate() {
        for i in 0..NX {
            assert_eq!(a[i].to_bits(), b[i].to_bits(), "step {k}, state {i}");
        }
    }
    // Regression pin: the model's own S1 figure (tests/pinned/s1_default.json: Radau5 of the
    // same equations), it catches a change, not a wrong equation (docs/CLAIMS.md).
    // The settled relief pressure before the DCV reopens, within 0.5 %.
    let pin = valve::scenario::pinned_s1().P;
    let p = three[899][0];
    assert!((p - pin).abs() < 0.005 * pin, "P(0.9 s) = {} bar", p / 1e5);
}

/// Every Real of the FMI 2.0 run of S1 after each 1 ms step, in the
/// description's order (the bit-identity record of `s1_bits_dump`).
fn s1_reals_fmi2(h: f64, t_end: f64) -> Vec<Vec<f64>> {
    use valve::scenario::s1_inputs;
    let host = fmi2_test_host::Host::new();
    let c = host.instantiate_with(
        fmi2::fmi2Instantiate,
        fmi2Type::fmi2CoSimulation,
        md::GUID,
        "s1-fmi2",
        false,
    );
    let ok = fmi2Status::fmi2OK;
    let vrs = reals();
    let n = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    unsafe {
        assert_eq!(fmi2::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, t_end), ok);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), ok);
        for k in 0..n {
            let t = k as f64 * h;
            let u = s1_inputs(t);
            let v = [u.av, u.Qp, u.Pt];
            assert_eq!(fmi2::fmi2SetReal(c, INPUTS.as_ptr(), 3, v.as_ptr()), ok);
            if k == 0 {
                assert_eq!(fmi2::fmi2ExitInitializationMode(c), ok);
            }
            assert_eq!(fmi2::fmi2DoStep(c, t, h, 1), ok);
            let mut x = vec![0.0; vrs.len()];
            assert_eq!(
                fmi2::fmi2GetReal(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()),
                ok
            );
            out.push(x);
        }
        fmi2::fmi2FreeInstance(c);
    }
    out
}

/// The FMI 3.0 binary's run of S1 as [`s1_reals_fmi2`].
fn s1_reals_fmi3(host: &Host, h: f64, t_end: f64) -> Vec<Vec<f64>> {
    use valve::scenario::s1_inputs;
    let c = instantiate_cs(host, "s1", None);
    enter_init(c, 1e-6, Some(t_end));
    let vrs = reals();
    let n = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * h;
        let u = s1_inputs(t);
        assert_eq!(set_all(c, &INPUTS, &[u.av, u.Qp, u.Pt]), OK);
        if k == 0 {
            exit_init(c);
        }
        assert_eq!(step(c, t, h).0, OK);
        out.push(get_all(c, &vrs));
    }
    unsafe { (api().fmi3FreeInstance)(c) };
    out
}

/// With `PV_S1_DUMP=<file>`: every Real of S1 through both layers, one line
/// per step as hexadecimal bits, written to that file, so that a change of the
/// layers can be checked to leave every bit of the results as it was
/// (compare the files of two commits). Without the variable it does nothing.
#[test]
fn s1_bits_dump() {
    let Some(path) = std::env::var_os("PV_S1_DUMP") else {
        return;
    };
    let end = valve::scenario::S1_END;
    let mut text = String::new();
    let two = s1_reals_fmi2(1e-3, end);
    let states: Vec<[f64; NX]> = run_s1_fmi2(1e-3, end);
    let runs = [
        ("fmi2", two),
        ("fmi3", s1_reals_fmi3(&Host::new(), 1e-3, end)),
        ("me2", me_derivatives_fmi2(&states)),
        ("me3", me_derivatives_fmi3(&states)),
    ];
    for (name, rows) in runs {
        for (k, row) in rows.iter().enumerate() {
            text.push_str(&format!("{name} {k}"));
            for v in row {
                text.push_str(&format!(" {:016x}", v.to_bits()));
            }
            text.push('\n');
        }
    }
    std::fs::write(path, text).unwrap();
}

/// Model Exchange: the derivatives at each state of `states` (time 1 ms per row).
fn me_derivatives_fmi2(states: &[[f64; NX]]) -> Vec<Vec<f64>> {
    let host = fmi2_test_host::Host::new();
    let c = host.instantiate_with(
        fmi2::fmi2Instantiate,
        fmi2Type::fmi2ModelExchange,
        md::GUID,
        "me-fmi2",
        false,
    );
    let ok = fmi2Status::fmi2OK;
    let mut out = Vec::with_capacity(states.len());
    unsafe {
        assert_eq!(fmi2::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), ok);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c), ok);
        assert_eq!(fmi2::fmi2EnterContinuousTimeMode(c), ok);
        for (k, x) in states.iter().enumerate() {
            assert_eq!(fmi2::fmi2SetTime(c, k as f64 * 1e-3), ok);
            assert_eq!(fmi2::fmi2SetContinuousStates(c, x.as_ptr(), NX), ok);
            let mut dx = vec![0.0; NX];
            assert_eq!(fmi2::fmi2GetDerivatives(c, dx.as_mut_ptr(), NX), ok);
            out.push(dx);
        }
        fmi2::fmi2FreeInstance(c);
    }
    out
}

/// [`me_derivatives_fmi2`] through the FMI 3.0 binary.
fn me_derivatives_fmi3(states: &[[f64; NX]]) -> Vec<Vec<f64>> {
    let host = Host::new();
    let c = instantiate_me(&host, "me-fmi3");
    let a = api();
    let mut out = Vec::with_capacity(states.len());
    unsafe {
        assert_eq!(
            (a.fmi3EnterInitializationMode)(c, fmi3True, 1e-6, 0.0, fmi3False, 0.0),
            OK
        );
        exit_init(c);
        assert_eq!((a.fmi3EnterContinuousTimeMode)(c), OK);
        for (k, x) in states.iter().enumerate() {
            assert_eq!((a.fmi3SetTime)(c, k as f64 * 1e-3), OK);
            assert_eq!((a.fmi3SetContinuousStates)(c, x.as_ptr(), NX), OK);
            let mut dx = vec![0.0; NX];
            assert_eq!(
                (a.fmi3GetContinuousStateDerivatives)(c, dx.as_mut_ptr(), NX),
                OK
            );
            out.push(dx);
        }
        (a.fmi3FreeInstance)(c);
    }
    out
}
