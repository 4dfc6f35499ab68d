#!/bin/sh
# The README's figures, made anew by shr report (the paper's Fig. 5, 6, 7 and Table 2, and
# learning curves), into assets/figures/NAME/ and the README's sections marked NAME:
#   synthetic   500 held-out faces of the synthetic world (seed 77) at the paper's five
#               occlusion levels, the SPs' retrieval from the references of 500 other faces
#               (seed 78); the learning curves of the shipped FP-net and NFP-net and of a short
#               train-policy run (300 synthetic faces, 3 epochs);
#   real-faces  the 300-W validation split as `scripts/real_faces.sh WORK/real --data-only`
#               prepares it (reconstructed with ICT, occluded at six levels, FP-net's maps of
#               the face detector's crops): Fig. 5 and Table 2 with the default face, dlib
#               beside; (real-faces-reconstructed) Fig. 6 and 7 with each photo's own shape;
#   test-set    lfpw-test (224 faces no network, classifier, policy, setting or epoch was
#               trained, tuned or chosen on), occluded at the six levels, FP-net's maps of the
#               face detector's crops: Table 2 with the default face, dlib beside.
# About 12 minutes on 2 cores (5 more the first time, for the real faces' data).
# Usage: scripts/figures.sh [WORK_DIR]
set -eu
cd "$(dirname "$0")/.."
W=${1:-/tmp/shr-figures}
B=build/app/shr
mkdir -p "$W"
rm -rf assets/figures/synthetic assets/figures/real-faces assets/figures/real-faces-reconstructed \
  assets/figures/test-set

$B synth --count 500 --occlusion 0.01 0.04 0.09 0.16 0.25 --seed 77 --out "$W/synthetic" --overwrite
$B synth --count 500 --occlusion 0 0.04 0.09 0.16 0.25 --seed 78 --out "$W/synthetic-references" --overwrite
$B build-reference "$W/synthetic-references" --out "$W/references.json"
rm -rf "$W/policy"  # a fresh run, not a resumed one
$B train-policy --out "$W/policy" --synthetic 300 --epochs 3 --validation-count 100 --threads 1
$B report "$W/synthetic" --references "$W/references.json" --out assets/figures/synthetic \
  --title "SHR on synthetic faces" \
  --training assets/detectors/fp_net.training.csv --training assets/detectors/nfp_net.training.csv \
  --training "train-policy (300 faces, 3 epochs)=$W/policy/training.csv" \
  --readme README.md --readme-section synthetic

scripts/real_faces.sh "$W/real" --data-only
maps=""
for l in 0 0.01 0.04 0.09 0.16 0.25; do maps="$maps $W/real/maps_$l"; done
# The paper's protocols: Table 2 registers a generic model (the default face), dlib beside;
# Fig. 6 and 7 the reconstructed one (each photo's own shape, the 3D truth of NRME).
$B report $maps --model default --dlib --figures fig5 table2 --out assets/figures/real-faces \
  --title "SHR on the 300-W validation split: a generic face" \
  --readme README.md --readme-section real-faces
$B report $maps --figures fig6 fig7 --out assets/figures/real-faces-reconstructed \
  --title "SHR on the 300-W validation split: the reconstructed faces" \
  --readme README.md --readme-section real-faces-reconstructed

test_maps=""
seed=60
for l in 0 0.01 0.04 0.09 0.16 0.25; do
  seed=$((seed + 1))
  rm -rf "$W/test/occ_$l" "$W/test/maps_$l"
  $B occlude ../shared/data/300w/lfpw-test --level $l --seed $seed --out "$W/test/occ_$l"
  $B maps "$W/test/occ_$l" --out "$W/test/maps_$l"
  test_maps="$test_maps $W/test/maps_$l"
done
$B report $test_maps --model default --dlib --figures table2 --out assets/figures/test-set \
  --title "SHR on lfpw-test, a test set (never trained, tuned or chosen on): a generic face" \
  --readme README.md --readme-section test-set
