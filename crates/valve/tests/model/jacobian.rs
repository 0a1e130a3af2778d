//! The one-pass dual Jacobians against central finite differences.
use nalgebra::{SMatrix, SVector};
use valve::model::{
    derivatives, idx, jacobian, jacobian_along, output_jacobian, outputs, Inputs, Params, State,
    FIRST_SET, N_STATES,
};

/// Typical magnitudes for the FD steps and the error scale.
const XS: [f64; 8] = [1e7, 1e7, 1e7, 1e-4, 1e-2, 1e-4, 1e-2, 1e-7];
const US: [f64; 3] = [1e-5, 1e-4, 1e6];

/// Sample states in every regime for the parameters `p` (the lifts of "mid-stroke"
/// and "near strokes" follow its strokes), for the defaults and the first set.
fn states() -> Vec<(String, Params, State, Inputs)> {
    let mut out = Vec::new();
    for (set, p) in [
        ("defaults", Params::default()),
        ("first set", Params::new(FIRST_SET).unwrap()),
    ] {
        for (name, x, u) in states_of(&p) {
            out.push((format!("{set}, {name}"), p, x, u));
        }
    }
    out
}

fn states_of(p: &Params) -> Vec<(&'static str, State, Inputs)> {
    let u = Inputs {
        av: 1e-5,
        Qp: 3e-4,
        Pt: 2e5,
    };
    let u0 = Inputs {
        av: 0.0,
        Qp: 5e-4,
        Pt: 0.0,
    };
    vec![
        // (not at P = P1 = P2 exactly: the tube law is only C1 at dp = 0, where a
        // central difference of step h has a first-order bias)
        (
            "seated",
            State::from([7.07e5, 7.0e5, 6.9e5, -5e-7, 0.0, -6.5e-7, 0.0, 0.0]),
            Inputs { av: 2e-5, ..u0 },
        ),
        (
            "seated moving",
            State::from([9e5, 8e5, 7e5, -3e-7, -2e-4, -4e-7, -1e-4, -0.4 * p.delta]),
            u,
        ),
        (
            "open",
            State::from([
                1.1457e7, 1.1146e7, 1.0422e7, 1.365e-4, 0.0, 2.86e-5, 0.0, p.delta,
            ]),
            u0,
        ),
        (
            "mid-stroke",
            State::from([
                1.2e7,
                1.1e7,
                1.0e7,
                0.5 * p.xmax,
                0.01,
                0.5 * p.ymax,
                -0.02,
                0.7 * p.delta,
            ]),
            u,
        ),
        (
            "near strokes",
            State::from([
                1.5e7,
                1.3e7,
                1.2e7,
                p.xmax - 1e-6,
                0.05,
                p.ymax + 2e-7,
                1e-3,
                p.delta,
            ]),
            u,
        ),
        (
            "reverse",
            State::from([1e5, 3e5, -1e5, 1e-4, -0.03, 2e-4, 0.05, -p.delta]),
            u,
        ),
    ]
}

/// Central differences of `g` (`R` rows) w.r.t. states and inputs.
fn fd<const R: usize>(
    g: impl Fn(&State, &Inputs) -> SVector<f64, R>,
    x: &State,
    u: &Inputs,
) -> (SMatrix<f64, R, N_STATES>, SMatrix<f64, R, 3>) {
    let mut dx = SMatrix::<f64, R, N_STATES>::zeros();
    for j in 0..N_STATES {
        let h = 1e-7 * (x[j].abs() + XS[j]);
        let (mut a, mut b) = (*x, *x);
        a[j] += h;
        b[j] -= h;
        dx.set_column(j, &((g(&a, u) - g(&b, u)) / (2.0 * h)));
    }
    let mut du = SMatrix::<f64, R, 3>::zeros();
    let ua = u.to_array();
    for j in 0..3 {
        let h = 1e-7 * (ua[j].abs() + US[j]);
        let (mut a, mut b) = (ua, ua);
        a[j] += h;
        b[j] -= h;
        let col = (g(x, &Inputs::from_array(a)) - g(x, &Inputs::from_array(b))) / (2.0 * h);
        du.set_column(j, &col);
    }
    (dx, du)
}

/// Compares exact and FD entries scaled by the variable magnitude (`J_ij s_j`),
/// relative to the largest scaled entry of the row.
fn compare<const R: usize, const C: usize>(
    what: &str,
    exact: &SMatrix<f64, R, C>,
    fd: &SMatrix<f64, R, C>,
    s: &[f64],
) {
    for i in 0..R {
        let row = (0..C)
            .map(|j| (exact[(i, j)] * s[j]).abs())
            .fold(0.0, f64::max);
        for j in 0..C {
            let err = ((exact[(i, j)] - fd[(i, j)]) * s[j]).abs();
            let tol = 1e-5 * ((exact[(i, j)] * s[j]).abs() + 1e-6 * row) + 1e-300;
            assert!(
                err <= tol,
                "{what} ({i},{j}): exact {:e} fd {:e}",
                exact[(i, j)],
                fd[(i, j)]
            );
        }
    }
}

#[test]
fn state_jacobian_matches_finite_differences() {
    for (name, p, x, u) in states() {
        let j = jacobian(&p, &x, &u);
        let f = derivatives(&p, &x, &u);
        assert_eq!(j.f, f, "{name}: f part equals derivatives bit for bit");
        let (dx, du) = fd(|x, u| derivatives(&p, x, u), &x, &u);
        compare(
            &format!("{name} df/dx"),
            &j.dfdx,
            &dx,
            &XS.iter()
                .zip(x.iter())
                .map(|(s, v)| s + v.abs())
                .collect::<Vec<_>>(),
        );
        compare(
            &format!("{name} df/du"),
            &j.dfdu,
            &du,
            &US.iter()
                .zip(u.to_array())
                .map(|(s, v)| s + v.abs())
                .collect::<Vec<_>>(),
        );
    }
}

#[test]
fn jacobian_along_an_input_direction_is_the_full_jacobian_times_it() {
    let du = Inputs {
        av: -2e-4,
        Qp: 3e-3,
        Pt: 1e7,
    };
    for (name, p, x, u) in states() {
        let full = jacobian(&p, &x, &u);
        let along = jacobian_along(&p, &x, &u, &du);
        assert_eq!(along.f, full.f, "{name}: f bit for bit");
        assert_eq!(along.dfdx, full.dfdx, "{name}: df/dx bit for bit");
        let expected = full.dfdu * SVector::<f64, 3>::from(du.to_array());
        for i in 0..N_STATES {
            let scale = expected.abs().max().max(1e-300);
            assert!(
                (along.dfdu_du[i] - expected[i]).abs() <= 1e-14 * scale,
                "{name} row {i}: {} vs {}",
                along.dfdu_du[i],
                expected[i]
            );
        }
    }
}

/// The integrator eliminates the rows `dx/dt = vx`, `dy/dt = vy`
/// (`OdeSystem::KINEMATIC`): their Jacobian rows must be exactly unit vectors.
#[test]
fn kinematic_rows_are_exact_unit_vectors() {
    for (name, p, x, u) in states() {
        let j = jacobian(&p, &x, &u);
        for (row, vel) in [(idx::X, idx::VX), (idx::Y, idx::VY)] {
            for c in 0..N_STATES {
                let want = if c == vel { 1.0 } else { 0.0 };
                assert_eq!(j.dfdx[(row, c)], want, "{name}: J[{row}][{c}]");
            }
            assert_eq!(j.dfdu.row(row).amax(), 0.0, "{name}: df/du row {row}");
            assert_eq!(j.f[row], x[vel], "{name}: f[{row}]");
        }
    }
}

#[test]
fn output_jacobian_matches_finite_differences() {
    for (name, p, x, u) in states() {
        let vec = |x: &State, u: &Inputs| {
            let o = outputs(&p, x, u);
            SVector::<f64, 9>::from([
                o.Q1, o.Q2, o.Qv, o.Qts, o.Qtp, o.Ql, o.Qrv, o.x_lift, o.y_lift,
            ])
        };
        let (o, dx, du) = output_jacobian(&p, &x, &u);
        assert_eq!(o, outputs(&p, &x, &u));
        let (fx, fu) = fd(vec, &x, &u);
        compare(
            &format!("{name} dy/dx"),
            &dx,
            &fx,
            &XS.iter()
                .zip(x.iter())
                .map(|(s, v)| s + v.abs())
                .collect::<Vec<_>>(),
        );
        compare(
            &format!("{name} dy/du"),
            &du,
            &fu,
            &US.iter()
                .zip(u.to_array())
                .map(|(s, v)| s + v.abs())
                .collect::<Vec<_>>(),
        );
    }
}
