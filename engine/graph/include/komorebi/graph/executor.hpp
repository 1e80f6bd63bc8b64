#pragma once
// Runs compiled graphs on a kmr::vk::Context: creates the transient images and buffers
// (usage from every declared access), allocates one VkDeviceMemory per aliasing block and
// binds its members at offset 0, and records every pass into the caller's command buffer:
// a debug label, the derived barriers (vkCmdPipelineBarrier2), a timestamp pair, then the
// pass's execute lambda. Physical resources are cached while the graph's shape (transient
// descriptions and blocks) stays the same, so rebuilding the graph every frame is cheap.
//
//   graph::Executor executor(ctx);
//   for each frame:                         // after waiting for frame N - frames_in_flight
//       RenderGraph graph;  ... declare ...
//       CompiledGraph compiled = executor.compile(graph);
//       executor.execute(compiled, cmd);    // then submit cmd
//       for (auto& t : executor.timings().passes) log(t.name, t.gpu_ms);  // a few frames late
//
// Contract: execute() once per frame; the command buffer of frame F is submitted before
// execute() runs for frame F + 1, and frame F - frames_in_flight has finished on the GPU by
// then (resources retired by a shape change are destroyed only after that). Destroy the
// executor only when the device is idle.

#include "komorebi/graph/graph.hpp"
#include "komorebi/graph/timings.hpp"
#include "komorebi/vk/unique.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace kmr::vk {
class Context;
}

namespace kmr::graph {

/// How to run graphs.
struct ExecutorOptions {
    /// Frames the CPU may record ahead of the GPU: query pools and retired resources are
    /// kept this many frames.
    uint32_t frames_in_flight = 3;
    /// Passes timed per frame; later ones run untimed.
    uint32_t max_timed_passes = 64;
    /// Debug switch, for bisecting sync bugs only: compile() serialises every pass.
    bool serialize_everything = false;
};

class Executor {
  public:
    /// Creates the timestamp query pools (one per frame in flight); transients come later,
    /// with the first graph.
    explicit Executor(const vk::Context& ctx, const ExecutorOptions& options = {});
    /// Destroys every transient at once: the device must be idle.
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    /// CompileOptions whose memory requirements come from this device
    /// (vkGetDeviceImageMemoryRequirements), restricted to device-local memory types.
    CompileOptions compile_options() const;
    /// graph.compile(compile_options()).
    CompiledGraph compile(const RenderGraph& graph) const { return graph.compile(compile_options()); }

    /// Records `graph` into `cmd` (which must be recording, outside any rendering).
    void execute(const CompiledGraph& graph, VkCommandBuffer cmd);

    /// Submits the commands recorded so far, waits for them and returns the milliseconds that
    /// took; `cmd` is then a command buffer begun anew.
    using SubmitAndBegin = std::function<double(VkCommandBuffer& cmd)>;
    /// Profiling for devices whose timestamps miss work (lavapipe takes them when its
    /// rasterizer reaches them, not when a compute dispatch runs): execute() with every pass
    /// submitted and waited for on its own through `split`, so each pass's time is the CPU
    /// clock's (clock_timings()). Slower than execute(): passes no longer overlap.
    void execute_clocked(const CompiledGraph& graph, VkCommandBuffer& cmd, const SubmitAndBegin& split);
    /// The passes of the last execute_clocked() frame, in order, with gpu_ms = the clock's.
    const std::vector<PassTiming>& clock_timings() const { return clock_timings_; }

    /// The latest frame whose timestamps are available, read without waiting: the frame
    /// just submitted once the GPU has finished it, else an older one (a few frames late).
    /// Polls first; never returns timings of a frame that has not finished.
    const FrameTimings& timings();
    /// The culled passes of the frame recorded last.
    const std::vector<std::string>& culled() const { return culled_; }
    /// Frames recorded so far.
    uint64_t frame() const { return frame_; }
    /// How many times the transient resources were (re)created: once per graph shape that is
    /// not among the kCachedShapes used last (a frame loop that alternates two shapes, a
    /// cascade level computed on alternate frames, builds two and keeps them: twice the
    /// transient memory, no allocation each frame).
    uint64_t rebuilds() const { return rebuilds_; }
    /// Graph shapes whose transients stay allocated for a later frame of the same shape.
    static constexpr size_t kCachedShapes = 2;
    /// Frames whose timestamps were overwritten before they could be read (GPU too far behind).
    uint64_t lost_timings() const { return lost_timings_; }

    /// The VkImage behind any image of the graph executed last (e.g. an output, after the
    /// frame finished).
    VkImage image(ImageHandle handle) const { return physical_.images.at(handle.index); }
    /// Its view of all mips.
    VkImageView view(ImageHandle handle) const { return physical_.views.at(handle.index); }
    /// The VkBuffer behind any buffer of the graph executed last.
    VkBuffer buffer(BufferHandle handle) const { return physical_.buffers.at(handle.index); }

  private:
    /// Transient objects of one graph shape.
    struct Transients {
        std::string shape;
        std::vector<vk::UniqueMemory> blocks;
        std::vector<vk::UniqueImage> images;    // by resource index; empty for others
        std::vector<vk::UniqueImageView> views; // by resource index
        std::vector<vk::UniqueBuffer> buffers;  // by resource index
    };
    /// One frame's timestamp queries.
    struct QuerySlot {
        vk::UniqueQueryPool pool;
        uint64_t frame = 0;
        bool pending = false;
        std::vector<std::string> names;
        std::vector<std::string> culled;
    };

    void prepare_transients(const CompiledGraph& graph);
    Transients create_transients(const CompiledGraph& graph, std::string shape) const;
    void poll_timings();
    void record_barriers(VkCommandBuffer cmd, const Barriers& barriers) const;
    void record(const CompiledGraph& graph, VkCommandBuffer& cmd, const SubmitAndBegin* split);

    const vk::Context& ctx_;
    ExecutorOptions options_;
    uint32_t device_local_types_ = 0;
    uint64_t timestamp_mask_ = ~0ull;

    std::deque<Transients> cached_;                       // the last shapes used, the current one first
    std::deque<std::pair<uint64_t, Transients>> retired_; // (last frame used, objects)
    PhysicalResources physical_;
    std::vector<QuerySlot> slots_;
    FrameTimings latest_;
    std::vector<std::string> culled_;
    std::vector<PassTiming> clock_timings_;
    uint64_t frame_ = 0;
    uint64_t rebuilds_ = 0;
    uint64_t lost_timings_ = 0;
};

} // namespace kmr::graph
