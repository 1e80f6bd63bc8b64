#pragma once
// Per-pass GPU times and per-frame CPU/GPU times collected over a run, written as the
// profile JSON that komorebi-render's --profile-out promises:
// {"device": "...", "frames": N, "method": "...",
//  "passes": {"NAME": {"gpu_ms_median": X, "gpu_ms_min": Y, ...}}, "total_gpu_ms_median": Z,
//  "draws": {"CONSUMER": {"instances": I, "triangles": T}}, "facts": {"KEY": V}}

#include "komorebi/profile/stats.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kmr::profile {

class FrameProfile {
  public:
    /// Records one frame: GPU milliseconds per pass (passes that did not run are absent)
    /// and the frame's CPU time.
    void add_frame(const std::map<std::string, double>& pass_gpu_ms, double cpu_ms);
    /// Records one frame from its passes in execution order ("kernel.sat_rows", ...):
    /// grouped by the name before the first '.' for the stats, kept whole for the trace.
    void add_frame_passes(const std::vector<std::pair<std::string, double>>& ordered_pass_gpu_ms, double cpu_ms);

    size_t frames() const { return frames_; }
    /// Stats of one pass over the frames it ran in.
    Stats pass(const std::string& name) const;
    /// Names of every pass seen, in name order.
    std::vector<std::string> pass_names() const;
    /// Stats of the per-frame sum of pass GPU times.
    Stats total_gpu() const { return summarize(total_gpu_ms_); }
    Stats cpu() const { return summarize(cpu_ms_); }

    /// What a consumer of the casters (a cascade level's sun pass, the view's passes) drew
    /// in the last frame, after culling.
    void set_draws(const std::string& consumer, uint64_t instances, uint64_t triangles) {
        draws_[consumer] = {instances, triangles};
    }
    /// A number about the run written beside the times (start-up seconds, device memory).
    void set_fact(const std::string& key, double value) { facts_[key] = value; }
    /// A word about the run written beside the times (what a cascade level ran).
    void set_note(const std::string& key, const std::string& text) { notes_[key] = text; }

    /// The profile as JSON text (keys above plus min/p95/max per pass and CPU stats).
    std::string to_json(const std::string& device, const std::string& method) const;
    /// Writes to_json() to `path`; throws kmr::InputError if the file cannot be written.
    void write_json(const std::string& path, const std::string& device, const std::string& method) const;

    /// Chrome trace-event JSON (opens in Perfetto and chrome://tracing): one "frame" event
    /// per frame on the CPU track at its measured length, and the frame's passes on the GPU
    /// track, back to back from the frame's start with their measured durations (the gaps
    /// between passes are not measured). Frames recorded with add_frame_passes only.
    std::string to_chrome_trace(const std::string& device) const;
    void write_chrome_trace(const std::string& path, const std::string& device) const;

  private:
    size_t frames_ = 0;
    std::map<std::string, std::vector<double>> pass_ms_;
    std::vector<double> total_gpu_ms_;
    std::vector<double> cpu_ms_;
    std::map<std::string, std::pair<uint64_t, uint64_t>> draws_;
    std::map<std::string, double> facts_;
    std::map<std::string, std::string> notes_;
    struct TracedFrame {
        std::vector<std::pair<std::string, double>> passes;
        double cpu_ms = 0;
    };
    std::vector<TracedFrame> traced_;
};

} // namespace kmr::profile
