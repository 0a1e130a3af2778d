//! fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative through the FMI
//! 3.0 binary: the full Jacobian both ways (columns from directional, rows
//! from adjoint) against central finite differences of
//! fmi3GetContinuousStateDerivatives / fmi3GetFloat64, in Model Exchange at a
//! moving and at the open steady valve, and in Co-Simulation (inputs to
//! outputs); the two are each other's transpose exactly.

use crate::support::*;

/// All unknowns: 7 derivatives, 7 state outputs, 7 flows.
fn unknowns() -> Vec<u32> {
    DERS.iter().chain(&STATES).chain(&FLOWS).copied().collect()
}

fn states(c: fmi3Instance) -> [f64; NX] {
    let mut x = [f64::NAN; NX];
    assert_eq!(
        unsafe { (api().fmi3GetContinuousStates)(c, x.as_mut_ptr(), NX) },
        OK
    );
    x
}

fn set_states(c: fmi3Instance, x: &[f64; NX]) {
    assert_eq!(
        unsafe { (api().fmi3SetContinuousStates)(c, x.as_ptr(), NX) },
        OK
    );
}

/// Values of `unk` at the current point (derivatives through
/// fmi3GetContinuousStateDerivatives when `me`).
fn values(c: fmi3Instance, unk: &[u32], me: bool) -> Vec<f64> {
    let mut d = [f64::NAN; NX];
    if me {
        assert_eq!(
            unsafe { (api().fmi3GetContinuousStateDerivatives)(c, d.as_mut_ptr(), NX) },
            OK
        );
    }
    unk.iter()
        .map(|vr| match DERS.iter().position(|d| d == vr) {
            Some(i) => d[i],
            None => get(c, *vr),
        })
        .collect()
}

fn partial(c: fmi3Instance, adjoint: bool, unk: &[u32], kn: &[u32], seed: &[f64]) -> Vec<f64> {
    let n = if adjoint { kn.len() } else { unk.len() };
    let mut out = vec![f64::NAN; n];
    let f = if adjoint {
        api().fmi3GetAdjointDerivative
    } else {
        api().fmi3GetDirectionalDerivative
    };
    let s = unsafe {
        f(
            c,
            unk.as_ptr(),
            unk.len(),
            kn.as_ptr(),
            kn.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(s, OK);
    out
}

/// Finite-difference column of `known`, step `h` (forward for an `av` at 0).
fn fd_column(
    c: fmi3Instance,
    unk: &[u32],
    known: u32,
    h: f64,
    forward: bool,
    me: bool,
) -> Vec<f64> {
    let state = STATES.iter().position(|&r| r == known);
    let x0 = if me { states(c) } else { [0.0; NX] };
    let v0 = get(c, known);
    let at = |delta: f64| {
        match state {
            Some(k) => {
                let mut x = x0;
                x[k] += delta;
                set_states(c, &x);
            }
            None => assert_eq!(set(c, known, v0 + delta), OK),
        }
        values(c, unk, me)
    };
    let (lo, hi) = if forward { (0.0, h) } else { (-h, h) };
    let (vp, vm) = (at(hi), at(lo));
    match state {
        Some(_) => set_states(c, &x0),
        None => assert_eq!(set(c, known, v0), OK),
    }
    let step = if state.is_some() {
        hi - lo
    } else {
        (v0 + hi) - (v0 + lo)
    };
    vp.iter().zip(&vm).map(|(p, m)| (p - m) / step).collect()
}

/// The Jacobian from both functions against finite differences (each entry
/// within `rel` of the larger of its size and 1e-6 of its row's largest
/// scaled entry; columns scaled by the knowns' sizes).
fn check(c: fmi3Instance, unk: &[u32], knowns: &[(u32, f64)], me: bool, rel: f64) {
    let kn: Vec<u32> = knowns.iter().map(|k| k.0).collect();
    let cols: Vec<Vec<f64>> = (0..kn.len())
        .map(|j| {
            let seed: Vec<f64> = (0..kn.len()).map(|k| f64::from(u8::from(k == j))).collect();
            partial(c, false, unk, &kn, &seed)
        })
        .collect();
    let rows: Vec<Vec<f64>> = (0..unk.len())
        .map(|i| {
            let seed: Vec<f64> = (0..unk.len())
                .map(|k| f64::from(u8::from(k == i)))
                .collect();
            partial(c, true, unk, &kn, &seed)
        })
        .collect();
    for i in 0..unk.len() {
        for j in 0..kn.len() {
            assert_eq!(
                rows[i][j].to_bits(),
                cols[j][i].to_bits(),
                "J^T: {} / {}",
                unk[i],
                kn[j]
            );
        }
    }
    // A random seed: J^T w against sum_i w_i row_i.
    let w: Vec<f64> = (0..unk.len())
        .map(|i| ((i * 37 % 11) as f64 - 5.0) / 3.0)
        .collect();
    let jtw = partial(c, true, unk, &kn, &w);
    for j in 0..kn.len() {
        let want: f64 = (0..unk.len()).map(|i| w[i] * cols[j][i]).sum();
        assert!(
            (jtw[j] - want).abs() <= 1e-12 * want.abs().max(1e-300) + 1e-300,
            "{j}"
        );
    }
    for (j, &(k, scale)) in knowns.iter().enumerate() {
        let at_zero = k == md::VR_av && get(c, k) == 0.0;
        let fd = fd_column(c, unk, k, 1e-6 * scale, at_zero, me);
        let row_max: Vec<f64> = (0..unk.len())
            .map(|i| (0..kn.len()).fold(0.0f64, |m, jj| m.max((cols[jj][i] * knowns[jj].1).abs())))
            .collect();
        for i in 0..unk.len() {
            let (a, b) = (cols[j][i] * scale, fd[i] * scale);
            assert!(
                (a - b).abs() <= rel * a.abs().max(1e-6 * row_max[i]) || (a == 0.0 && b == 0.0),
                "d vr {} / d vr {k}: exact {a:e}, finite differences {b:e} (scaled)",
                unk[i]
            );
        }
    }
}

fn me_at(host: &Host, reals: &[(u32, f64)], x: Option<[f64; NX]>, steady: bool) -> fmi3Instance {
    let c = instantiate_me(host, "jac");
    assert!(!c.is_null(), "{:?}", host.take());
    for &(vr, v) in reals {
        assert_eq!(set(c, vr, v), OK);
    }
    let b = fmi3Boolean::from(steady);
    assert_eq!(
        unsafe { (api().fmi3SetBoolean)(c, &md::VR_steady_init, 1, &b, 1) },
        OK
    );
    enter_init(c, 1e-8, None);
    exit_init(c);
    let (mut a, mut bb, mut cc, mut d, mut e, mut t) =
        (fmi3True, fmi3True, fmi3True, fmi3True, fmi3True, 0.0);
    assert_eq!(
        unsafe {
            (api().fmi3UpdateDiscreteStates)(c, &mut a, &mut bb, &mut cc, &mut d, &mut e, &mut t)
        },
        OK
    );
    assert_eq!(unsafe { (api().fmi3EnterContinuousTimeMode)(c) }, OK);
    if let Some(x) = x {
        set_states(c, &x);
    }
    c
}

fn me_knowns(c: fmi3Instance) -> Vec<(u32, f64)> {
    let mut nom = [0.0; NX];
    assert_eq!(
        unsafe { (api().fmi3GetNominalsOfContinuousStates)(c, nom.as_mut_ptr(), NX) },
        OK
    );
    STATES
        .iter()
        .copied()
        .zip(nom)
        .chain(INPUTS.iter().copied().zip([1e-5, 5e-4, 1e5]))
        .collect()
}

#[test]
fn model_exchange_jacobian_both_ways_equals_finite_differences() {
    let host = Host::new();
    let c = me_at(
        &host,
        &[(md::VR_av, 2e-6), (md::VR_Pt, 1e5)],
        Some([95e5, 93e5, 92e5, 1.2e-3, 0.02, 1.5e-4, -3e-3, 0.5e-7]),
        false,
    );
    check(c, &unknowns(), &me_knowns(c), true, 1e-5);
    unsafe { (api().fmi3FreeInstance)(c) };
    let c = me_at(&host, &[], None, true);
    let x = states(c);
    assert!(x[3] > 0.0 && x[5] > 0.0, "the open steady valve: {x:?}");
    check(c, &unknowns(), &me_knowns(c), true, 1e-5);
    unsafe { (api().fmi3FreeInstance)(c) };
}

#[test]
fn co_simulation_inputs_to_outputs_both_ways_equal_finite_differences() {
    let host = Host::new();
    let c = instantiate_cs(&host, "cs-jac", None);
    enter_init(c, 1e-6, None);
    assert_eq!(set(c, md::VR_av, 5e-6), OK);
    exit_init(c);
    for k in 0..200 {
        assert_eq!(step(c, k as f64 * 1e-3, 1e-3).0, OK);
    }
    let outs: Vec<u32> = STATES.iter().chain(&FLOWS).copied().collect();
    let knowns: Vec<(u32, f64)> = INPUTS.iter().copied().zip([1e-5, 5e-4, 1e5]).collect();
    check(c, &outs, &knowns, false, 1e-5);
    // States are no knowns and derivatives no unknowns in Co-Simulation.
    let mut out = [0.0];
    let s = unsafe {
        (api().fmi3GetAdjointDerivative)(
            c,
            &md::VR_Qv,
            1,
            &md::VR_P,
            1,
            [1.0].as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, ERROR);
    assert!(host.logged(ERROR, "in Co-Simulation the knowns are the inputs only"));
    unsafe { (api().fmi3FreeInstance)(c) };
}
