//! The set pressure against the independent static solver (`statics.rs`, written from
//! the documentation, no code shared with the library): the `yo` the library solves for
//! `p_set` at `Q_set` must put the rising steady state at `Q_set` on `p_set`; the default
//! `yo` of the parameter table is the one for the default pair; unreachable pairs are
//! errors that name the reachable range.

use super::statics;
use valve::datasheet::set_pressure::{self, solve_for};
use valve::model::{ParamValues, Params, YO_DEFAULT, YO_MAX};

use valve::datasheet::{BAR, LPM};

/// Parameter sets other than the defaults: other orifices, springs, piston.
fn variants() -> Vec<(&'static str, ParamValues)> {
    let d = ParamValues::default();
    vec![
        ("defaults", d),
        (
            "orifices d1 0.8 mm, d2 1.2 mm",
            ParamValues {
                d1: 0.8e-3,
                d2: 1.2e-3,
                ..d
            },
        ),
        (
            "pilot spring 30 kN/m, seat 3.5 mm",
            ParamValues {
                ky: 30e3,
                dp: 3.5e-3,
                ..d
            },
        ),
        (
            "piston 22 mm, main spring 12 kN/m",
            ParamValues {
                Ds: 22e-3,
                kx: 12e3,
                ..d
            },
        ),
    ]
}

#[test]
fn the_solved_yo_puts_the_independent_rising_steady_state_on_p_set() {
    for (name, v) in variants() {
        for bar in [50.0, 100.0, 200.0, 315.0] {
            for q in [1.0 * LPM, 5.0 * LPM] {
                let s = solve_for(&v, bar * BAR, q)
                    .unwrap_or_else(|e| panic!("{name}, {bar} bar, {} L/min: {e}", q / LPM));
                let w = ParamValues { yo: s.yo, ..v };
                let indep = statics::solve(&w, q, 1.0);
                println!(
                    "{name}: p_set {bar} bar at {:.0} L/min: yo = {:.4} mm, independent P = {:.6} bar",
                    q / LPM,
                    s.yo * 1e3,
                    indep.P / BAR
                );
                assert!(
                    (indep.P - bar * BAR).abs() < 1e-6 * bar * BAR,
                    "{name}: {bar} bar: independent P = {} Pa",
                    indep.P
                );
                // The set pressure is not the pilot balance: several bar apart.
                let balance = v.ky * s.yo / (std::f64::consts::PI * v.dp * v.dp / 4.0);
                assert!((balance - bar * BAR).abs() > 0.5 * BAR, "{name}: {bar} bar");
            }
        }
    }
}

#[test]
fn the_default_yo_is_the_default_set_pressure() {
    let v = ParamValues::default();
    assert_eq!((v.p_set, v.Q_set), (100.0 * BAR, LPM));
    let s = set_pressure::solve(&v).expect("reachable");
    assert!((s.yo / YO_DEFAULT - 1.0).abs() < 1e-12, "yo = {}", s.yo);
    assert_eq!(v.yo, YO_DEFAULT);
    assert!(s.solves <= 8, "{} steady solves", s.solves);
}

#[test]
fn unreachable_set_pressures_name_the_reachable_range() {
    let v = ParamValues::default();
    // Below the valve with no precompression, above the longest one.
    let lo = statics::solve(&ParamValues { yo: 0.0, ..v }, LPM, 1.0).P;
    let hi = statics::solve(&ParamValues { yo: YO_MAX, ..v }, LPM, 1.0).P;
    for p_set in [0.5 * lo, 1.02 * hi] {
        let e = solve_for(&v, p_set, LPM).expect_err("unreachable");
        let msg = e.to_string();
        println!("{msg}");
        let (rlo, rhi) = (e.range.0.expect("low end"), e.range.1.expect("high end"));
        assert!((rlo - lo).abs() < 1e-6 * lo && (rhi - hi).abs() < 1e-6 * hi);
        assert!(
            msg.contains(&format!("{:.2}", lo / BAR)) && msg.contains(&format!("{:.2}", hi / BAR))
        );
    }
    // A valve that chatters at its set point has none: the first set's pilot at 315 bar.
    let first = valve::model::FIRST_SET;
    let e = solve_for(&first, 315.0 * BAR, LPM).expect_err("unstable");
    assert!(e.reason.contains("unstable"), "{e}");
    // Not finite, not positive.
    for (p, q) in [(f64::NAN, LPM), (100.0 * BAR, 0.0), (-1.0, LPM)] {
        assert!(solve_for(&v, p, q).is_err());
    }
}

#[test]
fn p_set_of_reads_the_set_pressure_back() {
    let v = set_pressure::at(&ParamValues::default(), 200.0 * BAR).expect("reachable");
    let p = Params::new(v).expect("valid");
    let back = set_pressure::p_set_of(&p).expect("a steady state");
    assert!((back - 200.0 * BAR).abs() < 1e-2, "{back}");
}
