// The caps every reader checks a file's (or a flag's) declared sizes against before it
// allocates or loops: one place, so that the readers, the docs and the tests agree. Each cap
// is far above what the paper, the shipped assets and the real models need, and far below
// what would exhaust memory or run for minutes; the value's reason is beside it.
#pragma once

#include <cstddef>

namespace shr::limits {

// Elements of one .npy array: 2^28 float32 = 1 GiB. A sample's maps are 21x80x80 (134,400),
// the shipped policy weights ~230,000.
constexpr size_t kMaxArrayElements = size_t{1} << 28;

// An image's side and pixel count before it is decoded: 16384 px a side, 2^27 pixels
// (384 MiB as 8-bit RGB). 300-W's largest photos are under 4000 px a side; OpenCV's own
// limit (2^30 pixels) fails with a raw assertion instead of naming the file.
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 27;

// Image coordinates in files and flags (points, boxes, translations): within +-10^6 pixels,
// 60 times the largest image side, so that pixel arithmetic in int never overflows.
constexpr double kMaxCoordinate = 1e6;

// A face mesh's vertices and triangles: the real models have tens of thousands of each;
// 2^21 and 2^22 leave room for any face scan.
constexpr size_t kMaxMeshVertices = size_t{1} << 21;
constexpr size_t kMaxMeshTriangles = size_t{1} << 22;

// Coefficients of one linear basis (identity or expression): BFM models have 199 or fewer.
constexpr size_t kMaxBasisComponents = 1000;

// A policy network's hidden units (the paper's: 64) and state length (the paper's U·20 +
// V·6 + U·2 = 544): 1024 units make 2·4·1024² LSTM weights, 32 MiB a network.
constexpr int kMaxPolicyHidden = 1024;
constexpr int kMaxPolicyInput = 65536;
// Its fully connected layers (the paper's: 3).
constexpr int kMaxPolicyLayers = 64;

// A detector network's input side (the shipped nets take 160): a 4096-px input runs for
// minutes on a CPU for every face.
constexpr int kMaxDetectorInputSide = 1024;
// A confidence map's side, a sample's or a network's (the paper's: 80): the score and τ
// blur and sample every map at every move.
constexpr int kMaxMapSide = 512;

// The synthetic detector's clutter blobs per map (its default: 3): each blob is a pass over
// the map, so 10^9 of them run for minutes.
constexpr int kMaxClutterBlobs = 1000;

// Shapes in a reference database (the shipped one: a few hundred) and moves in a trace
// (N·T1·T2 = 3·20·6 = 360 with the paper's settings).
constexpr size_t kMaxReferenceShapes = 1'000'000;
constexpr size_t kMaxTraceMoves = 1'000'000;

// An annotation tool's file (CVAT XML, labelme JSON), read whole: 256 MiB. A CVAT file of all
// 300-W's ~4000 faces, 38 landmarks each, is ~20 MB.
constexpr size_t kMaxAnnotationFileBytes = size_t{1} << 28;

// Files read whole, by kind (input_file.h); a file larger than its cap is refused before it is
// read. A JSON document: 64 MiB, 50 times the largest the tool writes (the shipped reference
// database, 1.3 MB); parsed, one takes several times its size in memory.
constexpr size_t kMaxJsonFileBytes = size_t{64} << 20;
// A .pts file: 1 MiB; 300-W's hold 68 points in under 1 KB.
constexpr size_t kMaxPtsFileBytes = size_t{1} << 20;
// A CSV table: 256 MiB, as an annotation file; a row per sample and method of a dataset of
// 10^6 samples.
constexpr size_t kMaxCsvFileBytes = size_t{1} << 28;
// An image file: 1 GiB. Uncompressed, the 2^27 pixels read take 768 MiB as 16-bit RGB.
constexpr size_t kMaxImageFileBytes = size_t{1} << 30;
// A .npy file: the largest array read, as float64, and its header.
constexpr size_t kMaxNpyFileBytes = kMaxArrayElements * sizeof(double) + (size_t{1} << 16);
// A face model or mesh (.h5, .mat, OBJ, PLY, a MediaPipe package): 4 GiB; the BFM files are
// under 1 GB.
constexpr size_t kMaxModelFileBytes = size_t{1} << 32;

}  // namespace shr::limits
