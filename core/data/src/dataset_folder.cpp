#include "shr/data/dataset_folder.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "shr/common/atomic_file.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/data/output_lock.h"
#include "shr/data/sample_io.h"

namespace shr {

namespace fs = std::filesystem;

namespace {

// The id an entry's image or maps file belongs to ("000003" for 000003.nfp.npy); empty for
// any other file.
std::string owner_id(const std::string& name) {
  for (const char* suffix : {".fp.npy", ".nfp.npy", ".png", ".jpg"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return name.substr(0, name.size() - s.size());
  }
  return "";
}

nlohmann::json parsed(const std::string& json_path) {
  try {
    if (const auto text = read_input_file(json_path, limits::kMaxJsonFileBytes, "a JSON file"))
      return nlohmann::json::parse(*text, nullptr, false);
  } catch (const std::runtime_error&) {  // not a regular file, or too large: not a document
  }
  return nlohmann::json::value_t::discarded;
}

}  // namespace

std::vector<std::string> sample_entries(const std::string& dir) {
  try {
    const std::vector<std::string> entries = list_dataset(dir);
    return fs::path(entries.front()).extension() == ".json" ? entries : std::vector<std::string>{};
  } catch (const std::runtime_error&) {
    return {};  // no entries
  }
}

std::vector<std::string> entry_files(const std::string& json_path) {
  std::vector<std::string> files{json_path};
  const nlohmann::json doc = parsed(json_path);
  if (!doc.is_object()) return files;
  const fs::path dir = fs::path(json_path).parent_path();
  const auto add = [&](const nlohmann::json& v) {
    if (!v.is_object() || !v.contains("file") || !v["file"].is_string()) return;
    const fs::path name = v["file"].get<std::string>();
    if (name.has_filename() && name == name.filename() && name != "." && name != "..")
      files.push_back((dir / name).string());  // only files in the folder itself
  };
  if (doc.contains("image")) add(doc["image"]);
  if (doc.contains("maps") && doc["maps"].is_object())
    for (const auto& [key, maps] : doc["maps"].items()) add(maps);
  return files;
}

std::vector<std::string> torn_write_leftovers(const std::string& dir) {
  const std::vector<std::string> entries = sample_entries(dir);
  std::set<std::string> named;
  for (const std::string& e : entries)
    for (const std::string& f : entry_files(e)) named.insert(fs::path(f).filename().string());
  const bool sample_format = !entries.empty() || fs::exists(fs::path(dir) / "dataset.json");
  std::vector<std::string> leftovers;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    const std::string id = owner_id(name);
    // Maps files are the sample format's alone: an orphan even where no entry is left.
    const bool maps = e.path().extension() == ".npy";
    const bool orphan = (sample_format || maps) && !id.empty() && !named.count(name) &&
                        !fs::exists(fs::path(dir) / (id + ".json")) &&
                        !fs::exists(fs::path(dir) / (id + ".pts"));
    if (is_temporary_file_name(name) || orphan) leftovers.push_back(e.path().string());
  }
  std::sort(leftovers.begin(), leftovers.end());
  return leftovers;
}

int remove_entries_except(const std::string& dir, const std::set<std::string>& kept) {
  std::set<std::string> kept_names;  // by name: "out/" and "out" name one folder
  for (const std::string& k : kept) kept_names.insert(fs::path(k).filename().string());
  int removed = 0;
  for (const std::string& entry : sample_entries(dir)) {
    if (kept_names.count(fs::path(entry).filename().string()) || !parsed(entry).is_object())
      continue;  // kept, or not JSON: not ours to judge
    for (const std::string& f : entry_files(entry)) fs::remove(f);  // the JSON first
    ++removed;
  }
  return removed;
}

namespace {

// Files being written (another job's, of a sharded run) and runs' lock files (output_lock.h):
// as good as nothing in an output folder.
bool holds_only_runs_files(const std::string& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!is_temporary_file_name(name) && !is_output_lock_name(name)) return false;
  }
  return true;
}

}  // namespace

bool is_fresh_output_folder(const std::string& flag, const std::string& dir) {
  if (!fs::exists(dir)) return true;
  if (!fs::is_directory(dir)) throw std::runtime_error(flag + " " + dir + ": is a file, not a folder");
  return holds_only_runs_files(dir);
}

void check_dataset_output_folder(const std::string& flag, const std::string& dir) {
  if (is_fresh_output_folder(flag, dir)) return;
  if (sample_entries(dir).empty() && !fs::exists(fs::path(dir) / "dataset.json"))
    throw std::runtime_error(flag + " " + dir +
                             ": holds files that are not a dataset in the sample format; choose an empty folder");
}

void check_sample_destination(const std::string& flag, const std::string& dir,
                              const std::string& id) {
  check_dataset_output_folder(flag, dir);
  std::set<std::string> own;  // by name: "out/" and "out" name one folder
  const auto add = [&](const std::string& path) { own.insert(fs::path(path).filename().string()); };
  for (const std::string& entry : sample_entries(dir))
    if (fs::path(entry).filename() == id + ".json")
      for (const std::string& f : entry_files(entry)) add(f);
  for (const char* suffix : {".json", ".png", ".fp.npy", ".nfp.npy"}) {
    const fs::path path = fs::path(dir) / (id + suffix);
    if (fs::exists(path) && !own.count(id + suffix))
      throw std::runtime_error(path.string() + ": is no file of sample " + id +
                               "'s entry; a sample replaces only its own files");
  }
}

}  // namespace shr
