#!/usr/bin/env bash
# make bench-peers: pyfuzzy against ferrifuzz, pyfuzzylite, simpful, scikit-fuzzy, a numpy
# implementation and Pinocchio, in ONE process, into the "Peers" section of BENCHMARKS.md.
#
# Creates its own venv (target/venv-peers, separate from .venv: the peers' dependencies
# never touch the project's), installs the pinned peers (requirements-peers.txt, a complete
# closure installed with --no-deps) and the freshly built pyfuzzy wheel from target/wheels/
# (`make wheel` builds it; `make bench-peers` depends on it), then runs bench_peers.py.
# Extra arguments go to bench_peers.py (e.g. --rounds 3, --out /tmp/B.md).
#
# Environment: PYTHON (base interpreter, default python3; must match the wheel's ABI),
# PEERS_VENV (venv path), WHEEL_DIR (where the pyfuzzy wheel is, default target/wheels).
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
VENV="${PEERS_VENV:-$ROOT/target/venv-peers}"
PY="$VENV/bin/python"
REQ="$HERE/requirements-peers.txt"

if [ ! -x "$PY" ]; then
    "${PYTHON:-python3}" -m venv "$VENV"
fi

STAMP="$VENV/.peers-stamp"
WANT="$(sha256sum "$REQ" | cut -d' ' -f1)"
if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$WANT" ]; then
    echo "bench-peers: installing the pinned peers into $VENV"
    "$PY" -m pip install -q --disable-pip-version-check --no-deps -r "$REQ"
    echo "$WANT" > "$STAMP"
fi

shopt -s nullglob
WHEEL_DIR="${WHEEL_DIR:-$ROOT/target/wheels}"
wheels=("$WHEEL_DIR"/pyfuzzy-*.whl)
if [ ${#wheels[@]} -eq 0 ]; then
    echo "bench-peers: no pyfuzzy wheel in $WHEEL_DIR (run 'make wheel' first)" >&2
    exit 1
fi
WHEEL="$(ls -t "${wheels[@]}" | head -n1)"
echo "bench-peers: installing $(basename "$WHEEL")"
"$PY" -m pip install -q --disable-pip-version-check --no-deps --force-reinstall "$WHEEL"

cd "$HERE"
exec "$PY" bench_peers.py --repo "$ROOT" --out "$ROOT/BENCHMARKS.md" "$@"
