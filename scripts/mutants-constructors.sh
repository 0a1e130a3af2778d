#!/usr/bin/env bash
# Mutation testing of the model's constructors (README "Mutation testing").
#
# cargo-mutants never mutates inside a function named `new`, and the model computes every
# coefficient of its equations in one: `Derived::new` (2.28 of (8), cos(beta) of (21), the
# areas' factors, ...) and `TubeConst::new` (the tube law's constants). This script copies the
# committed tree to a temporary directory, renames those two constructors there, and runs
# cargo mutants on them with the model's test binary; `mutants.out/` is written to the
# repository root (ignored by git). Extra arguments go to cargo mutants (e.g. `--shard 1/2`).
set -euo pipefail
root=$(git rev-parse --show-toplevel)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git -C "$root" archive HEAD | tar -x -C "$tmp"
params="$tmp/crates/valve/src/model/params.rs"
flow="$tmp/crates/valve/src/model/flow.rs"
sed -i 's/^    fn new(p: &ParamValues) -> Self {/    fn derive(p: \&ParamValues) -> Self {/;
        s/Derived::new(/Derived::derive(/;
        s/pub fn new(d: f64, L: f64, nu: f64, rho: f64)/pub fn make(d: f64, L: f64, nu: f64, rho: f64)/;
        s/TubeConst::new(/TubeConst::make(/g' "$params"
sed -i 's/TubeConst::new(/TubeConst::make(/g' "$flow"
# the renames must all have happened (the script fails rather than test the wrong code)
for pat in 'fn derive(p: &ParamValues)' 'Derived::derive(' 'pub fn make(d: f64' 'TubeConst::make(p.d1'; do
    grep -qF "$pat" "$params" || { echo "rename failed: $pat not in params.rs" >&2; exit 1; }
done
if grep -qE 'TubeConst::new|Derived::new' "$params" "$flow"; then
    echo "rename incomplete" >&2
    exit 1
fi
cd "$tmp"
cargo mutants -p valve -f crates/valve/src/model/params.rs -F 'in (Derived::derive|TubeConst::make)' \
    --profile mutants -j 1 --timeout 120 --cargo-arg=--test=model -o "$root" "$@"
