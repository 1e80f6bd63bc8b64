#pragma once
// Rolling frame statistics for the HUD and the profile: per-pass GPU milliseconds (from
// graph::Executor::timings(), which arrive a few frames late) and CPU frame time, with
// medians over the last `window` frames, and the whole run as a profile::FrameProfile.

#include "komorebi/graph/executor.hpp"
#include "komorebi/profile/frame_profile.hpp"

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace kmr::walkthrough {

class FrameStats {
  public:
    explicit FrameStats(size_t window = 60) : window_(window) {}

    /// Records the CPU time of the frame just submitted, and `timings` if they belong to a
    /// frame not seen yet. Passes are grouped by profile_category ("kernel.sat" -> "kernel").
    void add(const graph::FrameTimings& timings, double cpu_ms);

    /// Median GPU ms per pass group over the window, in name order.
    std::vector<std::pair<std::string, double>> pass_medians() const;
    double gpu_median() const;
    double cpu_median() const;
    /// The window's GPU totals and CPU times, oldest first (for plots).
    std::vector<float> gpu_history() const { return {gpu_.begin(), gpu_.end()}; }
    std::vector<float> cpu_history() const { return {cpu_.begin(), cpu_.end()}; }
    /// Every frame of the run whose GPU timings came back.
    const profile::FrameProfile& profile() const { return profile_; }

  private:
    size_t window_;
    uint64_t last_frame_ = 0;
    double pending_cpu_ms_ = 0.0;
    std::map<std::string, std::deque<float>> passes_;
    std::deque<float> gpu_, cpu_;
    profile::FrameProfile profile_;
};

} // namespace kmr::walkthrough
