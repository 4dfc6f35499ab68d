// Writing a file so that readers see either the old contents or the new, never a part: the
// contents go to a temporary file beside it, which then replaces it by a rename (atomic on one
// file system). An annotator's correction or a session must not leave half a file behind when
// the disk fills or the writer throws.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace shr {

// Calls `write` on a stream into a temporary file in `path`'s folder, then renames it onto
// `path`. When `write` throws, the stream fails or the rename fails, the temporary file is
// removed and `path` is left as it was; the error is std::runtime_error "PATH: cannot write"
// (with the reason), or what `write` threw.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace shr
