#include "komorebi/vk/compute_kernel.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"

namespace kmr::vk {

namespace {

VkDescriptorType descriptor_type(Slot slot) {
    switch (slot) {
    case Slot::StorageImage:
        return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    case Slot::SampledImage:
        return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case Slot::StorageBuffer:
        return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    }
    return VK_DESCRIPTOR_TYPE_MAX_ENUM;
}

const char* slot_name(Slot slot) {
    switch (slot) {
    case Slot::StorageImage:
        return "storage image";
    case Slot::SampledImage:
        return "sampled image";
    case Slot::StorageBuffer:
        return "storage buffer";
    }
    return "?";
}

} // namespace

Bound storage_image(VkImageView view) {
    Bound b;
    b.slot = Slot::StorageImage;
    b.image = {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
    return b;
}

Bound sampled_image(VkImageView view, VkSampler sampler, VkImageLayout layout) {
    Bound b;
    b.slot = Slot::SampledImage;
    b.image = {sampler, view, layout};
    return b;
}

Bound storage_buffer(VkBuffer buffer) {
    return storage_buffer(buffer, 0, VK_WHOLE_SIZE);
}

Bound storage_buffer(VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
    Bound b;
    b.slot = Slot::StorageBuffer;
    b.buffer = {buffer, offset, range};
    return b;
}

Groups groups_2d(uint32_t width, uint32_t height, uint32_t group) {
    return {(width + group - 1) / group, (height + group - 1) / group, 1};
}

Groups groups_1d(uint32_t count, uint32_t group) {
    return {(count + group - 1) / group, 1, 1};
}

ComputeKernel::ComputeKernel(const Context& ctx, std::string shader, std::vector<Binding> bindings, uint32_t push_bytes,
                             const std::vector<SpecConstant>& spec)
    : ctx_(&ctx), shader_(std::move(shader)), bindings_(std::move(bindings)), push_bytes_(push_bytes) {
    std::vector<VkDescriptorSetLayoutBinding> layout;
    for (uint32_t i = 0; i < bindings_.size(); ++i) {
        layout.push_back(binding(i, descriptor_type(bindings_[i].slot), VK_SHADER_STAGE_COMPUTE_BIT));
        layout.back().descriptorCount = bindings_[i].count;
        resource_count_ += bindings_[i].count;
    }
    pipeline_ = create_compute_pipeline(ctx, shader_, layout, push_bytes_, spec);
}

void ComputeKernel::record(VkCommandBuffer cmd, std::span<const Bound> resources, const void* push, uint32_t push_bytes,
                           Groups groups) const {
    bind(cmd, resources, push, push_bytes);
    vkCmdDispatch(cmd, groups.x, groups.y, groups.z);
}

void ComputeKernel::bind(VkCommandBuffer cmd, std::span<const Bound> resources, const void* push,
                         uint32_t push_bytes) const {
    if (!ctx_) throw RuntimeError("ComputeKernel::dispatch on a kernel that was never created");
    if (resources.size() != resource_count_)
        throw RuntimeError(shader_ + ": " + std::to_string(resources.size()) + " resources for " +
                           std::to_string(resource_count_) + " binding slots");
    if (push_bytes != push_bytes_)
        throw RuntimeError(shader_ + ": push constants of " + std::to_string(push_bytes) + " bytes, the layout has " +
                           std::to_string(push_bytes_));
    // One write per binding: an array's elements are consecutive infos (copied, since a Bound
    // holds both kinds).
    std::vector<VkWriteDescriptorSet> writes(bindings_.size(), {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    std::vector<VkDescriptorImageInfo> images(resources.size());
    std::vector<VkDescriptorBufferInfo> buffers(resources.size());
    size_t first = 0;
    for (uint32_t i = 0; i < bindings_.size(); ++i) {
        const Binding& binding = bindings_[i];
        for (uint32_t element = 0; element < binding.count; ++element) {
            const Bound& r = resources[first + element];
            if (r.slot != binding.slot)
                throw RuntimeError(shader_ + ": binding " + std::to_string(i) + " ('" + binding.name + "') is a " +
                                   slot_name(binding.slot) + ", given a " + slot_name(r.slot));
            images[first + element] = r.image;
            buffers[first + element] = r.buffer;
        }
        VkWriteDescriptorSet& w = writes[i];
        w.dstBinding = i;
        w.descriptorCount = binding.count;
        w.descriptorType = descriptor_type(binding.slot);
        if (binding.slot == Slot::StorageBuffer)
            w.pBufferInfo = &buffers[first];
        else
            w.pImageInfo = &images[first];
        first += binding.count;
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
    ctx_->push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, writes);
    if (push_bytes) vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes, push);
}

} // namespace kmr::vk
