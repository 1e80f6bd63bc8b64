#pragma once
// What the builder records while passes are declared: each pass with its accesses, each
// resource with its versions and their writers. compile() reads only these.

#include "komorebi/graph/access.hpp"
#include "komorebi/graph/resources.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace kmr::graph {

class PassContext;

/// Records a pass's commands; runs once per frame when the pass is not culled.
using ExecuteFn = std::function<void(PassContext&)>;

enum class ResourceType : uint8_t { Image, Buffer };

/// One use of one resource by one pass.
struct AccessDecl {
    uint32_t resource = 0;
    /// Reads: the version read. Writes: the version produced (the pass consumed version - 1).
    uint32_t version = 0;
    Access access = Access::SampledFragment;
    LoadOp load = LoadOp::Clear; ///< attachments only
};

/// A declared pass.
struct PassDecl {
    std::string name;
    PassKind kind = PassKind::Graphics;
    std::vector<AccessDecl> accesses;
    bool side_effect = false;
    bool enabled = true;
    std::vector<uint32_t> after; ///< explicit dependencies (add_dependency), pass indices
    ExecuteFn execute;
};

/// Writer value of version 0: nothing wrote it (a transient as created).
inline constexpr int32_t kNoWriter = -1;
/// Writer value of version 0 of an imported resource: its contents came with it.
inline constexpr int32_t kImportWriter = -2;

/// A declared resource.
struct ResourceDecl {
    std::string name;
    ResourceType type = ResourceType::Image;
    bool imported = false;
    ImageDesc image;                      ///< images
    BufferDesc buffer;                    ///< buffers
    VkImage vk_image = VK_NULL_HANDLE;    ///< imported images
    VkImageView vk_view = VK_NULL_HANDLE; ///< imported images
    VkBuffer vk_buffer = VK_NULL_HANDLE;  ///< imported buffers
    ResourceState initial;                ///< imported: how it arrives
    ResourceState final;                  ///< imported: how it must be left
    /// writers[v] is the pass index that produced version v, or kNoWriter / kImportWriter.
    std::vector<int32_t> writers{kNoWriter};
    /// The latest version (writers.size() - 1).
    uint32_t latest() const { return static_cast<uint32_t>(writers.size() - 1); }
};

} // namespace kmr::graph
