#!/usr/bin/env bash
# Installs the configured build into a scratch prefix, then builds and runs a project of its own
# (tests/install/scratch) that finds the package and links jamsim::players.
# Usage: check.sh BUILD SRC [CMAKE_OPTION ...] (options for the scratch project, e.g. sanitizer flags)
set -euo pipefail
build=$1
src=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/jamsim"
cmake -S "$src/tests/install/scratch" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" "$@" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/greedy_jammer"
