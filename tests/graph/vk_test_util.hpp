#pragma once
// Helpers for the executor's GPU tests: pipelines from the test shaders compiled into
// ${PROJECT_BINARY_DIR}/shaders (tests/graph/shaders), descriptor writes, read-back buffers.

#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/pipeline.hpp"

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace kmr::graph::test {

inline std::vector<uint32_t> load_spirv(const std::string& name) {
    const std::string path = std::string(KMR_GRAPH_SHADER_DIR) + "/" + name + ".spv";
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file) throw kmr::RuntimeError("cannot open " + path);
    std::vector<uint32_t> words(size_t(file.tellg()) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(words.data()), std::streamsize(words.size() * 4));
    return words;
}

inline vk::UniqueShaderModule shader_module(const vk::Context& ctx, const std::string& name) {
    std::vector<uint32_t> words = load_spirv(name);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * 4;
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
    return vk::UniqueShaderModule(ctx.device(), module);
}

inline vk::UniqueDescriptorSetLayout push_set_layout(const vk::Context& ctx,
                                                     const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &layout));
    return vk::UniqueDescriptorSetLayout(ctx.device(), layout);
}

inline vk::UniquePipelineLayout pipeline_layout(const vk::Context& ctx, VkDescriptorSetLayout set,
                                                VkPushConstantRange push) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = set ? 1 : 0;
    info.pSetLayouts = &set;
    info.pushConstantRangeCount = push.size ? 1 : 0;
    info.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout));
    return vk::UniquePipelineLayout(ctx.device(), layout);
}

/// A compute pipeline over pushed descriptors (set 0) from a test shader.
inline vk::Pipeline compute_pipeline(const vk::Context& ctx, const std::string& shader,
                                     const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    vk::Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
    p.set_layout = push_set_layout(ctx, bindings);
    p.layout = pipeline_layout(ctx, p.set_layout.get(), {});
    vk::UniqueShaderModule module = shader_module(ctx, shader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module.get();
    info.stage.pName = "main";
    info.layout = p.layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    p.pipeline = vk::UniquePipeline(ctx.device(), pipeline);
    return p;
}

/// graph_triangle.vert/.frag for dynamic rendering into one `format` target; the three NDC
/// corners are 24 bytes of vertex push constants.
inline vk::Pipeline triangle_pipeline(const vk::Context& ctx, VkFormat format) {
    vk::Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
    p.layout = pipeline_layout(ctx, VK_NULL_HANDLE, {VK_SHADER_STAGE_VERTEX_BIT, 0, 6 * sizeof(float)});
    vk::UniqueShaderModule vert = shader_module(ctx, "graph_triangle.vert");
    vk::UniqueShaderModule frag = shader_module(ctx, "graph_triangle.frag");
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                                                  VK_SHADER_STAGE_VERTEX_BIT, vert.get(), "main", nullptr},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                                                  VK_SHADER_STAGE_FRAGMENT_BIT, frag.get(), "main", nullptr}};
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blend{};
    blend.colorWriteMask = 0xf;
    VkPipelineColorBlendStateCreateInfo color_blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    color_blend.attachmentCount = 1;
    color_blend.pAttachments = &blend;
    VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &format;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &color_blend;
    info.pDynamicState = &dynamic;
    info.layout = p.layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    p.pipeline = vk::UniquePipeline(ctx.device(), pipeline);
    return p;
}

/// One image descriptor write for push descriptors; `info` must outlive the push.
inline VkWriteDescriptorSet image_write(uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pImageInfo = info;
    return w;
}

} // namespace kmr::graph::test
