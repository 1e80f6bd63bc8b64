#pragma once
// Order statistics for timing samples. The machines are shared and noisy, so reports use
// medians and spreads, never single runs.

#include <cstddef>
#include <vector>

namespace kmr::profile {

/// Summary of a set of samples (milliseconds, usually). All zero for an empty set.
struct Stats {
    size_t count = 0;
    double min = 0, median = 0, p95 = 0, max = 0, mean = 0;
};

/// Median of an even count is the mean of the two middle samples; p95 uses the
/// nearest-rank definition.
Stats summarize(std::vector<double> samples);

} // namespace kmr::profile
