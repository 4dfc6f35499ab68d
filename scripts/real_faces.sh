#!/bin/sh
# The README's tables on real faces, made anew: the validation split of ../shared/data/300w
# (189 faces no network, classifier, policy or reference trained on), reconstructed with the
# ICT model (shr reconstruct: the 3D truth NRME needs), occluded by shr occlude at the six
# levels of the paper, FP-net's and NFP-net's maps from face-detector crops (shr maps), then
# shr ablation (each lever's effect), written into the README's section real-faces-ablation
# (scripts/figures.sh reports the paper's figures, dlib beside, on the same maps). About 5
# minutes on 2 cores. Usage: scripts/real_faces.sh [WORK_DIR] [--data-only]
# (--data-only: the reconstructed, occluded maps alone, WORK_DIR/maps_LEVEL, which
# scripts/figures.sh reports on; a WORK_DIR prepared whole before is reused).
set -eu
cd "$(dirname "$0")/.."
W=${1:-/tmp/shr-real-faces}
S=../shared/data/300w
B=build/app/shr
ICT=../shared/models/ict-facekit/ict_face_bfm2017.h5
LEVELS="0 0.01 0.04 0.09 0.16 0.25"
mkdir -p "$W"
if [ ! -f "$W/prepared" ]; then  # the data of an earlier whole run are reused
  $B reconstruct $S/helen-train $S/afw --split validation --model $ICT --out "$W/recon"
  seed=40
  for l in $LEVELS; do
    seed=$((seed + 1))
    $B occlude "$W/recon" --level $l --seed $seed --out "$W/occ_$l"
    $B maps "$W/occ_$l" --out "$W/maps_$l"
  done
  touch "$W/prepared"
fi
[ "${2:-}" = "--data-only" ] && exit 0
maps=""
for l in $LEVELS; do maps="$maps $W/maps_$l"; done
$B ablation $maps \
  --arm "shipped: --model default" \
  --arm "shipped, the paper's argmax decoding: --model default --peak argmax" \
  --arm "shipped, greedy policy: --model default --policy greedy" \
  --arm "shipped, synthetic-world policy networks: --model default --policy-file assets/policy/default.json" \
  --arm "shipped + λ tuned on the previous networks' maps: --model default --lambda 0.34 0.49 0.17" \
  --arm "shipped + ICT model: --model $ICT" \
  --arm "shipped + ICT model + --fit-shape: --model $ICT --fit-shape" \
  --arm "shipped, reconstructed model (oracle shape; Fig. 7 protocol): " \
  --readme README.md --readme-section real-faces-ablation | tee "$W/ablation.md"
