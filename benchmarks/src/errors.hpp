#pragma once
// Error against the ground truth: the Embree reference (reference::ground_visibility) on
// the stage's error rectangle and pixel grid, cached per setting in memory and on disk
// (every method of a setting shares one reference), and the statistics the CSV reports.

#include "komorebi/scene/scene.hpp"
#include "scenes.hpp"

#include <map>
#include <string>
#include <vector>

namespace kmr::bench {

/// Error statistics of a ground map against the reference (same size).
struct ErrorStats {
    double rmse = 0;    ///< sqrt(mean (v - ref)^2)
    double p99_abs = 0; ///< 99th percentile of |v - ref| (nearest rank)
    double bias = 0;    ///< mean (v - ref): a method that darkens or brightens on average
    double max_abs = 0;
};

ErrorStats compare(const std::vector<float>& values, const std::vector<float>& reference);

/// A reference map with its own sampling noise (RMS over the map, from two seeds).
struct ReferenceMap {
    std::vector<float> values;
    double noise = 0;
    double seconds = 0; ///< CPU time it took (0 when read from the cache)
};

class ReferenceCache {
  public:
    /// `dir`: where maps are kept between runs (empty: memory only). `samples`: sun
    /// directions per pixel, rounded to a square.
    ReferenceCache(std::string dir, int samples);

    /// The reference for `key` over `stage`'s error rectangle, `px` x `px`.
    const ReferenceMap& get(const std::string& key, const Stage& stage, const Setting& setting, int px);

  private:
    std::string dir_;
    int samples_;
    std::map<std::string, ReferenceMap> maps_;
};

} // namespace kmr::bench
