//! Is a comparison sane? (Not its timing: the machine decides that.)

use crate::compare::{label, Comparison, Route};
use crate::cvode_run::Jacobian;

/// The largest max |dP| [bar] a method may have against the reference and still count as
/// solving the same problem: the CS default and CVODE at rtol 1e-8 measure 1e-6 to 5e-4
/// bar (S1 and S1 at 315 bar, to 0.2 s); the inputs held one communication step late (the
/// DCV's 20 ms closing moved by 1 ms) measured 25 bar.
pub const SANE_BAR: f64 = 1e-2;
/// The two references must agree this many times better than the CS error they score.
pub const REF_MARGIN: f64 = 10.0;

/// `a <= b`, false if either is NaN (a NaN error fails every check).
fn at_most(a: f64, b: f64) -> bool {
    a <= b
}

/// `a < b`, false if either is NaN.
fn below(a: f64, b: f64) -> bool {
    a < b
}

/// Every failed check, as a sentence.
#[must_use]
pub fn failures(c: &Comparison) -> Vec<String> {
    let name = &c.scenario.name;
    let mut f = Vec::new();
    let mut all = vec![
        ("CS rtol 1e-9 vs reference", c.ref_agreement),
        ("CS", c.cs_err),
    ];
    all.extend(
        c.rows
            .iter()
            .filter(|r| r.failure.is_none())
            .map(|r| (label(r.route, r.jac), r.err)),
    );
    for r in &c.rows {
        if let Some(why) = &r.failure {
            f.push(format!(
                "{name}: {} rtol {:e}: {why}",
                label(r.route, r.jac),
                r.rtol
            ));
        }
    }
    for (what, e) in &all {
        if !e.finite() {
            f.push(format!("{name}: {what}: an error is not finite: {e:?}"));
        }
    }
    if !at_most(c.ref_agreement.p * REF_MARGIN, c.cs_err.p) {
        f.push(format!(
            "{name}: the references differ by {:.3e} bar, not {REF_MARGIN} times below the CS error {:.3e} bar",
            c.ref_agreement.p, c.cs_err.p
        ));
    }
    if !at_most(c.cs_err.p, SANE_BAR) {
        f.push(format!(
            "{name}: CS max |dP| {:.3e} bar > {SANE_BAR} bar",
            c.cs_err.p
        ));
    }
    if let Some(agree) = c.native_ref_agreement {
        if !at_most(agree.p * REF_MARGIN, c.cs_err.p) {
            f.push(format!(
                "{name}: the native reference differs from the ME one by {:.3e} bar, not {REF_MARGIN} \
                 times below the CS error {:.3e} bar",
                agree.p, c.cs_err.p
            ));
        }
        if !c.cs_err_native.finite() {
            f.push(format!(
                "{name}: CS against the native reference is not finite"
            ));
        }
    }
    for r in c.rows.iter().filter(|r| r.failure.is_none()) {
        if r.stats.steps <= 0 || r.stats.rhs <= 0 {
            f.push(format!(
                "{name}: {} rtol {:e}: no steps counted ({:?})",
                label(r.route, r.jac),
                r.rtol,
                r.stats
            ));
        }
    }
    for (route, jac) in [Route::Me, Route::Native].into_iter().flat_map(|r| {
        [
            (r, Jacobian::DifferenceQuotient),
            (r, Jacobian::Directional),
        ]
    }) {
        let rows: Vec<_> = c
            .rows
            .iter()
            .filter(|r| r.route == route && r.jac == jac)
            .collect();
        let loose = rows.iter().max_by(|a, b| a.rtol.total_cmp(&b.rtol));
        let tight = rows.iter().min_by(|a, b| a.rtol.total_cmp(&b.rtol));
        let (Some(loose), Some(tight)) = (loose, tight) else {
            continue;
        };
        if !below(tight.err.p, loose.err.p) {
            f.push(format!(
                "{name}: {} at rtol {:e} (max |dP| {:.3e} bar) is not better than at {:e} ({:.3e} bar)",
                label(route, jac),
                tight.rtol,
                tight.err.p,
                loose.rtol,
                loose.err.p
            ));
        }
        if !at_most(tight.err.p, SANE_BAR) {
            f.push(format!(
                "{name}: {} at rtol {:e}: max |dP| {:.3e} bar > {SANE_BAR} bar",
                label(route, jac),
                tight.rtol,
                tight.err.p
            ));
        }
    }
    f
}
