#!/usr/bin/env bash
# The FMU's Co-Simulation against CVODE on its Model Exchange, at matched accuracy
# (crates/cvode-bench): installs Debian's libsundials-dev if missing, checks the bench's
# CVODE declarations against the installed 6.4 headers (crates/cvode-bench/pin/cvode_pin.c),
# and runs the bench on the packaged FMU's linux64 binary (target/fmu/pilot_valve.fmu),
# else on the cdylib target/release/libpilot_valve.so.
#   scripts/cvode-bench.sh              the quick mode: it works, the numbers are sane
#   scripts/cvode-bench.sh --full ARGS  the full comparison (ARGS go to cvode_bench, e.g.
#                                       --runs 5 --tables; cvode_bench --help lists them)
set -euo pipefail
source "$(dirname "$0")/cross/lib.sh"
cd "$CROSS_ROOT"
CARGO="${CARGO:-cargo}"

mode=(--quick)
if [ "${1:-}" = --full ]; then
    mode=()
    shift
fi

cross_apt libsundials-dev
"${CC:-cc}" -std=c11 -fsyntax-only crates/cvode-bench/pin/cvode_pin.c
cross_say "crates/cvode-bench/src/sundials.rs: declarations equal to the SUNDIALS $(
    sed -n 's/^#define SUNDIALS_VERSION "\(.*\)"/\1/p' /usr/include/sundials/sundials_config.h) headers"

fmu="$CROSS_TARGET_DIR/fmu/pilot_valve.fmu"
if [ -f "$fmu" ]; then
    lib="$CROSS_TARGET_DIR/cvode-bench/pilot_valve.so"
    mkdir -p "$(dirname "$lib")"
    cross_unzip "$fmu" binaries/linux64/pilot_valve.so "$lib"
else
    "$CARGO" build --release -p pilot_valve
    lib="$CROSS_TARGET_DIR/release/libpilot_valve.so"
fi
# The bench's binary. run-tests.sh sets CVODE_BENCH_PREBUILT=1: its `cargo test --workspace
# --release` stage built it (the target of the bench's CLI test) and no later stage touches
# it, while a cargo command here would redo work: `cargo run -p cvode_bench` resolves the
# dependencies' features for this package alone (fmi_md without `xml`, simba without
# `default`; cargo's --unit-graph) and recompiles nalgebra and valve, and `cargo test
# --workspace --no-run` relinks every test of the root crate after the packaging rebuilt
# its cdylib.
bin="$CROSS_TARGET_DIR/release/cvode_bench"
if [ "${CVODE_BENCH_PREBUILT:-}" != 1 ] || [ ! -x "$bin" ]; then
    "$CARGO" build --release -q -p cvode_bench
fi
"$bin" --fmu "$lib" "${mode[@]}" "$@"
