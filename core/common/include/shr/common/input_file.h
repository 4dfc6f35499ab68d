// Opening a file a user names, before any reader trusts it: a FIFO must not block the reader
// in open() (it is opened non-blocking, then looked at), a device such as /dev/zero must not
// be read for gigabytes until std::bad_alloc, and a regular file larger than its kind's cap
// (limits.h) is refused before it is read. Each refusal is one line naming the file. A
// symbolic link to a regular file is read as that file.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace shr {

// Throws std::runtime_error "PATH: not a regular file (a FIFO)" (a folder, a character
// device, ...) or "PATH: 4.3 GiB, more than the 64 MiB a JSON file may hold" (`kind`: "a JSON
// file"). Returns false when the file cannot be opened at all (missing, not permitted), which
// each reader reports in its own words. For readers that hand the path on to a library.
bool check_input_file(const std::string& path, size_t max_bytes, std::string_view kind);

// The file's bytes, after the same checks; nullopt when it cannot be opened.
std::optional<std::string> read_input_file(const std::string& path, size_t max_bytes,
                                           std::string_view kind);

}  // namespace shr
