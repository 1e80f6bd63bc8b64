#pragma once
// SPIR-V compiled from shaders/ at build time and embedded in the library.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace kmr::shaders {

/// The SPIR-V words of a shader by file name, e.g. "sun_kernel_brute.comp"; empty if absent.
std::span<const uint32_t> find(std::string_view name);

/// Names of every embedded shader (for error messages).
std::vector<std::string_view> names();

} // namespace kmr::shaders
