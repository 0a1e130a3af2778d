//! fmi3GetBinary/fmi3SetBinary (no variables of that type), fmi3GetClock /
//! fmi3SetClock (the other types are `fmi_layer_core::ffi`'s).

use super::*;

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
