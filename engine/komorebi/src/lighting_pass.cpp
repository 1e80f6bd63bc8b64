#include "komorebi/lighting_pass.hpp"

#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

namespace kmr {

namespace {

struct LightingPush {
    glm::mat4 view_proj;
    glm::vec4 sun_dir_scale;
    glm::vec4 material;
    glm::vec4 base_color;
};
static_assert(sizeof(LightingPush) <= 128);

struct FrameUniforms {
    LightSpaceGpu ls;
    WindGpu wind;
    glm::vec4 sun; ///< tan(alpha), output mode
};

vk::UniqueSampler make_sampler(const vk::Context& ctx, VkFilter filter) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = filter;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    return vk::UniqueSampler(ctx.device(), sampler);
}

VkWriteDescriptorSet image_write(uint32_t binding, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = info;
    return w;
}

} // namespace

LightingPass::LightingPass(const vk::Context& ctx, const GpuScene& scene, VkFormat color_format)
    : ctx_(ctx), scene_(scene) {
    const VkShaderStageFlags fs = VK_SHADER_STAGE_FRAGMENT_BIT;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_shader = "lighting.vert";
    desc.fragment_shader = "lighting.frag";
    desc.bindings = {vk::binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs),
                     vk::binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs),
                     vk::binding(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs),
                     vk::binding(3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | fs),
                     vk::binding(4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs)};
    desc.push_constant_bytes = sizeof(LightingPush);
    desc.vertex_bindings = {{0, sizeof(GpuVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, position)},
                              {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, normal)},
                              {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(GpuVertex, uv)},
                              {3, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, pivot)},
                              {4, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, wind)}};
    desc.color_targets = {{color_format, vk::Blend::None}};
    desc.depth_format = kDepthFormat;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_LESS;
    // Depth pre-pass: alpha test only, no colour. Then the shading draws test depth EQUAL
    // without writing it, so every pixel is shaded once however many leaves overlap it.
    vk::GraphicsPipelineDesc depth_desc = desc;
    depth_desc.fragment_shader = "lighting_depth.frag";
    depth_desc.color_targets = {{color_format, vk::Blend::None, false}};
    depth_pipeline_ = vk::create_graphics_pipeline(ctx, depth_desc);
    desc.depth_write = false;
    desc.depth_compare = VK_COMPARE_OP_EQUAL;
    pipeline_ = vk::create_graphics_pipeline(ctx, desc);
    linear_ = make_sampler(ctx, VK_FILTER_LINEAR);
    nearest_ = make_sampler(ctx, VK_FILTER_NEAREST);
    dummy_ = vk::Image(ctx, {1, 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, "lighting.no_sun"});
    const float zero[4] = {0, 0, 0, 1};
    vk::upload_image(ctx, dummy_, zero,
                     {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
        uniforms_[i] = vk::Buffer(ctx, {sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true,
                                        "lighting.frame" + std::to_string(i)});
}

void LightingPass::record(VkCommandBuffer cmd, uint64_t frame_index, const LightingInputs& in, VkImageView color,
                          VkImageView depth, VkExtent2D extent) const {
    const vk::Buffer& ubo = uniforms_[frame_index % kFramesInFlight];
    const bool maps = in.sun_active && in.uniform_visibility < 0.0f;
    FrameUniforms u{maps ? pack(in.ls) : LightSpaceGpu{}, in.wind,
                    glm::vec4(float(std::tan(in.sun_radius_deg * M_PI / 180.0)), in.output_visibility ? 1.0f : 0.0f,
                              maps ? -1.0f : std::max(in.uniform_visibility, 0.0f), 0)};
    if (!maps) u.ls.map = glm::vec4(1, 1, 0, 1), u.ls.L_texel = glm::vec4(0, 1, 0, 1);
    std::memcpy(ubo.mapped(), &u, sizeof u);

    VkRenderingAttachmentInfo color_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color_info.imageView = color;
    color_info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color_info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color_info.clearValue.color = {{0.45f, 0.62f, 0.85f, 1.0f}}; // sky
    VkRenderingAttachmentInfo depth_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth_info.imageView = depth;
    depth_info.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth_info.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth_info.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color_info;
    info.pDepthAttachment = &depth_info;
    vkCmdBeginRendering(cmd, &info);
    if (!scene_.empty()) {
        VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
        VkRect2D scissor{{0, 0}, extent};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        VkDeviceSize offset = 0;
        VkBuffer vb = scene_.vertices().handle();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
        vkCmdBindIndexBuffer(cmd, scene_.indices().handle(), 0, VK_INDEX_TYPE_UINT32);

        // Camera relative to the scene's local origin; Vulkan clip space has y down.
        const glm::dvec3 eye = in.camera.position - scene_.origin();
        const glm::dvec3 target = in.camera.target - scene_.origin();
        glm::mat4 view = glm::lookAt(glm::vec3(eye), glm::vec3(target), glm::vec3(0, 1, 0));
        // Vulkan's clip depth is [0, 1]: the _ZO projection (glm's default is OpenGL's [-1, 1],
        // which would clip everything nearer than twice the near plane).
        glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(float(in.camera.vertical_fov_deg)),
                                               float(extent.width) / float(extent.height), 0.05f, 500.0f);
        proj[1][1] *= -1.0f;
        LightingPush push{};
        push.view_proj = proj * view;
        push.sun_dir_scale = glm::vec4(glm::vec3(in.sun_direction), in.sun_active ? in.sun_scale : 0.0f);

        const VkImageView none = dummy_.view();
        VkDescriptorImageInfo vis{linear_.get(), in.visibility ? in.visibility : none,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorImageInfo map{nearest_.get(), in.sun_map ? in.sun_map : none,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorImageInfo near{nearest_.get(), in.nearest ? in.nearest : none,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorBufferInfo frame{ubo.handle(), 0, sizeof(FrameUniforms)};
        VkWriteDescriptorSet frame_write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        frame_write.dstBinding = 3;
        frame_write.descriptorCount = 1;
        frame_write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        frame_write.pBufferInfo = &frame;
        for (const vk::Pipeline* p : {&depth_pipeline_, &pipeline_}) { // depth first, then shading
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->pipeline.get());
            for (const GpuDraw& draw : scene_.draws()) {
                VkDescriptorImageInfo tex{scene_.sampler(), scene_.texture_view(draw.texture),
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                ctx_.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->layout.get(), 0,
                                      {image_write(0, &tex), image_write(1, &vis), image_write(2, &map), frame_write,
                                       image_write(4, &near)});
                push.material = {draw.material.alpha_mode, draw.material.alpha_cutoff, draw.material.base_alpha,
                                 draw.material.has_texture};
                push.base_color =
                    glm::vec4(glm::vec3(draw.material.base_color), in.curve == DisplayCurve::ThesisGamma ? 1.0f : 0.0f);
                vkCmdPushConstants(cmd, p->layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof push, &push);
                vkCmdDrawIndexed(cmd, draw.index_count, 1, draw.first_index, draw.vertex_offset, 0);
            }
        }
    }
    vkCmdEndRendering(cmd);
}

graph::ImageHandle LightingPass::add_to_graph(graph::RenderGraph& graph, const DappledFrame& frame,
                                              graph::ImageHandle color, VkExtent2D extent, const LightingInputs& inputs,
                                              uint64_t frame_index) {
    using graph::ImageHandle;
    struct LightData {
        ImageHandle visibility, sun_map, nearest, color, depth;
    };
    const LightData& light = graph.add_pass<LightData>(
        "lighting", graph::PassKind::Graphics,
        [&](graph::PassBuilder& b, LightData& d) {
            if (frame.active) {
                d.visibility = b.sample(frame.visibility, graph::Shader::Fragment);
                d.sun_map = b.sample(frame.sun_map, graph::Shader::Fragment);
                d.nearest = b.sample(frame.nearest, graph::Shader::Fragment);
            }
            d.color = b.color_output(color);
            d.depth = b.depth_output(b.create_image("view_depth", {extent.width, extent.height, kDepthFormat}));
        },
        [this, inputs, frame, frame_index](const LightData& d, graph::PassContext& c) {
            LightingInputs in = inputs;
            in.sun_active = frame.sun_up;
            in.uniform_visibility = frame.active ? -1.0f : frame.uniform_visibility;
            in.ls = frame.ls;
            in.sun_direction = frame.ls.L;
            in.sun_scale = frame.sun_scale;
            if (frame.active) {
                in.visibility = c.view(d.visibility);
                in.sun_map = c.view(d.sun_map);
                in.nearest = c.view(d.nearest);
            }
            record(c.cmd(), frame_index, in, c.view(d.color), c.view(d.depth), c.extent(d.color));
        });
    return light.color;
}

} // namespace kmr
