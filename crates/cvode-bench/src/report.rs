//! The printed tables: per scenario the CS run and the CVODE sweep, and one summary row
//! per scenario with the ratio at matched accuracy.

use crate::clock::Clock;
use crate::compare::{Comparison, CvRow, CHECK_RTOL, REF_RTOL};
use crate::cs::Counters;
use crate::cvode_run::Jacobian;

fn clock_name(clock: Clock) -> &'static str {
    match clock {
        Clock::Wall => "wall",
        Clock::Cpu => "thread CPU",
    }
}

/// A counter of the CS run, "-" if unknown.
fn count(c: &Comparison, f: impl Fn(&Counters) -> u64) -> String {
    c.cs_counters
        .as_ref()
        .map_or("-".into(), |k| f(k).to_string())
}

/// The table of one scenario (both clocks; `clock` ranks the matched run).
pub fn table(c: &Comparison, runs: usize, clock: Clock) {
    let sc = &c.scenario;
    println!(
        "\n{}: 0 to {} s, {} communication steps of 1 ms, inputs held; best of {runs} (CS: of {})",
        sc.name,
        sc.t_end,
        sc.n_steps(),
        runs * crate::compare::CS_RUNS_FACTOR
    );
    println!(
        "  reference CVODE rtol {REF_RTOL:e} (FMU Jacobian); CS at rtol {CHECK_RTOL:e} differs from it by \
         max |dP| {:.2e}, |dP1| {:.2e}, |dP2| {:.2e} bar",
        c.ref_agreement.p, c.ref_agreement.p1, c.ref_agreement.p2
    );
    println!(
        "  {:<20} {:>7} {:>8} {:>8} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9} {:>6} {:>9} {:>9}",
        "method",
        "rtol",
        "wall ms",
        "CPU ms",
        "steps",
        "RHS",
        "Jac",
        "etf",
        "rest",
        "|dP| bar",
        "at s",
        "|dP1|",
        "|dP2|"
    );
    println!(
        "  {:<20} {:>7} {:>8.3} {:>8.3} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9.2e} {:>6.3} {:>9.2e} {:>9.2e}",
        "CS (FMU default)",
        "default",
        c.cs_time.wall * 1e3,
        c.cs_time.cpu * 1e3,
        count(c, |k| k.steps),
        count(c, |k| k.rhs),
        count(c, |k| k.jacobians),
        count(c, |k| k.rejected),
        "-",
        c.cs_err.p,
        c.cs_err.t_p,
        c.cs_err.p1,
        c.cs_err.p2
    );
    let best = c.matched(None, clock).map(|r| (r.jac, r.rtol));
    for r in &c.rows {
        if let Some(why) = &r.failure {
            println!("  {:<20} {:>7.0e} failed: {why}", r.jac.label(), r.rtol);
            continue;
        }
        let mark = if best == Some((r.jac, r.rtol)) {
            " <= matched"
        } else {
            ""
        };
        println!(
            "  {:<20} {:>7.0e} {:>8.3} {:>8.3} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9.2e} {:>6.3} {:>9.2e} {:>9.2e}{mark}",
            r.jac.label(),
            r.rtol,
            r.time.wall * 1e3,
            r.time.cpu * 1e3,
            r.stats.steps,
            r.stats.rhs,
            r.stats.jacobians,
            r.stats.error_test_fails,
            r.stats.restarts,
            r.err.p,
            r.err.t_p,
            r.err.p1,
            r.err.p2
        );
    }
    println!(
        "  (etf: error test failures (CS: rejected steps); rest: CVodeReInit at input jumps; RHS \
         includes the DQ Jacobian's; at s: where |dP| is largest)"
    );
    match c.cs_counters {
        Some(k) => println!(
            "  (CS counters: the same run by the valve crate in this process; its P differs from \
             the FMU's by at most {:.1e} bar)",
            k.diff_from_fmu.p
        ),
        None => println!("  (CS counters: the valve crate could not run the scenario)"),
    }
}

fn matched_cell(c: &Comparison, jac: Option<Jacobian>, clock: Clock) -> String {
    match c.matched(jac, clock) {
        Some(CvRow { rtol, time, .. }) => {
            let t = time.of(clock);
            format!(
                "{rtol:>6.0e} {:>7.2} {:>6.1}x",
                t * 1e3,
                t / c.cs_time.of(clock)
            )
        }
        None => format!("{:>22}", "none as accurate"),
    }
}

/// One row per scenario: CS time and error, the fastest CVODE run (each Jacobian) at
/// least as accurate in P, its rtol, time and the ratio CVODE time / CS time.
pub fn summary(cs: &[Comparison], clock: Clock) {
    println!(
        "\nAt matched accuracy: the fastest CVODE run (best-of-N {} time) whose max |dP| <= the CS run's",
        clock_name(clock)
    );
    println!(
        "  {:<12} {:>7} {:>9} | {:>22} | {:>22}",
        "scenario", "CS ms", "CS |dP|", "DQ Jacobian: rtol ms x", "FMU Jacobian: rtol ms x"
    );
    for c in cs {
        println!(
            "  {:<12} {:>7.3} {:>9.2e} | {} | {}",
            c.scenario.name,
            c.cs_time.of(clock) * 1e3,
            c.cs_err.p,
            matched_cell(c, Some(Jacobian::DifferenceQuotient), clock),
            matched_cell(c, Some(Jacobian::Directional), clock)
        );
    }
}
