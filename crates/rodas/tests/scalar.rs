//! The `Scalar` interface the model is written against: the `f64` implementation equals
//! the standard functions, and the non-smooth helpers take the documented branch at and
//! around their kinks, for `f64` and `Dual` (value and derivative).
//! `cargo test -p rodas --test scalar`.
use rodas::dual::{Dual, Scalar};

type D = Dual<1>;

#[test]
fn f64_scalar_is_the_standard_arithmetic() {
    for x in [1e-300, 0.3, 2.0, 7.5e6] {
        assert_eq!(Scalar::sqrt(x), x.sqrt());
        assert_eq!(Scalar::recip(x), 1.0 / x);
        assert_eq!(Scalar::recip(-x), -1.0 / x);
        assert_eq!(Scalar::abs(-x), x);
        assert_eq!(Scalar::abs(x), x);
        assert_eq!(<f64 as Scalar>::cst(x), x);
        assert_eq!(Scalar::re(x), x);
    }
    // tanh is rodas::math::tanh: within a few ulp of the standard one
    for x in [-3.0f64, -0.4, 1e-3, 0.2, 0.9, 5.0] {
        let t: f64 = Scalar::tanh(x);
        assert!(
            (t - x.tanh()).abs() <= 4.0 * f64::EPSILON * x.tanh().abs(),
            "{x}"
        );
    }
}

#[test]
fn max0_min0_take_the_constant_branch_at_zero() {
    for (x, max, min) in [(-2.0, 0.0, -2.0), (0.0, 0.0, 0.0), (3.0, 3.0, 0.0)] {
        assert_eq!(Scalar::max0(x), max);
        assert_eq!(Scalar::min0(x), min);
        // derivative: 1 on the active linear branch, 0 on the constant one (at 0 too)
        let d = D::var(x, 0);
        assert_eq!(
            d.max0().eps[0],
            if x > 0.0 { 1.0 } else { 0.0 },
            "max0 at {x}"
        );
        assert_eq!(
            d.min0().eps[0],
            if x < 0.0 { 1.0 } else { 0.0 },
            "min0 at {x}"
        );
    }
}

#[test]
fn clamp_re_is_linear_on_the_closed_interval() {
    let (lo, hi) = (-1.0, 2.0);
    for (x, want, slope) in [
        (-3.0, lo, 0.0),
        (lo, lo, 1.0),
        (0.5, 0.5, 1.0),
        (hi, hi, 1.0),
        (5.0, hi, 0.0),
    ] {
        assert_eq!(Scalar::clamp_re(x, lo, hi), want);
        let d = D::var(x, 0).clamp_re(lo, hi);
        assert_eq!((d.re, d.eps[0]), (want, slope), "clamp_re at {x}");
    }
}

#[test]
fn dual_abs_has_slope_plus_one_at_zero() {
    for (x, slope) in [(-2.0, -1.0), (0.0, 1.0), (1.5, 1.0)] {
        let d = D::var(x, 0).abs();
        assert_eq!((d.re, d.eps[0]), (f64::abs(x), slope), "abs at {x}");
    }
}
