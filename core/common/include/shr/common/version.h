// The tool's version and the commit it was built from, for --version and for the provenance
// of every file the tool writes (so that a result can be traced to the code that made it).
#pragma once

#include <string>

namespace shr {

// The project's version (CMakeLists.txt's project(... VERSION)), e.g. "0.1.0".
const char* shr_version();

// `git describe --always --dirty` of the source tree at build time ("-dirty": uncommitted
// changes), or "unknown" when the source is no git checkout.
const char* shr_commit();

// "shr-studio 0.1.0 (commit 2802fa6)", or "shr-studio 0.1.0" when the commit is unknown.
std::string shr_version_string();

// The tool's name in provenance entries.
inline constexpr const char* kToolName = "shr-studio";

}  // namespace shr
