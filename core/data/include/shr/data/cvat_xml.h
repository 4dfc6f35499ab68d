// CVAT for images 1.1 XML, the annotation file CVAT exports and imports for an image task:
//   <annotations><version>1.1</version><meta>...</meta>
//     <image id="0" name="NAME.jpg" width="W" height="H">
//       <points label="chin" occluded="0" points="x,y" .../> ...
//   </annotations>
// in CVAT's coordinates (origin at the image's corner; landmark_annotations.h).
//
// One <points> shape per landmark, labelled with its name, holding one point: CVAT keeps an
// `occluded` flag per shape, not per point, so one shape per layout (a 38-point shape) would
// lose which landmark is hidden; and a shape of one point cannot come back with its points
// reordered, dropped or added, which CVAT's editing of a many-point shape allows. The <meta>
// lists the 38 labels as points labels, which is what a CVAT task needs to import the file.
#pragma once

#include <string>
#include <vector>

#include "shr/data/landmark_annotations.h"

namespace shr {

// The document of `images`, in their order; throws std::invalid_argument naming an image
// whose name holds a control character (XML 1.0 has no way to write one).
std::string cvat_xml(const std::vector<ImageAnnotation>& images);

// The images of a CVAT for images 1.1 document, each checked (check_annotation); `file` names
// it in errors. Strict: malformed XML, a DOCTYPE declaring entities, another root or version,
// CVAT for video's <track>, a shape other than <points>, a <points> of other than one point,
// a number that is not one, an image given twice, and what check_annotation refuses throw
// std::runtime_error "FILE: ELEMENT (line N): problem".
std::vector<ImageAnnotation> parse_cvat_xml(const std::string& text, const std::string& file);
// The same from a file (read_annotation_file's cap).
std::vector<ImageAnnotation> read_cvat_xml(const std::string& path);

}  // namespace shr
