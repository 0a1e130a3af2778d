//! Model Exchange costs through the C API of the release cdylib (loaded with
//! dlopen by `fmi_host`, as an importer does): one fmi2GetDerivatives, one full state
//! Jacobian A = d der(x)/dx by 8 fmi2GetDirectionalDerivative calls (one per
//! state), and the same model functions called directly (the C layer's
//! overhead). At the open steady valve (steady_init, DCV closed).
//!
//! Group `me_s1`: the cost an importer's integrator pays per right-hand side,
//! over a recorded sequence of states (every accepted step of a Co-Simulation
//! run of S1 by the valve's own integrator: seated, open, on the stops), so that
//! no call sees the state of the call before (a bench that sets one state again
//! and again measures a cache): `model::derivatives` over the sequence, and
//! fmi2SetContinuousStates + fmi2GetDerivatives (and the FMI 3.0 pair, if
//! `cargo build --release -p pilot_valve_fmi3` has built its cdylib) over the
//! same sequence through the dlopen'ed cdylibs, side by side; per state.
//! `cargo bench --bench me`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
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
        assert_eq!(
            (api.fmi2SetupExperiment)(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            ok
        );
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
    g.bench_function("C API: full A by 8 GetDirectionalDerivative", |b| {
        b.iter(|| {
            for (j, vr) in STATES.iter().enumerate() {
                let st = unsafe {
                    (api.fmi2GetDirectionalDerivative)(
                        comp,
                        DERS.as_ptr(),
                        NX,
                        vr,
                        1,
                        &1.0,
                        a[j].as_mut_ptr(),
                    )
                };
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
        "direct: model::jacobian (A and B, one Dual<11> pass)",
        |b| b.iter(|| black_box(model::jacobian(black_box(&p), black_box(&xs), &u))),
    );
    g.finish();
    unsafe { (api.fmi2FreeInstance)(comp) };
}

/// The states at every accepted step of S1 (its inputs held over each 1 ms,
/// rtol 1e-6, from rest); how many in each regime is printed (S1 reaches no
/// stroke stop: its stop regimes are the seats').
fn s1_states() -> Vec<[f64; NX]> {
    use valve::scenario::{s1_inputs, S1_END};
    use valve::simulator::ValveSim;
    let p = Params::default();
    let mut sim = ValveSim::new(p, s1_inputs(0.0), 0.0, 1e-6).unwrap();
    let mut xs = Vec::new();
    let n = (S1_END / 1e-3).round() as usize;
    for k in 0..n {
        let t = k as f64 * 1e-3;
        sim.set_inputs(s1_inputs(t));
        sim.advance_to_with(t + 1e-3, |_, x| xs.push(std::array::from_fn(|i| x[i])))
            .unwrap();
    }
    let count = |f: &dyn Fn(f64, f64) -> bool| {
        xs.iter()
            .filter(|x: &&[f64; NX]| f(x[model::idx::X], x[model::idx::Y]))
            .count()
    };
    eprintln!(
        "S1: {} states: main piston on its seat {}, open {}, on its stroke stop {}; pilot on its seat {}, open {}, on its stroke stop {}",
        xs.len(),
        count(&|x, _| x < 0.0),
        count(&|x, _| (0.0..=p.xmax).contains(&x)),
        count(&|x, _| x > p.xmax),
        count(&|_, y| y < 0.0),
        count(&|_, y| (0.0..=p.ymax).contains(&y)),
        count(&|_, y| y > p.ymax),
    );
    xs
}

/// The FMI 3.0 cdylib, if built (it is not a dependency of this crate).
fn load3() -> Option<fmi_host::fmi3::Fmu> {
    let exe = std::env::current_exe().ok()?;
    let dir = exe.parent()?.parent()?;
    let file = dir.join(format!(
        "{}pilot_valve_fmi3{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    if !file.exists() {
        eprintln!(
            "{} not built: no FMI 3.0 row (cargo build --release -p pilot_valve_fmi3)",
            file.display()
        );
        return None;
    }
    unsafe { fmi_host::fmi3::Fmu::load(&file) }.ok()
}

fn bench_s1(c: &mut Criterion) {
    let xs = s1_states();
    let p = Params::default();
    let u = Inputs::default();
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
    // An ME instance with the default parameters and inputs, the same as `p`, `u`.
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
    let mut dx = [0.0; NX];
    unsafe {
        assert_eq!(
            (api.fmi2SetupExperiment)(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            ok
        );
        assert_eq!((api.fmi2EnterInitializationMode)(comp), ok);
        assert_eq!((api.fmi2ExitInitializationMode)(comp), ok);
        assert_eq!((api.fmi2EnterContinuousTimeMode)(comp), ok);
        // The same numbers as the model's, at every state of the sequence.
        for x in &xs {
            assert_eq!((api.fmi2SetContinuousStates)(comp, x.as_ptr(), NX), ok);
            assert_eq!((api.fmi2GetDerivatives)(comp, dx.as_mut_ptr(), NX), ok);
            let d = model::derivatives(&p, &model::State::from(*x), &u);
            assert!(dx
                .iter()
                .zip(d.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }
    let fmu3 = load3();
    let inst3 = fmu3.as_ref().map(|f| {
        use fmi3_layer::types::*;
        let api3 = f.api;
        let token = CString::new(md::GUID).unwrap();
        let c3 = unsafe {
            (api3.fmi3InstantiateModelExchange)(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                fmi3False,
                fmi3False,
                null_mut(),
                None,
            )
        };
        assert!(!c3.is_null());
        let ok3 = fmi3Status::fmi3OK;
        unsafe {
            assert_eq!(
                (api3.fmi3EnterInitializationMode)(c3, fmi3False, 0.0, 0.0, fmi3False, 0.0),
                ok3
            );
            assert_eq!((api3.fmi3ExitInitializationMode)(c3), ok3);
            assert_eq!((api3.fmi3EnterContinuousTimeMode)(c3), ok3);
            for x in &xs {
                assert_eq!((api3.fmi3SetContinuousStates)(c3, x.as_ptr(), NX), ok3);
                assert_eq!(
                    (api3.fmi3GetContinuousStateDerivatives)(c3, dx.as_mut_ptr(), NX),
                    ok3
                );
                let d = model::derivatives(&p, &model::State::from(*x), &u);
                assert!(dx
                    .iter()
                    .zip(d.iter())
                    .all(|(a, b)| a.to_bits() == b.to_bits()));
            }
        }
        (api3, c3)
    });
    let states: Vec<model::State> = xs.iter().map(|x| model::State::from(*x)).collect();
    let mut g = c.benchmark_group("me_s1");
    g.throughput(Throughput::Elements(xs.len() as u64));
    // The whole vector through `black_box`, as the C path writes all of it
    // into the importer's array: with only one component used, the compiler
    // would leave out the work of the others.
    g.bench_function("direct: model::derivatives over S1", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in &states {
                let d = black_box(model::derivatives(black_box(&p), black_box(x), &u));
                acc += d[4];
            }
            black_box(acc)
        })
    });
    g.bench_function("fmi2: SetContinuousStates + GetDerivatives over S1", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for x in &xs {
                unsafe {
                    (api.fmi2SetContinuousStates)(comp, black_box(x.as_ptr()), NX);
                    (api.fmi2GetDerivatives)(comp, dx.as_mut_ptr(), NX);
                }
                acc += dx[4];
            }
            black_box(acc)
        })
    });
    if let Some((api3, c3)) = inst3 {
        g.bench_function(
            "fmi3: SetContinuousStates + GetContinuousStateDerivatives over S1",
            |b| {
                b.iter(|| {
                    let mut acc = 0.0;
                    for x in &xs {
                        unsafe {
                            (api3.fmi3SetContinuousStates)(c3, black_box(x.as_ptr()), NX);
                            (api3.fmi3GetContinuousStateDerivatives)(c3, dx.as_mut_ptr(), NX);
                        }
                        acc += dx[4];
                    }
                    black_box(acc)
                })
            },
        );
        unsafe { (api3.fmi3FreeInstance)(c3) };
    }
    g.finish();
    unsafe { (api.fmi2FreeInstance)(comp) };
}

criterion_group!(benches, bench, bench_s1);
criterion_main!(benches);
