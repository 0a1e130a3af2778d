//! fmi2GetDirectionalDerivative.

use super::*;

pub unsafe extern "C" fn get_directional_derivative<M: FmiModel>(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(
            c,
            Call::GetDirectionalDerivative,
            format_args!("nUnknown={n_unknown}, nKnown={n_known}"),
            |i| {
                let unknowns = input(v_unknown_ref, n_unknown, "vUnknown_ref")?;
                let knowns = input(v_known_ref, n_known, "vKnown_ref")?;
                let dv_known = input(dv_known, n_known, "dvKnown")?;
                let dv_unknown = output(dv_unknown, n_unknown, "dvUnknown")?;
                i.get_directional_derivative(unknowns, knowns, dv_known, dv_unknown)
            },
        )
    }
}
