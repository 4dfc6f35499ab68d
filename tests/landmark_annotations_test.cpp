// The annotation tools' formats (CVAT for images 1.1 XML, labelme JSON) and the corrections
// that come back from them.
#include "shr/data/landmark_annotations.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "shr/common/limits.h"
#include "shr/data/cvat_xml.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/labelme_json.h"
#include "shr/data/sample_io.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

constexpr int kLeftEyeOuter = 11;  // l_eye_outer

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 68 distinct points inside a 200x200 image, off the 3-decimal grid (0.1234 px).
Eigen::Matrix2Xf some_ibug68() {
  Eigen::Matrix2Xf p(2, kNumIbug);
  for (int i = 0; i < kNumIbug; ++i) p.col(i) << 20.1234f + 2 * i, 40.5678f + i;
  return p;
}

// A sample entry (ID.json beside ID.png, 200x200) whose truth has FP 3 hidden by an occluder
// and FP 5 by the head.
std::string write_json_entry(const fs::path& dir) {
  Sample s;
  s.id = "face";
  s.image = cv::Mat(200, 200, CV_8UC3, cv::Scalar(90, 90, 90));
  GroundTruth t;
  t.fps = fps_from_ibug68(some_ibug68());
  t.nfps = nfps_from_ibug68(some_ibug68());
  t.fp_visibility = Visibility<kNumFPs>{};
  t.fp_visibility->externally_occluded[3] = true;
  t.fp_visibility->self_occluded[5] = true;
  s.roi = cv::Rect2f(10, 10, 150, 150);
  s.truth = t;
  return write_sample(dir.string(), s);
}

// A 300-W entry: face.pts beside face.png.
std::string write_300w_entry(const fs::path& dir) {
  cv::imwrite((dir / "face.png").string(), cv::Mat(200, 200, CV_8UC3, cv::Scalar(90, 90, 90)));
  write_pts((dir / "face.pts").string(), some_ibug68());
  return (dir / "face.pts").string();
}

void expect_same_truth(const GroundTruth& a, const GroundTruth& b) {
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.nfps, b.nfps);
  for (int k = 0; k < kNumFPs; ++k) EXPECT_EQ(is_occluded(a, {true, k}), is_occluded(b, {true, k})) << "FP " << k;
  for (int k = 0; k < kNumNFPs; ++k) EXPECT_EQ(is_occluded(a, {false, k}), is_occluded(b, {false, k})) << "NFP " << k;
}

// The document with the points attribute of `label`'s shape replaced.
std::string with_points(std::string xml, const std::string& label, const std::string& points) {
  const size_t shape = xml.find("label=\"" + label + "\"");
  const size_t at = xml.find("points=\"", shape) + 8;
  return xml.replace(at, xml.find('"', at) - at, points);
}

TEST(LandmarkAnnotations, ThirtyEightLabelsTheSharedPointsOnceUnderTheirFpNames) {
  const std::vector<std::string>& labels = annotation_labels();
  ASSERT_EQ(labels.size(), 38u) << "19 + 21 - 2: the chin and the nose tip are one point";
  EXPECT_EQ(labels.front(), "r_brow_outer");
  EXPECT_EQ(labels[kChinFp], "chin");
  EXPECT_EQ(std::count(labels.begin(), labels.end(), "contour_09_chin"), 0);
  EXPECT_EQ(labels.back(), "nose_ridge_lower");
  EXPECT_EQ(annotated_landmark("contour_01")->index, 0);
  EXPECT_FALSE(annotated_landmark("contour_01")->fp);
  EXPECT_FALSE(annotated_landmark("nose"));
}

TEST(LandmarkAnnotations, CvatRoundTripLeavesASampleAndA300wEntryUnchanged) {
  for (const bool pts : {false, true}) {
    const auto dir = test::scratch_dir() / (pts ? "pts" : "json");
    fs::create_directories(dir);
    const std::string entry = pts ? write_300w_entry(dir) : write_json_entry(dir);
    const std::string before = contents(entry);
    const GroundTruth truth = *read_dataset_entry(entry).truth;
    const std::vector<ImageAnnotation> read = parse_cvat_xml(cvat_xml({entry_annotation(entry)}), "a.xml");
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read[0].image, "face.png");
    EXPECT_EQ(read[0].size, cv::Size(200, 200));
    // The file keeps 3 decimals: each point within half a thousandth of a pixel.
    EXPECT_NEAR(read[0].points[0].at.x(), truth.fps(0, 0), 0.0005f + 1e-5f);
    const AnnotationCorrection c = annotation_correction(entry, read[0], "a.xml");
    EXPECT_FALSE(c.changed());
    expect_same_truth(c.truth, truth);
    EXPECT_EQ(contents(entry), before);
  }
}

TEST(LandmarkAnnotations, APointEditedInCvatComesBackAsThatLandmarkMovedTheOriginalKept) {
  const auto dir = test::scratch_dir();
  const std::string entry = write_json_entry(dir);
  const std::string original = contents(entry);
  const GroundTruth truth = *read_dataset_entry(entry).truth;
  // CVAT's 120.50,80.50 is our pixel centre (120, 80).
  const std::string xml = with_points(cvat_xml({entry_annotation(entry)}), "l_eye_outer", "120.50,80.50");
  const AnnotationCorrection c = annotation_correction(entry, parse_cvat_xml(xml, "a.xml")[0], "a.xml");
  EXPECT_EQ(c.changes.moved, 1);
  EXPECT_EQ(c.changes.toggled, 0);
  const float expected = (Eigen::Vector2f(120, 80) - truth.fps.col(kLeftEyeOuter)).norm();
  EXPECT_FLOAT_EQ(c.changes.largest_move, expected);
  EXPECT_FLOAT_EQ(c.changes.mean_move, expected);
  save_correction(entry, c.truth);
  const GroundTruth after = *read_dataset_entry(entry).truth;
  EXPECT_EQ(after.fps.col(kLeftEyeOuter), Eigen::Vector2f(120, 80));
  for (int k = 0; k < kNumFPs; ++k)
    if (k != kLeftEyeOuter) EXPECT_EQ(after.fps.col(k), truth.fps.col(k)) << "FP " << k;
  EXPECT_EQ(after.nfps, truth.nfps);
  EXPECT_EQ(contents(kept_original_path(entry)), original);
}

TEST(LandmarkAnnotations, AnOccludedFlagToggledInCvatComesBack) {
  const auto dir = test::scratch_dir();
  const std::string entry = write_json_entry(dir);
  std::string xml = cvat_xml({entry_annotation(entry)});
  const size_t chin = xml.find("label=\"chin\" source=\"manual\" occluded=\"0\"");
  ASSERT_NE(chin, std::string::npos);
  xml.replace(xml.find("occluded=\"0\"", chin), 12, "occluded=\"1\"");
  const size_t hidden = xml.find("label=\"l_brow_inner\" source=\"manual\" occluded=\"1\"");
  ASSERT_NE(hidden, std::string::npos) << "FP 3 is hidden by an occluder";
  xml.replace(xml.find("occluded=\"1\"", hidden), 12, "occluded=\"0\"");
  const AnnotationCorrection c = annotation_correction(entry, parse_cvat_xml(xml, "a.xml")[0], "a.xml");
  EXPECT_EQ(c.changes.toggled, 2);
  EXPECT_EQ(c.changes.moved, 0);
  save_correction(entry, c.truth);
  const GroundTruth after = *read_dataset_entry(entry).truth;
  EXPECT_TRUE(is_occluded(after, {true, kChinFp}));
  EXPECT_TRUE(is_occluded(after, {false, 8})) << "the chin's NFP is the same point";
  EXPECT_FALSE(is_occluded(after, {true, 3}));
  EXPECT_TRUE(is_occluded(after, {true, 5})) << "the head still hides FP 5";
}

TEST(LandmarkAnnotations, A300wEntryRefusesAnOccludedMarkAndASizeNotItsImages) {
  const auto dir = test::scratch_dir();
  const std::string entry = write_300w_entry(dir);
  ImageAnnotation a = entry_annotation(entry);
  a.points[2].occluded = true;
  a.points[2].where = "<points label=\"r_brow_inner\"> (line 9)";
  EXPECT_EQ(test::error_message([&] { annotation_correction(entry, a, "a.xml"); }),
            "a.xml: <points label=\"r_brow_inner\"> (line 9): landmark 'r_brow_inner' is marked occluded, but " +
                entry + " (a 300-W .pts) keeps no occlusion flags");
  a = entry_annotation(entry);
  a.size = {300, 200};
  a.where = "<image name=\"face.png\"> (line 4)";
  EXPECT_EQ(test::error_message([&] { annotation_correction(entry, a, "a.xml"); }),
            "a.xml: <image name=\"face.png\"> (line 4): is 300x200, the dataset's image is 200x200");
}

// A CVAT for images 1.1 document as CVAT's XML format page describes it: a task's meta,
// attributes in CVAT's order, <attribute> children, two decimals, CRLF line ends.
std::string cvat_document(const std::string& points_of_chin = "100.00,150.00") {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\r\n<annotations>\r\n  <version>1.1</version>\r\n"
      "  <meta>\r\n    <task>\r\n      <id>7</id>\r\n      <name>faces</name>\r\n      <size>1</size>\r\n"
      "      <mode>annotation</mode>\r\n      <overlap>0</overlap>\r\n      <labels>\r\n"
      "        <label>\r\n          <name>chin</name>\r\n          <attributes>\r\n          </attributes>\r\n"
      "        </label>\r\n      </labels>\r\n    </task>\r\n    <dumped>2024-01-01</dumped>\r\n  </meta>\r\n"
      "  <image id=\"0\" name=\"images/face &amp; hand.png\" width=\"200\" height=\"200\">\r\n";
  for (size_t i = 0; i < annotation_labels().size(); ++i) {
    const std::string& label = annotation_labels()[i];
    const std::string points = label == "chin" ? points_of_chin
                                               : std::to_string(10 + i) + ".25," + std::to_string(20 + i) + ".75";
    xml += "    <points label=\"" + label + "\" source=\"manual\" occluded=\"" + (i == 4 ? "1" : "0") +
           "\" points=\"" + points + "\" z_order=\"0\">\r\n      <attribute name=\"note\">x</attribute>\r\n"
           "    </points>\r\n";
  }
  return xml + "  </image>\r\n</annotations>\r\n";
}

TEST(CvatXml, ReadsAHandWrittenDocument) {
  const std::vector<ImageAnnotation> images = parse_cvat_xml(cvat_document(), "a.xml");
  ASSERT_EQ(images.size(), 1u);
  const ImageAnnotation& a = images[0];
  EXPECT_EQ(a.image, "face & hand.png") << "the file name, without CVAT's folders";
  EXPECT_EQ(a.size, cv::Size(200, 200));
  ASSERT_EQ(a.points.size(), 38u);
  EXPECT_EQ(a.points[0].label, "r_brow_outer");
  EXPECT_EQ(a.points[0].at, Eigen::Vector2f(9.75f, 20.25f)) << "CVAT's 10.25,20.75 less half a pixel";
  EXPECT_EQ(a.points[kChinFp].at, Eigen::Vector2f(99.5f, 149.5f));
  EXPECT_TRUE(a.points[4].occluded);
  EXPECT_FALSE(a.points[5].occluded);
  EXPECT_EQ(a.points[3].where, "<points label=\"l_brow_inner\"> (line 31)");
}

TEST(CvatXml, MalformedAndHostileDocumentsNameTheFileTheElementAndTheProblem) {
  const auto error = [](const std::string& xml) {
    return test::error_message([&] { parse_cvat_xml(xml, "a.xml"); });
  };
  const std::string good = cvat_document();
  EXPECT_EQ(error(good.substr(0, good.size() / 2)).rfind("a.xml: line ", 0), 0u);
  EXPECT_NE(error(good.substr(0, good.size() / 2)).find(": not well-formed XML ("), std::string::npos);
  EXPECT_EQ(error("<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n <!ENTITY lol \"lol\">\n"
                  " <!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">\n]>\n"
                  "<annotations><version>&lol2;</version></annotations>"),
            "a.xml: line 3: declares the entity 'lol'; CVAT XML declares none");
  EXPECT_EQ(error("<root/>"), "a.xml: <root> (line 1): the document is not CVAT XML (its root is not <annotations>)");
  EXPECT_EQ(error("<annotations><version>1.0</version></annotations>"),
            "a.xml: <version> (line 1): is '1.0', not 1.1");
  EXPECT_EQ(error("<annotations/>"), "a.xml: <annotations> has no <version>");
  // What <meta> holds is no shape, an <image> there neither (a fuzz input read an image's
  // points there before any image, through an empty list's back()).
  EXPECT_TRUE(parse_cvat_xml("<annotations><version>1.1</version><meta><image id=\"0\" name=\"f.png\" "
                             "width=\"2\" height=\"2\"><points label=\"chin\" points=\"1,1\"/></image>"
                             "</meta></annotations>", "a.xml").empty());
  EXPECT_EQ(error("<annotations><version>1.1</version>\n<track id=\"0\" label=\"chin\"/></annotations>"),
            "a.xml: <track> (line 2): is CVAT for video; export the task as CVAT for images 1.1");
  const std::string image = "<annotations><version>1.1</version>\n<image id=\"0\" name=\"f.png\" width=\"200\" height=\"200\">\n";
  EXPECT_EQ(error(image + "<box label=\"chin\" xtl=\"1\" ytl=\"1\" xbr=\"2\" ybr=\"2\"/></image></annotations>"),
            "a.xml: <box> (line 3): is no landmark: only <points> shapes are read");
  EXPECT_EQ(error("<annotations><version>1.1</version>\n<image id=\"0\" name=\"f.png\" width=\"wide\" height=\"200\"/></annotations>"),
            "a.xml: <image name=\"f.png\"> (line 2): size 'wide' is not a whole number of pixels in [1, 16384]");
  EXPECT_EQ(error(image + "<points label=\"chin\" points=\"1,2;3,4\"/></image></annotations>"),
            "a.xml: <points label=\"chin\"> (line 3): holds more than one point; a landmark is one point");
  EXPECT_EQ(error(image + "<points label=\"chin\" points=\"1,nan\"/></image></annotations>"),
            "a.xml: <points label=\"chin\"> (line 3): points '1,nan' is not one point x,y within +-1000000 pixels");
  EXPECT_EQ(error(image + "<points label=\"chin\" occluded=\"yes\" points=\"1,2\"/></image></annotations>"),
            "a.xml: <points label=\"chin\"> (line 3): occluded 'yes' is not 0 or 1");
  EXPECT_EQ(error(image + "<points label=\"nose\" points=\"1,2\"/></image></annotations>"),
            "a.xml: <points label=\"nose\"> (line 3): label 'nose' is no landmark of the FP-19 and NFP-21 layouts");
  EXPECT_EQ(error(image + "<points label=\"chin\" points=\"1,2\"/></image></annotations>"),
            "a.xml: <image name=\"f.png\"> (line 2): landmark 'r_brow_outer' is missing");
  EXPECT_EQ(error(cvat_document("200.50,10.00")),
            "a.xml: <points label=\"chin\"> (line 76): landmark 'chin' lies outside the 200x200 image");
  std::string twice = cvat_document();
  const std::string shape = twice.substr(twice.find("    <points"), twice.find("</points>") + 11 - twice.find("    <points"));
  EXPECT_EQ(error(twice.insert(twice.find("    <points"), shape)),
            "a.xml: <points label=\"r_brow_outer\"> (line 25): landmark 'r_brow_outer' is given twice");
}

TEST(CvatXml, AFileOverTheCapIsRefusedBeforeItIsRead) {
  const fs::path big = test::scratch_dir() / "big.xml";
  std::ofstream(big).put('<');
  fs::resize_file(big, limits::kMaxAnnotationFileBytes + 1);  // sparse: no disk used
  EXPECT_EQ(test::error_message([&] { read_cvat_xml(big.string()); }),
            big.string() + ": 256.1 MiB, more than the 256 MiB an annotation file may hold");
  EXPECT_EQ(test::error_message([&] { read_cvat_xml((big.parent_path() / "none.xml").string()); }),
            (big.parent_path() / "none.xml").string() + ": cannot read the file");
}

// A labelme document as labelme 5 writes it: every shape field, a mask, imageData null.
std::string labelme_document(const std::string& chin = "[100.0, 150.0]", const std::string& type = "point") {
  std::string shapes;
  for (size_t i = 0; i < annotation_labels().size(); ++i) {
    const std::string& label = annotation_labels()[i];
    const std::string point = label == "chin" ? chin
                                              : "[" + std::to_string(10 + i) + ".25, " + std::to_string(20 + i) + ".75]";
    shapes += std::string(i ? ",\n" : "") + "    {\"label\": \"" + label + "\", \"points\": [" + point +
              "], \"group_id\": null, \"description\": \"\", \"shape_type\": \"" +
              (label == "chin" ? type : "point") + "\", \"flags\": {" +
              (i == 4 ? "\"occluded\": true" : "") + "}, \"mask\": null}";
  }
  return "{\n  \"version\": \"5.2.1\",\n  \"flags\": {},\n  \"shapes\": [\n" + shapes +
         "\n  ],\n  \"imagePath\": \"../images/face.jpg\",\n  \"imageData\": null,\n"
         "  \"imageHeight\": 200,\n  \"imageWidth\": 300\n}\n";
}

TEST(LabelmeJson, ReadsAHandWrittenDocument) {
  const ImageAnnotation a = parse_labelme_json(labelme_document(), "f.json");
  EXPECT_EQ(a.image, "face.jpg");
  EXPECT_EQ(a.size, cv::Size(300, 200));
  ASSERT_EQ(a.points.size(), 38u);
  EXPECT_EQ(a.points[1].label, "r_brow_centre");
  EXPECT_EQ(a.points[1].at, Eigen::Vector2f(10.75f, 21.25f)) << "labelme's 11.25, 21.75 less half a pixel";
  EXPECT_EQ(a.points[kChinFp].at, Eigen::Vector2f(99.5f, 149.5f));
  EXPECT_TRUE(a.points[4].occluded);
  EXPECT_FALSE(a.points[3].occluded) << "no occluded flag: visible";
}

TEST(LabelmeJson, RoundTripAndAnEditComeBack) {
  const auto dir = test::scratch_dir();
  const std::string entry = write_json_entry(dir);
  const GroundTruth truth = *read_dataset_entry(entry).truth;
  const std::string text = labelme_json(entry_annotation(entry), "face.png");
  const AnnotationCorrection same = annotation_correction(entry, parse_labelme_json(text, "f.json"), "f.json");
  EXPECT_FALSE(same.changed());
  expect_same_truth(same.truth, truth);
  nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["imagePath"], "face.png");
  EXPECT_TRUE(doc["imageData"].is_null());
  nlohmann::json& eye = doc["shapes"][kLeftEyeOuter];
  ASSERT_EQ(eye["label"], "l_eye_outer");
  eye["points"] = {{120.5, 80.5}};
  doc["shapes"][0]["flags"]["occluded"] = true;
  const AnnotationCorrection c = annotation_correction(entry, parse_labelme_json(doc.dump(), "f.json"), "f.json");
  EXPECT_EQ(c.changes.moved, 1);
  EXPECT_EQ(c.changes.toggled, 1);
  save_correction(entry, c.truth);
  const GroundTruth after = *read_dataset_entry(entry).truth;
  EXPECT_EQ(after.fps.col(kLeftEyeOuter), Eigen::Vector2f(120, 80));
  EXPECT_TRUE(is_occluded(after, {true, 0}));
  EXPECT_TRUE(is_corrected(entry));
}

TEST(LabelmeJson, MalformedDocumentsNameTheFileTheFieldAndTheProblem) {
  const auto error = [](const std::string& text) {
    return test::error_message([&] { parse_labelme_json(text, "f.json"); });
  };
  EXPECT_EQ(error("{\"version\": ").rfind("f.json: ", 0), 0u);
  EXPECT_EQ(error(labelme_document("[100.0, 150.0]", "polygon")),
            "f.json: field 'shapes[18].shape_type' is 'polygon'; only point shapes are landmarks");
  EXPECT_NE(error(labelme_document("[100.0, 150.0], [1.0, 2.0]")).find("f.json: field 'shapes[18].points'"),
            std::string::npos);
  EXPECT_EQ(error(labelme_document("[1e300, 150.0]")),
            "f.json: field 'shapes[18].points' lies outside +-1000000 pixels");
  EXPECT_EQ(error(labelme_document("[300.5, 150.0]")),
            "f.json: field 'shapes[18]': landmark 'chin' lies outside the 300x200 image");
  std::string unknown = labelme_document();
  unknown.replace(unknown.find("\"chin\""), 6, "\"jaw\"");
  EXPECT_EQ(error(unknown), "f.json: field 'shapes[18]': label 'jaw' is no landmark of the FP-19 and NFP-21 layouts");
  std::string flag = labelme_document();
  flag.replace(flag.find("\"occluded\": true"), 16, "\"occluded\": \"yes\"");
  EXPECT_NE(error(flag).find("f.json: field 'shapes[4].flags.occluded'"), std::string::npos);
  std::string size = labelme_document();
  size.replace(size.find("\"imageWidth\": 300"), 17, "\"imageWidth\": -3");
  EXPECT_NE(error(size).find("f.json: field 'imageWidth'"), std::string::npos);
  EXPECT_NE(error("{\"version\": \"5\", \"imagePath\": \"f.png\", \"imageWidth\": 9, \"imageHeight\": 9}")
                .find("f.json: field 'shapes' is missing"),
            std::string::npos);
}

// nlohmann keeps the last of a key given twice: the points would go to the second image.
TEST(LabelmeJson, RefusesAKeyGivenTwice) {
  std::string twice = labelme_document();
  twice.insert(twice.find("\"imagePath\""), "\"imagePath\": \"other.jpg\", ");
  EXPECT_EQ(test::error_message([&] { parse_labelme_json(twice, "f.json"); }),
            "f.json: the key 'imagePath' is given twice in one object");
}

// A NUL byte would cut the name where it is opened and the error line where it is printed.
TEST(LabelmeJson, NamesWithANulByteAreRefusedAndPrintedEscaped) {
  const auto error = [](const std::string& text) {
    return test::error_message([&] { parse_labelme_json(text, "f.json"); });
  };
  std::string path = labelme_document();
  path.replace(path.find("face.jpg"), 8, "face.jpg\\u0000.png");
  EXPECT_EQ(error(path),
            "f.json: field 'imagePath' holds a NUL byte: '../images/face.jpg\\x00.png'");
  std::string label = labelme_document();
  label.replace(label.find("\"chin\""), 6, "\"chin\\u0000x\"");
  EXPECT_EQ(error(label), "f.json: field 'shapes[18].label' holds a NUL byte: 'chin\\x00x'");
}

}  // namespace
}  // namespace shr
