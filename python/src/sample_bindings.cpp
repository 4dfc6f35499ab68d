// shr.Sample and shr.Truth (sample.h), and the sample format on disk (sample_io.h).
// A sample's image (H x W x 3 uint8, RGB) and maps ([19, H, W] and [21, H, W] float32) are
// views both ways: arrays given to a sample are used without a copy when they are C-contiguous,
// and the arrays a sample returns view its buffers (so they change together).
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.h"
#include "shr/common/nul_free.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"
#include "shr/model/landmark_layout.h"

namespace shr::python {

namespace {

using namespace pybind11::literals;
using Transform = Eigen::Matrix<float, 2, 3>;

// Whether the maps lie one after another in one buffer, so that one array can view them.
bool contiguous(const ConfidenceMaps& maps) {
  const size_t plane = maps.maps.front().total() * sizeof(float);
  for (int k = 0; k < maps.count(); ++k) {
    const cv::Mat& m = maps.maps[static_cast<size_t>(k)];
    if (!m.isContinuous() || m.data != maps.maps.front().data + k * plane) return false;
  }
  return true;
}

// The maps moved into one buffer (a copy, once: a reader makes each map its own buffer).
void pack(ConfidenceMaps& maps) {
  if (contiguous(maps)) return;
  const int h = maps.size().height;
  cv::Mat block(maps.count() * h, maps.size().width, CV_32F);
  for (int k = 0; k < maps.count(); ++k) {
    cv::Mat plane = block.rowRange(k * h, (k + 1) * h);
    maps.maps[static_cast<size_t>(k)].copyTo(plane);
    maps.maps[static_cast<size_t>(k)] = plane;
  }
}

py::object maps_out(std::optional<ConfidenceMaps>& maps, const py::object& base) {
  if (!maps || maps->count() == 0) return py::none();
  if (!base) pack(*maps);  // maps given from Python view one array already
  const cv::Mat& first = maps->maps.front();
  return view(py::dtype::of<float>(), {maps->count(), first.rows, first.cols}, first.data,
              base ? base : mat_owner(first));
}

// Maps viewing a [count, H, W] float32 array, validated as the registration needs them.
ConfidenceMaps maps_in(const py::array& a, const char* what, int count, const Transform& to_image) {
  ConfidenceMaps maps;
  maps.map_to_image = to_image;
  const int h = static_cast<int>(a.shape(1)), w = static_cast<int>(a.shape(2));
  // cv::Mat takes a mutable pointer; the sample never writes its maps.
  auto* data = static_cast<float*>(const_cast<void*>(a.data()));
  for (int k = 0; k < count; ++k) maps.maps.emplace_back(h, w, CV_32F, data + static_cast<size_t>(k) * h * w);
  maps.validate(what, count);
  return maps;
}

py::array maps_array(py::handle value, const char* what, int count) {
  return checked_array(value, what, py::dtype::of<float>(), {count, -1, -1}, true);
}

// Maps covering a box of the image (x, y: its first pixel, as a crop's) edge to edge: map
// pixel edges [-0.5, W - 0.5] on the box's pixel edges [x - 0.5, x + w - 0.5], as
// covering_transform puts them on the image's.
Transform box_covering_transform(const cv::Size& map, const cv::Rect2f& box) {
  const float sx = box.width / static_cast<float>(map.width), sy = box.height / static_cast<float>(map.height);
  Transform t;
  t << sx, 0, box.x + 0.5f * (sx - 1), 0, sy, box.y + 0.5f * (sy - 1);
  return t;
}

// The transform of maps the caller gave none for: covering `face_box`, else the image.
Transform default_transform(const Sample& s, const py::array& maps, const std::optional<cv::Rect2f>& face_box,
                            const char* what) {
  const cv::Size size(static_cast<int>(maps.shape(2)), static_cast<int>(maps.shape(1)));
  if (face_box) return box_covering_transform(size, *face_box);
  if (s.image.empty())
    throw py::value_error(std::string(what) + ": no image to cover; give face_box or the map-to-image transform");
  return covering_transform(size, s.image.size());
}

void set_maps(PySample& s, std::optional<ConfidenceMaps> Sample::*member, py::object PySample::*base,
              py::handle value, const char* what, int count, const std::optional<Transform>& to_image,
              const std::optional<cv::Rect2f>& face_box) {
  std::optional<ConfidenceMaps>& maps = s.sample.*member;
  if (value.is_none()) {
    maps.reset(), s.*base = py::object();
    return;
  }
  const py::array a = maps_array(value, what, count);
  const Transform t = to_image ? *to_image : maps ? maps->map_to_image : default_transform(s.sample, a, face_box, what);
  maps = maps_in(a, what, count, t);
  s.*base = a;
}

void set_image(PySample& s, py::handle value) {
  if (value.is_none()) {
    s.sample.image = cv::Mat(), s.image_base = py::object();
    return;
  }
  const py::array a = checked_array(value, "image", py::dtype::of<uint8_t>(), {-1, -1, 3}, true);
  s.sample.image = cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC3,
                           const_cast<void*>(a.data()));
  s.image_base = a;
}

std::optional<Transform> transform_in(py::handle value, const char* what) {
  if (value.is_none()) return std::nullopt;
  return Transform(matrix_in(value, what, 2, 3));
}

std::optional<cv::Rect2f> box_in(py::handle value, const char* what) {
  if (value.is_none()) return std::nullopt;
  const Eigen::VectorXf b = vector_in(value, what, 4);
  if (!(b[2] > 0 && b[3] > 0) || !b.allFinite())
    throw py::value_error(std::string(what) + ": expected (x, y, width, height) with a positive size");
  return cv::Rect2f(b[0], b[1], b[2], b[3]);
}

PoseTruth pose_truth(const WeakPerspective& p) {
  const Eigen::Vector3f a = p.angles();
  return {p, a[0], a[1], a[2]};
}

py::tuple box_out(const cv::Rect2f& r) { return py::make_tuple(r.x, r.y, r.width, r.height); }

const ConfidenceMaps& maps_of(const PySample& s, std::optional<ConfidenceMaps> Sample::*member, const char* what) {
  if (!(s.sample.*member)) throw py::value_error(std::string("the sample has no ") + what);
  return *(s.sample.*member);
}

template <int N>
void def_visibility(py::class_<GroundTruth>& c, std::optional<Visibility<N>> GroundTruth::*member,
                    const char* self, const char* external, const char* visible) {
  using Flags = std::array<bool, N> Visibility<N>::*;
  const auto def_flags = [&](const char* name, Flags flags) {
    c.def_property(
        name,
        [member, flags](const GroundTruth& t) -> py::object {
          if (!(t.*member)) return py::none();
          return bools_out((*(t.*member)).*flags);
        },
        [member, flags, name](GroundTruth& t, py::handle v) {
          if (!(t.*member)) t.*member = Visibility<N>{};
          (*(t.*member)).*flags = bools_in<N>(v, name);
        });
  };
  def_flags(self, &Visibility<N>::self_occluded);
  def_flags(external, &Visibility<N>::externally_occluded);
  c.def_property_readonly(visible, [member](const GroundTruth& t) -> py::object {
    if (!(t.*member)) return py::none();
    std::array<bool, N> v{};
    for (int i = 0; i < N; ++i) v[static_cast<size_t>(i)] = (t.*member)->visible(i);
    return bools_out(v);
  });
}

void bind_truth(py::module_& m) {
  py::class_<GroundTruth> c(m, "Truth",
                            "A sample's ground truth (a copy: assign sample.truth to change it)");
  c.def(py::init([](py::handle fps, py::handle nfps, std::optional<WeakPerspective> pose) {
          GroundTruth t;
          t.fps = points_in(fps, "fps", kNumFPs);
          t.nfps = points_in(nfps, "nfps", kNumNFPs);
          if (pose) t.pose = pose_truth(*pose);
          validate(t);
          return t;
        }),
        "fps"_a, "nfps"_a, "pose"_a = py::none())
      .def_property(
          "fps", [](const GroundTruth& t) { return points_out(t.fps); },
          [](GroundTruth& t, py::handle v) { t.fps = points_in(v, "fps", kNumFPs); }, "19 x 2 (x, y)")
      .def_property(
          "nfps", [](const GroundTruth& t) { return points_out(t.nfps); },
          [](GroundTruth& t, py::handle v) { t.nfps = points_in(v, "nfps", kNumNFPs); }, "21 x 2 (x, y)")
      .def_property(
          "pose",
          [](const GroundTruth& t) -> std::optional<WeakPerspective> {
            if (!t.pose) return std::nullopt;
            return t.pose->camera;
          },
          [](GroundTruth& t, std::optional<WeakPerspective> p) {
            if (!p) return t.pose.reset();
            t.pose = pose_truth(*p);
          })
      .def_property(
          "identity", [](const GroundTruth& t) { return vector_out(t.identity); },
          [](GroundTruth& t, py::handle v) { t.identity = vector_in(v, "identity"); })
      .def_property(
          "expression", [](const GroundTruth& t) { return vector_out(t.expression); },
          [](GroundTruth& t, py::handle v) { t.expression = vector_in(v, "expression"); })
      .def_property_readonly("occluders",
                             [](const GroundTruth& t) {
                               py::list out;
                               for (const Occluder& o : t.occluders)
                                 out.append(py::make_tuple(o.rect.x, o.rect.y, o.rect.width, o.rect.height, o.texture));
                               return out;
                             },
                             "[(x, y, width, height, texture)]")
      .def_readwrite("model", &GroundTruth::model);
  def_visibility<kNumFPs>(c, &GroundTruth::fp_visibility, "fp_self_occluded", "fp_externally_occluded", "fp_visible");
  def_visibility<kNumNFPs>(c, &GroundTruth::nfp_visibility, "nfp_self_occluded", "nfp_externally_occluded",
                           "nfp_visible");
}

PySample make_sample(py::handle image, py::handle fp_maps, py::handle nfp_maps, const std::string& id,
                     py::handle face_box, py::handle fp_map_to_image, py::handle nfp_map_to_image,
                     py::handle roi, std::optional<GroundTruth> truth) {
  PySample s;
  s.sample.id = nul_free("id", id);
  set_image(s, image);
  const std::optional<cv::Rect2f> box = box_in(face_box, "face_box");
  set_maps(s, &Sample::fp_maps, &PySample::fp_base, fp_maps, "fp_maps", kNumFPs,
           transform_in(fp_map_to_image, "fp_map_to_image"), box);
  set_maps(s, &Sample::nfp_maps, &PySample::nfp_base, nfp_maps, "nfp_maps", kNumNFPs,
           transform_in(nfp_map_to_image, "nfp_map_to_image"), box);
  if (const auto r = box_in(roi, "roi")) {
    s.sample.roi = *r;
  } else if (box) {
    s.sample.roi = *box;
  } else if (!s.sample.image.empty()) {
    s.sample.roi = cv::Rect2f(0, 0, static_cast<float>(s.sample.image.cols), static_cast<float>(s.sample.image.rows));
  } else {
    throw py::value_error("roi: give roi, face_box or image (the face ROI sets omega, the step of a move)");
  }
  if (truth) validate(*truth);  // the reader's checks (a reflection, a NaN)
  s.sample.truth = std::move(truth);
  return s;
}

void def_maps_property(py::class_<PySample>& c, const char* name, const char* transform_name,
                       std::optional<ConfidenceMaps> Sample::*member, py::object PySample::*base, int count) {
  c.def_property(
      name, [member, base](PySample& s) { return maps_out(s.sample.*member, s.*base); },
      [member, base, name, count](PySample& s, py::handle v) {
        set_maps(s, member, base, v, name, count, std::nullopt, std::nullopt);
      });
  c.def_property(
      transform_name, [member, name](PySample& s) { return matrix_out(maps_of(s, member, name).map_to_image); },
      [member, name, transform_name](PySample& s, py::handle v) {
        maps_of(s, member, name);
        ConfidenceMaps& maps = *(s.sample.*member);
        const Transform old = maps.map_to_image;
        maps.map_to_image = matrix_in(v, transform_name, 2, 3);
        try {
          maps.validate(transform_name, maps.count());
        } catch (...) {
          maps.map_to_image = old;
          throw;
        }
      },
      "2 x 3: map pixel (u, v) is at T @ (u, v, 1) in the image");
}

void bind_sample_class(py::module_& m) {
  py::class_<PySample> c(m, "Sample", "One face image with its confidence maps, ROI and (when known) truth");
  c.def(py::init(&make_sample), "image"_a = py::none(), "fp_maps"_a = py::none(), "nfp_maps"_a = py::none(),
        py::kw_only(), "id"_a = "sample", "face_box"_a = py::none(), "fp_map_to_image"_a = py::none(),
        "nfp_map_to_image"_a = py::none(), "roi"_a = py::none(), "truth"_a = py::none())
      .def_property(
          "id", [](const PySample& s) { return s.sample.id; },
          [](PySample& s, const std::string& id) { s.sample.id = nul_free("id", id); })
      .def_property(
          "image",
          [](const PySample& s) -> py::object {
            const cv::Mat& i = s.sample.image;
            if (i.empty()) return py::none();
            return view(py::dtype::of<uint8_t>(), {i.rows, i.cols, 3}, i.data, s.image_base ? s.image_base : mat_owner(i));
          },
          &set_image, "H x W x 3 uint8, RGB (None: not decoded)");
  def_maps_property(c, "fp_maps", "fp_map_to_image", &Sample::fp_maps, &PySample::fp_base, kNumFPs);
  def_maps_property(c, "nfp_maps", "nfp_map_to_image", &Sample::nfp_maps, &PySample::nfp_base, kNumNFPs);
  c.def_property(
       "roi", [](const PySample& s) { return box_out(s.sample.roi); },
       [](PySample& s, py::handle v) { s.sample.roi = *box_in(v, "roi"); },
       "the face ROI (x, y, width, height): the box of the true landmarks")
      .def_property_readonly("omega", [](const PySample& s) { return s.sample.omega(); })
      .def_property(
          "fp_feature",
          [](const PySample& s) -> py::object {
            if (s.sample.fp_feature.size() == 0) return py::none();
            return vector_out(s.sample.fp_feature);
          },
          [](PySample& s, py::handle v) {
            s.sample.fp_feature = v.is_none() ? Eigen::VectorXf() : vector_in(v, "fp_feature");
          })
      .def_property(
          "truth", [](const PySample& s) { return s.sample.truth; },
          [](PySample& s, std::optional<GroundTruth> t) {
            if (t) validate(*t);
            s.sample.truth = std::move(t);
          })
      .def_property(
          "provenance", [](const PySample& s) { return s.sample.provenance; },
          [](PySample& s, const std::string& p) { s.sample.provenance = p; }, "JSON text")
      .def("__repr__", [](const PySample& s) {
        std::ostringstream o;
        o << "Sample('" << s.sample.id << "', image " << s.sample.image.cols << "x" << s.sample.image.rows
          << ", maps " << (s.sample.fp_maps ? "yes" : "no") << ", truth " << (s.sample.truth ? "yes" : "no") << ")";
        return o.str();
      });
}

}  // namespace

const ConfidenceMaps& fp_maps_of(const PySample& s) {
  return maps_of(s, &Sample::fp_maps, "fp_maps");
}

void bind_sample(py::module_& m) {
  bind_truth(m);
  bind_sample_class(m);
  m.def(
      "read_sample",
      [](const std::string& path, bool decode_image) {
        const ImagePixels pixels = decode_image ? ImagePixels::Decoded : ImagePixels::Skipped;
        return PySample{read_sample(nul_free("path", path), pixels), {}, {}, {}};
      },
      "path"_a, "decode_image"_a = true, "Reads a sample's ID.json (and the files it names)");
  m.def(
      "write_sample",
      [](const std::string& folder, const PySample& s) {
        check_sample_destination("folder", nul_free("folder", folder), s.sample.id);
        return write_sample(folder, s.sample);
      },
      "folder"_a, "sample"_a,
      "Writes the sample into an existing folder (empty, or a dataset: it replaces no file that is not "
      "the sample's own); returns its JSON's path");
  m.def(
      "list_dataset", [](const std::string& folder) { return list_dataset(nul_free("folder", folder)); },
      "folder"_a, "The entries of a dataset folder, sorted");
}

}  // namespace shr::python
