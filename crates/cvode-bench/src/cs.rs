//! A scenario through the FMU's own Co-Simulation: per 1 ms communication step
//! fmi2SetReal of the inputs (held over the step), fmi2DoStep, fmi2GetReal of the pressures.

use crate::clock::{Elapsed, Timer};
use crate::fmu::{Fmi2, Instance};
use crate::scenario::{Scenario, DT};
use fmi2_layer::types::*;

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
        unsafe { (api.exit_init)(inst.c) },
        "fmi2ExitInitializationMode",
    )?;
    out.push(inst.pressures()?);
    for k in 0..n {
        let t = k as f64 * DT;
        inst.set_inputs(sc.inputs(t))?;
        let st = unsafe { (api.do_step)(inst.c, t, DT, fmi2True) };
        inst.check(st, "fmi2DoStep")?;
        out.push(inst.pressures()?);
    }
    Ok(t0.elapsed())
}
