#include "komorebi/harness/frame_loop.hpp"

#include <chrono>
#include <string>
#include <utility>

namespace kmr {

FrameLoop::FrameLoop(const vk::Context& ctx, bool clock_passes, bool keep_profile)
    : executor_(ctx), submitter_(ctx), clock_passes_(clock_passes), keep_profile_(keep_profile) {}

const FrameLoop::Frame& FrameLoop::run(const std::function<void(graph::RenderGraph&)>& declare) {
    const auto start = std::chrono::steady_clock::now();
    graph::RenderGraph graph;
    declare(graph);
    Frame frame;
    frame.compiled = executor_.compile(graph);
    VkCommandBuffer cmd = submitter_.begin();
    if (clock_passes_) {
        executor_.execute_clocked(frame.compiled, cmd, [this, &frame](VkCommandBuffer& c) {
            const double ms = submitter_.submit_and_wait();
            frame.submit_ms += ms;
            c = submitter_.begin();
            return ms;
        });
    } else {
        executor_.execute(frame.compiled, cmd);
    }
    frame.submit_ms += submitter_.submit_and_wait();
    frame.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    // The frame has finished, so its timestamps are ready.
    if (clock_passes_)
        frame.passes = executor_.clock_timings();
    else if (const graph::FrameTimings& t = executor_.timings(); t.frame == executor_.frame())
        frame.passes = t.passes;
    if (keep_profile_) {
        std::vector<std::pair<std::string, double>> passes;
        for (const graph::PassTiming& p : frame.passes)
            passes.emplace_back(p.name, p.gpu_ms);
        profile_.add_frame_passes(passes, frame.wall_ms);
    }
    last_ = std::move(frame);
    return last_;
}

double FrameLoop::run_commands(const std::function<void(VkCommandBuffer)>& record) {
    const auto start = std::chrono::steady_clock::now();
    record(submitter_.begin());
    submitter_.submit_and_wait();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace kmr
