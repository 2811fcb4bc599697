#!/usr/bin/env bash
# Builds gda and runs every test: unit, database, server (e2e) and browser.
# usage: scripts/test.sh [ctest args...]   e.g. scripts/test.sh -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
ctest --preset release --output-on-failure -j2 "$@"
