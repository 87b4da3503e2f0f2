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

set +e
.venv/bin/python -m pytest "$@"
rc=$?
set -e
if [ $rc = 5 ]; then echo "test.sh: pytest collected no tests" >&2; exit 1; fi
exit $rc
