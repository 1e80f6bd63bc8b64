// Integration sample (b): a host engine with its own VkInstance, VkDevice, command buffers
// and validation messenger hands them to Komorebi, records the module's passes into its
// own command buffer, then shades its ground with its own shader reading the visibility.
//   komorebi-integration-host [--out FILE.png] [--frames N]    exit 0, 2 bad arguments, 1 run time

#include "host_ground.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/image_io.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/transfer.hpp"

#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace kmr;

std::atomic<uint32_t> g_messages{0};

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    ++g_messages;
    std::fprintf(stderr, "[host validation] %s\n", data->pMessage);
    return VK_FALSE;
}

/// What the host engine owns: its instance (with validation and a messenger of its own)
/// and a device created with Komorebi's requirements.
struct HostEngine {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t family = 0;

    HostEngine() {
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
        KMR_VK_CHECK(vkCreateInstance(&info, nullptr, &instance));
        VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        m.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                        VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        m.pfnUserCallback = on_message;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        KMR_VK_CHECK(create(instance, &m, nullptr, &messenger));

        uint32_t n = 1;
        VkResult r = vkEnumeratePhysicalDevices(instance, &n, &physical);
        if (n == 0 || (r != VK_SUCCESS && r != VK_INCOMPLETE)) throw RuntimeError("the host found no Vulkan device");
        // The host enables what the module asks for, on top of whatever it needs itself.
        VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
        VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
        vk::Context::enable_required_features(f2.features, f12, f13);
        const std::vector<const char*> extensions = vk::Context::required_device_extensions();
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        q.queueFamilyIndex = family; // family 0: graphics + compute on every driver this sample targets
        q.queueCount = 1;
        q.pQueuePriorities = &priority;
        VkDeviceCreateInfo d{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
        d.queueCreateInfoCount = 1;
        d.pQueueCreateInfos = &q;
        d.enabledExtensionCount = uint32_t(extensions.size());
        d.ppEnabledExtensionNames = extensions.data();
        KMR_VK_CHECK(vkCreateDevice(physical, &d, nullptr, &device));
        vkGetDeviceQueue(device, family, 0, &queue);
    }
    ~HostEngine() {
        vkDestroyDevice(device, nullptr);
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance, messenger, nullptr);
        vkDestroyInstance(instance, nullptr);
    }
};

int run(int argc, char** argv) {
    std::string out = "integration_host.png";
    uint32_t frames = 2;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--frames" && i + 1 < argc)
            frames = uint32_t(std::stoul(argv[++i]));
        else
            throw InputError("unknown argument '" + a + "' (use --out FILE.png, --frames N)");
    }
    HostEngine host;
    {
        vk::Context ctx(vk::HostVulkan{host.instance, host.physical, host.device, host.queue, host.family});
        const GroundRect rect{-4.5, -7, -1.5, -4};
        Module komorebi(ctx, scene::sample_garden(), sun::ShapeDesc{}, {-3, 0, -5.5});
        samples::HostGroundShader shader(host.device, KOMOREBI_SAMPLE_SPIRV_DIR "/host_ground.comp.spv");
        vk::Image target(ctx, {512, 512, VK_FORMAT_R8G8B8A8_UNORM,
                               VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1, "host.ground"});
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool_info.queueFamilyIndex = host.family;
        KMR_VK_CHECK(vkCreateCommandPool(host.device, &pool_info, nullptr, &pool));
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool,
                                          VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        KMR_VK_CHECK(vkAllocateCommandBuffers(host.device, &alloc, &cmd));

        for (uint32_t f = 0; f < frames; ++f) {
            DappledSettings s;
            s.sun_elevation_deg = 60;
            s.sun_azimuth_deg = 180;
            s.receivers = rect;
            s.ground_texel = rect.width() / 512;
            KMR_VK_CHECK(vkResetCommandBuffer(cmd, 0));
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            KMR_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
            const Module::RecordedFrame frame = komorebi.record(cmd, s); // the module's passes
            // The host's own work in the same command buffer.
            vk::image_barrier(cmd, target.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                              {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE},
                              {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                               VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
            shader.dispatch(cmd, frame, komorebi.scene().origin(), rect, frame.view, target.view(), {512, 512});
            KMR_VK_CHECK(vkEndCommandBuffer(cmd));
            VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
            submit.commandBufferCount = 1;
            submit.pCommandBuffers = &cmd;
            KMR_VK_CHECK(vkQueueSubmit(host.queue, 1, &submit, VK_NULL_HANDLE));
            KMR_VK_CHECK(vkQueueWaitIdle(host.queue));
        }
        const std::vector<uint8_t> rgba = vk::download_image(
            ctx, target,
            {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
        write_png(out, 512, 512, rgba.data());
        vkDestroyCommandPool(host.device, pool, nullptr);
    }
    std::printf("komorebi %s on the host's device: wrote %s, host validation messages %u\n", version_string(),
                out.c_str(), g_messages.load());
    return g_messages == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-integration-host: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-integration-host: error: %s\n", e.what());
        return 1;
    }
}
