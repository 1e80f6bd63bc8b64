#include "module/frame_reuse.hpp"

namespace kmr {

bool same_visibility_inputs(const DappledSettings& a, const DappledSettings& b) {
    // One still-wind rule (WindGpu::still): a still wind leaves every caster at rest.
    DappledSettings x = a, y = b;
    if (x.wind.still() && y.wind.still()) x.wind = y.wind = WindGpu{{0, 0, 0, 0}, {0, 0, 0, 0}};
    return x == y;
}

} // namespace kmr
