#include "output_folder.h"

#include <filesystem>
#include <set>

#include "command_line.h"
#include "shr/common/json_file.h"
#include "shr/data/dataset_folder.h"

namespace shr::app {

namespace fs = std::filesystem;

namespace {

std::string option_name(const CLI::Option& o) {
  if (!o.get_lnames().empty()) return "--" + o.get_lnames().front();
  if (!o.get_snames().empty()) return "-" + o.get_snames().front();
  return o.get_name(true);
}

std::string values_text(const nlohmann::json& values) {
  if (!values.is_array() || values.empty()) return "not given";
  std::string text;
  for (const nlohmann::json& v : values) text += (text.empty() ? "" : " ") + v.get<std::string>();
  return text;
}

// "--context 1.3 here, 1.2 there; --level ..." for the options in which two records differ.
std::string differences(const nlohmann::json& mine, const nlohmann::json& theirs) {
  std::set<std::string> names;
  for (const auto& [name, v] : mine.items()) names.insert(name);
  for (const auto& [name, v] : theirs.items()) names.insert(name);
  std::string text;
  for (const std::string& name : names) {
    const nlohmann::json a = mine.value(name, nlohmann::json::array());
    const nlohmann::json b = theirs.value(name, nlohmann::json::array());
    if (a == b) continue;
    text += (text.empty() ? "" : "; ") + name + " " + values_text(a) + " here, " + values_text(b) +
            " there";
  }
  return text;
}

}  // namespace

nlohmann::json recorded_options(const CLI::App& command) {
  static const std::set<std::string> kNotRecorded = {"--help", "--out", "--shard", "--threads",
                                                     "--overwrite"};
  nlohmann::json options = nlohmann::json::object();
  for (const CLI::Option* o : command.get_options()) {
    const std::string name = option_name(*o);
    if (name.empty() || kNotRecorded.count(name)) continue;
    nlohmann::json values = nlohmann::json::array();
    if (o->count() > 0) {
      for (const std::string& v : o->results()) values.push_back(v);
    } else if (!o->get_default_str().empty()) {
      values.push_back(o->get_default_str());
    }
    options[name] = values;
  }
  return options;
}

std::unique_ptr<OutputLock> lock_output_folder(const std::string& flag, const std::string& dir,
                                               const CLI::App& command, bool replacing) {
  const nlohmann::json options = recorded_options(command);
  auto lock = std::make_unique<OutputLock>(flag, dir, options.dump(), command_line());
  const fs::path document = fs::path(dir) / "dataset.json";
  if (replacing || !fs::exists(document)) return lock;
  const JsonDocument doc = read_json_file(document.string(), "a dataset's description");
  const nlohmann::json& recorded = doc.root().raw();
  const std::string made_by = recorded.value("generator", std::string("another command"));
  if (recorded.contains("options")) {
    if (recorded["options"] == options) return lock;
    throw std::runtime_error(flag + " " + dir + ": holds the samples of another run of " + made_by +
                             " (" + differences(options, recorded["options"]) +
                             "); choose another folder, or remove that one");
  }
  if (sample_entries(dir).empty()) return lock;
  throw std::runtime_error(
      flag + " " + dir + ": holds the samples of another run of " + made_by +
      " (its dataset.json records no options); choose another folder, or remove that one");
}

void remove_if_nothing_written(const std::string& dir) {
  if (!sample_entries(dir).empty()) return;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (is_output_lock_name(e.path().filename().string())) return;  // another job of the run writes
  std::error_code ignored;
  fs::remove(fs::path(dir) / "dataset.json", ignored);
  fs::remove(dir, ignored);  // only when empty
}

}  // namespace shr::app
