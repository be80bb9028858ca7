#!/usr/bin/env bash
# Whole-run timings of two builds of bench_runs in interleaved rounds (docs/performance.md, "Two
# commits, paired"): each round runs BEFORE and AFTER back to back, alternating which goes first,
# and the figure is the median over rounds of each run's AFTER/BEFORE ratio, so the machine's drift
# cancels where one-off timings would measure it. Not a test.
# Usage: bench/paired_runs.sh BEFORE AFTER [ROUNDS] [FILTER]
#   BEFORE, AFTER: bench_runs binaries (each reads the scenarios/ of the tree it was built from:
#   an older binary refuses a scenario whose keys it does not know, so build it from its own tree)
#   ROUNDS: default 15; FILTER: a --benchmark_filter regex, default the short shipped runs and the
#   planner-bound ten-agent swarm.
set -euo pipefail
before=$(realpath "$1")
after=$(realpath "$2")
rounds=${3:-15}
filter=${4:-'run/(scripted-waste|scripted-node-mode|explicit-schedule|offsets|node-attack-fig2|paper-case-1/steps=150|swarm-10/steps=100/real)'}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "load at start: $(uptime | sed 's/.*load average: //')"
for r in $(seq 1 "$rounds"); do
  order="before after"
  [ $((r % 2)) -eq 0 ] && order="after before"
  for which in $order; do
    bin=$before
    [ "$which" = after ] && bin=$after
    "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.3 --benchmark_format=json \
      >"$work/$which.$r.json"
  done
done
echo "load at end: $(uptime | sed 's/.*load average: //')"
/usr/bin/python3 - "$work" "$rounds" <<'EOF'
import json, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
def times(path):
    return {b["name"]: b["real_time"] for b in json.load(open(path))["benchmarks"]}
ratios, before, after = {}, {}, {}
for r in range(1, rounds + 1):
    b, a = times(f"{work}/before.{r}.json"), times(f"{work}/after.{r}.json")
    for name in b.keys() & a.keys():
        ratios.setdefault(name, []).append(a[name] / b[name])
        before.setdefault(name, []).append(b[name])
        after.setdefault(name, []).append(a[name])
print(f"{'run':46s} {'after/before':>12s} {'quartiles':>11s} {'before ms':>10s} {'after ms':>9s}")
for name in sorted(ratios):
    v = sorted(ratios[name])
    q = lambda p: v[int(p * (len(v) - 1))]
    print(f"{name:46s} {statistics.median(v):12.3f} {q(.25):5.2f}-{q(.75):<5.2f} "
          f"{statistics.median(before[name]):10.3g} {statistics.median(after[name]):9.3g}")
EOF
