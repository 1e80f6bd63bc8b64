// The executor on a real device, under validation and synchronization validation: every
// barrier the graph derives must satisfy the layers, and the pixels must come out right.

#include "gpu_test.hpp"
#include "komorebi/graph/dump.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/vk/resources.hpp"
#include "vk_test_util.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

using namespace kmr;
using namespace kmr::graph;
using kmr::graph::test::compute_pipeline;
using kmr::graph::test::image_write;
using kmr::graph::test::triangle_pipeline;

namespace {

/// A host-visible buffer the graph copies results into; the host reads it after the frame.
struct Readback {
    vk::Buffer buffer;
    Readback(const vk::Context& ctx, VkDeviceSize size)
        : buffer(ctx, {size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "readback"}) {}
    BufferHandle import(RenderGraph& g) const {
        ImportedBuffer b;
        b.buffer = buffer.handle();
        b.desc = {buffer.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT};
        b.initial = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        b.final = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
        return g.import_buffer("readback", b);
    }
    template <typename T> std::vector<T> values(size_t count) const {
        std::vector<T> out(count);
        std::memcpy(out.data(), buffer.mapped(), count * sizeof(T));
        return out;
    }
};

/// A transfer pass copying mip 0 of `image` into `readback`, which becomes an output.
void add_copy_pass(RenderGraph& g, ImageHandle image, BufferHandle readback) {
    struct Copy {
        ImageHandle image;
        BufferHandle readback;
    };
    const Copy& copy = g.add_pass<Copy>(
        "copy_out", PassKind::Transfer,
        [&](PassBuilder& b, Copy& d) {
            d.image = image;
            b.transfer_src(d.image);
            d.readback = b.transfer_dst(readback);
        },
        [](const Copy& d, PassContext& ctx) {
            VkExtent2D e = ctx.extent(d.image);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {e.width, e.height, 1};
            vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(d.image), ctx.layout(d.image), ctx.buffer(d.readback), 1,
                                   &region);
        });
    g.mark_output(copy.readback);
}

void dispatch(PassContext& ctx, const vk::Context& vkctx, const vk::Pipeline& pipeline,
              const std::vector<VkWriteDescriptorSet>& writes, VkExtent2D extent) {
    vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline.get());
    vkctx.push_descriptors(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout.get(), 0, writes);
    vkCmdDispatch(ctx.cmd(), (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
}

class GraphExecutorTest : public kmr::test::GpuTest {};

} // namespace

TEST_F(GraphExecutorTest, TransferClearThenReadBackAndCacheAcrossFrames) {
    Readback readback(*ctx, 32 * 32 * 4);
    Executor executor(*ctx);
    for (int frame = 0; frame < 8; ++frame) {
        // Frame 3 changes the graph's shape; then the two shapes alternate, as a cascade level
        // computed on alternate frames makes them: both keep their transients, nothing rebuilds.
        const uint32_t size = frame < 3 || frame % 2 == 0 ? 16 : 32;
        const float value = 0.25f * float(frame);
        RenderGraph g;
        BufferHandle rb = readback.import(g);
        ImageHandle target;
        g.add_pass(
            "clear", PassKind::Transfer,
            [&](PassBuilder& b) {
                target = b.transfer_dst(b.create_image("target", {size, size, VK_FORMAT_R32_SFLOAT}));
            },
            [&](PassContext& c) {
                VkClearColorValue color{{value, 0, 0, 0}};
                VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(c.cmd(), c.image(target), c.layout(target), &color, 1, &range);
            });
        add_copy_pass(g, target, rb);
        CompiledGraph compiled = executor.compile(g);
        ctx->submit_and_wait([&](VkCommandBuffer cmd) {
            executor.execute(compiled, cmd);
            // Recorded, not yet run: its timings cannot be there.
            EXPECT_LT(executor.timings().frame, executor.frame());
        });
        // Finished: its timings are, without waiting for later frames.
        EXPECT_EQ(executor.timings().frame, executor.frame());

        std::vector<float> texels = readback.values<float>(size * size);
        for (uint32_t i = 0; i < size * size; ++i)
            ASSERT_EQ(texels[i], value) << "frame " << frame << " texel " << i;
        EXPECT_EQ(executor.rebuilds(), frame < 3 ? 1u : 2u) << "frame " << frame;
    }
    const FrameTimings& t = executor.timings();
    EXPECT_EQ(t.frame, 8u);
    EXPECT_EQ(executor.lost_timings(), 0u);
    ASSERT_EQ(t.passes.size(), 2u);
    EXPECT_EQ(t.passes[0].name, "clear");
    EXPECT_EQ(t.passes[1].name, "copy_out");
    for (const PassTiming& p : t.passes)
        EXPECT_GE(p.gpu_ms, 0.0);
}

namespace {

struct ChainPipelines {
    vk::Pipeline gradient, transform;
    explicit ChainPipelines(const vk::Context& ctx)
        : gradient(vk::create_compute_pipeline(
              ctx, "selftest_gradient.comp",
              {vk::binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)}, sizeof(float))),
          transform(compute_pipeline(ctx, "graph_transform.comp",
                                     {vk::binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT),
                                      vk::binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)})) {
    }
};

// gradient (embedded selftest shader) -> transform -> transform -> copy. The third image
// has the first one's description and lifetime after it, so they share memory. The
// compiled graph holds everything its passes need (Filament's Data form), so it outlives
// this function.
CompiledGraph chain_graph(const vk::Context& vkctx, const Executor& executor, const ChainPipelines& pipes,
                          const Readback& readback, uint32_t w, uint32_t h) {
    const ImageDesc desc{w, h, VK_FORMAT_R32_SFLOAT};
    RenderGraph g;
    BufferHandle rb = readback.import(g);
    struct Gradient {
        ImageHandle out;
    };
    const Gradient& gradient = g.add_pass<Gradient>(
        "gradient", PassKind::Compute,
        [&](PassBuilder& b, Gradient& d) { d.out = b.write_storage(b.create_image("a", desc)); },
        [&vkctx, &pipes, w, h](const Gradient& d, PassContext& ctx) {
            VkDescriptorImageInfo info{VK_NULL_HANDLE, ctx.view(d.out), ctx.layout(d.out)};
            const vk::Pipeline& p = pipes.gradient;
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline.get());
            vkctx.push_descriptors(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, p.layout.get(), 0,
                                   {image_write(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &info)});
            const float offset = 0.5f;
            vkCmdPushConstants(ctx.cmd(), p.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof offset, &offset);
            vkCmdDispatch(ctx.cmd(), (w + 7) / 8, (h + 7) / 8, 1);
        });
    struct Transform {
        ImageHandle in, out;
    };
    auto add_transform = [&](const char* name, ImageHandle in, const char* result) {
        return g
            .add_pass<Transform>(
                name, PassKind::Compute,
                [&](PassBuilder& b, Transform& d) {
                    d.in = in;
                    b.read_storage(d.in);
                    d.out = b.write_storage(b.create_image(result, desc));
                },
                [&vkctx, &pipes](const Transform& d, PassContext& ctx) {
                    VkDescriptorImageInfo src{VK_NULL_HANDLE, ctx.view(d.in), ctx.layout(d.in)};
                    VkDescriptorImageInfo dst{VK_NULL_HANDLE, ctx.view(d.out), ctx.layout(d.out)};
                    dispatch(ctx, vkctx, pipes.transform,
                             {image_write(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &src),
                              image_write(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &dst)},
                             ctx.extent(d.out));
                })
            .out;
    };
    ImageHandle b = add_transform("transform1", gradient.out, "b");
    ImageHandle c = add_transform("transform2", b, "c");
    add_copy_pass(g, c, rb);
    return executor.compile(g);
}

void compute_chain(const vk::Context& vkctx, Executor& executor, const Readback& readback, uint32_t w, uint32_t h,
                   CompiledGraph* out = nullptr, const std::function<void(CompiledGraph&)>& tamper = {}) {
    ChainPipelines pipes(vkctx);
    CompiledGraph compiled = chain_graph(vkctx, executor, pipes, readback, w, h);
    if (tamper) tamper(compiled);
    vkctx.submit_and_wait([&](VkCommandBuffer cmd) { executor.execute(compiled, cmd); });
    if (out) *out = std::move(compiled);
}

void expect_chain_result(const Readback& readback, uint32_t w, uint32_t h) {
    std::vector<float> v = readback.values<float>(w * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const float g = float(x + w * y) + 0.5f;
            ASSERT_EQ(v[y * w + x], 2.0f * (2.0f * g + 1.0f) + 1.0f) << x << "," << y;
        }
}

} // namespace

TEST_F(GraphExecutorTest, ComputeWritesStorageImageThatComputeReads) {
    const uint32_t w = 21, h = 13;
    Readback readback(*ctx, w * h * 4);
    Executor executor(*ctx);
    for (int frame = 0; frame < 3; ++frame) {
        CompiledGraph compiled;
        compute_chain(*ctx, executor, readback, w, h, &compiled);
        // 'a' and 'c' alias: same description, disjoint lifetimes.
        EXPECT_EQ(compiled.resources[compiled.find_resource("a")].block,
                  compiled.resources[compiled.find_resource("c")].block)
            << to_text(compiled);
        EXPECT_LT(compiled.memory.aliased_bytes, compiled.memory.unaliased_bytes);

        expect_chain_result(readback, w, h);
    }
    EXPECT_EQ(executor.rebuilds(), 1u);
    const FrameTimings& t = executor.timings();
    EXPECT_GE(t.frame, 2u);
    ASSERT_EQ(t.passes.size(), 4u);
    EXPECT_EQ(t.passes[1].name, "transform1");
}

TEST_F(GraphExecutorTest, SerializeEverythingSwitchStaysCorrect) {
    const uint32_t w = 16, h = 8;
    Readback readback(*ctx, w * h * 4);
    ExecutorOptions options;
    options.serialize_everything = true;
    Executor executor(*ctx, options);
    CompiledGraph compiled;
    compute_chain(*ctx, executor, readback, w, h, &compiled);
    EXPECT_TRUE(compiled.serialized);
    expect_chain_result(readback, w, h);
}

TEST_F(GraphExecutorTest, FramesInFlightReuseTransientsWithoutWaiting) {
    // Three frames submitted back to back with no wait or semaphore between them: the
    // cached transients are reused while earlier frames may still run, so each block's
    // first use must wait for its last use in the previous frame.
    const uint32_t w = 16, h = 8, frames = 3;
    ChainPipelines pipes(*ctx);
    std::vector<std::unique_ptr<Readback>> readbacks;
    for (uint32_t f = 0; f < frames; ++f)
        readbacks.push_back(std::make_unique<Readback>(*ctx, w * h * 4));
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.queueFamilyIndex = ctx->queue_family();
    VkCommandPool pool = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateCommandPool(ctx->device(), &pool_info, nullptr, &pool));
    vk::UniqueCommandPool pool_owner(ctx->device(), pool);
    std::vector<VkCommandBuffer> cmds(frames);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = frames;
    KMR_VK_CHECK(vkAllocateCommandBuffers(ctx->device(), &alloc, cmds.data()));

    Executor executor(*ctx, {frames, 64, false});
    std::vector<CompiledGraph> compiled;
    for (uint32_t f = 0; f < frames; ++f) {
        compiled.push_back(chain_graph(*ctx, executor, pipes, *readbacks[f], w, h));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        KMR_VK_CHECK(vkBeginCommandBuffer(cmds[f], &begin));
        executor.execute(compiled.back(), cmds[f]);
        KMR_VK_CHECK(vkEndCommandBuffer(cmds[f]));
        VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmd_info.commandBuffer = cmds[f];
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmd_info;
        KMR_VK_CHECK(vkQueueSubmit2(ctx->queue(), 1, &submit, VK_NULL_HANDLE));
    }
    KMR_VK_CHECK(vkQueueWaitIdle(ctx->queue()));
    EXPECT_EQ(executor.rebuilds(), 1u);
    for (uint32_t f = 0; f < frames; ++f)
        expect_chain_result(*readbacks[f], w, h);
    EXPECT_EQ(executor.timings().frame, uint64_t(frames));
}

TEST_F(GraphExecutorTest, SyncValidationCatchesAMissingDerivedBarrier) {
    // Proves the layers are watching: drop the barrier between the gradient's write and
    // transform1's read, and synchronization validation must report the hazard.
    if (ctx->validation() != vk::Validation::Sync) GTEST_SKIP() << "needs KOMOREBI_VALIDATION=sync";
    const uint32_t w = 16, h = 8;
    Readback readback(*ctx, w * h * 4);
    Executor executor(*ctx);
    compute_chain(*ctx, executor, readback, w, h, nullptr, [](CompiledGraph& c) {
        Barriers& b = c.passes[c.find_pass("transform1")].barriers;
        const uint32_t a = c.find_resource("a");
        std::erase_if(b.images, [&](const ImageBarrier& x) { return x.resource == a; });
    });
    vkDeviceWaitIdle(ctx->device());
    EXPECT_GT(ctx->messages().errors, 0u);
    ctx->reset_message_counts();
}

TEST_F(GraphExecutorTest, GraphicsPassFeedsAComputePass) {
    const uint32_t w = 32, h = 24;
    const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    const float corners[6] = {-0.83f, -0.71f, 0.77f, -0.43f, -0.19f, 0.87f};
    Readback readback(*ctx, w * h * 4);
    vk::Pipeline triangle = triangle_pipeline(*ctx, format);
    vk::Pipeline invert =
        compute_pipeline(*ctx, "graph_invert_red.comp",
                         {vk::binding(0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT),
                          vk::binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)});
    Executor executor(*ctx);

    for (int frame = 0; frame < 2; ++frame) {
        RenderGraph g;
        BufferHandle rb = readback.import(g);
        ImageHandle color, inverted;
        g.add_pass(
            "draw", PassKind::Graphics,
            [&](PassBuilder& b) {
                color = b.color_output(b.create_image("color", {w, h, format}), LoadOp::Clear);
            },
            [&](PassContext& c) {
                VkRenderingAttachmentInfo attachment = c.attachment(color, {{{0.0f, 1.0f, 0.0f, 1.0f}}});
                VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
                info.renderArea = {{0, 0}, c.extent(color)};
                info.layerCount = 1;
                info.colorAttachmentCount = 1;
                info.pColorAttachments = &attachment;
                vkCmdBeginRendering(c.cmd(), &info);
                VkViewport viewport{0, 0, float(w), float(h), 0, 1};
                VkRect2D scissor{{0, 0}, {w, h}};
                vkCmdSetViewport(c.cmd(), 0, 1, &viewport);
                vkCmdSetScissor(c.cmd(), 0, 1, &scissor);
                vkCmdBindPipeline(c.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, triangle.pipeline.get());
                vkCmdPushConstants(c.cmd(), triangle.layout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof corners,
                                   corners);
                vkCmdDraw(c.cmd(), 3, 1, 0, 0);
                vkCmdEndRendering(c.cmd());
            });
        // A pass that runs only on odd frames and whose output nobody reads: culled either way.
        g.add_pass("debug_overlay", PassKind::Compute,
                   [&](PassBuilder& b) {
                       b.sample(color, Shader::Compute);
                       (void)b.write_storage(b.create_image("overlay", {w, h, format}));
                       b.enable_if(frame % 2 == 1);
                   },
                   {});
        g.add_pass(
            "invert", PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(color, Shader::Compute);
                inverted = b.write_storage(b.create_image("inverted", {w, h, format}));
            },
            [&](PassContext& c) {
                VkDescriptorImageInfo src{VK_NULL_HANDLE, c.view(color), c.layout(color)};
                VkDescriptorImageInfo dst{VK_NULL_HANDLE, c.view(inverted), c.layout(inverted)};
                dispatch(c, *ctx, invert,
                         {image_write(0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, &src),
                          image_write(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &dst)},
                         {w, h});
            });
        add_copy_pass(g, inverted, rb);
        CompiledGraph compiled = executor.compile(g);
        ctx->submit_and_wait([&](VkCommandBuffer cmd) { executor.execute(compiled, cmd); });
        EXPECT_EQ(executor.culled(), std::vector<std::string>{"debug_overlay"});

        // Expected coverage: pixel centres inside the triangle (edge functions agree in sign).
        float px[3], py[3];
        for (int i = 0; i < 3; ++i) {
            px[i] = (corners[2 * i] + 1.0f) * 0.5f * float(w);
            py[i] = (corners[2 * i + 1] + 1.0f) * 0.5f * float(h);
        }
        std::vector<uint32_t> pixels = readback.values<uint32_t>(w * h);
        int inside_count = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
                float e[3];
                for (int i = 0; i < 3; ++i) {
                    int j = (i + 1) % 3;
                    e[i] = (px[j] - px[i]) * (cy - py[i]) - (py[j] - py[i]) * (cx - px[i]);
                }
                const float margin = std::min({std::abs(e[0]), std::abs(e[1]), std::abs(e[2])});
                if (margin < 0.05f) continue; // a centre on an edge: either answer is right
                const bool inside = (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
                inside_count += inside;
                // Drawn magenta (1,0,1) inverts to (0,0,1); cleared green (0,1,0) to (1,1,0).
                // RGBA8, little endian.
                const uint32_t expected = inside ? 0xffff0000u : 0xff00ffffu;
                ASSERT_EQ(pixels[y * w + x], expected) << "pixel " << x << "," << y << " inside=" << inside;
            }
        EXPECT_GT(inside_count, 100);
        EXPECT_LT(inside_count, int(w * h) - 100);
    }
}
