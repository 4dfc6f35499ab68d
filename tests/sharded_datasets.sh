#!/usr/bin/env bash
# shr maps --shard and shr reconstruct --shard: 2 jobs at once into one folder write what one
# job writes (the entries' recorded commands and dataset.json's command aside), and the result
# registers.
#   sharded_datasets.sh SHR PYTHON DATASET OUT_DIR
set -euo pipefail
trap 'status=$?; tail -n 5 "$out"/*.log 2> /dev/null; exit $status' ERR
shr=$(realpath "$1") python=$2 dataset=$(realpath "$3") out=$4
rm -rf "$out" && mkdir -p "$out" && cd "$out"

"$shr" maps "$dataset" --out maps.one > maps.one.log 2>&1
"$shr" maps "$dataset" --out maps.two --shard 0/2 > maps.0.log 2>&1 &
"$shr" maps "$dataset" --out maps.two --shard 1/2 > maps.1.log 2>&1
wait $!
diff -r maps.one maps.two
echo "maps: 2 shards wrote the files of one run, byte for byte ($(ls maps.one | wc -l) files)"

"$shr" reconstruct "$dataset" --model default --out rec.one --threads 1 > rec.one.log 2>&1
"$shr" reconstruct "$dataset" --model default --out rec.two --threads 1 --shard 0/2 > rec.0.log 2>&1 &
"$shr" reconstruct "$dataset" --model default --out rec.two --threads 1 --shard 1/2 > rec.1.log 2>&1
wait $!
diff -r -x shards -x dataset.json -I '"command"' rec.one rec.two
"$python" - rec.one/dataset.json rec.two/dataset.json <<'PY'
import json, sys
one, two = (json.load(open(p)) for p in sys.argv[1:])
assert len(two.pop("commands")) == 2 and one.pop("command"), "the commands"
assert one == two, (one, two)
PY
grep -h "^all 2 shards" rec.0.log rec.1.log
echo "reconstruct: 2 shards wrote the samples and dataset.json of one run"
"$shr" register rec.two --quiet --csv rec.two.csv && wc -l < rec.two.csv
# A job of other settings into the same folder: its shard is written, the other's refused.
{ "$shr" reconstruct "$dataset" --model default --out rec.two --threads 1 --shard 1/2 --iterations 1 2>&1 || true; } | tail -1
