#include "frame_stats.hpp"

#include "komorebi/harness/headless_renderer.hpp"

#include <algorithm>

namespace kmr::walkthrough {

namespace {

double median(std::vector<float> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (double(v[n / 2 - 1]) + v[n / 2]);
}

void push(std::deque<float>& d, double value, size_t window) {
    d.push_back(float(value));
    while (d.size() > window)
        d.pop_front();
}

} // namespace

void FrameStats::add(const graph::FrameTimings& timings, double cpu_ms) {
    push(cpu_, cpu_ms, window_);
    pending_cpu_ms_ = cpu_ms;
    if (timings.frame == 0 || timings.frame == last_frame_) return;
    last_frame_ = timings.frame;
    std::map<std::string, double> groups;
    double total = 0.0;
    for (const graph::PassTiming& t : timings.passes) {
        groups[profile_category(t.name)] += t.gpu_ms;
        total += t.gpu_ms;
    }
    for (const auto& [name, ms] : groups)
        push(passes_[name], ms, window_);
    push(gpu_, total, window_);
    // The CPU time of the newest frame stands in for that frame's: both are per-frame costs.
    profile_.add_frame(groups, pending_cpu_ms_);
}

std::vector<std::pair<std::string, double>> FrameStats::pass_medians() const {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [name, samples] : passes_)
        out.emplace_back(name, median({samples.begin(), samples.end()}));
    return out;
}

double FrameStats::gpu_median() const {
    return median({gpu_.begin(), gpu_.end()});
}
double FrameStats::cpu_median() const {
    return median({cpu_.begin(), cpu_.end()});
}

} // namespace kmr::walkthrough
