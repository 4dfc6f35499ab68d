#!/usr/bin/env bash
# Data-parallel training's throughput on this machine: train-policy's episodes/s (synthetic
# faces, the paper's protocol) and train-detector's images/s (photos with 300-W landmarks),
# one process with 2 threads against `shr launch --nproc 2` with 1 thread each, in turn,
# ROUNDS times. The figures are the epochs' own seconds (training.csv): no start-up, no data
# loading. Prints each round and the median ratio (2 processes / 1).
#   scripts/bench_data_parallel.sh [ROUNDS] [PHOTOS]   (PHOTOS: ../shared/data/300w/afw)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
photos=${2:-$here/../shared/data/300w/afw}
shr=${SHR:-$here/build/app/shr}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Items per second over a run's epochs: ITEMS_PER_EPOCH times the epochs over their seconds.
rate() {
  awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "seconds") c = i; next }
                     { s += $c; e++ } END { printf "%.1f", n * e / s }' "$1"
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

bench() {  # NAME ITEMS_PER_EPOCH COMMAND... (a training command without --out and --threads)
  local name=$1 items=$2
  shift 2
  local ratios=()
  for round in $(seq "$rounds"); do
    rm -rf "$work"/one "$work"/two
    "$shr" "$@" --threads 2 --out "$work/one" > /dev/null 2>&1
    "$shr" launch --nproc 2 -- "$@" --threads 1 --out "$work/two" > /dev/null 2>&1
    local one two
    one=$(rate "$work/one/training.csv" "$items")
    two=$(rate "$work/two/training.csv" "$items")
    ratios+=("$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2f", a / b }')")
    printf '%s, round %d: 1 process %s/s, 2 processes %s/s (%sx)\n' "$name" "$round" "$one" "$two" "${ratios[-1]}"
  done
  printf '%s: 2 processes / 1, median of %d rounds: %sx\n' "$name" "$rounds" "$(printf '%s\n' "${ratios[@]}" | median)"
}

bench "train-policy episodes" 128 train-policy --synthetic 128 --epochs 2 --batch 8
if [[ -d $photos ]]; then
  bench "train-detector images" 128 train-detector --net fp --data "$photos" --limit 128 \
    --validation-fraction 0 --epochs 2 --batch 8
else
  echo "train-detector: no photos at $photos (give a folder with 300-W landmarks)"
fi
