#!/usr/bin/env bash
# Configures and builds jamsim into DIR (default build/) with the given extra CMake options.
# Usage: scripts/build.sh [DIR] [-DOPTION=VALUE ...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-build}
shift || true
cmake -S "$top" -B "$top/$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$top/$dir" -j "$(nproc)"
