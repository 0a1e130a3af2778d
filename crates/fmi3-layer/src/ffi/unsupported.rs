//! The functions of capabilities this layer's models do not have (clocks,
//! per-element dependencies, Scheduled Execution; configuration mode is a
//! call of the instance only): the arguments are checked like any others,
//! then `instance::unsupported` says why.

use super::*;

pub unsafe extern "C" fn get_number_of_variable_dependencies<M: FmiModel>(
    c: fmi3Instance,
    value_reference: fmi3ValueReference,
    n_dependencies: *mut usize,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::GetNumberOfVariableDependencies,
            format_args!("valueReference={value_reference}"),
            |i| {
                out_ref(n_dependencies, "nDependencies")?;
                i.variable_dependencies()
            },
        )
    }
}

#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn get_variable_dependencies<M: FmiModel>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n_dependencies: usize,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::GetVariableDependencies,
            format_args!("dependent={dependent}, nDependencies={n_dependencies}"),
            |i| {
                output(
                    element_indices_of_dependent,
                    n_dependencies,
                    "elementIndicesOfDependent",
                )?;
                output(independents, n_dependencies, "independents")?;
                output(
                    element_indices_of_independents,
                    n_dependencies,
                    "elementIndicesOfIndependents",
                )?;
                output(dependency_kinds, n_dependencies, "dependencyKinds")?;
                i.variable_dependencies()
            },
        )
    }
}

/// A clock function: the value references and the other arrays (each of
/// length `nValueReferences`) checked, then `clocks` says there are none.
macro_rules! clock_function {
    ($name:ident, $call:ident, $( $arg:ident : $t:ty ),*) => {
        pub unsafe extern "C" fn $name<M: FmiModel>(
            c: fmi3Instance,
            value_references: *const fmi3ValueReference,
            n_value_references: usize,
            $( $arg: $t ),*
        ) -> fmi3Status {
            unsafe {
                with::<M>(
                    c,
                    Call::$call,
                    format_args!("nValueReferences={n_value_references}"),
                    |i| {
                        let vr = input(value_references, n_value_references, "valueReferences")?;
                        $( clock_array!($arg, n_value_references); )*
                        i.clocks(vr)
                    },
                )
            }
        }
    };
}

macro_rules! clock_array {
    ($arg:ident, $n:expr) => {
        if $n > 0 && $arg.is_null() {
            return Err(Failure::error(format!(
                "`{}` is NULL but nValueReferences is {}",
                stringify!($arg),
                $n
            )));
        }
    };
}

clock_function!(get_interval_decimal, GetIntervalDecimal, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
clock_function!(get_interval_fraction, GetIntervalFraction, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
clock_function!(get_shift_decimal, GetShiftDecimal, shifts: *mut fmi3Float64);
clock_function!(get_shift_fraction, GetShiftFraction, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
clock_function!(set_interval_decimal, SetIntervalDecimal, intervals: *const fmi3Float64);
clock_function!(set_interval_fraction, SetIntervalFraction, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
clock_function!(set_shift_decimal, SetShiftDecimal, shifts: *const fmi3Float64);
clock_function!(set_shift_fraction, SetShiftFraction, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);

/// Scheduled Execution only: always an error ("not supported").
pub unsafe extern "C" fn activate_model_partition<M: FmiModel>(
    c: fmi3Instance,
    clock_reference: fmi3ValueReference,
    activation_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        with::<M>(
            c,
            Call::ActivateModelPartition,
            format_args!("clockReference={clock_reference}, activationTime={activation_time}"),
            |_| Ok(fmi3Status::fmi3OK),
        )
    }
}
