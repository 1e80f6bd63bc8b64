#include "required_features.hpp"

#include <cstring>

namespace kmr::vk {
namespace {

/// What a device was created with, gathered from wherever its create info put it.
struct Enabled {
    VkPhysicalDeviceFeatures f10{};
    VkPhysicalDeviceVulkan12Features f12{};
    VkPhysicalDeviceVulkan13Features f13{};
};

/// The three structs a feature can be set in.
struct FeatureStructs {
    VkPhysicalDeviceFeatures& f10;
    VkPhysicalDeviceVulkan12Features& f12;
    VkPhysicalDeviceVulkan13Features& f13;
};

struct Feature {
    const char* name;
    const char* home; ///< the struct the feature lives in since Vulkan 1.3
    VkBool32& (*in)(FeatureStructs);
};

/// Every feature the module needs, and why (enabled_in reads each from a create info).
const Feature kFeatures[] = {
    // The sun map blends its targets differently.
    {"independentBlend", "VkPhysicalDeviceFeatures",
     [](FeatureStructs e) -> VkBool32& { return e.f10.independentBlend; }},
    // The view's R16_UNORM visibility mask is a storage image.
    {"shaderStorageImageExtendedFormats", "VkPhysicalDeviceFeatures",
     [](FeatureStructs e) -> VkBool32& { return e.f10.shaderStorageImageExtendedFormats; }},
    // The timestamp queries are reset on the host.
    {"hostQueryReset", "VkPhysicalDeviceVulkan12Features",
     [](FeatureStructs e) -> VkBool32& { return e.f12.hostQueryReset; }},
    // Depth-only layouts (DEPTH_ATTACHMENT_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL): the view's depth
    // pass and a host's HostDepth states.
    {"separateDepthStencilLayouts", "VkPhysicalDeviceVulkan12Features",
     [](FeatureStructs e) -> VkBool32& { return e.f12.separateDepthStencilLayouts; }},
    {"dynamicRendering", "VkPhysicalDeviceVulkan13Features",
     [](FeatureStructs e) -> VkBool32& { return e.f13.dynamicRendering; }},
    {"synchronization2", "VkPhysicalDeviceVulkan13Features",
     [](FeatureStructs e) -> VkBool32& { return e.f13.synchronization2; }},
    // glslang emits LocalSizeId for vulkan1.3 targets.
    {"maintenance4", "VkPhysicalDeviceVulkan13Features",
     [](FeatureStructs e) -> VkBool32& { return e.f13.maintenance4; }},
};

template <class T> const T& as(const VkBaseInStructure* s) {
    return *reinterpret_cast<const T*>(s);
}

/// Gathers the enabled features from pEnabledFeatures and every struct of the pNext chain
/// that can carry one of kFeatures.
Enabled enabled_in(const VkDeviceCreateInfo& info) {
    Enabled e;
    if (info.pEnabledFeatures) e.f10 = *info.pEnabledFeatures;
    auto enable = [](VkBool32& into, VkBool32 value) { into = into || value; };
    for (auto* s = static_cast<const VkBaseInStructure*>(info.pNext); s; s = s->pNext) {
        switch (s->sType) {
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2:
            e.f10 = as<VkPhysicalDeviceFeatures2>(s).features;
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES: {
            const auto& f = as<VkPhysicalDeviceVulkan12Features>(s);
            enable(e.f12.hostQueryReset, f.hostQueryReset);
            enable(e.f12.separateDepthStencilLayouts, f.separateDepthStencilLayouts);
            break;
        }
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES: {
            const auto& f = as<VkPhysicalDeviceVulkan13Features>(s);
            enable(e.f13.dynamicRendering, f.dynamicRendering);
            enable(e.f13.synchronization2, f.synchronization2);
            enable(e.f13.maintenance4, f.maintenance4);
            break;
        }
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_HOST_QUERY_RESET_FEATURES:
            enable(e.f12.hostQueryReset, as<VkPhysicalDeviceHostQueryResetFeatures>(s).hostQueryReset);
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SEPARATE_DEPTH_STENCIL_LAYOUTS_FEATURES:
            enable(e.f12.separateDepthStencilLayouts,
                   as<VkPhysicalDeviceSeparateDepthStencilLayoutsFeatures>(s).separateDepthStencilLayouts);
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES:
            enable(e.f13.dynamicRendering, as<VkPhysicalDeviceDynamicRenderingFeatures>(s).dynamicRendering);
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES:
            enable(e.f13.synchronization2, as<VkPhysicalDeviceSynchronization2Features>(s).synchronization2);
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES:
            enable(e.f13.maintenance4, as<VkPhysicalDeviceMaintenance4Features>(s).maintenance4);
            break;
        default:
            break;
        }
    }
    return e;
}

} // namespace

void enable_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                     VkPhysicalDeviceVulkan13Features& f13) {
    for (const Feature& f : kFeatures)
        f.in({f10, f12, f13}) = VK_TRUE;
}

std::vector<const char*> required_extensions() {
    return {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
}

std::vector<std::string> missing_from(const VkDeviceCreateInfo& info) {
    Enabled e = enabled_in(info);
    std::vector<std::string> missing;
    for (const Feature& f : kFeatures)
        if (!f.in({e.f10, e.f12, e.f13})) missing.push_back(std::string(f.name) + " (" + f.home + ")");
    for (const char* ext : required_extensions()) {
        bool found = false;
        for (uint32_t i = 0; i < info.enabledExtensionCount; ++i)
            found = found || std::strcmp(info.ppEnabledExtensionNames[i], ext) == 0;
        if (!found) missing.push_back(std::string("extension ") + ext);
    }
    return missing;
}

} // namespace kmr::vk
