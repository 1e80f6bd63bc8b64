#include "option_values.hpp"

#include "komorebi/base/error.hpp"

#include <cmath>
#include <sstream>

namespace kmr::samples {

std::vector<double> parse_numbers(const std::string& option, const std::string& text, size_t min_count,
                                  size_t max_count) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        size_t used = 0;
        double v = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !std::isfinite(v))
            throw InputError(option + ": '" + item + "' is not a finite number (in '" + text + "')");
        out.push_back(v);
    }
    if (out.size() < min_count || out.size() > max_count)
        throw InputError(option + ": expected " +
                         (min_count == max_count ? std::to_string(min_count)
                                                 : std::to_string(min_count) + " or " + std::to_string(max_count)) +
                         " comma-separated numbers, got '" + text + "'");
    return out;
}

Camera parse_camera(const std::string& option, const std::string& text) {
    const std::vector<double> c = parse_numbers(option, text, 6, 7);
    Camera cam;
    cam.position = {c[0], c[1], c[2]};
    cam.target = {c[3], c[4], c[5]};
    if (c.size() == 7) cam.vertical_fov_deg = c[6];
    if (!(glm::length(cam.target - cam.position) > 0))
        throw InputError(option + ": the target must differ from the eye, got '" + text + "'");
    if (!(cam.vertical_fov_deg > 0 && cam.vertical_fov_deg < 180))
        throw InputError(option + ": the field of view must lie in (0, 180) degrees, got '" + text + "'");
    return cam;
}

bool parse_on_off(const std::string& option, const std::string& text) {
    if (text == "on") return true;
    if (text == "off") return false;
    throw InputError(option + ": '" + text + "' is not on or off");
}

std::array<uint32_t, kMaxLevels> parse_wind_refresh(const std::string& option, const std::string& text) {
    const std::vector<double> values = parse_numbers(option, text, kMaxLevels, kMaxLevels);
    std::array<uint32_t, kMaxLevels> out{};
    for (size_t k = 0; k < out.size(); ++k) {
        const double v = values[k];
        if (v != std::floor(v) || v < 1.0 || v > CascadeOptions::kMaxWindRefresh)
            throw InputError(option + ": each level's refresh must be a whole number of frames in [1, " +
                             std::to_string(CascadeOptions::kMaxWindRefresh) + "], got '" + text + "'");
        out[k] = uint32_t(v);
    }
    return out;
}

std::string wind_refresh_text(const std::array<uint32_t, kMaxLevels>& refresh) {
    std::string text;
    for (uint32_t k : refresh)
        text += (text.empty() ? "" : ",") + std::to_string(k);
    return text;
}

} // namespace kmr::samples
