#pragma once
// The device features and extensions the module needs, in one list: Context enables them on
// its own device and checks that a host's device was created with them.

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

/// Sets every required feature in the three structs.
void enable_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                     VkPhysicalDeviceVulkan13Features& f13);

/// The device extensions the module needs.
std::vector<const char*> required_extensions();

/// What `info` (the create info a host made its device with: pEnabledFeatures, its pNext
/// chain of VkPhysicalDeviceFeatures2, Vulkan11/12/13Features or the features' own structs,
/// and its extensions) leaves out, each as "dynamicRendering (VkPhysicalDeviceVulkan13Features)"
/// or "extension VK_KHR_push_descriptor". Empty when it has everything.
std::vector<std::string> missing_from(const VkDeviceCreateInfo& info);

} // namespace kmr::vk
