#!/usr/bin/env bash
# The 30 generated worlds of experiments/tuning/pk.yaml, written to experiments/tuning/worlds/
# (not shipped: they are made, never tuned on by hand): random hard unicycle worlds (seeds
# 8101-8110), very_hard car_with_trailer worlds (8201-8210) and very_hard diff_drive worlds
# (8301-8310).
#   experiments/tuning/make_worlds.sh [BBOE_BINARY]
set -euo pipefail
bboe=${1:-build/release/bboe}
out="$(dirname "$0")/worlds"
mkdir -p "$out"
for i in $(seq 1 10); do
  "$bboe" scenario random --difficulty hard --system unicycle --seed $((8100 + i)) -o "$out/uni_hard_$i.yaml" > /dev/null
  "$bboe" scenario random --difficulty very_hard --system car_with_trailer --seed $((8200 + i)) -o "$out/car_vh_$i.yaml" > /dev/null
  "$bboe" scenario random --difficulty very_hard --seed $((8300 + i)) -o "$out/dd_vh_$i.yaml" > /dev/null
done
echo "30 worlds in $out"
