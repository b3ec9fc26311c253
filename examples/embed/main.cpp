// Loads the thesis's model-reference gimbal (Appendix B, sine command), runs
// it with K1 = 30 as Fig. 4.24 does, and prints the largest tracking error
// |THCOM - TH| over the PRINT points, from the results in memory. The thesis
// gives 0.02417 rad.
//
// Run from the project root: build-embed/embed_gimbal
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "intgrl/intgrl.h"

int main() {
  const char* listing = "examples/thesis/appendix_b_sine.csmp";
  intgrl::LoadResult loaded = intgrl::LoadFile(listing);
  if (!loaded) {
    std::fputs(intgrl::RenderAll(loaded.diagnostics).c_str(), stderr);
    return 65;
  }
  intgrl::RunOptions options;
  options.set["K1"] = 30.0;
  intgrl::ResultsRecorder results;
  intgrl::RunOutcome outcome = loaded.model->Run(options, results);
  if (outcome.status != intgrl::RunStatus::Ok) {
    std::fputs(intgrl::RenderAll(outcome.diagnostics).c_str(), stderr);
    return 70;
  }
  const intgrl::RunResult& run = results.runs().front();
  const std::vector<double>* thcom = run.column("THCOM");
  const std::vector<double>* th = run.column("TH");
  if (thcom == nullptr || th == nullptr) return 70;
  double max_error = 0.0;
  for (std::size_t k = 0; k < run.time.size(); ++k) {
    if (run.print_points[k]) max_error = std::max(max_error, std::fabs((*thcom)[k] - (*th)[k]));
  }
  std::printf("%s with K1 = 30: max |THCOM - TH| = %.5f rad over %zu PRINT points (thesis: 0.02417)\n",
              listing, max_error, static_cast<std::size_t>(std::count(run.print_points.begin(),
                                                                      run.print_points.end(), true)));
  return 0;
}
