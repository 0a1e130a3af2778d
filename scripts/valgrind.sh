#!/usr/bin/env bash
# valgrind memcheck over the C-API workloads of the valve's binaries, on the release build:
#   fmi2  tests/hardening/valgrind_driver.rs (the FMI 2.0 cdylib): full S1 with ramps, FMU
#         state get/set/serialize/deserialize, 1,000 instantiate/free cycles;
#   fmi3  crates/pilot-valve-fmi3/tests/hardening/valgrind_driver.rs (the FMI 3.0 cdylib): S1
#         with inputs held, a stretch with intermediate-update callbacks that call back into
#         the instance, Model Exchange, FMU state get/set/serialize/deserialize, 1,000
#         instantiate/free cycles;
#   all   (the default) fmi2, then fmi3; it stops at the first that fails.
# Exit status non-zero on any memcheck error or any definitely/indirectly lost byte (the log's
# first 200 lines are then printed); 2 when valgrind or a driver cannot be had.
# Usage: scripts/valgrind.sh [fmi2|fmi3|all]   (from anywhere in the repository)
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
case "$which" in
  fmi2 | fmi3 | all) ;;
  *) echo "usage: scripts/valgrind.sh [fmi2|fmi3|all] (got: $which)" >&2; exit 2 ;;
esac
if ! command -v valgrind >/dev/null && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  echo "installing valgrind (apt-get)"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null
fi
command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)" >&2; exit 2; }

# memcheck STANDARD: builds the hardening test binary of that standard's package (fmi2: the
# workspace root's, the pilot_valve cdylib; fmi3: pilot_valve_fmi3's) and runs its ignored
# valgrind_driver::valgrind_workload under memcheck.
memcheck() {
  local std="$1" package label
  case "$std" in
    fmi2) package=(); label="" ;;
    fmi3) package=(-p pilot_valve_fmi3); label=" (FMI 3.0)" ;;
  esac
  local bin
  bin=$(cargo test --release "${package[@]}" --test hardening --no-run --message-format=json 2>/dev/null \
    | python3 -c 'import sys, json
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "hardening" and m.get("executable"):
        print(m["executable"])')
  [ -n "$bin" ] || { echo "could not build the$label driver" >&2; exit 2; }
  local log start end status=0
  log=$(mktemp)
  start=$(date +%s)
  valgrind --tool=memcheck --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect --error-exitcode=1 --log-file="$log" \
    "$bin" --ignored --test-threads=1 --nocapture --exact valgrind_driver::valgrind_workload || status=$?
  end=$(date +%s)
  grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|in use at exit" "$log" || true
  echo "valgrind run$label: $((end - start)) s, exit status $status (log: $log)"
  if [ "$status" -ne 0 ]; then
    sed -n '1,200p' "$log"
    exit "$status"
  fi
}

case "$which" in
  fmi2) memcheck fmi2 ;;
  fmi3) memcheck fmi3 ;;
  all) memcheck fmi2; memcheck fmi3 ;;
esac
