#!/usr/bin/env bash
# Makes the seed corpora in tests/fuzz/corpus/ from the files the test suite writes: run the
# suite in a build folder, then
#   tests/fuzz/make_corpus.sh BUILD_DIR
# Each seed is a file one of the project's writers wrote in a named test (or a shipped asset);
# a reader that reads two files gets them concatenated (fuzz_input.h, split_at). Files the
# fuzz runs found (crash-*) are kept.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: make_corpus.sh BUILD_DIR (where ctest ran)}/test-output
[[ -d $out ]] || { echo "make_corpus.sh: $out does not exist: run ctest in that build first" >&2; exit 1; }
corpus=$here/corpus

seed() {  # seed TARGET NAME FILE... : FILE... (from the test output) concatenated as NAME
  local target=$1 name=$2; shift 2
  mkdir -p "$corpus/$target"
  (cd "$out" && cat "$@") > "$corpus/$target/$name"
}

seed npy float32.npy Npy.RoundTripsFloat32/b.npy
seed npy big_endian.npy Npy.ReadsWhatNumpyWritesInOtherDtypesAndOrders/be.npy
seed npy int.npy Npy.RejectsWhatItCannotReadWithTheReason/int.npy
seed pts with_header.pts IbugPts.ReadsFilesWithAndWithoutTheHeader/with.pts
seed pts without_header.pts IbugPts.ReadsFilesWithAndWithoutTheHeader/without.pts
seed sample json_png JsonFormats.Sample/000007.json JsonFormats.Sample/000007.png
seed trace short.trace.json JsonFormats.Trace/t.trace.json
seed trace fallback.trace.json Refinement.FallsBackToFpAllWhenTooFewFPsAreJudgedVisible/fallback.trace.json
seed session view.session.json Session.ARestoredSessionRendersWhatWasShown/view.session.json
seed session generator.session.json Session.ARestoredGeneratorMakesTheSavedSample/generator.session.json
seed review review.csv Review.AnotherPolicyRegistersTheTableAgain/shr-review.csv
seed review corrected.csv CorrectionEditing.ADragIsPreviewedThenSavedAndRegisteredAgain/shr-review.csv
seed cvat two_images.xml cli_annotations/a.xml
seed labelme one_image.json cli_annotations/labelme/000000.json
seed policy json_npy JsonFormats.PolicySet/p.json JsonFormats.PolicySet/p.npy
seed detector fp_net.json LearnJsonFormats/fp_net.json
seed visibility v.json JsonFormats.VisibilityModel/v.json
seed references refs.json JsonFormats.ReferenceDatabase/refs.json
seed sidecar face.landmarks.json JsonFormats.LandmarkSidecar/face.landmarks.json
seed obj grid.obj MeshLoader.ReadsAnObjWithItsSidecarAndUnits/grid.obj
seed h5 model2017.h5 Bfm2017Loader.RoundTripsAFileWrittenInItsLayout/model2017.h5
seed mat 01_MorphableModel.mat Bfm2009Loader.RoundTripsAFileWrittenInItsLayout/01_MorphableModel.mat
# The shipped assets' descriptions and the detector model a synthetic sample records.
mkdir -p "$corpus/detector_model" "$corpus/visibility"
cp "$here/../../assets/detectors/nfp_net.json" "$corpus/detector/nfp_net.json"
cp "$here/../../assets/visibility/default.json" "$corpus/visibility/default.json"
python3 - "$out/SampleIo.RoundTripsASyntheticSample/000003.json" \
          "$corpus/detector_model/synthetic.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
json.dump(doc["provenance"]["config"]["detector"], open(sys.argv[2], "w"), indent=1)
PY
du -sh "$corpus"
