// Traces as JSON (format "shr-trace", version 1), written next to the sample as ID.trace.json.
#pragma once

#include <string>

#include "shr/registration/trace.h"

namespace shr {

void write_trace(const std::string& path, const Trace& trace);
// Throws std::runtime_error naming the file and what is wrong.
Trace read_trace(const std::string& path);

}  // namespace shr
