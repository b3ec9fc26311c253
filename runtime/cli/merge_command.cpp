// `intgrl merge --out ALL.csv SHARD.csv...`: the shards' rows in RUN order.
#include <iostream>

#include "runtime/cli/exit_codes.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/sweep/merge.h"

namespace intgrl::cli {
namespace {

// RUN numbers run from 1 without gaps in a whole sweep: a gap is a shard
// not given, or one that has not finished.
void ReportGaps(const sweep::ResultsFile& merged) {
  if (merged.rows.empty()) return;
  long long last = merged.rows.rbegin()->first;
  long long missing = last - static_cast<long long>(merged.rows.size());
  if (missing <= 0) return;
  long long first_missing = 1;
  while (merged.rows.count(first_missing) != 0) ++first_missing;
  std::cerr << "intgrl merge: warning: " << missing << " RUN numbers below " << last
            << " have no row (the first is RUN " << first_missing
            << "): a shard is missing or has not finished\n";
}

class MergeCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand(
        "merge", "merge the results files of a sweep's shards (--shard K/N) into one, in RUN order");
    cmd->add_option("--out", out_, "the merged results file")->required();
    cmd->add_option("files", files_, "the shards' results files")->required();
    return cmd;
  }
  int Execute() override {
    sweep::ResultsFile merged;
    std::string error;
    if (!sweep::MergeResults(files_, merged, error)) {
      std::cerr << "intgrl merge: " << error << "\n";
      return error.rfind("cannot read", 0) == 0 ? kExitNoInput : kExitDataError;
    }
    if (!sweep::WriteResults(out_, merged, error)) {
      std::cerr << "intgrl merge: " << error << "\n";
      return kExitIoError;
    }
    ReportGaps(merged);
    std::cerr << "intgrl merge: " << merged.rows.size() << " rows from " << files_.size() << " files in " << out_
              << "\n";
    return kExitOk;
  }

 private:
  std::string out_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<Command> MakeMergeCommand() { return std::make_unique<MergeCommand>(); }

}  // namespace intgrl::cli
