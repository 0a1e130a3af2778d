//! Term tests of the force laws (docs/model.md sections 6-7): `Fx` (8)-(9), `Ff` (14),
//! `Fjx`, `Fy` (20), `Fjy` (21) and the stop law, each against the doc's formula
//! (`doc.rs`) at hand-picked velocities, lifts and pressure drops, both parameter sets.
#![allow(non_snake_case)]

use crate::doc::{self, sets};
use std::f64::consts::PI;
use valve::model::forces::{stop, Ff, Fjx, Fjy, Fx, Fy};

const TOL: f64 = 1e-13;
/// Velocities [m/s] across the laminar and turbulent ranges, both signs.
const VELOCITIES: [f64; 11] = [
    0.0, 1e-5, -1e-5, 3e-4, -3e-4, 0.01, -0.01, 0.1, -0.1, 1.5, -1.5,
];
/// Pressure drops [Pa] around and far above `dptr`, both signs.
const DROPS: [f64; 8] = [0.0, 50.0, -3e3, 1e4, 2.7e5, -8e5, 1.1e7, 3.2e7];

#[test]
fn fx_damping_force() {
    for (set, p) in sets() {
        for vx in VELOCITIES {
            let want = doc::Fx(&p, vx);
            let got: f64 = Fx(&p, vx);
            assert!(
                doc::close(got, want, want, TOL),
                "{set}, vx {vx}: {got} vs {want}"
            );
            assert!(got * vx >= 0.0, "{set}, vx {vx}: Fx opposes the motion");
        }
    }
    // a number: the defaults at vx = 0.05 m/s, written out term by term
    let (rho, Ds, a1, Ls, nu, vx) = (870.0, 25.5e-3, 1.6e-6, 15e-3, 32e-6, 0.05);
    let As = PI * Ds * Ds / 4.0;
    let deq2 = 4.0 * a1 / PI;
    let want = rho * As * As * As / (2.0 * a1 * a1)
        * (2.28 * vx * vx + 64.0 * Ls * nu * a1 * vx / (As * deq2));
    let got: f64 = Fx(&valve::model::Params::default(), vx);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}

#[test]
fn ff_coulomb_friction() {
    for (set, p) in sets() {
        for vx in VELOCITIES {
            for P1 in [-2e5, 0.0, 3e5, 1.1e7] {
                let want = doc::Ff(&p, vx, P1);
                let got: f64 = Ff(&p, vx, P1);
                assert!(
                    doc::close(got, want, want, 1e-12),
                    "{set}, vx {vx}, P1 {P1}: {got} vs {want}"
                );
            }
        }
    }
    // a number: Fpr = 3.5 N, fc = 2.2e-6 m2, vs = 3e-4 m/s, P1 = 1e7 Pa, vx = 1e-4 m/s
    let p = doc::distinct();
    let want = (3.5 + 2.2e-6 * 1e7) * (1e-4f64 / 3e-4).tanh();
    let got: f64 = Ff(&p, 1e-4, 1e7);
    assert!(doc::close(got, want, want, 1e-12), "{got} vs {want}");
}

#[test]
fn fjx_main_jet_force() {
    for (set, p) in sets() {
        for f in [0.0, 0.02, 0.5, 1.0] {
            let x = f * p.xmax;
            for dP in DROPS {
                let want = doc::Fjx(&p, x, dP);
                let got: f64 = Fjx(&p, doc::as_(&p, x), dP);
                assert!(
                    doc::close(got, want, want, TOL),
                    "{set}, x {x}, dP {dP}: {got} vs {want}"
                );
                // the doc's equal form rho Qts^2 cos(alpha) / (Cc1 as), where as > 0
                if x > 0.0 {
                    let qts = doc::turb(&p, p.Cds, doc::as_(&p, x), dP);
                    let alt = p.rho * qts * qts * p.alpha.cos() / (p.Cc1 * doc::as_(&p, x));
                    assert!(doc::close(got, alt, alt, 1e-12), "{set}: {got} vs {alt}");
                }
            }
        }
    }
}

#[test]
fn fy_pilot_damping_force() {
    for (set, p) in sets() {
        for f in [0.0, 0.3, 1.0] {
            let y = f * p.ymax;
            for vy in VELOCITIES {
                let want = doc::Fy(&p, y, vy);
                let got: f64 = Fy(&p, doc::aP(&p, y), vy);
                assert!(
                    doc::close(got, want, want, TOL),
                    "{set}, y {y}, vy {vy}: {got} vs {want}"
                );
            }
        }
    }
    // a number: the defaults seated, vy = 0.2 m/s
    let (rho, dp, Cdp, a2, cy, vy) = (870.0, 4e-3, 0.62, 2.5e-7, 21.0, 0.2);
    let aP = PI * dp * dp / 4.0;
    let want = rho * aP * aP * aP / (2.0 * Cdp * Cdp * a2 * a2) * vy * vy + cy * vy;
    let got: f64 = Fy(&valve::model::Params::default(), aP, vy);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}

#[test]
fn fjy_pilot_jet_force() {
    for (set, p) in sets() {
        for f in [0.0, 0.05, 0.5, 1.0] {
            let y = f * p.ymax;
            for dP in DROPS {
                let want = doc::Fjy(&p, y, dP);
                let got: f64 = Fjy(&p, doc::app(&p, y), dP);
                assert!(
                    doc::close(got, want, want, TOL),
                    "{set}, y {y}, dP {dP}: {got} vs {want}"
                );
            }
        }
    }
    // a number: the defaults at y = 0.1 mm, P2 - Pt = 100 bar:
    // 2 (0.62^2 / 0.64) cos(30 deg) app dP^2 / sqrt(dP^2 + 1e8)
    let app = PI * 4e-3 * 0.5 * 1e-4 - PI * 0.25 * 0.75f64.sqrt() * 1e-8;
    let dP = 1e7;
    let want = 2.0 * (0.62 * 0.62 / 0.64) * 0.75f64.sqrt() * app * dP * dP / (dP * dP + 1e8).sqrt();
    let got: f64 = Fjy(&valve::model::Params::default(), app, dP);
    assert!(doc::close(got, want, want, TOL), "{got} vs {want}");
}

#[test]
fn stop_law_pushes_back_with_damping_and_never_pulls() {
    let (lo, hi, k, c) = (-1e-6, 2e-3, 3e8, 5e3);
    // (q, v, expected): written out from max(0, -k (q - lo) - c v) / min(0, -k (q - hi) - c v)
    let cases = [
        (-3e-6, 0.0, 3e8 * 2e-6),
        (-3e-6, -0.01, 3e8 * 2e-6 + 5e3 * 0.01),
        (-3e-6, 0.2, 0.0), // leaving the seat faster than it springs back
        (-3e-6, 0.1e-1, 600.0 - 50.0), // leaving slowly: spring minus damping
        (-1e-6, -1.0, 0.0), // at lo: not in contact
        (1e-3, 1.0, 0.0),  // between
        (2e-3 + 4e-7, 0.0, -3e8 * 4e-7), // beyond hi
        (2e-3 + 4e-7, 0.02, -120.0 - 100.0),
        (2e-3 + 4e-7, -0.01, -120.0 + 50.0),
        (2e-3 + 4e-7, -1.0, 0.0),
    ];
    for (q, v, want) in cases {
        let got: f64 = stop(q, v, lo, hi, k, c);
        assert!(
            (got - want).abs() <= 1e-9 * want.abs().max(1.0),
            "q {q}, v {v}: {got} vs {want}"
        );
        assert_eq!(got, doc::stop(q, v, lo, hi, k, c));
    }
}
