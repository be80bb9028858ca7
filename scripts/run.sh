#!/usr/bin/env bash
# README's first command: set up, build, and run one scenario with the jamsim command line.
# Usage: scripts/run.sh SCENARIO [jamsim run options...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"
"$top/scripts/build.sh" build -DJAMSIM_BUILD_TESTS=OFF -DJAMSIM_BUILD_BENCH=OFF >/dev/null
exec "$top/build/jamsim" run "$@"
