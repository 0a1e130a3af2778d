//! The whole data sheet (`valve::datasheet::compute` with the published
//! grids: p-Q curves at 4 settings x 120 flows x 2 branches, the target
//! stability grid and the 54 x 60 map, the nonlinear checks, S1 and S3) on all
//! cores, for the default parameters and for the catalogue set of the search; and the
//! screening sheet a search judges a candidate on, on one thread.
//! `cargo bench -p valve --bench datasheet`.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use valve::datasheet::{compute, Config};
use valve::model::{ParamValues, Params};

/// A set that meets the data-sheet targets (the candidate of the tests).
fn catalogue() -> Params {
    let mut v = ParamValues::default();
    for (n, x) in [
        ("Ds", 25.5e-3),
        ("ms", 0.06),
        ("kx", 17e3),
        ("xoo", 14e-3),
        ("xmax", 2.5e-3),
        ("dm", 18e-3),
        ("a1", 1.6e-6),
        ("d1", 0.95e-3),
        ("L1", 5e-3),
        ("d2", 2e-3),
        ("L2", 1.6e-3),
        ("dp", 4e-3),
        ("my", 2.5e-3),
        ("ky", 46e3),
        ("cy", 21.0),
        ("V1", 5.5e-6),
        ("V2", 2.3e-6),
    ] {
        v.set(n, x).expect("a parameter");
    }
    let v = valve::datasheet::set_pressure::settled(&v).expect("p_set reachable");
    Params::new(v).expect("valid")
}

fn bench(c: &mut Criterion) {
    let sets = [
        ("default set", Params::default()),
        ("catalogue set", catalogue()),
    ];
    let full = Config::default();
    for (name, p) in &sets {
        let s = compute(p, &full);
        println!(
            "{name}: full sheet on {} threads in {:.3} s ({} p-Q points, {} stability points, {} nonlinear checks, S1 {} + S3 {} steps)",
            full.threads,
            s.elapsed.as_secs_f64(),
            s.characteristics.iter().map(|c| c.rising.len() + c.falling.len()).sum::<usize>(),
            s.t3.len() + s.map.len(),
            s.nonlinear.len(),
            s.s1.as_ref().map_or(0, |t| t.steps),
            s.s3.as_ref().and_then(|t| t.as_ref().ok()).map_or(0, |t| t.steps),
        );
    }
    let mut g = c.benchmark_group("datasheet");
    g.sample_size(10);
    for (name, p) in &sets {
        g.bench_function(format!("full sheet, {name}"), |b| {
            b.iter(|| black_box(compute(p, &full)))
        });
    }
    let screening = Config {
        threads: 1,
        ..Config::screening()
    };
    g.bench_function("screening sheet, catalogue set, 1 thread", |b| {
        b.iter(|| black_box(compute(&sets[1].1, &screening)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
