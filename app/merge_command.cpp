// shr merge SHARD...: the shards of a dataset run (`shr register --shard I/N --json FILE`)
// as one run: its tables, its CSV and JSON, rows in the dataset's order.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "command_line.h"
#include "commands.h"
#include "dataset_tables.h"
#include "result_files.h"
#include "shr/evaluation/shard_result.h"

namespace shr::app {

namespace {

// The same file by identity (another spelling, a link): writing it would replace a shard.
void check_not_a_shard(const std::string& option, const std::string& out, const std::vector<std::string>& shards) {
  std::error_code error;
  for (const std::string& shard : shards)
    if (!out.empty() && std::filesystem::equivalent(out, shard, error))
      throw std::runtime_error(option + " " + out + ": is the shard " + shard + ", an input of the merge");
}

}  // namespace

void add_merge_command(CLI::App& cli) {
  auto shard_files = std::make_shared<std::vector<std::string>>();
  auto per_fp = std::make_shared<bool>(false);
  auto files = std::make_shared<ResultFiles>();
  CLI::App* c = cli.add_subcommand(
      "merge",
      "Merge the shards of a dataset run (each shr register DATA --shard I/N --json FILE, in any "
      "order) into what one run over the whole dataset gives: the same tables, CSV and JSON "
      "(its command this one's), rows in the dataset's order. Refuses shards of different runs "
      "(another count, setting, policy, crop rule or listing) and a shard missing or given twice");
  c->add_option("SHARD", *shard_files, "Every shard's --json file")->required()->check(CLI::ExistingFile);
  c->add_flag("--per-fp", *per_fp, "Also each FP's precision and recall of 'occluded', by occlusion level");
  add_result_file_options(*c, *files);
  c->callback([shard_files, per_fp, files] {
    check_not_a_shard("--csv", files->csv, *shard_files);
    check_not_a_shard("--json", files->json, *shard_files);
    std::vector<ShardResult> shards;
    for (const std::string& f : *shard_files) shards.push_back(read_shard_result(f));
    MergedShards merged = merge_shards(shards, *shard_files);
    for (auto& [key, value] : merged.metadata)
      if (key == "command") value = command_line();
    for (const ShardSample& s : merged.samples)
      if (!s.figures) std::fprintf(stderr, "error: %s\n", s.error.c_str());
    if (!files->quiet) {
      std::printf("merged %zu shards: %zu samples\n", shards.size(), merged.samples.size());
      if (!merged.samples.empty()) print_dataset_tables(merged.samples, merged.policies, merged.crop, *per_fp);
    }
    write_result_files(*files, sample_rows(merged.samples), merged.metadata);
    check_all_registered(merged.samples);
  });
}

}  // namespace shr::app
