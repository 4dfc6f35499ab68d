// A short, printable excerpt of text read from a file, for an error message: a file of
// garbage bytes must not put its bytes (or megabytes of them) into the one line a user reads.
#pragma once

#include <cstddef>
#include <string>

namespace shr {

// At most `max` characters of `text`: printable ASCII as it is, any other byte as \xNN, and
// "..." where it was cut.
std::string excerpt(const std::string& text, size_t max = 40);

}  // namespace shr
