//! The crate's cdylib (`libpilot_valve.so`, built by cargo next to this test)
//! exports exactly the 44 functions of `fmi2Functions.h`, under their plain
//! names, and they behave at the C level (loaded with dlopen, as an importer
//! does). The signatures are pinned at compile time by `export_fmi2!` itself.

use fmi2_layer::types::*;
use std::ffi::CStr;
use std::path::PathBuf;
use std::ptr::{null, null_mut};

/// The valve's cdylib, as cargo built it beside this test.
fn cdylib() -> PathBuf {
    fmi2_test_host::cdylib("pilot_valve")
}

#[test]
#[cfg_attr(
    windows,
    ignore = "runs binutils' nm on an ELF; scripts/cross/test-windows.sh checks the DLL's exports"
)]
fn dynamic_symbol_table_has_exactly_the_header_functions() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(cdylib())
        .output()
        .expect("`nm` (binutils) is needed to list the cdylib's dynamic symbols");
    assert!(out.status.success());
    let mut exported: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .filter(|s| s.starts_with("fmi2"))
        .map(str::to_owned)
        .collect();
    exported.sort();
    let mut header: Vec<String> = FMI2_FUNCTION_NAMES
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
    header.sort();
    assert_eq!(exported, header);
}

#[test]
fn every_header_function_resolves_and_the_basics_work_through_dlopen() {
    unsafe {
        // Resolving the whole API (`fmi_host::fmi2`) finds every function by name.
        let fmu = fmi_host::fmi2::Fmu::load(&cdylib()).unwrap();
        let api = fmu.api;
        for name in FMI2_FUNCTION_NAMES {
            let sym = format!("{name}\0");
            assert!(
                fmu.library().get::<*const ()>(sym.as_bytes()).is_ok(),
                "{name} not exported"
            );
        }
        let platform = api.fmi2GetTypesPlatform;
        assert_eq!(CStr::from_ptr(platform()).to_str().unwrap(), "default");
        assert_eq!(
            CStr::from_ptr((api.fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        let instantiate = api.fmi2Instantiate;
        let c = instantiate(
            c"x".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            c"{no}".as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(c.is_null(), "NULL callbacks");
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let c = instantiate(
            c"x".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            c"{no}".as_ptr(),
            null(),
            &callbacks,
            0,
            0,
        );
        assert!(c.is_null(), "wrong GUID");
        assert_eq!(
            (api.fmi2DoStep)(null_mut(), 0.0, 1e-3, 0),
            fmi2Status::fmi2Error
        );
        (api.fmi2FreeInstance)(null_mut());
    }
}

#[test]
fn log_categories_of_the_xml_are_those_of_the_fmi2_layer() {
    let xml: Vec<&str> = valve::fmu::md::LOG_CATEGORIES.iter().map(|c| c.0).collect();
    assert_eq!(xml, fmi2_layer::LOG_CATEGORIES);
    assert!(valve::fmu::md::LOG_CATEGORIES
        .iter()
        .all(|c| !c.1.is_empty()));
}
