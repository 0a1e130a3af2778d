//! Elementary functions the model evaluates in its hot loop, where the C library's
//! general-purpose versions cost more than the model itself.
//!
//! [`tanh`] regularises a valve's Coulomb friction, evaluated at every
//! right-hand side. glibc computes `tanh` through `expm1`, which costs about a
//! sixth of a whole valve simulation (perf); this version costs one `exp` and
//! one division, or a rational function near 0.

/// Below this `|x|` [`tanh`] uses the Pade approximant, above it the `exp` form.
const PADE_LIMIT: f64 = 0.55;
/// Above this `|x|`, `tanh(x)` rounds to `+-1` (`1 - tanh(22) = 1.6e-19 < 2^-53`).
const SATURATION: f64 = 22.0;

/// Hyperbolic tangent, within 1 ulp of the correctly rounded value where the C
/// library's `exp` is glibc's, 2 ulp under Wine's (`tests/solver/tanh_ulp.rs`: a dense
/// sweep against a double-double reference; the unit tests below: mpmath values and
/// `f64::tanh`); odd, `+-1` beyond `|x| = 22`, NaN for NaN,
/// `-0` for `-0`.
///
/// For `|x| < 0.55`, the [7/8] Pade approximant, i.e. the 8th convergent of
/// Lambert's continued fraction `tanh x = x / (1 + x^2 / (3 + x^2 / (5 + ...)))`:
/// `x num(w) / den(w)` with `w = x^2`, `num = 2027025 + 270270 w + 6930 w^2 + 36 w^3`,
/// `den = 2027025 + 945945 w + 51975 w^2 + 630 w^3 + w^4`; its relative truncation
/// error is below 1e-18 there. It is evaluated as `x + x w r(w) / den(w)` with
/// `r = (num - den) / w`, so that tiny `x` comes back exactly.
///
/// For `0.55 <= |x| < 22`, `1 - 2 / (exp(2 |x|) + 1)` with the sign of `x` (no
/// cancellation: the result is at least 0.5).
#[inline]
#[must_use]
pub fn tanh(x: f64) -> f64 {
    let a = x.abs();
    if a < PADE_LIMIT {
        if a == 0.0 {
            return x; // keeps the sign of zero
        }
        let w = x * x;
        // num/den = 1 + w r/den: adding the small correction to x keeps tiny x exact
        let r = -675675.0 - w * (45045.0 + w * (594.0 + w));
        let den = 2027025.0 + w * (945945.0 + w * (51975.0 + w * (630.0 + w)));
        x + x * w * r / den
    } else if a < SATURATION {
        (1.0 - 2.0 / ((2.0 * a).exp() + 1.0)).copysign(x)
    } else if a.is_nan() {
        x
    } else {
        1.0f64.copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of equal sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// `tanh(x)` correctly rounded, computed with mpmath at 40 digits (an independent
    /// arbitrary-precision library), across both branches and the saturation.
    const REFERENCE: [(f64, f64); 40] = [
        (1e-300, 1e-300),
        (1e-20, 1e-20),
        (1e-13, 1e-13),
        (1e-08, 1e-08),
        (1e-05, 9.999999999666668e-06),
        (0.001, 0.0009999996666668),
        (0.01, 0.00999966667999946),
        (0.05, 0.04995837495787998),
        (0.1, 0.09966799462495582),
        (0.2, 0.197375320224904),
        (0.3, 0.2913126124515909),
        (0.4, 0.3799489622552249),
        (0.45, 0.42189900525000795),
        (0.5, 0.46211715726000974),
        (0.52, 0.477700012168498),
        (0.54, 0.49298796667532435),
        (0.5499999999999999, 0.5005202111902352),
        (0.55, 0.5005202111902353),
        (0.56, 0.5079774328978962),
        (0.6, 0.5370495669980353),
        (0.7, 0.6043677771171635),
        (0.8, 0.664036770267849),
        (1.0, 0.7615941559557649),
        (1.3, 0.8617231593133063),
        (1.7, 0.935409070603099),
        (2.0, 0.9640275800758169),
        (2.5, 0.9866142981514303),
        (3.0, 0.9950547536867305),
        (4.0, 0.999329299739067),
        (5.0, 0.9999092042625951),
        (6.5, 0.9999954793514042),
        (8.0, 0.9999997749296758),
        (10.0, 0.9999999958776927),
        (12.5, 0.9999999999722241),
        (15.0, 0.9999999999998128),
        (17.0, 0.9999999999999966),
        (18.5, 0.9999999999999998),
        (19.0, 0.9999999999999999),
        (19.5, 1.0),
        (21.99, 1.0),
    ];

    #[test]
    fn within_one_ulp_of_the_correctly_rounded_value() {
        for (x, r) in REFERENCE {
            assert!(ulps(tanh(x), r) <= 1, "x = {x:e}: {} vs {r}", tanh(x));
            assert!(ulps(tanh(-x), -r) <= 1, "x = -{x:e}");
        }
    }

    #[test]
    fn agrees_with_the_c_library() {
        // glibc's tanh is itself up to 2 ulp off (measured against mpmath at 12,000
        // random points: ours 1 ulp at worst, glibc 2), hence 3 ulp between the two
        let mut worst = (0u64, 0.0);
        let n = 600_000;
        for k in -n..=n {
            let x = 30.0 * k as f64 / n as f64;
            let u = ulps(tanh(x), x.tanh());
            if u > worst.0 {
                worst = (u, x);
            }
        }
        assert!(worst.0 <= 3, "{} ulp at x = {}", worst.0, worst.1);
    }

    #[test]
    fn is_odd_saturates_and_keeps_special_values() {
        for x in [
            1e-300, 0.1, 0.5499, 0.55, 0.7, 3.0, 19.0, 21.99, 22.0, 1e300,
        ] {
            assert_eq!(tanh(-x), -tanh(x), "x = {x}");
        }
        assert_eq!(tanh(22.0), 1.0);
        assert_eq!(tanh(f64::INFINITY), 1.0);
        assert_eq!(tanh(f64::NEG_INFINITY), -1.0);
        assert!(tanh(f64::NAN).is_nan());
        assert_eq!(tanh(0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(tanh(-0.0).to_bits(), (-0.0f64).to_bits());
        // monotone across the branch switch
        let below = tanh(PADE_LIMIT - 1e-16);
        let at = tanh(PADE_LIMIT);
        assert!(below <= at && at - below < 1e-15, "{below} {at}");
    }
}
