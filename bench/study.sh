#!/usr/bin/env bash
# The study benchmarks of docs/performance.md ("Studies"): what `jamsim sweep` costs beyond its runs,
# what a second job gives, and that memory stays flat in the number of runs. Not a test.
# Usage: bench/study.sh [JAMSIM] [ROUNDS]   (defaults: build/jamsim, 5 rounds)
#   (a) overhead: a 1,000-run study of 150-step paper-case-1 variants (x0 drawn per run) at -j 1:
#       the process's wall time against the sum of its rows' wall_seconds (run_simulation alone).
#   (b) -j 2 against -j 1: 64 runs of 2,000 steps with h^A = h^D = 4, in rounds that alternate
#       -j 1, -j 2 and two -j 1 copies at once (what the second core gives this work just then).
#   (c) memory: max RSS (/usr/bin/time -f %M) of 1,000-, 10,000- and 100,000-run studies of 1-step runs.
# Every figure is printed with the load average at its start: the machine is shared.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jamsim=$(realpath "${1:-$root/build/jamsim}")
rounds=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario=$root/scenarios/paper-case-1.yaml

now() { date +%s.%N; }
load() { uptime | sed 's/.*load average: //'; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# write_study NAME SET REPLICATIONS: every run the base scenario with SET and its own x0
write_study() {
  cat >"$work/$1.yaml" <<EOF
name: $1
scenario: $scenario
set: {$2}
replications: $3
seed: 1
random:
  network.x0: {uniform: [0, 5]}
EOF
}

# sweep NAME OUT [ARGS...]: prints the wall seconds of one whole `jamsim sweep` process
sweep() {
  local name=$1 out=$2 start
  shift 2
  start=$(now)
  "$jamsim" sweep "$work/$name.yaml" -q --out "$work/$out" "$@"
  echo "$(now) - $start" | bc -l
}

# wall_seconds is the last column (a quoted x0 list holds commas, so count from the end)
sum_wall() { awk -F, 'NR > 1 {s += $NF} END {printf "%.3f\n", s}' "$1"; }

echo "jamsim: $jamsim ($(git -C "$root" rev-parse --short HEAD)); $(nproc) cores; $(date -u +%FT%TZ)"

echo
echo "## (a) per-run overhead: 1,000 runs of paper-case-1, 150 steps, -j 1"
write_study overhead "steps: 150" 1000
: >"$work/a.txt"
for r in $(seq "$rounds"); do
  l=$(load)
  total=$(sweep overhead a.csv -j 1 --timings)
  runs=$(sum_wall "$work/a.csv")
  ratio=$(echo "$total / $runs" | bc -l)
  per=$(echo "($total - $runs) / 1000 * 1000" | bc -l)
  printf 'round %d: study %.3f s, sum of runs %.3f s, ratio %.3f, overhead %.3f ms/run (load %s)\n' \
    "$r" "$total" "$runs" "$ratio" "$per" "$l"
  echo "$ratio $per" >>"$work/a.txt"
done
printf 'median: ratio %.3f, overhead %.3f ms/run\n' "$(cut -d' ' -f1 "$work/a.txt" | median)" \
  "$(cut -d' ' -f2 "$work/a.txt" | median)"
start=$(now)
"$jamsim" sweep "$work/overhead.yaml" -q --runs 0 -j 1 --out "$work/one.csv"
printf 'one run of it alone (start-up, checks, manifest, one run): %.3f s\n' "$(echo "$(now) - $start" | bc -l)"

echo
echo "## (b) -j 2 against -j 1: 64 runs of paper-case-1, 2,000 steps, h^A = h^D = 4"
write_study parallel "steps: 2000, attacker.horizon: 4, defender.horizon: 4" 64
"$jamsim" sweep "$work/parallel.yaml" -q -j 1 --timings --out "$work/b-t.csv"
awk -F, 'NR == 1 {next} NR == 2 || $NF < lo {lo = $NF} {s += $NF}
         END {printf "runs: %d, %.1f ms each on average, shortest %.0f ms\n", NR - 1, s / (NR - 1) * 1000, lo * 1000}' \
  "$work/b-t.csv"
: >"$work/b.txt"
for r in $(seq "$rounds"); do
  l=$(load)
  j1=$(sweep parallel b1.csv -j 1)
  j2=$(sweep parallel b2.csv -j 2)
  start=$(now)
  "$jamsim" sweep "$work/parallel.yaml" -q -j 1 --out "$work/c1.csv" &
  "$jamsim" sweep "$work/parallel.yaml" -q -j 1 --out "$work/c2.csv" &
  wait
  copies=$(echo "$(now) - $start" | bc -l)
  cmp -s "$work/b1.csv" "$work/b2.csv" || { echo "the -j 1 and -j 2 results differ" >&2; exit 1; }
  speedup=$(echo "$j1 / $j2" | bc -l)
  capacity=$(echo "2 * $j1 / $copies" | bc -l)
  printf 'round %d: -j 1 %.3f s, -j 2 %.3f s, speed-up %.2fx; two -j 1 copies %.3f s, %.2fx (load %s)\n' \
    "$r" "$j1" "$j2" "$speedup" "$copies" "$capacity" "$l"
  echo "$speedup $capacity" >>"$work/b.txt"
done
printf 'median: speed-up %.2fx, two copies %.2fx\n' "$(cut -d' ' -f1 "$work/b.txt" | median)" \
  "$(cut -d' ' -f2 "$work/b.txt" | median)"

echo
echo "## (c) memory: max RSS of studies of 1-step runs"
for n in 1000 10000 100000; do
  write_study "tiny$n" "steps: 1" "$n"
  jobs=1
  [ "$n" = 100000 ] && jobs="1 2"
  for j in $jobs; do
    l=$(load)
    start=$(now)
    /usr/bin/time -f %M -o "$work/rss" "$jamsim" sweep "$work/tiny$n.yaml" -q -j "$j" --out "$work/t.csv"
    wall=$(echo "$(now) - $start" | bc -l)
    printf '%6d runs, -j %d: max RSS %d KiB, %.2f s (%.3f ms/run), results %d bytes, manifest %d bytes (load %s)\n' \
      "$n" "$j" "$(tail -1 "$work/rss")" "$wall" "$(echo "$wall / $n * 1000" | bc -l)" \
      "$(stat -c %s "$work/t.csv")" "$(stat -c %s "$work/t.csv.json")" "$l"
  done
done
