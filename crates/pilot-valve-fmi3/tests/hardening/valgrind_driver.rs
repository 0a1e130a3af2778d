//! The C-API workload that `scripts/valgrind.sh fmi3` runs under valgrind
//! memcheck (ignored in the normal suite; it is also a plain test): S1
//! through the FMI 3.0 binary with inputs held per 1 ms step, 100 ms of it
//! with an intermediate-update callback that reads and sets values, Model
//! Exchange calls, FMU state get/set/serialize/deserialize/free (also corrupt
//! bytes), error paths that log, and 1,000 instantiate/free cycles.

use crate::support::*;
use std::ptr::null_mut;

#[test]
#[ignore = "run by scripts/valgrind.sh fmi3 (memcheck)"]
fn valgrind_workload() {
    let api = api();
    let host = Host::new();
    let s1 = run_s1_held(&host, 1e-3, valve::scenario::S1_END);
    println!(
        "S1: {} steps, P(end) = {:.3} bar",
        s1.len(),
        s1.last().unwrap()[0] / 1e5
    );
    unsafe {
        let c = instantiate_cs(&host, "states", Some(&[md::VR_av, md::VR_P]));
        assert!(!c.is_null());
        enter_init(c, 1e-6, None);
        exit_init(c);
        let p = Ptr(c);
        host.on_update(move |u| {
            let p = p;
            let _ = get(p.0, md::VR_P);
            assert_eq!(
                set(p.0, md::VR_av, valve::scenario::s1_inputs(u.time).av),
                OK
            );
            Answer::Continue
        });
        for k in 0..100 {
            assert_eq!(step(c, k as f64 * 1e-3, 1e-3).0, OK);
        }
        host.on_update(|_| Answer::Continue);
        let mut s: fmi3FMUState = null_mut();
        assert_eq!((api.fmi3GetFMUState)(c, &mut s), OK);
        assert_eq!((api.fmi3GetFMUState)(c, &mut s), OK); // overwrite in place
        let mut size = 0;
        assert_eq!((api.fmi3SerializedFMUStateSize)(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            (api.fmi3SerializeFMUState)(c, s, bytes.as_mut_ptr(), size),
            OK
        );
        let mut s2: fmi3FMUState = null_mut();
        assert_eq!(
            (api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), size, &mut s2),
            OK
        );
        bytes[size / 2] ^= 0xff;
        let mut s3: fmi3FMUState = null_mut();
        let _ = (api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), size / 2, &mut s3);
        assert_eq!((api.fmi3SetFMUState)(c, s2), OK);
        assert_eq!(step(c, 0.1, 1e-3).0, OK);
        assert_eq!(set(c, md::VR_av, f64::NAN), ERROR);
        let dangling = s;
        assert_eq!((api.fmi3FreeFMUState)(c, &mut s), OK);
        let mut d = dangling;
        let _ = (api.fmi3FreeFMUState)(c, &mut d); // double free: an error (or a reused address)
        let mut dy = [0.0];
        assert_eq!(
            (api.fmi3GetOutputDerivatives)(c, &md::VR_Qrv, 1, &1, dy.as_mut_ptr(), 1),
            OK
        );
        assert_eq!((api.fmi3Terminate)(c), OK);
        (api.fmi3FreeInstance)(c); // s2 (and s3, if any) freed with the instance
        let m = instantiate_me(&host, "me");
        enter_init(m, 1e-6, None);
        exit_init(m);
        assert_eq!((api.fmi3EnterContinuousTimeMode)(m), OK);
        let mut dx = [0.0; NX];
        for k in 0..100 {
            assert_eq!((api.fmi3SetTime)(m, k as f64 * 1e-6), OK);
            assert_eq!(
                (api.fmi3GetContinuousStateDerivatives)(m, dx.as_mut_ptr(), NX),
                OK
            );
        }
        let mut jac = [0.0];
        assert_eq!(
            (api.fmi3GetAdjointDerivative)(
                m,
                &md::VR_der_P,
                1,
                &md::VR_P,
                1,
                &1.0,
                1,
                jac.as_mut_ptr(),
                1
            ),
            OK
        );
        (api.fmi3FreeInstance)(m);
    }
    for i in 0..1000 {
        let c = instantiate_cs(
            &host,
            &format!("cycle{i}"),
            (i % 3 == 0).then_some(&[md::VR_P][..]),
        );
        assert!(!c.is_null());
        if i % 4 == 0 {
            enter_init(c, 1e-6, None);
            exit_init(c);
            let mut s: fmi3FMUState = null_mut();
            assert_eq!(unsafe { (api.fmi3GetFMUState)(c, &mut s) }, OK);
        }
        unsafe { (api.fmi3FreeInstance)(c) };
        host.take();
    }
}
