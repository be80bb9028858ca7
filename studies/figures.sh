#!/usr/bin/env bash
# Runs the three shipped studies and draws the phase diagrams of docs/studies.md ("Shipped studies
# and what they show") into docs/figures/studies/ (PNG only; the SVGs stay in the work folder).
# Usage: studies/figures.sh [JAMSIM] [WORK_DIR]   (defaults: build/jamsim, a temporary folder)
# Slices of a study (one horizon pair, one period pair) are its results file filtered by awk on
# the slice's columns, named after the slice, so the figure's title says which rows it holds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jamsim=$(realpath "${1:-$root/build/jamsim}")
work=$(realpath -m "${2:-$(mktemp -d)}")
figures=$root/docs/figures/studies
plot=(/usr/bin/python3 "$root/tools/plot_study.py")
mkdir -p "$work" "$figures"
cd "$work"
for study in timing-grid horizon-grid offset-grid; do
  "$jamsim" sweep "$root/studies/$study.yaml" -q -j 2 --out "$study.results.csv"
done
# timing-grid columns: run,replication,seed,attacker.period,attacker.horizon,defender.period,
# defender.horizon,network.x0,...; horizon-grid: ...,seed,attacker.horizon,defender.horizon,
# attacker.period,defender.period,network.x0,... (the quoted x0 lists come after these fields).
awk -F, 'NR == 1 || ($5 == 4 && $7 == 4)' timing-grid.results.csv >timing-grid.hA4-hD4.results.csv
awk -F, 'NR == 1 || $6 == 1' horizon-grid.results.csv >horizon-grid.TA1-TD2.results.csv
awk -F, 'NR == 1 || $6 == 2' horizon-grid.results.csv >horizon-grid.TA2-TD2.results.csv
draw() { "${plot[@]}" "$@" --out "$work/fig" >/dev/null; }
draw timing-grid.results.csv --x attacker.period --y defender.period --metric clusters \
  --condition b --name timing-grid-clusters
draw timing-grid.results.csv --x attacker.period --y defender.period --agg frac-consensus \
  --condition b --name timing-grid-consensus
draw timing-grid.hA4-hD4.results.csv --x attacker.period --y defender.period --metric clusters \
  --condition a --name timing-grid-hA4-hD4-clusters
draw horizon-grid.TA1-TD2.results.csv --x attacker.horizon --y defender.horizon \
  --metric clusters --condition a --name horizon-grid-TA1-TD2-clusters
draw horizon-grid.TA2-TD2.results.csv --x attacker.horizon --y defender.horizon \
  --metric clusters --condition a --name horizon-grid-TA2-TD2-clusters
draw offset-grid.results.csv --x attacker.offset --y defender.offset --metric clusters \
  --condition a --name offset-grid-clusters
draw offset-grid.results.csv --x attacker.offset --y defender.offset --agg frac-consensus \
  --condition a --name offset-grid-consensus
cp "$work"/fig/*.png "$figures/"
echo "results in $work; figures in $figures"
