#pragma once
// Shared helpers for the graph's CPU tests: a mock memory-requirements callback and the
// imported resources a frame typically has.

#include "komorebi/graph/dump.hpp"
#include "komorebi/graph/error.hpp"
#include "komorebi/graph/graph.hpp"

#include <gtest/gtest.h>
#include <string>

namespace kmr::graph::test {

/// Size = texels x texel bytes (mips ignored), alignment 256, any memory type.
inline CompileOptions mock_options() {
    CompileOptions options;
    options.image_requirements = [](const ImageDesc& d) {
        return MemoryRequirements{VkDeviceSize(d.width) * d.height * texel_bytes(d.format), 256, 0x3};
    };
    options.buffer_requirements = [](const BufferDesc& d) { return MemoryRequirements{d.size, 256, 0x3}; };
    return options;
}

/// A swapchain image as acquired: waited for at COLOR_ATTACHMENT_OUTPUT, contents undefined.
inline ImportedImage swapchain_image(uint32_t width = 64, uint32_t height = 64) {
    ImportedImage image;
    image.desc = {width, height, VK_FORMAT_B8G8R8A8_UNORM, 1,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    image.initial = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
    return image;
}

inline const ImageDesc kColor{64, 64, VK_FORMAT_R16G16B16A16_SFLOAT};
inline const ImageDesc kMask{64, 64, VK_FORMAT_R8_UNORM};
inline const ImageDesc kDepth{64, 64, VK_FORMAT_D32_SFLOAT};

/// Expects `fn` to throw GraphError naming `pass` and `resource` in its message and fields;
/// returns the message.
template <typename Fn> std::string expect_graph_error(Fn&& fn, const std::string& pass, const std::string& resource) {
    try {
        fn();
    } catch (const GraphError& e) {
        std::string message = e.what();
        if (!pass.empty()) {
            EXPECT_NE(message.find("'" + pass + "'"), std::string::npos) << message;
            EXPECT_EQ(e.pass(), pass) << message;
        }
        if (!resource.empty()) {
            EXPECT_NE(message.find("'" + resource + "'"), std::string::npos) << message;
            EXPECT_EQ(e.resource(), resource) << message;
        }
        return message;
    }
    ADD_FAILURE() << "expected a GraphError naming pass '" << pass << "' and resource '" << resource << "'";
    return {};
}

inline void no_op(PassContext&) {}

/// A small frame: sun -> kernel -> refine -> light into the swapchain image, and a "debug"
/// pass nothing reads (culled).
inline CompiledGraph small_frame() {
    RenderGraph g;
    auto swap = g.import_image("swap", swapchain_image());
    ImageHandle depth, v, debug;
    g.add_pass(
        "sun", PassKind::Graphics, [&](PassBuilder& b) { depth = b.depth_output(b.create_image("depth", kDepth)); },
        no_op);
    g.add_pass(
        "kernel", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth, Shader::Compute);
            v = b.write_storage(b.create_image("visibility", kMask));
        },
        no_op);
    g.add_pass(
        "refine", PassKind::Compute, [&](PassBuilder& b) { v = b.write_storage(v); }, no_op);
    g.add_pass(
        "debug", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth, Shader::Compute);
            debug = b.write_storage(b.create_image("debug", kMask));
        },
        no_op);
    g.add_pass(
        "light", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(v, Shader::Fragment);
            swap = b.color_output(swap);
        },
        no_op);
    g.present(swap);
    return g.compile(mock_options());
}

} // namespace kmr::graph::test
