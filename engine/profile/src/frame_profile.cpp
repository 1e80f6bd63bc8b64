#include "komorebi/profile/frame_profile.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace kmr::profile {

void FrameProfile::add_frame(const std::map<std::string, double>& pass_gpu_ms, double cpu_ms) {
    double total = 0;
    for (const auto& [name, ms] : pass_gpu_ms) {
        pass_ms_[name].push_back(ms);
        total += ms;
    }
    total_gpu_ms_.push_back(total);
    cpu_ms_.push_back(cpu_ms);
    ++frames_;
}

void FrameProfile::add_frame_passes(const std::vector<std::pair<std::string, double>>& ordered, double cpu_ms) {
    std::map<std::string, double> grouped;
    for (const auto& [name, ms] : ordered)
        grouped[name.substr(0, name.find('.'))] += ms;
    add_frame(grouped, cpu_ms);
    traced_.push_back({ordered, cpu_ms});
}

std::string FrameProfile::to_chrome_trace(const std::string& device) const {
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    auto meta = [&](int tid, const char* name) {
        events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", 1}, {"tid", tid}, {"args", {{"name", name}}}});
    };
    events.push_back(
        {{"name", "process_name"}, {"ph", "M"}, {"pid", 1}, {"args", {{"name", "komorebi on " + device}}}});
    meta(1, "CPU frame");
    meta(2, "GPU passes");
    double start_us = 0;
    for (size_t f = 0; f < traced_.size(); ++f) {
        const TracedFrame& frame = traced_[f];
        events.push_back({{"name", "frame " + std::to_string(f)},
                          {"ph", "X"},
                          {"pid", 1},
                          {"tid", 1},
                          {"ts", start_us},
                          {"dur", frame.cpu_ms * 1e3}});
        double gpu_us = start_us;
        for (const auto& [name, ms] : frame.passes) {
            events.push_back({{"name", name},
                              {"cat", name.substr(0, name.find('.'))},
                              {"ph", "X"},
                              {"pid", 1},
                              {"tid", 2},
                              {"ts", gpu_us},
                              {"dur", ms * 1e3}});
            gpu_us += ms * 1e3;
        }
        start_us += std::max(frame.cpu_ms * 1e3, gpu_us - start_us);
    }
    nlohmann::ordered_json trace;
    trace["traceEvents"] = events;
    trace["displayTimeUnit"] = "ms";
    return trace.dump(1) + "\n";
}

void FrameProfile::write_chrome_trace(const std::string& path, const std::string& device) const {
    std::ofstream out(path);
    if (!out || !(out << to_chrome_trace(device))) throw InputError("cannot write the trace '" + path + "'");
}

Stats FrameProfile::pass(const std::string& name) const {
    auto it = pass_ms_.find(name);
    return it == pass_ms_.end() ? Stats{} : summarize(it->second);
}

std::vector<std::string> FrameProfile::pass_names() const {
    std::vector<std::string> names;
    for (const auto& [name, samples] : pass_ms_)
        names.push_back(name);
    return names;
}

std::string FrameProfile::to_json(const std::string& device, const std::string& method) const {
    nlohmann::ordered_json j;
    j["device"] = device;
    j["frames"] = frames_;
    j["method"] = method;
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (const auto& [name, samples] : pass_ms_) {
        Stats s = summarize(samples);
        passes[name] = {{"gpu_ms_median", s.median},
                        {"gpu_ms_min", s.min},
                        {"gpu_ms_p95", s.p95},
                        {"gpu_ms_max", s.max},
                        {"frames", s.count}};
    }
    j["passes"] = passes;
    const Stats total = total_gpu();
    j["total_gpu_ms_median"] = total.median;
    j["total_gpu_ms_p95"] = total.p95;
    const Stats c = cpu();
    j["cpu_ms_median"] = c.median;
    j["cpu_ms_p95"] = c.p95;
    nlohmann::ordered_json draws = nlohmann::ordered_json::object();
    for (const auto& [consumer, counts] : draws_)
        draws[consumer] = {{"instances", counts.first}, {"triangles", counts.second}};
    j["draws"] = draws;
    nlohmann::ordered_json facts = nlohmann::ordered_json::object();
    for (const auto& [key, value] : facts_)
        facts[key] = value;
    j["facts"] = facts;
    nlohmann::ordered_json notes = nlohmann::ordered_json::object();
    for (const auto& [key, text] : notes_)
        notes[key] = text;
    j["notes"] = notes;
    return j.dump(2) + "\n";
}

void FrameProfile::write_json(const std::string& path, const std::string& device, const std::string& method) const {
    std::ofstream out(path);
    if (!out) throw InputError("--profile-out: cannot write '" + path + "'");
    out << to_json(device, method);
    if (!out) throw InputError("--profile-out: writing '" + path + "' failed");
}

} // namespace kmr::profile
