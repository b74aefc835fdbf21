#!/bin/bash
# Feasibility of the chosen paths over 10 seeds (docs/results-uav.md, revision 2).
# usage: benches/plan_seeds.sh SCENARIO [extra plan args]
# FIREPATH: the binary (default target/release/firepath); OUT: scratch folder (default /tmp).
set -u
B=${FIREPATH:-target/release/firepath}
sc=$1; shift
dir=${OUT:-/tmp}/seeds-$sc
rm -rf "$dir"; mkdir -p "$dir"
for s in 1 2 3 4 5 6 7 8 9 10; do
  "$B" plan "$sc" --seed $s --figures none --out "$dir/$s" "$@" > "$dir/$s.log" 2>&1 || echo "seed $s failed"
  for u in "$dir/$s"/*/chosen.json; do
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], d['uav'], d['feasible'], round(d['violation'],4), round(d['length_m'],1))" "$u" "$s"
  done
done
