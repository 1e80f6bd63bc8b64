#pragma once
// Where a view's kept cascade levels and far field live between frames, as the frame's
// declarations see it: the plan decides what is kept and when it may stand in
// (plan/frame_plan.hpp: LevelPlan::keep, reused; FarFieldPlan), the module owns the images
// (module/level_reuse.hpp implements this), and DappledLight declares the passes that copy
// into them or import them.

#include "komorebi/graph/graph.hpp"
#include "komorebi/results.hpp"

#include <cstddef>
#include <cstdint>

namespace kmr {

class KeptLevels {
  public:
    virtual ~KeptLevels() = default;
    /// Level `k` as it was kept: its description, with the kept images imported into `graph`
    /// in place of its passes'.
    virtual DappledFrame import_kept(graph::RenderGraph& graph, size_t k) const = 0;
    /// Keeps level `k`, computed by `frame`'s passes (active, over its whole map): adds the
    /// passes that copy its images into the kept ones.
    virtual void keep(graph::RenderGraph& graph, size_t k, const DappledFrame& frame) = 0;
    /// The far field's kept image, `width` x `height`, imported into `graph` for this frame
    /// to write; `frame` describes it to the later frames that reuse it.
    virtual graph::ImageHandle write_far_field(graph::RenderGraph& graph, uint32_t width, uint32_t height,
                                               const DappledFrame& frame) = 0;
    /// The far field as the frame that wrote it left it, imported into `graph` (visibility).
    virtual DappledFrame import_far_field(graph::RenderGraph& graph) const = 0;
};

} // namespace kmr
