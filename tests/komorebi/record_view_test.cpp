// kmr::Module::record_view, the per-pixel path for a host without the render graph, against
// add_view_to_graph: the host's own depth buffer (cleared by the host's commands to one depth,
// a plane through the maple's shade, and left as the clear left it) gives the same mask
// through both paths, bit for bit; a still frame after it keeps every level; the far plane
// gives V = 1.

#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/harness/frame_submitter.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/vk/transfer.hpp"
#include "maple_scene.hpp"
#include "passes/copy_pass.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr VkExtent2D kExtent{96, 54};
// The host's depth as its clear leaves it.
const graph::ResourceState kCleared{VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
const graph::ResourceState kMaskReadable{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};

/// A host with a depth buffer of its own and a read-back image for the mask.
class DepthHost {
  public:
    explicit DepthHost(const vk::Context& ctx)
        : ctx_(ctx), executor_(ctx), frames_(ctx),
          depth_(ctx, {kExtent.width, kExtent.height, VK_FORMAT_D32_SFLOAT,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       1, "host.depth"}),
          readback_(ctx,
                    {kExtent.width, kExtent.height, ViewVisibilityPass::kMaskFormat,
                     VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1,
                     "host.readback"}) {}

    Module::HostDepth depth() const {
        return {depth_.handle(), depth_.view(), VK_FORMAT_D32_SFLOAT, depth_.desc().usage, kExtent, kCleared, {}};
    }

    /// The mask through record_view(), read back.
    std::vector<uint16_t> record_frame(Module& module, const DappledSettings& s, const Module::HostView& view,
                                       Module::RecordedView* out) {
        VkCommandBuffer cmd = frames_.begin();
        clear_depth(cmd, depth_value_);
        *out = module.record_view(cmd, s, view);
        graph::RenderGraph g;
        graph::ImportedImage mask;
        mask.image = out->image;
        mask.view = out->view;
        mask.desc = {out->extent.width, out->extent.height, ViewVisibilityPass::kMaskFormat, 1,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
        mask.initial = mask.final = kMaskReadable;
        add_readback(g, g.import_image("module.mask", mask));
        return finish(cmd, g);
    }

    /// The mask through add_view_to_graph() in the host's graph, read back.
    std::vector<uint16_t> graph_frame(Module& module, const DappledSettings& s, const Module::HostView& view) {
        VkCommandBuffer cmd = frames_.begin();
        clear_depth(cmd, depth_value_);
        graph::RenderGraph g;
        graph::ImportedImage depth;
        depth.image = depth_.handle();
        depth.view = depth_.view();
        depth.desc = {kExtent.width, kExtent.height, VK_FORMAT_D32_SFLOAT, 1, depth_.desc().usage};
        depth.initial = depth.final = kCleared;
        ViewRequest request{view, g.import_image("host.depth", depth)};
        add_readback(g, module.add_view_to_graph(g, s, request, kExtent).mask);
        return finish(cmd, g);
    }

    /// The depth buffer's values, read back from `state` (where the last frame left it).
    std::vector<float> depth_values(const vk::ImageState& state) const {
        const std::vector<uint8_t> bytes = vk::download_image(ctx_, depth_, state);
        std::vector<float> v(bytes.size() / sizeof(float));
        std::memcpy(v.data(), bytes.data(), bytes.size());
        return v;
    }

    /// Two views recorded into one command buffer, each into its own host mask; returns each
    /// mask read back.
    std::array<std::vector<uint16_t>, 2> two_views(Module& module, const DappledSettings& s,
                                                   const std::array<Module::HostView, 2>& views,
                                                   const std::array<const vk::Image*, 2>& masks,
                                                   std::array<Module::RecordedView, 2>* recorded = nullptr) {
        const graph::ResourceState sampled{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkCommandBuffer cmd = frames_.begin();
        clear_depth(cmd, depth_value_);
        for (size_t v = 0; v < 2; ++v) {
            const Module::HostMask target{masks[v]->handle(),
                                          masks[v]->view(),
                                          {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED},
                                          sampled};
            const Module::RecordedView r = module.record_view(cmd, s, views[v], target);
            EXPECT_EQ(r.view, masks[v]->view());
            EXPECT_EQ(r.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            if (recorded) (*recorded)[v] = r;
        }
        frames_.submit_and_wait();
        std::array<std::vector<uint16_t>, 2> out;
        for (size_t v = 0; v < 2; ++v) {
            const std::vector<uint8_t> bytes =
                vk::download_image(ctx_, *masks[v],
                                   {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
            out[v].resize(bytes.size() / sizeof(uint16_t));
            std::memcpy(out[v].data(), bytes.data(), bytes.size());
        }
        return out;
    }

    /// record_view() into a frame of its own; returns the submissions the module made inside it.
    uint64_t submissions_inside_record(Module& module, const DappledSettings& s, const Module::HostView& view) {
        VkCommandBuffer cmd = frames_.begin();
        clear_depth(cmd, depth_value_);
        const uint64_t before = ctx_.submissions();
        module.record_view(cmd, s, view);
        const uint64_t inside = ctx_.submissions() - before;
        frames_.submit_and_wait();
        return inside;
    }

    float depth_value_ = 0.0f;

  private:
    void clear_depth(VkCommandBuffer cmd, float value) {
        VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        // The previous frame's module passes sampled it; this frame's clear overwrites it.
        b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
        b.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.image = depth_.handle();
        b.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.imageMemoryBarrierCount = 1;
        dep.pImageMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &dep);
        const VkClearDepthStencilValue clear{value, 0};
        vkCmdClearDepthStencilImage(cmd, depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1,
                                    &b.subresourceRange);
    }

    void add_readback(graph::RenderGraph& g, graph::ImageHandle mask) {
        graph::ImportedImage imp;
        imp.image = readback_.handle();
        imp.view = readback_.view();
        imp.desc = {kExtent.width, kExtent.height, ViewVisibilityPass::kMaskFormat, 1, readback_.desc().usage};
        imp.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
        imp.final = {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
        g.mark_output(add_copy_pass(g, "readback", mask, g.import_image("readback", imp), kExtent));
    }

    std::vector<uint16_t> finish(VkCommandBuffer cmd, graph::RenderGraph& g) {
        executor_.execute(executor_.compile(g), cmd);
        frames_.submit_and_wait();
        const std::vector<uint8_t> bytes = vk::download_image(
            ctx_, readback_, {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE});
        std::vector<uint16_t> v(bytes.size() / sizeof(uint16_t));
        std::memcpy(v.data(), bytes.data(), bytes.size());
        return v;
    }

    const vk::Context& ctx_;
    graph::Executor executor_;
    FrameSubmitter frames_;
    vk::Image depth_, readback_;
};

double mean(const std::vector<uint16_t>& v) {
    double s = 0;
    for (uint16_t x : v)
        s += x / 65535.0;
    return v.empty() ? 0.0 : s / double(v.size());
}

/// The maple at eye level through `host`'s depth buffer, reversed Z, the depth one plane through
/// the point the camera looks at, facing it.
Module::HostView maple_view(DepthHost& host) {
    Module::HostView view;
    view.camera = test::eye_level_under_maple();
    view.transform = {view_projection(view.camera, double(kExtent.width) / kExtent.height, true), true};
    view.depth = host.depth();
    const glm::dvec4 clip = view.transform.view_proj * glm::dvec4(view.camera.target, 1.0);
    host.depth_value_ = float(clip.z / clip.w);
    return view;
}

} // namespace

TEST_F(GpuTest, RecordViewGivesTheGraphPathsMask) {
    Module module(*ctx, test::maple_on_ground(), sun::ShapeDesc{});
    DepthHost host(*ctx);
    const Module::HostView view = maple_view(host);
    DappledSettings s; // still wind, sun 60 degrees south

    const std::vector<uint16_t> through_graph = host.graph_frame(module, s, view);
    module.invalidate(); // computed again, not kept
    Module::RecordedView recorded;
    const std::vector<uint16_t> through_record = host.record_frame(module, s, view, &recorded);
    ASSERT_EQ(through_record.size(), size_t(kExtent.width) * kExtent.height);
    EXPECT_TRUE(recorded.sun.up);
    EXPECT_GE(recorded.levels, 1u);
    EXPECT_EQ(recorded.levels_reused, 0u);
    EXPECT_EQ(through_record, through_graph);
    // The plane runs through the crown's shade and out of it: some shade, some sun.
    const double m = mean(through_record);
    std::printf("[ measured ] mean V over the plane: %.3f\n", m);
    EXPECT_GT(m, 0.05);
    EXPECT_LT(m, 0.95);

    // What ran, per level: the method auto chose and how off-ground receivers were evaluated.
    ASSERT_EQ(recorded.level_reports.size(), recorded.levels);
    for (const Module::LevelReport& level : recorded.level_reports) {
        EXPECT_NE(level.method, KernelMethod::Auto) << "auto is resolved";
        EXPECT_FALSE(level.off_ground.empty());
        EXPECT_FALSE(level.reused);
        EXPECT_GT(level.texels.rendered, 0u);
    }

    Module::RecordedView still;
    EXPECT_EQ(host.record_frame(module, s, view, &still), through_record);
    EXPECT_EQ(still.levels_reused, still.levels);
    for (const Module::LevelReport& level : still.level_reports)
        EXPECT_TRUE(level.reused && level.texels.rendered == 0);
    // The passes of the view recorded before, which the GPU has finished, by timestamps.
    EXPECT_GT(still.timings.frame, 0u);
    bool visibility_timed = false;
    for (const graph::PassTiming& pass : still.timings.passes)
        visibility_timed |= pass.name == "view_visibility";
    EXPECT_TRUE(visibility_timed);

    host.depth_value_ = 0.0f; // reversed Z: the far plane, sky everywhere
    Module::RecordedView sky;
    for (uint16_t v : host.record_frame(module, s, view, &sky))
        ASSERT_EQ(v, 65535);
}

TEST_F(GpuTest, RecordViewHandsTheDepthBackAsTheHostWantsIt) {
    // A host whose lit pass tests against the depth read-only: it asks for it back in
    // DEPTH_READ_ONLY_OPTIMAL, visible to both fragment-test stages. Reading it from that
    // layout passes validation (which tracks the layout the module left) and finds the host's
    // depth untouched.
    Module module(*ctx, test::maple_on_ground(), sun::ShapeDesc{});
    DepthHost host(*ctx);
    Module::HostView view = maple_view(host);
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    view.depth.wanted_back = graph::ResourceState{tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                                                  VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
    host.depth_value_ = 0.25f;
    Module::RecordedView recorded;
    host.record_frame(module, DappledSettings{}, view, &recorded);
    const std::vector<float> depth = host.depth_values(
        {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT});
    ASSERT_EQ(depth.size(), size_t(kExtent.width) * kExtent.height);
    for (float d : depth)
        ASSERT_EQ(d, 0.25f);
    EXPECT_EQ(ctx->messages().total(), 0u);
}

TEST_F(GpuTest, RecordCallsSubmitNothingAndWaitForNothing) {
    // Every method built on its first frame, separable's decomposition rebuilt for a new rank
    // and the span tables grown for a low sun's long kernels: what they upload is recorded into
    // the frame's own command buffer (komorebi.uploads), never submitted on the host's queue.
    Module module(*ctx, test::maple_on_ground(), sun::ShapeDesc{});
    DepthHost host(*ctx);
    const Module::HostView view = maple_view(host);
    DappledSettings s;
    for (KernelMethod m : {KernelMethod::Sat, KernelMethod::Brute, KernelMethod::Layered, KernelMethod::Pcss,
                           KernelMethod::Separable, KernelMethod::Hard}) {
        s.method = m;
        EXPECT_EQ(host.submissions_inside_record(module, s, view), 0u) << kernel_method_name(m);
    }
    s.separable.rank = 2;
    EXPECT_EQ(host.submissions_inside_record(module, s, view), 0u) << "a new rank";
    s.method = KernelMethod::Sat;
    s.sun_elevation_deg = 20; // longer kernels: wider span tables
    EXPECT_EQ(host.submissions_inside_record(module, s, view), 0u) << "grown span tables";
    const uint64_t before = ctx->submissions();
    ctx->submit_and_wait([](VkCommandBuffer) {});
    EXPECT_EQ(ctx->submissions(), before + 1) << "the count counts";
    EXPECT_EQ(ctx->messages().total(), 0u);
}

TEST_F(GpuTest, TwoViewsAFrameWriteTheHostsOwnMasks) {
    // A split screen: two cameras in one command buffer, each with its own slot (its kept
    // levels, its buffers) and its own mask, which the host owns and knew before recording.
    // Each mask is what the view alone gives through the module's own mask, and a still second
    // frame reuses both cameras' levels.
    Module module(*ctx, test::maple_on_ground(), sun::ShapeDesc{});
    DepthHost host(*ctx);
    std::array<Module::HostView, 2> views = {maple_view(host), maple_view(host)};
    views[1].slot = 1;
    views[1].camera.position += glm::dvec3(0.7, 0.0, -0.4); // the second player, beside the first
    views[1].camera.target += glm::dvec3(0.7, 0.0, -0.4);
    views[1].transform.view_proj = view_projection(views[1].camera, double(kExtent.width) / kExtent.height, true);
    const vk::ImageDesc desc{kExtent.width,
                             kExtent.height,
                             kViewMaskFormat,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             1,
                             "host.mask"};
    const vk::Image mask_a(*ctx, desc), mask_b(*ctx, desc);
    const DappledSettings s;
    const std::array<std::vector<uint16_t>, 2> both = host.two_views(module, s, views, {&mask_a, &mask_b});
    std::array<Module::RecordedView, 2> again;
    EXPECT_EQ(host.two_views(module, s, views, {&mask_a, &mask_b}, &again), both);
    for (const Module::RecordedView& r : again)
        EXPECT_EQ(r.levels_reused, r.levels) << "each camera keeps its own levels";
    EXPECT_EQ(ctx->messages().total(), 0u);
    Module::RecordedView alone;
    module.invalidate();
    const std::vector<uint16_t> a = host.record_frame(module, s, views[0], &alone);
    module.invalidate();
    const std::vector<uint16_t> b = host.record_frame(module, s, views[1], &alone);
    EXPECT_EQ(both[0], a);
    EXPECT_EQ(both[1], b);
    EXPECT_NE(a, b) << "the two cameras see different light";
    EXPECT_EQ(ctx->messages().total(), 0u);

    views[1].slot = kMaxViewSlots;
    EXPECT_THROW(module.record_view(VK_NULL_HANDLE, s, views[1]), InputError);
    try {
        module.record_view(VK_NULL_HANDLE, s, views[0], Module::HostMask{});
        FAIL() << "a host mask without an image accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mask needs an image"), std::string::npos) << e.what();
    }
}

TEST_F(GpuTest, AHostsOwnVertexBufferMovesTheCastersItDraws) {
    // A host that animates its leaves in its own buffer: here every leaf vertex 0.3 m east.
    // The module drawing that buffer gives the light of a maple whose leaves stand 0.3 m
    // east, and not the light of the maple at rest.
    const scene::Scene rest = test::maple_on_ground();
    const size_t leaves = 1; // procedural_tree: "<name>/wood", then "<name>/leaves"
    ASSERT_EQ(rest.meshes[leaves].name, "maple/leaves");
    scene::Scene moved = rest;
    for (glm::vec3& p : moved.meshes[leaves].positions)
        p.x += 0.3f;
    for (scene::WindVertex& w : moved.meshes[leaves].wind)
        w.pivot.x += 0.3f;

    DepthHost host(*ctx);
    const Module::HostView view = maple_view(host);
    const DappledSettings s;
    Module::RecordedView r;
    Module with_moved_leaves(*ctx, moved, sun::ShapeDesc{});
    const std::vector<uint16_t> truth = host.record_frame(with_moved_leaves, s, view, &r);

    Module module(*ctx, rest, sun::ShapeDesc{});
    const std::vector<uint16_t> at_rest = host.record_frame(module, s, view, &r);
    std::vector<CasterVertexGpu> records = module.vertex_records(rest.meshes[leaves]);
    for (CasterVertexGpu& v : records)
        v.position.x += 0.3f, v.pivot.x += 0.3f;
    const VkDeviceSize bytes = records.size() * sizeof(CasterVertexGpu);
    const vk::Buffer buffer(*ctx, {bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true, "host.leaves"});
    std::memcpy(buffer.mapped(), records.data(), bytes);
    module.use_host_vertices(leaves, {buffer.handle(), 0, 0.5f});
    const std::vector<uint16_t> drawn = host.record_frame(module, s, view, &r);

    auto mean_abs = [](const std::vector<uint16_t>& a, const std::vector<uint16_t>& b) {
        double sum = 0;
        for (size_t i = 0; i < a.size(); ++i)
            sum += std::abs(double(a[i]) - double(b[i])) / 65535.0;
        return sum / double(a.size());
    };
    const double off_truth = mean_abs(drawn, truth), off_rest = mean_abs(at_rest, truth);
    std::printf("[ measured ] mean |dV| against the moved maple: the host's buffer %.4f, the maple at rest %.4f\n",
                off_truth, off_rest);
    EXPECT_LT(off_truth, 0.005) << "the host's motion reaches the sun rasters";
    EXPECT_GT(off_rest, 5.0 * off_truth) << "a 0.3 m shift of the leaves shows";
    EXPECT_THROW(module.use_host_vertices(leaves, {VK_NULL_HANDLE, 0, 0.5f}), InputError);
    EXPECT_THROW(module.use_host_vertices(99, {buffer.handle(), 0, 0.5f}), InputError);
    EXPECT_EQ(ctx->messages().total(), 0u);
}

TEST_F(GpuTest, RecordViewRejectsAMissingDepthBuffer) {
    Module module(*ctx, test::maple_on_ground(), sun::ShapeDesc{});
    FrameSubmitter frames(*ctx);
    Module::HostView view;
    VkCommandBuffer cmd = frames.begin();
    try {
        module.record_view(cmd, DappledSettings{}, view);
        FAIL() << "no depth buffer accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("depth buffer"), std::string::npos) << e.what();
    }
    DepthHost host(*ctx);
    view.depth = host.depth();
    view.depth.as_left.layout = VK_IMAGE_LAYOUT_UNDEFINED; // "whatever": the depth would be lost
    try {
        module.record_view(cmd, DappledSettings{}, view);
        FAIL() << "an UNDEFINED depth accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("as_left.layout is UNDEFINED"), std::string::npos) << e.what();
    }
    frames.submit_and_wait();
}
