#pragma once
// The frame loop our apps, tests and benchmark drive: each frame a fresh render graph that
// the caller declares, compiled, recorded into one command buffer, submitted and waited for,
// its pass times added to a profile. (An engine keeps frames in flight instead, as the
// walkthrough's window does through its swapchain.)
//
//   FrameLoop loop(ctx);
//   const FrameLoop::Frame& f = loop.run([&](graph::RenderGraph& g) { module.add_view_to_graph(g, ...); });
//   f.wall_ms; f.passes; f.compiled;  loop.profile().write_json(...);

#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_submitter.hpp"
#include "komorebi/profile/frame_profile.hpp"

#include <functional>
#include <vector>

namespace kmr {

class FrameLoop {
  public:
    /// `clock_passes`: time every pass by the CPU clock (graph::Executor::execute_clocked: one
    /// submission a pass) instead of by timestamps, which miss lavapipe's compute dispatches.
    /// The frame is slower then, as passes no longer overlap. `keep_profile` false: no frame is
    /// added to profile() (a soak of thousands of frames whose memory must stay flat).
    explicit FrameLoop(const vk::Context& ctx, bool clock_passes = false, bool keep_profile = true);

    /// What one frame took.
    struct Frame {
        double wall_ms = 0.0;                  ///< declaring to the fence, CPU clock
        double submit_ms = 0.0;                ///< submitting to the fence (all submissions when clocked)
        std::vector<graph::PassTiming> passes; ///< execution order; the clock's when clocked, else the timestamps'
        graph::CompiledGraph compiled;         ///< the frame's graph, for dumps, traffic and memory
    };

    /// Runs one frame whose passes `declare` adds to the fresh graph it is handed.
    const Frame& run(const std::function<void(graph::RenderGraph&)>& declare);
    /// Runs one frame of commands `record` puts straight into the loop's command buffer (a
    /// host's own path, Module::record); returns the milliseconds to the fence.
    double run_commands(const std::function<void(VkCommandBuffer)>& record);

    /// Switches clock_passes for the frames from now on.
    void set_clock_passes(bool clock_passes) { clock_passes_ = clock_passes; }
    const Frame& last() const { return last_; }
    /// Every run() frame's passes and wall time since the loop began or clear_profile().
    const profile::FrameProfile& profile() const { return profile_; }
    void clear_profile() { profile_ = {}; }
    graph::Executor& executor() { return executor_; }

  private:
    graph::Executor executor_;
    FrameSubmitter submitter_;
    bool clock_passes_;
    bool keep_profile_;
    Frame last_;
    profile::FrameProfile profile_;
};

} // namespace kmr
