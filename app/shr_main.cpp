// shr: the SHR Studio command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "command_line.h"
#include "commands.h"
#include "environment.h"
#include "shr/common/version.h"
#include "usage_error.h"

int main(int argc, char** argv) {
  CLI::App cli{
      "SHR Studio command line: face models, synthetic datasets, visibility, policy networks, registration.", "shr"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", shr::shr_version_string(), "The version and the commit it was built from");
  shr::app::add_model_info_command(cli);
  shr::app::add_synth_command(cli);
  shr::app::add_dataset_command(cli);
  shr::app::add_train_visibility_command(cli);
  shr::app::add_build_reference_command(cli);
  shr::app::add_register_command(cli);
  shr::app::add_merge_command(cli);
  shr::app::add_bench_command(cli);
  shr::app::add_train_policy_command(cli);
  shr::app::add_tune_lambda_command(cli);
  shr::app::add_ablation_command(cli);
  shr::app::add_report_command(cli);
  shr::app::add_maps_command(cli);
  shr::app::add_occlude_command(cli);
  shr::app::add_reconstruct_command(cli);
  shr::app::add_train_detector_command(cli);
  shr::app::add_measure_boxes_command(cli);
  shr::app::add_annotations_command(cli);
  shr::app::add_launch_command(cli);
  cli.footer(shr::app::environment_help());
  shr::app::set_command_line(argc, argv);
  if (const std::string unknown = shr::app::unknown_command(cli, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "%s\n", unknown.c_str());
    return shr::app::kUsageErrorStatus;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shr::app::exit_status(cli, e);
  } catch (const std::exception& e) {
    std::fflush(stdout);  // the error after what the command printed before it
    std::fprintf(stderr, "shr: %s\n", e.what());
    return 1;
  }
  return 0;
}
