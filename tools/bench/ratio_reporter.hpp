// A console reporter that also prints, per argument, each benchmark's time as a ratio
// to a baseline benchmark run in the same process (noisy shared machines make absolute
// numbers unreliable; ratios taken minutes apart are worse).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace pneuma::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  /// `pairs`: (benchmark family, baseline family), e.g. ("BM_GraphChain", "BM_HandChain").
  explicit RatioReporter(std::vector<std::pair<std::string, std::string>> pairs) : pairs_(std::move(pairs)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      const std::string name = r.benchmark_name();
      const auto slash = name.find('/');
      const std::string family = name.substr(0, slash);
      const std::string arg = slash == std::string::npos ? "" : name.substr(slash);
      times_[family][arg] = r.GetAdjustedRealTime();
      auto it = r.counters.find("blocks");
      if (it != r.counters.end()) blocks_[family + arg] = it->second.value;
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nratios (same process):\n");
    for (const auto& [fam, base] : pairs_)
      for (const auto& [arg, t] : times_[fam]) {
        auto b = times_[base].find(arg);
        if (b == times_[base].end()) continue;
        const double n = blocks_.count(fam + arg) ? blocks_[fam + arg] : 1.0;
        std::printf("  %-28s %-8s %9.2f ns/tick vs %9.2f ns/tick: ratio %5.2fx", fam.c_str(), arg.c_str(), t, b->second,
                    t / b->second);
        if (n > 1) std::printf("  (%.2f ns/block, overhead %.2f ns/block)", t / n, (t - b->second) / n);
        std::printf("\n");
      }
  }

 private:
  std::vector<std::pair<std::string, std::string>> pairs_;
  std::map<std::string, std::map<std::string, double>> times_;
  std::map<std::string, double> blocks_;
};

}  // namespace pneuma::bench
