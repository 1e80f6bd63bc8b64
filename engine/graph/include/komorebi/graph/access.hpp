#pragma once
// How a pass uses a resource, and the ONE table that maps each way to its Vulkan
// synchronisation state (stage, access, layout), the usage bits the resource needs and the
// pass kinds that may use it. Barrier derivation reads nothing else.

#include <cstdint>
#include <vulkan/vulkan.h>

namespace kmr::graph {

/// What a pass records: draws, dispatches or copies. Accesses are checked against it.
enum class PassKind : uint8_t { Graphics, Compute, Transfer };

/// "graphics", "compute", "transfer".
const char* pass_kind_name(PassKind kind);

/// The shader stage a sampled, storage or uniform access happens in.
enum class Shader : uint8_t { Vertex, Fragment, Compute };

/// What an attachment starts with. Load keeps the previous contents (the pass then reads
/// them, and the previous writer cannot be culled); Clear and DontCare discard them.
enum class LoadOp : uint8_t { Clear, DontCare, Load };

/// Every way a pass can use a resource. One row of the table each.
enum class Access : uint8_t {
    SampledVertex,
    SampledFragment,
    SampledCompute,
    StorageReadFragment,
    StorageReadCompute,
    StorageWriteFragment,
    StorageWriteCompute,
    UniformVertex,
    UniformFragment,
    UniformCompute,
    VertexBuffer,
    IndexBuffer,
    IndirectBuffer,
    ColorOutput,     ///< colour attachment, loadOp CLEAR or DONT_CARE
    ColorOutputLoad, ///< colour attachment, loadOp LOAD (blending over earlier contents)
    DepthOutput,     ///< depth attachment, tested and written, loadOp CLEAR or DONT_CARE
    DepthOutputLoad, ///< depth attachment, tested and written, loadOp LOAD
    DepthRead,       ///< depth attachment, tested only (read-only layout)
    TransferSrc,
    TransferDst,
    Present, ///< final state of a presented swapchain image; never declared by a pass
    Count
};

/// Which resource types an access applies to.
enum ResourceTypes : uint8_t { ImagesOnly = 1, BuffersOnly = 2, ImagesAndBuffers = 3 };

/// One row of the access table.
struct AccessInfo {
    const char* name; ///< as the builder verb reads: "sample(compute)", "color_output"
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
    VkImageLayout layout; ///< for images; buffers ignore it
    bool writes;          ///< produces a new version of the resource
    bool keeps_contents;  ///< a write that depends on the previous contents (load, partial)
    uint8_t pass_kinds;   ///< bit (1 << PassKind) per kind allowed to declare it
    ResourceTypes types;
    VkImageUsageFlags image_usage;   ///< usage an image needs for this access
    VkBufferUsageFlags buffer_usage; ///< usage a buffer needs for this access
};

/// The row for `access`:
///   access_info(Access::SampledCompute) ==
///   {"sample(compute)", COMPUTE_SHADER, SHADER_SAMPLED_READ, SHADER_READ_ONLY_OPTIMAL, ...}
const AccessInfo& access_info(Access access);

/// The layout `access` uses on an image of `format`: depth layouts become their
/// DEPTH_STENCIL variants on formats with stencil.
VkImageLayout layout_for(Access access, VkFormat format);

/// Every write bit of VkAccessFlags2, to tell writes from reads in a ResourceState.
VkAccessFlags2 write_access_mask();

} // namespace kmr::graph
