#include "plan/detail_levels.hpp"

#include <algorithm>
#include <cmath>

namespace kmr {

uint32_t card_lod_for(float side, double footprint, double texels_per_card) {
    if (!(side > 0.0f) || !(footprint > 0.0)) return 0;
    const double fit = std::floor(std::log2(texels_per_card * footprint / side));
    return uint32_t(std::clamp(fit, 0.0, double(kCardLods - 1)));
}

} // namespace kmr
