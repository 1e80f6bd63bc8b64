#include "komorebi/profile/frame_profile.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "komorebi/base/error.hpp"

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

Stats FrameProfile::pass(const std::string& name) const {
    auto it = pass_ms_.find(name);
    return it == pass_ms_.end() ? Stats{} : summarize(it->second);
}

std::vector<std::string> FrameProfile::pass_names() const {
    std::vector<std::string> names;
    for (const auto& [name, samples] : pass_ms_) names.push_back(name);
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
        passes[name] = {{"gpu_ms_median", s.median}, {"gpu_ms_min", s.min}, {"gpu_ms_p95", s.p95},
                        {"gpu_ms_max", s.max},       {"frames", s.count}};
    }
    j["passes"] = passes;
    const Stats total = total_gpu();
    j["total_gpu_ms_median"] = total.median;
    j["total_gpu_ms_p95"] = total.p95;
    const Stats c = cpu();
    j["cpu_ms_median"] = c.median;
    j["cpu_ms_p95"] = c.p95;
    return j.dump(2) + "\n";
}

void FrameProfile::write_json(const std::string& path, const std::string& device,
                              const std::string& method) const {
    std::ofstream out(path);
    if (!out) throw InputError("--profile-out: cannot write '" + path + "'");
    out << to_json(device, method);
    if (!out) throw InputError("--profile-out: writing '" + path + "' failed");
}

} // namespace kmr::profile
