//! The S1 and S3 figures against a Radau5 solution at rtol 1e-10 with the
//! figures extracted by the test's own code; the steady state after loading
//! against the independent steady-state solver; the first set against the
//! figures an independent solution of the model gave.

use super::candidate::first_set;
use super::common::{first_sheet, params, sheet, BAR, LPM};
use super::oracle;
use super::statics;
use valve::datasheet::Transient;
use valve::model::{idx, Params};
use valve::scenario;

fn compare(t: &Transient, points: &[oracle::Point]) {
    let r = &oracle::figures(points);
    let e = |what: &str, a: f64, b: f64, tol: f64| {
        println!("  {what:<28} engine {a:>12.6}  Radau5 {b:>12.6}");
        assert!(
            (a - b).abs() <= tol,
            "{what}: engine {a} vs Radau5 {b} (tolerance {tol})"
        );
    };
    let (pilot, main) = (
        t.pilot.expect("pilot lifts"),
        t.main.expect("main stage lifts"),
    );
    e(
        "P with the DCV open [bar]",
        t.p_open / BAR,
        r.p_open / BAR,
        0.005,
    );
    e(
        "P at 0.55 s [bar]",
        t.p_steady / BAR,
        r.p_steady / BAR,
        0.005,
    );
    e("peak P [bar]", t.p_peak / BAR, r.p_peak / BAR, 0.05);
    // The peak is flat: its time is defined to within the time P stays within
    // the pressure tolerance of it. The reference's P at the engine's peak time
    // must be its peak.
    e("peak time [ms]", t.t_peak * 1e3, r.t_peak * 1e3, 0.1);
    let p_at = oracle::at(points, t.t_peak, idx::P);
    e(
        "reference P at that time [bar]",
        p_at / BAR,
        r.p_peak / BAR,
        0.05,
    );
    e(
        "overshoot [%]",
        100.0 * t.overshoot,
        100.0 * r.overshoot,
        0.05,
    );
    e(
        "rise time 10-90 % [ms]",
        t.t_rise * 1e3,
        r.t_rise * 1e3,
        0.01,
    );
    e(
        "2 % settling [ms]",
        t.t_settle * 1e3,
        r.t_settle * 1e3,
        0.02,
    );
    e("pilot lifts [ms]", pilot.t * 1e3, r.t_pilot * 1e3, 0.005);
    e("pilot lifts at [bar]", pilot.P / BAR, r.p_pilot / BAR, 0.2);
    e("main stage lifts [ms]", main.t * 1e3, r.t_main * 1e3, 0.005);
    e(
        "main stage lifts at [bar]",
        main.P / BAR,
        r.p_main / BAR,
        0.2,
    );
    assert_eq!(
        t.pilot_first(),
        r.t_pilot < r.t_main,
        "which stage lifts first"
    );
}

#[test]
fn s1_figures_match_a_radau5_solution() {
    let t = sheet().s1.as_ref().expect("S1 runs");
    let r = oracle::radau(params(), scenario::s1_inputs, &[0.0, 0.1, 0.12, 0.9]);
    println!("S1 of the candidate:");
    compare(t, &r);
}

#[test]
fn s3_figures_match_a_radau5_solution() {
    let t = sheet()
        .s3
        .as_ref()
        .expect("S3 computed")
        .as_ref()
        .expect("S3 runs");
    let r = oracle::radau(params(), scenario::s3_inputs, &[0.0, 0.1, 0.9]);
    println!("S3 of the candidate:");
    compare(t, &r);
}

/// After the loading transient the valve rests in a steady state at 30 L/min, held
/// by the friction: the pressures, the lifts and the pilot flow of S1 at 0.55 s are
/// the independent solver's with the friction force S1 rests with, `Fc z / delta`
/// (the sign `z / delta` of `statics::solve`).
#[test]
fn s1_steady_state_and_pilot_flow_match_the_independent_solver() {
    let t = sheet().s1.as_ref().expect("S1 runs");
    let held = t.x_steady[idx::Z] / params().values().delta;
    assert!(held.abs() <= 1.0, "z / delta = {held}");
    let r = statics::solve(params().values(), 30.0 * LPM, held);
    let x = &t.x_steady;
    println!(
        "S1 at 0.55 s: {x:?}, pilot flow {:.5} L/min\nindependent: {r:?}",
        t.out_steady.Qtp / LPM
    );
    for (a, b) in [(x[idx::P], r.P), (x[idx::P1], r.P1), (x[idx::P2], r.P2)] {
        assert!((a - b).abs() < 0.01 * BAR, "pressure {a} vs {b}");
    }
    assert!(
        (x[idx::X] - r.x).abs() < 1e-7 && (x[idx::Y] - r.y).abs() < 1e-8,
        "lifts"
    );
    assert!(
        (t.out_steady.Qtp - r.Qtp).abs() < 1e-4 * r.Qtp,
        "pilot flow"
    );
}

/// The first set: what an independent implementation of the same equations
/// measured (override 28, 19, 15 % at 100, 200, 315 bar; P 110.5 -> 138.7 bar at
/// 100 bar; least damping ratio -0.09 at 315 bar, 120 L/min; in S1 the main stage
/// lifting at ~40 bar, ~6 ms before the pilot; S1 peak near 129 bar at ~0.121 s,
/// settled within 2 % by ~0.127 s at ~114.6 bar), to the digits given.
#[test]
fn first_set_reproduces_an_independent_solution() {
    let s = first_sheet();
    let c100 = s.at_setting(100.0 * BAR).expect("100 bar");
    let ovr = |b: f64| 100.0 * s.at_setting(b * BAR).expect("setting").override_();
    println!(
        "override {:.2} / {:.2} / {:.2} %",
        ovr(100.0),
        ovr(200.0),
        ovr(315.0)
    );
    assert!(
        (ovr(100.0) - 28.0).abs() < 0.5
            && (ovr(200.0) - 19.0).abs() < 0.5
            && (ovr(315.0) - 15.0).abs() < 0.5
    );
    let (p1, p120) = (
        c100.rising[0].P() / BAR,
        c100.rated().expect("rated").P() / BAR,
    );
    println!("P at 100 bar: {p1:.2} -> {p120:.2} bar");
    assert!((p1 - 110.5).abs() < 0.05 && (p120 - 138.7).abs() < 0.05);
    let w =
        s.t3.iter()
            .find(|p| (p.setting - 315.0 * BAR).abs() < 1.0 && (p.Qp - 120.0 * LPM).abs() < 1e-9)
            .expect("grid point");
    println!("least damping ratio at 315 bar, 120 L/min: {:.4}", w.zeta());
    assert!((w.zeta() - (-0.09)).abs() < 0.01);
    let t = s.s1.as_ref().expect("S1 runs");
    let (pilot, main) = (t.pilot.expect("pilot"), t.main.expect("main"));
    println!(
        "S1: main stage at {:.2} bar, {:.3} ms before the pilot",
        main.P / BAR,
        (pilot.t - main.t) * 1e3
    );
    assert!(!t.pilot_first());
    assert!((main.P / BAR - 40.0).abs() < 1.0 && ((pilot.t - main.t) * 1e3 - 6.0).abs() < 0.5);
    println!(
        "S1: peak {:.2} bar at {:.4} s, settled {:.4} s at {:.2} bar",
        t.p_peak / BAR,
        t.t_peak,
        t.t_settle,
        t.p_steady / BAR
    );
    assert!((t.p_peak / BAR - 129.0).abs() < 1.0 && (t.t_peak - 0.121).abs() < 1e-3);
    // Settled: the independent solution's ~114.6 bar at ~0.127 s had the first friction law,
    // whose piston crept to the friction-free state; the presliding law holds it inside the
    // friction band, 114.42 bar at 0.1265 s (the oracle of tests/python/oracle follows the
    // new law independently: test_oracle_transients.py, the first set within 0.01 bar).
    assert!((t.t_settle - 0.1265).abs() < 1e-3 && (t.p_steady / BAR - 114.42).abs() < 0.1);
    // And the first set's own yo (2 mm) gives the setting ky yo / aP0 = 99.0 bar.
    let p = Params::new(first_set()).expect("valid");
    assert!(
        (s.setting - p.ky * p.yo / p.aP0()).abs() < 1e-6 && (s.setting / BAR - 99.03).abs() < 0.01
    );
}
