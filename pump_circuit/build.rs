//! Link guard for the cdylib. pump_circuit depends on pilot_valve without its `fmu-exports`
//! feature, so `cargo build -p pump_circuit` links no valve `fmi2*` symbols. But a build that
//! also selects the root package (`cargo build --workspace`) unifies features and links
//! pilot_valve *with* its exports into this cdylib: duplicate `fmi2*` definitions. The
//! pump's own objects come first on the link line, so with `--allow-multiple-definition`
//! the linker keeps the pump's functions (tests/exports.rs checks that the loaded cdylib
//! accepts the pump's GUID and rejects the valve's).
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,--allow-multiple-definition");
    println!("cargo:rerun-if-changed=build.rs");
}
