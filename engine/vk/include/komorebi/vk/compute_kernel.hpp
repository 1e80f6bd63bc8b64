#pragma once
// A compute shader with its descriptor bindings written once. The binding list is in
// binding order (binding i is entry i, as the shader's `layout(binding = i)`); it makes
// the set layout, and every dispatch hands one resource per binding in the same order,
// checked against the list, so a binding number is never written again on the C++ side:
//
//   const vk::ComputeKernel blur(ctx, "blur.comp",
//       {{"source", vk::Slot::StorageImage}, {"target", vk::Slot::StorageImage}}, sizeof(BlurPush));
//   blur.dispatch(cmd, {vk::storage_image(src), vk::storage_image(dst)}, push, vk::groups_2d(w, h, 8));
//
// Descriptors are pushed (VK_KHR_push_descriptor): no pools, no sets to free.

#include "komorebi/vk/pipeline.hpp"

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace kmr::vk {

/// What a binding holds.
enum class Slot {
    StorageImage,  ///< image2D / uimage2D, GENERAL layout
    SampledImage,  ///< sampler2D: combined image sampler
    StorageBuffer, ///< buffer block
};

/// One entry of a binding list: the name is for messages and debugging only. `count` > 1
/// makes it an array (`sampler2D maps[count]`), handed `count` resources in a row.
struct Binding {
    const char* name;
    Slot slot;
    uint32_t count = 1;
};

/// A resource handed to one binding of a dispatch.
struct Bound {
    Slot slot = Slot::StorageImage;
    VkDescriptorImageInfo image{};
    VkDescriptorBufferInfo buffer{};
};
/// A storage image in GENERAL layout.
Bound storage_image(VkImageView view);
/// A combined image sampler, by default in SHADER_READ_ONLY_OPTIMAL.
Bound sampled_image(VkImageView view, VkSampler sampler,
                    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
/// The whole of a storage buffer.
Bound storage_buffer(VkBuffer buffer);
/// `range` bytes of a storage buffer from `offset` (a multiple of the device's
/// minStorageBufferOffsetAlignment).
Bound storage_buffer(VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range);

/// Work groups covering `width` x `height` invocations in groups of `group` x `group`.
struct Groups {
    uint32_t x = 1, y = 1, z = 1;
};
Groups groups_2d(uint32_t width, uint32_t height, uint32_t group);
Groups groups_1d(uint32_t count, uint32_t group);

class ComputeKernel {
  public:
    ComputeKernel() = default;
    /// Creates the pipeline of the embedded `shader` over `bindings` (set 0) with
    /// `push_bytes` of push constants.
    ComputeKernel(const Context& ctx, std::string shader, std::vector<Binding> bindings, uint32_t push_bytes,
                  const std::vector<SpecConstant>& spec = {});

    /// Binds the pipeline, pushes `resources` (one per binding and array element, in binding order) and
    /// `push`, and dispatches `groups`. Throws kmr::RuntimeError naming the shader and the
    /// binding when a resource's kind or the count or the push size does not match.
    template <typename Push>
    void dispatch(VkCommandBuffer cmd, std::initializer_list<Bound> resources, const Push& push, Groups groups) const {
        record(cmd, std::span<const Bound>(resources.begin(), resources.size()), &push, sizeof push, groups);
    }
    /// The same with resources built in a loop.
    template <typename Push>
    void dispatch(VkCommandBuffer cmd, std::span<const Bound> resources, const Push& push, Groups groups) const {
        record(cmd, resources, &push, sizeof push, groups);
    }
    /// For shaders without push constants.
    void dispatch(VkCommandBuffer cmd, std::initializer_list<Bound> resources, Groups groups) const {
        record(cmd, std::span<const Bound>(resources.begin(), resources.size()), nullptr, 0, groups);
    }
    /// The same, with the group counts read on the device from `args` at `offset` (a
    /// VkDispatchIndirectCommand that an earlier pass wrote: work it compacted into a list).
    template <typename Push>
    void dispatch_indirect(VkCommandBuffer cmd, std::span<const Bound> resources, const Push& push, VkBuffer args,
                           VkDeviceSize offset) const {
        bind(cmd, resources, &push, sizeof push);
        vkCmdDispatchIndirect(cmd, args, offset);
    }

    const std::string& shader() const { return shader_; }
    const std::vector<Binding>& bindings() const { return bindings_; }
    uint32_t push_bytes() const { return push_bytes_; }

  private:
    void record(VkCommandBuffer cmd, std::span<const Bound> resources, const void* push, uint32_t push_bytes,
                Groups groups) const;
    void bind(VkCommandBuffer cmd, std::span<const Bound> resources, const void* push, uint32_t push_bytes) const;

    const Context* ctx_ = nullptr;
    std::string shader_;
    std::vector<Binding> bindings_;
    uint32_t resource_count_ = 0; ///< resources a dispatch hands: the bindings' counts summed
    uint32_t push_bytes_ = 0;
    Pipeline pipeline_;
};

} // namespace kmr::vk
