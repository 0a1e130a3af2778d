//! The cdylib `libpump_circuit.so` that cargo built for this test run exports the
//! pump's FMI functions, not the valve's (it links the valve's library): its
//! fmi2Instantiate accepts the pump's GUID, rejects the valve's, and a short run
//! through the C ABI delivers flow.
use fmi2_layer::types::*;
use std::ffi::CString;
use std::path::PathBuf;

/// The valve's GUID, which the pump's binary must refuse.
const VALVE_GUID: &str = valve::fmu::md::GUID;

fn cdylib() -> PathBuf {
    fmi2_test_host::cdylib("pump_circuit")
}

#[test]
fn cdylib_exports_the_pump() {
    let path = cdylib();
    let fmu = unsafe { fmi_host::fmi2::Fmu::load(&path) }.unwrap();
    let api = fmu.api;
    unsafe {
        let (inst, free) = (api.fmi2Instantiate, api.fmi2FreeInstance);
        let (setup, enter) = (api.fmi2SetupExperiment, api.fmi2EnterInitializationMode);
        let (exit, get_real) = (api.fmi2ExitInitializationMode, api.fmi2GetReal);
        let do_step = api.fmi2DoStep;
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let name = CString::new("pump").unwrap();
        let loc = CString::new("file:///tmp").unwrap();
        let valve = CString::new(VALVE_GUID).unwrap();
        let c = inst(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            valve.as_ptr(),
            loc.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(
            c.is_null(),
            "the valve's GUID must be rejected by the pump's fmi2Instantiate"
        );
        let guid = CString::new(pump::fmu::md::GUID).unwrap();
        let c = inst(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            loc.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "the pump's GUID must be accepted");
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(enter(c), fmi2Status::fmi2OK);
        assert_eq!(exit(c), fmi2Status::fmi2OK);
        // 0.1 s at P = 0 (the ramp is over at 0.05 s): the hose flow approaches Dp n = 5e-4 m3/s.
        for k in 0..1000 {
            assert_eq!(do_step(c, k as f64 * 1e-4, 1e-4, 1), fmi2Status::fmi2OK);
        }
        let vr = [pump::fmu::md::VR_Q, pump::fmu::md::VR_n_eff];
        let mut v = [0.0; 2];
        assert_eq!(
            get_real(c, vr.as_ptr(), 2, v.as_mut_ptr()),
            fmi2Status::fmi2OK
        );
        assert!(v[0] > 1e-4 && v[0] < 6e-4, "Q = {}", v[0]);
        assert_eq!(v[1], pump::N_1500_RPM);
        free(c);
    }
}
