//! The command line without SUNDIALS (cargo test runs before libsundials-dev is
//! installed): usage, bad arguments and a library that cannot be opened are reported with
//! their exit status, not a panic. The comparison itself runs in scripts/cvode-bench.sh.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cvode_bench"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn help_prints_the_usage() {
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("usage: cvode_bench"), "{out}");
    assert!(out.contains("--quick"), "{out}");
    assert!(out.contains("--native"), "{out}");
}

#[test]
fn bad_arguments_exit_2() {
    for args in [
        &["--runs", "0"][..],
        &["--nominals", "html"],
        &["--frobnicate"],
        &["--fmu"],
        &["--native", "html"],
        &["--rtols", "1e-6,x"],
        &["--rtols", "2"],
        &["--cs-tolerance", "0"],
        &["--no-me", "--native", "off"],
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("usage:"), "{args:?}: {err}");
    }
}

#[test]
fn a_missing_library_exits_2_naming_it() {
    let (code, _, err) = run(&["--cvode", "/nonexistent/libsundials_cvode.so"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/nonexistent/libsundials_cvode.so"), "{err}");
    let (code, _, err) = run(&["--fmu", "/nonexistent/pilot_valve.so"]);
    assert_eq!(code, 2, "{err}");
    if !err.contains("libsundials_cvode.so:") {
        // SUNDIALS is installed here: the FMU is the library reported.
        assert!(err.contains("/nonexistent/pilot_valve.so"), "{err}");
    }
}
