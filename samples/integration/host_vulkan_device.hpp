#pragma once
// What the integration samples' host engine owns, in plain Vulkan: its instance with
// validation and a messenger of its own, a device created with Komorebi's requirements,
// images with their memory, a read-back, and PNG output (stb_image_write).

#include "komorebi/komorebi.hpp"

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::samples {

/// Throws kmr::RuntimeError naming `call` and `result` unless `result` is VK_SUCCESS.
void check(VkResult result, const char* call);
#define SAMPLE_VK_CHECK(call) ::kmr::samples::check((call), #call)

/// The host's instance (validation with synchronization checks), its messenger counting
/// every warning and error, and a device with one graphics + compute queue.
class HostDevice {
  public:
    /// Messages print to stderr as "[`label`] ...".
    explicit HostDevice(std::string label);
    ~HostDevice();
    HostDevice(const HostDevice&) = delete;
    HostDevice& operator=(const HostDevice&) = delete;

    /// What the host hands Komorebi (it keeps ownership).
    vk::HostVulkan host_vulkan() const { return {instance_, physical_, device_, queue_, family_, &device_info_}; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return family_; }
    /// Validation warnings and errors seen so far.
    uint32_t messages() const { return messages_.load(); }
    /// A memory type with `flags` among `type_bits`; throws if none exists.
    uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

  private:
    void destroy();
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    std::string label_;
    std::atomic<uint32_t> messages_{0};
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t family_ = 0;
    // What the device was created with, kept for Komorebi's check of its features.
    VkPhysicalDeviceVulkan13Features f13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13_};
    VkPhysicalDeviceFeatures2 f2_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12_};
    std::vector<const char*> extensions_ = Module::required_device_extensions();
    VkDeviceCreateInfo device_info_{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2_};
};

/// One primary command buffer on the host's queue, recorded and submitted a frame at a time.
class HostCommands {
  public:
    explicit HostCommands(const HostDevice& host);
    ~HostCommands();
    HostCommands(const HostCommands&) = delete;
    HostCommands& operator=(const HostCommands&) = delete;

    /// Resets the command buffer and begins recording it.
    VkCommandBuffer begin();
    /// Ends it, submits it and waits for the queue (one frame at a time in these samples).
    void submit_and_wait();

  private:
    const HostDevice& host_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

/// The samples' arguments: --out FILE.png and --frames N (the defaults as given); an
/// InputError names any other.
struct SampleArgs {
    std::string out;
    uint32_t frames = 2;
};
SampleArgs parse_sample_args(int argc, char** argv, SampleArgs defaults);

/// A sample's main(): `run`'s exit code; 2 for an InputError, 1 for any other error, each
/// printed after `name`.
int sample_main(const char* name, int argc, char** argv, int (*run)(int, char**));

/// A 2D image (one mip, optimal tiling) in device-local memory, with a view of it (of the
/// depth aspect for a depth format, else the colour aspect).
class HostImage {
  public:
    HostImage(const HostDevice& host, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage);
    ~HostImage();
    HostImage(const HostImage&) = delete;
    HostImage& operator=(const HostImage&) = delete;

    VkImage image() const { return image_; }
    VkImageView view() const { return view_; }

  private:
    void destroy();

    VkDevice device_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
};

/// A SPIR-V shader module loaded from a file; throws kmr::RuntimeError naming a file it cannot read.
class ShaderModule {
  public:
    ShaderModule(VkDevice device, const std::string& spirv_path);
    ~ShaderModule();
    ShaderModule(const ShaderModule&) = delete;
    ShaderModule& operator=(const ShaderModule&) = delete;
    VkShaderModule get() const { return module_; }

  private:
    VkDevice device_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

/// Copies an RGBA8 `image` of `width` x `height` back to the CPU: it is in `layout`, last
/// used at `stages` with `access`. Waits for the queue.
std::vector<uint8_t> download_rgba8(const HostDevice& host, VkImage image, uint32_t width, uint32_t height,
                                    VkImageLayout layout, VkPipelineStageFlags2 stages, VkAccessFlags2 access);

/// Writes RGBA8 pixels (row 0 at the top) as PNG; throws kmr::RuntimeError on failure.
/// One color image's layout transition: waits for (src_stage, src_access), makes the image
/// available to (dst_stage, dst_access) in new_layout.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkImageLayout old_layout, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                   VkImageLayout new_layout);

void write_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba);

} // namespace kmr::samples
