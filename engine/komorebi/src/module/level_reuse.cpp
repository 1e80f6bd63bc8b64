#include "module/level_reuse.hpp"

#include "passes/copy_pass.hpp"
#include "passes/far_field_pass.hpp"
#include "passes/sun_kernel_pass.hpp"
#include "passes/sun_map_pass.hpp"

#include <string>

namespace kmr {

namespace {

// view_visibility samples the kept images; a later frame's copy overwrites them after
// those reads.
const graph::ResourceState kSampled{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
const graph::ResourceState kOverwritten{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE,
                                        VK_IMAGE_LAYOUT_UNDEFINED};

graph::ImageHandle import(graph::RenderGraph& graph, const vk::Image& image, const graph::ResourceState& initial) {
    graph::ImportedImage i;
    i.image = image.handle();
    i.view = image.view();
    i.desc = {image.desc().width, image.desc().height, image.desc().format, 1, image.desc().usage};
    i.initial = initial;
    i.final = kSampled;
    return graph.import_image(image.desc().name, i);
}

} // namespace

void LevelReuse::begin_frame() {
    ++frame_;
    while (!retired_.empty() && retired_.front().first + kFramesInFlight <= frame_)
        retired_.pop_front();
}

void LevelReuse::fit(vk::Image& image, const LightSpace& ls, VkFormat format, const char* name) {
    if (image.handle() && image.desc().width == ls.width && image.desc().height == ls.height) return;
    if (image.handle()) retired_.emplace_back(frame_, std::move(image));
    image = vk::Image(
        ctx_, {ls.width, ls.height, format, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, name});
}

graph::ImageHandle LevelReuse::write_far_field(graph::RenderGraph& graph, uint32_t width, uint32_t height,
                                               const DappledFrame& frame) {
    if (!(far_field_.handle() && far_field_.desc().width == width && far_field_.desc().height == height)) {
        if (far_field_.handle()) retired_.emplace_back(frame_, std::move(far_field_));
        far_field_ =
            vk::Image(ctx_, {width, height, FarFieldPass::kFormat,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT, 1, "komorebi.far_field"});
    }
    far_frame_ = frame;
    return import(graph, far_field_, kOverwritten);
}

DappledFrame LevelReuse::import_far_field(graph::RenderGraph& graph) const {
    DappledFrame f = far_frame_;
    f.visibility = import(graph, far_field_, kSampled);
    f.casters_drawn = 0;
    f.triangles_drawn = 0;
    f.skipped = "the sun, the casters and the window did not change: the kept far field is reused";
    return f;
}

DappledFrame LevelReuse::import_kept(graph::RenderGraph& graph, size_t k) const {
    const Level& level = levels_.at(k);
    DappledFrame f = level.frame;
    f.visibility = import(graph, level.visibility, kSampled);
    f.sun_map = import(graph, level.sun_map, kSampled);
    f.nearest = import(graph, level.nearest, kSampled);
    for (size_t i = 0; i < f.slab_maps.size(); ++i)
        f.slab_maps[i] = import(graph, level.slab_maps[i], kSampled);
    f.tiles = {};
    f.casters_drawn = 0;
    f.skipped = "its window did not move and nothing changed: the kept map and visibility are reused";
    return f;
}

void LevelReuse::keep(graph::RenderGraph& graph, size_t k, const DappledFrame& frame) {
    Level& level = levels_.at(k);
    fit(level.visibility, frame.ls, SunKernelPass::kVisibilityFormat, "komorebi.kept_visibility");
    fit(level.sun_map, frame.ls, SunMapPass::kSumsFormat, "komorebi.kept_sun_map");
    fit(level.nearest, frame.ls, SunMapPass::kNearestFormat, "komorebi.kept_nearest");
    const VkExtent2D extent{frame.ls.width, frame.ls.height};
    graph.mark_output(add_copy_pass(graph, "keep.visibility", frame.visibility,
                                    import(graph, level.visibility, kOverwritten), extent));
    graph.mark_output(
        add_copy_pass(graph, "keep.sun_map", frame.sun_map, import(graph, level.sun_map, kOverwritten), extent));
    graph.mark_output(
        add_copy_pass(graph, "keep.nearest", frame.nearest, import(graph, level.nearest, kOverwritten), extent));
    for (size_t i = frame.slab_maps.size(); i < level.slab_maps.size(); ++i)
        retired_.emplace_back(frame_, std::move(level.slab_maps[i]));
    level.slab_maps.resize(frame.slab_maps.size());
    for (size_t i = 0; i < frame.slab_maps.size(); ++i) {
        const std::string tag = "slab_map." + std::to_string(i);
        fit(level.slab_maps[i], frame.ls, SunMapPass::kSumsFormat, ("komorebi.kept_" + tag).c_str());
        graph.mark_output(add_copy_pass(graph, "keep." + tag, frame.slab_maps[i],
                                        import(graph, level.slab_maps[i], kOverwritten), extent));
    }
    level.frame = frame;
}

} // namespace kmr
