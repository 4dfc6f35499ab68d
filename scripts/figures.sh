#!/bin/sh
# The README's figures, made anew by shr report (the paper's Fig. 5, 6, 7 and Table 2, and
# learning curves), into assets/figures/NAME/ and the README's sections marked NAME:
#   synthetic   500 held-out faces of the synthetic world (seed 77) at the paper's five
#               occlusion levels, the SPs' retrieval from the references of 500 other faces
#               (seed 78); the learning curves of the shipped FP-net and NFP-net and of a short
#               train-policy run (300 synthetic faces, 3 epochs);
#   real-faces  the 300-W validation split as `scripts/real_faces.sh WORK/real --data-only`
#               prepares it (reconstructed with ICT, occluded at six levels, FP-net's maps of
#               the face detector's crops), the default face registered, dlib beside.
# About 15 minutes on 2 cores. Usage: scripts/figures.sh [WORK_DIR] (an empty or new folder).
set -eu
cd "$(dirname "$0")/.."
W=${1:-/tmp/shr-figures}
B=build/app/shr
mkdir -p "$W"

$B synth --count 500 --occlusion 0.01 0.04 0.09 0.16 0.25 --seed 77 --out "$W/synthetic"
$B synth --count 500 --occlusion 0 0.04 0.09 0.16 0.25 --seed 78 --out "$W/synthetic-references"
$B build-reference "$W/synthetic-references" --out "$W/references.json"
$B train-policy --out "$W/policy" --synthetic 300 --epochs 3 --validation-count 100 --threads 1
$B report "$W/synthetic" --references "$W/references.json" --out assets/figures/synthetic \
  --title "SHR on synthetic faces" \
  --training assets/detectors/fp_net.training.csv --training assets/detectors/nfp_net.training.csv \
  --training "train-policy (300 faces, 3 epochs)=$W/policy/training.csv" \
  --readme README.md --readme-section synthetic

scripts/real_faces.sh "$W/real" --data-only
maps=""
for l in 0 0.01 0.04 0.09 0.16 0.25; do maps="$maps $W/real/maps_$l"; done
$B report $maps --model default --dlib --out assets/figures/real-faces \
  --title "SHR on the 300-W validation split" \
  --readme README.md --readme-section real-faces
