#!/usr/bin/env bash
# Configures and builds gda (Release by default; ccache when present).
# usage: scripts/build.sh [preset]   presets: release (default), debug, asan
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
