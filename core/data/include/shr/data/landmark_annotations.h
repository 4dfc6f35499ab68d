// A sample's landmarks as annotation tools exchange them (cvat_xml.h, labelme_json.h), and
// the tools' edits applied back as corrections (corrections.h).
//
// What is exchanged: the landmarks of the layouts (landmark_layout.h) that corrections edit,
// one named point each: the 19 FPs by their names, then the 19 NFPs that are no FP. The chin
// and the nose tip are both an FP and an NFP, one 300-W point: they are one point here, under
// their FP names, so that an annotator cannot move one without the other (apply_edit moves
// both). A 300-W entry gives the same 38, not its 68 points: a correction keeps the layouts'
// landmarks (corrected_ibug68), so an edit of a point that is no landmark, or of one of the
// four that average into an eye centre, could not come back as it was made.
//
// Coordinates: ImageAnnotation holds ours (origin at the top-left pixel's centre); CVAT and
// labelme put the origin at the image's top-left corner, so the files hold ours + 0.5.
#pragma once

#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/corrections.h"

namespace shr {

struct AnnotatedPoint {
  std::string label;
  Eigen::Vector2f at = Eigen::Vector2f::Zero();  // ours
  bool occluded = false;
  std::string where;  // the element it was read from, for messages ("shapes[3]", "line 12")
};

struct ImageAnnotation {
  std::string image;  // the image's file name (without folders), which the dataset matches
  cv::Size size;
  std::vector<AnnotatedPoint> points;
  std::string where;  // the element it was read from, for messages
};

// The tools' coordinates of ours and back. The files keep 3 decimals.
double tool_coordinate(float ours);
float our_coordinate(double tool);

// A point of a file within this of the truth's is no move: CVAT writes 2 decimals, so a
// landmark round-tripped through it is up to 0.005 px off.
inline constexpr float kUnmovedWithin = 0.01f;

// The text of an annotation tool's file; throws std::runtime_error naming it when it cannot
// be read or passes limits::kMaxAnnotationFileBytes (checked before reading).
std::string read_annotation_file(const std::string& path);

// The 38 labels in the order above.
const std::vector<std::string>& annotation_labels();
// The landmark a label names; nullopt for any other text.
std::optional<LandmarkId> annotated_landmark(const std::string& label);

// Checks what a reader read from `file`: every label one of annotation_labels() and given
// once, none missing, every point on the image (within the pixels, as apply_edit says).
// Throws std::runtime_error "FILE: WHERE: problem".
void check_annotation(const ImageAnnotation& annotation, const std::string& file);

// The annotation of a dataset entry (list_dataset's): its truth's landmarks and occluded
// flags, its image's file name and size. Throws naming the entry when it has no truth.
ImageAnnotation entry_annotation(const std::string& entry);

// The entries of a dataset folder by their image's file name (entry_image).
std::map<std::string, std::string> entries_by_image(const std::string& dir);

// What applying an annotation changed in an entry's truth.
struct AnnotationChanges {
  int moved = 0;           // landmarks moved, each point once
  float largest_move = 0;  // pixels
  float mean_move = 0;     // over the moved ones
  int toggled = 0;         // occluded flags changed
};

// The entry's truth with an annotation read from `file` applied: each point farther than
// kUnmovedWithin from the truth's as a move, each occluded flag that differs as a toggle
// (apply_edit). Writes nothing: save_correction(entry, truth) does, where anything changed.
// Throws std::runtime_error "FILE: WHERE: problem" when the image's size is not the entry's,
// or a point is marked occluded in an entry that keeps no flags (a 300-W .pts).
struct AnnotationCorrection {
  GroundTruth truth;
  AnnotationChanges changes;
  bool changed() const { return changes.moved || changes.toggled; }
};
AnnotationCorrection annotation_correction(const std::string& entry,
                                           const ImageAnnotation& annotation,
                                           const std::string& file);

}  // namespace shr
