#!/usr/bin/env bash
# The Windows stages of the test command (after `cargo run --release -p fmu-packaging`):
#   scripts/cross/test-windows.sh fmu     the win64 DLLs inside target/fmu/*.fmu: export
#       tables exactly the linux64 binaries' FMI functions, imports only Windows' own DLLs;
#       a C master built with mingw (LoadLibrary/GetProcAddress, a C logger) runs S1 (inputs
#       set at every 1 ms communication point, 0-1.5 s), the FMU-state round trip and the
#       pump under Wine, and prints every value as %a: the same master built natively
#       (dlopen) on the linux64 binaries must print the same bytes.
#   scripts/cross/test-windows.sh cargo   the Rust test suite for x86_64-pc-windows-gnu,
#       run under Wine (cargo's target runner).
# Without the Windows binaries or toolchain: a loud SKIPPED, and exit status 1 in CI (CI=true).
# Needs scripts/cross/setup.sh windows (run-tests.sh runs it).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$CROSS_ROOT"

TRIPLE=x86_64-pc-windows-gnu
W="$CROSS_WORK/windows"
FMU_DIR="$CROSS_TARGET_DIR/fmu"
mkdir -p "$W"

# Windows' own DLLs (lower case) that a DLL built by Rust's std with mingw-w64 may import;
# anything else (libgcc_s_seh-1.dll, libwinpthread-1.dll, ...) would have to ship with it.
SYSTEM_DLLS=" kernel32.dll ntdll.dll msvcrt.dll ucrtbase.dll userenv.dll ws2_32.dll advapi32.dll bcrypt.dll bcryptprimitives.dll shell32.dll ole32.dll "

have_windows_tools() {
    command -v x86_64-w64-mingw32-gcc >/dev/null && command -v x86_64-w64-mingw32-objdump >/dev/null &&
        command -v wine >/dev/null
}

wine_env() {
    WINEPREFIX=$("$CROSS_ROOT/scripts/cross/wine-prefix.sh")
    export WINEPREFIX WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
}

stop_wine() { # ends the wineserver that this script's Wine runs started in its prefix
    if [ -n "${WINEPREFIX:-}" ]; then wineserver -k 2>/dev/null || true; fi
}

dll_exports() { # the export name table of a PE DLL
    x86_64-w64-mingw32-objdump -p "$1" |
        awk '/\[Ordinal\/Name Pointer\] Table/ { on = 1; next }
             on && /^[ \t]*\[ *[0-9]+\]/ { print $NF; next }
             { on = 0 }' | sort
}

so_exports() { # the defined dynamic FMI symbols of an ELF shared object
    nm -D --defined-only "$1" | awk '{ print $NF }' | grep '^fmi2' | sort
}

dll_imports() { x86_64-w64-mingw32-objdump -p "$1" | awk '/DLL Name:/ { print tolower($3) }' | sort -u; }

check_binary_tables() { # ID SO DLL
    local id="$1" so="$2" dll="$3" extra bad=0 imp
    local so_list="$W/$id.so.exports" dll_list="$W/$id.dll.exports"
    so_exports "$so" >"$so_list"
    dll_exports "$dll" >"$dll_list"
    if [ ! -s "$so_list" ]; then
        echo "FAIL $id: the linux64 binary exports no fmi2* function" >&2
        return 1
    fi
    if ! diff -u "$so_list" "$dll_list" >"$W/$id.exports.diff"; then
        echo "FAIL $id: the DLL's export table differs from the linux64 binary's FMI functions:" >&2
        cat "$W/$id.exports.diff" >&2
        bad=1
    else
        echo "ok   $id: win64 DLL exports exactly the $(wc -l <"$so_list") fmi2* functions of linux64 (and nothing else)"
    fi
    extra=""
    for imp in $(dll_imports "$dll"); do
        case "$imp" in api-ms-win-*) continue ;; esac
        [[ "$SYSTEM_DLLS" == *" $imp "* ]] || extra="$extra $imp"
    done
    if [ -n "$extra" ]; then
        echo "FAIL $id: the DLL imports non-system DLLs:$extra" >&2
        bad=1
    else
        echo "ok   $id: imports only Windows' own DLLs: $(dll_imports "$dll" | tr '\n' ' ')"
    fi
    return "$bad"
}

compare_runs() { # WHAT LINUX_OUT WINDOWS_OUT MIN_LINES
    local what="$1" a="$2" b="$3" n
    n=$(wc -l <"$a")
    if [ "$n" -lt "$4" ]; then
        echo "FAIL $what: the linux64 run printed only $n lines (expected >= $4)" >&2
        return 1
    fi
    if cmp -s "$a" "$b"; then
        echo "ok   $what: win64 under Wine and linux64 print the same $n lines of %a values (bit-identical)"
    else
        echo "FAIL $what: win64 and linux64 differ; first differences:" >&2
        diff "$a" "$b" | head -n 8 | cut -c1-220 >&2
        return 1
    fi
}

stage_fmu() {
    local valve="$FMU_DIR/pilot_valve.fmu" pump="$FMU_DIR/pump_circuit.fmu" t0 bad=0
    for f in "$valve" "$pump"; do
        [ -f "$f" ] || { echo "FAIL: $f missing (run cargo run --release -p fmu-packaging first)" >&2; return 1; }
    done
    if ! have_windows_tools || ! python3 -c 'import sys, zipfile; n = zipfile.ZipFile(sys.argv[1]).namelist(); sys.exit("binaries/win64/pilot_valve.dll" not in n)' "$valve"; then
        cross_skip_required "Windows FMU tests: $valve has no binaries/win64/pilot_valve.dll or mingw/Wine is missing" \
            "Install with scripts/cross/setup.sh windows, then package again." || return 1
        return 0
    fi
    for f in "$valve" "$pump"; do
        if python3 -c 'import sys, zipfile; sys.exit(any("bcryptprimitives" in n.lower() for n in zipfile.ZipFile(sys.argv[1]).namelist()))' "$f"; then :; else
            echo "FAIL: $f contains the test-only bcryptprimitives stand-in" >&2
            bad=1
        fi
    done
    wine_env
    trap stop_wine EXIT
    local id
    for id in pilot_valve pump_circuit; do
        mkdir -p "$W/$id"
        cross_unzip "$FMU_DIR/$id.fmu" "binaries/linux64/$id.so" "$W/$id/$id.so"
        cross_unzip "$FMU_DIR/$id.fmu" "binaries/win64/$id.dll" "$W/$id/$id.dll"
        check_binary_tables "$id" "$W/$id/$id.so" "$W/$id/$id.dll" || bad=1
    done

    t0=$(cross_now)
    local cflags=(-std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off)
    gcc "${cflags[@]}" -o "$W/fmu_master" tests/c/fmu_master.c -ldl -lm
    x86_64-w64-mingw32-gcc "${cflags[@]}" -D__USE_MINGW_ANSI_STDIO=1 -o "$W/fmu_master.exe" tests/c/fmu_master.c
    echo "ok   C master built natively (dlopen) and with mingw (LoadLibrary) ($(cross_since "$t0") s)"

    local vguid pguid
    vguid=$(cross_guid "$valve")
    pguid=$(cross_guid "$pump")
    run_both() { # NAME GUID ID ARGS...
        local name="$1" guid="$2" id="$3"
        shift 3
        local t1
        t1=$(cross_now)
        if ! "$W/fmu_master" "$W/$id/$id.so" "$guid" "$@" >"$W/$name.linux64.txt" 2>"$W/$name.linux64.err"; then
            echo "FAIL $name: the linux64 run failed:" >&2
            cat "$W/$name.linux64.err" >&2
            return 1
        fi
        if ! wine "$W/fmu_master.exe" "$(winepath -w "$W/$id/$id.dll" 2>/dev/null)" "$guid" "$@" \
            >"$W/$name.win64.txt" 2>"$W/$name.win64.err"; then
            echo "FAIL $name: the win64 run under Wine failed:" >&2
            cat "$W/$name.win64.err" >&2
            return 1
        fi
        echo "     $name: both runs $(cross_since "$t1") s"
    }
    run_both s1 "$vguid" pilot_valve s1 &&
        compare_runs "pilot_valve S1 (held inputs, 1 ms, 0-1.5 s, 14 outputs)" "$W/s1.linux64.txt" "$W/s1.win64.txt" 1501 || bad=1
    grep -h '^logger:' "$W/s1.win64.txt" || true
    run_both state "$vguid" pilot_valve state &&
        compare_runs "pilot_valve FMU state round trip (get/serialize/deserialize/set, rerun 0.5-1.0 s)" \
            "$W/state.linux64.txt" "$W/state.win64.txt" 4 || bad=1
    grep -h '^state:' "$W/state.win64.txt" || true
    run_both pump "$pguid" pump_circuit run 0.5 0 1 2 3 &&
        compare_runs "pump_circuit default run (1 ms, 0-0.5 s, Q Ph Qpump n_eff)" "$W/pump.linux64.txt" "$W/pump.win64.txt" 500 || bad=1
    return "$bad"
}

stage_cargo() {
    if ! have_windows_tools || ! cross_route "$TRIPLE" >/dev/null; then
        cross_skip_required "cargo test --target $TRIPLE: no Windows toolchain or Wine" \
            "Install with scripts/cross/setup.sh windows." || return 1
        return 0
    fi
    wine_env
    trap stop_wine EXIT
    # The test hosts' variadic C logger, built with the target's compiler (a test under Wine
    # cannot start the Linux compiler itself).
    x86_64-w64-mingw32-gcc -shared -O1 -o "$W/capture_logger.dll" crates/fmi2-test-host/c/capture_logger.c
    PILOT_VALVE_TEST_LOGGER=$(winepath -w "$W/capture_logger.dll" 2>/dev/null)
    export PILOT_VALVE_TEST_LOGGER
    # The FMI 3.0 header probe (sizes and enumerators as the target's C compiler sees them).
    x86_64-w64-mingw32-gcc -O1 -I crates/fmi3-layer/headers -o "$W/fmi3_header_probe.exe" \
        crates/fmi3-layer/tests/header/pin.c
    FMI3_HEADER_PROBE=$(winepath -w "$W/fmi3_header_probe.exe" 2>/dev/null)
    export FMI3_HEADER_PROBE
    export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER=wine
    cross_say "route: $(cross_route "$TRIPLE"), runner: wine, logger: $PILOT_VALVE_TEST_LOGGER"
    # cvode_bench is Linux only: it dlopens Debian's libsundials and the linux64 FMU binary
    # (and its CPU clock is POSIX's clock_gettime)
    cross_test_cargo "$TRIPLE" test --release --workspace --exclude cvode_bench
}

case "${1:-}" in
fmu) stage_fmu ;;
cargo) stage_cargo ;;
*)
    echo "usage: $0 fmu|cargo" >&2
    exit 2
    ;;
esac
