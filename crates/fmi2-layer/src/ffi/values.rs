//! fmi2Get/Set Real, Integer, Boolean, String.

use super::*;
use fmi_layer_core::ffi::utf8;

macro_rules! getter {
    ($name:ident, $call:ident, $method:ident, $t:ty) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                with::<M>(c, Call::$call, format_args!("nvr={nvr}"), |i| {
                    let vr = input(vr, nvr, "vr")?;
                    let value = output(value, nvr, "value")?;
                    i.$method(vr, value)
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $call:ident, $method:ident, $t:ty) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            unsafe {
                with::<M>(c, Call::$call, format_args!("nvr={nvr}"), |i| {
                    let vr = input(vr, nvr, "vr")?;
                    let value = input(value, nvr, "value")?;
                    i.$method(vr, value)
                })
            }
        }
    };
}

getter!(get_real, GetReal, get_real, fmi2Real);
getter!(get_integer, GetInteger, get_integer, fmi2Integer);
getter!(get_boolean, GetBoolean, get_boolean, fmi2Boolean);
getter!(get_string, GetString, get_string, fmi2String);
setter!(set_real, SetReal, set_real, fmi2Real);
setter!(set_integer, SetInteger, set_integer, fmi2Integer);
setter!(set_boolean, SetBoolean, set_boolean, fmi2Boolean);

pub unsafe extern "C" fn set_string<M: FmiModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, Call::SetString, format_args!("nvr={nvr}"), |i| {
            let vr = input(vr, nvr, "vr")?;
            let strings = c_strings(value, nvr, "value")?;
            let texts: Vec<&str> = utf8(&strings, |k| format!("value[{k}] (vr {})", vr[k]))?;
            i.set_string(vr, &texts)
        })
    }
}
