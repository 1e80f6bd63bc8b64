#pragma once
// What a frame's passes cost on the GPU (graph::Executor::timings, Module::RecordedView).

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::graph {

/// GPU time of one pass.
struct PassTiming {
    std::string name;
    double gpu_ms = 0.0;
};

/// What one frame did: GPU times per pass (in execution order) and the culled passes.
struct FrameTimings {
    uint64_t frame = 0; ///< 0: no frame has been read back yet
    std::vector<PassTiming> passes;
    std::vector<std::string> culled;
};

} // namespace kmr::graph
