//! fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate, fmi2FreeInstance,
//! fmi2SetupExperiment (the lifecycle calls both standards share are
//! `fmi_layer_core::ffi`'s).

use super::*;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

#[must_use]
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

#[must_use]
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

pub unsafe extern "C" fn instantiate<M: FmiModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // FMI 2.0: the callbacks must not be NULL; without them there is no
        // logger to report to.
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        let callbacks = unsafe { *functions };
        let inst = unsafe {
            Instance::<M>::instantiate(
                c_str(instance_name),
                fmu_type,
                c_str(fmu_guid),
                c_str(fmu_resource_location),
                &callbacks,
                logging_on != fmi2False,
            )
        };
        inst.map_or(std::ptr::null_mut(), |b| Box::into_raw(b).cast())
    }));
    made.unwrap_or(std::ptr::null_mut())
}
