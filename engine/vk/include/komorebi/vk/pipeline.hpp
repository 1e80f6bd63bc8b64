#pragma once
// Shader modules from the embedded SPIR-V and the two pipeline shapes the module uses:
// compute, and graphics with dynamic rendering. Descriptors are pushed per dispatch
// (VK_KHR_push_descriptor), so there are no pools to size or leak.

#include "komorebi/vk/unique.hpp"

#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

class Context;

/// A pipeline with its push-descriptor set layout (set 0) and push-constant range.
struct Pipeline {
    UniqueDescriptorSetLayout set_layout;
    UniquePipelineLayout layout;
    UniquePipeline pipeline;
    VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
};

/// Creates a module from an embedded shader ("sun_kernel_brute.comp"); throws
/// kmr::RuntimeError listing the embedded names if it does not exist.
UniqueShaderModule create_shader_module(const Context& ctx, const std::string& name);

/// One specialization constant (id → 32-bit value).
struct SpecConstant {
    uint32_t id = 0;
    uint32_t value = 0;
};

/// A compute pipeline over `bindings` (set 0, pushed) with `push_constant_bytes` of
/// push constants visible to the compute stage.
Pipeline create_compute_pipeline(const Context& ctx, const std::string& shader,
                                 const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                 uint32_t push_constant_bytes, const std::vector<SpecConstant>& spec = {});

/// How a colour target combines a fragment's output with what it holds.
enum class Blend {
    None,            ///< overwrite
    Add,             ///< dst += src (all channels)
    Max,             ///< dst = max(dst, src)
    Multiply,        ///< dst *= src (all channels: a transmittance product)
    AddRgbMultiplyA, ///< rgb: dst += src; alpha: dst *= src (sums plus a transmittance product)
    Alpha,           ///< classic over: src * a + dst * (1 - a)
};

/// One colour attachment of a graphics pipeline.
struct ColorTarget {
    VkFormat format = VK_FORMAT_UNDEFINED;
    Blend blend = Blend::None;
    bool write = true; ///< false: the attachment is left untouched (a depth-only pass)
};

/// What a graphics pipeline needs beyond its shaders. Viewport and scissor are dynamic.
struct GraphicsPipelineDesc {
    std::string vertex_shader;
    std::string fragment_shader;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    uint32_t push_constant_bytes = 0;
    std::vector<VkVertexInputBindingDescription> vertex_bindings;
    std::vector<VkVertexInputAttributeDescription> vertex_attributes;
    std::vector<ColorTarget> color_targets;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    bool depth_test = false;
    bool depth_write = false;
    VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
};

Pipeline create_graphics_pipeline(const Context& ctx, const GraphicsPipelineDesc& desc);

/// Shorthand for a binding visible to `stages`.
VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, VkShaderStageFlags stages);

} // namespace kmr::vk
