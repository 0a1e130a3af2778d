//! Rodas5P (`SolverOptions::method`): measured convergence orders on problems with known
//! solutions (the step, the embedded estimate and the dense output), stiff accuracy,
//! tolerance proportionality, and what it shares with Rodas4 (step past, restart).

use crate::problems::*;
use nalgebra::{SVector, Vector1, Vector2};
use rodas::solver::{Method, OdeSystem, Rodas4, SolverOptions};

fn opts<const N: usize>(rtol: f64, atol: f64) -> SolverOptions<N> {
    let mut o = SolverOptions::new(SVector::repeat(atol));
    o.rtol = rtol;
    o.method = Method::Rodas5P;
    o
}

/// `n` fixed steps over [0, 1]: the final error, the largest error norm (the embedded
/// estimate), and the largest error of the dense output at 0.37 of each step.
fn fixed<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    y0: SVector<f64, N>,
    n: usize,
    exact: impl Fn(f64) -> SVector<f64, N>,
) -> (f64, f64, f64) {
    let mut s = Rodas4::new(0.0, y0, opts(1.0, 1.0)).unwrap();
    let h = 1.0 / n as f64;
    let (mut est, mut dense) = (0.0_f64, 0.0_f64);
    for k in 0..n {
        // error norm with rtol = atol = 1: about the RMS of the estimate
        est = est.max(s.step_fixed(sys, h).unwrap());
        let tm = (k as f64 + 0.37) * h;
        dense = dense.max((s.dense_output(tm).unwrap() - exact(tm)).amax());
    }
    ((s.y() - exact(1.0)).amax(), est, dense)
}

/// Observed orders log2(e(h)/e(h/2)) of the three errors for n = 4, 8, .., 64.
fn orders<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    y0: SVector<f64, N>,
    exact: impl Fn(f64) -> SVector<f64, N> + Copy,
) -> [Vec<f64>; 3] {
    let e: Vec<(f64, f64, f64)> = [4, 8, 16, 32, 64]
        .iter()
        .map(|&n| fixed(sys, y0, n, exact))
        .collect();
    println!("errors (global, estimate, dense) {e:?}");
    let ord = |f: fn(&(f64, f64, f64)) -> f64| {
        e.windows(2)
            .map(|w| (f(&w[0]) / f(&w[1])).log2())
            .collect::<Vec<_>>()
    };
    [ord(|x| x.0), ord(|x| x.1), ord(|x| x.2)]
}

/// Global order 5; the local error estimate of order 5 (err ~ h^5: embedded order 4);
/// the dense output's global error of order 5 (interpolation error O(h^5), local order 4).
fn check(name: &str, o: &[Vec<f64>; 3]) {
    println!(
        "{name}: orders global {:?}, estimate {:?}, dense {:?}",
        o[0], o[1], o[2]
    );
    for q in &o[0][1..3] {
        assert!((*q - 5.0).abs() < 0.4, "{name}: global order {q}");
    }
    for q in &o[1][1..] {
        assert!((*q - 5.0).abs() < 0.4, "{name}: estimate order {q}");
    }
    for q in &o[2][1..3] {
        assert!(*q > 4.6, "{name}: dense order {q}");
    }
}

#[test]
fn rodas5p_fifth_order_on_nonautonomous_linear_problem() {
    let o = orders(&Forced, Vector1::new(0.3), |t| {
        Vector1::new(Forced::exact(t, 0.3))
    });
    check("y' = -y + sin t", &o);
}

#[test]
fn rodas5p_fifth_order_on_nonlinear_problem() {
    let o = orders(&NonlinearExp, Vector2::new(1.0, 1.0), NonlinearExp::exact);
    check("nonlinear", &o);
}

#[test]
fn rodas5p_stiff_prothero_robinson_large_steps() {
    let sys = ProtheroRobinson { lambda: 1e6 };
    let (e, _, _) = fixed(&sys, Vector1::new(0.0), 20, |t| {
        Vector1::new(sys.exact(t, 0.0))
    });
    println!("PR lambda=1e6, h=0.05: error {e:e}");
    assert!(e < 1e-8, "{e}");
}

#[test]
fn rodas5p_error_scales_with_rtol_and_takes_fewer_steps_than_rodas4() {
    let sys = Forced;
    let mut errs = vec![];
    for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
        let mut s = Rodas4::new(0.0, Vector1::new(0.3), opts(rtol, rtol)).unwrap();
        s.advance_to(&sys, 10.0).unwrap();
        let e = (s.y()[0] - Forced::exact(10.0, 0.3)).abs();
        let mut o4 = opts(rtol, rtol);
        o4.method = Method::Rodas4;
        let mut s4 = Rodas4::new(0.0, Vector1::new(0.3), o4).unwrap();
        s4.advance_to(&sys, 10.0).unwrap();
        println!(
            "rtol {rtol:e}: error {e:e}, steps {} (Rodas4 {})",
            s.stats().steps,
            s4.stats().steps
        );
        assert!(s.stats().steps < s4.stats().steps, "rtol {rtol}");
        errs.push(e);
    }
    for (i, w) in errs.windows(2).enumerate() {
        assert!(w[1] < w[0] / 10.0, "rtol step {i}: {} -> {}", w[0], w[1]);
    }
    assert!(errs[1] < 1e-5 && errs[2] < 1e-7, "{errs:?}");
}

#[test]
fn rodas5p_steps_past_targets_and_interpolates_them() {
    let sys = Forced;
    let mut s = Rodas4::new(0.0, Vector1::new(0.3), opts(1e-8, 1e-8)).unwrap();
    let mut worst: f64 = 0.0;
    for k in 1..=1000 {
        let t = 1e-3 * k as f64;
        if s.t() < t {
            s.advance_past(&sys, t).unwrap();
        }
        assert!(s.t() >= t);
        let y = s.dense_output(t).unwrap()[0];
        worst = worst.max((y - Forced::exact(t, 0.3)).abs());
    }
    let st = s.stats();
    println!("1,000 targets: {st:?}, worst error {worst:e}");
    assert!(st.steps < 100, "{st:?}");
    assert!(worst < 1e-8, "{worst}");
}
