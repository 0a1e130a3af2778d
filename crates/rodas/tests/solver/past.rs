//! `advance_past`: steps of the error control's own size past a target, read there
//! by the dense output, only when the step's error is small (else a landing step).

use crate::problems::{Chain7, Relax};
use nalgebra::{SVector, Vector1};
use rodas::solver::{Rodas4, SolverOptions};
use std::ops::ControlFlow;

fn opts<const N: usize>(rtol: f64, atol: f64) -> SolverOptions<N> {
    let mut o = SolverOptions::new(SVector::repeat(atol));
    o.rtol = rtol;
    o
}

/// `y` at `t` inside the last step of `s`.
fn read<const N: usize>(s: &Rodas4<N>, t: f64) -> SVector<f64, N> {
    let (t0, t1) = s.last_step().expect("a last step");
    assert!(t0 <= t && t <= t1, "{t} outside [{t0}, {t1}]");
    s.dense_output(t).expect("dense output")
}

/// A nearly settled relaxation read on a 1 ms grid: the steps grow by the largest
/// factor, so they cross many points each, and every point is within a tenth of
/// the tolerance of the exact solution.
#[test]
fn steps_cross_grid_points_and_read_them_accurately() {
    let sys = Relax { u: 1.0, rate: 2.0 };
    let y0 = 1.0 - 1e-5;
    let mut s = Rodas4::new(0.0, Vector1::new(y0), opts(1e-6, 1e-9)).unwrap();
    let mut worst = 0.0f64;
    for k in 1..=3000 {
        let t = k as f64 * 1e-3;
        if s.t() < t {
            s.advance_past(&sys, t).unwrap();
        }
        assert!(s.t() >= t);
        let exact = 1.0 - (1.0 - y0) * (-2.0 * t).exp();
        worst = worst.max((read(&s, t)[0] - exact).abs());
    }
    println!("worst {worst:e}, {:?}", s.stats());
    assert!(worst < 1e-7, "{worst}");
    assert!(s.stats().steps < 100, "{:?}", s.stats());
}

const OMEGA: f64 = 0.5;
const DT: f64 = 1e-2;
const N_GRID: usize = 500;

/// The stiff 7-state chain, slowly forced, on a 10 ms grid: the points read by
/// interpolation are within a tenth of the tolerance of a run at rtol 1e-10, and the
/// run takes fewer steps than landing on every point.
#[test]
fn interpolated_points_are_as_accurate_as_landed_ones() {
    let sys = Chain7 {
        omega: OMEGA,
        ..Chain7::default()
    };
    let start = |rtol| Rodas4::new(0.0, SVector::<f64, 7>::repeat(0.2), opts(rtol, 1e-9)).unwrap();
    let (mut past, mut landed, mut tight) = (start(1e-6), start(1e-6), start(1e-10));
    let (mut e_past, mut e_landed) = (0.0f64, 0.0f64);
    let mut crossed = 0;
    for k in 1..=N_GRID {
        let t = k as f64 * DT;
        tight.advance_to(&sys, t).unwrap();
        landed.advance_to(&sys, t).unwrap();
        if past.t() < t {
            past.advance_past(&sys, t).unwrap();
        }
        if past.t() > t {
            crossed += 1;
        }
        e_past = e_past.max((read(&past, t) - tight.y()).amax());
        e_landed = e_landed.max((landed.y() - tight.y()).amax());
    }
    println!(
        "max error: interpolated {e_past:e}, landed {e_landed:e}; {crossed} points crossed; \
         steps {} vs {}",
        past.stats().steps,
        landed.stats().steps
    );
    assert!(crossed > 0, "{crossed}");
    let tol = 1e-9 + 1e-6 * tight.y().amax();
    assert!(e_past <= 0.1 * tol, "{e_past} vs tolerance {tol}");
    assert!(past.stats().steps < landed.stats().steps);
}

/// Stopping after every step (`advance_past_until` with `Break`) takes exactly the
/// steps of one `advance_past` call, bit for bit.
#[test]
fn stopping_after_each_step_changes_nothing() {
    let sys = Chain7::default();
    let start = || Rodas4::new(0.0, SVector::<f64, 7>::repeat(0.2), opts(1e-6, 1e-9)).unwrap();
    let (mut one, mut many) = (start(), start());
    for k in 1..=50 {
        let t = k as f64 * 2e-3;
        if one.t() < t {
            one.advance_past(&sys, t).unwrap();
        }
        while many.t() < t {
            let _ = many
                .advance_past_until(&sys, t, |_, _| ControlFlow::Break(()))
                .unwrap();
        }
        assert_eq!(one.t().to_bits(), many.t().to_bits());
        assert_eq!(one.y(), many.y());
        assert_eq!(read(&one, t), read(&many, t));
    }
    assert_eq!(one.stats(), many.stats());
}
