#pragma once
// Fixture for every GPU test: one Context per test with validation (ctest sets
// KOMOREBI_VALIDATION can override), and a check at the end that validation said nothing.

#include "komorebi/vk/context.hpp"

#include <cstdlib>
#include <gtest/gtest.h>
#include <memory>

namespace kmr::test {

class GpuTest : public ::testing::Test {
  public:
    /// Synchronization validation unless $KOMOREBI_VALIDATION overrides it.
    static vk::ContextOptions options() {
        vk::ContextOptions o{"komorebi-test"};
        if (!std::getenv("KOMOREBI_VALIDATION")) o.validation = vk::Validation::Sync;
        return o;
    }

  protected:
    void SetUp() override { ctx = std::make_unique<vk::Context>(options()); }
    void TearDown() override {
        vkDeviceWaitIdle(ctx->device());
        const vk::MessageCounts m = ctx->messages();
        EXPECT_EQ(m.errors, 0u) << "validation errors";
        EXPECT_EQ(m.warnings, 0u) << "validation warnings";
        ctx.reset();
    }
    std::unique_ptr<vk::Context> ctx;
};

} // namespace kmr::test
