//! `scenarios calibrate`'s fit: four free parameters (`p_set`, `xoo`, `Ds`, `kx`)
//! on a 10-point catalogue curve (2-120 L/min, rising, setting not stated) made by
//! the steady solver at a valve that is not the defaults, fitted from the
//! defaults' values of the four; the whole of `calibrate` (the fit, its
//! restarts if any, the statistics and the fitted valve's data sheet with S1).
//! The target: <= 10 s. `cargo bench -p valve --bench calibrate`.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use valve::calibrate::calibrate;
use valve::calibrate::fit::model_curve;
use valve::datasheet::{Branch, BAR, LPM};
use valve::model::ParamValues;

fn bench(c: &mut Criterion) {
    let mut truth = ParamValues::default();
    for (n, x) in [
        ("d1", 1.05e-3),
        ("kx", 14e3),
        ("Ds", 24e-3),
        ("xoo", 11e-3),
        ("dm", 16.5e-3),
    ] {
        truth.set(n, x).expect("a parameter");
    }
    let flows = [2.0, 5.0, 10.0, 20.0, 35.0, 50.0, 65.0, 80.0, 100.0, 120.0];
    let pts: Vec<_> = flows
        .iter()
        .map(|&q| (q * LPM, Branch::Rising, 0))
        .collect();
    let curve = model_curve(&truth, &[160.0 * BAR], &pts, false).expect("a curve");
    let mut start = truth;
    let d = ParamValues::default();
    for n in ["xoo", "Ds", "kx"] {
        start
            .set(n, d.get(n).expect("a parameter"))
            .expect("a parameter");
    }
    let free: Vec<String> = ["xoo", "Ds", "kx"].iter().map(|s| s.to_string()).collect();
    let f = calibrate(&start, curve.clone(), &free, &mut |_| {}).expect("a fit");
    println!(
        "4 free parameters, 10 points: {:.3} s, {} iterations, {} model evaluations, {} starting point(s), residual rms {:.2e} bar",
        f.seconds,
        f.optimum.iterations,
        f.optimum.evaluations,
        f.starts,
        valve::calibrate::fit::rms(&f.optimum.residuals)
    );
    let mut g = c.benchmark_group("calibrate");
    g.sample_size(10);
    g.bench_function("4 free parameters, 10-point curve", |b| {
        b.iter(|| black_box(calibrate(&start, curve.clone(), &free, &mut |_| {}).expect("a fit")))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
