#include "komorebi/vk/device_select.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace kmr::vk {

const char* device_type_name(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "CPU";
    default:
        return "other";
    }
}

namespace {

int type_rank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

} // namespace

std::string describe_devices(const std::vector<DeviceInfo>& devices) {
    std::string out;
    for (size_t i = 0; i < devices.size(); ++i) {
        const DeviceInfo& d = devices[i];
        out += "  [" + std::to_string(i) + "] " + d.name + " (" + device_type_name(d.type) + ", Vulkan " +
               std::to_string(VK_API_VERSION_MAJOR(d.api_version)) + "." +
               std::to_string(VK_API_VERSION_MINOR(d.api_version)) + "." +
               std::to_string(VK_API_VERSION_PATCH(d.api_version)) + ")";
        if (!d.unsuitable_reason.empty()) out += " unsuitable: " + d.unsuitable_reason;
        out += "\n";
    }
    return out;
}

size_t select_device(const std::vector<DeviceInfo>& devices, std::string_view request) {
    if (devices.empty())
        throw RuntimeError("no Vulkan device found; install a Vulkan driver "
                           "(on Debian: apt-get install mesa-vulkan-drivers)");
    if (!request.empty()) {
        size_t index = 0;
        const char* end = request.data() + request.size();
        auto [ptr, ec] = std::from_chars(request.data(), end, index);
        const bool is_index = ec == std::errc() && ptr == end;
        for (size_t i = 0; i < devices.size(); ++i) {
            bool match = is_index ? i == index : lower(devices[i].name).find(lower(request)) != std::string::npos;
            if (!match) continue;
            if (!devices[i].unsuitable_reason.empty())
                throw InputError("device '" + std::string(request) + "' is unsuitable: " +
                                 devices[i].unsuitable_reason + "\navailable devices:\n" + describe_devices(devices));
            return i;
        }
        throw InputError("no Vulkan device matches '" + std::string(request) +
                         "' (give an index or part of a name)\navailable devices:\n" + describe_devices(devices));
    }
    size_t best = devices.size();
    for (size_t i = 0; i < devices.size(); ++i) {
        if (!devices[i].unsuitable_reason.empty()) continue;
        if (best == devices.size() || type_rank(devices[i].type) < type_rank(devices[best].type)) best = i;
    }
    if (best == devices.size())
        throw RuntimeError("no Vulkan device has what Komorebi needs (Vulkan 1.3, dynamic "
                           "rendering, synchronization2, push descriptors, one graphics+compute "
                           "queue with timestamps)\navailable devices:\n" +
                           describe_devices(devices));
    return best;
}

} // namespace kmr::vk
