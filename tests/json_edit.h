// For the JSON format tests: what a reader says about a file its writer wrote, once edited.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.h"

namespace shr::test {

// Applies `edit` to the JSON document in `file`, returns the message `read(file)` throws
// ("(no error)" when it reads), and puts the file back as it was.
inline std::string error_after_edit(const std::filesystem::path& file,
                                    const std::function<void(nlohmann::json&)>& edit,
                                    const std::function<void(const std::string&)>& read) {
  std::ifstream in(file);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json doc = nlohmann::json::parse(original);
  edit(doc);
  write_text(file, doc.dump());
  const std::string error = error_message([&] { read(file.string()); });
  write_text(file, original);
  return error;
}

}  // namespace shr::test
