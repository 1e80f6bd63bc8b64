#pragma once
// Physical-device choice as a pure function of what the driver reports, so it is tested
// without a GPU. Preference: discrete GPU, then integrated, then virtual, then CPU
// (lavapipe); an override picks a device by index or by a case-insensitive name substring.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

/// What the module needs to know about one physical device.
struct DeviceInfo {
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t api_version = 0;
    std::string unsuitable_reason; ///< empty when the device has everything we need
};

/// "discrete GPU", "integrated GPU", "CPU", ...
const char* device_type_name(VkPhysicalDeviceType type);

/// One line per device, "  [0] llvmpipe (LLVM 15.0.6, 256 bits) — CPU, Vulkan 1.3.230".
std::string describe_devices(const std::vector<DeviceInfo>& devices);

/// Returns the index of the device to use. `request` is empty (choose automatically), a
/// decimal index, or a name substring. Throws kmr::InputError listing every device when
/// the request matches nothing suitable, and kmr::RuntimeError when no device is suitable.
size_t select_device(const std::vector<DeviceInfo>& devices, std::string_view request);

} // namespace kmr::vk
