// labelme's annotation file: one JSON document per image, beside it or naming it,
//   {"version": "5.4.1", "flags": {}, "shapes": [{"label": "chin", "points": [[x, y]],
//     "group_id": null, "description": "", "shape_type": "point", "flags": {"occluded": false}},
//     ...], "imagePath": "NAME.jpg", "imageData": null, "imageHeight": H, "imageWidth": W}
// in labelme's coordinates (origin at the image's corner; landmark_annotations.h). One point
// shape per landmark; labelme has no occlusion of its own, so a shape's flag "occluded" (a
// label flag, which labelme shows as a check box with --labelflags) carries it.
#pragma once

#include <string>

#include "shr/data/landmark_annotations.h"

namespace shr {

// The labelme version the files say they are of (their format since 4.0).
inline constexpr char kLabelmeVersion[] = "5.4.1";

// The document of `annotation`, its imagePath `image_path` (relative to the file's folder, as
// labelme resolves it).
std::string labelme_json(const ImageAnnotation& annotation, const std::string& image_path);

// The annotation of a labelme document (ImageAnnotation::image: imagePath's file name),
// checked (check_annotation); `file` names it in errors. Strict: no JSON, a missing or
// mistyped field, a shape that is not a "point" of one point, an "occluded" flag that is not
// true or false, and what check_annotation refuses throw std::runtime_error
// "FILE: field 'shapes[3].points' problem".
ImageAnnotation parse_labelme_json(const std::string& text, const std::string& file);
// The same from a file (read_annotation_file's cap).
ImageAnnotation read_labelme_json(const std::string& path);

}  // namespace shr
