#include "host_vulkan_device.hpp"

#include "komorebi/base/error.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <stb/stb_image_write.h>

namespace kmr::samples {

namespace {

const char* result_name(VkResult r) {
    switch (r) {
    case VK_NOT_READY:
        return "VK_NOT_READY";
    case VK_TIMEOUT:
        return "VK_TIMEOUT";
    case VK_INCOMPLETE:
        return "VK_INCOMPLETE";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
        return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
        return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED:
        return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST:
        return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_MEMORY_MAP_FAILED:
        return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT:
        return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT:
        return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT:
        return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER:
        return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_FORMAT_NOT_SUPPORTED:
        return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    default:
        return nullptr;
    }
}

} // namespace

void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    const char* name = result_name(result);
    throw RuntimeError(std::string(call) + ": " + (name ? name : "VkResult " + std::to_string(int(result))));
}

VKAPI_ATTR VkBool32 VKAPI_CALL HostDevice::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                      VkDebugUtilsMessageTypeFlagsEXT,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<HostDevice*>(user);
    ++self->messages_;
    std::fprintf(stderr, "[%s] %s\n", self->label_.c_str(), data->pMessage);
    return VK_FALSE;
}

HostDevice::HostDevice(std::string label) : label_(std::move(label)) {
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* ext = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, nullptr, 1, &sync};
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &features};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &layer;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &ext;
    SAMPLE_VK_CHECK(vkCreateInstance(&info, nullptr, &instance_));
    try {
        VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        m.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                        VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        m.pfnUserCallback = on_message;
        m.pUserData = this;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        SAMPLE_VK_CHECK(create(instance_, &m, nullptr, &messenger_));

        uint32_t n = 1;
        VkResult r = vkEnumeratePhysicalDevices(instance_, &n, &physical_);
        if (n == 0 || (r != VK_SUCCESS && r != VK_INCOMPLETE)) throw RuntimeError("the host found no Vulkan device");
        // The host enables what the module asks for, on top of whatever it needs itself.
        Module::enable_required_features(f2_.features, f12_, f13_);
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        q.queueFamilyIndex = family_; // family 0: graphics + compute on every driver these samples target
        q.queueCount = 1;
        q.pQueuePriorities = &priority;
        VkDeviceCreateInfo& d = device_info_;
        d.queueCreateInfoCount = 1;
        d.pQueueCreateInfos = &q;
        d.enabledExtensionCount = uint32_t(extensions_.size());
        d.ppEnabledExtensionNames = extensions_.data();
        SAMPLE_VK_CHECK(vkCreateDevice(physical_, &d, nullptr, &device_));
        d.queueCreateInfoCount = 0, d.pQueueCreateInfos = nullptr; // q goes out of scope
        vkGetDeviceQueue(device_, family_, 0, &queue_);
    } catch (...) {
        destroy();
        throw;
    }
}

HostDevice::~HostDevice() {
    destroy();
}

void HostDevice::destroy() {
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy_messenger(instance_, messenger_, nullptr);
    }
    vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

uint32_t HostDevice::memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(physical_, &props);
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((type_bits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw RuntimeError("the host's device has no memory type with flags " + std::to_string(flags));
}

HostImage::HostImage(const HostDevice& host, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage)
    : device_(host.device()) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    SAMPLE_VK_CHECK(vkCreateImage(device_, &info, nullptr, &image_));
    try {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, image_, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = host.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        SAMPLE_VK_CHECK(vkAllocateMemory(device_, &alloc, nullptr, &memory_));
        SAMPLE_VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image_;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format;
        const bool depth =
            format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_X8_D24_UNORM_PACK32;
        view.subresourceRange = {depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        SAMPLE_VK_CHECK(vkCreateImageView(device_, &view, nullptr, &view_));
    } catch (...) {
        destroy();
        throw;
    }
}

HostImage::~HostImage() {
    destroy();
}

void HostImage::destroy() {
    vkDestroyImageView(device_, view_, nullptr);
    vkDestroyImage(device_, image_, nullptr);
    vkFreeMemory(device_, memory_, nullptr);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

HostCommands::HostCommands(const HostDevice& host) : host_(host) {
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = host.queue_family();
    SAMPLE_VK_CHECK(vkCreateCommandPool(host.device(), &pool, nullptr, &pool_));
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool_,
                                      VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    if (const VkResult r = vkAllocateCommandBuffers(host.device(), &alloc, &cmd_); r != VK_SUCCESS) {
        vkDestroyCommandPool(host.device(), pool_, nullptr);
        check(r, "vkAllocateCommandBuffers");
    }
}

HostCommands::~HostCommands() {
    vkDestroyCommandPool(host_.device(), pool_, nullptr);
}

VkCommandBuffer HostCommands::begin() {
    SAMPLE_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    SAMPLE_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    return cmd_;
}

void HostCommands::submit_and_wait() {
    SAMPLE_VK_CHECK(vkEndCommandBuffer(cmd_));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    SAMPLE_VK_CHECK(vkQueueSubmit(host_.queue(), 1, &submit, VK_NULL_HANDLE));
    SAMPLE_VK_CHECK(vkQueueWaitIdle(host_.queue()));
}

SampleArgs parse_sample_args(int argc, char** argv, SampleArgs args) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            args.out = argv[++i];
        else if (a == "--frames" && i + 1 < argc) {
            const std::string n = argv[++i];
            if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || n.size() > 6)
                throw InputError("--frames: '" + n + "' is not a frame count");
            args.frames = uint32_t(std::stoul(n));
        } else
            throw InputError("unknown argument '" + a + "' (use --out FILE.png, --frames N)");
    }
    return args;
}

int sample_main(const char* name, int argc, char** argv, int (*run)(int, char**)) {
    try {
        return run(argc, argv);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", name, e.what());
        return 1;
    }
}

ShaderModule::ShaderModule(VkDevice device, const std::string& spirv_path) : device_(device) {
    std::ifstream in(spirv_path, std::ios::binary | std::ios::ate);
    if (!in) throw RuntimeError("cannot read " + spirv_path);
    std::vector<uint32_t> words(static_cast<size_t>(in.tellg()) / 4);
    in.seekg(0);
    in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * 4;
    info.pCode = words.data();
    SAMPLE_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module_));
}

ShaderModule::~ShaderModule() {
    vkDestroyShaderModule(device_, module_, nullptr);
}

std::vector<uint8_t> download_rgba8(const HostDevice& host, VkImage image, uint32_t width, uint32_t height,
                                    VkImageLayout layout, VkPipelineStageFlags2 stages, VkAccessFlags2 access) {
    const VkDevice device = host.device();
    const VkDeviceSize size = VkDeviceSize(width) * height * 4;
    // A host-visible staging buffer, a one-off command pool, and both freed on every path.
    struct Staging {
        VkDevice device;
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkCommandPool pool = VK_NULL_HANDLE;
        ~Staging() {
            vkDestroyCommandPool(device, pool, nullptr);
            vkDestroyBuffer(device, buffer, nullptr);
            vkFreeMemory(device, memory, nullptr);
        }
    } s{device};
    VkBufferCreateInfo buffer_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    buffer_info.size = size;
    buffer_info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    SAMPLE_VK_CHECK(vkCreateBuffer(device, &buffer_info, nullptr, &s.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, s.buffer, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = host.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                     VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    SAMPLE_VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &s.memory));
    SAMPLE_VK_CHECK(vkBindBufferMemory(device, s.buffer, s.memory, 0));

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool_info.queueFamilyIndex = host.queue_family();
    SAMPLE_VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &s.pool));
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkCommandBufferAllocateInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, s.pool,
                                         VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    SAMPLE_VK_CHECK(vkAllocateCommandBuffers(device, &cmd_info, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SAMPLE_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    // Wait for the image's last use and take it to TRANSFER_SRC_OPTIMAL for the copy.
    image_barrier(cmd, image, stages, access, layout, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.buffer, 1, &region);
    // Make the copy's writes visible to the host's read of the mapped memory.
    VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo host_dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    host_dep.memoryBarrierCount = 1;
    host_dep.pMemoryBarriers = &to_host;
    vkCmdPipelineBarrier2(cmd, &host_dep);
    SAMPLE_VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    SAMPLE_VK_CHECK(vkQueueSubmit(host.queue(), 1, &submit, VK_NULL_HANDLE));
    SAMPLE_VK_CHECK(vkQueueWaitIdle(host.queue()));

    std::vector<uint8_t> pixels(size);
    void* mapped = nullptr;
    SAMPLE_VK_CHECK(vkMapMemory(device, s.memory, 0, size, 0, &mapped));
    std::memcpy(pixels.data(), mapped, size);
    vkUnmapMemory(device, s.memory);
    return pixels;
}

void image_barrier(VkCommandBuffer cmd, VkImage image, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkImageLayout old_layout, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                   VkImageLayout new_layout) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = old_layout;
    b.newLayout = new_layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void write_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
    if (!stbi_write_png(path.c_str(), int(width), int(height), 4, rgba, int(width * 4)))
        throw RuntimeError("cannot write " + path);
}

} // namespace kmr::samples
