//! What a set of `p_set` costs: the steady solve for `yo` (`set_pressure::solve_for`)
//! at the data sheet's set pressures, and, side by side through the FMU adapter during
//! a Co-Simulation run, `set_real(p_set)` against `set_real(Qp)` (an input: no solve)
//! and against one 1 ms `do_step`. `cargo bench -p valve --bench set_pressure`.

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_core::{FmiModel, Phase};
use std::hint::black_box;
use valve::datasheet::set_pressure;
use valve::fmu::{md, Valve};
use valve::model::{ParamValues, Q_SET_DEFAULT};

fn running() -> Valve {
    let mut v = Valve::new();
    v.setup_experiment(None, 0.0, None).expect("experiment");
    v.enter_initialization().expect("init");
    v.exit_initialization().expect("exit");
    v
}

fn bench(c: &mut Criterion) {
    let v = ParamValues::default();
    let mut g = c.benchmark_group("set_pressure");
    for bar in [50.0, 100.0, 200.0, 315.0] {
        let s = set_pressure::solve_for(&v, bar * 1e5, Q_SET_DEFAULT).expect("reachable");
        println!(
            "p_set {bar} bar: yo = {:.6} mm in {} steady solves",
            s.yo * 1e3,
            s.solves
        );
        g.bench_function(format!("solve yo for {bar} bar"), |b| {
            b.iter(|| set_pressure::solve_for(black_box(&v), black_box(bar * 1e5), Q_SET_DEFAULT))
        });
    }
    // Through the adapter, alternating two values so that every call changes something.
    let mut fmu = running();
    let mut k = 0u64;
    g.bench_function("FMU set_real(p_set), running", |b| {
        b.iter(|| {
            k += 1;
            let p = if k % 2 == 0 { 100e5 } else { 101e5 };
            fmu.set_real(md::VR_p_set, black_box(p), Phase::Running)
                .expect("set")
        })
    });
    let mut fmu = running();
    g.bench_function("FMU set_real(Qp), running", |b| {
        b.iter(|| {
            k += 1;
            let q = if k % 2 == 0 { 5e-4 } else { 5.1e-4 };
            fmu.set_real(md::VR_Qp, black_box(q), Phase::Running)
                .expect("set")
        })
    });
    let mut fmu = running();
    let mut t = 0.0;
    g.bench_function("FMU do_step 1 ms, relieving", |b| {
        b.iter(|| {
            fmu.do_step(t, 1e-3).expect("step");
            t += 1e-3;
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
