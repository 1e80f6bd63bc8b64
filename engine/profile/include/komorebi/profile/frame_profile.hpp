#pragma once
// Per-pass GPU times and per-frame CPU/GPU times collected over a run, written as the
// profile JSON that komorebi-render's --profile-out promises:
// {"device": "...", "frames": N, "method": "...",
//  "passes": {"NAME": {"gpu_ms_median": X, "gpu_ms_min": Y, ...}}, "total_gpu_ms_median": Z}

#include <map>
#include <string>
#include <vector>

#include "komorebi/profile/stats.hpp"

namespace kmr::profile {

class FrameProfile {
public:
    /// Records one frame: GPU milliseconds per pass (passes that did not run are absent)
    /// and the frame's CPU time.
    void add_frame(const std::map<std::string, double>& pass_gpu_ms, double cpu_ms);

    size_t frames() const { return frames_; }
    /// Stats of one pass over the frames it ran in.
    Stats pass(const std::string& name) const;
    /// Names of every pass seen, in name order.
    std::vector<std::string> pass_names() const;
    /// Stats of the per-frame sum of pass GPU times.
    Stats total_gpu() const { return summarize(total_gpu_ms_); }
    Stats cpu() const { return summarize(cpu_ms_); }

    /// The profile as JSON text (keys above plus min/p95/max per pass and CPU stats).
    std::string to_json(const std::string& device, const std::string& method) const;
    /// Writes to_json() to `path`; throws kmr::InputError if the file cannot be written.
    void write_json(const std::string& path, const std::string& device, const std::string& method) const;

private:
    size_t frames_ = 0;
    std::map<std::string, std::vector<double>> pass_ms_;
    std::vector<double> total_gpu_ms_;
    std::vector<double> cpu_ms_;
};

} // namespace kmr::profile
