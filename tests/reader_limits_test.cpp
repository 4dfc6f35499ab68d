// Every reader checks its numbers before it uses them (limits.h): a declared size is
// checked against the file's size and the documented caps before anything is allocated, a
// number is range-checked before it is converted, and an error quotes a file's bytes only as
// a short printable excerpt.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <utility>
#include <vector>

#include "shr/common/excerpt.h"
#include "shr/common/json_file.h"
#include "shr/data/confidence_maps.h"
#include "shr/data/face_detection.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/image_file.h"
#include "shr/data/npy.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/shard_result.h"
#include "shr/model/face_model_io.h"
#include "shr/registration/registration_setup.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A version 1.0 .npy file of float32 with `shape` as its header says it and `data_bytes`
// zero bytes after the header.
std::string npy_with_shape(const fs::path& path, const std::string& shape, size_t data_bytes) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + shape + "), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header.push_back('\n');
  const auto length = static_cast<uint16_t>(header.size());
  std::string file = std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(length & 0xff) +
                     static_cast<char>(length >> 8) + header + std::string(data_bytes, '\0');
  write_bytes(path, file);
  return path.string();
}

std::string npy_error(const std::string& shape, size_t data_bytes = 16) {
  const fs::path path = test::scratch_dir() / "a.npy";
  npy_with_shape(path, shape, data_bytes);
  const std::string error = test::error_message([&] { read_npy(path.string()); });
  return error.rfind(path.string(), 0) == 0 ? error.substr(path.string().size()) : error;
}

TEST(NpyLimits, ShapesAreWholeNumbersWhoseProductIsCappedAndHeldByTheFile) {
  EXPECT_EQ(npy_error("2, 2"), "(no error)");
  EXPECT_EQ(npy_error("4,"), "(no error)");
  // "-1" was read as 1 by a regex of digits.
  EXPECT_EQ(npy_error("-1, 80"), ": .npy header's 'shape' (-1, 80) holds '-1', not a dimension of 0 or more");
  // Past unsigned long long: was std::stoull's own message, "stoull".
  EXPECT_EQ(npy_error("99999999999999999999999,"),
            ": .npy header's 'shape' (99999999999999999999999,) holds '999999999999...', not a "
            "dimension of 0 or more");
  // A product that wraps, and one past the cap: refused before a 16-150 GB allocation.
  EXPECT_EQ(npy_error("4294967296, 4294967296"),
            ": .npy header's 'shape' (4294967296, 4294967296) declares more than 268435456 values");
  EXPECT_EQ(npy_error("19, 80, 800000"), ": .npy header's 'shape' (19, 80, 800000) declares more than 268435456 values");
  // Within the cap but more than the file holds: refused before allocating the 800 MB.
  EXPECT_EQ(npy_error("200000000,", 8), ": .npy data is truncated (8 of 800000000 bytes)");
  EXPECT_EQ(npy_error("3, \x01\xff"), ": .npy header's 'shape' (3, \\x01\\xff) holds '\\x01\\xff', not a dimension of 0 or more");
}

TEST(NpyLimits, AHeaderLongerThanTheFileIsRefusedBeforeItIsRead) {
  const fs::path path = test::scratch_dir() / "long_header.npy";
  // Version 2.0: a 4-byte header length, here 4 GB, in a 12-byte file.
  write_bytes(path, std::string("\x93NUMPY\x02\x00\xff\xff\xff\xff", 12));
  EXPECT_EQ(test::error_message([&] { read_npy(path.string()); }), path.string() + ": .npy header is truncated");
}

// A valid PNG (CRCs right) whose IHDR claims 60000x60000, with a tiny IDAT and IEND: OpenCV
// reads its header, then fails its own size assertion.
void write_huge_png(const fs::path& path) {
  write_bytes(path, std::string("\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\xea\x60\x00\x00\xea\x60\x08\x02\x00\x00\x00\x0f\xb0\xe2\x15\x00\x00\x00\x0b\x49\x44\x41\x54\x78\x9c\x63\x60\x40\x05\x00\x00\x10\x00\x01\x39\xbd\x8f\x65\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82", 68));
}

// A JPEG of SOI, an APP0 segment and a baseline SOF0 claiming `w` x `h`.
void write_jpeg_header(const fs::path& path, uint16_t w, uint16_t h) {
  std::string b("\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00", 20);
  b += std::string("\xff\xc0\x00\x11\x08", 5);
  for (uint16_t v : {h, w}) b.push_back(static_cast<char>(v >> 8)), b.push_back(static_cast<char>(v & 0xff));
  b += std::string("\x03\x01\x22\x00\x02\x11\x01\x03\x11\x01", 10);
  write_bytes(path, b);
}

TEST(ImageLimits, TheHeaderSizeIsReadBeforeDecoding) {
  const auto dir = test::scratch_dir();
  const cv::Mat image(21, 37, CV_8UC3, cv::Scalar(10, 20, 30));
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), image));
  ASSERT_TRUE(cv::imwrite((dir / "small.jpg").string(), image));
  EXPECT_EQ(image_header_size((dir / "small.png").string()), cv::Size(37, 21));
  EXPECT_EQ(image_header_size((dir / "small.jpg").string()), cv::Size(37, 21));
  EXPECT_EQ(read_rgb_image((dir / "small.png").string()).at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  write_huge_png(dir / "huge.png");
  write_jpeg_header(dir / "huge.jpg", 60000, 60000);
  write_jpeg_header(dir / "wide.jpg", 16385, 2);
  // Was OpenCV's raw assertion (its own 2^30-pixel limit), naming no file.
  for (const char* name : {"huge.png", "huge.jpg"})
    EXPECT_EQ(test::error_message([&] { read_rgb_image((dir / name).string()); }),
              (dir / name).string() + ": the image is 60000x60000 pixels; at most 16384 a side and 134217728 in all are read");
  EXPECT_NE(test::error_message([&] { read_rgb_image((dir / "wide.jpg").string()); }).find("the image is 16385x2 pixels"),
            std::string::npos);
  write_bytes(dir / "garbage.png", "not an image at all");
  EXPECT_FALSE(image_header_size((dir / "garbage.png").string()));
  EXPECT_TRUE(read_rgb_image((dir / "garbage.png").string()).empty());
  EXPECT_TRUE(read_rgb_image((dir / "missing.png").string()).empty());
}

// A little-endian TIFF whose one directory claims `w` x `h` (ImageWidth, ImageLength) and
// nothing else: libtiff would allocate for it before finding no strips.
std::string tiff_header(uint32_t w, uint32_t h) {
  const auto le = [](uint32_t v, int n) {
    std::string b;
    for (int i = 0; i < n; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    return b;
  };
  std::string b = std::string("II*\0", 4) + le(8, 4) + le(2, 2);
  for (const auto& [tag, value] : {std::pair{256u, w}, std::pair{257u, h}}) b += le(tag, 2) + le(4, 2) + le(1, 4) + le(value, 4);
  return b + le(0, 4);
}

// The peak resident memory so far, in MiB.
long peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

TEST(ImageLimits, EveryFormatsSizeIsReadFromItsSignatureAndHeaderNotItsExtension) {
  const auto dir = test::scratch_dir();
  const cv::Mat image(21, 37, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat real, grey;  // PFM and Radiance HDR hold floats, PGM grey levels
  image.convertTo(real, CV_32FC3, 1 / 255.0);
  cv::extractChannel(image, grey, 0);
  for (const std::string ext : {".tif", ".webp", ".bmp", ".ppm", ".pgm", ".pam", ".pfm", ".ras", ".hdr"}) {
    const std::string path = (dir / ("small" + ext)).string();
    ASSERT_TRUE(cv::imwrite(path, ext == ".pfm" || ext == ".hdr" ? real : ext == ".pgm" ? grey : image)) << ext;
    EXPECT_EQ(image_header_size(path), cv::Size(37, 21)) << ext;
    EXPECT_EQ(read_rgb_image(path).size(), cv::Size(37, 21)) << ext;
  }
  // A lossless WebP (VP8L) as well as the lossy one above.
  std::vector<uchar> lossless;
  ASSERT_TRUE(cv::imencode(".webp", image, lossless, {cv::IMWRITE_WEBP_QUALITY, 101}));
  write_bytes(dir / "lossless.webp", std::string(lossless.begin(), lossless.end()));
  EXPECT_EQ(image_header_size((dir / "lossless.webp").string()), cv::Size(37, 21));
  // A TIFF named .jpg claiming 30000x30000: decoded, it took 5.35 GB and 23.6 s.
  write_bytes(dir / "huge_tiff.jpg", tiff_header(30000, 30000));
  const long before = peak_mib();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(test::error_message([&] { read_rgb_image((dir / "huge_tiff.jpg").string()); }),
            (dir / "huge_tiff.jpg").string() + ": the image is 30000x30000 pixels; at most 16384 a side and 134217728 in all are read");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_LT(peak_mib() - before, 100);
  // A WebP whose extended header (VP8X) claims 12000x12000: 144 million pixels.
  std::string webp = std::string("RIFF\x1a\0\0\0WEBPVP8X\x0a\0\0\0\0\0\0\0", 24);
  webp += std::string("\xdf\x2e\x00\xdf\x2e\x00", 6);
  write_bytes(dir / "huge.webp", webp);
  EXPECT_EQ(image_header_size((dir / "huge.webp").string()), cv::Size(12000, 12000));
  EXPECT_NE(test::error_message([&] { read_rgb_image((dir / "huge.webp").string()); }).find("the image is 12000x12000 pixels"),
            std::string::npos);
  // A PGM claiming 20000x20000, behind a comment.
  write_bytes(dir / "huge.pgm", "P5\n# a comment\n20000 20000\n255\n");
  EXPECT_EQ(image_header_size((dir / "huge.pgm").string()), cv::Size(20000, 20000));
  // Formats whose size is not read are refused, not decoded.
  write_bytes(dir / "a.exr", std::string("\x76\x2f\x31\x01\x02\0\0\0", 8));
  EXPECT_EQ(test::error_message([&] { read_rgb_image((dir / "a.exr").string()); }),
            (dir / "a.exr").string() + ": the image is OpenEXR, whose size is not read before decoding: this build "
            "reads PNG, JPEG, TIFF, WebP, BMP, PNM, PAM, PFM, Sun raster and Radiance HDR (convert it to PNG)");
  write_bytes(dir / "short.tif", std::string("II*\0\x08\0\0\0", 8));
  EXPECT_EQ(test::error_message([&] { read_rgb_image((dir / "short.tif").string()); }),
            (dir / "short.tif").string() + ": the TIFF header does not say the image's size (cut short or corrupt)");
}

// Item: a photo cut short decoded with a grey lower part and a warning on stderr only.
TEST(ImageLimits, AJpegCutShortIsRefused) {
  const auto dir = test::scratch_dir();
  cv::Mat image(64, 64, CV_8UC3);
  cv::randu(image, 0, 255);
  std::vector<uchar> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", image, jpeg));
  const std::string whole(jpeg.begin(), jpeg.end());
  write_bytes(dir / "whole.jpg", whole);
  write_bytes(dir / "trailing.jpg", whole + "camera data after the end-of-image marker");
  write_bytes(dir / "cut.jpg", whole.substr(0, whole.size() / 2));
  EXPECT_EQ(read_rgb_image((dir / "whole.jpg").string()).size(), cv::Size(64, 64));
  EXPECT_EQ(read_rgb_image((dir / "trailing.jpg").string()).size(), cv::Size(64, 64));
  EXPECT_EQ(test::error_message([&] { read_rgb_image((dir / "cut.jpg").string()); }),
            (dir / "cut.jpg").string() + ": the JPEG is cut short (it ends before its end-of-image marker)");
  // What validate checks, too.
  EXPECT_EQ(test::error_message([&] { check_image_size((dir / "cut.jpg").string()); }),
            (dir / "cut.jpg").string() + ": the JPEG is cut short (it ends before its end-of-image marker)");
}

// Each reader is given a FIFO, /dev/zero through a symbolic link, and a file past its kind's
// cap: the FIFO blocked open() for ever, /dev/zero was read to std::bad_alloc.
TEST(InputFiles, OnlyRegularFilesWithinTheirKindsCapAreRead) {
  const auto dir = test::scratch_dir();
  const auto readers = std::vector<std::pair<std::string, std::function<void(const std::string&)>>>{
      {".json", [](const std::string& f) { read_json_file(f, "the sample"); }},
      {".pts", [](const std::string& f) { read_pts(f); }},
      {".jpg", [](const std::string& f) { read_rgb_image(f); }},
      {".npy", [](const std::string& f) { read_npy(f); }},
  };
  for (const auto& kind : readers) {
    const std::string& ext = kind.first;
    const auto& read = kind.second;
    const std::string fifo = (dir / ("fifo" + ext)).string(), zero = (dir / ("zero" + ext)).string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", zero);
    EXPECT_EQ(test::error_message([&] { read(fifo); }), fifo + ": not a regular file (a FIFO)");
    EXPECT_EQ(test::error_message([&] { read(zero); }), zero + ": not a regular file (a character device)");
    EXPECT_EQ(test::error_message([&] { read(dir.string()); }), dir.string() + ": not a regular file (a folder)");
  }
  EXPECT_EQ(test::error_message([&] { read_shard_result((dir / "zero.json").string()); }),
            (dir / "zero.json").string() + ": not a regular file (a character device)");
  // Sparse files: 4.3 GiB and 2 MiB on paper, nothing on the disk.
  std::ofstream(dir / "big.json").close();
  fs::resize_file(dir / "big.json", 4617089843);
  EXPECT_EQ(test::error_message([&] { read_json_file((dir / "big.json").string(), "the sample"); }),
            (dir / "big.json").string() + ": 4.3 GiB, more than the 64 MiB a JSON file may hold");
  std::ofstream(dir / "big.pts").close();
  fs::resize_file(dir / "big.pts", size_t{2} << 20);
  EXPECT_EQ(test::error_message([&] { read_pts((dir / "big.pts").string()); }),
            (dir / "big.pts").string() + ": 2 MiB, more than the 1 MiB a .pts file may hold");
  // A symbolic link to a regular file is that file.
  write_bytes(dir / "doc.json", "{\"a\": 1}");
  fs::create_symlink(dir / "doc.json", dir / "link.json");
  EXPECT_EQ(read_json_file((dir / "link.json").string(), "the sample").root().at("a").integer(), 1);
}

TEST(ImageLimits, APtsEntryWithAHugeImageNamesTheImage) {
  const auto dir = test::scratch_dir();
  std::string pts = "version: 1\nn_points: 68\n{\n";
  for (int i = 0; i < 68; ++i) pts += std::to_string(10 + i) + " " + std::to_string(20 + i % 7) + "\n";
  test::write_text(dir / "face.pts", pts + "}\n");
  write_huge_png(dir / "face.png");
  EXPECT_NE(test::error_message([&] { read_pts_sample((dir / "face.pts").string()); })
                .find((dir / "face.png").string() + ": the image is 60000x60000 pixels"),
            std::string::npos);
}

TEST(ImageLimits, ValidateChecksTheImageSizeRegisterWillNeed) {
  Sample s;
  s.id = "000007";
  s.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30));
  s.roi = {1, 1, 5, 5};
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  write_huge_png(dir / "000007.png");
  // Reading without pixels (shr dataset validate) passed such a sample, which register refused.
  EXPECT_EQ(test::error_message([&] { read_sample(path, ImagePixels::Skipped); }),
            path + ": field 'image.file' names " + (dir / "000007.png").string() +
                ": the image is 60000x60000 pixels; at most 16384 a side and 134217728 in all are read");
}

TEST(PtsLimits, GarbageBytesAreQuotedAsAShortEscapedExcerpt) {
  const fs::path path = test::scratch_dir() / "garbage.pts";
  std::string garbage = "version: 1\n";
  for (int i = 0; i < 300; ++i) garbage.push_back(static_cast<char>(i % 256 == '\n' ? 1 : i % 256));
  write_bytes(path, garbage + "\n");
  const std::string error = test::error_message([&] { read_pts(path.string()); });
  EXPECT_EQ(error, path.string() + ":2: expected two numbers, got '" + excerpt(garbage.substr(11)) + "'");
  EXPECT_LT(error.size(), path.string().size() + 90);
  EXPECT_EQ(excerpt("ab\x01\xff" "cd"), "ab\\x01\\xffcd");
  EXPECT_EQ(excerpt(std::string(50, 'x'), 10), "xxxxxxxxxx...");
}

TEST(CoordinateLimits, PolylinePointsAreBoundedForAnyFiniteInput) {
  Eigen::Matrix<float, 2, 3> identity;
  identity << 1, 0, 0, 0, 1, 0;
  Eigen::Matrix2Xf short_line(2, 2), far(2, 2);
  short_line << 0, 3, 0, 4;
  EXPECT_EQ(polyline_points(identity, short_line).cols(), 6);  // a 5-pixel segment, every pixel
  // 1e30 pixels away was a float-to-int overflow (UB) and would be 1e30 points.
  far << 0, 1e30f, 0, -1e30f;
  const Eigen::Matrix2Xf p = polyline_points(identity, far);
  EXPECT_EQ(p.cols(), static_cast<Eigen::Index>(kMaxPolylineSteps) + 1);
  EXPECT_TRUE(p.allFinite());
}

TEST(CoordinateLimits, ALandmarkBoxIsCheckedBeforeIntegerArithmetic) {
  const auto error = [](const cv::Rect2f& box, float context = 1.5f) {
    return test::error_message([&] { check_landmark_box(box, context, "--box"); });
  };
  EXPECT_EQ(error({60, 60, 130, 130}), "(no error)");
  EXPECT_EQ(error({-1e9f, -1e9f, 1e10f, 1e10f}), "--box (-1e+09 -1e+09 1e+10 1e+10) lies outside +-1000000 pixels");
  EXPECT_EQ(error({10, 10, 0, 5}), "--box (10 10 0 5) must be finite with a positive width and height");
  EXPECT_EQ(error({10, 10, std::nanf(""), 5}), "--box (10 10 nan 5) must be finite with a positive width and height");
  EXPECT_EQ(error({0, 0, 10000, 10000}, 2.0f),
            "--box (0 0 10000 10000) is too large: its crop would be more than 16384 pixels a side");
  EXPECT_EQ(test::error_message([] { network_crop({5e8f, 0, 10, 10}); }),
            "the landmark box (5e+08 0 10 10) lies outside +-1000000 pixels");
  EXPECT_EQ(network_crop({60, 60, 100, 80}, 1.5f), cv::Rect(35, 25, 150, 150));
}

FaceModel grid_model() {
  const test::GridMesh g = test::grid_mesh();
  FaceModel m;
  m.name = "grid";
  m.source = "grid.obj";
  m.mean = g.vertices;
  m.triangles = g.triangles;
  return m;
}

TEST(CoefficientLimits, CoefficientsThatDoNotFitTheModelNameTheSample) {
  Sample s;
  s.id = "000007";
  s.truth = GroundTruth{};
  s.truth->identity = Eigen::VectorXf::Ones(5);
  // Was "identity coefficients: 5 given, the model has 0", naming neither sample nor field.
  EXPECT_EQ(test::error_message([&] { true_shape(s, grid_model()); }),
            "sample '000007': field 'truth.identity' or 'truth.expression' does not fit grid "
            "(identity coefficients: 5 given, the model has 0)");
  s.truth->identity.resize(0);
  EXPECT_EQ(true_shape(s, grid_model()), grid_model().mean);
}

TEST(CoefficientLimits, ABasisPastTheCapIsRefused) {
  FaceModel m = grid_model();
  m.identity = LinearBasis{Eigen::MatrixXf::Zero(3 * m.vertex_count(), 1001), Eigen::VectorXf::Ones(1001), {}};
  EXPECT_EQ(test::error_message([&] { m.validate(); }), "grid.obj: identity basis has 1001 components, more than 1000");
}

TEST(ModelLimits, AnHdf5DatasetDeclaringMoreThanTheCapIsRefusedBeforeItIsRead) {
  const std::string path = (test::scratch_dir() / "huge.h5").string();
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    for (const char* g : {"shape", "shape/representer"})
      H5Gclose(H5Gcreate2(file, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    // Chunked and never written: the file stays small while it declares 600 million cells.
    const hsize_t dims[2] = {3, 200000000}, chunk[2] = {3, 1024};
    const hid_t space = H5Screate_simple(2, dims, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 2, chunk);
    H5Dclose(H5Dcreate2(file, "shape/representer/cells", H5T_NATIVE_INT, space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Fclose(file);
  }
  ASSERT_LT(fs::file_size(path), 100000u);
  // Was std::bad_alloc, or minutes of reading fill values.
  EXPECT_EQ(test::load_error(path), path + ": dataset 'shape/representer/cells' declares 3x200000000 values, "
                                           "more than the 268435456 a dataset may hold");
}

}  // namespace
}  // namespace shr
