#!/usr/bin/env bash
# Build heelwave's Python wheel (python/: PyO3 + maturin) and test it: a virtual environment
# in target/venv (made with python3 -m venv when missing, its packages from PyPI pinned in
# python/requirements-test.txt, reused while that file is unchanged; nothing is installed
# into the system Python), the wheel built with `maturin build --release` into
# target/wheels and installed into the venv, then pytest on python/tests (the Python and the
# command line give identical numbers; a campaign on a 2-worker Dask LocalCluster end to end).
# The tests compare with the command line's binary: HEELWAVE_BIN, default
# target/release/heelwave (built here when missing).
#
#   scripts/test-python.sh [PYTEST ARGS...]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"

venv=target/venv
reqs=python/requirements-test.txt
stamp=$venv/.requirements-test.txt
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$reqs" "$stamp"; then
  log "Python venv $venv (python3 -m venv; pip install -r $reqs)"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$reqs"
  cp "$reqs" "$stamp"
fi

profile=$(pin test_profile)
log "Python wheel: maturin build --profile $profile (python/Cargo.toml)"
rm -f target/wheels/heelwave-*.whl
"$venv/bin/maturin" build --profile "$profile" --quiet -m python/Cargo.toml -i "$venv/bin/python" --out target/wheels
"$venv/bin/pip" install -q --disable-pip-version-check --force-reinstall --no-deps target/wheels/heelwave-*.whl

export HEELWAVE_BIN="${HEELWAVE_BIN:-$HW_ROOT/target/$profile/heelwave}"
if [ ! -x "$HEELWAVE_BIN" ]; then
  log "building the command line for the comparison (cargo build --profile $profile)"
  cargo build --profile "$profile" --quiet --bin heelwave
fi
log "pytest python/tests"
cd python/tests
"$HW_ROOT/$venv/bin/python" -m pytest -q -p no:cacheprovider "$@"
