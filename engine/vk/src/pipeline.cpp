#include "komorebi/vk/pipeline.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/shaders.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

namespace kmr::vk {

namespace {

UniqueDescriptorSetLayout create_set_layout(const Context& ctx,
                                            const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &layout));
    return UniqueDescriptorSetLayout(ctx.device(), layout);
}

UniquePipelineLayout create_layout(const Context& ctx, VkDescriptorSetLayout set_layout, uint32_t push_bytes,
                                   VkShaderStageFlags stages) {
    VkPushConstantRange range{stages, 0, push_bytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &set_layout;
    info.pushConstantRangeCount = push_bytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout));
    return UniquePipelineLayout(ctx.device(), layout);
}

VkPipelineColorBlendAttachmentState blend_state(Blend mode) {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    b.blendEnable = mode != Blend::None;
    b.srcColorBlendFactor = b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    b.dstColorBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    switch (mode) {
    case Blend::None:
    case Blend::Add:
        break;
    case Blend::Max:
        b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_MAX;
        break;
    case Blend::Multiply:
        b.srcColorBlendFactor = b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_SRC_COLOR;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        break;
    case Blend::AddRgbMultiplyA:
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        break;
    case Blend::Alpha:
        b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        break;
    }
    return b;
}

} // namespace

VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, VkShaderStageFlags stages) {
    return {index, type, 1, stages, nullptr};
}

UniqueShaderModule create_shader_module(const Context& ctx, const std::string& name) {
    std::span<const uint32_t> words = shaders::find(name);
    if (words.empty()) {
        std::string known;
        for (auto n : shaders::names())
            known += " " + std::string(n);
        throw RuntimeError("shader '" + name + "' is not embedded; known:" + known);
    }
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * sizeof(uint32_t);
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
    ctx.set_name(VK_OBJECT_TYPE_SHADER_MODULE, (uint64_t)module, name);
    return UniqueShaderModule(ctx.device(), module);
}

Pipeline create_compute_pipeline(const Context& ctx, const std::string& shader,
                                 const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                 uint32_t push_constant_bytes, const std::vector<SpecConstant>& spec) {
    Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
    p.set_layout = create_set_layout(ctx, bindings);
    p.layout = create_layout(ctx, p.set_layout.get(), push_constant_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
    UniqueShaderModule module = create_shader_module(ctx, shader);

    std::vector<VkSpecializationMapEntry> entries;
    std::vector<uint32_t> values;
    for (size_t i = 0; i < spec.size(); ++i) {
        entries.push_back({spec[i].id, static_cast<uint32_t>(i * sizeof(uint32_t)), sizeof(uint32_t)});
        values.push_back(spec[i].value);
    }
    VkSpecializationInfo spec_info{static_cast<uint32_t>(entries.size()), entries.data(),
                                   values.size() * sizeof(uint32_t), values.data()};

    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module.get();
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = spec.empty() ? nullptr : &spec_info;
    info.layout = p.layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    p.pipeline = UniquePipeline(ctx.device(), pipeline);
    ctx.set_name(pipeline, shader);
    return p;
}

Pipeline create_graphics_pipeline(const Context& ctx, const GraphicsPipelineDesc& desc) {
    Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    p.set_layout = create_set_layout(ctx, desc.bindings);
    p.layout = create_layout(ctx, p.set_layout.get(), desc.push_constant_bytes, stages);
    UniqueShaderModule vs = create_shader_module(ctx, desc.vertex_shader);
    UniqueShaderModule fs = create_shader_module(ctx, desc.fragment_shader);

    VkPipelineShaderStageCreateInfo shader_stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr,
                                                         0, VK_SHADER_STAGE_VERTEX_BIT, vs.get(), "main", nullptr},
                                                        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr,
                                                         0, VK_SHADER_STAGE_FRAGMENT_BIT, fs.get(), "main", nullptr}};

    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(desc.vertex_bindings.size());
    vertex_input.pVertexBindingDescriptions = desc.vertex_bindings.data();
    vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(desc.vertex_attributes.size());
    vertex_input.pVertexAttributeDescriptions = desc.vertex_attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cull_mode;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depth_test;
    depth.depthWriteEnable = desc.depth_write;
    depth.depthCompareOp = desc.depth_compare;

    std::vector<VkPipelineColorBlendAttachmentState> blends;
    std::vector<VkFormat> formats;
    for (const ColorTarget& target : desc.color_targets) {
        blends.push_back(blend_state(target.blend));
        if (!target.write) blends.back().colorWriteMask = 0;
        formats.push_back(target.format);
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<uint32_t>(blends.size());
    blend.pAttachments = blends.data();

    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<uint32_t>(formats.size());
    rendering.pColorAttachmentFormats = formats.data();
    rendering.depthAttachmentFormat = desc.depth_format;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = shader_stages;
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = p.layout.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    p.pipeline = UniquePipeline(ctx.device(), pipeline);
    ctx.set_name(pipeline, desc.vertex_shader + "+" + desc.fragment_shader);
    return p;
}

} // namespace kmr::vk
