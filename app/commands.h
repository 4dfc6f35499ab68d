// The subcommands of `shr`, one file each; each adds itself to the command line.
#pragma once

#include <CLI/CLI.hpp>

namespace shr::app {

void add_model_info_command(CLI::App& cli);
void add_ablation_command(CLI::App& cli);
void add_report_command(CLI::App& cli);
void add_synth_command(CLI::App& cli);
void add_dataset_command(CLI::App& cli);
void add_train_visibility_command(CLI::App& cli);
void add_build_reference_command(CLI::App& cli);
void add_register_command(CLI::App& cli);
void add_merge_command(CLI::App& cli);
void add_bench_command(CLI::App& cli);
void add_train_policy_command(CLI::App& cli);
void add_tune_lambda_command(CLI::App& cli);
void add_maps_command(CLI::App& cli);
void add_occlude_command(CLI::App& cli);
void add_reconstruct_command(CLI::App& cli);
void add_train_detector_command(CLI::App& cli);
void add_measure_boxes_command(CLI::App& cli);
void add_annotations_command(CLI::App& cli);
void add_launch_command(CLI::App& cli);

}  // namespace shr::app
