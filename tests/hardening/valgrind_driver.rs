//! No leak and no invalid access on the C API's paths: the workload that
//! `scripts/valgrind.sh fmi2` runs under valgrind memcheck (ignored in the normal
//! suite; it is also a plain test): a full S1 through the cdylib with ramps
//! (fmi2SetRealInputDerivatives), FMU state get/set/serialize/deserialize/free,
//! error paths that log, and 1,000 instantiate/free cycles.
use crate::support::*;
use fmi2_layer::types::*;
use std::ptr::null_mut;
use valve::fmu::md;

#[test]
#[ignore = "run by scripts/valgrind.sh fmi2 (memcheck)"]
fn valgrind_workload() {
    let api = api();
    let host = Host::new();
    // Full S1 at 1 ms with ramps.
    let p = run_s1(&api, &host, "s1", &[], 1e-3, valve::scenario::S1_END);
    println!(
        "S1: {} points, P(end) = {:.3} bar",
        p.len(),
        p.last().unwrap() / 1e5
    );
    unsafe {
        let c = host.instantiate(&api, "states", true);
        assert!(!c.is_null());
        assert_eq!((api.fmi2SetupExperiment)(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(c), OK);
        for k in 0..50 {
            assert_eq!((api.fmi2DoStep)(c, k as f64 * 1e-3, 1e-3, fmi2True), OK);
        }
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!((api.fmi2GetFMUstate)(c, &mut s), OK);
        assert_eq!((api.fmi2GetFMUstate)(c, &mut s), OK); // overwrite in place
        let mut size = 0;
        assert_eq!((api.fmi2SerializedFMUstateSize)(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            (api.fmi2SerializeFMUstate)(c, s, bytes.as_mut_ptr().cast(), size),
            OK
        );
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr().cast(), size, &mut s2),
            OK
        );
        bytes[size / 2] ^= 0xff;
        let mut s3: fmi2FMUstate = null_mut();
        let _ = (api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr().cast(), size / 2, &mut s3);
        assert_eq!((api.fmi2SetFMUstate)(c, s2), OK);
        assert_eq!((api.fmi2DoStep)(c, 0.05, 1e-3, fmi2True), OK);
        let nan = f64::NAN;
        assert_eq!((api.fmi2SetReal)(c, &md::VR_av, 1, &nan), ERROR);
        let dangling = s;
        assert_eq!((api.fmi2FreeFMUstate)(c, &mut s), OK);
        let mut d = dangling;
        let _ = (api.fmi2FreeFMUstate)(c, &mut d); // double free: an error (or a reused address)
                                                   // s2 and s3 (if any) are left for fmi2FreeInstance to free.
        assert_eq!((api.fmi2Terminate)(c), OK);
        (api.fmi2FreeInstance)(c);
    }
    // 1,000 instantiate/free cycles, some initialised and holding FMU states.
    for i in 0..1000 {
        let c = host.instantiate(&api, &format!("cycle{i}"), i % 10 == 0);
        assert!(!c.is_null());
        if i % 4 == 0 {
            unsafe {
                assert_eq!((api.fmi2EnterInitializationMode)(c), OK);
                assert_eq!((api.fmi2ExitInitializationMode)(c), OK);
                let mut s: fmi2FMUstate = null_mut();
                assert_eq!((api.fmi2GetFMUstate)(c, &mut s), OK);
            }
        }
        unsafe { (api.fmi2FreeInstance)(c) };
        host.take();
    }
}
