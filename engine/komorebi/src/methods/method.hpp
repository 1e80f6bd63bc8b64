#pragma once
// What a sun-kernel method is to DappledLight: an object built on the method's first
// frame (pipelines, tables) whose add() declares the method's passes for one frame and
// returns V. A method lives in one file of this folder with its shader(s) in shaders/,
// and is registered by its line in KMR_KERNEL_METHODS (settings.hpp), which also
// declares its factory make_kernel_method<KernelMethod::Name> for the file to define.

#include "casters/gpu_scene.hpp"
#include "kernel_push.h"
#include "komorebi/graph/graph.hpp"
#include "komorebi/results.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/vk/deferred_uploads.hpp"
#include "passes/sun_kernel_pass.hpp"
#include "plan/scene_summary.hpp"
#include "plan/slabs.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kmr {

/// What a method is built with.
struct MethodSetup {
    const vk::Context& ctx;
    const GpuScene& scene;     ///< the casters (layered rasterizes its own slabs)
    const SunKernelPass& core; ///< SAT build, tiles, span tables, shared by the methods
    vk::DeferredUploads&
        uploads; ///< a method is built during a frame: its tables reach the GPU in that frame's commands
};

/// What a method's passes give back for the frame (DappledLight puts them into DappledFrame).
struct KernelOutputs {
    graph::ImageHandle visibility;             ///< V, R32F in light space
    graph::ImageHandle tiles;                  ///< the tile classes, where the method classified them
    std::vector<graph::ImageHandle> slab_maps; ///< layered with 2+ slabs: each height slab's map
    SlabPlan slab_plan;                        ///< and how the casters were sliced
    std::string reason;                        ///< added to the method's reason (its rank, its slabs)
};

/// One frame, as a method's add() sees it: what it reads.
class KernelFrame {
  public:
    KernelFrame(graph::RenderGraph& g, const DappledFrame& f, const DappledSettings& s, const std::vector<DrawRun>& d,
                const SunKernelPass& core)
        : graph(g), frame(f), settings(s), draws(d), core_(core) {}

    graph::RenderGraph& graph;
    const DappledFrame& frame; ///< ls, sun_map, nearest, view_tiles
    const DappledSettings& settings;
    const std::vector<DrawRun>& draws; ///< the caster instances the sun pass draws

    const LightSpace& ls() const { return frame.ls; }
    /// The SAT build of the sun map (kernel.sat_rows, kernel.sat_columns), added on first call.
    const SatBuild& sun_sat() {
        if (!sun_sat_)
            sun_sat_ =
                core_.add_sat_build(graph, frame.ls, frame.sun_map, "kernel.sat_rows", "kernel.sat_columns", "sat", "");
        return *sun_sat_;
    }
    /// A visibility image (R32F, the map's size) for the pass being declared to write.
    graph::ImageHandle create_visibility(graph::PassBuilder& b, const std::string& name = "visibility") const {
        return b.create_image(name, {frame.ls.width, frame.ls.height, SunKernelPass::kVisibilityFormat});
    }

  private:
    const SunKernelPass& core_;
    std::optional<SatBuild> sun_sat_;
};

class SunKernelMethod {
  public:
    virtual ~SunKernelMethod() = default;
    /// Stages what this frame's settings need that the method does not hold yet (separable's
    /// decomposition for a new rank), before the frame's passes are declared.
    virtual void prepare(const DappledSettings&) {}
    /// Declares this frame's passes (named "kernel.<name>..."); returns what they produce.
    virtual KernelOutputs add(KernelFrame& k) = 0;
};

/// The factory each method file defines, one per line of KMR_KERNEL_METHODS.
template <KernelMethod M> std::unique_ptr<SunKernelMethod> make_kernel_method(const MethodSetup& setup);
#define KMR_KERNEL_METHOD_FACTORY(id, name, summary)                                                                   \
    template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::id>(const MethodSetup& setup);
KMR_KERNEL_METHODS(KMR_KERNEL_METHOD_FACTORY)
#undef KMR_KERNEL_METHOD_FACTORY

/// The registered method `method` (not Auto).
std::unique_ptr<SunKernelMethod> create_kernel_method(KernelMethod method, const MethodSetup& setup);

/// Work groups of the 8 x 8 kernels over the map (kernel_tiles.glsl needs 8 x 8).
inline vk::Groups kernel_groups(const LightSpace& ls) {
    return vk::groups_2d(ls.width, ls.height, SunKernelPass::kTile);
}

} // namespace kmr
