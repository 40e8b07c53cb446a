#pragma once

#include <cstddef>
#include <vector>

namespace mba {

// Durations of one kind (a decision's reaction to a scan), in milliseconds,
// and their order statistics, as the benchmarks and summary.json report them.
class LatencyRecord {
 public:
  void add(double milliseconds) { samples_.push_back(milliseconds); }
  [[nodiscard]] std::size_t count() const { return samples_.size(); }
  // The q-quantile (0.5: the median, 0.99: the 99th percentile), nearest
  // rank; 0 without samples.
  [[nodiscard]] double quantile(double q) const;
  [[nodiscard]] double max() const { return quantile(1.0); }

 private:
  std::vector<double> samples_;
};

}  // namespace mba
