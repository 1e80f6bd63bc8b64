#include "gpu_test.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <numeric>

using kmr::test::GpuTest;
namespace vk = kmr::vk;

TEST_F(GpuTest, ImageUploadDownloadRoundTrip) {
    vk::Image image(*ctx,
                    {37, 19, VK_FORMAT_R32_SFLOAT,
                     VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, 1,
                     "roundtrip"});
    std::vector<float> texels(37 * 19);
    std::iota(texels.begin(), texels.end(), -100.0f);
    const vk::ImageState sampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_NONE};
    vk::upload_image(*ctx, image, texels.data(), sampled);
    std::vector<uint8_t> bytes = vk::download_image(*ctx, image, sampled);
    ASSERT_EQ(bytes.size(), texels.size() * sizeof(float));
    std::vector<float> back(texels.size());
    std::memcpy(back.data(), bytes.data(), bytes.size());
    EXPECT_EQ(back, texels);
}

TEST_F(GpuTest, BufferUploadDownloadRoundTrip) {
    vk::Buffer buffer(*ctx,
                      {4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, false, "roundtrip"});
    std::vector<uint32_t> words(1024);
    std::iota(words.begin(), words.end(), 7u);
    vk::upload_buffer(*ctx, buffer, words.data(), 4096);
    std::vector<uint8_t> bytes =
        vk::download_buffer(*ctx, buffer, 4096, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    std::vector<uint32_t> back(1024);
    std::memcpy(back.data(), bytes.data(), 4096);
    EXPECT_EQ(back, words);
}
