// How the user asked to see the scene, in parts: what is drawn, from where, which hypothesis,
// the playback clock, the dataset table, and what the owner of the view is asked or told.
// Changing any of it never changes what core computed.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "shr/ui/compare.h"
#include "shr/evaluation/failure_causes.h"
#include "shr/ui/review_metric.h"
#include "shr/ui/scene.h"

namespace shr::ui {

enum class Command;       // commands.h

// What is drawn and how. Each boolean is a row of the layer table (layers.h).
struct Layers {
  bool panels = true;
  bool help = false;  // the key overlay
  bool image = true;
  bool mesh = true;       // the hypothesis's registered mesh, as a wireframe
  bool shaded = false;    // the hypothesis's mesh shaded, under the wireframe
  bool true_mesh = false;  // the sample's own model at the true pose (where it has one)
  bool face_box = false;   // the face's landmark box (the detector's, or the one given)
  bool landmarks = true;
  bool sps = true;  // the hypothesis's SensiblePoints and the moved one's path
  bool occluders = true;
  bool descriptors = false;     // τ's samples: FP patterns, NFP normal samples
  bool sampling_lines = false;  // Θ1, Θ2 and s3's samples along them
  bool retrieval = false;       // the retrieved reference shapes and their median
  bool residuals = false;       // arrows from the hypothesis's FPs (and the compared one's) to the truth
  bool detections = false;      // FP-net's detected FPs with the visibility decisions
  MapLayer map = MapLayer::None;
  int map_index = 0;
  bool map_blurred = false;  // the blurred maps the score samples, where there are such
  float image_opacity = 1.0f;
  float mesh_opacity = 0.3f;
  float shaded_opacity = 0.6f;
  float map_opacity = 0.85f;
  float marker_size = 9.0f;  // diameter, framebuffer pixels
};

struct Camera {
  float zoom = 1.0f;                              // 1 fits the image in the view
  Eigen::Vector2f pan = Eigen::Vector2f::Zero();  // framebuffer pixels
};

// Which sample and hypothesis are shown, and the landmark looked at. The owner of the sample
// source serves a new sample index or policy.
struct Navigation {
  int sample_index = 0;
  int move = kMoveInitial;  // the hypothesis shown: a reference one (< 0) or a move
  std::optional<WhatIf> what_if;  // replaces the shown move's hypothesis; a move clears it
  PolicyKind policy = PolicyKind::Network;  // a change re-registers the sample
  std::optional<LandmarkRef> inspect;  // the landmark whose samples the panel lists
  std::optional<LandmarkRef> hover;    // the landmark under the cursor (the window only)
  std::optional<cv::Rect2f> drawing_box;  // the face box being drawn (Shift+drag; the window only)
};

// Stepping through the moves by itself (the window only).
struct Playback {
  bool playing = false;
  float speed = 30.0f;  // moves per second
  double clock = 0;     // seconds of play not yet turned into moves
};

// The dataset table.
struct ReviewSettings {
  bool table = false;
  ReviewMetric metric = ReviewMetric::NmeShr;  // what a failure is judged by (review_metric.h)
  float threshold = kFailureNme;
  std::optional<FailureCause> cause;  // only the rows with this cause tag (not saved)
};

// One-frame requests from the panels and keys, served (and cleared) by the view's owner.
struct Requests {
  bool reload = false;
  std::optional<cv::Rect2f> face_box;  // a landmark box drawn by hand for the sample shown
  std::optional<Command> review;  // a review command for the review's owner
  std::optional<Command> correction;  // a correction command for the corrections' owner
};

// Shown in the panel; the viewer goes on.
struct Messages {
  std::string error;   // the last thing that failed
  std::string status;  // the last thing done that has no picture (a saved session)
};

struct ViewState {
  Layers layers;
  Comparison compare;
  Camera camera;
  Navigation nav;
  Playback playback;
  ReviewSettings review;
  Requests requests;
  Messages messages;
};

// The area of the framebuffer the image is drawn in: what the panels leave free.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // framebuffer pixels, y down
};

inline constexpr int kPanelWidth = 340;

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height);

// Image pixel -> framebuffer pixel (homogeneous 2D): the image fitted into the viewport,
// centred, then zoomed about the viewport centre and panned.
Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height);

}  // namespace shr::ui
