#!/bin/sh
# Everything the registration learns from FP-net's and NFP-net's maps, retrained on a pair of
# networks (shr train-detector's), and the set installed together into assets/detectors/:
#   1. the networks copied into WORK/detectors (fp_net.pt, nfp_net.pt and their descriptions);
#   2. FP-net's retrieval layer chosen by LDA and the reference database (shr build-reference
#      --choose-layer) on the training split of helen-train, afw and lfpw-train;
#   3. those training faces occluded at 0, 9, 16 and 25 % (shr occlude), their maps from crops
#      around the true landmarks (training data: the crop the networks were trained on);
#   4. the visibility classifier on those maps (shr train-visibility);
#   5. the policy networks by REINFORCE on those maps (shr train-policy, the paper's 3
#      epochs), with the new classifier and references; the validation split at 25 % scored
#      after each epoch;
#   6. with --install, WORK/detectors copied over assets/detectors/.
# Nothing here sees the validation split but step 5's read-only score, nor lfpw-test.
# About 20 minutes on 2 cores (1,823 training faces). Usage:
#   scripts/train_registration.sh FP_JSON NFP_JSON [WORK_DIR] [--install]
set -eu
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: $0 FP_JSON NFP_JSON [WORK_DIR] [--install]" >&2; exit 2; }
FP=$1
NFP=$2
W=${3:-/tmp/shr-train-registration}
INSTALL=${4:-}
S=../shared/data/300w
B=${SHR:-build/app/shr}
TRAIN="$S/helen-train $S/afw $S/lfpw-train"
D="$W/detectors"
mkdir -p "$D"

# 1. The networks, under the names the shipped descriptions use.
stage() {  # stage NET_JSON NAME: copy the description and its module as NAME.json, NAME.pt
  module=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['module'])" "$1")
  cp "$(dirname "$1")/$module" "$D/$2.pt"
  python3 - "$1" "$D/$2.json" "$2.pt" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d["module"] = sys.argv[3]
for key in ("visibility", "references", "policy"):  # retrained below
    d.pop(key, None)
json.dump(d, open(sys.argv[2], "w"), indent=2, sort_keys=True)
EOF
  cp "$(dirname "$1")/training.csv" "$D/$2.training.csv"
}
stage "$FP" fp_net
stage "$NFP" nfp_net
describe() {  # describe KEY FILE: name FILE (beside fp_net.json) under KEY in its description
  python3 - "$D/fp_net.json" "$1" "$2" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
d[sys.argv[2]] = sys.argv[3]
json.dump(d, open(sys.argv[1], "w"), indent=2, sort_keys=True)
EOF
}

# 2. The retrieval layer and the references (rewrites fp_net.pt's feature layer).
$B build-reference $TRAIN --split train --choose-layer --max-references 300 \
  --fp-net "$D/fp_net.json" --nfp-net "$D/nfp_net.json" --out "$D/references.json"
describe references references.json

# 3. Occluded training faces and their maps.
vis=""
for l in 0 0.09 0.16 0.25; do
  seed=10
  for set in helen-train afw lfpw-train; do
    seed=$((seed + 1))
    [ -d "$W/occ_${set}_$l" ] || $B occlude "$S/$set" --split train --level $l --seed $seed --out "$W/occ_${set}_$l"
  done
  rm -rf "$W/vis_$l"
  $B maps "$W/occ_helen-train_$l" "$W/occ_afw_$l" "$W/occ_lfpw-train_$l" --crop truth \
    --fp-net "$D/fp_net.json" --nfp-net "$D/nfp_net.json" --out "$W/vis_$l"
  vis="$vis $W/vis_$l"
done

# 4. The visibility classifier.
$B train-visibility $vis --out "$D/visibility.json"
describe visibility visibility.json

# 5. The policy networks (the validation split at 25 %, read only, for the learning curve).
rm -rf "$W/policy" "$W/val_occ" "$W/val_maps"
$B occlude $S/helen-train --split validation --level 0.25 --seed 46 --out "$W/val_occ/helen"
$B occlude $S/afw --split validation --level 0.25 --seed 46 --out "$W/val_occ/afw"
$B maps "$W/val_occ/helen" "$W/val_occ/afw" --fp-net "$D/fp_net.json" --nfp-net "$D/nfp_net.json" \
  --out "$W/val_maps"
$B train-policy --out "$W/policy" --data $vis --validation "$W/val_maps" \
  --visibility "$D/visibility.json" --references "$D/references.json" \
  --epochs 3 --lr 3e-3 --discount 0.9 --threads 2
cp "$W/policy"/policy.*.npy "$D/policy.npy"
sed 's/"policy\.[0-9a-f]*\.npy"/"policy.npy"/' "$W/policy/policy.json" > "$D/policy.json"
cp "$W/policy/training.csv" "$D/policy.training.csv"
describe policy policy.json

if [ "$INSTALL" = "--install" ]; then
  cp "$D"/* assets/detectors/
  echo "installed $D into assets/detectors/"
fi
