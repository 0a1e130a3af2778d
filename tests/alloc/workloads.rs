//! The workloads whose allocations are counted: S1 with its ramps (inputs and
//! input derivatives set at every 1 ms point), S3 (input jumps: the integrator
//! restarts), tuning `p_set` in Step Mode (a steady solve for `yo`), FMU states got into and set from an
//! existing handle, and a Model Exchange loop. Each must make 0 allocations.

use crate::counting::counted;
use fmi2_layer::types::*;
use fmi2_test_host::Host;
use valve::fmu::md;
use valve::scenario::{s1_inputs, s3_inputs, S1_END};

fmi2_layer::export_fmi2!(@unexported valve::fmu::Valve);

const OK: fmi2Status = fmi2Status::fmi2OK;
const H: f64 = 1e-3;
const INPUTS: [u32; 3] = [md::VR_av, md::VR_Qp, md::VR_Pt];

/// Every Real variable's value reference (outputs, inputs, parameters).
fn real_vrs() -> Vec<u32> {
    md::VARIABLES
        .iter()
        .filter(|v| v.ty == fmi_md::vars::VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// A Co-Simulation instance through initialisation, inputs at `u(0)`.
fn cs_running(host: &Host) -> fmi2Component {
    let c = host.instantiate_with(
        fmi2Instantiate,
        fmi2Type::fmi2CoSimulation,
        md::GUID,
        "alloc",
        false,
    );
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, S1_END), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
    c
}

/// One communication step as a master makes it: inputs (and, with `ramps`,
/// the slope of `av` to the next point) set, the step, every Real read, the
/// step statuses queried.
unsafe fn master_step(c: fmi2Component, k: usize, ramps: bool, vrs: &[u32], out: &mut [f64]) {
    let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
    let (u0, u1) = if ramps {
        (s1_inputs(t0), s1_inputs(t1))
    } else {
        (s3_inputs(t0), s3_inputs(t0))
    };
    let val = [u0.av, u0.Qp, u0.Pt];
    unsafe {
        assert_eq!(fmi2SetReal(c, INPUTS.as_ptr(), 3, val.as_ptr()), OK);
        if ramps {
            let slope = [(u1.av - u0.av) / H];
            let order = [1];
            let st = fmi2SetRealInputDerivatives(c, &md::VR_av, 1, order.as_ptr(), slope.as_ptr());
            assert_eq!(st, OK);
        }
        assert_eq!(fmi2DoStep(c, t0, H, fmi2True), OK);
        assert_eq!(
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            OK
        );
        let (mut t, mut s) = (f64::NAN, fmi2Status::fmi2Error);
        let kind = fmi2StatusKind::fmi2LastSuccessfulTime;
        assert_eq!(fmi2GetRealStatus(c, kind, &mut t), OK);
        assert!((t - t1).abs() < 1e-12, "{t} {t1}");
        assert_eq!(
            fmi2GetStatus(c, fmi2StatusKind::fmi2DoStepStatus, &mut s),
            OK
        );
    }
}

/// S1 (ramps) or S3 (jumps) over 1.5 s at 1 ms: (allocations, P at the end).
fn cs_run(ramps: bool) -> (usize, f64) {
    let host = Host::new();
    let c = cs_running(&host);
    let vrs = real_vrs();
    let mut out = vec![f64::NAN; vrs.len()];
    let n = (S1_END / H).round() as usize;
    let ((), allocs) = counted(|| {
        for k in 0..n {
            unsafe { master_step(c, k, ramps, &vrs, &mut out) };
        }
    });
    let p = out[vrs.iter().position(|&v| v == md::VR_P).unwrap()];
    unsafe { fmi2FreeInstance(c) };
    (allocs, p)
}

#[test]
fn s1_with_ramps_allocates_nothing() {
    let (allocs, p) = cs_run(true);
    assert!(p.is_finite() && p > 1e5, "P = {p}");
    assert_eq!(allocs, 0, "allocations over S1");
}

#[test]
fn s3_input_jumps_allocate_nothing() {
    let (allocs, p) = cs_run(false);
    assert!(p.is_finite() && p > 1e5, "P = {p}");
    assert_eq!(allocs, 0, "allocations over S3");
}

/// Tuning the set screw in Step Mode (restarts the integrator on new parameters)
/// and FMU states got into and set from a handle that exists already.
#[test]
fn tuning_and_fmu_states_in_step_mode_allocate_nothing() {
    let host = Host::new();
    let c = cs_running(&host);
    let vrs = real_vrs();
    let mut out = vec![f64::NAN; vrs.len()];
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    // A new handle is a box in the registry's list: the counter sees the
    // shims' allocations (2: the box and the list's buffer).
    let (st, boxed) = counted(|| unsafe { fmi2GetFMUstate(c, &mut saved) });
    assert_eq!(st, OK);
    assert!(boxed >= 1, "a new FMU state allocated nothing?");
    let ((), allocs) = counted(|| {
        for k in 0..300 {
            unsafe {
                if k % 100 == 50 {
                    let p_set = 100e5 * (1.0 + (k / 100) as f64 * 0.1);
                    assert_eq!(fmi2SetReal(c, &md::VR_p_set, 1, &p_set), OK);
                }
                master_step(c, k, true, &vrs, &mut out);
                if k == 200 {
                    assert_eq!(fmi2GetFMUstate(c, &mut saved), OK);
                }
            }
        }
        unsafe { assert_eq!(fmi2SetFMUstate(c, saved), OK) };
    });
    assert_eq!(allocs, 0, "allocations while tuning and with FMU states");
    unsafe {
        assert_eq!(fmi2FreeFMUstate(c, &mut saved), OK);
        fmi2FreeInstance(c);
    }
}

/// Model Exchange as an importer's explicit integrator drives it (small steps
/// of 1e-8 s over the first 20 us, inputs of S1 set at each).
#[test]
fn model_exchange_loop_allocates_nothing() {
    const NX: usize = valve::model::N_STATES;
    let host = Host::new();
    let c = host.instantiate_with(
        fmi2Instantiate,
        fmi2Type::fmi2ModelExchange,
        md::GUID,
        "alloc-me",
        false,
    );
    assert!(!c.is_null());
    let mut ev = fmi2EventInfo::default();
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2NewDiscreteStates(c, &mut ev), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
    }
    let vrs = real_vrs();
    let mut out = vec![f64::NAN; vrs.len()];
    let (mut x, mut dx) = ([0.0; NX], [0.0; NX]);
    let known = [md::VR_av];
    let unknown: Vec<u32> = valve::fmu::me::DERIVATIVE_VRS.to_vec();
    let mut dd = vec![f64::NAN; unknown.len()];
    let h = 1e-8;
    let ((), allocs) = counted(|| unsafe {
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), NX), OK);
        for k in 0..2000 {
            let t = k as f64 * h;
            let u = s1_inputs(t);
            let val = [u.av, u.Qp, u.Pt];
            assert_eq!(fmi2SetTime(c, t), OK);
            assert_eq!(fmi2SetReal(c, INPUTS.as_ptr(), 3, val.as_ptr()), OK);
            assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), NX), OK);
            assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), NX), OK);
            assert_eq!(
                fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                OK
            );
            let seed = [1.0];
            let st = fmi2GetDirectionalDerivative(
                c,
                unknown.as_ptr(),
                unknown.len(),
                known.as_ptr(),
                1,
                seed.as_ptr(),
                dd.as_mut_ptr(),
            );
            assert_eq!(st, OK);
            let (mut enter, mut term) = (fmi2False, fmi2False);
            assert_eq!(
                fmi2CompletedIntegratorStep(c, fmi2True, &mut enter, &mut term),
                OK
            );
            for i in 0..NX {
                x[i] += h * dx[i];
            }
        }
    });
    assert!(x.iter().all(|v| v.is_finite()));
    assert_eq!(allocs, 0, "allocations in the Model Exchange loop");
    unsafe { fmi2FreeInstance(c) };
}
