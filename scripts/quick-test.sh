#!/usr/bin/env bash
# The quick loop, for iterating on the model: the fast Rust tests of the model, the solver and
# both FMI layers, the linux64 FMUs packaged, and a named subset of the Python tests through
# fmpy; all built with the cargo profile `quick` (release optimisation, no LTO, 16 codegen
# units, incremental; Cargo.toml) in target/quick/. Not the test suite: `./run-tests.sh` runs
# every test (what CI runs, .ci/run). Prints each stage's time and the total at the end.
#
# Runs (cargo test --profile quick):
#   rodas        unit tests, tests/solver, tests/options, tests/scalar
#   valve        unit tests, tests/model (flow laws, terms against docs/model.md, Jacobian),
#                tests/fmu (the adapter driven as a master drives it)
#   fmi_layer_core unit tests;   fmi2_layer unit tests, tests/layer;   fmi3_layer unit tests,
#                tests/layer, tests/header
#   pilot_valve, pilot_valve_fmi3   tests/c_api and tests/alloc (the valve's FMI 2.0 and 3.0
#                binaries through their C functions, dlopen'ed)
# Skips (./run-tests.sh runs them): valve tests/scenarios (S1 figures and the Radau5 oracle)
# and tests/datasheet (the data sheet engine and targets; 5 s to run), tests/hardening of both
# binaries (fuzzers, faults, step limit, threads; 15 s each to run), pump, pump_circuit, cvode_bench, fmi_md, fmi_core,
# fmu-packaging's own tests, doc tests; valgrind; the win64 and aarch64 binaries; the CVODE
# comparison; every Python test not in PYTEST_QUICK below.
#
# Packages: FMU_PROFILE=quick FMU_PLATFORMS=linux64 cargo run --profile quick -p fmu-packaging,
# so target/fmu/ then holds linux64-only FMUs built without LTO (./run-tests.sh packages them
# again in full).
#
# Usage: scripts/quick-test.sh [PYTEST ARGS]   (extra arguments go to pytest, e.g. -x)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
CARGO="${CARGO:-cargo}"
source tests/python/venv.sh
source scripts/stages.sh # stage NAME CMD...: timed; the times in STAGE_TIMES

# The Python tests of the loop (2-4 s measured): whole files, less the tests of S1 integrated by
# fmpy's CVode (FMI 2.0 and FMI 3.0, about 1.3 s each; ./run-tests.sh runs them). The default experiment (FMI 2.0; FMI 3.0 in CS
# and ME), S1 with ramps against docs/model.md's figures and the Rust scenario runner, Model
# Exchange (the description, the open steady valve's linearisation), S1 held in FMI 3.0 against
# FMI 2.0 bit for bit, fmpy validate and fmutool on both FMUs, FMU states and tuning.
# pytest fails on a file that no longer exists; a renamed deselected test simply runs.
PYTEST_QUICK=(
    tests/python/test_default_run.py
    tests/python/test_s1.py
    tests/python/test_model_exchange.py
    --deselect tests/python/test_model_exchange.py::test_s1_by_cvode_agrees_with_co_simulation
    --deselect tests/python/test_model_exchange.py::test_s1_me_against_cs_timing
    tests/python/test_fmi3_runs.py
    --deselect tests/python/test_fmi3_runs.py::test_s1_by_cvode_agrees_with_co_simulation
    tests/python/test_validate.py
    tests/python/test_fmi3_validate.py
    tests/python/test_state.py
)

CARGO_QUICK=(
    --profile quick
    -p rodas -p valve -p fmi_layer_core -p fmi2_layer -p fmi3_layer -p pilot_valve -p pilot_valve_fmi3
    --lib --test solver --test options --test scalar --test model --test fmu --test layer
    --test header --test c_api --test alloc
)

load() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?"; }
T0=$(now_us)
LOAD0=$(load)
# A failed stage ends the script (set -e): say so, with the times of the stages before it.
failed() {
    echo
    echo "quick loop FAILED (exit $1) after $(secs "$T0") s (load average $LOAD0 at the start, $(load) at the end):"
    printf '%s\n' "${STAGE_TIMES[@]}"
    [ -z "$STAGE_T0" ] || printf '%7s s  %s: FAILED\n' "$(secs "$STAGE_T0")" "$STAGE_NAME"
}
trap 'rc=$?; [ "$rc" -eq 0 ] || failed "$rc"' EXIT
stage "python venv (.venv, pinned packages)" ensure_venv "$ROOT"
stage "cargo build --profile quick: model, solver, FMI layers, both binaries' C API tests" \
    "$CARGO" test "${CARGO_QUICK[@]}" --no-run
stage "cargo test --profile quick (the same tests, run)" "$CARGO" test "${CARGO_QUICK[@]}"
export FMU_PROFILE=quick # the packaging's binaries and scenario runner, and util.SCENARIOS
stage "package the linux64 FMUs (FMU_PROFILE=quick FMU_PLATFORMS=linux64 fmu-packaging)" \
    env FMU_PLATFORMS=linux64 "$CARGO" run --profile quick -p fmu-packaging
stage "pytest: the quick subset (PYTEST_QUICK)" \
    "$ROOT/.venv/bin/python" -m pytest -q "${PYTEST_QUICK[@]}" "$@"
echo
echo "quick loop passed in $(secs "$T0") s (load average $LOAD0 at the start, $(load) at the end):"
printf '%s\n' "${STAGE_TIMES[@]}"
echo "(the full suite, what CI runs: ./run-tests.sh)"
