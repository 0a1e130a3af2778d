//! No global mutable state in the valve's cdylib (docs/GUARANTEES.md, instances independent).

#[path = "../common/global_state.rs"]
mod check;

#[test]
#[cfg_attr(
    windows,
    ignore = "runs binutils' objdump on an ELF; the Windows DLL is built from the same code"
)]
fn the_cdylib_has_no_writable_static_of_ours() {
    let found = check::writable_symbols_of_ours(&fmi2_test_host::cdylib("pilot_valve"));
    assert!(found.is_empty(), "mutable statics: {found:#?}");
}
