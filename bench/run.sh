#!/usr/bin/env bash
# Builds and runs the planner benchmarks and prints one Markdown table (docs/performance.md keeps
# the latest). Usage: bench/run.sh [quick|target|full] [build-dir]
#   quick  (default, a few minutes): paper graph h=1..4, ladder at h=3, random graphs h=1..4
#   target: the issue's target cases only (m=4..6 at h=3, the 10-agent m=15 graph)
#   full   : every graph of the ladder at every horizon and budget (long)
# Timings are medians of 3 repetitions, planner and baseline interleaved in random order in the
# same process, so both see the same machine.
set -euo pipefail
cases=${1:-quick}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-bench}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C "$build" -j2 bench_decisions bench_runs jamsim >/dev/null

case $cases in
  quick) baseline_nodes=200000 ;;
  target) baseline_nodes=300000 ;;
  *) baseline_nodes=3000000 ;;
esac
common=(--benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
        --benchmark_report_aggregates_only=true --benchmark_min_time=0.05 --benchmark_format=console)
echo "decision benchmarks ($cases)..." >&2
"$build/bench/bench_decisions" --cases="$cases" --baseline_nodes="$baseline_nodes" "${common[@]}" \
  --benchmark_out="$out/decisions.json" --benchmark_out_format=json >/dev/null 2>"$out/decisions.log" ||
  { cat "$out/decisions.log" >&2; exit 1; }
echo "run benchmarks..." >&2
"$build/bench/bench_runs" "${common[@]}" --benchmark_out="$out/runs.json" --benchmark_out_format=json \
  >/dev/null 2>"$out/runs.log" || { cat "$out/runs.log" >&2; exit 1; }
echo "whole process: jamsim run scenarios/paper-case-1.yaml --steps 1000..." >&2
python3 "$root/bench/table.py" --decisions "$out/decisions.json" --runs "$out/runs.json" \
  --jamsim "$build/jamsim" --root "$root"
