#include "shr/model/software_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shr {

Eigen::Matrix3Xf camera_normals(const Eigen::Matrix3Xf& camera, const Eigen::Matrix3Xi& tris) {
  Eigen::Matrix3Xf normals = Eigen::Matrix3Xf::Zero(3, camera.cols());
  for (Eigen::Index t = 0; t < tris.cols(); ++t) {
    const Eigen::Vector3f a = camera.col(tris(0, t)), b = camera.col(tris(1, t)),
                          c = camera.col(tris(2, t));
    const Eigen::Vector3f n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) normals.col(tris(k, t)) += n;
  }
  normals.colwise().normalize();
  return normals;
}

namespace {

void fill_background(cv::Mat& image, const RenderOptions& o) {
  for (int y = 0; y < image.rows; ++y) {
    const float a = image.rows > 1 ? static_cast<float>(y) / (image.rows - 1) : 0.0f;
    cv::Vec3b c;
    for (int k = 0; k < 3; ++k) {
      c[k] = cv::saturate_cast<uchar>((1 - a) * o.background_top[k] + a * o.background_bottom[k]);
    }
    image.row(y).setTo(c);
  }
}

}  // namespace

bool RenderedFace::visible(const Eigen::Vector2f& p, float d, float tolerance) const {
  const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
  if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) return false;
  return d >= depth.at<float>(y, x) - tolerance;
}

RenderedFace render_face(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles,
                         const std::optional<Eigen::Matrix3Xf>& color, const WeakPerspective& pose,
                         const RenderOptions& options) {
  RenderedFace out;
  out.image.create(options.size, CV_8UC3);
  out.depth.create(options.size, CV_32F);
  out.depth.setTo(-std::numeric_limits<float>::infinity());
  if (options.background.empty()) {
    fill_background(out.image, options);
  } else if (options.background.size() == options.size && options.background.type() == CV_8UC3) {
    options.background.copyTo(out.image);
  } else {
    throw std::invalid_argument("render background must be an RGB image of the render size");
  }

  const Eigen::Matrix2Xf xy = pose.project(vertices);
  const Eigen::RowVectorXf z = pose.depth(vertices);
  const Eigen::Matrix3Xf normals = camera_normals(pose.rotation * vertices, triangles);
  const Eigen::Vector3f light = options.light.normalized();
  // Per-vertex shaded colour in [0, 1]: ambient plus two-sided Lambert.
  Eigen::Matrix3Xf shade(3, vertices.cols());
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) {
    const float lambert = std::abs(normals.col(i).dot(light));
    const Eigen::Vector3f albedo = color ? Eigen::Vector3f(color->col(i)) : options.albedo;
    shade.col(i) = (albedo * (options.ambient + (1 - options.ambient) * lambert)).cwiseMin(1.0f);
  }

  const int w = options.size.width, h = options.size.height;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    const int i0 = triangles(0, t), i1 = triangles(1, t), i2 = triangles(2, t);
    const Eigen::Vector2f a = xy.col(i0), b = xy.col(i1), c = xy.col(i2);
    const float area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-8f || !std::isfinite(area)) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2f p(static_cast<float>(x), static_cast<float>(y));
        // Barycentric weights of p; pixel centres inside (or on) the triangle are drawn.
        const float w0 = ((b - p).x() * (c - p).y() - (b - p).y() * (c - p).x()) / area;
        const float w1 = ((c - p).x() * (a - p).y() - (c - p).y() * (a - p).x()) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const float d = w0 * z[i0] + w1 * z[i1] + w2 * z[i2];
        float& zbuf = out.depth.at<float>(y, x);
        if (d <= zbuf) continue;
        zbuf = d;
        const Eigen::Vector3f rgb = w0 * shade.col(i0) + w1 * shade.col(i1) + w2 * shade.col(i2);
        out.image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(255 * rgb.x()),
                                                  cv::saturate_cast<uchar>(255 * rgb.y()),
                                                  cv::saturate_cast<uchar>(255 * rgb.z()));
      }
    }
  }
  return out;
}

}  // namespace shr
