// Every declaration mistake throws GraphError naming the pass and the resource.

#include "graph_test_util.hpp"

using namespace kmr::graph;
using namespace kmr::graph::test;

TEST(GraphErrors, ReadOfAResourceNobodyWrites) {
    RenderGraph g;
    ImageHandle img = g.create_image("never_written", kColor);
    g.add_pass(
        "reader", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(img, Shader::Compute);
            b.side_effect();
        },
        no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "reader", "never_written");
    EXPECT_NE(m.find("no pass writes it"), std::string::npos) << m;
}

TEST(GraphErrors, LoadOfAResourceNobodyWrites) {
    RenderGraph g;
    ImageHandle img = g.create_image("fresh", kColor);
    g.add_pass(
        "blend", PassKind::Graphics, [&](PassBuilder& b) { img = b.color_output(img, LoadOp::Load); }, no_op);
    g.mark_output(img);
    expect_graph_error([&] { (void)g.compile(mock_options()); }, "blend", "fresh");
}

TEST(GraphErrors, CycleThroughExplicitDependencies) {
    RenderGraph g;
    auto side = [](PassBuilder& b) { b.side_effect(); };
    PassId a = g.add_pass("a", PassKind::Compute, side, no_op);
    PassId b = g.add_pass("b", PassKind::Compute, side, no_op);
    PassId c = g.add_pass("c", PassKind::Compute, side, no_op);
    g.add_dependency(a, b);
    g.add_dependency(b, c);
    g.add_dependency(c, a);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "", "");
    EXPECT_EQ(m, "Cycle detected: a -> b -> c -> a");
}

TEST(GraphErrors, CycleBetweenAResourceAndADependency) {
    // 'consume' reads what 'produce' writes, but 'produce' was told to wait for 'consume'.
    RenderGraph g;
    ImageHandle img;
    PassId produce = g.add_pass(
        "produce", PassKind::Compute, [&](PassBuilder& b) { img = b.write_storage(b.create_image("img", kMask)); },
        no_op);
    PassId consume = g.add_pass(
        "consume", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read_storage(img);
            b.side_effect();
        },
        no_op);
    g.add_dependency(consume, produce);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "", "");
    EXPECT_EQ(m, "Cycle detected: produce -> consume -> produce");
}

TEST(GraphErrors, TwoWritersOfTheSameVersion) {
    RenderGraph g;
    ImageHandle img = g.create_image("img", kMask);
    ImageHandle v1;
    g.add_pass(
        "first", PassKind::Compute, [&](PassBuilder& b) { v1 = b.write_storage(img); }, no_op);
    std::string m = expect_graph_error(
        [&] {
            g.add_pass(
                "second", PassKind::Compute, [&](PassBuilder& b) { (void)b.write_storage(img); }, no_op);
        },
        "second", "img");
    EXPECT_NE(m.find("'first'"), std::string::npos) << m;
}

TEST(GraphErrors, WritingTheSameResourceTwiceInOnePass) {
    RenderGraph g;
    expect_graph_error(
        [&] {
            g.add_pass(
                "twice", PassKind::Compute,
                [&](PassBuilder& b) {
                    ImageHandle h = b.write_storage(b.create_image("img", kMask));
                    (void)b.write_storage(h);
                },
                no_op);
        },
        "twice", "img");
}

TEST(GraphErrors, StaleVersionRead) {
    RenderGraph g;
    ImageHandle v1, v2;
    g.add_pass(
        "w1", PassKind::Compute, [&](PassBuilder& b) { v1 = b.write_storage(b.create_image("img", kMask)); }, no_op);
    g.add_pass(
        "w2", PassKind::Compute, [&](PassBuilder& b) { v2 = b.write_storage(v1); }, no_op);
    std::string m = expect_graph_error(
        [&] {
            g.add_pass(
                "late_reader", PassKind::Compute, [&](PassBuilder& b) { b.sample(v1, Shader::Compute); }, no_op);
        },
        "late_reader", "img");
    EXPECT_NE(m.find("stale"), std::string::npos) << m;
    EXPECT_NE(m.find("'w2'"), std::string::npos) << m;
}

TEST(GraphErrors, ReadModifyWriteInOnePassIsNotStale) {
    RenderGraph g;
    ImageHandle v1;
    g.add_pass(
        "w1", PassKind::Compute, [&](PassBuilder& b) { v1 = b.write_storage(b.create_image("img", kMask)); }, no_op);
    ImageHandle v2;
    g.add_pass(
        "rmw", PassKind::Compute,
        [&](PassBuilder& b) {
            v2 = b.write_storage(v1);
            b.read_storage(v1); // imageLoad + imageStore on the same image
        },
        no_op);
    g.mark_output(v2);
    EXPECT_NO_THROW((void)g.compile(mock_options()));
}

TEST(GraphErrors, StaleOutput) {
    RenderGraph g;
    ImageHandle v1, v2;
    g.add_pass(
        "w1", PassKind::Compute, [&](PassBuilder& b) { v1 = b.write_storage(b.create_image("img", kMask)); }, no_op);
    g.add_pass(
        "w2", PassKind::Compute, [&](PassBuilder& b) { v2 = b.write_storage(v1); }, no_op);
    g.mark_output(v1);
    expect_graph_error([&] { (void)g.compile(mock_options()); }, "w2", "img");
}

TEST(GraphErrors, ColorOutputOnADepthFormat) {
    RenderGraph g;
    g.add_pass(
        "draw", PassKind::Graphics,
        [&](PassBuilder& b) { g.mark_output(b.color_output(b.create_image("depth", kDepth))); }, no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "draw", "depth");
    EXPECT_NE(m.find("D32_SFLOAT"), std::string::npos) << m;
}

TEST(GraphErrors, DepthOutputOnAColourFormat) {
    RenderGraph g;
    g.add_pass(
        "draw", PassKind::Graphics,
        [&](PassBuilder& b) { g.mark_output(b.depth_output(b.create_image("color", kColor))); }, no_op);
    expect_graph_error([&] { (void)g.compile(mock_options()); }, "draw", "color");
}

TEST(GraphErrors, StorageOnADepthFormat) {
    RenderGraph g;
    g.add_pass(
        "compute", PassKind::Compute,
        [&](PassBuilder& b) { g.mark_output(b.write_storage(b.create_image("depth", kDepth))); }, no_op);
    expect_graph_error([&] { (void)g.compile(mock_options()); }, "compute", "depth");
}

TEST(GraphErrors, AccessTheKindOfPassCannotDo) {
    RenderGraph g;
    g.add_pass(
        "not_graphics", PassKind::Compute,
        [&](PassBuilder& b) { g.mark_output(b.color_output(b.create_image("target", kColor))); }, no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "not_graphics", "target");
    EXPECT_NE(m.find("compute pass"), std::string::npos) << m;
}

TEST(GraphErrors, ImportedImageWithoutTheNeededUsage) {
    RenderGraph g;
    ImportedImage host;
    host.desc = {64, 64, VK_FORMAT_R8G8B8A8_UNORM, 1, VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    host.initial = {VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
    host.final = host.initial;
    ImageHandle tex = g.import_image("host_tex", host);
    g.add_pass(
        "shade", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(tex, Shader::Compute);
            g.mark_output(b.write_storage(b.create_image("out", kMask)));
        },
        no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "shade", "host_tex");
    EXPECT_NE(m.find("SAMPLED"), std::string::npos) << m;
    EXPECT_NE(m.find("TRANSFER_DST"), std::string::npos) << m;
}

TEST(GraphErrors, ImportedBufferWithoutTheNeededUsage) {
    RenderGraph g;
    ImportedBuffer buf;
    buf.desc = {256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
    BufferHandle h = g.import_buffer("params", buf);
    g.add_pass(
        "shade", PassKind::Compute,
        [&](PassBuilder& b) {
            b.uniform(h, Shader::Compute);
            b.side_effect();
        },
        no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "shade", "params");
    EXPECT_NE(m.find("UNIFORM_BUFFER"), std::string::npos) << m;
}

TEST(GraphErrors, AttachmentsOfDifferentSizes) {
    RenderGraph g;
    g.add_pass(
        "draw", PassKind::Graphics,
        [&](PassBuilder& b) {
            g.mark_output(b.color_output(b.create_image("color", {64, 64, VK_FORMAT_R8G8B8A8_UNORM})));
            g.mark_output(b.depth_output(b.create_image("depth", {32, 32, VK_FORMAT_D32_SFLOAT})));
        },
        no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "draw", "depth");
    EXPECT_NE(m.find("64x64"), std::string::npos) << m;
    EXPECT_NE(m.find("32x32"), std::string::npos) << m;
}

TEST(GraphErrors, SamplingAnImageThePassRendersTo) {
    RenderGraph g;
    ImageHandle img;
    g.add_pass(
        "init", PassKind::Graphics, [&](PassBuilder& b) { img = b.color_output(b.create_image("feedback", kColor)); },
        no_op);
    g.add_pass(
        "loop", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(img, Shader::Fragment);
            g.mark_output(b.color_output(img, LoadOp::Load));
        },
        no_op);
    std::string m = expect_graph_error([&] { (void)g.compile(mock_options()); }, "loop", "feedback");
    EXPECT_NE(m.find("one layout"), std::string::npos) << m;
}

TEST(GraphErrors, PresentingATransient) {
    RenderGraph g;
    ImageHandle img;
    g.add_pass(
        "draw", PassKind::Graphics, [&](PassBuilder& b) { img = b.color_output(b.create_image("offscreen", kColor)); },
        no_op);
    expect_graph_error([&] { g.present(img); }, "", "offscreen");
}

TEST(GraphErrors, InvalidHandlesAndDescriptions) {
    RenderGraph g;
    expect_graph_error(
        [&] {
            g.add_pass(
                "p", PassKind::Compute, [&](PassBuilder& b) { b.sample(ImageHandle{}, Shader::Compute); }, no_op);
        },
        "p", "");
    expect_graph_error([&] { (void)g.create_image("empty", {0, 64, VK_FORMAT_R8_UNORM}); }, "", "empty");
    expect_graph_error([&] { (void)g.create_buffer("nothing", {0}); }, "", "nothing");
}
