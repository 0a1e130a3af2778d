//! Parameters (MODEL.md section 8): raw named values, and the validated [`Params`].
#![allow(non_snake_case)]

use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use std::fmt;

/// The description of one parameter, for the FMU's model description and messages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Name, exactly as in MODEL.md.
    pub name: &'static str,
    /// SI unit, e.g. "kg/m3".
    pub unit: &'static str,
    /// Default (start) value.
    pub default: f64,
    /// Meaning and the paper's equation numbers.
    pub description: &'static str,
    /// Whether it may change after initialisation (only `yo`).
    pub tunable: bool,
}

/// One table generates the struct, its `Default`, `PARAM_SPECS`, `get` and `set`,
/// so that names, units and defaults cannot drift apart.
macro_rules! params_table {
    ($( $name:ident = $default:expr, $unit:literal, $tunable:expr, $desc:literal; )*) => {
        /// Raw parameter values by MODEL.md name (SI). Not validated: build a
        /// [`Params`] with [`Params::new`] to use them.
        #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(default)]
        pub struct ParamValues {
            $(
                #[doc = concat!($desc, " [", $unit, "]")]
                pub $name: f64,
            )*
        }

        impl Default for ParamValues {
            /// MODEL.md section 8 defaults.
            fn default() -> Self {
                Self { $( $name: $default, )* }
            }
        }

        /// All parameters in MODEL.md table order.
        pub const PARAM_SPECS: [ParamSpec; 39] = [
            $( ParamSpec {
                name: stringify!($name),
                unit: $unit,
                default: $default,
                description: $desc,
                tunable: $tunable,
            }, )*
        ];

        impl ParamValues {
            /// The value of the parameter `name`, `None` if there is none.
            #[must_use]
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( stringify!($name) => Some(self.$name), )*
                    _ => None,
                }
            }

            /// Sets the parameter `name` (no range check: see [`Params::new`]).
            pub fn set(&mut self, name: &str, v: f64) -> Result<(), ParamError> {
                match name {
                    $( stringify!($name) => { self.$name = v; Ok(()) } )*
                    _ => Err(ParamError {
                        name: name.to_string(),
                        value: v,
                        reason: "no such parameter".to_string(),
                    }),
                }
            }
        }
    };
}

params_table! {
    rho = 870.0, "kg/m3", false, "oil density, (2)-(5), (8), (16), (18), (20)";
    nu = 32e-6, "m2/s", false, "kinematic viscosity (ISO VG 32, 40 C), (2), (8), (16)";
    B = 1.4e9, "Pa", false, "effective bulk modulus, (1), (15), (17)";
    Ds = 20e-3, "m", false, "main piston diameter (As = pi Ds^2/4), (1), (7)";
    ms = 0.1, "kg", false, "main piston mass (the paper's mx), (7)";
    kx = 5000.0, "N/m", false, "main spring stiffness, (7)";
    xoo = 10e-3, "m", false, "main spring precompression, (7)";
    xmax = 5e-3, "m", false, "main piston stroke, (7), as(x)";
    dm = 16e-3, "m", false, "main seat diameter, as(x) (22 form)";
    alpha = FRAC_PI_4, "rad", false, "main seat half angle (45 deg), as(x), Fjx";
    Cds = 0.62, "1", false, "main stage discharge coefficient, (4)";
    Cc1 = 0.64, "1", false, "main stage jet contraction coefficient, Fjx";
    a1 = 6.3e-7, "m2", false, "flow area across the piston circumference, (8)-(9)";
    Ls = 15e-3, "m", false, "piston sealing length, (8)-(9)";
    fc = 1e-6, "m2", false, "Coulomb friction per unit P1, (14)";
    Fpr = 0.0, "N", false, "seal preload friction, (14)";
    vs = 1e-4, "m/s", false, "friction regularisation velocity, (14)";
    d1 = 1.0e-3, "m", false, "damping orifice 1 diameter, (2)";
    L1 = 3e-3, "m", false, "damping orifice 1 length, (2)";
    d2 = 0.8e-3, "m", false, "damping orifice 2 diameter, (16)";
    L2 = 2e-3, "m", false, "damping orifice 2 length, (16)";
    dp = 3e-3, "m", false, "pilot seat diameter, (17), (19), (22), (23)";
    beta = 0.5235987755982988, "rad", false, "pilot poppet half angle (30 deg), (21)-(23)";
    my = 5e-3, "kg", false, "pilot poppet mass, (19)";
    ky = 35000.0, "N/m", false, "pilot spring stiffness, (19)";
    yo = 2e-3, "m", true, "pilot spring precompression (sets the pressure: ~99 bar), (19)";
    ymax = 1e-3, "m", false, "pilot stroke, (19), (22)";
    Cdp = 0.62, "1", false, "pilot discharge coefficient, (18), (20), (21)";
    Cc2 = 0.64, "1", false, "pilot jet contraction coefficient, (21)";
    a2 = 2.5e-7, "m2", false, "flow area across the poppet guide, (20)";
    cy = 20.0, "N.s/m", false, "added pilot damping, (20)";
    V = 1e-4, "m3", false, "inlet cavity volume, (1)";
    V1 = 2e-5, "m3", false, "first cavity volume (above the piston), (15)";
    V2 = 2e-6, "m3", false, "second cavity volume (pilot), (17)";
    kl = 1e-13, "m3/(s.Pa)", false, "inlet-to-tank leakage coefficient, (5)";
    Cdv = 0.62, "1", false, "DCV discharge coefficient, (3)";
    dptr = 1e4, "Pa", false, "turbulent-law transition pressure, (3), (4), (18), (21)";
    kc = 1e8, "N/m", false, "stop stiffness, (7), (19)";
    zc = 1.0, "1", false, "stop damping ratio, (7), (19)";
}

/// A parameter value that was rejected, or an unknown parameter name.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's name.
    pub name: String,
    /// The rejected value.
    pub value: f64,
    /// Why, e.g. "must be > 0 [N/m]".
    pub reason: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter {} = {}: {}",
            self.name, self.value, self.reason
        )
    }
}

impl std::error::Error for ParamError {}

/// Validated parameters and the constants derived from them (precomputed once,
/// so that the hot path has no `powf`, no trigonometry and few divisions).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ParamValues", into = "ParamValues")]
pub struct Params {
    values: ParamValues,
    pub(crate) d: Derived,
}

/// Constants derived from [`ParamValues`]; see MODEL.md sections 3-7.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Derived {
    /// `As = pi Ds^2/4` [m2].
    pub As: f64,
    /// `aP0 = pi dp^2/4` [m2].
    pub aP0: f64,
    /// `sqrt(2/rho)` [sqrt(m3/kg)].
    pub sqrt2rho: f64,
    /// `dptr^2` [Pa2].
    pub dptr2: f64,
    /// Damping orifices 1 and 2 (tube law).
    pub tube1: TubeConst,
    pub tube2: TubeConst,
    /// `as(x) = ga1 xs - ga2 xs^2`: `pi dm sin(alpha)`, `pi sin^2(alpha) cos(alpha)`.
    pub ga1: f64,
    pub ga2: f64,
    /// `app(y) = gp1 ys - gp2 ys^2`: `pi dp sin(beta)`, `pi sin^2(beta) cos(beta)`.
    pub gp1: f64,
    pub gp2: f64,
    /// `sin(beta) cos(beta)` (23).
    pub sbcb: f64,
    /// `Fx = fx2 vx|vx| + fx1 vx` (8)-(9).
    pub fx2: f64,
    pub fx1: f64,
    /// `Fjx = cjx as dp^2 / sqrt(dp^2 + dptr^2)`, `cjx = 2 Cds^2 cos(alpha) / Cc1`.
    pub cjx: f64,
    /// `Fy = fy2 aP^3 vy|vy| + cy vy`, `fy2 = rho / (2 Cdp^2 a2^2)` (20).
    pub fy2: f64,
    /// `Fjy = cjy app dp^2 / sqrt(dp^2 + dptr^2)`, `cjy = 2 Cdp^2 cos(beta) / Cc2` (21).
    pub cjy: f64,
    /// Stop damping `cx = 2 zc sqrt(kc ms)`, `cyc = 2 zc sqrt(kc my)` [N.s/m].
    pub cx: f64,
    pub cyc: f64,
    /// `1/ms`, `1/my` [1/kg].
    pub inv_ms: f64,
    pub inv_my: f64,
    /// Turbulent-law factors `Cd sqrt(2/rho)` of the DCV, main stage and pilot.
    pub kv: f64,
    pub ks: f64,
    pub kp: f64,
}

/// Constants of the closed-form tube law of MODEL.md section 3:
/// `Q = c dp / (K + sqrt(K^2 + e |dp|))`, `c = 4 A / rho`, `K = 64 L nu / d^2`,
/// `e = 18.24 / rho`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TubeConst {
    pub c: f64,
    pub K: f64,
    pub K2: f64,
    pub e: f64,
}

impl TubeConst {
    /// The constants of a tube of diameter `d`, length `L` [m] for oil `nu` [m2/s], `rho` [kg/m3].
    #[must_use]
    pub fn new(d: f64, L: f64, nu: f64, rho: f64) -> Self {
        let A = PI * d * d / 4.0;
        let K = 64.0 * L * nu / (d * d);
        Self {
            c: 4.0 * A / rho,
            K,
            K2: K * K,
            e: 18.24 / rho,
        }
    }
}

impl Derived {
    fn new(p: &ParamValues) -> Self {
        let As = PI * p.Ds * p.Ds / 4.0;
        let aP0 = PI * p.dp * p.dp / 4.0;
        let sqrt2rho = (2.0 / p.rho).sqrt();
        let (sa, ca) = p.alpha.sin_cos();
        let (sb, cb) = p.beta.sin_cos();
        let fx = p.rho * As * As * As / (2.0 * p.a1 * p.a1);
        // 64 Ls nu a1 / (As deq^2) with deq^2 = 4 a1 / pi
        let lam = 64.0 * p.Ls * p.nu * p.a1 / (As * 4.0 * p.a1 / PI);
        Self {
            As,
            aP0,
            sqrt2rho,
            dptr2: p.dptr * p.dptr,
            tube1: TubeConst::new(p.d1, p.L1, p.nu, p.rho),
            tube2: TubeConst::new(p.d2, p.L2, p.nu, p.rho),
            ga1: PI * p.dm * sa,
            ga2: PI * sa * sa * ca,
            gp1: PI * p.dp * sb,
            gp2: PI * sb * sb * cb,
            sbcb: sb * cb,
            fx2: fx * 2.28,
            fx1: fx * lam,
            cjx: 2.0 * p.Cds * p.Cds * ca / p.Cc1,
            fy2: p.rho / (2.0 * p.Cdp * p.Cdp * p.a2 * p.a2),
            cjy: 2.0 * p.Cdp * p.Cdp * cb / p.Cc2,
            cx: 2.0 * p.zc * (p.kc * p.ms).sqrt(),
            cyc: 2.0 * p.zc * (p.kc * p.my).sqrt(),
            inv_ms: 1.0 / p.ms,
            inv_my: 1.0 / p.my,
            kv: p.Cdv * sqrt2rho,
            ks: p.Cds * sqrt2rho,
            kp: p.Cdp * sqrt2rho,
        }
    }
}

/// What a single parameter must satisfy.
#[derive(Clone, Copy)]
enum Rule {
    Positive,
    NonNegative,
    /// In (0, 1].
    Coefficient,
    /// In (0, pi/2).
    Angle,
}

/// The rule of each parameter, in table order.
fn rule(name: &str) -> Rule {
    match name {
        "xoo" | "fc" | "Fpr" | "yo" | "cy" | "kl" => Rule::NonNegative,
        "Cds" | "Cc1" | "Cdp" | "Cc2" | "Cdv" => Rule::Coefficient,
        "alpha" | "beta" => Rule::Angle,
        _ => Rule::Positive,
    }
}

fn err(spec: &ParamSpec, value: f64, reason: &str) -> ParamError {
    ParamError {
        name: spec.name.to_string(),
        value,
        reason: format!("{reason} [{}]", spec.unit),
    }
}

impl Params {
    /// Validates `values` and precomputes the derived constants.
    ///
    /// Rules, checked in MODEL.md table order; the error names the first
    /// parameter that breaks one:
    /// - every value finite (no NaN, no infinity);
    /// - `xoo`, `fc`, `Fpr`, `yo`, `cy`, `kl` >= 0 (zero: no preload, no friction,
    ///   no added damping, no leakage);
    /// - the coefficients `Cds`, `Cc1`, `Cdp`, `Cc2`, `Cdv` in (0, 1];
    /// - the angles `alpha`, `beta` in (0, pi/2);
    /// - everything else > 0 (density, viscosity, bulk modulus, diameters,
    ///   lengths, strokes, masses, stiffnesses, areas `a1`, `a2`, volumes,
    ///   `vs`, `dptr`, `kc`, `zc`);
    /// - then the rules between parameters: `xmax < dm / sin(2 alpha)` (named
    ///   `xmax`: the main area must grow over the whole stroke),
    ///   `ymax sin(beta) cos(beta) < dp/2` (named `ymax`: the pilot areas must not
    ///   shrink or vanish inside the stroke), `V1 > As xmax` (named `V1`: the
    ///   first cavity must keep a volume at full stroke).
    pub fn new(values: ParamValues) -> Result<Params, ParamError> {
        for spec in &PARAM_SPECS {
            let v = values.get(spec.name).unwrap_or(f64::NAN);
            if !v.is_finite() {
                return Err(err(spec, v, "must be finite"));
            }
            let bad = match rule(spec.name) {
                Rule::Positive => (v <= 0.0).then_some("must be > 0"),
                Rule::NonNegative => (v < 0.0).then_some("must be >= 0"),
                Rule::Coefficient => (v <= 0.0 || v > 1.0).then_some("must be in (0, 1]"),
                Rule::Angle => (v <= 0.0 || v >= FRAC_PI_2).then_some("must be in (0, pi/2)"),
            };
            if let Some(reason) = bad {
                return Err(err(spec, v, reason));
            }
        }
        let spec = |name: &str| {
            PARAM_SPECS
                .iter()
                .find(|s| s.name == name)
                .expect("known name")
        };
        let p = &values;
        let xlim = p.dm / (2.0 * p.alpha).sin();
        if p.xmax >= xlim {
            return Err(err(
                spec("xmax"),
                p.xmax,
                &format!("must be < dm / sin(2 alpha) = {xlim:e} (the main area must grow over the stroke)"),
            ));
        }
        let ylim = p.dp / (2.0 * p.beta.sin() * p.beta.cos());
        if p.ymax >= ylim {
            return Err(err(
                spec("ymax"),
                p.ymax,
                &format!(
                    "must be < dp / (2 sin(beta) cos(beta)) = {ylim:e} (the pilot areas must not shrink inside the stroke)"
                ),
            ));
        }
        let vmin = PI * p.Ds * p.Ds / 4.0 * p.xmax;
        if p.V1 <= vmin {
            return Err(err(
                spec("V1"),
                p.V1,
                &format!("must be > As xmax = {vmin:e} [m3]"),
            ));
        }
        Ok(Params {
            values,
            d: Derived::new(&values),
        })
    }

    /// The raw values.
    #[must_use]
    pub fn values(&self) -> &ParamValues {
        &self.values
    }

    /// The defaults with the named values overridden, validated.
    pub fn from_named(named: &[(&str, f64)]) -> Result<Params, ParamError> {
        let mut v = ParamValues::default();
        for &(name, value) in named {
            v.set(name, value)?;
        }
        Params::new(v)
    }

    /// A copy with the tunable precompression `yo` [m] changed, validated.
    pub fn with_yo(&self, yo: f64) -> Result<Params, ParamError> {
        let mut v = self.values;
        v.yo = yo;
        Params::new(v)
    }

    /// `As = pi Ds^2/4` [m2].
    #[must_use]
    pub fn As(&self) -> f64 {
        self.d.As
    }

    /// `aP0 = pi dp^2/4` [m2].
    #[must_use]
    pub fn aP0(&self) -> f64 {
        self.d.aP0
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::new(ParamValues::default()).expect("MODEL.md defaults are valid")
    }
}

impl TryFrom<ParamValues> for Params {
    type Error = ParamError;
    fn try_from(v: ParamValues) -> Result<Self, ParamError> {
        Params::new(v)
    }
}

impl From<Params> for ParamValues {
    fn from(p: Params) -> Self {
        p.values
    }
}

impl std::ops::Deref for Params {
    type Target = ParamValues;
    /// Read access to the raw values, `p.rho`.
    fn deref(&self) -> &ParamValues {
        &self.values
    }
}
