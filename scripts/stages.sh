# shellcheck shell=bash
# Sourced by run-tests.sh and scripts/quick-test.sh (not run): a timed stage of a test command.
# `stage NAME CMD ARGS...` prints "==> NAME", runs CMD (under set -e a failure ends the
# command), prints "<== NAME: S s" and appends "S s  NAME" to STAGE_TIMES. STAGE_NAME and
# STAGE_T0 are the running stage's (for an EXIT trap that reports a failure).

STAGE_TIMES=()
STAGE_NAME=""
STAGE_T0=""

now_us() {
    if [ -n "${EPOCHREALTIME:-}" ]; then echo "${EPOCHREALTIME//[.,]/}"; else echo "$(($(date +%s) * 1000000))"; fi
}
secs() { # microseconds since $1, as seconds with one decimal
    local d=$(($(now_us) - $1))
    printf '%d.%d' "$((d / 1000000))" "$((d % 1000000 / 100000))"
}

stage() {
    local name="$1"
    shift
    echo
    echo "==> $name"
    local t0 s
    t0=$(now_us)
    STAGE_NAME="$name"
    STAGE_T0="$t0"
    "$@"
    s=$(secs "$t0")
    echo "<== $name: $s s"
    STAGE_TIMES+=("$(printf '%7s s  %s' "$s" "$name")")
}
