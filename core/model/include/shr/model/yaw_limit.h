// How far a face model can turn before its inside shows. A back-less face (the default
// MediaPipe mesh, a BFM face) turned past its rim shows the inside of its far side, which
// the software renderer lights like skin (both sides lit): a hollow mask, which no photo
// shows. The limit is measured on the model's mean shape, so it holds for any model or mesh.
#pragma once

#include "shr/model/face_model.h"

namespace shr {

struct YawLimitSettings {
  float step = 5.0f;             // degrees between the yaws tried
  float max = 90.0f;             // the paper's range: no model is tried past it
  float inside_fraction = 0.01f;  // of the seen surface that may be its inside (nostrils, lips)
  int image = 160;               // side of the measuring render, pixels
};

// The fraction of the mean shape's rendered surface (projected area of its visible
// triangles) seen from behind at this yaw and pitch (roll turns the picture only): ~0 for a
// frontal face, large for a mask turned past its rim. The outside is what a frontal view shows.
float inside_fraction(const FaceModel& model, float yaw_deg, float pitch_deg = 0,
                      int image = YawLimitSettings{}.image);

// The largest multiple of settings.step up to settings.max at which the model, turned either
// way and tipped by up to pitch_max either way, shows no more than settings.inside_fraction
// of inside, at that yaw and every smaller one.
float yaw_limit(const FaceModel& model, float pitch_max, const YawLimitSettings& settings = {});

}  // namespace shr
