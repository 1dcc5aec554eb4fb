#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace sot::bench {

/// Console output plus the CPU time per iteration (ns) of every run, by benchmark name.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  CollectingReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& reports) override {
    ConsoleReporter::ReportRuns(reports);
    for (const Run& r : reports) {
      if (r.error_occurred) continue;
      const double ns =
          r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) * 1e9;
      if (r.run_type == Run::RT_Iteration) {
        runs_[r.run_name.function_name].push_back(ns);
      } else if (r.aggregate_name == "median") {
        medians_[r.run_name.function_name] = ns;
      }
    }
  }
  /// Median over repetitions (also with --benchmark_report_aggregates_only); negative when the
  /// benchmark did not run.
  double median(const std::string& name) const {
    if (auto m = medians_.find(name); m != medians_.end()) return m->second;
    auto it = runs_.find(name);
    if (it == runs_.end()) return -1.0;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

 private:
  std::map<std::string, std::vector<double>> runs_;
  std::map<std::string, double> medians_;
};

}  // namespace sot::bench
