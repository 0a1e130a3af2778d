//! A scenario integrated by CVODE on the valve's own equations, no FMI in the loop: the
//! right-hand side is a Rust callback calling [`valve::model::derivatives`] (and the exact
//! Jacobian [`valve::model::jacobian`], or CVODE's difference quotients), as the FMUs
//! that OpenModelica or Dymola export call their own right-hand side from their own
//! CVODE. The peer a user would otherwise pick.
//!
//! Configuration (that of such an exported FMU): SUNDIALS 6.4 CVODE, BDF, maximum order 5, dense matrix
//! and solver, `atol_i = rtol * nominal_i` ([`NativeNominals`]), `CVodeReInit` at every
//! change of the held inputs, each communication step ended exactly on its point (stop
//! time). The initial state is the FMU's: [`valve::model::rest_state`] of the inputs at
//! t = 0 (its `steady_init` flag is off by default).

use crate::clock::{Elapsed, Timer};
use crate::cvode_run::{ok, Jacobian, Objects, Stats};
use crate::scenario::{Scenario, DT};
use crate::sundials::*;
use std::ffi::{c_int, c_long, c_void};
use valve::model::{self, idx, Inputs, Params, State, N_STATES, STATE_NAMES};

/// Where the native route's absolute tolerances' nominals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NativeNominals {
    /// The peer's: `[1e5, 1e5, 1e5, 1e-4, 0.9, 1e-4, 0.4]` for P, P1, P2, x, vx, y,
    /// vy (the FMU integrator's weights before the defaults changed, commit e22e083; a
    /// state without an entry takes the FMU's [`valve::simulator::NOMINAL`]).
    Peer,
    /// The FMU's own integrator's today ([`valve::simulator::NOMINAL`]: vx 3.4, vy 0.75).
    Integrator,
}

/// The peer's nominals, by state name.
pub const PEER_NOMINALS: [(&str, f64); 7] = [
    ("P", 1e5),
    ("P1", 1e5),
    ("P2", 1e5),
    ("x", 1e-4),
    ("vx", 0.9),
    ("y", 1e-4),
    ("vy", 0.4),
];

impl NativeNominals {
    /// One nominal per state, by name (so that an added state keeps working).
    #[must_use]
    pub fn values(self) -> [f64; N_STATES] {
        std::array::from_fn(|i| match self {
            NativeNominals::Integrator => valve::simulator::NOMINAL[i],
            NativeNominals::Peer => PEER_NOMINALS
                .iter()
                .find(|(n, _)| *n == STATE_NAMES[i])
                .map_or(valve::simulator::NOMINAL[i], |&(_, v)| v),
        })
    }

    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            NativeNominals::Peer => "the peer's nominals [1e5 1e5 1e5 1e-4 0.9 1e-4 0.4]",
            NativeNominals::Integrator => {
                "the FMU integrator's nominals (valve::simulator::NOMINAL)"
            }
        }
    }
}

/// What the callbacks read: the parameters and the inputs held now.
struct UserData {
    params: Params,
    u: Inputs,
    data: unsafe extern "C" fn(N_Vector) -> *mut Real,
    matrix: unsafe extern "C" fn(SUNMatrix) -> *mut Real,
}

unsafe fn state_of(u: &UserData, y: N_Vector) -> State {
    State::from_column_slice(std::slice::from_raw_parts((u.data)(y), N_STATES))
}

unsafe extern "C" fn rhs(_t: Real, y: N_Vector, ydot: N_Vector, user: *mut c_void) -> c_int {
    let u = &*(user as *const UserData);
    let f = model::derivatives(&u.params, &state_of(u, y), &u.u);
    if !f.iter().all(|v| v.is_finite()) {
        return 1; // recoverable: CVODE retries with a smaller step
    }
    std::slice::from_raw_parts_mut((u.data)(ydot), N_STATES).copy_from_slice(f.as_slice());
    0
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn jacobian(
    _t: Real,
    y: N_Vector,
    _fy: N_Vector,
    jac: SUNMatrix,
    user: *mut c_void,
    _t1: N_Vector,
    _t2: N_Vector,
    _t3: N_Vector,
) -> c_int {
    let u = &*(user as *const UserData);
    let j = model::jacobian(&u.params, &state_of(u, y), &u.u).dfdx;
    // Both column-major N x N.
    std::slice::from_raw_parts_mut((u.matrix)(jac), N_STATES * N_STATES)
        .copy_from_slice(j.as_slice());
    0
}

/// The scenario's parameters: the defaults, with the scenario's set pressure (`yo`
/// solved from it as the FMU solves it).
pub fn params(sc: &Scenario) -> Result<Params, String> {
    let p = Params::default();
    match sc.p_set {
        Some(p_set) => {
            let yo = valve::datasheet::equilibrium::yo_for_setting(p.values(), p_set)
                .map_err(|e| e.to_string())?;
            p.with_yo(yo).map_err(|e| format!("yo = {yo}: {e}"))
        }
        None => Ok(p),
    }
}

/// One run of `sc` at `rtol`: the time from the first CVodeInit to the last point [s],
/// CVODE's counters, and `[P, P1, P2]` at every point `k * DT` in `out`. `past_points`:
/// no stop time, CVODE's steps go past the communication points and it interpolates
/// there (`CV_NORMAL`), restarting at an input jump from the interpolated state, as the
/// FMU's CS does; else every step ends on the next point (stop time), as the ME route.
pub fn run(
    cv: &Cvode,
    sc: &Scenario,
    rtol: f64,
    jac: Jacobian,
    nominals: NativeNominals,
    past_points: bool,
    out: &mut Vec<[f64; 3]>,
) -> Result<(Elapsed, Stats), String> {
    let mut user = UserData {
        params: params(sc)?,
        u: (sc.schedule)(0.0),
        data: cv.N_VGetArrayPointer,
        matrix: cv.SUNDenseMatrix_Data,
    };
    let mut o = Objects::with_vectors(cv, N_STATES, rtol, nominals.values())?;
    let n = sc.n_steps();
    out.clear();
    out.reserve(n + 1);
    let mut stats = Stats::default();
    unsafe {
        let y = (cv.N_VGetArrayPointer)(o.y);
        let pressures = || [*y.add(idx::P), *y.add(idx::P1), *y.add(idx::P2)];
        let x0 = model::rest_state(&user.u);
        std::slice::from_raw_parts_mut(y, N_STATES).copy_from_slice(x0.as_slice());
        out.push(pressures());

        let t0 = Timer::start();
        o.mem = (cv.CVodeCreate)(CV_BDF, o.ctx);
        if o.mem.is_null() {
            return Err("CVodeCreate failed".into());
        }
        let mem = o.mem;
        ok((cv.CVodeInit)(mem, rhs, 0.0, o.y), "CVodeInit")?;
        ok(
            (cv.CVodeSVtolerances)(mem, rtol, o.atol),
            "CVodeSVtolerances",
        )?;
        ok(
            (cv.CVodeSetUserData)(mem, &mut user as *mut UserData as *mut c_void),
            "CVodeSetUserData",
        )?;
        ok((cv.CVodeSetMaxOrd)(mem, 5), "CVodeSetMaxOrd")?;
        ok(
            (cv.CVodeSetMaxNumSteps)(mem, 1_000_000 as c_long),
            "CVodeSetMaxNumSteps",
        )?;
        o.ls = (cv.SUNLinSol_Dense)(o.y, o.a, o.ctx);
        if o.ls.is_null() {
            return Err("SUNLinSol_Dense failed".into());
        }
        ok(
            (cv.CVodeSetLinearSolver)(mem, o.ls, o.a),
            "CVodeSetLinearSolver",
        )?;
        if jac == Jacobian::Directional {
            ok((cv.CVodeSetJacFn)(mem, Some(jacobian)), "CVodeSetJacFn")?;
        }
        let data = &mut user as *mut UserData;
        for k in 0..n {
            let (ta, tb) = (k as f64 * DT, (k + 1) as f64 * DT);
            let u = (sc.schedule)(ta);
            if u != (*data).u {
                // from the state at ta (interpolated, if a step went past it)
                (*data).u = u;
                crate::cvode_run::add_stats(cv, mem, &mut stats);
                stats.restarts += 1;
                ok((cv.CVodeReInit)(mem, ta, o.y), "CVodeReInit")?;
            }
            if !past_points {
                ok((cv.CVodeSetStopTime)(mem, tb), "CVodeSetStopTime")?;
            }
            let mut t_ret = ta;
            let r = (cv.CVode)(mem, tb, o.y, &mut t_ret, CV_NORMAL);
            if r != CV_SUCCESS && r != CV_TSTOP_RETURN {
                return Err(format!(
                    "CVode returned {r} at t = {t_ret} s (rtol {rtol:e})"
                ));
            }
            out.push(pressures());
        }
        let dt = t0.elapsed();
        crate::cvode_run::add_stats(cv, mem, &mut stats);
        Ok((dt, stats))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peer_nominals_are_found_by_name() {
        let v = NativeNominals::Peer.values();
        let by = |n: &str| v[STATE_NAMES.iter().position(|s| *s == n).unwrap()];
        assert_eq!(
            (by("P"), by("vx"), by("vy"), by("y")),
            (1e5, 0.9, 0.4, 1e-4)
        );
        assert_eq!(
            NativeNominals::Integrator.values(),
            valve::simulator::NOMINAL
        );
    }
}
