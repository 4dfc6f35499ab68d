// shr build-reference DATASET --out FILE: the reference database for SP shape retrieval.
#include <cstdio>

#include "commands.h"
#include "dataset_loading.h"
#include "shr/sensible_points.h"

namespace shr::app {

void add_build_reference_command(CLI::App& cli) {
  auto dataset = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* c = cli.add_subcommand(
      "build-reference",
      "Build the reference database for robust shape retrieval (retrieval features and true "
      "FPs of every sample with maps)");
  c->add_option("DATASET", *dataset, "Dataset folder")->required();
  c->add_option("--out", *out, "Database file to write (JSON)")->required();
  c->callback([dataset, out] {
    const ReferenceDatabase db = build_reference_database(load_dataset(*dataset));
    save_reference_database(db, *out);
    std::printf("wrote %d references to %s\n", db.size(), out->c_str());
  });
}

}  // namespace shr::app
