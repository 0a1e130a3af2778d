//! The valve FMU opened as an importer opens it (dlopen of its .so), its fmi2 functions,
//! and one instance of it (Model Exchange or Co-Simulation) set up for a scenario.

use crate::scenario::Scenario;
use fmi2_layer::types::*;
use fmi2_test_host::Host;
use std::path::Path;
use valve::fmu::md;

/// The inputs' value references, in `[av, Qp, Pt]` order.
pub const INPUTS: [fmi2ValueReference; 3] = [md::VR_av, md::VR_Qp, md::VR_Pt];
/// The pressures scored: `[P, P1, P2]`.
pub const PRESSURES: [fmi2ValueReference; 3] = [md::VR_P, md::VR_P1, md::VR_P2];

/// The FMU's library and its fmi2 functions (`fmi_host::fmi2`, the one FMI 2.0 host).
pub struct Fmi2 {
    fmu: fmi_host::fmi2::Fmu,
}

impl Fmi2 {
    pub fn load(path: &Path) -> Result<Self, String> {
        // SAFETY: the valve's library; its exports have the fmi2 signatures of fmi2_layer.
        let fmu = unsafe { fmi_host::fmi2::Fmu::load(path) }
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Self { fmu })
    }
}

impl std::ops::Deref for Fmi2 {
    type Target = fmi_host::fmi2::Api;
    fn deref(&self) -> &Self::Target {
        &self.fmu.api
    }
}

/// An instance in Initialization Mode with the scenario's parameters and its inputs at
/// t = 0 set; freed on drop.
pub struct Instance<'a> {
    pub api: &'a Fmi2,
    pub c: fmi2Component,
    host: Host,
}

impl<'a> Instance<'a> {
    /// `tolerance`: None leaves it to the FMU (its default, DefaultExperiment 1e-6).
    pub fn new(
        api: &'a Fmi2,
        ty: fmi2Type,
        sc: &Scenario,
        tolerance: Option<f64>,
    ) -> Result<Self, String> {
        let host = Host::new();
        let c = host.instantiate_with(api.fmi2Instantiate, ty, md::GUID, "cvode_bench", false);
        if c.is_null() {
            return Err(format!("fmi2Instantiate failed: {:?}", host.take()));
        }
        let inst = Instance { api, c, host };
        if let Some(p_set) = sc.p_set {
            inst.check(
                unsafe { (api.fmi2SetReal)(c, &md::VR_p_set, 1, &p_set) },
                "fmi2SetReal(p_set)",
            )?;
        }
        let (defined, tol) = tolerance.map_or((fmi2False, 0.0), |t| (fmi2True, t));
        let st = unsafe { (api.fmi2SetupExperiment)(c, defined, tol, 0.0, fmi2True, sc.t_end) };
        inst.check(st, "fmi2SetupExperiment")?;
        inst.check(
            unsafe { (api.fmi2EnterInitializationMode)(c) },
            "fmi2EnterInitializationMode",
        )?;
        inst.set_inputs(sc.inputs(0.0))?;
        Ok(inst)
    }

    /// `Err` with the FMU's log unless `st` is fmi2OK.
    pub fn check(&self, st: fmi2Status, what: &str) -> Result<(), String> {
        if st == fmi2Status::fmi2OK {
            Ok(())
        } else {
            Err(format!("{what}: {st:?}; log: {:?}", self.host.take()))
        }
    }

    pub fn set_inputs(&self, u: [f64; 3]) -> Result<(), String> {
        let st = unsafe { (self.api.fmi2SetReal)(self.c, INPUTS.as_ptr(), 3, u.as_ptr()) };
        self.check(st, "fmi2SetReal(inputs)")
    }

    pub fn pressures(&self) -> Result<[f64; 3], String> {
        let mut p = [0.0; 3];
        let st = unsafe { (self.api.fmi2GetReal)(self.c, PRESSURES.as_ptr(), 3, p.as_mut_ptr()) };
        self.check(st, "fmi2GetReal(P, P1, P2)")?;
        Ok(p)
    }

    /// Model Exchange, in Event Mode: iterate fmi2NewDiscreteStates until no new
    /// discrete states are needed (the valve has no discrete states: one call).
    pub fn event_iteration(&self) -> Result<(), String> {
        loop {
            let mut info = fmi2EventInfo {
                newDiscreteStatesNeeded: fmi2False,
                terminateSimulation: fmi2False,
                nominalsOfContinuousStatesChanged: fmi2False,
                valuesOfContinuousStatesChanged: fmi2False,
                nextEventTimeDefined: fmi2False,
                nextEventTime: 0.0,
            };
            let st = unsafe { (self.api.fmi2NewDiscreteStates)(self.c, &mut info) };
            self.check(st, "fmi2NewDiscreteStates")?;
            if info.terminateSimulation != fmi2False {
                return Err("the FMU asked to terminate".into());
            }
            if info.nextEventTimeDefined != fmi2False {
                return Err("the FMU announced a time event (the bench handles none)".into());
            }
            if info.newDiscreteStatesNeeded == fmi2False {
                return Ok(());
            }
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}
