//! fmi2GetDirectionalDerivative through the C API, against central
//! finite differences of fmi2GetDerivatives / fmi2GetReal: Model Exchange at
//! the open steady valve and at a moving state, Co-Simulation (inputs to
//! outputs), and the knowns/unknowns each interface accepts.

use crate::support::*;

/// All unknowns of ModelStructure: 7 derivatives, 7 state outputs, 7 flows.
fn unknowns() -> Vec<u32> {
    DERS.iter().chain(&STATES).chain(&FLOWS).copied().collect()
}

/// Values of every unknown at the instance's current point.
fn values(c: fmi2Component) -> Vec<f64> {
    let d = derivatives(c);
    let mut v: Vec<f64> = d.to_vec();
    v.extend(STATES.iter().chain(&FLOWS).map(|&vr| get(c, vr)));
    v
}

/// Finite-difference column of `known` (a state: through
/// fmi2SetContinuousStates; an input: fmi2SetReal), step `h`; central unless
/// `forward` (av at 0 cannot go negative; the flows are linear in av).
fn fd_column(c: fmi2Component, known: u32, h: f64, forward: bool) -> Vec<f64> {
    let state = STATES.iter().position(|&r| r == known);
    let (x0, v0) = (states(c), get(c, known));
    let at = |delta: f64| {
        match state {
            Some(k) => {
                let mut x = x0;
                x[k] += delta;
                assert_eq!(set_states(c, &x), OK);
            }
            None => assert_eq!(set(c, known, v0 + delta), OK),
        }
        values(c)
    };
    let (lo, hi) = if forward { (0.0, h) } else { (-h, h) };
    let (vp, vm) = (at(hi), at(lo));
    // Restore exactly.
    match state {
        Some(_) => assert_eq!(set_states(c, &x0), OK),
        None => assert_eq!(set(c, known, v0), OK),
    }
    let step = (v0 + hi) - (v0 + lo); // the step actually taken (representable)
    let step = if state.is_some() { hi - lo } else { step };
    vp.iter().zip(&vm).map(|(p, m)| (p - m) / step).collect()
}

/// Compare the exact Jacobian with finite differences: each entry within
/// `rel` of the larger of its own size and 1e-6 of its row's largest scaled
/// entry (rows and columns scaled by the nominals, derivatives by those of
/// their states per second).
fn check_against_fd(c: fmi2Component, rel: f64) -> f64 {
    let unk = unknowns();
    let nom = nominals(c);
    let input_scale = [1e-5, 5e-4, 1e5]; // av ~ 1e-5 m2, Qp ~ 5e-4 m3/s, Pt ~ 1 bar
    let knowns: Vec<(u32, f64)> = STATES
        .iter()
        .copied()
        .zip(nom)
        .chain(INPUTS.iter().copied().zip(input_scale))
        .collect();
    let x0 = states(c);
    let mut exact = vec![vec![0.0; knowns.len()]; unk.len()];
    let mut fd = exact.clone();
    for (j, &(k, scale)) in knowns.iter().enumerate() {
        let col = dd(c, &unk, &[k], &[1.0]);
        let at_zero = k == md::VR_av && get(c, k) == 0.0;
        let num = fd_column(c, k, 1e-6 * scale, at_zero);
        for i in 0..unk.len() {
            exact[i][j] = col[i] * scale;
            fd[i][j] = num[i] * scale;
        }
    }
    assert_eq!(states(c), x0, "the probe restored the states");
    let mut worst: f64 = 0.0;
    for i in 0..unk.len() {
        let row_max = exact[i].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for j in 0..knowns.len() {
            let (a, b) = (exact[i][j], fd[i][j]);
            let err = (a - b).abs() / a.abs().max(1e-6 * row_max).max(f64::MIN_POSITIVE);
            if a != 0.0 || b != 0.0 {
                worst = worst.max(err);
            }
            assert!(
                (a - b).abs() <= rel * a.abs().max(1e-6 * row_max) || (a == 0.0 && b == 0.0),
                "d vr {} / d vr {}: exact {a:e}, finite differences {b:e} (scaled)",
                unk[i],
                knowns[j].0
            );
        }
    }
    worst
}

#[test]
fn model_exchange_jacobian_equals_finite_differences_at_the_open_steady_valve() {
    let host = Host::new();
    let c = open_steady(&host);
    let x = states(c);
    assert!(x[3] > 0.0 && x[5] > 0.0, "main stage and pilot open: {x:?}");
    let worst = check_against_fd(c, 1e-5);
    println!("open steady valve: worst scaled relative deviation {worst:e}");
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn model_exchange_jacobian_equals_finite_differences_at_a_moving_state() {
    let host = Host::new();
    let c = me_running(&host, &[(md::VR_av, 2e-6), (md::VR_Pt, 1e5)], false);
    assert_eq!(
        set_states(c, &[95e5, 93e5, 92e5, 1.2e-3, 0.02, 1.5e-4, -3e-3, 0.5e-7]),
        OK
    );
    let worst = check_against_fd(c, 1e-5);
    println!("moving state: worst scaled relative deviation {worst:e}");
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn directional_derivatives_are_linear_in_the_seed_and_state_outputs_are_identities() {
    let host = Host::new();
    let c = open_steady(&host);
    let unk = unknowns();
    let knowns: Vec<u32> = STATES.iter().chain(&INPUTS).copied().collect();
    let seed: Vec<f64> = (0..knowns.len()).map(|k| (k as f64 + 1.0) * 0.1).collect();
    let combined = dd(c, &unk, &knowns, &seed);
    let mut sum = vec![0.0; unk.len()];
    for (k, &vr) in knowns.iter().enumerate() {
        let col = dd(c, &unk, &[vr], &[seed[k]]);
        for i in 0..unk.len() {
            sum[i] += col[i];
        }
    }
    for i in 0..unk.len() {
        assert!(
            (combined[i] - sum[i]).abs() <= 1e-12 * combined[i].abs().max(sum[i].abs()) + 1e-300,
            "{i}: {} vs {}",
            combined[i],
            sum[i]
        );
    }
    // d P / d P = 1, d P / d P1 = 0, d P / d av = 0.
    assert_eq!(dd(c, &[md::VR_P], &[md::VR_P], &[1.0]), [1.0]);
    assert_eq!(
        dd(c, &[md::VR_P], &[md::VR_P1, md::VR_av], &[1.0, 1.0]),
        [0.0]
    );
    // der(x) = vx.
    assert_eq!(dd(c, &[md::VR_der_x], &[md::VR_vx], &[2.5]), [2.5]);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn model_exchange_rejects_bad_knowns_and_unknowns() {
    let host = Host::new();
    let c = open_steady(&host);
    let mut out = [7.0];
    unsafe {
        let st = fmi2GetDirectionalDerivative(
            c,
            &md::VR_der_P,
            1,
            &md::VR_yo,
            1,
            &1.0,
            out.as_mut_ptr(),
        );
        assert_eq!(st, ERROR);
        assert!(logged(&host, 3, "neither a continuous state nor an input"));
        let st =
            fmi2GetDirectionalDerivative(c, &md::VR_av, 1, &md::VR_P, 1, &1.0, out.as_mut_ptr());
        assert_eq!(st, ERROR);
        assert!(logged(&host, 3, "neither an output nor a state derivative"));
        let st = fmi2GetDirectionalDerivative(
            c,
            &md::VR_P,
            1,
            &md::VR_P,
            1,
            &f64::NAN,
            out.as_mut_ptr(),
        );
        assert_eq!(st, ERROR);
        assert_eq!(out, [7.0], "nothing written on error");
        fmi2FreeInstance(c);
    }
}

#[test]
fn co_simulation_gives_input_to_output_derivatives_only() {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2CoSimulation);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(set(c, md::VR_av, 1e-6), OK);
        assert_eq!(set(c, md::VR_Pt, 2e5), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        for k in 0..20 {
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True), OK);
        }
        let outs: Vec<u32> = STATES.iter().chain(&FLOWS).copied().collect();
        let scale = [1e-6, 5e-4, 1e5];
        for (j, &u) in INPUTS.iter().enumerate() {
            let col = dd(c, &outs, &[u], &[1.0]);
            let h = 1e-6 * scale[j];
            let u0 = get(c, u);
            assert_eq!(set(c, u, u0 + h), OK);
            let vp: Vec<f64> = outs.iter().map(|&o| get(c, o)).collect();
            assert_eq!(set(c, u, u0 - h), OK);
            let vm: Vec<f64> = outs.iter().map(|&o| get(c, o)).collect();
            assert_eq!(set(c, u, u0), OK);
            for i in 0..outs.len() {
                let fd = (vp[i] - vm[i]) / (2.0 * h);
                if i < NX {
                    assert_eq!(col[i], 0.0, "no feedthrough to the states");
                    assert_eq!(fd, 0.0);
                } else {
                    assert!(
                        (col[i] - fd).abs() <= 1e-6 * col[i].abs().max(1e-30),
                        "d vr {} / d vr {u}: exact {:e}, fd {fd:e}",
                        outs[i],
                        col[i]
                    );
                }
            }
        }
        let mut out = [0.0];
        let st =
            fmi2GetDirectionalDerivative(c, &md::VR_Q1, 1, &md::VR_P, 1, &1.0, out.as_mut_ptr());
        assert_eq!(st, ERROR);
        assert!(logged(
            &host,
            3,
            "in Co-Simulation the knowns are the inputs only"
        ));
        let st = fmi2GetDirectionalDerivative(
            c,
            &md::VR_der_P,
            1,
            &md::VR_Qp,
            1,
            &1.0,
            out.as_mut_ptr(),
        );
        assert_eq!(st, ERROR);
        assert!(logged(
            &host,
            3,
            "in Co-Simulation the unknowns are the outputs only"
        ));
        fmi2FreeInstance(c);
    }
}
