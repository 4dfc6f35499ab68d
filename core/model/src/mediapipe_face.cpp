#include "shr/model/mediapipe_face.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "loader_common.h"
#include "shr/common/asset_dir.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"

namespace shr {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPackedData = "face_mesh_solution_packed_assets.data";
constexpr const char* kPackedLoader = "face_mesh_solution_packed_assets_loader.js";
constexpr const char* kMeshFile = "geometry_pipeline_metadata_landmarks.binarypb";
constexpr int kFloatsPerVertex = 5;  // VERTEX_PT: x y z u v

std::string read_file(const fs::path& path) {
  std::optional<std::string> bytes = read_input_file(path.string(), limits::kMaxModelFileBytes, "a face model file");
  if (!bytes) throw std::runtime_error(path.string() + ": cannot open");
  return std::move(*bytes);
}

// The byte range of the mesh inside the packed data, from the loader script's metadata:
// {"filename": ".../geometry_pipeline_metadata_landmarks.binarypb", "start": S, "end": E, ...}
std::pair<size_t, size_t> mesh_range(const fs::path& loader) {
  const std::string js = read_file(loader);
  const std::regex entry(std::string("\"filename\":\\s*\"[^\"]*") + kMeshFile +
                         "\",\\s*\"start\":\\s*(\\d+),\\s*\"end\":\\s*(\\d+)");
  std::smatch m;
  if (!std::regex_search(js, m, entry)) {
    throw std::runtime_error(loader.string() + ": lists no " + kMeshFile);
  }
  return {std::stoull(m[1].str()), std::stoull(m[2].str())};
}

// A minimal reader of the protocol-buffer wire format: enough for Mesh3d.
class WireReader {
 public:
  WireReader(const char* data, size_t size, std::string what)
      : p_(reinterpret_cast<const uint8_t*>(data)), end_(p_ + size), what_(std::move(what)) {}

  bool done() const { return p_ >= end_; }

  uint64_t varint() {
    uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      need(1);
      const uint8_t byte = *p_++;
      value |= static_cast<uint64_t>(byte & 0x7f) << shift;
      if (byte < 0x80) return value;
    }
    fail("a varint is longer than 10 bytes");
  }

  float fixed32() {
    need(4);
    float f;
    std::memcpy(&f, p_, 4);
    p_ += 4;
    return f;
  }

  WireReader submessage() {
    const uint64_t n = varint();
    need(n);
    WireReader sub(reinterpret_cast<const char*>(p_), n, what_);
    p_ += n;
    return sub;
  }

  void skip(int wire_type) {
    switch (wire_type) {
      case 0:
        varint();
        break;
      case 1:
        need(8);
        p_ += 8;
        break;
      case 2:
        submessage();
        break;
      case 5:
        need(4);
        p_ += 4;
        break;
      default:
        fail("unknown wire type " + std::to_string(wire_type));
    }
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(what_ + ": corrupt protocol buffer (" + why + ")");
  }

 private:
  void need(uint64_t n) const {
    if (static_cast<uint64_t>(end_ - p_) < n) fail("truncated");
  }
  const uint8_t* p_;
  const uint8_t* end_;
  std::string what_;
};

// Repeated fields may be packed (wire type 2) or one value per tag; accept both.
void read_floats(WireReader& r, int wire_type, std::vector<float>& out) {
  if (wire_type == 5) return out.push_back(r.fixed32());
  if (wire_type != 2) r.fail("vertex_buffer has wire type " + std::to_string(wire_type));
  WireReader packed = r.submessage();
  while (!packed.done()) out.push_back(packed.fixed32());
}

void read_indices(WireReader& r, int wire_type, std::vector<uint32_t>& out) {
  if (wire_type == 0) return out.push_back(static_cast<uint32_t>(r.varint()));
  if (wire_type != 2) r.fail("index_buffer has wire type " + std::to_string(wire_type));
  WireReader packed = r.submessage();
  while (!packed.done()) out.push_back(static_cast<uint32_t>(packed.varint()));
}

MediaPipeMesh decode_mesh(WireReader mesh) {
  MediaPipeMesh out;
  while (!mesh.done()) {
    const uint64_t key = mesh.varint();
    const int field = static_cast<int>(key >> 3), wire = static_cast<int>(key & 7);
    if (field == 1 || field == 2) {
      if (wire != 0) mesh.fail("vertex or primitive type is not a varint");
      if (mesh.varint() != 0) mesh.fail("the mesh is not VERTEX_PT triangles");
    } else if (field == 3) {
      read_floats(mesh, wire, out.vertices);
    } else if (field == 4) {
      read_indices(mesh, wire, out.indices);
    } else {
      mesh.skip(wire);
    }
  }
  return out;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

std::vector<std::string> mediapipe_search_paths() {
  const fs::path package = fs::path("node_modules") / "@mediapipe" / "face_mesh";
  std::vector<std::string> paths;
  if (!env("SHR_MEDIAPIPE_DIR").empty()) paths.push_back(env("SHR_MEDIAPIPE_DIR"));
  if (!env("SHR_DEPS_DIR").empty()) paths.push_back((env("SHR_DEPS_DIR") / package).string());
  if (!env("XDG_CACHE_HOME").empty()) {
    paths.push_back((fs::path(env("XDG_CACHE_HOME")) / "shr-studio" / package).string());
  }
  if (!env("HOME").empty()) {
    paths.push_back((fs::path(env("HOME")) / ".cache" / "shr-studio" / package).string());
  }
  return paths;
}

MediaPipeMesh read_mediapipe_mesh(const std::string& package_dir) {
  const fs::path dir(package_dir);
  const auto [start, end] = mesh_range(dir / kPackedLoader);
  const fs::path data_path = dir / kPackedData;
  const std::string data = read_file(data_path);
  if (end <= start || end > data.size()) {
    throw std::runtime_error(data_path.string() + ": shorter than the loader says (" +
                             std::to_string(data.size()) + " bytes, mesh ends at " +
                             std::to_string(end) + ")");
  }
  const std::string what = data_path.string() + " (" + kMeshFile + ")";
  WireReader metadata(data.data() + start, end - start, what);
  while (!metadata.done()) {
    const uint64_t key = metadata.varint();
    if ((key >> 3) == 1 && (key & 7) == 2) {
      MediaPipeMesh mesh = decode_mesh(metadata.submessage());
      if (mesh.vertices.empty() || mesh.vertices.size() % kFloatsPerVertex != 0 ||
          mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
        metadata.fail("vertex or index buffer has a size that is not a whole mesh");
      }
      return mesh;
    }
    metadata.skip(static_cast<int>(key & 7));
  }
  metadata.fail("no canonical_mesh field");
}

FaceModel load_mediapipe_face(const std::string& package_dir) {
  const MediaPipeMesh mesh = read_mediapipe_mesh(package_dir);
  const int n = static_cast<int>(mesh.vertices.size() / kFloatsPerVertex);
  FaceModel model;
  model.name = "MediaPipe canonical face";
  model.source = (fs::path(package_dir) / kPackedData).string();
  model.mean.resize(3, n);
  constexpr float kCmToMm = 10.0f;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      model.mean(k, i) = kCmToMm * mesh.vertices[kFloatsPerVertex * i + k];
    }
  }
  model.triangles.resize(3, static_cast<Eigen::Index>(mesh.indices.size() / 3));
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    model.triangles(static_cast<Eigen::Index>(i % 3), static_cast<Eigen::Index>(i / 3)) =
        static_cast<int>(mesh.indices[i]);
  }
  detail::finish_model(
      model, (fs::path(asset_dir()) / "models" / "mediapipe_face.landmarks.json").string(), false);
  return model;
}

FaceModel load_default_face() {
  for (const std::string& dir : mediapipe_search_paths()) {
    if (fs::is_regular_file(fs::path(dir) / kPackedData)) return load_mediapipe_face(dir);
  }
  std::string where;
  for (const std::string& dir : mediapipe_search_paths()) where += "\n  " + dir;
  throw std::runtime_error(
      std::string("the default face model is not installed: the npm package ") + kMediaPipePackage +
      "@" + kMediaPipeVersion + " was not found in any of:" + where +
      "\nInstall it with scripts/setup.sh (it needs npm and the npm registry), or run\n  npm "
      "install --prefix ~/.cache/shr-studio " +
      kMediaPipePackage + "@" + kMediaPipeVersion + "\nor load another model with --model FILE.");
}

}  // namespace shr
