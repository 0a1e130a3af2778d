//! `rodas::math::tanh` against a correctly rounded reference over a dense
//! sweep: the reference is computed in double-double arithmetic (about 106
//! bits) from `expm1` by its Taylor series with argument halving, written here
//! from the definitions (no libm involved), so that its own error is far below
//! half an ulp of a double. The claim held: at most 1 ulp from the correctly
//! rounded value everywhere with glibc's `exp` ([`MAX_ULP`]: both branches, the
//! switch at 0.55, saturation, tiny arguments, and `vx / vs` of the friction law
//! (14) for the default `vs` = 1e-4 m/s at velocities from 1e-9 to 10 m/s).

use rodas::math::tanh;

/// The claim: at most 1 ulp from the correctly rounded value with glibc's `exp`
/// (Linux; measured on x86_64 and aarch64). The `exp` branch (`|x| >= 0.55`) rests
/// on the C library's `exp`: under Wine (msvcrt) 56 of the 1,280,000 results are
/// 2 ulp off (worst 1.61 ulp from the exact value), so elsewhere the bound is 2.
const MAX_ULP: u64 = if cfg!(all(target_os = "linux", target_env = "gnu")) {
    1
} else {
    2
};

/// A double-double number `hi + lo`, `|lo| <= ulp(hi) / 2`.
#[derive(Clone, Copy, Debug)]
struct Dd {
    hi: f64,
    lo: f64,
}

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd {
        hi: s,
        lo: (a - (s - bb)) + (b - bb),
    }
}

/// Veltkamp's split of `a` into two 26-bit halves, `a = hi + lo` exactly.
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// Dekker's exact product `a b = p + e` (no fused multiply-add: the C
/// library's `fma`, which `f64::mul_add` calls on x86_64 without FMA, is not
/// exact everywhere; Wine's is not).
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    Dd {
        hi: p,
        lo: ((ah * bh - p) + ah * bl + al * bh) + al * bl,
    }
}

fn quick(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

impl Dd {
    fn new(x: f64) -> Self {
        Dd { hi: x, lo: 0.0 }
    }
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        let t = two_sum(self.lo, o.lo);
        let s = quick(s.hi, s.lo + t.hi);
        quick(s.hi, s.lo + t.lo)
    }
    fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.hi, o.hi);
        quick(p.hi, p.lo + (self.hi * o.lo + self.lo * o.hi))
    }
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self.add(o.mul(Dd::new(-q1)));
        let q2 = r.hi / o.hi;
        let r = r.add(o.mul(Dd::new(-q2)));
        let q3 = r.hi / o.hi;
        quick(q1, q2).add(Dd::new(q3))
    }
}

/// `expm1(y)` for `0 < y <= 64` in double-double: `r = y / 2^k` with
/// `r < 2^-10`, the Taylor series of `expm1(r)` to 14 terms (truncation below
/// 1e-40 relative), then `k` times `e <- e (e + 2)` (`expm1(2r)` from `expm1(r)`).
fn expm1_dd(y: f64) -> Dd {
    assert!(y > 0.0 && y <= 64.0);
    let mut k = 0;
    let mut r = y;
    while r >= 1.0 / 1024.0 {
        r *= 0.5;
        k += 1;
    }
    let r = Dd::new(r);
    // Horner: r (1 + r/2 (1 + r/3 (1 + ... )))
    let mut s = Dd::new(1.0);
    for n in (2..=15).rev() {
        s = Dd::new(1.0).add(r.mul(s).div(Dd::new(n as f64)));
    }
    let mut e = r.mul(s);
    for _ in 0..k {
        e = e.mul(e.add(Dd::new(2.0)));
    }
    e
}

/// `tanh(x)` in double-double for `x > 0`: `expm1(2x) / (expm1(2x) + 2)`;
/// below 1e-100, `x` itself (`x^3 / 3` is 1e-200 of it).
fn tanh_dd(x: f64) -> Dd {
    assert!(x > 0.0);
    if x < 1e-100 {
        return Dd::new(x);
    }
    if x >= 32.0 {
        return Dd::new(1.0); // 1 - tanh(32) = 3e-28
    }
    let e = expm1_dd(2.0 * x);
    e.div(e.add(Dd::new(2.0)))
}

/// The error of `t` against the exact `r`, in ulps of the correctly rounded
/// value `r.hi`, and the distance in ulps between `t` and `r.hi`.
fn error(t: f64, r: Dd) -> (f64, u64) {
    let up = f64::from_bits(r.hi.to_bits() + 1) - r.hi;
    let down = r.hi - f64::from_bits(r.hi.to_bits() - 1);
    let d = (t - r.hi) - r.lo;
    let ulp = if d > 0.0 { up } else { down };
    let steps = (t.to_bits() as i64 - r.hi.to_bits() as i64).unsigned_abs();
    (d.abs() / ulp, steps)
}

/// The reference itself against known values (mpmath at 40 digits, rounded).
#[test]
fn the_reference_is_correctly_rounded_at_known_points() {
    for (x, r) in [
        (1e-5, 9.999999999666668e-06),
        (0.3, 0.2913126124515909),
        (0.55, 0.5005202111902353),
        (1.0, 0.7615941559557649),
        (5.0, 0.9999092042625951),
        (18.5, 0.9999999999999998),
        (19.0, 0.9999999999999999),
    ] {
        assert_eq!(tanh_dd(x).hi, r, "x = {x}");
    }
    // The low part: the doubling formula tanh 2x = 2 tanh x / (1 + tanh^2 x)
    // holds to double-double precision (a wrong digit past the 16th fails it).
    for x in [1e-3, 0.27, 0.55, 1.3, 4.0] {
        let t = tanh_dd(x);
        let rhs = t.add(t).div(Dd::new(1.0).add(t.mul(t)));
        let d = tanh_dd(2.0 * x).add(Dd {
            hi: -rhs.hi,
            lo: -rhs.lo,
        });
        assert!(d.hi.abs() < 1e-30 * rhs.hi, "x = {x}: {d:?}");
    }
}

#[test]
fn within_one_ulp_of_the_correctly_rounded_value_over_a_dense_sweep() {
    let mut xs: Vec<f64> = Vec::new();
    // Uniform over (0, 25]: both branches and the saturation.
    let n = 400_000;
    xs.extend((1..=n).map(|k| 25.0 * k as f64 / n as f64));
    // Dense around the branch switch at 0.55: 20,000 consecutive doubles each side.
    let b = 0.55f64.to_bits();
    xs.extend((b - 20_000..b + 20_000).map(f64::from_bits));
    // Log-spaced from 1e-300 to 1: tiny arguments.
    let m = 100_000;
    xs.extend((0..m).map(|k| 10f64.powf(-300.0 + 300.0 * k as f64 / m as f64)));
    // The friction law (14): vx / vs at the default vs = 1e-4 m/s, |vx| 1e-9..10 m/s.
    xs.extend((0..m).map(|k| 10f64.powf(-9.0 + 10.0 * k as f64 / m as f64) / 1e-4));
    let (mut worst, mut worst_x, mut off) = (0.0f64, 0.0, [0usize; 4]);
    let mut first_bad = None;
    for &x in &xs {
        let r = tanh_dd(x);
        for (t, sign) in [(tanh(x), 1.0), (-tanh(-x), -1.0)] {
            let (e, steps) = error(t, r);
            off[(steps as usize).min(3)] += 1;
            if steps > MAX_ULP && first_bad.is_none() {
                let x = sign * x;
                first_bad = Some(format!("x = {x}: {t:e} is {steps} ulp from {:e}", r.hi));
            }
            if e > worst {
                (worst, worst_x) = (e, x);
            }
        }
    }
    println!(
        "{} points: worst error {worst:.3} ulp at x = {worst_x:e}; results 0 / 1 / 2 / more ulp from the correctly rounded value: {off:?}",
        xs.len()
    );
    assert!(first_bad.is_none(), "{}", first_bad.unwrap());
}
