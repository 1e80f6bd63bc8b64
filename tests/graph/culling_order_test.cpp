// Culling (outputs, side effects, enable_if) and ordering, without a GPU.

#include "graph_test_util.hpp"

using namespace kmr::graph;
using namespace kmr::graph::test;

namespace {

std::vector<std::string> order_names(const CompiledGraph& g) {
    std::vector<std::string> names;
    for (uint32_t p : g.order)
        names.push_back(g.passes[p].name);
    return names;
}

std::vector<std::string> culled_names(const CompiledGraph& g) {
    std::vector<std::string> names;
    for (uint32_t p : g.culled())
        names.push_back(g.passes[p].name);
    return names;
}

} // namespace

TEST(GraphCulling, UnusedOutputAndItsProducersAreCulled) {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle debug, debug2;
    g.add_pass(
        "debug_source", PassKind::Compute,
        [&](PassBuilder& b) { debug = b.write_storage(b.create_image("debug", kColor)); }, no_op);
    g.add_pass(
        "debug_view", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(debug, Shader::Compute);
            debug2 = b.write_storage(b.create_image("debug2", kColor));
        },
        no_op);
    g.add_pass(
        "main", PassKind::Graphics, [&](PassBuilder& b) { swap = b.color_output(swap); }, no_op);
    g.present(swap);
    CompiledGraph c = g.compile(mock_options());

    EXPECT_EQ(order_names(c), (std::vector<std::string>{"main"}));
    EXPECT_EQ(culled_names(c), (std::vector<std::string>{"debug_source", "debug_view"}));
    EXPECT_NE(c.passes[c.find_pass("debug_view")].cull_reason.find("unused"), std::string::npos);
    EXPECT_FALSE(c.resources[c.find_resource("debug")].used());
    EXPECT_EQ(c.resources[c.find_resource("debug")].block, -1);
}

TEST(GraphCulling, SideEffectPassIsKeptWithItsInputs) {
    RenderGraph g;
    ImageHandle stats;
    g.add_pass(
        "produce", PassKind::Compute, [&](PassBuilder& b) { stats = b.write_storage(b.create_image("stats", kMask)); },
        no_op);
    g.add_pass(
        "readback", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(stats);
            b.side_effect();
        },
        no_op);
    g.add_pass(
        "orphan", PassKind::Compute, [&](PassBuilder& b) { (void)b.write_storage(b.create_image("orphan", kMask)); },
        no_op);
    CompiledGraph c = g.compile(mock_options());
    EXPECT_EQ(order_names(c), (std::vector<std::string>{"produce", "readback"}));
    EXPECT_EQ(culled_names(c), (std::vector<std::string>{"orphan"}));
}

TEST(GraphCulling, KeptContentsKeepThePreviousWriter) {
    // A colour LOAD and a storage write keep what was there; a CLEAR does not.
    RenderGraph g;
    ImageHandle a, b_out;
    g.add_pass(
        "base", PassKind::Graphics, [&](PassBuilder& b) { a = b.color_output(b.create_image("a", kColor)); }, no_op);
    g.add_pass(
        "blend", PassKind::Graphics, [&](PassBuilder& b) { a = b.color_output(a, LoadOp::Load); }, no_op);
    g.add_pass(
        "base2", PassKind::Graphics, [&](PassBuilder& b) { b_out = b.color_output(b.create_image("b", kColor)); },
        no_op);
    g.add_pass(
        "overwrite", PassKind::Graphics, [&](PassBuilder& b) { b_out = b.color_output(b_out, LoadOp::Clear); }, no_op);
    g.mark_output(a);
    g.mark_output(b_out);
    CompiledGraph c = g.compile(mock_options());
    EXPECT_EQ(order_names(c), (std::vector<std::string>{"base", "blend", "overwrite"}));
    EXPECT_EQ(culled_names(c), (std::vector<std::string>{"base2"}));
}

TEST(GraphCulling, DisabledPassIsCulledTransitivelyAndReported) {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle v, lit, other;
    g.add_pass(
        "kernel", PassKind::Compute,
        [&](PassBuilder& b) {
            v = b.write_storage(b.create_image("visibility", kMask));
            b.enable_if(false);
        },
        no_op);
    g.add_pass(
        "lighting", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(v, Shader::Compute);
            lit = b.write_storage(b.create_image("lit", kColor));
        },
        no_op);
    g.add_pass(
        "tonemap", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(lit, Shader::Fragment);
            swap = b.color_output(swap);
        },
        no_op);
    g.add_pass(
        "stats", PassKind::Compute,
        [&](PassBuilder& b) {
            other = b.write_storage(b.create_image("other", kMask));
            b.side_effect();
        },
        no_op);
    g.present(swap);
    CompiledGraph c = g.compile(mock_options());

    EXPECT_EQ(order_names(c), (std::vector<std::string>{"stats"}));
    EXPECT_EQ(culled_names(c), (std::vector<std::string>{"kernel", "lighting", "tonemap"}));
    EXPECT_EQ(c.passes[c.find_pass("kernel")].cull_reason, "disabled (enable_if(false))");
    EXPECT_EQ(c.passes[c.find_pass("lighting")].cull_reason, "needs 'visibility' v1 from culled pass 'kernel'");
    EXPECT_EQ(c.passes[c.find_pass("tonemap")].cull_reason, "needs 'lit' v1 from culled pass 'lighting'");
    ASSERT_EQ(c.dropped_outputs.size(), 1u);
    EXPECT_NE(c.dropped_outputs[0].find("'swap'"), std::string::npos);
    // The swapchain image is still left presentable.
    ASSERT_EQ(c.final_barriers.images.size(), 1u);
    EXPECT_EQ(c.final_barriers.images[0].new_layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

TEST(GraphCulling, DisabledWriterDoesNotCullAClearingSuccessor) {
    RenderGraph g;
    ImageHandle img;
    g.add_pass(
        "optional", PassKind::Graphics,
        [&](PassBuilder& b) {
            img = b.color_output(b.create_image("img", kColor));
            b.enable_if(false);
        },
        no_op);
    g.add_pass(
        "clear_again", PassKind::Graphics, [&](PassBuilder& b) { img = b.color_output(img, LoadOp::Clear); }, no_op);
    g.mark_output(img);
    CompiledGraph c = g.compile(mock_options());
    EXPECT_EQ(order_names(c), (std::vector<std::string>{"clear_again"}));
    EXPECT_TRUE(c.dropped_outputs.empty());
}

TEST(GraphOrder, DependenciesKeepDeclarationOrderWhenPossible) {
    RenderGraph g;
    ImageHandle a, b2;
    BufferHandle counts;
    g.add_pass(
        "count", PassKind::Compute,
        [&](PassBuilder& b) { counts = b.write_storage(b.create_buffer("counts", {1024})); }, no_op);
    g.add_pass(
        "shade", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(counts);
            a = b.write_storage(b.create_image("a", kColor));
        },
        no_op);
    g.add_pass(
        "independent", PassKind::Compute, [&](PassBuilder& b) { b2 = b.write_storage(b.create_image("b", kColor)); },
        no_op);
    g.mark_output(a);
    g.mark_output(b2);
    CompiledGraph c = g.compile(mock_options());
    EXPECT_EQ(order_names(c), (std::vector<std::string>{"count", "shade", "independent"}));
}

TEST(GraphOrder, ExplicitDependencyMovesAPassLater) {
    RenderGraph g;
    auto side = [](PassBuilder& b) { b.side_effect(); };
    PassId a = g.add_pass("a", PassKind::Compute, side, no_op);
    g.add_pass("b", PassKind::Compute, side, no_op);
    PassId c = g.add_pass("c", PassKind::Compute, side, no_op);
    g.add_dependency(c, a); // a must wait for c
    CompiledGraph compiled = g.compile(mock_options());
    EXPECT_EQ(order_names(compiled), (std::vector<std::string>{"b", "c", "a"}));
}

TEST(GraphOrder, WriteAfterReadWaitsForTheReader) {
    RenderGraph g;
    ImageHandle img, out1, out2;
    g.add_pass(
        "write1", PassKind::Compute, [&](PassBuilder& b) { img = b.write_storage(b.create_image("img", kMask)); },
        no_op);
    g.add_pass(
        "read1", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(img);
            out1 = b.write_storage(b.create_image("out1", kMask));
        },
        no_op);
    g.add_pass(
        "write2", PassKind::Compute, [&](PassBuilder& b) { img = b.write_storage(img); }, no_op);
    g.add_pass(
        "read2", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(img);
            out2 = b.write_storage(b.create_image("out2", kMask));
        },
        no_op);
    g.mark_output(out1);
    g.mark_output(out2);
    CompiledGraph c = g.compile(mock_options());
    EXPECT_EQ(order_names(c), (std::vector<std::string>{"write1", "read1", "write2", "read2"}));
}

TEST(GraphOrder, FilamentStyleAddPassKeepsDataForExecute) {
    RenderGraph g;
    struct Blur {
        ImageHandle in, out;
    };
    ImageHandle src;
    g.add_pass(
        "src", PassKind::Compute, [&](PassBuilder& b) { src = b.write_storage(b.create_image("src", kColor)); }, no_op);
    const Blur& blur = g.add_pass<Blur>(
        "blur", PassKind::Compute,
        [&](PassBuilder& b, Blur& d) {
            d.in = src;
            b.sample(d.in, Shader::Compute);
            d.out = b.write_storage(b.create_image("blurred", kColor));
        },
        [](const Blur& d, PassContext& ctx) { EXPECT_NE(ctx.image(d.out), VK_NULL_HANDLE); });
    g.mark_output(blur.out);
    CompiledGraph c = g.compile(mock_options());
    ASSERT_EQ(c.order.size(), 2u);

    // Run the execute lambdas against fake objects: no GPU involved.
    PhysicalResources fake;
    for (uint32_t i = 0; i < c.resources.size(); ++i) {
        fake.images.push_back(reinterpret_cast<VkImage>(uintptr_t(0x1000 + i)));
        fake.views.push_back(reinterpret_cast<VkImageView>(uintptr_t(0x2000 + i)));
        fake.buffers.push_back(VK_NULL_HANDLE);
    }
    for (uint32_t p : c.order) {
        PassContext ctx(VK_NULL_HANDLE, c, p, fake);
        c.passes[p].execute(ctx);
    }
}
