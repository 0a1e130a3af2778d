//! The cdylib exports the 75 functions of `fmi3Functions.h` and no FMI 2.0
//! symbol; version, instantiation checks, the log categories.

use crate::support::*;
use std::ffi::CStr;

#[test]
fn exports_every_fmi3_function_and_no_fmi2_one() {
    // The whole API (`fmi_host::fmi3`) resolves, and the header's list is its list.
    let fmu = unsafe { fmi_host::fmi3::Fmu::load(&cdylib()) }.unwrap();
    let lib = fmu.library();
    for name in FMI3_FUNCTION_NAMES {
        let sym = format!("{name}\0");
        assert!(
            unsafe { lib.get::<*const ()>(sym.as_bytes()) }.is_ok(),
            "{name} not exported"
        );
    }
    for name in fmi2_layer::types::FMI2_FUNCTION_NAMES {
        let sym = format!("{name}\0");
        assert!(
            unsafe { lib.get::<*const ()>(sym.as_bytes()) }.is_err(),
            "{name} exported by the FMI 3.0 binary"
        );
    }
    assert_eq!(
        unsafe { CStr::from_ptr((api().fmi3GetVersion)()) }
            .to_str()
            .unwrap(),
        "3.0"
    );
}

#[test]
fn instantiation_checks_the_token_and_refuses_event_mode() {
    let host = Host::new();
    let api = api();
    let bad = unsafe {
        (api.fmi3InstantiateModelExchange)(
            c"x".as_ptr(),
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            host.env(),
            Some(Host::LOG),
        )
    };
    assert!(bad.is_null());
    assert!(host.logged(ERROR, "instantiationToken"));
    let token = std::ffi::CString::new(md::GUID).unwrap();
    let ev = unsafe {
        (api.fmi3InstantiateCoSimulation)(
            c"x".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            fmi3True,
            fmi3False,
            std::ptr::null(),
            0,
            host.env(),
            Some(Host::LOG),
            None,
        )
    };
    assert!(ev.is_null());
    assert!(host.logged(ERROR, "hasEventMode=\"false\""));
    // Parameters are not intermediate variables.
    let c = instantiate_cs(&host, "x", Some(&[md::VR_av, md::VR_yo]));
    assert!(c.is_null());
    assert!(host.logged(
        ERROR,
        "value reference 225 is not a variable with intermediateUpdate"
    ));
}

#[test]
fn the_generated_log_categories_are_the_layers() {
    let xml = crate::description::generated();
    for name in fmi3_layer::LOG_CATEGORIES {
        assert!(
            xml.contains(&format!("<Category name=\"{name}\"")),
            "{name}"
        );
    }
    assert_eq!(
        xml.matches("<Category ").count(),
        fmi3_layer::LOG_CATEGORIES.len()
    );
}
