// The access table: the only place that knows which stage, access and layout each way of
// using a resource means.

#include "komorebi/graph/access.hpp"

#include "komorebi/graph/resources.hpp"

#include <array>

namespace kmr::graph {

namespace {

constexpr uint8_t kGraphics = 1u << static_cast<int>(PassKind::Graphics);
constexpr uint8_t kCompute = 1u << static_cast<int>(PassKind::Compute);
constexpr uint8_t kTransfer = 1u << static_cast<int>(PassKind::Transfer);

constexpr VkPipelineStageFlags2 kVS = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
constexpr VkPipelineStageFlags2 kFS = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kCS = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr VkAccessFlags2 kStorageR = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr VkAccessFlags2 kStorageW = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 kDepthRW =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkImageLayout kGeneral = VK_IMAGE_LAYOUT_GENERAL;
constexpr VkImageLayout kNone = VK_IMAGE_LAYOUT_UNDEFINED;

constexpr VkImageUsageFlags kNoImage = 0;
constexpr VkBufferUsageFlags kNoBuffer = 0;

// clang-format off
constexpr std::array<AccessInfo, static_cast<size_t>(Access::Count)> kTable{{
    // name                  stages  access  layout  writes keeps  kinds  types  image usage  buffer usage
    {"sample(vertex)",        kVS, kSampled, kReadOnly, false, false, kGraphics, ImagesOnly,
     VK_IMAGE_USAGE_SAMPLED_BIT, kNoBuffer},
    {"sample(fragment)",      kFS, kSampled, kReadOnly, false, false, kGraphics, ImagesOnly,
     VK_IMAGE_USAGE_SAMPLED_BIT, kNoBuffer},
    {"sample(compute)",       kCS, kSampled, kReadOnly, false, false, kCompute, ImagesOnly,
     VK_IMAGE_USAGE_SAMPLED_BIT, kNoBuffer},
    {"read_storage(fragment)", kFS, kStorageR, kGeneral, false, false, kGraphics, ImagesAndBuffers,
     VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"read_storage(compute)", kCS, kStorageR, kGeneral, false, false, kCompute, ImagesAndBuffers,
     VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"write_storage(fragment)", kFS, kStorageW, kGeneral, true, true, kGraphics, ImagesAndBuffers,
     VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"write_storage(compute)", kCS, kStorageW, kGeneral, true, true, kCompute, ImagesAndBuffers,
     VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"uniform(vertex)",       kVS, VK_ACCESS_2_UNIFORM_READ_BIT, kNone, false, false, kGraphics,
     BuffersOnly, kNoImage, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {"uniform(fragment)",     kFS, VK_ACCESS_2_UNIFORM_READ_BIT, kNone, false, false, kGraphics,
     BuffersOnly, kNoImage, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {"uniform(compute)",      kCS, VK_ACCESS_2_UNIFORM_READ_BIT, kNone, false, false, kCompute,
     BuffersOnly, kNoImage, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {"vertex_buffer",         VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
     VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, kNone, false, false, kGraphics, BuffersOnly,
     kNoImage, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT},
    {"index_buffer",          VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT,
     kNone, false, false, kGraphics, BuffersOnly, kNoImage, VK_BUFFER_USAGE_INDEX_BUFFER_BIT},
    {"indirect",              VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, kNone, false, false, kGraphics | kCompute,
     BuffersOnly, kNoImage, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT},
    {"color_output",          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true,
     false, kGraphics, ImagesOnly, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, kNoBuffer},
    {"color_output(load)",    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, kGraphics, ImagesOnly,
     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, kNoBuffer},
    {"depth_output",          kTests, kDepthRW, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, true,
     false, kGraphics, ImagesOnly, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, kNoBuffer},
    {"depth_output(load)",    kTests, kDepthRW, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, true,
     true, kGraphics, ImagesOnly, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, kNoBuffer},
    {"depth_read",            kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, false, false, kGraphics, ImagesOnly,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, kNoBuffer},
    {"transfer_src",          VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, false, kTransfer, ImagesAndBuffers,
     VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
    {"transfer_dst",          VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, true, kTransfer, ImagesAndBuffers,
     VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_BUFFER_USAGE_TRANSFER_DST_BIT},
    {"present",               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
     VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, false, false, 0, ImagesOnly, kNoImage, kNoBuffer},
}};
// clang-format on

} // namespace

const char* pass_kind_name(PassKind kind) {
    switch (kind) {
    case PassKind::Graphics:
        return "graphics";
    case PassKind::Compute:
        return "compute";
    case PassKind::Transfer:
        return "transfer";
    }
    return "?";
}

const AccessInfo& access_info(Access access) {
    return kTable.at(static_cast<size_t>(access));
}

VkImageLayout layout_for(Access access, VkFormat format) {
    VkImageLayout layout = access_info(access).layout;
    if (!has_stencil(format)) return layout;
    if (layout == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL) return VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    if (layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL) return VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    return layout;
}

VkAccessFlags2 write_access_mask() {
    return VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
           VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
}

} // namespace kmr::graph
