//! Instances share no mutable state: 8 instances of the cdylib on 8 threads
//! at once give results bit-identical to the same runs made one after the
//! other.
use crate::support::*;
use valve::fmu::md;

/// S1 at 1 ms to 0.3 s (closure transient included); the set pressure differs per instance.
fn spec(i: usize) -> Vec<(u32, f64)> {
    let p_set = [50e5, 70e5, 90e5, 110e5, 130e5, 50e5, 90e5, 150e5][i];
    vec![(md::VR_p_set, p_set)]
}

const H: f64 = 1e-3;
const T_END: f64 = 0.3;

#[test]
fn eight_threads_equal_serial_runs_bit_for_bit() {
    let api = api();
    let serial: Vec<Vec<f64>> = (0..8)
        .map(|i| {
            run_s1(
                &api,
                &Host::new(),
                &format!("serial{i}"),
                &spec(i),
                H,
                T_END,
            )
        })
        .collect();
    let barrier = std::sync::Arc::new(std::sync::Barrier::new(8));
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|i| {
                let b = barrier.clone();
                s.spawn(move || {
                    let host = Host::new();
                    b.wait();
                    run_s1(&api, &host, &format!("thread{i}"), &spec(i), H, T_END)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for i in 0..8 {
        assert_eq!(serial[i].len(), parallel[i].len());
        for (k, (a, b)) in serial[i].iter().zip(&parallel[i]).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "instance {i}, point {k}: {a} vs {b}"
            );
        }
    }
    // The instances really differ (p_set moves the relief pressure).
    assert_ne!(serial[0].last(), serial[4].last());
    println!(
        "8 threads: P(end) = {:?} bar",
        serial
            .iter()
            .map(|r| (r.last().unwrap() / 1e5 * 1000.0).round() / 1000.0)
            .collect::<Vec<_>>()
    );
}
