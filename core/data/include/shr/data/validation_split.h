// The train / validation split of a dataset by photo, as shr train-detector makes it and the
// commands that read its data choose from it (--split).
#pragma once

#include <string>

namespace shr {

// Whether a sample belongs to the validation split: a stable hash of its photo (its id up to
// the last '_', so the faces of one photo stay together) below `fraction`.
bool in_validation_split(const std::string& sample_id, float fraction);

}  // namespace shr
