// Beyond the paper, an option measured beside its pose-only fit: once the refinement has
// chosen its hypothesis, the model's identity is fitted (shape_fitting.h; the expression held, see
// below) to the FPs judged visible at their detections and to the SPs at their refined positions, so
// that an FP judged occluded is replaced by the projection of a personalised shape rather
// than the mean shape's. No NFPs take part: their maps are read along sampling lines only.
#pragma once

#include <optional>

#include "shr/model/shape_fitting.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"

namespace shr {

// Identity only, the expression held at the model's mean: fitted to a face's FPs alone, the
// expression explains the visible points and moves the hidden ones (measured on an ICT face
// of a known identity with exact FPs, nose and mouth hidden: their error 11.6 px with
// λ_id = λ_exp = 30, against 9.0 px for the mean shape; 8.4 px with identity alone at λ_id =
// 10; registered_shape_test.cpp). Few points carry little shape: expect small gains.
ShapeFitSettings registered_shape_settings();

// The shape fitted to `trace`'s best hypothesis; nullopt when fewer than 4 points take part.
std::optional<RegisteredShape> fit_registered_shape(const RegistrationModel& model,
                                                    const Trace& trace,
                                                    const ShapeFitSettings& settings = registered_shape_settings());

// Where FP-net+SHR puts the FPs judged occluded: the fitted shape's FPs when there is one,
// else the best hypothesis's projection of the model's (2 x 19).
Eigen::Matrix2Xf registered_fps(const RegistrationModel& model, const Trace& trace);

}  // namespace shr
