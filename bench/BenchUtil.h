#pragma once
// Shared by the benchmarks: a console reporter that also remembers each benchmark's time, so main
// can print ratios against the peer measured in the same run.
#include <map>
#include <string>

#include <benchmark/benchmark.h>

namespace oe::bench {

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")
        seconds[r.benchmark_name()] = r.GetAdjustedRealTime() * 1e-9 *
                                      (r.time_unit == benchmark::kMillisecond ? 1e6 : r.time_unit == benchmark::kMicrosecond ? 1e3 : 1.0);
    ConsoleReporter::ReportRuns(runs);
  }
  // Seconds per iteration of the first benchmark whose name starts with prefix; 0 if none.
  double find(const std::string& prefix) const {
    for (auto& [name, s] : seconds)
      if (name.rfind(prefix, 0) == 0) return s;
    return 0.0;
  }
  std::map<std::string, double> seconds;
};

}  // namespace oe::bench
