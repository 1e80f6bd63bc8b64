#pragma once
// Values the sample programs' options share: comma-separated numbers, cameras, on|off. Each
// throws kmr::InputError naming the option.

#include "komorebi/settings.hpp"
#include "plan/view_footprint.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kmr::samples {

/// `text` as min_count..max_count comma-separated finite numbers.
std::vector<double> parse_numbers(const std::string& option, const std::string& text, size_t min_count,
                                  size_t max_count);

/// "X,Y,Z,TX,TY,TZ[,FOV]": eye, target (metres) and vertical field of view (degrees). The
/// eye must differ from the target and the field of view lie in (0, 180).
Camera parse_camera(const std::string& option, const std::string& text);

/// "on" -> true, "off" -> false.
bool parse_on_off(const std::string& option, const std::string& text);

/// "K0,K1,K2,K3": CascadeOptions::wind_refresh, one whole number of frames in
/// [1, CascadeOptions::kMaxWindRefresh] per level.
std::array<uint32_t, kMaxLevels> parse_wind_refresh(const std::string& option, const std::string& text);
/// The same as text: "1,1,2,2".
std::string wind_refresh_text(const std::array<uint32_t, kMaxLevels>& refresh);

} // namespace kmr::samples
