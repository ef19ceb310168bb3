#pragma once

// Speed is stated as a ratio against a named baseline measured in the same run (absolute times drift on
// shared machines). A benchmark `BM_<Subject>_Baseline_<Name>` is the baseline of `BM_<Subject>`; after the
// usual table this reporter prints, for every such pair, how many times faster the subject ran.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace vsnav::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Colours only on a terminal, as Google Benchmark's own main does.
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) != 0 ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (!run.error_occurred && run.run_type == Run::RT_Iteration) {
        real_time_[run.benchmark_name()] = run.GetAdjustedRealTime();
      }
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    const std::string marker = "_Baseline_";
    for (const auto& [name, baseline_time] : real_time_) {
      const auto at = name.find(marker);
      if (at == std::string::npos) {
        continue;
      }
      const std::string subject = name.substr(0, at);
      const auto found = real_time_.find(subject);
      if (found == real_time_.end() || found->second <= 0.0) {
        continue;
      }
      std::printf("ratio %s: %.2fx faster than %s (baseline %.4g, subject %.4g, same units)\n", subject.c_str(),
                  baseline_time / found->second, name.substr(at + marker.size()).c_str(), baseline_time, found->second);
    }
  }

 private:
  std::map<std::string, double> real_time_;
};

/// main() of a benchmark executable that prints the ratios after the table.
inline int run_benchmarks_with_ratios(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace vsnav::bench
