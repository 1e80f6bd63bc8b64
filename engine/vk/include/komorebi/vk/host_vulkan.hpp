#pragma once
// The Vulkan objects a host engine hands the module (kmr::Module, vk::Context).

#include <cstdint>
#include <vulkan/vulkan.h>

namespace kmr::vk {

/// Vulkan objects a host engine created itself. A Context made from them borrows them:
/// it destroys none of them, and validation is whatever the host enabled.
struct HostVulkan {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE; ///< graphics + compute, with timestamps
    uint32_t queue_family = 0;
    /// The create info `device` was made with (its pEnabledFeatures, pNext feature chain and
    /// extensions), read while the module is constructed only: it checks that everything it
    /// needs was enabled and names what was not.
    const VkDeviceCreateInfo* device_info = nullptr;
};

} // namespace kmr::vk
