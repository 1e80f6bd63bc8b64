#include "gpu_test.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"

#include <cstring>
#include <gtest/gtest.h>

using kmr::test::GpuTest;
namespace vk = kmr::vk;

TEST_F(GpuTest, ComputeDispatchWritesEveryPixel) {
    const uint32_t w = 45, h = 21;
    vk::Image image(*ctx, {w, h, VK_FORMAT_R32_SFLOAT, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1,
                           "gradient"});
    vk::Pipeline pipeline = vk::create_compute_pipeline(
        *ctx, "selftest_gradient.comp", {vk::binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT)},
        sizeof(float));
    const vk::ImageState storage{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                 VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    ctx->submit_and_wait([&](VkCommandBuffer cmd) {
        vk::image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, {}, storage);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline.get());
        VkDescriptorImageInfo info{VK_NULL_HANDLE, image.view(), VK_IMAGE_LAYOUT_GENERAL};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstBinding = 0;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        write.pImageInfo = &info;
        ctx->push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout.get(), 0, {write});
        const float offset = 0.5f;
        vkCmdPushConstants(cmd, pipeline.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof offset, &offset);
        vkCmdDispatch(cmd, (w + 7) / 8, (h + 7) / 8, 1);
    });
    std::vector<uint8_t> bytes = vk::download_image(*ctx, image, storage);
    std::vector<float> values(w * h);
    std::memcpy(values.data(), bytes.data(), bytes.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            ASSERT_EQ(values[y * w + x], float(x + w * y) + 0.5f) << x << "," << y;
}
