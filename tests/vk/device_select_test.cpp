#include "komorebi/base/error.hpp"
#include "komorebi/vk/device_select.hpp"

#include <gtest/gtest.h>

using kmr::vk::DeviceInfo;
using kmr::vk::select_device;

namespace {

std::vector<DeviceInfo> three_devices() {
    return {{"llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, VK_API_VERSION_1_3, ""},
            {"Intel(R) UHD Graphics", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, VK_API_VERSION_1_3, ""},
            {"NVIDIA H100", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_API_VERSION_1_3, ""}};
}

} // namespace

TEST(DeviceSelect, PrefersDiscreteThenIntegratedThenCpu) {
    auto devices = three_devices();
    EXPECT_EQ(select_device(devices, ""), 2u);
    devices[2].unsuitable_reason = "needs Vulkan 1.3";
    EXPECT_EQ(select_device(devices, ""), 1u);
    devices[1].unsuitable_reason = "no dynamicRendering";
    EXPECT_EQ(select_device(devices, ""), 0u);
}

TEST(DeviceSelect, OverrideByIndexOrCaseInsensitiveName) {
    auto devices = three_devices();
    EXPECT_EQ(select_device(devices, "0"), 0u);
    EXPECT_EQ(select_device(devices, "LLVMPIPE"), 0u);
    EXPECT_EQ(select_device(devices, "uhd"), 1u);
}

TEST(DeviceSelect, UnknownRequestListsEveryDevice) {
    auto devices = three_devices();
    try {
        select_device(devices, "radeon");
        FAIL() << "expected InputError";
    } catch (const kmr::InputError& e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("radeon"), std::string::npos);
        EXPECT_NE(msg.find("[0] llvmpipe"), std::string::npos);
        EXPECT_NE(msg.find("[2] NVIDIA H100"), std::string::npos);
    }
    EXPECT_THROW(select_device(devices, "7"), kmr::InputError);
}

TEST(DeviceSelect, UnsuitableRequestSaysWhy) {
    auto devices = three_devices();
    devices[0].unsuitable_reason = "no VK_KHR_push_descriptor";
    try {
        select_device(devices, "llvmpipe");
        FAIL() << "expected InputError";
    } catch (const kmr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no VK_KHR_push_descriptor"), std::string::npos);
    }
}

TEST(DeviceSelect, NothingInstalledOrNothingSuitable) {
    EXPECT_THROW(select_device({}, ""), kmr::RuntimeError);
    auto devices = three_devices();
    for (auto& d : devices)
        d.unsuitable_reason = "needs Vulkan 1.3";
    EXPECT_THROW(select_device(devices, ""), kmr::RuntimeError);
}
