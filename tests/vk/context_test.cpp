#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"

#include <cstdlib>
#include <gtest/gtest.h>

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
