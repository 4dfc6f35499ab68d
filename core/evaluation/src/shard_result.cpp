#include "shr/evaluation/shard_result.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "shr/common/fnv1a.h"
#include "shr/common/limits.h"
#include "shr/common/json_file.h"
#include "result_row_json.h"

namespace shr {

namespace {

using json = nlohmann::ordered_json;  // keys in the order written, as results.h's files

constexpr const char* kFormat = "shr-shard";
constexpr int kVersion = 1;

// Numbers as the floats they are (float to double is exact and reads back to the same float):
// the merged CSV, JSON and tables must be one run's, to the last digit.
json optional_json(const std::optional<float>& v) { return v ? json(*v) : json(nullptr); }

json vector_json(const Eigen::VectorXf& v) { return std::vector<float>(v.data(), v.data() + v.size()); }

json landmarks_json(const LandmarkErrors& l) {
  json shr = json::array();
  for (const Eigen::VectorXf& e : l.shr) shr.push_back(vector_json(e));
  return {{"fp_net", vector_json(l.fp_net)},
          {"dlib", vector_json(l.dlib)},
          {"dlib_on_detector", vector_json(l.dlib_on_detector)},
          {"shr", shr},
          {"occluded", l.occluded},
          {"box_from", l.box_from},
          {"crop_from_truth", l.crop_from_truth},
          {"dlib_missed", l.dlib_missed}};
}

json figures_json(const SampleFigures& f) {
  json visibility = nullptr;
  if (f.visibility) {
    visibility = json::array();
    for (const OcclusionDecisions& d : *f.visibility)
      visibility.push_back({d.true_positive, d.false_positive, d.false_negative, d.true_negative});
  }
  json error = json::array(), rows = json::array();
  for (const std::optional<float>& e : f.error) error.push_back(optional_json(e));
  for (const ResultRow& r : f.results) rows.push_back(result_row_json(r, RowNumbers::Exact));
  return {{"occlusion", f.occlusion},
          {"score", f.score},
          {"error", error},
          {"fallback", f.fallback},
          {"visibility", visibility},
          {"landmarks", f.landmarks ? landmarks_json(*f.landmarks) : json(nullptr)},
          {"rows", rows}};
}

bool is_null(const JsonValue& v) { return v.raw().is_null(); }

// The ranges of a run's figures: a value outside them (an NME of -5, an occlusion of 7) comes
// from no run, and would pass into the merged tables unnoticed.
float non_negative(const JsonValue& v) {
  const float x = v.real();
  if (x < 0) v.fail("is " + v.raw().dump() + "; it must be 0 or more");
  return x;
}

float fraction(const JsonValue& v) {
  const float x = v.real();
  if (x < 0 || x > 1) v.fail("is " + v.raw().dump() + "; it must be 0 to 1");
  return x;
}

std::optional<float> optional_real(const JsonValue& v) { return is_null(v) ? std::nullopt : std::optional(v.real()); }

std::optional<float> optional_non_negative(const JsonValue& v) {
  return is_null(v) ? std::nullopt : std::optional(non_negative(v));
}

std::optional<int> optional_integer(const JsonValue& v, int lo, int hi) {
  return is_null(v) ? std::nullopt : std::optional(v.integer(lo, hi));
}

// 19 FPs' errors, each 0 or more.
Eigen::VectorXf fp_errors(const JsonValue& v) {
  const Eigen::VectorXf e = v.vector(kNumFPs);
  for (int k = 0; k < kNumFPs; ++k)
    if (e[k] < 0) non_negative(v.elements()[static_cast<size_t>(k)]);
  return e;
}

ResultRow parse_row(const JsonValue& v) {
  ResultRow r;
  r.id = v.at("id").text(), r.occlusion = fraction(v.at("occlusion")), r.method = v.at("method").text();
  r.s = optional_real(v.at("s")), r.s1 = optional_real(v.at("s1"));
  r.s2 = optional_real(v.at("s2")), r.s3 = optional_real(v.at("s3"));
  r.nrme = optional_non_negative(v.at("nrme")), r.nme = optional_non_negative(v.at("nme"));
  r.occluded_nme = optional_non_negative(v.at("occluded_nme"));
  r.occluded_fps = v.at("occluded_fps").integer(0, kNumFPs);
  if (!is_null(v.at("failure"))) r.failure = v.at("failure").boolean();
  r.yaw = optional_real(v.at("yaw")), r.pitch = optional_real(v.at("pitch")), r.roll = optional_real(v.at("roll"));
  r.visibility_errors = optional_integer(v.at("visibility_errors"), 0, kNumFPs);
  r.time_ms = optional_non_negative(v.at("time_ms"));
  r.fallback = v.at("fallback").boolean();
  return r;
}

LandmarkErrors parse_landmarks(const JsonValue& v, size_t policies) {
  LandmarkErrors l;
  l.fp_net = fp_errors(v.at("fp_net"));
  const JsonValue dlib = v.at("dlib");
  if (!dlib.elements().empty()) l.dlib = fp_errors(dlib);
  const JsonValue on_detector = v.at("dlib_on_detector");
  if (!on_detector.elements().empty()) l.dlib_on_detector = fp_errors(on_detector);
  for (const JsonValue& e : v.at("shr").elements(static_cast<int>(policies))) l.shr.push_back(fp_errors(e));
  l.occluded = v.at("occluded").booleans<kNumFPs>();
  l.box_from = v.at("box_from").text();
  l.crop_from_truth = v.at("crop_from_truth").boolean();
  l.dlib_missed = v.at("dlib_missed").boolean();
  if (l.dlib_missed && l.dlib.size()) v.at("dlib").fail("has dlib's errors of a face dlib's detector missed");
  return l;
}

// One FP's decision of a sample: one of the four counts is 1.
OcclusionDecisions parse_decision(const JsonValue& v) {
  const std::vector<JsonValue> counts = v.elements(4);
  int n[4];
  for (int i = 0; i < 4; ++i) n[i] = counts[static_cast<size_t>(i)].integer(0, 1);
  if (n[0] + n[1] + n[2] + n[3] != 1) v.fail("is not one decision (one count 1, the others 0)");
  return {n[0], n[1], n[2], n[3]};
}

// The methods of a registered sample's rows (results.h's result_rows for each policy, the
// baselines with the first; dlib's row where it ran), sorted.
std::vector<std::string> row_methods(const std::vector<std::string>& policies, const std::optional<LandmarkErrors>& l) {
  std::vector<std::string> methods{kFpAllMethod, kFpVisMethod};
  for (const std::string& p : policies) methods.push_back(shr_method(p));
  if (l) {
    methods.push_back(kFpNetMethod);
    for (const std::string& p : policies) methods.push_back(fp_net_shr_method(p));
    if (l->dlib.size()) methods.push_back(kDlibMethod);  // none where its detector missed
    if (l->dlib_on_detector.size()) methods.push_back(kDlibOnDetectorMethod);
  }
  std::sort(methods.begin(), methods.end());
  return methods;
}

std::string joined(const std::vector<std::string>& texts) {
  std::string out;
  for (const std::string& t : texts) out += (out.empty() ? "" : ", ") + t;
  return out;
}

// A sample's rows: one per method of the run, each of one id, and that id in `shard`.
std::vector<ResultRow> parse_rows(const JsonValue& v, const std::vector<std::string>& methods, const Shard& shard) {
  const std::vector<JsonValue> elements = v.elements_at_most(limits::kMaxArrayElements);
  if (elements.size() != methods.size())
    v.fail("has " + std::to_string(elements.size()) + " rows, not one per method of the run (" + joined(methods) + ")");
  std::vector<ResultRow> rows;
  std::vector<std::string> seen;
  for (const JsonValue& e : elements) {
    rows.push_back(parse_row(e));
    const ResultRow& r = rows.back();
    if (!std::binary_search(methods.begin(), methods.end(), r.method))
      e.at("method").fail("is '" + r.method + "', not a method of the run (" + joined(methods) + ")");
    if (std::find(seen.begin(), seen.end(), r.method) != seen.end()) e.at("method").fail("is '" + r.method + "' again");
    seen.push_back(r.method);
    if (r.id != rows.front().id) e.at("id").fail("is '" + r.id + "', not the sample's '" + rows.front().id + "'");
  }
  if (!in_shard(rows.front().id, shard))
    elements.front().at("id").fail("is '" + rows.front().id + "', a sample of another shard than " + shard_text(shard) +
                                   " (shard.h: by its id's FNV-1a)");
  return rows;
}

SampleFigures parse_figures(const JsonValue& v, const std::vector<std::string>& policies, const Shard& shard) {
  SampleFigures f;
  const int columns = static_cast<int>(2 + policies.size());  // FP(All), FP(Vis), +SHR each
  f.occlusion = fraction(v.at("occlusion"));
  const std::vector<float> score = v.at("score").reals(columns);
  f.score.assign(score.begin(), score.end());
  for (const JsonValue& e : v.at("error").elements(columns))
    f.error.push_back(optional_non_negative(e));
  f.fallback = v.at("fallback").boolean();
  if (const JsonValue visibility = v.at("visibility"); !is_null(visibility)) {
    auto& per_fp = f.visibility.emplace();
    const std::vector<JsonValue> fps = visibility.elements(kNumFPs);
    for (int k = 0; k < kNumFPs; ++k) per_fp[k] = parse_decision(fps[k]);
  }
  if (const JsonValue landmarks = v.at("landmarks"); !is_null(landmarks))
    f.landmarks = parse_landmarks(landmarks, policies.size());
  f.results = parse_rows(v.at("rows"), row_methods(policies, f.landmarks), shard);
  return f;
}

Shard parse_shard_field(const JsonValue& v) {
  try {
    return parse_shard(v.text());
  } catch (const std::invalid_argument& e) {
    v.fail(std::string("is ") + e.what());
  }
}

// What differs between two shards' metadata, the command each ran aside; "" when nothing.
std::string metadata_difference(const Metadata& a, const Metadata& b) {
  std::map<std::string, std::string> theirs;
  for (const auto& [key, value] : b) theirs[key] = value;
  for (const auto& [key, value] : a) {
    if (key == "command") continue;
    const auto found = theirs.find(key);
    if (found == theirs.end()) return "has no '" + key + "'";
    if (found->second != value) return "'" + key + "' is '" + found->second + "', not '" + value + "'";
    theirs.erase(found);
  }
  theirs.erase("command");
  return theirs.empty() ? "" : "has '" + theirs.begin()->first + "', which the first has not";
}

// Throws naming `file` and what in it is not what the first shard (`first`, from `first_file`) says.
void check_same_run(const ShardResult& s, const std::string& file, const ShardResult& first,
                    const std::string& first_file) {
  const auto differs = [&](const std::string& what) {
    throw std::runtime_error(file + ": not a shard of the run of " + first_file + ": " + what);
  };
  if (s.shard.count != first.shard.count)
    differs("shard " + shard_text(s.shard) + ", of " + std::to_string(first.shard.count) + " shards there");
  if (const std::string d = metadata_difference(first.metadata, s.metadata); !d.empty()) differs("its setting " + d);
  if (s.policies != first.policies) differs("other policies");
  if (s.crop != first.crop) differs("crop '" + s.crop + "', not '" + first.crop + "'");
  if (s.entries != first.entries || s.listing_hash != first.listing_hash)
    differs("another listing of the dataset (" + std::to_string(s.entries) + " entries, hash " +
            s.listing_hash + "; there " + std::to_string(first.entries) + ", " + first.listing_hash + ")");
}

// dlib ran on every face of a run or on none (the tables take its column from the first face).
void check_dlib_everywhere_or_nowhere(const std::vector<ShardSample>& samples, const std::vector<int>& file_of_entry,
                                      const std::vector<std::string>& files) {
  const ShardSample* first = nullptr;
  for (const ShardSample& s : samples) {
    if (!s.figures || !s.figures->landmarks) continue;
    if (!first) first = &s;
    const bool dlib = s.figures->landmarks->dlib_ran();
    if (dlib == first->figures->landmarks->dlib_ran()) continue;
    const auto has = [](bool d) { return d ? " has dlib's errors" : " has no dlib errors"; };
    throw std::runtime_error(files[file_of_entry[s.entry]] + ": entry " + std::to_string(s.entry) + has(dlib) +
                             ", entry " + std::to_string(first->entry) + " (" + files[file_of_entry[first->entry]] +
                             ")" + has(!dlib) + ": not one run's faces");
  }
}

// A document's fields; throws naming the file and the field.
ShardResult parse_root(const JsonValue& root) {
  check_format(root, kFormat, kVersion);
  ShardResult r;
  r.shard = parse_shard_field(root.at("shard"));
  for (const JsonValue& pair : root.at("metadata").elements_at_most(limits::kMaxArrayElements)) {
    const std::vector<JsonValue> key_value = pair.elements(2);
    r.metadata.emplace_back(key_value[0].text(), key_value[1].text());
  }
  for (const JsonValue& p : root.at("policies").elements_at_most(limits::kMaxArrayElements)) r.policies.push_back(p.text());
  if (r.policies.empty()) root.at("policies").fail("is empty (a run has at least one policy)");
  r.crop = root.at("crop").text();
  const JsonValue listing = root.at("listing");
  r.entries = listing.at("entries").integer(0, std::numeric_limits<int>::max());
  r.listing_hash = listing.at("hash").text();
  const JsonValue samples = root.at("samples");
  for (const JsonValue& s : samples.elements_at_most(limits::kMaxArrayElements)) {
    if (r.entries == 0) samples.fail("lists samples of a listing of no entries");
    ShardSample sample;
    sample.entry = s.at("entry").integer(0, r.entries - 1);
    if (s.has("figures")) sample.figures = parse_figures(s.at("figures"), r.policies, r.shard);
    else if (s.has("not_found")) sample.not_found = fraction(s.at("not_found"));
    else sample.error = s.at("error").text();
    r.samples.push_back(std::move(sample));
  }
  return r;
}

}  // namespace

std::vector<ResultRow> sample_rows(const std::vector<ShardSample>& samples) {
  std::vector<ResultRow> rows;
  for (const ShardSample& s : samples)
    if (s.figures) rows.insert(rows.end(), s.figures->results.begin(), s.figures->results.end());
  return rows;
}

std::string listing_hash(const std::vector<std::string>& entries) {
  uint64_t h = kFnv1aOffsetBasis;
  for (const std::string& e : entries) h = fnv1a(std::filesystem::path(e).filename().string() + "\n", h);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string shard_result_json(const ShardResult& r) {
  json meta = json::array(), samples = json::array();
  for (const auto& [key, value] : r.metadata) meta.push_back({key, value});
  for (const ShardSample& s : r.samples) {
    if (s.figures) samples.push_back({{"entry", s.entry}, {"figures", figures_json(*s.figures)}});
    else if (s.not_found) samples.push_back({{"entry", s.entry}, {"not_found", *s.not_found}});
    else samples.push_back({{"entry", s.entry}, {"error", s.error}});
  }
  return json{{"format", kFormat},
              {"version", kVersion},
              {"shard", shard_text(r.shard)},
              {"metadata", meta},
              {"policies", r.policies},
              {"crop", r.crop},
              {"listing", {{"entries", r.entries}, {"hash", r.listing_hash}}},
              {"samples", samples}}
      .dump(1);
}

ShardResult parse_shard_result(const std::string& text, const std::string& file) {
  return parse_root(parse_json(text, file).root());
}

ShardResult read_shard_result(const std::string& file) {
  return parse_root(read_json_file(file, "the shard result").root());
}

MergedShards merge_shards(const std::vector<ShardResult>& shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw std::invalid_argument("no shards to merge");
  const ShardResult& first = shards.front();
  std::vector<int> file_of_shard(static_cast<size_t>(first.shard.count), -1);
  std::vector<const ShardSample*> by_entry(static_cast<size_t>(first.entries), nullptr);
  std::vector<int> file_of_entry(static_cast<size_t>(first.entries), -1);
  for (size_t i = 0; i < shards.size(); ++i) {
    const ShardResult& s = shards[i];
    check_same_run(s, files[i], first, files[0]);
    int& seen = file_of_shard[static_cast<size_t>(s.shard.index)];
    if (seen >= 0) throw std::runtime_error(files[i] + ": shard " + shard_text(s.shard) + " again (" + files[seen] + " is it too)");
    seen = static_cast<int>(i);
    for (const ShardSample& sample : s.samples) {
      int& holder = file_of_entry[static_cast<size_t>(sample.entry)];
      if (holder >= 0)
        throw std::runtime_error(files[i] + ": entry " + std::to_string(sample.entry) + " of the listing is in " +
                                 files[holder] + " too");
      holder = static_cast<int>(i), by_entry[static_cast<size_t>(sample.entry)] = &sample;
    }
  }
  for (int k = 0; k < first.shard.count; ++k)
    if (file_of_shard[k] < 0)
      throw std::runtime_error("shard " + shard_text({k, first.shard.count}) + " is missing (" +
                               std::to_string(shards.size()) + " of the " + std::to_string(first.shard.count) +
                               " shards of " + files[0] + "'s run given)");
  MergedShards merged{first.metadata, first.policies, first.crop, {}};
  for (size_t e = 0; e < by_entry.size(); ++e) {
    if (!by_entry[e])
      throw std::runtime_error("entry " + std::to_string(e) + " of the listing is in none of the shards (" +
                               files[0] + "'s run)");
    merged.samples.push_back(*by_entry[e]);
  }
  check_dlib_everywhere_or_nowhere(merged.samples, file_of_entry, files);
  return merged;
}

}  // namespace shr
