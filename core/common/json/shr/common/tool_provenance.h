// The "tool" entry of a provenance: which program, version and commit wrote a file. Every
// writer of a file with a provenance (samples, policy sets, detectors) adds it here, so that
// it is made in one place; readers ignore it, and files written before it read as before.
#pragma once

#include <nlohmann/json.hpp>

namespace shr {

// {"name": "shr-studio", "version": "0.1.0", "commit": "2802fa6"}
nlohmann::json tool_provenance();

// `provenance` with its "tool" entry set to this build's (replacing an older one: the entry
// names what wrote the file). A provenance that is not an object is kept under "note".
nlohmann::json with_tool_provenance(nlohmann::json provenance);

}  // namespace shr
