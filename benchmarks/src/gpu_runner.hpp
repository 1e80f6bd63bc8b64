#pragma once
// Runs one stage's frames on the GPU through the real render graph and times every pass
// with the executor's timestamps: sun pass, the method's kernel passes (or kernel.pcss),
// and the ground map the error is measured on. One scene upload serves every method.

#include "frame/dappled_light.hpp"
#include "komorebi/profile/stats.hpp"
#include "komorebi/vk/context.hpp"
#include "scenes.hpp"
#include "sweep.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kmr::bench {

/// What the frames of one (stage, method) run measured.
struct Measurement {
    int frames = 0;                               ///< timed frames (after the warm-up)
    std::map<std::string, profile::Stats> passes; ///< per pass, over the timed frames
    profile::Stats kernel;                        ///< sum of the kernel.* passes a frame
    profile::Stats sun;                           ///< sum of the sun* passes a frame
    profile::Stats total;                         ///< every pass of the frame
    profile::Stats wall;                          ///< submit to fence, CPU clock (all work, untimed gaps too)
    /// The method's cost by the CPU clock: median frame wall time minus that of the same frame
    /// without any kernel pass (sun pass + ground map). On lavapipe, timestamps are taken by
    /// the rasterizer threads when a scene is flushed, so a compute dispatch can fall between
    /// two passes' timestamps; this difference cannot miss it.
    double kernel_wall_ms = 0;
    double kernel_wall_p95 = 0; ///< p95 frame wall time minus the baseline's median
    std::vector<float> ground;  ///< last frame's ground map over the error rect
    std::string resolved;       ///< the method that ran (auto resolved)
    LightSpace ls;
};

class GpuRunner {
  public:
    /// Uploads the stage's scene and builds the passes for its shape. `ground_px` is the
    /// side of the square ground map compared with the reference.
    GpuRunner(const vk::Context& ctx, const Stage& stage, const Setting& setting, uint32_t ground_px);
    ~GpuRunner();

    /// Warm-up frames, then the timed frames (fewer when one frame is slow, see FrameCounts).
    /// The first call also times the kernel-less frame that kernel_wall_ms subtracts.
    Measurement run(const MethodVariant& method, const FrameCounts& plan);

    /// Median wall time of the kernel-less frame (0 before the first run).
    double baseline_wall_ms() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace kmr::bench
