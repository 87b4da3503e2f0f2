#!/usr/bin/env bash
# Runs every check CI runs: lint, the layer contracts, and the whole test suite (headless: the GUI
# tests get a virtual X display from pytest-xvfb). Needs scripts/install.sh to have run.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$(pwd)/.venv/bin:$PATH"

.venv/bin/ruff check .
.venv/bin/ruff format --check .
.venv/bin/lint-imports

if [ -z "${TRUCKLOC_TEST_PG_URL:-}" ] && [ -f scripts/start-postgres.sh ]; then
  # a throwaway PostgreSQL cluster for the history tests; stopped when this script exits
  eval "$(bash scripts/start-postgres.sh)"
  trap 'bash scripts/start-postgres.sh stop >/dev/null 2>&1 || true' EXIT
fi

# one thread for BLAS and for Mesa's software renderer: the window's workers and the test
# thread run numpy and VTK at once, and neither needs threads of its own for test-sized work
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}" LP_NUM_THREADS="${LP_NUM_THREADS:-1}"

set +e
# the suite takes about 10 minutes; a run still going after 30 is hung (faulthandler has
# printed every thread's stack by then): end it rather than wait for CI's limit
timeout --kill-after=30 1800 .venv/bin/python -m pytest "$@"
rc=$?
set -e
if [ $rc = 5 ]; then echo "test.sh: pytest collected no tests" >&2; exit 1; fi
if [ $rc = 124 ] || [ $rc = 137 ]; then echo "test.sh: the tests hung; stopped after 30 minutes" >&2; fi
exit $rc
