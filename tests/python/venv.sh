# Sourced by run-tests.sh and run-demo.sh: creates .venv (if missing) in the workspace root and
# installs the pinned Python packages of tests/python/requirements.txt (+ constraints.txt).
# Needs python3 >= 3.11 (numpy 2.4 requires it); PYTHON overrides the interpreter.

ensure_venv() {
    local root="$1"
    local py="${PYTHON:-python3}"
    local venv="$root/.venv"
    if [ ! -x "$venv/bin/python" ]; then
        if ! command -v "$py" >/dev/null 2>&1; then
            echo "error: $py not found; install Python >= 3.11 (or set PYTHON=/path/to/python3)" >&2
            return 1
        fi
        if ! "$py" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)'; then
            echo "error: $("$py" --version 2>&1) is too old: the pinned numpy needs Python >= 3.11" >&2
            return 1
        fi
        echo "creating $venv with $("$py" --version 2>&1)"
        if ! "$py" -m venv "$venv"; then
            echo "error: '$py -m venv' failed (on Debian/Ubuntu: apt-get install python3-venv)" >&2
            return 1
        fi
    fi
    "$venv/bin/python" -m pip install --disable-pip-version-check -q \
        -r "$root/tests/python/requirements.txt" -c "$root/tests/python/constraints.txt"
}
