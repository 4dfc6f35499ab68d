#!/usr/bin/env sh
# Three AFW faces, one of which the face detector is made to miss: its photo painted over
# whole (replaced by a screenshot of the viewer's help, where no detector finds a face), its
# landmarks kept. The tables of shr register (from the photos, and from shr maps' samples,
# which keep the miss) and of shr ablation count it: 2 of 3 faces found, the third a failure
# over all faces, never registered from its true box.
# Usage: not_found_dataset.sh SHR AFW_FOLDER PAINT.png WORK_FOLDER
set -eu
shr="$1" afw="$2" paint="$3" out="$4"
rm -rf "$out"
mkdir -p "$out/faces"
for e in 1051618982_1 111076519_1; do cp "$afw/$e.jpg" "$afw/$e.pts" "$out/faces/"; done
cp "$afw/1130084326_2.pts" "$out/faces/"
cp "$paint" "$out/faces/1130084326_2.png"
echo "== register the photos"
"$shr" register "$out/faces" --threads 1 2>&1
echo "== maps"
"$shr" maps "$out/faces" --out "$out/maps" 2>&1
echo "== register the maps"
"$shr" register "$out/maps" --threads 1 2>&1
echo "== ablation"
"$shr" ablation "$out/maps" --arm "shipped: --model default" --threads 1 2>&1
