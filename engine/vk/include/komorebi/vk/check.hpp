#pragma once
// The one place every VkResult is checked. A failure becomes a kmr::RuntimeError whose
// message names the call and the result, e.g. "vkCreateImage: VK_ERROR_OUT_OF_DEVICE_MEMORY".

#include <vulkan/vulkan.h>

namespace kmr::vk {

/// The enum name of a VkResult ("VK_ERROR_DEVICE_LOST"), or its number if unknown.
const char* result_name(VkResult result);

/// Throws kmr::RuntimeError naming `call` and `result` unless result is VK_SUCCESS.
/// Non-error success codes (VK_SUBOPTIMAL_KHR, VK_INCOMPLETE) are returned to the caller.
VkResult check(VkResult result, const char* call);

} // namespace kmr::vk

/// Checks a Vulkan call: KMR_VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
#define KMR_VK_CHECK(expr) ::kmr::vk::check((expr), #expr)
