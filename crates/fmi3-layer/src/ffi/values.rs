//! fmi3Get/Set{VariableType}, fmi3GetClock/fmi3SetClock.

use super::*;

macro_rules! getter {
    ($name:ident, $call:ident, $t:ty, |$i:ident, $vr:ident, $v:ident| $body:expr) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi3Instance,
            value_references: *const fmi3ValueReference,
            n_value_references: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe {
                with::<M>(
                    c,
                    Call::$call,
                    format_args!("nValueReferences={n_value_references}, nValues={n_values}"),
                    |$i| {
                        let $vr = input(value_references, n_value_references, "valueReferences")?;
                        let $v = output(values, n_values, "values")?;
                        $body
                    },
                )
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $call:ident, $t:ty, |$i:ident, $vr:ident, $v:ident| $body:expr) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi3Instance,
            value_references: *const fmi3ValueReference,
            n_value_references: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe {
                with::<M>(
                    c,
                    Call::$call,
                    format_args!("nValueReferences={n_value_references}, nValues={n_values}"),
                    |$i| {
                        let $vr = input(value_references, n_value_references, "valueReferences")?;
                        let $v = input(values, n_values, "values")?;
                        $body
                    },
                )
            }
        }
    };
}

getter!(get_float64, GetFloat64, fmi3Float64, |i, vr, v| i
    .get_float64(vr, v));
getter!(get_int32, GetInt32, fmi3Int32, |i, vr, v| i
    .get_int32(vr, v));
getter!(get_boolean, GetBoolean, fmi3Boolean, |i, vr, v| i
    .get_boolean(vr, v));
getter!(get_string, GetString, fmi3String, |i, vr, v| i
    .get_string(vr, v));
getter!(get_float32, GetFloat32, fmi3Float32, |i, vr, v| i.get_none(
    "Float32",
    vr,
    v.len()
));
getter!(get_int8, GetInt8, fmi3Int8, |i, vr, v| i.get_none(
    "Int8",
    vr,
    v.len()
));
getter!(get_uint8, GetUInt8, fmi3UInt8, |i, vr, v| i.get_none(
    "UInt8",
    vr,
    v.len()
));
getter!(get_int16, GetInt16, fmi3Int16, |i, vr, v| i.get_none(
    "Int16",
    vr,
    v.len()
));
getter!(get_uint16, GetUInt16, fmi3UInt16, |i, vr, v| i.get_none(
    "UInt16",
    vr,
    v.len()
));
getter!(get_uint32, GetUInt32, fmi3UInt32, |i, vr, v| i.get_none(
    "UInt32",
    vr,
    v.len()
));
getter!(get_int64, GetInt64, fmi3Int64, |i, vr, v| i.get_none(
    "Int64",
    vr,
    v.len()
));
getter!(get_uint64, GetUInt64, fmi3UInt64, |i, vr, v| i.get_none(
    "UInt64",
    vr,
    v.len()
));

setter!(set_float64, SetFloat64, fmi3Float64, |i, vr, v| i
    .set_float64(vr, v));
setter!(set_int32, SetInt32, fmi3Int32, |i, vr, v| i
    .set_int32(vr, v));
setter!(set_boolean, SetBoolean, fmi3Boolean, |i, vr, v| i
    .set_boolean(vr, v));
setter!(set_float32, SetFloat32, fmi3Float32, |i, vr, v| i.set_none(
    "Float32",
    vr,
    v.len()
));
setter!(set_int8, SetInt8, fmi3Int8, |i, vr, v| i.set_none(
    "Int8",
    vr,
    v.len()
));
setter!(set_uint8, SetUInt8, fmi3UInt8, |i, vr, v| i.set_none(
    "UInt8",
    vr,
    v.len()
));
setter!(set_int16, SetInt16, fmi3Int16, |i, vr, v| i.set_none(
    "Int16",
    vr,
    v.len()
));
setter!(set_uint16, SetUInt16, fmi3UInt16, |i, vr, v| i.set_none(
    "UInt16",
    vr,
    v.len()
));
setter!(set_uint32, SetUInt32, fmi3UInt32, |i, vr, v| i.set_none(
    "UInt32",
    vr,
    v.len()
));
setter!(set_int64, SetInt64, fmi3Int64, |i, vr, v| i.set_none(
    "Int64",
    vr,
    v.len()
));
setter!(set_uint64, SetUInt64, fmi3UInt64, |i, vr, v| i.set_none(
    "UInt64",
    vr,
    v.len()
));

pub unsafe extern "C" fn set_string<M: FmiModel>(
    c: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::SetString,
            format_args!("nValueReferences={n_value_references}, nValues={n_values}"),
            |i| {
                let vr = input(value_references, n_value_references, "valueReferences")?;
                let strings = c_strings(values, n_values, "values")?;
                let texts: Vec<&str> = utf8(&strings, |k| format!("values[{k}]"))?;
                i.set_string(vr, &texts)
            },
        )
    }
}

pub unsafe extern "C" fn get_binary<M: FmiModel>(
    c: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::GetBinary,
            format_args!("nValueReferences={n_value_references}, nValues={n_values}"),
            |i| {
                let vr = input(value_references, n_value_references, "valueReferences")?;
                output(value_sizes, n_values, "valueSizes")?;
                output(values, n_values, "values")?;
                i.get_none("Binary", vr, n_values)
            },
        )
    }
}

pub unsafe extern "C" fn set_binary<M: FmiModel>(
    c: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::SetBinary,
            format_args!("nValueReferences={n_value_references}, nValues={n_values}"),
            |i| {
                let vr = input(value_references, n_value_references, "valueReferences")?;
                input(value_sizes, n_values, "valueSizes")?;
                input(values, n_values, "values")?;
                i.set_none("Binary", vr, n_values)
            },
        )
    }
}

pub unsafe extern "C" fn get_clock<M: FmiModel>(
    c: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::GetClock,
            format_args!("nValueReferences={n_value_references}"),
            |i| {
                let vr = input(value_references, n_value_references, "valueReferences")?;
                output(values, n_value_references, "values")?;
                i.clocks(vr)
            },
        )
    }
}

pub unsafe extern "C" fn set_clock<M: FmiModel>(
    c: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::SetClock,
            format_args!("nValueReferences={n_value_references}"),
            |i| {
                let vr = input(value_references, n_value_references, "valueReferences")?;
                input(values, n_value_references, "values")?;
                i.clocks(vr)
            },
        )
    }
}
