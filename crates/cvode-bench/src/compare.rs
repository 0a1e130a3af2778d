//! One scenario compared: the tight reference and its cross-check, the CS run at the
//! FMU's default tolerance, the CVODE sweep over rtol with both Jacobians, each timed
//! best of N and scored against the reference on the communication grid.

use crate::clock::{Clock, Elapsed};
use crate::cvode_run::{self, Jacobian, Options, Stats};
use crate::fmu::Fmi2;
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
}

impl Comparison {
    /// The fastest CVODE run by `clock` with `jac` (either if None) whose max |dP| is at
    /// most the CS run's.
    #[must_use]
    pub fn matched(&self, jac: Option<Jacobian>, clock: Clock) -> Option<&CvRow> {
        self.rows
            .iter()
            .filter(|r| jac.is_none_or(|j| r.jac == j) && r.err.p <= self.cs_err.p)
            .min_by(|a, b| a.time.of(clock).total_cmp(&b.time.of(clock)))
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
        crate::cs::run(s.api, sc, None, &mut traj).map(|t| (t, ()))
    })
    .map_err(|e| format!("{}: CS: {e}", sc.name))?;
    let cs_err = Errors::between(&traj, &reference);
    let cs_counters = crate::cs::crate_counters(sc, &traj);
    let mut rows = Vec::new();
    for jac in [Jacobian::DifferenceQuotient, Jacobian::Directional] {
        for &rtol in s.rtols {
            // A failed run is a row (and a failed check), not the end of the scenario.
            let row = match best(s.runs, || cvode(rtol, jac, &mut traj)) {
                Ok((time, stats)) => CvRow {
                    jac,
                    rtol,
                    time,
                    stats,
                    err: Errors::between(&traj, &reference),
                    failure: None,
                },
                Err(e) => CvRow {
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
    Ok(Comparison {
        scenario: sc.clone(),
        ref_agreement,
        cs_time,
        cs_err,
        cs_counters,
        rows,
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
