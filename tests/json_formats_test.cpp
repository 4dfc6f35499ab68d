// The shared JSON reader, and every JSON format of shr_core read through it: a file its writer
// wrote reads back; a value of the wrong type, a missing field, another format and a newer
// version are each refused with the file and the field's path.
#include <gtest/gtest.h>

#include <limits>

#include "json_edit.h"
#include "shr/common/json_file.h"
#include "shr/data/sample_io.h"
#include "shr/model/landmark_sidecar.h"
#include "shr/registration/policy_network.h"
#include "shr/registration/sensible_points.h"
#include "shr/registration/trace_io.h"
#include "shr/registration/visibility.h"
#include "shr/synthetic/detector_model.h"
#include "test_support.h"

namespace shr {
namespace {

using nlohmann::json;

std::string error_of(const std::function<void()>& f) { return test::error_message(f); }

// ---- the reader ----

TEST(JsonFile, NamesTheFileAndTheNestedFieldWithIndices) {
  const JsonDocument doc = parse_json(
      R"({"networks": [{}, {}, {"layers": [{"weight": "w", "bias": [1, 2]}]}]})", "p.json");
  const JsonValue layer = doc.root().at("networks").elements()[2].at("layers").elements(1)[0];
  EXPECT_EQ(layer.field(), "networks[2].layers[0]");
  EXPECT_EQ(error_of([&] { layer.at("weight").reals(); }),
            "p.json: field 'networks[2].layers[0].weight' is a string, not a list");
  EXPECT_EQ(error_of([&] { layer.at("bias").reals(3); }),
            "p.json: field 'networks[2].layers[0].bias' has 2 elements, not 3");
  EXPECT_EQ(error_of([&] { layer.at("scale"); }),
            "p.json: field 'networks[2].layers[0].scale' is missing");
  EXPECT_EQ(error_of([&] { layer.at("bias").elements()[1].text(); }),
            "p.json: field 'networks[2].layers[0].bias[1]' is a number, not a string");
  EXPECT_EQ(error_of([&] { doc.root().at("networks").at("x"); }),
            "p.json: field 'networks' is a list, not an object");
  EXPECT_EQ(error_of([&] { doc.root().fail("holds no networks"); }), "p.json: holds no networks");
  EXPECT_FALSE(layer.has("scale"));
  EXPECT_EQ(layer.real_or("scale", 0.5f), 0.5f);
  EXPECT_EQ(doc.root().keys(), std::vector<std::string>{"networks"});
}

TEST(JsonFile, TellsWholeNumbersFromFractionsAndFloatsFromOverflow) {
  const JsonDocument doc =
      parse_json(R"({"n": 3.0, "f": 2.5, "big": 1e10, "huge": 1e39, "flags": [true, 0]})", "n.json");
  const JsonValue r = doc.root();
  EXPECT_EQ(r.at("n").integer(), 3);
  EXPECT_EQ(error_of([&] { r.at("f").integer(); }), "n.json: field 'f' is not a whole number");
  EXPECT_EQ(error_of([&] { r.at("big").integer(); }), "n.json: field 'big' is out of range (10000000000.0)");
  EXPECT_EQ(r.at("f").real(), 2.5f);
  EXPECT_EQ(r.at("huge").number(), 1e39);  // a double holds it, a float does not
  EXPECT_EQ(error_of([&] { r.at("huge").real(); }), "n.json: field 'huge' is out of range");
  EXPECT_EQ(error_of([&] { r.at("flags").booleans(); }),
            "n.json: field 'flags[1]' is a number, not a boolean");
  // JSON has no NaN or Inf; a number past a double's range is refused while parsing.
  EXPECT_NE(error_of([&] { parse_json("[1e400]", "inf.json"); }).find("inf.json: not valid JSON"),
            std::string::npos);
}

TEST(JsonFile, ReadsPointsVectorsAndMatrices) {
  const JsonDocument doc = parse_json(
      R"({"p": [[1, 2], [3, 4], [5, 6]], "bad": [[1, 2], [3]], "v": [1, 2],
          "m": [[1, 2, 3], [4, 5, 6]], "short": [[1, 2, 3], [4, 5]], "mixed": [[1, "2"]]})",
      "g.json");
  const JsonValue r = doc.root();
  Eigen::Matrix2Xf p(2, 3);
  p << 1, 3, 5, 2, 4, 6;
  EXPECT_EQ(r.at("p").points(3), p);
  EXPECT_EQ(error_of([&] { r.at("p").points(19); }),
            "g.json: field 'p' must be a list of 19 [x, y] points");
  EXPECT_EQ(error_of([&] { r.at("bad").points(); }),
            "g.json: field 'bad[1]' is not an [x, y] pair of numbers");
  EXPECT_EQ(r.at("v").vector(2), Eigen::Vector2f(1, 2));
  Eigen::MatrixXf m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(r.at("m").matrix(2, 3), m);
  EXPECT_EQ(error_of([&] { r.at("short").matrix(2, 3); }),
            "g.json: field 'short' must be a 2x3 matrix (a list of rows)");
  EXPECT_EQ(error_of([&] { r.at("mixed").matrix(1, 2); }),
            "g.json: field 'mixed[0][1]' is a string, not a number");
}

TEST(JsonFile, MissingFilesInvalidJsonFormatsAndVersions) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "f.json").string();
  EXPECT_EQ(error_of([&] { read_json_file(path, "the test file"); }),
            path + ": cannot open the test file");
  test::write_text(path, R"({"format": "shr-test", )");
  EXPECT_NE(error_of([&] { read_json_file(path, "the test file"); }).find(path + ": not valid JSON ("),
            std::string::npos);
  const auto check = [](const std::string& text) {
    return error_of([&] { check_format(parse_json(text, "v.json").root(), "shr-test", 2); });
  };
  EXPECT_EQ(check(R"({"format": "shr-test", "version": 2})"), "(no error)");
  EXPECT_EQ(check(R"({"format": "shr-other", "version": 1})"),
            "v.json: field 'format' is not \"shr-test\" (it is \"shr-other\")");
  EXPECT_EQ(check(R"({"format": "shr-test", "version": 3})"),
            "v.json: field 'version' is 3; this build reads versions 1 to 2");
  EXPECT_EQ(check(R"({"format": "shr-test", "version": 0})"),
            "v.json: field 'version' is 0; this build reads versions 1 to 2");
  EXPECT_EQ(check(R"({"format": "shr-test", "version": "1"})"),
            "v.json: field 'version' is a string, not a number");
  EXPECT_EQ(check(R"({"format": "shr-test"})"), "v.json: field 'version' is missing");
  EXPECT_EQ(check("[1]"), "v.json: is a list, not an object");
}

// ---- the formats ----

TEST(JsonFile, WritesWhatItReadsAndSaysWhenItCannotWrite) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "doc.json").string();
  write_json_file(path, {{"a", {1, 2.5}}, {"b", "text"}}, 1);
  const JsonDocument doc = read_json_file(path, "the document");
  EXPECT_EQ(doc.root().at("a").reals(), (std::vector<float>{1, 2.5f}));
  EXPECT_EQ(doc.root().at("b").text(), "text");
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "{") << "indented: one member a line";
  const std::string nowhere = (dir / "missing" / "doc.json").string();
  EXPECT_EQ(test::error_message([&] { write_json_file(nowhere, {{"a", 1}}); }).rfind(nowhere + ": cannot write", 0),
            0u);
}

TEST(JsonFormats, Sample) {
  Sample s;
  s.id = "000007";
  s.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30));
  s.roi = {1, 1, 5, 5};
  GroundTruth t;
  t.fps = Eigen::Matrix2Xf::Constant(2, kNumFPs, 3);
  t.nfps = Eigen::Matrix2Xf::Constant(2, kNumNFPs, 4);
  t.occluders.push_back({cv::Rect2f(1, 2, 3, 4), "solid"});
  s.truth = t;
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  const Sample back = read_sample(path);
  EXPECT_EQ(back.truth->occluders[0].rect, t.occluders[0].rect);
  const auto read = [](const std::string& p) { read_sample(p); };
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["truth"]["occluders"][0]["height"] = "tall"; }, read),
            path + ": field 'truth.occluders[0].height' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["roi"].erase("y"); }, read),
            path + ": field 'roi.y' is missing");
  // Finite as a double, infinite as a float: was read as inf, every NRME then printed 0.0000.
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["roi"]["width"] = 1e39; }, read),
            path + ": field 'roi.width' is out of range");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["truth"]["fp"][2] = {3, 2e6}; }, read),
            path + ": field 'truth.fp[2]' lies outside +-1000000 pixels");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["truth"]["occluders"][0]["x"] = -3e9; }, read),
            path + ": field 'truth.occluders[0]' lies outside +-1000000 pixels");
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["version"] = kSampleFormatVersion + 1; }, read),
            path + ": field 'version' is " + std::to_string(kSampleFormatVersion + 1) +
                "; this build reads versions 1 to " + std::to_string(kSampleFormatVersion));
}

TEST(JsonFormats, Trace) {
  Trace t;
  t.sample_id = "000007";
  t.policy = "greedy";
  t.sp_fps = {13, 16};
  t.detected_fps = Eigen::Matrix2Xf::Zero(2, kNumFPs);
  Move m;
  m.state = Eigen::VectorXf::LinSpaced(4, 0, 1);
  m.sp_positions = Eigen::Matrix2Xf::Ones(2, 2);
  m.action = Action::Left;
  t.moves = {m, m};
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "t.trace.json").string();
  write_trace(path, t);
  const Trace back = read_trace(path);
  EXPECT_EQ(back.moves[1].state, m.state);
  EXPECT_EQ(back.moves[1].action, Action::Left);
  const auto read = [](const std::string& p) { read_trace(p); };
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["moves"][1]["pose"]["rotation"][2][0] = "x"; }, read),
            path + ": field 'moves[1].pose.rotation[2][0]' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["moves"][0]["score"].erase("s2"); }, read),
            path + ": field 'moves[0].score.s2' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["moves"][0]["action"] = "jump"; }, read),
            path + ": field 'moves[0].action' is not an action (up, down, left or right)");
  // Indices are checked against what they index: best_positions() read past the moves.
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["best_move"] = 7; }, read),
            path + ": field 'best_move' is 7; it must be -1 to 1");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["moves"][0]["sp"] = 2; }, read),
            path + ": field 'moves[0].sp' is 2; it must be 0 to 1");
  // R R^T = I holds for a mirror too: a rotation read anywhere must have determinant +1.
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["moves"][1]["pose"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}; }, read),
            path + ": field 'moves[1].pose.rotation' is a reflection (determinant -1), not a rotation");
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["moves"][1]["pose"]["rotation"][0] = {2, 0, 0}; }, read),
            path + ": field 'moves[1].pose.rotation' is not a rotation (R R^T differs from I by 3.000000)");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["format"] = "shr-sample"; }, read),
            path + ": field 'format' is not \"shr-trace\" (it is \"shr-sample\")");
}

TEST(JsonFormats, VisibilityModel) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "v.json").string();
  save_visibility_model(VisibilityModel(), path);
  EXPECT_EQ(load_visibility_model(path).t2, VisibilityModel().t2);
  const auto read = [](const std::string& p) { load_visibility_model(p); };
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["zeta"][4] = true; }, read),
            path + ": field 'zeta[4]' is a boolean, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["occluded"].erase("mean"); }, read),
            path + ": field 'occluded.mean' is missing");
  // A mean of 1e39 was read as inf and judged every FP visible.
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["visible"]["mean"][0] = 1e39; }, read),
            path + ": field 'visible.mean[0]' is out of range");
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["visible"]["covariance"] = {{0, 0}, {0, 0}}; }, read),
            path + ": field 'visible.covariance' is not positive definite");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["version"] = 2; }, read),
            path + ": field 'version' is 2; this build reads versions 1 to 1");
}

TEST(JsonFormats, ReferenceDatabase) {
  ReferenceDatabase db;
  db.features = {Eigen::VectorXf::LinSpaced(3, 0, 1)};
  db.shapes = {Eigen::Matrix2Xf::Ones(2, kNumFPs)};
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "refs.json").string();
  save_reference_database(db, path);
  EXPECT_EQ(load_reference_database(path).features[0], db.features[0]);
  const auto read = [](const std::string& p) { load_reference_database(p); };
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["references"][0]["fp"][2] = "x"; }, read),
            path + ": field 'references[0].fp[2]' is not an [x, y] pair of numbers");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["references"][0].erase("feature"); }, read),
            path + ": field 'references[0].feature' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["references"][0]["fp"].erase(0); }, read),
            path + ": field 'references[0].fp' must be a list of 19 [x, y] points");
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["references"] = {d["references"][0], d["references"][0]}; d["references"][1]["feature"] = {1, 2}; }, read),
            path + ": field 'references[1].feature' has 2 elements, not 3");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["version"] = 2; }, read),
            path + ": field 'version' is 2; this build reads versions 1 to 1");
}

TEST(JsonFormats, PolicySet) {
  PolicySet set;
  set.sp_fps = {13};
  set.networks = {PolicyNetworkWeights::initial({8, 4, 1, 0.01f}, 1)};
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "p.json").string();
  save_policy_set(path, set);
  EXPECT_EQ(load_policy_set(path).networks[0].flatten(), set.networks[0].flatten());
  const auto read = [](const std::string& p) { load_policy_set(p); };
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["architecture"]["hidden"] = 2.5; }, read),
            path + ": field 'architecture.hidden' is not a whole number");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d.erase("weights"); }, read),
            path + ": field 'weights' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["architecture"]["hidden"] = 0; }, read),
            path + ": field 'architecture.hidden' is 0; it must be 1 to 1024");
  // A huge hidden size is refused before its weights are allocated (was std::bad_alloc).
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["architecture"]["hidden"] = 1000000000; }, read),
            path + ": field 'architecture.hidden' is 1000000000; it must be 1 to 1024");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["architecture"]["fc_layers"] = 100000000; }, read),
            path + ": field 'architecture.fc_layers' is 100000000; it must be 1 to 64");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["version"] = 2; }, read),
            path + ": field 'version' is 2; this build reads versions 1 to 1");
}

TEST(JsonFormats, LandmarkSidecar) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "face.landmarks.json").string();
  test::write_text(path, test::sidecar_json(0, R"(, "units": "cm", "jaw_left_extended": [70])"));
  const LandmarkSidecar sidecar = read_landmark_sidecar(path);
  EXPECT_EQ(sidecar.units_to_mm, 10.0f);
  EXPECT_EQ(sidecar.jaw_left, std::vector<int>{70});
  const auto read = [](const std::string& p) { read_landmark_sidecar(p); };
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["ibug68"][5] = "x"; }, read),
            path + ": field 'ibug68[5]' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d.erase("ibug68"); }, read),
            path + ": field 'ibug68' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["jaw_left_extended"][0] = -1; }, read),
            path + ": field 'jaw_left_extended[0]' is negative, not a vertex id");
  // 2^32 was taken as vertex 0.
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["ibug68"][5] = 4294967296; }, read),
            path + ": field 'ibug68[5]' is out of range (4294967296)");
  EXPECT_EQ(test::error_after_edit(path, [](json& d) { d["units"] = "inch"; }, read),
            path + ": field 'units' must be \"mm\", \"cm\" or \"m\", not \"inch\"");
}

TEST(JsonFormats, DetectorModelParameters) {
  DetectorModel m;
  m.visible_sigma = 2.5f;
  DetectorModel back;
  apply_detector_json(back, detector_json(m), "d.json");
  EXPECT_EQ(back.visible_sigma, 2.5f);
  const auto apply = [&](const std::string& text) {
    return error_of([&] { apply_detector_json(back, text, "d.json"); });
  };
  EXPECT_EQ(apply(R"({"visible_sigma": "wide"})"),
            "d.json: field 'visible_sigma' is a string, not a number");
  EXPECT_EQ(apply(R"({"clutter_blobs": 2.5})"), "d.json: field 'clutter_blobs' is not a whole number");
  // 1e9 blobs ran for minutes; 1e12 was a float-to-int conversion out of range.
  EXPECT_EQ(apply(R"({"clutter_blobs": 1e9})"), "d.json: field 'clutter_blobs' is 1000000000; it must be 0 to 1000");
  EXPECT_EQ(apply(R"({"clutter_blobs": 1e12})"), "d.json: field 'clutter_blobs' is out of range (1000000000000.0)");
  EXPECT_EQ(apply(R"({"pixel_noise": -1})"), "d.json: field 'pixel_noise' must be a non-negative number");
  EXPECT_EQ(apply("[1, 2]"), "d.json: is a list, not an object");
}

}  // namespace
}  // namespace shr
