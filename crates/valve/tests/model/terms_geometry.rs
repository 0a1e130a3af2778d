//! Term tests of the areas (docs/model.md section 4): `As`, `aP0`, `as(x)`, `app(y)`,
//! `aP(y)` against the doc's formulas at hand-picked lifts (seated, inside, at and beyond
//! the strokes), both parameter sets.
use crate::doc::{self, sets};
use std::f64::consts::PI;
use valve::model::geometry::{area_main, area_pilot, area_poppet};

const TOL: f64 = 1e-14;

/// Lifts `f * stroke` plus an offset beyond the ends: the clamp's both sides.
const FRACTIONS: [(f64, f64); 8] = [
    (0.0, -1e-3),
    (0.0, -1e-9),
    (0.0, 0.0),
    (0.013, 0.0),
    (0.37, 0.0),
    (0.81, 0.0),
    (1.0, 0.0),
    (1.0, 2e-6),
];

#[test]
fn as_piston_area() {
    for (set, p) in sets() {
        let want = PI * p.Ds * p.Ds / 4.0;
        assert!(doc::close(p.As(), want, want, TOL), "{set}: As {}", p.As());
    }
    // a number: Ds = 25.5 mm
    assert!((valve::model::Params::default().As() - 5.107_051_557_49e-4).abs() < 1e-15);
}

#[test]
fn ap0_pilot_seat_area() {
    for (set, p) in sets() {
        let want = PI * p.dp * p.dp / 4.0;
        assert!(
            doc::close(p.aP0(), want, want, TOL),
            "{set}: aP0 {}",
            p.aP0()
        );
    }
    assert!((valve::model::Params::default().aP0() - 1.256_637_061_44e-5).abs() < 1e-16);
}

#[test]
fn as_main_opening() {
    for (set, p) in sets() {
        for (f, off) in FRACTIONS {
            let x = f * p.xmax + off;
            let want = doc::as_(&p, x);
            let got: f64 = area_main(&p, x);
            assert!(
                doc::close(got, want, want, TOL),
                "{set}, x {x}: {got} vs {want}"
            );
        }
    }
    // a number: dm = 18 mm, alpha = 45 deg, x = 0.1 mm
    // pi 18e-3 sin(45) 1e-4 - pi sin^2(45) cos(45) 1e-8
    let want = PI * 18e-3 * 0.5f64.sqrt() * 1e-4 - PI * 0.5 * 0.5f64.sqrt() * 1e-8;
    let got: f64 = area_main(&valve::model::Params::default(), 1e-4);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}

#[test]
fn app_pilot_opening() {
    for (set, p) in sets() {
        for (f, off) in FRACTIONS {
            let y = f * p.ymax + off;
            let want = doc::app(&p, y);
            let got: f64 = area_pilot(&p, y);
            assert!(
                doc::close(got, want, want, TOL),
                "{set}, y {y}: {got} vs {want}"
            );
        }
    }
    // a number: dp = 4 mm, beta = 30 deg, y = 0.2 mm
    let want = PI * 4e-3 * 0.5 * 2e-4 - PI * 0.25 * 0.75f64.sqrt() * 4e-8;
    let got: f64 = area_pilot(&valve::model::Params::default(), 2e-4);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}

#[test]
fn ap_poppet_pressure_area() {
    for (set, p) in sets() {
        for (f, off) in FRACTIONS {
            let y = f * p.ymax + off;
            let want = doc::aP(&p, y);
            let got: f64 = area_poppet(&p, y);
            assert!(
                doc::close(got, want, want, TOL),
                "{set}, y {y}: {got} vs {want}"
            );
        }
    }
    // a number: pi (2 mm - 0.2 mm sin(30) cos(30))^2
    let want = PI * (2e-3 - 2e-4 * 0.5 * 0.75f64.sqrt()).powi(2);
    let got: f64 = area_poppet(&valve::model::Params::default(), 2e-4);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}
