//! The valves and curves under test.
#![allow(dead_code)]

use valve::calibrate::fit::model_curve;
use valve::calibrate::{calibrate, Curve, Fit};
use valve::datasheet::{Branch, BAR, LPM};
use valve::model::ParamValues;

/// A valve unlike the defaults: other orifices, springs, piston and seat.
pub fn truth() -> ParamValues {
    let mut v = ParamValues::default();
    for (n, x) in [
        ("d1", 1.05e-3),
        ("d2", 1.7e-3),
        ("kx", 14_000.0),
        ("ky", 55_000.0),
        ("Ds", 24e-3),
        ("dm", 16.5e-3),
        ("xoo", 11e-3),
        ("fc", 1.5e-6),
    ] {
        v.set(n, x).expect("a parameter");
    }
    v
}

/// `truth` with the named parameters back at their defaults: the starting valve
/// of a fit of those (the rest known to the user).
pub fn start(free: &[&str]) -> ParamValues {
    let d = ParamValues::default();
    let mut v = truth();
    for n in free {
        v.set(n, d.get(n).expect("a parameter"))
            .expect("a parameter");
    }
    v
}

/// The flows of a 10-point catalogue curve [L/min].
pub const FLOWS: [f64; 10] = [2.0, 5.0, 10.0, 20.0, 35.0, 50.0, 65.0, 80.0, 100.0, 120.0];

/// The rising curve of `v` at `p_set` [Pa], setting not stated.
pub fn one_curve(v: &ParamValues, p_set: f64) -> Curve {
    let pts: Vec<_> = FLOWS
        .iter()
        .map(|&q| (q * LPM, Branch::Rising, 0))
        .collect();
    model_curve(v, &[p_set], &pts, false).expect("the truth has a curve")
}

/// Rising and falling points at several stated settings [Pa].
pub fn several(v: &ParamValues, p_sets: &[f64]) -> Curve {
    let mut pts = Vec::new();
    for k in 0..p_sets.len() {
        for q in [5.0, 30.0, 60.0, 90.0, 120.0] {
            pts.push((q * LPM, Branch::Rising, k));
        }
        for q in [90.0, 60.0, 30.0, 10.0] {
            pts.push((q * LPM, Branch::Falling, k));
        }
    }
    model_curve(v, p_sets, &pts, true).expect("the truth has a curve")
}

pub fn fit(start: &ParamValues, curve: Curve, free: &[&str]) -> Fit {
    let free: Vec<String> = free.iter().map(|s| s.to_string()).collect();
    calibrate(start, curve, &free, &mut |_| {}).expect("a fit")
}

/// Every parameter the fit calls determined is within `tol` (relative) of `truth`
/// (`p_set` against `p_set`); returns how many there were.
pub fn check_determined(f: &Fit, truth: &ParamValues, p_set: f64, tol: f64) -> usize {
    let mut n = 0;
    for id in f.identified.iter().filter(|i| i.determined()) {
        let want = if id.name == "p_set" {
            p_set
        } else {
            truth.get(id.name).expect("a parameter")
        };
        let rel = (id.value - want) / want;
        assert!(
            rel.abs() <= tol,
            "{} called determined (relative standard error {:.3} %) but fitted {:e}, truth {:e} ({:+.3} %)\n{}",
            id.name,
            100.0 * id.rse,
            id.value,
            want,
            100.0 * rel,
            f.summary()
        );
        n += 1;
    }
    n
}

pub const P160: f64 = 160.0 * BAR;
