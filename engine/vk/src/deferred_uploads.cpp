#include "komorebi/vk/deferred_uploads.hpp"

namespace kmr::vk {

DeferredUploads::DeferredUploads(const Context& ctx, uint32_t frames_in_flight) : ctx_(ctx), kept_(frames_in_flight) {}

void DeferredUploads::buffer(const Buffer& dst, const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (bytes) staged_.push_back(stage_buffer(ctx_, dst, data, bytes, offset));
}

void DeferredUploads::image_levels(const Image& dst, const std::vector<const void*>& levels, ImageState after) {
    staged_.push_back(stage_image_levels(ctx_, dst, levels, after));
}

void DeferredUploads::retire(std::shared_ptr<const void> old) {
    retired_.push_back(std::move(old));
}

void DeferredUploads::record(VkCommandBuffer cmd) {
    // A frame's later upload passes find nothing left: only a call that copies or retires
    // something counts toward the frames its batch is kept.
    if (staged_.empty() && retired_.empty()) return;
    Batch batch;
    for (StagedCopy& copy : staged_) {
        copy.record(cmd);
        batch.staging.push_back(std::move(copy.staging));
    }
    staged_.clear();
    batch.retired = std::move(retired_);
    retired_.clear();
    in_flight_.push_back(std::move(batch));
    while (in_flight_.size() > kept_)
        in_flight_.pop_front();
}

} // namespace kmr::vk
