//! The C functions of values both standards have: fmiXGet/Set of a type
//! (`vr` of `nvr` elements, the values of `n_values`; FMI 2.0 has
//! `n_values == nvr`), fmiXSetString, the output derivatives, the
//! directional derivative. The layer's export macro passes its `Call`, the
//! trace of the arguments, and the instance method.

use super::*;
use fmi_core::ValueReference;

type CallOf<I> = <<I as Layer>::Std as Standard>::Call;
type ResultOf<I> = CallResult<StatusOf<I>>;

/// fmiXGet<Type>: the values of `vr` into the host's array.
pub unsafe fn get_values<I: Layer, T>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    vr: (*const ValueReference, usize),
    values: (*mut T, usize),
    f: impl FnOnce(&mut I, &[ValueReference], &mut [T]) -> ResultOf<I>,
) -> StatusOf<I> {
    unsafe {
        with::<I>(c, call, args, |i| {
            let vr = input(vr.0, vr.1, I::Std::VRS)?;
            let v = output(values.0, values.1, I::Std::VALUES)?;
            f(i, vr, v)
        })
    }
}

/// fmiXSet<Type>: the host's values to `vr`.
pub unsafe fn set_values<I: Layer, T>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    vr: (*const ValueReference, usize),
    values: (*const T, usize),
    f: impl FnOnce(&mut I, &[ValueReference], &[T]) -> ResultOf<I>,
) -> StatusOf<I> {
    unsafe {
        with::<I>(c, call, args, |i| {
            let vr = input(vr.0, vr.1, I::Std::VRS)?;
            let v = input(values.0, values.1, I::Std::VALUES)?;
            f(i, vr, v)
        })
    }
}

/// fmiXSetString: the host's strings (each non-NULL, UTF-8) to `vr`.
pub unsafe fn set_strings<I: Layer>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    vr: (*const ValueReference, usize),
    values: (*const *const c_char, usize),
    f: impl FnOnce(&mut I, &[ValueReference], &[&str]) -> ResultOf<I>,
) -> StatusOf<I> {
    unsafe {
        with::<I>(c, call, args, |i| {
            let vr = input(vr.0, vr.1, I::Std::VRS)?;
            let strings = c_strings(values.0, values.1, I::Std::VALUES)?;
            let texts = utf8(&strings, |k| {
                I::Std::string_name(k, vr.get(k).copied().unwrap_or(0))
            })?;
            f(i, vr, &texts)
        })
    }
}

/// fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives: `orders` has
/// one element per value reference.
pub unsafe fn output_derivatives<I: Layer>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    vr: (*const ValueReference, usize),
    orders: *const i32,
    values: (*mut f64, usize),
    f: impl FnOnce(&mut I, &[ValueReference], &[i32], &mut [f64]) -> ResultOf<I>,
) -> StatusOf<I> {
    unsafe {
        with::<I>(c, call, args, |i| {
            let vr = input(vr.0, vr.1, I::Std::VRS)?;
            let orders = input(orders, vr.len(), I::Std::ORDERS)?;
            let v = output(values.0, values.1, I::Std::VALUES)?;
            f(i, vr, orders, v)
        })
    }
}

/// fmiXGetDirectionalDerivative (and fmi3GetAdjointDerivative): the
/// arrays' names are [`Standard::PARTIALS`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn partial_derivative<I: Layer>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    unknowns: (*const ValueReference, usize),
    knowns: (*const ValueReference, usize),
    seed: (*const f64, usize),
    sensitivity: (*mut f64, usize),
    f: impl FnOnce(&mut I, &[ValueReference], &[ValueReference], &[f64], &mut [f64]) -> ResultOf<I>,
) -> StatusOf<I> {
    let [n_unknowns, n_knowns, n_seed, n_sensitivity] = I::Std::PARTIALS;
    unsafe {
        with::<I>(c, call, args, |i| {
            let unknowns = input(unknowns.0, unknowns.1, n_unknowns)?;
            let knowns = input(knowns.0, knowns.1, n_knowns)?;
            let seed = input(seed.0, seed.1, n_seed)?;
            let sensitivity = output(sensitivity.0, sensitivity.1, n_sensitivity)?;
            f(i, unknowns, knowns, seed, sensitivity)
        })
    }
}

/// fmi2SetRealInputDerivatives: `orders` and `values` have one element per
/// value reference.
pub unsafe fn input_derivatives<I: Layer>(
    c: *mut c_void,
    call: CallOf<I>,
    args: fmt::Arguments<'_>,
    vr: (*const ValueReference, usize),
    orders: *const i32,
    values: *const f64,
    f: impl FnOnce(&mut I, &[ValueReference], &[i32], &[f64]) -> ResultOf<I>,
) -> StatusOf<I> {
    unsafe {
        with::<I>(c, call, args, |i| {
            let vr = input(vr.0, vr.1, I::Std::VRS)?;
            let orders = input(orders, vr.len(), I::Std::ORDERS)?;
            let v = input(values, vr.len(), I::Std::VALUES)?;
            f(i, vr, orders, v)
        })
    }
}
