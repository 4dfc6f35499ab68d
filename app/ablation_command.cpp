// shr ablation DATASET... --arm "NAME: OPTIONS" ...: the same faces registered with several
// configurations (arms), each given as `shr register` options, and one table of what each
// changes: the 19 FPs' NME, the occluded FPs' NME and the failures of FP-net and FP-net+SHR,
// and NRME where the truth has a pose, by occlusion level. The maps are made once a face.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "batch_errors.h"
#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "readme_section.h"
#include "registration_options.h"
#include "shr/common/parallel.h"
#include "shr/evaluation/results.h"
#include "shr/evaluation/summary.h"

namespace shr::app {

namespace {

struct Arm {
  std::string name;
  RegistrationOptions options;
};

// "NAME: --option value ..." (the options of shr register that set up a registration).
Arm parse_arm(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0)
    throw CLI::ValidationError("--arm", "'" + text + "' is not NAME: OPTIONS");
  Arm arm{text.substr(0, colon), {}};
  CLI::App parser("arm " + arm.name);
  add_registration_options(parser, arm.options);
  try {
    parser.parse(text.substr(colon + 1), false);
  } catch (const CLI::ParseError& e) {
    throw CLI::ValidationError("--arm", "'" + arm.name + "': " + e.what());
  }
  return arm;
}

// NME / occluded FPs' NME / failures of the faces found, and where the face detector missed
// some, the failures over all the level's faces (a face not found being one).
std::string cell(const LandmarkSummary& s, int found, int not_found) {
  char occluded[16] = "–", text[96];
  if (!found) {
    std::snprintf(text, sizeof text, "– (all faces: %.1f %%)", 100 * failures_over_all_faces(0, 0, not_found));
    return text;
  }
  if (s.occluded_nme) std::snprintf(occluded, sizeof occluded, "%.4f", *s.occluded_nme);
  std::snprintf(text, sizeof text, "%.4f / %s / %.1f %%", s.nme, occluded, 100 * s.failures);
  std::string c = text;
  if (not_found) {
    std::snprintf(text, sizeof text, " (all faces: %.1f %%)", 100 * failures_over_all_faces(s.failures, found, not_found));
    c += text;
  }
  return c;
}

std::string nrme_cell(const Summary& s) {
  if (!s.nrme_best) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.4f / %.4f / %.4f", *s.nrme_fp_all, *s.nrme_fp_vis, *s.nrme_best);
  return text;
}

using ByLevel = std::map<int, std::vector<Evaluation>>;  // occlusion in whole percent
using Summaries = std::map<int, Summary>;                 // the same levels

// Appends printf-formatted text.
template <class... Args>
void append(std::string& text, const char* format, Args... args) {
  char line[512];
  std::snprintf(line, sizeof line, format, args...);
  text += line;
}

// The Markdown tables. Row 0 of the landmark table is FP-net's, the same in every arm: the
// first arm's. `not_found`: the faces of each level the face detector did not find.
std::string tables(const std::vector<Arm>& arms, const std::vector<Summaries>& results,
                   std::map<int, int> not_found, int oracle_crops) {
  const Summaries& first = results.front();
  std::string md = "| 19 FPs: NME / occluded FPs' NME / failures |";
  for (const auto& [level, s] : first) {
    if (not_found[level]) append(md, " %d %% (%d of %d faces found) |", level, s.faces, s.faces + not_found[level]);
    else append(md, " %d %% (%d faces) |", level, s.faces);
  }
  md += "\n|---|";
  for (size_t i = 0; i < first.size(); ++i) md += "---|";
  md += oracle_crops ? "\n| FP-net (ORACLE: " + std::to_string(oracle_crops) + " faces cropped around their true landmarks) |"
                     : "\n| FP-net |";
  for (const auto& [level, s] : first) md += " " + cell(s.fp_net, s.faces, not_found[level]) + " |";
  for (size_t a = 0; a < arms.size(); ++a) {
    md += "\n| FP-net+SHR, " + arms[a].name + " |";
    for (const auto& [level, s] : results[a]) md += " " + cell(s.shr, s.faces, not_found[level]) + " |";
  }
  md += "\n";
  if (std::none_of(first.begin(), first.end(), [](const auto& level) { return level.second.nrme_best.has_value(); }))
    return md;
  md += "\n| NRME: FP(All) / FP(Vis) / +SHR |";
  for (const auto& [level, s] : first) append(md, " %d %% |", level);
  md += "\n|---|";
  for (size_t i = 0; i < first.size(); ++i) md += "---|";
  for (size_t a = 0; a < arms.size(); ++a) {
    md += "\n| " + arms[a].name + " |";
    for (const auto& [level, s] : results[a]) md += " " + nrme_cell(s) + " |";
  }
  return md + "\n";
}

void print_fallbacks(const std::vector<Arm>& arms, const std::vector<Summaries>& results) {
  std::printf("\nfallbacks to FP(All) (fewer than 4 FPs judged visible, or degenerate ones), per arm:");
  for (size_t a = 0; a < arms.size(); ++a) {
    int n = 0;
    for (const auto& [level, s] : results[a]) n += s.fallbacks;
    std::printf(" %s %d;", arms[a].name.c_str(), n);
  }
  std::printf("\n");
}

}  // namespace

void add_ablation_command(CLI::App& cli) {
  struct Options {
    std::vector<std::string> inputs, arms;
    DetectorOptions detectors;
    SplitOptions split;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    ReadmeSection readme;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "ablation",
      "Register the same faces with several configurations (arms) and print one Markdown table "
      "of each arm's effect by occlusion level: the 19 FPs' NME, the occluded FPs' NME and the "
      "failures (NME > 0.04) of FP-net and of FP-net+SHR, and NRME where the truth has a pose");
  c->add_option("DATASET", o->inputs, "Dataset folders (entries without maps get the networks')")
      ->required();
  c->add_option("--arm", o->arms,
                "NAME: OPTIONS, OPTIONS being shr register's registration options (--visibility, "
                "--policy, --policy-file, --lambda, --model, --generic, ...); repeat for each arm")
      ->required();
  add_detector_options(*c, o->detectors);
  add_split_options(*c, o->split);
  add_readme_section_options(*c, o->readme);
  c->add_option("--threads", o->threads, "Faces registered at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  c->callback([o] {
    std::vector<Arm> arms;
    for (const std::string& a : o->arms) arms.push_back(parse_arm(a));
    std::vector<RegistrationSetup> setups;
    for (const Arm& a : arms) setups.push_back(a.options.setup());
    DetectorContext detectors(o->detectors);
    const std::vector<std::string> entries = entries_in_split(o->inputs, o->split);
    std::vector<ByLevel> results(arms.size());
    std::map<int, int> not_found;  // by level
    int oracle_crops = 0;          // faces whose maps were made around their true landmarks
    std::mutex mutex;
    BatchErrors errors;
    Progress progress("ablation", static_cast<int>(entries.size()));
    parallel_for(static_cast<int>(entries.size()), o->threads, [&](int i) {
      errors.attempt(entries[i], [&] {
        Sample s;
        try {
          s = detectors.read(entries[i]);
        } catch (const NoFaceFound& e) {
          if (!e.occlusion) throw;
          const std::lock_guard<std::mutex> lock(mutex);
          ++not_found[occlusion_percent(*e.occlusion)];
          return;
        }
        std::vector<Evaluation> e;
        for (size_t a = 0; a < arms.size(); ++a) {
          const RegistrationModel model = setups[a].model_for(s);
          e.push_back(evaluate(s, model, setups[a].register_sample(s, model, arms[a].options.policy())));
        }
        const std::lock_guard<std::mutex> lock(mutex);
        oracle_crops += box_from(s) == "truth";
        for (size_t a = 0; a < arms.size(); ++a)
          results[a][occlusion_percent(e[a].occlusion)].push_back(std::move(e[a]));
      });
      progress.advance();
    });
    progress.finish();
    if (results.front().empty() && not_found.empty()) throw std::runtime_error("no face could be registered");
    std::vector<Summaries> summaries(arms.size());
    for (size_t a = 0; a < arms.size(); ++a) {
      for (const auto& [level, e] : results[a]) summaries[a][level] = summarise(e);
      for (const auto& [level, n] : not_found) summaries[a].try_emplace(level);  // levels of misses only
    }
    int missed = 0;
    for (const auto& [level, n] : not_found) missed += n;
    if (missed) std::printf("\n%d of %zu faces not found by the face detector (%s)\n", missed, entries.size(),
                            o->detectors.face_detector.c_str());
    const std::string md = tables(arms, summaries, not_found, oracle_crops);
    std::printf("\n%s", md.c_str());
    print_fallbacks(arms, summaries);
    if (o->readme.asked()) rewrite_readme_section(o->readme, md);
    if (errors.count()) throw std::runtime_error(std::to_string(errors.count()) + " faces could not be registered");
  });
}

}  // namespace shr::app
