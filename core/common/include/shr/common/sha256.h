// SHA-256 (FIPS 180-4), for checking that a shipped model file is the one its provenance
// names (the face detector's ONNX file against the digest recorded beside it).
#pragma once

#include <string>
#include <string_view>

namespace shr {

// The digest of `bytes` as 64 lowercase hexadecimal digits, as sha256sum prints it.
std::string sha256_hex(std::string_view bytes);

}  // namespace shr
