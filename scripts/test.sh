#!/usr/bin/env bash
# README's test command: set up, build with warnings as errors, run the whole test suite; under CI
# (CI=true) or with JAMSIM_SANITIZE=1, also build and run it once more under ASan+UBSan; under CI,
# also run every fuzz target for 60 s (scripts/fuzz.sh), failing on any finding.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"

ctest_args=()
run_suite() {
  local dir=$1
  shift
  "$top/scripts/build.sh" "$dir" -DJAMSIM_WERROR=ON -DJAMSIM_BUILD_BENCH=OFF "$@"
  (cd "$top/$dir" && ctest --output-on-failure --no-tests=error -j "$(nproc)" --timeout 600 "${ctest_args[@]}")
}

echo "== tests (Release, warnings as errors)"
run_suite build-test
if [ "${CI:-}" = "true" ] || [ "${JAMSIM_SANITIZE:-0}" = "1" ]; then
  echo "== tests under AddressSanitizer + UndefinedBehaviorSanitizer"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # The browser tests check the page, which the sanitizers do not see; the view command's C++
  # runs under them in test_view_command. Leaving them out keeps CI inside its time budget.
  ctest_args=(-LE browser)
  run_suite build-asan -DJAMSIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
if [ "${CI:-}" = "true" ]; then
  echo "== fuzz targets, 60 s each (clang + libFuzzer)"
  "$top/scripts/fuzz.sh" all 60
fi
