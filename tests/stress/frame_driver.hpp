#pragma once
// Drives the module's frame graph one frame at a time for the stress suite, and can read
// back every image the dappled-light passes expose (sun map, nearest/farthest caster depth,
// light-space V) besides the ground map, so invariants are checked on each pass's output,
// not only the last one.

#include "komorebi/graph/executor.hpp"
#include "komorebi/harness/frame_loop.hpp"
#include "komorebi/harness/lighting_pass.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace kmr::test {

/// One channel-interleaved float image read back from the GPU.
struct PassImage {
    std::string name;
    uint32_t width = 0, height = 0, channels = 1;
    std::vector<float> values;
};

/// What one frame produced.
struct FrameOutputs {
    DappledFrame frame;
    PassImage ground;              ///< W x H V on the ground raster
    std::vector<PassImage> passes; ///< sun map, nearest, light-space V (active frames, when asked)
};

class FrameDriver {
  public:
    FrameDriver(const vk::Context& ctx, const scene::Scene& scene, const sun::Shape& shape, glm::dvec3 origin)
        : ctx_(ctx), module_(ctx, scene, shape.desc(), origin), lighting_(ctx, module_) {}

    /// Lit view of `view` pixels a side added to every frame from now on (0: none).
    void set_view(uint32_t view) {
        view_.reset();
        if (view)
            view_ = std::make_unique<vk::Image>(
                ctx_,
                vk::ImageDesc{view, view, LightingPass::kColorFormat,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1, "stress.view"});
    }

    /// Renders one frame into a W x H ground map; reads every pass's image back when asked.
    FrameOutputs run(const DappledSettings& settings, uint32_t width, uint32_t height, bool read_passes = true) {
        if (!ground_ || ground_->desc().width != width || ground_->desc().height != height) {
            ground_.reset();
            ground_ = std::make_unique<vk::Image>(ctx_, vk::ImageDesc{width, height, GroundMapPass::kFormat,
                                                                      VK_IMAGE_USAGE_STORAGE_BIT |
                                                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                                          VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                                      1, "stress.ground"});
        }
        FrameOutputs out;
        module_.invalidate(); // every frame computed: the suite stresses the passes
        std::vector<std::unique_ptr<vk::Buffer>> buffers;
        std::vector<PassImage> images;
        // Recorded and submitted into the one command buffer, as an engine's frame loop does
        // (Context::submit_and_wait allocates a fresh one, which the synchronization validation
        // layer remembers: ~6 kB a frame).
        loop_.run([&](graph::RenderGraph& g) {
            const Module::GraphFrame frame = module_.add_to_graph(g, settings);
            out.frame = frame.passes;
            graph::ImportedImage imp;
            imp.image = ground_->handle();
            imp.view = ground_->view();
            imp.desc = {width, height, GroundMapPass::kFormat, 1, ground_->desc().usage};
            imp.initial = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
            imp.final = {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_GENERAL};
            graph::ImageHandle ground = g.import_image("ground", imp);
            ground = module_.add_ground_map(g, frame, settings.receivers, ground);
            if (view_) {
                graph::ImportedImage v = imp;
                v.image = view_->handle();
                v.view = view_->view();
                v.desc = {view_->desc().width, view_->desc().height, LightingPass::kColorFormat, 1,
                          view_->desc().usage};
                LitViewRequest view;
                view.settings = settings;
                g.mark_output(add_lit_view(g, module_, lighting_, view, g.import_image("view", v),
                                           {v.desc.width, v.desc.height}, frame_index_)
                                  .color);
            }
            ++frame_index_;

            auto read_back = [&](graph::ImageHandle h, std::string name, uint32_t w, uint32_t hh, uint32_t channels) {
                const VkDeviceSize bytes = VkDeviceSize(w) * hh * channels * 4;
                // The ground's read-back buffer is kept from frame to frame, so a soak's allocation
                // counts are the module's own.
                if (name == "ground" && ground_readback_ && ground_readback_->size() == bytes) {
                    buffers.push_back(std::move(ground_readback_));
                } else {
                    buffers.push_back(
                        std::make_unique<vk::Buffer>(ctx_, vk::BufferDesc{bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                                                                          "stress.readback." + name}));
                }
                images.push_back({std::move(name), w, hh, channels, {}});
                g.add_pass(
                    "readback." + images.back().name, graph::PassKind::Transfer,
                    [&](graph::PassBuilder& b) {
                        b.transfer_src(h);
                        b.side_effect();
                    },
                    [h, buffer = buffers.back()->handle(), w, hh](graph::PassContext& c) {
                        VkBufferImageCopy region{};
                        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                        region.imageExtent = {w, hh, 1};
                        vkCmdCopyImageToBuffer(c.cmd(), c.image(h), c.layout(h), buffer, 1, &region);
                        vk::memory_barrier(c.cmd(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
                    });
            };
            read_back(ground, "ground", width, height, 1);
            if (read_passes && out.frame.active) {
                const uint32_t w = out.frame.ls.width, h = out.frame.ls.height;
                read_back(out.frame.sun_map, "sun_map", w, h, 4);
                read_back(out.frame.nearest, "nearest", w, h, 2);
                read_back(out.frame.visibility, "visibility", w, h, 1);
            }
        });
        for (size_t i = 0; i < images.size(); ++i) {
            images[i].values.resize(size_t(images[i].width) * images[i].height * images[i].channels);
            std::memcpy(images[i].values.data(), buffers[i]->mapped(), images[i].values.size() * 4);
        }
        out.ground = std::move(images.front());
        ground_readback_ = std::move(buffers.front());
        out.passes.assign(std::make_move_iterator(images.begin() + 1), std::make_move_iterator(images.end()));
        return out;
    }

  private:
    const vk::Context& ctx_;
    Module module_;
    LightingPass lighting_;
    FrameLoop loop_{ctx_, false, false};
    std::unique_ptr<vk::Image> ground_, view_;
    std::unique_ptr<vk::Buffer> ground_readback_;
    uint64_t frame_index_ = 0;
};

/// Values of a pass image that are NaN or infinite.
inline size_t non_finite(const PassImage& image) {
    size_t n = 0;
    for (float v : image.values)
        n += std::isfinite(v) ? 0 : 1;
    return n;
}

/// The invariants every frame must keep: no NaN or Inf in any pass's output, 0 <= V <= 1 in
/// light space and on the ground. `what` names the case in failure messages.
inline void expect_invariants(const FrameOutputs& out, const std::string& what) {
    EXPECT_EQ(non_finite(out.ground), 0u) << what << ": ground map";
    size_t outside = 0;
    for (float v : out.ground.values)
        outside += v >= 0.0f && v <= 1.0f ? 0 : 1;
    EXPECT_EQ(outside, 0u) << what << ": ground V outside [0, 1]";
    for (const PassImage& p : out.passes) {
        EXPECT_EQ(non_finite(p), 0u) << what << ": " << p.name;
        if (p.name != "visibility") continue;
        size_t bad = 0;
        for (float v : p.values)
            bad += v >= 0.0f && v <= 1.0f ? 0 : 1;
        EXPECT_EQ(bad, 0u) << what << ": light-space V outside [0, 1]";
    }
}

inline double mean(const std::vector<float>& v) {
    double s = 0;
    for (float x : v)
        s += x;
    return v.empty() ? 0.0 : s / double(v.size());
}

/// Largest |a - b| (huge when the sizes differ).
inline double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
    double m = a.size() == b.size() ? 0.0 : 1e30;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        m = std::max(m, std::abs(double(a[i]) - b[i]));
    return m;
}

/// A field of /proc/self/status in kB (VmRSS, VmHWM), 0 if absent.
inline long proc_status_kb(const char* field) {
    std::ifstream f("/proc/self/status");
    std::string line;
    const std::string key = std::string(field) + ":";
    while (std::getline(f, line))
        if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
    return 0;
}

} // namespace kmr::test
