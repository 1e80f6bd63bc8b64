#include "komorebi/vk/context.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "required_features.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace kmr::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

bool has_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
    for (const auto& e : list)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

std::vector<VkExtensionProperties> device_extensions(VkPhysicalDevice pd) {
    uint32_t n = 0;
    KMR_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> list(n);
    KMR_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, list.data()));
    return list;
}

/// The first queue family with graphics, compute and timestamps (and present, if asked).
std::optional<uint32_t> pick_queue_family(VkPhysicalDevice pd, VkSurfaceKHR surface) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i) {
        const auto& f = families[i];
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((f.queueFlags & need) != need || f.timestampValidBits == 0) continue;
        if (surface != VK_NULL_HANDLE) {
            VkBool32 present = VK_FALSE;
            KMR_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(pd, i, surface, &present));
            if (!present) continue;
        }
        return i;
    }
    return std::nullopt;
}

/// Empty when `pd` has everything the module needs, else the first thing it lacks.
std::string unsuitable_reason(VkPhysicalDevice pd, VkSurfaceKHR surface) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    if (props.apiVersion < VK_API_VERSION_1_3) return "needs Vulkan 1.3";
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    if (!f13.dynamicRendering) return "no dynamicRendering";
    if (!f13.synchronization2) return "no synchronization2";
    if (!f2.features.independentBlend) return "no independentBlend";
    if (!f2.features.shaderStorageImageExtendedFormats) return "no shaderStorageImageExtendedFormats";
    auto exts = device_extensions(pd);
    if (!has_extension(exts, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) return "no VK_KHR_push_descriptor";
    if (surface != VK_NULL_HANDLE && !has_extension(exts, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
        return "no VK_KHR_swapchain";
    if (!pick_queue_family(pd, surface))
        return surface ? "no queue with graphics, compute, timestamps and present"
                       : "no queue with graphics, compute and timestamps";
    return {};
}

std::vector<VkPhysicalDevice> enumerate_physical_devices(VkInstance instance) {
    uint32_t n = 0;
    KMR_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> list(n);
    KMR_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, list.data()));
    return list;
}

DeviceInfo describe(VkPhysicalDevice pd, VkSurfaceKHR surface) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(pd, &props);
    return {props.deviceName, props.deviceType, props.apiVersion, unsuitable_reason(pd, surface)};
}

VkInstance create_plain_instance(const VkInstanceCreateInfo& info) {
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&info, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw RuntimeError("no Vulkan driver is installed (vkCreateInstance: "
                           "VK_ERROR_INCOMPATIBLE_DRIVER); on Debian: apt-get install "
                           "mesa-vulkan-drivers");
    KMR_VK_CHECK(r);
    return instance;
}

} // namespace

Validation parse_validation(const std::string& text, const char* source) {
    if (text == "off" || text == "0") return Validation::Off;
    if (text == "on" || text == "1") return Validation::On;
    if (text == "sync") return Validation::Sync;
    throw InputError(std::string(source) + ": '" + text + "' is not a validation mode (off, on, sync)");
}

std::vector<DeviceInfo> Context::list_devices() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance = create_plain_instance(info);
    std::vector<DeviceInfo> out;
    try {
        for (VkPhysicalDevice pd : enumerate_physical_devices(instance))
            out.push_back(describe(pd, VK_NULL_HANDLE));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

Context::Context(const ContextOptions& options) {
    if (options.validation) {
        validation_ = *options.validation;
    } else if (std::string v = env("KOMOREBI_VALIDATION"); !v.empty()) {
        validation_ = parse_validation(v, "KOMOREBI_VALIDATION");
    } else {
#ifdef NDEBUG
        validation_ = Validation::Off;
#else
        validation_ = Validation::Sync;
#endif
    }
    try {
        create_instance(options);
        if (options.create_surface) surface_ = options.create_surface(instance_);
        choose_physical_device(options);
        create_device(surface_ != VK_NULL_HANDLE);
    } catch (...) {
        destroy(); // the destructor does not run for a constructor that throws
        throw;
    }
}

Context::Context(const HostVulkan& host) : borrowed_(true) {
    if (!host.instance || !host.physical_device || !host.device || !host.queue)
        throw RuntimeError("HostVulkan: instance, physical device, device and queue must all be set");
    instance_ = host.instance;
    physical_device_ = host.physical_device;
    device_ = host.device;
    queue_ = host.queue;
    queue_family_ = host.queue_family;
    device_info_ = describe(physical_device_, VK_NULL_HANDLE);
    if (!device_info_.unsuitable_reason.empty())
        throw RuntimeError("the host's device '" + device_info_.name +
                           "' cannot run Komorebi: " + device_info_.unsuitable_reason);
    if (!host.device_info)
        throw RuntimeError("HostVulkan::device_info is null: hand the VkDeviceCreateInfo the device was created "
                           "with, so that Komorebi can check the features and extensions it needs");
    if (const std::vector<std::string> missing = missing_from(*host.device_info); !missing.empty()) {
        std::string list;
        for (const std::string& m : missing)
            list += (list.empty() ? "" : ", ") + m;
        throw RuntimeError("the host's device was created without what Komorebi needs: " + list +
                           "; call kmr::Module::enable_required_features and required_device_extensions before "
                           "vkCreateDevice");
    }
    vkGetPhysicalDeviceProperties(physical_device_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
    // Debug names and labels only if the host enabled VK_EXT_debug_utils (null otherwise).
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    cmd_begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
        vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
    cmd_end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
        vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
    cmd_push_descriptor_set_ =
        reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    if (!cmd_push_descriptor_set_) throw RuntimeError("the host's device was created without VK_KHR_push_descriptor");
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = queue_family_;
    KMR_VK_CHECK(vkCreateCommandPool(device_, &pool, nullptr, &transient_pool_));
}

std::vector<const char*> Context::required_device_extensions() {
    return required_extensions();
}

void Context::enable_required_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                                       VkPhysicalDeviceVulkan13Features& f13) {
    enable_features(f10, f12, f13);
}

Context::~Context() {
    destroy();
}

void Context::destroy() {
    if (borrowed_) {
        if (device_ && transient_pool_) {
            vkDeviceWaitIdle(device_);
            vkDestroyCommandPool(device_, transient_pool_, nullptr);
        }
        transient_pool_ = VK_NULL_HANDLE;
        device_ = VK_NULL_HANDLE;
        instance_ = VK_NULL_HANDLE;
        return;
    }
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (transient_pool_) vkDestroyCommandPool(device_, transient_pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
        transient_pool_ = VK_NULL_HANDLE;
    }
    if (instance_) {
        if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
        if (messenger_) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroy) destroy(instance_, messenger_, nullptr);
        }
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
        surface_ = VK_NULL_HANDLE;
        messenger_ = VK_NULL_HANDLE;
    }
}

void Context::create_instance(const ContextOptions& options) {
    std::vector<const char*> extensions = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    for (const auto& e : options.instance_extensions)
        extensions.push_back(e.c_str());

    std::vector<const char*> layers;
    if (validation_ != Validation::Off) {
        uint32_t n = 0;
        KMR_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
        std::vector<VkLayerProperties> available(n);
        KMR_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, available.data()));
        bool found = false;
        for (const auto& l : available)
            found |= std::strcmp(l.layerName, kValidationLayer) == 0;
        if (!found)
            throw RuntimeError(std::string("validation was requested but ") + kValidationLayer +
                               " is not installed (apt-get install vulkan-validationlayers), "
                               "or set KOMOREBI_VALIDATION=off");
        layers.push_back(kValidationLayer);
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = options.app_name.c_str();
    app.pEngineName = "komorebi";
    app.apiVersion = VK_API_VERSION_1_3;

    VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger_info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger_info.pfnUserCallback = &Context::on_message;
    messenger_info.pUserData = this;

    const VkValidationFeatureEnableEXT sync_feature = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync_feature;
    if (validation_ == Validation::Sync) messenger_info.pNext = &features;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    // The messenger in pNext also catches messages from vkCreateInstance itself.
    info.pNext = validation_ != Validation::Off ? &messenger_info : nullptr;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    instance_ = create_plain_instance(info);

    if (validation_ != Validation::Off) {
        messenger_info.pNext = nullptr;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        KMR_VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_));
    }
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    cmd_begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
        vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
    cmd_end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
        vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
}

void Context::choose_physical_device(const ContextOptions& options) {
    std::vector<VkPhysicalDevice> devices = enumerate_physical_devices(instance_);
    std::vector<DeviceInfo> infos;
    for (VkPhysicalDevice pd : devices)
        infos.push_back(describe(pd, surface_));
    std::string request = options.device.empty() ? env("KOMOREBI_DEVICE") : options.device;
    size_t index = select_device(infos, request);
    physical_device_ = devices[index];
    device_info_ = infos[index];
    vkGetPhysicalDeviceProperties(physical_device_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
    queue_family_ = *pick_queue_family(physical_device_, surface_);
}

void Context::create_device(bool want_swapchain) {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    enable_required_features(features.features, f12, f13);

    std::vector<const char*> extensions = required_device_extensions();
    if (want_swapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue_info;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    KMR_VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    cmd_push_descriptor_set_ =
        reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));

    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = queue_family_;
    KMR_VK_CHECK(vkCreateCommandPool(device_, &pool, nullptr, &transient_pool_));
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Context*>(user);
    const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    (error ? self->errors_ : self->warnings_)++;
    std::fprintf(stderr, "[vulkan %s] %s\n", error ? "error" : "warning",
                 data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;
}

void Context::set_name(VkObjectType type, uint64_t handle, const std::string& name) const {
    if (!set_object_name_ || handle == 0) return;
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    KMR_VK_CHECK(set_object_name_(device_, &info));
}

void Context::begin_label(VkCommandBuffer cmd, const char* name) const {
    if (!cmd_begin_label_) return;
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name;
    cmd_begin_label_(cmd, &label);
}

void Context::end_label(VkCommandBuffer cmd) const {
    if (cmd_end_label_) cmd_end_label_(cmd);
}

void Context::push_descriptors(VkCommandBuffer cmd, VkPipelineBindPoint bind_point, VkPipelineLayout layout,
                               uint32_t set, const std::vector<VkWriteDescriptorSet>& writes) const {
    cmd_push_descriptor_set_(cmd, bind_point, layout, set, static_cast<uint32_t>(writes.size()), writes.data());
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
        if ((type_bits & (1u << i)) && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw RuntimeError("no memory type with flags " + std::to_string(flags) + " among bits " +
                       std::to_string(type_bits));
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
    ++submissions_;
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = transient_pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
    UniqueFence fence;
    try {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        KMR_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
        record(cmd);
        KMR_VK_CHECK(vkEndCommandBuffer(cmd));
        VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence f = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &f));
        fence = UniqueFence(device_, f);
        VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmd_info.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmd_info;
        KMR_VK_CHECK(vkQueueSubmit2(queue_, 1, &submit, fence.get()));
        KMR_VK_CHECK(vkWaitForFences(device_, 1, &f, VK_TRUE, UINT64_MAX));
    } catch (...) {
        vkQueueWaitIdle(queue_);
        vkFreeCommandBuffers(device_, transient_pool_, 1, &cmd);
        throw;
    }
    vkFreeCommandBuffers(device_, transient_pool_, 1, &cmd);
}

} // namespace kmr::vk
