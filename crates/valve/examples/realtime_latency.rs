//! The cost of one `do_step` in the real-time mode (`realtime = true`): S1, S3 and S1 at
//! the data sheet's set pressures, inputs held over 1e-4 s steps, through the FMU
//! adapter (`valve::fmu::Valve`, the code behind `fmi2DoStep` and `fmi3DoStep` without
//! the C shim). Each call's time is its minimum over 20 repetitions of the run (the
//! operating system's interruptions are not the FMU's); initialisation and the
//! `p_set` solve are outside the timed calls. Prints the distribution (median, p99,
//! p99.99, worst) and, side by side in the same run, the same for the default
//! adaptive mode. `cargo run --release -p valve --example realtime_latency`.

use fmi_core::{FmiModel, Phase};
use std::time::Instant;
use valve::fmu::{md, Valve};
use valve::model::Inputs;
use valve::scenario;

const H: f64 = 1e-4;
const REPEATS: usize = 20;

fn instance(realtime: bool, p_set: f64, u0: Inputs) -> Valve {
    let mut v = Valve::new();
    v.setup_experiment(None, 0.0, None).expect("experiment");
    v.set_boolean(md::VR_realtime, realtime, Phase::Instantiated)
        .expect("realtime");
    v.set_real(md::VR_p_set, p_set, Phase::Instantiated)
        .expect("p_set");
    v.enter_initialization().expect("init");
    v.set_real(md::VR_av, u0.av, Phase::Initialization)
        .expect("av");
    v.exit_initialization().expect("exit");
    v
}

/// Per-call times [ns] of one run, the minimum over the repetitions.
fn latencies(schedule: fn(f64) -> Inputs, realtime: bool, p_set: f64) -> Vec<u64> {
    let n = (scenario::S1_END / H).round() as usize;
    let mut best = vec![u64::MAX; n];
    for _ in 0..REPEATS {
        let mut v = instance(realtime, p_set, schedule(0.0));
        for (k, b) in best.iter_mut().enumerate() {
            let t = k as f64 * H;
            let av = schedule(t).av;
            let t0 = Instant::now();
            v.set_real(md::VR_av, av, Phase::Running).expect("av");
            v.do_step(t, H).expect("step");
            let dt = t0.elapsed().as_nanos() as u64;
            *b = (*b).min(dt);
        }
    }
    best
}

fn quantile(sorted: &[u64], q: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i] as f64 / 1e3
}

fn main() {
    let runs: [(&str, fn(f64) -> Inputs, f64); 5] = [
        ("S1", scenario::s1_inputs, 100e5),
        ("S3", scenario::s3_inputs, 100e5),
        ("S1 50 bar", scenario::s1_inputs, 50e5),
        ("S1 200 bar", scenario::s1_inputs, 200e5),
        ("S1 315 bar", scenario::s1_inputs, 315e5),
    ];
    println!("do_step at {H} s, SetReal(av) + DoStep, min over {REPEATS} runs per call [us]");
    println!(
        "{:<12} {:<9} {:>8} {:>8} {:>8} {:>8}",
        "run", "mode", "median", "p99", "p99.99", "worst"
    );
    let mut worst_rt = 0.0_f64;
    for (name, schedule, p_set) in runs {
        for realtime in [true, false] {
            let mut l = latencies(schedule, realtime, p_set);
            l.sort_unstable();
            let w = quantile(&l, 1.0);
            if realtime {
                worst_rt = worst_rt.max(w);
            }
            println!(
                "{:<12} {:<9} {:>8.3} {:>8.3} {:>8.3} {:>8.3}",
                name,
                if realtime { "realtime" } else { "adaptive" },
                quantile(&l, 0.5),
                quantile(&l, 0.99),
                quantile(&l, 0.9999),
                w
            );
        }
    }
    println!("worst real-time call over all runs: {worst_rt:.3} us (target 10 us)");
}
