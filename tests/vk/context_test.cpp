#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"

#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using kmr::test::GpuTest;

TEST(ContextList, NamesLlvmpipe) {
    auto devices = kmr::vk::Context::list_devices();
    ASSERT_FALSE(devices.empty());
    bool found = false;
    for (const auto& d : devices)
        found |= d.name.find("llvmpipe") != std::string::npos;
    EXPECT_TRUE(found) << kmr::vk::describe_devices(devices);
}

TEST_F(GpuTest, RunsWithSynchronizationValidation) {
    if (!std::getenv("KOMOREBI_VALIDATION")) {
        EXPECT_EQ(ctx->validation(), kmr::vk::Validation::Sync);
    }
    EXPECT_NE(ctx->device(), VK_NULL_HANDLE);
    EXPECT_GT(ctx->timestamp_period_ns(), 0.0);
}

TEST_F(GpuTest, MessengerCountsValidationErrors) {
    // Deliberately misuse the API once to prove the counter works, then reset it.
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0; // invalid: size must be > 0
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    testing::internal::CaptureStderr();
    VkResult r = vkCreateBuffer(ctx->device(), &info, nullptr, &buffer);
    std::string log = testing::internal::GetCapturedStderr();
    if (r == VK_SUCCESS) vkDestroyBuffer(ctx->device(), buffer, nullptr);
    EXPECT_GE(ctx->messages().errors, 1u);
    EXPECT_NE(log.find("[vulkan error]"), std::string::npos);
    ctx->reset_message_counts();
}

TEST(ContextErrors, UnknownDeviceIsAnInputErrorListingDevices) {
    kmr::vk::ContextOptions options = GpuTest::options();
    options.device = "no-such-gpu";
    try {
        kmr::vk::Context ctx(options);
        FAIL() << "expected InputError";
    } catch (const kmr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("llvmpipe"), std::string::npos) << e.what();
    }
}

TEST(ContextErrors, NoDriverIsAClearRuntimeError) {
    const char* saved = std::getenv("VK_DRIVER_FILES");
    std::string keep = saved ? saved : "";
    setenv("VK_DRIVER_FILES", "/nonexistent/icd.json", 1);
    setenv("VK_ICD_FILENAMES", "/nonexistent/icd.json", 1);
    try {
        kmr::vk::Context ctx(GpuTest::options());
        FAIL() << "expected RuntimeError";
    } catch (const kmr::RuntimeError& e) {
        std::string msg = e.what();
        EXPECT_TRUE(msg.find("driver") != std::string::npos || msg.find("device") != std::string::npos) << msg;
    }
    if (saved)
        setenv("VK_DRIVER_FILES", keep.c_str(), 1);
    else
        unsetenv("VK_DRIVER_FILES");
    unsetenv("VK_ICD_FILENAMES");
}

namespace {

/// A second device on the test context's GPU, created from `info`; destroyed with it.
struct HostMadeDevice {
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    HostMadeDevice(const kmr::vk::Context& ctx, VkDeviceCreateInfo info) {
        static const float priority = 1.0f;
        static VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        q.queueFamilyIndex = ctx.queue_family();
        q.queueCount = 1;
        q.pQueuePriorities = &priority;
        info.queueCreateInfoCount = 1;
        info.pQueueCreateInfos = &q;
        if (vkCreateDevice(ctx.physical_device(), &info, nullptr, &device) != VK_SUCCESS) device = VK_NULL_HANDLE;
        if (device) vkGetDeviceQueue(device, ctx.queue_family(), 0, &queue);
    }
    ~HostMadeDevice() {
        if (device) vkDestroyDevice(device, nullptr);
    }
    kmr::vk::HostVulkan host(const kmr::vk::Context& ctx, const VkDeviceCreateInfo* info) const {
        return {ctx.instance(), ctx.physical_device(), device, queue, ctx.queue_family(), info};
    }
};

std::string refusal(const kmr::vk::HostVulkan& host) {
    try {
        kmr::vk::Context borrowed(host);
        return {};
    } catch (const kmr::RuntimeError& e) {
        return e.what();
    }
}

} // namespace

TEST_F(GpuTest, AHostDeviceWithoutTheModulesFeaturesIsRefusedNamingEachOne) {
    // Forgot enable_required_features and the extensions: every feature and the extension
    // are named, before any pipeline is made.
    VkDeviceCreateInfo bare{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    HostMadeDevice forgot(*ctx, bare);
    ASSERT_NE(forgot.device, VK_NULL_HANDLE);
    const std::string all = refusal(forgot.host(*ctx, &bare));
    for (const char* name :
         {"independentBlend", "shaderStorageImageExtendedFormats", "hostQueryReset", "separateDepthStencilLayouts",
          "dynamicRendering (VkPhysicalDeviceVulkan13Features)", "synchronization2", "maintenance4",
          "extension VK_KHR_push_descriptor", "enable_required_features"})
        EXPECT_NE(all.find(name), std::string::npos) << name << " in: " << all;
    EXPECT_NE(refusal(forgot.host(*ctx, nullptr)).find("device_info is null"), std::string::npos);

    // Everything but separateDepthStencilLayouts, given through the features' own structs and
    // VkPhysicalDeviceFeatures2 as an older host would: that one alone is named.
    VkPhysicalDeviceMaintenance4Features m4{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES};
    m4.maintenance4 = VK_TRUE;
    VkPhysicalDeviceSynchronization2Features s2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES, &m4};
    s2.synchronization2 = VK_TRUE;
    VkPhysicalDeviceDynamicRenderingFeatures dr{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES, &s2};
    dr.dynamicRendering = VK_TRUE;
    VkPhysicalDeviceHostQueryResetFeatures qr{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_HOST_QUERY_RESET_FEATURES, &dr};
    qr.hostQueryReset = VK_TRUE;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &qr};
    f2.features.independentBlend = VK_TRUE;
    f2.features.shaderStorageImageExtendedFormats = VK_TRUE;
    const std::vector<const char*> extensions = kmr::vk::Context::required_device_extensions();
    VkDeviceCreateInfo almost{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
    almost.enabledExtensionCount = uint32_t(extensions.size());
    almost.ppEnabledExtensionNames = extensions.data();
    HostMadeDevice one_short(*ctx, almost);
    ASSERT_NE(one_short.device, VK_NULL_HANDLE);
    const std::string one = refusal(one_short.host(*ctx, &almost));
    EXPECT_NE(one.find("without what Komorebi needs: separateDepthStencilLayouts (VkPhysicalDeviceVulkan12Features);"),
              std::string::npos)
        << one;

    // What enable_required_features sets is accepted.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    VkPhysicalDeviceFeatures2 full{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    kmr::vk::Context::enable_required_features(full.features, f12, f13);
    VkDeviceCreateInfo right = almost;
    right.pNext = &full;
    HostMadeDevice good(*ctx, right);
    ASSERT_NE(good.device, VK_NULL_HANDLE);
    EXPECT_EQ(refusal(good.host(*ctx, &right)), "");
    EXPECT_EQ(ctx->messages().total(), 0u);
}
