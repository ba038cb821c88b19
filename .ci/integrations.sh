#!/usr/bin/env bash
# The RL libraries of docs/integrations.md that pin versions of their own (ray[rllib] pins
# gymnasium, Tianshou pins pandas < 3), each in a fresh virtual environment of its own: the CPU
# build of torch first (any other torch request pulls a CUDA build), then the project and the
# library, then the doc's snippet (docs/snippets/NAME.py) with its tiny default budget.
#
# A library that cannot be installed (no matching version, the resolver finds no set, the index
# cannot be reached) prints "SKIPPED NAME: <pip's last error line>" and does not fail the step;
# a snippet that installs and then fails does. Each install and run is timed, and the versions
# pip resolved are printed (docs/integrations.md quotes them).
#
# INTEGRATIONS_VENVS=DIR keeps the venvs in DIR (default: a temporary directory, removed).
# INTEGRATIONS_ONLY=NAME runs one of them (rllib_ppo, tianshou_ppo); a snippet still running
# after INTEGRATIONS_TIMEOUT seconds (default 900) fails.
set -euo pipefail
cd "$(dirname "$0")/.."
export PIP_DISABLE_PIP_VERSION_CHECK=1 SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy
python=${PYTHON:-python3}
if [ -n "${INTEGRATIONS_VENVS:-}" ]; then
    work=$INTEGRATIONS_VENVS
    mkdir -p "$work"
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi

failed=()

section() { printf '\n=== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

# integration NAME VERSIONS_PATTERN REQUIREMENT...: venv, install, run docs/snippets/NAME.py
integration() {
    local name=$1 versions=$2
    shift 2
    if [ -n "${INTEGRATIONS_ONLY:-}" ] && [ "$INTEGRATIONS_ONLY" != "$name" ]; then
        return 0
    fi
    section "integration $name: install torch==2.13.0, the project, $*"
    local venv="$work/$name" log="$work/$name.pip.log" start=$SECONDS
    rm -rf "$venv"
    "$python" -m venv "$venv"
    if ! { "$venv/bin/python" -m pip install -q "torch==2.13.0" \
        && "$venv/bin/python" -m pip install -q -e . "$@"; } >"$log" 2>&1; then
        local reason
        reason=$(grep -E '^ERROR' "$log" | tail -n 1 || true)
        [ -n "$reason" ] || reason=$(grep -v '^[[:space:]]*$' "$log" | tail -n 1 || true)
        echo "SKIPPED $name: cannot install $*: $reason"
        return 0
    fi
    echo "installed in $((SECONDS - start)) s; versions resolved:"
    "$venv/bin/python" -m pip freeze --exclude-editable | grep -iE "^($versions)==" || true
    section "integration $name: python docs/snippets/$name.py"
    start=$SECONDS
    if timeout "${INTEGRATIONS_TIMEOUT:-900}" "$venv/bin/python" "docs/snippets/$name.py"; then
        echo "PASSED $name: ran in $((SECONDS - start)) s"
    else
        echo "FAILED $name: docs/snippets/$name.py exited $? after $((SECONDS - start)) s"
        failed+=("$name")
    fi
}

integration rllib_ppo "ray|gymnasium|pettingzoo|numpy|torch|dm-tree|pandas" "ray[rllib]==2.61.*"
integration tianshou_ppo "tianshou|gymnasium|pettingzoo|numpy|torch|pandas" \
    "tianshou==2.1.*" "pandas==2.3.*"

if [ "${#failed[@]}" -gt 0 ]; then
    echo "integrations failed: ${failed[*]}" >&2
    exit 1
fi
