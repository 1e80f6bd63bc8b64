#include "komorebi/harness/headless_renderer.hpp"

#include "komorebi/graph/dump.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_loop.hpp"
#include "komorebi/harness/frame_submitter.hpp"
#include "komorebi/harness/level_report.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "passes/copy_pass.hpp"

#include <chrono>
#include <cstring>
#include <map>

namespace kmr {

using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Shader;

namespace {

// How the graph leaves the read-back targets, and how the read-back finds them.
const graph::ResourceState kReadyToCopy{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
const vk::ImageState kCopySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE};

graph::ImportedImage import(const vk::Image& image) {
    graph::ImportedImage imp;
    imp.image = image.handle();
    imp.view = image.view();
    imp.desc = {image.desc().width, image.desc().height, image.desc().format, 1, image.desc().usage};
    imp.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
    imp.final = kReadyToCopy;
    return imp;
}

} // namespace

std::string profile_category(const std::string& pass) {
    return pass.substr(0, pass.find('.'));
}

struct HeadlessRenderer::Impl {
    const vk::Context& ctx;
    Module module; ///< the frame driver, as a host uses it
    LightingPass lighting;
    FrameLoop loop;

    Impl(const vk::Context& c, const scene::Scene& scene, const sun::Shape& shape, glm::dvec3 origin)
        : ctx(c), module(c, scene, shape.desc(), origin), lighting(c, module), loop(c) {}

    ~Impl() { vkDeviceWaitIdle(ctx.device()); }

    std::unique_ptr<vk::Image> tiles_image; ///< read-back target of readback.tiles, made on demand

    /// Copies the frame's tile classes into tiles_image (resized to the tile grid).
    void add_tiles_readback(graph::RenderGraph& g, const DappledFrame& frame) {
        const VkExtent2D grid = SunKernelPass::tile_grid(frame.ls);
        if (!tiles_image || tiles_image->desc().width != grid.width || tiles_image->desc().height != grid.height)
            tiles_image = std::make_unique<vk::Image>(
                ctx, vk::ImageDesc{grid.width, grid.height, SunKernelPass::kTileFormat,
                                   VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                       VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   1, "tiles_readback"});
        g.mark_output(add_copy_pass(g, "readback.tiles", frame.tiles,
                                    g.import_image("tiles_readback", import(*tiles_image)), grid));
    }

    TileCounts count_tiles() const {
        TileCounts n;
        const std::vector<uint8_t> bytes = vk::download_image(ctx, *tiles_image, kCopySource);
        for (size_t i = 0; i + sizeof(uint32_t) <= bytes.size(); i += sizeof(uint32_t)) {
            uint32_t c;
            std::memcpy(&c, bytes.data() + i, sizeof c);
            (c == SunKernelPass::kTileOpen     ? n.open
             : c == SunKernelPass::kTileOpaque ? n.opaque
             : c == SunKernelPass::kTileUnseen ? n.unseen
                                               : n.mixed) += 1;
        }
        return n;
    }

    uint64_t view_instances = 0, view_triangles = 0; ///< the last declared view's draws

    /// Read-back targets of the view's mask and positions.
    struct ViewImages {
        vk::Image mask, positions;
    };

    /// Declares one frame. Returns the ground map's frame description, or the view's finest
    /// level when there is no ground map.
    DappledFrame declare(graph::RenderGraph& g, const HeadlessRequest& r, uint64_t frame_index,
                         const vk::Image* ground_image, const vk::Image* color_image, const ViewImages* view_images,
                         bool read_tiles, ViewFrame& view_out) {
        DappledFrame frame;
        bool any_output = false;
        if (ground_image) {
            DappledSettings ground_settings = r.settings;
            if (r.ground_map_texel > 0.0) ground_settings.ground_texel = r.ground_map_texel;
            const Module::GraphFrame f = module.add_to_graph(g, ground_settings);
            frame = f.passes;
            if (read_tiles && frame.tiles.valid()) add_tiles_readback(g, frame);
            ImageHandle ground = g.import_image("ground_visibility", import(*ground_image));
            g.mark_output(module.add_ground_map(g, f, r.settings.receivers, ground));
            any_output = true;
        }
        if (r.view_width) {
            const VkExtent2D extent{r.view_width, r.view_height};
            const ImageHandle color = color_image ? g.import_image("view", import(*color_image)) : ImageHandle{};
            CascadeOptions cascades = r.cascades;
            // Frames that are all computed anyway keep nothing, and compute only what they read.
            cascades.level_cache = cascades.level_cache && r.reuse_unchanged;
            const LitView lit =
                add_lit_view(g, module, lighting,
                             {r.settings, r.camera, r.curve, cascades, view_images != nullptr, r.cascade_camera}, color,
                             extent, frame_index);
            view_out = lit.view;
            view_instances = lit.instances_drawn, view_triangles = lit.triangles_drawn;
            if (!ground_image && !view_out.levels.empty()) frame = view_out.levels.front();
            if (read_tiles && !ground_image && frame.tiles.valid()) add_tiles_readback(g, frame);
            if (lit.color.valid()) g.mark_output(lit.color);
            if (view_images) {
                g.mark_output(add_copy_pass(g, "readback.view_visibility", view_out.mask,
                                            g.import_image("view_visibility", import(view_images->mask)), extent));
                g.mark_output(add_copy_pass(g, "readback.view_positions", view_out.positions,
                                            g.import_image("view_positions", import(view_images->positions)), extent));
            }
            any_output = true;
        }
        if (!any_output) { // the light-space map alone (visibility.export keeps it)
            frame = module.add_to_graph(g, r.settings).passes;
            if (read_tiles && frame.tiles.valid()) add_tiles_readback(g, frame);
        }
        return frame;
    }
};

HeadlessRenderer::HeadlessRenderer(const vk::Context& ctx, const scene::Scene& scene, const sun::Shape& shape,
                                   glm::dvec3 origin)
    : impl_(std::make_unique<Impl>(ctx, scene, shape, origin)) {}

HeadlessRenderer::~HeadlessRenderer() = default;

Module& HeadlessRenderer::module() {
    return impl_->module;
}

HeadlessResult HeadlessRenderer::run(const HeadlessRequest& r) {
    Impl& m = *impl_;
    HeadlessResult result;
    std::unique_ptr<vk::Image> ground_image, color_image;
    if (r.ground_width)
        ground_image = std::make_unique<vk::Image>(
            m.ctx, vk::ImageDesc{r.ground_width, r.ground_height, GroundMapPass::kFormat,
                                 VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                 1, "ground_visibility"});
    if (r.view_width && r.view_picture)
        color_image = std::make_unique<vk::Image>(
            m.ctx, vk::ImageDesc{r.view_width, r.view_height, LightingPass::kColorFormat,
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1, "view"});
    std::unique_ptr<Impl::ViewImages> view_images;
    if (r.view_width && r.view_visibility) {
        const VkImageUsageFlags usage =
            VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        view_images = std::make_unique<Impl::ViewImages>(
            Impl::ViewImages{vk::Image(m.ctx, {r.view_width, r.view_height, ViewVisibilityPass::kMaskFormat, usage, 1,
                                               "view_visibility_readback"}),
                             vk::Image(m.ctx, {r.view_width, r.view_height, ViewVisibilityPass::kPositionFormat, usage,
                                               1, "view_positions_readback"})});
    }

    m.loop.set_clock_passes(r.clock_passes);
    m.loop.clear_profile();
    for (uint32_t f = 0; f < r.frames; ++f) {
        if (!r.reuse_unchanged) m.module.invalidate();
        const bool read_tiles = r.count_tiles && f + 1 == r.frames;
        const FrameLoop::Frame& frame = m.loop.run([&](graph::RenderGraph& g) {
            result.last_frame =
                m.declare(g, r, f, ground_image.get(), color_image.get(), view_images.get(), read_tiles, result.view);
        });
        if (read_tiles && !result.last_frame.tiles.valid()) m.tiles_image.reset();
        if (r.clock_passes) result.clocked_frames.push_back(frame.passes);
        if (f + 1 == r.frames) {
            result.graph_dot = graph::to_dot(frame.compiled);
            result.graph_text = graph::to_text(frame.compiled);
            result.traffic = graph::pass_traffic(frame.compiled);
            result.transient_bytes = frame.compiled.memory.aliased_bytes;
            result.transient_bytes_unaliased = frame.compiled.memory.unaliased_bytes;
            result.transient_bytes_live = frame.compiled.memory.peak_live_bytes;
        }
    }
    result.profile = m.loop.profile();
    result.view_instances_drawn = m.view_instances, result.view_triangles_drawn = m.view_triangles;
    if (r.ground_width)
        result.profile.set_draws("ground_map", result.last_frame.casters_drawn, result.last_frame.triangles_drawn);
    if (result.view.far.active)
        result.profile.set_draws("far_field", result.view.far.casters_drawn, result.view.far.triangles_drawn);
    for (size_t k = 0; k < result.view.levels.size(); ++k) {
        const DappledFrame& level = result.view.levels[k];
        const std::string name = "level" + std::to_string(k);
        result.profile.set_draws(name, level.casters_drawn, level.triangles_drawn);
        result.profile.set_note(name + ".texels", describe_texels(level.texels));
        result.profile.set_fact(name + ".texels_rendered", double(level.texels.rendered));
        result.profile.set_fact(name + ".texels_filtered", double(level.texels.filtered));
        result.profile.set_fact(name + ".texels_kept", double(level.texels.kept));
        if (!level.active) continue;
        result.profile.set_note(name + ".method", kernel_method_name(level.method));
        result.profile.set_note(name + ".off_ground", level.off_ground.name);
    }
    if (r.view_width) result.profile.set_draws("view", m.view_instances, m.view_triangles);

    if (r.count_tiles && m.tiles_image) result.tiles = m.count_tiles();
    if (ground_image) {
        std::vector<uint8_t> bytes = vk::download_image(m.ctx, *ground_image, kCopySource);
        result.ground.width = r.ground_width;
        result.ground.height = r.ground_height;
        result.ground.values.resize(size_t(r.ground_width) * r.ground_height);
        std::memcpy(result.ground.values.data(), bytes.data(), bytes.size());
    }
    if (color_image) result.rgba = vk::download_image(m.ctx, *color_image, kCopySource);
    if (view_images) {
        const std::vector<uint8_t> mask = vk::download_image(m.ctx, view_images->mask, kCopySource);
        const std::vector<uint8_t> positions = vk::download_image(m.ctx, view_images->positions, kCopySource);
        result.view_visibility.width = r.view_width;
        result.view_visibility.height = r.view_height;
        result.view_visibility.values.resize(mask.size() / sizeof(uint16_t));
        for (size_t i = 0; i < result.view_visibility.values.size(); ++i) {
            uint16_t v;
            std::memcpy(&v, mask.data() + i * sizeof v, sizeof v);
            result.view_visibility.values[i] = float(v) / 65535.0f; // R16_UNORM
        }
        result.view_positions.resize(positions.size() / sizeof(float));
        std::memcpy(result.view_positions.data(), positions.data(), positions.size());
    }
    return result;
}

} // namespace kmr
