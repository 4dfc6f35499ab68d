#include "shr/common/tool_provenance.h"

#include "shr/common/version.h"

namespace shr {

nlohmann::json tool_provenance() {
  return {{"name", kToolName}, {"version", shr_version()}, {"commit", shr_commit()}};
}

nlohmann::json with_tool_provenance(nlohmann::json provenance) {
  if (provenance.is_null()) provenance = nlohmann::json::object();
  if (!provenance.is_object()) provenance = {{"note", provenance}};
  provenance["tool"] = tool_provenance();
  return provenance;
}

}  // namespace shr
