#include "komorebi/harness/lighting_pass.hpp"

#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "module/module_access.hpp"
#include "passes/caster_draws.hpp"

#include <cmath>
#include <cstring>

namespace kmr {

namespace {

struct LightingPush {
    glm::mat4 view_proj;
    glm::vec4 sun_dir_scale;
    glm::vec4 material;
    glm::vec4 base_color;
};
static_assert(sizeof(LightingPush) <= 128);

/// lighting.vert / lighting.frag's Frame block.
struct FrameUniforms {
    WindGpu wind;
    glm::vec4 sun; ///< 1 where the mask is bound (the sun is up), 0 otherwise
};

VkWriteDescriptorSet image_write(uint32_t binding, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = info;
    return w;
}

} // namespace

LightingPass::LightingPass(const vk::Context& ctx, const Module& module, VkFormat color_format)
    : ctx_(ctx), module_(module) {
    const VkShaderStageFlags fs = VK_SHADER_STAGE_FRAGMENT_BIT;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_shader = "lighting.vert";
    desc.fragment_shader = "lighting.frag";
    desc.bindings = {vk::binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs),
                     vk::binding(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs),
                     vk::binding(3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | fs)};
    desc.push_constant_bytes = sizeof(LightingPush);
    desc.vertex_bindings = caster_vertex_bindings();
    desc.vertex_attributes = caster_vertex_attributes(true);
    desc.color_targets = {{color_format, vk::Blend::None}};
    desc.depth_format = kDepthFormat;
    desc.depth_test = true;
    desc.depth_write = false;
    desc.depth_compare = VK_COMPARE_OP_EQUAL;
    pipeline_ = vk::create_graphics_pipeline(ctx, desc);
    // Depth pre-pass: alpha test only, no colour target; reversed Z keeps the nearer surface.
    vk::GraphicsPipelineDesc depth_desc = desc;
    depth_desc.fragment_shader = "lighting_depth.frag";
    depth_desc.color_targets = {};
    depth_desc.depth_write = true;
    depth_desc.depth_compare = kReversedZ ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS;
    depth_pipeline_ = vk::create_graphics_pipeline(ctx, depth_desc);
    nearest_ = vk::create_clamped_sampler(ctx, VK_FILTER_NEAREST);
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

glm::dmat4 LightingPass::view_proj(const Camera& camera, VkExtent2D extent) {
    return view_projection(camera, double(extent.width) / double(extent.height), kReversedZ);
}

void LightingPass::draw(VkCommandBuffer cmd, const vk::Pipeline& pipeline, uint64_t frame_index,
                        const LightingInputs& in, VkImageView mask, VkExtent2D extent) const {
    const GpuScene& scene = ModuleAccess::scene(module_);
    if (scene.empty()) return;
    const vk::Buffer& ubo = uniforms_[frame_index % kFramesInFlight];
    const FrameUniforms u{in.wind, glm::vec4(mask ? 1.0f : 0.0f, 0, 0, 0)};
    std::memcpy(ubo.mapped(), &u, sizeof u);

    set_full_viewport(cmd, extent);

    // Positions on the GPU are relative to the scene's local origin; the two pipelines must
    // get the very same matrix (depth EQUAL).
    LightingPush push{};
    push.view_proj =
        glm::mat4(view_projection(in.camera, double(extent.width) / double(extent.height), kReversedZ, scene.origin()));
    push.sun_dir_scale = glm::vec4(glm::vec3(in.sun.direction), in.sun.up ? in.sun.scale : 0.0f);

    VkDescriptorImageInfo v{nearest_.get(), mask ? mask : dummy_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorBufferInfo frame{ubo.handle(), 0, sizeof(FrameUniforms)};
    VkWriteDescriptorSet frame_write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    frame_write.dstBinding = 3;
    frame_write.descriptorCount = 1;
    frame_write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    frame_write.pBufferInfo = &frame;
    const VkWriteDescriptorSet writes[] = {image_write(1, &v), frame_write};
    draw_casters(ctx_, cmd, scene, pipeline, in.draws.runs, writes, [&](const GpuDraw& draw) {
        push.material = material_constants(draw.material);
        push.base_color =
            glm::vec4(glm::vec3(draw.material.base_color), in.curve == DisplayCurve::ThesisGamma ? 1.0f : 0.0f);
        vkCmdPushConstants(cmd, pipeline.layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof push, &push);
    });
}

graph::ImageHandle LightingPass::add_depth(graph::RenderGraph& graph, VkExtent2D extent, const LightingInputs& inputs,
                                           uint64_t frame_index) {
    struct DepthData {
        graph::ImageHandle depth;
    };
    return graph
        .add_pass<DepthData>(
            "view_depth", graph::PassKind::Graphics,
            [&](graph::PassBuilder& b, DepthData& d) {
                d.depth = b.depth_output(b.create_image("view_depth", {extent.width, extent.height, kDepthFormat}));
            },
            [this, inputs, frame_index](const DepthData& d, graph::PassContext& c) {
                const VkExtent2D e = c.extent(d.depth);
                VkRenderingAttachmentInfo depth_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                depth_info.imageView = c.view(d.depth);
                depth_info.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
                depth_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
                depth_info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
                depth_info.clearValue.depthStencil = {kReversedZ ? 0.0f : 1.0f, 0};
                VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
                info.renderArea = {{0, 0}, e};
                info.layerCount = 1;
                info.pDepthAttachment = &depth_info;
                vkCmdBeginRendering(c.cmd(), &info);
                draw(c.cmd(), depth_pipeline_, frame_index, inputs, VK_NULL_HANDLE, e);
                vkCmdEndRendering(c.cmd());
            })
        .depth;
}

graph::ImageHandle LightingPass::add_to_graph(graph::RenderGraph& graph, graph::ImageHandle color,
                                              graph::ImageHandle depth, graph::ImageHandle mask,
                                              const LightingInputs& inputs, uint64_t frame_index) {
    struct LightData {
        graph::ImageHandle mask, color, depth;
    };
    return graph
        .add_pass<LightData>(
            "lighting", graph::PassKind::Graphics,
            [&](graph::PassBuilder& b, LightData& d) {
                if (mask.valid()) d.mask = b.sample(mask, graph::Shader::Fragment);
                d.color = b.color_output(color);
                d.depth = b.depth_read(depth);
            },
            [this, inputs, frame_index](const LightData& d, graph::PassContext& c) {
                const VkExtent2D e = c.extent(d.color);
                VkRenderingAttachmentInfo color_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                color_info.imageView = c.view(d.color);
                color_info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
                color_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
                color_info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
                color_info.clearValue.color = {{0.45f, 0.62f, 0.85f, 1.0f}}; // sky
                VkRenderingAttachmentInfo depth_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                depth_info.imageView = c.view(d.depth);
                depth_info.imageLayout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
                depth_info.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                depth_info.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
                VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
                info.renderArea = {{0, 0}, e};
                info.layerCount = 1;
                info.colorAttachmentCount = 1;
                info.pColorAttachments = &color_info;
                info.pDepthAttachment = &depth_info;
                vkCmdBeginRendering(c.cmd(), &info);
                draw(c.cmd(), pipeline_, frame_index, inputs, d.mask.valid() ? c.view(d.mask) : VK_NULL_HANDLE, e);
                vkCmdEndRendering(c.cmd());
            })
        .color;
}

LitView add_lit_view(graph::RenderGraph& graph, Module& module, LightingPass& lighting, const LitViewRequest& r,
                     graph::ImageHandle color, VkExtent2D extent, uint64_t frame_index) {
    LightingInputs in;
    in.wind = r.settings.wind;
    in.camera = r.camera;
    in.curve = r.curve;
    const glm::dmat4 world_to_clip = LightingPass::view_proj(r.camera, extent);
    const ViewDetail detail{r.camera.position,
                            2.0 * std::tan(glm::radians(r.camera.vertical_fov_deg) / 2.0) / double(extent.height)};
    in.draws = visible_in_view(ModuleAccess::scene(module).summary(), world_to_clip, detail);
    ViewRequest view;
    view.camera = r.cascade_camera.value_or(r.camera);
    view.transform = {world_to_clip, LightingPass::kReversedZ};
    view.depth = lighting.add_depth(graph, extent, in, frame_index);
    view.cascades = r.cascades;
    view.write_positions = r.write_positions;
    LitView out;
    out.instances_drawn = in.draws.instances, out.triangles_drawn = in.draws.triangles;
    out.view = module.add_view_to_graph(graph, r.settings, view, extent);
    in.sun = out.view.sun;
    if (color.valid()) out.color = lighting.add_to_graph(graph, color, view.depth, out.view.mask, in, frame_index);
    return out;
}

} // namespace kmr
