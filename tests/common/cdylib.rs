//! Where cargo put a cdylib of this workspace for the running test (or
//! bench) executable. Included with `#[path = ...] mod` by the tests and
//! benches that dlopen a library as an importer does.
#![allow(dead_code)]

use std::path::PathBuf;

/// The cdylib cargo built with this executable: `target/<profile>/deps/<file>`
/// beside the executable (refreshed by every `cargo test`/`cargo bench`; the
/// copy in `target/<profile>/` is refreshed only by `cargo build`), else that
/// copy. `file` is e.g. `"libpilot_valve.so"`.
#[must_use]
pub fn cdylib_named(file: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let candidates = [deps.join(file), deps.parent().unwrap().join(file)];
    candidates
        .iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| {
            panic!("cdylib not found in {candidates:?} (cargo builds it with the tests)")
        })
        .clone()
}

/// The valve's cdylib, `libpilot_valve.so`.
#[must_use]
pub fn cdylib() -> PathBuf {
    cdylib_named("libpilot_valve.so")
}
