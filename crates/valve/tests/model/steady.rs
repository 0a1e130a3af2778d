//! Steady states of S1 (docs/model.md sections 8-9) found by `steady_init` from rest.

use valve::model::steady::{scaled_residual, STEADY_TOL};
use valve::model::{
    derivatives, idx, outputs, rest_state, steady_init, Inputs, Params, State, FIRST_SET, N_STATES,
};

/// The steady state of the defaults at the S1 pump flow with the DCV area `av`.
fn solve(av: f64) -> (Params, Inputs, State) {
    solve_with(Params::default(), av)
}

fn solve_with(p: Params, av: f64) -> (Params, Inputs, State) {
    let u = Inputs {
        av,
        Qp: 5e-4,
        Pt: 0.0,
    };
    let x = steady_init(&p, &u, &rest_state(&u)).expect("steady state");
    (p, u, x)
}

fn near(value: f64, expected: f64, rel: f64, what: &str) {
    assert!(
        (value / expected - 1.0).abs() < rel,
        "{what}: {value} vs {expected}"
    );
}

#[test]
fn dcv_closed_steady_state_of_the_first_set_matches_the_reference_figures() {
    // docs/model.md section 9: the independent solution of the first set, which has the
    // piston free of friction at rest (the first law's tanh(0) = 0): the same equilibrium as
    // the set with its Coulomb friction removed. (With it, steady_init is the rising branch.)
    let free = valve::model::ParamValues {
        fc: 0.0,
        Fpr: 0.0,
        ..FIRST_SET
    };
    let (p, u, x) = solve_with(Params::new(free).unwrap(), 0.0);
    assert!(scaled_residual(&p, &u, &x) <= STEADY_TOL);
    near(x[idx::P], 114.6e5, 0.01, "P");
    near(x[idx::P1], 111.5e5, 0.01, "P1");
    near(x[idx::P2], 104.2e5, 0.01, "P2");
    near(x[idx::X], 0.137e-3, 0.01, "x");
    near(x[idx::Y], 0.029e-3, 0.015, "y");
}

#[test]
fn dcv_closed_steady_state_is_an_open_equilibrium_passing_the_pump_flow() {
    let (p, u, x) = solve(0.0);
    assert!(scaled_residual(&p, &u, &x) <= STEADY_TOL);
    let o = outputs(&p, &x, &u);
    let sum = o.Qv + o.Qts + o.Qtp + o.Ql;
    assert!(((u.Qp - sum) / u.Qp).abs() < 1e-6, "Qp {} vs {}", u.Qp, sum);
    assert!(((o.Qrv - u.Qp) / u.Qp).abs() < 1e-6);
    assert!((o.Q1 - o.Q2).abs() < 1e-9 * u.Qp && (o.Q2 - o.Qtp).abs() < 1e-9 * u.Qp);
    // both parts open, inside their strokes
    assert!(x[idx::X] > 0.0 && x[idx::X] < p.values().xmax);
    assert!(x[idx::Y] > 0.0 && x[idx::Y] < p.values().ymax);
    // every derivative is (nearly) zero
    let f = derivatives(&p, &x, &u);
    assert!(f[idx::X].abs() < 1e-12 && f[idx::Y].abs() < 1e-12);
}

/// docs/model.md section 8: where the friction holds a band of equilibria,
/// `steady_init` takes the rising branch, `z = +delta` (friction against the
/// opening, `Ff = +Fc`), from any guess; every derivative, `dz/dt` too, is zero.
#[test]
fn steady_init_takes_the_rising_branch() {
    for av in [0.0, 2e-5] {
        let (p, u, x) = solve(av);
        assert_eq!(x[idx::Z], p.delta, "av {av}: z on the rising branch");
        let f = derivatives(&p, &x, &u);
        assert_eq!(f[idx::Z], 0.0, "av {av}: dz/dt");
        let mut g = x;
        g[idx::Z] = -p.delta;
        let y = steady_init(&p, &u, &g).expect("steady from the falling side");
        assert_eq!(y[idx::Z], p.delta, "av {av}: from z = -delta");
    }
    // relieving: the friction against the opening adds Fc / As to P (up to the pilot's
    // share of the balance): the rising state lies above the frictionless one
    let (p, u, x) = solve(0.0);
    let mut free = *p.values();
    free.fc = 0.0;
    let pf = Params::new(free).unwrap();
    let xf = steady_init(&pf, &u, &x).expect("frictionless");
    assert!(x[idx::P] > xf[idx::P], "{} vs {}", x[idx::P], xf[idx::P]);
}

#[test]
fn dcv_open_steady_state_is_seated() {
    for p in [Params::default(), Params::new(FIRST_SET).unwrap()] {
        let (p, u, x) = solve_with(p, 2e-5);
        assert!(scaled_residual(&p, &u, &x) <= STEADY_TOL);
        // the DCV passes the pump flow: rho/2 (Qp / (Cdv av))^2 (dptr is small against it)
        let p_open = p.rho / 2.0 * (u.Qp / (p.Cdv * u.av)).powi(2);
        near(x[idx::P], p_open, 0.01, "P");
        assert_eq!(x[idx::P1], x[idx::P]);
        // seated at slight penetration: the net closing force over the stop stiffness
        // (the main piston balanced, the friction on the rising branch pressing it in
        // with Fc = fc P1; P2 = P pushing the poppet up on its seat area)
        let fc = p.Fpr + p.fc * x[idx::P1];
        near(x[idx::X], -(p.kx * p.xoo + fc) / p.kc, 1e-3, "x");
        near(
            x[idx::Y],
            -(p.ky * p.yo - (x[idx::P2] - u.Pt) * p.aP0()) / p.kc,
            0.01,
            "y",
        );
        let o = outputs(&p, &x, &u);
        assert_eq!((o.Qts, o.Qtp), (0.0, 0.0));
        assert!(((u.Qp - o.Qv - o.Ql) / u.Qp).abs() < 1e-6);
    }
}

#[test]
fn the_solution_is_independent_of_the_guess() {
    let (p, u, x) = solve(0.0);
    // from a guess near the closed solution, and from far above it
    for g in [
        x * 1.05,
        State::from([2e7, 2e7, 2e7, 1e-3, 0.0, 5e-4, 0.0, -p.delta]),
    ] {
        let y = steady_init(&p, &u, &g).expect("steady from guess");
        for i in 0..N_STATES {
            assert!(
                (y[i] - x[i]).abs() <= 1e-8 * x[i].abs() + 1e-15,
                "{i}: {} vs {}",
                y[i],
                x[i]
            );
        }
    }
}

#[test]
fn steady_states_along_the_characteristic() {
    // S2-like: DCV closed, several pump flows and set pressures; pressure rises with yo.
    let mut last = 0.0;
    for yo in [1e-3, 2e-3, 3e-3, 4e-3] {
        let p = Params::default().with_yo(yo).unwrap();
        for Qp in [1e-4, 5e-4, 1e-3] {
            let u = Inputs {
                av: 0.0,
                Qp,
                Pt: 0.0,
            };
            let x = steady_init(&p, &u, &rest_state(&u))
                .unwrap_or_else(|e| panic!("yo {yo} Qp {Qp}: {e}"));
            let o = outputs(&p, &x, &u);
            assert!(((o.Qrv - Qp) / Qp).abs() < 1e-6);
            if Qp == 5e-4 {
                assert!(x[idx::P] > last, "yo {yo}");
                last = x[idx::P];
            }
        }
    }
}

#[test]
fn failure_is_an_error_with_a_message() {
    let p = Params::default();
    let u = Inputs {
        av: -1.0,
        Qp: 5e-4,
        Pt: 0.0,
    };
    let e = steady_init(&p, &u, &rest_state(&u)).unwrap_err();
    assert!(e.to_string().contains("av"), "{e}");
    let u = Inputs::default();
    let e = steady_init(&p, &u, &State::repeat(f64::NAN)).unwrap_err();
    assert!(e.to_string().contains("not finite"), "{e}");
}

#[test]
fn scaled_residual_is_the_max_of_the_weighted_derivatives() {
    // steady::scaled_residual's documented weights: each cavity's flow imbalance V f / B over
    // |Qp| + 1e-5 m3/s, each velocity over 1e-3 m/s, each net force m a over the force of
    // 1e7 Pa on As (piston) or aP0 (poppet)
    let p = Params::default();
    let u = Inputs {
        av: 1e-5,
        Qp: 4e-4,
        Pt: 1e5,
    };
    for x in [
        rest_state(&u),
        State::from([1.1e7, 1.05e7, 1.0e7, 1e-4, 2e-3, 2e-5, -1e-3, 0.4 * p.delta]),
    ] {
        let mut f = derivatives(&p, &x, &u);
        // the rising branch: the row of z is `delta - z` [m], over delta
        f[idx::Z] = p.delta - x[idx::Z];
        let qs = u.Qp.abs() + 1e-5;
        let w = [
            p.V / p.B / qs,
            p.V1 / p.B / qs,
            p.V2 / p.B / qs,
            1e3,
            p.ms / (p.As() * 1e7),
            1e3,
            p.my / (p.aP0() * 1e7),
            1.0 / p.delta,
        ];
        let want = (0..N_STATES)
            .map(|i| (w[i] * f[i]).abs())
            .fold(0.0, f64::max);
        let got = scaled_residual(&p, &u, &x);
        assert!(want > 1e-3, "a state far from equilibrium: {want}");
        assert!((got / want - 1.0).abs() < 1e-12, "{got} vs {want}");
    }
}
