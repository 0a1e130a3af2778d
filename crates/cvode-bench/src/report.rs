//! The printed tables: per scenario the CS run and the CVODE sweep, and one summary row
//! per scenario with the ratio at matched accuracy.

use crate::compare::{Comparison, CvRow, CHECK_RTOL, REF_RTOL};
use crate::cvode_run::Jacobian;

/// The table of one scenario.
pub fn table(c: &Comparison, runs: usize) {
    let sc = &c.scenario;
    println!(
        "\n{}: 0 to {} s, {} communication steps of 1 ms, inputs held; best of {runs}",
        sc.name,
        sc.t_end,
        sc.n_steps()
    );
    println!(
        "  reference CVODE rtol {REF_RTOL:e} (FMU Jacobian); CS at rtol {CHECK_RTOL:e} differs from it by \
         max |dP| {:.2e}, |dP1| {:.2e}, |dP2| {:.2e} bar",
        c.ref_agreement.p, c.ref_agreement.p1, c.ref_agreement.p2
    );
    println!(
        "  {:<20} {:>7} {:>9} {:>7} {:>7} {:>6} {:>5} {:>5} {:>10} {:>10} {:>10}",
        "method",
        "rtol",
        "time ms",
        "steps",
        "RHS",
        "Jac",
        "etf",
        "rest",
        "|dP| bar",
        "|dP1| bar",
        "|dP2| bar"
    );
    println!(
        "  {:<20} {:>7} {:>9.3} {:>7} {:>7} {:>6} {:>5} {:>5} {:>10.2e} {:>10.2e} {:>10.2e}",
        "CS (FMU default)",
        "default",
        c.cs_time * 1e3,
        "-",
        "-",
        "-",
        "-",
        "-",
        c.cs_err.p,
        c.cs_err.p1,
        c.cs_err.p2
    );
    let best = c.matched(None).map(|r| (r.jac, r.rtol));
    for r in &c.rows {
        let mark = if best == Some((r.jac, r.rtol)) {
            " <= matched"
        } else {
            ""
        };
        println!(
            "  {:<20} {:>7.0e} {:>9.3} {:>7} {:>7} {:>6} {:>5} {:>5} {:>10.2e} {:>10.2e} {:>10.2e}{mark}",
            r.jac.label(),
            r.rtol,
            r.time * 1e3,
            r.stats.steps,
            r.stats.rhs,
            r.stats.jacobians,
            r.stats.error_test_fails,
            r.stats.restarts,
            r.err.p,
            r.err.p1,
            r.err.p2
        );
    }
}

fn matched_cell(c: &Comparison, jac: Option<Jacobian>) -> String {
    match c.matched(jac) {
        Some(CvRow { rtol, time, .. }) => {
            format!(
                "{rtol:>6.0e} {:>8.2} {:>6.1}x",
                time * 1e3,
                time / c.cs_time
            )
        }
        None => format!("{:>23}", "none as accurate"),
    }
}

/// One row per scenario: CS time and error, the fastest CVODE run (each Jacobian) at
/// least as accurate in P, its rtol, time and the ratio CVODE time / CS time.
pub fn summary(cs: &[Comparison]) {
    println!("\nAt matched accuracy (the fastest CVODE run whose max |dP| <= the CS run's):");
    println!(
        "  {:<14} {:>8} {:>10} | {:>23} | {:>23}",
        "scenario", "CS ms", "CS |dP|", "DQ Jacobian: rtol ms x", "FMU Jacobian: rtol ms x"
    );
    for c in cs {
        println!(
            "  {:<14} {:>8.3} {:>10.2e} | {} | {}",
            c.scenario.name,
            c.cs_time * 1e3,
            c.cs_err.p,
            matched_cell(c, Some(Jacobian::DifferenceQuotient)),
            matched_cell(c, Some(Jacobian::Directional))
        );
    }
}
