#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

#include <gtest/gtest.h>
#include <string>

TEST(Check, FailureNamesTheCallAndTheResult) {
    try {
        KMR_VK_CHECK(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        FAIL() << "expected RuntimeError";
    } catch (const kmr::RuntimeError& e) {
        EXPECT_STREQ(e.what(), "VK_ERROR_OUT_OF_DEVICE_MEMORY: VK_ERROR_OUT_OF_DEVICE_MEMORY (-2)");
    }
    try {
        kmr::vk::check(VK_ERROR_DEVICE_LOST, "vkQueueSubmit2(queue, 1, &submit, fence)");
        FAIL() << "expected RuntimeError";
    } catch (const kmr::RuntimeError& e) {
        EXPECT_STREQ(e.what(), "vkQueueSubmit2: VK_ERROR_DEVICE_LOST (-4)");
    }
}

TEST(Check, EveryResultOfTheHeadersIsNamed) {
    EXPECT_STREQ(kmr::vk::result_name(VK_ERROR_VALIDATION_FAILED_EXT), "VK_ERROR_VALIDATION_FAILED_EXT");
    EXPECT_STREQ(kmr::vk::result_name(VK_PIPELINE_COMPILE_REQUIRED), "VK_PIPELINE_COMPILE_REQUIRED");
    try {
        kmr::vk::check(VK_ERROR_VALIDATION_FAILED_EXT, "vkCreateGraphicsPipelines(device, ...)");
        FAIL() << "expected RuntimeError";
    } catch (const kmr::RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("vkCreateGraphicsPipelines: VK_ERROR_VALIDATION_FAILED_EXT (-1000011001)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Check, SuccessCodesPassThrough) {
    EXPECT_EQ(KMR_VK_CHECK(VK_SUCCESS), VK_SUCCESS);
    EXPECT_EQ(KMR_VK_CHECK(VK_SUBOPTIMAL_KHR), VK_SUBOPTIMAL_KHR);
}

TEST(Check, ValidationModeParsing) {
    using kmr::vk::Validation;
    EXPECT_EQ(kmr::vk::parse_validation("sync", "x"), Validation::Sync);
    EXPECT_EQ(kmr::vk::parse_validation("off", "x"), Validation::Off);
    EXPECT_EQ(kmr::vk::parse_validation("1", "x"), Validation::On);
    EXPECT_THROW(kmr::vk::parse_validation("loud", "KOMOREBI_VALIDATION"), kmr::InputError);
}
