//! A scenario through the FMU's own Co-Simulation: per 1 ms communication step
//! fmi2SetReal of the inputs (held over the step), fmi2DoStep, fmi2GetReal of the pressures.

use crate::clock::{Elapsed, Timer};
use crate::compare::Errors;
use crate::fmu::{Fmi2, Instance};
use crate::scenario::{Scenario, DT};
use fmi2_layer::types::*;
use valve::fmu::md;
use valve::model::{idx, Params};
use valve::scenario::{simulate, InputMode, RunSpec};

/// One run at `tolerance` (None: the FMU's default): the times from
/// fmi2ExitInitializationMode to the last point [s], and `[P, P1, P2]` at every point
/// `k * DT` in `out`.
pub fn run(
    api: &Fmi2,
    sc: &Scenario,
    tolerance: Option<f64>,
    out: &mut Vec<[f64; 3]>,
) -> Result<Elapsed, String> {
    let inst = Instance::new(api, fmi2Type::fmi2CoSimulation, sc, tolerance)?;
    let n = sc.n_steps();
    out.clear();
    out.reserve(n + 1);
    let t0 = Timer::start();
    inst.check(
        unsafe { (api.fmi2ExitInitializationMode)(inst.c) },
        "fmi2ExitInitializationMode",
    )?;
    out.push(inst.pressures()?);
    for k in 0..n {
        let t = k as f64 * DT;
        inst.set_inputs(sc.inputs(t))?;
        let st = unsafe { (api.fmi2DoStep)(inst.c, t, DT, fmi2True) };
        inst.check(st, "fmi2DoStep")?;
        out.push(inst.pressures()?);
    }
    Ok(t0.elapsed())
}

/// The counters of the FMU's integrator, which the FMU does not report.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Counters {
    pub steps: u64,
    pub rejected: u64,
    pub rhs: u64,
    pub jacobians: u64,
    /// The run's `[P, P1, P2]` against the FMU's.
    pub diff_from_fmu: Errors,
}

/// [`Counters`] of a run at `tolerance` (None: the default): the same run by the valve crate in this
/// process (`valve::scenario::simulate` with the inputs held), compared with the FMU's
/// `fmu_run`. Not bit for bit even from the same source: the FMU ends a step at `t + h`,
/// `simulate` at `(k + 1) dt`.
pub fn crate_counters(
    sc: &Scenario,
    tolerance: Option<f64>,
    fmu_run: &[[f64; 3]],
) -> Option<Counters> {
    let mut p = Params::default();
    if let Some(p_set) = sc.p_set {
        let yo = valve::datasheet::equilibrium::yo_for_setting(p.values(), p_set).ok()?;
        p = p.with_yo(yo).ok()?;
    }
    let spec = RunSpec {
        dt: DT,
        t_end: sc.t_end,
        mode: InputMode::Hold,
        rtol: tolerance.unwrap_or(md::DEFAULT_TOLERANCE),
    };
    let traj = simulate(&p, sc.schedule, &spec).ok()?;
    let run: Vec<[f64; 3]> = traj
        .samples
        .iter()
        .map(|s| [s.x[idx::P], s.x[idx::P1], s.x[idx::P2]])
        .collect();
    let st = traj.stats;
    Some(Counters {
        steps: st.steps,
        rejected: st.rejected,
        rhs: st.rhs_evals,
        jacobians: st.jac_evals,
        diff_from_fmu: Errors::between(&run, fmu_run),
    })
}
