#!/usr/bin/env bash
# The newcomer's path through the README's Quick start, in the venv that is
# active: a non-editable install, one real command (it compiles and caches the
# numba kernels, which is what once left a bare site-packages/kickplan/ behind),
# then the editable install over it and the console script from a folder
# outside the repository. Fails on a non-zero exit, on a traceback, or on any
# file of the package left in site-packages after the editable install.
#
# Usage: bash .ci/install_check.sh [EXTRAS]   (EXTRAS e.g. "[test,ray]")
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$PWD"
extras="${1:-}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

run_clean() {
    # Run a command from $scratch; fail if it fails or prints a traceback.
    local log="$scratch/log.txt"
    if ! (cd "$scratch" && "$@") >"$log" 2>&1; then
        cat "$log"
        echo "install check: '$*' failed" >&2
        exit 1
    fi
    if grep -q "Traceback" "$log"; then
        cat "$log"
        echo "install check: '$*' printed a traceback" >&2
        exit 1
    fi
}

site="$(python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"

echo "-- pip install . (non-editable)"
python -m pip install --quiet "$repo"
run_clean kickplan plan --example --json
run_clean kickplan evaluate --games 1 --layouts attack --kick-lengths 4 --out "$scratch/eval"

echo "-- pip install -e .$extras over it"
python -m pip install --quiet -e "$repo$extras"
for leftover in kickplan sim_mujoco controllers kickplan_models _kickplan_gym.py; do
    if [ -e "$site/$leftover" ]; then
        echo "install check: $site/$leftover was left behind by the wheel:" >&2
        find "$site/$leftover" | head -20 >&2
        exit 1
    fi
done
run_clean kickplan plan --example
run_clean kickplan evaluate --games 1 --layouts attack --kick-lengths 4 --out "$scratch/eval2"
echo "-- install check passed"
