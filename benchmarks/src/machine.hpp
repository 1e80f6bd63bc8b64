#pragma once
// The machine's limit: copy bandwidth measured in the same run (a vkCmdCopyBuffer timed
// with the executor's timestamps), and the bytes each pass must move at the least, which
// together give each pass's lower-bound time.

#include "komorebi/profile/stats.hpp"
#include "plan/light_space.hpp"

#include <cstdint>
#include <string>

namespace kmr::vk {
class Context;
}

namespace kmr::bench {

/// A timed buffer copy and fill.
struct Bandwidth {
    uint64_t bytes = 0;     ///< buffer size
    profile::Stats copy_ms; ///< vkCmdCopyBuffer of `bytes` (reads and writes them)
    profile::Stats fill_ms; ///< vkCmdFillBuffer of `bytes` (writes them)
    double copy_gbps = 0;   ///< (read + written) bytes / median copy time, GB/s (1e9)
    double fill_gbps = 0;
};

/// Copies a `bytes` buffer `frames` times (after two warm-up frames) through the render
/// graph. Run it in the same process as the timings it bounds.
Bandwidth measure_bandwidth(const vk::Context& ctx, uint64_t bytes, int frames);

/// The fewest bytes a pass can read and write: every input texel read once, every output
/// texel written once (0 for passes it does not know). `ground_px` is the ground map's
/// pixel count.
double pass_bytes(const std::string& pass, const LightSpace& ls, uint64_t ground_px);

/// The pass's lower-bound time in milliseconds at `bw`.
inline double bound_ms(double bytes, const Bandwidth& bw) {
    return bw.copy_gbps > 0 ? bytes / (bw.copy_gbps * 1e6) : 0;
}

} // namespace kmr::bench
