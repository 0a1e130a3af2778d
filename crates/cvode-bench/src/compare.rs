//! One scenario compared: the tight reference and its cross-check, the CS run at the
//! FMU's default tolerance, the CVODE sweep over rtol with both Jacobians, each timed
//! best of N and scored against the reference on the communication grid.

use crate::clock::{Clock, Elapsed};
use crate::cvode_run::{self, Jacobian, Options, Stats};
use crate::fmu::Fmi2;
use crate::native::{self, NativeNominals};
use crate::scenario::Scenario;
use crate::sundials::Cvode;
use valve::datasheet::BAR;

/// The reference: CVODE at this rtol with the FMU's exact Jacobian, restarted at every input
/// jump. Independent of the
/// integrator under test (the FMU's Rodas4), and unlike it not floored at rtol 1e-9.
pub const REF_RTOL: f64 = 1e-12;
/// The cross-check of the reference: the FMU's own Co-Simulation at its tightest
/// tolerance (`valve::simulator::MIN_RTOL`; a tighter request is raised to it).
pub const CHECK_RTOL: f64 = 1e-9;
/// The native route's reference: the same CVODE (difference-quotient Jacobian, the same
/// nominals, restarts) at this rtol, a decade below the sweep's tightest (1e-10).
pub const NATIVE_REF_RTOL: f64 = 1e-11;

/// How CVODE reaches the equations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    /// The FMU through its Model Exchange interface (dlopen, fmi2 calls per RHS).
    Me,
    /// `valve::model::derivatives` through a Rust callback (no FMI).
    Native,
}

/// A row's method name.
#[must_use]
pub fn label(route: Route, jac: Jacobian) -> &'static str {
    match (route, jac) {
        (Route::Me, j) => j.label(),
        (Route::Native, Jacobian::DifferenceQuotient) => "native DQ Jacobian",
        (Route::Native, Jacobian::Directional) => "native exact Jacobian",
    }
}

/// Largest absolute differences over the grid of `P`, `P1`, `P2` [bar].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors {
    pub p: f64,
    pub p1: f64,
    pub p2: f64,
    /// The communication point of the largest |dP| [s].
    pub t_p: f64,
}

impl Errors {
    #[must_use]
    pub fn between(a: &[[f64; 3]], b: &[[f64; 3]]) -> Errors {
        let mut m = [0.0_f64; 3];
        let mut t_p = 0.0;
        if a.len() != b.len() {
            return Errors::nan();
        }
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            if (x[0] - y[0]).abs() / BAR > m[0] {
                t_p = k as f64 * crate::scenario::DT;
            }
            for i in 0..3 {
                // NaN-propagating max: a NaN anywhere makes the error NaN.
                let d = (x[i] - y[i]).abs() / BAR;
                m[i] = if d.is_nan() || m[i].is_nan() {
                    f64::NAN
                } else {
                    m[i].max(d)
                };
            }
        }
        Errors {
            p: m[0],
            p1: m[1],
            p2: m[2],
            t_p,
        }
    }

    #[must_use]
    pub fn nan() -> Errors {
        Errors {
            p: f64::NAN,
            p1: f64::NAN,
            p2: f64::NAN,
            t_p: f64::NAN,
        }
    }

    #[must_use]
    pub fn finite(&self) -> bool {
        self.p.is_finite() && self.p1.is_finite() && self.p2.is_finite()
    }
}

/// One CVODE run of the sweep.
#[derive(Clone, Debug)]
pub struct CvRow {
    pub route: Route,
    pub jac: Jacobian,
    pub rtol: f64,
    pub time: Elapsed,
    pub stats: Stats,
    pub err: Errors,
    /// Why the run failed (then no time, no error).
    pub failure: Option<String>,
}

/// Everything measured on one scenario.
#[derive(Clone, Debug)]
pub struct Comparison {
    pub scenario: Scenario,
    /// The CS run at CHECK_RTOL against the reference.
    pub ref_agreement: Errors,
    pub cs_time: Elapsed,
    pub cs_err: Errors,
    /// The CS run's integrator counters (None: the valve crate could not run it).
    pub cs_counters: Option<crate::cs::Counters>,
    pub rows: Vec<CvRow>,
    /// The native reference against the ME one (None: no native route).
    pub native_ref_agreement: Option<Errors>,
    /// The CS run against the native reference.
    pub cs_err_native: Errors,
}

/// CVODE's cost read off its work-precision curve at an error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interpolated {
    /// The rtol, time and steps read off the fitted work-precision line at the error.
    pub rtol: f64,
    pub time: f64,
    pub steps: f64,
    /// Sweep runs in the fit.
    pub points: usize,
}

/// The sweep runs whose max |dP| is within this factor of the CS error (either side) make
/// the fit of [`Comparison::interpolated`].
pub const FIT_WINDOW: f64 = 10.0;

impl Comparison {
    /// The fastest CVODE run by `clock` with `jac` (either if None) whose max |dP| is at
    /// most the CS run's.
    #[must_use]
    pub fn matched(&self, route: Route, jac: Option<Jacobian>, clock: Clock) -> Option<&CvRow> {
        let target = self.target(route);
        self.rows
            .iter()
            .filter(|r| r.route == route && jac.is_none_or(|j| r.jac == j) && r.err.p <= target)
            .min_by(|a, b| a.time.of(clock).total_cmp(&b.time.of(clock)))
    }

    /// The CS error the route's rows are matched to (each scored against its own reference).
    #[must_use]
    pub fn target(&self, route: Route) -> f64 {
        match route {
            Route::Me => self.cs_err.p,
            Route::Native => self.cs_err_native.p,
        }
    }

    /// CVODE's cost at exactly the CS error on the `(route, jac)` curve. CVODE's max |dP|
    /// scatters by up to 4x between neighbouring rtols (which step lands where in the peak
    /// after the DCV closes), so not the two neighbours that bracket the error: a
    /// least-squares line of log(time), log(rtol) and log(steps) against log(error)
    /// through every sweep run within [`FIT_WINDOW`] of the CS error either side, read at
    /// it. None unless runs on both sides of it are in the window.
    #[must_use]
    pub fn interpolated(&self, route: Route, jac: Jacobian, clock: Clock) -> Option<Interpolated> {
        let target = self.target(route);
        let rows: Vec<&CvRow> = self
            .rows
            .iter()
            .filter(|r| r.route == route && r.jac == jac && r.failure.is_none())
            .filter(|r| r.err.p > 0.0 && (r.err.p / target).ln().abs() <= FIT_WINDOW.ln())
            .collect();
        if !(rows.iter().any(|r| r.err.p > target) && rows.iter().any(|r| r.err.p <= target)) {
            return None;
        }
        let xs: Vec<f64> = rows.iter().map(|r| r.err.p.ln()).collect();
        let fit = |ys: Vec<f64>| {
            let n = xs.len() as f64;
            let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
            let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
            let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
            (my + sxy / sxx * (target.ln() - mx)).exp()
        };
        Some(Interpolated {
            rtol: fit(rows.iter().map(|r| r.rtol.ln()).collect()),
            time: fit(rows.iter().map(|r| r.time.of(clock).ln()).collect()),
            steps: fit(rows.iter().map(|r| (r.stats.steps as f64).ln()).collect()),
            points: rows.len(),
        })
    }
}

/// The CS side is timed over this many times the runs of a CVODE configuration.
pub const CS_RUNS_FACTOR: usize = 20;

/// What to run.
pub struct Setup<'a> {
    pub cv: &'a Cvode,
    pub api: &'a Fmi2,
    pub runs: usize,
    pub rtols: &'a [f64],
    pub opts: Options,
    /// The ME route (off: only CS and the native route, for measuring the FMU's integrator).
    pub me: bool,
    /// The native route's nominals (None: no native route).
    pub native: Option<NativeNominals>,
    /// The CS run's tolerance (None: the FMU's default).
    pub cs_tolerance: Option<f64>,
    /// The native route steps past the communication points (stop time at input jumps only).
    pub native_past: bool,
}

/// The smallest times (each clock) of `runs` runs of `f` (each returns its times first) and the last
/// run's other results (every run computes the same numbers).
fn best<T>(
    runs: usize,
    mut f: impl FnMut() -> Result<(Elapsed, T), String>,
) -> Result<(Elapsed, T), String> {
    let (mut t, mut v) = f()?;
    for _ in 1..runs {
        let (t2, v2) = f()?;
        t = t.min(t2);
        v = v2;
    }
    Ok((t, v))
}

pub fn compare(s: &Setup, sc: &Scenario) -> Result<Comparison, String> {
    let mut reference = Vec::new();
    let mut traj = Vec::new();
    let cvode = |rtol, jac, out: &mut Vec<[f64; 3]>| {
        cvode_run::run(s.cv, s.api, sc, rtol, jac, s.opts, out)
    };
    // The reference restarts at every input jump whatever the runs under test do: without,
    // CVODE's error test fails at 1e-12 on the first jump.
    let ref_opts = Options {
        restart: true,
        ..s.opts
    };
    cvode_run::run(
        s.cv,
        s.api,
        sc,
        REF_RTOL,
        Jacobian::Directional,
        ref_opts,
        &mut reference,
    )
    .map_err(|e| format!("{}: reference: {e}", sc.name))?;
    crate::cs::run(s.api, sc, Some(CHECK_RTOL), &mut traj)
        .map_err(|e| format!("{}: CS at rtol {CHECK_RTOL:e}: {e}", sc.name))?;
    let ref_agreement = Errors::between(&traj, &reference);
    // A CS run takes 1-3 ms, a CVODE run 10-60: the same disturbance (another process's
    // cache traffic, the CPU's clock) costs the short run a larger share, which best of 5
    // did not filter (S1's CS measured 1.3 to 2.4 ms from run to run of the program; 1.3 alone).
    let (cs_time, ()) = best(s.runs * CS_RUNS_FACTOR, || {
        crate::cs::run(s.api, sc, s.cs_tolerance, &mut traj).map(|t| (t, ()))
    })
    .map_err(|e| format!("{}: CS: {e}", sc.name))?;
    let cs_err = Errors::between(&traj, &reference);
    let cs_counters = crate::cs::crate_counters(sc, s.cs_tolerance, &traj);
    let mut native_ref = Vec::new();
    let (native_ref_agreement, cs_err_native) = match s.native {
        Some(nom) => {
            native::run(
                s.cv,
                sc,
                NATIVE_REF_RTOL,
                Jacobian::DifferenceQuotient,
                nom,
                s.native_past,
                &mut native_ref,
            )
            .map_err(|e| format!("{}: native reference: {e}", sc.name))?;
            // traj holds the CS run at the default tolerance
            let e = Errors::between(&traj, &native_ref);
            (Some(Errors::between(&native_ref, &reference)), e)
        }
        None => (None, Errors::nan()),
    };
    let mut rows = Vec::new();
    let mut routes = Vec::new();
    if s.me {
        routes.push(Route::Me);
    }
    if s.native.is_some() {
        routes.push(Route::Native);
    }
    for route in routes {
        for jac in [Jacobian::DifferenceQuotient, Jacobian::Directional] {
            for &rtol in s.rtols {
                let (scored, run) = match route {
                    Route::Me => (&reference, best(s.runs, || cvode(rtol, jac, &mut traj))),
                    Route::Native => {
                        let nom = s.native.unwrap_or(NativeNominals::Peer);
                        (
                            &native_ref,
                            best(s.runs, || {
                                native::run(s.cv, sc, rtol, jac, nom, s.native_past, &mut traj)
                            }),
                        )
                    }
                };
                // A failed run is a row (and a failed check), not the end of the scenario.
                let row = match run {
                    Ok((time, stats)) => CvRow {
                        route,
                        jac,
                        rtol,
                        time,
                        stats,
                        err: Errors::between(&traj, scored),
                        failure: None,
                    },
                    Err(e) => CvRow {
                        route,
                        jac,
                        rtol,
                        time: Elapsed {
                            wall: f64::NAN,
                            cpu: f64::NAN,
                        },
                        stats: Stats::default(),
                        err: Errors::nan(),
                        failure: Some(e),
                    },
                };
                rows.push(row);
            }
        }
    }
    Ok(Comparison {
        scenario: sc.clone(),
        ref_agreement,
        cs_time,
        cs_err,
        cs_counters,
        rows,
        native_ref_agreement,
        cs_err_native,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_the_largest_differences_in_bar_and_nan_sticks() {
        let a = [[0.0, 0.0, 0.0], [2.0 * BAR, 1.0, -3.0 * BAR]];
        let b = [[0.5 * BAR, 0.0, 0.0], [2.0 * BAR, 1.0, 0.0]];
        let e = Errors::between(&a, &b);
        assert_eq!((e.p, e.p1, e.p2, e.t_p), (0.5, 0.0, 3.0, 0.0));
        let c = [[f64::NAN, 0.0, 0.0], [2.0 * BAR, 1.0, -3.0 * BAR]];
        assert!(Errors::between(&c, &b).p.is_nan());
        assert!(!Errors::between(&a, &b[..1]).finite(), "lengths differ");
    }
}
