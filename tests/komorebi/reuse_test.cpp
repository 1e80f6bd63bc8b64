// The "nothing changed" skip rule of kmr::Module: a frame whose settings equal the last
// computed frame's records no module pass and hands out the kept visibility bit for bit;
// changing the sun, the wind, the receivers or the casters (or invalidate()) makes the
// module work again.

#include "gpu_test.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_submitter.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"
#include "passes/copy_pass.hpp"
#include "passes/sun_kernel_pass.hpp"

#include <algorithm>
#include <cstring>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

/// One frame as the host saw it: what the module said, which passes ran, and V read back.
struct HostFrame {
    bool reused = false;
    bool mapped = false;
    VkImage image = VK_NULL_HANDLE;  ///< record(): the image handed out
    std::vector<std::string> passes; ///< timed passes of the host's graph, in order
    std::vector<float> v;

    bool ran_module_pass() const {
        return std::any_of(passes.begin(), passes.end(),
                           [](const std::string& p) { return p.rfind("sun", 0) == 0 || p.rfind("kernel", 0) == 0; });
    }
};

/// A host that calls the module every frame, through the render graph or record(), and
/// copies the visibility it gets into an image of its own to read it back.
class Host {
  public:
    Host(const vk::Context& ctx, Module& module) : ctx_(ctx), module_(module), executor_(ctx), frames_(ctx) {}

    HostFrame graph_frame(const DappledSettings& s) {
        HostFrame out;
        graph::RenderGraph g;
        const Module::GraphFrame f = module_.add_to_graph(g, s);
        out.reused = f.reused;
        out.mapped = f.mapped;
        if (f.mapped) add_readback(g, f.visibility, f.light_space.width, f.light_space.height);
        submit(g, nullptr);
        out.passes = passes_;
        if (f.mapped) out.v = download();
        return out;
    }

    HostFrame record_frame(const DappledSettings& s) {
        HostFrame out;
        Module::RecordedFrame f;
        graph::RenderGraph g;
        submit(g, [&](VkCommandBuffer cmd) {
            f = module_.record(cmd, s);
            // The host's own graph after the module's commands: it reads the handed-out image.
            graph::ImportedImage imp;
            imp.image = f.image;
            imp.view = f.view;
            imp.desc = {f.extent.width, f.extent.height, SunKernelPass::kVisibilityFormat, 1,
                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
            imp.initial =
                imp.final = {kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            add_readback(g, g.import_image("module_output", imp), f.extent.width, f.extent.height);
        });
        out.reused = f.reused;
        out.mapped = f.mapped;
        out.image = f.image;
        out.v = download();
        return out;
    }

  private:
    /// Copies `v` into readback_ (made to size).
    void add_readback(graph::RenderGraph& g, graph::ImageHandle v, uint32_t w, uint32_t h) {
        if (!readback_ || readback_->desc().width != w || readback_->desc().height != h)
            readback_ = std::make_unique<vk::Image>(ctx_, vk::ImageDesc{w, h, SunKernelPass::kVisibilityFormat,
                                                                        VK_IMAGE_USAGE_STORAGE_BIT |
                                                                            VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                                            VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                                        1, "test.readback"});
        graph::ImportedImage imp;
        imp.image = readback_->handle();
        imp.view = readback_->view();
        imp.desc = {w, h, SunKernelPass::kVisibilityFormat, 1, readback_->desc().usage};
        imp.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
        imp.final = {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
        g.mark_output(add_copy_pass(g, "readback", v, g.import_image("readback", imp), {w, h}));
    }

    template <typename Before> void submit(graph::RenderGraph& g, Before before) {
        VkCommandBuffer cmd = frames_.begin();
        if constexpr (!std::is_same_v<Before, std::nullptr_t>) before(cmd);
        executor_.execute(executor_.compile(g), cmd);
        frames_.submit_and_wait();
        // The frame has finished: these are its timestamps, one per pass that ran.
        const graph::FrameTimings& t = executor_.timings();
        EXPECT_EQ(t.frame, executor_.frame());
        passes_.clear();
        for (const graph::PassTiming& p : t.passes)
            passes_.push_back(p.name);
    }

    std::vector<float> download() const {
        const std::vector<uint8_t> bytes = vk::download_image(
            ctx_, *readback_, {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE});
        std::vector<float> v(bytes.size() / sizeof(float));
        std::memcpy(v.data(), bytes.data(), bytes.size());
        return v;
    }

    const vk::Context& ctx_;
    Module& module_;
    graph::Executor executor_;
    FrameSubmitter frames_;
    std::unique_ptr<vk::Image> readback_;
    std::vector<std::string> passes_;
};

// A plate 2 m up with a 1 cm hole where the ray from the receivers' centre toward a sun at
// 80 degrees in the south passes: z = 2 m / tan 80 deg.
scene::Scene plate(float offset_x) {
    return scene::pinhole_plate(2.0f, 0.5f, {scene::HoleShape::Circle, 0.01f, offset_x, 0.3527f});
}

DappledSettings still_settings() {
    DappledSettings s;
    s.sun_elevation_deg = 80;
    s.sun_azimuth_deg = 180;
    s.receivers = {-0.03, -0.03, 0.03, 0.03};
    s.ground_texel = 0.06 / 48;
    s.wind.dir_strength = {1, 0, 0, 0}; // strength 0: still
    return s;
}

} // namespace

TEST_F(GpuTest, NothingChangedReusesTheVisibilityInTheGraph) {
    Module module(*ctx, plate(0), sun::ShapeDesc{});
    Host host(*ctx, module);
    DappledSettings s = still_settings();

    const HostFrame first = host.graph_frame(s);
    ASSERT_TRUE(first.mapped);
    EXPECT_FALSE(first.reused);
    EXPECT_TRUE(first.ran_module_pass());
    ASSERT_FALSE(first.v.empty());
    EXPECT_GT(*std::max_element(first.v.begin(), first.v.end()), 0.2f)
        << "the sun image of the hole (peak (1 cm / 1.9 cm)^2)";

    const HostFrame second = host.graph_frame(s);
    EXPECT_TRUE(second.reused);
    EXPECT_TRUE(second.mapped);
    // No module pass in the host's graph: zero module GPU time; only the host's copy ran.
    EXPECT_FALSE(second.ran_module_pass());
    EXPECT_EQ(second.passes, std::vector<std::string>{"readback"});
    EXPECT_EQ(second.v, first.v) << "the kept visibility, bit for bit";

    s.wind.time_gust.x = 12.5f; // a still wind at another time moves nothing
    EXPECT_TRUE(host.graph_frame(s).reused);

    s.sun_elevation_deg = 80.5; // the sun moved: the spot moves 2 cm
    const HostFrame moved = host.graph_frame(s);
    EXPECT_FALSE(moved.reused);
    EXPECT_TRUE(moved.ran_module_pass());
    EXPECT_NE(moved.v, first.v);
    const HostFrame again = host.graph_frame(s);
    EXPECT_TRUE(again.reused);
    EXPECT_EQ(again.v, moved.v);

    DappledSettings windy = s;
    windy.wind.dir_strength.z = 1.0f;
    for (float t : {1.0f, 1.1f}) { // the wind blows: every frame is new
        windy.wind.time_gust.x = t;
        EXPECT_FALSE(host.graph_frame(windy).reused);
    }

    DappledSettings rect = s;
    rect.receivers.x1 += 0.01;
    EXPECT_FALSE(host.graph_frame(rect).reused);
    EXPECT_TRUE(host.graph_frame(rect).reused);

    module.set_casters(plate(0.004f)); // the casters moved
    const HostFrame recast = host.graph_frame(rect);
    EXPECT_FALSE(recast.reused);
    EXPECT_TRUE(recast.ran_module_pass());
    module.invalidate();
    const HostFrame invalidated = host.graph_frame(rect);
    EXPECT_FALSE(invalidated.reused);
    EXPECT_EQ(invalidated.v, recast.v) << "recomputed from the same inputs";

    DappledSettings off = rect;
    off.skip_unneeded = false; // the rules off: never reused
    host.graph_frame(off);
    EXPECT_FALSE(host.graph_frame(off).reused);
}

TEST_F(GpuTest, NothingChangedRecordsNothingAndHandsOutTheKeptImage) {
    Module module(*ctx, plate(0), sun::ShapeDesc{});
    Host host(*ctx, module);
    DappledSettings s = still_settings();

    const HostFrame first = host.record_frame(s);
    ASSERT_TRUE(first.mapped);
    EXPECT_FALSE(first.reused);
    EXPECT_GT(*std::max_element(first.v.begin(), first.v.end()), 0.2f)
        << "the sun image of the hole (peak (1 cm / 1.9 cm)^2)";
    const HostFrame second = host.record_frame(s);
    EXPECT_TRUE(second.reused);
    EXPECT_EQ(second.image, first.image) << "the kept image, not the next one in turn";
    EXPECT_EQ(second.v, first.v);

    s.sun_azimuth_deg = 181;
    const HostFrame moved = host.record_frame(s);
    EXPECT_FALSE(moved.reused);
    EXPECT_NE(moved.image, first.image) << "a computed frame writes the next image in turn";
    EXPECT_NE(moved.v, first.v);
    // Back to the first settings: computed again (only the last frame is kept), same V.
    s.sun_azimuth_deg = 180;
    const HostFrame back = host.record_frame(s);
    EXPECT_FALSE(back.reused);
    EXPECT_EQ(back.v, first.v);
}
