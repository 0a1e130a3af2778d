//! The printed tables: per scenario the CS run and the CVODE sweep, and one summary row
//! per scenario with the ratio at matched accuracy.

use crate::clock::Clock;
use crate::compare::{label, Comparison, CvRow, Route, CHECK_RTOL, NATIVE_REF_RTOL, REF_RTOL};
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
    if let Some(a) = c.native_ref_agreement {
        println!(
            "  native reference CVODE rtol {NATIVE_REF_RTOL:e} (DQ Jacobian) differs from the ME one by \
             max |dP| {:.2e}, |dP1| {:.2e}, |dP2| {:.2e} bar; CS (default) against it: max |dP| {:.2e} bar \
             (native rows are scored against it, ME rows against the ME reference)",
            a.p, a.p1, a.p2, c.cs_err_native.p
        );
    }
    println!(
        "  {:<21} {:>7} {:>8} {:>8} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9} {:>6} {:>9} {:>9}",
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
        "  {:<21} {:>7} {:>8.3} {:>8.3} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9.2e} {:>6.3} {:>9.2e} {:>9.2e}",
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
    let best: Vec<_> = [Route::Me, Route::Native]
        .iter()
        .filter_map(|&route| {
            c.matched(route, None, clock)
                .map(|r| (r.route, r.jac, r.rtol))
        })
        .collect();
    for r in &c.rows {
        if let Some(why) = &r.failure {
            println!(
                "  {:<21} {:>7.0e} failed: {why}",
                label(r.route, r.jac),
                r.rtol
            );
            continue;
        }
        let mark = if best.contains(&(r.route, r.jac, r.rtol)) {
            " <= matched"
        } else {
            ""
        };
        println!(
            "  {:<21} {:>7.0e} {:>8.3} {:>8.3} {:>6} {:>6} {:>5} {:>5} {:>4} {:>9.2e} {:>6.3} {:>9.2e} {:>9.2e}{mark}",
            label(r.route, r.jac),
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

fn matched_cell(c: &Comparison, route: Route, jac: Option<Jacobian>, clock: Clock) -> String {
    match c.matched(route, jac, clock) {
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

fn interpolated_cell(c: &Comparison, route: Route, jac: Jacobian, clock: Clock) -> String {
    match c.interpolated(route, jac, clock) {
        Some(i) => format!(
            "{:>2} {:>7.1e} {:>6.0} {:>7.2} {:>6.1}x",
            i.points,
            i.rtol,
            i.steps,
            i.time * 1e3,
            i.time / c.cs_time.of(clock)
        ),
        None => format!("{:>32}", "not bracketed"),
    }
}

/// Per scenario: CS time and error; per route and Jacobian CVODE's cost at the CS error read
/// off its work-precision curve (interpolated), and the fastest sweep run at least as
/// accurate (nearest grid rtol); the ratios CVODE time / CS time.
pub fn summary(cs: &[Comparison], clock: Clock) {
    println!(
        "\nAt matched accuracy ({} time, best of N): CVODE's cost at the CS run's max |dP|, \
         read off its work-precision curve (a least-squares line in log-log through the sweep runs \
         within {}x of it either side: runs fitted, rtol, steps, ms, CVODE/CS), and the fastest sweep run at least as accurate",
        clock_name(clock),
        crate::compare::FIT_WINDOW
    );
    let native = cs
        .iter()
        .any(|c| c.rows.iter().any(|r| r.route == Route::Native));
    let me = cs
        .iter()
        .any(|c| c.rows.iter().any(|r| r.route == Route::Me));
    if native {
        println!("  native CVODE (valve::model through a Rust callback, no FMI), scored against its own rtol {NATIVE_REF_RTOL:e} reference:");
        println!(
            "  {:<12} {:>7} {:>9} | {:>32} | {:>22} | {:>32}",
            "scenario",
            "CS ms",
            "CS |dP|",
            "DQ Jac: interpolated",
            "DQ Jac: nearest grid",
            "exact Jac: interpolated"
        );
        for c in cs {
            println!(
                "  {:<12} {:>7.3} {:>9.2e} | {} | {} | {}",
                c.scenario.name,
                c.cs_time.of(clock) * 1e3,
                c.cs_err_native.p,
                interpolated_cell(c, Route::Native, Jacobian::DifferenceQuotient, clock),
                matched_cell(c, Route::Native, Some(Jacobian::DifferenceQuotient), clock),
                interpolated_cell(c, Route::Native, Jacobian::Directional, clock),
            );
        }
    }
    if me {
        println!("  CVODE on the FMU's Model Exchange (fmi2 calls per RHS), scored against the rtol {REF_RTOL:e} ME reference:");
        println!(
            "  {:<12} {:>7} {:>9} | {:>32} | {:>22} | {:>32} | {:>22}",
            "scenario",
            "CS ms",
            "CS |dP|",
            "DQ Jac: interpolated",
            "DQ Jac: nearest grid",
            "FMU Jac: interpolated",
            "FMU Jac: nearest grid"
        );
        for c in cs {
            println!(
                "  {:<12} {:>7.3} {:>9.2e} | {} | {} | {} | {}",
                c.scenario.name,
                c.cs_time.of(clock) * 1e3,
                c.cs_err.p,
                interpolated_cell(c, Route::Me, Jacobian::DifferenceQuotient, clock),
                matched_cell(c, Route::Me, Some(Jacobian::DifferenceQuotient), clock),
                interpolated_cell(c, Route::Me, Jacobian::Directional, clock),
                matched_cell(c, Route::Me, Some(Jacobian::Directional), clock)
            );
        }
    }
}
