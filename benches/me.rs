//! Model Exchange costs through the C API of the release cdylib (loaded with
//! dlopen by `fmi_host`, as an importer does): one fmi2GetDerivatives, one full state
//! Jacobian A = d der(x)/dx by 7 fmi2GetDirectionalDerivative calls (one per
//! state), and the same model functions called directly (the C layer's
//! overhead). At the open steady valve (steady_init, DCV closed).
//! `cargo bench --bench me`.

use criterion::{criterion_group, criterion_main, Criterion};
use fmi2_layer::types::*;
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null_mut;
use valve::fmu::md;
use valve::fmu::me::{DERIVATIVE_VRS, STATE_VRS};
use valve::model::{self, Inputs, Params};

const NX: usize = model::N_STATES;
const STATES: [u32; NX] = STATE_VRS;
const DERS: [u32; NX] = DERIVATIVE_VRS;

/// The cdylib and its fmi2 functions (`fmi_host::fmi2`, the one FMI 2.0 host).
fn load() -> fmi_host::fmi2::Fmu {
    unsafe { fmi_host::fmi2::Fmu::load(&fmi2_test_host::cdylib("pilot_valve")) }.unwrap()
}

fn bench(c: &mut Criterion) {
    let fmu = load();
    let api = fmu.api;
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let name = CString::new("bench").unwrap();
    let guid = CString::new(md::GUID).unwrap();
    let ok = fmi2Status::fmi2OK;
    let comp = unsafe {
        (api.fmi2Instantiate)(
            name.as_ptr(),
            fmi2Type::fmi2ModelExchange,
            guid.as_ptr(),
            c"file:///nowhere".as_ptr(),
            &callbacks,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!comp.is_null());
    let mut x = [0.0; NX];
    unsafe {
        assert_eq!((api.fmi2SetupExperiment)(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0), ok);
        assert_eq!(
            (api.fmi2SetBoolean)(comp, &md::VR_steady_init, 1, &fmi2True),
            ok
        );
        assert_eq!((api.fmi2EnterInitializationMode)(comp), ok);
        assert_eq!((api.fmi2ExitInitializationMode)(comp), ok);
        assert_eq!((api.fmi2EnterContinuousTimeMode)(comp), ok);
        assert_eq!((api.fmi2GetContinuousStates)(comp, x.as_mut_ptr(), NX), ok);
    }
    let mut dx = [0.0; NX];
    let mut a = [[0.0; NX]; NX];
    let mut g = c.benchmark_group("me");
    g.bench_function("C API: SetContinuousStates + GetDerivatives", |b| {
        b.iter(|| unsafe {
            assert_eq!((api.fmi2SetContinuousStates)(comp, x.as_ptr(), NX), ok);
            assert_eq!((api.fmi2GetDerivatives)(comp, dx.as_mut_ptr(), NX), ok);
            black_box(dx[0])
        })
    });
    g.bench_function("C API: GetDerivatives alone", |b| {
        b.iter(|| unsafe {
            assert_eq!((api.fmi2GetDerivatives)(comp, dx.as_mut_ptr(), NX), ok);
            black_box(dx[0])
        })
    });
    g.bench_function("C API: full A by 7 GetDirectionalDerivative", |b| {
        b.iter(|| {
            for (j, vr) in STATES.iter().enumerate() {
                let st =
                    unsafe { (api.fmi2GetDirectionalDerivative)(comp, DERS.as_ptr(), NX, vr, 1, &1.0, a[j].as_mut_ptr()) };
                assert_eq!(st, ok);
            }
            black_box(a[0][0])
        })
    });
    let p = Params::default();
    let u = Inputs::default();
    let xs = model::State::from(x);
    g.bench_function("direct: model::derivatives", |b| {
        b.iter(|| black_box(model::derivatives(black_box(&p), black_box(&xs), &u)))
    });
    g.bench_function(
        "direct: model::jacobian (A and B, one Dual<10> pass)",
        |b| b.iter(|| black_box(model::jacobian(black_box(&p), black_box(&xs), &u))),
    );
    g.finish();
    unsafe { (api.fmi2FreeInstance)(comp) };
}

criterion_group!(benches, bench);
criterion_main!(benches);
