#pragma once
// The Vulkan instance, the chosen physical device, the logical device and its one
// graphics+compute queue. Owns the validation messenger that counts every error and
// warning, so GPU tests can assert that validation stayed silent.

#include "komorebi/vk/device_select.hpp"
#include "komorebi/vk/host_vulkan.hpp"
#include "komorebi/vk/unique.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

/// Validation layer mode. `Sync` adds synchronization validation to the core checks.
enum class Validation { Off, On, Sync };

/// Parses "off|on|sync" (also 0/1); throws kmr::InputError naming `source` otherwise.
Validation parse_validation(const std::string& text, const char* source);

/// How to build a Context. Unset fields fall back to environment variables, then defaults.
struct ContextOptions {
    std::string app_name = "komorebi";
    /// Unset: $KOMOREBI_VALIDATION, else Sync in Debug builds and Off in Release builds.
    std::optional<Validation> validation;
    /// Device index or name substring. Empty: $KOMOREBI_DEVICE, else the best device.
    std::string device;
    /// Extra instance extensions, e.g. the list glfwGetRequiredInstanceExtensions returns.
    std::vector<std::string> instance_extensions;
    /// Creates the window surface once the instance exists; the Context then owns it and
    /// requires a queue that can present to it and VK_KHR_swapchain.
    std::function<VkSurfaceKHR(VkInstance)> create_surface;
};

/// Errors and warnings the validation messenger has seen since creation or the last reset.
struct MessageCounts {
    uint32_t errors = 0;
    uint32_t warnings = 0;
    uint32_t total() const { return errors + warnings; }
};

class Context {
  public:
    explicit Context(const ContextOptions& options = {});
    /// Runs the module on a host's device. The host must have created it with Vulkan 1.3,
    /// required_device_extensions() and the features enable_required_features() sets, and
    /// hand its create info in host.device_info. Throws kmr::RuntimeError naming what the
    /// physical device lacks, or each feature and extension the device was created without.
    explicit Context(const HostVulkan& host);

    /// Device extensions the module needs (VK_KHR_push_descriptor).
    static std::vector<const char*> required_device_extensions();
    /// Sets the features the module needs in a host's feature chain before vkCreateDevice:
    /// dynamicRendering, synchronization2, maintenance4 (1.3), hostQueryReset (1.2),
    /// independentBlend, shaderStorageImageExtendedFormats (1.0).
    static void enable_required_features(VkPhysicalDeviceFeatures& f10, VkPhysicalDeviceVulkan12Features& f12,
                                         VkPhysicalDeviceVulkan13Features& f13);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    /// Every physical device with the reason it cannot be used, if any. Creates and
    /// destroys a temporary instance; throws kmr::RuntimeError when no driver is installed.
    static std::vector<DeviceInfo> list_devices();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_device_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    VkSurfaceKHR surface() const { return surface_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const DeviceInfo& device_info() const { return device_info_; }
    Validation validation() const { return validation_; }
    /// Nanoseconds per timestamp tick.
    double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }

    MessageCounts messages() const { return {errors_.load(), warnings_.load()}; }
    void reset_message_counts() {
        errors_ = 0;
        warnings_ = 0;
    }

    /// Debug name for any object (shows in validation messages and captures).
    void set_name(VkObjectType type, uint64_t handle, const std::string& name) const;
    void set_name(VkImage h, const std::string& n) const { set_name(VK_OBJECT_TYPE_IMAGE, (uint64_t)h, n); }
    void set_name(VkBuffer h, const std::string& n) const { set_name(VK_OBJECT_TYPE_BUFFER, (uint64_t)h, n); }
    void set_name(VkPipeline h, const std::string& n) const { set_name(VK_OBJECT_TYPE_PIPELINE, (uint64_t)h, n); }
    /// Opens and closes a debug label region in a command buffer.
    void begin_label(VkCommandBuffer cmd, const char* name) const;
    void end_label(VkCommandBuffer cmd) const;

    /// VK_KHR_push_descriptor's entry point, loaded at device creation.
    void push_descriptors(VkCommandBuffer cmd, VkPipelineBindPoint bind_point, VkPipelineLayout layout, uint32_t set,
                          const std::vector<VkWriteDescriptorSet>& writes) const;

    /// A memory type index with `flags` among `type_bits`; throws if none exists.
    uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

    /// Records `record` into a fresh command buffer, submits it and waits for it.
    /// For set-up work and read-backs, never inside a frame.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;
    /// submit_and_wait calls so far: a frame's record calls make none (tests count them).
    uint64_t submissions() const { return submissions_.load(); }

  private:
    void create_instance(const ContextOptions& options);
    void choose_physical_device(const ContextOptions& options);
    void create_device(bool want_swapchain);
    void destroy();

    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT types,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    bool borrowed_ = false; // made from a HostVulkan: destroy only our own objects
    Validation validation_ = Validation::Off;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_properties_{};
    DeviceInfo device_info_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    VkCommandPool transient_pool_ = VK_NULL_HANDLE;

    PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT cmd_begin_label_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT cmd_end_label_ = nullptr;
    PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set_ = nullptr;

    mutable std::atomic<uint64_t> submissions_{0};
    std::atomic<uint32_t> errors_{0};
    std::atomic<uint32_t> warnings_{0};
};

} // namespace kmr::vk
