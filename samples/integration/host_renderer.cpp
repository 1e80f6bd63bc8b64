#include "host_renderer.hpp"

#include "komorebi/base/error.hpp"

#include <cstring>

namespace kmr::samples {
namespace {

struct Vertex {
    glm::vec3 position, normal;
};

struct Push {
    glm::mat4 view_proj;
    glm::vec4 sun;
    glm::vec4 albedo;
};

/// A subpass dependency in the synchronization2-less form a Vulkan 1.0 render pass takes.
VkSubpassDependency dependency(uint32_t src, uint32_t dst, VkPipelineStageFlags src_stages, VkAccessFlags src_access,
                               VkPipelineStageFlags dst_stages, VkAccessFlags dst_access) {
    return {src, dst, src_stages, dst_stages, src_access, dst_access, 0};
}

constexpr VkPipelineStageFlags kFragmentTests =
    VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;

} // namespace

HostRenderer::HostRenderer(const HostDevice& device, const scene::Scene& scene, VkExtent2D extent,
                           const std::string& spirv_dir)
    : device_(device), extent_(extent), depth_(device, extent.width, extent.height, kDepthFormat, kDepthUsage),
      colour_(device, extent.width, extent.height, VK_FORMAT_R8G8B8A8_UNORM,
              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT) {
    try {
        std::vector<Vertex> vertices;
        for (const scene::Mesh& m : scene.meshes) {
            if (scene.materials[m.material].alpha_mode != scene::AlphaMode::Opaque || !m.instances.empty()) continue;
            const uint32_t first = uint32_t(vertices.size());
            for (uint32_t i : m.indices)
                vertices.push_back({m.positions[i], m.normals.empty() ? glm::vec3(0, 1, 0) : m.normals[i]});
            draws_.push_back({first, uint32_t(vertices.size()) - first, scene.materials[m.material].base_color_factor});
        }
        const VkDeviceSize bytes = vertices.size() * sizeof(Vertex);
        VkBufferCreateInfo buffer{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        buffer.size = bytes;
        buffer.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        SAMPLE_VK_CHECK(vkCreateBuffer(device.device(), &buffer, nullptr, &vertices_));
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device.device(), vertices_, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = device.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                           VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        SAMPLE_VK_CHECK(vkAllocateMemory(device.device(), &alloc, nullptr, &vertex_memory_));
        SAMPLE_VK_CHECK(vkBindBufferMemory(device.device(), vertices_, vertex_memory_, 0));
        void* mapped = nullptr;
        SAMPLE_VK_CHECK(vkMapMemory(device.device(), vertex_memory_, 0, bytes, 0, &mapped));
        std::memcpy(mapped, vertices.data(), bytes);
        vkUnmapMemory(device.device(), vertex_memory_);
        create_render_passes();
        create_pipelines(spirv_dir);
    } catch (...) {
        destroy();
        throw;
    }
}

HostRenderer::~HostRenderer() {
    destroy();
}

void HostRenderer::create_render_passes() {
    const VkDevice d = device_.device();
    // The depth pre-pass: cleared, written, left for Komorebi in kDepthWritten. Its external
    // dependencies: the last frame's reads of the depth before this clear, and this pass's
    // writes before whatever comes next (Komorebi's first barrier waits for late fragment tests).
    VkAttachmentDescription depth{0,
                                  kDepthFormat,
                                  VK_SAMPLE_COUNT_1_BIT,
                                  VK_ATTACHMENT_LOAD_OP_CLEAR,
                                  VK_ATTACHMENT_STORE_OP_STORE,
                                  VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                  VK_IMAGE_LAYOUT_UNDEFINED,
                                  kDepthWritten};
    VkAttachmentReference depth_ref{0, kDepthWritten};
    VkSubpassDescription depth_subpass{};
    depth_subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    depth_subpass.pDepthStencilAttachment = &depth_ref;
    const VkSubpassDependency depth_deps[2] = {
        dependency(VK_SUBPASS_EXTERNAL, 0, kFragmentTests | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, kFragmentTests,
                   VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT),
        dependency(0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT, 0)};
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &depth;
    info.subpassCount = 1;
    info.pSubpasses = &depth_subpass;
    info.dependencyCount = 2;
    info.pDependencies = depth_deps;
    SAMPLE_VK_CHECK(vkCreateRenderPass(d, &info, nullptr, &depth_pass_));

    // The lit pass: the colour cleared, the depth loaded read-only as Komorebi handed it back
    // (kDepthReadOnly, visible to both fragment-test stages) and not stored (STORE_OP_NONE: a
    // read-only attachment is not written).
    const VkAttachmentDescription lit[2] = {
        {0, VK_FORMAT_R8G8B8A8_UNORM, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE,
         VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_UNDEFINED,
         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
        {0, kDepthFormat, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_NONE,
         VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE, kDepthReadOnly, kDepthReadOnly}};
    const VkAttachmentReference colour_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference read_only_ref{1, kDepthReadOnly};
    VkSubpassDescription lit_subpass{};
    lit_subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    lit_subpass.colorAttachmentCount = 1;
    lit_subpass.pColorAttachments = &colour_ref;
    lit_subpass.pDepthStencilAttachment = &read_only_ref;
    const VkSubpassDependency lit_deps[2] = {
        // The last frame's copy of the colour image before this clear.
        dependency(VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                   VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT),
        // The colour's writes before the copy that reads it back.
        dependency(0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT)};
    info.attachmentCount = 2;
    info.pAttachments = lit;
    info.pSubpasses = &lit_subpass;
    info.pDependencies = lit_deps;
    SAMPLE_VK_CHECK(vkCreateRenderPass(d, &info, nullptr, &lit_pass_));

    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.width = extent_.width;
    fb.height = extent_.height;
    fb.layers = 1;
    const VkImageView depth_only[1] = {depth_.view()};
    fb.renderPass = depth_pass_;
    fb.attachmentCount = 1;
    fb.pAttachments = depth_only;
    SAMPLE_VK_CHECK(vkCreateFramebuffer(d, &fb, nullptr, &depth_framebuffer_));
    const VkImageView both[2] = {colour_.view(), depth_.view()};
    fb.renderPass = lit_pass_;
    fb.attachmentCount = 2;
    fb.pAttachments = both;
    SAMPLE_VK_CHECK(vkCreateFramebuffer(d, &fb, nullptr, &lit_framebuffer_));
}

void HostRenderer::create_pipelines(const std::string& spirv_dir) {
    const VkDevice d = device_.device();
    const VkDescriptorSetLayoutBinding mask{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                            VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = 1;
    set_info.pBindings = &mask;
    SAMPLE_VK_CHECK(vkCreateDescriptorSetLayout(d, &set_info, nullptr, &set_layout_));
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    SAMPLE_VK_CHECK(vkCreateDescriptorPool(d, &pool, nullptr, &descriptor_pool_));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, descriptor_pool_, 1,
                                      &set_layout_};
    SAMPLE_VK_CHECK(vkAllocateDescriptorSets(d, &alloc, &mask_set_));
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    SAMPLE_VK_CHECK(vkCreateSampler(d, &sampler, nullptr, &sampler_));
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(Push)};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &set_layout_;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &range;
    SAMPLE_VK_CHECK(vkCreatePipelineLayout(d, &layout, nullptr, &layout_));

    ShaderModule vert(d, spirv_dir + "/host_scene.vert.spv"), frag(d, spirv_dir + "/host_lit.frag.spv");
    const VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                                                        VK_SHADER_STAGE_VERTEX_BIT, vert.get(), "main", nullptr},
                                                       {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                                                        VK_SHADER_STAGE_FRAGMENT_BIT, frag.get(), "main", nullptr}};
    const VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attributes[2] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)}};
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    input.vertexBindingDescriptionCount = 1;
    input.pVertexBindingDescriptions = &binding;
    input.vertexAttributeDescriptionCount = 2;
    input.pVertexAttributeDescriptions = attributes;
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    const VkViewport viewport{0, 0, float(extent_.width), float(extent_.height), 0, 1};
    const VkRect2D scissor{{0, 0}, extent_};
    VkPipelineViewportStateCreateInfo view{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    view.viewportCount = view.scissorCount = 1;
    view.pViewports = &viewport;
    view.pScissors = &scissor;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo samples{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    samples.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    const VkPipelineColorBlendAttachmentState blend_attachment{
        VK_FALSE,
        {},
        {},
        {},
        {},
        {},
        {},
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 1; // the depth pre-pass: vertex shader only
    info.pStages = stages;
    info.pVertexInputState = &input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &view;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &samples;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.layout = layout_;
    info.renderPass = depth_pass_;
    SAMPLE_VK_CHECK(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &depth_pipeline_));
    // The lit pass: what the pre-pass left is tested (LESS_OR_EQUAL: the same triangles give
    // the same depths), nothing is written.
    depth.depthWriteEnable = VK_FALSE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    blend.attachmentCount = 1;
    blend.pAttachments = &blend_attachment;
    info.stageCount = 2;
    info.renderPass = lit_pass_;
    SAMPLE_VK_CHECK(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &lit_pipeline_));
}

void HostRenderer::draw_meshes(VkCommandBuffer cmd, const glm::mat4& view_proj, glm::vec4 sun) const {
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices_, &offset);
    for (const Draw& draw : draws_) {
        const Push push{view_proj, sun, draw.albedo};
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push,
                           &push);
        vkCmdDraw(cmd, draw.vertex_count, 1, draw.first_vertex, 0);
    }
}

void HostRenderer::depth_prepass(VkCommandBuffer cmd, const glm::mat4& view_proj) const {
    VkClearValue clear{};
    clear.depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = depth_pass_;
    begin.framebuffer = depth_framebuffer_;
    begin.renderArea = {{0, 0}, extent_};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_pipeline_);
    draw_meshes(cmd, view_proj, glm::vec4(0.0f));
    vkCmdEndRenderPass(cmd);
}

void HostRenderer::lit_pass(VkCommandBuffer cmd, const glm::mat4& view_proj, glm::vec4 sun, VkImageView mask) const {
    // One frame at a time here, and the set is bound after this write: rewriting it is safe.
    const VkDescriptorImageInfo image{sampler_, mask, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = mask_set_;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(device_.device(), 1, &write, 0, nullptr);
    VkClearValue clear[2] = {};
    clear[0].color = {{0.55f, 0.7f, 0.9f, 1.0f}}; // the sky
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = lit_pass_;
    begin.framebuffer = lit_framebuffer_;
    begin.renderArea = {{0, 0}, extent_};
    begin.clearValueCount = 2;
    begin.pClearValues = clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, lit_pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &mask_set_, 0, nullptr);
    draw_meshes(cmd, view_proj, sun);
    vkCmdEndRenderPass(cmd);
}

void HostRenderer::destroy() {
    const VkDevice d = device_.device();
    vkDestroyPipeline(d, lit_pipeline_, nullptr);
    vkDestroyPipeline(d, depth_pipeline_, nullptr);
    vkDestroyPipelineLayout(d, layout_, nullptr);
    vkDestroySampler(d, sampler_, nullptr);
    vkDestroyDescriptorPool(d, descriptor_pool_, nullptr);
    vkDestroyDescriptorSetLayout(d, set_layout_, nullptr);
    vkDestroyFramebuffer(d, lit_framebuffer_, nullptr);
    vkDestroyFramebuffer(d, depth_framebuffer_, nullptr);
    vkDestroyRenderPass(d, lit_pass_, nullptr);
    vkDestroyRenderPass(d, depth_pass_, nullptr);
    vkDestroyBuffer(d, vertices_, nullptr);
    vkFreeMemory(d, vertex_memory_, nullptr);
    lit_pipeline_ = depth_pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    sampler_ = VK_NULL_HANDLE;
    descriptor_pool_ = VK_NULL_HANDLE;
    set_layout_ = VK_NULL_HANDLE;
    lit_framebuffer_ = depth_framebuffer_ = VK_NULL_HANDLE;
    lit_pass_ = depth_pass_ = VK_NULL_HANDLE;
    vertices_ = VK_NULL_HANDLE;
    vertex_memory_ = VK_NULL_HANDLE;
}

} // namespace kmr::samples
