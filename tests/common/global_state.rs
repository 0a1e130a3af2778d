//! "No global mutable state" checked on a built binary: the symbols of the
//! project's crates that live in a writable section (`.data`, `.bss`, and the
//! thread-local `.tdata`, `.tbss`) of a cdylib, from binutils' `objdump -t`.
//! A `static mut`, a `static` with interior mutability (atomics, locks,
//! `OnceLock`) or a `thread_local!` of ours would be there; constant tables
//! with pointers sit in `.data.rel.ro`, which is read-only after relocation.
//! The standard library's own statics (panic count, hooks) are not ours.

use std::path::Path;

/// Demangled prefixes of the project's crates.
const OURS: [&str; 8] = [
    "valve::",
    "rodas::",
    "fmi_core::",
    "fmi_md::",
    "fmi2_layer::",
    "fmi3_layer::",
    "pilot_valve::",
    "pilot_valve_fmi3::",
];

/// The project's symbols in writable sections of the binary at `path`.
pub fn writable_symbols_of_ours(path: &Path) -> Vec<String> {
    let out = std::process::Command::new("objdump")
        .args(["-t", "-C"])
        .arg(path)
        .output()
        .expect("`objdump` (binutils) is needed to list the cdylib's symbols");
    assert!(out.status.success(), "objdump -t {}", path.display());
    let text = String::from_utf8_lossy(&out.stdout);
    let table: Vec<&str> = text.lines().filter(|l| l.contains(" .text\t")).collect();
    assert!(
        !table.is_empty(),
        "no symbol table in {} (stripped?)",
        path.display()
    );
    text.lines()
        .filter(|l| {
            l.split_whitespace()
                .any(|w| matches!(w, ".data" | ".bss" | ".tdata" | ".tbss"))
        })
        .filter(|l| OURS.iter().any(|p| l.contains(p)))
        .map(str::to_owned)
        .collect()
}
