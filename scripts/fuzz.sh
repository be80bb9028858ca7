#!/usr/bin/env bash
# Builds one libFuzzer target of fuzz/ (or all) with clang into build-fuzz/ and runs it for SECONDS
# on a scratch copy of its seed corpus (fuzz/corpus/TARGET) plus its regressions
# (fuzz/regressions/TARGET), so the run never writes into the tree. New crash, leak, timeout or
# out-of-memory inputs go to build-fuzz/findings/TARGET/; the exit status is non-zero if any run
# found one. With `all`, the targets run two at a time (the CI machine has two cores).
# FUZZ_KEEP_GOING=1 (for a long campaign) runs libFuzzer's fork mode, which records every finding
# and carries on instead of stopping at the first.
# Usage: scripts/fuzz.sh TARGET|all SECONDS
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$top/build-fuzz
targets=(scenario plan_reply state_reply peer_endpoint hello trace study set)

usage() {
  echo "usage: scripts/fuzz.sh TARGET|all SECONDS (targets: ${targets[*]})" >&2
  exit 2
}
[ $# -eq 2 ] || usage
[[ $2 =~ ^[0-9]+$ ]] || usage
seconds=$2
if [ "$1" = all ]; then
  chosen=("${targets[@]}")
else
  [[ " ${targets[*]} " == *" $1 "* ]] || usage
  chosen=("$1")
fi

# Per target: the work one input may take (the YAML targets parse and load whole documents, `trace`
# runs a whole `analyze`), and the largest input tried.
timeout_of() { case $1 in scenario | trace | study | set) echo 5 ;; *) echo 2 ;; esac; }
max_len_of() { case $1 in scenario | trace | study) echo 8192 ;; *) echo 4096 ;; esac; }

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DJAMSIM_FUZZ=ON -DJAMSIM_BUILD_TESTS=OFF -DJAMSIM_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target "${chosen[@]/#/fuzz_}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

run_one() {
  local t=$1 work=$build/work/$1 found=$build/findings/$1
  rm -rf "$work"
  mkdir -p "$work/corpus" "$found"
  cp -r "$top/fuzz/corpus/$t/." "$work/corpus/"
  [ -d "$top/fuzz/regressions/$t" ] && cp -r "$top/fuzz/regressions/$t/." "$work/corpus/"
  local extra=()
  [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  local dict=()
  [ -f "$top/fuzz/dict/$t.dict" ] && dict=("-dict=$top/fuzz/dict/$t.dict")
  local status=0
  (cd "$work" && "$build/fuzz/fuzz_$t" "$work/corpus" "${dict[@]}" "${extra[@]}" -max_total_time="$seconds" \
    -timeout="$(timeout_of "$t")" -rss_limit_mb=2048 -max_len="$(max_len_of "$t")" \
    -artifact_prefix="$found/" -print_final_stats=1 >"$work/log" 2>&1) || status=$?
  # Fork mode carries on past a finding; what it wrote to findings/ decides the status.
  if [ $status -eq 0 ] && [ -n "$(ls -A "$found")" ]; then status=1; fi
  # The last progress line (its cov: and exec figures), in plain or fork mode.
  { grep -E '^#[0-9]+:?[[:space:]].*cov: ' "$work/log" || true; } | tail -n 1 | sed "s/^/$t: /"
  if [ $status -ne 0 ]; then
    echo "$t: FINDING (status $status), input in $found/; log $work/log:" >&2
    { grep -E '^(==[0-9]+==|SUMMARY|ALARM|artifact_prefix|Test unit written)' "$work/log" || true; } |
      head -n 8 >&2
  fi
  return $status
}

failed=()
pids=()
names=()
for t in "${chosen[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || failed+=("${names[0]}")
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed+=("${names[$i]}")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (build-fuzz/findings/)" >&2
  exit 1
fi
echo "fuzz: no findings in ${chosen[*]} (${seconds}s each)"
