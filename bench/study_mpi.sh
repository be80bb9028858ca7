#!/usr/bin/env bash
# The MPI study speed target of issue 17: `mpirun -n 2` at least 1.7x as fast as -j 1 on a study
# of at least 64 runs of at least 20 ms each, as the median of paired rounds. Each round times, in
# a random order, the same fake study (tests/app/study/mpi_study_driver.cpp: N runs of MS ms of
# CPU time each, rows and results file as jamsim sweep writes them) with -j 1, with -j 2 (threads)
# and under `mpirun -n 2`, and checks that the three results files are the same bytes.
# Usage: bench/study_mpi.sh [BUILD_DIR (default build-test)] [ROUNDS=7] [N=64] [MS=20] [EXTRA]
#   EXTRA=noroot also times `mpirun -n 2` with rank 0 only handing out ids, and `-n 3` so.
# MPIRUN_ARGS (environment) go to mpirun, e.g. "--mca pml ob1 --mca btl self,vader" on one machine
# (OpenMPI's UCX start-up costs about 0.2 s more there).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-test}
rounds=${2:-7}
n=${3:-64}
ms=${4:-20}
extra=${5:-}
driver=$build/tests/mpi_study_driver
[ -x "$driver" ] || { echo "no $driver: configure with MPI and build mpi_study_driver" >&2; exit 1; }
export MPIRUN_ARGS=${MPIRUN_ARGS:-}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # containers run as root
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

now() { date +%s.%N; }
timed() {  # timed NAME COMMAND...: seconds of the command, its results file kept as NAME.csv
  local name=$1 t0 t1
  shift
  t0=$(now)
  "$@" "$out/$name.csv" >/dev/null
  t1=$(now)
  echo "$name $(echo "$t1 - $t0" | bc -l)" >>"$out/times"
}
variants=(j1 j2 mpi2)
[ "$extra" = noroot ] && variants+=(mpi2noroot mpi3noroot)
for ((r = 1; r <= rounds; r++)); do
  : >"$out/times"
  for v in $(printf '%s\n' "${variants[@]}" | shuf); do
    case $v in
      j1) timed j1 bash -c "\"$driver\" bench \"\$0\" $n $ms 1" ;;
      j2) timed j2 bash -c "\"$driver\" bench \"\$0\" $n $ms 2" ;;
      mpi2) timed mpi2 bash -c "mpirun -n 2 --oversubscribe $MPIRUN_ARGS \"$driver\" bench \"\$0\" $n $ms 1" ;;
      mpi2noroot) timed mpi2noroot bash -c \
        "mpirun -n 2 --oversubscribe $MPIRUN_ARGS \"$driver\" bench \"\$0\" $n $ms 1 noroot" ;;
      mpi3noroot) timed mpi3noroot bash -c \
        "mpirun -n 3 --oversubscribe $MPIRUN_ARGS \"$driver\" bench \"\$0\" $n $ms 1 noroot" ;;
    esac
  done
  for v in "${variants[@]}"; do
    cmp -s "$out/j1.csv" "$out/$v.csv" || { echo "round $r: $v.csv differs from j1.csv" >&2; exit 1; }
  done
  awk -v r="$r" '{t[$1] = $2} END {
    printf "round %d: j1 %.3f s", r, t["j1"];
    for (k in t) if (k != "j1") printf ", %s %.3f s (%.2fx)", k, t[k], t["j1"] / t[k];
    printf "\n" }' "$out/times" | tee -a "$out/rounds"
  awk '{t[$1] = $2} END { for (k in t) if (k != "j1") print k, t["j1"] / t[k] }' "$out/times" \
    >>"$out/ratios"
done
echo "medians of $rounds paired rounds ($n runs of $ms ms CPU each; speed-up over -j 1, min..max):"
python3 - "$out/ratios" <<'PY'
import statistics, sys
ratios = {}
for line in open(sys.argv[1]):
    name, value = line.split()
    ratios.setdefault(name, []).append(float(value))
for name, values in sorted(ratios.items()):
    print(f"  {name:<11} {statistics.median(values):.2f}x  ({min(values):.2f}..{max(values):.2f})")
PY
