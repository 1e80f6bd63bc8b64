// Exact barriers for the common hand-offs, as structs and as text, without a GPU.

#include "graph_test_util.hpp"

using namespace kmr::graph;
using namespace kmr::graph::test;

namespace {

constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kFrag = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kComp = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kXfer = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kColorW = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr VkAccessFlags2 kStoreW = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 kStoreR = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr VkAccessFlags2 kNone = VK_ACCESS_2_NONE;

const Subresource kColorAll{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1};

const Barriers& before(const CompiledGraph& g, const std::string& pass) {
    return g.passes[g.find_pass(pass)].barriers;
}

} // namespace

TEST(GraphBarriers, RenderThenSampleInFragment) {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle color;
    g.add_pass(
        "scene", PassKind::Graphics, [&](PassBuilder& b) { color = b.color_output(b.create_image("color", kColor)); },
        no_op);
    g.add_pass(
        "post", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(color, Shader::Fragment);
            swap = b.color_output(swap);
        },
        no_op);
    g.present(swap);
    CompiledGraph c = g.compile(mock_options());
    const uint32_t color_r = c.find_resource("color"), swap_r = c.find_resource("swap");

    // First use: from UNDEFINED, after last frame's reads of the same memory.
    EXPECT_EQ(before(c, "scene").images,
              (std::vector<ImageBarrier>{{color_r, kFrag, kNone, VK_IMAGE_LAYOUT_UNDEFINED, kColorOut, kColorW,
                                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorAll}}));
    EXPECT_EQ(before(c, "post").images,
              (std::vector<ImageBarrier>{{color_r, kColorOut, kColorW, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kFrag,
                                          kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kColorAll},
                                         {swap_r, kColorOut, kNone, VK_IMAGE_LAYOUT_UNDEFINED, kColorOut, kColorW,
                                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorAll}}));
    EXPECT_EQ(
        c.final_barriers.images,
        (std::vector<ImageBarrier>{{swap_r, kColorOut, kColorW, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    VK_PIPELINE_STAGE_2_NONE, kNone, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, kColorAll}}));
    EXPECT_EQ(to_string(c, before(c, "post")),
              "image 'color' COLOR_ATTACHMENT_OUTPUT:COLOR_ATTACHMENT_WRITE COLOR_ATTACHMENT_OPTIMAL -> "
              "FRAGMENT_SHADER:SHADER_SAMPLED_READ SHADER_READ_ONLY_OPTIMAL\n"
              "image 'swap' COLOR_ATTACHMENT_OUTPUT:NONE UNDEFINED -> "
              "COLOR_ATTACHMENT_OUTPUT:COLOR_ATTACHMENT_WRITE COLOR_ATTACHMENT_OPTIMAL\n");
}

TEST(GraphBarriers, ComputeWriteThenComputeRead) {
    RenderGraph g;
    ImageHandle mask, sampled_out, storage_out;
    g.add_pass(
        "write", PassKind::Compute, [&](PassBuilder& b) { mask = b.write_storage(b.create_image("mask", kMask)); },
        no_op);
    g.add_pass(
        "read_storage", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(mask);
            storage_out = b.write_storage(b.create_image("storage_out", kMask));
        },
        no_op);
    g.add_pass(
        "read_sampled", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(mask, Shader::Compute);
            sampled_out = b.write_storage(b.create_image("sampled_out", kMask));
        },
        no_op);
    g.mark_output(storage_out);
    g.mark_output(sampled_out);
    CompiledGraph c = g.compile(mock_options());
    const uint32_t mask_r = c.find_resource("mask");

    const auto& read_storage = before(c, "read_storage").images;
    ASSERT_EQ(read_storage.size(), 2u);
    EXPECT_EQ(read_storage[0], (ImageBarrier{mask_r, kComp, kStoreW, VK_IMAGE_LAYOUT_GENERAL, kComp, kStoreR,
                                             VK_IMAGE_LAYOUT_GENERAL, kColorAll}));
    const auto& read_sampled = before(c, "read_sampled").images;
    ASSERT_EQ(read_sampled.size(), 2u);
    EXPECT_EQ(read_sampled[0], (ImageBarrier{mask_r, kComp, kStoreW, VK_IMAGE_LAYOUT_GENERAL, kComp, kSampled,
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kColorAll}));
}

TEST(GraphBarriers, TransferThenSample) {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle lut;
    g.add_pass(
        "upload", PassKind::Transfer, [&](PassBuilder& b) { lut = b.transfer_dst(b.create_image("lut", kColor)); },
        no_op);
    g.add_pass(
        "draw", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(lut, Shader::Fragment);
            swap = b.color_output(swap);
        },
        no_op);
    g.present(swap);
    CompiledGraph c = g.compile(mock_options());
    const uint32_t lut_r = c.find_resource("lut");
    ASSERT_EQ(before(c, "upload").images.size(), 1u);
    EXPECT_EQ(before(c, "upload").images[0].old_layout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(before(c, "upload").images[0].new_layout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    EXPECT_EQ(before(c, "draw").images[0],
              (ImageBarrier{lut_r, kXfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kFrag,
                            kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kColorAll}));
}

TEST(GraphBarriers, WriteAfterReadIsAnExecutionDependencyOnly) {
    RenderGraph g;
    BufferHandle buf;
    ImageHandle img, out;
    g.add_pass(
        "write1", PassKind::Compute,
        [&](PassBuilder& b) {
            buf = b.write_storage(b.create_buffer("buf", {4096}));
            img = b.write_storage(b.create_image("img", kMask));
        },
        no_op);
    g.add_pass(
        "read", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(buf);
            b.read_storage(img);
            out = b.write_storage(b.create_image("out", kMask));
        },
        no_op);
    g.add_pass(
        "write2", PassKind::Compute,
        [&](PassBuilder& b) {
            buf = b.write_storage(buf);
            img = b.write_storage(img);
        },
        no_op);
    g.mark_output(buf);
    g.mark_output(img);
    g.mark_output(out);
    CompiledGraph c = g.compile(mock_options());
    const uint32_t buf_r = c.find_resource("buf"), img_r = c.find_resource("img");

    EXPECT_EQ(before(c, "read").buffers, (std::vector<BufferBarrier>{{buf_r, kComp, kStoreW, kComp, kStoreR}}));
    EXPECT_EQ(before(c, "write2").buffers, (std::vector<BufferBarrier>{{buf_r, kComp, kNone, kComp, kStoreW}}));
    EXPECT_EQ(before(c, "write2").images,
              (std::vector<ImageBarrier>{
                  {img_r, kComp, kNone, VK_IMAGE_LAYOUT_GENERAL, kComp, kStoreW, VK_IMAGE_LAYOUT_GENERAL, kColorAll}}));
}

TEST(GraphBarriers, ReadAfterReadInTheSameLayoutNeedsNoBarrier) {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle color, a;
    g.add_pass(
        "scene", PassKind::Graphics, [&](PassBuilder& b) { color = b.color_output(b.create_image("color", kColor)); },
        no_op);
    g.add_pass(
        "first", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(color, Shader::Fragment);
            a = b.color_output(b.create_image("a", kColor));
        },
        no_op);
    g.add_pass(
        "second", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(color, Shader::Fragment);
            b.sample(a, Shader::Fragment);
            swap = b.color_output(swap);
        },
        no_op);
    g.present(swap);
    CompiledGraph c = g.compile(mock_options());
    for (const ImageBarrier& b : before(c, "second").images)
        EXPECT_NE(b.resource, c.find_resource("color")) << to_string(c, b);
}

TEST(GraphBarriers, DepthOutputThenSampled) {
    RenderGraph g;
    ImageHandle depth, out;
    g.add_pass(
        "shadow", PassKind::Graphics, [&](PassBuilder& b) { depth = b.depth_output(b.create_image("depth", kDepth)); },
        no_op);
    g.add_pass(
        "resolve", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth, Shader::Compute);
            out = b.write_storage(b.create_image("out", kMask));
        },
        no_op);
    g.mark_output(out);
    CompiledGraph c = g.compile(mock_options());
    const Subresource depth_all{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1};
    const uint32_t depth_r = c.find_resource("depth");
    EXPECT_EQ(before(c, "shadow").images[0].new_layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(before(c, "shadow").images[0].dst_access,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    EXPECT_EQ(before(c, "resolve").images[0],
              (ImageBarrier{depth_r, kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                            VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kComp, kSampled,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depth_all}));
}

TEST(GraphBarriers, ImportedImageStartsAndEndsInItsDeclaredStates) {
    RenderGraph g;
    ImportedImage host;
    host.desc = {64, 64, VK_FORMAT_R16G16B16A16_SFLOAT, 3, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT};
    // The host engine sampled it in its fragment shaders and samples it again afterwards.
    host.initial = {kFrag, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    host.final = {kFrag, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    ImageHandle tex = g.import_image("host_texture", host);
    ImportedImage untouched = host;
    ImageHandle same = g.import_image("untouched_same", untouched);
    untouched.final.layout = VK_IMAGE_LAYOUT_GENERAL;
    untouched.final.stages = kComp;
    untouched.final.access = kStoreR;
    g.import_image("untouched_other", untouched);
    (void)same;

    g.add_pass(
        "update", PassKind::Compute, [&](PassBuilder& b) { tex = b.write_storage(tex); }, no_op);
    g.mark_output(tex);
    CompiledGraph c = g.compile(mock_options());
    const Subresource mips{VK_IMAGE_ASPECT_COLOR_BIT, 0, 3};
    const uint32_t tex_r = c.find_resource("host_texture");

    EXPECT_EQ(before(c, "update").images,
              (std::vector<ImageBarrier>{{tex_r, kFrag, kNone, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kComp, kStoreW,
                                          VK_IMAGE_LAYOUT_GENERAL, mips}}));
    ASSERT_EQ(c.final_barriers.images.size(), 2u);
    EXPECT_EQ(c.final_barriers.images[0], (ImageBarrier{tex_r, kComp, kStoreW, VK_IMAGE_LAYOUT_GENERAL, kFrag, kSampled,
                                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, mips}));
    // Untouched and already in its final layout: nothing. Untouched elsewhere: a transition.
    EXPECT_EQ(c.final_barriers.images[1],
              (ImageBarrier{c.find_resource("untouched_other"), kFrag, kNone, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            kComp, kStoreR, VK_IMAGE_LAYOUT_GENERAL, mips}));
    EXPECT_EQ(to_string(c, c.final_barriers.images[0]),
              "'host_texture' COMPUTE_SHADER:SHADER_STORAGE_WRITE GENERAL -> "
              "FRAGMENT_SHADER:SHADER_SAMPLED_READ SHADER_READ_ONLY_OPTIMAL mips 0..2");
}

TEST(GraphBarriers, ImportedBufferInitialAndFinal) {
    RenderGraph g;
    ImportedBuffer readback;
    readback.desc = {256, VK_BUFFER_USAGE_TRANSFER_DST_BIT};
    readback.initial = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    readback.final = {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
    BufferHandle rb = g.import_buffer("readback", readback);
    g.add_pass(
        "copy", PassKind::Transfer, [&](PassBuilder& b) { rb = b.transfer_dst(rb); }, no_op);
    g.mark_output(rb);
    CompiledGraph c = g.compile(mock_options());
    const uint32_t r = c.find_resource("readback");
    EXPECT_EQ(before(c, "copy").buffers, (std::vector<BufferBarrier>{{r, VK_PIPELINE_STAGE_2_HOST_BIT, kNone, kXfer,
                                                                      VK_ACCESS_2_TRANSFER_WRITE_BIT}}));
    EXPECT_EQ(c.final_barriers.buffers,
              (std::vector<BufferBarrier>{{r, kXfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                                           VK_ACCESS_2_HOST_READ_BIT}}));
}

TEST(GraphBarriers, NoBlanketBarriersUnlessSerialized) {
    auto build = [](RenderGraph& g) {
        auto swap = g.import_image("swap", swapchain_image());
        ImageHandle color;
        g.add_pass(
            "scene", PassKind::Graphics,
            [&](PassBuilder& b) { color = b.color_output(b.create_image("color", kColor)); }, no_op);
        g.add_pass(
            "post", PassKind::Graphics,
            [&](PassBuilder& b) {
                b.sample(color, Shader::Fragment);
                swap = b.color_output(swap);
            },
            no_op);
        g.present(swap);
    };
    RenderGraph g;
    build(g);
    CompiledGraph normal = g.compile(mock_options());
    for (uint32_t p : normal.order) {
        EXPECT_TRUE(normal.passes[p].barriers.global.empty());
        for (const ImageBarrier& b : normal.passes[p].barriers.images) {
            EXPECT_EQ(b.src_stages & VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0u);
            EXPECT_EQ(b.dst_stages & VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0u);
        }
    }

    CompileOptions options = mock_options();
    options.serialize_everything = true;
    CompiledGraph serial = g.compile(options);
    EXPECT_TRUE(serial.serialized);
    const GlobalBarrier full{
        VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
        VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
    for (uint32_t p : serial.order) {
        EXPECT_EQ(serial.passes[p].barriers.global, std::vector<GlobalBarrier>{full});
        // Layout transitions are still there, only widened.
        ASSERT_EQ(serial.passes[p].barriers.images.size(), normal.passes[p].barriers.images.size());
        for (size_t i = 0; i < serial.passes[p].barriers.images.size(); ++i) {
            const ImageBarrier& s = serial.passes[p].barriers.images[i];
            const ImageBarrier& n = normal.passes[p].barriers.images[i];
            EXPECT_EQ(s.old_layout, n.old_layout);
            EXPECT_EQ(s.new_layout, n.new_layout);
            EXPECT_EQ(s.src_stages, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
        }
    }
    EXPECT_NE(to_text(serial).find("SERIALIZED"), std::string::npos);
}
